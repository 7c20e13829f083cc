"""Adversaries: who acts next, in which frame, with which choice, and where a move stops.

* :class:`RandomAdversary` -- seeded (deterministic for a given seed), fair with probability 1:
  every robot is picked uniformly among those that can act, and the robot waiting longest is
  forced after ``patience`` events. Frames are random within the model
  (:func:`~kverify.engine.frames.random_frame`); a plan's choice is random; a non-rigid stop is
  any rational ``frac >= delta / L`` with denominator at most 16 (compared exactly), and under
  ASYNC a move may be split into visible pieces.
* :class:`ScriptedAdversary` -- replays a list of events (traces, counterexamples).
* :class:`MirrorAdversary` -- the symmetric SSYNC adversary of the impossibility proofs
  (Theorem 3.3.1 and its n != km variants): mirror pairs act together with mirrored frames.

Examples
--------
>>> from kverify.configuration import Configuration
>>> from kverify.geometry import pt
>>> from kverify.algorithms import get_algorithm
>>> from kverify.engine.semantics import System
>>> c = Configuration(robots=(pt(0, 0), pt(9, 9)), fixed=(pt(3, 0), pt(-3, 0)), k=1)
>>> sysm = System(c.fixed, 1, get_algorithm("one-axis"))
>>> s = sysm.initial_state(c)
>>> a, b = RandomAdversary(7), RandomAdversary(7)
>>> a.next_event(sysm, s) == b.next_event(sysm, s)
True
"""

from __future__ import annotations

from gmpy2 import mpq

import random
from dataclasses import dataclass, field
from typing import Sequence

from ..numbers import Q, sign
from .frames import IDENTITY, random_frame
from .semantics import Event, System
from .state import State

__all__ = ["RandomAdversary", "ScriptedAdversary", "MirrorAdversary"]


@dataclass
class RandomAdversary:
    """A seeded random adversary (see module docstring)."""

    seed: int = 0
    p_reach: float = 0.5
    p_split: float = 0.25
    p_min: float = 0.0
    random_frames: bool = True
    patience: int = 0
    rng: random.Random = field(init=False, repr=False)
    _waiting: dict = field(default_factory=dict, repr=False)
    _subset: list = field(default_factory=list, repr=False)

    def __post_init__(self) -> None:
        self.rng = random.Random(self.seed)

    def _frame(self, system: System):
        return random_frame(system.model, self.rng) if self.random_frames else IDENTITY

    def _pick_robot(self, candidates: Sequence[int], n: int) -> int:
        patience = self.patience or 4 * n
        for i in range(n):
            self._waiting[i] = self._waiting.get(i, 0) + 1
        late = [i for i in candidates if self._waiting.get(i, 0) > patience]
        i = late[0] if late else self.rng.choice(list(candidates))
        self._waiting[i] = 0
        return i

    def next_event(self, system: System, state: State) -> Event:
        """The next event (always one the semantics enables)."""
        if system.scheduler == "async":
            return self._async(system, state)
        return self._sync(system, state)

    def _look(self, system: System, state: State, i: int) -> Event:
        fr = self._frame(system)
        plan, _ = system.plan(state, i, fr)
        return Event("look", i, fr, self.rng.randrange(len(plan.choices)))

    def _stop(self, system: System, state: State, i: int, allow_split: bool) -> Event:
        r = state.robots[i]
        if self.rng.random() < self.p_reach:
            return Event("move", i, frac=Q(1), end=True)
        L2 = system.path_length2(r)
        d2 = system.delta * system.delta
        if self.p_min and self.rng.random() < self.p_min:
            f = minimal_stop(L2, system.delta, r.frac)
            return Event("move", i, frac=f, end=True)
        for _ in range(8):
            den = self.rng.randint(2, 16)
            f = Q(self.rng.randint(1, den - 1), den)
            if sign(f - r.frac) <= 0:
                continue
            if allow_split and self.rng.random() < self.p_split:
                return Event("move", i, frac=f, end=False)
            if sign(f * f * L2 - d2) >= 0:
                return Event("move", i, frac=f, end=True)
        return Event("move", i, frac=Q(1), end=True)

    def _async(self, system: System, state: State) -> Event:
        i = self._pick_robot(range(len(state.robots)), len(state.robots))
        if state.robots[i].phase == "idle":
            return self._look(system, state, i)
        return self._stop(system, state, i, True)

    def _sync(self, system: System, state: State) -> Event:
        n = len(state.robots)
        if state.stage == "look":
            if not state.looked:
                self._subset = self._choose_subset(system, n)
            rest = [i for i in self._subset if i not in state.looked]
            if rest:
                return self._look(system, state, rest[0])
            return Event("go")
        moving = [i for i in sorted(state.looked) if state.robots[i].phase != "idle"]
        return self._stop(system, state, moving[0], False)

    def _choose_subset(self, system: System, n: int) -> list[int]:
        if system.scheduler == "fsync":
            return list(range(n))
        k = self.rng.randint(1, n)
        chosen = sorted(self.rng.sample(range(n), k))
        # fairness: a robot not activated for long is added
        patience = self.patience or 4 * n
        for i in range(n):
            self._waiting[i] = 0 if i in chosen else self._waiting.get(i, 0) + 1
        late = [i for i in range(n) if self._waiting[i] > patience]
        return sorted(set(chosen) | set(late))


def minimal_stop(L2, delta, progress) -> mpq:
    """The smallest dyadic fraction ``a / 2^j`` (``2^j ~ 8 L / delta``) with ``f L >= delta`` and
    ``f > progress`` (decided exactly; the float only proposes the starting numerator)."""
    from ..numbers import to_float

    if sign(L2 - delta * delta) <= 0:          # closer than delta: the robot reaches it
        return Q(1)
    L = max(to_float(L2), 1e-300) ** 0.5
    j = max(1, int(8 * L / to_float(delta)).bit_length())
    den = 2 ** j
    a = max(1, int(to_float(delta) / L * den) - 1)
    while a < den and (sign(Q(a, den) * Q(a, den) * L2 - delta * delta) < 0
                       or sign(Q(a, den) - progress) <= 0):
        a += 1
    return Q(a, den) if a < den else Q(1)


@dataclass
class ScriptedAdversary:
    """Replays a fixed list of events; raises IndexError when the script is exhausted."""

    events: list[Event]
    position: int = 0

    def next_event(self, system: System, state: State) -> Event:
        """The next scripted event."""
        ev = self.events[self.position]
        self.position += 1
        return ev


@dataclass
class MirrorAdversary:
    """The symmetric SSYNC adversary of the impossibility proofs (proof of Theorem 3.3.1).

    For a configuration symmetric about the y-axis, robots are paired with their mirror images
    ``phi(r)`` (robots on the axis are their own partner). Each round activates a random set of
    pairs; partners get mirrored frames (``IDENTITY`` / ``FLIP``, same scale), so their views are
    identical and their plans are mirror images; they take the same choice index and stop at the
    same fraction of their paths. The execution stays symmetric as long as the algorithm is
    deterministic per view. ``pairs`` maps every robot to its partner.
    """

    seed: int = 0
    pairs: dict = field(default_factory=dict)
    p_reach: float = 0.5
    rng: random.Random = field(init=False, repr=False)
    _round: list = field(default_factory=list, repr=False)
    _plan: dict = field(default_factory=dict, repr=False)

    def __post_init__(self) -> None:
        self.rng = random.Random(self.seed)

    @staticmethod
    def pair_up(state: State, x0) -> dict:
        """Partner of each robot under ``x -> 2 x0 - x`` (ValueError if not symmetric)."""
        pos = state.positions()
        out = {}
        for i, p in enumerate(pos):
            m = [j for j, q in enumerate(pos) if sign(q.x - (2 * x0 - p.x)) == 0
                 and sign(q.y - p.y) == 0]
            if not m:
                raise ValueError("configuration is not symmetric about the y-axis")
            out[i] = m[0]
        return out

    def next_event(self, system: System, state: State) -> Event:
        """Mirror-symmetric SSYNC events."""
        from .frames import FLIP

        if state.stage == "look":
            if not state.looked:
                reps = sorted({min(i, j) for i, j in self.pairs.items()})
                chosen = [r for r in reps if self.rng.random() < 0.5] or [self.rng.choice(reps)]
                self._round = sorted({x for r in chosen for x in (r, self.pairs[r])})
                self._plan = {}
            rest = [i for i in self._round if i not in state.looked]
            if not rest:
                return Event("go")
            i = rest[0]
            left = sign(state.robots[i].pos.x - self._x0(system)) < 0
            fr = FLIP if left else IDENTITY
            return Event("look", i, fr, 0)
        moving = [i for i in sorted(state.looked) if state.robots[i].phase != "idle"]
        i = moving[0]
        key = min(i, self.pairs[i])
        if key not in self._plan:
            self._plan[key] = self._stop(system, state, i)
        return Event("move", i, frac=self._plan[key], end=True)

    def _x0(self, system: System):
        from ..symmetry.one_axis_frame import y_axis_x

        return y_axis_x(system.fixed)

    def _stop(self, system: System, state: State, i: int):
        r = state.robots[i]
        if self.rng.random() < self.p_reach:
            return Q(1)
        L2 = system.path_length2(r)
        d2 = system.delta * system.delta
        for _ in range(8):
            den = self.rng.randint(2, 16)
            f = Q(self.rng.randint(1, den - 1), den)
            if sign(f * f * L2 - d2) >= 0:
                return f
        return Q(1)
