"""The degree test of ``kverify.engine.exact.compact`` (issue 14): a quadratic identity in the
tower ring (new) against the minimal polynomial of every tower coordinate
(``KVERIFY_LEGACY=compact-degree``), and the denesting ``sqrt((g - delta)^2) = |g - delta|``
of the expansion (new) against none (``KVERIFY_LEGACY=denest``), on Chapter 5 instances
explored to a fixed number of states within 3 rounds.

Run ``python benchmarks/bench_compact.py [--cases NAME,...] [--repeat N] [--out FILE]``.
Each run is a fresh process (the number caches would carry over otherwise); old and new
alternate (interleaved), CPU seconds by getrusage (user + system) of the child; the outcome,
state count and a digest of the property statuses are printed for both paths and must agree.
Reported: the minimum per path and the ratio of minima. Every run is bounded by states and by
a wall-clock timeout (``timeout -s KILL`` in front of the whole script is still advised).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import subprocess
import sys

CASES = {
    # name: (instance key, scheduler, reading set, max states, legacy part of the old path)
    "fixed-outside-600": ("o2-fixed-outside", "fsync", "repair-seen", 600, "compact-degree"),
    # (the denesting does not fire on this instance: its moved positions are hash-consed
    # canonical values; kept to measure it when it does)
    "interior-fixed-q": ("o2-interior", "fsync", "repair-seen-fixed-q", 22, "denest"),
}

_CHILD = r'''
import json, resource, sys, time
from kverify.check import Options, check
from kverify.proofs.chapter5 import Instance5, chapter5_model
import kverify.engine.exact as ex
spent = [0.0]
real = ex.compact
def timed(x):
    t = time.process_time(); r = real(x); spent[0] += time.process_time() - t; return r
ex.compact = timed
def cpu():
    u = resource.getrusage(resource.RUSAGE_SELF); return u.ru_utime + u.ru_stime
key, sched, rs, n, to = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4]), float(sys.argv[5])
t = cpu()
r = check(chapter5_model(Instance5(key, sched, rs)), Options(max_states=n, max_depth=3,
          symmetry=True, stop_on_first=False, timeout=to))
print(json.dumps({"outcome": r.outcome.name, "reason": getattr(r.outcome, "reason", None),
                  "states": r.states, "statuses": dict(r.statuses), "cpu_s": cpu() - t,
                  "compact_cpu_s": spent[0]}))
'''


def run(case: str, old: bool, timeout: float) -> dict:
    key, sched, rs, n, part = CASES[case]
    env = dict(os.environ)
    env["KVERIFY_LEGACY"] = part if old else ""
    try:
        out = subprocess.run([sys.executable, "-c", _CHILD, key, sched, rs, str(n), str(timeout)],
                             env=env, capture_output=True, text=True, timeout=timeout + 120)
    except subprocess.TimeoutExpired:       # one exact call outlived the check's own timeout
        return {"case": case, "path": "old" if old else "new", "error": "killed",
                "wall_limit_s": timeout + 120}
    lines = out.stdout.strip().splitlines()
    if not lines:
        return {"case": case, "path": "old" if old else "new", "error": out.stderr[-400:]}
    d = json.loads(lines[-1])
    d["statuses_digest"] = hashlib.sha256(json.dumps(d.pop("statuses"), sort_keys=True)
                                          .encode()).hexdigest()[:12]
    d.update(case=case, path="old" if old else "new", legacy=part if old else "")
    return d


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cases", default="fixed-outside-600")
    ap.add_argument("--repeat", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=600.0, help="wall seconds per run")
    ap.add_argument("--out", default="benchmarks/results/compact_degree.json")
    args = ap.parse_args()
    rows = []
    for case in args.cases.split(","):
        for _ in range(args.repeat):
            for old in (True, False):
                row = run(case, old, args.timeout)
                print(json.dumps(row), flush=True)
                rows.append(row)
    summary = {}
    for case in args.cases.split(","):
        got = {p: [r for r in rows if r["case"] == case and r["path"] == p and "cpu_s" in r]
               for p in ("old", "new")}
        if not got["old"] or not got["new"]:
            continue
        same = len({(r["outcome"], r["states"], r["statuses_digest"]) for r in got["old"] + got["new"]}) == 1
        mo = min(r["cpu_s"] for r in got["old"])
        mn = min(r["cpu_s"] for r in got["new"])
        summary[case] = {"old_min_cpu_s": round(mo, 2), "new_min_cpu_s": round(mn, 2),
                         "ratio_of_minima": round(mo / mn, 2) if mn else None,
                         "compact_old_min_s": round(min(r["compact_cpu_s"] for r in got["old"]), 2),
                         "compact_new_min_s": round(min(r["compact_cpu_s"] for r in got["new"]), 2),
                         "same_outcome_states_statuses": same,
                         "states": got["new"][0]["states"], "outcome": got["new"][0]["outcome"]}
    print(json.dumps(summary, indent=1))
    from kverify.fileformat import write_json_atomic
    write_json_atomic(args.out, {"rows": rows, "summary": summary})


if __name__ == "__main__":
    main()
