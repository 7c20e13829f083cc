"""Issue 17, tenth pass: the snapshot's short path under unlimited visibility, old vs new.

    python benchmarks/bench_check_snapshot.py                       # old = KVERIFY_LEGACY=check10
    python benchmarks/bench_check_snapshot.py --base /tmp/OLD --new /tmp/NEW --repeat 3
        # old = another tree (e.g. ``git archive c75491c | tar -x -C /tmp/OLD``: also without
        # the hoisted import of Point.is_rational), new = a copy of this branch
    python benchmarks/bench_check_snapshot.py --only micro --only i4 --repeat 5

Targets (each measurement a fresh subprocess under ``nice -n 10``, old and new interleaved;
CPU seconds = getrusage user + system of the work, start-up excluded; the load average of the
machine is printed before each run, since CPU seconds on a shared machine grow with the load):

``i2``     i2-k1 ASYNC decided (the reduced run, which decides every property): outcome,
           states, transitions, CPU s, peak memory.
``i4``     i4-k1 ASYNC, reduced and unreduced runs as ``kverify check`` does.
``micro``  ``take_snapshot`` on every (state, robot, frame) of a 3,000-state i2-k1
           exploration, in one process, old and new path alternated 5 times (only with the
           switch, not with ``--base``): microseconds a call; the snapshots compared equal.
``fig``    ``simulate examples/thesis/fig3.18A.json --scheduler async --seed 1 --max-events
           300``: CPU s and the sha256 of the whole trace.

Prints each run, then min and median CPU s of each side and their ratio, and whether the
results (outcome, counts, digest) are identical.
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
def _cpu():
    u = resource.getrusage(resource.RUSAGE_SELF)
    return u.ru_utime + u.ru_stime
def _out(cpu, digest, **extra):
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(json.dumps(dict(cpu=cpu, digest=digest, peak_mb=round(peak, 1), **extra)))
'''

SNIPPETS = {
    "i2": r'''
from kverify.check.instances import REFERENCE
from kverify.check.decide import check_instance
c = _cpu()
r = check_instance(REFERENCE["i2-k1"], "one-axis", "async", timeout=3000, compare=False)
cpu = _cpu() - c
red = r.runs.get("reduced")
gen = getattr(red, "generated", None)
d = f"{r.outcome}/{r.states}/{gen}/" + ",".join(f"{k}={v}" for k, v in sorted(r.statuses.items()))
_out(cpu, hashlib.sha256(d.encode()).hexdigest()[:16], outcome=str(r.outcome),
     states=r.states, transitions=gen)
''',
    "i4": r'''
from kverify.check.instances import REFERENCE
from kverify.check.decide import check_instance
c = _cpu()
r = check_instance(REFERENCE["i4-k1"], "one-axis", "async", timeout=3000)
cpu = _cpu() - c
d = f"{r.outcome}/{r.states}/{r.states_without_reduction}/" + ",".join(
    f"{k}={v}" for k, v in sorted(r.statuses.items()))
_out(cpu, hashlib.sha256(d.encode()).hexdigest()[:16], outcome=str(r.outcome),
     states=r.states, unreduced=r.states_without_reduction)
''',
    "fig": r'''
from kverify.cli._common import load_config
from kverify.engine import simulate
c = _cpu()
r = simulate(load_config("examples/thesis/fig3.18A.json"), "one-axis", scheduler="async",
             seed=1, max_events=300)
cpu = _cpu() - c
_out(cpu, hashlib.sha256(json.dumps(r.trace, sort_keys=True).encode()).hexdigest()[:16],
     events=r.events)
''',
    "micro": r'''
import os
from kverify.check.decide import build_system
from kverify.check.explore import Options, _Search
from kverify.check.instances import REFERENCE
from kverify.check.robots import RobotSystem
from kverify.engine.frames import frame_family
from kverify.engine.snapshot import take_snapshot
cfg = REFERENCE["i2-k1"]
system = build_system(cfg, "one-axis", "async")
m = RobotSystem(system, cfg, "one-axis", goal=system.resolved.goal)
s = _Search(m, Options(max_states=3000, symmetry=True))
try:
    s.bfs()
except BaseException as e:
    assert type(e).__name__ == "_Stop"
args = []
for u in range(len(s.graph)):
    st = s.graph.state(u)
    pos, lights = st.positions(), [r.light for r in st.robots]
    for i in range(len(pos)):
        for fr in frame_family(system.model):
            args.append((pos, lights, i, system.fixed, system.k, system.model, fr))
def run():
    c = _cpu()
    out = [take_snapshot(*a) for a in args]
    return _cpu() - c, out
times = {"old": [], "new": []}
ref = None
for _ in range(5):
    for side in ("old", "new"):
        if side == "old":
            os.environ["KVERIFY_LEGACY"] = "check10"
        else:
            os.environ.pop("KVERIFY_LEGACY", None)
        t, out = run()
        times[side].append(t)
        key = [(o.robots, o.me, o.fixed, o.lights) for o in out]
        assert ref is None or key == ref
        ref = key
us = {k: round(1e6 * min(v) / len(args), 2) for k, v in times.items()}
_out(min(times["new"]), "same" , calls=len(args), us_old=us["old"], us_new=us["new"],
     ratio=round(us["old"] / us["new"], 2))
''',
}


def _run(tree: str, legacy: str | None, target: str) -> dict:
    env = dict(os.environ, PYTHONPATH=tree)
    env.pop("KVERIFY_LEGACY", None)
    if legacy:
        env["KVERIFY_LEGACY"] = legacy
    out = subprocess.run(["nice", "-n", "10", sys.executable, "-c", _PRELUDE + SNIPPETS[target]],
                         cwd=tree, env=env, capture_output=True, text=True, timeout=3600)
    if out.returncode != 0:
        raise SystemExit(f"{target} failed in {tree}: {out.stderr.strip()[-600:]}")
    return json.loads(out.stdout.strip().splitlines()[-1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--base", help="the old tree (default: the new tree with KVERIFY_LEGACY=check10)")
    ap.add_argument("--new", help="the new tree (default: this tree)")
    ap.add_argument("--only", action="append", choices=sorted(SNIPPETS))
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    new_tree = os.path.abspath(a.new) if a.new else HERE
    old_tree = os.path.abspath(a.base) if a.base else new_tree
    old_legacy = None if a.base else "check10"
    for target in a.only or ["micro", "i4", "fig", "i2"]:
        if target == "micro":
            r = _run(new_tree, None, target)
            print(f"== micro (one process, 5 alternations): load {os.getloadavg()[0]:.1f}  "
                  f"{json.dumps(r)}", flush=True)
            continue
        rows: dict[str, list[dict]] = {"old": [], "new": []}
        print(f"== {target} (old: {old_tree if a.base else 'KVERIFY_LEGACY=check10'})",
              flush=True)
        for _ in range(a.repeat):
            for side, tree, leg in (("old", old_tree, old_legacy), ("new", new_tree, None)):
                load = os.getloadavg()[0]
                r = _run(tree, leg, target)
                rows[side].append(r)
                extra = {k: v for k, v in r.items() if k not in ("cpu", "digest")}
                print(f"   {side}: load {load:4.1f}  cpu {r['cpu']:8.2f} s  digest {r['digest']}  "
                      f"{json.dumps(extra)}", flush=True)
        mins = {s: min(r["cpu"] for r in rows[s]) for s in rows}
        meds = {s: statistics.median(r["cpu"] for r in rows[s]) for s in rows}
        same = len({r["digest"] for s in rows for r in rows[s]}) == 1
        print(f"   CPU s min old {mins['old']:.2f} new {mins['new']:.2f} "
              f"(x{mins['old'] / mins['new']:.3f}); median old {meds['old']:.2f} new "
              f"{meds['new']:.2f} (x{meds['old'] / meds['new']:.3f}); results identical: {same}",
              flush=True)


if __name__ == "__main__":
    main()
