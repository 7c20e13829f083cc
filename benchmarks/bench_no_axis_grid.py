"""The Chapter 4 grid families (``kverify.proofs.chapter4.GRID_FAMILIES``): per claim and family,
the evidence's outcome, the per-class counts (pass / fail / gap / incomplete / not run), the
termination tally, states, wall and CPU seconds.

Run ``python benchmarks/bench_no_axis_grid.py [--claims lem-4.5.3,lem-4.5.1] [--timeout S]
[--time-limit S] [--delta D] [--out FILE]``. ``--delta`` replaces each family's delta (e.g. 1, to
measure the stronger adversary); each class is bounded by the family's state budget and
``--timeout``, each family by ``--time-limit`` (classes not reached are counted ``not run``).
Results go to ``--out`` (JSON, atomic) and one line per family to stdout (floats for reporting
only). The figures of docs/modelcheck.md ("Fifth session") come from this script's runs.
"""

from __future__ import annotations

import argparse
import time
from dataclasses import replace

from kverify.fileformat import write_json_atomic
from kverify.proofs.chapter4 import GRID_FAMILIES, GRID_TIME_LIMIT, grid_evidence


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--claims", default=",".join(GRID_FAMILIES))
    ap.add_argument("--timeout", type=float, default=120.0)
    ap.add_argument("--time-limit", type=float, default=GRID_TIME_LIMIT)
    ap.add_argument("--delta", default=None)
    ap.add_argument("--out", default="benchmarks/results/no_axis_grid.json")
    a = ap.parse_args(argv)
    rows = []
    for claim in a.claims.split(","):
        for fam in GRID_FAMILIES[claim]:
            if a.delta is not None:
                fam = replace(fam, delta=a.delta)
            w, c = time.perf_counter(), time.process_time()
            e = grid_evidence(claim, fam, a.timeout, a.time_limit)
            row = {"claim": claim, "family": fam.label, "outcome": e["outcome"],
                   "counts": e["counts"], "termination": e["termination"],
                   "classes": e["applicable"], "exhaustive": e.get("exhaustive"),
                   "wall_s": round(time.perf_counter() - w, 1),
                   "cpu_s": round(time.process_time() - c, 1), "bound": e["bound"]}
            rows.append(row)
            print(f"{claim:10} {fam.label:50} {row['outcome']:10} {row['counts']} "
                  f"{row['termination']} wall={row['wall_s']}s cpu={row['cpu_s']}s", flush=True)
            write_json_atomic(a.out, {"runs": rows})


if __name__ == "__main__":
    main()
