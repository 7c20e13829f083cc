"""Exact constructions: new points from old ones (square roots where the geometry needs them).

Every function returns exact points; intersection functions return a list ordered along the
given direction (or empty), never a float.

Examples
--------
>>> from kverify.geometry.point import pt
>>> from kverify.numbers import Q, to_str
>>> [p.strs() for p in line_circle(pt(-5, 0), pt(1, 0), pt(0, 0), Q(4))]
[['-2', '0'], ['2', '0']]
>>> [p.strs() for p in tangent_points(pt(2, 0), pt(0, 0), Q(1))]
[['1/2', '-sqrt(3)/2'], ['1/2', 'sqrt(3)/2']]
"""

from __future__ import annotations

from typing import Sequence

from ..numbers import Q, Real, as_real, sign, sqrt
from .point import Point, cross, dot, norm, norm2

__all__ = ["centroid", "line_circle", "ray_circle", "segment_circle", "circle_circle",
           "tangent_points", "bisector_direction", "perpendicular_foot", "line_intersection",
           "segment_intersection", "point_along", "unit", "rotate_vector", "project_to_circle"]


def centroid(points: Sequence[Point]) -> Point:
    """The centre of gravity of a finite nonempty point set (``F_c`` for the fixed points)."""
    if not points:
        raise ValueError("centroid of an empty set")
    n = Q(len(points))
    sx: Real = Q(0)
    sy: Real = Q(0)
    for p in points:
        sx = sx + p.x
        sy = sy + p.y
    return Point(sx / n, sy / n)


def line_circle(p: Point, d: Point, c: Point, r2: Real) -> list[Point]:
    """Intersections of the line ``p + t d`` with the circle (centre c, radius^2 r2), by t."""
    w = p - c
    a = norm2(d)
    b = dot(w, d)
    disc = b * b - a * (norm2(w) - r2)
    s = sign(disc)
    if s < 0:
        return []
    if s == 0:
        return [p + d * (-b / a)]
    root = sqrt(disc)
    return [p + d * ((-b - root) / a), p + d * ((-b + root) / a)]


def _param(p: Point, d: Point, q: Point) -> Real:
    return dot(q - p, d) / norm2(d)


def ray_circle(p: Point, d: Point, c: Point, r2: Real) -> list[Point]:
    """Intersections of the closed ray from ``p`` in direction ``d`` with the circle, nearest first."""
    return [q for q in line_circle(p, d, c, r2) if sign(_param(p, d, q)) >= 0]


def segment_circle(a: Point, b: Point, c: Point, r2: Real) -> list[Point]:
    """Intersections of the closed segment ``ab`` with the circle, ordered from ``a``."""
    d = b - a
    return [q for q in line_circle(a, d, c, r2)
            if sign(_param(a, d, q)) >= 0 and sign(_param(a, d, q) - 1) <= 0]


def circle_circle(c1: Point, r1sq: Real, c2: Point, r2sq: Real) -> list[Point]:
    """Intersections of two circles (given by squared radii); empty for concentric circles."""
    d = c2 - c1
    dd = norm2(d)
    if sign(dd) == 0:
        return []
    a = (r1sq - r2sq + dd) / (2 * dd)       # foot = c1 + a d
    h2 = r1sq / dd - a * a                   # (h/|d|)^2
    s = sign(h2)
    foot = c1 + d * a
    if s < 0:
        return []
    if s == 0:
        return [foot]
    h = sqrt(h2)
    perp = Point(-d.y, d.x)
    return [foot + perp * h, foot - perp * h]


def tangent_points(p: Point, c: Point, r2: Real) -> list[Point]:
    """Points where the tangents from ``p`` touch the circle; left of ``c - p`` first.

    Empty when ``p`` is strictly inside, ``[p]`` when on the circle.
    """
    w = p - c
    dd = norm2(w)
    s = sign(dd - r2)
    if s < 0:
        return []
    if s == 0:
        return [p]
    # touching point t = c + (r2/dd) w +- (r sqrt(dd - r2)/dd) perp(w)
    k = sqrt(r2 * (dd - r2)) / dd
    base = c + w * (r2 / dd)
    perp = Point(-w.y, w.x)
    first, second = base - perp * k, base + perp * k
    # order: the tangent point to the left of the direction p -> c first
    if sign(cross(c - p, first - p)) < 0:
        first, second = second, first
    return [first, second]


def unit(v: Point) -> Point:
    """``v / |v|`` (square root of the squared length, rational when possible)."""
    return v / norm(v)


def bisector_direction(u: Point, v: Point) -> Point:
    """A direction of the internal bisector of the angle between nonzero ``u`` and ``v``.

    Returns ``u |v| + v |u|`` (a positive multiple of ``u/|u| + v/|v|``); for opposite vectors
    the perpendicular ``(-u.y, u.x)`` rotated counter-clockwise from ``u``.
    """
    w = u * norm(v) + v * norm(u)
    if sign(w.x) == 0 and sign(w.y) == 0:
        return Point(-u.y, u.x)
    return w


def rotate_vector(v: Point, cos: Real, sin: Real) -> Point:
    """Rotate ``v`` counter-clockwise by the angle with the given exact cosine and sine."""
    return Point(v.x * cos - v.y * sin, v.x * sin + v.y * cos)


def perpendicular_foot(p: Point, a: Point, d: Point) -> Point:
    """The foot of the perpendicular from ``p`` to the line ``a + t d``."""
    return a + d * _param(a, d, p)


def line_intersection(p: Point, d: Point, q: Point, e: Point) -> Point | None:
    """The intersection of lines ``p + t d`` and ``q + s e``; None if parallel."""
    den = cross(d, e)
    if sign(den) == 0:
        return None
    t = cross(q - p, e) / den
    return p + d * t


def segment_intersection(a: Point, b: Point, c: Point, d: Point) -> Point | None:
    """The single crossing point of segments ``ab`` and ``cd``, or None (parallel or apart)."""
    r, s = b - a, d - c
    den = cross(r, s)
    if sign(den) == 0:
        return None
    t = cross(c - a, s) / den
    u = cross(c - a, r) / den
    if sign(t) < 0 or sign(t - 1) > 0 or sign(u) < 0 or sign(u - 1) > 0:
        return None
    return a + r * t


def point_along(a: Point, b: Point, dist: object) -> Point:
    """The point at distance ``dist`` from ``a`` towards ``b`` (may lie beyond ``b``)."""
    d = b - a
    return a + d * (as_real(dist) / norm(d))


def project_to_circle(p: Point, c: Point, r: Real) -> Point:
    """The point of the circle (centre ``c``, radius ``r``) on the ray from ``c`` through ``p``."""
    return c + (p - c) * (r / norm(p - c))
