"""Issue 17, fifth pass of the checker: memos that must change no verdict.

``KVERIFY_LEGACY=check5`` selects the path before the pass: the candidate's next plan computed
at every end of a candidate's cycle (now only when ``n_k`` and ``D_j`` tie), the Look's segment
tests unmemoized (now memoized on the identity of hash-consed points). Every comparison runs
both paths on the same instance: outcome, statuses, both state counts and the counterexample
(property, kind, length, cycle start, reason, and the robots and kinds of its steps). No test
depends on time (work is bounded by state counts).
"""

from __future__ import annotations

import random

import pytest

from kverify.check.decide import build_system, check_instance
from kverify.check.explore import Options, _Search, check
from kverify.check.instances import FINDINGS, REFERENCE, SCALE
from kverify.check.progress import counts, measure
from kverify.check.robots import RobotSystem
from kverify.check.toy import TinyRobots, TwoPhaseCommit
from kverify.geometry import Point, pt, segments_intersect
from kverify.numbers import Q


def _steps(cex):
    return tuple((getattr(s.action, "kind", None), getattr(s.action, "robot", None))
                 for s in cex.path)


def _summary(r):
    cex = r.counterexample
    return (r.outcome, r.states, r.states_without_reduction, sorted(r.statuses.items()),
            None if cex is None else (cex.property, cex.kind, cex.length, cex.cycle_start,
                                      cex.reason, _steps(cex)))


def _both(monkeypatch, *args, **kw):
    monkeypatch.setenv("KVERIFY_LEGACY", "check5")
    old = _summary(check_instance(*args, **kw))
    monkeypatch.delenv("KVERIFY_LEGACY")
    new = _summary(check_instance(*args, **kw))
    return old, new


def test_i4_async_both_runs_same_as_before(monkeypatch):
    old, new = _both(monkeypatch, REFERENCE["i4-k1"], "one-axis", "async")
    assert old == new
    assert new[:3] == ("verified", 3270, 6461)


@pytest.mark.parametrize("scheduler", ["fsync", "ssync"])
def test_i4_rounds_same_as_before(monkeypatch, scheduler):
    old, new = _both(monkeypatch, REFERENCE["i4-k1"], "one-axis", scheduler)
    assert old == new
    assert new[1:3] == {"fsync": (169, 315), "ssync": (276, 529)}[scheduler]


@pytest.mark.parametrize("key", ["i3-k1", "i4b-k1"])
def test_other_reference_instances_same_as_before(monkeypatch, key):
    """Every reference instance under ASYNC (i4b-k1 cut at 3,000 states per run)."""
    kw = {"max_states": 3000} if key == "i4b-k1" else {}
    old, new = _both(monkeypatch, REFERENCE[key], "one-axis", "async", **kw)
    assert old == new


@pytest.mark.parametrize("key,alg_sched", FINDINGS)
def test_committed_findings_same_as_before(monkeypatch, key, alg_sched):
    """The committed counterexamples (kverify.check.instances.FINDINGS): the same
    counterexample, step for step, with the same reason (the progress-measure finding of
    saturated-collinear goes through the lazy progress test)."""
    alg, sched = alg_sched
    old, new = _both(monkeypatch, REFERENCE[key], alg, sched)
    assert old == new and new[0] == "counterexample"


def test_livelock_without_progress_measure_same_as_before(monkeypatch):
    old, new = _both(monkeypatch, REFERENCE["saturated-collinear"], "one-axis", "async",
                     progress_measure=False)
    assert old == new
    assert new[0] == "counterexample" and new[4][1] == "livelock"


def test_i2_async_prefix_same_as_before(monkeypatch):
    old, new = _both(monkeypatch, REFERENCE["i2-k1"], "one-axis", "async", max_states=3000,
                     compare=False)
    assert old == new
    assert new[1] == 3000


def test_n4_async_prefix_same_as_before(monkeypatch):
    """n = 4 (algebraic points beyond the rationals: the segment memo's main use)."""
    old, new = _both(monkeypatch, SCALE["n4-m2-k2"], "one-axis", "async", max_states=1500,
                     compare=False)
    assert old == new
    assert new[1] == 1500


def test_fat_async_same_as_before(monkeypatch):
    from kverify.check.fat_properties import check_fat
    from kverify.check.instances import FAT
    from kverify.readings import Readings

    def run():
        r = check_fat(FAT["fat-j1-chain-k1"], "async", Readings(), delta=Q(1), max_states=2000,
                      compare=False)
        return type(r.outcome).__name__, r.states, sorted(r.statuses.items())

    monkeypatch.setenv("KVERIFY_LEGACY", "check5")
    old = run()
    monkeypatch.delenv("KVERIFY_LEGACY")
    assert run() == old


def test_toy_models_unchanged(monkeypatch):
    """The core's pinned counts (the pass changes only the robot model's memos)."""
    for legacy in ("check5", None):
        if legacy:
            monkeypatch.setenv("KVERIFY_LEGACY", legacy)
        else:
            monkeypatch.delenv("KVERIFY_LEGACY")
        assert check(TwoPhaseCommit(3)).states == 288
        assert check(TwoPhaseCommit(5), symmetry=True).states == 314
        r = check(TinyRobots(6, 3))
        assert r.outcome.name in ("verified", "counterexample")


def _explored(key: str, n: int, scheduler: str = "async") -> tuple:
    cfg = REFERENCE.get(key) or SCALE[key]
    system = build_system(cfg, "one-axis", scheduler)
    m = RobotSystem(system, cfg, "one-axis", goal=system.resolved.goal)
    s = _Search(m, Options(max_states=n, symmetry=True))
    try:
        s.bfs()
    except BaseException as e:  # the budget stop
        assert type(e).__name__ == "_Stop"
    return system, m, [s.graph.state(i) for i in range(len(s.graph))]


def test_counts_are_the_first_two_components_of_measure():
    system, m, states = _explored("i2-k1", 400)
    checked = 0
    for s in states:
        for i in range(len(s.robots)):
            for f in system.fixed:
                dest = s.robots[i].dest
                assert counts(system, s, f) == measure(system, s, i, f, dest)[:2]
                checked += 1
    assert checked >= 1600


def test_segment_memo_equals_the_exact_test():
    """Memoized on point identity: equal answers for shared and for unshared equal points."""
    system = build_system(REFERENCE["i4-k1"], "one-axis", "async")
    meet = system.segments_meet()
    rng = random.Random(5)
    pool = [pt(rng.randrange(-4, 5), rng.randrange(-4, 5)) for _ in range(12)]
    pool.append(Point(Q(1, 2), Q(3, 2)))
    for _ in range(3000):
        a, b, c, d = (rng.choice(pool) for _ in range(4))
        want = segments_intersect(a, b, c, d)
        assert meet(a, b, c, d) == want
        assert meet(a, b, c, d) == want  # a hit
        copy = [Point(p.x, p.y) for p in (a, b, c, d)]  # equal, not identical: a miss
        assert meet(*copy) == want
