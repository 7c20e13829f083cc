"""Benchmark of model checking AlgorithmFatRobot (Chapter 6): states, states per CPU second and
the outcome per instance and scheduler (kverify.check.fat_properties.check_fat, delta = 1).

Run ``python benchmarks/bench_fat_check.py [--quick] [--timeout S]``. One line per run; CPU time
is the honest figure on a shared machine (wall time is printed too). Floats are for reporting
only. The figures in docs/modelcheck.md ("Chapter 6: AlgorithmFatRobot") come from this script.
"""

from __future__ import annotations

import sys
import time

from kverify.check.fat_properties import check_fat
from kverify.check.instances import FAT
from kverify.numbers import Q


def main(argv: list[str]) -> None:
    quick = "--quick" in argv
    timeout = float(argv[argv.index("--timeout") + 1]) if "--timeout" in argv else 120.0
    keys = ["fat-unsafe-axis-k1", "fat-j2-k1"] if quick else list(FAT)
    scheds = ["fsync", "ssync"] if quick else ["fsync", "ssync", "async"]
    for key in keys:
        for sched in scheds:
            w, c = time.perf_counter(), time.process_time()
            r = check_fat(FAT[key], sched, delta=Q(1), timeout=timeout)
            wall, cpu = time.perf_counter() - w, time.process_time() - c
            rate = r.states / cpu if cpu > 0 else float("inf")
            print(f"{key:<22} {sched:<6} {r.outcome:<15} reduced={r.states!s:>6} "
                  f"full={r.states_without_reduction!s:>6} wall={wall:7.1f}s cpu={cpu:7.1f}s "
                  f"{rate:7.1f} states/cpu-s  {r.reason[:90]}", flush=True)
    mirror = check_fat(FAT["fat-u4-k1"], "ssync", delta=Q(1), timeout=timeout,
                       symmetric_adversary=True)
    print(f"{'fat-u4-k1':<22} mirror {mirror.outcome:<15} reduced={mirror.states}")


if __name__ == "__main__":
    main(sys.argv[1:])
