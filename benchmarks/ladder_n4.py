"""A bounded scale ladder of one instance under ASYNC (issue 17): states per CPU second, memory per
stored state and the BFS depth profile at rising state budgets.

Run ``python benchmarks/ladder_n4.py --instance n4-m2-k2 --max-states 32000`` (one rung; run each
rung in its own process under ``timeout -s KILL 900 nice -n 5`` so a rung is a hard bound). It
checks :data:`kverify.check.instances.SCALE` ``[INSTANCE]`` with AlgorithmOneAxis, the reduced
run only (``compare=False``, as ``benchmarks/scale_check.py``), and prints one JSON line: the
outcome and reason (incomplete is never rounded up), states, transitions, depth, CPU seconds
(getrusage user + system), peak resident memory, bytes per stored state above the memory at
start, and every 1,000 states the depth reached and the CPU seconds so far (the growth of the BFS
levels is what the ladder is for). ``--no-liveness`` leaves out the termination analysis of the
cut graph (it decides nothing on a cut graph except a fair livelock among the explored states).
Floats here are for reporting only.
"""

from __future__ import annotations

import argparse
import json
import resource
import sys
import time


def _rss_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--instance", default="n4-m2-k2")
    ap.add_argument("--scheduler", default="async", choices=["fsync", "ssync", "async"])
    ap.add_argument("--max-states", type=int, required=True)
    ap.add_argument("--timeout", type=float, default=880.0)
    ap.add_argument("--no-liveness", action="store_true")
    a = ap.parse_args(argv)
    from kverify.check.decide import check_instance
    from kverify.check.instances import SCALE

    start_mb = _rss_mb()
    levels: list[tuple[int, int, float]] = []
    c0 = time.process_time()

    def progress(run: str, d: dict) -> None:
        levels.append((d["states"], d["depth"], round(time.process_time() - c0, 2)))
        if d["states"] % 10_000 == 0:
            print(f"  {d['states']:,} states, depth {d['depth']}, "
                  f"{time.process_time() - c0:.0f} CPU s, {_rss_mb():.0f} MB", file=sys.stderr,
                  flush=True)

    w = time.time()
    r = check_instance(SCALE[a.instance], "one-axis", a.scheduler, max_states=a.max_states,
                       timeout=a.timeout, compare=False, liveness=not a.no_liveness,
                       progress=progress)
    cpu, wall = time.process_time() - c0, time.time() - w
    red = r.runs["reduced"]
    peak = _rss_mb()
    print(json.dumps({
        "instance": a.instance, "scheduler": a.scheduler, "max_states": a.max_states,
        "liveness": not a.no_liveness, "outcome": r.outcome, "reason": r.reason,
        "states": r.states, "transitions": red.generated, "max_depth": red.max_depth,
        "cpu_s": round(cpu, 2), "wall_s": round(wall, 2),
        "states_per_cpu_s": round(r.states / cpu, 1) if cpu > 0 else None,
        "peak_rss_mb": round(peak, 1), "start_rss_mb": round(start_mb, 1),
        "bytes_per_state_above_start": round((peak - start_mb) * 2**20 / max(r.states, 1)),
        "statuses": r.statuses, "levels": levels,
        "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime(w))}), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
