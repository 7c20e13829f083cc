"""Benchmarks of the exact LCM engine (kverify.engine): plain script, prints figures.

    python benchmarks/bench_engine.py [--quick]

1. events per second of AlgorithmOneAxis runs (FSYNC, SSYNC, ASYNC) on a small instance;
2. growth of the cost of exact positions along long runs: per-event time, largest expression
   DAG of a position, and the algebraic degree of positions at checkpoints;
3. the largest instance (m fixed points, k = 2) simulated to a stable final configuration
   within a minute, and the longest run (events) within a minute (small delta).
"""

from __future__ import annotations

import argparse
import random
import statistics
import sys
import time

from kverify.configuration import Configuration
from kverify.engine import simulate
from kverify.engine.exact import degree
from kverify.geometry import pt
from kverify.numbers import Q, parse_number


def instance(m: int, k: int, seed: int) -> Configuration:
    """m fixed points on two rows (asymmetric when m is odd), k robots per point, random grid."""
    fixed = [pt(6 * (i // 2) - 3 * (m // 2), 6 * (i % 2)) for i in range(m)]
    rng = random.Random(seed)
    cells = [pt(x, y) for x in range(-3 * m, 3 * m + 1) for y in range(-8, 15)]
    cells = [c for c in cells if c not in fixed]
    return Configuration(tuple(rng.sample(cells, k * m)), tuple(fixed), k)


def events_per_second(quick: bool) -> None:
    print("== 1. events per second (AlgorithmOneAxis, m=2, k=2, random frames) ==")
    c = instance(2, 2, 1)
    for sched in ("fsync", "ssync", "async"):
        ev, sec = 0, 0.0
        for seed in range(3 if quick else 10):
            r = simulate(c, "one-axis", scheduler=sched, seed=seed, max_events=5000)
            ev, sec = ev + r.events, sec + r.seconds
        print(f"{sched:6s} {ev:6d} events {sec:7.2f} s  -> {ev / sec:8.1f} events/s")


def growth(quick: bool) -> None:
    print("== 2. cost of exact positions along a run (ASYNC, delta = 1/50) ==")
    for m, k in ((2, 2), (3, 2)) if quick else ((2, 2), (3, 2), (4, 3)):
        c = instance(m, k, 2)
        r = simulate(c, "one-axis", scheduler="async", seed=3, delta=Q(1, 50),
                     max_events=2000 if quick else 6000, measure=True)
        costs, sizes = r.event_costs, r.sizes
        n = len(costs)
        print(f"m={m} k={k} n={c.n}: {r.events} events, final={r.final}, {r.seconds:.1f} s")
        for a in range(0, n, max(1, n // 5)):
            seg = costs[a:a + max(1, n // 5)]
            print(f"  events {a:5d}-{a + len(seg) - 1:5d}: median {1e3 * statistics.median(seg):7.2f}"
                  f" ms, max {1e3 * max(seg):8.2f} ms, largest position DAG {max(sizes[a:a + len(seg)])}")
        degs = _degrees(r.trace)
        print(f"  algebraic degree of positions at checkpoints: {degs}")


def _degrees(trace) -> list[tuple[int, int]]:
    moves = [e for e in trace["events"] if e["kind"] == "move"]
    out = []
    for idx in sorted({0, len(moves) // 4, len(moves) // 2, 3 * len(moves) // 4, len(moves) - 1}):
        if idx < 0 or idx >= len(moves):
            continue
        x, y = (parse_number(s) for s in moves[idx]["pos"])
        out.append((idx, max(degree(x), degree(y))))
    return out


def largest_within_a_minute(quick: bool) -> None:
    print("== 3. largest instance / longest run within a minute ==")
    limit = 20.0 if quick else 60.0
    best = None
    for m in (2, 3, 4, 5, 6, 8, 10):
        c = instance(m, 2, 4)
        t = time.perf_counter()
        r = simulate(c, "one-axis", scheduler="async", seed=1, max_events=2000 if m >= 10
                     else 50000)
        dt = time.perf_counter() - t
        print(f"  m={m:2d} k=2 n={c.n:2d}: final={r.final} stable={r.stable} events={r.events} "
              f"epochs={r.epochs} {dt:6.1f} s")
        if dt > limit:
            break
        best = (m, c.n, r.events, dt)
    print(f"  largest instance to a stable final configuration within {limit:.0f} s: m={best[0]}, "
          f"n={best[1]} ({best[2]} events, {best[3]:.1f} s)" if best else "  none")
    c = instance(3, 2, 5)
    budget = 500
    while True:
        r = simulate(c, "one-axis", scheduler="async", seed=2, delta=Q(1, 10000),
                     max_events=budget, p_reach=0.0, p_min=0.95, measure=True)
        print(f"  long run (m=3, k=2, delta=1/10000, stops at ~delta 95%): {r.events} events in "
              f"{r.seconds:.1f} s, final={r.final}, slowest event {max(r.event_costs):.2f} s, "
              f"largest position DAG {max(r.sizes)}")
        if r.seconds > limit or r.final or r.events < budget:
            break
        budget *= 2


def main() -> int:
    p = argparse.ArgumentParser()
    p.add_argument("--quick", action="store_true")
    a = p.parse_args()
    events_per_second(a.quick)
    growth(a.quick)
    largest_within_a_minute(a.quick)
    return 0


if __name__ == "__main__":
    sys.exit(main())
