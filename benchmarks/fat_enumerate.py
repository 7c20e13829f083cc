"""Exhaustive model checking of AlgorithmFatRobot over a small grid (Chapter 6), incrementally.

The same instances and the same per-instance check as ``kverify check --enumerate --grid S
--robots N --fixed M --k K --spacing D --model fat-one-axis --algorithm fat-robot`` (every
congruence class of the S x S patch and every placement of the agreed y-axis, coordinates times
D), but one JSON line per instance is appended to OUT as soon as it is decided, a state budget
replaces the wall-clock timeout (the machine is shared: counts, not seconds, bound the work),
and instances outside Chapter 6's model (kverify.models.fat.preconditions fail: fixed points
closer than 2(rho + 1), overlapping disks) are counted and skipped.

Run ``python benchmarks/fat_enumerate.py OUT [S N M K D SCHEDULER MAX_STATES] [--as-placed]``
(``--as-placed``: only the enumerated placement of each class, y-axis vertical in the grid, so
coordinates stay rational); a rerun skips the instances already in OUT. ``--summary OUT`` prints
the counts.
"""

from __future__ import annotations

import json
import os
import sys
from collections import Counter


def run(out: str, s: int = 3, n: int = 2, m: int = 2, k: int = 1, d: int = 2,
        sched: str = "fsync", max_states: int = 5000, orient: bool = True) -> None:
    from kverify.check.batch import check_one
    from kverify.enumerate.instances import enumerated_instances
    from kverify.fileformat import to_dict
    from kverify.models.fat import preconditions
    from kverify.numbers import Q

    done = set()
    if os.path.exists(out):
        with open(out, encoding="utf-8") as fh:
            done = {json.loads(line)["name"] for line in fh if line.strip()}
    folder = os.path.splitext(out)[0] + "-counterexamples"
    kw = {"algorithm": "fat-robot", "scheduler": sched, "model": "fat-one-axis",
          "delta": Q(1), "max_states": max_states, "out": folder,
          "found_by": (f"kverify check --enumerate --grid {s} --robots {n} --fixed {m} --k {k} "
                       f"--spacing {d} --model fat-one-axis --algorithm fat-robot --scheduler "
                       f"{sched} --delta 1 --max-states {max_states}")}
    for name, c in enumerated_instances("square", s, n, m, k, orient=orient, spacing=d):
        if name in done:
            continue
        failed = preconditions(c)
        if failed:
            rec = {"name": name, "outcome": "outside-model", "why": failed[0]}
        else:
            r = check_one((name, to_dict(c), kw))
            rec = {"name": name, "outcome": r["outcome"], "thesis": r["thesis"]["verdict"],
                   "states": r["states"], "counterexample": r.get("counterexample"),
                   "violation": (r.get("violation") or {}).get("property"),
                   "reason": r.get("reason", "")[:300]}
        with open(out, "a", encoding="utf-8") as fh:
            fh.write(json.dumps(rec) + "\n")


def summary(out: str) -> dict:
    with open(out, encoding="utf-8") as fh:
        recs = [json.loads(line) for line in fh if line.strip()]
    table = Counter(f"{r.get('thesis', '-')}/{r['outcome']}" for r in recs)
    viol = Counter(f"{r.get('thesis')}/{r['violation']}" for r in recs if r.get("violation"))
    return {"instances": len(recs), "outcomes": dict(table), "violations": dict(viol),
            "states": sum(r.get("states", 0) for r in recs)}


if __name__ == "__main__":
    if sys.argv[1] == "--summary":
        print(json.dumps(summary(sys.argv[2]), indent=1))
    else:
        a = [x for x in sys.argv[2:] if x != "--as-placed"]
        args = [int(x) for x in a[:5]] + ([a[5]] if len(a) > 5 else []) + \
            ([int(a[6])] if len(a) > 6 else [])
        run(sys.argv[1], *args, orient="--as-placed" not in sys.argv)  # type: ignore[misc]
