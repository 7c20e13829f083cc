"""Issue 17, eighth pass: memory per stored state of the checker, old and new path interleaved.

    python benchmarks/bench_check_memory.py --legacy check8 --repeat 2
    python benchmarks/bench_check_memory.py --only c21-ssync --states 2000 --repeat 3
    python benchmarks/bench_check_memory.py --only i2-async --states 0     # i2-k1 to the end

Each measurement is a fresh subprocess (``PYTHONPATH`` = this tree; the old side with
``KVERIFY_LEGACY=<--legacy>``), old and new interleaved ``--repeat`` times. It prints the CPU
seconds of the check (``getrusage`` user + system), the resident memory when the check starts
(``/proc/self/statm``, after the imports and the instance are built), the peak resident memory
(``ru_maxrss``), the bytes per stored state above the start, and a digest (outcome, states,
transitions, statuses) that must be the same on both sides. Ratios are of minima (the machine is
shared: read several interleaved repetitions).

Targets:

``i2-async``
    i2-k1 (``kverify.check.instances.REFERENCE``) under ASYNC, the reduced run (it decides
    every property); ``--states 0`` runs it to the end (151,326 states).
``c21-ssync``
    the class c2.1 of the 3x3 grid family (n = 2, m = 2, k = 1) placed with its y-axis along
    (2, 1) (``square3-n2m2k1-c2.1-axis(2,1)-scaled|d|^2=5``, one of the two classes the claims
    run leaves incomplete at 20,000 states) under SSYNC: coordinates beyond the quadratic normal
    form, about 40 KB a stored state before the eighth pass.
``n4-async``
    n = 4, m = 2, k = 2 (``kverify.check.instances.SCALE["n4-m2-k2"]``) under ASYNC.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

_CODE = r'''
import hashlib, json, os, resource, sys
which, n = sys.argv[1], int(sys.argv[2])
def rss():
    return int(open("/proc/self/statm").read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20
def cpu():
    u = resource.getrusage(resource.RUSAGE_SELF)
    return u.ru_utime + u.ru_stime
from kverify.check.decide import check_instance
from kverify.check.instances import REFERENCE, SCALE
if which == "c21-ssync":
    from kverify.enumerate.instances import enumerated_instances
    cfg = next(c for name, c in enumerated_instances("square", 3, 2, 2, 1, orient=True,
                                                     similar=True) if "c2.1-axis(2,1)" in name)
    sched = "ssync"
else:
    cfg = REFERENCE["i2-k1"] if which == "i2-async" else SCALE["n4-m2-k2"]
    sched = "async"
start = rss()
t = cpu()
r = check_instance(cfg, "one-axis", sched, max_states=n or None, timeout=3000, compare=False)
c = cpu() - t
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
red = r.runs["reduced"]
digest = f"{r.outcome}/{r.states}/{red.generated}/" + hashlib.sha256(
    json.dumps(sorted(r.statuses.items())).encode()).hexdigest()[:8]
print(json.dumps(dict(cpu=c, start_mb=start, peak_mb=peak, states=r.states,
                      bytes_per_state=(peak - start) * 2**20 / max(r.states, 1), digest=digest)))
'''


def _run(legacy: str | None, which: str, n: int) -> dict:
    env = dict(os.environ, PYTHONPATH=HERE)
    env.pop("KVERIFY_LEGACY", None)
    if legacy:
        env["KVERIFY_LEGACY"] = legacy
    out = subprocess.run([sys.executable, "-c", _CODE, which, str(n)], cwd=HERE, env=env,
                         capture_output=True, text=True, timeout=3600)
    if out.returncode != 0:
        raise SystemExit(f"{which} failed: {out.stderr.strip()[-400:]}")
    return json.loads(out.stdout.strip().splitlines()[-1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", action="append", choices=["i2-async", "c21-ssync", "n4-async"])
    ap.add_argument("--legacy", default="check8", help="KVERIFY_LEGACY of the old side")
    ap.add_argument("--states", type=int, default=None,
                    help="state budget per run (0: to the end; default 30,000 for i2-async, "
                         "2,000 for c21-ssync, 8,000 for n4-async)")
    ap.add_argument("--repeat", type=int, default=2)
    a = ap.parse_args()
    default = {"i2-async": 30000, "c21-ssync": 2000, "n4-async": 8000}
    for which in a.only or ["c21-ssync", "i2-async"]:
        n = default[which] if a.states is None else a.states
        rows: dict[str, list[dict]] = {"old": [], "new": []}
        for _ in range(a.repeat):
            rows["old"].append(_run(a.legacy, which, n))
            rows["new"].append(_run(None, which, n))
        print(f"== {which}, {n or 'all'} states (old: KVERIFY_LEGACY={a.legacy})")
        for side in ("old", "new"):
            for r in rows[side]:
                print(f"   {side}: cpu {r['cpu']:7.2f} s  start {r['start_mb']:6.1f} MB  peak "
                      f"{r['peak_mb']:6.1f} MB  {r['bytes_per_state']:8.0f} B/state  "
                      f"digest {r['digest']}")
        m = {s: min(r["cpu"] for r in rows[s]) for s in rows}
        b = {s: min(r["bytes_per_state"] for r in rows[s]) for s in rows}
        p = {s: min(r["peak_mb"] for r in rows[s]) for s in rows}
        same = len({r["digest"] for s in rows for r in rows[s]}) == 1
        print(f"   min CPU s old {m['old']:.2f} new {m['new']:.2f} (x{m['old'] / m['new']:.2f});"
              f" min peak old {p['old']:.1f} new {p['new']:.1f} MB; min B/state old "
              f"{b['old']:.0f} new {b['new']:.0f} (x{b['old'] / b['new']:.2f}); results "
              f"identical: {same}", flush=True)


if __name__ == "__main__":
    main()
