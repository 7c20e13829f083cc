"""The LCM engine: frames, snapshots, schedulers, non-rigid moves, safety checks, replay."""

from __future__ import annotations

import json

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from kverify.algorithms import Plan, Snapshot, get_algorithm
from kverify.configuration import Configuration
from kverify.engine import (FLIP, IDENTITY, Event, Frame, SemanticsError, State, System,
                            frame_family, replay, simulate)
from kverify.engine.frames import PYTHAGOREAN, random_frame
from kverify.engine.snapshot import take_snapshot, visible
from kverify.engine.state import RobotState
from kverify.models.spec import model_spec
from kverify.geometry import Point, norm2, pt
from kverify.numbers import Q, sign

ONE_AXIS = get_algorithm("one-axis")
F2 = (pt(-3, 0), pt(3, 0))

coords = st.integers(-6, 6)
points = st.tuples(coords, coords).map(lambda t: pt(*t))


def _config(robots, fixed=F2, k=None):
    return Configuration(tuple(robots), tuple(fixed), k or len(robots) // len(fixed))


# -- frames and snapshots ---------------------------------------------------------------------
@settings(max_examples=40, deadline=None)
@given(st.lists(points, min_size=2, max_size=4, unique=True), st.integers(0, 3),
       st.integers(0, 10 ** 6))
def test_plan_is_frame_invariant(robots, i, seed):
    """Section 1.2.3: the plan mapped back is the same whatever one-axis frame the adversary
    picks (translation to the robot, any positive scale, x-flip)."""
    import random

    i = i % len(robots)
    fixed = (pt(-3, 0), pt(3, 0))
    sysm = System(fixed, 1, ONE_AXIS)
    s0 = State(tuple(RobotState(p) for p in robots))
    ref_plan, ref = sysm.plan(s0, i, IDENTITY)
    rng = random.Random(seed)
    for fr in frame_family("one-axis") + [random_frame("one-axis", rng) for _ in range(2)]:
        plan, dests = sysm.plan(s0, i, fr)
        assert sorted(map(tuple, (d.strs() for d in dests))) == \
            sorted(map(tuple, (d.strs() for d in ref)))
        assert plan.reason == ref_plan.reason


@settings(max_examples=30, deadline=None)
@given(st.lists(points, min_size=1, max_size=5, unique=True), st.integers(0, 10 ** 6))
def test_snapshot_maps_back_for_any_no_axis_frame(robots, seed):
    import random

    rng = random.Random(seed)
    fr = random_frame("no-axis", rng)
    snap = take_snapshot(robots, None, 0, F2, 1, model_spec("no-axis"), fr)
    back = sorted(tuple(fr.to_global(robots[0], p).strs()) for p in snap.robots)
    assert back == sorted(tuple(p.strs()) for p in robots)
    assert snap.robots[snap.me] == Point(Q(0), Q(0))


def test_frame_validation_and_families():
    with pytest.raises(ValueError):
        Frame(Q(1), (Q(1), Q(1), Q(0), Q(1)))
    assert all(f.preserves_y() for f in frame_family("one-axis"))
    assert not all(f.preserves_y() for f in frame_family("no-axis"))
    c, s = PYTHAGOREAN[0]
    assert c * c + s * s == 1


def test_obstructed_visibility_and_zero_knowledge():
    R = [pt(0, 0), pt(1, 0), pt(2, 0)]
    m = model_spec("opaque-zero")
    assert not visible(R, 0, 2, m) and visible(R, 1, 2, m)
    snap = take_snapshot(R, None, 0, (pt(3, 0), pt(0, 5)), 1, m, IDENTITY)
    assert len(snap.robots) == 2 and snap.fixed == (pt(0, 5),)
    fat = model_spec("fat-opaque")
    assert not visible([pt(0, 0), pt(Q(1, 2), Q(9, 10)), pt(1, 2)], 0, 2, fat)
    assert visible([pt(0, 0), pt(5, 5), pt(1, 2)], 0, 2, fat)


def test_lights_persist_and_are_seen():
    sysm = System(F2, 1, lambda s: Plan.stay("x", light="red"), model_spec("opaque-zero-lights"))
    c = Configuration((pt(0, 1), pt(5, 5)), F2, 1, lights=("blue", "blue"))
    s = sysm.initial_state(c)
    s = sysm.apply(s, Event("look", 0, IDENTITY, 0)).state
    assert s.robots[0].light == "red"
    snap = sysm.snapshot(s, 1, IDENTITY)
    assert sorted(snap.lights) == ["blue", "red"]


# -- schedulers and non-rigid moves ---------------------------------------------------------
def _sys(sched, algo=ONE_AXIS, delta=Q(1, 10)):
    return System(F2, 1, algo, model_spec("one-axis"), delta, sched)


def test_fsync_all_look_before_anyone_moves():
    c = _config([pt(0, 5), pt(1, 7)])
    sysm = _sys("fsync")
    s = sysm.initial_state(c)
    kinds = []
    for _ in range(4):
        ev = sysm.enabled_events(s)[0]
        kinds.append(ev.kind)
        s = sysm.apply(s, ev).state
    assert kinds == ["look", "look", "move", "move"] and s.rounds == 1 and s.epochs == 1


def test_ssync_go_and_subsets():
    sysm = _sys("ssync")
    s = sysm.initial_state(_config([pt(0, 5), pt(1, 7)]))
    s = sysm.apply(s, Event("look", 1, IDENTITY, 0)).state
    assert [e.kind for e in sysm.enabled_events(s)] == ["go"]
    with pytest.raises(SemanticsError):
        sysm.apply(s, Event("look", 0, IDENTITY, 0))      # increasing order within a round
    s = sysm.apply(s, Event("go")).state
    assert all(e.kind == "move" and e.robot == 1 for e in sysm.enabled_events(s))


def test_non_rigid_rule_is_exact():
    sysm = _sys("async", delta=Q(1, 2))
    s = sysm.initial_state(_config([pt(0, 5), pt(1, 7)]))
    s = sysm.apply(s, Event("look", 0, IDENTITY, 0)).state
    L2 = norm2(s.robots[0].dest - s.robots[0].start)
    tiny = Q(1, 1000)
    assert sign(tiny * tiny * L2 - Q(1, 4)) < 0
    with pytest.raises(SemanticsError):
        sysm.apply(s, Event("move", 0, frac=tiny, end=True))
    mid = sysm.apply(s, Event("move", 0, frac=tiny, end=False)).state   # visible, not ended
    assert mid.robots[0].phase == "moving"
    for ev in sysm.enabled_events(mid):
        if ev.robot == 0 and ev.end:
            assert sysm.may_end(mid.robots[0], ev.frac)


@settings(max_examples=15, deadline=None)
@given(st.integers(0, 10 ** 6), st.sampled_from(["fsync", "ssync", "async"]))
def test_random_runs_respect_delta(seed, sched):
    """Every cycle that ends short of its destination moved at least delta (Section 1.2.5)."""
    c = _config([pt(0, 5), pt(1, 7), pt(-2, 3), pt(4, -1)])
    r = simulate(c, "one-axis", scheduler=sched, seed=seed, delta=Q(1, 3), max_events=400)
    starts = {}
    for ev in r.trace["events"]:
        if ev["kind"] == "look":
            starts[ev["robot"]] = (ev["start"], ev["dest"])
        elif ev["kind"] == "move" and ev["end"] and ev["frac"] != "1":
            from kverify.engine.exact import decode
            a, b = (Point(*map(decode, xy)) for xy in starts[ev["robot"]])
            p = Point(*map(decode, ev["pos"]))
            assert sign(norm2(p - a) - Q(1, 9)) >= 0


# -- safety ---------------------------------------------------------------------------------
def test_broken_variant_collides_where_the_thesis_algorithm_does_not():
    # f1 saturated by (4, 0); the candidate for f0 at (10, 0)... straight path crosses (4, 0)
    F = (pt(3, 0), pt(-3, 0))
    c = Configuration((pt(4, 0), pt(10, 0)), F, 1)
    for name, expect in (("one-axis-no-collision-avoidance", True), ("one-axis", False)):
        found = False
        for seed in range(6):
            r = simulate(c, name, scheduler="async", seed=seed, max_events=300)
            found |= any(x["kind"] in ("multiplicity", "path-through-robot")
                         for x in r.collisions)
        assert found is expect, name


def test_multiplicity_is_reported_with_event():
    sysm = System(F2, 1, lambda s: Plan.move([s.others()[0] - s.position], "go there"))
    s = sysm.initial_state(_config([pt(0, 5), pt(1, 7)]))
    step = sysm.apply(s, Event("look", 0, IDENTITY, 0))
    assert [x["kind"] for x in step.issues] == ["path-through-robot"]
    step2 = sysm.apply(step.state, Event("move", 0, frac=Q(1), end=True))
    assert step2.issues[0]["kind"] == "multiplicity" and step2.issues[0]["event"] == 1


def test_state_is_hashable_and_exact():
    a = State((RobotState(pt(0, 1)), RobotState(pt(Q(1, 2), 3))))
    b = State((RobotState(pt(0, 1)), RobotState(pt(Q(2, 4), 3))), events=9)
    assert a.key() == b.key() and hash(a.key()) == hash(b.key()) and a != b


# -- traces -----------------------------------------------------------------------------------
@pytest.mark.parametrize("sched", ["fsync", "ssync", "async"])
def test_replay_reproduces_bit_for_bit(sched):
    c = _config([pt(0, 5), pt(1, 7), pt(-2, 3), pt(4, -1)])
    r = simulate(c, "one-axis", scheduler=sched, seed=5, max_events=2000)
    text = json.dumps(r.trace, sort_keys=True)
    trace = json.loads(text)
    res = replay(trace)
    assert res.ok and res.events == r.events
    again = simulate(c, "one-axis", scheduler=sched, seed=5, max_events=2000)
    assert json.dumps(again.trace["events"]) == json.dumps(r.trace["events"])


def test_replay_detects_tampering():
    c = _config([pt(0, 5), pt(1, 7)])
    trace = json.loads(json.dumps(simulate(c, "one-axis", seed=1).trace))
    moves = [i for i, e in enumerate(trace["events"]) if e["kind"] == "move"]
    trace["events"][moves[0]]["pos"] = ["0", "0"]
    res = replay(trace)
    assert not res.ok and res.mismatch["event"] == moves[0]


def test_exact_encoding_round_trip_and_linear_size():
    from kverify.engine.exact import decode, encode, same_value
    from kverify.numbers import sqrt

    r = sqrt(3 + 2 * sqrt(Q(5)))
    x = r
    for _ in range(12):                      # a DAG whose tree expansion is 2^12 nodes
        x = x * x - r
    e = encode(x)
    assert len(json.dumps(e)) < 2000 and sign(decode(e) - x) == 0
    assert same_value(encode(Q(1, 3)), "2/6") and not same_value("1", "2")


def _halfway_to_nearest(s: Snapshot) -> Plan:
    """A similarity-invariant test algorithm: halfway to the nearest other robot(s)."""
    others = s.others()
    if not others:
        return Plan.stay("alone")
    best = min(norm2(p) for p in others)
    return Plan.move([p / 2 for p in others if sign(norm2(p) - best) == 0], "halfway")


@settings(max_examples=30, deadline=None)
@given(st.lists(points, min_size=2, max_size=5, unique=True), st.integers(0, 10 ** 6))
def test_plan_mapped_back_is_invariant_under_no_axis_frames(robots, seed):
    import random

    rng = random.Random(seed)
    sysm = System(F2, 1, _halfway_to_nearest, model_spec("no-axis"))
    s0 = State(tuple(RobotState(p) for p in robots))
    _, ref = sysm.plan(s0, 0, IDENTITY)
    key = sorted(tuple(d.strs()) for d in ref)
    for fr in frame_family("no-axis") + [random_frame("no-axis", rng) for _ in range(3)]:
        _, dests = sysm.plan(s0, 0, fr)
        assert sorted(tuple(d.strs()) for d in dests) == key


@settings(max_examples=6, deadline=None)
@given(st.integers(0, 10 ** 6), st.sampled_from(["fsync", "ssync", "async"]))
def test_replay_bit_for_bit_hypothesis(seed, sched):
    c = _config([pt(0, 5), pt(1, 7), pt(-2, 3), pt(4, -1)])
    r = simulate(c, "one-axis", scheduler=sched, seed=seed, max_events=600)
    res = replay(json.loads(json.dumps(r.trace)))
    assert res.ok and res.result == r.trace["result"]
    assert json.dumps(simulate(c, "one-axis", scheduler=sched, seed=seed,
                               max_events=600).trace["events"]) == json.dumps(r.trace["events"])


def test_minimal_stop_is_exact_and_minimal():
    from kverify.engine.adversary import minimal_stop

    L2, d = Q(50), Q(1, 100)                 # L = 5 sqrt(2), irrational
    f = minimal_stop(L2, d, Q(0))
    den = f.denominator
    assert sign(f * f * L2 - d * d) >= 0                       # moved at least delta
    g = f - Q(1, den)
    assert sign(g * g * L2 - d * d) < 0                        # one step less would not
    assert minimal_stop(Q(1, 10 ** 6), d, Q(0)) == 1            # closer than delta: reach it
