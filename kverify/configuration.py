"""Configurations ``C = (R, F)`` of the thesis (Section 3.2), immutable and validated.

A :class:`Configuration` holds the robot positions ``R`` (in input order), the fixed points ``F``,
the number ``k`` of robots per circle, optional light colours (one per robot, Chapter 5), and an
optional name and notes. Robots are distinct, fixed points are distinct, ``k >= 1``, ``m >= 1``.
A robot may stand on a fixed point (the thesis allows it), and ``n`` may differ from ``k m``
(Sections 3.6-3.7).

Layer 1 (geometry): imports only numbers and geometry.

Examples
--------
>>> from kverify.geometry import pt
>>> c = Configuration(robots=(pt(1, 2), pt(-1, 2)), fixed=(pt(0, 0), pt(4, 0)), k=1)
>>> c.n, c.m, c.k, c.regime
(2, 2, 1, 'n=km')
>>> c.centroid()
Point(2, 0)
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Sequence

from .errors import InputError
from .geometry import Point, centroid
from .vocabulary import Term

__all__ = ["Configuration", "Regime", "REGIMES"]


class Regime(Term):
    """How ``n`` compares with ``k m``: Sections 3.5 (``n = km``), 3.6 (surplus), 3.7 (slack)."""

    EXACT = "n=km"
    SURPLUS = "n>km"
    SLACK = "n<km"


REGIMES: tuple[Regime, ...] = tuple(Regime)
"""The three regimes in the order of Sections 3.5, 3.6 and 3.7."""


@dataclass(frozen=True)
class Configuration:
    """An initial (or current) configuration: robots, fixed points, k, optional lights."""

    robots: tuple[Point, ...]
    fixed: tuple[Point, ...]
    k: int
    lights: tuple[str, ...] | None = None
    name: str | None = None
    notes: str | None = field(default=None, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "robots", tuple(self.robots))
        object.__setattr__(self, "fixed", tuple(self.fixed))
        if self.lights is not None:
            object.__setattr__(self, "lights", tuple(self.lights))
        _validate(self)

    @property
    def n(self) -> int:
        """Number of robots."""
        return len(self.robots)

    @property
    def m(self) -> int:
        """Number of fixed points."""
        return len(self.fixed)

    @property
    def regime(self) -> Regime:
        """``'n=km'``, ``'n>km'`` (surplus, Section 3.6) or ``'n<km'`` (slack, Section 3.7)."""
        km = self.k * self.m
        return Regime.EXACT if self.n == km else (Regime.SURPLUS if self.n > km else Regime.SLACK)

    def centroid(self) -> Point:
        """``F_c``, the centre of gravity of the fixed points (Section 3.2)."""
        return centroid(self.fixed)

    def with_robots(self, robots: Sequence[Point]) -> "Configuration":
        """The same fixed points and k with new robot positions (lights kept)."""
        return replace(self, robots=tuple(robots))

    def is_rational(self) -> bool:
        """True when every coordinate is rational (the SymPy-free fast path)."""
        return all(p.is_rational() for p in self.robots + self.fixed)


def _validate(c: Configuration) -> None:
    if isinstance(c.k, bool) or not isinstance(c.k, int):
        raise InputError(None, "k", f"must be an integer, got {c.k!r}")
    if c.k < 1:
        raise InputError(None, "k", f"must be at least 1, got {c.k}")
    if not c.fixed:
        raise InputError(None, "fixed", "at least one fixed point is required (m >= 1)")
    _distinct(c.robots, "robots")
    _distinct(c.fixed, "fixed")
    if c.lights is not None:
        if len(c.lights) != len(c.robots):
            raise InputError(None, "lights",
                             f"needs one colour per robot: {len(c.lights)} for {len(c.robots)}")
        for i, col in enumerate(c.lights):
            if not isinstance(col, str) or not col:
                raise InputError(None, f"lights[{i}]", f"must be a nonempty string, got {col!r}")


def _distinct(points: tuple[Point, ...], name: str) -> None:
    seen: dict[Point, int] = {}
    for i, p in enumerate(points):
        if not isinstance(p, Point):
            raise InputError(None, f"{name}[{i}]", f"not a point: {p!r}")
        j = seen.get(p)
        if j is not None:
            raise InputError(None, f"{name}[{i}]",
                             f"duplicate position: same as {name}[{j}] ({', '.join(p.strs())})")
        seen[p] = i
