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
it (Lemma 5.4.7 is *partial*: only Z_4's count is checked).

Examples
--------
>>> sorted(CHAPTER5_CLAIMS)[:3]
['def-5.4.2-phases', 'lem-5.3.10', 'lem-5.3.11']
>>> CHAPTER5_CLAIMS["thm-5.3.14"][0]
'opaque-1'
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

from .outcomes import Evidence, ProofOutcome, combine

__all__ = ["Instance5", "INSTANCES5", "READING_SETS", "CHAPTER5_CLAIMS", "chapter5_model",
           "instance5_result", "chapter5_evidence", "register_chapter5", "set_readings",
           "check_name"]

READING_SETS: dict[str, tuple[str, ...]] = {
    "default": (),
    "repair": ("opaque.phase1-clause2=notP7", "opaque.m21-mover=unplaced",
               "opaque.p7-vacuous=nonempty"),
    "repair-seen": ("opaque.phase1-clause2=notP7", "opaque.m21-mover=unplaced",
                    "opaque.p7-vacuous=nonempty", "opaque2.counts=assume-seen"),
    "fixed-q": ("opaque.measure-dest=fixed",),
    "repair-seen-fixed-q": ("opaque.phase1-clause2=notP7", "opaque.m21-mover=unplaced",
                            "opaque.p7-vacuous=nonempty", "opaque2.counts=assume-seen",
                            "opaque.measure-dest=fixed"),
}
"""Named reading combinations: the defaults, the readings under which Figure 5.6's FSYNC
run reaches a final configuration (docs/interpretations.md, 5.3.x), and the measures read with
``q_i(t') = q_i(t)`` (``opaque.measure-dest=fixed``)."""


@dataclass(frozen=True)
class Instance5:
    """One Chapter 5 instance: configuration key, scheduler, reading set."""

    key: str
    scheduler: str
    readings: str = "default"

    @property
    def model_algorithm(self) -> tuple[str, str]:
        from ..check.instances import CHAPTER5_MODEL
        return CHAPTER5_MODEL[self.key]

    @property
    def label(self) -> str:
        return f"{self.key}/{self.model_algorithm[1]}/{self.scheduler}/{self.readings}"


def _fam(keys: tuple[str, ...], scheds: tuple[str, ...], sets: tuple[str, ...]
         ) -> tuple[Instance5, ...]:
    return tuple(Instance5(k, s, r) for k in keys for s in scheds for r in sets)


_O1 = ("o1-fasym-outside", "o1-fasym-hidden", "o1-fasym-inside", "o1-fmult-k1", "o1-fmult-k2",
       "o1-fchir-k1")
_O2 = ("o2-fixed-outside", "o2-interior", "o2-fchir-k1", "o2-k2", "o2-hidden", "o2-phase4-red")

INSTANCES5: dict[str, tuple[Instance5, ...]] = {
    "opaque-1": _fam(_O1, ("fsync", "ssync"), ("default", "repair", "fixed-q")),
    "opaque-1-asym": _fam(("o1-fasym-outside", "o1-fasym-hidden", "o1-fasym-inside",
                           "o1-fchir-k1"),
                          ("fsync", "ssync"), ("default", "repair")),
    "opaque-1-sym-odd": _fam(("o1-fmult-k1",), ("fsync", "ssync"), ("default", "repair")),
    "opaque-1-u1": _fam(("o1-u1-k1",), ("fsync", "ssync"), ("default", "repair")),
    "opaque-2": _fam(_O2, ("fsync", "ssync"), ("default", "repair-seen", "repair-seen-fixed-q")),
    "opaque-2-u2": _fam(("o2-u2-k1",), ("fsync",), ("default", "repair-seen")),
}
"""Instance families (each explored once per budget and cached)."""

_SAFETY = ("no multiplicity point", "no possible collision")
_TERM = ("termination (every fair run reaches a final configuration)",)


def _mp(alg: str, phase: str) -> str:
    from ..check.opaque_properties import measure_property_name
    return measure_property_name(alg, phase)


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
}
"""claim -> (instance family, properties read (empty: the merged outcome), partial).

``thm-5.3.1`` is a negative control (U1 under every adversary of the bound): the claim is an
impossibility, so *never reaching* a final configuration on the instance is consistent with it
and a witnessed final configuration refutes it."""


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
                          readings=Readings.parse(list(READING_SETS[inst.readings])))
    return RobotSystem(system, config, alg, frames="identity", liveness=True,
                       progress_measure=True)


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


def _outcome(r: Any, names: tuple[str, ...], claim: str) -> tuple[str, str]:
    # the explorer reports "holds" only on an exhaustive graph (a counterexample outcome has no
    # bound record): "no multiplicity point" (always checked) says whether the graph was
    exhaustive = (bool(r.outcome.bound.get("exhaustive")) if hasattr(r.outcome, "bound")
                  else r.statuses.get("no multiplicity point") == "holds")
    if claim == "thm-5.3.1":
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
    from ..readings import Readings

    sets = dict.fromkeys(i.readings for i in INSTANCES5[family])
    names = sorted({p.split("=", 1)[0] for k in sets for p in READING_SETS[k]})
    return Readings.parse(list(READING_SETS[reading_set])).resolved(names)


def check_name(family: str, reading_set: str) -> str:
    """The registry's name of the check of one reading set: ``bounded-model-check`` for the
    defaults, ``bounded-model-check[SET: name=value,...]`` otherwise (the values the set sets)."""
    if not READING_SETS[reading_set]:
        return "bounded-model-check"
    return f"bounded-model-check[{reading_set}: {','.join(READING_SETS[reading_set])}]"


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


def chapter5_evidence(claim: str, timeout: float = 60.0, reading_set: str | None = None
                      ) -> dict:
    """The model-checking evidence of a Chapter 5 ``claim`` over its instance family (only the
    instances of ``reading_set`` when given: one check per reading set, so that a failure under
    one set is not read as a failure under every reading), with the readings of every row."""
    family, names, partial = CHAPTER5_CLAIMS[claim]
    t0 = time.perf_counter()
    rows, outcomes = [], []
    exercised = 0
    by_reading: dict[str, set[str]] = {}
    for inst in INSTANCES5[family]:
        if reading_set is not None and inst.readings != reading_set:
            continue
        r = instance5_result(inst, timeout)
        outcome, why = _outcome(r, names, claim)
        exercised += _exercised(why, names)
        outcomes.append(outcome)
        by_reading.setdefault(inst.readings, set()).add(outcome)
        rows.append(f"{inst.label}: {outcome} ({r.states} states; {why})")
    overall = combine(outcomes)
    return Evidence(
        overall, "bounded model checking (kverify.check, kverify.proofs.chapter5): "
        + " | ".join(rows),
        bound=(f"{len(rows)} instances, delta = 1/10, stops {{destination, half way, delta}}, "
               f"identity local frames, every scheduling choice, symmetry reduction, "
               f"timeout {timeout:g} s and 4000 states per exploration"),
        property=", ".join(names) if names else "the merged outcome",
        # the claims registry reads ``readings`` as {reading name: value}: the set's values (one
        # set), or those every row shares (a reading two sets set differently is reported per
        # set below)
        readings=(set_readings(family, reading_set) if reading_set is not None
                  else _shared_readings(list(by_reading))), applicable=len(rows),
        exercised=exercised,
        partial=partial or None,
        refutes="statement under the readings listed" if overall == ProofOutcome.FAIL else None,
        model_seconds=round(time.perf_counter() - t0, 1),
        # the properties read, each of which needs a planted violation its check catches
        # before the check can carry weight (kverify.proofs.vacuity.planted_for)
        extra={"properties": list(names) or ["the merged outcome"],
               "outcome_by_reading_set": {k: sorted(v) for k, v in by_reading.items()},
               "reading_sets": {k: list(READING_SETS[k]) for k in by_reading}}).to_json()


def register_chapter5(add: Any, budget_timeout: Any) -> None:
    """Hook for :func:`kverify.proofs.checks._build`: one bounded-model-check per claim and
    reading set of its family (:func:`check_name`)."""
    for claim, (family, _, _) in CHAPTER5_CLAIMS.items():
        for rs in dict.fromkeys(i.readings for i in INSTANCES5[family]):
            add(claim, check_name(family, rs), "modelcheck",
                (lambda c, r: (lambda b: chapter5_evidence(c, budget_timeout(b), r)))(claim, rs))
