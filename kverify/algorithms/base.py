"""The algorithm interface: :class:`Snapshot` (what a robot sees), :class:`Plan` (what it does).

An algorithm is a pure function ``Snapshot -> Plan`` (the Compute phase of the Look-Compute-Move
cycle, Section 1.2.5). The snapshot is in the robot's own local frame: its origin is the robot,
its scale is arbitrary, and only what the model shares is shared (Section 1.2.3: one-axis robots
agree on the direction and orientation of the y-axis, disoriented robots on nothing). Robots are
oblivious and anonymous (Section 1.2): a snapshot carries no identities and no history.

A plan lists one or more :class:`Choice` values. Several choices mean the thesis leaves the
choice open ("one of the tangents", Subprocedure 3.1 line 28): the adversary picks.

Layer 4 (algorithms): imports numbers, geometry, configurations and symmetry only.

Examples
--------
>>> from kverify.geometry import pt, ORIGIN
>>> s = Snapshot(robots=(ORIGIN, pt(1, 2)), me=0, fixed=(pt(3, 0),), k=1)
>>> s.others()
(Point(1, 2),)
>>> p = Plan.stay("nothing to do")
>>> p.is_stay(), len(p.choices)
(True, 1)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Sequence

from ..geometry import ORIGIN, Point
from ..numbers import sign

__all__ = ["Snapshot", "Choice", "Plan", "Algorithm", "AGREEMENTS", "VISIBILITIES"]

AGREEMENTS = ("one-axis", "no-axis")
"""Section 1.2.3: one-axis (half-compass, the y-axis shared) and no-axis (no compass)."""

VISIBILITIES = ("unlimited", "obstructed")
"""Section 1.2.4 (and Section 5.2 for obstructed visibility)."""


@dataclass(frozen=True)
class Snapshot:
    """What a robot sees in its Look phase, in its local frame (origin at the robot).

    Attributes
    ----------
    robots : tuple of Point
        The visible robots, the observer included, in the engine's canonical order (sorted by
        local coordinates), never by identity.
    me : int
        Index of the observer in ``robots``; ``robots[me]`` is the origin.
    fixed : tuple of Point
        The visible fixed points (all of them unless obstructed with zero knowledge).
    k : int
        Robots per circle.
    agreement : str
        ``"one-axis"``: local ``+y`` is the agreed ``+y`` (Chapter 3). ``"no-axis"``: nothing.
    lights : tuple or None
        Colours of ``robots`` when the model has lights (Chapter 5), else None.
    visibility : str
        ``"unlimited"`` or ``"obstructed"``.
    fat : bool
        Robots are unit disks (Section 6.2).
    """

    robots: tuple[Point, ...]
    me: int
    fixed: tuple[Point, ...]
    k: int
    agreement: str = "one-axis"
    lights: tuple[str | None, ...] | None = None
    visibility: str = "unlimited"
    fat: bool = False

    def others(self) -> tuple[Point, ...]:
        """The visible robots other than the observer."""
        return self.robots[:self.me] + self.robots[self.me + 1:]

    @property
    def position(self) -> Point:
        """The observer's own position (the origin of the local frame)."""
        return self.robots[self.me]

    @property
    def my_light(self) -> str | None:
        """The observer's own colour (lights model), else None."""
        return None if self.lights is None else self.lights[self.me]


@dataclass(frozen=True)
class Choice:
    """One allowed outcome of Compute: a destination (local coordinates) and its reason.

    The path is the straight segment from the robot (the origin) to ``dest`` (Section 1.2.5).
    """

    dest: Point
    reason: str
    light: str | None = None

    def is_stay(self) -> bool:
        """True for the null move (destination = current position)."""
        return sign(self.dest.x) == 0 and sign(self.dest.y) == 0


@dataclass(frozen=True)
class Plan:
    """The result of Compute: one or more allowed choices (the adversary picks one)."""

    choices: tuple[Choice, ...]
    reason: str = ""

    def __post_init__(self) -> None:
        if not self.choices:
            raise ValueError("a plan needs at least one choice")

    @staticmethod
    def stay(reason: str, light: str | None = None) -> "Plan":
        """The null move (Section 1.2.5: the destination may be the current location)."""
        return Plan((Choice(ORIGIN, reason, light),), reason)

    @staticmethod
    def move(dests: Sequence[Point], reason: str, light: str | None = None) -> "Plan":
        """A plan moving to one of ``dests`` (several: the adversary picks)."""
        return Plan(tuple(Choice(d, reason, light) for d in dests), reason)

    def is_stay(self) -> bool:
        """True when every choice is the null move."""
        return all(c.is_stay() for c in self.choices)


Algorithm = Callable[[Snapshot], Plan]
"""The type of an algorithm: a pure function from snapshot to plan."""
