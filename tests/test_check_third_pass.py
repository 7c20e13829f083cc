"""Issue 17, third pass of the checker: memos and identity caches that must change no verdict.

``KVERIFY_LEGACY=check3`` selects the path before the pass (no move-event memo, no shared
positions in the engine, no per-configuration memo of AgreementOneAxis / circle status / final
test, no identity caches of records, events and ghosts). Every test compares the two paths on
the same instances: outcome, statuses, state counts, counterexample, plans. No test depends on
time (work is bounded by state counts).
"""

from __future__ import annotations

import pickle

import pytest

from kverify.algorithms.algorithm_one_axis import algorithm_one_axis
from kverify.check.decide import build_system
from kverify.check.explore import Options, _Search
from kverify.check.instances import REFERENCE
from kverify.check.robots import RobotSystem
from kverify.engine.frames import FLIP, IDENTITY, Frame
from kverify.engine.semantics import Event
from kverify.numbers import Q
from kverify.numbers.legacy import legacy


@pytest.fixture
def _both(legacy_pair):
    """Old path (check3) and current path, summarised to the counterexample's length."""
    return lambda *args, **kw: legacy_pair("check3", *args, detail="length", **kw)


def test_livelock_counterexample_same_as_before(_both):
    old, new = _both(REFERENCE["saturated-collinear"], "one-axis", "async")
    assert old == new
    assert new[0] == "counterexample" and new[1:3] == (4, 4)
    old, new = _both(REFERENCE["saturated-collinear"],
                     "one-axis-no-collision-avoidance", "async")
    assert old == new and new[0] == "counterexample"


def test_i2_async_prefix_same_as_before(_both):
    old, new = _both(REFERENCE["i2-k1"], "one-axis", "async", max_states=1500,
                     compare=False)
    assert old == new
    assert new[1] == 1500


def test_plans_with_and_without_the_configuration_memo(monkeypatch):
    """AgreementOneAxis, circle status and the final test are memoized per configuration up
    to translation: every robot's plan in both frames equals the plan computed without it."""
    cfg = REFERENCE["i2-k1"]
    system = build_system(cfg, "one-axis", "async")
    m = RobotSystem(system, cfg, "one-axis", goal=system.resolved.goal)
    s = _Search(m, Options(max_states=300))
    try:
        s.bfs()
    except BaseException as e:  # the budget stop
        assert type(e).__name__ == "_Stop"
    snaps = [system.snapshot(s.graph.state(u), i, fr) for u in range(len(s.graph))
             for i in range(cfg.n) for fr in (IDENTITY, FLIP)]
    new = [algorithm_one_axis(sn) for sn in snaps]
    monkeypatch.setenv("KVERIFY_LEGACY", "check3")
    old = [algorithm_one_axis(sn) for sn in snaps]
    assert len(snaps) == 1200
    for a, b in zip(old, new):
        assert a.reason == b.reason
        assert [c.dest for c in a.choices] == [c.dest for c in b.choices]


def test_event_and_frame_hashes_are_cached_but_not_pickled():
    e = Event("move", 1, frac=Q(1, 2), end=False)
    assert hash(e) == hash(Event("move", 1, frac=Q(1, 2), end=False))
    assert e == Event("move", 1, frac=Q(1, 2), end=False) and e != Event("move", 1, frac=Q(1))
    back = pickle.loads(pickle.dumps(e))
    assert back == e and "_hash" not in pickle.loads(pickle.dumps(e)).__dict__
    f = Frame(Q(2), FLIP.m)
    assert hash(f) == hash(Frame(Q(2), FLIP.m)) and f != FLIP
    assert "_hash" not in pickle.loads(pickle.dumps(f)).__dict__
    assert repr(e).startswith("Event(kind='move', robot=1")


def test_move_memo_keeps_the_engine_checks():
    cfg = REFERENCE["i4-k1"]
    system = build_system(cfg, "one-axis", "async")
    s0 = system.initial_state(cfg)
    look = system.apply(s0, Event("look", 0, IDENTITY, 0)).state
    bad = Event("move", 0, frac=Q(1, 1000), end=True)  # shorter than delta: not allowed
    from kverify.engine.semantics import SemanticsError
    for _ in range(2):  # the error is raised again (never memoized as a success)
        with pytest.raises(SemanticsError, match="non-rigid"):
            system.apply(look, bad)
    ok = Event("move", 0, frac=Q(1), end=True)
    a, b = system.apply(look, ok), system.apply(look, ok)
    assert a.state == b.state and a.state.robots[0].phase == "idle"


def test_legacy_reads_the_environment_on_every_call(monkeypatch):
    monkeypatch.delenv("KVERIFY_LEGACY", raising=False)
    assert not legacy("check3")
    monkeypatch.setenv("KVERIFY_LEGACY", "engine, check3")
    assert legacy("check3") and legacy("engine") and not legacy("check")
    monkeypatch.setenv("KVERIFY_LEGACY", "all")
    assert legacy("check")
    monkeypatch.delenv("KVERIFY_LEGACY")
    assert not legacy("check")


def test_move_events_are_memoized_per_robot_index_too(monkeypatch):
    """The move-event memo once keyed on the record alone: with symmetry reduction the same
    record object is robot 0 in one state and robot 1 in another, and its memoized events named
    the wrong robot (``SemanticsError: robot 1 has no path to move along`` on fat-j1-chain-k1
    under ASYNC). Both paths must now give the same graph."""
    from kverify.check.fat_properties import check_fat
    from kverify.check.instances import FAT
    from kverify.readings import Readings

    def run():
        r = check_fat(FAT["fat-j1-chain-k1"], "async", Readings(), delta=Q(1), max_states=2000,
                      compare=False)
        return type(r.outcome).__name__, r.states, sorted(r.statuses.items())

    monkeypatch.setenv("KVERIFY_LEGACY", "check3")
    old = run()
    monkeypatch.delenv("KVERIFY_LEGACY")
    new = run()
    assert new == old and new[1] == 903
