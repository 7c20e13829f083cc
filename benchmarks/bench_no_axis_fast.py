"""The Chapter 4 checker's fast path against its old path (issue 13): the same instance, the same
budget, ``check_no_axis(..., fast=True)`` (the solvability prefilter
:func:`kverify.check.no_axis_properties.not_unsolvable_431`, uncompacted frame-invariance
destinations) and ``fast=False``, interleaved ``--repeat`` times; reports CPU seconds (minima)
and checks that outcome, states, depth, statuses and counterexamples are identical.

Run ``python benchmarks/bench_no_axis_fast.py [--keys k1,k2] [--schedulers fsync]
[--delta 1] [--max-states N] [--timeout S] [--repeat R] [--out FILE]``. Timings are
reporting only (floats); a difference in results exits with status 1.
"""

from __future__ import annotations

import argparse
import sys
import time

from kverify.check.instances import NO_AXIS
from kverify.check.no_axis_properties import check_no_axis
from kverify.fileformat import write_json_atomic
from kverify.numbers import parse_number


def summary(r) -> dict:
    return {"outcome": r.outcome.name, "reason": getattr(r.outcome, "reason", ""),
            "states": r.states, "max_depth": r.max_depth, "statuses": dict(r.statuses),
            "counterexamples": sorted(c.property for c in r.counterexamples)}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--keys", default="na-fmult-p11-k1,na-fchir-p8-k1,na-p9-centre-k1")
    ap.add_argument("--schedulers", default="fsync")
    ap.add_argument("--delta", default="1")
    ap.add_argument("--max-states", type=int, default=400)
    ap.add_argument("--timeout", type=float, default=600.0)
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--out", default="benchmarks/results/no_axis_fast.json")
    a = ap.parse_args(argv)
    delta = parse_number(a.delta)
    rows, bad = [], 0
    for key in a.keys.split(","):
        for sched in a.schedulers.split(","):
            cpu: dict[str, list[float]] = {"old": [], "new": []}
            res: dict[str, dict] = {}
            for _ in range(a.repeat):
                for name, fast in (("old", False), ("new", True)):
                    c = time.process_time()
                    r = check_no_axis(NO_AXIS[key], sched, delta=delta, max_states=a.max_states,
                                      timeout=a.timeout, fast=fast)
                    cpu[name].append(time.process_time() - c)
                    res[name] = summary(r)
            same = res["old"] == res["new"]
            bad += not same
            row = {"instance": key, "scheduler": sched, "delta": a.delta,
                   "max_states": a.max_states, "timeout": a.timeout, "same_results": same,
                   "old": res["old"], "new": res["new"],
                   "old_cpu_s_min": round(min(cpu["old"]), 2),
                   "new_cpu_s_min": round(min(cpu["new"]), 2),
                   "ratio": round(min(cpu["old"]) / max(min(cpu["new"]), 1e-9), 2)}
            rows.append(row)
            print(f"{key:18} {sched:6} old {row['old_cpu_s_min']:8}s new "
                  f"{row['new_cpu_s_min']:8}s  x{row['ratio']}  states "
                  f"{res['old']['states']}/{res['new']['states']}  "
                  f"{res['new']['outcome']}  same={same}", flush=True)
            write_json_atomic(a.out, {"runs": rows})
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
