"""Issue 17 before/after: the three targets, old and new code measured in one run.

    python benchmarks/bench_perf.py                        # old = this tree, KVERIFY_LEGACY=all
    python benchmarks/bench_perf.py --base /tmp/perf-base  # old = another checkout (e.g.
        # ``git worktree add /tmp/perf-base d33f99f``, the commit before issue 17)
    python benchmarks/bench_perf.py --only enumerate --repeat 5
    python benchmarks/bench_perf.py --only enumerate --legacy keyed   # old = the first pass
    python benchmarks/bench_perf.py --only check --legacy check3      # old = the checker before
        # its third pass (issue 17), in this tree; or --base/--new with two ``git archive`` copies
    python benchmarks/bench_perf.py --only check-i2-all --legacy check4   # old = the checker
        # before its fourth pass (memory: dict successor rows, unshared plans, tuple keys)
    python benchmarks/bench_perf.py --only check --only check-n4 --legacy check5  # the fifth
        # pass (lazy progress plans, memoized segment tests)
    python benchmarks/bench_perf.py --only check --only check-i2-all --only check-n4 \
        --legacy check6 --repeat 3  # the sixth pass (identity memos, Look records, frames)
    python benchmarks/bench_perf.py --only check-i2-all --only check-i2 --i2-states 30000 \
        --only check --only check-n4 --legacy check8 --repeat 3  # the eighth pass (the fused
        # ASYNC Move; docs/modelcheck.md, "eighth pass")

Each measurement runs in a fresh subprocess (``cd`` into the tree, ``PYTHONPATH`` = the tree),
old and new interleaved ``--repeat`` times; it prints the CPU seconds of the work
(``getrusage`` user + system time around it, start-up excluded), the wall seconds, the peak
resident memory
and a digest of the result, and then the minimum and median CPU seconds of each side and their
ratio. The digests of old and new must be equal (the same classes, the same trace, the same
outcome and state counts); the script says so. On a shared machine CPU time is inflated by
contention (we saw 2x between two identical runs at load 9 on 2 cores): read the minimum of
several interleaved repetitions, and never a single figure.

Targets:

``enumerate``
    ``kverify enumerate --grid 4 --robots 2 --fixed 2 --k 1`` (all models, every y-axis
    placement): every chunk of the run's plan through ``run_chunk``; digest of the records.
``simulate``
    ``simulate examples/thesis/fig3.18A.json --scheduler async --seed 1 --max-events 300``;
    digest of the trace; also the cost of the first and last 75 events.
``check``
    i4-k1 ASYNC, reduced and unreduced runs as ``kverify check`` does; outcome and state counts.
``check-i2-all``
    i2-k1 ASYNC decided (the reduced run, which decides every property, as
    ``benchmarks/scale_check.py`` runs it): outcome, statuses, states, CPU s, peak memory.
``check-n4``
    n = 4, m = 2, k = 2 ASYNC (``kverify.check.instances.SCALE["n4-m2-k2"]``, the reduced run)
    with a state budget (``--n4-states``, default 8,000): states per CPU second and peak
    memory (issue 17, fifth pass: ``--legacy check5``).
``check-i2``
    i2-k1 ASYNC (``counterexamples/trace/check-input-i2-k1.config.json``) with a state budget
    (``--i2-states``, default 20,000 per run): states per CPU second and peak memory.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

_PRELUDE = r'''
import hashlib, json, resource, sys, time
def _peak():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
def _cpu():
    u = resource.getrusage(resource.RUSAGE_SELF)
    return u.ru_utime + u.ru_stime
time.process_time = _cpu  # the snippets' CPU seconds: getrusage (user + system)
def _out(cpu, wall, digest, **extra):
    print(json.dumps(dict(cpu=cpu, wall=wall, digest=digest, peak_mb=_peak(), **extra)))
'''

SNIPPETS = {
    "enumerate": r'''
from kverify.enumerate.work import make_spec, plan, run_chunk
spec = make_spec("square", 4, 2, 2, 1)
pl = plan(spec)
w, c = time.perf_counter(), time.process_time()
recs = [r for i, ch in enumerate(pl["chunks"]) for r in run_chunk(spec, i, ch)["records"]]
cpu, wall = time.process_time() - c, time.perf_counter() - w
text = json.dumps(recs, sort_keys=True)
_out(cpu, wall, hashlib.sha256(text.encode()).hexdigest()[:16], classes=len(recs),
     per_cpu_second=round(len(recs) / cpu, 1))
''',
    "simulate": r'''
from kverify.cli._common import load_config
from kverify.engine import simulate
c = load_config("examples/thesis/fig3.18A.json")
w, t = time.perf_counter(), time.process_time()
r = simulate(c, "one-axis", scheduler="async", seed=1, max_events=300, measure=True)
cpu, wall = time.process_time() - t, time.perf_counter() - w
# the digest covers what the run decided (configuration, events, result); the header's metadata
# (model key, goal, readings, the example's notes) changed format after d33f99f
cfg = r.trace["config"]
text = json.dumps({"robots": cfg.get("robots"), "fixed": cfg.get("fixed"), "k": cfg.get("k"),
                   "events": r.trace["events"], "result": r.trace["result"]}, sort_keys=True)
costs = r.event_costs
s = r.summary()
_out(cpu, wall, hashlib.sha256(text.encode()).hexdigest()[:16], events=r.events,
     trace_sha=hashlib.sha256(json.dumps(r.trace, sort_keys=True).encode()).hexdigest()[:16],
     first75_ms=round(1000 * sum(costs[:75]) / 75, 1),
     last75_ms=round(1000 * sum(costs[-75:]) / 75, 1), max_dag_size=max(r.sizes),
     largest=s.get("largest_coordinate"))
''',
    "check": r'''
from kverify.check.instances import REFERENCE
from kverify.check.decide import check_instance
w, t = time.perf_counter(), time.process_time()
r = check_instance(REFERENCE["i4-k1"], "one-axis", "async", timeout=1800)
cpu, wall = time.process_time() - t, time.perf_counter() - w
digest = f"{r.outcome}/{r.states}/{r.states_without_reduction}"
_out(cpu, wall, digest, states=r.states, full=r.states_without_reduction)
''',
    "check-i2-all": r'''
from kverify.check.instances import REFERENCE
from kverify.check.decide import check_instance
w, t = time.perf_counter(), time.process_time()
r = check_instance(REFERENCE["i2-k1"], "one-axis", "async", timeout=3000, compare=False)
cpu, wall = time.process_time() - t, time.perf_counter() - w
digest = f"{r.outcome}/{r.states}/" + ",".join(f"{k}={v}" for k, v in sorted(r.statuses.items()))
_out(cpu, wall, digest, states=r.states, per_cpu_second=round(r.states / cpu, 1))
''',
    "check-i2": r'''
from kverify.check.instances import REFERENCE
from kverify.check.decide import check_instance
n = int(sys.argv[1])
w, t = time.perf_counter(), time.process_time()
r = check_instance(REFERENCE["i2-k1"], "one-axis", "async", max_states=n, timeout=1800,
                   compare=False)
cpu, wall = time.process_time() - t, time.perf_counter() - w
digest = f"{r.outcome}/{r.states}"
_out(cpu, wall, digest, states=r.states, per_cpu_second=round(r.states / cpu, 1))
''',
    "check-n4": r'''
from kverify.check.instances import SCALE
from kverify.check.decide import check_instance
n = int(sys.argv[1])
w, t = time.perf_counter(), time.process_time()
r = check_instance(SCALE["n4-m2-k2"], "one-axis", "async", max_states=n, timeout=1800,
                   compare=False)
cpu, wall = time.process_time() - t, time.perf_counter() - w
red = r.runs["reduced"]
digest = f"{r.outcome}/{r.states}/{red.generated}/{red.max_depth}"
_out(cpu, wall, digest, states=r.states, per_cpu_second=round(r.states / cpu, 1))
''',
}


def _run(tree: str, legacy: bool | str, target: str, args: list[str]) -> dict:
    env = dict(os.environ, PYTHONPATH=tree)
    env.pop("KVERIFY_LEGACY", None)
    if legacy:
        env["KVERIFY_LEGACY"] = "all" if legacy is True else legacy
    code = _PRELUDE + SNIPPETS[target]
    out = subprocess.run([sys.executable, "-c", code, *args], cwd=tree, env=env,
                         capture_output=True, text=True, timeout=3600)
    if out.returncode != 0:
        raise SystemExit(f"{target} failed in {tree}: {out.stderr.strip()[-400:]}")
    return json.loads(out.stdout.strip().splitlines()[-1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--base", help="the old tree (default: this tree with KVERIFY_LEGACY=all)")
    ap.add_argument("--only", action="append", choices=sorted(SNIPPETS),
                    help="run only these targets (repeatable)")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--legacy", default="all",
                    help="KVERIFY_LEGACY of the old side when there is no --base (default "
                         "all; e.g. keyed = the first pass of the classification, issue 17)")
    ap.add_argument("--i2-states", type=int, default=20000)
    ap.add_argument("--n4-states", type=int, default=8000)
    ap.add_argument("--new", help="the new tree (default: this tree); e.g. a copy of a commit "
                                  "(git archive HEAD | tar -x -C DIR), so that editing this tree "
                                  "during a long run changes nothing")
    a = ap.parse_args()
    old_tree = os.path.abspath(a.base) if a.base else HERE
    new_tree = os.path.abspath(a.new) if a.new else HERE
    targets = a.only or ["enumerate", "simulate", "check"]
    for target in targets:
        args = ([str(a.i2_states)] if target == "check-i2" else
                [str(a.n4_states)] if target == "check-n4" else [])
        rows: dict[str, list[dict]] = {"old": [], "new": []}
        for _ in range(a.repeat):
            rows["old"].append(_run(old_tree, a.base is None and a.legacy, target, args))
            rows["new"].append(_run(new_tree, False, target, args))
        print(f"== {target} (old: {'KVERIFY_LEGACY=' + a.legacy if a.base is None else old_tree})")
        for side in ("old", "new"):
            for r in rows[side]:
                extra = {k: v for k, v in r.items() if k not in ("cpu", "wall", "digest")}
                print(f"   {side}: cpu {r['cpu']:8.2f} s  wall {r['wall']:8.2f} s  "
                      f"digest {r['digest']}  {json.dumps(extra)}")
        mins = {s: min(r["cpu"] for r in rows[s]) for s in rows}
        meds = {s: statistics.median(r["cpu"] for r in rows[s]) for s in rows}
        same = len({r["digest"] for s in rows for r in rows[s]}) == 1
        print(f"   CPU s min old {mins['old']:.2f} new {mins['new']:.2f} "
              f"(x{mins['old'] / mins['new']:.1f}); median old {meds['old']:.2f} "
              f"new {meds['new']:.2f} (x{meds['old'] / meds['new']:.1f}); "
              f"results identical: {same}", flush=True)


if __name__ == "__main__":
    main()
