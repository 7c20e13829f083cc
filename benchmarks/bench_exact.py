"""Issue 17/14/16: the tower of square roots (kverify.numbers.tower) on the model checks that
exact numbers stopped, old and new path interleaved in one run.

    python benchmarks/bench_exact.py                       # all targets, 2 repetitions
    python benchmarks/bench_exact.py --only line46 --states 20 --repeat 3

Old = this tree with ``KVERIFY_LEGACY=tower`` (the number path of main before the tower:
node-by-node resultants for minimal polynomials, Calcium/qqbar for the signs the memo leaves,
canonical nodes with their qqbar value up front); new = this tree. Each run is a fresh
``python -m kverify check ... --json`` subprocess bounded by a state budget (``--states``) and
by ``--timeout`` (the checker's own budget; the subprocess is killed ``--grace`` seconds
later). Printed: CPU seconds of the subprocess (user + system, from ``os.wait4``), wall
seconds, outcome, states and a digest of outcome, states and every property status; old and
new must agree whenever both finished within the same state budget.

Targets:

``line46``
    ``counterexamples/trace/check-input-saturated-collinear.config.json``, one-axis, FSYNC,
    ``--reading subproc-3.1.line46=drop-rk-term --no-compare --no-progress-measure``
    (docs/modelcheck.md: 92 states in 1,804 s before).
``line46-measure``
    the same with the progress measure (18 states in 1,345 s before).
``o2-interior``
    Chapter 5 instance ``o2-interior`` (``kverify.check.instances.CHAPTER5``), model
    ``opaque-zero-lights``, algorithm ``opaque-2``, FSYNC, identity frames (3 states in 381 s
    before).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SAT = "counterexamples/trace/check-input-saturated-collinear.config.json"


def _o2_interior_file() -> str:
    sys.path.insert(0, HERE)
    from kverify.check.instances import CHAPTER5
    from kverify.fileformat import to_dict

    path = os.path.join(tempfile.gettempdir(), "bench_exact_o2_interior.json")
    with open(path, "w") as f:
        json.dump(to_dict(CHAPTER5["o2-interior"]), f)
    return path


def _args(target: str, states: int, timeout: float) -> list[str]:
    common = ["--scheduler", "fsync", "--max-states", str(states), "--timeout", str(timeout),
              "--no-save", "--no-write", "--json", "--no-progress", "--no-checkpoint"]
    if target.startswith("line46"):
        extra = [] if target == "line46-measure" else ["--no-progress-measure"]
        return [SAT, "--algorithm", "one-axis", "--reading", "subproc-3.1.line46=drop-rk-term",
                "--no-compare"] + extra + common
    return [_o2_interior_file(), "--model", "opaque-zero-lights", "--algorithm", "opaque-2",
            "--frames", "identity"] + common


def _run(legacy: bool, args: list[str], kill_after: float) -> dict:
    env = dict(os.environ, PYTHONPATH=HERE)
    env.pop("KVERIFY_LEGACY", None)
    if legacy:
        env["KVERIFY_LEGACY"] = "tower"
    t = time.perf_counter()
    proc = subprocess.Popen([sys.executable, "-m", "kverify", "check", *args], cwd=HERE, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    try:
        out, _ = proc.communicate(timeout=kill_after)
        killed = False
    except subprocess.TimeoutExpired:
        proc.kill()
        out, _ = proc.communicate()
        killed = True
    wall = time.perf_counter() - t
    # the child has been reaped by communicate(); its CPU time is in RUSAGE_CHILDREN deltas
    return {"wall": wall, "out": out, "killed": killed}


def _measure(legacy: bool, args: list[str], kill_after: float) -> dict:
    import resource

    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    r = _run(legacy, args, kill_after)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    r["cpu"] = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    if r["killed"] or not r["out"].strip():
        r.update(outcome="killed", states=None, digest="killed")
        return r
    d = json.loads(r["out"])
    if "error" in d:            # e.g. exit 2: the CLI could not re-read its own trace
        msg = str(d["error"].get("message", ""))[:60]
        r.update(outcome=f"error ({msg})", states=None, digest="error")
        return r
    statuses = json.dumps(d.get("properties", {}), sort_keys=True)
    r.update(outcome=d["outcome"], states=d["states"], reason=d.get("reason", "")[:60],
             digest=hashlib.sha256(f"{d['outcome']}/{d['states']}/{statuses}".encode())
             .hexdigest()[:12])
    return r


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", action="append", choices=["line46", "line46-measure", "o2-interior"])
    ap.add_argument("--repeat", type=int, default=2)
    ap.add_argument("--states", type=int, default=20, help="state budget of each run")
    ap.add_argument("--timeout", type=float, default=900, help="the checker's time budget")
    ap.add_argument("--grace", type=float, default=120, help="kill this long after --timeout")
    ap.add_argument("--new-only", action="store_true", help="skip the old path")
    a = ap.parse_args()
    for target in a.only or ["line46", "o2-interior"]:
        args = _args(target, a.states, a.timeout)
        rows: dict[str, list[dict]] = {"old": [], "new": []}
        for _ in range(a.repeat):
            if not a.new_only:
                rows["old"].append(_measure(True, args, a.timeout + a.grace))
            rows["new"].append(_measure(False, args, a.timeout + a.grace))
        print(f"== {target} (--max-states {a.states}, --timeout {a.timeout:g}; "
              f"load {os.getloadavg()[0]:.1f})")
        for side in ("old", "new"):
            for r in rows[side]:
                print(f"   {side}: cpu {r['cpu']:8.2f} s  wall {r['wall']:8.2f} s  "
                      f"{r['outcome']} {r['states']} states  digest {r['digest']}", flush=True)
        if rows["old"] and rows["new"]:
            mo, mn = (min(r["cpu"] for r in rows[s]) for s in ("old", "new"))
            same = len({r["digest"] for s in rows for r in rows[s]}) == 1
            print(f"   CPU s min old {mo:.2f} new {mn:.2f} (x{mo / mn:.1f}); "
                  f"results identical: {same}", flush=True)


if __name__ == "__main__":
    main()
