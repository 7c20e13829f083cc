"""Definition 4.4.10 (progress in a wedge during MovetoLine) against a recount (issue 13,
eleventh session).

Definition 4.4.10 (seed line 1474, Section 4.4.2.6 line 1462): for a wedge ``V_k`` with a surplus
robot, ``g_i(t) = d(r_i(t), p_1(t))`` with ``p_1(t)`` the point where ``Ray(r_i(t), q_i(t))``
meets the destination line ``L`` (``q_i`` the candidate's destination computed at ``t``),
``N_1(t)`` the number of surplus robots in ``V_k`` and ``V_k(t) = (N_1(t), g_i(t))``, compared
lexicographically. kverify computes these in the checker's MovetoLine measures
(:func:`kverify.check.no_axis_properties.g_of`, the algorithm's
:func:`kverify.algorithms.no_axis.move_to_line.n1_count`); this module compares them with a
recount on every configuration of a family in which Algorithm 4.1 runs MovetoLine (``phase``
``P4`` or ``P5``):

* ``g_i^2`` of every destination the candidate computes for each of its destination lines
  (``line_destinations``), under both values of ``no-axis.g-miss``, against ``p_1`` solved from
  ``r + t (q - r) = F_c + u d`` with ``t, u >= 0`` (:func:`kverify.proofs.crosscheck_regions.
  recount_g2`); where the ray misses ``L`` the definition leaves ``g_i`` undefined: a case of the
  gap (``distance-to-x`` must give ``d(r_i, x)^2``, ``not-judged`` nothing);
* ``N_1`` under both values of ``no-axis.N1-count``: the robots of the wedge on no circle or on an
  oversaturated circle (``surplus-robots``), or on no circle plus, per oversaturated circle that
  carries a robot of the wedge, its robots beyond ``k`` (``excess``), recounted from the circles'
  counts (:func:`kverify.proofs.crosscheck.recount_final`);

The lexicographic comparison of ``V_k`` itself is the measure ``V_k decreases`` of Lemma 4.4.12
(its planted violation: ``no-axis-movetoline-retreats``), not compared here.

Layer: proofs (imports check and algorithms).
"""

from __future__ import annotations

from typing import Any, Callable, Iterator

from ..numbers import Q as Q_
from ..numbers import sign

__all__ = ["progress_items", "mtl_progress_checks", "BOUND", "PROPERTY", "GAP_TEXT",
           "wedge_items", "two_target_items", "recount_wedge_keys", "wedge_progress_checks",
           "p10_items", "recount_p10", "P10_SETS",
           "BOUND_415", "PROPERTY_415", "phase_checks_4421", "phase_items_4421", "BOUND_4421",
           "PROPERTY_4421", "GAP_TEXT_4421",
           "proposal_items", "proposal_evidence", "PROPOSAL_BOUND"]

G_MISS_VALUES = ("distance-to-x", "not-judged")
N1_VALUES = ("surplus-robots", "excess")

BOUND = (
    "every FMULT fixed set of 2 to 5 points of the 3x3 square patch (37 sets, one per congruence "
    "class), k = 1, per fixed point 0, 1 or 2 robots on C(f, rho) (0 or 1 when m > 2), with no "
    "further robot or one robot on no circle next to one of the first two wedge boundaries of "
    "W_2 (the items of Definition 4.4.7), and the 980 classes of the placement space "
    "fchir3x3-rho (n = m = 4, k = 1; kverify.proofs.chapter4.fchir_rho_classes); those in P4 or "
    "P5 (Algorithm 4.1 runs MovetoLine), every wedge with a surplus robot, each candidate and "
    "destination line, both values of no-axis.g-miss and of no-axis.N1-count")
PROPERTY = (
    "Definition 4.4.10: g_i = d(r_i, p_1) (p_1 = Ray(r_i, q_i) ∩ L) of every destination the "
    "candidate computes and N_1 (the surplus robots of the wedge) of V_k = (N_1, g_i), against "
    "a recount")
GAP_TEXT = {
    "def-4.4.10": {
        "passage": "seed line 1462 (Section 4.4.2.6): 'Suppose p_1(t) denotes the point at which "
                   "Ray(r_i(t), q_i(t)) intersects L. Define g_i(t) = d(r_i(t), p_1(t))', used by "
                   "Definition 4.4.10 (line 1474)",
        "missing": "g_i where the ray of the candidate's move misses the destination half-line L "
                   "(reading no-axis.g-miss: distance-to-x, kverify's default, or not-judged)",
        "phrase": "configurations in P4 / P5 with a candidate move whose ray misses the "
                  "destination half-line L, where p_1 and g_i are undefined (reading "
                  "no-axis.g-miss)"}}


def progress_items() -> Iterator[Any]:
    """The family of :data:`BOUND`: the items of Definition 4.4.7's cross-check, then the
    classes of ``fchir3x3-rho`` (n = 4, k = 1)."""
    from .chapter4 import fchir_rho_classes
    from .crosscheck_regions import surplus_area_items

    yield from surplus_area_items()
    for _name, c in fchir_rho_classes(4, 1):
        yield c


def _recount_n1(c: Any, members: list[int], value: str, rho: Any) -> int:
    from .crosscheck import on_circle, recount_final

    status = recount_final(c.fixed, c.robots, c.k, rho)["status"]
    on = {i: [j for j, f in enumerate(c.fixed) if on_circle(f, c.robots[i], rho * rho)]
          for i in members}
    if value == "surplus-robots":
        return sum(1 for i in members if not on[i]
                   or any(status[j] == "oversaturated" for j in on[i]))
    free = sum(1 for i in members if not on[i])
    over = sorted({j for i in members for j in on[i] if status[j] == "oversaturated"})
    extra = 0
    for j in over:
        n = sum(1 for r in c.robots if on_circle(c.fixed[j], r, rho * rho))
        extra += max(0, n - c.k)
    return free + extra


def mtl_progress_checks(c: Any, rec: Callable[..., None]) -> None:
    """Definition 4.4.10 on ``c`` (see the module docstring); ``rec(claim, reading, ok, what,
    positive)`` as :func:`kverify.proofs.scanloop.run_scan` gives it."""
    import kverify.algorithms.no_axis.move_to_line as mtl
    import kverify.check.no_axis_properties as nap
    from ..algorithms.no_axis.algorithm_no_axis import phase
    from ..algorithms.no_axis.common import Scene
    from ..models.spec import model_spec
    from ..readings import Readings
    from .crosscheck_regions import recount_g2

    claim = "def-4.4.10"
    if len(set(c.robots)) < len(c.robots) or len(set(c.fixed)) < 2:
        return
    sc = Scene(c, 0, Readings())
    ph = phase(sc)
    if ph not in ("P4", "P5"):
        return
    rho = model_spec("no-axis").rho(c.fixed, c.k)
    if rho is None:
        return
    chir = ph == "P4"
    ws = mtl.w1(sc) if chir else mtl.w2(sc)
    fc = sc.fc
    tag = f"{[list(p.strs()) for p in c.robots]} F {[list(f.strs()) for f in c.fixed]} ({ph})"
    missed = False
    for i, w in enumerate(ws):
        if not (mtl.surplus_w1(sc, w) if chir else mtl.surplus_w2(sc, ws, i)):
            continue
        own, members = mtl.v_members(sc, w) if chir else mtl.area_members(sc, ws, i)
        n1 = {}
        for value in N1_VALUES:
            got = mtl.n1_count(sc, members, value)
            want = _recount_n1(c, list(members), value, rho)
            n1[value] = got
            rec(claim, f"N_1 ({value})", got == want,
                f"{tag}: wedge {i}: N_1 {got}, recount {want}", positive=want > 1)
        pool = mtl.surplus_robots(sc, members, own)
        try:
            lines = mtl.destination_lines(sc, ws, i, chir)
        except ValueError:
            continue
        for d in lines:
            for k in mtl.candidates(sc, pool, d):
                r = c.robots[k]
                for z in nap.line_destinations(sc, k, d):
                    g2, hit = recount_g2(fc, r, z - r, d, "distance-to-x")
                    missed = missed or not hit
                    for miss in G_MISS_VALUES:
                        g_got = nap.g_of(sc, r, z, d, miss)
                        g_want = g2 if hit or miss == "distance-to-x" else None
                        ok = (g_got is None) == (g_want is None) and (
                            g_got is None or sign(g_got - g_want) == 0)
                        rec(claim, f"g_i ({miss})", ok,
                            f"{tag}: wedge {i}: r{k} towards {list(z.strs())}: g_i^2 {g_got}, "
                            f"recount {g_want}", positive=bool(g_want is not None and sign(g_want)))
    rec(claim, "gap", True, f"{tag}: a candidate move whose ray misses L (p_1 undefined)",
        positive=missed)


PROPOSAL_BOUND = (
    "every FMULT fixed set of 3 points of the 4x4 square patch (one per congruence class), k = 1, "
    "0 or 1 robot on each circle C(f, rho), with or without one robot next to the first wedge "
    "boundary (the proposal family of Definition 4.4.7), and the classes of fchir3x3-rho with "
    "n = 3 and n = 5 robots; those in P4 or P5, both values of no-axis.g-miss and of no-axis.N1-count")


def proposal_items() -> Iterator[Any]:
    """The family of :data:`PROPOSAL_BOUND` (beyond the claim's own, :func:`progress_items`)."""
    from .chapter4 import fchir_rho_classes
    from .crosscheck_regions import surplus_area_items

    yield from surplus_area_items(4, (3,), full_m=0, slices=1)
    for n in (3, 5):
        for _name, c in fchir_rho_classes(n, 1):
            yield c


def proposal_evidence(time_limit: float = 900.0, max_items: int | None = None) -> dict:
    """The check of the correction proposed for Definition 4.4.10 (``proofs/corrections.toml``,
    check ``def-4.4.10-readings``): under both readings of the undefined ``g_i``
    (``no-axis.g-miss``) and of ``N_1`` (``no-axis.N1-count``) the measure is well defined and
    agrees with the recount on :data:`PROPOSAL_BOUND`: ``pass`` when no comparison disagrees on
    the whole family, ``fail`` on a disagreement, ``incomplete`` when the CPU-time limit or
    ``max_items`` stops the scan first."""
    from .scanloop import proposal_summary, run_scan

    def note(stats: dict) -> str:
        gaps = stats.get("gap", {}).get("positive", 0)
        return (f"{gaps} configurations with a move whose ray misses L (each reading defines "
                "g_i there: the proposal's case)")
    return proposal_summary(run_scan(proposal_items(), mtl_progress_checks, time_limit,
                                     max_items), PROPOSAL_BOUND, note)


# ------------------------------------------------------------------ Definition 4.4.15
BOUND_415 = (
    "the 3069 configurations of p10_items (F = {(+-5, 0), (0, +-3), (+-2, +-2)}, "
    "{(+-4, 0), (0, +-2), (+-3, +-3)} and the same with a fixed point at F_c = (0, 0): both axes "
    "in L', fixed points on the wedge boundaries B_i; k = 1, 0 or 1 robot on each circle "
    "C(f, rho), with no further robot or one on no circle), the items of Definition 4.4.7's "
    "cross-check (every FMULT fixed set of 2 to 5 points of the 3x3 square patch, 37 sets, "
    "k = 1, 0-2 robots per circle, with or without a robot on no circle), every congruence class "
    "of the 3x3 square patch with n = m = 3, k = 1, and the 561 configurations of "
    "two_target_items (F = {(0, +-5), (+-1, +-3), (+-3, +-1)}, 1-4 robots of 11 points: "
    "half-plane wedges with two targets); those in P10 or P11 (Algorithm 4.1 lines 23-28): "
    "P10's wedges and their B_{i-1} u B_i recounted, in P10 every P10 wedge's key, in P11 "
    "every wedge of W_2 with an unsaturated fixed point")
PROPERTY_415 = (
    "Definition 4.4.15: the key (V(f), D_f, d(f, candidate)) by which Algorithm 4.1 ranks the "
    "wedges of W_2 in P11, against a recount: the target of TargetFPSelection in the wedge's "
    "frame, with two targets the one of the half-plane with more progress by Definition 3.4.1 "
    "(either one when the progress is the same), D_f recounted from the circle's robots; and in "
    "P10 (Algorithm 4.1 line 24) the wedges without an unsaturated fixed point inside and with "
    "one on B_{i-1} u B_i, each wedge's boundary fixed points, and each such wedge's key over "
    "R(t) and the fixed points of B_{i-1} u B_i (line 25), against a recount by an angular "
    "sweep")


def two_target_items() -> Iterator[Any]:
    """Configurations with wedges of two targets: ``F = {(0, +-5), (+-1, +-3), (+-3, +-1)}``
    (lines of symmetry x = 0 and y = 0 only; ``W_2`` the two half-planes of the line x = 0, which
    carries fixed points; each half-plane's fixed points symmetric about its bisector), k = 1,
    every set of 1 to 4 robots of 11 points (on circles C(f, rho) and off them)."""
    import itertools

    from ..configuration import Configuration
    from ..geometry import pt
    from ..numbers import Q

    F = (pt(0, 5), pt(0, -5)) + tuple(pt(sx * a, sy * b) for a, b in ((1, 3), (3, 1))
                                      for sx in (1, -1) for sy in (1, -1))
    r = Q(2, 3)                     # rho = rho_1 / 3: rho_1 = 2, from (1, 3) to (-1, 3)
    pts = (pt(1, 3) + pt(0, r), pt(3, 1) + pt(r, 0), pt(2, 5), pt(5, 2), pt(6, 6), pt(4, 7),
           pt(-1, -3) + pt(0, -r), pt(-5, -2), pt(-3, 1) + pt(-r, 0), pt(1, -3) + pt(0, -r),
           pt(8, 3))
    for n in (1, 2, 3, 4):
        for R in itertools.combinations(pts, n):
            yield Configuration(R, F, 1)


def wedge_items() -> Iterator[Any]:
    """The family of :data:`BOUND_415`."""
    from ..enumerate.instances import enumerated_instances
    from .crosscheck_regions import surplus_area_items

    yield from p10_items()
    yield from surplus_area_items()
    for _name, c in enumerated_instances("square", 3, 3, 3, 1, orient=False):
        yield c
    yield from two_target_items()


P10_SETS = (
    ((5, 0), (-5, 0), (0, 3), (0, -3), (2, 2), (-2, 2), (2, -2), (-2, -2)),
    ((4, 0), (-4, 0), (0, 2), (0, -2), (3, 3), (-3, 3), (3, -3), (-3, -3)),
    ((4, 0), (-4, 0), (0, 2), (0, -2), (3, 3), (-3, 3), (3, -3), (-3, -3), (0, 0)),
)
"""Fixed-point sets with fixed points on the wedge boundaries of ``W_2`` (P10): the symmetry
group of each is generated by the reflections in the two axes (both lines in ``L'``, through
the fixed points on them), and the orbit ``(+-c, +-c)`` lies on the bisectors ``B_i`` of the
four half-lines, i.e. on the wedges' boundaries (no square grid patch of the other items has
one: none of their 2012 items is in P10)."""

_P10_UNITS = ((Q_(3, 5), Q_(4, 5)), (Q_(-4, 5), Q_(3, 5)), (Q_(5, 13), Q_(12, 13)),
              (Q_(-12, 13), Q_(-5, 13)), (Q_(8, 17), Q_(15, 17)), (Q_(-15, 17), Q_(8, 17)),
              (Q_(-3, 5), Q_(-4, 5)), (Q_(7, 25), Q_(-24, 25)), (Q_(20, 29), Q_(21, 29)))
"""Rational unit vectors, one per fixed point (by index): a robot at ``f + rho u`` lies
exactly on ``C(f, rho)``, and different directions keep R(t) from mirroring F's symmetry."""


def p10_items() -> Iterator[Any]:
    """The configurations of :data:`P10_SETS`, k = 1: each fixed point with 0 or 1 robot on
    its circle (at ``f + rho u``, :data:`_P10_UNITS`), and no further robot or one robot on no
    circle at (10, 1) or (1, 10) (inside the wedges of the half-lines +x and +y)."""
    import itertools

    from ..configuration import Configuration
    from ..geometry import Point, pt
    from ..models.spec import model_spec

    for raw in P10_SETS:
        F = tuple(pt(*f) for f in raw)
        rho = model_spec("no-axis").rho(F, 1)
        if rho is None:
            continue
        for counts in itertools.product((0, 1), repeat=len(F)):
            on = tuple(f + Point(ux, uy) * rho
                       for f, n, (ux, uy) in zip(F, counts, _P10_UNITS) if n)
            for extra in ((), (pt(10, 1),), (pt(1, 10),)):
                robots = on + extra
                if robots:
                    yield Configuration(robots, F, 1)


def _closed_in(w: Any, p: Any) -> bool:
    """``p`` in the closed wedge (both boundary half-lines included), by the angular sweep of
    :func:`_in_v`; ``F_c`` excluded."""
    from ..geometry import cross, dot

    v = p - w.apex
    return _in_v(w, p) or (sign(cross(w.end, v)) == 0 and sign(dot(w.end, v)) > 0)


def recount_p10(c: Any, ws: Any, rho: Any) -> tuple[list[list[int]], list[int]]:
    """Per wedge of ``W_2`` its fixed points on ``B_{i-1} u B_i`` (a fixed point other than
    ``F_c`` in the closed wedge and in the closed wedge of another one: the boundaries are the
    half-lines two wedges share), and the indices of the wedges that make P10 hold (no
    unsaturated fixed point in the rest of the wedge, an unsaturated one on its boundary), the
    circles' counts recounted (:func:`kverify.proofs.crosscheck.recount_final`)."""
    from .crosscheck import recount_final

    status = recount_final(c.fixed, c.robots, c.k, rho)["status"]
    inside = [[j for j, f in enumerate(c.fixed) if _closed_in(w, f)] for w in ws]
    bounds = [[j for j in inside[i] if any(j in inside[o] for o in range(len(ws)) if o != i)]
              for i in range(len(ws))]
    p10 = [i for i in range(len(ws))
           if not any(status[j] == "unsaturated" for j in inside[i] if j not in bounds[i])
           and any(status[j] == "unsaturated" for j in bounds[i])]
    return bounds, p10


def recount_wedge_keys(sc: Any, fixed_idx: list[int], robot_idx: list[int], w: Any) -> list:
    """The keys Definition 4.4.15 allows for the wedge (one; two when the wedge has two targets
    with the same progress by Definition 3.4.1: the text's "arbitrarily"), each ``(V(f), D_f,
    d(f, r)^2)`` with ``D_f = k - (robots on C(f, rho))`` recounted and ``d`` to the target's
    candidate (CandidateRSelection of Chapter 3, in the target's half-plane when there is no
    x-direction)."""
    from ..algorithms.algorithm_one_axis import (agreement_one_axis, candidate_r_selection,
                                                 more_progress, target_fp_selection)
    from ..algorithms.no_axis.common import sub_view
    from ..geometry import norm2
    from ..symmetry.views import view
    from .crosscheck import on_circle

    v, fmap, rmap = sub_view(sc, fixed_idx, robot_idx, w.y_axis)
    if v is None:
        return []
    ag = agreement_one_axis(v)
    targets = target_fp_selection(v, ag)
    if len(targets) == 2:
        p = more_progress(v)
        if p != 0:
            targets = [t for t in targets if v.half(v.F[t]) == p] or targets
    keys = []
    for t in targets:
        j = fmap[t]
        f = sc.c.fixed[j]
        deficit = max(0, sc.c.k - sum(1 for r in sc.c.robots
                                      if on_circle(f, r, sc.rho * sc.rho)))
        pool = list(range(len(v.R)))
        if not ag.xdir:
            h = v.half(v.F[t])
            pool = [i for i in pool if h == 0 or v.half(v.R[i]) == h]
        cand = candidate_r_selection(v, t, pool, ag.xdir)
        d = norm2(sc.c.robots[rmap[cand[0]]] - f) if cand else None
        fv = view(sc.c, sc.c.n + j) if sign(norm2(f - sc.fc)) != 0 else ()
        keys.append((fv, deficit, d))
    return keys


def wedge_progress_checks(c: Any, rec: Callable[..., None]) -> None:
    """Definition 4.4.15 on ``c`` in P11: for every wedge of ``W_2`` with an unsaturated fixed
    point, the algorithm's key (:func:`kverify.algorithms.no_axis.algorithm_no_axis.
    wedge_progress_key`) is one the text allows (:func:`recount_wedge_keys`)."""
    import kverify.algorithms.no_axis.algorithm_no_axis as alg
    from ..algorithms.no_axis.common import Scene
    from ..algorithms.no_axis.move_to_line import fixed_in_w2, in_w2, w2
    from ..readings import Readings

    claim = "def-4.4.15"
    if len(set(c.robots)) < len(c.robots) or len(set(c.fixed)) < 2:
        return
    sc = Scene(c, 0, Readings())
    if sc.cls != "FMULT":
        return
    ph = alg.phase(sc)
    if ph not in ("P10", "P11"):
        return
    tag = f"{[list(p.strs()) for p in c.robots]} F {[list(f.strs()) for f in c.fixed]}"
    _p10_checks(sc, ph, tag, rec)
    if ph != "P11":
        return
    uns = set(sc.unsaturated())
    ws = w2(sc)
    for i, w in enumerate(ws):
        fixed = fixed_in_w2(sc, w)
        if not any(j in uns for j in fixed):
            continue
        robots = [r for r, p in enumerate(c.robots) if in_w2(w, p)]
        if not robots:      # never ranked: Algorithm 4.1 line 27 keeps the wedges with the
            continue        # most robots first (Chapter 3's view needs a robot)
        fv, deficit, dk = alg.wedge_progress_key(sc, fixed, robots, w)
        got = (fv, deficit, dk.x)
        allowed = recount_wedge_keys(sc, fixed, robots, w)
        ok = any(a[0] == got[0] and a[1] == got[1] and (a[2] is None) == (got[2] is None)
                 and (a[2] is None or sign(a[2] - got[2]) == 0) for a in allowed)
        same_view = any(a[0] == got[0] for a in allowed)
        rec(claim, "key (two targets, same progress)" if len(allowed) > 1 else "key", ok,
            f"{tag}: W_{i}: key (D, d^2) {got[1:]} (view "
            f"{'as recounted' if same_view else 'differs'}), allowed {[a[1:] for a in allowed]}",
            positive=deficit > 0)


def _p10_checks(sc: Any, ph: str, tag: str, rec: Callable[..., None]) -> None:
    """P10 on a configuration in P10 or P11 (so ¬(P1 v P2 v P3), ¬P9, ¬P5 hold): the wedges
    that make it hold and their boundary fixed points against :func:`recount_p10`; in P10, each
    such wedge's key over R(t) and the fixed points of ``B_{i-1} u B_i`` (Algorithm 4.1 lines
    24-25) against :func:`recount_wedge_keys` on the recounted boundary."""
    import kverify.algorithms.no_axis.algorithm_no_axis as alg
    from ..algorithms.no_axis.move_to_line import w2
    from ..models.spec import model_spec

    claim = "def-4.4.15"
    c = sc.c
    rho = model_spec("no-axis").rho(c.fixed, c.k)
    ws = w2(sc)
    bounds, want = recount_p10(c, ws, rho)
    got = alg.p10_wedges(sc)
    rec(claim, "P10 wedges", sorted(got) == want and (ph == "P10") == bool(want),
        f"{tag}: phase {ph}, P10 wedges {sorted(got)}, recount {want}", positive=bool(want))
    for i in sorted(set(got) | set(want)):
        b = sorted(alg.boundary_fixed(sc, ws[i]))
        rec(claim, "B_{i-1} u B_i", b == bounds[i],
            f"{tag}: W_{i}: boundary fixed points {b}, recount {bounds[i]}", positive=True)
    if ph != "P10":
        return
    robots = list(range(c.n))
    for i in want:
        fv, deficit, dk = alg.wedge_progress_key(sc, alg.boundary_fixed(sc, ws[i]), robots,
                                                 ws[i])
        got_k = (fv, deficit, dk.x)
        allowed = recount_wedge_keys(sc, bounds[i], robots, ws[i])
        ok = any(a[0] == got_k[0] and a[1] == got_k[1] and (a[2] is None) == (got_k[2] is None)
                 and (a[2] is None or sign(a[2] - got_k[2]) == 0) for a in allowed)
        rec(claim, "P10 key (two targets, same progress)" if len(allowed) > 1 else "P10 key",
            ok, f"{tag}: W_{i}: P10 key (D, d^2) {got_k[1:]}, allowed "
            f"{[a[1:] for a in allowed]}", positive=deficit > 0)


# ------------------------------------------------------------------ Section 4.4.2.1 / 4.4.2.2
BOUND_4421 = (
    "the items of Definition 4.4.7's cross-check (FMULT, 1229) and the 980 classes of "
    "fchir3x3-rho (FCHIR, n = m = 4, k = 1): P4 and P5 at t = 0, and for every wedge with a "
    "surplus robot its candidates (and, in P4, its destination line T_{i+1}); default readings")
PROPERTY_4421 = (
    "Sections 4.4.2.1-4.4.2.2: P4 (FCHIR and a wedge of W_1 with a surplus robot, Definition "
    "4.4.6 recounted by an angular sweep, a robot at F_c in every V_i u T_i) and P5 (FMULT and a wedge of W_2 with a surplus robot, "
    "Definition 4.4.7 recounted), the candidate (the surplus robot closest to the destination "
    "half-line, ties farthest from F_c) and P4's destination line T_{i+1}, against a recount")
GAP_TEXT_4421 = {
    "def-4.4.2.1-phases": {
        "passage": "seed line 1373 (Section 4.4.2.1): 'P_5: C(t) ∈ FMULT and ∃ W_i ∈ W_2 such that "
                   "W_i contains a surplus robot', with Definition 4.4.7 (lines 1361-1364) on "
                   "Area(W_i) of Definition 4.4.5, whose angle alpha is never defined (line 1354)",
        "missing": "the angle alpha of Area(W_i) (reading no-axis.alpha), as for Definitions "
                   "4.4.5 and 4.4.7",
        "phrase": "FMULT configurations on which P5 is evaluated, each needing the undefined "
                  "alpha of Area(W_i) (reading no-axis.alpha)"}}


def _in_v(w: Any, p: Any) -> bool:
    """``p`` in ``V_i u T_i`` recounted by an angular sweep from ``T_i`` (the wedge's start) in
    the wedge's sense, up to (not including) its end; ``F_c`` excluded."""
    from ..geometry import cross, dot, norm2

    u, e, v = w.start, w.end, p - w.apex
    if sign(norm2(v)) == 0:
        return False
    turn = -1 if w.clockwise else 1

    def half(a: Any) -> tuple[int, int]:
        cr = turn * sign(cross(u, a))
        if cr == 0:
            return (0, 0) if sign(dot(u, a)) > 0 else (1, 0)
        return (0, 1) if cr > 0 else (1, 1)

    hv, he = half(v), half(e)
    if hv == (0, 0):
        return True
    if hv != he:
        return hv < he
    return turn * sign(cross(v, e)) > 0


def phase_checks_4421(c: Any, rec: Callable[..., None]) -> None:
    """P4 / P5, the candidates and P4's destination line on ``c`` against a recount (see
    :data:`PROPERTY_4421`); every FMULT configuration on which P5 is evaluated is a case of the
    gap (Definition 4.4.7's undefined alpha)."""
    import kverify.algorithms.no_axis.move_to_line as mtl
    from ..algorithms.no_axis.common import Scene
    from ..geometry import cross, dot, norm2
    from ..models.spec import model_spec
    from ..readings import Readings
    from .crosscheck import on_circle, recount_final
    from .crosscheck_regions import recount_surplus_w2
    from ..check.no_axis_properties import recount_candidates

    claim = "def-4.4.2.1-phases"
    if len(set(c.robots)) < len(c.robots) or len(set(c.fixed)) < 2:
        return
    sc = Scene(c, 0, Readings())
    if sc.cls not in ("FCHIR", "FMULT"):
        return
    rho = model_spec("no-axis").rho(c.fixed, c.k)
    if rho is None:
        return
    tag = f"{[list(p.strs()) for p in c.robots]} F {[list(f.strs()) for f in c.fixed]}"
    status = recount_final(c.fixed, c.robots, c.k, rho)["status"]
    chir = sc.cls == "FCHIR"
    ws = mtl.w1(sc) if chir else mtl.w2(sc)
    surplus = []
    for i, w in enumerate(ws):
        if chir:
            fs = [j for j, f in enumerate(c.fixed) if _in_v(w, f)]
            st = [status[j] for j in fs]
            # a robot at F_c lies on the closed half-line T_i of every wedge (docs/
            # interpretations.md 4.2.3 and "4.4.2 MovetoLine"); a fixed point there is P7's
            want = "unsaturated" not in st and ("oversaturated" in st or any(
                (_in_v(w, r) or sign(norm2(r - sc.fc)) == 0)
                and not any(on_circle(f, r, rho * rho) for f in c.fixed) for r in c.robots))
        else:
            got_w = recount_surplus_w2(c, ws, i, "half-line-gap", "any", "included")
            if got_w is None:
                rec(claim, "not recounted", True, f"{tag}: W_{i}")
                continue
            want = got_w
        if want:
            surplus.append(i)
    got = mtl.p4(sc) if chir else mtl.p5(sc)
    ph = "P4" if chir else "P5"
    rec(claim, ph, got == bool(surplus), f"{tag}: {ph} {got}, recount {bool(surplus)}",
        positive=bool(surplus))
    if not chir:
        rec(claim, "gap", True, f"{tag}: P5 evaluated (alpha of Area(W_i))", positive=True)
    for i in surplus:
        w = ws[i]
        own, members = mtl.v_members(sc, w) if chir else mtl.area_members(sc, ws, i)
        pool = mtl.surplus_robots(sc, members, own)
        try:
            lines = mtl.destination_lines(sc, ws, i, chir)
        except ValueError:
            rec(claim, "destination line", not chir, f"{tag}: W_{i}: no destination line")
            continue
        if chir:
            ok = len(lines) == 1 and sign(cross(lines[0], w.end)) == 0 and \
                sign(dot(lines[0], w.end)) > 0
            rec(claim, "destination line T_{i+1}", ok, f"{tag}: V_{i}: lines {lines}, "
                f"T_(i+1) {w.end}", positive=True)
        for d in lines:
            a, b = mtl.candidates(sc, pool, d), recount_candidates(sc, list(pool), d)
            rec(claim, "candidate", sorted(a) == sorted(b),
                f"{tag}: W_{i}: candidates {a}, recount {b}", positive=len(pool) > 1)


def phase_items_4421() -> Iterator[Any]:
    """The family of :data:`BOUND_4421`."""
    from .chapter4 import fchir_rho_classes
    from .crosscheck_regions import surplus_area_items

    yield from surplus_area_items()
    for _name, c in fchir_rho_classes(4, 1):
        yield c
