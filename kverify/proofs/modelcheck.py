"""Claims of Chapter 3 checked by the bounded model checker (:mod:`kverify.check`).

Each instance (configuration, algorithm, scheduler) is explored once per run by
:func:`kverify.check.decide.check_instance` (with and without symmetry reduction; cached here, so
several claims share one exploration) and every claim reads the status of *its* property:

* Lemma 3.5.2 -- ``no possible collision`` and ``no multiplicity point`` (every collision, a
  stronger property than the lemma's; evidence *partial*, because the checker does not confirm
  that the lemma's premise, a stale candidate at the first agreement, occurs in the bound);
* Lemma 3.5.3 -- ``solvability preserved`` (C(t) never meets the criterion of its regime);
* Lemma 3.5.5 -- ``progress measure V_j decreases`` (over synchronous rounds, and under ASYNC
  over each candidate's cycle, see docs/modelcheck.md); Lemmas 3.5.4 and 3.5.6-3.5.9 read the
  same combined measure, so their evidence is *partial* (the lemma's own statement is not
  checked separately);
* Lemma 3.5.1 -- a property added here (:func:`agreement_evidence`): along every explored step
  ``C(t) -> C(t')``, when AgreementOneAxis (``kverify.algorithms.algorithm_one_axis.agreement_one_axis``,
  evaluated in the global frame on C(t)) gives an x-direction, it gives the same one on C(t')
  unless C(t') is final (the algorithm is not run there, seed line 444; docs/interpretations.md
  "3.5 Lemma 3.5.1 at final configurations");
  the evidence counts the steps that start from an agreed configuration (none: incomplete);
* Theorems 3.5.10, 3.6.2, 3.7.5, 3.8.3 -- ``termination`` plus every safety property, i.e. the
  instance's merged outcome: ``verified`` only when every run was exhaustive.

A property that holds only on a graph cut by a budget or by a counterexample search gives
``incomplete`` (never ``pass``); a ``violated`` property gives ``fail`` with the
command that reproduces it (``kverify check``, which writes the trace).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any, Callable, Sequence

from .outcomes import Evidence, ProofOutcome, combine, of_check

__all__ = ["Instance", "INSTANCES", "CLAIM_PROPERTIES", "instance_result", "modelcheck_evidence",
           "global_agreement", "agreement_evidence", "agreement_model", "algorithm_readings",
           "property_outcome"]


@dataclass(frozen=True)
class Instance:
    """One model-checking instance: a reference configuration, an algorithm, a scheduler."""

    key: str
    algorithm: str
    scheduler: str

    @property
    def label(self) -> str:
        return f"{self.key}/{self.algorithm}/{self.scheduler}"


def instance_configuration(key: str) -> Any:
    """The configuration of an instance key (``kverify.check.instances.REFERENCE`` or extra)."""
    from ..check.instances import REFERENCE

    if key in REFERENCE:
        return REFERENCE[key]
    return _extra()[key]


def _extra() -> dict:
    """Small instances for AlgoSurplus (n > km), AlgoSlack (n < km), AlgokEPF (Section 3.8)."""
    from ..configuration import Configuration
    from ..geometry import pt

    f2 = (pt(3, 0), pt(-3, 0))
    return {
        "surplus-i4-k1": Configuration((pt(-5, 0), pt(5, 0), pt(-5, 3), pt(5, 3)), f2, 1,
                                       name="I4, n = 4 > km = 2 (AlgoSurplus)"),
        "surplus-i3-k1": Configuration((pt(-5, 0), pt(5, 0), pt(0, 4)), f2, 1,
                                       name="I3, n = 3 > km = 2 (AlgoSurplus)"),
        "slack-i2-k2": Configuration((pt(-5, 0), pt(5, 2), pt(0, 4)), f2, 2,
                                     name="I2, n = 3 < km = 4 (AlgoSlack)"),
        "kepf-i4-k1": Configuration((pt(-5, 0), pt(5, 0)), f2, 1,
                                    name="I4, k = 1 (AlgokEPF)"),
    }


_ONE_AXIS = (Instance("i4-k1", "one-axis", "fsync"), Instance("i4-k1", "one-axis", "ssync"),
             Instance("i4-k1", "one-axis", "async"), Instance("i3-k1", "one-axis", "fsync"),
             Instance("i4b-k1", "one-axis", "fsync"))
_SYNC = tuple(i for i in _ONE_AXIS if i.scheduler != "async")

INSTANCES: dict[str, tuple[Instance, ...]] = {
    "one-axis": _ONE_AXIS,
    "one-axis-sync": _SYNC,
    "surplus": (Instance("surplus-i4-k1", "surplus", "fsync"),
                Instance("surplus-i4-k1", "surplus", "ssync"),
                Instance("surplus-i3-k1", "surplus", "fsync"),
                Instance("surplus-i3-k1", "surplus", "ssync")),
    "slack": (Instance("slack-i2-k2", "slack", "fsync"),),
    "kepf": (Instance("kepf-i4-k1", "kepf", "fsync"), Instance("kepf-i4-k1", "kepf", "ssync"),
             Instance("kepf-i4-k1", "kepf", "async")),
    # REFERENCE["saturated-collinear"]: f_0 = (3, 0) saturated by r_0 = (4, 0), r_1 = (10, 0)
    # behind it on the line r_1 f_1, k = 1: Subprocedure 3.1 line 46 has no r_k
    "line46": (Instance("saturated-collinear", "one-axis", "fsync"),
               Instance("saturated-collinear", "one-axis", "ssync")),
    "line46-fsync": (Instance("saturated-collinear", "one-axis", "fsync"),),
}
"""Instance families (all explored exhaustively in seconds on this machine, see the evidence)."""

_SAFETY = ("no multiplicity point", "no possible collision")
_PROGRESS = "progress measure V_j decreases (Lemmas 3.5.4-3.5.9)"
DJ_PROPERTY = ("d_j(t') + delta <= d_j(t) over every cycle of a candidate that ends short of its "
               "destination while it is still the candidate of f_j (Lemma 3.5.4)")

CLAIM_PROPERTIES: dict[str, tuple[str, tuple[str, ...], bool]] = {
    "lem-3.5.1": ("agreement", (), False),
    "lem-3.5.2": ("one-axis", _SAFETY, True),
    "lem-3.5.3": ("one-axis", ("solvability preserved",), False),
    "lem-3.5.4": ("dj", (DJ_PROPERTY,), False),
    "lem-3.5.5": ("one-axis", (_PROGRESS,), False),
    "lem-3.5.7": ("one-axis", (_PROGRESS,), True),
    "lem-3.5.8": ("one-axis", (_PROGRESS,), True),
    "lem-3.5.9": ("one-axis", (_PROGRESS,), True),
    "thm-3.5.10": ("one-axis", (), False),
    "thm-3.6.2": ("surplus", (), False),
    "thm-3.7.5": ("slack", (), False),
    "thm-3.8.3": ("kepf", (), False),
    # Theorem 3.8.1 under one-axis agreement, as the thesis proves it: AlgokEPF solves k-EPF on
    # the configurations where k-circle formation is solvable (the families of Theorem 3.8.3)
    "thm-3.8.1": ("kepf", (), False),
    "lem-3.5.6": ("candidate", ("the unique candidate stays the candidate of its target until it "
                                "reaches its destination (Lemma 3.5.6)",), False),
    "lem-3.8.2": ("property-1", ("no robot in motion when Property 1 first holds (Lemma 3.8.2)",),
                  False),
}
"""claim -> (instance family, properties read (empty: the merged outcome), partial).

Other modules (Chapters 4-6) add their claims here: ``CLAIM_PROPERTIES[claim] = (family, names,
partial)`` with ``INSTANCES[family] = (Instance, ...)``; the registry binds one check per entry."""

_LINE46 = "subproc-3.1.line46"
READING_RUNS: dict[str, list[tuple[str, dict[str, str], float | None]]] = {
    claim: [("line46", {_LINE46: "stay"}, None),
            ("line46-fsync", {_LINE46: "drop-rk-term"}, None)]
    for claim in ("thm-3.5.10", "lem-3.5.5")}
"""claim -> extra model-checking runs ``(family, readings, timeout cap)``: the instance where a
reading matters, under each of its values (the reference family runs under the defaults).
Under ``drop-rk-term`` the positions become nested radicals and the exact arithmetic is slow:
that run needs more than the default budget (``kverify proofs --run --claim thm-3.5.10
--model-timeout 3600``, docs/claims.md) and is reported ``incomplete`` when the budget is hit."""

_CACHE: dict[tuple, Any] = {}


def instance_result(inst: Instance, timeout: float, readings: Any = None,
                    progress_measure: bool = True) -> Any:
    """The (cached) :class:`~kverify.check.decide.InstanceResult` of one instance, under
    ``readings`` (:class:`kverify.readings.Readings`; None: every default).

    ``timeout`` counts the process's CPU seconds (a loaded machine does not cut a run short).
    ``progress_measure=False`` leaves the progress measure out, for the claims that do not read
    it: its violation (a staying candidate) would otherwise stop the search before the
    property the claim is about (termination, safety) is decided.
    """
    key = (inst, timeout, readings, progress_measure)
    if key not in _CACHE:
        from ..check.decide import check_instance

        _CACHE[key] = check_instance(instance_configuration(inst.key), inst.algorithm, inst.scheduler,
                                     timeout=timeout, clock="cpu", readings=readings,
                                     progress_measure=progress_measure)
    return _CACHE[key]


def property_outcome(res: Any, names: tuple[str, ...]) -> tuple[str, str]:
    """``pass`` / ``fail`` / ``incomplete`` for ``names`` on one instance, with a reason."""
    from ..check.outcome import HOLDS, VIOLATED

    if not names:
        return (of_check(res.outcome),
                res.reason or "every property holds, every run exhaustive")
    sts = {n: res.statuses.get(n, "absent") for n in names}
    if any(s == VIOLATED for s in sts.values()):
        return "fail", "; ".join(f"{n}: {s}" for n, s in sts.items())
    # "holds" is given only on an exhaustive graph (else "holds within bound",
    # kverify.check.explore); the merged bound is not exhaustive when another property was
    # violated (a livelock), which leaves these properties decided all the same
    if all(s == HOLDS for s in sts.values()):
        return "pass", "holds on the whole reachable graph"
    return "incomplete", ("; ".join(f"{n}: {s}" for n, s in sts.items())
                          + ("" if res.bound.get("exhaustive") else "; graph not exhaustive"))


def modelcheck_evidence(claim: str, timeout: float = 60.0, family: str | None = None,
                        readings: dict[str, str] | None = None) -> dict:
    """The model-checking evidence of ``claim`` over its instance family.

    Parameters
    ----------
    claim : str
        A key of :data:`CLAIM_PROPERTIES`.
    timeout : float
        CPU seconds per exploration (each instance has two: reduced and full).
    family : str, optional
        Another instance family (default: the claim's own).
    readings : dict, optional
        Readings to build the algorithm for (``{name: value}``; default: every default).
    """
    from ..readings import Readings

    fam, names, partial = CLAIM_PROPERTIES[claim]
    family = family or fam
    if family == "agreement":
        return agreement_evidence(timeout)
    if family == "property-1":
        return lemma_382_evidence(timeout)
    if family == "candidate":
        return lemma_356_evidence(timeout)
    if family == "dj":
        return lemma_354_evidence(timeout)
    chosen = Readings(tuple((readings or {}).items())) if readings else None
    t0 = time.perf_counter()
    rows, outcomes, cex = [], [], None
    exercised = 0
    for inst in INSTANCES[family]:
        res = instance_result(inst, timeout, chosen, progress_measure=_PROGRESS in names)
        if res.states > 1 or res.outcome == "counterexample":
            exercised += 1
        outcome, why = property_outcome(res, names)
        outcomes.append(outcome)
        rows.append(f"{inst.label}: {outcome} ({res.states} reduced / "
                    f"{res.states_without_reduction} full states; {why})")
        if outcome == "fail" and cex is None:
            rd = "".join(f" --reading {k}={v}" for k, v in (readings or {}).items())
            cex = (f"kverify check <{inst.key}> --algorithm {inst.algorithm} "
                   f"--scheduler {inst.scheduler}{rd}: {res.reason}")
    overall = combine(outcomes)
    what = ", ".join(names) if names else "the merged outcome (termination and every safety " \
                                          "property)"
    failed = overall == ProofOutcome.FAIL
    return Evidence(
        overall, "bounded model checking (kverify.check): " + " | ".join(rows),
        bound=(f"{len(rows)} instances ({', '.join(i.label for i in INSTANCES[family])}), "
               f"delta = 1/10, stops {{destination, half way, delta}}, local frames "
               f"{{identity, x-flip}}, every scheduling choice, exhaustive state graphs, "
               f"timeout {timeout:g} CPU s per exploration"),
        property=what, applicable=exercised, instances=len(rows), exercised=exercised,
        readings=algorithm_readings(family, readings), partial=partial or None,
        refutes="statement" if failed else None, reproduce=cex if failed else None,
        model_seconds=round(time.perf_counter() - t0, 1)).to_json()


def algorithm_readings(family: str, readings: dict[str, str] | None) -> dict[str, str]:
    """The readings a model-checking run ran under: the algorithm's (defaults unless chosen)
    and ``frames.scale=fixed`` (the checker's frame family has scale 1)."""
    from ..algorithms.registry import ALGORITHM_SPECS
    from ..readings import Readings

    algo = INSTANCES[family][0].algorithm
    spec = ALGORITHM_SPECS.get(algo)
    names = spec.readings if spec else ()
    if all(instance_configuration(i.key).m >= 2 for i in INSTANCES[family]):
        names = tuple(n for n in names if n != "rho.m1")   # rho is defined: the reading is moot
    out = Readings(tuple((readings or {}).items())).resolved(names)
    out["frames.scale"] = "fixed"
    return out


# -- Lemma 3.5.1 -----------------------------------------------------------------------------
_AGREEMENT_INSTANCES = (Instance("i3-k1", "one-axis", "fsync"), Instance("i3-k1", "one-axis",
                                                                         "ssync"),
                        Instance("surplus-i3-k1", "surplus", "fsync"),
                        Instance("slack-i2-k2", "slack", "fsync"))


def global_agreement(config: Any, positions: tuple) -> int:
    """AgreementOneAxis on ``C(t)`` in the global frame: +1 / -1 (the agreed positive x
    direction in global coordinates) or 0 (no agreement). Section 3.4.1."""
    from ..algorithms.algorithm_one_axis import View, agreement_one_axis
    from ..models.spec import model_spec

    rho = model_spec("one-axis").rho(config.fixed, config.k)   # Section 3.2; 1 when m = 1
    v = View(tuple(positions), 0, tuple(config.fixed), config.k, rho)
    return agreement_one_axis(v).xdir


def _agreement_model(inst: Instance, counter: dict) -> Any:
    return agreement_model(instance_configuration(inst.key), inst.algorithm, inst.scheduler,
                           counter)


def agreement_model(config: Any, algorithm: str, scheduler: str, counter: dict) -> Any:
    """The transition system of ``config`` under ``algorithm`` and ``scheduler`` with Lemma
    3.5.1's property (x-agreement never changes once established) as its only property;
    ``counter`` counts the steps from an agreed C(t) (``agreed_steps``) and those into a final
    C(t') (``into_final``)."""
    from ..check.protocol import Property
    from ..check.robots import RobotSystem
    from ..check.decide import build_system

    system = build_system(config, algorithm, scheduler)
    cache: dict = {}

    def agreed(m: Any, s: Any) -> int:
        pos = tuple(m.positions(s))
        if pos not in cache:
            cache[pos] = global_agreement(config, pos) if len(set(pos)) == len(pos) else 0
        return cache[pos]

    def test(m: Any, s: Any, a: Any, t: Any) -> Any:
        d = agreed(m, s)
        if d == 0:
            return True
        counter["agreed_steps"] += 1
        if m.is_final(t):
            counter["into_final"] += 1   # the algorithm stops: AgreementOneAxis is not run
            return True
        e = agreed(m, t)
        return True if e == d else f"agreement {d:+d} became {e:+d} after the step"

    class AgreementModel(RobotSystem):
        def properties(self) -> list:
            return [Property.transition("x-agreement invariant (Lemma 3.5.1)", test,
                                        "lem-3.5.1")]

    return AgreementModel(system, config, algorithm, liveness=False)


def agreement_evidence(timeout: float = 60.0) -> dict:
    """Lemma 3.5.1 on :data:`_AGREEMENT_INSTANCES` (full graphs, no symmetry reduction)."""
    from ..check import Options, check

    t0 = time.perf_counter()
    rows, outcomes, total, exercised = [], [], 0, 0
    for inst in _AGREEMENT_INSTANCES:
        counter = {"agreed_steps": 0, "into_final": 0}
        r = check(_agreement_model(inst, counter), Options(timeout=timeout, clock="cpu"))
        name = r.outcome.name
        st = next(iter(r.statuses.values()), "unknown")
        outcome = ("fail" if st == "violated" else
                   "pass" if name == "verified" and r.outcome.bound.get("exhaustive") else
                   "incomplete")
        outcomes.append(outcome)
        total += counter["agreed_steps"]
        exercised += int(counter["agreed_steps"] > 0)
        why = r.counterexamples[0].reason if r.counterexamples else st
        rows.append(f"{inst.label}: {outcome} ({r.states} states, "
                    f"{counter['agreed_steps']} steps from an agreed C(t), "
                    f"{counter['into_final']} of them into a final C(t'); {why})")
    overall = "fail" if "fail" in outcomes else (
        "pass" if all(o == "pass" for o in outcomes) and total > 0 else "incomplete")
    ev: dict[str, Any] = {
        "outcome": overall, "applicable": total, "instances": len(_AGREEMENT_INSTANCES),
        "exercised": exercised,
        "bound": (f"{len(rows)} instances ({', '.join(i.label for i in _AGREEMENT_INSTANCES)}), "
                  "delta = 1/10, stops {destination, half way, delta}, local frames "
                  "{identity, x-flip}, exhaustive state graphs without symmetry reduction, "
                  f"timeout {timeout:g} CPU s per exploration"),
        "property": ("x-agreement of AgreementOneAxis on C(t) never changes once established "
                     "(steps into a final configuration excepted, where it is not run)"),
        "detail": "bounded model checking (kverify.check, property added by "
                  "kverify.proofs.modelcheck): " + " | ".join(rows),
        "model_seconds": round(time.perf_counter() - t0, 1)}
    if overall == "fail":
        ev["refutes"] = "statement"
    return ev


# -- Lemma 3.8.2 -----------------------------------------------------------------------------
P1_PROPERTY = "no robot in motion when Property 1 first holds (Lemma 3.8.2)"
_P1_INSTANCES = (Instance("i4-k1", "one-axis", "async"), Instance("i3-k1", "one-axis", "async"),
                 Instance("i2-k1", "one-axis", "async"))
"""Lemma 3.8.2 is about ASYNC runs (under FSYNC and SSYNC every robot stands between rounds)."""


def property_1_global(config: Any, positions: Sequence[Any]) -> bool:
    """Property 1 of Section 3.8.1 on global positions: the predicate AlgokEPF reads
    (:func:`kverify.algorithms.kepf.property_1`), with the one-axis model's ``rho``."""
    from types import SimpleNamespace

    from ..algorithms.kepf import property_1
    from ..models.spec import model_spec

    rho = model_spec("one-axis").rho(config.fixed, config.k)
    return property_1(SimpleNamespace(rho=rho, R=tuple(positions), F=tuple(config.fixed),
                                      k=config.k))


def property1_model(config: Any, algorithm: str, scheduler: str, counter: dict) -> Any:
    """The transition system of ``config`` under ``algorithm`` with Lemma 3.8.2 as its only
    property: after every step from a configuration without Property 1 into one with it, every
    robot stands (idle, or planned with a null move: no "inherent motion").

    That is checked at every entry into Property 1, the first one of a run included; a
    violation at a later entry is not one of the lemma (:func:`lemma_382_evidence` reads the
    trace). ``counter['entries']`` counts the steps checked."""
    from ..check.decide import build_system
    from ..check.protocol import Property
    from ..check.robots import RobotSystem

    system = build_system(config, algorithm, scheduler)
    cache: dict = {}

    def p1(m: Any, s: Any) -> bool:
        pos = tuple(m.positions(s))
        if pos not in cache:
            cache[pos] = property_1_global(config, pos)
        return cache[pos]

    def test(m: Any, s: Any, a: Any, t: Any) -> Any:
        if p1(m, s) or not p1(m, t):
            return True
        counter["entries"] += 1
        moving = [i for i, r in enumerate(t.robots) if not r.is_standing()]
        return True if not moving else (f"Property 1 holds after this step while robot(s) "
                                        f"{moving} still move")

    class Property1Model(RobotSystem):
        def properties(self) -> list:
            return [Property.transition(P1_PROPERTY, test, "lem-3.8.2")]

    return Property1Model(system, config, algorithm, liveness=False)


def _first_entry(config: Any, path: Sequence[Any]) -> bool:
    """Is the violation at the end of ``path`` the first state of the run with Property 1
    (no earlier state of the trace has it)?"""
    return not any(property_1_global(config, tuple(r.pos for r in st.state.robots))
                   for st in path[:-1])


def lemma_382_evidence(timeout: float = 60.0, algorithm: str = "one-axis",
                       instances: Sequence[Instance] = _P1_INSTANCES) -> dict:
    """Lemma 3.8.2 on ``instances`` (full ASYNC graphs, no symmetry reduction): ``pass`` when
    every entry into Property 1 of every run has every robot standing; ``fail`` only on a trace
    whose violation is the run's first state with Property 1."""
    return _lemma_evidence(
        instances, timeout, algorithm, property1_model, "entries", "steps into Property 1",
        lambda config, model, cex: _first_entry(config, cex.path),
        " (a later entry into Property 1: not the lemma's first time)",
        P1_PROPERTY + (": after every step into a configuration with Property 1 (from one "
                       "without), every robot is idle or planned with a null move (checked at "
                       "every entry, the first included)"), "every ASYNC interleaving")


def _lemma_evidence(instances: Sequence[Instance], timeout: float, algorithm: str,
                    build: Callable[..., Any], counted: str, noun: str,
                    confirm: Callable[[Any, Any, Any], bool], outside: str, prop: str,
                    schedules: str) -> dict:
    """The evidence of a lemma checked by a model of its own (:func:`property1_model`,
    :func:`candidate_model`): ``build(config, algorithm, scheduler, counter)`` is explored
    whole (no symmetry reduction) on each instance; a violation counts only when
    ``confirm(config, model, counterexample)`` says it is within the lemma's hypothesis (else
    the instance is incomplete, ``outside`` says why); ``counter[counted]`` counts the steps
    judged (``noun``); ``pass`` needs some."""
    from ..check import Options, check

    t0 = time.perf_counter()
    rows, outcomes, total, exercised, cex = [], [], 0, 0, None
    for inst in instances:
        config = instance_configuration(inst.key)
        counter = {counted: 0}
        model = build(config, algorithm, inst.scheduler, counter)
        r = check(model, Options(timeout=timeout, clock="cpu"))
        st = str(next(iter(r.statuses.values()), "unknown"))
        real = bool(r.counterexamples) and confirm(config, model, r.counterexamples[0])
        outcome = ("fail" if st == "violated" and real else
                   "incomplete" if st == "violated" else
                   "pass" if r.outcome.name == "verified" and r.outcome.bound.get("exhaustive")
                   else "incomplete")
        outcomes.append(outcome)
        total += counter[counted]
        exercised += int(counter[counted] > 0)
        why = (r.counterexamples[0].reason + ("" if real else outside)
               if r.counterexamples else st)
        others = "".join(f", {v} {k}" for k, v in counter.items() if k != counted)
        rows.append(f"{inst.label}: {outcome} ({r.states} states, {counter[counted]} {noun}"
                    f"{others}; {why})")
        if outcome == "fail" and cex is None:
            cex = (f"kverify check <{inst.key}> --algorithm {algorithm} --scheduler "
                   f"{inst.scheduler} (kverify.proofs.modelcheck.{build.__name__}): {why}")
    overall = "fail" if "fail" in outcomes else (
        "pass" if all(o == "pass" for o in outcomes) and total > 0 else "incomplete")
    ev: dict[str, Any] = {
        "outcome": overall, "applicable": total, "instances": len(instances),
        "exercised": exercised,
        "bound": (f"{len(rows)} instances ({', '.join(i.label for i in instances)}), delta = "
                  "1/10, stops {destination, half way, delta}, local frames {identity, x-flip}, "
                  f"{schedules}, exhaustive state graphs without symmetry reduction, "
                  f"timeout {timeout:g} CPU s per exploration"),
        "property": prop,
        "detail": "bounded model checking (kverify.check, property added by "
                  "kverify.proofs.modelcheck): " + " | ".join(rows),
        "model_seconds": round(time.perf_counter() - t0, 1)}
    if overall == "pass":
        ev["exhaustive"] = f"every run of the {len(instances)} instances"
    if overall == "fail":
        ev["refutes"] = "statement"
        ev["reproduce"] = cex
    return ev


# -- Lemma 3.5.6 -----------------------------------------------------------------------------
CANDIDATE_PROPERTY = ("the unique candidate stays the candidate of its target until it reaches "
                      "its destination (Lemma 3.5.6)")
_CANDIDATE_INSTANCES = (Instance("i4-k1", "one-axis", "fsync"), Instance("i4-k1", "one-axis", "ssync"),
                        Instance("i4-k1", "one-axis", "async"), Instance("i3-k1", "one-axis", "async"),
                        Instance("i4b-k1", "one-axis", "fsync"), Instance("i2-k1", "one-axis", "async"))
"""Lemma 3.5.6's instances. The case the proof passes over (a path meeting a saturated circle,
"f_j remains a target") is not among them: on ``saturated-collinear`` the candidate has no
``r_k`` under the default ``subproc-3.1.line46=stay`` and stays (one state, nothing judged)."""


def candidate_of(m: Any, s: Any, i: int) -> Any:
    """The target (global) of robot ``i`` as a candidate in ``C(s)``: its own plan there
    (identity frame) is a MovetoDestination step (Subprocedure 3.1) towards it; else None."""
    from ..check.progress import target_of
    from ..engine.frames import IDENTITY

    plan, _ = m.system.plan(s, i, IDENTITY)
    if "Subprocedure 3.1" not in plan.reason:
        return None
    return target_of(m.system, s, i)


def _unique(m: Any, s: Any, i: int, f: Any) -> bool:
    return all(candidate_of(m, s, j) != f for j in range(len(s.robots)) if j != i)


def candidate_model(config: Any, algorithm: str, scheduler: str, counter: dict) -> Any:
    """The transition system of ``config`` with Lemma 3.5.6 as its only property.

    A robot ``i`` is judged on a step ``s -> t`` when it is the unique candidate of a target
    ``f`` in ``C(s)`` (:func:`candidate_of`) and the step does not end its approach: under ASYNC,
    ``i`` is in a cycle planned by MovetoDestination that goes on in ``t``, or ends in ``t``
    before its destination; in an FSYNC / SSYNC round, ``i`` was activated and stands short of
    every destination of its plan. Then ``i`` must be the candidate of ``f`` in ``C(t)``.
    Uniqueness is read in ``C(s)``; :func:`lemma_356_evidence` re-reads it at the Look of a
    violating cycle (the lemma's time ``t``). ``counter['judged']`` counts the judgements."""
    from ..check.decide import build_system
    from ..check.protocol import Property
    from ..check.robots import RobotSystem
    from ..check.rounds import Round
    from ..engine.frames import IDENTITY

    system = build_system(config, algorithm, scheduler)

    def judged(m: Any, s: Any, a: Any, t: Any) -> list[int]:
        if isinstance(a, Round):
            out = []
            for i in a.robots:
                dests = m.system.plan(s, i, IDENTITY)[1]
                if all(t.robots[i].pos != d for d in dests):
                    out.append(i)
            return out
        out = []
        for i, (rs, rt) in enumerate(zip(s.robots, t.robots)):
            if rs.phase == "idle" or "Subprocedure 3.1" not in rs.reason or rs.dest is None:
                continue
            if rt.phase != "idle" and rt.start == rs.start and rt.dest == rs.dest:
                if rt.pos != rs.dest:
                    out.append(i)                 # the cycle goes on
            elif rt.phase == "idle" and rt.pos != rs.dest:
                out.append(i)                     # the cycle ended short of its destination
        return out

    def test(m: Any, s: Any, a: Any, t: Any) -> Any:
        if m.is_final(s) or m.is_final(t):
            return True
        bad = []
        for i in judged(m, s, a, t):
            f = candidate_of(m, s, i)
            if f is None or not _unique(m, s, i, f):
                continue
            counter["judged"] += 1
            g = candidate_of(m, t, i)
            if g != f:
                bad.append(f"robot {i}, candidate of {f}, is "
                           + ("no candidate" if g is None else f"the candidate of {g}")
                           + " after the step")
        return True if not bad else "; ".join(bad)

    class CandidateModel(RobotSystem):
        def properties(self) -> list:
            return [Property.transition(CANDIDATE_PROPERTY, test, "lem-3.5.6")]

    return CandidateModel(system, config, algorithm, liveness=False)


def _unique_at_look(m: Any, path: Sequence[Any], reason: str) -> bool:
    """For a violation at the end of ``path`` with explanation ``reason``: was every robot it
    names the unique candidate of the same target at the Look that started its cycle (the
    lemma's time ``t``)? A round is its own Look (uniqueness was read there)."""
    import re

    from ..check.rounds import Round

    if isinstance(path[-1].action, Round):
        return True
    s_prev = path[-2].state
    for i in (int(x) for x in re.findall(r"robot (\d+), candidate", reason)):
        look = next((k for k in range(len(path) - 1, 0, -1)
                     if getattr(path[k].action, "kind", None) == "look"
                     and getattr(path[k].action, "robot", None) == i), None)
        if look is None:
            return False
        before = path[look - 1].state
        f = candidate_of(m, s_prev, i)
        if f is None or candidate_of(m, before, i) != f or not _unique(m, before, i, f):
            return False
    return True


# -- Lemma 3.5.4 -----------------------------------------------------------------------------
_DJ_INSTANCES = _CANDIDATE_INSTANCES
"""Lemma 3.5.4's instances (Lemma 3.5.6's: the two lemmas speak of the same approach)."""


def dj_model(config: Any, algorithm: str, scheduler: str, counter: dict) -> Any:
    """The transition system of ``config`` with Lemma 3.5.4 as its only property.

    Section 3.5: for the candidate ``r_i`` of the target ``f_j``, ``d_j(t)`` is the distance
    from ``r_i(t)`` to ``s(t)``, the first point where the straight line along its path ``P``
    meets ``C(f_j, rho)`` (:func:`kverify.check.progress.measure`). ``t'`` is read as the end of
    the cycle that ``r_i`` started at ``t`` (docs/interpretations.md, 3.5 "Lemma 3.5.4's t'":
    earlier instants of the same cycle include ``t' = t``). Judged, on a step that ends such a
    cycle before its destination ``q(t)``: when ``r_i`` is the candidate of ``f_j`` again in
    ``C(t')`` (:func:`candidate_of`; else ``P'`` is not MovetoDestination's and the lemma says
    nothing), every path ``P'`` it may select there (each frame of the family, each choice of
    the plan) gives ``d_j(t') + delta <= d_j(t)``, whatever ``n_k`` and ``D_j`` did (the lemma
    bounds ``d_j`` alone, unlike the progress measure of Lemma 3.5.5). Under ASYNC ``d_j(t)``
    is the progress measure's ghost entry, recorded at the Look with the destination taken;
    in an FSYNC / SSYNC round, the destination of the robot's own Look event. Counts:
    ``counter['judged']``, ``counter['reached q(t)']`` (cycles that reached ``q(t)``: outside
    the lemma), ``counter["not the candidate of f_j at t'"]``; the evidence shows all three."""
    from ..check.decide import build_system
    from ..check.progress import measure, target_of
    from ..check.protocol import Property
    from ..check.robots import RobotSystem
    from ..check.rounds import Round
    from ..numbers import sign, to_float

    system = build_system(config, algorithm, scheduler)
    for key in ("judged", "reached q(t)", "not the candidate of f_j at t'"):
        counter.setdefault(key, 0)

    def show(d: Any) -> str:
        return "undefined" if d is None else f"~{to_float(d):.6g}"

    def judge(m: Any, t: Any, i: int, f: Any, before: Any, q: Any) -> str | None:
        if t.robots[i].pos == q:
            counter["reached q(t)"] += 1
            return None
        if candidate_of(m, t, i) != f:
            counter["not the candidate of f_j at t'"] += 1
            return None
        counter["judged"] += 1
        for k, frame in enumerate(m.frames):
            for c, d in enumerate(system.plan(t, i, frame)[1]):
                after = measure(system, t, i, f, d)[2]
                if before is None or after is None or sign(before - system.delta - after) < 0:
                    return (f"robot {i} towards ({', '.join(f.strs())}): d_j = {show(before)} at "
                            f"its Look, {show(after)} at the end of its cycle (delta = "
                            f"{system.delta}; P' of choice {c} in frame {k} of the family, "
                            "0 = identity)")
        return None

    def test(m: Any, s: Any, a: Any, t: Any) -> Any:
        if m.is_final(s) or m.is_final(t):
            return True
        bad = []
        if isinstance(a, Round):
            for ev in a.events:
                if getattr(ev, "kind", None) != "look":
                    continue
                i = ev.robot
                plan, dests = system.plan(s, i, ev.frame)
                if "Subprocedure 3.1" not in plan.reason or not dests:
                    continue
                f = target_of(system, s, i)
                if f is None:
                    continue
                q = dests[ev.choice]
                why = judge(m, t, i, f, measure(system, s, i, f, q)[2], q)
                if why:
                    bad.append(why)
        elif getattr(a, "kind", None) == "move" and a.end:
            i = a.robot
            ghost = getattr(s, "ghost", ())
            if ghost and ghost[i] is not None and s.robots[i].dest is not None:
                before, f = ghost[i]
                why = judge(m, t, i, f, before[2], s.robots[i].dest)
                if why:
                    bad.append(why)
        return True if not bad else "; ".join(bad)

    class DjModel(RobotSystem):
        def properties(self) -> list:
            return [Property.transition(DJ_PROPERTY, test, "lem-3.5.4")]

    return DjModel(system, config, algorithm, liveness=False)


def lemma_354_evidence(timeout: float = 60.0, algorithm: str = "one-axis",
                       instances: Sequence[Instance] = _DJ_INSTANCES) -> dict:
    """Lemma 3.5.4 on ``instances`` (full graphs, no symmetry reduction): ``pass`` when every
    judgement of :func:`dj_model` holds on the whole graph (the lemma has no hypothesis beyond
    the candidacy at ``t`` and ``t'``, which the model reads itself)."""
    return _lemma_evidence(
        instances, timeout, algorithm, dj_model, "judged", "cycles judged",
        lambda config, model, cex: True, "",
        DJ_PROPERTY + (": at the end of each cycle of a candidate planned by MovetoDestination "
                       "that stops short of q(t), if it is the candidate of f_j again, every "
                       "path P' of its plan (each frame, each choice) gives d_j(t') + delta <= "
                       "d_j(t)"), "every scheduling choice")


def lemma_356_evidence(timeout: float = 60.0, algorithm: str = "one-axis",
                       instances: Sequence[Instance] = _CANDIDATE_INSTANCES) -> dict:
    """Lemma 3.5.6 on ``instances`` (full graphs, no symmetry reduction): ``pass`` when every
    judgement of :func:`candidate_model` holds on the whole graph; ``fail`` only when the
    violating robot was the unique candidate at the Look of its cycle."""
    return _lemma_evidence(
        instances, timeout, algorithm, candidate_model, "judged", "steps judged",
        lambda config, model, cex: _unique_at_look(model, cex.path, cex.reason),
        " (not the unique candidate at its Look: outside the lemma)",
        CANDIDATE_PROPERTY + (": on every step that does not end a unique candidate's "
                              "approach, it is still the candidate of the same target "
                              "(candidacy read from its own plan, identity frame)"),
        "every scheduling choice")
