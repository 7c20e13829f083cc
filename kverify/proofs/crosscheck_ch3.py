"""Implementation cross-checks of Definition 3.4.1, TargetFPSelection and CandidateRSelection
(Sections 3.4, 3.4.2, 3.4.3).

A second reading of the two definitions, written from the text (seed lines 483-497) without
kverify's helpers: the y-axis through ``F_c``, the configuration rank ``gamma = (beta, y)``
compared ``y`` first (Section 3.2), circle counts by exact distances. It is compared with
kverify's AlgorithmOneAxis, read from the outside:

* ``def-3.4.1`` -- :func:`kverify.algorithms.algorithm_one_axis.more_progress` (which half-plane
  has more progress) against :func:`independent_progress`, wherever both open half-planes have an
  unsaturated fixed point (the definition's premise);
* ``def-3.4.1-agreement`` -- :func:`kverify.algorithms.algorithm_one_axis.agreement_one_axis`
  (the agreed x-direction, or the axis robot's move of case 2(c)) against
  :func:`independent_agreement`;
* ``def-3.4.2-target`` -- :func:`kverify.algorithms.algorithm_one_axis.target_fp_selection` (the
  set of targets) against :func:`independent_targets`;
* ``def-3.4.3-candidate`` -- the robots that AlgorithmOneAxis makes candidates (each robot's own
  plan, :func:`kverify.algorithms.algorithm_one_axis.one_axis_step`: a candidate's plan is a
  MovetoDestination step, every other robot's plan names why it waits) against
  :func:`independent_candidates` for the targets of the independent reading.

The selections take x-agreement from kverify's AgreementOneAxis (itself checked as
``def-3.4.1-agreement``) and follow the readings of docs/interpretations.md 3.4.3 (``R_rho`` is the open
disc; case 2 leaves out robots on ``C(f_j, rho)``; an on-axis target's tie is broken by the
half-plane of the highest-ranked robot without a mirror image). Configurations where AgreementOneAxis
moves the axis robot (case 2(c)) run no selection and are not compared.

The items are every congruence class of the 3x3 square patch with 1 <= n <= 3 robots and
1 <= m <= 3 fixed points, k = 1 and k = 2, every placement of the y-axis (as a similarity:
integer coordinates), and for each fixed
point ``f_j`` two variants that move the robot closest to ``f_j`` into the open disc
(``f_j + (0, rho/2)``) or onto the circle (``f_j + rho (3/5, 4/5)``): on the bare grid no robot
is ever within ``rho`` of a fixed point, so case 1 and saturated circles would go unexercised.
"""

from __future__ import annotations

from typing import Any, Callable, Iterator, Sequence

from ..geometry import Point
from ..numbers import Q, sign

__all__ = ["independent_targets", "independent_candidates", "independent_progress",
           "independent_agreement", "independent_property_1", "kepf_items", "check_kepf",
           "KEPF_BOUND",
           "selection_items",
           "check_selection", "SELECTION_BOUND"]

SELECTION_BOUND = ("every congruence class on the 3x3 square patch with 1 <= n <= 3 robots, "
                   "1 <= m <= 3 fixed points, k in {1, 2}, every placement of the y-axis, and "
                   "for each fixed point f_j the robot closest to f_j moved to f_j + (0, rho/2) "
                   "(inside the disc) or to f_j + rho (3/5, 4/5) (on the circle), distinct "
                   "positions only")


def _x0(F: Sequence[Point]) -> Any:
    s: Any = Q(0)
    for f in F:
        s = s + f.x
    return s / Q(len(F))


def _d2(p: Point, q: Point) -> Any:
    dx, dy = p.x - q.x, p.y - q.y
    return dx * dx + dy * dy


def _higher(p: Point, q: Point, x0: Any, xdir: int) -> int:
    """+1 if ``p`` has the higher configuration rank, -1 if ``q`` has, 0 if equal (Section 3.2:
    ``y`` first, then ``beta``: the signed abscissa with x-agreement, else the distance to the
    y-axis)."""
    s = sign(p.y - q.y)
    if s:
        return s
    bp, bq = p.x - x0, q.x - x0
    if xdir:
        return sign((bp - bq) * xdir)
    return sign(bp * bp - bq * bq)


def _top(items: list[int], pts: Sequence[Point], x0: Any, xdir: int) -> list[int]:
    """The items of highest rank (all of them when several tie)."""
    out: list[int] = []
    for i in items:
        c = _higher(pts[i], pts[out[0]], x0, xdir) if out else 1
        if c > 0:
            out = [i]
        elif c == 0:
            out.append(i)
    return out


def _counts(F: Sequence[Point], R: Sequence[Point], rho: Any) -> list[int]:
    r2 = rho * rho
    return [sum(1 for r in R if sign(_d2(r, f) - r2) == 0) for f in F]


def independent_targets(F: Sequence[Point], R: Sequence[Point], k: int, rho: Any,
                        xdir: int) -> set[int]:
    """TargetFPSelection, read from seed lines 483-490 (indices of ``F``).

    With agreement: the unsaturated fixed point of highest rank. Without: (a) when every fixed
    point off the y-axis is saturated or oversaturated, the topmost unsaturated one on the axis;
    (b) else the highest-ranked unsaturated fixed point of each open half-plane that has one.
    """
    x0 = _x0(F)
    unsat = [j for j, c in enumerate(_counts(F, R, rho)) if c < k]
    if not unsat:
        return set()
    if xdir:
        return set(_top(unsat, F, x0, xdir)[:1])
    off = [j for j in unsat if sign(F[j].x - x0) != 0]
    if not off:
        return set(_top(unsat, F, x0, 0)[:1])          # on the axis: highest rank = topmost
    out: set[int] = set()
    for h in (1, -1):
        side = [j for j in unsat if sign(F[j].x - x0) == h]
        if side:
            out.add(_top(side, F, x0, 0)[0])             # one point per rank in an open half
    return out


def _extreme(values: list[Any], direction: int) -> Any:
    """The largest (``direction = 1``) or smallest (``-1``) value, by exact signs."""
    best = values[0]
    for v in values[1:]:
        if sign(v - best) == direction:
            best = v
    return best


def _select(F: Sequence[Point], R: Sequence[Point], k: int, rho: Any, j: int,
            pool: list[int], x0: Any, xdir: int) -> list[int]:
    """CandidateRSelection for ``f_j`` among ``pool`` (seed lines 494-495): the robots of the
    open disc closest to the circle, else the robots closest to ``f_j`` on no saturated circle
    and not on ``C(f_j, rho)``; ties by the highest rank (equal-rank ties kept)."""
    f, r2 = F[j], rho * rho
    inside = [i for i in pool if sign(_d2(R[i], f) - r2) < 0]
    if inside:
        far = _extreme([_d2(R[i], f) for i in inside], 1)   # closest to the circle
        best = [i for i in inside if sign(_d2(R[i], f) - far) == 0]
    else:
        counts = _counts(F, R, rho)
        sat = [F[u] for u, c in enumerate(counts) if c == k]
        elig = [i for i in pool if sign(_d2(R[i], f) - r2) != 0
                and not any(sign(_d2(R[i], g) - r2) == 0 for g in sat)]
        if not elig:
            return []
        near = _extreme([_d2(R[i], f) for i in elig], -1)
        best = [i for i in elig if sign(_d2(R[i], f) - near) == 0]
    return _top(best, R, x0, xdir)


def independent_candidates(F: Sequence[Point], R: Sequence[Point], k: int, rho: Any,
                           xdir: int) -> set[int]:
    """The candidate robots (indices of ``R``) for the targets of :func:`independent_targets`
    (seed lines 494-497): one per target with agreement; without it, a target in an open
    half-plane takes its candidate from that half-plane, an on-axis target from every robot, two
    equal-rank robots tying for it being narrowed to the half-plane of the highest-ranked robot
    without a mirror image when R is not symmetric."""
    x0 = _x0(F)
    targets = independent_targets(F, R, k, rho, xdir)
    out: set[int] = set()
    for j in targets:
        h = sign(F[j].x - x0)
        pool = [i for i in range(len(R)) if xdir or h == 0 or sign(R[i].x - x0) == h]
        best = _select(F, R, k, rho, j, pool, x0, xdir)
        if not xdir and h == 0 and len(best) == 2:
            def mirror(p: Point) -> Point:
                return Point(x0 + x0 - p.x, p.y)

            asym = [i for i, r in enumerate(R) if not any(mirror(r) == q for q in R)]
            if asym:
                side = sign(R[_top(asym, R, x0, 0)[0]].x - x0)
                best = [i for i in best if sign(R[i].x - x0) == side] or best
        out.update(best if not xdir else best[:1])
    return out


def independent_progress(F: Sequence[Point], R: Sequence[Point], k: int, rho: Any) -> int | None:
    """Definition 3.4.1 (seed lines 451-456), read symmetrically (docs/interpretations.md 3.4):
    +1 if there has been more progress in the half-plane ``x > x0``, -1 if in ``x < x0``, 0 for
    the same progress; None when a half-plane has no unsaturated fixed point (the definition's
    premise fails). ``f_i`` / ``f_j``: the highest-ranked unsaturated fixed point of each open
    half-plane (rank without x-agreement); more progress where (1) that point has the *lower*
    rank, else (2) the smaller deficit ``D = k - |robots on its circle|``, else (3) the smaller
    distance to its candidate (CandidateRSelection among the robots of its half-plane). A
    half-plane without a candidate compares as "same progress" at step (3)."""
    x0 = _x0(F)
    counts = _counts(F, R, rho)
    top: dict[int, int] = {}
    for h in (1, -1):
        side = [j for j, c in enumerate(counts) if c < k and sign(F[j].x - x0) == h]
        if not side:
            return None
        top[h] = _top(side, F, x0, 0)[0]
    a, b = top[1], top[-1]
    c = _higher(F[a], F[b], x0, 0)
    if c:
        return -c                                    # the lower-ranked one is ahead
    da, db = k - counts[a], k - counts[b]
    if da != db:
        return 1 if da < db else -1
    dist = {}
    for h, j in ((1, a), (-1, b)):
        pool = [i for i in range(len(R)) if sign(R[i].x - x0) == h]
        best = _select(F, R, k, rho, j, pool, x0, 0)
        if not best:
            return 0
        dist[h] = _d2(R[best[0]], F[j])
    return -sign(dist[1] - dist[-1])


def independent_agreement(F: Sequence[Point], R: Sequence[Point], k: int, rho: Any
                          ) -> tuple[int, bool]:
    """AgreementOneAxis (seed lines 463-479) as ``(xdir, move_up)``: ``xdir`` +1 / -1 (the
    positive x-direction, towards ``x > x0`` / ``x < x0``) or 0 (no agreement); ``move_up``: case
    2(c) (and case 3, as 2(c)): the topmost axis robot moves, nobody agrees. The readings of
    docs/interpretations.md 3.4.1: when both half-planes are (over)saturated in 2(b) there is no
    agreement; case 3 moves the axis robot only when both half-planes have an unsaturated fixed
    point; the 2(d)(i) tie-break applies whenever the progress is the same."""
    x0 = _x0(F)

    def mirrored(p: Point, pts: Sequence[Point]) -> bool:
        return any(sign(q.y - p.y) == 0 and sign(q.x + p.x - x0 - x0) == 0 for q in pts)

    def side(p: Point) -> int:
        return sign(p.x - x0)

    asym_f = [f for f in F if not mirrored(f, F)]
    if asym_f:                                               # case 1: I1
        top = _extreme([f.y for f in asym_f], 1)
        line = [f for f in asym_f if sign(f.y - top) == 0]
        near = _extreme([(f.x - x0) * (f.x - x0) for f in line], -1)
        return side(next(f for f in line if sign((f.x - x0) * (f.x - x0) - near) == 0)), False
    counts = _counts(F, R, rho)
    unsat = {h: any(c < k and side(F[j]) == h for j, c in enumerate(counts)) for h in (1, -1)}
    on_axis = any(side(r) == 0 for r in R)
    if all(mirrored(r, R) for r in R):                       # I3, I4, I5
        return 0, bool(on_axis and unsat[1] and unsat[-1])
    balance = sum(side(r) for r in R)                        # case 2: I2
    if balance:
        return (1 if balance > 0 else -1), False             # (a)
    if unsat[1] != unsat[-1]:
        return (-1 if unsat[1] else 1), False                # (b): towards the saturated half
    if not unsat[1]:
        return 0, False                                      # (b), both: no agreement
    if on_axis:
        return 0, True                                       # (c)
    if k % 2 == 1 and any(side(f) == 0 for f in F):          # (d)(i)
        p = independent_progress(F, R, k, rho)
        if p:
            return p, False
        asym = [i for i, r in enumerate(R) if not mirrored(r, R)]
        return side(R[_top(asym, R, x0, 0)[0]]), False
    return 0, False                                          # (d)(ii)


def _variants(F: tuple[Point, ...], R: tuple[Point, ...], rho: Any
              ) -> Iterator[tuple[Point, ...]]:
    yield R
    for f in F:
        ds = [_d2(r, f) for r in R]
        near = _extreme(ds, -1)
        i = next(a for a, d in enumerate(ds) if sign(d - near) == 0)
        for p in (Point(f.x, f.y + rho / 2), Point(f.x + rho * Q(3, 5), f.y + rho * Q(4, 5))):
            moved = R[:i] + (p,) + R[i + 1:]
            if len(set(moved)) == len(moved):
                yield moved


def selection_items() -> Iterator[tuple[tuple[Point, ...], tuple[Point, ...], int, Any]]:
    """``(F, R, k, rho)`` for every item of :data:`SELECTION_BOUND` (rho of Section 3.2). The
    y-axis placements are similarities (:func:`kverify.enumerate.orient.lattice_axis_placements`
    with ``similar``: integer coordinates); both selections are invariant under similarity
    (every quantity they compare is a distance, a height or a rank)."""
    from ..enumerate.instances import enumerated_instances
    from ..geometry.radii import rho_one_axis

    for k in (1, 2):
        for m in (2, 3, 1):          # m = 2 first: two targets and rank ties early in the scan
            for n in (2, 3, 1):
                for _, cc in enumerated_instances("square", 3, n, m, k, orient=True,
                                                  similar=True):
                    rho = rho_one_axis(cc.fixed)
                    if rho is None:
                        continue
                    for R in _variants(tuple(cc.fixed), tuple(cc.robots), rho):
                        yield tuple(cc.fixed), R, k, rho


_WAITS = ("not the candidate", "not a candidate", "no target in my half-plane",
          "no unsaturated fixed point")


def check_selection(item: tuple, rec: Callable[..., None]) -> None:
    """Compare kverify and the independent reading on one item (``rec(claim, ok, what,
    positive)``)."""
    from ..algorithms.algorithm_one_axis import (View, agreement_one_axis, more_progress,
                                                 one_axis_step, target_fp_selection)
    from ..fileformat import dumps
    from ..configuration import Configuration
    from ..models.goal import is_final

    F, R, k, rho = item
    if is_final(F, R, k, rho):
        return
    v = View(R, 0, F, k, rho)
    ag = agreement_one_axis(v)
    want_a = independent_agreement(F, R, k, rho)
    ok = (ag.xdir, ag.move_up) == want_a
    rec("def-3.4.1-agreement", ok,
        "" if ok else f"{dumps(Configuration(R, F, k))}: agreement_one_axis ({ag.xdir:+d}, "
        f"move up {ag.move_up}, {ag.case}), reading {want_a}", want_a[1] or want_a[0] != 0)
    if ag.move_up:
        return
    def where() -> str:
        return f"{dumps(Configuration(R, F, k))} (xdir {ag.xdir:+d})"

    want_p = independent_progress(F, R, k, rho)
    if want_p is not None:
        got_p = more_progress(v)
        rec("def-3.4.1", got_p == want_p,
            "" if got_p == want_p else f"{where()}: more_progress {got_p:+d}, reading {want_p:+d}",
            want_p == 0)
    got_t = set(target_fp_selection(v, ag))
    want_t = independent_targets(F, R, k, rho, ag.xdir)
    rec("def-3.4.2-target", got_t == want_t,
        "" if got_t == want_t else
        f"{where()}: target_fp_selection {sorted(got_t)}, reading {sorted(want_t)}",
        len(want_t) == 2)
    got_c = set()
    for me in range(len(R)):
        why = one_axis_step(View(R, me, F, k, rho)).reason
        if why.startswith("Algorithm 3.2 line") and not any(w in why for w in _WAITS):
            got_c.add(me)
    want_c = independent_candidates(F, R, k, rho, ag.xdir)
    inside = any(sign(_d2(r, f) - rho * rho) < 0 for r in R for f in F)
    rec("def-3.4.3-candidate", got_c == want_c,
        "" if got_c == want_c else
        f"{where()}: AlgorithmOneAxis's candidates {sorted(got_c)}, reading {sorted(want_c)}",
        inside)


# -- Section 3.8.1: Property 1, algorithm A, AlgokEPF ----------------------------------------------
KEPF_BOUND = ("every congruence class on the 3x3 square patch with 1 <= n <= 3 robots, 1 <= m <= 3 "
              "fixed points, k in {1, 2}, every placement of the y-axis, each as enumerated and "
              "with its robots moved near the fixed points (robot i to f_(i mod m) + "
              "(0, (i+1) rho/(n+1)) inside the discs, to f_(i mod m) + rho u_i on the circles, "
              "and robot 0 onto f_0)")


def independent_property_1(F: Sequence[Point], R: Sequence[Point], k: int, rho: Any) -> bool:
    """Property 1 (seed lines 1036-1040): (1) every robot lies within rho of some fixed point and
    (2) no fixed point has more than k robots within rho; "within" read as ``<= rho`` (the
    final configurations of Section 3.2.1 have their robots on the circles)."""
    r2 = rho * rho
    near = [sum(1 for r in R if sign(_d2(r, f) - r2) <= 0) for f in F]
    return all(any(sign(_d2(r, f) - r2) <= 0 for f in F) for r in R) and max(near) <= k


_UNITS = ((Q(3, 5), Q(4, 5)), (Q(-4, 5), Q(3, 5)), (Q(5, 13), Q(-12, 13)))


def _near_variants(F: tuple[Point, ...], R: tuple[Point, ...], rho: Any
                   ) -> Iterator[tuple[Point, ...]]:
    n, m = len(R), len(F)
    yield R
    yield tuple(Point(F[i % m].x, F[i % m].y + rho * Q(i + 1, n + 1)) for i in range(n))
    yield tuple(Point(F[i % m].x + rho * _UNITS[i % 3][0], F[i % m].y + rho * _UNITS[i % 3][1])
                for i in range(n))
    moved = (F[0],) + R[1:]
    if len(set(moved)) == len(moved):
        yield moved


def kepf_items() -> Iterator[tuple[tuple[Point, ...], tuple[Point, ...], int, Any]]:
    """``(F, R, k, rho)`` for every item of :data:`KEPF_BOUND` (distinct robot positions)."""
    from ..enumerate.instances import enumerated_instances
    from ..geometry.radii import rho_one_axis

    for k in (1, 2):
        for m in (2, 3, 1):
            for n in (2, 3, 1):
                for _, cc in enumerated_instances("square", 3, n, m, k, orient=True,
                                                  similar=True):
                    rho = rho_one_axis(cc.fixed)
                    if rho is None:
                        continue
                    for R in _near_variants(tuple(cc.fixed), tuple(cc.robots), rho):
                        if len(set(R)) == len(R):
                            yield tuple(cc.fixed), R, k, rho


def check_kepf(item: tuple, rec: Callable[..., None]) -> None:
    """Property 1 (:func:`kverify.algorithms.kepf.property_1`) against
    :func:`independent_property_1`, and every robot's AlgokEPF plan
    (:func:`kverify.algorithms.kepf.algo_kepf`) against the text: under Property 1 a robot with
    ``0 < d(r_i, f_j) <= rho`` moves to ``f_j`` and any other robot stays; otherwise the plan is
    AlgorithmOneAxis's."""
    from ..algorithms.algorithm_one_axis import View, algorithm_one_axis
    from ..algorithms.base import Snapshot
    from ..algorithms.kepf import algo_kepf, property_1
    from ..configuration import Configuration
    from ..fileformat import dumps

    F, R, k, rho = item
    want = independent_property_1(F, R, k, rho)
    got = property_1(View(R, 0, F, k, rho))
    ok = got == want
    plans_ok = True
    r2 = rho * rho
    for me in range(len(R)):
        o = R[me]
        s = Snapshot(robots=tuple(r - o for r in R), me=me, fixed=tuple(f - o for f in F), k=k)
        plan = algo_kepf(s)
        if want:
            goal = [f - o for f in F if 0 < sign(_d2(o, f)) and sign(_d2(o, f) - r2) <= 0]
            dests = [c.dest for c in plan.choices]
            fine = (dests == goal[:1]) if goal else plan.is_stay()
        else:
            fine = plan == algorithm_one_axis(s)
        plans_ok = plans_ok and fine
    rec("prop-3.8.1-1", ok and plans_ok,
        "" if ok and plans_ok else f"{dumps(Configuration(R, F, k))}: property_1 {got}, "
        f"reading {want}; plans {'agree' if plans_ok else 'differ'}", want)
