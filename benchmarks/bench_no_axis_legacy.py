"""AlgorithmNoAxis's new path against ``KVERIFY_LEGACY=no-axis`` (issue 13): the same instance and
budget explored by ``check_no_axis``, each run in a fresh process (no memo of one path helps the
other), old and new interleaved ``--repeat`` times; reports CPU seconds (minima) and checks that
outcome, states, depth, statuses and counterexamples are identical.

Run ``python benchmarks/bench_no_axis_legacy.py [--keys k1,k2] [--schedulers fsync]
[--delta 1/10] [--max-states N] [--timeout S] [--repeat R] [--reading NAME=VALUE]
[--out FILE]``. Timings are reporting only (floats); a difference in results exits with status 1
(incomplete runs, which the wall timeout may cut at different points, are compared only when both
reached the same state count; decided runs always).
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys

from kverify.fileformat import write_json_atomic

_CHILD = r"""
import json, sys, time
from kverify.check.instances import NO_AXIS
from kverify.check.no_axis_properties import check_no_axis
from kverify.numbers import parse_number
from kverify.readings import Readings
a = json.loads(sys.argv[1])
c = time.process_time()
r = check_no_axis(NO_AXIS[a["key"]], a["sched"], delta=parse_number(a["delta"]),
                  max_states=a["max_states"], timeout=a["timeout"],
                  readings=Readings.parse(a["readings"]))
cpu = time.process_time() - c
print(json.dumps({"outcome": r.outcome.name, "states": r.states, "max_depth": r.max_depth,
                  "frontier": r.frontier, "statuses": dict(r.statuses),
                  "counterexamples": sorted(x.property for x in r.counterexamples),
                  "cpu": cpu, "wall": r.seconds}))
"""


def run(args: dict, legacy: bool) -> dict:
    env = dict(os.environ)
    if legacy:
        env["KVERIFY_LEGACY"] = "no-axis"
    else:
        env.pop("KVERIFY_LEGACY", None)
    out = subprocess.run([sys.executable, "-c", _CHILD, json.dumps(args)], env=env,
                         capture_output=True, text=True, check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--keys", default="na-sb-p1-k1")
    ap.add_argument("--schedulers", default="fsync")
    ap.add_argument("--delta", default="1/10")
    ap.add_argument("--max-states", type=int, default=120)
    ap.add_argument("--timeout", type=float, default=600.0)
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--reading", action="append", default=[])
    ap.add_argument("--out", default="benchmarks/results/no_axis_legacy.json")
    a = ap.parse_args(argv)
    rows, bad = [], 0
    for key in a.keys.split(","):
        for sched in a.schedulers.split(","):
            args = {"key": key, "sched": sched, "delta": a.delta, "max_states": a.max_states,
                    "timeout": a.timeout, "readings": a.reading}
            cpu: dict[str, list[float]] = {"old": [], "new": []}
            res: dict[str, dict] = {}
            for _ in range(a.repeat):
                for name in ("old", "new"):
                    r = run(args, legacy=name == "old")
                    cpu[name].append(r.pop("cpu"))
                    r.pop("wall")
                    res[name] = r
            same = res["old"] == res["new"]
            # a run cut by the wall timeout may stop at another state count: compare those
            # only at equal counts; decided runs (verified, counterexample) always
            decided = all(res[n]["outcome"] != "incomplete" for n in res)
            bad += not same and (decided or res["old"]["states"] == res["new"]["states"])
            row = {**args, "same_results": same, "old": res["old"], "new": res["new"],
                   "old_cpu_s_min": round(min(cpu["old"]), 2),
                   "new_cpu_s_min": round(min(cpu["new"]), 2),
                   "ratio": round(min(cpu["old"]) / max(min(cpu["new"]), 1e-9), 2)}
            rows.append(row)
            print(f"{key:18} {sched:6} delta={a.delta} old {row['old_cpu_s_min']:8}s new "
                  f"{row['new_cpu_s_min']:8}s  x{row['ratio']}  states "
                  f"{res['old']['states']}/{res['new']['states']}  "
                  f"{res['new']['outcome']}  same={same}", flush=True)
            write_json_atomic(a.out, {"runs": rows})
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
