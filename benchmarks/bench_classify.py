"""Benchmark: configurations classified per second by ``classify_all`` (all eight models).

Two workloads, both rational with n + m <= 8 (what the enumerator feeds the classifier):

* random: robots and fixed points drawn from a 9x9 integer grid (seeded, mostly asymmetric);
* symmetric: unions of orbits of the point groups of :mod:`kverify.classify.findings`
  (every configuration has a nontrivial symmetry, the slow path).

Run: ``python benchmarks/bench_classify.py [--count N]``. Prints one line per workload.
"""

from __future__ import annotations

import argparse
import random
import time
from itertools import islice

from kverify.classify import classify_all
from kverify.classify.findings import GROUPS, symmetric_instances
from kverify.configuration import Configuration
from kverify.geometry import pt


def random_configs(count: int, seed: int = 1) -> list[Configuration]:
    rnd = random.Random(seed)
    out = []
    while len(out) < count:
        m = rnd.randint(1, 3)
        n = rnd.randint(1, 8 - m)
        pts = rnd.sample([(x, y) for x in range(-4, 5) for y in range(-4, 5)], n + m)
        k = rnd.randint(1, 3)
        out.append(Configuration(robots=tuple(pt(*p) for p in pts[:n]),
                                 fixed=tuple(pt(*p) for p in pts[n:]), k=k))
    return out


def symmetric_configs(count: int) -> list[Configuration]:
    groups = [g for g in GROUPS if g != "C1"]
    every = list(islice(symmetric_instances(groups=groups, radius=2, max_points=8), 200_000))
    step = max(1, len(every) // count)
    return every[::step][:count]


def rate(configs: list[Configuration]) -> tuple[float, float]:
    """(per wall-clock second, per CPU second of this process): the CPU rate is what one
    core delivers when the machine is shared."""
    t, cpu = time.perf_counter(), time.process_time()
    for c in configs:
        classify_all(c)
    return (len(configs) / (time.perf_counter() - t),
            len(configs) / (time.process_time() - cpu))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--count", type=int, default=3000)
    args = ap.parse_args()
    for name, make in (("random", random_configs), ("symmetric", symmetric_configs)):
        cs = make(args.count)
        wall, cpu = rate(cs)
        print(f"{name:10s} {len(cs):6d} configurations  {wall:8.0f} classified/s wall, "
              f"{cpu:8.0f} per CPU second (1 core)")


if __name__ == "__main__":
    main()
