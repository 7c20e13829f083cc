"""Exact geometric predicates: each returns a three-valued sign (-1, 0, 1) or a bool.

Predicates are kept apart from constructions (CGAL's habit): nothing here builds a new point
with a square root. Angles are compared with half-planes and signs of cross products, never
with trigonometry.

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

from ..numbers import Real, sign
from .point import Point, cross, dot, norm2

__all__ = ["orient", "compare_dist", "side_of_circle", "on_circle", "half_plane", "angle_cmp",
           "angle_sort_key", "compare_angles", "on_segment", "segments_intersect", "collinear",
           "same_direction", "point_on_ray", "sign_of"]


def sign_of(x: Real) -> int:
    """Alias of :func:`kverify.numbers.sign`."""
    return sign(x)


def orient(p: Point, q: Point, r: Point) -> int:
    """Orientation of ``(p, q, r)``: 1 counter-clockwise, -1 clockwise, 0 collinear."""
    return sign(cross(q - p, r - p))


def collinear(p: Point, q: Point, r: Point) -> bool:
    """True when the three points lie on one line."""
    return orient(p, q, r) == 0


def compare_dist(c: Point, p: Point, q: Point) -> int:
    """Sign of ``|cp| - |cq|`` (exact, compares squared distances)."""
    return sign(norm2(p - c) - norm2(q - c))


def side_of_circle(c: Point, r2: Real, p: Point) -> int:
    """Sign of ``|cp|^2 - r2``: -1 inside, 0 on, 1 outside the circle of centre c, radius^2 r2."""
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


def on_segment(p: Point, a: Point, b: Point) -> bool:
    """True when ``p`` lies on the closed segment ``ab``."""
    if orient(a, b, p) != 0:
        return False
    return sign(dot(p - a, p - b)) <= 0


def segments_intersect(a: Point, b: Point, c: Point, d: Point) -> bool:
    """True when the closed segments ``ab`` and ``cd`` share a point (degenerate ones too)."""
    o1, o2 = orient(a, b, c), orient(a, b, d)
    o3, o4 = orient(c, d, a), orient(c, d, b)
    if o1 * o2 < 0 and o3 * o4 < 0:
        return True
    return (on_segment(c, a, b) or on_segment(d, a, b) or on_segment(a, c, d)
            or on_segment(b, c, d))
