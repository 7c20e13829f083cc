"""Checking one instance (configuration, algorithm, scheduler): both runs, merged verdict.

:func:`check_instance` (keyword arguments; the records :class:`Instance` and :class:`Budget`
with :func:`decide`) builds the engine :class:`~kverify.engine.semantics.System`, explores it
with symmetry reduction (safety properties) and without it (all properties, including the
termination property whose fairness names robots), and merges the two into one
:class:`InstanceResult` with the counts ``states`` (reduced) and ``states_without_reduction``.

The merged outcome is

* ``counterexample`` when either run found a violation (the exactly replayable one first, then
  safety before liveness, then the shortest);
* ``incomplete`` when no violation was found but some property is not established (a budget ran
  out, or termination met a quotient cycle that only the unreduced run can decide);
* ``verified`` otherwise, with the bound (depth, budgets, whether every property was decided
  exhaustively). When the unreduced run (kept for its count and as an independent check) is
  stopped by the shared budget after the reduced run decided everything, the outcome is still
  ``verified``; ``states_without_reduction`` is then ``None`` and
  ``states_without_reduction_at_least`` gives the count reached.

Layer 6 (check).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field, replace
from typing import Any, Callable

from ..configuration import Configuration
from ..numbers import Q, mpq, to_str
from .explore import Options, check
from .outcome import (HOLDS, HOLDS_WITHIN_BOUND, NOT_APPLICABLE, NOT_WITNESSED, UNCHECKED,
                      UNKNOWN, VIOLATED, WITNESSED, CheckResult, Counterexample)

__all__ = ["check_instance", "decide", "Instance", "Budget", "InstanceResult", "build_system",
           "STOP_FAMILY"]

STOP_FAMILY = "destination, half way, exactly delta along the path (System.stop_fracs)"

_RANK = {VIOLATED: 0, HOLDS: 1, WITNESSED: 1, HOLDS_WITHIN_BOUND: 2, NOT_APPLICABLE: 3,
         NOT_WITNESSED: 3, UNKNOWN: 4, UNCHECKED: 5}


@dataclass
class InstanceResult:
    """The merged result of checking one instance."""

    outcome: str
    bound: dict
    states: int
    states_without_reduction: int | None
    statuses: dict
    counterexample: Counterexample | None
    runs: dict = field(default_factory=dict)
    instance: dict = field(default_factory=dict)
    reason: str = ""
    seconds: float = 0.0
    model: Any = None
    counterexample_file: str | None = None
    states_without_reduction_at_least: int | None = None

    def to_json(self) -> dict:
        """The ``--json`` record (issue 7, item 5)."""
        red = self.runs.get("reduced")
        full = self.runs.get("full")
        d: dict = {"outcome": self.outcome, "bound": self.bound, "states": self.states,
                   "states_without_reduction": self.states_without_reduction,
                   "counterexample": self.counterexample_file,
                   "properties": self.statuses, "instance": self.instance,
                   "seconds": round(self.seconds, 3)}
        if self.reason:
            d["reason"] = self.reason
        if self.states_without_reduction_at_least is not None:
            d["states_without_reduction_at_least"] = self.states_without_reduction_at_least
        if (red is not None and full is not None and red.states
                and "incomplete" not in (red.outcome.name, full.outcome.name)):
            d["reduction_factor"] = round(full.states / red.states, 3)
        if self.counterexample is not None:
            c = self.counterexample
            d["violation"] = {"property": c.property, "kind": c.kind, "length": c.length,
                              "cycle_start": c.cycle_start, "reason": c.reason,
                              "claim": c.claim, "exact_replay": c.exact_replay}
        d["runs"] = {k: v.summary() for k, v in self.runs.items()}
        for k, v in self.runs.items():
            d["runs"][k]["states_per_second"] = round(v.rate, 1) if v.seconds > 0 else None
        return d


def _spec(model: Any) -> Any:
    from ..models.spec import MODEL_SPECS, model_spec

    if model is None:
        return MODEL_SPECS["one-axis"]
    return model_spec(model) if isinstance(model, str) else model


def build_system(config: Configuration, algorithm: str, scheduler: str, model: Any = None,
                 delta: mpq | None = None, readings: Any = None, force: bool = False) -> Any:
    """The engine ``System`` for an instance (algorithm by registry key or plug-in spec, built
    for ``readings``; ``model`` a :class:`~kverify.models.spec.ModelSpec` or a model key). An
    algorithm that does not declare the model is an InputError unless ``force``; the system
    then carries ``resolved`` (:class:`kverify.algorithms.registry.Resolved`)."""
    from ..algorithms.registry import resolve_algorithm
    from .memo import MemoSystem

    spec = _spec(model)
    alg = resolve_algorithm(algorithm, spec.key, readings, force)
    system = MemoSystem(config.fixed, config.k, alg.fn, model=spec,
                        delta=delta if delta is not None else Q(1, 10), scheduler=scheduler)
    system.resolved = alg  # type: ignore[attr-defined]
    system.readings = readings  # type: ignore[attr-defined]  # for properties that read them
    return system


def check_instance(config: Configuration, algorithm: str, scheduler: str = "async", *,
                   model: Any = None, delta: mpq | None = None, depth: int | None = None,
                   max_states: int | None = None, timeout: float | None = None,
                   clock: str = "wall",
                   max_memory_mb: float | None = None,
                   symmetry: bool = True, compare: bool = True, liveness: bool = True,
                   symmetric_adversary: bool = False, strategy: str = "bfs",
                   frames: str = "family", progress_measure: bool = True,
                   progress: Callable[[str, dict], None] | None = None,
                   should_stop: Callable[[], Any] | None = None, readings: Any = None,
                   force: bool = False, checkpoint: str | None = None, resume: bool = False,
                   checkpoint_every: int | None = None, solvability: bool = True
                   ) -> InstanceResult:
    """Check one instance.

    Parameters
    ----------
    config : Configuration
    algorithm : str
        Registry key (``one-axis``...) or ``package.module:function``.
    model : ModelSpec or str, optional
        The robot model (default one-axis): frames, visibility, goal, solvability criterion.
    readings : Readings, optional
        The readings the algorithm is built for (``--reading``).
    force : bool
        Check an algorithm under a model it does not declare (the record says ``forced``).
    solvability : bool
        Check "solvability preserved" (``False``: the bound says it was left out on request).
    scheduler : str
        ``fsync``, ``ssync`` or ``async`` (ignored with ``symmetric_adversary``: SSYNC).
    depth, max_states, timeout
        The bound and the budgets: ``depth`` and ``max_states`` per run, ``timeout`` (seconds)
        for the whole check (the unreduced run gets what the reduced run left).
    max_memory_mb : float, optional
        Stop a run as ``incomplete`` (``max-memory``) once the process's peak resident memory
        exceeds this many MiB.
    symmetry : bool
        Run with symmetry reduction (every property is decided on the reduced graph where that
        is sound; termination on a quotient cycle that cannot be unfolded is left to the
        unreduced run).
    compare : bool
        Also run without reduction (gives ``states_without_reduction``, an independent check of
        every property, and decides what the reduced run left undecided).
    liveness : bool
        Check termination (``eventually`` final) as well as the safety properties.
    progress_measure : bool
        Check the progress measure (per round under FSYNC/SSYNC; under ASYNC over each
        candidate's cycle, which adds a ghost record to the states: more states).
    symmetric_adversary : bool
        Explore the mirror-symmetric adversary of Theorems 3.3.1/4.3.1 instead
        (:class:`~kverify.check.mirror.MirrorAdversary`).
    checkpoint : str, optional
        A file the search is checkpointed to, atomically, every ``checkpoint_every`` new states
        (default :data:`kverify.check.checkpoint.EVERY_STATES`) or 30 seconds, and when a run
        stops (:mod:`kverify.check.checkpoint`); removed once the check is decided.
    resume : bool
        Continue from ``checkpoint`` when it exists (its fingerprint must match this instance
        and these options; the budgets may differ).

    Returns
    -------
    InstanceResult

    Examples
    --------
    >>> from kverify.check.instances import REFERENCE
    >>> r = check_instance(REFERENCE["i4-k1"], "one-axis", "fsync")
    >>> r.outcome, r.states, r.states_without_reduction
    ('verified', 169, 315)
    """
    inst = Instance(config, algorithm, scheduler, model=model, delta=delta, readings=readings,
                    force=force, frames=frames, symmetric_adversary=symmetric_adversary,
                    progress_measure=progress_measure, solvability=solvability,
                    liveness=liveness)
    budget = Budget(depth=depth, max_states=max_states, timeout=timeout, clock=clock,
                    max_memory_mb=max_memory_mb, symmetry=symmetry, compare=compare,
                    strategy=strategy, checkpoint=checkpoint, resume=resume,
                    checkpoint_every=checkpoint_every)
    return decide(inst, budget, progress=progress, should_stop=should_stop)


@dataclass(frozen=True)
class Instance:
    """One checking problem: the initial configuration, the algorithm, the scheduler, the robot
    model and what is checked (the fields of :func:`check_instance` of the same names).

    Examples
    --------
    >>> from dataclasses import replace
    >>> from kverify.check.instances import REFERENCE
    >>> inst = Instance(REFERENCE["i4-k1"], "one-axis", "fsync")
    >>> replace(inst, scheduler="ssync").scheduler, inst.frames
    ('ssync', 'family')
    """

    config: Configuration
    algorithm: str
    scheduler: str = "async"
    model: Any = None
    delta: mpq | None = None
    readings: Any = None
    force: bool = False
    frames: str = "family"
    symmetric_adversary: bool = False
    progress_measure: bool = True
    solvability: bool = True
    liveness: bool = True


@dataclass(frozen=True)
class Budget:
    """How one problem is searched: the bound, the budgets (``timeout`` for the whole check),
    the two runs (``symmetry``: the reduced run, ``compare``: the unreduced one), the strategy
    and the checkpoint file (the fields of :func:`check_instance` of the same names)."""

    depth: int | None = None
    max_states: int | None = None
    timeout: float | None = None
    clock: str = "wall"
    """What ``timeout`` counts: ``'wall'`` seconds or this process's ``'cpu'`` seconds
    (:class:`kverify.check.explore.Options`)."""
    max_memory_mb: float | None = None
    symmetry: bool = True
    compare: bool = True
    strategy: str = "bfs"
    checkpoint: str | None = None
    resume: bool = False
    checkpoint_every: int | None = None


def decide(inst: Instance, budget: Budget = Budget(), *,
           progress: Callable[[str, dict], None] | None = None,
           should_stop: Callable[[], Any] | None = None) -> InstanceResult:
    """Check ``inst`` within ``budget`` (see :func:`check_instance`, which builds both records
    from keyword arguments); ``progress(run, counters)`` and ``should_stop()`` are the run-time
    hooks of :class:`~kverify.check.explore.Options`.

    Examples
    --------
    >>> from kverify.check.instances import REFERENCE
    >>> r = decide(Instance(REFERENCE["i4-k1"], "one-axis", "fsync"), Budget(compare=False))
    >>> r.outcome, r.states, r.states_without_reduction
    ('verified', 169, None)
    """
    config, algorithm, scheduler = inst.config, inst.algorithm, inst.scheduler
    model, delta, readings, force = inst.model, inst.delta, inst.readings, inst.force
    frames, symmetric_adversary = inst.frames, inst.symmetric_adversary
    progress_measure, solvability, liveness = (inst.progress_measure, inst.solvability,
                                               inst.liveness)
    depth, max_states, timeout = budget.depth, budget.max_states, budget.timeout
    max_memory_mb, symmetry, compare = budget.max_memory_mb, budget.symmetry, budget.compare
    strategy, checkpoint, resume = budget.strategy, budget.checkpoint, budget.resume
    checkpoint_every = budget.checkpoint_every
    from .mirror import MirrorAdversary
    from .robots import RobotSystem

    from .explore import clock_of

    now = clock_of(budget.clock)
    t0, wall0 = now(), time.monotonic()
    sched = "ssync" if symmetric_adversary else scheduler
    system = build_system(config, algorithm, sched, model, delta, readings, force)
    goal = system.resolved.goal
    from ..engine.simulation import check_goal_defined

    check_goal_defined(system, config, system.model.goal_for(goal, config.n, config.k,
                                                            config.m))

    # both runs of the check expand many equal states: the second reuses the first's
    # successors (RobotSystem ``expansions``; only when both runs are made)
    shared: dict | None = {} if (symmetry and compare) else None

    def make(live: bool, share: bool = False) -> Any:
        if symmetric_adversary:
            return MirrorAdversary(system, config, algorithm)
        return RobotSystem(system, config, algorithm, frames=frames, liveness=live,
                           progress_measure=progress_measure, goal=goal,
                           solvability=solvability, expansions=shared if share else None)

    runs: dict[str, CheckResult] = {}
    deadline = None if timeout is None else t0 + timeout
    ck = _Checkpoints(checkpoint, resume, {
        "config": config, "algorithm": algorithm, "scheduler": sched,
        "model": system.model.to_dict(), "delta": to_str(system.delta), "depth": depth,
        "symmetry": symmetry, "compare": compare, "liveness": liveness,
        "symmetric_adversary": symmetric_adversary, "strategy": strategy, "frames": frames,
        "progress_measure": progress_measure})
    for name, sym in (("reduced", True), ("full", False)):
        if (sym and not symmetry) or (not sym and symmetry and not compare):
            continue
        finished = ck.done(name)
        if finished is not None:  # decided before the checkpoint: not run again
            runs[name] = finished
            continue
        left = None if deadline is None else deadline - now()
        if left is not None and left <= 0:
            break  # the budget is shared by both runs
        cb = None if progress is None else (lambda d, n=name: progress(n, d))
        opts = Options(strategy=strategy, symmetry=sym, max_depth=depth, max_states=max_states,
                       timeout=left, clock=budget.clock, max_memory_mb=max_memory_mb,
                       progress=cb,
                       should_stop=should_stop, checkpoint=ck.writer(name),
                       resume=ck.search(name))
        if checkpoint_every is not None:
            opts = replace(opts, checkpoint_every=checkpoint_every)
        runs[name] = check(make(liveness, share=True), opts)
        ck.finished(name, runs[name])
        if runs[name].outcome.name == "incomplete" and runs[name].outcome.reason == "interrupted":
            break
    ck.close(runs)
    if shared is not None:
        shared.clear()  # the successors are not needed after both runs
    result = merge_runs(runs, depth, max_states, timeout, strategy, max_memory_mb,
                        clock=budget.clock)
    result.model = make(liveness)
    result.instance = _instance(config, algorithm, sched, system, symmetric_adversary)
    result.instance["goal"] = getattr(result.model, "goal", None) or system.model.goal_for(
        goal, config.n, config.k, config.m)
    result.instance["readings"] = (readings.to_dict() if readings is not None else {})
    if system.resolved.forced:
        result.instance["forced"] = True
        result.instance["declared_models"] = list(system.resolved.models or ())
    result.bound.update({"scheduler": sched, "frames": frames, "stops": STOP_FAMILY,
                         "delta": to_str(system.delta)})
    left_out = ([] if solvability else ["solvability preserved"]) + (
        [] if progress_measure else ["progress measure (--no-progress-measure)"])
    if left_out:
        result.bound["not_checked_on_request"] = left_out
    if readings is not None and readings.to_dict():
        result.bound["readings"] = readings.to_dict()
    result.seconds = time.monotonic() - wall0
    return result


class _Checkpoints:
    """The checkpoint file of one instance: per run either a finished result or the snapshot of
    a stopped search (:mod:`kverify.check.checkpoint`)."""

    def __init__(self, path: str | None, resume: bool, instance: dict) -> None:
        self.path = path
        self.entries: dict[str, tuple[str, Any]] = {}
        if path is None:
            return
        import os

        from ..fileformat import dumps
        from ..util import remove_stale_temps
        from .checkpoint import fingerprint, load_checkpoint

        instance = dict(instance, config=dumps(instance["config"]))
        self.fp = fingerprint(instance)
        if resume and os.path.exists(path):
            remove_stale_temps(os.path.dirname(os.path.abspath(path)), ".tmp-ckpt-")
            payload = load_checkpoint(path, self.fp)
            entries = payload.get("runs")
            if isinstance(entries, dict):
                self.entries = {k: v for k, v in entries.items()
                                if k in ("reduced", "full") and isinstance(v, tuple)
                                and len(v) == 2 and v[0] in ("done", "search")}

    def done(self, name: str) -> CheckResult | None:
        kind, value = self.entries.get(name, (None, None))
        return value if kind == "done" and isinstance(value, CheckResult) else None

    def search(self, name: str) -> dict | None:
        kind, value = self.entries.get(name, (None, None))
        return value if kind == "search" and isinstance(value, dict) else None

    def writer(self, name: str) -> Callable[[dict], None] | None:
        if self.path is None:
            return None
        from .checkpoint import save_checkpoint

        path = self.path

        def write(snap: dict) -> None:
            self.entries[name] = ("search", snap)
            save_checkpoint(path, self.fp, {"run": name, "states": snap["states"],
                                                 "runs": dict(self.entries)})
        return write

    def finished(self, name: str, result: CheckResult) -> None:
        import os

        if self.path is not None and result.outcome.name != "incomplete":
            self.entries[name] = ("done", result)
            if os.path.exists(self.path):  # a resumed run must not redo this one
                from .checkpoint import save_checkpoint

                save_checkpoint(self.path, self.fp, {"run": name, "states": result.states,
                                                     "runs": dict(self.entries)})

    def close(self, runs: dict[str, CheckResult]) -> None:
        """Remove the checkpoint once nothing is left to resume."""
        import os

        if self.path is None:
            return
        if all(k == "done" for k, _ in self.entries.values()) and all(
                r.outcome.name != "incomplete" for r in runs.values()):
            if os.path.exists(self.path):
                os.unlink(self.path)


def _instance(config: Configuration, algorithm: str, sched: str, system: Any,
              symmetric_adversary: bool) -> dict:
    return {"name": config.name, "n": config.n, "m": config.m, "k": config.k,
            "algorithm": algorithm, "scheduler": sched,
            "model": system.model.key, "delta": to_str(system.delta),
            "adversary": "mirror-symmetric" if symmetric_adversary else "all"}


def merge_runs(runs: dict[str, CheckResult], depth: int | None, max_states: int | None,
           timeout: float | None, strategy: str, max_memory_mb: float | None = None,
           clock: str = "wall"
           ) -> InstanceResult:
    statuses: dict = {}
    for r in runs.values():
        for name, st in r.statuses.items():
            old = statuses.get(name)
            if old is None or _RANK[st] < _RANK[old]:
                statuses[name] = st
    cexs = [c for r in runs.values() for c in r.counterexamples]
    cex = min(cexs, key=lambda c: (not c.exact_replay, c.kind in ("deadlock", "livelock"),
                                   c.length)) if cexs else None
    red, full = runs.get("reduced"), runs.get("full")
    first = red if red is not None else full
    states = first.states if first is not None else 0
    decided = [r for r in runs.values() if r.outcome.name == "verified"]
    exhaustive = bool(decided) and all(st not in (HOLDS_WITHIN_BOUND, UNKNOWN, UNCHECKED)
                                       for st in statuses.values())
    bound = {"depth": depth, "max_states": max_states, "timeout": timeout,
             "max_memory_mb": max_memory_mb,
             "exhaustive": exhaustive, "strategy": strategy,
             "symmetry_reduction": red is not None,
             **({"clock": "cpu"} if clock == "cpu" else {})}
    stops = [f"{k}: {r.outcome.reason}" for k, r in runs.items()
             if r.outcome.name == "incomplete"]
    if cex is not None:
        outcome, reason = "counterexample", f"{cex.property}: {cex.reason}"
    else:
        open_ = [n for n, st in statuses.items() if st in (UNKNOWN, UNCHECKED)]
        if open_ or not decided:
            outcome = "incomplete"
            reason = "; ".join(stops + ([f"not established: {', '.join(open_)}"] if open_
                                        else []))
            if not runs:
                reason = "timeout: the budget was spent before the first exploration began"
        else:  # every property decided by a complete run; a stopped run only lost its count
            outcome = "verified"
            reason = "; ".join(f"{s} (its count is a lower bound)" for s in stops)
    full_count = full.states if full is not None and full.outcome.name != "incomplete" else None
    result = InstanceResult(outcome, bound, states, full_count, statuses, cex, runs,
                            reason=reason)
    if full is not None and full_count is None:
        result.states_without_reduction_at_least = full.states
    return result
