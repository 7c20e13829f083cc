"""MovetoLine (Section 4.4.2, seed lines ~1355-1440): Definitions 4.4.5-4.4.8, phases P4/P5,
the candidate robot and its destination line, conditions c1-c3, movements m4-m6, Table 4.2.

* :func:`area_contains` -- ``Area(W_i)`` (Definition 4.4.5; ``alpha`` per ``no-axis.alpha``:
  the width of a wedge of ``W2`` under ``half-line-gap``, the angle to the nearest fixed point
  of the adjacent wedge under ``nearest-fixed``), :func:`m_lines` (``M_1``, ``M_2``).
* :func:`surplus_w1` / :func:`surplus_w2` -- Definitions 4.4.6 / 4.4.7; :func:`surplus_robots`.
* :func:`p4`, :func:`p5` -- Section 4.4.2.1.
* :func:`destination_lines`, :func:`candidates` -- Section 4.4.2.2 with Definition 4.4.8.
* :func:`c1`, :func:`c2`, :func:`c3` -- Section 4.4.2.3; :func:`m4`, :func:`m5`, :func:`m6` --
  Section 4.4.2.4; :data:`TABLE_4_2`; :func:`move_to_line` (one wedge).

Interpretations (``docs/interpretations.md``, "4.4.2 MovetoLine"): a *surplus robot* of a wedge
is a robot of it on no circle or on an oversaturated circle; ``x`` is the point of the
destination half-line nearest to ``r_i`` (the perpendicular foot, or ``F_c`` when the foot is
behind it); every robot and virtual robot position is an obstacle (not only those of
``Area(W_i)``); the halvings ``1/2^p`` stop at ``p = 4`` (then the robot stays: a finding).

Examples
--------
>>> from kverify.geometry import pt
>>> from kverify.configuration import Configuration
>>> from kverify.algorithms.no_axis.common import Scene
>>> F = (pt(0, 0), pt(4, 0), pt(5, 2), pt(1, 2))          # a parallelogram: FCHIR, l = 2
>>> c = Configuration((pt(0, 1), pt(-1, 0), pt(4, -1), pt(5, 3)), F, 1)
>>> sc = Scene(c, 1)
>>> sc.cls, [surplus_w1(sc, w) for w in w1(sc)]
('FCHIR', [False, False])
"""

from __future__ import annotations

from typing import Sequence

from ...geometry import (Point, bisector_direction, compare_angles, cross, dot, line_intersection, norm2, on_segment, ray_circle, segment_circle)
from ...geometry.radii import constructible_k, cos_two_pi_over
from ...numbers import Real, sign, sqrt
from ...numbers.order import ExactKey
from ...symmetry.notions import Wedge, lines_of_symmetry_F, lines_with_fixed_points, wedges_w1, wedges_w2
from ..base import Plan
from ...readings import Reading, register
from .common import Scene, in_wedge, within_angle
from .symmetry_breaking import virtual_points

__all__ = ["w1", "w2", "in_v", "in_w2", "fixed_in_w2", "area_contains", "m_lines",
           "surplus_robots", "surplus_w1", "surplus_w2", "p4", "p5",
           "destination_lines", "candidates", "foot", "c1", "c2", "c3", "m4", "m5", "m6",
           "TABLE_4_2", "move_to_line", "condition", "n1_count", "N1_COUNT", "G_MISS",
           "REACHED_CIRCLE", "AREA_FC"]

_HALVINGS = 4

X_AT_R = register(Reading(
    "no-axis.x-at-r", "4.4.2.4",
    "\"Let x ∈ L be the point such that r_i x is perpendicular to L\" (line 1397) and m_4-m_6 "
    "(lines 1418-1431): no movement when r_i = x, i.e. when the candidate lies on its "
    "destination half-line L, or at F_c when the perpendicular foot lies behind F_c, and is "
    "still a surplus robot (Area(W_i) includes F_c, line 1360)",
    values=("undefined", "along-line"), default="undefined",
    meaning={"undefined": "the text: no movement applies (the robot stays; a gap, reported "
                          "as the undefined step of line 1397)",
             "along-line": "a missing rule proposed by kverify, not the thesis: r_i moves "
                           "along L away from F_c, x taken as the point of L at distance rho "
                           "beyond r_i, with c_1-c_3 and m_4-m_6 as printed (MovetoLine is "
                           "'the procedure by which a surplus robot moves towards a wedge in "
                           "which there exists an unsaturated fixed point', line 1366, and a "
                           "robot on M_1 off F_c has left Area(W_i), which excludes M_1)"},
    scope=("no-axis",)))
"""Reading of the MovetoLine step with ``x = r_i`` (docs/interpretations.md, 4.4.2.4)."""

N1_COUNT = register(Reading(
    "no-axis.N1-count", "4.4.2.6",
    "\"N_1(t) denotes the number of surplus robots in V_k\" (Definition 4.4.10, line 1474), but "
    "Definitions 4.4.6/4.4.7 (lines 1356-1361) define only when a wedge 'contains a surplus "
    "robot', not which robots are surplus: a robot that lands on a saturated circle by m_4(i) "
    "(line 1423) oversaturates it, and then either both robots on it or only the one in excess "
    "count",
    values=("surplus-robots", "excess"), default="surplus-robots",
    meaning={"surplus-robots": "N_1 counts the robots of the wedge on no circle or on an "
                               "oversaturated circle (surplus_robots: the pool the algorithm "
                               "picks its candidate from)",
             "excess": "N_1 counts the robots of the wedge on no circle plus, for each "
                       "oversaturated circle carrying a robot of the wedge, its robots beyond "
                       "k (the robots in excess)"},
    scope=("def-4.4.10", "lem-4.4.12", "lem-4.4.13")))
"""Reading of ``N_1`` in the measure ``V_k`` of Definition 4.4.10 (checker only: the algorithm
never counts surplus robots, it picks its candidate from :func:`surplus_robots`;
docs/interpretations.md, 4.4.2.6)."""

G_MISS = register(Reading(
    "no-axis.g-miss", "4.4.2.6",
    "\"Suppose p_1(t) denotes the point at which Ray(r_i(t), q_i(t)) intersects L. Define g_i(t) "
    "= d(r_i(t), p_1(t))\" (Section 4.4.2.6, line 1462): when the ray of the candidate's "
    "destination misses its destination half-line L (e.g. m_4(ii)'s z on a saturated circle "
    "while x = F_c), p_1(t) and g_i(t) are undefined",
    values=("distance-to-x", "not-judged"), default="distance-to-x",
    meaning={"distance-to-x": "g_i(t) = d(r_i(t), x(t)), x the point of L nearest to r_i (as "
                              "the progress key of Definition 4.4.14)",
             "not-judged": "g_i(t) is undefined: a step whose g_i(t) or g_i(t') is undefined "
                           "is not judged by Lemma 4.4.11, and V_k's g component is not "
                           "compared on it (N_1 still is)"},
    scope=("def-4.4.10", "lem-4.4.11", "lem-4.4.12")))
"""Reading of ``g_i`` where ``p_1`` does not exist (checker only; docs/interpretations.md,
4.4.2.6)."""


REACHED_CIRCLE = register(Reading(
    "no-axis.reached-circle", "4.4.2",
    "\"there exists either an oversaturated fixed point in V_i u T_i or a robot that has not "
    "reached any circle yet in V_i u T_i\" (Definition 4.4.6 (ii), line 1359; Definition "
    "4.4.7 (ii) alike with Area(W_i)): 'in V_i u T_i' may qualify the robot or the circle; a "
    "candidate that m_4(i) (line 1423) lands on the saturated circle of a fixed point on its "
    "destination line T_{i+1} has reached a circle, but one of the next wedge",
    values=("any", "wedge"), default="any",
    meaning={"any": "a robot of the wedge that lies on no circle C(f, rho) at all (kverify's "
                    "first reading); the candidate pool: robots of the wedge on no circle or "
                    "on an oversaturated circle",
             "wedge": "a robot of the wedge that lies on no circle of a fixed point of the "
                      "wedge ('any circle ... in V_i u T_i'); the candidate pool adds the "
                      "robots of the wedge on no circle of its fixed points"},
    scope=("no-axis",)))
"""Reading of "has not reached any circle yet" in Definitions 4.4.6 / 4.4.7 (the P4 / P5
test and the candidate pool of MovetoLine; docs/interpretations.md, "4.4.2 Definition 4.4.6:
which circle a surplus robot has not reached")."""


AREA_FC = register(Reading(
    "no-axis.area-Fc", "4.4.2",
    "\"Let Area(W_i) denote the open region (excluding M_1 and M_2 but including F_c) bounded by "
    "the half-lines M_1 and M_2, that includes W_i\" (Definition 4.4.5, line 1354), used by "
    "Definition 4.4.7 (lines 1361-1364: no unsaturated fixed point in Area(W_i), an "
    "oversaturated fixed point in Area(W_i)): a fixed point at F_c lies in the Area of every "
    "wedge; kverify's first implementation left it out of every Area (it is the fixed point "
    "of P9, line 1592)",
    values=("included", "excluded"), default="included",
    meaning={"included": "the text: a fixed point at F_c belongs to Area(W_i) of every wedge "
                         "of W2 (unsaturated, it keeps every wedge from containing a surplus "
                         "robot; oversaturated, it gives every wedge without an unsaturated "
                         "fixed point in its Area one)",
             "excluded": "kverify's first reading: a fixed point at F_c belongs to no "
                         "Area(W_i) (Definition 4.4.7 reads only the fixed points off F_c)"},
    scope=("no-axis",)))
"""Reading of a fixed point at ``F_c`` in ``Area(W_i)`` (Definitions 4.4.5 / 4.4.7;
docs/interpretations.md, "4.4.2 Definition 4.4.7: a fixed point at F_c in Area(W_i)")."""


def w1(sc: Scene) -> tuple[Wedge, ...]:
    """``W1`` (FCHIR), ordered by the agreed clockwise sense; () otherwise."""
    r = sc.cached("w1", lambda: wedges_w1(sc.c))
    return () if r is None else r[0]


def w2(sc: Scene) -> tuple[Wedge, ...]:
    """``W2`` (FMULT), in counter-clockwise order; () otherwise."""
    r = sc.cached("w2", lambda: wedges_w2(sc.c))
    return () if r is None else r


def in_v(w: Wedge, p: Point) -> bool:
    """``p`` in ``V_i u T_i`` (Section 4.2.4 item 3)."""
    return in_wedge(w, p, closed_end=False)


def in_w2(w: Wedge, p: Point) -> bool:
    """A robot position ``p`` in the closed wedge ``W_i`` of ``W2``."""
    return in_wedge(w, p, closed_end=True)


def fixed_in_w2(sc: Scene, w: Wedge) -> list[int]:
    """Fixed points inside the open wedge ``W_i`` (boundaries ``B`` and ``F_c`` excluded: they
    are the fixed points of P10 and P9)."""
    return sc.cached(("fw2", w), lambda: _fixed_in_w2(sc, w))


def _fixed_in_w2(sc: Scene, w: Wedge) -> list[int]:
    out = []
    for j, f in enumerate(sc.c.fixed):
        v = f - w.apex
        if sign(norm2(v)) == 0 or _on_ray(w.start, v) or _on_ray(w.end, v):
            continue
        if in_w2(w, f):
            out.append(j)
    return out


def _on_ray(d: Point, v: Point) -> bool:
    return sign(cross(d, v)) == 0 and sign(dot(d, v)) > 0


def _n_lines(sc: Scene) -> int:
    lp = lines_with_fixed_points(sc.c)
    return len(lp) if lp else len(lines_of_symmetry_F(sc.c))


def _m_power(sc: Scene, b: Point, side: Wedge) -> int:
    """The ``M`` with ``alpha/p = pi/M`` for the boundary ``b`` into the wedge ``side``
    (Definition 4.4.5, ``alpha`` = the width ``pi/N`` of a wedge of ``W2``)."""
    return sc.cached(("M", b, side), lambda: _m_power_(sc, b, side))


def _m_power_(sc: Scene, b: Point, side: Wedge) -> int:
    n = sc.cached("n-lines", lambda: _n_lines(sc))
    offs = [f - sc.fc for f in sc.c.fixed if sign(norm2(f - sc.fc)) != 0
            and not _on_ray(b, f - sc.fc) and in_w2(side, f)]
    for p in range(1, 4096):
        if not any(within_angle(b, v, n * p) for v in offs):
            return n * p
    raise ValueError("Definition 4.4.5: no p below the bound")


def _nearest_fixed(sc: Scene) -> bool:
    """The reading ``no-axis.alpha=nearest-fixed`` (Definition 4.4.1, used alike by 4.4.5)."""
    return sc.readings.get("no-axis.alpha") == "nearest-fixed"


def _m_bisector(sc: Scene, b: Point, side: Wedge) -> Point:
    """``M_1``'s direction under ``no-axis.alpha=nearest-fixed``: alpha is the angle from the
    boundary ``b`` to the nearest fixed point of the adjacent wedge ``side`` off ``b`` and
    ``p = 2`` (as for ``h_j^+`` in Definition 4.4.1), so ``M_1`` bisects that angle. With no
    such fixed point, alpha is the width of ``side`` (its other boundary)."""
    return sc.cached(("Mbis", b, side), lambda: _m_bisector_(sc, b, side))


def _m_bisector_(sc: Scene, b: Point, side: Wedge) -> Point:
    offs = [f - sc.fc for f in sc.c.fixed if sign(norm2(f - sc.fc)) != 0
            and not _on_ray(b, f - sc.fc) and in_w2(side, f)]
    if not offs:
        offs = [side.start if _on_ray(side.end, b) else side.end]
    best = offs[0]
    for v in offs[1:]:
        if compare_angles(b, v, b, best) < 0:
            best = v
    return bisector_direction(b, best)


def _neighbours(ws: Sequence[Wedge], i: int) -> tuple[int, int]:
    """(index of W_{i+1} across ``end``, index of W_{i-1} across ``start``)."""
    return (i + 1) % len(ws), (i - 1) % len(ws)


def _rotate_into(b: Point, m: int, w: Wedge) -> Point:
    """``b`` rotated by ``pi/m`` towards the inside of wedge ``w`` (exact when constructible)."""
    if not constructible_k(2 * m):
        raise ValueError(f"M_1 at angle pi/{m}: not constructible with square roots")
    co = cos_two_pi_over(2 * m)
    si = sqrt(1 - co * co)
    for s in (si, -si):
        d = Point(b.x * co - b.y * s, b.x * s + b.y * co)
        if in_w2(w, w.apex + d):
            return d
    raise ValueError("M_1 outside the adjacent wedge")


def m_lines(sc: Scene, ws: Sequence[Wedge], i: int) -> tuple[tuple[Point, int], tuple[Point, int]]:
    """``(M_1, M)``, ``(M_2, M)``: the half-lines of Definition 4.4.5 (direction from ``F_c``)
    and their angle ``pi/M`` from ``B_{i+1}`` / ``B_i`` (``M = 0`` under
    ``no-axis.alpha=nearest-fixed``, where the angle is half the angle to the nearest fixed
    point, not of the form ``pi/M``)."""
    nxt, prv = _neighbours(ws, i)
    w = ws[i]
    if _nearest_fixed(sc):
        return (_m_bisector(sc, w.end, ws[nxt]), 0), (_m_bisector(sc, w.start, ws[prv]), 0)
    ma = _m_power(sc, w.end, ws[nxt])
    mb = _m_power(sc, w.start, ws[prv])
    return (_rotate_into(w.end, ma, ws[nxt]), ma), (_rotate_into(w.start, mb, ws[prv]), mb)


def area_contains(sc: Scene, ws: Sequence[Wedge], i: int, p: Point) -> bool:
    """``p`` in ``Area(W_i)``: the open region between ``M_1`` and ``M_2`` containing ``W_i``
    (``F_c`` included)."""
    w = ws[i]
    if in_w2(w, p):
        return True
    v = p - w.apex
    nxt, prv = _neighbours(ws, i)
    for b, side in ((w.end, ws[nxt]), (w.start, ws[prv])):
        if in_w2(side, p) and _nearest_fixed(sc):
            if compare_angles(b, v, b, _m_bisector(sc, b, side)) < 0:
                return True
        elif in_w2(side, p):
            m = _m_power(sc, b, side)
            if within_angle(b, v, m) and not _exactly(b, v, m):
                return True
    return False


def _exactly(h: Point, v: Point, m: int) -> bool:
    """The angle between ``h`` and ``v`` is exactly ``pi/m``."""
    a, b = dot(h, v), abs_(cross(h, v))
    x, y = a, b
    for _ in range(1, m):
        x, y = x * a - y * b, x * b + y * a
    return sign(y) == 0 and sign(x) < 0


def abs_(x: Real) -> Real:
    return -x if sign(x) < 0 else x


def surplus_robots(sc: Scene, members: Sequence[int],
                   own: Sequence[int] | None = None) -> list[int]:
    """Robots of ``members`` on no circle or on an oversaturated circle; under the reading
    ``no-axis.reached-circle=wedge`` (:data:`REACHED_CIRCLE`) also those on no circle of the
    wedge's own fixed points ``own``."""
    over = set(sc.oversaturated())
    mine = set(own) if own is not None and _wedge_circles(sc) else None
    out = []
    for i in members:
        on = sc.on_circle_of(sc.c.robots[i])
        if not on or any(j in over for j in on) or (mine is not None and not mine & set(on)):
            out.append(i)
    return out


def _wedge_circles(sc: Scene) -> bool:
    return sc.readings.get(REACHED_CIRCLE.name) == "wedge"


def n1_count(sc: Scene, members: Sequence[int], reading: str = "surplus-robots") -> int:
    """``N_1`` of Definition 4.4.10 for a wedge whose robots are ``members``, under the
    reading ``no-axis.N1-count`` (:data:`N1_COUNT`).

    Examples
    --------
    >>> from kverify.geometry import pt
    >>> from kverify.configuration import Configuration
    >>> F = (pt(0, 0), pt(3, 3))                 # rho = sqrt(2): (1, 1) and (-1, 1) on C(f_0)
    >>> sc = Scene(Configuration((pt(1, 1), pt(-1, 1)), F, 1), 0)
    >>> n1_count(sc, [0, 1]), n1_count(sc, [0, 1], "excess")
    (2, 1)
    """
    if reading == "surplus-robots":
        return len(surplus_robots(sc, members))
    if reading != "excess":
        raise ValueError(f"no-axis.N1-count: unknown value {reading!r}")
    over = set(sc.oversaturated())
    free = sum(1 for i in members if not sc.on_circle_of(sc.c.robots[i]))
    hit = sorted({j for i in members for j in sc.on_circle_of(sc.c.robots[i]) if j in over})
    extra = 0
    for j in hit:
        on = sum(1 for r in sc.c.robots if j in sc.on_circle_of(r))
        extra += max(0, on - sc.c.k)
    return free + extra


def _surplus(sc: Scene, fixed: Sequence[int], robots: Sequence[int]) -> bool:
    uns, over = set(sc.unsaturated()), set(sc.oversaturated())
    if any(j in uns for j in fixed):
        return False
    if _wedge_circles(sc):
        own = set(fixed)
        return any(j in over for j in fixed) or any(
            not own & set(sc.on_circle_of(sc.c.robots[i])) for i in robots)
    return any(j in over for j in fixed) or any(not sc.on_circle_of(sc.c.robots[i])
                                                 for i in robots)


def v_members(sc: Scene, w: Wedge) -> tuple[list[int], list[int]]:
    """(fixed points, robots) of ``V_i u T_i``."""
    return sc.cached(("v", w), lambda: _v_members(sc, w))


def _v_members(sc: Scene, w: Wedge) -> tuple[list[int], list[int]]:
    return ([j for j, f in enumerate(sc.c.fixed) if sign(norm2(f - sc.fc)) != 0 and in_v(w, f)],
            [i for i, r in enumerate(sc.c.robots) if in_v(w, r)])


def area_members(sc: Scene, ws: Sequence[Wedge], i: int) -> tuple[list[int], list[int]]:
    """(fixed points, robots) of ``Area(W_i)``; a fixed point at ``F_c`` is one of them under
    ``no-axis.area-Fc=included`` (:data:`AREA_FC`, the text), none under ``excluded``."""
    return sc.cached(("area", ws[i]), lambda: _area_members(sc, ws, i))


def _area_members(sc: Scene, ws: Sequence[Wedge], i: int) -> tuple[list[int], list[int]]:
    centre = sc.readings.get(AREA_FC.name) == "included"
    return ([j for j, f in enumerate(sc.c.fixed) if
             (centre if sign(norm2(f - sc.fc)) == 0 else area_contains(sc, ws, i, f))],
            [r for r, p in enumerate(sc.c.robots) if area_contains(sc, ws, i, p)])


def surplus_w1(sc: Scene, w: Wedge) -> bool:
    """Definition 4.4.6: ``V_i`` contains a surplus robot."""
    return _surplus(sc, *v_members(sc, w))


def surplus_w2(sc: Scene, ws: Sequence[Wedge], i: int) -> bool:
    """Definition 4.4.7: ``W_i`` contains a surplus robot (in ``Area(W_i)``)."""
    return _surplus(sc, *area_members(sc, ws, i))


def p4(sc: Scene) -> bool:
    """P4: FCHIR and some ``V_i`` of ``W1`` contains a surplus robot."""
    return sc.cls == "FCHIR" and any(surplus_w1(sc, w) for w in w1(sc))


def p5(sc: Scene) -> bool:
    """P5: FMULT and some ``W_i`` of ``W2`` contains a surplus robot."""
    ws = w2(sc)
    return sc.cls == "FMULT" and any(surplus_w2(sc, ws, i) for i in range(len(ws)))


def _has_unsat(sc: Scene, ws: Sequence[Wedge], i: int) -> bool:
    uns = set(sc.unsaturated())
    return any(j in uns for j in fixed_in_w2(sc, ws[i]))


def destination_lines(sc: Scene, ws: Sequence[Wedge], i: int, chirality: bool) -> list[Point]:
    """Section 4.4.2.2: the destination half-line(s) of wedge ``i`` (directions from ``F_c``).

    FCHIR (``chirality``): ``T_{i+1}``. FMULT: case (b) ``M_1`` towards an adjacent wedge with
    an unsaturated fixed point (both when both have one); case (a) the ``M`` whose boundary is
    closer (Definition 4.4.8: fewer wedges) to a wedge with an unsaturated fixed point, both
    on a tie.
    """
    if chirality:
        return [ws[i].end]
    (ma, _), (mb, _) = m_lines(sc, ws, i)
    nxt, prv = _neighbours(ws, i)
    adj = [d for d, j in ((ma, nxt), (mb, prv)) if _has_unsat(sc, ws, j)]
    if adj:
        return adj
    n = len(ws)
    steps = []
    for d, step in ((ma, 1), (mb, -1)):
        s = next((t for t in range(1, n) if _has_unsat(sc, ws, (i + step * t) % n)), None)
        steps.append((s, d))
    known = [s for s, _ in steps if s is not None]
    if not known:
        return []
    best = min(known)
    return [d for s, d in steps if s == best]


def foot(sc: Scene, r: Point, d: Point) -> Point:
    """``x``: the point of the half-line ``F_c + t d`` (``t >= 0``) nearest to ``r``."""
    t = dot(r - sc.fc, d) / norm2(d)
    return sc.fc if sign(t) <= 0 else sc.fc + d * t


def _dist_to_line(sc: Scene, r: Point, d: Point) -> Real:
    return norm2(r - foot(sc, r, d))


def candidates(sc: Scene, pool: Sequence[int], d: Point) -> list[int]:
    """The surplus robot(s) of ``pool`` closest to the half-line ``d``; ties: farthest from
    ``F_c``; remaining ties: all of them."""
    if not pool:
        return []
    key = {i: _dist_to_line(sc, sc.c.robots[i], d) for i in pool}
    lo = min(pool, key=lambda i: _cmpkey(key[i]))
    best = [i for i in pool if sign(key[i] - key[lo]) == 0]
    far = {i: norm2(sc.c.robots[i] - sc.fc) for i in best}
    hi = max(best, key=lambda i: _cmpkey(far[i]))
    return [i for i in best if sign(far[i] - far[hi]) == 0]


def _cmpkey(x: Real) -> ExactKey:
    return ExactKey(x)


def _obstacles(sc: Scene) -> list[Point]:
    me = sc.c.robots[sc.me]
    return [p for p in list(sc.c.robots) + virtual_points(sc) if not p == me]


def _sat_hits(sc: Scene, a: Point, b: Point) -> list[tuple[Real, Point, int]]:
    r2 = sc.rho * sc.rho
    out: list[tuple[Real, Point, int]] = []
    if a == b:
        return out
    for j in sc.saturated():
        for q in segment_circle(a, b, sc.c.fixed[j], r2):
            if not q == a:
                out.append((norm2(q - a), q, j))
    return out


def c1(sc: Scene, x: Point) -> bool:
    """c1: ``r_i x`` passes through a saturated circle."""
    return bool(_sat_hits(sc, sc.c.robots[sc.me], x))


def c2(sc: Scene, x: Point) -> bool:
    """c2: not c1, and a robot or virtual robot position on ``r_i x`` (``x`` excluded)."""
    me = sc.c.robots[sc.me]
    return not c1(sc, x) and any(on_segment(p, me, x) and not p == x for p in _obstacles(sc))


def c3(sc: Scene, x: Point) -> bool:
    """c3: neither c1 nor c2."""
    return not c1(sc, x) and not c2(sc, x)


def condition(sc: Scene, x: Point) -> str:
    """``'c1'``, ``'c2'`` or ``'c3'``."""
    return "c1" if c1(sc, x) else ("c2" if c2(sc, x) else "c3")


def _halve(u: Point, w: Point, p: int) -> Point:
    d = w
    for _ in range(p):
        d = bisector_direction(u, d)
    return d


def m4(sc: Scene, x: Point) -> list[Point] | str:
    """m4 (c1): to the first crossing ``q`` with a saturated circle, case (i); case (ii) to
    ``z`` on that circle at ``1/2^p`` of the angle from ``q`` to the nearest robot or virtual
    position ``y`` on it."""
    me = sc.c.robots[sc.me]
    hits = sorted(_sat_hits(sc, me, x), key=lambda h: _cmpkey(h[0]))
    _, q, j = hits[0]
    obst = _obstacles(sc)
    virt = virtual_points(sc)
    if not any(on_segment(v, me, q) and not v == me for v in virt) and not any(p == q for p in
                                                                               sc.c.robots):
        return [q]
    f, r2 = sc.c.fixed[j], sc.rho * sc.rho
    on_c = [p for p in obst if sign(norm2(p - f) - r2) == 0 and not p == q
            and sign(cross(q - x, p - x)) != 0]
    if not on_c:
        return "m4(ii): undefined (no robot or virtual position y on the circle)"
    d2 = {i: norm2(p - q) for i, p in enumerate(on_c)}
    lo = min(d2, key=lambda i: _cmpkey(d2[i]))
    ys = [on_c[i] for i in d2 if sign(d2[i] - d2[lo]) == 0]
    out = []
    for y in ys:
        for p in range(1, _HALVINGS + 1):
            d = _halve(q - me, y - me, p)
            zs = [z for z in ray_circle(me, d, f, r2) if not z == me]
            if not zs:
                continue
            z = zs[0]
            if not any(on_segment(v, me, z) and not v == me for v in virt):
                out.append(z)
                break
    return out or f"m4(ii): no z within {_HALVINGS} halvings"


def _m5_dests(sc: Scene, x: Point, line_d: Point) -> list[Point] | str:
    me = sc.c.robots[sc.me]
    obst = _obstacles(sc)
    on_l = [p for p in obst if not p == x and sign(cross(line_d, p - sc.fc)) == 0
            and sign(dot(line_d, p - sc.fc)) >= 0]
    if on_l:
        d2 = {i: norm2(p - x) for i, p in enumerate(on_l)}
        lo = min(d2, key=lambda i: _cmpkey(d2[i]))
        ys = [on_l[i] for i in d2 if sign(d2[i] - d2[lo]) == 0]
    else:
        ys = [sc.fc]
    ys = [y for y in ys if not y == x]
    if not ys:
        return "m5: undefined (y = x)"
    out = []
    for y in ys:
        for p in range(1, _HALVINGS + 1):
            d = _halve(x - me, y - me, p)
            z = line_intersection(me, d, x, y - x)
            if z is None or z == me:
                continue
            if any(on_segment(o, me, z) for o in obst) or _sat_hits(sc, me, z):
                continue
            out.append(z)
            break
    return out or f"m5: no z within {_HALVINGS} halvings"


def m5(sc: Scene, x: Point, line_d: Point) -> list[Point] | str:
    """m5 (c2): to ``z`` on ``xy`` at ``1/2^p`` of the angle ``x r_i y`` (``y``: the robot or
    virtual position on ``L`` nearest to ``x``, else ``F_c``)."""
    return _m5_dests(sc, x, line_d)


def m6(sc: Scene, x: Point, line_d: Point) -> list[Point] | str:
    """m6 (c3): straight to ``x``; when ``x`` is a robot position, as m5."""
    if any(p == x for p in sc.c.robots):
        return _m5_dests(sc, x, line_d)
    return [x]


TABLE_4_2 = {
    ("P4", "c1"): ("m4", ("P4", "¬P4")), ("P4", "c2"): ("m5", ("P4", "¬P4")),
    ("P4", "c3"): ("m6", ("P4", "¬P4")), ("P5", "c1"): ("m4", ("P5", "¬P5")),
    ("P5", "c2"): ("m5", ("P5", "¬P5")), ("P5", "c3"): ("m6", ("P5", "¬P5")),
}
"""Table 4.2 (seed line ~1445): (phase, condition) -> (movement, phases after)."""


def move_to_line(sc: Scene, ws: Sequence[Wedge], i: int, chirality: bool) -> Plan:
    """MovetoLine in wedge ``i`` (``V_i u T_i`` for FCHIR, ``Area(W_i)`` for FMULT)."""
    if chirality:
        pool = surplus_robots(sc, v_members(sc, ws[i])[1], v_members(sc, ws[i])[0])
    else:
        pool = surplus_robots(sc, area_members(sc, ws, i)[1], area_members(sc, ws, i)[0])
    try:
        lines = destination_lines(sc, ws, i, chirality)
    except ValueError as e:
        return Plan.stay(f"MovetoLine: undefined ({e})")
    me = sc.c.robots[sc.me]
    dests: list[Point] = []
    why = []
    for d in lines:
        if sc.me not in candidates(sc, pool, d):
            continue
        x = foot(sc, me, d)
        if x == me and sc.readings.get(X_AT_R.name) == "along-line":
            x = me + d * (sc.rho / sqrt(norm2(d)))           # kverify's proposed rule
            why.append("x = r_i: along L by rho (reading no-axis.x-at-r=along-line)")
        if x == me:
            why.append("undefined: r_i lies on its destination line (x = r_i) and is still a "
                       "surplus robot of its wedge (Section 4.4.2.4 has no movement for it)")
            continue
        cond = condition(sc, x)
        mv = TABLE_4_2[("P4" if chirality else "P5", cond)][0]
        res = m4(sc, x) if cond == "c1" else (m5(sc, x, d) if cond == "c2" else m6(sc, x, d))
        if isinstance(res, str):
            why.append(res)
            continue
        dests.extend(res)
        why.append(f"4.4.2.4 {mv} ({cond})")
    if not dests:
        return Plan.stay("MovetoLine: " + ("; ".join(why) if why else "not a candidate robot"))
    return Plan.move([z - me for z in dests], "MovetoLine: " + "; ".join(why))

