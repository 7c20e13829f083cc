"""The stop family memoized on the path and the opaque hull memoized on the robots (issue 14,
o2-fixed-outside): old and new path side by side, in the same benchmark run.

Old: ``KVERIFY_LEGACY=stops,opaque-hull,measure-stop`` -- ``System.stop_fracs`` recomputes ``delta / L`` for
every new record of a path already seen, so the checker's table of equal events proves in
Calcium that it equals the old one, and ``System.may_end`` proves ``(delta/L)^2 L^2 - delta^2 =
0`` each time; the opaque hull is recomputed for every fixed point asked about; the Chapter 5
measures decide ``g_i(t') + delta <= g_i(t)`` from the distances also when ``q_i(t') = q_i(t)``.
New: the stop family and the hull memoized (kverify/engine/semantics.py,
kverify/algorithms/opaque_notions.py), and that measure test read from the stop fraction
(kverify/check/opaque_properties.py). ``--keys o2-phase4-k2 --readings repair-seen-fixed-q``
with ``--timeout`` shows the last one (the exact zero at the stop at delta).

Run ``python benchmarks/bench_opaque_stops.py [--keys K1,K2] [--schedulers fsync,ssync]
[--max-states N] [--out FILE]``. Each (instance, scheduler, path) runs in a fresh process (no
cache of one path warms the other), bounded by ``--max-states`` (no timeout: both paths stop at
the same state budget), with the checker's Chapter 5 model of ``kverify.proofs.chapter5``
(identity frames, delta = 1/10, the measures on, symmetry reduction, every property decided on
one exploration). Prints CPU seconds, states and the outcome per path, and whether the outcome,
the state count and every property status agree (they must). Floats are for reporting only.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys

OLD = "stops,opaque-hull,measure-stop"

_CHILD = r"""
import json, sys, time
from kverify.check import Options, check
from kverify.proofs.chapter5 import Instance5, chapter5_model
key, sched, ms, rs, to = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4], float(sys.argv[5])
m = chapter5_model(Instance5(key, sched, rs))
c = time.process_time()
r = check(m, Options(max_states=ms, symmetry=True, stop_on_first=False, timeout=to or None))
cpu = time.process_time() - c
print(json.dumps({"states": r.states, "outcome": r.outcome.name,
                  "reason": getattr(r.outcome, "reason", ""),
                  "statuses": dict(sorted(r.statuses.items())), "cpu_s": round(cpu, 2)}))
"""


def run(key: str, sched: str, path: str, max_states: int, readings: str = "default",
        timeout: float = 0.0) -> dict:
    env = dict(os.environ)
    if path == "old":
        env["KVERIFY_LEGACY"] = OLD
    else:
        env.pop("KVERIFY_LEGACY", None)
    out = subprocess.run([sys.executable, "-c", _CHILD, key, sched, str(max_states), readings,
                          str(timeout)], env=env,
                         check=True, capture_output=True, text=True).stdout
    row = json.loads(out.strip().splitlines()[-1])
    row.update({"instance": key, "scheduler": sched, "path": path, "max_states": max_states,
                "readings": readings, "timeout": timeout})
    return row


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--keys", default="o2-fixed-outside")
    ap.add_argument("--schedulers", default="fsync,ssync")
    ap.add_argument("--max-states", type=int, default=400)
    ap.add_argument("--readings", default="default", help="a reading set of kverify.proofs.chapter5")
    ap.add_argument("--timeout", type=float, default=0.0,
                    help="wall seconds per run (0: none; then only the state budget stops it)")
    ap.add_argument("--out", default="benchmarks/results/opaque_stops.json")
    a = ap.parse_args(argv)
    rows = []
    for key in a.keys.split(","):
        for sched in a.schedulers.split(","):
            pair = {}
            for path in ("old", "new"):
                row = pair[path] = run(key, sched, path, a.max_states, a.readings, a.timeout)
                rows.append(row)
                print(f"{key:18} {sched:5} {path:3} {row['outcome']:14} {row['states']:6} states "
                      f"{row['cpu_s']:8.2f} cpu-s", flush=True)
            same = all(pair["old"][k] == pair["new"][k] for k in ("outcome", "states", "statuses"))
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
