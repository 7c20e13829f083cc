"""Issue 17, sixth pass of the checker: memos that must change no verdict.

``KVERIFY_LEGACY=check6`` selects the path before the pass: Look records made anew at every
successor (the sixth pass memoizes them on the record and the shared destination), the
records' points shared again after every step, the changed records interned only when a state
is stored, the visited-set keys and symmetry classes computed for every successor (now
memoized on the identities of the state's record and ghost objects), rho and the legacy
switches of the progress measure read on every call. Every comparison runs both paths on the
same instance: outcome, statuses, both state counts and the counterexample (property, kind,
length, cycle start, reason, and the robots and kinds of its steps). No test depends on time
(work is bounded by state counts).
"""

from __future__ import annotations

import pytest

from kverify.check.decide import build_system
from kverify.check.explore import Options, _Search, check
from kverify.check.instances import FINDINGS, NO_AXIS, REFERENCE, SCALE
from kverify.check.robots import RobotSystem, _raw_record
from kverify.check.toy import TinyRobots, TwoPhaseCommit
from kverify.numbers import Q


@pytest.fixture
def _both(legacy_pair):
    """Old path (check6) and current path, summarised to the counterexample's path."""
    return lambda *args, **kw: legacy_pair("check6", *args, detail="path", **kw)


@pytest.mark.parametrize("key", ["i3-k1", "i4b-k1"])
def test_other_reference_instances_same_as_before(_both, key):
    """The other reference instances under ASYNC (cut at 2,000 states per run)."""
    old, new = _both(REFERENCE[key], "one-axis", "async", max_states=2000)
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
    old, new = _both(REFERENCE["i2-k1"], "one-axis", "async", max_states=4000,
                     compare=False)
    assert old == new
    assert new[1] == 4000


def test_n4_async_prefix_same_as_before(_both):
    """n = 4 (algebraic points beyond the rationals, four records per state)."""
    old, new = _both(SCALE["n4-m2-k2"], "one-axis", "async", max_states=1500,
                     compare=False)
    assert old == new
    assert new[1] == 1500


def test_mirror_adversary_same_as_before(_both):
    old, new = _both(REFERENCE["i5-odd-k1"], "one-axis", symmetric_adversary=True,
                     depth=2)
    assert old == new


def test_fat_async_same_as_before(monkeypatch):
    from kverify.check.fat_properties import check_fat
    from kverify.check.instances import FAT
    from kverify.readings import Readings

    def run():
        r = check_fat(FAT["fat-j1-chain-k1"], "async", Readings(), delta=Q(1), max_states=2000,
                      compare=False)
        return type(r.outcome).__name__, r.states, sorted(r.statuses.items())

    monkeypatch.setenv("KVERIFY_LEGACY", "check6")
    old = run()
    monkeypatch.delenv("KVERIFY_LEGACY")
    assert run() == old


def test_no_axis_same_as_before(monkeypatch):
    """A disoriented model (eight frames, a larger symmetry group): ASYNC, 600 states."""
    from kverify.check.no_axis_properties import check_no_axis

    def run():
        r = check_no_axis(NO_AXIS["na-fmult-p11-k1"], "async", delta=Q(1), max_states=600)
        return type(r.outcome).__name__, r.states, sorted(r.statuses.items())

    monkeypatch.setenv("KVERIFY_LEGACY", "check6")
    old = run()
    monkeypatch.delenv("KVERIFY_LEGACY")
    assert run() == old


def test_toy_models_unchanged(monkeypatch):
    """The core's pinned counts (the pass changes only the robot model's memos)."""
    for legacy in ("check6", None):
        if legacy:
            monkeypatch.setenv("KVERIFY_LEGACY", legacy)
        else:
            monkeypatch.delenv("KVERIFY_LEGACY", raising=False)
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


@pytest.mark.parametrize("key", ["i2-k1", "n4-m2-k2"])
def test_identity_memos_equal_the_computed_keys(key):
    """The memoized class key and visited-set key of every successor equal the ones computed
    from the state's values (``_representative``, ``_key``), and the class key equals the
    reference form (the set of images, ``_image``): equal keys exactly for equal classes."""
    system, m, states = _explored(key, 300)
    seen: dict = {}
    hits = 0
    for s in states:
        for a in m.actions(s):
            t = m.next_state(s, a)
            before = len(m._rep_memo)
            k = m.representative(t)
            hits += len(m._rep_memo) == before
            assert k == m._representative(t)
            assert m.key(t) == m._key(t)
            ref = min((m._image(t, g) for g in m.group), key=repr)
            cls = frozenset(m._image(t, g) for g in m.group)
            assert seen.setdefault(k, cls) == cls, ref
    assert hits > 0  # the memo is used


def test_look_records_are_memoized_and_equal():
    """A Look from the same record to the same shared destination gives one record object,
    equal in every field (the reason too) to the record the engine makes."""
    system, m, states = _explored("i2-k1", 200)
    looks = 0
    for s in states:
        for a in m.actions(s):
            if a.kind != "look":
                continue
            t1 = system.apply(s, a).state
            t2 = system.apply(s, a).state
            i = a.robot
            plan, dests = system.plan(s, i, a.frame)
            c = plan.choices[a.choice]
            ref = s.robots[i].look(dests[a.choice], None, c.reason)
            assert t1.robots[i] is t2.robots[i]
            assert t1.robots[i] == ref and t1.robots[i].reason == ref.reason
            assert t1.positions() == tuple(r.pos for r in t1.robots)
            looks += 1
    assert looks > 100


def test_successor_records_are_interned_and_points_shared():
    """Every record of every successor is the interned record of its value, and its points
    are the system's shared points (so skipping the second sharing pass changes nothing)."""
    system, m, states = _explored("i2-k1", 300)
    assert m._points_shared
    for s in states:
        for a in m.actions(s):
            t = m.next_state(s, a)
            for r in t.robots:
                assert m._interned[(_raw_record(r), r.reason)] is r
                for p in (r.pos, r.start, r.dest):
                    if p is not None:
                        assert system.shared_point(p) is p
                assert t.positions() == tuple(r.pos for r in t.robots)


def test_frame_short_paths_build_the_same_numbers():
    """The identity and x-flip paths of ``Frame.to_local``/``to_global`` give the numbers of
    the general formula: equal values, the same types and the same expressions (repr)."""
    import random

    from kverify.engine.frames import FLIP, IDENTITY, Frame, _lin
    from kverify.geometry import Point
    from kverify.numbers import sqrt

    def local(fr, me, p):
        a, b, c, d = fr.m
        vx, vy = p.x - me.x, p.y - me.y
        s = fr.scale
        return Point(s * _lin(a, vx, b, vy), s * _lin(c, vx, d, vy))

    def glob(fr, me, q):
        a, b, c, d = fr.m
        s = 1 / fr.scale
        qx, qy = q.x * s, q.y * s
        return Point(_lin(a, qx, c, qy) + me.x, _lin(b, qx, d, qy) + me.y)

    rng = random.Random(3)
    vals = [Q(rng.randrange(-9, 9), rng.randrange(1, 5)) for _ in range(6)]
    vals += [sqrt(Q(2)), 1 + sqrt(Q(3)), sqrt(Q(2)) * sqrt(Q(5)) + 1]
    for fr in (IDENTITY, FLIP, Frame(Q(1), (Q(-1), Q(0), Q(0), Q(1)))):
        for _ in range(300):
            me, p = (Point(rng.choice(vals), rng.choice(vals)) for _ in range(2))
            for got, want in ((fr.to_local(me, p), local(fr, me, p)),
                              (fr.to_global(me, p), glob(fr, me, p))):
                assert got == want and repr(got) == repr(want)
                assert type(got.x) is type(want.x) and type(got.y) is type(want.y)
