"""The algorithm registry: names for the command line, and user plug-ins.

``ALGORITHMS`` maps a key to an algorithm (``Snapshot -> Plan``):

* ``one-axis`` -- AlgorithmOneAxis (Algorithm 3.2, Section 3.4);
* ``surplus`` -- AlgoSurplus (Section 3.6.2), ``slack`` -- AlgoSlack (Section 3.7.2);
* ``kepf`` -- AlgokEPF (Section 3.8.1); ``no-axis`` -- AlgorithmNoAxis (Algorithm 4.1, Section 4.4);
* ``one-axis-no-collision-avoidance`` -- TEST VARIANT, deliberately broken (Subprocedure 3.1
  without its collision-avoiding cases), for the model checker's quality test.

:func:`get_algorithm` accepts a key or ``package.module:function`` (:func:`load_plugin`); see
docs/plugins.md for a worked example. A plug-in is imported only when the *user* names it (an
``--algorithm`` option): a name read from a file (a trace, a checkpoint) is resolved with
:func:`algorithm_from_file`, which accepts a built-in key, or a plug-in only when it equals the
one the user named on the command line; nothing named only inside a file is ever imported.

Examples
--------
>>> sorted(ALGORITHMS)[:3]
['fat-robot', 'kepf', 'no-axis']
>>> get_algorithm("nope")  # doctest: +ELLIPSIS
Traceback (most recent call last):
...
kverify.errors.InputError: --algorithm: unknown algorithm 'nope' (known: fat-robot, kepf, ...)
"""

from __future__ import annotations

import importlib
import os
import re
import sys
from dataclasses import dataclass
from typing import Any, Callable

from ..errors import InputError
from ..readings import Readings, get_reading
from .base import Algorithm
from .kepf import algo_kepf
from .algorithm_one_axis import algorithm_one_axis, algorithm_one_axis_straight
from .readings_ch3 import HALFPLANE, I3_MOVE, LINE46, OBSTACLES, RHO_M1
from .surplus_slack import algo_slack, algo_surplus

__all__ = ["ALGORITHMS", "TEST_VARIANTS", "get_algorithm", "load_plugin", "algorithm_from_file",
           "allows_multiplicity_at_fixed", "AlgorithmSpec", "ALGORITHM_SPECS", "register_algorithm",
           "algorithm_spec", "GOALS", "Resolved", "resolve_algorithm", "algorithm_goal",
           "build_algorithm"]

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
    theorem : str
        The id (``proofs/claims.toml``) of the thesis's correctness theorem for the algorithm
        (``"thm-3.5.10"``): the claim a model-checking counterexample of termination or safety
        is filed against.
    """

    key: str
    build: Callable[[Readings], Algorithm]
    models: tuple[str, ...]
    goal: str = "final"
    section: str = ""
    readings: tuple[str, ...] = ()
    test_variant: bool = False
    theorem: str = ""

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


_CH3 = (LINE46, RHO_M1, HALFPLANE, OBSTACLES, I3_MOVE)
for _spec in (
    AlgorithmSpec("one-axis", _per_readings(algorithm_one_axis, _CH3), ("one-axis",), "final",
                  "3.4", readings=_CH3, theorem="thm-3.5.10"),
    AlgorithmSpec("surplus", _per_readings(algo_surplus, _CH3), ("one-axis",), "surplus",
                  "3.6.2", readings=_CH3, theorem="thm-3.6.2"),
    AlgorithmSpec("slack", _per_readings(algo_slack, _CH3), ("one-axis",), "slack", "3.7.2",
                  readings=_CH3, theorem="thm-3.7.5"),
    AlgorithmSpec("kepf", _per_readings(algo_kepf, _CH3), ("one-axis",), "kepf", "3.8.1",
                  readings=_CH3, theorem="thm-3.8.3"),
    AlgorithmSpec("one-axis-no-collision-avoidance",
                  _per_readings(algorithm_one_axis_straight, _CH3), ("one-axis",), "final",
                  "3.4", readings=_CH3, test_variant=True, theorem="thm-3.5.10"),
):
    register_algorithm(_spec)


_PLUGIN_RE = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)*"
                        r":[A-Za-z_][A-Za-z0-9_]*$")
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

    Only for a name the user typed (``--algorithm``). While the module is imported the current
    working folder is on ``sys.path`` (as with ``python -m``), so a module next to the
    configuration files can be named directly; it is removed again afterwards.

    Raises :class:`~kverify.errors.InputError` naming the problem (no traceback).
    """
    if not isinstance(spec, str) or not _PLUGIN_RE.match(spec):
        raise InputError(None, "--algorithm", f"plug-in must be package.module:function, got "
                                              f"{str(spec)[:80]!r}")
    mod_name, _, fn_name = spec.partition(":")
    cwd = os.getcwd()
    added = cwd not in sys.path
    if added:
        sys.path.insert(0, cwd)
    try:
        mod = importlib.import_module(mod_name)
    except ImportError as e:
        raise InputError(None, "--algorithm", f"cannot import {mod_name!r}: {e}") from None
    except Exception as e:  # noqa: BLE001 - the user's module failed while importing
        raise InputError(None, "--algorithm",
                         f"importing {mod_name!r} failed: {type(e).__name__}: {e}") from None
    finally:
        if added and cwd in sys.path:
            sys.path.remove(cwd)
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


def algorithm_from_file(name: object, user: str | None = None, where: str = "algorithm"
                        ) -> Algorithm:
    """The algorithm a file (trace, checkpoint) names, without importing anything it names.

    ``name`` is accepted when it is a built-in key; a plug-in ``module:function`` only when the
    user named the same plug-in on the command line (``user``), which is then loaded. Anything
    else is an :class:`InputError` (exit 2) that says how to run it, and nothing is imported.

    Examples
    --------
    >>> algorithm_from_file("one-axis") is ALGORITHMS["one-axis"]
    True
    >>> algorithm_from_file("os:system")
    Traceback (most recent call last):
    ...
    kverify.errors.InputError: algorithm: names the plug-in 'os:system'; a plug-in named only inside a file is never imported: pass --algorithm os:system to run it
    """
    if not isinstance(name, str):
        raise InputError(None, where, f"must be an algorithm key, got {str(name)[:60]!r}")
    if user is not None and user != name:
        raise InputError(None, "--algorithm", f"{user!r} does not match the file's algorithm "
                                              f"{name[:80]!r}")
    if name in ALGORITHMS:
        return ALGORITHMS[name]
    if ":" in name:
        if user is None:
            raise InputError(None, where, f"names the plug-in {name[:80]!r}; a plug-in named only "
                                          f"inside a file is never imported: pass --algorithm "
                                          f"{name[:80]} to run it")
        return load_plugin(user)
    known = ", ".join(sorted(ALGORITHMS))
    raise InputError(None, where, f"unknown algorithm {name[:80]!r} (known: {known})")


def allows_multiplicity_at_fixed(algorithm: Callable) -> bool:
    """True for algorithms that gather robots on fixed points (AlgokEPF, Section 3.8)."""
    return algorithm is algo_kepf or bool(getattr(algorithm, "allows_multiplicity_at_fixed",
                                                  False))


@dataclass(frozen=True)
class Resolved:
    """An algorithm resolved for one run: the function, its goal, the models it declares.

    Attributes
    ----------
    name : str
        The ``--algorithm`` text (a registry key or ``package.module:function``).
    fn : Algorithm
        The ``Snapshot -> Plan`` function, built for the run's readings.
    goal : str or None
        The declared goal (:data:`GOALS`); None for a plug-in that declares none (the model's
        :meth:`~kverify.models.spec.ModelSpec.goal_for` then picks the regime's goal).
    models : tuple of str or None
        The declared models; None for a plug-in that declares none (it runs under any model).
    forced : bool
        True when the run's model is not among ``models`` and ``--force`` ran it anyway.
    """

    name: str
    fn: Algorithm
    goal: str | None
    models: tuple[str, ...] | None
    forced: bool = False


def _declared(fn: Algorithm, attr: str) -> object:
    return getattr(fn, attr, None)


def algorithm_goal(name: str) -> str | None:
    """The goal an algorithm declares (its registry entry, or a plug-in's ``goal`` attribute)."""
    spec = ALGORITHM_SPECS.get(name)
    if spec is not None:
        return spec.goal
    g = _declared(get_algorithm(name), "goal")
    return g if isinstance(g, str) else None


def resolve_algorithm(name: str, model: str = "one-axis", readings: Readings | None = None,
                      force: bool = False) -> Resolved:
    """The algorithm ``name`` for a run under model key ``model``.

    A registry entry is built for ``readings`` (:meth:`AlgorithmSpec.build`) and declares its
    models and goal; a plug-in may declare them with the attributes ``models`` (a tuple of model
    keys) and ``goal``. Running an algorithm under a model it does not declare is an
    :class:`~kverify.errors.InputError` (exit 2, one line) unless ``force``; the result then
    says ``forced``.

    Examples
    --------
    >>> resolve_algorithm("one-axis").goal
    'final'
    >>> resolve_algorithm("one-axis", "fat-one-axis")
    Traceback (most recent call last):
    ...
    kverify.errors.InputError: --model: algorithm 'one-axis' is designed for one-axis, not fat-one-axis (--force runs it anyway)
    >>> resolve_algorithm("one-axis", "fat-one-axis", force=True).forced
    True
    """
    readings = readings or Readings()
    spec = ALGORITHM_SPECS.get(name)
    goal: str | None
    models: tuple[str, ...] | None
    if spec is not None:
        fn, goal, models = spec.build(readings), spec.goal, spec.models
    else:
        fn = get_algorithm(name)
        g, ms = _declared(fn, "goal"), _declared(fn, "models")
        if g is not None and (not isinstance(g, str) or g not in GOALS):
            raise InputError(None, "--algorithm", f"plug-in {name!r} declares goal {g!r}, not one "
                                                  f"of {', '.join(GOALS)}")
        if ms is not None and (not isinstance(ms, (tuple, list))
                               or not all(isinstance(x, str) for x in ms)):
            raise InputError(None, "--algorithm", f"plug-in {name!r}: models must be a tuple of "
                                                  f"model keys")
        goal = g if isinstance(g, str) else None
        models = None if ms is None else tuple(ms)  # type: ignore[arg-type]
        from ..models.keys import MODEL_KEYS

        bad = [x for x in models or () if x not in MODEL_KEYS]
        if bad:
            raise InputError(None, "--algorithm", f"plug-in {name!r} declares unknown model "
                                                  f"{bad[0]!r}; models are {', '.join(MODEL_KEYS)}")
    forced = models is not None and model not in models
    if forced and not force:
        raise InputError(None, "--model", f"algorithm {name!r} is designed for "
                         f"{', '.join(models or ())}, not {model} (--force runs it anyway)")
    return Resolved(name, fn, goal, models, forced)
