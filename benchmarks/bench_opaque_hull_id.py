"""The opaque hull memo and the Chapter 5 checker's U1/U2 caches keyed by the points' identity
instead of their values (issue 14, branch opaque, 18 December): old and new path side by side,
in the same benchmark run.

Old: ``KVERIFY_LEGACY=hull-by-value`` -- ``opaque_notions._hull_edges`` memoized on the robots'
values: a lookup with equal points built along another path (a successor state equal to one
already seen) hashes to the stored key and proves the points equal exactly, in qqbar (a zero no
ball separates); py-spy of the opaque-2 claims run put 49 % of its samples there. New: keyed by
identity (a miss recomputes the hull edges from the same values; the entry keeps its points so
that an id is not reused while stored), and the same for ``C(t) never in U1 u U2``'s cache.

Run ``python benchmarks/bench_opaque_hull_id.py [--keys K1,K2] [--schedulers fsync,ssync]
[--readings SET] [--max-states N] [--max-depth D] [--out FILE]``. Each (instance, scheduler,
path) runs in a fresh process, bounded by ``--max-states``; with ``--max-depth D`` the process
first explores the whole graph (the same budget) and then the graph within D rounds, timed
apart, as the claims run does for a row that is not exhaustive (the memo is process-wide: the
rerun meets the first run's points again, equal in value, other objects), with the checker's Chapter 5 model of
``kverify.proofs.chapter5`` (identity frames, delta = 1/10, every property decided on one
exploration). Prints CPU seconds, states and the outcome per path, and whether the outcome, the
state count and every property status agree (they must). Floats are for reporting only.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys

OLD = "hull-by-value"

_CHILD = r"""
import json, sys, time
from kverify.check import Options, check
from kverify.proofs.chapter5 import Instance5, chapter5_model
key, sched, ms, rs, to, md = (sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4],
                              float(sys.argv[5]), int(sys.argv[6]))
first = {}
if md:
    # as the claims run does (kverify.proofs.chapter5.chapter5_evidence): the whole graph of the
    # row first, then the depth-bounded rerun in the same process (the memo is process-wide)
    c = time.process_time()
    r0 = check(chapter5_model(Instance5(key, sched, rs)),
               Options(max_states=ms, symmetry=True, stop_on_first=False, timeout=to or None))
    first = {"whole_states": r0.states, "whole_outcome": r0.outcome.name,
             "whole_statuses": dict(sorted(r0.statuses.items())),
             "whole_cpu_s": round(time.process_time() - c, 2)}
m = chapter5_model(Instance5(key, sched, rs))
c = time.process_time()
r = check(m, Options(max_states=ms, symmetry=True, stop_on_first=False, timeout=to or None,
                     max_depth=md or None))
cpu = time.process_time() - c
print(json.dumps({**first, "states": r.states, "outcome": r.outcome.name,
                  "reason": getattr(r.outcome, "reason", ""),
                  "statuses": dict(sorted(r.statuses.items())), "cpu_s": round(cpu, 2)}))
"""


def run(key: str, sched: str, path: str, max_states: int, readings: str = "default",
        timeout: float = 0.0, max_depth: int = 0) -> dict:
    env = dict(os.environ)
    if path == "old":
        env["KVERIFY_LEGACY"] = OLD
    else:
        env.pop("KVERIFY_LEGACY", None)
    out = subprocess.run([sys.executable, "-c", _CHILD, key, sched, str(max_states), readings,
                          str(timeout), str(max_depth)], env=env,
                         check=True, capture_output=True, text=True).stdout
    row = json.loads(out.strip().splitlines()[-1])
    row.update({"instance": key, "scheduler": sched, "path": path, "max_states": max_states,
                "readings": readings, "timeout": timeout, "max_depth": max_depth})
    return row


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--keys", default="o2-fixed-outside,o2-hidden")
    ap.add_argument("--schedulers", default="fsync,ssync")
    ap.add_argument("--max-states", type=int, default=400)
    ap.add_argument("--readings", default="default", help="a reading set of kverify.proofs.chapter5")
    ap.add_argument("--timeout", type=float, default=0.0,
                    help="wall seconds per run (0: none; then only the state budget stops it)")
    ap.add_argument("--max-depth", type=int, default=0, help="BFS depth bound (0: none)")
    ap.add_argument("--out", default="benchmarks/results/opaque_hull_id.json")
    a = ap.parse_args(argv)
    rows = []
    for key in a.keys.split(","):
        for sched in a.schedulers.split(","):
            pair = {}
            for path in ("old", "new"):
                row = pair[path] = run(key, sched, path, a.max_states, a.readings, a.timeout,
                                      a.max_depth)
                rows.append(row)
                whole = (f" (after the whole graph: {row['whole_outcome']}, {row['whole_states']} "
                         f"states, {row['whole_cpu_s']:.2f} cpu-s)" if "whole_states" in row else "")
                print(f"{key:18} {sched:5} {path:3} {row['outcome']:14} {row['states']:6} states "
                      f"{row['cpu_s']:8.2f} cpu-s{whole}", flush=True)
            same = all(pair["old"].get(k) == pair["new"].get(k) for k in (
                "outcome", "states", "statuses", "whole_outcome", "whole_states",
                "whole_statuses"))
            speed = pair["old"]["cpu_s"] / pair["new"]["cpu_s"] if pair["new"]["cpu_s"] else 0.0
            print(f"{key:18} {sched:5} same outcome, states and statuses: {same}; "
                  f"old/new CPU: {speed:.2f}x", flush=True)
            rows.append({"instance": key, "scheduler": sched, "same": same,
                         "speedup_cpu": round(speed, 2)})
    if a.out:
        from kverify.fileformat import write_json_atomic
        write_json_atomic(a.out, rows)


if __name__ == "__main__":
    main()
