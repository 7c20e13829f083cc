"""Local frames chosen by the adversary at every Look (Sections 1.2.3 and 3.2).

A frame maps a global point ``p`` to ``scale * M (p - me)``: the origin is the observing robot,
``scale`` is any positive rational (no common unit), and ``M`` is an exact orthogonal matrix with
rational entries:

* one-axis (Chapter 3): ``M`` is the identity or the x-flip ``diag(-1, 1)``: the direction and
  orientation of the y-axis are shared, the x-direction is not;
* no-axis: ``M`` is one of the eight symmetries of the square composed with a rotation by a
  Pythagorean angle ``(a/c, b/c)``; rotations and reflections are free, and everything stays
  rational;
* fat robots share the unit of length (Section 6.2): ``scale`` is 1.

The families themselves are the model's (:meth:`kverify.models.spec.ModelSpec.frame_matrices`,
``frame_scales``, ``random_frame_parts``); this module turns them into :class:`Frame` values.

Examples
--------
>>> from kverify.geometry import pt
>>> f = Frame(scale=Q(2), m=(Q(-1), Q(0), Q(0), Q(1)))
>>> f.to_local(pt(1, 1), pt(3, 4))
Point(-4, 6)
>>> f.to_global(pt(1, 1), Point(Q(-4), Q(6)))
Point(3, 4)
>>> len(frame_family("one-axis")), len(frame_family("no-axis")), len(frame_family("fat-opaque"))
(2, 48, 24)
"""

from __future__ import annotations

import random
from dataclasses import dataclass
from typing import Any

from ..errors import InputError, NumberError
from ..geometry import Point
from ..models.spec import PYTHAGOREAN, SQUARE_SYMMETRIES, ModelSpec, model_spec
from ..numbers import Q, Real, is_rational, mpq, parse_number, sign, to_str

__all__ = ["Frame", "IDENTITY", "FLIP", "frame_family", "random_frame", "PYTHAGOREAN",
           "SQUARE_SYMMETRIES"]

_0, _1 = Q(0), Q(1)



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

    def __hash__(self) -> int:
        # computed once per frame object (frames key the checker's plan memo; issue 17)
        h = self.__dict__.get("_hash")
        if h is None:
            h = self.__dict__["_hash"] = hash((self.scale, self.m))
        return h

    def __getstate__(self) -> dict:
        return {k: v for k, v in self.__dict__.items() if k not in ("_hash", "_k")}

    def _kind(self) -> int:
        """1 for the identity, 2 for the x-flip (scale 1), 0 otherwise; once per frame."""
        k = self.__dict__.get("_k")
        if k is None:
            k = 0
            if self.scale == 1 and self.m[1] == 0 and self.m[2] == 0 and self.m[3] == 1:
                k = 1 if self.m[0] == 1 else 2 if self.m[0] == -1 else 0
            self.__dict__["_k"] = k
        return k

    def to_local(self, me: Point, p: Point) -> Point:
        """The local coordinates of global ``p`` for a robot at ``me``.

        The identity and the x-flip of the one-axis family take a short path (issue 17, sixth
        pass) that builds the same numbers as the general one: ``_lin`` keeps ``vx`` (or
        ``-vx``) and ``vy`` as they are, and multiplying by the scale 1 returns its operand.

        Examples
        --------
        >>> from kverify.geometry import pt
        >>> FLIP.to_local(pt(1, 2), pt(4, 6)), IDENTITY.to_local(pt(1, 2), pt(4, 6))
        (Point(-3, 4), Point(3, 4))
        """
        k = self.__dict__.get("_k")
        if k is None:
            k = self._kind()
        if k == 1:
            return Point(p.x - me.x, p.y - me.y)
        if k == 2:
            return Point(-(p.x - me.x), p.y - me.y)
        a, b, c, d = self.m
        vx, vy = p.x - me.x, p.y - me.y
        s = self.scale
        return Point(s * _lin(a, vx, b, vy), s * _lin(c, vx, d, vy))

    def to_global(self, me: Point, q: Point) -> Point:
        """Inverse of :meth:`to_local` (``M`` is orthogonal: its inverse is its transpose);
        the same short paths, building the same numbers."""
        k = self.__dict__.get("_k")
        if k is None:
            k = self._kind()
        if k == 1:
            return Point(q.x + me.x, q.y + me.y)
        if k == 2:
            return Point(-q.x + me.x, q.y + me.y)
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


def _spec(model: "ModelSpec | str") -> ModelSpec:
    """A spec from a spec or a key (``"no-axis"`` also names the disoriented family)."""
    return model if isinstance(model, ModelSpec) else model_spec(model)


def frame_family(model: "ModelSpec | str") -> list[Frame]:
    """The finite frame family of the model checker for ``model`` (a spec or a model key):
    identity and x-flip for one-axis agreement; for disoriented robots the square's symmetries
    composed with the rotations by 0 and +-theta (cos theta = 3/5), at scales 1 and 2 unless
    the unit is shared (fat robots: scale 1). See
    :meth:`kverify.models.spec.ModelSpec.frame_matrices`."""
    spec = _spec(model)
    return [Frame(s, m) for s in spec.frame_scales() for m in spec.frame_matrices()]


def random_frame(model: "ModelSpec | str", rng: random.Random) -> Frame:
    """A random frame within the model (:meth:`kverify.models.spec.ModelSpec.random_frame_parts`):
    random scale in {1/4, ..., 8} unless the unit is shared, flip or not, and for disoriented
    robots also a random square symmetry and Pythagorean rotation."""
    scale, m = _spec(model).random_frame_parts(rng)
    return Frame(scale, m)
