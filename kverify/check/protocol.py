"""The model interface of the bounded model checker (after stateright's ``TransitionSystem`` trait).

A model is a small object with ``init_states()``, ``actions(state)``, ``next_state(state,
action)`` and ``properties()``; optional hooks ``within_boundary(state)`` (states outside are
neither expanded nor checked), ``key(state)`` (the hashable identity of a state in the visited
set, default the state itself; e.g. the engine state without its event counters),
``representative(state)`` (a hashable canonical key of the state's symmetry class, for symmetry
reduction), ``intern(state)`` (an equal state sharing its parts with stored ones, applied to
every state before it is stored: memory), ``encode(state)``/``decode(code)`` (the compact form
a stored state is kept in: memory) and ``fair(labels)`` (whether a cycle whose transitions carry
the union ``labels`` of ``fairness_labels(state, action)`` is a fair run, Section 1.2.6: "each
robot is activated infinitely often"). :class:`TransitionSystem` is the base class with these
defaults (stateright's ``Model`` trait); a duck-typed model works too (:func:`as_system`).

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
>>> class Counter(TransitionSystem):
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
from typing import Any, Callable, Hashable, Iterable, Sequence

__all__ = ["TransitionSystem", "as_system", "Property", "ALWAYS", "SOMETIMES", "EVENTUALLY",
           "TRANSITION", "representative_of", "key_of", "within_boundary", "fairness_labels",
           "is_fair"]

ALWAYS = "always"
SOMETIMES = "sometimes"
EVENTUALLY = "eventually"
TRANSITION = "transition"


class TransitionSystem:
    """What the checker needs from a model, with stateright's defaults for the optional hooks.

    Subclasses define :meth:`init_states`, :meth:`actions`, :meth:`next_state` and
    :meth:`properties`; every other hook has a default that changes nothing (no boundary, the
    state is its own key, no symmetry, no interning, no fairness constraint, states stored as
    they are). :func:`kverify.check.explore.check` accepts any object with the four required
    methods: one that does not derive from this class is wrapped by :func:`as_system`, which
    looks its hooks up once.

    Examples
    --------
    >>> class Counter(TransitionSystem):
    ...     def init_states(self): return [0]
    ...     def actions(self, s): return ["inc"] if s < 3 else []
    ...     def next_state(self, s, a): return s + 1
    ...     def properties(self): return [Property.always("small", lambda m, s: s <= 3)]
    >>> c = Counter()
    >>> c.key(2), c.representative(2), c.fair(frozenset()), c.encode(2), c.decode(2)
    (2, 2, True, 2, 2)
    """

    #: whether ``representative`` is a real symmetry reduction (False: the default, the key)
    has_representative: bool = False
    #: whether ``fair`` constrains cycles (False: every cycle is a fair run)
    has_fairness: bool = False

    def init_states(self) -> Sequence[Hashable]:
        """Required: the initial states. (A required hook: no default, as in stateright's trait.)"""
        raise NotImplementedError

    def actions(self, state: Any) -> Iterable[Any]:
        """Required: the actions enabled in ``state``. (A required hook: no default, as in stateright's trait.)"""
        raise NotImplementedError

    def next_state(self, state: Any, action: Any) -> Any:
        """Required: the state ``action`` leads to (None: the action is not taken). (A required hook: no default, as in stateright's trait.)"""
        raise NotImplementedError

    def properties(self) -> Sequence["Property"]:
        """Required: the properties to check. (A required hook: no default, as in stateright's trait.)"""
        raise NotImplementedError

    def within_boundary(self, state: Any) -> bool:
        """States outside are stored but neither expanded nor checked (default: all inside)."""
        return True

    def key(self, state: Any) -> Hashable:
        """The identity of a state in the visited set (default: the state)."""
        return state

    def representative(self, state: Any) -> Hashable:
        """The key of the state's symmetry class (default: :meth:`key`, no reduction)."""
        return self.key(state)

    def intern(self, state: Any) -> Any:
        """An equal state sharing parts with stored ones (default: the state)."""
        return state

    def encode(self, state: Any) -> Any:
        """The compact form a stored state is kept in (default: the state itself)."""
        return state

    def decode(self, code: Any) -> Any:
        """The state of :meth:`encode`'s ``code`` (``decode(encode(s)) == s``)."""
        return code

    def fairness_labels(self, state: Any, action: Any) -> Iterable[Hashable]:
        """Labels of one step for fairness (default: none)."""
        return ()

    def fair(self, labels: frozenset) -> bool:
        """Whether a cycle carrying ``labels`` is a fair run (default: every cycle)."""
        return True


_HOOKS = ("within_boundary", "key", "representative", "intern", "encode", "decode",
          "fairness_labels", "fair")


class _Adapter(TransitionSystem):
    """A duck-typed model seen as a :class:`TransitionSystem`: its own hooks where it has them,
    the defaults elsewhere (looked up once, not per state)."""

    def __init__(self, model: Any) -> None:
        self.model = model
        self.init_states = model.init_states  # type: ignore[method-assign]
        self.actions = model.actions  # type: ignore[method-assign]
        self.next_state = model.next_state  # type: ignore[method-assign]
        self.properties = model.properties  # type: ignore[method-assign]
        for name in _HOOKS:
            hook = getattr(model, name, None)
            if hook is not None:
                setattr(self, name, hook)
        rep = getattr(model, "representative", None)
        self.has_representative = rep is not None
        if rep is None:
            self.representative = self.key  # type: ignore[method-assign]
        self.has_fairness = getattr(model, "fair", None) is not None


def as_system(model: Any) -> TransitionSystem:
    """``model`` itself when it derives from :class:`TransitionSystem`, else an adapter.

    Examples
    --------
    >>> class Duck:
    ...     def init_states(self): return [0]
    ...     def actions(self, s): return []
    ...     def next_state(self, s, a): return None
    ...     def properties(self): return []
    >>> ts = as_system(Duck())
    >>> isinstance(ts, TransitionSystem), ts.key(5), ts.has_representative
    (True, 5, False)
    """
    if isinstance(model, TransitionSystem):
        return model
    missing = [n for n in ("init_states", "actions", "next_state", "properties")
               if not callable(getattr(model, n, None))]
    if missing:
        raise TypeError(f"{type(model).__name__} is not a transition system: no "
                        + ", ".join(missing))
    return _Adapter(model)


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
    ts = as_system(model)
    return ts.representative if ts.has_representative else None


def key_of(model: Any) -> Callable[[Any], Hashable]:
    """The model's ``key`` hook (default: the state itself)."""
    return as_system(model).key


def within_boundary(model: Any, state: Any) -> bool:
    """The model's ``within_boundary(state)`` hook (default: every state is inside)."""
    return bool(as_system(model).within_boundary(state))


def fairness_labels(model: Any, state: Any, action: Any) -> frozenset:
    """Labels of one step for fairness (default: none)."""
    return frozenset(as_system(model).fairness_labels(state, action))


def is_fair(model: Any, labels: frozenset) -> bool:
    """Whether a cycle carrying ``labels`` is a fair run (default: every cycle is fair)."""
    return bool(as_system(model).fair(labels))
