"""Local frames chosen by the adversary at every Look (Sections 1.2.3 and 3.2).

A frame maps a global point ``p`` to ``scale * M (p - me)``: the origin is the observing robot,
``scale`` is any positive rational (no common unit), and ``M`` is an exact orthogonal matrix with
rational entries:

* one-axis (Chapter 3): ``M`` is the identity or the x-flip ``diag(-1, 1)``: the direction and
  orientation of the y-axis are shared, the x-direction is not;
* no-axis: ``M`` is one of the eight symmetries of the square composed with a rotation by a
  Pythagorean angle ``(a/c, b/c)``; rotations and reflections are free, and everything stays
  rational.

Examples
--------
>>> from kverify.geometry import pt
>>> f = Frame(scale=Q(2), m=(Q(-1), Q(0), Q(0), Q(1)))
>>> f.to_local(pt(1, 1), pt(3, 4))
Point(-4, 6)
>>> f.to_global(pt(1, 1), Point(Q(-4), Q(6)))
Point(3, 4)
>>> len(frame_family("one-axis")), len(frame_family("no-axis"))
(2, 8)
"""

from __future__ import annotations

import random
from dataclasses import dataclass
from typing import Any

from ..errors import InputError
from ..geometry import Point
from ..errors import NumberError
from ..numbers import Q, Real, is_rational, mpq, parse_number, sign, to_str

__all__ = ["Frame", "IDENTITY", "FLIP", "frame_family", "random_frame", "PYTHAGOREAN"]

_0, _1 = Q(0), Q(1)

PYTHAGOREAN = ((Q(3, 5), Q(4, 5)), (Q(5, 13), Q(12, 13)), (Q(8, 17), Q(15, 17)),
               (Q(7, 25), Q(24, 25)), (Q(20, 29), Q(21, 29)))
"""Exact rotations ``(cos, sin)`` with rational entries."""


@dataclass(frozen=True)
class Frame:
    """``local(p) = scale * M (p - me)`` with ``M = [[a, b], [c, d]]`` orthogonal, rational."""

    scale: mpq = _1
    m: tuple[mpq, mpq, mpq, mpq] = (_1, _0, _0, _1)

    def __post_init__(self) -> None:
        a, b, c, d = self.m
        if sign(self.scale) <= 0:
            raise ValueError("frame scale must be positive")
        if a * a + c * c != 1 or b * b + d * d != 1 or a * b + c * d != 0:
            raise ValueError("frame matrix must be orthogonal")

    def to_local(self, me: Point, p: Point) -> Point:
        """The local coordinates of global ``p`` for a robot at ``me``."""
        a, b, c, d = self.m
        vx, vy = p.x - me.x, p.y - me.y
        s = self.scale
        return Point(s * _lin(a, vx, b, vy), s * _lin(c, vx, d, vy))

    def to_global(self, me: Point, q: Point) -> Point:
        """Inverse of :meth:`to_local` (``M`` is orthogonal: its inverse is its transpose)."""
        a, b, c, d = self.m
        s = 1 / self.scale
        qx, qy = q.x * s, q.y * s
        return Point(_lin(a, qx, c, qy) + me.x, _lin(b, qx, d, qy) + me.y)

    def preserves_y(self) -> bool:
        """True when the frame keeps the y-axis direction and orientation (one-axis frames)."""
        a, b, c, d = self.m
        return b == 0 and c == 0 and d == 1

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready (exact strings)."""
        return {"scale": to_str(self.scale), "m": [to_str(x) for x in self.m]}

    @staticmethod
    def from_dict(d: Any, where: str = "frame") -> "Frame":
        """Read a frame written by :meth:`to_dict` (InputError on bad data)."""
        try:
            scale = parse_number(d["scale"])
            m = tuple(parse_number(x) for x in d["m"])
            if len(m) != 4 or not all(is_rational(x) for x in (scale,) + m):
                raise ValueError("frame entries must be rational")
            return Frame(scale, m)  # type: ignore[arg-type]
        except (KeyError, TypeError, ValueError, NumberError) as e:
            raise InputError(None, where, f"bad frame: {e}") from None


def _lin(a: mpq, x: Real, b: mpq, y: Real) -> Real:
    """``a x + b y`` without building nodes for zero coefficients."""
    terms = [t for t in (_scaled(a, x), _scaled(b, y)) if t is not None]
    if not terms:
        return _0
    return terms[0] if len(terms) == 1 else terms[0] + terms[1]


def _scaled(a: mpq, x: Real) -> Real | None:
    if a == 0:
        return None
    if a == 1:
        return x
    if a == -1:
        return -x
    return a * x


IDENTITY = Frame()
FLIP = Frame(_1, (-_1, _0, _0, _1))


def _square_symmetries() -> list[tuple[mpq, mpq, mpq, mpq]]:
    rots = [(_1, _0, _0, _1), (_0, -_1, _1, _0), (-_1, _0, _0, -_1), (_0, _1, -_1, _0)]
    out = list(rots)
    for a, b, c, d in rots:  # compose with the x-flip diag(-1, 1) on the right
        out.append((-a, b, -c, d))
    return out


def frame_family(agreement: str) -> list[Frame]:
    """The finite frame family for model checking: identity and flip (one-axis), or the eight
    symmetries of the square (no-axis); scale 1."""
    if agreement == "one-axis":
        return [IDENTITY, FLIP]
    return [Frame(_1, m) for m in _square_symmetries()]


def random_frame(agreement: str, rng: random.Random) -> Frame:
    """A random frame within the model: random scale in {1/4, ..., 4}, flip or not, and for
    no-axis also a random square symmetry and Pythagorean rotation."""
    scale = Q(rng.randint(1, 8), rng.randint(1, 4))
    if agreement == "one-axis":
        m = (-_1 if rng.random() < 0.5 else _1, _0, _0, _1)
        return Frame(scale, m)
    a, b, c, d = rng.choice(_square_symmetries())
    if rng.random() < 0.5:
        co, si = rng.choice(PYTHAGOREAN)
        a, b, c, d = (co * a - si * c, co * b - si * d, si * a + co * c, si * b + co * d)
    return Frame(scale, (a, b, c, d))
