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
from dataclasses import dataclass
from typing import Any, Callable

from ..errors import InputError
from ..readings import Readings, get_reading
from .base import Algorithm
from .kepf import algo_kepf
from .oneaxis import algorithm_one_axis, algorithm_one_axis_straight
from .readings_ch3 import HALFPLANE, LINE46, OBSTACLES, RHO_M1
from .slack import algo_slack
from .surplus import algo_surplus

__all__ = ["ALGORITHMS", "TEST_VARIANTS", "get_algorithm", "load_plugin",
           "allows_multiplicity_at_fixed", "AlgorithmSpec", "ALGORITHM_SPECS", "register_algorithm",
           "algorithm_spec", "GOALS", "build_algorithm"]

GOALS = ("final", "surplus", "slack", "kepf", "uniform")
"""The goals an algorithm can aim at: ``final`` is the model's final configuration for
``n = km`` (Sections 3.2.1, 4.2.5, 5.2.2), ``surplus``/``slack`` those of Sections 3.6.2 and 3.7.2,
``kepf`` the k-EPF goal of Section 3.8, ``uniform`` the uniform k-circles of Section 6.2.1."""


@dataclass(frozen=True)
class AlgorithmSpec:
    """An algorithm of the thesis as the registry knows it.

    Attributes
    ----------
    key : str
        The ``--algorithm`` key.
    build : callable
        ``build(readings) -> Algorithm``: the ``Snapshot -> Plan`` function for the chosen
        readings (:class:`kverify.readings.Readings`); algorithms with no reading ignore it.
    models : tuple of str
        The model keys the algorithm is designed for; running it under another model is refused
        unless forced (the report then says so).
    goal : str
        One of :data:`GOALS`.
    section : str
        Where the thesis states it (``"3.4"``).
    readings : tuple of str
        The names of the readings (:mod:`kverify.readings`) the algorithm consults.
    test_variant : bool
        A deliberately broken variant for the checkers' quality tests.
    """

    key: str
    build: Callable[[Readings], Algorithm]
    models: tuple[str, ...]
    goal: str = "final"
    section: str = ""
    readings: tuple[str, ...] = ()
    test_variant: bool = False

    def __post_init__(self) -> None:
        if self.goal not in GOALS:
            raise ValueError(f"algorithm {self.key}: goal {self.goal!r} not in {GOALS}")


ALGORITHM_SPECS: dict[str, AlgorithmSpec] = {}
"""Every registered algorithm, by key (the Chapter 4-6 modules register theirs here)."""


def register_algorithm(spec: AlgorithmSpec) -> AlgorithmSpec:
    """Add ``spec`` to :data:`ALGORITHM_SPECS` (and its default build to :data:`ALGORITHMS`)."""
    ALGORITHM_SPECS[spec.key] = spec
    ALGORITHMS[spec.key] = spec.build(Readings())
    if spec.test_variant:
        _TEST_VARIANTS.add(spec.key)
    return spec


def algorithm_spec(key: str) -> AlgorithmSpec:
    """The registered spec of ``key`` (an :class:`InputError` naming the known keys)."""
    spec = ALGORITHM_SPECS.get(key)
    if spec is None:
        known = ", ".join(sorted(ALGORITHM_SPECS))
        raise InputError(None, "--algorithm", f"unknown algorithm {key!r} (known: {known})")
    return spec

ALGORITHMS: dict[str, Algorithm] = {
    "one-axis": algorithm_one_axis,
    "surplus": algo_surplus,
    "slack": algo_slack,
    "kepf": algo_kepf,
    "one-axis-no-collision-avoidance": algorithm_one_axis_straight,
}

_TEST_VARIANTS = {"one-axis-no-collision-avoidance"}
TEST_VARIANTS = _TEST_VARIANTS
"""Deliberately broken variants, registered only for quality tests of the checkers."""


def _fixed(fn: Algorithm) -> Callable[[Readings], Algorithm]:
    return lambda readings: fn


_BUILT: dict[tuple, Algorithm] = {}


def _per_readings(fn: Callable[..., Any], names: tuple[str, ...]) -> Callable[[Readings], Algorithm]:
    """``build(readings)`` for a Chapter 3 algorithm ``fn(snapshot, readings)``: the function
    itself under the default readings (so nothing changes without ``--reading``), else one
    closure per value of the readings it consults (cached, so plans are memoized per reading)."""

    def build(readings: Readings) -> Algorithm:
        key = (fn.__name__, tuple(readings.get(n) for n in names))
        if all(readings.get(n) == get_reading(n).default for n in names):
            return fn
        if key not in _BUILT:
            chosen = Readings(tuple((n, readings.get(n)) for n in names))

            def algorithm(snapshot: Any) -> Any:
                return fn(snapshot, chosen)

            algorithm.__name__ = f"{fn.__name__}[{','.join(f'{n}={v}' for n, v in chosen.chosen)}]"
            for attr in ("allows_multiplicity_at_fixed", "one_axis_progress"):
                if getattr(fn, attr, False) or (attr == "allows_multiplicity_at_fixed"
                                                and fn is algo_kepf):
                    setattr(algorithm, attr, True)
            if fn in (algorithm_one_axis, algorithm_one_axis_straight):
                algorithm.one_axis_progress = True  # type: ignore[attr-defined]
            _BUILT[key] = algorithm
        return _BUILT[key]

    return build


_CH3 = (LINE46, RHO_M1, HALFPLANE, OBSTACLES)
for _spec in (
    AlgorithmSpec("one-axis", _per_readings(algorithm_one_axis, _CH3), ("one-axis",), "final",
                  "3.4", readings=_CH3),
    AlgorithmSpec("surplus", _per_readings(algo_surplus, _CH3), ("one-axis",), "surplus",
                  "3.6.2", readings=_CH3),
    AlgorithmSpec("slack", _per_readings(algo_slack, _CH3), ("one-axis",), "slack", "3.7.2",
                  readings=_CH3),
    AlgorithmSpec("kepf", _per_readings(algo_kepf, _CH3), ("one-axis",), "kepf", "3.8.1",
                  readings=_CH3),
    AlgorithmSpec("one-axis-no-collision-avoidance",
                  _per_readings(algorithm_one_axis_straight, _CH3), ("one-axis",), "final",
                  "3.4", readings=_CH3, test_variant=True),
):
    register_algorithm(_spec)


def build_algorithm(name: str, readings: Readings | None = None) -> Algorithm:
    """The algorithm ``name`` (registry key or plug-in) built for ``readings``.

    Registered keys are built by their :class:`AlgorithmSpec` (a reading the algorithm does not
    consult changes nothing); plug-ins ignore readings.
    """
    spec = ALGORITHM_SPECS.get(name)
    if spec is None or readings is None:
        return get_algorithm(name)
    return spec.build(readings)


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
