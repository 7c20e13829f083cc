"""Exact geometric predicates: each returns a three-valued sign (-1, 0, 1) or a bool.

Predicates are kept apart from constructions (CGAL's habit): nothing here builds a new point
with a square root. Angles are compared with half-planes and signs of cross products, never
with trigonometry.

Floating-point filter
---------------------
:func:`orient`, :func:`compare_dist`, :func:`side_of_circle` and the dot-product sign inside
:func:`on_segment` (hence :func:`segments_intersect`) first try a static float filter
(Fortune and Van Wyk 1993; Shewchuk 1997) and call the unchanged exact code (``*_exact``) when
it cannot decide. A float never decides a sign on its own: the filter answers only when the
float value exceeds a rigorous bound on its error, so the results are identical to the exact
predicates on every input.

Derivation. :func:`kverify.numbers.filter.enclose` gives each coordinate ``X`` as floats
``(x, e)`` with ``|X - x| <= e`` and ``x = 0`` or ``1e-150 <= |x| <= 1e150``. Let
``U = 2**-52``: a float operation with a normal result ``r`` errs by at most ``U |r|``
(``u / (1 - u) <= U`` for ``u = 2**-53``, round to nearest). Every filtered predicate is
``s1 a1 b1 + s2 a2 b2 (+ ...)`` with signs ``s_i`` and factors that are differences of
coordinates (or, for :func:`side_of_circle`, the input ``r2``):

1. ``a = fl(X1 - X2)`` has ``|A - a| <= E_a = e1 + e2 + U |a|`` (a subnormal difference is exact).
2. ``m = fl(a b)`` has ``|A B - m| <= E_m = E_a |b| + |a| E_b + E_a E_b + U |m|``, since
   ``|AB - ab| <= E_a (|b| + E_b) + |a| E_b``.
3. ``t = fl(m1 +- m2)`` has ``|T - t| <= E_m1 + E_m2 + U |t|``; likewise for more terms.
4. The computed bound ``E`` is itself rounded (fewer than 40 operations, each losing at most a
   factor ``1 - u``), and products of tiny quantities may underflow: bounded by magnitudes
   ``<= 2**502`` at the first level, the absolute underflow losses total less than ``2**-568``.
   So ``B = E (1 + 2**-40) + 2**-560`` bounds the true error and ``|t| > B`` proves
   ``sign(T) = sign(t)``. Otherwise (in particular for every exact zero) the exact code runs.
   Any non-finite float (impossible with the magnitude limits) also falls back.

Rational inputs. When all six coordinates of :func:`orient` or of the dot sign are ``mpq``,
the sign is computed exactly with inline ``mpq`` arithmetic instead (no float at all): about
1.1 us against 1.2 us for the warm filter and 1.4 us for the exact code that builds Points.

The counters of :data:`kverify.numbers.filter.FILTER_STATS` record filter decisions and
fallbacks; ``KVERIFY_NO_FILTER=1`` at import switches the filter off (benchmarks).

Examples
--------
>>> from kverify.geometry.point import pt
>>> orient(pt(0, 0), pt(1, 0), pt(0, 1))
1
>>> angle_cmp(pt(1, 0), pt(-1, -1))   # 0 degrees before 225 degrees
-1
>>> compare_angles(pt(1, 0), pt(1, 1), pt(1, 0), pt(0, 1))   # 45 degrees < 90 degrees
-1
"""

from __future__ import annotations

from functools import cmp_to_key

from ..numbers import Alg, Real, mpq, sign
from ..numbers import filter as _flt
from ..numbers.filter import FILTER_STATS, enclose
from .point import Point, cross, dot, norm2

__all__ = ["orient", "compare_dist", "side_of_circle", "on_circle", "half_plane", "angle_cmp",
           "angle_sort_key", "compare_angles", "on_segment", "segments_intersect", "collinear",
           "same_direction", "point_on_ray", "orient_exact", "compare_dist_exact",
           "side_of_circle_exact", "on_segment_exact", "segments_intersect_exact",
           "dot_sign_exact"]

_U = _flt.U
_SAFETY = _flt.SAFETY
_FLOOR = 2.0 ** -560
_INF = float("inf")
_MPQ = type(mpq(0))


def orient_exact(p: Point, q: Point, r: Point) -> int:
    """Orientation of ``(p, q, r)`` by exact arithmetic only (the reference for :func:`orient`)."""
    return sign(cross(q - p, r - p))


Enclosed = tuple[float, float]
"""A float ``x`` and a bound ``e`` with ``|X - x| <= e`` (see the module docstring)."""


def _enclose_all(*xs: Real) -> list[Enclosed] | None:
    """The enclosures of ``xs``, or None when one of them has none."""
    out = []
    for x in xs:
        f = enclose(x)
        if f is None:
            return None
        out.append(f)
    return out


def _diff(x: Enclosed, y: Enclosed) -> Enclosed:
    """Step 1 of the derivation: ``a = fl(X - Y)`` and ``E_a = e_x + e_y + U |a|``."""
    a = x[0] - y[0]
    return a, x[1] + y[1] + _U * abs(a)


def _two_products(a1: Enclosed, b1: Enclosed, a2: Enclosed, b2: Enclosed, s: int) -> int:
    """Sign of ``A1 B1 + s A2 B2`` (``s`` = 1 or -1) proved by the float filter (steps 2-4),
    or 0 when undecided: the one filter of :func:`orient` and the dot sign."""
    (x1, e1), (y1, f1), (x2, e2), (y2, f2) = a1, b1, a2, b2
    m1 = x1 * y1
    m2 = x2 * y2
    t = m1 + m2 if s > 0 else m1 - m2
    return _decide(t, e1 * abs(y1) + abs(x1) * f1 + e1 * f1 + _U * abs(m1)
                   + e2 * abs(y2) + abs(x2) * f2 + e2 * f2 + _U * abs(m2) + _U * abs(t))


def _orient_float(p: Point, q: Point, r: Point) -> int:
    """Sign of ``cross(q - p, r - p)`` proved by the float filter, or 0 when undecided."""
    e = _enclose_all(p.x, q.x, r.x, p.y, q.y, r.y)
    if e is None:
        return 0
    P, Q_, R, P2, Q2, R2 = e
    return _two_products(_diff(Q_, P), _diff(R2, P2), _diff(Q2, P2), _diff(R, P), -1)


def _same(u: Real, v: Real) -> bool:
    """True only if ``u == v`` is proved cheaply: one object, equal rationals, equal q2 parts.

    False means "not proved" (the values may still be equal).
    """
    if u is v:
        return True
    if type(u) is _MPQ:
        return type(v) is _MPQ and u == v
    return (type(u) is Alg and type(v) is Alg and u.op == "q2" and v.op == "q2"
            and u.d == v.d and u.a == v.a and u.b == v.b)


def _orient_zero(p: Point, q: Point, r: Point) -> bool:
    """True only if ``cross(q - p, r - p) = 0`` is proved from equal coordinates.

    With ``a = q - p`` and ``b = r - p`` the cross product ``a_x b_y - a_y b_x`` is zero when each
    product has a zero factor, or when ``q = r`` (a standing robot's path is ``(pos, pos)``).
    """
    if _same(q.x, r.x) and _same(q.y, r.y):
        return True
    return ((_same(q.x, p.x) or _same(r.y, p.y)) and (_same(q.y, p.y) or _same(r.x, p.x)))


def orient(p: Point, q: Point, r: Point) -> int:
    """Orientation of ``(p, q, r)``: 1 counter-clockwise, -1 clockwise, 0 collinear.

    Filtered (module docstring): equal to :func:`orient_exact` on every input. Six rational
    coordinates go through inline exact ``mpq`` arithmetic (no float: counted as
    ``orient_rational``; faster than both the filter and the Point-building exact code). When
    the float filter cannot decide, a zero proved by equal coordinates (:func:`_orient_zero`,
    counted as ``orient_zero``) is returned before the exact code runs.
    """
    if _flt.ENABLED:
        px, py, qx, qy, rx, ry = p.x, p.y, q.x, q.y, r.x, r.y
        if (type(px) is _MPQ and type(py) is _MPQ and type(qx) is _MPQ and type(qy) is _MPQ
                and type(rx) is _MPQ and type(ry) is _MPQ):
            FILTER_STATS["orient_rational"] += 1
            t = (qx - px) * (ry - py) - (qy - py) * (rx - px)  # exact rational arithmetic
            return (t > 0) - (t < 0)
        s = _orient_float(p, q, r)
        if s:
            FILTER_STATS["orient_filter"] += 1
            return s
        if _orient_zero(p, q, r):
            FILTER_STATS["orient_zero"] += 1
            return 0
        FILTER_STATS["orient_exact"] += 1
    return sign(cross(q - p, r - p))


def collinear(p: Point, q: Point, r: Point) -> bool:
    """True when the three points lie on one line."""
    return orient(p, q, r) == 0


def compare_dist_exact(c: Point, p: Point, q: Point) -> int:
    """:func:`compare_dist` by exact arithmetic only."""
    return sign(norm2(p - c) - norm2(q - c))


def _norm2_float(c: Point, p: Point) -> tuple[float, float] | None:
    """Float ``|p - c|^2`` and its error bound before the final rounding (steps 1-3), or None."""
    e = _enclose_all(c.x, p.x, c.y, p.y)
    if e is None:
        return None
    C, P, C2, P2 = e
    dx, edx = _diff(P, C)
    dy, edy = _diff(P2, C2)
    mx, my = dx * dx, dy * dy
    n = mx + my
    adx, ady = abs(dx), abs(dy)
    return n, (2.0 * edx * adx + edx * edx + _U * mx + 2.0 * edy * ady + edy * edy + _U * my
               + _U * n)


def _decide(t: float, e: float) -> int:
    """Sign of ``t`` when ``|t|`` exceeds the final bound ``e (1 + 2**-40) + 2**-560``, else 0."""
    b = e * _SAFETY + _FLOOR
    if b == _INF:
        return 0
    return 1 if t > b else -1 if t < -b else 0


def _difference_sign(a: Enclosed | None, b: Enclosed | None) -> int:
    """Sign of ``A - B`` proved by the float filter from two floats with error bounds (before
    the final rounding), or 0 when undecided or when either is missing."""
    if a is None or b is None:
        return 0
    t = a[0] - b[0]
    return _decide(t, a[1] + b[1] + _U * abs(t))


def compare_dist(c: Point, p: Point, q: Point) -> int:
    """Sign of ``|cp| - |cq|`` (exact, compares squared distances; filtered, same results)."""
    if _flt.ENABLED:
        s = _difference_sign(_norm2_float(c, p), _norm2_float(c, q))
        if s:
            FILTER_STATS["compare_dist_filter"] += 1
            return s
        FILTER_STATS["compare_dist_exact"] += 1
    return sign(norm2(p - c) - norm2(q - c))


def side_of_circle_exact(c: Point, r2: Real, p: Point) -> int:
    """:func:`side_of_circle` by exact arithmetic only."""
    return sign(norm2(p - c) - r2)


def side_of_circle(c: Point, r2: Real, p: Point) -> int:
    """Sign of ``|cp|^2 - r2``: -1 inside, 0 on, 1 outside the circle of centre c, radius^2 r2.

    Filtered (module docstring): equal to :func:`side_of_circle_exact` on every input.
    """
    if _flt.ENABLED:
        s = _difference_sign(_norm2_float(c, p), enclose(r2))
        if s:
            FILTER_STATS["side_of_circle_filter"] += 1
            return s
        FILTER_STATS["side_of_circle_exact"] += 1
    return sign(norm2(p - c) - r2)


def on_circle(c: Point, r2: Real, p: Point) -> bool:
    """True when ``p`` lies exactly on the circle."""
    return side_of_circle(c, r2, p) == 0


def half_plane(v: Point) -> int:
    """0 for angles in [0, pi) and 1 for [pi, 2 pi); the zero vector raises ValueError."""
    sy = sign(v.y)
    if sy > 0:
        return 0
    if sy < 0:
        return 1
    sx = sign(v.x)
    if sx == 0:
        raise ValueError("the zero vector has no angle")
    return 0 if sx > 0 else 1


def angle_cmp(u: Point, v: Point) -> int:
    """Compare the polar angles of ``u`` and ``v`` in [0, 2 pi) (counter-clockwise from +x)."""
    hu, hv = half_plane(u), half_plane(v)
    if hu != hv:
        return -1 if hu < hv else 1
    return -sign(cross(u, v))


angle_sort_key = cmp_to_key(angle_cmp)
"""Sort key ordering vectors by polar angle, exactly."""


def same_direction(u: Point, v: Point) -> bool:
    """True when nonzero ``u`` and ``v`` point the same way."""
    return sign(cross(u, v)) == 0 and sign(dot(u, v)) > 0


def point_on_ray(o: Point, d: Point, p: Point) -> bool:
    """True when ``p`` lies on the closed ray from ``o`` in direction ``d``."""
    w = p - o
    return sign(cross(d, w)) == 0 and sign(dot(d, w)) >= 0


def compare_angles(u1: Point, v1: Point, u2: Point, v2: Point) -> int:
    """Compare the unsigned angles ``angle(u1, v1)`` and ``angle(u2, v2)`` in [0, pi].

    Exact: compares cosines via ``(u.v) |u2||v2|`` against ``(u2.v2) |u||v|`` with signs handled
    before squaring, so no square root is taken.
    """
    d1, d2 = dot(u1, v1), dot(u2, v2)
    s1, s2 = sign(d1), sign(d2)
    # cos1 > cos2  <=>  angle1 < angle2
    if s1 != s2:
        return -1 if s1 > s2 else 1
    if s1 == 0:
        return 0
    lhs = d1 * d1 * norm2(u2) * norm2(v2)
    rhs = d2 * d2 * norm2(u1) * norm2(v1)
    c = sign(lhs - rhs)  # |cos1| vs |cos2|
    return -c if s1 > 0 else c


def dot_sign_exact(p: Point, a: Point, b: Point) -> int:
    """Sign of ``(p - a) . (p - b)`` by exact arithmetic only."""
    return sign(dot(p - a, p - b))


def _dot_float(p: Point, a: Point, b: Point) -> int:
    """Sign of ``(p - a) . (p - b)`` proved by the float filter, or 0 when undecided."""
    e = _enclose_all(p.x, a.x, b.x, p.y, a.y, b.y)
    if e is None:
        return 0
    P, A, B, P2, A2, B2 = e
    return _two_products(_diff(P, A), _diff(P, B), _diff(P2, A2), _diff(P2, B2), 1)


def _dot_sign(p: Point, a: Point, b: Point) -> int:
    """Sign of ``(p - a) . (p - b)``: filtered, falling back to :func:`dot_sign_exact`."""
    if _flt.ENABLED:
        px, py, ax, ay, bx, by = p.x, p.y, a.x, a.y, b.x, b.y
        if (type(px) is _MPQ and type(py) is _MPQ and type(ax) is _MPQ and type(ay) is _MPQ
                and type(bx) is _MPQ and type(by) is _MPQ):
            FILTER_STATS["dot_rational"] += 1
            t = (px - ax) * (px - bx) + (py - ay) * (py - by)  # exact rational arithmetic
            return (t > 0) - (t < 0)
        s = _dot_float(p, a, b)
        if s:
            FILTER_STATS["dot_filter"] += 1
            return s
        FILTER_STATS["dot_exact"] += 1
    return sign(dot(p - a, p - b))


def on_segment_exact(p: Point, a: Point, b: Point) -> bool:
    """:func:`on_segment` by exact arithmetic only."""
    if orient_exact(a, b, p) != 0:
        return False
    return sign(dot(p - a, p - b)) <= 0


def on_segment(p: Point, a: Point, b: Point) -> bool:
    """True when ``p`` lies on the closed segment ``ab`` (filtered; same results as exact)."""
    if orient(a, b, p) != 0:
        return False
    return _dot_sign(p, a, b) <= 0


def segments_intersect_exact(a: Point, b: Point, c: Point, d: Point) -> bool:
    """:func:`segments_intersect` by exact arithmetic only (the original code)."""
    o1, o2 = orient_exact(a, b, c), orient_exact(a, b, d)
    o3, o4 = orient_exact(c, d, a), orient_exact(c, d, b)
    if o1 * o2 < 0 and o3 * o4 < 0:
        return True
    return (on_segment_exact(c, a, b) or on_segment_exact(d, a, b) or on_segment_exact(a, c, d)
            or on_segment_exact(b, c, d))


def segments_intersect(a: Point, b: Point, c: Point, d: Point) -> bool:
    """True when the closed segments ``ab`` and ``cd`` share a point (degenerate ones too).

    The four orientations are computed once: ``on_segment(c, a, b)`` is
    ``orient(a, b, c) == 0 and (c - a).(c - b) <= 0``, so reusing ``o1`` ... ``o4`` gives the
    same answer as :func:`segments_intersect_exact` without recomputing them. With the filter
    switched off (``KVERIFY_NO_FILTER=1``) the original code runs.
    """
    if not _flt.ENABLED:
        return segments_intersect_exact(a, b, c, d)
    o1, o2 = orient(a, b, c), orient(a, b, d)
    o3, o4 = orient(c, d, a), orient(c, d, b)
    if o1 * o2 < 0 and o3 * o4 < 0:
        return True
    return ((o1 == 0 and _dot_sign(c, a, b) <= 0) or (o2 == 0 and _dot_sign(d, a, b) <= 0)
            or (o3 == 0 and _dot_sign(a, c, d) <= 0) or (o4 == 0 and _dot_sign(b, c, d) <= 0))
