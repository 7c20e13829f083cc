"""The model interface of the bounded model checker (after stateright's ``TransitionSystem`` trait).

A model is a small object with ``init_states()``, ``actions(state)``, ``next_state(state,
action)`` and ``properties()``; optional hooks ``within_boundary(state)`` (states outside are
neither expanded nor checked), ``key(state)`` (the hashable identity of a state in the visited
set, default the state itself; e.g. the engine state without its event counters),
``representative(state)`` (a hashable canonical key of the state's symmetry class, for symmetry
reduction), ``intern(state)`` (an equal state sharing its parts with stored ones, applied to
every state before it is stored: memory) and ``fair(labels)`` (whether a cycle whose transitions carry the union ``labels`` of
``fairness_labels(state, action)`` is a fair run, Section 1.2.6: "each robot is activated
infinitely often").

Fairness labels name concrete agents (robot indices), which symmetry reduction renames; so under
symmetry reduction ``eventually`` properties are decided on the quotient graph only where that
is sound (:func:`kverify.check.liveness.analyse_eventually_quotient`: no cycle, or a cycle lifted
to a fair concrete one); elsewhere they stay ``unknown`` and the unreduced run decides them.

Properties are data (:class:`Property`): ``always`` (an invariant of every reachable state),
``sometimes`` (some reachable state satisfies it; the witness is reported), ``eventually`` (every
maximal run reaches a state satisfying it: a violation is a deadlocked run or a fair cycle that
avoids it) and ``transition`` (a predicate of every explored step ``(s, a, s')``, used for the
progress measures of Lemmas 3.5.4-3.5.9 and for "final configurations stay final").

Layer 6 (check): imports nothing from kverify above the numbers layer.

Examples
--------
>>> class Counter:
...     def init_states(self): return [0]
...     def actions(self, s): return ["inc"] if s < 3 else []
...     def next_state(self, s, a): return s + 1
...     def properties(self): return [Property.always("small", lambda m, s: s <= 3)]
>>> isinstance(Counter(), TransitionSystem)
True
>>> [p.kind for p in Counter().properties()]
['always']
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Hashable, Iterable, Protocol, Sequence, runtime_checkable

__all__ = ["TransitionSystem", "Property", "ALWAYS", "SOMETIMES", "EVENTUALLY", "TRANSITION",
           "representative_of", "key_of", "within_boundary", "fairness_labels", "is_fair",
           "liveness_under_symmetry"]

ALWAYS = "always"
SOMETIMES = "sometimes"
EVENTUALLY = "eventually"
TRANSITION = "transition"


@runtime_checkable
class TransitionSystem(Protocol):
    """What the checker needs from a model: initial states, actions, successor, properties."""

    def init_states(self) -> Sequence[Hashable]: ...

    def actions(self, state: Any) -> Iterable[Any]: ...

    def next_state(self, state: Any, action: Any) -> Any: ...

    def properties(self) -> Sequence["Property"]: ...


@dataclass(frozen=True)
class Property:
    """A named property of a model.

    Attributes
    ----------
    name : str
        Shown in reports and counterexamples.
    kind : str
        ``'always'``, ``'sometimes'``, ``'eventually'`` or ``'transition'``.
    test : callable
        ``test(model, state) -> bool`` (``test(model, state, action, next_state) -> bool`` for
        ``'transition'``). It may return a string instead of ``False`` to explain a failure.
    claim : str or None
        The thesis claim this property checks (``'lem-3.5.3'``), for findings.
    applies : callable or None
        ``applies(model) -> bool``, asked after the search: False means the property never
        had anything to judge on the explored graph (a progress measure without a moving
        candidate), and an unviolated property is then reported ``not-applicable``, never as
        holding.
    """

    name: str
    kind: str
    test: Callable[..., Any]
    claim: str | None = None
    applies: Callable[[Any], bool] | None = None

    @staticmethod
    def always(name: str, test: Callable[[Any, Any], Any], claim: str | None = None
               ) -> "Property":
        """Every reachable state satisfies ``test``."""
        return Property(name, ALWAYS, test, claim)

    @staticmethod
    def sometimes(name: str, test: Callable[[Any, Any], Any], claim: str | None = None
                  ) -> "Property":
        """Some reachable state satisfies ``test`` (the first one found is the witness)."""
        return Property(name, SOMETIMES, test, claim)

    @staticmethod
    def eventually(name: str, test: Callable[[Any, Any], Any], claim: str | None = None
                   ) -> "Property":
        """Every maximal (fair) run reaches a state satisfying ``test``."""
        return Property(name, EVENTUALLY, test, claim)

    @staticmethod
    def transition(name: str, test: Callable[[Any, Any, Any, Any], Any],
                   claim: str | None = None,
                   applies: Callable[[Any], bool] | None = None) -> "Property":
        """Every explored step ``state --action--> next`` satisfies ``test``."""
        return Property(name, TRANSITION, test, claim, applies)


def representative_of(model: Any) -> Callable[[Any], Hashable] | None:
    """The model's ``representative`` hook, or ``None`` (no symmetry reduction)."""
    return getattr(model, "representative", None)


def key_of(model: Any) -> Callable[[Any], Hashable]:
    """The model's ``key`` hook (default: the state itself)."""
    hook = getattr(model, "key", None)
    return hook if hook is not None else (lambda s: s)


def liveness_under_symmetry(model: Any) -> bool:
    """Whether ``eventually`` properties can be decided on the symmetry-reduced graph."""
    return getattr(model, "fair", None) is None or bool(getattr(model, "fairness_invariant",
                                                                 False))


def within_boundary(model: Any, state: Any) -> bool:
    """The model's ``within_boundary(state)`` hook (default: every state is inside)."""
    hook = getattr(model, "within_boundary", None)
    return True if hook is None else bool(hook(state))


def fairness_labels(model: Any, state: Any, action: Any) -> frozenset:
    """Labels of one step for fairness (default: none)."""
    hook = getattr(model, "fairness_labels", None)
    return frozenset() if hook is None else frozenset(hook(state, action))


def is_fair(model: Any, labels: frozenset) -> bool:
    """Whether a cycle carrying ``labels`` is a fair run (default: every cycle is fair)."""
    hook = getattr(model, "fair", None)
    return True if hook is None else bool(hook(labels))
