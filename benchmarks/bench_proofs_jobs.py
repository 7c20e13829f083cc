"""Benchmark of ``kverify proofs --jobs``: a Chapter 3 grid family on one process and on J.

Run ``python benchmarks/bench_proofs_jobs.py [--classes N] [--jobs J] [--repeat R]``. Each repeat
runs the first N classes of the AlgorithmOneAxis family (thm-3.5.10, FSYNC) serially and on J
worker processes (interleaved, a fresh cache each time, no result log), checks that both give
the same evidence, and prints wall seconds, the parent's CPU seconds and the workers' CPU
seconds (getrusage of the children), then the ratio of the minima of the wall times. Floats are
for reporting only. An idle machine is needed for a speed-up to mean anything: the load is
printed with each line.
"""

from __future__ import annotations

import argparse
import os
import resource
import time

from kverify.proofs import chapter3
from kverify.proofs.chapter3 import GRID_FAMILIES_3, grid_evidence_3


def _children_cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def _once(n: int, jobs: int) -> tuple[dict, float, float, float]:
    chapter3._RUNS.clear()
    chapter3._LOGS.clear()
    fam = GRID_FAMILIES_3["thm-3.5.10"][0]
    w, c, k = time.perf_counter(), time.process_time(), _children_cpu()
    ev = grid_evidence_3("thm-3.5.10", fam, timeout=600, limit=n, jobs=jobs)
    return ev, time.perf_counter() - w, time.process_time() - c, _children_cpu() - k


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--classes", type=int, default=24)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    walls: dict[int, list[float]] = {1: [], a.jobs: []}
    ref = None
    for i in range(a.repeat):
        for jobs in (1, a.jobs):
            ev, wall, cpu, kids = _once(a.classes, jobs)
            key = (ev["outcome"], ev["detail"], ev["grid_counts"]["states"])
            ref = ref or key
            assert key == ref, "the evidence differs between serial and pooled runs"
            walls[jobs].append(wall)
            print(f"repeat {i} jobs={jobs}: wall {wall:7.2f} s, parent cpu {cpu:7.2f} s, "
                  f"workers cpu {kids:7.2f} s, {ev['grid_counts']['states']} states, "
                  f"outcome {ev['outcome']}, load {os.getloadavg()[0]:.2f}", flush=True)
    print(f"first {a.classes} classes of the thm-3.5.10 FSYNC family: min wall jobs=1 "
          f"{min(walls[1]):.2f} s, jobs={a.jobs} {min(walls[a.jobs]):.2f} s, speed-up "
          f"{min(walls[1]) / min(walls[a.jobs]):.2f}x (same evidence)")


if __name__ == "__main__":
    main()
