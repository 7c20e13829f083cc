"""Outcomes of a bounded model-checking run: verified within a bound, counterexample, incomplete.

A run ends in exactly one of

* :class:`Verified` -- every property holds on the explored space; ``bound`` says which bound
  (``depth``, whether the search was exhaustive, i.e. no state was cut off by the depth bound);
* :class:`Counterexample` -- a property fails; ``path`` is the run (a list of
  :class:`Step`) from an initial state to the violation, ``cycle_start`` marks the start of the
  repeating part of a lasso (livelock) or is ``None``;
* :class:`Incomplete` -- a budget (states, time) ran out or the run was interrupted before
  anything failed. An incomplete run is never reported as verified.

:class:`CheckResult` wraps the outcome with the statistics and the per-property statuses.

Examples
--------
>>> Verified({"depth": 3, "exhaustive": True}).name
'verified'
>>> Incomplete("timeout", 10).name
'incomplete'
"""

from __future__ import annotations

import builtins
from dataclasses import dataclass, field
from typing import Any

from ..vocabulary import Term

__all__ = ["Step", "Verified", "Counterexample", "Incomplete", "Outcome", "CheckResult",
           "OutcomeName", "OUTCOME_NAMES", "Status", "HOLDS", "HOLDS_WITHIN_BOUND", "VIOLATED",
           "UNKNOWN", "WITNESSED", "NOT_WITNESSED", "UNCHECKED", "NOT_APPLICABLE"]


class OutcomeName(Term):
    """How a run ends: the ``name`` of :class:`Verified`, :class:`Counterexample`, :class:`Incomplete`."""

    VERIFIED = "verified"
    COUNTEREXAMPLE = "counterexample"
    INCOMPLETE = "incomplete"


OUTCOME_NAMES: tuple[OutcomeName, ...] = tuple(OutcomeName)
"""``('verified', 'counterexample', 'incomplete')``."""


class Status(Term):
    """The status of one property after a run (:attr:`CheckResult.statuses`)."""

    HOLDS = "holds"
    HOLDS_WITHIN_BOUND = "holds-within-bound"
    VIOLATED = "violated"
    UNKNOWN = "unknown"
    WITNESSED = "witnessed"
    NOT_WITNESSED = "not-witnessed"
    UNCHECKED = "unchecked"
    NOT_APPLICABLE = "not-applicable"
    """The property never had anything to judge on the explored graph (never "holds")."""


HOLDS = Status.HOLDS
HOLDS_WITHIN_BOUND = Status.HOLDS_WITHIN_BOUND
VIOLATED = Status.VIOLATED
UNKNOWN = Status.UNKNOWN
WITNESSED = Status.WITNESSED
NOT_WITNESSED = Status.NOT_WITNESSED
UNCHECKED = Status.UNCHECKED
NOT_APPLICABLE = Status.NOT_APPLICABLE
"""The property never had anything to judge on the explored graph (never "holds")."""


@dataclass(frozen=True)
class Step:
    """One step of a run: ``action`` (``None`` for the initial state) leading to ``state``."""

    action: Any
    state: Any


@dataclass(frozen=True)
class Verified:
    """Every property holds within ``bound`` (a dict: depth, exhaustive, budgets)."""

    bound: dict
    name: str = OutcomeName.VERIFIED


@dataclass(frozen=True)
class Counterexample:
    """A property fails along ``path``.

    Attributes
    ----------
    property : str
        The name of the failing property.
    kind : str
        ``'always'`` (bad state), ``'transition'`` (bad step), ``'deadlock'`` (a maximal run that
        never satisfies an ``eventually`` property), ``'livelock'`` (a fair cycle avoiding it),
        ``'never'`` (a ``sometimes`` property with no witness in an exhaustive search).
    path : tuple of Step
        From an initial state to the violation (for ``'livelock'``: prefix then cycle).
    cycle_start : int or None
        Index in ``path`` of the first state of the cycle (the last state equals it up to the
        model's symmetry).
    reason : str
        Why it fails (the property's explanation, if it gave one).
    claim : str or None
        The thesis claim of the property (``'lem-3.5.3'``).
    exact_replay : bool
        True when every step's state is exactly ``next_state`` of the previous state; False when
        (under symmetry reduction) consecutive states are related only up to the model's symmetry.
    """

    property: str
    kind: str
    path: tuple
    cycle_start: int | None = None
    reason: str = ""
    claim: str | None = None
    exact_replay: bool = True
    name: str = OutcomeName.COUNTEREXAMPLE

    @builtins.property  # the field ``property`` shadows the builtin in this class body
    def length(self) -> int:
        """Number of actions in the path."""
        return max(0, len(self.path) - 1)


@dataclass(frozen=True)
class Incomplete:
    """A budget ran out (``reason``: 'max-states', 'timeout', 'interrupted') after ``explored``."""

    reason: str
    explored: int
    name: str = OutcomeName.INCOMPLETE


Outcome = Verified | Counterexample | Incomplete


@dataclass
class CheckResult:
    """The outcome of a run plus what it established.

    Attributes
    ----------
    outcome : Outcome
    states : int
        Distinct states stored (symmetry classes when reduction is on).
    generated : int
        Successor computations (edges explored).
    max_depth : int
        Largest BFS/DFS depth of a stored state.
    frontier : int
        States left unexpanded because of the depth bound.
    seconds : float
        Wall-clock time (floats are for reporting only).
    statuses : dict
        Property name -> one of ``holds``, ``holds-within-bound``, ``violated``, ``unknown``
        (the run stopped first), ``witnessed``, ``not-witnessed``, ``unchecked`` (an
        ``eventually`` property with agent fairness under symmetry reduction).
    counterexamples : list of Counterexample
        Every violation found (the outcome is the first, shortest one).
    witnesses : dict
        ``sometimes`` property name -> path (tuple of Step) to a witness.
    symmetry : bool
        Whether symmetry reduction was on.
    """

    outcome: Any
    states: int
    generated: int
    max_depth: int
    frontier: int
    seconds: float
    statuses: dict = field(default_factory=dict)
    counterexamples: list = field(default_factory=list)
    witnesses: dict = field(default_factory=dict)
    symmetry: bool = False
    strategy: str = "bfs"
    cycles: int = 0

    @property
    def rate(self) -> float:
        """States per second (reporting only)."""
        return self.states / self.seconds if self.seconds > 0 else float("inf")

    def summary(self) -> dict:
        """A JSON-ready summary without the paths' states."""
        o = self.outcome
        d: dict = {"outcome": o.name, "states": self.states, "generated": self.generated,
                   "max_depth": self.max_depth, "frontier": self.frontier,
                   "seconds": round(self.seconds, 4), "symmetry": self.symmetry,
                   "strategy": self.strategy, "properties": dict(self.statuses),
                   "nontrivial_sccs": self.cycles}
        if isinstance(o, Verified):
            d["bound"] = dict(o.bound)
        elif isinstance(o, Incomplete):
            d["reason"] = o.reason
        else:
            d["violation"] = {"property": o.property, "kind": o.kind, "length": o.length,
                              "cycle_start": o.cycle_start, "reason": o.reason,
                              "claim": o.claim, "exact_replay": o.exact_replay}
        return d
