"""Grid families for the claims of Chapter 3 (AlgorithmOneAxis, AlgoSurplus, AlgoSlack, AlgokEPF):
exhaustive evidence.

The reference instances of :mod:`kverify.proofs.modelcheck` are five hand-made configurations;
a claim checked only on them can never be *verified* (fewer than 50 exercising instances, not
exhaustive over a named family). A grid family is every congruence class of a small square
patch with ``n`` robots, ``m`` fixed points and ``k``, **once per essentially different placement
of the agreed y-axis** (:func:`kverify.enumerate.orient.lattice_axis_placements`: every line of
symmetry of ``F`` in both directions up to ``Aut(C)``, and one generic placement), that Chapter 3
calls solvable with ``n = km`` (Theorem 3.3.1's criterion fails: the hypothesis of Theorem 3.5.10
and of Lemmas 3.5.1-3.5.9), each explored exhaustively under FSYNC and SSYNC.

**The placement is a similarity, not a rotation.** Turning an axis direction ``d = (a, b)`` of the
grid up by a rotation puts the coordinates in ``Q(sqrt(a^2 + b^2))``, where the checker's exact
arithmetic is slow (a diagonal axis: 26 states in 78 s). The family uses the rotation times
``|d|``, the integer map ``v -> (b v_x - a v_y, a v_x + b v_y)`` about ``F_c``
(``similar=True``), so every coordinate stays an integer. The robots of Chapter 3 agree on the
direction of the y-axis and on nothing else: no unit of length (seed line 397), so the
algorithm's moves are the same up to the scale (``tests/test_chapter3_grid.py`` checks that a
scaled instance has the same state graph with the adversary's delta scaled alike). The one absolute
length is the adversary's ``delta`` (the least distance a robot moves before it can be stopped,
Section 2.1): it is 1/10 in the placed coordinates, so relative to the grid's unit it is
``1 / (10 |d|)`` for an axis ``d`` (a smaller delta for the scaled placements); each row states
the placement's ``|d|^2`` in its name.

Claims and the property each family reads (one exploration per class and scheduler, shared):

* Lemma 3.5.1 -- x-agreement never changes once established
  (:func:`kverify.proofs.modelcheck.agreement_model`, full graph, no symmetry reduction);
* Lemma 3.5.2 -- no multiplicity point, no possible collision (partial, as on the reference
  instances: the lemma's premise is not confirmed);
* Lemma 3.5.3 -- solvability preserved;
* Theorem 3.5.10 -- the merged outcome (termination and every safety property), default readings
  (``subproc-3.1.line46=stay``: the known gap of Subprocedure 3.1 line 46 shows up as failures
  there; docs/interpretations.md 3.4.4).

The same construction gives the families of the other regimes, each read for its theorem's merged
outcome: Theorem 3.6.2 (AlgoSurplus, n > km: n = 3, m = 2, k = 1, 756 placed classes), Theorem
3.7.5 (AlgoSlack, n < km: n = 2, m = 2, k = 2, the 386 placements that Theorems 3.7.1-3.7.4 do not
make unsolvable) and Theorem 3.8.3 (AlgokEPF, the k-EPF goal: n = m = 2, k = 1, 385).

**Budgets count CPU seconds** (``clock="cpu"``, :class:`kverify.check.explore.Options`): the
``--model-timeout`` of a class is CPU time of the process exploring it, so a loaded machine does
not cut an exploration that an idle one decides (a wall-clock budget made the same family
incomplete under load).

The progress measure of Lemmas 3.5.4-3.5.9 is left out of these runs (``progress_measure=False``):
its violation would stop a run before the property the claim is about is decided.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from functools import lru_cache
from typing import Any, Callable

from .outcomes import Evidence, ProofOutcome, combine
from .retry import StateRetry

__all__ = ["OneAxisGrid", "GRID_FAMILIES_3", "GRID_PROPERTIES_3", "grid_classes_3",
           "grid_evidence_3", "ReadingContrast", "CONTRASTS_3", "contrast_evidence", "register"]

_SAFETY = ("no multiplicity point", "no possible collision")


@dataclass(frozen=True)
class OneAxisGrid:
    """Every class of the ``side`` x ``side`` square patch with ``n`` robots, ``m`` fixed points
    and ``k``, once per placement of the y-axis (as a similarity, see the module docstring), that
    Chapter 3 calls solvable with ``n = km``; AlgorithmOneAxis under ``scheduler``, delta = 1/10 of
    the placed coordinates, at most ``max_states`` states per run."""

    scheduler: str
    side: int = 3
    n: int = 2
    m: int = 2
    k: int = 1
    max_states: int = 20_000
    retry_states: int | None = 400_000
    """A class stopped by ``max_states`` is explored again with at most this many states (and
    ``retry_factor`` times the CPU seconds); None: never."""
    retry_factor: float = 4.0
    algorithm: str = "one-axis"
    readings: tuple[str, ...] = ()
    """Reading assignments (``name=value``) the family runs under; the algorithm's defaults
    otherwise."""

    @property
    def bounds(self) -> StateRetry:
        """The family's first and retry budgets (:mod:`kverify.proofs.retry`)."""
        return StateRetry(self.max_states, self.retry_states, self.retry_factor)

    def parsed_readings(self) -> Any:
        """The family's :class:`kverify.readings.Readings` (None: every default)."""
        if not self.readings:
            return None
        from .. import algorithms  # noqa: F401  (registers the Chapter 3 readings)
        from ..readings import Readings

        return Readings.parse(list(self.readings))

    @property
    def regime(self) -> str:
        km = self.k * self.m
        return "n = km" if self.n == km else "n > km" if self.n > km else "n < km"

    @property
    def label(self) -> str:
        alg = "" if self.algorithm == "one-axis" else f"{self.algorithm}, "
        return (f"grid-{self.side}x{self.side} n={self.n} m={self.m} k={self.k}, every y-axis "
                f"placement (similarity), solvable with {self.regime}, {alg}{self.scheduler}"
                + (": " + ",".join(self.readings) if self.readings else ""))

    @property
    def command(self) -> str:
        return (f"kverify check --enumerate --grid {self.side} --robots {self.n} --fixed "
                f"{self.m} --k {self.k} --model one-axis --algorithm {self.algorithm} "
                f"--scheduler {self.scheduler}" + "".join(f" --reading {r}" for r in self.readings)
                + " (kverify.proofs.chapter3.grid_classes_3: every "
                "y-axis placement as a similarity)")


_FAMS = (OneAxisGrid("fsync"), OneAxisGrid("ssync"))
_SURPLUS = (OneAxisGrid("fsync", n=3, algorithm="surplus"),
            OneAxisGrid("ssync", n=3, algorithm="surplus"),
            # the other reading of AgreementOneAxis case 3: the default (as-2c) livelocks on
            # I3 with both fixed points on the y-axis (check-surplus-fsync-94697607)
            OneAxisGrid("fsync", n=3, algorithm="surplus", readings=("agreement.i3-move=always",)),
            OneAxisGrid("ssync", n=3, algorithm="surplus", readings=("agreement.i3-move=always",)))
_SLACK = (OneAxisGrid("fsync", k=2, algorithm="slack"), OneAxisGrid("ssync", k=2, algorithm="slack"))
_KEPF = (OneAxisGrid("fsync", algorithm="kepf"), OneAxisGrid("ssync", algorithm="kepf"))

GRID_PROPERTIES_3: dict[str, tuple[tuple[str, ...] | None, bool]] = {
    "lem-3.5.1": (None, False),          # the agreement model (its own exploration)
    "lem-3.5.2": (_SAFETY, True),
    "lem-3.5.3": (("solvability preserved",), False),
    "thm-3.5.10": ((), False),           # the merged outcome
    "thm-3.6.2": ((), False),            # AlgoSurplus, n > km
    "thm-3.7.5": ((), False),            # AlgoSlack, n < km
    "thm-3.8.3": ((), False),            # AlgokEPF (the k-EPF goal)
    "thm-3.8.1": ((), False),            # via AlgokEPF: k-EPF solved wherever k-circle is solvable
}
"""claim -> (properties read: ``None`` the agreement model, ``()`` the merged outcome; partial)."""

GRID_FAMILIES_3: dict[str, tuple[OneAxisGrid, ...]] = {
    **{c: _FAMS for c in ("lem-3.5.1", "lem-3.5.2", "lem-3.5.3", "thm-3.5.10")},
    "thm-3.6.2": _SURPLUS, "thm-3.7.5": _SLACK, "thm-3.8.3": _KEPF, "thm-3.8.1": _KEPF}
"""claim -> its grid families (``bounded-model-check[grid ...]`` checks)."""


@lru_cache(maxsize=32)
def grid_classes_3(fam: OneAxisGrid) -> tuple[list[tuple[str, Any]], dict[str, int]]:
    """The family's placed classes ``(name, configuration)`` and the enumeration's counts
    (``placements``: every class once per y-axis placement; ``other``: not solvable in the
    family's regime (n = km, n > km or n < km) under Chapter 3's criterion). Cached (the
    families of a claims run share their classes); callers do not change the lists."""
    from ..enumerate.instances import enumerated_instances
    from ..models.one_axis import thesis_verdict

    out, counts = [], {"placements": 0, "other": 0}
    for name, c in enumerated_instances("square", fam.side, fam.n, fam.m, fam.k, orient=True,
                                        similar=True):
        counts["placements"] += 1
        if thesis_verdict(c).verdict != "solvable":
            counts["other"] += 1
            continue
        out.append((name, c))
    return out, counts


_READINGS_FAMILY = {"one-axis": "one-axis", "surplus": "surplus", "slack": "slack",
                    "kepf": "kepf"}
"""algorithm -> an instance family of :mod:`kverify.proofs.modelcheck` with that algorithm (its
readings are the algorithm's)."""

_RUNS: dict[tuple, dict] = {}
"""(family, class name, agreement model?, timeout) -> the record of that exploration (the
claims of a family share it); the same key plus ``"retry"`` -> the record of its retry under the
family's larger bound (kept apart: each claim reads the first record unless that leaves the
claim's own properties undecided at the state bound, :func:`_record`)."""

_LOGS: dict[tuple, Any] = {}
"""(family, timeout, agreement model?) -> the :class:`kverify.proofs.runlog.ResultLog` its
explorations go to."""


def agreement_one(item: tuple[str, dict, str, str, float, int]) -> dict:
    """Lemma 3.5.1's exploration of one class, a picklable work unit: ``(name, configuration
    dict, algorithm, scheduler, timeout, max_states)`` -> its record (the agreement model's full
    graph, :func:`kverify.proofs.modelcheck.agreement_model`)."""
    from ..check import Options, check
    from ..fileformat import from_dict
    from .modelcheck import agreement_model

    name, cdict, algorithm, scheduler, timeout, max_states = item
    c = from_dict(cdict, name, allow_empty_robots=True)      # enumerated, not a user file
    counter = {"agreed_steps": 0, "into_final": 0}
    r = check(agreement_model(c, algorithm, scheduler, counter),
              Options(timeout=timeout, clock="cpu", max_states=max_states))
    st = str(next(iter(r.statuses.values()), "unknown"))
    verified = r.outcome.name == "verified"          # only a verified outcome has a bound
    return {"name": name, "outcome": str(r.outcome.name), "status": st,
            "exhaustive": bool(verified and r.outcome.bound.get("exhaustive")),
            "reason": r.counterexamples[0].reason if r.counterexamples else st,
            "states": int(r.states), **counter}


def _merged_record(d: dict) -> dict:
    """The part of :func:`kverify.check.batch.check_one`'s record a family reads (and logs)."""
    return {"name": d["name"], "outcome": str(d["outcome"]), "reason": d.get("reason", ""),
            "properties": {k: str(v) for k, v in (d.get("properties") or {}).items()},
            "bound": d.get("bound") or {}, "states": int(d.get("states") or 0)}


def _key(fam: OneAxisGrid, name: str, agreement: bool, timeout: float,
         retry: bool = False) -> tuple:
    """The :data:`_RUNS` key of a class's first exploration or of its retry."""
    return (fam, name, agreement, timeout) + (("retry",) if retry else ())


def _open_log(fam: OneAxisGrid, timeout: float, agreement: bool, log_dir: str | None) -> None:
    """Take the decided explorations of ``fam`` from its result logs (same code, same budget:
    one log for the family's budget, one for its retry budget) and send the new ones there."""
    if not log_dir or (fam, timeout, agreement) in _LOGS:
        return
    from .runlog import ResultLog

    for retry in (False, True):
        states, seconds = fam.bounds.budget(timeout, retry)
        if retry and states is None:
            continue
        log = ResultLog(log_dir, {"family": fam.label, "cpu seconds": seconds,
                                  "max_states": states, "agreement model": agreement})
        _LOGS[(fam, timeout, agreement) + (("retry",) if retry else ())] = log
        for name, rec in log.decided().items():
            _RUNS.setdefault(_key(fam, name, agreement, timeout, retry), rec)
            # a retry whose first exploration was incomplete (not logged as decided): that one
            # stopped at its state bound with every property undecided, so the retry stands in
            _RUNS.setdefault(_key(fam, name, agreement, timeout), rec)


def _class_result(rec: dict, names: tuple[str, ...] | None) -> tuple[str, str]:
    """(outcome, why) of one record for the properties ``names`` (None: the agreement model's
    one property; ``()``: the merged outcome)."""
    if names is None:
        outcome = ("fail" if rec["status"] == "violated" else
                   "pass" if rec["exhaustive"] else "incomplete")
        return outcome, rec["reason"]
    from .modelcheck import property_outcome

    return property_outcome(_Record(rec["outcome"], rec["reason"], rec["properties"],
                                    rec["bound"], rec["states"]), names)


def _stopped_by_states(fam: OneAxisGrid, rec: dict, names: tuple[str, ...] | None) -> bool:
    """Did the exploration of ``rec`` leave the properties ``names`` undecided at its state
    bound (so that a retry with a larger one may decide them)? Whatever the other properties'
    outcomes: a record whose merged outcome is a counterexample of one property (a livelock found
    on the explored part of the graph) can still leave a lemma's property undecided."""
    undecided = _class_result(rec, names)[0] == "incomplete"
    return fam.bounds.stopped(undecided, int(rec.get("states") or 0))


def _record(fam: OneAxisGrid, name: str, names: tuple[str, ...] | None,
            timeout: float) -> dict:
    """The record a claim reading ``names`` takes for class ``name``: the first exploration's,
    or its retry's when the first leaves ``names`` undecided at the state bound and a retry was
    made (so a claim's evidence does not depend on which claims ran before it)."""
    agreement = names is None
    first = _RUNS[_key(fam, name, agreement, timeout)]
    if not _stopped_by_states(fam, first, names):
        return first
    return _RUNS.get(_key(fam, name, agreement, timeout, True), first)


def _explore(fam: OneAxisGrid, classes: list[tuple[str, Any]], names: tuple[str, ...] | None,
             timeout: float, jobs: int = 1, dask: str | None = None) -> None:
    """Run the explorations of ``classes`` not known yet for a claim reading the properties
    ``names`` (None: the agreement model): the first exploration of every class, then the retry
    of each class whose first exploration leaves ``names`` undecided at its state bound; here,
    on ``jobs`` local processes or on the Dask cluster at ``dask``
    (:func:`kverify.check.batch.map_ordered`: results in input order, so the family's evidence
    is the one a serial run gives); each is logged as it arrives."""
    agreement = names is None
    todo = [(n, c) for n, c in classes if _key(fam, n, agreement, timeout) not in _RUNS]
    _explore_once(fam, todo, agreement, timeout, False, jobs, dask)
    again = [(n, c) for n, c in classes
             if _key(fam, n, agreement, timeout, True) not in _RUNS
             and _stopped_by_states(fam, _RUNS[_key(fam, n, agreement, timeout)], names)]
    _explore_once(fam, again, agreement, timeout, True, jobs, dask)


def _explore_once(fam: OneAxisGrid, todo: list[tuple[str, Any]], agreement: bool,
                  timeout: float, retry: bool, jobs: int, dask: str | None) -> None:
    """The first explorations (or the retries) of ``todo``, each kept in :data:`_RUNS` and
    logged as it arrives."""
    from ..check.batch import check_one, map_ordered
    from ..fileformat import to_dict
    from ..util import clamp_jobs

    states, seconds = fam.bounds.budget(timeout, retry)
    if not todo or states is None:
        return
    if agreement:
        fn: Callable[[Any], dict] = agreement_one
        work: list = [(n, to_dict(c), fam.algorithm, fam.scheduler, seconds, states)
                      for n, c in todo]
    else:
        fn = check_one
        kw = {"algorithm": fam.algorithm, "scheduler": fam.scheduler, "timeout": seconds,
              "clock": "cpu", "max_states": states, "progress_measure": False,
              "readings": fam.parsed_readings()}
        work = [(n, to_dict(c), kw) for n, c in todo]
    log = _LOGS.get((fam, timeout, agreement) + (("retry",) if retry else ()))

    def keep(d: dict) -> None:
        rec = d if agreement else _merged_record(d)
        if retry:
            rec = {**rec, "retried": {"max_states": states}}
        _RUNS[_key(fam, rec["name"], agreement, timeout, retry)] = rec
        if log is not None:
            log.append(rec["name"], {k: v for k, v in rec.items() if k != "name"})

    map_ordered(fn, work, jobs=clamp_jobs(jobs), dask_address=dask, progress=keep)


@dataclass(frozen=True)
class _Record:
    """A merged record as :func:`kverify.proofs.modelcheck.property_outcome` reads it."""

    outcome: str
    reason: str
    statuses: dict
    bound: dict
    states: int


def _class_outcome(fam: OneAxisGrid, name: str, c: Any, names: tuple[str, ...] | None,
                   timeout: float) -> tuple[str, str, int, int]:
    """(outcome, why, states, exercised steps) of one class for the properties ``names``."""
    _explore(fam, [(name, c)], names, timeout)
    d = _record(fam, name, names, timeout)
    outcome, why = _class_result(d, names)
    return outcome, why, d["states"], d["agreed_steps"] if names is None else 1


def merged_outcomes(fam: OneAxisGrid, timeout: float = 60.0, limit: int | None = None,
                    jobs: int = 1, dask: str | None = None, log_dir: str | None = None
                    ) -> list[tuple[str, Any, str, str, int]]:
    """``(name, configuration, outcome, why, states)`` of every placed class of ``fam`` (the
    first ``limit``) for the merged outcome (termination and every safety property): the
    explorations the families' evidence shares."""
    classes, _ = grid_classes_3(fam)
    if limit is not None:
        classes = classes[:limit]
    _open_log(fam, timeout, False, log_dir)
    _explore(fam, classes, (), timeout, jobs, dask)
    return [(name, c, *_class_outcome(fam, name, c, (), timeout)[:3]) for name, c in classes]


def grid_evidence_3(claim: str, fam: OneAxisGrid, timeout: float = 60.0,
                    limit: int | None = None, jobs: int = 1, dask: str | None = None,
                    log_dir: str | None = None) -> dict:
    """The evidence of one grid family of ``claim``: ``pass`` (``exhaustive``) only when every
    placed class passes on its whole reachable graph; an incomplete class makes the family
    incomplete, a violated one fails it. ``limit``: only the first ``limit`` classes (tests bound
    work by counts; the evidence is then never exhaustive). ``jobs`` / ``dask``: where the
    explorations run. ``log_dir``: decided explorations are kept in a result log there and taken
    from it by the next run of the same code and budget (:mod:`kverify.proofs.runlog`)."""
    from .modelcheck import algorithm_readings

    names, partial = GRID_PROPERTIES_3[claim]
    t0 = time.perf_counter()
    classes, counts = grid_classes_3(fam)
    total = len(classes)
    if limit is not None:
        classes = classes[:limit]
    _open_log(fam, timeout, names is None, log_dir)
    _explore(fam, classes, names, timeout, jobs, dask)
    outcomes: list[str] = []
    rows: list[str] = []
    tally = {"pass": 0, "fail": 0, "incomplete": 0, "gap": 0}
    states = steps = retried = 0
    cex = None
    for name, c in classes:
        outcome, why, n_states, n_steps = _class_outcome(fam, name, c, names, timeout)
        again = "retried" in _record(fam, name, names, timeout)
        retried += again
        outcomes.append(outcome)
        tally[outcome] = tally.get(outcome, 0) + 1
        states += n_states
        steps += n_steps
        if outcome != "pass" or again:
            rows.append(f"{name}: {outcome} ({n_states} states"
                        + (fam.bounds.row_note() if again else "")
                        + f"; {why})")
        if outcome == "fail" and cex is None:
            from ..fileformat import dumps

            cex = (f"kverify check <configuration> --algorithm {fam.algorithm} --scheduler "
                   f"{fam.scheduler}, configuration {dumps(c)} ({name} of {fam.command}): {why}")
    overall = combine(outcomes) if outcomes else ProofOutcome.INCOMPLETE
    complete = (limit is None or limit >= total) and bool(outcomes) and \
        all(o == "pass" for o in outcomes)
    if names is None and steps == 0 and overall == ProofOutcome.PASS:
        overall = ProofOutcome.INCOMPLETE          # no step from an agreed C(t): nothing checked
        complete = False
    what = ("x-agreement of AgreementOneAxis on C(t) never changes once established (steps into "
            "a final configuration excepted)" if names is None else
            ", ".join(names) if names else
            "the merged outcome (termination and every safety property)")
    detail = (f"grid family ({fam.command}): {len(classes)} placed classes checked of {total} in "
              f"the family ({counts['placements']} placements of the grid's classes, "
              f"{counts['other']} not solvable with {fam.regime}); {tally['pass']} pass on the whole "
              f"reachable graph, {tally['fail']} fail, {tally['incomplete']} incomplete; "
              f"{states} states" + (f", {steps} steps from an agreed C(t)" if names is None
                                    else "")
              + (f"; {retried} explored again beyond {fam.max_states} states" if retried else "")
              + (" | " + " | ".join(rows[:6]) if rows else ""))
    failed = overall == ProofOutcome.FAIL
    return Evidence(
        overall, detail,
        bound=(f"{fam.label}: every placed class of the family ({total})"
               + (f", the first {len(classes)} here" if len(classes) < total else "")
               + ", delta = 1/10 of the placed coordinates (1/(10|d|) of the grid's unit for an "
               "axis d), stops {destination, half way, delta}, local frames {identity, x-flip}, "
               f"every scheduling choice, at most {fam.max_states} states and {timeout:g} CPU s per "
               "class" + fam.bounds.bound_note(timeout)),
        property=what, instances=len(classes), applicable=len(classes), exercised=len(classes),
        readings=algorithm_readings(_READINGS_FAMILY[fam.algorithm],
                                    dict(r.split("=", 1) for r in fam.readings) or None),
        partial=partial or None,
        refutes="statement" if failed else None, reproduce=cex if failed else None,
        model_seconds=round(time.perf_counter() - t0, 1),
        extra={**({"exhaustive": f"every placed class of {fam.label} ({total} classes)"}
                  if complete else {}),
               "grid_counts": {**counts, **tally, "states": states, "retried": retried,
                               **({"agreed_steps": steps} if names is None else {})}}).to_json()


@dataclass(frozen=True)
class ReadingContrast:
    """A committed finding's instance re-checked under another value of the reading it was found
    under: the evidence that the claim holds there (or fails too). ``config`` is the finding's
    configuration, written here (not read from ``counterexamples/``)."""

    claim: str
    finding: str
    config: dict
    algorithm: str
    reading: str                 # ``name=value``
    schedulers: tuple[str, ...] = ("fsync", "ssync")


CONTRASTS_3: tuple[ReadingContrast, ...] = (
    ReadingContrast(
        "thm-3.6.2", "check-surplus-fsync-94697607-livelock-termination-every-fair",
        {"k": 1, "fixed": [["3/2", "1/2"], ["3/2", "3/2"]],
         "robots": [["5/2", "-1/2"], ["3/2", "-1/2"], ["1/2", "-1/2"]]},
        "surplus", "agreement.i3-move=always"),
)
"""The reading contrasts of Chapter 3's findings (``bounded-model-check[contrast ...]``)."""


def contrast_evidence(rc: ReadingContrast, timeout: float = 60.0) -> dict:
    """The merged outcome of ``rc``'s instance under its reading, one run per scheduler:
    ``pass`` only when every run is verified on its whole reachable graph, ``fail`` when one
    finds a counterexample, ``incomplete`` otherwise."""
    from .. import algorithms  # noqa: F401  (registers the Chapter 3 readings)
    from ..check.decide import check_instance
    from ..fileformat import from_dict
    from ..readings import Readings
    from .modelcheck import algorithm_readings

    t0 = time.perf_counter()
    c = from_dict(rc.config)
    outcomes, rows, states, cex = [], [], 0, None
    for sched in rc.schedulers:
        r = check_instance(c, rc.algorithm, sched, timeout=timeout, clock="cpu", max_states=20_000,
                           progress_measure=False, readings=Readings.parse([rc.reading]))
        states += r.states
        o = ("pass" if r.outcome == "verified" and r.bound.get("exhaustive") else
             "fail" if r.outcome == "counterexample" else "incomplete")
        outcomes.append(o)
        why = r.counterexample.reason if r.counterexample is not None else (r.reason or "")
        rows.append(f"{sched}: {r.outcome} ({r.states} states{'; ' + why if why else ''})")
        if o == "fail" and cex is None:
            cex = (f"kverify check <configuration> --algorithm {rc.algorithm} --scheduler {sched} "
                   f"--reading {rc.reading}, configuration {rc.config}: {why}")
    name, value = rc.reading.split("=", 1)
    overall = combine(outcomes)
    return Evidence(
        overall, (f"the instance of finding {rc.finding} under {rc.reading}: " + "; ".join(rows)),
        bound=(f"one instance (the finding's configuration), {', '.join(rc.schedulers)}, "
               f"delta = 1/10, stops {{destination, half way, delta}}, local frames {{identity, "
               f"x-flip}}, every scheduling choice, at most 20000 states and {timeout:g} CPU s per "
               "run"),
        property="the merged outcome (termination and every safety property)",
        instances=1, applicable=1, exercised=1,
        readings=algorithm_readings(_READINGS_FAMILY[rc.algorithm], {name: value}),
        refutes="statement" if overall == ProofOutcome.FAIL else None,
        reproduce=cex, model_seconds=round(time.perf_counter() - t0, 1),
        extra={"contrast_of": rc.finding, "states": states}).to_json()


def register(add: Callable[[str, str, str, Callable[[Any], dict]], None]) -> None:
    """Add the grid-family checks (``bounded-model-check[grid ...]``) of Chapter 3's claims
    (``add`` of :func:`kverify.proofs.checks._build`)."""
    def runner(claim: str, fam: OneAxisGrid) -> Callable[[Any], dict]:
        def run(b: Any) -> dict:
            return grid_evidence_3(claim, fam, float(b.model_timeout), jobs=b.jobs, dask=b.dask,
                                   log_dir=b.log_dir)
        return run

    for claim, fams in GRID_FAMILIES_3.items():
        for fam in fams:
            add(claim, f"bounded-model-check[grid {fam.label}]", "modelcheck", runner(claim, fam))

    def contrast(rc: ReadingContrast) -> Callable[[Any], dict]:
        def run(b: Any) -> dict:
            return contrast_evidence(rc, float(b.model_timeout))
        return run

    for rc in CONTRASTS_3:
        add(rc.claim, f"bounded-model-check[contrast {rc.finding[:34]}: {rc.reading}]",
            "modelcheck", contrast(rc))
