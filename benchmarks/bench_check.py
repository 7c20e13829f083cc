"""Benchmark of the bounded model checker: states per second, reduction factor, scale.

Run ``python benchmarks/bench_check.py [--quick]``. Prints one line per measurement: the model,
the states stored with and without symmetry reduction, the reduction factor, wall and CPU time
and states per CPU second (CPU time is the honest figure on a shared machine; wall time is
printed too). Floats here are for reporting only.

Reference point (docs/modelcheck.md): spin-light (SPIN, C) stores about 200,000 states per
second on 2-robot models with positions abstracted to three values.
"""

from __future__ import annotations

import sys
import time

from kverify.check import check
from kverify.check.instances import REFERENCE
from kverify.check.decide import check_instance
from kverify.check.toy import TinyRobots, TwoPhaseCommit


def _timed(fn):
    w, c = time.perf_counter(), time.process_time()
    out = fn()
    return out, time.perf_counter() - w, time.process_time() - c


def _line(name: str, reduced: int | None, full: int | None, wall: float, cpu: float,
          states: int) -> None:
    factor = f"{full / reduced:6.2f}" if reduced and full else "     -"
    rate = states / cpu if cpu > 0 else float("inf")
    print(f"{name:<52} reduced={reduced!s:>7} full={full!s:>7} factor={factor} "
          f"wall={wall:7.2f}s cpu={cpu:7.2f}s {rate:9.0f} states/cpu-s", flush=True)


def bench_core() -> None:
    for n in (3, 5, 6):
        full, w1, c1 = _timed(lambda: check(TwoPhaseCommit(n)))
        red, w2, c2 = _timed(lambda: check(TwoPhaseCommit(n), symmetry=True))
        _line(f"core: two-phase commit, {n} managers (full)", None, full.states, w1, c1,
              full.states)
        _line(f"core: two-phase commit, {n} managers (reduced)", red.states, full.states, w2,
              c2, red.states)
    r, w, c = _timed(lambda: check(TinyRobots(8, 4)))
    _line("core: tiny robots 8 cells 4 robots, with liveness", None, r.states, w, c, r.states)


def bench_engine(quick: bool) -> None:
    cases = [("i4-k1", "one-axis", "fsync", None), ("i4-k1", "one-axis", "ssync", None),
             ("i4-k1", "one-axis", "async", None), ("i3-k1", "one-axis", "async", None),
             ("saturated-collinear", "one-axis-no-collision-avoidance", "async", None)]
    if not quick:
        cases += [("i2-k1", "one-axis", "fsync", None), ("i3-k1", "one-axis", "ssync", None)]
    for key, alg, sched, depth in cases:
        for sym in (False, True):
            # both runs check every property (termination too: on the quotient graph when reduced)
            res, w, c = _timed(lambda: check_instance(REFERENCE[key], alg, sched, depth=depth,
                                                      symmetry=sym, compare=not sym,
                                                      timeout=600))
            n = res.states
            _line(f"engine: {key} {alg} {sched} {'reduced' if sym else 'full'} "
                  f"-> {res.outcome}", n if sym else None, None if sym else n, w, c, n)


def bench_mirror(quick: bool) -> None:
    for key, depths in (("i5-odd-k1", (1, 2, 3, 4)), ("i5-odd-k3", (1, 2))):
        for d in depths[: 2 if quick else None]:
            res, w, c = _timed(lambda: check_instance(REFERENCE[key], "one-axis",
                                                      symmetric_adversary=True, depth=d,
                                                      timeout=600))
            _line(f"mirror adversary: {key} depth {d} -> {res.outcome}", res.states,
                  res.states_without_reduction, w, c, res.states + (res.states_without_reduction
                                                                     or 0))


if __name__ == "__main__":
    quick = "--quick" in sys.argv
    bench_core()
    bench_engine(quick)
    bench_mirror(quick)
