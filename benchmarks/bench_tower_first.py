"""The order of the exact sign's zero tests (lead, 18 December): the tower's normal form right
after the polynomial memo (new) against the expansion by quotients in the atoms and Calcium
first (old, ``KVERIFY_LEGACY=tower-first``), on workloads of every chapter, in the same run.

Each workload runs in a fresh child process (so that no memo of one path serves the other),
interleaved old, new, old, new, ...; the child's CPU seconds (``resource.getrusage`` of the
children, import included) and what it decided are printed side by side. The outcome and the
state count of both paths must agree (each run is bounded by states, never by time, except the
grid class, whose budget is a number of states too). Floats are for reporting only.

Run ``python benchmarks/bench_tower_first.py [--rounds R] [--only a,b] [--out FILE]``.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys

WORKLOADS: dict[str, str] = {
    # Lemma 3.5.3's SSYNC grid class that stopped at its CPU budget (a y-axis along (1, 1))
    "grid3-c6.1-ssync-400": """
from kverify.proofs.chapter3 import OneAxisGrid, grid_classes_3
from kverify.check.batch import check_one
from kverify.fileformat import to_dict
c = dict(grid_classes_3(OneAxisGrid("ssync"))[0])["square3-n2m2k1-c6.1-axis(1,1)-scaled|d|^2=2"]
kw = {"algorithm": "one-axis", "scheduler": "ssync", "timeout": 10**6, "clock": "cpu",
      "max_states": 400, "progress_measure": False, "readings": None}
r = check_one(("c6.1", to_dict(c), kw))
out = {"outcome": r["outcome"], "states": r["states"]}
""",
    "i4-k1-async": """
from kverify.check.decide import check_instance
from kverify.check.instances import REFERENCE
r = check_instance(REFERENCE["i4-k1"], "one-axis", "async")
out = {"outcome": r.outcome, "states": r.states}
""",
    "i2-k1-async-5000": """
from kverify.check.decide import check_instance
from kverify.check.instances import REFERENCE
r = check_instance(REFERENCE["i2-k1"], "one-axis", "async", max_states=5000, compare=False)
out = {"outcome": r.outcome, "states": r.states}
""",
    "fig3.18A-simulate-300": """
from kverify.cli import main
import contextlib, io
buf = io.StringIO()
with contextlib.redirect_stdout(buf):
    rc = main(["simulate", "examples/thesis/fig3.18A.json", "--scheduler", "async", "--seed", "1",
               "--max-events", "300", "--json"])
d = json.loads(buf.getvalue())
out = {"rc": rc, "events": d.get("events"), "outcome": d.get("outcome")}
""",
    "o2-fixed-outside-fsync-300": """
from kverify.check.decide import check_instance
from kverify.check.instances import CHAPTER5, CHAPTER5_MODEL
model, alg = CHAPTER5_MODEL["o2-fixed-outside"]
r = check_instance(CHAPTER5["o2-fixed-outside"], alg, "fsync", model=model, frames="identity",
                   max_states=300, timeout=10**6, compare=False, progress_measure=False)
out = {"outcome": r.outcome, "states": r.states}
""",
    "o1-fasym-outside-ssync-200": """
from kverify.check.decide import check_instance
from kverify.check.instances import CHAPTER5, CHAPTER5_MODEL
model, alg = CHAPTER5_MODEL["o1-fasym-outside"]
r = check_instance(CHAPTER5["o1-fasym-outside"], alg, "ssync", model=model, frames="identity",
                   max_states=200, timeout=10**6, compare=False, progress_measure=False)
out = {"outcome": r.outcome, "states": r.states}
""",
    "na-fmult-p11-ssync-300": """
from kverify.check.instances import NO_AXIS
from kverify.check.no_axis_properties import check_no_axis
from kverify.numbers import parse_number
r = check_no_axis(NO_AXIS["na-fmult-p11-k1"], "ssync", max_states=300, timeout=10**6,
                  delta=parse_number("1/10"))
out = {"outcome": r.outcome.name, "states": r.states}
""",
}

_CHILD = """
import json, sys
{body}
print(json.dumps(out, default=str))
"""


def run(name: str, old: bool, root: str) -> dict:
    env = dict(os.environ)
    names = [s for s in env.get("KVERIFY_LEGACY", "").split(",") if s and s != "tower-first"]
    if old:
        names.append("tower-first")
    env["KVERIFY_LEGACY"] = ",".join(names)
    env["PYTHONPATH"] = root + os.pathsep + env.get("PYTHONPATH", "")
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    p = subprocess.run([sys.executable, "-c", _CHILD.format(body=WORKLOADS[name])], cwd=root,
                       env=env, capture_output=True, text=True, check=False)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    lines = p.stdout.strip().splitlines()
    try:
        result = json.loads(lines[-1]) if p.returncode == 0 and lines else {"error": p.stderr[-300:]}
    except json.JSONDecodeError:
        result = {"error": lines[-1][:300]}
    return {"workload": name, "path": "old" if old else "new", "cpu_s": round(cpu, 2),
            "result": result}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=2)
    ap.add_argument("--only", default="", help="comma-separated workload names")
    ap.add_argument("--out", default=None, help="write the rows as JSON here (atomically)")
    a = ap.parse_args(argv)
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    names = [n for n in a.only.split(",") if n] or list(WORKLOADS)
    rows = []
    for name in names:
        for _ in range(a.rounds):
            for old in (True, False):
                row = run(name, old, root)
                rows.append(row)
                print(json.dumps(row), flush=True)
    print(f"{'workload':32} {'old CPU s min (median)':>24} {'new CPU s min (median)':>24} "
          f"{'ratio of minima':>16}  same result")
    for name in names:
        o = [r for r in rows if r["workload"] == name and r["path"] == "old"]
        n = [r for r in rows if r["workload"] == name and r["path"] == "new"]
        oc, nc = [r["cpu_s"] for r in o], [r["cpu_s"] for r in n]
        same = all(r["result"] == o[0]["result"] for r in o + n)
        print(f"{name:32} {min(oc):>10.2f} ({statistics.median(oc):.2f}) "
              f"{min(nc):>14.2f} ({statistics.median(nc):.2f}) {min(oc) / min(nc):>15.2f}x  "
              f"{same}")
    if a.out:
        from kverify.fileformat import write_json_atomic
        write_json_atomic(a.out, rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
