"""End-to-end runs of the Chapter 3 algorithms on small grids (fast subset; the full sweeps are
``kverify sweep``, see docs/findings-engine.md)."""

from __future__ import annotations

import itertools

import pytest

from kverify.algorithms import Snapshot, get_algorithm
from kverify.configuration import Configuration
from kverify.engine import simulate
from kverify.engine.sweep import configurations, grid_points
from kverify.geometry import pt
from kverify.numbers import sign

F2 = (pt(-3, 0), pt(3, 0))


def test_grid_one_axis_all_schedulers():
    """Theorem 3.5.10 on every solvable placement of 2 robots on a 3x2 grid (k = 1, m = 2),
    FSYNC, SSYNC and two seeded ASYNC adversaries: stable final, no safety finding."""
    classes = set()
    for c, cls in configurations(F2, 1, grid_points("-1:1:1,0:1:1")):
        classes.add(cls)
        for sched, seed in (("fsync", 0), ("ssync", 1), ("async", 2), ("async", 3)):
            r = simulate(c, "one-axis", scheduler=sched, seed=seed, max_events=2000)
            assert r.stable and not r.collisions, (c, sched, seed, r.stopped)
    assert {"I2", "I3", "I4"} <= classes


def test_two_candidates_stay_in_their_half_planes():
    # I5-like symmetric pair for the axis target (0, 6); k = 2 halves saturated
    F = (pt(-3, 0), pt(3, 0), pt(0, 6))
    R = [pt(-4, 0), pt(-2, 0), pt(2, 0), pt(4, 0), pt(-2, 9), pt(2, 9)]
    algo = get_algorithm("one-axis")
    for me in (4, 5):
        s = Snapshot(tuple(r - R[me] for r in R), me, tuple(f - R[me] for f in F), 2)
        plan = algo(s)
        assert not plan.is_stay()
        for ch in plan.choices:
            gx = ch.dest.x + R[me].x
            assert sign(gx) * sign(R[me].x) >= 0          # never crosses the y-axis


def test_kepf_reaches_fixed_points():
    c = Configuration((pt(0, 5), pt(1, 7), pt(-2, 3), pt(4, -1)), F2, 2)
    for sched, seed in (("fsync", 0), ("async", 1)):
        r = simulate(c, "kepf", scheduler=sched, seed=seed, max_events=4000)
        assert r.stable and not r.collisions, (sched, r.stopped)


@pytest.mark.parametrize("algorithm, robots", [
    ("surplus", (pt(0, 5), pt(1, 7), pt(-2, 3))),          # n = 3 > km = 2
    ("slack", (pt(0, 5), pt(1, 7), pt(-2, 3))),            # k = 2: n = 3 < km = 4
])
def test_surplus_and_slack(algorithm, robots):
    k = 1 if algorithm == "surplus" else 2
    c = Configuration(robots, F2, k)
    for sched, seed in (("ssync", 0), ("async", 1)):
        r = simulate(c, algorithm, scheduler=sched, seed=seed, max_events=3000)
        assert r.stable and not r.collisions, (algorithm, sched, r.stopped)


@pytest.mark.slow
def test_grid_one_axis_k2_exhaustive():
    for c, cls in configurations(F2, 2, grid_points("-1:1:1,0:2:1")):
        for sched, seed in (("fsync", 0), ("ssync", 1), ("async", 2)):
            r = simulate(c, "one-axis", scheduler=sched, seed=seed, max_events=4000)
            assert r.stable and not r.collisions, (c, sched, seed, r.stopped)
