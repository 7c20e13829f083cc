"""Implementation cross-checks of the definitions of Sections 3.2, 3.2.1, 3.6.2, 3.7.2 and 4.2.2.

A definition cannot be true or false; what can be checked is that kverify's implementation of
it agrees with a second, independent reading of the same text. Each check here recomputes the
defined notion from the thesis's wording by other means and compares, exhaustively on small
grids (bounds in the evidence):

* ``def-3.2-classes`` -- :func:`kverify.symmetry.one_axis_frame.one_axis_class` against the class
  derived from the automorphism groups of ``F`` and of ``R`` (is the reflection in the vertical
  line through ``F_c`` an element?) and direct counts of ``F_y`` / ``R_y``;
* ``def-3.2-symmetry`` -- :func:`~kverify.symmetry.one_axis_frame.is_symmetric_about_y` against the
  groups, and "equal rank (no x-agreement) iff mirror images" for every pair of robots;
* ``def-3.2-config`` -- :func:`~kverify.symmetry.one_axis_frame.balanced` against a count of the two
  open half-planes;
* ``prop-3.8.1-1`` -- Property 1 (:func:`kverify.algorithms.kepf.property_1`) and every robot's
  AlgokEPF plan against a recount and the text of algorithm A (:mod:`kverify.proofs.crosscheck_ch3`);
* ``def-4.2.5-final`` / ``def-5.2.2-final`` -- the goal tests of the no-axis and opaque models
  (:meth:`kverify.models.spec.ModelSpec.explain_goal`) against the same recount, with mutual
  visibility recounted for the opaque models (open segments, exact);
* ``def-5.2.1`` -- boundary and vertex robots (:mod:`kverify.algorithms.opaque_notions`) against
  the convex hull built by Andrew's monotone chain (:mod:`kverify.proofs.crosscheck_ch5`);
* ``def-3.7.1-m1`` -- ``m_1 = (m - |F_y|) / 2`` (:attr:`kverify.models.one_axis.OneAxisFacts.m1`)
  against a count of the fixed points in each open half-plane, wherever ``F`` is symmetric;
* ``def-3.2-rank`` -- the rank order (:func:`~kverify.symmetry.one_axis_frame.compare_rank`) is
  invariant under translations and positive scalings, under the flip ``x -> -x`` without
  x-agreement, and reversed among robots of equal ``y`` by the flip with x-agreement;
* ``def-3.2-saturation``, ``def-3.2.1-final``, ``def-3.6.2-surplus``, ``def-3.7.2-slack`` --
  :mod:`kverify.models.goal` against a direct recount on robots placed on and off the
  circles (rational points ``f + rho u`` with ``u`` a rational unit vector);
* ``def-4.2.2-classes`` -- :func:`kverify.symmetry.notions.f_partition` against the class read
  from :func:`kverify.symmetry.brute_force_group` (the reference implementation that tries
  every candidate isometry, not the cyclic-word engine).
* ``def-4.2.3-L`` / ``def-4.2.3`` -- ``L``, ``L'``, ``Z``, ``L_R``, ``D`` and the virtual robot
  positions of :mod:`kverify.symmetry.notions` against the brute-force group of ``F``, a
  direct half-line scan and a brute-force minimum enclosing circle (pairs and triples);
* ``def-5.3-U1`` / ``def-5.4-U2`` -- :func:`kverify.models.opaque.in_u1` / ``in_u2`` against
  the brute-force groups of F and of R u F (every k in 1..3, any n);
* ``def-6.2-classes`` / ``def-6.3-U4`` -- :func:`kverify.models.fat.fat_class` and
  :func:`~kverify.models.fat.in_u4` against the same groups and counts (k = 1 and 2);
* ``def-3.4.1`` / ``def-3.4.1-agreement`` / ``def-3.4.2-target`` / ``def-3.4.3-candidate`` --
  Definition 3.4.1, AgreementOneAxis, TargetFPSelection and CandidateRSelection (AlgorithmOneAxis, read from each robot's plan) against a reading written from the text,
  :mod:`kverify.proofs.crosscheck_ch3`;
* ``def-4.3.2`` -- the criterion of Theorem 4.3.1 (``kverify.models.no_axis.crit_4_3_1``) against
  the brute-force group of ``R u F``; Observations 1-3 of Section 4.4.1.4 get *partial* evidence
  (for n = km the criterion never holds when k is even, |F| is odd or L' is empty; solvability
  itself also needs Theorem 4.5.4).

Definitions 4.2.1 (views) and 4.2.4 (agreements) have their own readings in
:mod:`kverify.proofs.crosscheck_defs` (sweep order, equal views iff symmetric, frame independence).

Every comparison is exact (signs by :func:`kverify.numbers.sign`). The scans are time-boxed:
an unfinished scan is ``incomplete`` and never verifies.
"""

from __future__ import annotations

import random
import time
from typing import Any, Callable, Iterator, Sequence

from ..geometry import Point
from ..numbers import Q, sign
from .crosscheck_ch3 import KEPF_BOUND, SELECTION_BOUND
from .crosscheck_ch5 import HULL_BOUND

__all__ = ["independent_one_axis_class", "y_reflection_in", "recount_final", "f_class_brute",
           "on_circle", "brute_mec_r2",
           "independent_lines", "criterion_4_3_1_brute", "u2_brute", "PARTIAL",
           "scan", "crosscheck_evidence", "CROSSCHECKS"]

_GRID = (3, 4, 3)                     # s x s patch, n <= 4 robots, m <= 3 fixed points
_UNITS = ((1, 0), (0, 1), (-1, 0), (0, -1), (Q(3, 5), Q(4, 5)), (Q(-4, 5), Q(3, 5)),
          (Q(5, 13), Q(-12, 13)))
_RHOS = (Q(1, 3), Q(1, 2), Q(1))      # 1/2: circles of grid neighbours touch; 1: they overlap


# ---------------------------------------------------------------- independent readings
def _axis_x(F: Sequence[Point]) -> Any:
    s: Any = Q(0)
    for f in F:
        s = s + f.x
    return s / Q(len(F))


def y_reflection_in(points: Sequence[Point], x0: Any) -> bool:
    """Is the reflection in the vertical line ``x = x0`` an automorphism of ``points``?

    Read from :func:`kverify.symmetry.automorphism_group` (its reflections are exact
    isometries ``p -> (a x + b y + tx, c x + d y + ty)``); a set with at most one distinct
    position (infinite group) is symmetric iff that position is on the line.
    """
    from ..symmetry import automorphism_group

    pts = list(points)
    if not pts:
        return True
    g = automorphism_group(pts)
    if g.is_infinite():
        return sign(pts[0].x - x0) == 0
    return any(sign(r.a + 1) == 0 and sign(r.b) == 0 and sign(r.c) == 0 and sign(r.d - 1) == 0
               and sign(r.tx - x0 - x0) == 0 and sign(r.ty) == 0 for r in g.reflections)


def independent_one_axis_class(F: Sequence[Point], R: Sequence[Point]) -> str:
    """The class I1-I5 of Section 3.2 (seed lines 411-419) from the automorphism groups."""
    x0 = _axis_x(F)
    if not y_reflection_in(F, x0):
        return "I1"
    if not y_reflection_in(R, x0):
        return "I2"
    if any(sign(r.x - x0) == 0 for r in R):
        return "I3"
    return "I5" if any(sign(f.x - x0) == 0 for f in F) else "I4"


def f_class_brute(F: Sequence[Point]) -> str:
    """FASYM / FREFL / FCHIR / FMULT (Section 4.2.2, seed lines 1771-1774) from the brute-force
    group: no symmetry; one line; rotations but no line; several lines (one point: every line)."""
    from ..symmetry import brute_force_group

    g = brute_force_group(list(F))
    if g.is_infinite() or len(g.reflections) >= 2:
        return "FMULT"
    if len(g.reflections) == 1:
        return "FREFL"
    return "FCHIR" if len(g.rotations) > 1 else "FASYM"


def on_circle(f: Point, r: Point, rho2: Any) -> bool:
    """``r`` lies exactly on the circle of centre ``f`` and squared radius ``rho2``."""
    dx, dy = r.x - f.x, r.y - f.y
    return sign(dx * dx + dy * dy - rho2) == 0


def recount_final(F: Sequence[Point], R: Sequence[Point], k: int, rho: Any) -> dict:
    """The notions of Sections 3.2, 3.2.1, 3.6.2 and 3.7.2 recounted from their wording.

    Returns ``counts`` (robots on each circle, by index), ``status``, ``deficit``, and the
    booleans ``final``, ``surplus`` and ``slack`` (``p_1 = n // k``, docs/interpretations.md
    "3.7.2 p_2 = k").
    """
    rho2 = rho * rho
    disjoint = all(sign((f.x - g.x) ** 2 + (f.y - g.y) ** 2 - 4 * rho2) > 0
                   for i, f in enumerate(F) for g in F[i + 1:])
    on = [[i for i, r in enumerate(R) if on_circle(f, r, rho2)] for f in F]
    counts = [len(o) for o in on]
    distinct = [len({(R[i].x, R[i].y) for i in o}) == len(o) for o in on]
    exact_k = all(c == k and d for c, d in zip(counts, distinct))
    everyone = all(any(on_circle(f, r, rho2) for f in F) for r in R)
    status = ["unsaturated" if c < k else "saturated" if c == k else "oversaturated"
              for c in counts]
    return {"counts": counts, "status": status, "deficit": [max(0, k - c) for c in counts],
            "final": disjoint and everyone and exact_k, "surplus": disjoint and exact_k,
            "slack": disjoint and status.count("saturated") == len(R) // k}


def brute_mec_r2(pts: Sequence[Point]) -> Any:
    """Squared radius of the minimum enclosing circle by trying every pair (as a diameter) and
    every non-collinear triple (circumcircle) -- the brute-force reading of "minimum"."""
    from itertools import combinations

    from ..geometry import norm2

    ps = list(dict.fromkeys(pts))
    if len(ps) == 1:
        return Q(0)
    cands = []
    for a, b in combinations(ps, 2):
        cands.append((Point((a.x + b.x) / 2, (a.y + b.y) / 2), norm2(a - b) / 4))
    for a, b, c in combinations(ps, 3):
        d = 2 * (a.x * (b.y - c.y) + b.x * (c.y - a.y) + c.x * (a.y - b.y))
        if sign(d) == 0:
            continue
        ux = (norm2(a) * (b.y - c.y) + norm2(b) * (c.y - a.y) + norm2(c) * (a.y - b.y)) / d
        uy = (norm2(a) * (c.x - b.x) + norm2(b) * (a.x - c.x) + norm2(c) * (b.x - a.x)) / d
        o = Point(ux, uy)
        cands.append((o, norm2(a - o)))
    best = None
    for o, r2 in cands:
        if all(sign(norm2(p - o) - r2) <= 0 for p in ps):
            if best is None or sign(r2 - best) < 0:
                best = r2
    return best


def independent_lines(F: Sequence[Point], R: Sequence[Point]) -> dict:
    """Section 4.2.3 from the brute-force group of ``F``: the reflections of ``L``, those of
    ``L'`` (fixing some fixed point), ``Z`` (per half-line from ``F_c`` along a line of ``L``,
    the robots farthest from ``F_c``; closed half-lines), ``L_R`` and ``D^2`` (brute-force
    minimum enclosing circle of ``R \\ Z``), and the virtual positions (images of the robots in
    the lines of ``L'``). Needs ``m >= 2``."""
    from ..geometry import norm2
    from ..symmetry import brute_force_group

    g = brute_force_group(list(F))
    fc = Point(_axis_x(F), sum((f.y for f in F), Q(0)) / Q(len(F)))
    refl = list(g.reflections)
    refl_fixed = [h for h in refl if any(h.apply(f) == f for f in F)]
    z: set[int] = set()
    for h in refl:
        line = [i for i, r in enumerate(R) if h.apply(r) == r]      # robots on the line
        for side in (1, -1):
            # the two closed half-lines: split by the sign of the projection on a direction
            d = _line_direction(h, fc)
            on = [i for i in line if sign(side * ((R[i].x - fc.x) * d.x + (R[i].y - fc.y) * d.y))
                  >= 0]
            if on:
                top = max(norm2(R[i] - fc) for i in on)
                z.update(i for i in on if sign(norm2(R[i] - fc) - top) == 0)
    zs = sorted(z)
    far = max((norm2(R[i] - fc) for i in zs), default=None)
    lr = [i for i in zs if far is not None and sign(norm2(R[i] - fc) - far) == 0]
    rest = [r for i, r in enumerate(R) if i not in z]
    return {"L": refl, "L'": refl_fixed, "Z": zs, "L_R": lr,
            "D2": brute_mec_r2(rest) if rest else None,
            "virtual": sorted(((h.apply(r).x, h.apply(r).y) for h in refl_fixed for r in R),
                              key=str)}


def _line_direction(h: Any, fc: Point) -> Point:
    """A direction of the fixed line of the reflection ``h`` (through ``F_c``)."""
    v = Point(Q(1), Q(0))
    w = Point(v.x + h.a * v.x + h.b * v.y, v.y + h.c * v.x + h.d * v.y)   # v + h_lin(v)
    if sign(w.x) != 0 or sign(w.y) != 0:
        return w
    return Point(Q(0), Q(1))


# ---------------------------------------------------------------- scans
def _one_axis_configs() -> Iterator[Any]:
    from ..enumerate import axis_placements
    from .exhaustive import grid_configurations

    for c in grid_configurations(*_GRID, 1):
        for _, cc in axis_placements(c):
            yield cc


def _check_one_axis(cc: Any, rec: Callable[..., None]) -> None:
    from ..fileformat import dumps
    from ..symmetry.one_axis_frame import balanced, compare_rank, is_symmetric_about_y, one_axis_class

    F, R = cc.fixed, cc.robots
    x0 = _axis_x(F)
    mine = independent_one_axis_class(F, R)
    got = one_axis_class(cc)
    rec("def-3.2-classes", got == mine, f"{dumps(cc)}: one_axis_class {got}, groups {mine}",
        mine == "I5")
    for name, pts in (("F", F), ("R", R)):
        a, b = is_symmetric_about_y(pts, x0), y_reflection_in(pts, x0)
        rec("def-3.2-symmetry", a == b, f"{dumps(cc)}: {name} symmetric {a}, group {b}", b)
    for i, p in enumerate(R):
        for q in R[i + 1:]:
            tie = compare_rank(p, q, F, False) == 0
            mir = sign(p.y - q.y) == 0 and sign(p.x + q.x - x0 - x0) == 0
            rec("def-3.2-symmetry", tie == mir, f"{dumps(cc)}: rank tie {tie}, mirror {mir}",
                mir)
    left = sum(1 for r in R if sign(r.x - x0) < 0)
    right = sum(1 for r in R if sign(r.x - x0) > 0)
    rec("def-3.2-config", balanced(R, F) == (left == right),
        f"{dumps(cc)}: balanced {balanced(R, F)}, counts {left}/{right}", left == right)
    if y_reflection_in(F, x0):                 # m_1 is defined for symmetric F (Section 3.7.1)
        from ..models.one_axis import one_axis_facts

        m1 = one_axis_facts(cc).m1
        fl = sum(1 for f in F if sign(f.x - x0) < 0)
        fr = sum(1 for f in F if sign(f.x - x0) > 0)
        rec("def-3.7.1-m1", m1 == fl == fr, f"{dumps(cc)}: m_1 {m1}, fixed points per open "
            f"half-plane {fl}/{fr}", fl > 0)
    _check_rank(cc, rec)
    _check_fat(cc, x0, rec)


def _check_fat(cc: Any, x0: Any, rec: Callable[..., None]) -> None:
    """J1-J3 (Section 6.2) and U4 (Theorem 6.3.1) against the groups and direct counts."""
    from ..configuration import Configuration
    from ..fileformat import dumps
    from ..models.fat import fat_class, in_u4
    from ..models.one_axis import one_axis_facts

    F, R = cc.fixed, cc.robots
    f_sym = y_reflection_in(F, x0)
    fy = any(sign(f.x - x0) == 0 for f in F)
    mine = "J1" if not f_sym else ("J3" if fy else "J2")
    for k in (1, 2):
        c = Configuration(R, F, k)
        fa = one_axis_facts(c)
        got = fat_class(fa)
        if k == 1:
            rec("def-6.2-classes", got == mine, f"{dumps(c)}: fat_class {got}, groups {mine}",
                mine == "J3")
        u4 = (k % 2 == 1 and mine == "J3" and y_reflection_in(R, x0)
              and not any(sign(r.x - x0) == 0 for r in R))
        got_u4 = in_u4(fa) is not None
        rec("def-6.3-U4", got_u4 == u4, f"{dumps(c)}: in_u4 {got_u4}, independent {u4}", u4)


def _check_rank(cc: Any, rec: Callable[..., None]) -> None:
    from ..fileformat import dumps
    from ..symmetry.one_axis_frame import compare_rank

    F, R = list(cc.fixed), list(cc.robots)
    s, tx, ty = Q(3, 2), Q(7, 3), Q(-5, 2)
    T = [Point(s * p.x + tx, s * p.y + ty) for p in R]
    TF = [Point(s * p.x + tx, s * p.y + ty) for p in F]
    X = [Point(-p.x, p.y) for p in R]
    XF = [Point(-p.x, p.y) for p in F]
    for i in range(len(R)):
        for j in range(len(R)):
            if i == j:
                continue
            for agreed in (False, True):
                c0 = compare_rank(R[i], R[j], F, agreed)
                ct = compare_rank(T[i], T[j], TF, agreed)
                cx = compare_rank(X[i], X[j], XF, agreed)
                same_y = sign(R[i].y - R[j].y) == 0
                want_x = -c0 if (agreed and same_y) else c0
                rec("def-3.2-rank", c0 == ct and cx == want_x and
                    compare_rank(R[j], R[i], F, agreed) == -c0,
                    f"{dumps(cc)}: r{i} vs r{j} agreed={agreed}: {c0}, scaled {ct}, "
                    f"flipped {cx} (want {want_x})", c0 == 0)


def _check_lines(c: Any, rec: Callable[..., None]) -> None:
    from ..fileformat import dumps
    from ..geometry import reflection
    from ..symmetry.notions import (d_radius, l_r_set, lines_of_symmetry_F,
                                    lines_with_fixed_points, virtual_robot_positions, z_set)

    if c.m < 2:
        return
    F, R = list(c.fixed), list(c.robots)
    want = independent_lines(F, R)
    mine = [reflection(a.point, a.direction) for a in lines_of_symmetry_F(c)]
    mine_p = [reflection(a.point, a.direction) for a in lines_with_fixed_points(c)]
    same = (len(mine) == len(want["L"]) and all(any(_iso_eq(h, g) for g in want["L"])
                                                 for h in mine))
    same_p = (len(mine_p) == len(want["L'"]) and all(any(_iso_eq(h, g) for g in want["L'"])
                                                      for h in mine_p))
    zi = sorted(i for i, r in enumerate(R) if r in set(z_set(c)))
    lri = sorted(i for i, r in enumerate(R) if r in set(l_r_set(c)))
    d = d_radius(c)
    d_ok = (d is None) == (want["D2"] is None) and (d is None or sign(d * d - want["D2"]) == 0)
    virt = sorted(((v.point.x, v.point.y) for v in virtual_robot_positions(c)), key=str)
    occ = all(v.occupied == (v.point in set(R)) for v in virtual_robot_positions(c))
    n_lp = len(want["L'"])
    rec("def-4.2.3-L", same and same_p and zi == want["Z"] and lri == want["L_R"] and d_ok,
        f"{dumps(c)}: |L| {len(mine)}/{len(want['L'])}, |L'| {len(mine_p)}/{n_lp}, "
        f"Z {zi}/{want['Z']}, L_R {lri}/{want['L_R']}, D ok {d_ok}", bool(want["L'"]))
    rec("def-4.2.3", virt == want["virtual"] and occ,
        f"{dumps(c)}: virtual positions {len(virt)}, independent {len(want['virtual'])}",
        bool(want["virtual"]))


def _iso_eq(h: Any, g: Any) -> bool:
    return all(sign(u - v) == 0 for u, v in zip((h.a, h.b, h.c, h.d, h.tx, h.ty),
                                                (g.a, g.b, g.c, g.d, g.tx, g.ty)))


def criterion_4_3_1_brute(c: Any) -> bool:
    """Theorem 4.3.1's criterion (Definition 4.3.2: C is solvable iff it fails) read from the
    brute-force group of ``R u F`` (robots and fixed points coloured apart): some reflection
    fixes a fixed point and no robot, and k is odd. The class condition (FREFL u FMULT) is
    implied: such a reflection maps F onto F."""
    from ..symmetry import brute_force_group

    pts = list(c.robots) + list(c.fixed)
    cols = ["r"] * c.n + ["f"] * c.m
    g = brute_force_group(pts, cols)
    if c.k % 2 == 0:
        return False
    if g.is_infinite():                      # one robot on the only fixed point: not possible
        return False
    return any(any(h.apply(f) == f for f in c.fixed) and not any(h.apply(r) == r
                                                                 for r in c.robots)
               for h in g.reflections)


def u2_brute(c: Any) -> bool:
    """U2 (Section 5.4.1, seed line 2120) from the brute-force groups of F and of R u F:
    (1) k odd and F in FREFL u FMULT; (2) L' nonempty and an even number of fixed points on
    each L in L' (m = 1: every line through the point holds one, odd); (3) C(0) symmetric about
    no L in L', or about one that contains a robot."""
    from ..symmetry import brute_force_group

    if c.k % 2 == 0 or f_class_brute(c.fixed) not in ("FREFL", "FMULT"):
        return False
    gF = brute_force_group(list(c.fixed))
    if gF.is_infinite():
        return False
    lp = [h for h in gF.reflections if any(h.apply(f) == f for f in c.fixed)]
    if not lp or any(sum(1 for f in c.fixed if h.apply(f) == f) % 2 for h in lp):
        return False
    g = brute_force_group(list(c.robots) + list(c.fixed), ["r"] * c.n + ["f"] * c.m)
    sym = [h for h in g.reflections if any(h.apply(f) == f for f in c.fixed)]
    return not sym or any(any(h.apply(r) == r for r in c.robots) for h in sym)


def _check_no_axis(c0: Any, rec: Callable[..., None]) -> None:
    from ..fileformat import dumps
    from ..models.no_axis import crit_4_3_1, no_axis_facts
    from ..models.opaque import in_u1, in_u2

    for k in (1, 2, 3):
        c = c0.with_k(k) if hasattr(c0, "with_k") else type(c0)(c0.robots, c0.fixed, k)
        mine = criterion_4_3_1_brute(c)
        got = crit_4_3_1(no_axis_facts(c)) is not None
        rec("def-4.3.2", mine == got, f"{dumps(c)}: crit_4_3_1 {got}, brute-force {mine}", mine)
        fa = no_axis_facts(c)
        got1 = in_u1(fa) is not None
        rec("def-5.3-U1", got1 == mine, f"{dumps(c)}: in_u1 {got1}, brute-force {mine}", mine)
        u2, got2 = u2_brute(c), in_u2(fa) is not None
        rec("def-5.4-U2", got2 == u2, f"{dumps(c)}: in_u2 {got2}, brute-force {u2}", u2)
        if c.n != c.k * c.m:
            continue
        if k % 2 == 0:
            rec("obs-4.4.1.4-1", not mine, f"{dumps(c)}: k even but criterion holds", True)
        if c.m % 2 == 1:
            rec("obs-4.4.1.4-2", not mine, f"{dumps(c)}: |F| odd but criterion holds", True)
        if c.m >= 2 and not independent_lines(list(c.fixed), list(c.robots))["L'"]:
            rec("obs-4.4.1.4-3", not mine, f"{dumps(c)}: L' empty but criterion holds", True)


def _plain_configs() -> Iterator[Any]:
    from .exhaustive import grid_configurations

    yield from grid_configurations(*_GRID, 1)


def _fixed_sets() -> Iterator[tuple[Point, ...]]:
    """Every congruence class of 1 <= m <= 4 fixed points on the 4 x 4 patch (via n = 1)."""
    from .exhaustive import grid_configurations

    seen = set()
    for c in grid_configurations(4, 1, 4, 1):
        key = tuple(sorted((f.x, f.y) for f in c.fixed))
        if key not in seen:
            seen.add(key)
            yield c.fixed


def _check_f_class(F: tuple[Point, ...], rec: Callable[..., None]) -> None:
    from ..configuration import Configuration
    from ..symmetry.notions import f_partition

    c = Configuration((Point(Q(1, 7), Q(2, 11)),), F, 1)
    got, mine = f_partition(c), f_class_brute(F)
    rec("def-4.2.2-classes", got == mine,
        f"F = {[p.strs() for p in F]}: f_partition {got}, brute-force group {mine}",
        mine == "FMULT")


def _robot_samples(F: Sequence[Point], k: int, rho: Any, rnd: random.Random
                   ) -> Iterator[list[Point]]:
    """A final placement, its variants, and random draws from on/off-circle candidate points."""
    on = [[Point(f.x + rho * ux, f.y + rho * uy) for ux, uy in _UNITS] for f in F]
    off = [Point(f.x + rho / 2, f.y) for f in F] + [Point(f.x, f.y + 3 * rho) for f in F]
    base = [p for ring in on for p in ring[:k]]
    yield base
    yield base + [off[0]]                              # a surplus robot
    yield base[:-1]                                     # one robot short
    yield base[:-1] + [base[0]]                        # a duplicate on a circle
    yield base[:-1] + [off[-1]]
    pool = [p for ring in on for p in ring] + off
    for _ in range(12):
        n = rnd.randint(1, k * len(F) + 2)
        yield [rnd.choice(pool) for _ in range(n)]
        yield rnd.sample(pool, min(n, len(pool)))


def _check_final(F: tuple[Point, ...], rnd: random.Random,
                 rec: Callable[..., None]) -> None:
    from ..models.goal import circle_status, is_final, is_final_slack, is_final_surplus

    for rho in _RHOS:
        for k in (1, 2, 3):
            for R in _robot_samples(F, k, rho, rnd):
                want = recount_final(F, R, k, rho)
                where = f"F = {[p.strs() for p in F]}, rho = {rho}, k = {k}, R = " \
                        f"{[p.strs() for p in R]}"
                st = circle_status(F, R, k, rho)
                rec("def-3.2-saturation",
                    [s.status for s in st] == want["status"] and
                    [s.deficit for s in st] == want["deficit"] and
                    [s.count for s in st] == want["counts"], f"{where}: circle_status",
                    "saturated" in want["status"])
                got = is_final(F, R, k, rho)
                rec("def-3.2.1-final", got == want["final"],
                    f"{where}: is_final {got}, recount {want['final']}", want["final"])
                got = is_final_surplus(F, R, k, rho)
                rec("def-3.6.2-surplus", got == want["surplus"],
                    f"{where}: is_final_surplus {got}, recount {want['surplus']}",
                    want["surplus"])
                _check_final_other_models(F, R, k, rho, want["final"], where, rec)
                if len({(p.x, p.y) for p in R}) == len(R):   # distinct robots (see docstring)
                    got = is_final_slack(F, R, k, rho)
                    rec("def-3.7.2-slack", got == want["slack"],
                        f"{where}: is_final_slack {got}, recount {want['slack']}",
                        want["slack"])


def _strictly_between(p: Point, a: Point, b: Point) -> bool:
    """``p`` on the open segment ``ab`` (exact)."""
    cross = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)
    dot = (p.x - a.x) * (b.x - a.x) + (p.y - a.y) * (b.y - a.y)
    len2 = (b.x - a.x) ** 2 + (b.y - a.y) ** 2
    return sign(cross) == 0 and sign(dot) > 0 and sign(dot - len2) < 0


def _check_final_other_models(F: Sequence[Point], R: Sequence[Point], k: int, rho: Any,
                              final: bool, where: str, rec: Callable[..., None]) -> None:
    """Definition 4.2.5 (the no-axis model's goal test, same wording as 3.2.1) and Definition
    5.2.2 (opaque: final as in 3.2.1 and every robot sees the n robots, VR = n, and the m fixed
    points, VF = m; robots are opaque points, a robot strictly between two points hides one from
    the other; with full knowledge fixed points are always visible, with zero knowledge robots
    hide them too). Checked with the model's radius replaced by the scan's rho."""
    from ..models.spec import model_spec

    got = model_spec("no-axis").explain_goal("final", F, R, k, rho)[0]
    rec("def-4.2.5-final", got == final, f"{where}: no-axis final {got}, recount {final}", final)
    n = len(R)
    robots_seen = final and all(not any(_strictly_between(R[c], R[a], R[b]) for c in range(n)
                                        if c not in (a, b))
                                for a in range(n) for b in range(a + 1, n))
    fixed_seen = final and all(not any(_strictly_between(R[c], R[a], f) for c in range(n)
                                       if c != a) for a in range(n) for f in F)
    for model, want in (("opaque-complete", final and robots_seen),
                        ("opaque-zero-lights", final and robots_seen and fixed_seen)):
        got = model_spec(model).explain_goal("final", F, R, k, rho)[0]
        rec("def-5.2.2-final", got == want, f"{where}: {model} final {got}, recount {want}",
            final and not want)


_BOUNDS = {
    "selection": SELECTION_BOUND,
    "kepf": KEPF_BOUND,
    "hull": HULL_BOUND,
    "one-axis": ("every congruence class on the 3x3 square patch with 1 <= n <= 4 robots and "
                 "1 <= m <= 3 fixed points, every placement of the y-axis "
                 "(kverify.enumerate.axis_placements)"),
    "fixed": "every congruence class of 1 <= m <= 4 fixed points on the 4x4 square patch",
    "no-axis": ("every congruence class on the 3x3 square patch with 1 <= n <= 4 robots and "
                "1 <= m <= 3 fixed points, each with k = 1, 2, 3 (observations: only n = km)"),
    "lines": ("every congruence class on the 3x3 square patch with 1 <= n <= 4 robots and "
              "2 <= m <= 3 fixed points (m = 1 has infinitely many lines: not compared)"),
    "final": ("every congruence class of 1 <= m <= 3 fixed points on the 3x3 patch, rho in "
              "{1/3, 1/2, 1}, k in {1, 2, 3}; per case 5 constructed robot sets (final, + a "
              "surplus robot, one short, a duplicate, one off) and 24 seeded random draws "
              "from 7 rational points on each circle and 2m points off the circles"),
}
CROSSCHECKS = {"def-3.2-classes": "one-axis", "def-6.2-classes": "one-axis",
               "def-6.3-U4": "one-axis", "def-3.2-symmetry": "one-axis",
               "def-3.2-config": "one-axis", "def-3.2-rank": "one-axis",
               "def-4.2.2-classes": "fixed", "def-3.2-saturation": "final",
               "def-3.2.1-final": "final", "def-3.6.2-surplus": "final",
               "def-3.7.2-slack": "final", "def-4.2.3-L": "lines", "def-4.2.3": "lines",
               "def-4.3.2": "no-axis", "def-5.3-U1": "no-axis", "def-5.4-U2": "no-axis", "obs-4.4.1.4-1": "no-axis", "obs-4.4.1.4-2": "no-axis",
               "obs-4.4.1.4-3": "no-axis", "def-3.4.1": "selection",
               "def-3.4.1-agreement": "selection", "def-3.7.1-m1": "one-axis",
               "prop-3.8.1-1": "kepf", "def-5.2.1": "hull", "def-4.2.5-final": "final",
               "def-5.2.2-final": "final",
               "def-3.4.2-target": "selection", "def-3.4.3-candidate": "selection"}
"""claim -> the scan that checks it."""

PARTIAL = frozenset({"obs-4.4.1.4-1", "obs-4.4.1.4-2", "obs-4.4.1.4-3"})
"""Claims whose cross-check is only a necessary condition (the evidence is marked partial)."""

_POSITIVE = {"def-4.2.5-final": "final", "def-5.2.2-final": "final but some robot hidden",
             "def-5.2.1": "boundary non-vertex robots", "prop-3.8.1-1": "Property 1 holds", "def-3.7.1-m1": "fixed points off the axis",
             "def-3.4.1": "same progress", "def-3.4.1-agreement": "agreed or moving up",
             "def-3.4.2-target": "two targets", "def-3.4.3-candidate": "a robot inside a disc",
             "def-5.3-U1": "in U1", "def-5.4-U2": "in U2","def-6.2-classes": "in J3", "def-6.3-U4": "in U4","def-3.2-classes": "in I5", "def-3.2.1-final": "final",
             "def-3.6.2-surplus": "final with surplus", "def-3.7.2-slack": "final with slack",
             "def-3.2-symmetry": "symmetric sets or rank ties", "def-3.2-config": "balanced",
             "def-4.2.2-classes": "FMULT", "def-3.2-rank": "pairs of equal rank",
             "def-3.2-saturation": "circles saturated", "def-4.2.3-L": "L' nonempty",
             "def-4.2.3": "some virtual position", "def-4.3.2": "criterion holds",
             "obs-4.4.1.4-1": "n = km cases", "obs-4.4.1.4-2": "n = km cases",
             "obs-4.4.1.4-3": "n = km cases"}
_CACHE: dict[tuple, dict] = {}

_OTHER_MODULES = {"selection": ("crosscheck_ch3", "selection_items", "check_selection"),
                  "kepf": ("crosscheck_ch3", "kepf_items", "check_kepf"),
                  "hull": ("crosscheck_ch5", "hull_items", "check_hull")}
"""scan -> (module of kverify.proofs, its items function, its check function): the scans whose
readings live in their own modules (fixed names; nothing here comes from data)."""


def scan(which: str, seed: int = 0, time_limit: float = 60.0,
         max_items: int | None = None) -> dict:
    """Run (once per arguments; cached) the scan ``which``: per-claim counts and disagreements.

    ``max_items`` bounds the work by a count (the first ``max_items`` items of the scan's fixed
    order; ``complete`` is then False unless the scan had no more items): tests bound work by
    counts, never by the machine's speed.
    """
    key = (which, seed, time_limit, max_items)
    if key in _CACHE:
        return _CACHE[key]
    stats: dict[str, dict] = {}

    def rec(claim: str, ok: bool, what: str, positive: bool = False) -> None:
        st = stats.setdefault(claim, {"checked": 0, "bad": 0, "positive": 0, "examples": []})
        st["checked"] += 1
        st["positive"] += bool(positive)
        if not ok:
            st["bad"] += 1
            if len(st["examples"]) < 3:
                st["examples"].append(what)

    start, done, complete = time.perf_counter(), 0, True
    rnd = random.Random(seed)
    external: Callable[..., None] | None = None
    if which in _OTHER_MODULES:                 # scans kept in crosscheck_ch3 / crosscheck_ch5
        import importlib

        module, items_fn, check_fn = _OTHER_MODULES[which]
        mod = importlib.import_module(f"{__package__}.{module}")
        items: Iterator[Any] = getattr(mod, items_fn)()
        external = getattr(mod, check_fn)
    else:
        items = {"one-axis": _one_axis_configs, "fixed": _fixed_sets, "lines": _plain_configs,
                 "final": _small_fixed, "no-axis": _plain_configs}[which]()
    for item in items:
        if max_items is not None and done >= max_items:
            complete = False
            break
        if time.perf_counter() - start > time_limit:
            complete = False
            break
        if external is not None:
            external(item, rec)
        elif which == "one-axis":
            _check_one_axis(item, rec)
        elif which == "fixed":
            _check_f_class(item, rec)
        elif which == "lines":
            _check_lines(item, rec)
        elif which == "no-axis":
            _check_no_axis(item, rec)
        else:
            _check_final(item, rnd, rec)
        done += 1
    out = {"bound": _BOUNDS[which], "items": done, "complete": complete,
           "seconds": round(time.perf_counter() - start, 1), "stats": stats, "seed": seed}
    _CACHE[key] = out
    return out


def _small_fixed() -> Iterator[tuple[Point, ...]]:
    from .exhaustive import grid_configurations

    seen = set()
    for c in grid_configurations(3, 1, 3, 1):
        key = tuple(sorted((f.x, f.y) for f in c.fixed))
        if key not in seen:
            seen.add(key)
            yield c.fixed


def crosscheck_evidence(claim: str, seed: int = 0, time_limit: float = 60.0,
                        max_items: int | None = None) -> dict:
    """The implementation cross-check evidence of a definition (a key of :data:`CROSSCHECKS`)."""
    which = CROSSCHECKS[claim]
    sc = scan(which, seed, time_limit, max_items)
    st = sc["stats"].get(claim, {"checked": 0, "bad": 0, "positive": 0, "examples": []})
    if st["bad"]:
        outcome = "fail"
    elif not sc["complete"] or st["checked"] == 0:
        outcome = "incomplete"
    else:
        outcome = "pass"
    bound = sc["bound"] + ("" if sc["complete"] else
                           f" (stopped after {sc['items']} items"
                           + (f" of at most {max_items})" if max_items is not None
                              and sc["items"] >= max_items else f" at {time_limit:g} s)"))
    ev: dict[str, Any] = {
        "outcome": outcome, "bound": bound, "applicable": st["checked"], "seed": seed,
        "exercised": st["checked"],
        "exhaustive": f"the bound's small grids ({st['checked']} comparisons)"
                      if sc["complete"] and which != "final" else None,   # final: seeded draws
        "partial": True if claim in PARTIAL else None,
        "detail": (("necessary condition (kverify.proofs.crosscheck): the criterion of Theorem "
                    "4.3.1, read from the brute-force group of R u F, never holds in these cases; "
                    "that they are solvable also needs Theorem 4.5.4: ") if claim in PARTIAL else
                   "implementation cross-check (kverify's implementation against an "
                   "independent reading of the definition, kverify.proofs.crosscheck): ") + (
                   f"{st['checked']} comparisons ({_POSITIVE.get(claim, 'positive cases')}: "
                   f"{st['positive']}), {st['bad']} disagree"
                   f"{'' if sc['complete'] else '; scan incomplete'}")}
    if st["bad"]:
        ev["refutes"] = "argument" if claim in PARTIAL else "implementation"
        ev["examples_of_disagreement"] = st["examples"]
    return ev
