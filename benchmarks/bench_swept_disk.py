"""Benchmark of the exact swept-disk collision test of fat robots (issue 12): plain script.

    PYTHONPATH=$PWD python benchmarks/bench_swept_disk.py [--quick]

1. the predicates alone: ``segment_point_closer`` (a moving disk against a standing one) and
   ``segments_closer`` (two moving capsules under ASYNC), per call, on rational coordinates and
   on quadratic coordinates (the positions on circles of radius ``1/sin(pi/k)``);
2. per event of a run: the same run (``fat-one-axis``, a plug-in that moves the lowest robot
   straight up) with the fat safety checks and with the point-robot checks instead, so the
   difference is the extra cost of the swept-disk tests per event over the point tests (n
   robots: n - 1 point-segment tests per move, n - 1 segment pairs per Look).

Work is bounded by counts (``--quick`` for fewer repetitions); times are wall clock on this
machine and only describe it.
"""

from __future__ import annotations

import argparse
import time
from functools import cmp_to_key
from dataclasses import replace

from kverify.algorithms import Plan, Snapshot
from kverify.configuration import Configuration
from kverify.engine.adversary import RandomAdversary
from kverify.engine.simulation import run_system
from kverify.engine.safety import segment_point_closer, segments_closer
from kverify.engine.semantics import System
from kverify.geometry import Point, pt
from kverify.geometry.radii import rho_fat
from kverify.models.spec import model_spec
from kverify.numbers import Q, sign


def _per_call(fn, args, reps: int) -> float:
    t = time.perf_counter()
    for _ in range(reps):
        for a in args:
            fn(*a)
    return (time.perf_counter() - t) / (reps * len(args))


def predicates(quick: bool) -> None:
    print("== 1. the exact predicates, per call ==")
    reps = 200 if quick else 2000
    rat = [((pt(Q(3, 2), -10), pt(Q(3, 2), 2)), pt(0, 0), 4),
           ((pt(0, 0), pt(7, 3)), pt(Q(5, 2), Q(9, 4)), 4),
           ((pt(-4, 1), pt(4, 1)), pt(0, -5), 4)]
    rho = rho_fat(3)                        # 2*sqrt(3)/3: quadratic coordinates
    quad = [((pt(0, 0), Point(rho, rho)), Point(rho / 2, Q(1)), 4),
            ((Point(rho, Q(0)), Point(Q(0), rho)), pt(3, 3), 4)]
    seg_r = [((pt(0, 0), pt(0, 5)), (pt(2, 0), pt(2, 5)), 4),
             ((pt(0, 0), pt(4, 4)), (pt(0, 4), pt(4, 0)), 4),
             ((pt(0, 0), pt(1, 9)), (pt(5, 0), pt(8, 1)), 4)]
    seg_q = [((pt(0, 0), Point(rho, rho)), (Point(Q(3), rho), pt(5, 5)), 4)]
    for name, fn, args in (("segment_point_closer, rational", segment_point_closer, rat),
                           ("segment_point_closer, quadratic", segment_point_closer, quad),
                           ("segments_closer, rational", segments_closer, seg_r),
                           ("segments_closer, quadratic", segments_closer, seg_q)):
        print(f"{name:34s} {1e6 * _per_call(fn, args, reps):8.1f} us/call")


def _up(s: Snapshot) -> Plan:
    """The lowest robot moves up by 3 (ties: the leftmost)."""
    me = s.robots[s.me]
    low = min(s.robots, key=cmp_to_key(lambda p, q: sign(p.y - q.y) or sign(p.x - q.x)))
    if low == me:
        return Plan.move([Point(Q(0), Q(3))], "lowest: up")
    return Plan.stay("wait")


def per_event(quick: bool) -> None:
    print("== 2. per event of a run (fat-one-axis, ASYNC, 200 events) ==")
    spec = model_spec("fat-one-axis")
    point = replace(spec, fat=False)      # the same run without the fat safety checks
    for n in ((4, 8) if quick else (4, 8, 16)):
        robots = tuple(pt(3 * i, (i * 7) % 5 - 20) for i in range(n))
        c = Configuration(robots, (pt(0, 60), pt(0, -60)), 1)
        out = []
        for s in (spec, point):
            system = System(c.fixed, c.k, _up, s, Q(1, 10), "async")
            best = None
            for _ in range(1 if quick else 3):
                t = time.perf_counter()
                r = run_system(system, c, RandomAdversary(5), 200, "uniform", {"algorithm": "up"})
                dt = (time.perf_counter() - t) / r.events
                best = dt if best is None or dt < best else best
            out.append((best, r))
        (fat_t, fr), (pt_t, _) = out
        issues = sum(1 for x in fr.collisions if x["kind"].startswith("disk"))
        print(f"n={n:2d}: {1e6 * fat_t:8.1f} us/event with swept disks, {1e6 * pt_t:8.1f} "
              f"us/event without -> {1e6 * (fat_t - pt_t):7.1f} us/event for the disk tests "
              f"({fr.events} events, {issues} disk issues)")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    a = ap.parse_args()
    predicates(a.quick)
    per_event(a.quick)


if __name__ == "__main__":
    main()
