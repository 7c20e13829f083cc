"""Claims of Chapter 5 (OpaqueAlgorithm1 / OpaqueAlgorithm2) checked by the bounded model
checker, in the shape of :data:`kverify.proofs.modelcheck.CLAIM_PROPERTIES`.

Instances are :data:`kverify.check.instances.CHAPTER5` under their model
(:data:`~kverify.check.instances.CHAPTER5_MODEL`), identity local frames (the algorithms'
equivariance under rotations, reflections and scales is tested separately in
tests/test_opaque_algorithms.py), and one or more reading combinations (:data:`READING_SETS`).
Properties read from the checker (:mod:`kverify.check.robots`): ``no multiplicity point``,
``no possible collision``, ``solvability preserved``, ``final configurations stay final``,
termination, and the Chapter 5 properties of :mod:`kverify.check.opaque_properties`: C(t)
never in U1 (U1 u U2 for opaque-2), fixed points once inside H(t) stay inside, the colour
changes, and each measure Z_1-Z_6 and V_i as a transition property of the lemma that states
it (Lemma 5.4.7: Z_4's count alone is *partial*; its checks read the whole Z_4 once per
reading of g, :data:`CLAIM_VARIANTS`).

Examples
--------
>>> sorted(CHAPTER5_CLAIMS)[:3]
['def-5.3.3.1-phases', 'def-5.4.2-phases', 'lem-5.3.10']
>>> CHAPTER5_CLAIMS["thm-5.3.14"][0]
'opaque-1'
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

from .outcomes import Evidence, ProofOutcome, combine

__all__ = ["Instance5", "INSTANCES5", "READING_SETS", "CHAPTER5_CLAIMS", "chapter5_model",
           "instance5_result", "instance5_depth_result", "DEPTH5", "readings_depth_result",
           "depth_outcome", "chapter5_evidence", "budget_text", "register_chapter5", "set_readings",
           "check_name", "CLAIM_VARIANTS", "claim_spec", "RIGID", "RIGID_SKIP", "NONRIGID_SKIP", "RIGID_ASYNC", "rigid_family",
           "Grid5", "GRIDS5",
           "GRID_CLAIMS", "GRID_FILTERS", "grid5_run", "grid5_evidence", "grid_check_name"]

READING_SETS: dict[str, tuple[str, ...]] = {
    "default": (),
    "repair": ("opaque.phase1-clause2=notP7", "opaque.m21-mover=unplaced",
               "opaque.p7-vacuous=nonempty"),
    "repair-seen": ("opaque.phase1-clause2=notP7", "opaque.m21-mover=unplaced",
                    "opaque.p7-vacuous=nonempty", "opaque2.counts=assume-seen"),
    "fixed-q": ("opaque.measure-dest=fixed",),
    "m2-undefined": ("opaque2.m2-degenerate=undefined",),
    "repair-seen-fixed-q": ("opaque.phase1-clause2=notP7", "opaque.m21-mover=unplaced",
                            "opaque.p7-vacuous=nonempty", "opaque2.counts=assume-seen",
                            "opaque.measure-dest=fixed"),
}
"""Named reading combinations: the defaults, the readings under which Figure 5.6's FSYNC
run reaches a final configuration (docs/interpretations.md, 5.3.x), and the measures read with
``q_i(t') = q_i(t)`` (``opaque.measure-dest=fixed``)."""


RIGID = "1000"
"""delta of the rigid runs (a bound, not a reading: the thesis allows any delta > 0). Every path
of the hand-made instances and of the 3x3 grid classes is shorter than 1000 (their coordinates
are below 40 and the destinations lie on 𝒞 or on the circles C(f, rho)), so the stop family is
{destination} and every move is rigid. Rigid moves are moves the non-rigid adversary of any
delta may also choose, so a counterexample found here is one for every delta; a pass holds within
this bound only (with delta = 1/10 the stops {destination, half way, delta} of every mover
multiply at each round and the coordinates gain a nested square root per stop, which is what
keeps the delta = 1/10 graphs from being exhaustive: docs/modelcheck.md, Chapter 5)."""


@dataclass(frozen=True)
class Instance5:
    """One Chapter 5 instance: configuration key, scheduler, reading set, the adversary's
    minimum move ``delta`` (1/10, or :data:`RIGID`)."""

    key: str
    scheduler: str
    readings: str = "default"
    delta: str = "1/10"

    @property
    def model_algorithm(self) -> tuple[str, str]:
        from ..check.instances import CHAPTER5_MODEL
        return CHAPTER5_MODEL[self.key]

    @property
    def label(self) -> str:
        d = "" if self.delta == "1/10" else f"(delta={self.delta})"
        return f"{self.key}/{self.model_algorithm[1]}/{self.scheduler}{d}/{self.readings}"


def _fam(keys: tuple[str, ...], scheds: tuple[str, ...], sets: tuple[str, ...]
         ) -> tuple[Instance5, ...]:
    return tuple(Instance5(k, s, r) for k in keys for s in scheds for r in sets)


_O1 = ("o1-fasym-outside", "o1-fasym-hidden", "o1-fasym-inside", "o1-fmult-k1", "o1-fmult-k2",
       "o1-fchir-k1")
_O2 = ("o2-fixed-outside", "o2-interior", "o2-fchir-k1", "o2-k2", "o2-hidden", "o2-phase4-red",
       "o2-m2-foot", "o2-phase4-k2")

INSTANCES5: dict[str, tuple[Instance5, ...]] = {
    "opaque-1": _fam(_O1, ("fsync", "ssync"), ("default", "repair", "fixed-q")),
    "opaque-1-asym": _fam(("o1-fasym-outside", "o1-fasym-hidden", "o1-fasym-inside",
                           "o1-fchir-k1"),
                          ("fsync", "ssync"), ("default", "repair")),
    "opaque-1-sym-odd": _fam(("o1-fmult-k1",), ("fsync", "ssync"), ("default", "repair")),
    "opaque-1-u1": _fam(("o1-u1-k1",), ("fsync", "ssync"), ("default", "repair")),
    "opaque-2": _fam(_O2, ("fsync", "ssync"), ("default", "repair-seen", "repair-seen-fixed-q")),
    "opaque-2-u2": _fam(("o2-u2-k1",), ("fsync",), ("default", "repair-seen")),
    "opaque-2-u1": _fam(("o2-u1-k1",), ("fsync",), ("default", "repair-seen", "m2-undefined")),
}
"""Instance families (each explored once per budget and cached)."""

RIGID_SKIP: dict[str, str] = {
    "o2-fixed-outside": "not exhaustive with delta = 1000 either: 4 states in 26 CPU s within "
                        "60 s (script M2 moves a vertex by a distance with a square root along a "
                        "bisector with two: every round nests the coordinates deeper)",
    "o2-hidden": "not exhaustive with delta = 1000 either: more than 3,000 states in 30 s "
                 "(FSYNC, both reading sets)",
}
"""Instances left out of the rigid families, and why (measured 2026-12-17, docs/modelcheck.md);
their delta = 1/10 runs stay in the delta = 1/10 checks."""

NONRIGID_SKIP: dict[str, str] = {
    "o2-m2-foot": "added for the rigid bound (issue 14, third round): with delta = 1/10 a "
                  "script M2 mover may stop half way or at delta, the interior robot's foot "
                  "is then no robot and script M1 moves it (no deadlock), and the coordinates "
                  "gain square roots (kverify check --delta 1/10, FSYNC: Z_3 violated at the "
                  "stop at exactly delta after 22 states, as on o2-interior; not explored to "
                  "exhaustion)",
}
"""Instances left out of the delta = 1/10 families, and why; their rigid runs are checked.
``o2-phase4-k2`` was left out until 18 December (one exploration did not return within 150 s
with a 90 s timeout); its delta = 1/10 rows are in the family again since the eighth pass of
issue 14: each returns within its budget, incomplete at 3 states (the Z_6 measure test's exact
sign of g_i(t) - g_i(t') - delta on the way to the algebraic z_iq; docs/modelcheck.md, Chapter 5,
ninth pass), and the row names the budget that stopped it (:func:`budget_text`)."""

RIGID_ASYNC = ("o1-u1-k1", "o1-fasym-hidden", "o1-fmult-k1", "o1-fasym-outside",
               "o1-fasym-inside", "o1-fchir-k1", "o1-fmult-k2", "o2-interior", "o2-fchir-k1",
               "o2-k2", "o2-phase4-red")
"""Instances whose rigid ASYNC graphs are explored too (the properties that ASYNC checks: the
measures are FSYNC/SSYNC round properties and are not applicable under ASYNC, so a family read
for a measure leaves its ASYNC rows out)."""


def rigid_family(family: str, measures: bool = False) -> tuple[Instance5, ...]:
    """The instances of ``family`` with delta = :data:`RIGID` (without :data:`RIGID_SKIP`), and
    their ASYNC runs (:data:`RIGID_ASYNC`) unless the claim reads a measure.

    >>> [i.label for i in rigid_family("opaque-1-u1")][:3]
    ['o1-u1-k1/opaque-1/fsync(delta=1000)/default', 'o1-u1-k1/opaque-1/fsync(delta=1000)/repair', 'o1-u1-k1/opaque-1/ssync(delta=1000)/default']
    >>> len(rigid_family("opaque-1-u1")), len(rigid_family("opaque-1-u1", measures=True))
    (6, 4)
    """
    out = [Instance5(i.key, i.scheduler, i.readings, RIGID) for i in INSTANCES5[family]
           if i.key not in RIGID_SKIP]
    if not measures:
        keys = dict.fromkeys(i.key for i in INSTANCES5[family] if i.key in RIGID_ASYNC)
        sets = dict.fromkeys(i.readings for i in INSTANCES5[family])
        out += [Instance5(k, "async", r, RIGID) for k in keys for r in sets]
    return tuple(out)


def _delta(d: str) -> Any:
    from ..numbers import parse_number
    return parse_number(d)

_SAFETY = ("no multiplicity point", "no possible collision")
_TERM = ("termination (every fair run reaches a final configuration)",)


def _mp(alg: str, phase: str) -> str:
    from ..check.opaque_properties import measure_property_name
    return measure_property_name(alg, phase)


def _t52(reading: str) -> str:
    from ..check.opaque_properties import table52_property_name
    return table52_property_name(reading)


def _some_phase() -> str:
    from ..check.opaque_properties import SOME_PHASE
    return SOME_PHASE


_SOME = _some_phase()
_U1 = ("solvability preserved", "C(t) never in U1")
_U12 = ("C(t) never in U1 u U2",)
_Z1, _Z2, _V3 = (_mp("opaque-1", p) for p in ("Phase1", "Phase2", "Phase3"))
_Z3, _Z4, _Z5, _Z6, _V5 = (_mp("opaque-2", p) for p in ("PHASE1", "PHASE2", "PHASE3", "PHASE4",
                                                         "PHASE5"))

CHAPTER5_CLAIMS: dict[str, tuple[str, tuple[str, ...], bool]] = {
    "lem-5.3.4": ("opaque-1-asym", _U1, False),
    "lem-5.3.5": ("opaque-1-sym-odd", _U1, False),
    "lem-5.3.6": ("opaque-1", (_Z1,), False),
    "lem-5.3.7": ("opaque-1", (_Z1,), False),
    "lem-5.3.8": ("opaque-1", (_Z2,), False),
    "lem-5.3.9": ("opaque-1", (_Z2,), False),
    "lem-5.3.10": ("opaque-1", (_Z2,), False),
    "lem-5.3.11": ("opaque-1", (_Z2,), False),
    "lem-5.3.12": ("opaque-1", (_V3,), False),
    "lem-5.3.13": ("opaque-1", (_V3,), False),
    "thm-5.3.14": ("opaque-1", (), False),
    "thm-5.3.1": ("opaque-1-u1", ("final configuration reached",), True),
    "thm-5.4.2": ("opaque-2-u1", ("final configuration reached",), True),
    "lem-5.4.3": ("opaque-2", _U12, False),
    "lem-5.4.4": ("opaque-2", _U12, False),
    "lem-5.4.5": ("opaque-2", (_Z3,), False),
    "lem-5.4.6": ("opaque-2", (_Z3,), False),
    "lem-5.4.7": ("opaque-2", (_Z4, "fixed points once inside H(t) stay inside"), True),
    "lem-5.4.8": ("opaque-2", (_Z5,), False),
    "lem-5.4.9": ("opaque-2", (_Z5,), False),
    "lem-5.4.10": ("opaque-2", (_Z6,), False),
    "lem-5.4.11": ("opaque-2", (_Z6,), False),
    "lem-5.4.12": ("opaque-2", (_Z6,), False),
    "lem-5.4.13": ("opaque-2", (_Z6,), False),
    "lem-5.4.14": ("opaque-2", (_V5,), False),
    "lem-5.4.15": ("opaque-2", (_V5,), False),
    "thm-5.4.16": ("opaque-2", (), False),
    "def-5.4.2-phases": ("opaque-2", ("colour changes only Blue -> Red at the colour switch",),
                         True),
    # Table 5.2 as a round property and the coverage of the phases (every non-final C(t) is in
    # some phase; issue 14, eleventh pass); partial: the conditions of Table 5.1 themselves have
    # no independent check (they are the implementation's)
    "def-5.3.3.1-phases": ("opaque-1", (_t52("global"), _SOME), True),
}
"""claim -> (instance family, properties read (empty: the merged outcome), partial).

``thm-5.3.1`` and ``thm-5.4.2`` are negative controls (U1 under every adversary of the bound,
OpaqueAlgorithm1 / OpaqueAlgorithm2 only: *partial*): the claim is an
impossibility, so *never reaching* a final configuration on the instance is consistent with it
and a witnessed final configuration refutes it."""


def _z4(g: str) -> str:
    from ..check.opaque_properties import z4_property_name
    return z4_property_name(g)


CLAIM_VARIANTS: dict[str, tuple[tuple[str, str, str, str], ...]] = {
    "lem-5.4.7": tuple(("opaque2.z4-g", g, _Z4, _z4(g)) for g in ("definition", "proof")),
    "def-5.3.3.1-phases": tuple(("opaque.table52-phase", r, _t52("global"), _t52(r))
                                for r in ("global", "observer")),
}
"""claim -> its checks' variants ``(reading, value, property replaced, property read)``: one
check per value (and per reading set and delta), each reading the property of that value
instead of the one :data:`CHAPTER5_CLAIMS` names; every value's property is decided on the
same exploration (the reading changes what is judged, not what runs). Lemma 5.4.7 reads the
whole of Z_4 = (N_5, g) under each reading of g (``opaque2.z4-g``, docs/interpretations.md 5.4.3),
so its variant checks are not partial; the count alone stays the property of
:data:`CHAPTER5_CLAIMS` (its plant, its tests). Table 5.2 (``def-5.3.3.1-phases``) is read of the
phase of C(t) (``global``) and of the phase each moving robot decides (``observer``), reading
``opaque.table52-phase``; its variant checks stay partial (:data:`_PARTIAL_VARIANTS`).

>>> [v[1] for v in CLAIM_VARIANTS["lem-5.4.7"]]
['definition', 'proof']
"""


_PARTIAL_VARIANTS = frozenset({"def-5.3.3.1-phases"})
"""Claims whose variant checks keep the claim's *partial* (the variant changes the reading of
a partial property, not how much of the claim is read)."""


def _round_only(names: tuple[str, ...]) -> bool:
    """Whether a property read is an FSYNC/SSYNC round property (a measure, Table 5.2): not
    applicable under ASYNC, whose rows are then left out (no vacuous pass)."""
    return any(n.startswith(("measure ", "Table 5.2")) for n in names)


def claim_spec(claim: str, variant: str | None) -> tuple[str, tuple[str, ...], bool,
                                                          tuple[str, ...]]:
    """``(family, properties read, partial, extra readings)`` of ``claim``'s check for
    ``variant`` (a value of :data:`CLAIM_VARIANTS`; ``None``: :data:`CHAPTER5_CLAIMS`)."""
    family, names, partial = CHAPTER5_CLAIMS[claim]
    if variant is None:
        return family, names, partial, ()
    for reading, value, old, new in CLAIM_VARIANTS[claim]:
        if value == variant:
            return (family, tuple(new if n == old else n for n in names),
                    partial and claim in _PARTIAL_VARIANTS, (f"{reading}={value}",))
    raise KeyError(f"{claim}: no variant {variant!r}")


def chapter5_model(inst: Instance5) -> Any:
    """The checker model of ``inst``: :class:`kverify.check.robots.RobotSystem`, whose
    properties include the Chapter 5 ones (:mod:`kverify.check.opaque_properties`)."""
    from ..check.instances import CHAPTER5
    from ..check.robots import RobotSystem
    from ..check.decide import build_system
    from ..readings import Readings

    config = CHAPTER5[inst.key]
    model_key, alg = inst.model_algorithm
    system = build_system(config, alg, inst.scheduler, model=model_key,
                          delta=_delta(inst.delta),
                          readings=Readings.parse(list(READING_SETS[inst.readings])))
    m = RobotSystem(system, config, alg, frames="identity", liveness=True,
                    progress_measure=True)
    # Table 5.2's round properties on every opaque-1 row (def-5.3.3.1-phases reads them; the
    # rows are shared by the family's claims, whose properties are unchanged)
    setattr(m, "phase_tables", alg == "opaque-1")
    return m


DEPTH5 = 3
"""Rounds of the depth-bounded delta = 1/10 explorations (issue 14, sixth pass). A delta = 1/10
row whose whole graph is not explored within the budget is explored again with this BFS depth
bound (FSYNC/SSYNC: one round per step): every run of at most ``DEPTH5`` rounds from the
instance, every stop {destination, half way, delta} and every subset of movers. A property that
holds there is "verified within the stated bound" (``holds-within-bound``), never exhaustive; a
violation or a fair cycle found there is a counterexample like any other (the liveness analysis
reads only expanded states: a state at the depth bound is open, never a deadlock). Termination
and the negative controls are not decided by the bound (a finite prefix proves no liveness).
Measured (load 8-10, 60 s each): o1-fasym-outside FSYNC 25 states in 0.2 CPU s,
o1-fasym-inside SSYNC 25 / 2.9 s, o1-fmult-k2 FSYNC 16 / 0.1 s, o2-k2 SSYNC repair-seen 25 /
1.5 s (their whole graphs: incomplete at 30-100 states in 30 s)."""

_CACHE: dict[tuple, Any] = {}


def instance5_result(inst: Instance5, timeout: float, max_states: int = 4000) -> Any:
    """The (cached) check of one instance: a :class:`kverify.check.explore.CheckResult`."""
    key = (inst, timeout, max_states)
    if key not in _CACHE:
        from ..check import Options, check
        # every property is decided on the one exploration: a violation of one does not stop
        # the search (the claims read different properties of the same runs)
        _CACHE[key] = check(chapter5_model(inst), Options(timeout=timeout, max_states=max_states,
                                                          symmetry=True, stop_on_first=False))
    return _CACHE[key]


def instance5_depth_result(inst: Instance5, timeout: float, depth: int = DEPTH5,
                           max_states: int = 4000) -> Any:
    """The (cached) check of ``inst`` within ``depth`` rounds (:data:`DEPTH5`), on a model of
    its own (the Chapter 5 properties count on the model whether a measure was met)."""
    key = (inst, timeout, max_states, depth)
    if key not in _CACHE:
        from ..check import Options, check
        _CACHE[key] = check(chapter5_model(inst), Options(timeout=timeout, max_states=max_states,
                                                          max_depth=depth, symmetry=True,
                                                          stop_on_first=False))
    return _CACHE[key]


def readings_depth_result(key: str, scheduler: str, readings: tuple[str, ...], timeout: float,
                          depth: int = DEPTH5, max_states: int = 4000) -> Any:
    """The check of instance ``key`` (delta = 1/10, identity frames, the Chapter 5 properties
    and Table 5.2) under explicit ``readings`` (not a named set: a correction's), within
    ``depth`` rounds (uncached)."""
    from ..check import Options, check
    from ..check.decide import build_system
    from ..check.instances import CHAPTER5, CHAPTER5_MODEL
    from ..check.robots import RobotSystem
    from ..readings import Readings

    config = CHAPTER5[key]
    model_key, alg = CHAPTER5_MODEL[key]
    system = build_system(config, alg, scheduler, model=model_key, delta=_delta("1/10"),
                          readings=Readings.parse(list(readings)))
    m = RobotSystem(system, config, alg, frames="identity", liveness=True,
                    progress_measure=True)
    setattr(m, "phase_tables", alg == "opaque-1")
    return check(m, Options(timeout=timeout, max_states=max_states, max_depth=depth,
                            symmetry=True, stop_on_first=False))


def depth_outcome(r: Any, names: tuple[str, ...], claim: str, depth: int = DEPTH5
                  ) -> tuple[str, str]:
    """:func:`_depth_outcome` (the reading of a depth-bounded exploration), for the corrections."""
    return _depth_outcome(r, names, claim, depth)


def _depth_outcome(r: Any, names: tuple[str, ...], claim: str, depth: int) -> tuple[str, str]:
    """The outcome of a depth-bounded exploration (:func:`instance5_depth_result`): ``fail`` on
    a violation of a property read (for the merged outcome: any counterexample), ``pass`` when
    the bounded graph was completed and every property read was met and holds within it, else
    ``incomplete`` (a measure whose phase is not met within the bound is no evidence: no vacuous
    pass below a depth bound); termination and the negative controls stay ``incomplete`` unless
    violated.

    >>> from types import SimpleNamespace as NS
    >>> ok = NS(outcome=NS(name="verified"), statuses={"Z": "holds-within-bound"})
    >>> hid = NS(outcome=NS(name="counterexample"), statuses={"Z": "not-applicable", "U": "unknown"})
    >>> _depth_outcome(ok, ("Z",), "lem-5.3.7", 3)[0], _depth_outcome(ok, (), "thm-5.3.14", 3)[0]
    ('pass', 'incomplete')
    >>> unmet = NS(outcome=NS(name="verified"), statuses={"Z": "not-applicable", "U": "holds-within-bound"})
    >>> _depth_outcome(unmet, ("Z",), "lem-5.3.7", 3)[0], _depth_outcome(unmet, ("U",), "lem-5.3.4", 3)[0]
    ('incomplete', 'pass')
    >>> cut = NS(outcome=NS(name="incomplete"), statuses={"Z": "unknown"})
    >>> _depth_outcome(cut, ("Z",), "lem-5.3.7", 3)[0], _depth_outcome(hid, ("Z",), "lem-5.3.7", 3)[0]
    ('incomplete', 'incomplete')
    """
    within = f"within {depth} rounds"
    if claim in ("thm-5.3.1", "thm-5.4.2"):
        st = r.statuses.get("final configuration reached", "absent")
        if st in ("witnessed", "holds"):
            return "fail", f"a final configuration is reached from U1 {within}"
        return "incomplete", f"final configuration reached: {st} {within} (no liveness bound)"
    if not names:
        if r.outcome.name == "counterexample":
            return "fail", f"{r.outcome.name} {within}"
        return "incomplete", f"{r.outcome.name} {within} (termination is not decided by a depth bound)"
    sts = {n: r.statuses.get(n, "absent") for n in names}
    text = "; ".join(f"{n}: {s}" for n, s in sts.items())
    if any(s == "violated" for s in sts.values()):
        return "fail", f"{text} {within}"
    # the bounded graph was explored to the end: every safety and transition property that is
    # neither violated nor unmet is decided (unknown after a budget stop, which a counterexample
    # of another property may hide in ``r.outcome``)
    decided = [v for k, v in r.statuses.items() if k not in _TERM and v in
               ("holds", "holds-within-bound", "unknown")]
    complete = r.outcome.name != "incomplete" and bool(decided) and "unknown" not in decided
    if complete and all(s in ("holds", "holds-within-bound") for s in sts.values()):
        return "pass", f"{text} {within}"
    if complete:
        # a phase not met within the bound: the lemma was not tested there (on an exhaustive
        # graph that is a vacuous pass; within a depth bound it is no evidence either way)
        return "incomplete", f"{text} {within} (not met within the bound: no evidence)"
    return "incomplete", f"{text} {within}; not completed"


def _outcome(r: Any, names: tuple[str, ...], claim: str, scheduler: str = "fsync"
             ) -> tuple[str, str]:
    # the explorer reports "holds" only on an exhaustive graph (a counterexample outcome has no
    # bound record): "no multiplicity point" (always checked) says whether the graph was
    exhaustive = (bool(r.outcome.bound.get("exhaustive")) if hasattr(r.outcome, "bound")
                  else r.statuses.get("no multiplicity point") == "holds")
    if claim in ("thm-5.3.1", "thm-5.4.2"):
        st = r.statuses.get("final configuration reached", "absent")
        if st in ("witnessed", "holds"):
            return "fail", "a final configuration is reached from U1"
        return ("pass" if exhaustive else "incomplete"), f"final configuration reached: {st}"
    if not names:
        name = r.outcome.name
        return ({"verified": "pass", "counterexample": "fail"}.get(name, "incomplete"),
                name)
    sts = {n: r.statuses.get(n, "absent") for n in names}
    if any(s == "violated" for s in sts.values()):
        return "fail", "; ".join(f"{n}: {s}" for n, s in sts.items())
    if all(s == "holds" for s in sts.values()) and exhaustive:
        return "pass", "holds on the whole reachable graph"
    if (exhaustive and all(s in ("holds", "not-applicable") for s in sts.values())
            and not (scheduler == "async" and _round_only(names))):
        # the whole graph was explored and the phase never occurred: the lemma holds
        # vacuously here; the row does not count as exercising it (:func:`_exercised`)
        return "pass", ("; ".join(f"{n}: {s}" for n, s in sts.items())
                        + "; exhaustive (vacuous where not-applicable)")
    return "incomplete", ("; ".join(f"{n}: {s}" for n, s in sts.items())
                          + ("" if exhaustive else "; graph not exhaustive"))


def _shared_readings(sets: list[str]) -> dict[str, str]:
    """``{name: value}`` of the readings set alike in every one of the named reading sets."""
    from ..readings import Readings

    dicts = [Readings.parse(list(READING_SETS[k])).to_dict() for k in sets]
    if not dicts:
        return {}
    return {n: v for n, v in dicts[0].items() if all(d.get(n) == v for d in dicts[1:])}


def set_readings(family: str, reading_set: str) -> dict[str, str]:
    """``{name: value}`` of the reading set ``reading_set`` over every reading that some set of
    ``family`` changes (defaults included): the registry compares sets by these values.

    >>> set_readings("opaque-1-sym-odd", "repair")["opaque.p7-vacuous"]
    'nonempty'
    >>> set_readings("opaque-1-sym-odd", "default")["opaque.p7-vacuous"]
    'literal'
    """
    from .. import algorithms  # noqa: F401  (registers the readings the sets name)
    from ..readings import Readings

    sets = dict.fromkeys(i.readings for i in INSTANCES5[family])
    names = sorted({p.split("=", 1)[0] for k in sets for p in READING_SETS[k]})
    return Readings.parse(list(READING_SETS[reading_set])).resolved(names)


def check_name(family: str, reading_set: str, delta: str = "1/10",
               extra: tuple[str, ...] = ()) -> str:
    """The registry's name of the check of one reading set: ``bounded-model-check`` for the
    defaults, ``bounded-model-check[SET: name=value,...]`` otherwise (the values the set sets);
    the rigid runs (``delta`` = :data:`RIGID`) are ``bounded-model-check[delta 1000]`` and
    ``bounded-model-check[delta 1000; SET: name=value,...]``.

    >>> check_name("opaque-1-u1", "default", RIGID)
    'bounded-model-check[delta 1000]'
    >>> check_name("opaque-1-u1", "fixed-q", RIGID)
    'bounded-model-check[delta 1000; fixed-q: opaque.measure-dest=fixed]'

    ``extra`` readings (a claim's variant, :data:`CLAIM_VARIANTS`) follow the set's:

    >>> check_name("opaque-2", "default", extra=("opaque2.z4-g=proof",))
    'bounded-model-check[default: opaque2.z4-g=proof]'
    """
    d = "" if delta == "1/10" else f"delta {delta}"
    if not READING_SETS[reading_set] and not extra:
        return f"bounded-model-check[{d}]" if d else "bounded-model-check"
    tag = f"{reading_set}: {','.join(READING_SETS[reading_set] + tuple(extra))}"
    return f"bounded-model-check[{d + '; ' if d else ''}{tag}]"


def budget_text(r: Any, timeout: float, max_states: int = 4000) -> str:
    """What stopped an exploration that is not exhaustive, and its budget ("" when the graph
    was explored to the end): the checker's stop reason (``timeout``, ``max-states``, ...) and
    the states reached. A decision that outlasts the timeout is not interrupted (the checker
    looks at the clock between states), so a row may return later than its timeout.

    >>> from types import SimpleNamespace as NS
    >>> budget_text(NS(outcome=NS(name="incomplete", reason="timeout"), states=3), 30)
    'stopped by timeout at 3 states (budget: timeout 30 s, 4000 states)'
    >>> budget_text(NS(outcome=NS(name="verified"), states=9), 30)
    ''
    """
    if r.outcome.name != "incomplete":
        return ""
    return (f"stopped by {getattr(r.outcome, 'reason', 'the budget')} at {r.states} states "
            f"(budget: timeout {timeout:g} s, {max_states} states)")


def _exercised(why: str, names: tuple[str, ...]) -> bool:
    """Whether an instance exercised the claim: a property it reads was met on the explored
    graph (not ``not-applicable``: a measure whose phase never occurred, nor ``absent``).

    >>> _exercised("Z: not-applicable; graph not exhaustive", ("Z",))
    False
    >>> _exercised("Z: violated", ("Z",))
    True
    """
    if not names:
        return True
    return not any(f"{n}: not-applicable" in why or f"{n}: absent" in why for n in names)


def chapter5_evidence(claim: str, timeout: float = 60.0, reading_set: str | None = None,
                      delta: str = "1/10", variant: str | None = None) -> dict:
    """The model-checking evidence of a Chapter 5 ``claim`` over its instance family (only the
    instances of ``reading_set`` when given: one check per reading set, so that a failure under
    one set is not read as a failure under every reading), with the readings of every row.
    ``delta`` = :data:`RIGID` runs the family's rigid runs (:func:`rigid_family`);
    ``variant`` selects a value of :data:`CLAIM_VARIANTS` (its property, its reading)."""
    family, names, partial, extra = claim_spec(claim, variant)
    t0 = time.perf_counter()
    rows, outcomes = [], []
    exercised = depth_rows = 0
    by_reading: dict[str, set[str]] = {}
    measures = _round_only(names)
    insts = (tuple(i for i in INSTANCES5[family] if i.key not in NONRIGID_SKIP)
             if delta == "1/10" else rigid_family(family, measures))
    for inst in insts:
        if reading_set is not None and inst.readings != reading_set:
            continue
        r = instance5_result(inst, timeout)
        outcome, why = _outcome(r, names, claim, inst.scheduler)
        stop = budget_text(r, timeout)
        text = f"{inst.label}: {outcome} ({r.states} states; {why}{'; ' + stop if stop else ''})"
        if outcome == "incomplete" and delta == "1/10":
            rd = instance5_depth_result(inst, timeout)
            outcome, why = _depth_outcome(rd, names, claim, DEPTH5)
            stop = budget_text(rd, timeout)
            text += (f"; within {DEPTH5} rounds: {outcome} ({rd.states} states; {why}"
                     f"{'; ' + stop if stop else ''})")
            depth_rows += 1
        exercised += _exercised(why, names)
        outcomes.append(outcome)
        by_reading.setdefault(inst.readings, set()).add(outcome)
        rows.append(text)
    overall = combine(outcomes)
    if delta == "1/10":
        skipped = [k for k in NONRIGID_SKIP if any(i.key == k for i in INSTANCES5[family])]
        dtext = ("delta = 1/10, stops {destination, half way, delta}"
                 + (f" (left out: {', '.join(skipped)}, rigid only)" if skipped else ""))
    else:
        dtext = (f"delta = {delta} (longer than every path here: rigid moves; "
                 f"left out: {', '.join(k for k in RIGID_SKIP if any(i.key == k for i in INSTANCES5[family]))  or 'none'})")
    return Evidence(
        overall, "bounded model checking (kverify.check, kverify.proofs.chapter5): "
        + " | ".join(rows),
        bound=(f"{len(rows)} instances, {dtext}, "
               f"identity local frames, every scheduling choice, symmetry reduction, "
               f"timeout {timeout:g} s and 4000 states per exploration"
               + (f"; {depth_rows} rows not exhaustive within that are decided on every run of "
                  f"at most {DEPTH5} rounds (depth bound: verified within it, never exhaustive; "
                  "termination stays undecided there)" if depth_rows else "")),
        property=", ".join(names) if names else "the merged outcome",
        # the claims registry reads ``readings`` as {reading name: value}: the set's values (one
        # set), or those every row shares (a reading two sets set differently is reported per
        # set below)
        readings={**(set_readings(family, reading_set) if reading_set is not None
                     else _shared_readings(list(by_reading))),
                  **dict(p.split("=", 1) for p in extra)}, applicable=len(rows),
        exercised=exercised,
        partial=partial or None,
        refutes="statement under the readings listed" if overall == ProofOutcome.FAIL else None,
        model_seconds=round(time.perf_counter() - t0, 1),
        # the properties read, each of which needs a planted violation its check catches
        # before the check can carry weight (kverify.proofs.vacuity.planted_for)
        extra={"properties": list(names) or ["the merged outcome"],
               "outcome_by_reading_set": {k: sorted(v) for k, v in by_reading.items()},
               "reading_sets": {k: list(READING_SETS[k]) + list(extra) for k in by_reading}}
        ).to_json()


def register_chapter5(add: Any, budget_timeout: Any) -> None:
    """Hook for :func:`kverify.proofs.checks._build`: one bounded-model-check per claim and
    reading set of its family (:func:`check_name`), with delta = 1/10 and with delta =
    :data:`RIGID`, and the grid checks of :data:`GRID_CLAIMS`."""
    for claim, (family, _, _) in CHAPTER5_CLAIMS.items():
        variants: list[str | None] = [v[1] for v in CLAIM_VARIANTS.get(claim, ())] or [None]
        for rs in dict.fromkeys(i.readings for i in INSTANCES5[family]):
            for d in ("1/10", RIGID):
                for var in variants:
                    extra = claim_spec(claim, var)[3]
                    add(claim, check_name(family, rs, d, extra), "modelcheck",
                        (lambda c, r, dd, vv: (lambda b: chapter5_evidence(
                            c, budget_timeout(b), r, dd, vv)))(claim, rs, d, var))
    register_chapter5_grids(add, budget_timeout,
                            lambda b: float(getattr(b, "grid_seconds", 240.0) or 240.0))


# -- every congruence class of a small grid (issue 14): exhaustive evidence over a named family --

@dataclass(frozen=True)
class Grid5:
    """Every congruence class (``kverify.enumerate``, orderly generation, robots off the fixed
    points) of ``n`` robots and ``m`` fixed points on the ``s x s`` square patch, with ``k``,
    run by ``alg`` under its model."""

    alg: str
    s: int
    n: int
    m: int
    k: int

    @property
    def label(self) -> str:
        return f"{self.s}x{self.s} n={self.n} m={self.m} k={self.k}"

    @property
    def model(self) -> str:
        return "opaque-complete" if self.alg == "opaque-1" else "opaque-zero-lights"


GRIDS5: dict[str, Grid5] = {
    "o1-g3-n2m2": Grid5("opaque-1", 3, 2, 2, 1),
    "o1-g3-n3m3": Grid5("opaque-1", 3, 3, 3, 1),
    "o2-g3-n3m3": Grid5("opaque-2", 3, 3, 3, 1),
    "o2-g3-n4m2": Grid5("opaque-2", 3, 4, 2, 2),
    "o2-g3-n6m3": Grid5("opaque-2", 3, 6, 3, 2),
}
"""The grids (87 classes for n = m = 2, 222 for n = m = 3; m = 2 with k = 1 puts every class
of opaque-zero-lights in U1 or U2, so OpaqueAlgorithm2's smallest grid with solvable classes
and n > 1 is n = m = 3).

The opaque-2 family read by the claims (issue 14, eleventh pass) is the two 3x3 grids with
m >= 2, k >= 2 and a solvable class: n = 4, m = 2, k = 2 (171 classes, 10 admitted) and n = 6,
m = 3, k = 2 (16 classes, 3 admitted), of which only the classes of the filter
``solvable-inside`` are run. Left out: m = 1 (xi = 0: C(F_c, p xi) is a point, every class
that reaches PHASE3 stops there), n = 6, m = 2, k = 3 (its 38 classes are in U1 or U2) and
``o2-g3-n3m3`` (one class of the filter)."""

GRID_FILTERS: dict[str, str] = {
    "outside-U1": "C(0) outside U1 (Theorem 5.3.14's hypothesis)",
    "asym": "C(0) in FASYM u FCHIR",
    "sym-odd": "C(0) in FREFL u FMULT, k odd, outside U1",
    "U1": "C(0) in U1",
    "solvable": "C(0) outside U1 u U2 (Theorem 5.4.16's hypothesis)",
    "sym-solvable": "C(0) in FREFL u FMULT outside U1 u U2",
    "solvable-inside": ("C(0) outside U1 u U2, the robots not collinear and no fixed point in "
                        "OutH(0) (not P_19 at t = 0: the classes that need no PHASE2; a class "
                        "with a fixed point outside H(0) never leaves PHASE2 and one with "
                        "collinear robots never ends under opaque2.m2-degenerate=limit, "
                        "docs/modelcheck.md Chapter 5 fourth and fifth passes)"),
}
"""Which classes of a grid a claim's hypothesis admits (from ``classify_all``)."""

O2_GRIDS = ("o2-g3-n4m2", "o2-g3-n6m3")
"""The opaque-2 grids the claims read (:data:`GRIDS5`)."""

O2_GRID_CLAIMS = ("lem-5.4.3", "lem-5.4.4", "lem-5.4.8", "lem-5.4.9", "def-5.4.2-phases",
                  "thm-5.4.16")
"""The opaque-2 claims whose property the admitted classes of :data:`O2_GRIDS` exercise: C(t)
never in U1 u U2, Z_5 (PHASE3: met on 16 of 26 class runs under repair-seen), the colour
changes, the merged outcome (termination). Not wired: Z_3, Z_4, Z_6 and V_i (Lemmas 5.4.5-5.4.7,
5.4.10-5.4.15), whose phases no admitted class meets (the grid would be a vacuous pass), and
Theorem 5.4.2 (no class of these grids is in U1). Measured: docs/modelcheck.md, Chapter 5,
eleventh pass."""

GRID_CLAIMS: dict[str, tuple[tuple[str, ...], str]] = {
    "lem-5.3.4": (("o1-g3-n3m3",), "asym"),
    "lem-5.3.5": (("o1-g3-n2m2", "o1-g3-n3m3"), "sym-odd"),
    **{c: (("o1-g3-n2m2", "o1-g3-n3m3"), "outside-U1")
       for c in ("lem-5.3.6", "lem-5.3.7", "lem-5.3.8", "lem-5.3.9", "lem-5.3.10",
                 "lem-5.3.11", "lem-5.3.12", "lem-5.3.13", "thm-5.3.14")},
    "thm-5.3.1": (("o1-g3-n2m2", "o1-g3-n3m3"), "U1"),
    "def-5.3.3.1-phases": (("o1-g3-n2m2", "o1-g3-n3m3"), "outside-U1"),
    **{c: (O2_GRIDS, "solvable-inside") for c in O2_GRID_CLAIMS},
}
"""claim -> (grids, class filter); the properties are the claim's (:data:`CHAPTER5_CLAIMS`).

The opaque-2 grid ``o2-g3-n3m3`` is not wired: its classes whose hull misses a fixed point
run script M2, after which one hash of a coordinate costs up to 110 s (docs/modelcheck.md,
Chapter 5 fourth pass), so it is not complete within the registry's budget (more than 1200 s
measured); its per-class counts are ``kverify check --enumerate`` runs
(counterexamples/opaque/enumerate-rigid/). The opaque-2 claims of :data:`O2_GRID_CLAIMS` read
:data:`O2_GRIDS` under the filter ``solvable-inside`` (the classes that need no PHASE2)."""

GRID_SETS = {"opaque-1": ("default", "repair"), "opaque-2": ("default", "repair-seen")}
GRID_SCHEDULERS = ("fsync", "ssync")
GRID_STATES = 2000
"""State budget per class (rigid moves: delta = :data:`RIGID`)."""


def _grid_filter(grid: Grid5, c: Any) -> set[str]:
    """The filters of :data:`GRID_FILTERS` that class ``c`` meets."""
    from ..classify import classify_all

    r = classify_all(c, [grid.model])["models"][grid.model]
    w = r.get("witness") or {}
    cls, u1, u2 = r.get("class"), bool(w.get("U1")), bool(w.get("U2"))
    out = set()
    if u1:
        out.add("U1")
    if grid.alg == "opaque-1":
        if not u1:
            out.add("outside-U1")
            if cls in ("FASYM", "FCHIR"):
                out.add("asym")
            elif c.k % 2 == 1:
                out.add("sym-odd")
    elif r.get("verdict") == "solvable" and not u1 and not u2:
        out.add("solvable")
        out.add("asym" if cls in ("FASYM", "FCHIR") else "sym-solvable")
        if not _collinear(c.robots) and not any(_out_h(c.robots, f) for f in c.fixed):
            out.add("solvable-inside")
    return out


def _collinear(ps: Any) -> bool:
    from ..geometry import collinear
    return all(collinear(ps[0], ps[1], q) for q in ps[2:])


def _out_h(robots: Any, f: Any) -> bool:
    from ..algorithms.opaque_notions import in_out_h
    return in_out_h(robots, f)


_GRID_CACHE: dict[tuple, dict] = {}


def grid5_run(key: str, scheduler: str, reading_set: str, class_timeout: float,
              time_limit: float) -> dict:
    """Check every class of grid ``key`` (cached): rigid moves, identity frames, every property
    decided on one exploration of at most :data:`GRID_STATES` states and ``class_timeout``
    seconds; the whole grid stops (``complete`` False) after ``time_limit`` seconds. Classes
    that no claim of :data:`GRID_CLAIMS` admits are skipped (U2 classes of opaque-2)."""
    ck = (key, scheduler, reading_set, class_timeout, time_limit)
    if ck in _GRID_CACHE:
        return _GRID_CACHE[ck]
    from ..check import Options, check
    from ..check.decide import build_system
    from ..check.robots import RobotSystem
    from ..enumerate import SQUARE, Spec, leaves
    from ..enumerate.convert import to_configuration
    from ..readings import Readings

    grid = GRIDS5[key]
    needed = {f for grids, f in GRID_CLAIMS.values() if key in grids}
    sp = Spec(SQUARE, grid.s, grid.n, grid.m, "congruence")
    rd = Readings.parse(list(READING_SETS[reading_set]))
    start = time.perf_counter()
    rows, complete = [], True
    for i, x in enumerate(leaves(sp)):
        if time.perf_counter() - start > time_limit:
            complete = False
            break
        c = to_configuration(x, sp, grid.k, name=f"{key}-c{i}")
        filters = _grid_filter(grid, c)
        if not filters & needed:
            continue                     # no claim reads this class: not run
        system = build_system(c, grid.alg, scheduler, model=grid.model, delta=_delta(RIGID),
                              readings=rd)
        m = RobotSystem(system, c, grid.alg, frames="identity", liveness=True,
                        progress_measure=True)
        setattr(m, "phase_tables", grid.alg == "opaque-1")     # Table 5.2 (def-5.3.3.1-phases)
        r = check(m, Options(timeout=class_timeout, max_states=GRID_STATES, symmetry=True,
                             stop_on_first=False))
        rows.append({"index": i, "config": c, "filters": filters, "result": r})
    out = {"rows": rows, "complete": complete, "seconds": round(time.perf_counter() - start, 1)}
    _GRID_CACHE[ck] = out
    return out


def grid_check_name(claim: str, reading_set: str) -> str:
    """The registry's name of a grid check (no ``=`` outside the readings: :func:`check_tag`).

    >>> grid_check_name("lem-5.3.4", "default")
    'bounded-model-check[grid o1-g3-n3m3; delta 1000]'
    """
    grids = "+".join(GRID_CLAIMS[claim][0])
    tag = (f"; {reading_set}: {','.join(READING_SETS[reading_set])}"
           if READING_SETS[reading_set] else "")
    return f"bounded-model-check[grid {grids}; delta {RIGID}{tag}]"


def _class_text(c: Any) -> str:
    from ..numbers.format import to_str
    pts = lambda ps: " ".join(f"({to_str(p.x)},{to_str(p.y)})" for p in ps)  # noqa: E731
    return f"R = {pts(c.robots)}, F = {pts(c.fixed)}, k = {c.k}"


def grid5_evidence(claim: str, reading_set: str, class_timeout: float = 20.0,
                   time_limit: float = 240.0) -> dict:
    """The evidence of ``claim`` over every class of its grids (:data:`GRID_CLAIMS`) that its
    hypothesis admits, FSYNC and SSYNC, rigid moves, under ``reading_set``. ``exhaustive``
    (weight) only when every grid was enumerated to the end and every admitted class decided
    every property the claim reads (holds, violated, or not met on the whole graph), and some
    admitted class exercised it (a phase met: no weight from a vacuous pass)."""
    from collections import Counter

    grids, filt = GRID_CLAIMS[claim]
    family, names, partial = CHAPTER5_CLAIMS[claim]
    t0 = time.perf_counter()
    counts: Counter = Counter()
    applicable = exercised = 0
    complete = True
    fails: list[str] = []
    undecided: list[str] = []
    parts = []
    for g in grids:
        for sched in GRID_SCHEDULERS:
            run = grid5_run(g, sched, reading_set, class_timeout, time_limit)
            complete = complete and run["complete"]
            here: Counter = Counter()
            for row in run["rows"]:
                if filt not in row["filters"]:
                    continue
                outcome, why = _outcome(row["result"], names, claim, sched)
                applicable += 1
                exercised += _exercised(why, names)
                counts[outcome] += 1
                here[outcome] += 1
                label = f"{g}-c{row['index']} {sched}"
                if outcome == "fail" and len(fails) < 3:
                    fails.append(f"{label} ({_class_text(row['config'])}): {why}")
                elif outcome == "incomplete" and len(undecided) < 3:
                    undecided.append(f"{label}: {why}")
            parts.append(f"{g} {sched}: {len(run['rows'])} classes run"
                         + ("" if run["complete"] else " (stopped by the time limit)")
                         + f", {sum(here.values())} admitted: "
                         + ", ".join(f"{n} {o}" for o, n in sorted(here.items())))
    if counts["fail"]:
        overall = "fail"
    elif complete and applicable and counts["pass"] == applicable:
        overall = "pass"
    else:
        overall = "incomplete"
    labels = ", ".join(f"{GRIDS5[g].label} ({g})" for g in grids)
    decided = complete and not counts["incomplete"]
    bound = (f"every congruence class of the square patch {labels} with {GRID_FILTERS[filt]}, "
             f"FSYNC and SSYNC, delta = {RIGID} (rigid moves), identity local frames, every "
             f"scheduling choice, symmetry reduction, {GRID_STATES} states and "
             f"{class_timeout:g} s per class, {time_limit:g} s per grid and scheduler")
    detail = ("exhaustive model checking of every admitted class (kverify.proofs.chapter5."
              "grid5_run): " + " | ".join(parts)
              + (f"; first failures: {' | '.join(fails)}" if fails else "")
              + (f"; undecided: {' | '.join(undecided)}" if undecided else ""))
    extra: dict[str, Any] = {"properties": list(names) or ["the merged outcome"],
                             "outcome_by_class": dict(counts),
                             "reading_sets": {reading_set: list(READING_SETS[reading_set])}}
    if decided and applicable and exercised:
        # no weight from a vacuous pass: a grid on which no admitted class met the phase the
        # claim reads (every measure not-applicable) decides nothing about it
        extra["exhaustive"] = f"every admitted class of the bound ({applicable} class runs)"
    return Evidence(
        overall, detail, bound=bound,
        property=", ".join(names) if names else "the merged outcome",
        readings=set_readings(family, reading_set), applicable=applicable,
        instances=applicable, exercised=exercised, partial=partial or None,
        refutes="statement under the readings listed" if overall == "fail" else None,
        reproduce=("kverify check --enumerate --grid 3 --robots N --fixed M --k 1 --model MODEL "
                   "--algorithm ALG --scheduler fsync --frames identity --delta 1000 "
                   "--max-states 2000 (the class runs stop at their first violation there)"),
        model_seconds=round(time.perf_counter() - t0, 1), extra=extra).to_json()


def register_chapter5_grids(add: Any, budget_timeout: Any, grid_seconds: Any) -> None:
    """One grid check per claim of :data:`GRID_CLAIMS` and reading set of
    :data:`GRID_SETS`."""
    for claim, (grids, _) in GRID_CLAIMS.items():
        for rs in GRID_SETS[GRIDS5[grids[0]].alg]:
            add(claim, grid_check_name(claim, rs), "exhaustive",
                (lambda c, r: (lambda b: grid5_evidence(
                    c, r, min(budget_timeout(b), 20.0), grid_seconds(b))))(claim, rs))
