"""Benchmarks of exhaustive enumeration (issue 5). Plain script: prints the measured figures.

    python benchmarks/bench_enumerate.py            # enumeration, classification, Dask scaling
    python benchmarks/bench_enumerate.py --full     # also all classes of (4, 2, 2) on 5 x 5

Figures:
1. enumeration only (no classification), one core, per mode: classes per second;
2. classification per core for n + m <= 8 on rational grids: ``classify_all`` alone and the whole
   per-class work of a worker (``run_chunk``: enumeration + |Aut| + conversion + classify);
3. wall time of all classes of (n = 4, m = 2, k = 2) on a 5 x 5 grid with 1 and 2 processes;
4. Dask ``LocalCluster`` with 1 and 2 worker processes on the same job: speedup and classes per
   second per worker.

CPU seconds (``time.process_time`` in the worker) are quoted next to wall time because the machine
is shared: the per-core cost is the CPU figure, the wall figure depends on the load.
"""

from __future__ import annotations

import argparse
import itertools
import tempfile
import time

from kverify.classify import classify_all
from kverify.enumerate.convert import to_configuration
from kverify.enumerate.lattice import SQUARE, TRIANGULAR
from kverify.enumerate.orderly import Spec, leaves
from kverify.enumerate.execution import run
from kverify.enumerate.work import make_spec, plan, run_chunk


def bench_enumeration() -> None:
    print("1. enumeration only (one core)")
    for lat, s, n, m in [(SQUARE, 5, 4, 2), (SQUARE, 6, 3, 2), (TRIANGULAR, 5, 4, 2)]:
        for mode in ("box", "grid", "congruence"):
            t, c = time.perf_counter(), time.process_time()
            count = sum(1 for _ in leaves(Spec(lat, s, n, m, mode)))
            dt, dc = time.perf_counter() - t, time.process_time() - c
            print(f"   {lat.name:10s} {s}x{s} n={n} m={m} {mode:10s} {count:8d} classes "
                  f"{dt:7.2f} s wall {dc:7.2f} s CPU {count / dc:9.0f} classes per CPU second")


def bench_classify(sample: int) -> None:
    print(f"2. classification per core, rational grids, n + m <= 8 (sample of {sample} classes "
          f"spread over the enumeration)")
    for s, n, m, k in [(5, 4, 2, 2), (4, 5, 3, 2), (4, 6, 2, 3), (5, 3, 1, 3), (4, 4, 4, 1),
                       (4, 2, 6, 1)]:
        sp = Spec(SQUARE, s, n, m)
        xs = list(itertools.islice(leaves(sp), 0, None, 37))[:sample]
        cfgs = [to_configuration(x, sp, k) for x in xs]
        t = time.process_time()
        for c in cfgs:
            classify_all(c)
        dt = time.process_time() - t
        spec = make_spec("square", s, n, m, k)
        chunk = plan(spec, 64)["chunks"][7]
        res = run_chunk(spec, 7, chunk)
        print(f"   {s}x{s} n={n} m={m} k={k}: classify_all {len(cfgs) / dt:7.0f} configs per "
              f"CPU second; whole worker {len(res['records']) / res['cpu_seconds']:7.0f} classes "
              f"per CPU second ({len(res['records'])} classes in one chunk)")


def bench_full(jobs_list: list[int]) -> None:
    print("3. all classes of n=4, m=2, k=2 on the 5x5 grid")
    for jobs in jobs_list:
        out = tempfile.mkdtemp(prefix="kv-bench-")
        t = time.perf_counter()
        s = run(make_spec("square", 5, 4, 2, 2), out, jobs=jobs, progress=False)
        dt = time.perf_counter() - t
        tm = s["timing"]
        print(f"   --jobs {jobs}: {s['classes']} classes in {dt:.1f} s wall "
              f"({tm['classes_per_second_per_worker']} classes/s per worker, "
              f"{tm['classes_per_cpu_second']} per worker CPU second, "
              f"disagreements {s['disagreements']})")


def bench_dask(s: int, n: int, m: int, k: int) -> None:
    from dask.distributed import LocalCluster

    print(f"4. Dask LocalCluster, {s}x{s} n={n} m={m} k={k}, all classes classified")
    base = None
    for workers in (1, 2):
        with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                          dashboard_address=None) as cluster:
            out = tempfile.mkdtemp(prefix="kv-bench-dask-")
            t = time.perf_counter()
            res = run(make_spec("square", s, n, m, k), out, dask=cluster.scheduler_address,
                      progress=False)
            dt = time.perf_counter() - t
        base = base or dt
        print(f"   {workers} worker(s): {res['classes']} classes in {dt:.1f} s, "
              f"{res['timing']['classes_per_second_per_worker']} classes/s per worker, "
              f"speedup {base / dt:.2f}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--full", action="store_true", help="run figure 3 (several minutes)")
    ap.add_argument("--sample", type=int, default=150)
    args = ap.parse_args()
    bench_enumeration()
    bench_classify(args.sample)
    if args.full:
        bench_full([1, 2])
    bench_dask(4, 3, 2, 2)


if __name__ == "__main__":
    main()
