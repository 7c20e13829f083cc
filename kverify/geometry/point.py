"""Exact points and vectors of the plane (coordinates are ``mpq`` or :class:`~kverify.numbers.Alg`).

Examples
--------
>>> from kverify.numbers import Q
>>> p = Point(Q(1), Q(2)); q = Point(Q(4), Q(6))
>>> norm2(q - p)
mpq(25,1)
>>> cross(Point(Q(1), Q(0)), Point(Q(0), Q(1)))
mpq(1,1)
"""

from __future__ import annotations

from typing import Iterator

from ..numbers import Q, Real, as_real, coarse_key, sign, sqrt, to_str

__all__ = ["Point", "Vector", "ORIGIN", "dot", "cross", "norm2", "norm", "midpoint", "pt"]


class Point:
    """An exact point (also used as a vector). Immutable and hashable."""

    __slots__ = ("x", "y", "_h")

    def __init__(self, x: Real, y: Real) -> None:
        self.x = x
        self.y = y
        self._h: int | None = None

    def __add__(self, o: "Point") -> "Point":
        return Point(self.x + o.x, self.y + o.y)

    def __sub__(self, o: "Point") -> "Point":
        return Point(self.x - o.x, self.y - o.y)

    def __neg__(self) -> "Point":
        return Point(-self.x, -self.y)

    def __mul__(self, s: object) -> "Point":
        s = as_real(s)
        return Point(self.x * s, self.y * s)

    __rmul__ = __mul__

    def __truediv__(self, s: object) -> "Point":
        s = as_real(s)
        return Point(self.x / s, self.y / s)

    def __eq__(self, o: object) -> bool:
        if not isinstance(o, Point):
            return NotImplemented
        return sign(self.x - o.x) == 0 and sign(self.y - o.y) == 0

    def __hash__(self) -> int:
        # floor(2^16 x), floor(2^16 y): exact, shared by equal points, and cheap for algebraic
        # coordinates (no minimal polynomial is ever computed to hash a position)
        if self._h is None:
            self._h = hash((coarse_key(self.x), coarse_key(self.y)))
        return self._h

    def __iter__(self) -> Iterator[Real]:
        yield self.x
        yield self.y

    def __repr__(self) -> str:
        return f"Point({to_str(self.x)}, {to_str(self.y)})"

    def __reduce__(self) -> tuple[type["Point"], tuple[Real, Real]]:
        return (Point, (self.x, self.y))

    def strs(self) -> list[str]:
        """The coordinates as exact strings (the file format)."""
        return [to_str(self.x), to_str(self.y)]

    def is_rational(self) -> bool:
        from ..numbers import is_rational

        return is_rational(self.x) and is_rational(self.y)


Vector = Point
ORIGIN = Point(Q(0), Q(0))


def pt(x: object, y: object) -> Point:
    """Shorthand: a point from ints, Fractions, mpq or Alg values."""
    return Point(as_real(x), as_real(y))


def dot(u: Point, v: Point) -> Real:
    """``u . v``."""
    return u.x * v.x + u.y * v.y


def cross(u: Point, v: Point) -> Real:
    """``u x v`` (z-component): positive when ``v`` is counter-clockwise from ``u``."""
    return u.x * v.y - u.y * v.x


def norm2(u: Point) -> Real:
    """Squared Euclidean length (exact, no root)."""
    return u.x * u.x + u.y * u.y


def norm(u: Point) -> Real:
    """Euclidean length (a square root; rational when possible)."""
    return sqrt(norm2(u))


def midpoint(p: Point, q: Point) -> Point:
    """The midpoint of ``pq``."""
    half = Q(1, 2)
    return Point((p.x + q.x) * half, (p.y + q.y) * half)
