"""Issue 17: scaling of ``kverify enumerate`` over processes and a Dask cluster.

    python benchmarks/bench_enumerate_scaling.py [--repeat 3] [--grid 4 --robots 2 --fixed 2 --k 1]
        [--chunks 256 --chunks 16] [--no-dask]

Runs ``kverify.enumerate.execution.run`` (what ``kverify enumerate`` calls) on the instance with
``--jobs 1``, ``--jobs 2`` and a Dask ``LocalCluster`` of 2 single-threaded worker processes,
each for every ``--chunks`` value (the plan's target number of chunks), interleaved ``--repeat``
times, each in a fresh output folder. Prints per run: wall seconds, CPU seconds of the whole work
(the parent's own CPU plus the workers', from ``resource.getrusage`` of the children for the
pool and the workers' own ``cpu_seconds`` for Dask, whose workers outlive the run), classes per
CPU second and per wall second, and the sha256 of ``classes.jsonl`` (must be the same in every
run). Then the minimum wall time of each setting and the speedup over ``--jobs 1``. Floats are
for reporting only. The figures mean something only on an idle machine (two cores): ``uptime``
is printed before and after.
"""

from __future__ import annotations

import argparse
import hashlib
import os
import resource
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, HERE)

from kverify.enumerate.execution import run  # noqa: E402
from kverify.enumerate.work import make_spec  # noqa: E402


def _cpu() -> float:
    me = resource.getrusage(resource.RUSAGE_SELF)
    ch = resource.getrusage(resource.RUSAGE_CHILDREN)
    return me.ru_utime + me.ru_stime + ch.ru_utime + ch.ru_stime


def _digest(out: str) -> str:
    with open(os.path.join(out, "classes.jsonl"), "rb") as fh:
        return hashlib.sha256(fh.read()).hexdigest()[:16]


def one(spec: dict, setting: str, chunks: int, address: str | None) -> dict:
    out = tempfile.mkdtemp(prefix="kv-enum-bench-")
    c, w = _cpu(), time.perf_counter()
    if setting == "dask":
        s = run(spec, out, dask=address, progress=False, target_chunks=chunks)
    else:
        s = run(spec, out, jobs=int(setting[-1]), progress=False, target_chunks=chunks)
    wall = time.perf_counter() - w
    cpu = _cpu() - c
    if setting == "dask":  # workers are other processes: add their CPU (the parent's is in cpu)
        cpu += s["timing"]["cpu_seconds"]
    return {"setting": setting, "chunks": chunks, "wall": wall, "cpu": cpu,
            "classes": s["classes"], "digest": _digest(out),
            "worker_cpu": s["timing"]["cpu_seconds"]}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--grid", type=int, default=4)
    ap.add_argument("--robots", type=int, default=2)
    ap.add_argument("--fixed", type=int, default=2)
    ap.add_argument("--k", type=int, default=1)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--chunks", type=int, action="append")
    ap.add_argument("--no-dask", action="store_true")
    a = ap.parse_args()
    chunks = a.chunks or [256]
    spec = make_spec("square", a.grid, a.robots, a.fixed, a.k)
    print("uptime:", subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip())
    cluster = client = None
    settings = ["jobs1", "jobs2"]
    if not a.no_dask:
        from dask.distributed import Client, LocalCluster

        cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        client = Client(cluster)
        settings.append("dask")
    rows = []
    try:
        for _ in range(a.repeat):
            for ch in chunks:
                for st in settings:
                    r = one(spec, st, ch, cluster.scheduler_address if cluster else None)
                    rows.append(r)
                    print(f"{st:6s} chunks={ch:4d} wall={r['wall']:6.2f}s cpu={r['cpu']:6.2f}s "
                          f"(workers {r['worker_cpu']:5.2f}s) "
                          f"{r['classes'] / r['cpu']:7.0f} classes/cpu-s "
                          f"{r['classes'] / r['wall']:7.0f} classes/s {r['digest']}", flush=True)
    finally:
        if client is not None:
            client.close()
            cluster.close()
    print("uptime:", subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip())
    digests = {r["digest"] for r in rows}
    print("classes.jsonl identical in every run:", len(digests) == 1)
    for ch in chunks:
        base = min(r["wall"] for r in rows if r["setting"] == "jobs1" and r["chunks"] == ch)
        for st in settings:
            sel = [r for r in rows if r["setting"] == st and r["chunks"] == ch]
            w = min(r["wall"] for r in sel)
            c = min(r["cpu"] for r in sel)
            print(f"min {st:6s} chunks={ch:4d}: wall {w:6.2f}s cpu {c:6.2f}s "
                  f"{sel[0]['classes'] / c:7.0f} classes/cpu-s, speedup over jobs1 {base / w:5.2f}x")


if __name__ == "__main__":
    main()
