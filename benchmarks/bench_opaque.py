"""Model checking OpaqueAlgorithm1/2 (Chapter 5) on the instances of ``CHAPTER5``: states per
CPU second with the old path (the symmetry group of ``R u F`` computed on every configuration
for the impossibility criterion U1/U2) and the new one (:func:`kverify.models.opaque.opaque_facts`:
only the reflections of the memoised ``Aut(F)``), in the same run.

Run ``python benchmarks/bench_opaque.py [--keys k1,k2] [--max-states N] [--timeout S]
[--schedulers fsync,ssync] [--paths old,compact-old,new] [--out FILE]``. ``compact-old``:
``KVERIFY_LEGACY=compact`` (the degree of every new coordinate computed, also beyond the exact
tower; a single coordinate can take minutes, which no timeout interrupts: run it under
``timeout``). Every run is bounded; the outcome,
state count and property statuses of both paths are printed side by side (they must agree
where both runs stop at the same state budget; a timeout is reported as ``incomplete``).
Floats are for reporting only.
"""

from __future__ import annotations

import argparse
import contextlib
import os
import time

from kverify.check.decide import check_instance
from kverify.check.instances import CHAPTER5, CHAPTER5_MODEL
from kverify.fileformat import write_json_atomic
from kverify.models.opaque import slow_facts


@contextlib.contextmanager
def _legacy_compact():
    """``KVERIFY_LEGACY=compact``: engine.exact.compact decides the degree of every coordinate,
    also beyond the exact tower (before issue 14's second pass)."""
    old = os.environ.get("KVERIFY_LEGACY")
    os.environ["KVERIFY_LEGACY"] = "compact"
    try:
        yield
    finally:
        if old is None:
            del os.environ["KVERIFY_LEGACY"]
        else:
            os.environ["KVERIFY_LEGACY"] = old


def run(key: str, sched: str, path: str, max_states: int, timeout: float) -> dict:
    model, alg = CHAPTER5_MODEL[key]
    ctx = (slow_facts() if path == "old" else _legacy_compact() if path == "compact-old"
           else contextlib.nullcontext())
    w, c = time.perf_counter(), time.process_time()
    with ctx:
        r = check_instance(CHAPTER5[key], alg, sched, model=model, frames="identity",
                           max_states=max_states, timeout=timeout, compare=False,
                           progress_measure=False)
    wall, cpu = time.perf_counter() - w, time.process_time() - c
    return {"instance": key, "scheduler": sched, "path": path, "outcome": r.outcome,
            "reason": r.reason, "states": r.states, "statuses": dict(r.statuses),
            "counterexample_length": (r.counterexample.length if r.counterexample else None), "wall_s": round(wall, 2),
            "cpu_s": round(cpu, 2),
            "states_per_cpu_s": round(r.states / cpu, 2) if cpu > 0 else None,
            "max_states": max_states, "timeout": timeout}


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--keys", default="o1-fmult-k1,o1-fasym-outside,o2-fixed-outside")
    ap.add_argument("--schedulers", default="fsync")
    ap.add_argument("--paths", default="old,new")
    ap.add_argument("--max-states", type=int, default=30)
    ap.add_argument("--timeout", type=float, default=300.0)
    ap.add_argument("--out", default="benchmarks/results/opaque_check.json")
    a = ap.parse_args(argv)
    rows = []
    for key in a.keys.split(","):
        for sched in a.schedulers.split(","):
            for path in a.paths.split(","):
                row = run(key, sched, path, a.max_states, a.timeout)
                rows.append(row)
                print(f"{key:18} {sched:5} {path:3} {row['outcome']:14} "
                      f"{row['states']:6} states {row['cpu_s']:8.2f} cpu-s "
                      f"{row['states_per_cpu_s']} states/cpu-s | {row['reason'][:160]}",
                      flush=True)
    write_json_atomic(a.out, {"rows": rows})


if __name__ == "__main__":
    main()
