"""Bounded model checking of robot algorithms over the engine's semantics (issue 7).

The generic core (after stateright): :class:`TransitionSystem` protocol and :class:`Property`
(:mod:`kverify.check.protocol`), :func:`check` with breadth-first (shortest counterexample first)
or depth-first search, depth bound, state budget, timeout and interrupt
(:mod:`kverify.check.explore`), liveness by deadlocks and fair cycles
(:mod:`kverify.check.liveness`), outcomes :class:`Verified`, :class:`Counterexample`,
:class:`Incomplete` (:mod:`kverify.check.outcome`), reference models (:mod:`kverify.check.toy`).

Layer 6: may import numbers, geometry, symmetry, models, algorithms and engine, nothing above.
"""

from .explore import Options, check, path_to
from .protocol import TransitionSystem, Property
from .outcome import CheckResult, Counterexample, Incomplete, Step, Verified

__all__ = ["TransitionSystem", "Property", "check", "Options", "path_to", "CheckResult", "Counterexample",
           "Incomplete", "Verified", "Step"]
