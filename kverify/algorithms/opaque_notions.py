"""The notions of Chapter 5 (opaque robots), one small exact function each.

Section 5.2.1 (seed lines 1727-1745): ``VR``/``VF`` (:func:`vr`, :func:`vf`), the rays
``F_i`` from ``F_c`` through the fixed points (:func:`fixed_rays`, with ``beta_i`` and the order
``f_1, ..., f_beta`` by decreasing distance from ``F_c``), ``xi`` (:func:`xi_squared`: the radius
of the minimum enclosing circle of ``F``), the circle ``C = C(F_c, p xi)`` (:func:`big_circle`),
the convex hull and Definition 5.2.1 (:func:`on_hull_boundary`, :func:`hull_vertex`,
:func:`in_int_h`, :func:`in_out_h`).

Section 5.3.2 (seed lines 1786-1830): ``alpha_m`` (:func:`alpha_m_cos`), the points ``z_ij`` and
``omega_ij`` (:func:`position_chain`), master rays (:func:`master_ray_indices`, Definition 5.3.2
with the reading ``opaque.master-view``), and the conditions c1 / c2 of suitable and partially
suitable configurations (Definition 5.3.3: :func:`suitability`).

Every quantity is exact (``mpq`` or :class:`kverify.numbers.Alg`); angles are never floats. The
thesis divides angles by 3 and by ``p`` (lines 1799, 1815, 1866); such points are not reachable by
square roots in general, so the fraction follows the reading ``opaque.angle-fraction``
(:func:`fraction_rotate`). Everything is computed from what one robot sees (its snapshot): with
complete knowledge every fixed point, with obstructed visibility only the robots it sees
(reading ``opaque.whole-config``, docs/interpretations.md "5.3.3 whole-configuration
predicates").

Layer 4 (algorithms).

Examples
--------
>>> from kverify.geometry import pt
>>> F = (pt(-4, 0), pt(4, 0))
>>> xi_squared(F)
mpq(16,1)
>>> big_circle(F, [pt(1, 1), pt(9, 0)])          # p = 3: the smallest with 3 xi >= 9
(Point(0, 0), mpq(144,1), 3)
>>> [len(r.fixed) for r in fixed_rays(F)]
[1, 1]
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cmp_to_key
from typing import Sequence

from ..geometry import (Point, angle_cmp, centroid, collinear, cross, dot, norm2, on_circle,
                        orient, point_on_ray, ray_circle, segment_circle)
from ..numbers import Q, Real, sign, sqrt
from ..readings import Reading, register
from ..symmetry.mec import minimum_enclosing_circle

__all__ = ["Undefined", "vr", "vf", "FixedRay", "fixed_rays", "xi_squared", "big_circle",
           "on_hull_boundary", "hull_vertex", "in_int_h", "in_out_h", "fraction_rotate",
           "alpha_m_cos", "ccw_angle_cmp", "Slot", "position_chain", "suitability",
           "agreed_ccw", "ANGLE_FRACTION", "OMEGA_P_START", "OMEGA_END", "WHOLE_CONFIG"]


class Undefined(Exception):
    """A step the thesis leaves undefined for this configuration (a finding, with the passage).

    The algorithms turn it into a null move whose reason starts with ``"undefined:"``; the model
    checker then reports the deadlock it causes, with its trace.
    """


ANGLE_FRACTION = register(Reading(
    "opaque.angle-fraction", "5.3.2",
    "z_i(beta_i k) at angle alpha_m/3 (line 1799); omega_ij at 1/p of the angle at f (line 1815); "
    "M1's ray B at 1/3 of an angle (line 1866): angle trisection is not constructible by square "
    "roots",
    values=("chord", "exact"), default="chord",
    meaning={"chord": "the angle phi whose chord is 1/q of the chord of theta "
                      "(sin(phi/2) = sin(theta/2)/q): monotone, strictly inside (0, theta), "
                      "similarity-invariant, one square root",
             "exact": "phi = theta/q; only q a power of 2 is constructible (repeated "
                      "bisection), any other q is reported undefined"},
    scope=("opaque-1", "opaque-2")))

OMEGA_P_START = register(Reading(
    "opaque.omega-p", "5.3.2",
    "omega_ij: 'p is the smallest positive integer for which none of the lines in L_ij passes "
    "through omega_ij' (line 1815)",
    values=("from-2", "from-1"), default="from-2",
    meaning={"from-2": "p = 2, 3, ...: p = 1 is the whole angle and puts every omega_ij "
                       "(j < beta_i k) on Ray(f, z_i0), so all those z_ij coincide with z_i0",
             "from-1": "literal: p = 1, 2, ... (z_ij = z_i0 whenever p = 1 is allowed)"},
    scope=("opaque-1", "opaque-2")))

OMEGA_END = register(Reading(
    "opaque.omega-end", "5.3.2",
    "'omega_i0 and omega_i(beta_i k) denote the intersection points between C(f_beta, rho) and "
    "F_c z_i0 and F_c z_i(beta_i k)' (line 1801): a segment meets a circle twice",
    values=("far", "near"), default="far",
    meaning={"far": "the intersection farther from F_c (reached first from z)",
             "near": "the intersection nearer to F_c"},
    scope=("opaque-1", "opaque-2")))

WHOLE_CONFIG = register(Reading(
    "opaque.whole-config", "5.3.3",
    "predicates over the whole configuration ('for all r in R', 'C(t) is suitable', the radius p "
    "of C) decided by a robot that may not see every robot (Table 5.1)",
    values=("visible",), default="visible",
    meaning={"visible": "each predicate is evaluated on the robots the deciding robot sees and "
                        "on n = km; P9 and P6 need VR = n (when all robots lie on a circle every "
                        "robot sees every other, so VR < n proves not-P9 exactly)"},
    scope=("opaque-1", "opaque-2")))


MEASURE_DEST = register(Reading(
    "opaque.measure-dest", "5.3.4",
    "'q_i(t) represents the destination point of r_i at time t ... g_i(t) = d(r_i(t), q_i(t))' "
    "(lines 2013, 2060, 2073, 2313, 2341, 2364, 2392) and Lemmas 5.3.6-5.4.15 'g_i(t') + delta "
    "<= g_i(t)': after a non-rigid stop the candidate computes a new destination at t'",
    values=("recomputed", "fixed"), default="recomputed",
    meaning={"recomputed": "literal: q_i(t') is the destination r_i computes at t' (when it is "
                           "still a mover of the same phase; every choice)",
             "fixed": "q_i(t') = q_i(t), as the proofs of Lemmas 5.3.8, 5.3.10, 5.3.12, 5.4.12 "
                      "and 5.4.14 state it: g_i(t') is the distance still to go to the old "
                      "destination"},
    scope=("opaque-1", "opaque-2")))


# -- Section 5.2.1 ---------------------------------------------------------------------------
def vr(robots: Sequence[Point]) -> int:
    """``VR_r(t)``: how many robots the observer sees, itself included (Section 5.2.1 (1))."""
    return len(robots)


def vf(fixed: Sequence[Point]) -> int:
    """``VF_r(t)``: how many fixed points the observer sees (Section 5.2.1 (1))."""
    return len(fixed)


@dataclass(frozen=True)
class FixedRay:
    """A ray ``F_i`` from ``F_c`` (Section 5.2.1 (2)) and its fixed points.

    ``fixed`` lists ``f_1, ..., f_beta`` with ``d(F_c, f_1) > ... > d(F_c, f_beta)`` (Section
    5.3.2 item 2, line 1797); ``beta = len(fixed)``.
    """

    direction: Point
    fixed: tuple[Point, ...]

    @property
    def beta(self) -> int:
        """``beta_i``: the number of fixed points on the ray."""
        return len(self.fixed)


def _ccw_from(ref: Point, sense: int):
    """Comparator of directions by the angle swept from ``ref`` in ``sense`` (+1 ccw, -1 cw)."""
    def key(u: Point, v: Point) -> int:
        return ccw_angle_cmp(ref, u, v, sense)
    return key


def ccw_angle_cmp(ref: Point, u: Point, v: Point, sense: int = 1) -> int:
    """Compare the angles swept from ``ref`` to ``u`` and to ``v`` in ``sense``, in [0, 2 pi).

    >>> from kverify.geometry import pt
    >>> ccw_angle_cmp(pt(1, 0), pt(0, 1), pt(-1, 0)), ccw_angle_cmp(pt(1, 0), pt(0, 1), pt(-1, 0), -1)
    (-1, 1)
    """
    if sense < 0:
        ref, u, v = Point(ref.x, -ref.y), Point(u.x, -u.y), Point(v.x, -v.y)
    # rotate so that ref is the +x axis: (dot(ref, w), cross(ref, w))
    ru = Point(dot(ref, u), cross(ref, u))
    rv = Point(dot(ref, v), cross(ref, v))
    return angle_cmp(ru, rv)


def fixed_rays(fixed: Sequence[Point]) -> tuple[FixedRay, ...]:
    """The rays ``F = {F_1, ..., F_c}`` from ``F_c`` through the fixed points, counter-clockwise
    from the local +x axis (the starting ray is frame-dependent; callers re-order from a
    master ray). A fixed point at ``F_c`` lies on no ray (docs/interpretations.md, "5.3.2 fixed
    point at F_c")."""
    fc = centroid(fixed)
    dirs: list[Point] = []
    groups: list[list[Point]] = []
    for f in fixed:
        d = f - fc
        if sign(norm2(d)) == 0:
            continue
        for g, d0 in enumerate(dirs):
            if point_on_ray(fc, d0, f):
                groups[g].append(f)
                break
        else:
            dirs.append(d)
            groups.append([f])
    order = sorted(range(len(dirs)), key=lambda g: cmp_to_key(angle_cmp)(dirs[g]))
    out = []
    for g in order:
        def farther_first(a: Point, b: Point) -> int:
            return -sign(norm2(a - fc) - norm2(b - fc))
        fs = sorted(groups[g], key=cmp_to_key(farther_first))
        out.append(FixedRay(dirs[g], tuple(fs)))
    return tuple(out)


def xi_squared(fixed: Sequence[Point]) -> Real:
    """``xi^2``: the squared radius of the minimum enclosing circle of ``F`` (line 1731)."""
    mec = minimum_enclosing_circle(list(fixed))
    if mec is None:
        raise Undefined("xi: no fixed point is visible")
    return mec[1]


def big_circle(fixed: Sequence[Point], robots: Sequence[Point]) -> tuple[Point, Real, int]:
    """``C = C(F_c, p xi)``: ``(F_c, (p xi)^2, p)`` with ``p`` the smallest positive integer
    for which the circle encloses the fixed points and the robots seen (line 1731, "the minimum
    enclosing circle for C(t) centred at F_c"; closed disk).

    Raises :class:`Undefined` when ``xi = 0`` (a single fixed point).
    """
    fc = centroid(fixed)
    x2 = xi_squared(fixed)
    if sign(x2) == 0:
        raise Undefined("xi = 0 (one fixed point): C(F_c, p xi) is a point")
    far = Q(0)
    for q in list(fixed) + list(robots):
        d = norm2(q - fc)
        if sign(d - far) > 0:
            far = d
    p = 1
    while sign(p * p * x2 - far) < 0:          # bounded: far / x2 is a fixed number
        p += 1
    return fc, p * p * x2, p


def _others(points: Sequence[Point], i: int) -> list[Point]:
    return [q for j, q in enumerate(points) if j != i]


def on_hull_boundary(robots: Sequence[Point], i: int) -> bool:
    """Definition 5.2.1 (line 1741): ``r_i`` is on the boundary of ``H(t)`` when, for some
    ``r_j != r_i``, one open half-plane of the line ``r_j r_i`` holds no robot.

    >>> from kverify.geometry import pt
    >>> R = [pt(0, 0), pt(4, 0), pt(0, 4), pt(1, 1)]
    >>> [on_hull_boundary(R, i) for i in range(4)]
    [True, True, True, False]
    """
    me = robots[i]
    rest = _others(robots, i)
    if not rest:
        return True
    for rj in rest:
        if rj == me:
            continue
        sides = {orient(rj, me, q) for q in rest}
        if not (1 in sides and -1 in sides):
            return True
    return False


def hull_vertex(robots: Sequence[Point], i: int) -> bool:
    """Section 5.2.1.1 (line 1743): a boundary robot whose adjacent boundary robots make an
    angle below pi with it is a vertex; at angle pi it is a non-vertex robot.

    Equivalently (exact): ``r_i`` is a vertex when it is not in the closed convex hull of the
    other robots' boundary, i.e. no two other robots have ``r_i`` on the closed segment between
    them and ``r_i`` is on the boundary.
    """
    if not on_hull_boundary(robots, i):
        return False
    me = robots[i]
    rest = _others(robots, i)
    for a in rest:
        for b in rest:
            if a is b or a == b:
                continue
            if collinear(a, me, b) and sign(dot(a - me, b - me)) < 0:
                # me between two robots on a boundary line: a non-vertex robot
                sides = {orient(a, b, q) for q in rest}
                if not (1 in sides and -1 in sides):
                    return False
    return True


def in_int_h(robots: Sequence[Point], p: Point) -> bool:
    """``p in IntH(t)``: strictly inside the convex hull of ``robots`` (Section 5.2.1.1)."""
    if len(robots) < 3:
        return False
    return _strict_inside(robots, p)


def in_out_h(robots: Sequence[Point], p: Point) -> bool:
    """``p in OutH(t)``: outside the closed convex hull of ``robots`` (Section 5.2.1.1)."""
    return not _closed_inside(robots, p)


_HULL_MEMO: dict[tuple, list[tuple[Point, Point]]] = {}
_HULL_MEMO_ID: dict[tuple[int, ...], tuple[tuple[Point, ...], list[tuple[Point, Point]]]] = {}
_HULL_MEMO_SIZE = 4096


def _hull_edges(robots: Sequence[Point]) -> list[tuple[Point, Point]]:
    """The directed edges of the convex hull (every other robot on their left or on them),
    memoized on the robots (issue 14: the checker's measure, hull and phase predicates ask
    about the same configuration for each fixed point; ``KVERIFY_LEGACY=opaque-hull``
    recomputes them). The list is shared: callers never mutate it.

    The memo is keyed by the points' identity (the entry keeps the points, so an id is not
    reused while it is stored): a configuration of equal points built along another path is a
    miss and is computed again, whereas a key of values made every such hit prove the two
    points equal exactly (a zero that no ball separates: qqbar, up to minutes per lookup on
    the opaque-2 rows; ``KVERIFY_LEGACY=hull-by-value`` keeps that memo). Either way the edges
    are those of :func:`_hull_edges_of` on the same values."""
    from ..numbers.legacy import legacy

    if legacy("opaque-hull"):
        return _hull_edges_of(robots)
    key = tuple(robots)
    if legacy("hull-by-value"):
        hit = _HULL_MEMO.get(key)
        if hit is None:
            hit = _hull_edges_of(key)
            if len(_HULL_MEMO) >= _HULL_MEMO_SIZE:
                _HULL_MEMO.clear()
            _HULL_MEMO[key] = hit
        return hit
    ik = tuple(map(id, key))
    got = _HULL_MEMO_ID.get(ik)
    if got is not None and all(a is b for a, b in zip(got[0], key)):
        return got[1]
    edges = _hull_edges_of(key)
    if len(_HULL_MEMO_ID) >= _HULL_MEMO_SIZE:
        _HULL_MEMO_ID.clear()
    _HULL_MEMO_ID[ik] = (key, edges)
    return edges


def _hull_edges_of(robots: Sequence[Point]) -> list[tuple[Point, Point]]:
    pts = list(dict.fromkeys(robots))
    edges = []
    for a in pts:
        for b in pts:
            if a == b:
                continue
            if all(orient(a, b, q) >= 0 for q in pts):
                edges.append((a, b))
    return edges


def _strict_inside(robots: Sequence[Point], p: Point) -> bool:
    edges = _hull_edges(robots)
    return bool(edges) and all(orient(a, b, p) > 0 for a, b in edges) and not all(
        collinear(edges[0][0], edges[0][1], q) for q in robots)


def _closed_inside(robots: Sequence[Point], p: Point) -> bool:
    pts = list(dict.fromkeys(robots))
    if len(pts) == 1:
        return p == pts[0]
    edges = _hull_edges(pts)
    if all(collinear(pts[0], pts[1], q) for q in pts):
        from ..geometry import on_segment
        return any(on_segment(p, a, b) for a in pts for b in pts)
    return all(orient(a, b, p) >= 0 for a, b in edges)


# -- angles (reading opaque.angle-fraction) ---------------------------------------------------
def _perp(u: Point) -> Point:
    return Point(-u.y, u.x)


def _cos_between(u: Point, v: Point) -> Real:
    return dot(u, v) / sqrt(norm2(u) * norm2(v))


def _fraction_cos(cos_t: Real, q: int, reading: str) -> Real:
    """``cos(phi)`` for ``phi`` the ``1/q`` part of the angle with cosine ``cos_t``."""
    if reading == "chord":
        return 1 - (1 - cos_t) / (q * q)
    e = 0
    while (1 << e) < q:
        e += 1
    if (1 << e) != q:
        raise Undefined(f"angle/{q} is not constructible by square roots "
                        "(reading opaque.angle-fraction=exact)")
    c = cos_t
    for _ in range(e):
        c = sqrt((1 + c) / 2)
    return c


def fraction_rotate(u: Point, cos_t: Real, q: int, sense: int, reading: str = "chord") -> Point:
    """``u`` turned by the ``1/q`` part of an angle ``theta`` (given by ``cos theta``) in
    ``sense`` (+1 counter-clockwise, -1 clockwise); the length of ``u`` is kept.

    >>> from kverify.geometry import pt
    >>> fraction_rotate(pt(1, 0), Q(-1), 2, 1, "exact")      # half of pi, counter-clockwise
    Point(0, 1)
    """
    c = _fraction_cos(cos_t, q, reading)
    s = sqrt(1 - c * c)
    return u * c + _perp(u) * (s * sense)


def rotate_towards(u: Point, v: Point, q: int, reading: str = "chord") -> Point:
    """``u`` turned towards ``v`` by the ``1/q`` part of the (smaller) angle between them."""
    cr = sign(cross(u, v))
    if cr == 0:
        if sign(dot(u, v)) > 0:
            return u
        raise Undefined("turning towards the opposite direction: the sense is undefined")
    return fraction_rotate(u, _cos_between(u, v), q, cr, reading)


def alpha_m_cos(rays: Sequence[FixedRay]) -> Real:
    """``cos(alpha_m)``: ``alpha_m = min over distinct rays of the angle F_i F_c F_j`` (line 1795).

    A single ray has no pair: :class:`Undefined`.
    """
    if len(rays) < 2:
        raise Undefined("alpha_m: fewer than two rays")
    best: Real | None = None
    for a in range(len(rays)):
        for b in range(a + 1, len(rays)):
            c = _cos_between(rays[a].direction, rays[b].direction)
            if best is None or sign(c - best) > 0:
                best = c
    assert best is not None
    return best


def agreed_ccw(fixed: Sequence[Point], robots: Sequence[Point] = ()) -> int | None:
    """The agreed counter-clockwise sense (+1: the local one, -1: the local clockwise) for
    FASYM and FCHIR (Lemma 5.3.4, line 1957: 'the direction of V(f) is globally considered to be
    the clockwise direction', f of minimum view), or None when the views of ``F`` tie in both
    senses (a line of symmetry). With ``robots`` the views are those of the configuration
    ``R u F`` (M21 for k odd, line 1924: "the minimum configuration view as discussed in
    section 4.2.1"), the fixed points' views only.
    """
    from ..configuration import Configuration
    from ..symmetry.views import view_minus, view_plus
    c = Configuration(robots=tuple(robots), fixed=tuple(fixed), k=1)
    fc = centroid(fixed)
    best = None
    for j, f in enumerate(fixed):
        if sign(norm2(f - fc)) == 0:
            continue
        jj = len(c.robots) + j                  # views index R first, then F
        vp, vm = view_plus(c, jj), view_minus(c, jj)
        for v, cw_local in ((vp, True), (vm, False)):
            if best is None or v < best[0]:
                best = (v, {cw_local})
            elif v == best[0]:
                best[1].add(cw_local)
    if best is None or len(best[1]) != 1:
        return None
    return 1 if True in best[1] else -1


# -- Section 5.3.2: z_ij, omega_ij ------------------------------------------------------------
@dataclass(frozen=True)
class Slot:
    """One position of a suitable configuration: ``z_ij`` on C and its ``omega_ij``.

    ``ray`` indexes the rays in the order used, ``j`` is the thesis's index (1..beta_i k),
    ``sense`` the side of ``F_i`` (+1 local ccw, -1 local cw), ``target`` the fixed point whose
    circle ``C(target, rho)`` carries ``omega``.
    """

    ray: int
    j: int
    sense: int
    z: Point
    omega: Point
    target: Point


def _line_through(a: Point, b: Point, p: Point) -> bool:
    return not (a == b) and collinear(a, b, p)


def position_chain(rays: Sequence[FixedRay], ray_index: int, sense: int, k: int,
                   circle_r2: Real, rho: Real, fixed: Sequence[Point],
                   earlier_omegas: Sequence[Point], *, angle_reading: str = "chord",
                   p_start: int = 2, omega_end: str = "far", p_max: int = 64) -> list[Slot]:
    """The slots ``z_ij, omega_ij`` (j = beta_i k, ..., 1) of one ray on one side (line 1799-1830).

    * ``z_i0 = C n F_i``; ``z_i(beta k)`` on C at ``alpha_m / 3`` from ``z_i0`` in ``sense``;
      ``omega_i(beta k) = C(f_beta, rho) n F_c z_i(beta k)`` (reading ``opaque.omega-end``);
    * for ``j = beta k - 1, ..., 1``: ``j = k k_1 + k_2``; ``omega_ij`` on ``C(f_t, rho)`` with
      ``t = k_1`` (``k_2 = 0``) or ``k_1 + 1`` (``k_2 != 0``), i.e. ``t = ceil(j / k)``
      (docs/interpretations.md "5.3.2 range of k_1"), turned from ``f_t z_i(j+1)`` towards
      ``f_t z_i0`` by ``1/p`` of the angle, ``p`` the smallest (from ``p_start``) for which no
      line through two points of ``F u earlier_omegas u {omega_ib : b > j}`` passes through
      ``omega_ij``; ``z_ij = Ray(f_t, omega_ij) n C``.

    Returns the slots ordered by ``j`` increasing. Raises :class:`Undefined` where the
    construction has no point (the segment misses the circle, no admissible ``p <= p_max``).
    """
    ray = rays[ray_index]
    fc = centroid(fixed)
    beta = ray.beta
    d = ray.direction
    r2 = rho * rho
    total = beta * k
    z0 = ray_circle(fc, d, fc, circle_r2)[-1]
    cos_a = alpha_m_cos(rays) if len(rays) >= 2 else Q(-1)
    w = fraction_rotate(d, cos_a, 3, sense, angle_reading)
    z_top = fc + w * sqrt(circle_r2 / norm2(w))
    f_beta = ray.fixed[-1]
    hits = segment_circle(fc, z_top, f_beta, r2)
    if not hits:
        raise Undefined(f"omega_i(beta k): F_c z_i(beta k) misses C(f_beta, rho) "
                        f"(ray {ray_index}, line 1801)")
    om_top = hits[-1] if omega_end == "far" else hits[0]
    slots = {total: Slot(ray_index, total, sense, z_top, om_top, f_beta)}
    pts = list(fixed) + list(earlier_omegas) + [om_top]
    for j in range(total - 1, 0, -1):
        t = -(-j // k)                      # ceil(j / k), 1-based: f_1 is the farthest
        f = ray.fixed[t - 1]
        u = slots[j + 1].z - f
        v = z0 - f
        if sign(norm2(v)) == 0:
            raise Undefined(f"omega_{ray_index}{j}: z_i0 = f (the fixed point lies on C, p = 1 "
                            "and F_c the centre of the minimum enclosing circle of F): the "
                            "angle f z_i(j+1), f z_i0 is undefined")
        lines = [(a, b) for x, a in enumerate(pts) for b in pts[x + 1:]]
        found = None
        for p in range(p_start, p_max + 1):
            wdir = rotate_towards(u, v, p, angle_reading) if p > 1 else v
            om = f + wdir * sqrt(r2 / norm2(wdir))
            if not any(_line_through(a, b, om) for a, b in lines):
                found = (wdir, om)
                break
        if found is None:
            raise Undefined(f"omega_{ray_index}{j}: every p <= {p_max} lies on a line of L_ij")
        wdir, om = found
        z = ray_circle(f, wdir, fc, circle_r2)[-1]
        slots[j] = Slot(ray_index, j, sense, z, om, f)
        pts.append(om)
    return [slots[j] for j in sorted(slots)]


def suitability(robots: Sequence[Point], slots: Sequence[Slot], circle: tuple[Point, Real]
                ) -> bool:
    """c1 / c2 of Section 5.3.2 (line 1830): every robot on C lies on one of ``slots`` (the
    caller passes the slots of c1, or those with ``j <= beta_i k / 2`` on both sides for c2)."""
    fc, r2 = circle
    for r in robots:
        if not on_circle(fc, r2, r):
            continue
        if not any(s.z == r for s in slots):
            return False
    return True
