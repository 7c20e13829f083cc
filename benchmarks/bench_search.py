"""Benchmark of kverify's strategies, orbit count, SymPy proofs and searches (prints figures).

Run: python benchmarks/bench_search.py   (timings vary with the machine's load)
"""

from __future__ import annotations

import time

from hypothesis import HealthCheck, given, settings

from kverify import strategies as S
from kverify.models import orbitcount
from kverify.proofs import symbolic
from kverify.search import run_search


def _draws(strategy, n: int = 200) -> float:
    count = [0]

    @settings(max_examples=n, deadline=None, database=None,
              suppress_health_check=list(HealthCheck))
    @given(strategy)
    def body(_):
        count[0] += 1

    t = time.perf_counter()
    body()
    return count[0] / (time.perf_counter() - t)


def main() -> None:
    for name, strat in (("one_axis I5 n<km", S.one_axis_configurations("I5", "n<km")),
                        ("symmetric dih3", S.symmetric_configurations("dih3")),
                        ("symmetric rot4 transformed",
                         S.symmetric_configurations("rot4", transform=True)),
                        ("near_symmetric mirror", S.near_symmetric())):
        print(f"strategy {name}: {_draws(strat):.0f} configurations/s")
    t = time.perf_counter()
    total, bad = orbitcount.compare_all()
    print(f"orbit count vs criteria: {total} tuples in {time.perf_counter() - t:.3f} s, "
          f"{len(bad)} disagreements")
    for fn in (symbolic.radius_one_axis, symbolic.fat_chord, symbolic.fat_separation):
        t = time.perf_counter()
        ok = fn().holds
        print(f"sympy {fn.__name__}: holds={ok} in {time.perf_counter() - t:.2f} s")
    for claim, prop in (("thm-3.7.4", "mirror-orbit-count"), ("thm-3.3.1", "classifier-literal"),
                        ("thm-4.3.1", "obstruction-no-axis")):
        r = run_search(claim, max_examples=100, seed_value=0, save=False, use_database=False,
                       name=prop)["results"][0]
        print(f"search {claim}/{prop}: {r['outcome']} after {r['calls']} calls in "
              f"{r['seconds']:.2f} s")


if __name__ == "__main__":
    main()
