"""Model checking AlgorithmNoAxis (Chapter 4) on the instances of ``NO_AXIS``: per instance and
scheduler, the outcome, the property statuses, states, states per CPU second.

Run ``python benchmarks/bench_no_axis.py [--out FILE] [--max-states N] [--timeout S]
[--schedulers fsync,ssync,async] [--keys k1,k2] [--reading NAME=VALUE ...] [--delta Q]
[--old] [--append] [--depth D]``. ``--old`` selects the checker's old path (``check_no_axis(fast=False)``);
``--append`` adds the rows to those already in ``--out``. Every run is
bounded (``--max-states``, ``--timeout`` per run); an exhausted budget is reported as
``incomplete``, never as verified. The negative control ``na-thm431-k1`` is also run under the
mirror-symmetric adversary of Theorem 4.3.1. Results go to ``--out`` (JSON, atomic) and one
line per run to stdout (floats for reporting only).
"""

from __future__ import annotations

import argparse
import time

from kverify.check.instances import NO_AXIS
from kverify.check.no_axis_properties import check_no_axis
from kverify.fileformat import write_json_atomic
from kverify.numbers import parse_number
from kverify.readings import Readings


def run(key: str, sched: str, max_states: int, timeout: float, readings: Readings,
        symmetric: bool = False, delta: str = "1/10", fast: bool = True,
        depth: int | None = None) -> dict:
    w, c = time.perf_counter(), time.process_time()
    r = check_no_axis(NO_AXIS[key], sched, max_states=max_states, timeout=timeout,
                      readings=readings, symmetric_adversary=symmetric,
                      delta=parse_number(delta), fast=fast, depth=depth)
    wall, cpu = time.perf_counter() - w, time.process_time() - c
    cex = r.counterexamples[0] if r.counterexamples else None
    out = {"instance": key, "scheduler": "ssync" if symmetric else sched,
           "adversary": "mirror-symmetric" if symmetric else "all",
           "readings": readings.to_dict(), "outcome": r.outcome.name,
           "reason": getattr(r.outcome, "reason", ""), "states": r.states,
           "max_depth": r.max_depth, "statuses": dict(r.statuses),
           "wall_s": round(wall, 2), "cpu_s": round(cpu, 2),
           "states_per_cpu_s": round(r.states / cpu, 2) if cpu > 0 else None,
           "max_states": max_states, "timeout": timeout, "delta": delta,
           "path": "fast" if fast else "old", "depth_bound": depth,
           "bound": getattr(r.outcome, "bound", None)}
    if cex is not None:
        out["counterexample"] = {"property": cex.property, "reason": cex.reason,
                                 "length": cex.length}
    return out


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="benchmarks/results/no_axis_check.json")
    ap.add_argument("--max-states", type=int, default=3000)
    ap.add_argument("--timeout", type=float, default=300.0)
    ap.add_argument("--schedulers", default="fsync,ssync")
    ap.add_argument("--keys", default=",".join(NO_AXIS))
    ap.add_argument("--reading", action="append", default=[])
    ap.add_argument("--delta", default="1/10")
    ap.add_argument("--old", action="store_true")
    ap.add_argument("--depth", type=int, default=None)
    ap.add_argument("--append", action="store_true")
    a = ap.parse_args(argv)
    rd = Readings.parse(a.reading)
    rows = []
    if a.append:
        import json
        import os

        if os.path.exists(a.out):
            with open(a.out) as fh:
                rows = json.load(fh)["runs"]
    for key in a.keys.split(","):
        scheds = ["mirror"] if key == "na-thm431-k1" else a.schedulers.split(",")
        for sched in scheds:
            r = run(key, "ssync" if sched == "mirror" else sched, a.max_states, a.timeout, rd,
                    symmetric=sched == "mirror", delta=a.delta, fast=not a.old,
                    depth=a.depth)
            rows.append(r)
            print(f"{r['instance']:18} {r['scheduler']:6} {r['outcome']:15} "
                  f"states={r['states']:6} cpu={r['cpu_s']:8}s  {r['states_per_cpu_s']} st/s  "
                  f"{r.get('counterexample', {}).get('property', '')}", flush=True)
            write_json_atomic(a.out, {"runs": rows})

if __name__ == "__main__":
    main()
