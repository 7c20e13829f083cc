"""Lattices and patches for exhaustive enumeration, in integer lattice coordinates.

Two lattices are supported, each described by its ring of integers so that every isometry that
matters for the enumeration is exact integer arithmetic:

* ``square``: the Gaussian integers ``Z[i]``; the point ``(a, b)`` is ``a + b i``, the Cartesian
  point ``(a, b)``; the norm is ``a^2 + b^2``; the point group of the lattice is D4 (8 maps).
* ``triangular``: the Eisenstein integers ``Z[w]`` with ``w = exp(i pi / 3)``; the point ``(a, b)``
  is ``a + b w``, the Cartesian point ``(a + b/2, b sqrt(3)/2)`` (coordinates in Q(sqrt 3)); the
  norm is ``a^2 + a b + b^2``; the point group of the lattice is D6 (12 maps), so rotations of
  order 3 and 6 occur.

The *patch* of side ``s`` is the set of cells ``(a, b)`` with ``0 <= a, b < s``: the ``s x s``
square grid, or the ``s x s`` rhombus (angle 60 degrees) of the triangular lattice. A cell is
encoded as the integer ``a * s + b``, so that integer order is the lexicographic order of
``(a, b)``. The *patch group* is the group of lattice isometries that map the patch onto itself:
D4 for the square (order 8), D2 for the rhombus (order 4: the identity, the half turn about its
centre, the reflections in its two diagonals).

Every isometry of the plane is ``z -> u z + t`` or ``z -> u conj(z) + t`` with ``|u| = 1``
(complex numbers; Section 4.2 of the thesis uses isometries in the same sense, seed line 1131).
When it maps a lattice point ``p`` to a lattice point and a lattice vector ``v`` to a lattice
vector ``w`` of the same norm ``N``, then ``u = w conj(v) / N`` (proper) or ``u = w v / N``
(improper): a ring element divided by an integer. :class:`LatticeMap` stores exactly that.

Examples
--------
>>> sq = SQUARE
>>> sq.norm((3, 4))
25
>>> sorted(sq.vectors_of_norm(5))[:3]
[(-2, -1), (-2, 1), (-1, -2)]
>>> TRIANGULAR.norm((1, 1)), TRIANGULAR.mul((0, 1), (0, 1))   # w^2 = w - 1
(3, (-1, 1))
>>> len(SQUARE.point_group()), len(TRIANGULAR.point_group())
(8, 12)
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Iterator

from ..errors import InputError
from ..geometry import Isometry, Point
from ..numbers import Q, Real, sqrt

__all__ = ["Lattice", "LatticeMap", "SQUARE", "TRIANGULAR", "LATTICES", "get_lattice",
           "Cell", "patch_cells", "patch_group", "cell_of"]

Cell = tuple[int, int]


@dataclass(frozen=True)
class Lattice:
    """A planar lattice given by its ring of integers ``Z[g]`` with ``g^2 = t g - q``.

    ``g = i`` (``t = 0, q = 1``) for the square lattice and ``g = exp(i pi/3)``
    (``t = 1, q = 1``) for the triangular one. ``conj(a + b g) = (a + t b) - b g``.
    """

    name: str
    t: int
    q: int
    order: int  # size of the point group (units x {id, conj})

    def mul(self, x: Cell, y: Cell) -> Cell:
        """Product of two ring elements (``g^2 = t g - q``)."""
        a, b = x
        c, d = y
        bd = b * d
        return (a * c - self.q * bd, a * d + b * c + self.t * bd)

    def conj(self, x: Cell) -> Cell:
        """Complex conjugate (the reflection in the real axis)."""
        return (x[0] + self.t * x[1], -x[1])

    def norm(self, x: Cell) -> int:
        """Squared Euclidean length ``z conj(z)`` (an integer)."""
        a, b = x
        return a * a + self.t * a * b + self.q * b * b

    def units(self) -> list[Cell]:
        """The ring elements of norm 1 (4 for the square lattice, 6 for the triangular)."""
        return self.vectors_of_norm(1)

    def vectors_of_norm(self, n: int) -> list[Cell]:
        """All lattice vectors ``(a, b)`` with ``norm = n`` (sorted)."""
        return list(_vectors_of_norm(self.t, self.q, n))

    def point_group(self) -> list["LatticeMap"]:
        """The lattice isometries fixing the origin: ``z -> u z`` and ``z -> u conj(z)``."""
        return [LatticeMap(u, refl, 1) for refl in (False, True) for u in self.units()]

    def to_point(self, c: Cell) -> Point:
        """The exact Cartesian point of a lattice point (Q(sqrt 3) for the triangular lattice)."""
        a, b = c
        if self.t == 0:
            return Point(Q(a), Q(b))
        return Point(Q(a) + Q(b, 2), Q(b, 2) * _sqrt3())

    def cartesian(self, x: Cell, den: int = 1) -> tuple[Real, Real]:
        """Cartesian coordinates of ``x / den`` as a complex number ``(re, im)``, exact."""
        p = self.to_point(x)
        return p.x / den, p.y / den


@lru_cache(maxsize=1)
def _sqrt3() -> Real:
    return sqrt(Q(3))


@lru_cache(maxsize=4096)
def _vectors_of_norm(t: int, q: int, n: int) -> tuple[Cell, ...]:
    bound = 1
    while bound * bound <= 4 * n + 4:
        bound += 1
    out = []
    for a in range(-bound, bound + 1):
        for b in range(-bound, bound + 1):
            if a * a + t * a * b + q * b * b == n:
                out.append((a, b))
    return tuple(sorted(out))


@dataclass(frozen=True)
class LatticeMap:
    """The linear map ``z -> (u / den) z`` (or ``(u / den) conj(z)`` when ``reflect``).

    ``u`` is a ring element; ``u / den`` has modulus 1, so the map is an orthogonal linear map.
    """

    u: Cell
    reflect: bool
    den: int

    def apply(self, lat: Lattice, x: Cell) -> Cell | None:
        """The image of the lattice vector ``x``, or None if it is not a lattice vector."""
        y = lat.mul(self.u, lat.conj(x) if self.reflect else x)
        d = self.den
        if d == 1:
            return y
        if y[0] % d or y[1] % d:
            return None
        return (y[0] // d, y[1] // d)

    def is_lattice_automorphism(self, lat: Lattice) -> bool:
        """True when the map sends every lattice vector to a lattice vector (``u/den`` a unit)."""
        return (self.u[0] % self.den == 0 and self.u[1] % self.den == 0
                and lat.norm((self.u[0] // self.den, self.u[1] // self.den)) == 1)

    def to_isometry(self, lat: Lattice, source: Cell, target: Cell) -> Isometry:
        """The exact Cartesian isometry ``z -> target + map(z - source)``.

        Used for witnesses: tests apply it to exact points and compare.
        """
        ur, ui = lat.cartesian(self.u, self.den)
        # multiplication by ur + i ui is [[ur, -ui], [ui, ur]]; conj is diag(1, -1)
        a, b, c, d = (ur, ui, ui, -ur) if self.reflect else (ur, -ui, ui, ur)
        ps, pt_ = lat.to_point(source), lat.to_point(target)
        tx = pt_.x - (a * ps.x + b * ps.y)
        ty = pt_.y - (c * ps.x + d * ps.y)
        return Isometry(a, b, c, d, tx, ty)


SQUARE = Lattice("square", 0, 1, 8)
TRIANGULAR = Lattice("triangular", 1, 1, 12)
LATTICES = {"square": SQUARE, "triangular": TRIANGULAR}


def get_lattice(name: str) -> Lattice:
    """The lattice called ``name`` (``square`` or ``triangular``); InputError otherwise."""
    try:
        return LATTICES[name]
    except KeyError:
        raise InputError(None, "lattice", f"unknown lattice {name!r} "
                                          f"(choose from {', '.join(LATTICES)})") from None


def cell_of(c: Cell, s: int) -> int:
    """The integer code ``a * s + b`` of the cell ``(a, b)``."""
    return c[0] * s + c[1]


def patch_cells(s: int) -> Iterator[Cell]:
    """The cells ``(a, b)``, ``0 <= a, b < s``, in increasing code order."""
    for a in range(s):
        for b in range(s):
            yield (a, b)


def patch_group(lat: Lattice, s: int) -> list[tuple[int, ...]]:
    """The patch group as permutations of cell codes (identity first).

    Square: the 8 symmetries of the ``s x s`` square. Triangular: the 4 symmetries of the
    rhombus: ``(a, b) -> (b, a)`` (the long diagonal), the half turn
    ``(a, b) -> (s-1-a, s-1-b)``, and their product.
    """
    n = s - 1
    if lat.t == 0:
        maps = [lambda a, b: (a, b), lambda a, b: (n - b, a), lambda a, b: (n - a, n - b),
                lambda a, b: (b, n - a), lambda a, b: (b, a), lambda a, b: (n - a, b),
                lambda a, b: (n - b, n - a), lambda a, b: (a, n - b)]
    else:
        maps = [lambda a, b: (a, b), lambda a, b: (b, a), lambda a, b: (n - a, n - b),
                lambda a, b: (n - b, n - a)]
    return [tuple(cell_of(f(a, b), s) for a, b in patch_cells(s)) for f in maps]
