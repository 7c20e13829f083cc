"""Exact isometries of the plane: rotations, reflections, translations, and their compositions.

An :class:`Isometry` is ``x -> M x + t`` with ``M`` an exact orthogonal matrix. Reflections in
lines with rational directions and rotations by angles with exact cosine and sine (Pythagorean
triples, ``(1/2, sqrt(3)/2)``) stay exact.

Examples
--------
>>> from kverify.geometry.point import pt
>>> from kverify.numbers import Q
>>> r = rotation(pt(0, 0), Q(0), Q(1))        # quarter turn
>>> r.apply(pt(1, 0))
Point(0, 1)
>>> m = reflection(pt(0, 0), pt(1, 1))        # the line y = x
>>> m.apply(pt(2, 5))
Point(5, 2)
>>> (m @ m).is_identity()
True
"""

from __future__ import annotations

from dataclasses import dataclass

from ..numbers import Q, Real, sign
from .point import Point, norm2

__all__ = ["Isometry", "identity", "rotation", "reflection", "translation", "scaling"]


@dataclass(frozen=True, eq=False)
class Isometry:
    """``p -> (a x + b y + tx, c x + d y + ty)``; ``(a, b, c, d)`` orthogonal (or a similarity)."""

    a: Real
    b: Real
    c: Real
    d: Real
    tx: Real
    ty: Real

    def apply(self, p: Point) -> Point:
        """The image of ``p``."""
        return Point(self.a * p.x + self.b * p.y + self.tx, self.c * p.x + self.d * p.y + self.ty)

    __call__ = apply

    def linear(self, v: Point) -> Point:
        """The image of the vector ``v`` (no translation)."""
        return Point(self.a * v.x + self.b * v.y, self.c * v.x + self.d * v.y)

    def __matmul__(self, o: "Isometry") -> "Isometry":
        """Composition ``self o o`` (apply ``o`` first)."""
        return Isometry(self.a * o.a + self.b * o.c, self.a * o.b + self.b * o.d,
                        self.c * o.a + self.d * o.c, self.c * o.b + self.d * o.d,
                        self.a * o.tx + self.b * o.ty + self.tx,
                        self.c * o.tx + self.d * o.ty + self.ty)

    def det(self) -> Real:
        return self.a * self.d - self.b * self.c

    def inverse(self) -> "Isometry":
        det = self.det()
        a, b, c, d = self.d / det, -self.b / det, -self.c / det, self.a / det
        return Isometry(a, b, c, d, -(a * self.tx + b * self.ty), -(c * self.tx + d * self.ty))

    def is_reflection(self) -> bool:
        """True for orientation-reversing maps (det < 0)."""
        return sign(self.det()) < 0

    def is_identity(self) -> bool:
        return all(sign(v) == 0 for v in (self.a - 1, self.b, self.c, self.d - 1, self.tx, self.ty))

    def __eq__(self, o: object) -> bool:
        if not isinstance(o, Isometry):
            return NotImplemented
        return all(sign(x - y) == 0 for x, y in zip(self._vals(), o._vals()))

    def __hash__(self) -> int:
        return hash(self._vals())

    def _vals(self) -> tuple[Real, ...]:
        return (self.a, self.b, self.c, self.d, self.tx, self.ty)


def identity() -> Isometry:
    one, zero = Q(1), Q(0)
    return Isometry(one, zero, zero, one, zero, zero)


def translation(v: Point) -> Isometry:
    one, zero = Q(1), Q(0)
    return Isometry(one, zero, zero, one, v.x, v.y)


def rotation(centre: Point, cos: Real, sin: Real) -> Isometry:
    """Counter-clockwise rotation about ``centre`` by the angle with ``cos``, ``sin`` (exact)."""
    if sign(cos * cos + sin * sin - 1) != 0:
        raise ValueError("cos^2 + sin^2 must be exactly 1")
    tx = centre.x - (cos * centre.x - sin * centre.y)
    ty = centre.y - (sin * centre.x + cos * centre.y)
    return Isometry(cos, -sin, sin, cos, tx, ty)


def reflection(point: Point, direction: Point) -> Isometry:
    """Reflection in the line through ``point`` with ``direction`` (any nonzero length)."""
    n2 = norm2(direction)
    if sign(n2) == 0:
        raise ValueError("zero direction")
    dx, dy = direction.x, direction.y
    a = (dx * dx - dy * dy) / n2
    b = 2 * dx * dy / n2
    m = Isometry(a, b, b, -a, Q(0), Q(0))
    img = m.apply(point)
    return Isometry(a, b, b, -a, point.x - img.x, point.y - img.y)


def scaling(centre: Point, factor: Real) -> Isometry:
    """Homothety about ``centre`` (a similarity, not an isometry; for invariance tests)."""
    zero = Q(0)
    return Isometry(factor, zero, zero, factor, centre.x * (1 - factor), centre.y * (1 - factor))
