"""The largest instances the model checker decides within a time budget (issue 7, item 6).

Run ``python benchmarks/scale_check.py --budget 3600 --scheduler fsync n3-m3-k1 n4-m2-k2`` to
check the named instances of :data:`kverify.check.instances.SCALE` one after another with
AlgorithmOneAxis, each with ``--budget`` seconds (the same work as ``kverify check FILE
--algorithm one-axis --scheduler S --timeout B --no-compare``: the symmetry-reduced run, which
decides every property). One JSON record per instance is appended to ``--out`` (default
``benchmarks/results/scale_check.jsonl``) as soon as it is known, so an interrupted ladder keeps
what it found; ``--report`` prints the Markdown table of every record in the file.

Each record has the outcome (verified / counterexample / incomplete, never rounded up), the
states, transitions and depth reached, the wall and CPU seconds, the states per CPU second and
the status of every property. Floats here are for reporting only.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import time

from kverify.check.instances import SCALE
from kverify.check.outcome import HOLDS, HOLDS_WITHIN_BOUND, UNCHECKED, UNKNOWN, VIOLATED
from kverify.check.decide import check_instance


def _record(key: str, scheduler: str, budget: float, progress_measure: bool,
            max_memory_mb: float | None = None) -> dict:
    config = SCALE[key]
    w, c = time.time(), time.process_time()
    def progress(run: str, d: dict) -> None:
        if d["states"] and d["states"] % 10_000 == 0:  # a heartbeat on stderr (floats: display only)
            print(f"  {key} {scheduler}: {d['states']:,} states, {d['generated']:,} "
                  f"transitions, depth {d['depth']}, {d['seconds']:.0f} s", file=sys.stderr,
                  flush=True)

    r = check_instance(config, "one-axis", scheduler, timeout=budget, compare=False,
                       progress_measure=progress_measure, max_memory_mb=max_memory_mb,
                       progress=progress)
    wall, cpu = time.time() - w, time.process_time() - c
    red = r.runs.get("reduced")
    summary = red.summary() if red is not None else {}
    return {"instance": key, "n": config.n, "m": config.m, "k": config.k,
            "scheduler": scheduler, "budget_s": budget, "outcome": r.outcome,
            "reason": r.reason, "states": r.states,
            "transitions": summary.get("generated"), "max_depth": summary.get("max_depth"),
            "wall_s": round(wall, 1), "cpu_s": round(cpu, 1),
            "states_per_cpu_s": round(r.states / cpu, 1) if cpu > 0 else None,
            "properties": r.statuses, "progress_measure": progress_measure,
            "exhaustive": r.bound.get("exhaustive"),
            "max_memory_mb": max_memory_mb,
            "peak_rss_mb": round(_peak_mb(), 1),
            "command": (f"kverify check <{key}> --algorithm one-axis --scheduler {scheduler} "
                        f"--timeout {budget:g} --no-compare"
                        + (f" --max-memory {max_memory_mb:g}" if max_memory_mb else "")),
            "machine": f"{platform.machine()}, {os.cpu_count()} cores, "
                       f"Python {platform.python_version()}",
            "date": time.strftime("%Y-%m-%d %H:%M", time.gmtime(w))}


def _peak_mb() -> float:
    import resource

    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024  # KiB on Linux


def _append(path: str, rec: dict) -> None:
    """Append one line and fsync (a line is complete or absent after an interruption)."""
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    with open(path, "a", encoding="utf-8") as fh:
        fh.write(json.dumps(rec, sort_keys=True) + "\n")
        fh.flush()
        os.fsync(fh.fileno())


def _decided(props: dict) -> str:
    """Which properties the record decided (holds or violated on the explored graph)."""
    open_ = sorted(k.split(" (")[0] for k, v in props.items() if v in (UNKNOWN, UNCHECKED))
    if not open_:
        return "all properties decided"
    if not any(v in (HOLDS, HOLDS_WITHIN_BOUND, VIOLATED) for v in props.values()):
        return "no violation found, no property decided"
    return "not decided: " + ", ".join(open_)


def report(path: str) -> str:
    """The Markdown table of every record in ``path``."""
    rows = ["| instance | n, m, k | scheduler | budget | outcome | states | transitions | depth "
            "| wall s | CPU s | states / CPU s | peak memory |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    with open(path, encoding="utf-8") as fh:
        for line in fh:
            if not line.strip():
                continue
            d = json.loads(line)
            out = d["outcome"] + (" (exhaustive)" if d.get("exhaustive") else "")
            if d["outcome"] == "incomplete":
                out += f": {d['reason'].split(';')[0].split(' (')[0]}"
            out += f"; {_decided(d.get('properties') or {})}"
            rows.append(f"| {d['instance']} | {d['n']}, {d['m']}, {d['k']} | {d['scheduler']} | "
                        f"{d['budget_s']:g} s | {out} | {d['states']:,} | "
                        f"{d['transitions'] or 0:,} | {d['max_depth']} | {d['wall_s']:,} | "
                        f"{d['cpu_s']:,} | "
                        f"{d['states_per_cpu_s']} | {d.get('peak_rss_mb', 0) / 1024:.1f} GiB |")
    return "\n".join(rows)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("instances", nargs="*", metavar="INSTANCE",
                    help=f"keys of the ladder: {', '.join(SCALE)} (default: all)")
    ap.add_argument("--scheduler", choices=["fsync", "ssync", "async"], default="fsync")
    ap.add_argument("--budget", type=float, default=3600.0, help="seconds per instance")
    ap.add_argument("--no-progress-measure", action="store_true")
    ap.add_argument("--max-memory", type=float, metavar="MB",
                    help="stop an instance as incomplete above this peak memory (MiB)")
    ap.add_argument("--out", default="benchmarks/results/scale_check.jsonl")
    ap.add_argument("--report", action="store_true", help="print the table of --out and exit")
    args = ap.parse_args(argv)
    if args.report:
        print(report(args.out))
        return 0
    unknown = [k for k in args.instances if k not in SCALE]
    if unknown:
        ap.error(f"unknown instance {unknown[0]!r}; choose from {', '.join(SCALE)}")
    for key in args.instances or list(SCALE):
        rec = _record(key, args.scheduler, args.budget, not args.no_progress_measure,
                      args.max_memory)
        _append(args.out, rec)
        print(json.dumps({k: rec[k] for k in ("instance", "scheduler", "outcome", "states",
                                              "max_depth", "cpu_s", "states_per_cpu_s")}),
              flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
