"""Cross-checks of Definition 4.4.1 (``h_j^+``, ``h_j^-``, ``Region(h_j)``, ``D_j1``) and of the
phases P1-P3 of SymmetryBreaking (Section 4.4.1.1), under every reading of the symbols the text
leaves undefined.

Both definitions use symbols the thesis never defines:

* ``alpha`` (Definition 4.4.1, seed line 1236: "``h_j^+`` ... makes an angle ``alpha/p`` from
  ``h_j`` ... where ``p`` is the smallest positive integer for which there are no fixed points
  within ``alpha/p`` from ``h_j``"): reading ``no-axis.alpha`` (``half-line-gap``:
  ``alpha = pi/|L|``; ``nearest-fixed``: the bisector of ``h_j`` and the nearest fixed point off
  it);
* ``D_j2`` (P3, seed line 1244, printed "``D_j1 D_j2 > 2``"): reading ``no-axis.D_j2``;
* the absolute length ``2`` of P1-P3 (the robots share no unit, Section 4.2): reading
  ``no-axis.unit`` (``rho1``, ``rho``, ``local``).

So each definition is a **gap** of the text: every configuration on which it is evaluated needs
one of the readings. What is checked is kverify's implementation of each reading
(:mod:`kverify.algorithms.no_axis.symmetry_breaking`) against a recount written from the text
and the readings' meanings, and that each reading gives every robot the same answer whatever
its frame (the similarities of :data:`kverify.proofs.crosscheck_defs.SIMILARITIES`):

* **Region(h_j)** -- ``p`` recounted by integer steps with the angle test
  ``h.v >= |h| |v| cos(pi/M)`` (exact cosines of the square-root tower; a step whose cosine is not
  constructible is counted as not recounted), membership of every robot (closed region) by the
  same test, or, under ``nearest-fixed``, by ``cos`` against ``cos(theta_b / 2) =
  sqrt((1 + cos theta_b) / 2)``; ``D_j1`` as the largest recounted distance; under every
  similarity the half-lines, memberships and ``D_j1`` (times the scale) are the images;
* **P1-P3** -- recounted from the text (reflection of the robot set about each line of ``L``, a
  robot on the line, ``L_R``, ``D`` by the brute-force minimum enclosing circle of ``R \\ Z``,
  ``D_j2`` per reading), for every combination of ``no-axis.D_j2``, ``no-axis.unit`` and
  ``no-axis.alpha``; frame-independent under ``rho1`` and ``rho``. Under the literal ``local``
  unit the phase of a scaled copy may differ: those configurations are counted as part of the
  gap (the literal reading is not well defined for disoriented robots), not as a disagreement.
"""

from __future__ import annotations

from typing import Any, Callable, Iterator

from ..geometry import Point, cross, dot, norm2
from ..numbers import Q, sign, sqrt
from . import crosscheck_dispatch as dispatch
from . import crosscheck_pivots as pivots
from . import crosscheck_suitable as suitable
from .scanloop import proposal_summary, run_scan

__all__ = ["ALPHA_VALUES", "AREA_FC_VALUES", "recount_p", "recount_members", "recount_phases", "region_checks", "phase_checks",
           "GAP_TEXT", "PROPOSAL_FAMILY", "proposal_evidence", "recount_area", "area_checks",
           "scene_with", "REACHED_VALUES", "surplus_area_items", "recount_surplus_w2",
           "surplus_area_checks", "recount_destination_sides", "destination_checks",
           "G_KEY_VALUES", "recount_g2", "recount_pool", "progress_checks"]

ALPHA_VALUES = ("half-line-gap", "nearest-fixed")
AREA_FC_VALUES = ("included", "excluded")
"""The values of ``no-axis.area-Fc`` (a fixed point at ``F_c`` in ``Area(W_i)``)."""
_P_RECOUNT = 64
"""Recount bound for ``p`` (Definition 4.4.1); the grids' angles need p <= 4."""

GAP_TEXT = {
    "def-4.4.1": {
        "passage": "seed line 1236 (Definition 4.4.1): 'h_j^+ ... makes an angle alpha/p from "
                   "h_j ... where p is the smallest positive integer for which there are no "
                   "fixed points within alpha/p from h_j'",
        "missing": "the angle alpha (never defined); kverify's readings no-axis.alpha="
                   "half-line-gap (alpha = pi/|L|) and nearest-fixed (the bisector of h_j and "
                   "the nearest fixed point off it)",
        "phrase": "configurations on which Region(h_j) is evaluated, each needing the undefined "
                  "alpha (reading no-axis.alpha)"},
    "def-4.4.1.1-phases": {
        "passage": "seed lines 1240-1244 (Section 4.4.1.1): 'P_1: ... d(F_c, r) < D + 2 ... "
                   "P_3: ... D_{j1} D_{j2} > 2' (D_j2 never defined; the minus sign lost; 2 an "
                   "absolute length for robots without a common unit)",
        "missing": "D_j2 (reading no-axis.D_j2), the unit of the constant 2 (reading "
                   "no-axis.unit) and alpha of Region(h_j) (reading no-axis.alpha)",
        "phrase": "FMULT configurations on which P1-P3 are evaluated, each needing the "
                  "undefined unit of 2 (and D_j2, alpha for P3)"},
    "def-4.4.5": {
        "passage": "seed line 1354 (Definition 4.4.5): 'M_1 ... makes an angle alpha/p from "
                   "B_{i+1} ... where p is the smallest positive integer for which there are no "
                   "fixed points within alpha/p from B_{i+1}'",
        "missing": "the angle alpha (as in Definition 4.4.1); kverify's readings "
                   "no-axis.alpha=half-line-gap (alpha = pi/N, the width of a wedge of W2) and "
                   "nearest-fixed (M_1 bisects the angle from B_{i+1} to the nearest fixed "
                   "point of W_{i+1} off it)",
        "phrase": "FMULT configurations on which Area(W_i) is evaluated, each needing the "
                  "undefined alpha (reading no-axis.alpha)"},
    "def-4.4.7": {
        "passage": "seed lines 1361-1364 (Definition 4.4.7): 'W_i in W_2 is said to contain a "
                   "surplus robot if (i) There are no unsaturated fixed points in Area(W_i) and "
                   "(ii) there exists either an oversaturated fixed point in Area(W_i) or a robot "
                   "that has not reached any circle yet in Area(W_i)', with Area(W_i) of "
                   "Definition 4.4.5 (line 1354)",
        "missing": "the angle alpha of Area(W_i) (reading no-axis.alpha, as Definition 4.4.5); "
                   "which circle 'any circle' means (reading no-axis.reached-circle); the fixed "
                   "point at F_c, which the text puts in every Area (reading no-axis.area-Fc: "
                   "included, the text, or excluded)",
        "phrase": "FMULT configurations on which Definition 4.4.7 is evaluated, each needing "
                  "the undefined alpha of Area(W_i) (reading no-axis.alpha)"},
    "def-4.4.14": {
        "passage": "seed line 1508 (Definition 4.4.14): 'W_i is said to have more progress than "
                   "W_j during MovetoLine, if V_i(t) is lexicographically smaller than V_j(t)', "
                   "with g_i(t) = d(r_i(t), p_1(t)), p_1(t) 'the point at which Ray(r_i(t), "
                   "q_i(t)) intersects L' (line 1462)",
        "missing": "p_1 where the ray of the candidate's move misses the half-line L (reading "
                   "no-axis.g-key: line, kverify's first implementation, or distance-to-x)",
        "phrase": "P5 configurations with a candidate move whose ray misses its destination "
                  "half-line, where g_i is undefined (reading no-axis.g-key)"},
}


def _dumps(c: Any) -> str:
    from ..fileformat import dumps

    return dumps(c)


def scene_with(c: Any, **values: str) -> Any:
    """A no-axis ``Scene`` of robot 0 of ``c`` under the readings ``values``."""
    from ..algorithms.no_axis.common import Scene
    from ..readings import Readings

    return Scene(c, 0, Readings(tuple(values.items())))


def _within(h: Point, v: Point, cos_t: Any) -> bool:
    """``angle(h, v) <= theta`` with ``cos(theta) = cos_t``: ``h.v >= |h| |v| cos_t``."""
    return sign(dot(h, v) - sqrt(norm2(h) * norm2(v)) * cos_t) >= 0


def _off(c: Any, fc: Point, h: Point) -> list[Point]:
    """The fixed points off ``h_j`` (and off ``F_c``), as vectors from ``F_c``."""
    return [f - fc for f in c.fixed if sign(norm2(f - fc)) != 0
            and not (sign(cross(h, f - fc)) == 0 and sign(dot(h, f - fc)) > 0)]


def recount_p(c: Any, h: Point, n_lines: int) -> int | None:
    """The smallest ``p >= 1`` with no fixed point off ``h`` within ``pi / (|L| p)`` of ``h``,
    by integer steps (None: a step's cosine is not constructible, or past the bound)."""
    from ..geometry.radii import constructible_k, cos_two_pi_over

    offs = _off(c, c.centroid(), h)
    for p in range(1, _P_RECOUNT):
        m = n_lines * p
        if not constructible_k(2 * m):
            return None
        ct = cos_two_pi_over(2 * m)                 # cos(pi / m)
        if not any(_within(h, v, ct) for v in offs):
            return p
    return None


def recount_members(c: Any, h: Point, alpha: str, n_lines: int) -> tuple[list[int], int | None] | None:
    """The robots in the closed ``Region(h_j)`` under ``no-axis.alpha=alpha`` (and ``p``, for
    ``half-line-gap``), recounted; None when not recountable (a cosine not constructible)."""
    from ..geometry.radii import cos_two_pi_over

    fc = c.centroid()
    if alpha == "half-line-gap":
        p = recount_p(c, h, n_lines)
        if p is None:
            return None
        ct = cos_two_pi_over(2 * n_lines * p)
    else:
        p = None
        offs = _off(c, fc, h)
        if not offs:
            ct = Q(0)                                # no fixed point off h: the half-plane
        else:
            best = max((dot(h, v) / sqrt(norm2(h) * norm2(v)) for v in offs),
                       key=_key)                     # the largest cosine: the nearest angle
            ct = sqrt((1 + best) / 2)                # cos of half that angle
    members = [i for i, r in enumerate(c.robots)
               if sign(norm2(r - fc)) == 0 or _within(h, r - fc, ct)]
    return members, p


def _key(x: Any) -> Any:
    from ..numbers.order import ExactKey

    return ExactKey(x)


def _image(g: tuple, v: Point) -> Point:
    from .similarities import linear

    return linear(g[1], v)


def region_checks(c: Any, rec: Callable[..., None]) -> None:
    """Definition 4.4.1 on ``c`` under both readings of ``alpha`` (module docstring)."""
    from ..algorithms.no_axis.symmetry_breaking import d_j1, region, robots_in_region
    from ..symmetry.notions import half_lines, lines_of_symmetry_F
    from .similarities import SIMILARITIES, same_direction, transformed

    claim = "def-4.4.1"
    if len(set(c.fixed)) < 2:
        return                               # m = 1: every line is a line of symmetry
    lines = lines_of_symmetry_F(c)
    if not lines or not c.robots:
        return
    hs = half_lines(c)
    fc = c.centroid()
    rec(claim, "gap", True, f"{_dumps(c)}: Region(h_j) needs alpha", positive=True)
    split: dict[Point, list[tuple[int, ...]]] = {}
    for alpha in ALPHA_VALUES:
        sc = scene_with(c, **{"no-axis.alpha": alpha})
        for h in hs:
            try:
                reg = region(sc, h)
                got = robots_in_region(sc, reg)
            except ValueError as e:
                rec(claim, f"defined ({alpha})", False, f"{_dumps(c)}: h {h}: {e}")
                continue
            rec(claim, f"defined ({alpha})", True, "")
            want = recount_members(c, h, alpha, len(lines))
            if want is None:
                rec(claim, f"not recounted ({alpha})", True, "")
                continue
            members, p = want
            split.setdefault(h, []).append(tuple(members))
            ok = list(got) == members and (p is None or reg.m == len(lines) * p)
            rec(claim, f"region ({alpha})", ok,
                f"{_dumps(c)}: h {h}: Region members {got} (m = {reg.m}), recount {members} "
                f"(p = {p})", positive=0 < len(members) < len(c.robots))
            d1 = d_j1(sc, reg)
            far = max((norm2(c.robots[i] - fc) for i in members), key=_key, default=None)
            ok = (d1 is None and far is None) or (d1 is not None and far is not None
                                                  and sign(d1 * d1 - far) == 0)
            rec(claim, f"D_j1 ({alpha})", ok, f"{_dumps(c)}: h {h}: D_j1 {d1}, recount^2 {far}",
                positive=len(members) > 1)
            for g in SIMILARITIES:
                mc = transformed(c, g)
                ms = scene_with(mc, **{"no-axis.alpha": alpha})
                mh = [x for x in half_lines(mc) if same_direction(x, _image(g, h))]
                if len(mh) != 1:
                    rec(claim, f"frames ({alpha})", False,
                        f"{_dumps(c)} under {g[0]}: no image of h {h} among the half-lines")
                    continue
                mreg = region(ms, mh[0])
                md1 = d_j1(ms, mreg)
                ok = list(robots_in_region(ms, mreg)) == list(got) and (
                    (md1 is None) == (d1 is None)
                    and (d1 is None or sign(md1 - d1 * g[2]) == 0))
                rec(claim, f"frames ({alpha})", ok,
                    f"{_dumps(c)} under {g[0]}: h {h}: members {robots_in_region(ms, mreg)}, "
                    f"unmoved {got}; D_j1 {md1}, unmoved {d1} x {g[2]}", positive=bool(got))
    differ = any(len(set(v)) > 1 for v in split.values())
    rec(claim, "readings differ", True, "", positive=differ)


# ------------------------------------------------------------------ the phases P1-P3
_D_J2_VALUES = ("second-farthest", "second-farthest-zero", "D")
_UNIT_VALUES = ("rho1", "rho", "local")


def recount_phases(c: Any, alpha: str, dj2: str, unit: str, d_empty: str) -> tuple[bool, bool, bool] | None:
    """P1, P2, P3 recounted from the text (None: a region not recountable)."""
    from ..geometry import reflection
    from ..symmetry.notions import half_lines, l_r_set, lines_of_symmetry_F, z_set
    from .crosscheck import brute_mec_r2

    fc = c.centroid()
    lines = lines_of_symmetry_F(c)
    rs = set(c.robots)
    sym = [a for a in lines
           if {reflection(a.point, a.direction).apply(r) for r in c.robots} == rs
           and any(sign(cross(a.direction, r - a.point)) == 0 for r in c.robots)]
    rho1_2 = min(norm2(a - b) for i, a in enumerate(c.fixed) for b in c.fixed[i + 1:] if a != b)
    u = {"rho1": sqrt(rho1_2), "rho": sqrt(rho1_2) / 3, "local": Q(1)}[unit]
    z = set(z_set(c))
    rest = [r for r in c.robots if r not in z]
    d = sqrt(brute_mec_r2(rest)) if len(rest) > 1 else (Q(0) if rest else
                                                        (Q(0) if d_empty == "zero" else None))
    lr = l_r_set(c)
    p1 = p2 = False
    if sym and d is not None:
        near = [r for r in lr if sign(sqrt(norm2(r - fc)) - (d + 2 * u)) < 0]
        p1 = bool(near)
        p2 = not near and bool(lr)
    p3 = False
    for h in half_lines(c):
        got = recount_members(c, h, alpha, len(lines))
        if got is None:
            return None
        ds = sorted((norm2(c.robots[i] - fc) for i in got[0]), key=_key, reverse=True)
        if not ds:
            continue
        if dj2 == "D":
            d2 = d
        elif len(ds) >= 2:
            d2 = sqrt(ds[1])
        else:
            d2 = Q(0) if dj2 == "second-farthest-zero" else None
        if d2 is not None and sign(sqrt(ds[0]) - d2 - 2 * u) > 0:
            p3 = True
    return p1, p2, p3


def phase_checks(c: Any, rec: Callable[..., None]) -> None:
    """The phases P1-P3 on an FMULT ``c`` under every combination of the readings (module
    docstring)."""
    from ..algorithms.no_axis.symmetry_breaking import p1, p2, p3
    from .similarities import SIMILARITIES, transformed

    claim = "def-4.4.1.1-phases"
    if len(set(c.fixed)) < 2 or not c.robots:
        return
    if scene_with(c).cls != "FMULT":
        return
    rec(claim, "gap", True, f"{_dumps(c)}: P1-P3 need the unit of 2", positive=True)
    d_empty = "zero"
    for alpha in ALPHA_VALUES:
        for dj2 in _D_J2_VALUES:
            for unit in _UNIT_VALUES:
                tag = f"alpha={alpha}, D_j2={dj2}, unit={unit}"
                vals = {"no-axis.alpha": alpha, "no-axis.D_j2": dj2, "no-axis.unit": unit,
                        "no-axis.D-empty": d_empty}
                sc = scene_with(c, **vals)
                got = (p1(sc), p2(sc), p3(sc))
                want = recount_phases(c, alpha, dj2, unit, d_empty)
                if want is None:
                    rec(claim, "not recounted", True, "")
                    continue
                rec(claim, f"phases ({tag})", got == want,
                    f"{_dumps(c)}: {tag}: (P1, P2, P3) {got}, recount {want}",
                    positive=any(want))
                for g in SIMILARITIES:
                    ms = scene_with(transformed(c, g), **vals)
                    moved = (p1(ms), p2(ms), p3(ms))
                    if unit == "local":          # the literal unit: part of the gap
                        rec(claim, "local unit under similarities", True,
                            f"{_dumps(c)} under {g[0]}: {tag}: (P1, P2, P3) {moved}, "
                            f"unmoved {got}", positive=moved != got)
                        continue
                    rec(claim, f"frames ({tag})", moved == got,
                        f"{_dumps(c)} under {g[0]}: {tag}: (P1, P2, P3) {moved}, unmoved {got}",
                        positive=any(got))


# ------------------------------------------------------------------ Definition 4.4.5
def _in_closed_ccw(a: Point, b: Point, v: Point) -> bool:
    """``v`` in the closed wedge swept counter-clockwise from ``a`` to ``b`` (angle <= pi)."""
    if sign(cross(a, b)) == 0 and sign(dot(a, b)) < 0:          # a half-plane
        return sign(cross(a, v)) >= 0
    return sign(cross(a, v)) >= 0 and sign(cross(v, b)) >= 0 and not (
        sign(cross(a, v)) == 0 and sign(dot(a, v)) < 0)


def _area_cos(c: Any, b: Point, side: tuple[Point, Point], alpha: str,
              n: int) -> Any | None:
    """``cos`` of the angle of ``M_1`` from the boundary ``b`` into the adjacent wedge ``side``
    (given by its two boundaries), recounted (None: a cosine not constructible)."""
    from ..geometry.radii import constructible_k, cos_two_pi_over

    fc = c.centroid()
    offs = [f - fc for f in c.fixed if sign(norm2(f - fc)) != 0
            and not (sign(cross(b, f - fc)) == 0 and sign(dot(b, f - fc)) > 0)
            and _in_closed_ccw(side[0], side[1], f - fc)]
    if alpha == "half-line-gap":
        for p in range(1, _P_RECOUNT):
            if not constructible_k(2 * n * p):
                return None
            ct = cos_two_pi_over(2 * n * p)
            if not any(_within(b, v, ct) for v in offs):
                return ct
        return None
    if not offs:                                  # the side's other boundary
        far = side[1] if sign(cross(side[0], b)) == 0 and sign(dot(side[0], b)) > 0 else side[0]
        offs = [far]
    best = max((dot(b, v) / sqrt(norm2(b) * norm2(v)) for v in offs), key=_key)
    return sqrt((1 + best) / 2)


def recount_area(c: Any, ws: Any, i: int, alpha: str,
                 area_fc: str = "included") -> tuple[list[int], list[int]] | None:
    """(fixed points, robots) of ``Area(W_i)`` (Definition 4.4.5) recounted under
    ``no-axis.alpha=alpha``: the closed ``W_i``, and in each adjacent closed wedge the points at
    an angle from the shared boundary strictly below that of ``M_1`` / ``M_2``; a fixed point at
    ``F_c`` is counted in under ``no-axis.area-Fc=included`` ("including F_c", the text) and
    left out under ``excluded``."""
    from ..symmetry.notions import lines_of_symmetry_F, lines_with_fixed_points

    fc = c.centroid()
    n = len(lines_with_fixed_points(c)) or len(lines_of_symmetry_F(c))
    w, nxt, prv = ws[i], ws[(i + 1) % len(ws)], ws[(i - 1) % len(ws)]
    sides = []
    for b, side in ((w.end, (nxt.start, nxt.end)), (w.start, (prv.start, prv.end))):
        ct = _area_cos(c, b, side, alpha, n)
        if ct is None:
            return None
        sides.append((b, side, ct))

    def inside(q: Point) -> bool:
        v = q - fc
        if sign(norm2(v)) == 0 or _in_closed_ccw(w.start, w.end, v):
            return True
        return any(_in_closed_ccw(side[0], side[1], v)
                   and sign(dot(b, v) - sqrt(norm2(b) * norm2(v)) * ct) > 0
                   for b, side, ct in sides)

    return ([j for j, f in enumerate(c.fixed) if (area_fc == "included" if
                                                   sign(norm2(f - fc)) == 0 else inside(f))],
            [k for k, r in enumerate(c.robots) if inside(r)])


def area_checks(c: Any, rec: Callable[..., None]) -> None:
    """Definition 4.4.5 on an FMULT ``c`` under both readings of ``alpha``: ``Area(W_i)`` of
    every wedge of ``W2`` against :func:`recount_area`, and frame-independent (the memberships
    of the moved configuration's wedges, as a set, are the unmoved ones)."""
    from ..algorithms.no_axis.move_to_line import area_members, w2
    from .similarities import SIMILARITIES, transformed

    claim = "def-4.4.5"
    if len(set(c.fixed)) < 2:
        return
    if scene_with(c).cls != "FMULT":
        return
    ws0 = w2(scene_with(c))
    if not ws0:
        return
    rec(claim, "gap", True, f"{_dumps(c)}: Area(W_i) needs alpha", positive=True)
    split: dict[int, list[tuple]] = {}
    for alpha, area_fc in ((a, v) for a in ALPHA_VALUES for v in AREA_FC_VALUES):
        vals = {"no-axis.alpha": alpha, "no-axis.area-Fc": area_fc}
        tag = alpha if area_fc == "included" else f"{alpha}, area-Fc={area_fc}"
        sc = scene_with(c, **vals)
        ws = w2(sc)
        got_all = []
        for i in range(len(ws)):
            try:
                got = area_members(sc, ws, i)
            except ValueError as e:
                rec(claim, f"defined ({tag})", False, f"{_dumps(c)}: W_{i}: {e}")
                continue
            rec(claim, f"defined ({tag})", True, "")
            got_all.append((tuple(got[0]), tuple(got[1])))
            want = recount_area(c, ws, i, alpha, area_fc)
            if want is None:
                rec(claim, f"not recounted ({tag})", True, "")
                continue
            if area_fc == "included":              # the alpha split, under the text's F_c
                split.setdefault(i, []).append((tuple(want[0]), tuple(want[1])))
            inner = [k for k, r in enumerate(c.robots)
                     if _in_closed_ccw(ws[i].start, ws[i].end, r - c.centroid())]
            rec(claim, f"area ({tag})", (list(got[0]), list(got[1])) == want,
                f"{_dumps(c)}: W_{i}: Area (fixed, robots) {got}, recount {want}",
                positive=len(want[1]) > len(inner) or (
                    area_fc == "included" and any(sign(norm2(c.fixed[j] - c.centroid())) == 0
                                                  for j in want[0])))
        for g in SIMILARITIES:
            ms = scene_with(transformed(c, g), **vals)
            mws = w2(ms)
            moved = sorted((tuple(a), tuple(b)) for a, b in
                           (area_members(ms, mws, i) for i in range(len(mws))))
            rec(claim, f"frames ({tag})",
                moved == sorted(got_all),
                f"{_dumps(c)} under {g[0]}: Area memberships {moved}, unmoved "
                f"{sorted(got_all)}", positive=any(b for _, b in got_all))
    rec(claim, "readings differ", True, "",
        positive=any(len(set(v)) > 1 for v in split.values()))


# ------------------------------------------------------------------ Definition 4.4.7
REACHED_VALUES = ("any", "wedge")
"""The values of ``no-axis.reached-circle`` (which circle a surplus robot has not reached)."""
_ON_CIRCLE = ((Q(1), Q(0)), (Q(0), Q(1)), (Q(-3, 5), Q(-4, 5)))
"""Rational unit vectors: robots placed at ``f + rho u`` lie exactly on ``C(f, rho)``."""
_SURPLUS_MAX_M = 2
_SLICE_BOUNDS = 2
"""Robots next to the first this many wedge boundaries of ``W_2`` (in ``W_2``'s order)."""
"""Fixed sets of at most this many points get every count pattern; larger ones the patterns
with at most one robot per circle (the 3x3 patch has FMULT sets of 5 points)."""


def _fmult_sets(side: int, ms: tuple[int, ...]) -> list[tuple[Point, ...]]:
    """The FMULT fixed sets of the ``side x side`` patch with ``m`` in ``ms`` points, one per
    congruence class (the enumeration's leaves with one robot, robots dropped); those with a
    fixed point at ``F_c`` first."""
    from ..configuration import Configuration
    from ..enumerate import SQUARE, Spec, leaves
    from ..enumerate.convert import to_configuration
    from ..symmetry.notions import NoAxisClass, f_partition

    seen, out = set(), []
    for m in ms:
        sp = Spec(SQUARE, side, 1, m, "congruence")
        for x in leaves(sp):
            F = to_configuration(x, sp, 1).fixed
            key = tuple(sorted((f.x, f.y) for f in F))
            if key in seen:
                continue
            seen.add(key)
            if f_partition(Configuration((), F, 1)) == NoAxisClass.FMULT:
                out.append(F)
    centred = [F for F in out if Configuration((), F, 1).centroid() in F]
    return centred + [F for F in out if F not in centred]


def surplus_area_items(side: int = 3, ms: tuple[int, ...] = (2, 3, 4, 5),
                       full_m: int = _SURPLUS_MAX_M,
                       slices: int = _SLICE_BOUNDS) -> Iterator[Any]:
    """FMULT configurations for Definition 4.4.7, k = 1: on every FMULT fixed set of the
    ``side x side`` patch (one per congruence class; with a fixed point at ``F_c`` when ``m`` is
    odd and the set is centred), per fixed point 0, 1 or 2 robots on its circle
    ``C(f, rho)`` (``rho = rho_1 / 3``; at most 1 when ``m > full_m``), and either no further
    robot, or one robot on no circle at ``F_c + 5 b + b'/50`` next to one of the first
    ``slices`` wedge boundaries ``b`` of ``W_2`` (``b'`` the boundary turned by a right angle: inside one wedge,
    in the Area slice of its neighbour)."""
    from itertools import product

    from ..configuration import Configuration
    from ..models.spec import model_spec
    from ..symmetry.notions import wedges_w2

    for F in _fmult_sets(side, ms):
        rho = model_spec("no-axis").rho(F, 1)
        if rho is None:
            continue
        base = Configuration((), F, 1)
        fc = base.centroid()
        ws = wedges_w2(base) or ()
        bounds: list[Point] = []
        for w in ws:
            for b in (w.start, w.end):
                if not any(sign(cross(b, x)) == 0 and sign(dot(b, x)) > 0 for x in bounds):
                    bounds.append(b)
        extras: list[tuple[Point, ...]] = [()] + [
            (fc + b * 5 + Point(-b.y, b.x) * Q(1, 50),) for b in bounds[:slices]]
        top = 3 if len(F) <= full_m else 2
        for counts in product(range(top), repeat=len(F)):
            on = tuple(f + Point(ux, uy) * rho for f, n in zip(F, counts)
                       for ux, uy in _ON_CIRCLE[:n])
            for extra in extras:
                robots = on + extra
                if robots and len(set(robots)) == len(robots):
                    yield Configuration(robots, F, 1)


def recount_surplus_w2(c: Any, ws: Any, i: int, alpha: str, reached: str,
                       area_fc: str) -> bool | None:
    """Definition 4.4.7 recounted from the text: ``W_i`` contains a surplus robot iff (i) no
    fixed point of ``Area(W_i)`` (:func:`recount_area`) is unsaturated and (ii) one is
    oversaturated or a robot of ``Area(W_i)`` "has not reached any circle yet": lies on no
    circle ``C(f, rho)`` at all (``no-axis.reached-circle=any``) or on no circle of a fixed
    point of ``Area(W_i)`` (``wedge``); the circles' counts by
    :func:`kverify.proofs.crosscheck.recount_final`. None: the Area is not recountable."""
    from ..models.spec import model_spec
    from .crosscheck import on_circle, recount_final

    rho = model_spec("no-axis").rho(c.fixed, c.k)
    area = recount_area(c, ws, i, alpha, area_fc)
    if area is None or rho is None:
        return None
    fixed, robots = area
    status = recount_final(c.fixed, c.robots, c.k, rho)["status"]
    if any(status[j] == "unsaturated" for j in fixed):
        return False
    if any(status[j] == "oversaturated" for j in fixed):
        return True
    circles = [c.fixed[j] for j in fixed] if reached == "wedge" else list(c.fixed)
    return any(not any(on_circle(f, c.robots[r], rho * rho) for f in circles) for r in robots)


def surplus_area_checks(c: Any, rec: Callable[..., None]) -> None:
    """Definition 4.4.7 on an FMULT ``c``
    (:func:`kverify.algorithms.no_axis.move_to_line.surplus_w2`) for every wedge of ``W_2``
    under every combination of ``no-axis.alpha``, ``no-axis.reached-circle`` and
    ``no-axis.area-Fc``, against :func:`recount_surplus_w2`, and frame-independent (each
    similarity gives the wedges the same (Area fixed points, Area robots, verdict) triples, as
    a set). Every such configuration needs the undefined ``alpha`` of ``Area(W_i)`` (the gap of
    Definition 4.4.5)."""
    from ..algorithms.no_axis.move_to_line import area_members, surplus_w2, w2
    from .similarities import SIMILARITIES, transformed

    claim = "def-4.4.7"
    if len(set(c.fixed)) < 2 or not c.robots or scene_with(c).cls != "FMULT":
        return
    if not w2(scene_with(c)):
        return
    rec(claim, "gap", True, f"{_dumps(c)}: Area(W_i) needs alpha", positive=True)
    centre = any(sign(norm2(f - c.centroid())) == 0 for f in c.fixed)
    verdicts: dict[tuple[int, str], set[bool]] = {}
    for alpha in ALPHA_VALUES:
        for reached in REACHED_VALUES:
            for area_fc in AREA_FC_VALUES:
                vals = {"no-axis.alpha": alpha, "no-axis.reached-circle": reached,
                        "no-axis.area-Fc": area_fc}
                tag = f"alpha={alpha}, reached-circle={reached}, area-Fc={area_fc}"
                sc = scene_with(c, **vals)
                ws = w2(sc)
                rows = []
                for i in range(len(ws)):
                    try:
                        got = surplus_w2(sc, ws, i)
                    except ValueError as e:
                        rec(claim, f"defined ({tag})", False, f"{_dumps(c)}: W_{i}: {e}")
                        continue
                    fixed_in, robots_in = area_members(sc, ws, i)
                    rows.append((tuple(fixed_in), tuple(robots_in), got))
                    want = recount_surplus_w2(c, ws, i, alpha, reached, area_fc)
                    if want is None:
                        rec(claim, f"not recounted ({tag})", True, "")
                        continue
                    verdicts.setdefault((i, alpha), set()).add(want)
                    rec(claim, f"surplus ({tag})", got == want,
                        f"{_dumps(c)}: {tag}: W_{i}: surplus_w2 {got}, recount {want}",
                        positive=want)
                for g in SIMILARITIES:
                    ms = scene_with(transformed(c, g), **vals)
                    mws = w2(ms)
                    moved = sorted((*map(tuple, area_members(ms, mws, i)), surplus_w2(ms, mws, i))
                                   for i in range(len(mws)))
                    rec(claim, f"frames ({tag})", moved == sorted(rows),
                        f"{_dumps(c)} under {g[0]}: {tag}: (Area fixed, robots, surplus) "
                        f"{moved}, unmoved {sorted(rows)}", positive=any(v for *_, v in rows))
    rec(claim, "readings differ", True, "",
        positive=any(len(v) > 1 for v in verdicts.values()))
    rec(claim, "fixed point at F_c", True, "", positive=centre)


# ------------------------------------------------------------------ Definition 4.4.8
def _same_ray(a: Point, b: Point) -> bool:
    return sign(cross(a, b)) == 0 and sign(dot(a, b)) > 0


def _strictly_inside(w: Any, v: Point) -> bool:
    """``v`` (from ``F_c``) strictly inside the counter-clockwise wedge ``w`` of ``W_2``
    (boundaries and ``F_c`` excluded), recounted with cross products."""
    if sign(norm2(v)) == 0 or _same_ray(w.start, v) or _same_ray(w.end, v):
        return False
    return _in_closed_ccw(w.start, w.end, v)


def recount_destination_sides(c: Any, ws: Any, i: int) -> set[str] | None:
    """The boundaries of ``W_i`` whose ``M`` Section 4.4.2.2 selects, recounted: ``"end"``
    (``B_{i+1}``, ``M_1``) and/or ``"start"`` (``B_i``, ``M_2``). Case (b): the adjacent wedge
    across a boundary contains an unsaturated fixed point. Case (a): Definition 4.4.8, the
    boundaries with the fewest wedges between them and a wedge containing an unsaturated fixed
    point, walked wedge by wedge across shared boundaries (no index arithmetic). None: no
    radius."""
    from ..models.spec import model_spec
    from .crosscheck import recount_final

    rho = model_spec("no-axis").rho(c.fixed, c.k)
    if rho is None:
        return None
    fc = c.centroid()
    status = recount_final(c.fixed, c.robots, c.k, rho)["status"]

    def unsat(w: Any) -> bool:
        return any(status[j] == "unsaturated" and _strictly_inside(w, f - fc)
                   for j, f in enumerate(c.fixed))

    def across(w: Any, b: Point) -> tuple[Any, Point]:
        """(the other wedge with boundary ``b``, its other boundary)."""
        other = next(x for x in ws if x is not w and (_same_ray(x.start, b) or _same_ray(x.end, b)))
        return other, (other.end if _same_ray(other.start, b) else other.start)

    w = ws[i]
    sides = {"end": w.end, "start": w.start}
    near = {name for name, b in sides.items() if unsat(across(w, b)[0])}
    if near:
        return near
    between: dict[str, int] = {}
    for name, b in sides.items():
        cur, nb = across(w, b)
        n = 0
        while cur is not w and not unsat(cur):
            n += 1
            cur, nb = across(cur, nb)
        if cur is not w:
            between[name] = n
    if not between:
        return set()
    best = min(between.values())
    return {name for name, n in between.items() if n == best}


def _case_a(c: Any, ws: Any, i: int) -> bool:
    """Neither adjacent wedge of ``W_i`` contains an unsaturated fixed point (Section 4.4.2.2
    case (a), where Definition 4.4.8 decides)."""
    sides = recount_destination_sides(c, ws, i)
    if not sides:
        return False
    w = ws[i]
    nbrs = [x for x in ws if x is not w and any(_same_ray(b, e) for b in (w.start, w.end)
                                                for e in (x.start, x.end))]
    from ..models.spec import model_spec
    from .crosscheck import recount_final

    rho = model_spec("no-axis").rho(c.fixed, c.k)
    status = recount_final(c.fixed, c.robots, c.k, rho)["status"]
    fc = c.centroid()
    return not any(status[j] == "unsaturated" and _strictly_inside(x, f - fc)
                   for x in nbrs for j, f in enumerate(c.fixed))


def destination_checks(c: Any, rec: Callable[..., None]) -> None:
    """Definition 4.4.8 with Section 4.4.2.2's cases (a) and (b) on an FMULT ``c``: for every
    wedge of ``W_2`` that contains a surplus robot (Definition 4.4.7, default readings), the
    sides whose ``M`` :func:`kverify.algorithms.no_axis.move_to_line.destination_lines`
    selects against :func:`recount_destination_sides`, under both readings of ``alpha``
    (``M_1``, ``M_2`` move, the side does not); frame-independent: under each similarity the
    chosen boundaries are the images (as a set over the wedges)."""
    from ..algorithms.no_axis.move_to_line import destination_lines, m_lines, surplus_w2, w2
    from .similarities import SIMILARITIES, transformed

    claim = "def-4.4.8"
    if len(set(c.fixed)) < 2 or not c.robots or scene_with(c).cls != "FMULT":
        return
    for alpha in ALPHA_VALUES:
        sc = scene_with(c, **{"no-axis.alpha": alpha})
        ws = w2(sc)
        chosen: list[Point] = []
        for i in range(len(ws)):
            if not surplus_w2(sc, ws, i):
                continue
            (ma, _), (mb, _) = m_lines(sc, ws, i)
            lines = destination_lines(sc, ws, i, False)
            got = {name for name, d in (("end", ma), ("start", mb))
                   if any(_same_ray(d, x) for x in lines)}
            want = recount_destination_sides(c, ws, i)
            if want is None:
                rec(claim, f"not recounted ({alpha})", True, "")
                continue
            rec(claim, f"sides ({alpha})", got == want and len(lines) == len(got),
                f"{_dumps(c)}: {alpha}: W_{i}: destination lines on {sorted(got)} "
                f"({len(lines)} lines), recount {sorted(want)}", positive=bool(want))
            rec(claim, "case (a): Definition 4.4.8 decides", True, "",
                positive=bool(want) and _case_a(c, ws, i))
            rec(claim, "two destination lines", True, "", positive=len(want) == 2)
            chosen.extend((ws[i].end if n == "end" else ws[i].start) for n in sorted(got))
        if alpha != ALPHA_VALUES[0]:
            continue
        for g in SIMILARITIES:
            ms = scene_with(transformed(c, g), **{"no-axis.alpha": alpha})
            mws = w2(ms)
            moved: list[Point] = []
            for i in range(len(mws)):
                if not surplus_w2(ms, mws, i):
                    continue
                (ma, _), (mb, _) = m_lines(ms, mws, i)
                lines = destination_lines(ms, mws, i, False)
                moved.extend(b for b, d in ((mws[i].end, ma), (mws[i].start, mb))
                             if any(_same_ray(d, x) for x in lines))
            img = [_image(g, b) for b in chosen]
            ok = len(img) == len(moved) and all(
                sum(_same_ray(a, b) for b in moved) == sum(_same_ray(a, b) for b in img)
                for a in img + moved)
            rec(claim, "frames", ok, f"{_dumps(c)} under {g[0]}: chosen boundaries {moved}, "
                f"images {img}", positive=bool(chosen))


# ------------------------------------------------------------------ Definition 4.4.14
G_KEY_VALUES = ("line", "distance-to-x")
"""The values of ``no-axis.g-key`` (``g_i`` of Definition 4.4.14 where the ray misses ``L``)."""


def _foot2(fc: Point, r: Point, d: Point) -> Any:
    """``d(r, x)^2``, ``x`` the point of the half-line ``F_c + s d`` (``s >= 0``) nearest to
    ``r``, recounted."""
    s = dot(r - fc, d)
    if sign(s) <= 0:
        return norm2(r - fc)
    return norm2(r - fc) - s * s / norm2(d)


def recount_g2(fc: Point, r: Point, move: Point, d: Point, g_key: str) -> tuple[Any, bool]:
    """``(g_i^2, p_1 exists)`` for a candidate at ``r`` moving by ``move`` towards the
    half-line ``L = F_c + s d``: ``p_1 = Ray(r, r + move) ∩ L`` solved from ``r + t move = F_c +
    u d`` with ``t, u >= 0``; where it does not exist, the point where the two lines meet
    (``no-axis.g-key=line``; ``d(r, x)`` when parallel) or ``d(r, x)`` (``distance-to-x``)."""
    den = move.x * d.y - move.y * d.x
    if sign(den) == 0:
        return _foot2(fc, r, d), False
    w = fc - r
    t = (w.x * d.y - w.y * d.x) / den
    u = (w.x * move.y - w.y * move.x) / den
    hit = sign(t) >= 0 and sign(u) >= 0
    if hit or g_key == "line":
        return norm2(move) * t * t, hit
    return _foot2(fc, r, d), False


def recount_pool(c: Any, ws: Any, i: int, alpha: str, reached: str, area_fc: str) -> list[int] | None:
    """The surplus robots of ``Area(W_i)`` recounted (the pool MovetoLine picks its candidate
    from, and ``N_1`` of ``V_i``): robots of :func:`recount_area` on no circle, or on an
    oversaturated circle, or (``no-axis.reached-circle=wedge``) on no circle of a fixed point of
    ``Area(W_i)``."""
    from ..models.spec import model_spec
    from .crosscheck import on_circle, recount_final

    rho = model_spec("no-axis").rho(c.fixed, c.k)
    area = recount_area(c, ws, i, alpha, area_fc)
    if area is None or rho is None:
        return None
    fixed, robots = area
    status = recount_final(c.fixed, c.robots, c.k, rho)["status"]
    out = []
    for k in robots:
        on = [j for j, f in enumerate(c.fixed) if on_circle(f, c.robots[k], rho * rho)]
        if not on or any(status[j] == "oversaturated" for j in on) or (
                reached == "wedge" and not set(on) & set(fixed)):
            out.append(k)
    return out


def progress_checks(c: Any, rec: Callable[..., None]) -> None:
    """Definition 4.4.14 on an FMULT ``c`` in P5 (Algorithm 4.1 line 22): for every wedge of
    ``W_2`` that contains a surplus robot, ``V_i = (N_1, g_i)`` as the algorithm ranks the
    wedges (:func:`kverify.algorithms.no_axis.algorithm_no_axis.movetoline_progress_key`)
    against a recount: ``N_1`` the recounted pool (:func:`recount_pool`), the candidates of each
    destination line (closest to the half-line, ties farthest from ``F_c``), of two candidates
    the one closest to its line, ties by minimum view, then (the text's "arbitrarily") the
    smallest ``g_i``; ``g_i`` from the candidate's planned moves (the smallest over the
    adversary's choices) by :func:`recount_g2`; under every combination of ``no-axis.g-key``,
    ``no-axis.reached-circle``, ``no-axis.area-Fc`` and ``no-axis.alpha``. A move whose ray
    misses ``L`` (``p_1`` undefined) is a case of the gap."""
    from ..algorithms.no_axis.algorithm_no_axis import movetoline_progress_key, phase
    from ..algorithms.no_axis.common import Scene
    from ..algorithms.no_axis.move_to_line import destination_lines, move_to_line, surplus_w2, w2
    from ..numbers.order import ExactKey
    from ..symmetry.views import view

    claim = "def-4.4.14"
    if len(set(c.fixed)) < 2 or not c.robots or scene_with(c).cls != "FMULT":
        return
    fc = c.centroid()
    missed = False
    keys: dict[tuple, set] = {}
    for alpha in ALPHA_VALUES:
        for reached in REACHED_VALUES:
            for area_fc in AREA_FC_VALUES:
                for g_key in G_KEY_VALUES:
                    vals = {"no-axis.alpha": alpha, "no-axis.reached-circle": reached,
                            "no-axis.area-Fc": area_fc, "no-axis.g-key": g_key}
                    tag = (f"alpha={alpha}, reached-circle={reached}, area-Fc={area_fc}, "
                           f"g-key={g_key}")
                    sc = scene_with(c, **vals)
                    if phase(sc) != "P5":
                        continue
                    ws = w2(sc)
                    for i in range(len(ws)):
                        if not surplus_w2(sc, ws, i):
                            continue
                        pool = recount_pool(c, ws, i, alpha, reached, area_fc)
                        if pool is None:
                            rec(claim, f"not recounted ({tag})", True, "")
                            continue
                        best: tuple | None = None
                        for d in destination_lines(sc, ws, i, False):
                            if not pool:
                                break
                            dist = {k: _foot2(fc, c.robots[k], d) for k in pool}
                            lo = min(pool, key=lambda k: ExactKey(dist[k]))
                            near = [k for k in pool if sign(dist[k] - dist[lo]) == 0]
                            far = max(near, key=lambda k: ExactKey(norm2(c.robots[k] - fc)))
                            cands = [k for k in near if sign(norm2(c.robots[k] - fc)
                                                             - norm2(c.robots[far] - fc)) == 0]
                            for k in cands:
                                plan = move_to_line(Scene(c, k, sc.readings), ws, i, False)
                                gs = []
                                for ch in plan.choices:
                                    if ch.is_stay():
                                        continue
                                    g2, hit = recount_g2(fc, c.robots[k], ch.dest, d, g_key)
                                    missed = missed or not hit
                                    gs.append(g2)
                                g = (min(gs, key=ExactKey) if gs else
                                     _foot2(fc, c.robots[k], d))
                                vw = view(c, k) if sign(norm2(c.robots[k] - fc)) else ()
                                key = (ExactKey(dist[k]), vw, ExactKey(g))
                                if best is None or key < best:
                                    best = key
                        want = (len(pool), None if best is None else best[2].v)
                        n1, gk = movetoline_progress_key(sc, ws, i)
                        got = (n1, gk.x)
                        ok = got[0] == want[0] and ((got[1] is None) == (want[1] is None)) and (
                            got[1] is None or sign(got[1] - want[1]) == 0)
                        keys.setdefault((i, alpha, reached, area_fc), set()).add(
                            None if want[1] is None else str(want[1]))
                        rec(claim, f"V_i ({tag})", ok,
                            f"{_dumps(c)}: {tag}: W_{i}: V_i (N_1, g^2) {got}, recount {want}",
                            positive=want[0] > 1 or want[1] is not None)
    if keys:
        rec(claim, "gap", True, f"{_dumps(c)}: a planned move whose ray misses L (p_1 undefined)",
            positive=missed)
        rec(claim, "readings differ", True, "",
            positive=any(len(v) > 1 for v in keys.values()))


# ------------------------------------------------------------------ the proposals' checks
def _patch4() -> Iterator[Any]:
    """The configurations of the 4x4 patch with ``n <= 2`` robots and ``2 <= m <= 4`` fixed
    points (k = 1)."""
    from .exhaustive import grid_configurations

    return (c for c in grid_configurations(4, 2, 4, 1) if len(c.fixed) >= 2)


def _with_k(ks: tuple[int, ...]) -> Callable[[], Iterator[Any]]:
    """The (configuration, k) items of the 4x4 patch for each k of ``ks``."""
    return lambda: ((c, k) for c in _patch4() for k in ks)


def _pivotsel_k13(R: Any, rec: Callable[..., None]) -> None:
    """PivotSelection's check on the robot set ``R`` of the 5x3 grid for k = 1 and k = 3."""
    for k in (1, 3):
        pivots.pivotsel_checks((R, k), rec, axis_x=Q(4))


def _grid53() -> Iterator[Any]:
    """The robot sets of the 5x3 grid of step 2 (the y-axis x = 4 through its middle column)."""
    return pivots.downward_items(cols=5, rows=3)


_PATCH4 = ("every congruence class on the 4x4 square patch with 1 <= n <= 2 robots and "
           "2 <= m <= 4 fixed points")
PROPOSAL_FAMILY = {
    "def-5.3.2-suitable-notation": suitable.PROPOSAL_TRIANGLES,
    "def-4.4.1": _PATCH4 + " (k = 1), each also under the 4 similarities",
    "def-4.4.1.1-phases": _PATCH4 + " (k = 1), each also under the 4 similarities",
    "def-4.4.5": _PATCH4 + " (k = 1), each also under the 4 similarities",
    "def-6.2.1": _PATCH4 + ", each with k in {1, 2, 3, 5}, its mirror image and a translation",
    "def-6.4.3-circleformation": (
        "every fixed set of 1 or 2 points of the 4x4 square patch scaled by 4, k in {1, 2, 3}, "
        "each circle holding 0, 1 or k robots on the first vertices of P_i, plus a free robot "
        "at y(f_l) - (rho + 1) or just below it; every reading of fat.A_i and fat.a_j"),
    "def-6.2-model": _PATCH4 + " as placed (disks of radius 1 on a grid of step 1), k in {1, 2}, "
                              "each under the mirror and a translation",
    "def-6.4.2-pivotsel": (
        "every set of 1 to 4 robots on the 5x3 grid of step 2 with F = {(4, 9)} on the y-axis "
        "x = 4, k in {1, 3}: PivotSelection before the pivot is placed, every reading of "
        "fat.escape and fat.intersects"),
    "def-6.4.1-downward": (
        "every set of 1 to 4 robots on the 5x3 grid of step 2 with the y-axis x = 4 through the "
        "middle column, k = 1: every robot as R_j, no pivot or each other robot as the pivot, "
        "every reading of fat.step and fat.intersects")}
PROPOSAL_FAMILY["def-6.4.4-algo"] = dispatch.PROPOSAL_DISPATCH
PROPOSAL_FAMILY["def-4.4.7"] = (
    "every FMULT fixed set of 3 points of the 4x4 square patch (one per congruence class), k = 1, "
    "0 or 1 robot on each circle C(f, rho), with or without one robot next to the first wedge "
    "boundary; every combination of no-axis.alpha, no-axis.reached-circle and no-axis.area-Fc, "
    "each also under the 4 similarities")
PROPOSAL_FAMILY["def-4.4.14"] = PROPOSAL_FAMILY["def-4.4.7"].replace(
    "no-axis.reached-circle and no-axis.area-Fc, each also under the 4 similarities",
    "no-axis.reached-circle, no-axis.area-Fc and no-axis.g-key, in P5")
"""claim -> the family its proposal's check runs on (beyond the claim's own grid)."""
_PROPOSALS: dict[str, tuple[Callable[..., None], Callable[[], Iterator[Any]]]] = {
    "def-4.4.1": (region_checks, _patch4),
    "def-4.4.1.1-phases": (phase_checks, _patch4),
    "def-4.4.5": (area_checks, _patch4),
    "def-6.2.1": (pivots.pivot_checks, _with_k((1, 2, 3, 5))),
    "def-6.2-model": (pivots.model_checks, _with_k((1, 2))),
    "def-6.4.3-circleformation": (pivots.notation_checks,
                                  lambda: pivots.notation_items(side=4, max_m=2, ks=(1, 2, 3))),
    "def-6.4.1-downward": (lambda R, rec: pivots.downward_checks(R, rec, axis=Q(4)), _grid53),
    "def-6.4.2-pivotsel": (_pivotsel_k13, _grid53),
    "def-5.3.2-suitable-notation": (suitable.chain_checks, suitable.triangle_items)}
_PROPOSALS["def-4.4.7"] = (surplus_area_checks, lambda: _surplus_4x4())
_PROPOSALS["def-6.4.4-algo"] = (dispatch.dispatch_checks,
                                lambda: dispatch.dispatch_items(4, 2, 4, 2))
_PROPOSALS["def-4.4.14"] = (progress_checks, lambda: _surplus_4x4())
"""claim -> (the check its proposal runs, the items of :data:`PROPOSAL_FAMILY`)."""


def _surplus_4x4() -> Iterator[Any]:
    """The items of ``PROPOSAL_FAMILY["def-4.4.7"]``."""
    return surplus_area_items(4, (3,), full_m=0, slices=1)


def proposal_evidence(claim: str, time_limit: float = 900.0,
                      max_items: int | None = None) -> dict:
    """The check of the correction proposed for ``claim`` (``proofs/corrections.toml``): the
    definition under every reading kverify proposes is well defined, agrees with the recount
    and is frame-independent, on a family beyond the claim's own grid
    (:data:`PROPOSAL_FAMILY`). ``pass`` when no comparison disagrees on the whole family,
    ``fail`` on a disagreement, ``incomplete`` when the CPU-time limit or ``max_items`` stops
    the scan first."""
    fn, items = _PROPOSALS[claim]
    return proposal_summary(run_scan(items(), fn, time_limit, max_items),
                            PROPOSAL_FAMILY[claim])
