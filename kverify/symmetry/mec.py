"""The minimum enclosing circle, exactly (Welzl 1991, iterative move-to-front form).

The centre of the minimum enclosing circle of rational points is rational (a midpoint or a
circumcentre) and so is its squared radius; every in-circle test is an exact sign
(:func:`kverify.geometry.side_of_circle`). Deterministic: the points are shuffled with a fixed
seed before the expected-linear-time loop.

Examples
--------
>>> from kverify.geometry import pt
>>> minimum_enclosing_circle([pt(0, 0), pt(4, 0), pt(1, 1)])
(Point(2, 0), mpq(4,1))
>>> minimum_enclosing_circle([pt(0, 0), pt(2, 0), pt(1, 2)])[1]
mpq(25,16)
"""

from __future__ import annotations

import random
from typing import Sequence

from ..geometry import Point, cross, midpoint, norm2, side_of_circle
from ..numbers import Q, Real, sign
from ..numbers.order import ExactKey

__all__ = ["minimum_enclosing_circle", "circumcircle"]


def _two(p: Point, q: Point) -> tuple[Point, Real]:
    c = midpoint(p, q)
    return c, norm2(p - c)


def circumcircle(a: Point, b: Point, c: Point) -> tuple[Point, Real]:
    """The circle through three points; for collinear ones, the circle on the farthest pair."""
    bx, by = b.x - a.x, b.y - a.y
    cx, cy = c.x - a.x, c.y - a.y
    d = 2 * cross(b - a, c - a)
    if sign(d) == 0:
        pairs = [(a, b), (a, c), (b, c)]
        far = max(pairs, key=lambda pq: ExactKey(norm2(pq[0] - pq[1])))
        return _two(*far)
    b2, c2 = bx * bx + by * by, cx * cx + cy * cy
    ux = (cy * b2 - by * c2) / d
    uy = (bx * c2 - cx * b2) / d
    centre = Point(a.x + ux, a.y + uy)
    return centre, ux * ux + uy * uy


def _outside(circle: tuple[Point, Real], p: Point) -> bool:
    return side_of_circle(circle[0], circle[1], p) > 0


def minimum_enclosing_circle(points: Sequence[Point], seed: int = 0
                             ) -> tuple[Point, Real] | None:
    """``(centre, squared radius)`` of the smallest circle containing ``points`` (None if empty)."""
    pts = list(dict.fromkeys(points))
    if not pts:
        return None
    random.Random(seed).shuffle(pts)
    circle: tuple[Point, Real] = (pts[0], Q(0))
    for i, p in enumerate(pts):
        if not _outside(circle, p):
            continue
        circle = (p, Q(0))
        for j in range(i):
            q = pts[j]
            if not _outside(circle, q):
                continue
            circle = _two(p, q)
            for r in pts[:j]:
                if _outside(circle, r):
                    circle = circumcircle(p, q, r)
    return circle
