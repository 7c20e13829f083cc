"""Claims of Chapter 6 (AlgorithmFatRobot) checked by the bounded model checker.

Each instance (a configuration of :data:`kverify.check.instances.FAT`, a scheduler, readings) is
explored once per run by :func:`kverify.check.fat_properties.check_fat` (cached here) and every claim reads
the status of its property (the names of :data:`kverify.check.fat_properties.FAT_PROPERTIES`):

* Lemmas 6.5.1 / 6.5.2 -- ``C(t) never in U4`` on the J1/J2 and on the J3 instances;
* Lemma 6.5.3 -- progress of first kind (Z7, Z8) over every round that activates every robot,
  one check per value of the checker reading ``fat.progress-points`` (:data:`PROGRESS_CHECKS_6`,
  docs/interpretations.md "6.5.2 Progress of first and second kind as properties");
* Lemma 6.5.4 -- ``the pivot never moves once placed`` and ``pivot placed`` (eventually) on the
  unsafe instances;
* Lemma 6.5.5 -- progress of first or second kind (Z7, Z8, V_j) likewise, and kverify's
  proposed E_j (partial: it tests proofs/corrections.toml, not the statement);
* Lemma 6.5.6 -- ``no multiplicity point`` and ``no two disks overlap along any swept path``;
* Theorem 6.5.7 -- the merged outcome (termination and every safety property), under the
  default readings and under each other value of each Chapter 6 reading (one at a time, FSYNC,
  the three smallest instances): the evidence says which readings hold;
* Theorem 6.3.1 -- *partial* (its combinatorial core): the U4 instance under the mirror
  adversary never reaches a final configuration.

Budget: delta = 1 (the thesis's delta is any positive constant; 1 keeps the graphs small),
stops {destination, half way, delta}, frames {identity, x-flip} with the shared unit.

Hooked into :mod:`kverify.proofs.checks` by :func:`register`.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any, Callable

from .outcomes import Evidence, ProofOutcome, combine
from .retry import StateRetry

__all__ = ["FatInstance", "FAMILIES", "CLAIM_PROPERTIES_6", "fat_evidence", "register",
           "variant_readings"]


@dataclass(frozen=True)
class FatInstance:
    """One instance: a key of ``FAT``, a scheduler, readings (``NAME=VALUE``), adversary."""

    key: str
    scheduler: str
    readings: tuple[str, ...] = ()
    mirror: bool = False

    @property
    def label(self) -> str:
        r = "" if not self.readings else "[" + ",".join(self.readings) + "]"
        return f"{self.key}/fat-robot/{'mirror' if self.mirror else self.scheduler}{r}"


def _readings_of(readings: tuple[str, ...]) -> dict[str, str]:
    """Every fat-robot reading's value under ``readings`` (``NAME=VALUE``), defaults included
    (the claims registry reads evidence readings in this shape)."""
    from ..algorithms.registry import ALGORITHM_SPECS
    from ..readings import Readings

    return Readings.parse(list(readings)).resolved(ALGORITHM_SPECS["fat-robot"].readings)


def _fam(keys: tuple[str, ...], scheds: tuple[str, ...] = ("fsync", "ssync")
         ) -> tuple[FatInstance, ...]:
    return tuple(FatInstance(k, s) for k in keys for s in scheds)


_J12 = ("fat-j1-chain-k1", "fat-j2-k1")
_J3 = ("fat-unsafe-k1", "fat-unsafe-axis-k1", "fat-j3-k2")
_UNSAFE = ("fat-unsafe-k1", "fat-unsafe-axis-k1")

FAMILIES: dict[str, tuple[FatInstance, ...]] = {
    "fat-j12": _fam(_J12),
    "fat-j3": _fam(_J3),
    "fat-chain": _fam(("fat-j1-chain-k1",)),
    "fat-unsafe": _fam(_UNSAFE),
    "fat-all": _fam(_J12 + _J3),
    "fat-u4-mirror": (FatInstance("fat-u4-k1", "ssync", mirror=True),),
    "fat-touching": _fam(("fat-touching-k1",)),
}
"""Instance families (FSYNC and SSYNC; ASYNC runs are reported in docs/modelcheck.md)."""

_U4 = "C(t) never in U4 (Lemmas 6.5.1, 6.5.2)"
_SAFE = ("no multiplicity point", "no two disks overlap along any swept path (Lemma 6.5.6)")
_TERM = "termination (Theorem 6.5.7)"
_Z_RECOMPUTED = ("progress of first kind during DownwardMovement (Lemma 6.5.3; "
                 "fat.progress-points=recomputed)")
_Z_FIXED = "progress of first kind during DownwardMovement (Lemma 6.5.3; fat.progress-points=fixed)"
_V_RECOMPUTED = ("progress of first or second kind during CircleFormation (Lemma 6.5.5; "
                 "fat.progress-points=recomputed)")
_V_FIXED = ("progress of first or second kind during CircleFormation (Lemma 6.5.5; "
            "fat.progress-points=fixed)")
_V_PROPOSAL = ("progress of first or second kind during CircleFormation with E_j the length "
               "of the path via a_j (kverify's proposal for Lemma 6.5.5, not the thesis; "
               "fat.progress-points=fixed)")
"""The progress properties of :func:`kverify.check.fat_properties.progress_properties` (a test
pins these names to the checker's)."""

CLAIM_PROPERTIES_6: dict[str, tuple[str, tuple[str, ...], bool]] = {
    "lem-6.5.1": ("fat-j12", (_U4,), False),
    "lem-6.5.2": ("fat-j3", (_U4,), False),
    "lem-6.5.3": ("fat-all", (_Z_RECOMPUTED,), False),
    "lem-6.5.4": ("fat-unsafe", ("the pivot never moves once placed (Lemma 6.5.4)",
                                 "pivot placed (Lemma 6.5.4)"), False),
    "lem-6.5.5": ("fat-all", (_V_RECOMPUTED,), False),
    "lem-6.5.6": ("fat-all", _SAFE, False),
    "thm-6.5.7": ("fat-all", (), False),
    "thm-6.3.1": ("fat-u4-mirror", ("no final configuration is reached",), True),
}
"""claim -> (instance family, properties read (empty: the merged outcome), partial)."""

READING_CHECKS_6: dict[str, tuple[tuple[str, tuple[str, ...]], ...]] = {
    "lem-6.5.6": (("fat-touching", ()), ("fat-touching", ("fat.free-path-guard=always",))),
    # the pivot below f (Definition 6.2.1, docs/interpretations.md 6.2): the pivot properties
    # look at the reading's pivot positions (kverify.check.fat_properties)
    "lem-6.5.4": (("fat-unsafe", ("fat.pivot-intersection=lower",)),),
}
"""claim -> extra checks ``(family, readings NAME=VALUE)``: one ``bounded-model-check[...]``
each, whose evidence carries its readings (defaults included), so that a counterexample under
one reading and a pass under another make the claim reading-dependent, not refuted."""

PROGRESS_CHECKS_6: dict[str, tuple[tuple[str, str, str, bool], ...]] = {
    "lem-6.5.3": (("fat.progress-points=fixed", "fat.progress-points=fixed", _Z_FIXED, False),),
    "lem-6.5.5": (("fat.progress-points=fixed", "fat.progress-points=fixed", _V_FIXED, False),
                  ("kverify's proposal: E_j via a_j", "fat.progress-points=fixed", _V_PROPOSAL,
                   True)),
}
"""claim -> extra checks ``(tag, reading NAME=VALUE, property, partial)`` of the progress lemmas
(docs/interpretations.md "6.5.2 Progress of first and second kind as properties"): each reads
its property on the *same* explorations as the claim's main check (``fat.progress-points`` is
read by the checker, not by the algorithm), one ``bounded-model-check[fat-all: TAG]`` each,
whose evidence carries the reading. The proposal (proofs/corrections.toml) is *partial*: it
tests kverify's corrected measure, not the thesis's statement."""

_PROGRESS_READING = {"lem-6.5.3": "fat.progress-points=recomputed",
                     "lem-6.5.5": "fat.progress-points=recomputed"}
"""The reading of ``fat.progress-points`` the main check of a progress lemma reads (the
default, the definitions)."""

_VARIANT_KEYS = ("fat-j1-chain-k1", "fat-j2-k1", "fat-unsafe-k1")
_CACHE: dict[tuple, Any] = {}


def variant_readings() -> list[str]:
    """Every non-default value of every Chapter 6 reading, as ``NAME=VALUE``."""
    from ..algorithms.fat.readings_ch6 import FAT_READINGS

    return [f"{r.name}={v}" for r in FAT_READINGS for v in r.values if v != r.default]


def _result(inst: FatInstance, timeout: float) -> Any:
    key = (inst, timeout)
    if key not in _CACHE:
        from ..check.fat_properties import check_fat
        from ..check.instances import FAT
        from ..numbers import Q
        from ..readings import Readings

        # the progress properties (Lemmas 6.5.3, 6.5.5) are decided on the same explorations
        _CACHE[key] = check_fat(FAT[inst.key], inst.scheduler, Readings.parse(inst.readings),
                                delta=Q(1), timeout=timeout, symmetric_adversary=inst.mirror,
                                progress=not inst.mirror)
    return _CACHE[key]


def _outcome(res: Any, names: tuple[str, ...]) -> tuple[str, str]:
    from ..check.fat_properties import (FLOWCHART_MOVES, FLOWCHART_STEPS, PROGRESS_PROPERTIES,
                                        SATURATED_KEEP)
    from ..check.outcome import HOLDS, NOT_APPLICABLE, VIOLATED

    if not names:
        # the merged outcome of the theorem's properties: the flowchart properties check the
        # rebuilt Figures 6.6/6.7 (reading fat.flowchart) and "saturated circles keep their
        # robots" no statement of the thesis (docs/interpretations.md 6.4.3), not Theorem 6.5.7
        # the progress measures (Lemmas 6.5.3, 6.5.5) are their lemmas' own properties
        sts = {n: s for n, s in res.statuses.items()
               if n not in (FLOWCHART_MOVES, FLOWCHART_STEPS, SATURATED_KEEP)
               and n not in PROGRESS_PROPERTIES}
        bad = [n for n, s in sts.items() if s == VIOLATED]
        if bad:
            cex = [c for r in res.runs.values() for c in r.counterexamples
                   if c.property in bad]
            return "fail", "; ".join(f"{c.property}: {c.reason}" for c in cex) or \
                ", ".join(bad) + " violated"
        if sts and all(s in (HOLDS, "witnessed") for s in sts.values()):
            return "pass", "every property holds on the whole reachable graph"
        return "incomplete", res.reason or "graph not exhaustive"
    sts = {n: res.statuses.get(n, "absent") for n in names}
    if any(s == VIOLATED for s in sts.values()):
        cex = [c for r in res.runs.values() for c in r.counterexamples if c.property in sts]
        return "fail", "; ".join(f"{n}: {s}" for n, s in sts.items()) + (
            f" ({cex[0].reason}; {len(cex[0].path) - 1} steps)" if cex else "")
    if sts and all(s == NOT_APPLICABLE for s in sts.values()) and res.bound.get("exhaustive"):
        # a round property never met on the whole graph (no DownwardMovement there): the
        # instance does not exercise the claim, it neither passes nor fails it
        return "not-exercised", "never judged on the whole reachable graph"
    # "holds" is given only on an exhaustive graph (else "holds within bound"); the merged
    # bound is not exhaustive when another property (e.g. a flowchart one) was violated
    if all(s == HOLDS for s in sts.values()):
        return "pass", "holds on the whole reachable graph"
    return "incomplete", ("; ".join(f"{n}: {s}" for n, s in sts.items())
                          + ("" if res.bound.get("exhaustive") else "; graph not exhaustive"))


def _progress_variant(claim: str, names: tuple[str, ...], partial: bool,
                      progress: int | None) -> tuple[tuple[str, ...], bool, str]:
    """``(properties read, partial, fat.progress-points assignment shown)`` of a progress
    lemma's check: its main check (``progress`` None) or its :data:`PROGRESS_CHECKS_6` entry
    number ``progress``; other claims unchanged (nothing shown)."""
    if claim not in _PROGRESS_READING:
        return names, partial, ""
    if progress is None:
        return names, partial, _PROGRESS_READING[claim]
    _, rd, prop, part = PROGRESS_CHECKS_6[claim][progress]
    return (prop,), part, rd


def fat_evidence(claim: str, timeout: float = 60.0, family: str | None = None,
                 readings: tuple[str, ...] = (), progress: int | None = None) -> dict:
    """The model-checking evidence of a Chapter 6 ``claim`` (see the module docstring); with
    ``family`` and ``readings``, one of its :data:`READING_CHECKS_6` (that family's instances
    under those readings); with ``progress``, entry ``progress`` of its
    :data:`PROGRESS_CHECKS_6` (the same explorations, another property read). An instance on
    which a round property is never judged (not-applicable on the whole graph) is listed but
    neither passes nor fails: ``exercised`` counts the others, and ``pass`` needs one."""
    fam, names, partial = CLAIM_PROPERTIES_6[claim]
    family = family or fam
    names, partial, shown = _progress_variant(claim, names, partial, progress)
    insts = tuple(FatInstance(i.key, i.scheduler, readings or i.readings, i.mirror)
                  for i in FAMILIES[family])
    t0 = time.perf_counter()
    rows, outcomes, cex = [], [], None
    for inst in insts:
        res = _result(inst, timeout)
        outcome, why = _outcome(res, names)
        rows.append(f"{inst.label}: {outcome} ({res.states} reduced / "
                    f"{res.states_without_reduction} full states; {why})")
        if outcome == "not-exercised":
            continue
        outcomes.append(outcome)
        if outcome == "fail" and cex is None:
            cex = (f"kverify.check.fat_properties.check_fat(FAT[{inst.key!r}], {inst.scheduler!r}, "
                   f"Readings.parse({list(inst.readings)!r}), delta=Q(1)"
                   + (", progress=True" if shown else "") + f"): {why}")
    by_reading: dict[str, str] = {}
    if claim == "thm-6.5.7" and not readings and family == fam:
        for rd in variant_readings():
            outs = [_outcome(_result(FatInstance(k, "fsync", (rd,)), timeout), ())[0]
                    for k in _VARIANT_KEYS]
            by_reading[rd] = combine(outs)
    overall = combine(outcomes) if outcomes else ProofOutcome.INCOMPLETE
    what = ", ".join(names) if names else ("the merged outcome (termination and every safety "
                                           "property)")
    if shown:
        what += (": judged on every FSYNC round and every SSYNC round that activates every "
                 "robot (t the round's start, t' its end); SSYNC intervals of several rounds "
                 "are not judged")
    failed = overall == ProofOutcome.FAIL
    ev_readings = _readings_of(readings)
    if shown:
        name, _, value = shown.partition("=")
        ev_readings[name] = value
    return Evidence(
        overall, "bounded model checking (kverify.check.fat_properties): " + " | ".join(rows),
        bound=(f"{len(rows)} instances ({', '.join(i.label for i in insts)}), "
               "delta = 1, stops {destination, half way, delta}, local frames "
               "{identity, x-flip} with the shared unit, every scheduling choice, "
               f"exhaustive state graphs, timeout {timeout:g} s per exploration"),
        property=what, applicable=len(rows), exercised=len(outcomes), readings=ev_readings,
        readings_note="default readings of docs/interpretations.md 6.x" + (
            f"; {shown} (read by the checker)" if shown else "") + (
            f" except {', '.join(readings)}" if readings else "") + (
            "; other values one at a time (FSYNC, " + ", ".join(_VARIANT_KEYS) + "): "
            + ", ".join(f"{k}: {v}" for k, v in by_reading.items()) if by_reading else ""),
        partial=partial or None, refutes="statement" if failed else None,
        reproduce=cex if failed else None, model_seconds=round(time.perf_counter() - t0, 1),
        extra={"by_reading": by_reading} if by_reading else {}).to_json()


def register(add: Callable[[str, str, str, Callable[[Any], dict]], None]) -> None:
    """Add the Chapter 6 model-checking checks to the claims registry (``add`` of
    :func:`kverify.proofs.checks._build`)."""
    def runner(claim: str) -> Callable[[Any], dict]:
        def run(b: Any) -> dict:
            return fat_evidence(claim, b.model_timeout)
        return run

    def variant(claim: str, family: str, readings: tuple[str, ...]) -> Callable[[Any], dict]:
        def run(b: Any) -> dict:
            return fat_evidence(claim, b.model_timeout, family, readings)
        return run

    def progress(claim: str, k: int) -> Callable[[Any], dict]:
        def run(b: Any) -> dict:
            return fat_evidence(claim, b.model_timeout, progress=k)
        return run

    for claim in CLAIM_PROPERTIES_6:
        add(claim, "bounded-model-check", "modelcheck", runner(claim))
        for k, (tag, _, _, _) in enumerate(PROGRESS_CHECKS_6.get(claim, ())):
            add(claim, f"bounded-model-check[{CLAIM_PROPERTIES_6[claim][0]}: {tag}]",
                "modelcheck", progress(claim, k))
        for family, readings in READING_CHECKS_6.get(claim, ()):
            tag = ",".join(readings) or "default readings"
            add(claim, f"bounded-model-check[{family}: {tag}]", "modelcheck",
                variant(claim, family, readings))
    register_grids(add)


# -- grid families: every class of a small grid (exhaustive evidence) ------------------------------
@dataclass(frozen=True)
class FatGrid:
    """Every congruence class of the ``side`` x ``side`` patch with ``n`` robots, ``m`` fixed
    points and ``k``, each as placed (the y-axis vertical in the grid, so coordinates stay
    rational), coordinates times ``spacing`` so that disks fit, inside Chapter 6's model
    (:func:`kverify.models.fat.preconditions`) and in the claim's class ``where``; checked by
    :func:`kverify.check.fat_properties.check_fat` with delta = 1 under ``scheduler``."""

    where: str
    scheduler: str
    side: int = 3
    n: int = 2
    m: int = 2
    k: int = 1
    spacing: int = 2
    max_states: int = 20_000
    retry_states: int | None = 60_000
    """A class stopped by ``max_states`` is explored again with at most this many states (and
    ``retry_factor`` times the CPU seconds); None: never (:mod:`kverify.proofs.retry`, as the
    Chapter 3 families). c10.5 of the J1 u J2 family, the class the first bound stops, takes
    5-8 KB and 2.3-3 CPU ms a state per exploration (two: reduced and full), so 60,000 states
    are about 0.5 GB and 300-400 CPU s (docs/modelcheck.md, Chapter 6); memory would allow
    300,000, the CPU time of a shared 2-core machine does not."""
    retry_factor: float = 4.0
    readings: tuple[str, ...] = ()
    """Reading assignments (``name=value``) the family runs under; the defaults otherwise."""

    @property
    def bounds(self) -> StateRetry:
        """The family's first and retry budgets."""
        return StateRetry(self.max_states, self.retry_states, self.retry_factor)

    @property
    def label(self) -> str:
        return (f"grid-{self.side}x{self.side} n={self.n} m={self.m} k={self.k} x{self.spacing} "
                f"as placed, {self.where}, {self.scheduler}"
                + (": " + ",".join(self.readings) if self.readings else ""))

    @property
    def command(self) -> str:
        return (f"kverify check --enumerate --grid {self.side} --robots {self.n} --fixed "
                f"{self.m} --k {self.k} --spacing {self.spacing} --model fat-one-axis "
                f"--algorithm fat-robot --scheduler {self.scheduler} --delta 1"
                + "".join(f" --reading {r}" for r in self.readings)
                + " (each class as placed; benchmarks/fat_enumerate.py --as-placed)")


GRID_WHERE_6: dict[str, str] = {
    "J1": "fat class J1 (the restriction proposed for Theorem 6.5.7, proofs/corrections.toml)",
    "J1 u J2": "fat class J1 or J2 (Lemma 6.5.1's hypothesis)",
    "J3 not U4": "fat class J3 and not in U4 (Lemma 6.5.2's hypothesis)",
}

GRID_FAMILIES_6: dict[str, tuple[FatGrid, ...]] = {
    "lem-6.5.1": (FatGrid("J1 u J2", "fsync"), FatGrid("J1 u J2", "ssync")),
    "lem-6.5.2": (FatGrid("J3 not U4", "fsync"), FatGrid("J3 not U4", "ssync")),
    # Lemma 6.5.4 (C(t) in J3, k odd): k = 1; the U4 class is left out (no algorithm solves it,
    # Theorem 6.3.1, and AlgorithmFatRobot defines no move there)
    "lem-6.5.4": (FatGrid("J3 not U4", "fsync"), FatGrid("J3 not U4", "ssync")),
    # Theorem 6.5.7 (the merged outcome) on every class of the patch not in U4, under the
    # defaults (the same explorations as the lemmas' families, _GRID_RUNS) and under the other
    # values of the two readings its default runs fail on (lem-6.5.6's collision guard, the
    # half-plane pools of def-6.2-halfplanes)
    "thm-6.5.7": tuple(FatGrid(where, sched, readings=rd)
                       for rd in ((), ("fat.free-path-guard=always",), ("fat.pool=own-half",),
                                  ("fat.free-path-guard=always", "fat.pool=own-half"))
                       for where in ("J1 u J2", "J3 not U4") for sched in ("fsync", "ssync")),
}
"""claim -> its grid families (``bounded-model-check[grid ...]`` checks; the property read is the
claim's own, ``C(t) never in U4``). On the doubled 3 x 3 patch as placed, 44 of the 87 classes
with n = m = 2, k = 1 satisfy the model assumptions (docs/modelcheck.md, Chapter 6)."""


def grid_classes_6(fam: FatGrid) -> tuple[list[tuple[str, Any]], dict[str, int]]:
    """The family's classes ``(name, configuration)`` and the counts of the enumeration (every
    class, outside the model, outside the claim's class)."""
    from ..enumerate.instances import enumerated_instances
    from ..models.fat import fat_class, in_u4, preconditions
    from ..models.one_axis import one_axis_facts

    out, counts = [], {"classes": 0, "outside-model": 0, "other-class": 0}
    for name, c in enumerated_instances("square", fam.side, fam.n, fam.m, fam.k, orient=False,
                                        spacing=fam.spacing):
        counts["classes"] += 1
        if preconditions(c):
            counts["outside-model"] += 1
            continue
        fa = one_axis_facts(c)
        cls = str(fat_class(fa))
        inside = (cls == "J1" if fam.where == "J1" else
                  cls in ("J1", "J2") if fam.where == "J1 u J2"
                  else cls == "J3" and in_u4(fa) is None)
        if not inside:
            counts["other-class"] += 1
            continue
        out.append((name, c))
    return out, counts


_GRID_RUNS: dict[tuple, Any] = {}
"""(family, class name, CPU seconds) -> its first :func:`kverify.check.fat_properties.check_fat`
result: the claims of a family (and Theorem 6.5.7) share the explorations within a run."""

_GRID_RETRIES: dict[tuple, tuple[Any, float]] = {}
"""The same key -> ``(result, CPU seconds)`` of the class's retry under the family's larger
bound (:func:`_grid_retry`; kept apart from the first exploration, the evidence says which
classes were explored again)."""


def _fat_run(fam: FatGrid, c: Any, max_states: int, timeout: float) -> tuple[Any, float]:
    """``(check_fat result, CPU seconds spent)`` of one exploration of ``c`` for ``fam``."""
    from ..check.fat_properties import check_fat
    from ..numbers import Q
    from ..readings import Readings

    t0 = time.process_time()
    res = check_fat(c, fam.scheduler, Readings.parse(list(fam.readings)), delta=Q(1),
                    max_states=max_states, timeout=timeout, clock="cpu")
    return res, time.process_time() - t0


def _stopped_by_states(fam: FatGrid, res: Any) -> bool:
    """Did ``res`` end without an exhaustive graph because one of its explorations (reduced or
    full) reached the family's state bound? (Such a run's outcome may be a counterexample of
    another property: the search goes on after a violation, ``stop_on_first=False``.)"""
    states = max((int(r.states) for r in res.runs.values()), default=0)
    return fam.bounds.stopped(not res.bound.get("exhaustive"), states)


def _grid_run(fam: FatGrid, name: str, c: Any, timeout: float) -> Any:
    """The first exploration of class ``name`` (cached: the claims of a family share it)."""
    key = (fam, name, timeout)
    if key not in _GRID_RUNS:
        _GRID_RUNS[key] = _fat_run(fam, c, fam.max_states, timeout)[0]
    return _GRID_RUNS[key]


def _grid_retry(fam: FatGrid, name: str, c: Any, timeout: float) -> tuple[Any, float] | None:
    """``(result, CPU seconds)`` of the retry of class ``name`` under the family's larger
    bound (cached), when its first exploration stopped at ``max_states`` undecided; None when
    it did not or the family has no retry. A claim asks for it only when the first exploration
    leaves its own properties undecided (so the evidence does not depend on the claims' order,
    and a claim the first exploration decides costs no retry)."""
    key = (fam, name, timeout)
    states, seconds = fam.bounds.budget(timeout, True)
    if states is None or not _stopped_by_states(fam, _grid_run(fam, name, c, timeout)):
        return None
    if key not in _GRID_RETRIES:
        _GRID_RETRIES[key] = _fat_run(fam, c, states, seconds)
    return _GRID_RETRIES[key]


def grid_evidence_6(claim: str, fam: FatGrid, timeout: float = 60.0) -> dict:
    """The evidence of one grid family of ``claim``: pass (``exhaustive``) only when every class
    of the family passes on its whole reachable graph; an incomplete class makes it
    incomplete, a violated one fails. ``timeout`` counts CPU seconds per class."""
    _, names, _ = CLAIM_PROPERTIES_6[claim]
    t0 = time.perf_counter()
    classes, counts = grid_classes_6(fam)
    outcomes, rows, tally, states, cex = [], [], {"pass": 0, "fail": 0, "incomplete": 0}, 0, None
    retried = 0
    for name, c in classes:
        res = _grid_run(fam, name, c, timeout)
        outcome, why = _outcome(res, names)
        again = _grid_retry(fam, name, c, timeout) if outcome == "incomplete" else None
        if again is not None:
            retried += 1
            res = again[0]
            outcome, why = _outcome(res, names)
        outcomes.append(outcome)
        tally[outcome] = tally.get(outcome, 0) + 1
        states += res.states
        if outcome != "pass" or again:
            rows.append(f"{name}: {outcome} ({res.states} states"
                        + (fam.bounds.row_note() + f", {again[1]:.0f} CPU s" if again else "")
                        + f"; {why})")
        if outcome == "fail" and cex is None:
            cex = (f"kverify.check.fat_properties.check_fat(<{name} of {fam.command}>, "
                   f"{fam.scheduler!r}, Readings.parse({list(fam.readings)!r}), delta=Q(1)): "
                   f"{res.reason}")
    overall = combine(outcomes) if outcomes else ProofOutcome.INCOMPLETE
    complete = bool(outcomes) and all(o == "pass" for o in outcomes)
    detail = (f"grid family ({fam.command}; check_fat per class): {len(classes)} classes in "
              f"the family ({counts['classes']} classes of the grid, {counts['outside-model']} "
              f"outside Chapter 6's model, {counts['other-class']} of another class); "
              f"{tally['pass']} pass on the whole reachable graph, {tally['fail']} fail, "
              f"{tally['incomplete']} incomplete; {states} states"
              + (f"; {retried} explored again beyond {fam.max_states} states" if retried else "")
              + (" | " + " | ".join(rows[:5]) if rows else ""))
    failed = overall == ProofOutcome.FAIL
    return Evidence(
        overall, detail,
        bound=(f"{fam.label}: every class of the family ({len(classes)}), delta = 1, stops "
               "{destination, half way, delta}, local frames {identity, x-flip} with the shared "
               f"unit, every scheduling choice, at most {fam.max_states} states and "
               f"{timeout:g} CPU s per class" + fam.bounds.bound_note(timeout)),
        property=", ".join(names), applicable=len(classes), exercised=len(classes),
        readings=_readings_of(fam.readings),
        readings_note=("default readings of docs/interpretations.md 6.x"
                       + (", except " + ", ".join(fam.readings) if fam.readings else "")),
        refutes="statement" if failed else None, reproduce=cex if failed else None,
        model_seconds=round(time.perf_counter() - t0, 1),
        extra={**({"exhaustive": f"every class of {fam.label} ({len(classes)} classes)"}
                  if complete else {}),
               "grid_counts": {**counts, **tally, "states": states, "retried": retried}}
        ).to_json()


def register_grids(add: Callable[[str, str, str, Callable[[Any], dict]], None]) -> None:
    """Add the grid-family checks (``bounded-model-check[grid ...]``) of Chapter 6's claims."""
    def grid_runner(claim: str, fam: FatGrid) -> Callable[[Any], dict]:
        def run(b: Any) -> dict:
            return grid_evidence_6(claim, fam, float(b.model_timeout))
        return run

    for claim, fams in GRID_FAMILIES_6.items():
        for fam in fams:
            add(claim, f"bounded-model-check[grid {fam.label}]", "modelcheck",
                grid_runner(claim, fam))
