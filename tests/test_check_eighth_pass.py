"""Issue 17, eighth pass of the checker: changes of how a successor is built, none of a value.

``KVERIFY_LEGACY=check8`` selects the path before the pass. Every comparison runs both paths on
the same instance: outcome, statuses, both state counts and the counterexample (property, kind,
length, cycle start, reason, and the robots and kinds of its steps); the direct comparisons
also read every stored state field by field (counters, records with their reasons, the ghost),
the search tree and the successor rows. No test depends on time (work is bounded by state
counts).
"""

from __future__ import annotations

import pytest

from kverify.check.decide import build_system
from kverify.check.explore import Options, _Search, check
from kverify.check.instances import FINDINGS, NO_AXIS, REFERENCE, SCALE
from kverify.check.robots import RobotSystem
from kverify.check.toy import TinyRobots, TwoPhaseCommit
from kverify.numbers import Q


@pytest.fixture
def _both(legacy_pair):
    """Old path (check8) and current path, summarised to the counterexample's path
    (``run=``: another checker than ``check_instance``, see tests/conftest.py)."""
    return lambda *args, **kw: legacy_pair("check8", *args, detail="path", **kw)


def _fields(s):
    """Every field of a stored state, the records with their reasons (``RobotState`` equality
    ignores the reason)."""
    d = {k: v for k, v in s.__dict__.items() if not k.startswith("_")}
    d["robots"] = tuple((r, r.reason) for r in s.robots)
    return type(s).__name__, sorted(d.items(), key=lambda kv: kv[0])


def _graph(monkeypatch, legacy, cfg, scheduler, n, **kw):
    if legacy:
        monkeypatch.setenv("KVERIFY_LEGACY", legacy)
    else:
        monkeypatch.delenv("KVERIFY_LEGACY", raising=False)
    system = build_system(cfg, "one-axis", scheduler)
    m = RobotSystem(system, cfg, "one-axis", goal=system.resolved.goal, **kw)
    s = _Search(m, Options(max_states=n, symmetry=True))
    try:
        s.bfs()
    except BaseException as e:  # the budget stop
        assert type(e).__name__ == "_Stop"
    g = s.graph
    states = [_fields(g.state(i)) for i in range(len(g))]
    rows = [sorted((v, len(acts)) for v, acts in g.succ[u].items()) for u in range(len(g))]
    return (m, states, list(g.parent), list(g.depth), [repr(a) for a in g.via], rows,
            s.generated, s.cex)


@pytest.mark.parametrize("key,n", [("i2-k1", 3000), ("i4-k1", 4000), ("n4-m2-k2", 1500)])
def test_stored_states_field_by_field_same_as_before(monkeypatch, key, n):
    """The same states in the same order with every field equal (counters, cycles, epochs,
    records and reasons, ghost), the same tree, the same successor rows, the same number of
    transitions; and the fused Move is the path taken (else nothing is compared)."""
    cfg = REFERENCE.get(key) or SCALE[key]
    old = _graph(monkeypatch, "check8", cfg, "async", n)
    new = _graph(monkeypatch, None, cfg, "async", n)
    assert old[0]._fused_moves is None and new[0]._fused_moves
    assert old[1:] == new[1:]
    assert new[6] > len(new[1])  # transitions beyond the tree edges


def test_no_progress_measure_states_same_as_before(monkeypatch):
    """Without the ghost (plain engine states)."""
    cfg = REFERENCE["i2-k1"]
    old = _graph(monkeypatch, "check8", cfg, "async", 1500, progress_measure=False)
    new = _graph(monkeypatch, None, cfg, "async", 1500, progress_measure=False)
    assert new[0]._fused_moves and old[1:] == new[1:]


def test_fused_move_is_the_engine_step(monkeypatch):
    """On every move of the stored states of a 600-state i2-k1 exploration and a 400-state n4
    one: the fused step gives the old path's successor (every field) and the same findings."""
    monkeypatch.delenv("KVERIFY_LEGACY", raising=False)
    for key, n in (("i2-k1", 600), ("n4-m2-k2", 400)):
        cfg = REFERENCE.get(key) or SCALE[key]
        m, states = _graph(monkeypatch, None, cfg, "async", n)[:2]
        system = m.system
        s = _Search(m, Options(max_states=n, symmetry=True))
        try:
            s.bfs()
        except BaseException:
            pass
        moves = 0
        for i in range(len(s.graph)):
            st = s.graph.state(i)
            for a in m.actions(st):
                if a.kind != "move":
                    continue
                fused = m._apply_move_fused(st, a)
                step = system.apply(st, a)
                t = m._update_ghost(st, a, m._intern_changed(st, m._share_points(st, step.state)))
                assert fused is not None
                assert _fields(fused[0]) == _fields(t)
                assert fused[1] == list(step.issues)
                assert all(x is y for x, y in zip(fused[0].robots, t.robots))
                moves += 1
        assert moves > 100


@pytest.mark.parametrize("key", ["i3-k1", "i4b-k1"])
def test_other_reference_instances_same_as_before(_both, key):
    old, new = _both(REFERENCE[key], "one-axis", "async", max_states=2000)
    assert old == new


@pytest.mark.parametrize("key,alg_sched", FINDINGS)
def test_committed_findings_same_as_before(_both, key, alg_sched):
    """The committed counterexamples: the same counterexample, step for step, same reason."""
    alg, sched = alg_sched
    old, new = _both(REFERENCE[key], alg, sched)
    assert old == new and new[0] == "counterexample"


def test_livelock_without_progress_measure_same_as_before(_both):
    old, new = _both(REFERENCE["saturated-collinear"], "one-axis", "async",
                     progress_measure=False)
    assert old == new
    assert new[0] == "counterexample" and new[4][1] == "livelock"


def test_i2_async_prefix_same_as_before(_both):
    old, new = _both(REFERENCE["i2-k1"], "one-axis", "async", max_states=4000,
                     compare=False)
    assert old == new
    assert new[1] == 4000


def test_n4_async_prefix_same_as_before(_both):
    old, new = _both(SCALE["n4-m2-k2"], "one-axis", "async", max_states=2000,
                     compare=False)
    assert old == new
    assert new[1] == 2000


def test_mirror_adversary_same_as_before(_both):
    old, new = _both(REFERENCE["i5-odd-k1"], "one-axis", symmetric_adversary=True,
                     depth=2)
    assert old == new


def test_fat_async_same_as_before(_both):
    from kverify.check.fat_properties import check_fat
    from kverify.check.instances import FAT
    from kverify.readings import Readings

    old, new = _both(FAT["fat-j1-chain-k1"], "async", Readings(), run=check_fat, delta=Q(1),
                     max_states=2000, compare=False)
    assert old == new


def test_no_axis_same_as_before(_both):
    from kverify.check.no_axis_properties import check_no_axis

    old, new = _both(NO_AXIS["na-fmult-p11-k1"], "async", run=check_no_axis, delta=Q(1),
                     max_states=600)
    assert old == new


@pytest.mark.parametrize("model,kw,states", [(lambda: TwoPhaseCommit(3), {}, 288),
                                             (lambda: TwoPhaseCommit(5), {"symmetry": True}, 314),
                                             (lambda: TinyRobots(6, 3), {}, None)])
def test_toy_models_unchanged(_both, model, kw, states):
    """The core's pinned counts, on both paths."""
    old, new = _both(model(), run=check, **kw)
    assert old == new
    if states is None:
        assert new[0] in ("verified", "counterexample")
    else:
        assert new[1] == states


def _c21():
    """The class c2.1 of the 3x3 grid family (n = 2, m = 2, k = 1) placed with the y-axis along
    (2, 1): under SSYNC its coordinates leave the quadratic normal form within a few rounds."""
    from kverify.enumerate.instances import enumerated_instances

    return next(c for name, c in enumerated_instances("square", 3, 2, 2, 1, orient=True,
                                                       similar=True)
                if "c2.1-axis(2,1)" in name)


def test_grid_class_ssync_same_as_before(_both):
    """Where the slim plans act (destinations beyond the quadratic normal form)."""
    old, new = _both(_c21(), "one-axis", "ssync", max_states=300, compare=False)
    assert old == new and new[1] == 300


def test_slim_plans_are_the_algorithms_values(monkeypatch):
    """Every plan the memo keeps after 300 SSYNC states of c2.1 and 400 ASYNC states of n4: the
    same reason, lights and choice reasons as the algorithm's own plan, and each local
    destination equal (exactly) to the algorithm's and mapped to the same global destination;
    the slim plan of a plan with a destination beyond the quadratic normal form is a new,
    equal plan, and there are such plans (else the test compares nothing)."""
    from kverify.check.memo import _slim_plan, cheap_hash

    monkeypatch.delenv("KVERIFY_LEGACY", raising=False)
    for cfg, sched, n in ((_c21(), "ssync", 300), (SCALE["n4-m2-k2"], "async", 400)):
        system = build_system(cfg, "one-axis", sched)
        m = RobotSystem(system, cfg, "one-axis", goal=system.resolved.goal)
        s = _Search(m, Options(max_states=n, symmetry=True))
        try:
            s.bfs()
        except BaseException as e:  # the budget stop
            assert type(e).__name__ == "_Stop"
        replaced = 0
        for i in range(min(len(s.graph), 150)):
            st = s.graph.state(i)
            for j in range(len(st.robots)):
                for fr in m.frames:
                    plan, dests = system.plan(st, j, fr)
                    own = system.algorithm(system.snapshot(st, j, fr))
                    assert plan == own and plan.reason == own.reason
                    for c, o, d in zip(plan.choices, own.choices, dests):
                        assert c.dest == o.dest and c.reason == o.reason and c.light == o.light
                        assert fr.to_global(st.robots[j].pos, c.dest) == d
                    slim = _slim_plan(own, fr, st.robots[j].pos, dests)
                    assert slim == own
                    replaced += slim is not own
                    assert (slim is own) == all(cheap_hash(o.dest.x) and cheap_hash(o.dest.y)
                                                for o in own.choices)
        assert replaced > 0

