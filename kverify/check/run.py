"""Checking one instance (configuration, algorithm, scheduler): both runs, merged verdict.

:func:`check_instance` builds the engine :class:`~kverify.engine.semantics.System`, explores it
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
from dataclasses import dataclass, field
from typing import Any, Callable

from ..configuration import Configuration
from ..numbers import Q, mpq, to_str
from .explore import Options, check
from .outcome import (HOLDS, HOLDS_WITHIN_BOUND, NOT_WITNESSED, UNCHECKED, UNKNOWN, VIOLATED,
                      WITNESSED, CheckResult, Counterexample)

__all__ = ["check_instance", "InstanceResult", "build_system", "STOP_FAMILY"]

STOP_FAMILY = "destination, half way, exactly delta along the path (System.stop_fracs)"

_RANK = {VIOLATED: 0, HOLDS: 1, WITNESSED: 1, HOLDS_WITHIN_BOUND: 2, NOT_WITNESSED: 3,
         UNKNOWN: 4, UNCHECKED: 5}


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


def build_system(config: Configuration, algorithm: str, scheduler: str, model: Any = None,
                 delta: mpq | None = None, readings: Any = None) -> Any:
    """The engine ``System`` for an instance (algorithm by registry key or plug-in spec, built
    for ``readings`` when given: :func:`kverify.algorithms.registry.build_algorithm`)."""
    from ..algorithms.registry import build_algorithm
    from ..engine.model import Model as EngineConfig
    from .memo import MemoSystem

    return MemoSystem(config.fixed, config.k, build_algorithm(algorithm, readings),
                      model=model or EngineConfig(),
                      delta=delta if delta is not None else Q(1, 10), scheduler=scheduler)


def check_instance(config: Configuration, algorithm: str, scheduler: str = "async", *,
                   model: Any = None, delta: mpq | None = None, depth: int | None = None,
                   max_states: int | None = None, timeout: float | None = None,
                   max_memory_mb: float | None = None,
                   symmetry: bool = True, compare: bool = True, liveness: bool = True,
                   symmetric_adversary: bool = False, strategy: str = "bfs",
                   frames: str = "family", progress_measure: bool = True,
                   progress: Callable[[str, dict], None] | None = None,
                   should_stop: Callable[[], Any] | None = None,
                   readings: Any = None) -> InstanceResult:
    """Check one instance.

    Parameters
    ----------
    config : Configuration
    algorithm : str
        Registry key (``one-axis``...) or ``package.module:function``.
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
        Under ASYNC, also check the progress measure over each candidate's cycle (adds a ghost
        record to the states: more states).
    symmetric_adversary : bool
        Explore the mirror-symmetric adversary of Theorems 3.3.1/4.3.1 instead
        (:class:`~kverify.check.mirror.MirrorAdversary`).
    readings : kverify.readings.Readings, optional
        The readings the algorithm is built for (default: every reading's default).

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
    from .mirror import MirrorAdversary
    from .robots import EngineModel

    t0 = time.monotonic()
    sched = "ssync" if symmetric_adversary else scheduler
    system = build_system(config, algorithm, sched, model, delta, readings)

    def make(live: bool) -> Any:
        if symmetric_adversary:
            return MirrorAdversary(system, config, algorithm)
        return EngineModel(system, config, algorithm, frames=frames, liveness=live,
                           progress_measure=progress_measure)

    runs: dict[str, CheckResult] = {}
    deadline = None if timeout is None else t0 + timeout
    for name, sym in (("reduced", True), ("full", False)):
        if (sym and not symmetry) or (not sym and symmetry and not compare):
            continue
        left = None if deadline is None else deadline - time.monotonic()
        if left is not None and left <= 0:
            break  # the budget is shared by both runs
        cb = None if progress is None else (lambda d, n=name: progress(n, d))
        opts = Options(strategy=strategy, symmetry=sym, max_depth=depth, max_states=max_states,
                       timeout=left, max_memory_mb=max_memory_mb, progress=cb,
                       should_stop=should_stop)
        runs[name] = check(make(liveness), opts)
        if runs[name].outcome.name == "incomplete" and runs[name].outcome.reason == "interrupted":
            break
    result = _merge(runs, depth, max_states, timeout, strategy, max_memory_mb)
    result.model = make(liveness)
    result.instance = _instance(config, algorithm, sched, system, symmetric_adversary)
    result.bound.update({"scheduler": sched, "frames": frames, "stops": STOP_FAMILY,
                         "delta": to_str(system.delta)})
    if readings is not None and readings.to_dict():
        result.bound["readings"] = readings.to_dict()
    result.seconds = time.monotonic() - t0
    return result


def _instance(config: Configuration, algorithm: str, sched: str, system: Any,
              symmetric_adversary: bool) -> dict:
    return {"name": config.name, "n": config.n, "m": config.m, "k": config.k,
            "algorithm": algorithm, "scheduler": sched,
            "model": system.model.to_dict(), "delta": to_str(system.delta),
            "adversary": "mirror-symmetric" if symmetric_adversary else "all"}


def _merge(runs: dict[str, CheckResult], depth: int | None, max_states: int | None,
           timeout: float | None, strategy: str, max_memory_mb: float | None = None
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
             "symmetry_reduction": red is not None}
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
        else:  # every property decided by a complete run; a stopped run only lost its count
            outcome = "verified"
            reason = "; ".join(f"{s} (its count is a lower bound)" for s in stops)
    full_count = full.states if full is not None and full.outcome.name != "incomplete" else None
    result = InstanceResult(outcome, bound, states, full_count, statuses, cex, runs,
                            reason=reason)
    if full is not None and full_count is None:
        result.states_without_reduction_at_least = full.states
    return result
