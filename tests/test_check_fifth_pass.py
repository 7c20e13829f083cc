"""Issue 17, fifth pass of the checker: memos that must change no verdict.

``KVERIFY_LEGACY=check5`` selects the path before the pass: the Look's segment tests
(``path_issues``) unmemoized; the fifth pass memoizes them on the identity of the checker's
hash-consed points. Every comparison runs
both paths on the same instance: outcome, statuses, both state counts and the counterexample
(property, kind, length, cycle start, reason, and the robots and kinds of its steps). No test
depends on time (work is bounded by state counts).
"""

from __future__ import annotations

import random

import pytest

from kverify.check.decide import build_system
from kverify.check.explore import Options, _Search, check
from kverify.check.instances import FINDINGS, REFERENCE, SCALE
from kverify.check.robots import RobotSystem
from kverify.check.toy import TinyRobots, TwoPhaseCommit
from kverify.geometry import Point, pt, segments_intersect
from kverify.numbers import Q, sqrt


@pytest.fixture
def _both(legacy_pair):
    """Old path (check5) and current path, summarised to the counterexample's path."""
    return lambda *args, **kw: legacy_pair("check5", *args, detail="path", **kw)


@pytest.mark.parametrize("key", ["i3-k1", "i4b-k1"])
def test_other_reference_instances_same_as_before(_both, key):
    """The other reference instances under ASYNC (cut at 2,000 states per run)."""
    kw = {"max_states": 2000}
    old, new = _both(REFERENCE[key], "one-axis", "async", **kw)
    assert old == new


@pytest.mark.parametrize("key,alg_sched", FINDINGS)
def test_committed_findings_same_as_before(_both, key, alg_sched):
    """The committed counterexamples (kverify.check.instances.FINDINGS): the same
    counterexample, step for step, with the same reason."""
    alg, sched = alg_sched
    old, new = _both(REFERENCE[key], alg, sched)
    assert old == new and new[0] == "counterexample"


def test_livelock_without_progress_measure_same_as_before(_both):
    old, new = _both(REFERENCE["saturated-collinear"], "one-axis", "async",
                     progress_measure=False)
    assert old == new
    assert new[0] == "counterexample" and new[4][1] == "livelock"


def test_i2_async_prefix_same_as_before(_both):
    old, new = _both(REFERENCE["i2-k1"], "one-axis", "async", max_states=3000,
                     compare=False)
    assert old == new
    assert new[1] == 3000


def test_n4_async_prefix_same_as_before(_both):
    """n = 4 (algebraic points beyond the rationals: the segment memo's main use)."""
    old, new = _both(SCALE["n4-m2-k2"], "one-axis", "async", max_states=1500,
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


def test_segment_memo_equals_the_exact_test():
    """Memoized on point identity: equal answers for shared and for unshared equal points."""
    system = build_system(REFERENCE["i4-k1"], "one-axis", "async")
    meet = system.segments_meet()
    rng = random.Random(5)
    pool = [pt(rng.randrange(-4, 5), rng.randrange(-4, 5)) for _ in range(12)]
    pool.append(Point(Q(1, 2), Q(3, 2)))
    # algebraic points (the memoized path; rational ones are tested directly)
    pool += [Point(sqrt(Q(2)), Q(1)), Point(Q(0), sqrt(Q(2))), Point(sqrt(Q(8)), sqrt(Q(2))),
             Point(-sqrt(Q(2)), -Q(1)), Point(sqrt(Q(3)), Q(0)), Point(Q(1) + sqrt(Q(2)), Q(2))]
    for _ in range(3000):
        a, b, c, d = (rng.choice(pool) for _ in range(4))
        want = segments_intersect(a, b, c, d)
        assert meet(a, b, c, d) == want
        assert meet(a, b, c, d) == want  # a hit
        copy = [Point(p.x, p.y) for p in (a, b, c, d)]  # equal, not identical: a miss
        assert meet(*copy) == want


def test_premises_of_the_ample_set_argument():
    """docs/modelcheck.md, fifth pass: with the static dependency relation of the LCM events
    (a Look reads every position, a Move writes its robot's), the only ample set satisfying C1
    is the whole enabled set. The argument rests on three facts, checked here on every state of
    the i4-k1 and i2-k1 ASYNC explorations: (P1) a robot that has looked can always end its
    cycle at its destination (``move``, frac 1, end); (P2) an idle robot can always Look; (P3)
    the dependency is real: some Look plans another destination after another robot's Move
    (on i3-k1; on the first 3,000 states of i4-k1 and 2,000 of i2-k1 no idle robot's
    destinations change by another robot's Move, see the docs)."""
    real = 0
    for key in ("i4-k1", "i2-k1", "i3-k1"):
        system, m, states = _explored(key, 400)
        assert len(states) == 400
        for s in states:
            acts = m.actions(s)
            for i, r in enumerate(s.robots):
                mine = [a for a in acts if a.robot == i]
                if r.phase == "idle":
                    assert mine and all(a.kind == "look" for a in mine)  # P2
                else:
                    assert any(a.kind == "move" and a.end and a.frac == 1 for a in mine)  # P1
            for a in acts:
                if a.kind != "move":
                    continue
                t = m.next_state(s, a)
                for j, r in enumerate(s.robots):
                    if j != a.robot and r.phase == "idle" and t.robots[j].phase == "idle":
                        before = {m.system.plan(s, j, f)[1] for f in m.frames}
                        after = {m.system.plan(t, j, f)[1] for f in m.frames}
                        real += before != after  # P3
    assert real > 0
