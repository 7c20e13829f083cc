"""Reference models with known state counts, for the checker's own tests and benchmarks.

* :class:`TwoPhaseCommit` -- the two-phase-commit model of Gray and Lamport as written in
  stateright's ``examples/2pc.rs``; stateright pins 288 states for 3 resource managers, 8,832 for
  5, and 665 for 5 with its (non-canonical) symmetry reduction and depth-first search.
  Reproducing these numbers checks the explorer against an independent implementation; the exact
  canonical form gives 314 classes, the number of orbits of the 8,832 states.
* :class:`TinyRobots` -- anonymous robots on a line of cells that must occupy the leftmost
  cells, one step at a time, activated one at a time by an SSYNC-like scheduler (a discrete
  cartoon of Chapter 3's sequential circle filling). Its counts have closed forms: all
  ``L! / (L - n)!`` placements are reachable, ``C(L, n)`` up to renaming the robots. Variants:
  ``broken=True`` drops the occupancy test (collisions), ``stuck=True`` makes a robot on cell 1
  refuse to move (a fair livelock of null moves).

Examples
--------
>>> from kverify.check.explore import check
>>> check(TwoPhaseCommit(5, "stateright"), symmetry=True, strategy="dfs").states
665
>>> check(TwoPhaseCommit(5), symmetry=True).states
314
>>> check(TinyRobots(4, 2)).states, check(TinyRobots(4, 2), symmetry=True).states
(12, 6)
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import permutations
from typing import Iterator

from .protocol import Property, TransitionSystem

__all__ = ["TwoPhaseCommit", "TpcState", "TinyRobots"]

WORKING, PREPARED, COMMITTED, ABORTED = "working", "prepared", "committed", "aborted"
INIT = "init"


@dataclass(frozen=True)
class TpcState:
    """rm_state[i], tm_state, tm_prepared[i], msgs (frozenset of ('prepared', i), 'commit',
    'abort')."""

    rm_state: tuple[str, ...]
    tm_state: str
    tm_prepared: tuple[bool, ...]
    msgs: frozenset


_RM_ORDER = {WORKING: 0, PREPARED: 1, COMMITTED: 2, ABORTED: 3}


class TwoPhaseCommit(TransitionSystem):
    """Two-phase commit with ``rm_count`` resource managers (stateright ``examples/2pc.rs``).

    ``representative='canonical'`` (default) is an exact canonical form under renaming the
    resource managers (one key per orbit: 314 for 5 managers). ``representative='stateright'``
    copies stateright's ``RewritePlan::from_values_to_sort(&rm_state)``: a stable sort by
    ``rm_state`` alone, which is not canonical (ties keep their order), so the number of stored
    states depends on the search order: 665 with depth-first search, as stateright pins.
    """

    has_representative = True

    def __init__(self, rm_count: int, representative: str = "canonical") -> None:
        if representative not in ("canonical", "stateright"):
            raise ValueError(f"representative={representative!r}")
        self.n = rm_count
        self.mode = representative

    def init_states(self) -> list[TpcState]:
        return [TpcState((WORKING,) * self.n, INIT, (False,) * self.n, frozenset())]

    def actions(self, s: TpcState) -> Iterator[tuple]:
        if s.tm_state == INIT and all(s.tm_prepared):
            yield ("tm_commit",)
        if s.tm_state == INIT:
            yield ("tm_abort",)
        for rm in range(self.n):
            if s.tm_state == INIT and ("prepared", rm) in s.msgs:
                yield ("tm_rcv_prepared", rm)
            if s.rm_state[rm] == WORKING:
                yield ("rm_prepare", rm)
                yield ("rm_choose_to_abort", rm)
            if "commit" in s.msgs:
                yield ("rm_rcv_commit", rm)
            if "abort" in s.msgs:
                yield ("rm_rcv_abort", rm)

    def next_state(self, s: TpcState, a: tuple) -> TpcState:
        kind = a[0]
        if kind == "tm_commit":
            return TpcState(s.rm_state, COMMITTED, s.tm_prepared, s.msgs | {"commit"})
        if kind == "tm_abort":
            return TpcState(s.rm_state, ABORTED, s.tm_prepared, s.msgs | {"abort"})
        rm = a[1]
        if kind == "tm_rcv_prepared":
            prep = s.tm_prepared[:rm] + (True,) + s.tm_prepared[rm + 1:]
            return TpcState(s.rm_state, s.tm_state, prep, s.msgs)
        new = {"rm_prepare": PREPARED, "rm_choose_to_abort": ABORTED,
               "rm_rcv_commit": COMMITTED, "rm_rcv_abort": ABORTED}[kind]
        rms = s.rm_state[:rm] + (new,) + s.rm_state[rm + 1:]
        msgs = s.msgs | {("prepared", rm)} if kind == "rm_prepare" else s.msgs
        return TpcState(rms, s.tm_state, s.tm_prepared, msgs)

    def properties(self) -> list[Property]:
        return [
            Property.sometimes("abort agreement",
                               lambda m, s: all(x == ABORTED for x in s.rm_state)),
            Property.sometimes("commit agreement",
                               lambda m, s: all(x == COMMITTED for x in s.rm_state)),
            Property.always("consistent",
                            lambda m, s: not (ABORTED in s.rm_state and COMMITTED in s.rm_state)),
        ]

    def representative(self, s: TpcState) -> object:
        """Key of the class of ``s`` under renaming the resource managers."""
        if self.mode == "stateright":
            return self._stateright_representative(s)
        per_rm = sorted((s.rm_state[i], s.tm_prepared[i], ("prepared", i) in s.msgs)
                        for i in range(self.n))
        return (s.tm_state, "commit" in s.msgs, "abort" in s.msgs, tuple(per_rm))

    def _stateright_representative(self, s: TpcState) -> TpcState:
        idx = sorted(range(self.n), key=lambda i: _RM_ORDER[s.rm_state[i]])
        new = {old: k for k, old in enumerate(idx)}
        msgs = frozenset(("prepared", new[m[1]]) if isinstance(m, tuple) else m for m in s.msgs)
        return TpcState(tuple(s.rm_state[i] for i in idx), s.tm_state,
                        tuple(s.tm_prepared[i] for i in idx), msgs)

    def permute(self, s: TpcState, perm: tuple[int, ...]) -> TpcState:
        """Rename manager ``i`` to ``perm[i]`` (for independent orbit counts in tests)."""
        inv = {perm[i]: i for i in range(self.n)}
        msgs = frozenset(("prepared", perm[m[1]]) if isinstance(m, tuple) else m for m in s.msgs)
        return TpcState(tuple(s.rm_state[inv[j]] for j in range(self.n)), s.tm_state,
                        tuple(s.tm_prepared[inv[j]] for j in range(self.n)), msgs)


class TinyRobots(TransitionSystem):
    """``robots`` anonymous robots on cells ``0..cells-1``; goal: cells ``0..robots-1`` occupied.

    Every injective placement is an initial state. An action ``('act', i)`` activates robot
    ``i``: it moves one cell left when it is not on cell 0 and the left cell is free
    (``broken=True``: whether free or not); otherwise it makes a null move. ``stuck=True``: a
    robot on cell 1 never moves (a fair livelock once cells 1..n are occupied).
    """

    has_representative = True
    has_fairness = True

    def __init__(self, cells: int, robots: int, broken: bool = False, stuck: bool = False
                 ) -> None:
        self.cells, self.robots, self.broken, self.stuck = cells, robots, broken, stuck

    def init_states(self) -> list[tuple[int, ...]]:
        return list(permutations(range(self.cells), self.robots))

    def actions(self, s: tuple[int, ...]) -> Iterator[tuple[str, int]]:
        if self.is_final(s):
            return
        for i in range(self.robots):
            yield ("act", i)

    def next_state(self, s: tuple[int, ...], a: tuple[str, int]) -> tuple[int, ...]:
        i = a[1]
        p = s[i]
        if p == 0 or (self.stuck and p == 1):
            return s
        if not self.broken and (p - 1) in s:
            return s
        return s[:i] + (p - 1,) + s[i + 1:]

    def is_final(self, s: tuple[int, ...]) -> bool:
        """All robots in the goal cells (and pairwise distinct)."""
        return len(set(s)) == len(s) and all(p < self.robots for p in s)

    def properties(self) -> list[Property]:
        return [Property.always("no collision", lambda m, s: len(set(s)) == len(s)
                                or f"robots share a cell: {s}"),
                Property.eventually("termination", lambda m, s: m.is_final(s)),
                Property.sometimes("final reached", lambda m, s: m.is_final(s))]

    def representative(self, s: tuple[int, ...]) -> tuple[int, ...]:
        """Robots are anonymous: the sorted positions."""
        return tuple(sorted(s))

    def fairness_labels(self, s: tuple[int, ...], a: tuple[str, int]) -> tuple[int]:
        """The activated robot."""
        return (a[1],)

    def fair(self, labels: frozenset) -> bool:
        """Fair: every robot is activated along the cycle (Section 1.2.6)."""
        return len(labels) == self.robots
