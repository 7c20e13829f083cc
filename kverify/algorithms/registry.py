"""The algorithm registry: names for the command line, and user plug-ins.

``ALGORITHMS`` maps a key to an algorithm (``Snapshot -> Plan``):

* ``one-axis`` -- AlgorithmOneAxis (Algorithm 3.2, Section 3.4);
* ``surplus`` -- AlgoSurplus (Section 3.6.2), ``slack`` -- AlgoSlack (Section 3.7.2);
* ``kepf`` -- AlgokEPF (Section 3.8.1);
* ``one-axis-no-collision-avoidance`` -- TEST VARIANT, deliberately broken (Subprocedure 3.1
  without its collision-avoiding cases), for the model checker's quality test.

:func:`get_algorithm` accepts a key or ``package.module:function`` (:func:`load_plugin`); see
docs/plugins.md for a worked example.

Examples
--------
>>> sorted(ALGORITHMS)[:3]
['kepf', 'one-axis', 'one-axis-no-collision-avoidance']
>>> get_algorithm("nope")
Traceback (most recent call last):
...
kverify.errors.InputError: --algorithm: unknown algorithm 'nope' (known: kepf, one-axis, one-axis-no-collision-avoidance, slack, surplus; or package.module:function)
"""

from __future__ import annotations

import importlib
import os
import sys
from typing import Callable

from ..errors import InputError
from .base import Algorithm
from .kepf import algo_kepf
from .oneaxis import algorithm_one_axis, algorithm_one_axis_straight
from .slack import algo_slack
from .surplus import algo_surplus

__all__ = ["ALGORITHMS", "TEST_VARIANTS", "get_algorithm", "load_plugin",
           "allows_multiplicity_at_fixed"]

ALGORITHMS: dict[str, Algorithm] = {
    "one-axis": algorithm_one_axis,
    "surplus": algo_surplus,
    "slack": algo_slack,
    "kepf": algo_kepf,
    "one-axis-no-collision-avoidance": algorithm_one_axis_straight,
}

TEST_VARIANTS = frozenset({"one-axis-no-collision-avoidance"})
"""Deliberately broken variants, registered only for quality tests of the checkers."""


def load_plugin(spec: str) -> Algorithm:
    """Import ``package.module:function`` and return the function (a user algorithm).

    The current working folder is put on ``sys.path`` first (as ``python -m`` does), so a module
    next to the configuration files can be named directly.

    Raises :class:`~kverify.errors.InputError` naming the problem (no traceback).
    """
    mod_name, sep, fn_name = spec.partition(":")
    if os.getcwd() not in sys.path:          # like ``python -m``: modules of the working folder
        sys.path.insert(0, os.getcwd())
    if not sep or not mod_name or not fn_name:
        raise InputError(None, "--algorithm", f"plug-in must be package.module:function, got "
                                              f"{spec!r}")
    try:
        mod = importlib.import_module(mod_name)
    except ImportError as e:
        raise InputError(None, "--algorithm", f"cannot import {mod_name!r}: {e}") from None
    fn = getattr(mod, fn_name, None)
    if not callable(fn):
        raise InputError(None, "--algorithm", f"{mod_name!r} has no function {fn_name!r}")
    return fn


def get_algorithm(name: str) -> Algorithm:
    """The algorithm for a registry key or a ``package.module:function`` plug-in."""
    if name in ALGORITHMS:
        return ALGORITHMS[name]
    if ":" in name:
        return load_plugin(name)
    known = ", ".join(sorted(ALGORITHMS))
    raise InputError(None, "--algorithm", f"unknown algorithm {name!r} (known: {known}; or "
                                          f"package.module:function)")


def allows_multiplicity_at_fixed(algorithm: Callable) -> bool:
    """True for algorithms that gather robots on fixed points (AlgokEPF, Section 3.8)."""
    return algorithm is algo_kepf or bool(getattr(algorithm, "allows_multiplicity_at_fixed",
                                                  False))
