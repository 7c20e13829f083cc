"""Issue 17, ninth pass: the ASYNC progress measure's memoized cycle-end verdicts, old vs new.

    python benchmarks/bench_check_cycle_memo.py --repeat 2                 # every target
    python benchmarks/bench_check_cycle_memo.py --only i2-all --repeat 2   # i2-k1 decided

Old is this tree with ``KVERIFY_LEGACY=check9`` (the path before the pass), new is this tree;
each measurement runs in a fresh subprocess, old and new interleaved ``--repeat`` times. Each
prints the CPU seconds of the check (``time.process_time``: user + system CPU of the process,
start-up excluded; the machine is shared, so CPU seconds, not wall seconds, are the measure,
and contention inflates them too: read the minima of interleaved runs), the wall seconds, the
peak resident memory, and the work, which does not depend on the load: states (reduced and
unreduced), transitions, algorithm calls (``System.plan`` behind the plan memo) and the
cycle-end verdicts computed (``kverify.check.progress._cycle_verdict``: final test, plan,
measure and comparison). The digests (outcome, statuses, state counts, transitions) of old and
new must be equal; the script says so.

Targets: ``i2-all`` (i2-k1 ASYNC, the reduced run to the end, which decides every property),
``i4`` (i4-k1 ASYNC, reduced and unreduced runs as ``kverify check`` does), ``i2`` (i2-k1 to
``--i2-states`` states), ``n4`` (n4-m2-k2 ASYNC to ``--n4-states`` states).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

_SNIPPET = r'''
import json, resource, sys, time
import kverify.check.progress as P
from kverify.engine.semantics import System
from kverify.check.decide import check_instance
from kverify.check.instances import REFERENCE, SCALE
count = {"algorithm": 0, "verdicts": 0}
_plan, _verdict = System.plan, P._cycle_verdict
def plan(self, *a):
    count["algorithm"] += 1
    return _plan(self, *a)
def verdict(*a):
    count["verdicts"] += 1
    return _verdict(*a)
System.plan, P._cycle_verdict = plan, verdict
target, n = sys.argv[1], int(sys.argv[2])
cfg = {"i2-all": REFERENCE["i2-k1"], "i2": REFERENCE["i2-k1"], "i4": REFERENCE["i4-k1"],
       "n4": SCALE["n4-m2-k2"]}[target]
kw = {"i2-all": dict(compare=False), "i4": {}, "i2": dict(max_states=n, compare=False),
      "n4": dict(max_states=n, compare=False)}[target]
w, c = time.perf_counter(), time.process_time()
r = check_instance(cfg, "one-axis", "async", timeout=3000, **kw)
cpu, wall = time.process_time() - c, time.perf_counter() - w
gen = sum(x.generated for x in r.runs.values())
digest = (f"{r.outcome}/{r.states}/{r.states_without_reduction}/{gen}/"
          + ",".join(f"{k}={v}" for k, v in sorted(r.statuses.items())))
print(json.dumps(dict(cpu=round(cpu, 2), wall=round(wall, 2), digest=digest,
                      peak_mb=round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, 1),
                      states=r.states, unreduced=r.states_without_reduction, transitions=gen,
                      **count)))
'''


def _run(legacy: bool, target: str, n: int) -> dict:
    env = dict(os.environ, PYTHONPATH=HERE)
    env.pop("KVERIFY_LEGACY", None)
    if legacy:
        env["KVERIFY_LEGACY"] = "check9"
    out = subprocess.run([sys.executable, "-c", _SNIPPET, target, str(n)], cwd=HERE, env=env,
                         capture_output=True, text=True, timeout=3600)
    if out.returncode != 0:
        raise SystemExit(f"{target} failed: {out.stderr.strip()[-400:]}")
    return json.loads(out.stdout.strip().splitlines()[-1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", action="append", choices=["i2-all", "i4", "i2", "n4"])
    ap.add_argument("--repeat", type=int, default=2)
    ap.add_argument("--i2-states", type=int, default=30000)
    ap.add_argument("--n4-states", type=int, default=8000)
    a = ap.parse_args()
    for target in a.only or ["i4", "i2", "n4", "i2-all"]:
        n = a.i2_states if target == "i2" else a.n4_states if target == "n4" else 0
        rows: dict[str, list[dict]] = {"old": [], "new": []}
        print(f"== {target} (old: KVERIFY_LEGACY=check9)", flush=True)
        for k in range(a.repeat):
            for side in ("old", "new") if k % 2 == 0 else ("new", "old"):
                r = _run(side == "old", target, n)
                rows[side].append(r)
                print(f"  {side} #{k + 1}: {json.dumps(r)}", flush=True)
        same = {r["digest"] for r in rows["old"]} == {r["digest"] for r in rows["new"]}
        mins = {s: min(r["cpu"] for r in rows[s]) for s in rows}
        meds = {s: statistics.median(r["cpu"] for r in rows[s]) for s in rows}
        print(f"  digests equal: {same}; CPU s min old {mins['old']:.2f} new {mins['new']:.2f} "
              f"(ratio {mins['old'] / mins['new']:.2f}x); median old {meds['old']:.2f} new "
              f"{meds['new']:.2f}; algorithm calls old {rows['old'][0]['algorithm']} new "
              f"{rows['new'][0]['algorithm']}; cycle-end verdicts computed old "
              f"{rows['old'][0]['verdicts']} new {rows['new'][0]['verdicts']}", flush=True)


if __name__ == "__main__":
    main()
