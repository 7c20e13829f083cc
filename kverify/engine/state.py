"""The engine state: a frozen, hashable, exactly comparable value (docs/engine.md, section 3).

Each robot is idle, *planned* (it has taken its snapshot and fixed its destination: Look and
Compute done) or *moving* (part of the way along its straight path). A moving robot's position
is always ``start + frac * (dest - start)`` with a rational ``frac``: stopping points never chain
constructions, so they add no algebraic degree.

Examples
--------
>>> from kverify.geometry import pt
>>> s = State(robots=(RobotState(pt(0, 0)), RobotState(pt(1, 0))))
>>> s.positions()
(Point(0, 0), Point(1, 0))
>>> s.key() == State(robots=s.robots, events=7).key()
True
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

from ..geometry import Point
from ..numbers import Q, mpq, sign

__all__ = ["RobotState", "State", "PHASES", "fast_replace"]

PHASES = ("idle", "planned", "moving")


def fast_replace(obj, **changes):
    """``dataclasses.replace`` for the engine's frozen states, without re-running ``__init__``.

    The states have no ``__post_init__`` and no derived fields, so a copy of the instance
    dictionary with the changed fields is the same value; ``dataclasses.replace`` costs about
    ten times more (issue 17: 21 of 165 profiled seconds of an i4-k1 ASYNC check).

    Examples
    --------
    >>> from kverify.geometry import pt
    >>> r = RobotState(pt(0, 0))
    >>> fast_replace(r, phase="moving") == replace(r, phase="moving")
    True
    >>> fast_replace(r, speed=1)
    Traceback (most recent call last):
    ...
    TypeError: RobotState has no field 'speed'
    """
    cls = type(obj)
    fields = cls.__dataclass_fields__
    for name in changes:
        if name not in fields:
            raise TypeError(f"{cls.__name__} has no field {name!r}")
    new = object.__new__(cls)
    d = new.__dict__
    d.update(obj.__dict__)
    d.update(changes)
    if "robots" in changes:
        d.pop("_positions", None)  # the cache of State.positions
    return new


@dataclass(frozen=True)
class RobotState:
    """One robot: position, phase, the fixed path of the current cycle, colour."""

    pos: Point
    phase: str = "idle"
    start: Point | None = None
    dest: Point | None = None
    frac: mpq = field(default_factory=lambda: Q(0))
    light: str | None = None
    reason: str = field(default="", compare=False)

    def remaining(self) -> tuple[Point, Point]:
        """The rest of the path (``pos -> dest``), or the point itself for a standing robot."""
        if self.phase == "idle" or self.dest is None:
            return (self.pos, self.pos)
        return (self.pos, self.dest)

    def is_standing(self) -> bool:
        """Idle, or planned with a null move."""
        return self.phase == "idle" or self.dest is None or (
            sign(self.dest.x - self.pos.x) == 0 and sign(self.dest.y - self.pos.y) == 0)

    def look(self, dest: Point, light: str | None, reason: str) -> "RobotState":
        """The robot after Look and Compute: destination fixed, not moved yet."""
        return fast_replace(self, phase="planned", start=self.pos, dest=dest, frac=Q(0),
                       light=self.light if light is None else light, reason=reason)


@dataclass(frozen=True)
class State:
    """The whole system: robots plus scheduler bookkeeping and counters."""

    robots: tuple[RobotState, ...]
    stage: str = "look"
    looked: frozenset[int] = frozenset()
    cycles: frozenset[int] = frozenset()
    events: int = 0
    rounds: int = 0
    epochs: int = 0

    def positions(self) -> tuple[Point, ...]:
        """Current positions of all robots (robot ``i`` of the initial configuration first);
        computed once per state object (``fast_replace`` drops it when the robots change)."""
        d = self.__dict__
        hit = d.get("_positions")
        if hit is None:
            hit = d["_positions"] = tuple([r.pos for r in self.robots])
        return hit

    def key(self) -> tuple:
        """The state without counters (for visited sets of a model checker)."""
        return (self.robots, self.stage, self.looked)
