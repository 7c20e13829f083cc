"""A :class:`~kverify.engine.semantics.System` whose plans are memoized by what the robot sees.

The engine caches a plan per state *object*; the checker meets the same snapshot in many states
(every state that differs only in other robots' phases, and every look of a synchronous round).
A robot's snapshot depends only on the positions, the lights, the robot and the frame
(:func:`kverify.engine.snapshot.take_snapshot`), so :class:`MemoSystem` memoizes
``System.plan`` on exactly that key. It changes no result, only the number of algorithm calls.

Layer 6 (check).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from ..engine.semantics import System
from ..engine.state import State, fast_replace

__all__ = ["MemoSystem"]


@dataclass
class MemoSystem(System):
    """``System`` with ``plan`` memoized on (positions, lights, robot, frame)."""

    memo_size: int = 200_000
    _memo: dict = field(default_factory=dict, repr=False)
    calls: int = 0

    def plan(self, state: Any, i: int, frame: Any) -> Any:
        # points hash once (cached on the point) and compare on identity first: the checker
        # hash-conses the points of its states (RobotSystem._share_points)
        robots = state.robots
        pos = state.positions() if isinstance(state, State) else tuple(r.pos for r in robots)
        key = (pos, tuple(r.light for r in robots), i, frame)
        hit = self._memo.get(key)
        if hit is None:
            self.calls += 1
            hit = System.plan(self, state, i, frame)
            if not self.legacy3():
                # hash-cons the destinations (System.shared_point), so a Look's record
                # needs no second copy in RobotSystem._share_points
                dests = tuple(self.shared_point(d) for d in hit[1])
                if any(a is not b for a, b in zip(dests, hit[1])):
                    hit = (hit[0], dests)
            if len(self._memo) >= self.memo_size:
                self._memo.clear()
            self._memo[key] = hit
        return hit

    def _moved_uncached(self, r: Any, ev: Any) -> Any:
        # hash-cons the position a move reaches (System.shared_point), so the checker's
        # RobotSystem._share_points finds it shared already (issue 17, third pass)
        nr = System._moved_uncached(self, r, ev)
        if not self.legacy3():
            pos = self.shared_point(nr.pos)
            if pos is not nr.pos:
                nr = fast_replace(nr, pos=pos)
        return nr
