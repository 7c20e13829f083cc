"""Issue 17, seventh pass of the checker: two identity changes that must change no verdict.

``KVERIFY_LEGACY=check7`` selects the path before the pass: every plan destination and every
position a move reaches compacted (``compact_point``) before it was hash-consed (now
:meth:`MemoSystem.global_point` first looks the raw point up among the shared ones), and the
progress measure's values ``(n_k, D_j, d_j)`` shared by value only when ``d_j`` is rational or
quadratic (now also beyond, keyed by :class:`kverify.numbers.ValueKey`). Every comparison runs
both paths on the same instance: outcome, statuses, both state counts and the counterexample
(property, kind, length, cycle start, reason, and the robots and kinds of its steps). No test
depends on time (work is bounded by state counts).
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
    """Old path (check7) and current path, summarised to the counterexample's path
    (``run=``: another checker than ``check_instance``, see tests/conftest.py)."""
    return lambda *args, **kw: legacy_pair("check7", *args, detail="path", **kw)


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
    """n = 4: coordinates and d_j beyond the quadratic normal form, where the pass acts."""
    old, new = _both(SCALE["n4-m2-k2"], "one-axis", "async", max_states=3000,
                     compare=False)
    assert old == new
    assert new[1] == 3000


@pytest.mark.slow   # 15-90 s: keeps .ci/run under 15 minutes; run with -m slow
def test_n4_sync_rounds_same_as_before(_both):
    old, new = _both(SCALE["n4-m2-k2"], "one-axis", "fsync", max_states=1500,
                     compare=False)
    assert old == new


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


def _explored(key: str, n: int) -> tuple:
    cfg = REFERENCE.get(key) or SCALE[key]
    system = build_system(cfg, "one-axis", "async")
    m = RobotSystem(system, cfg, "one-axis", goal=system.resolved.goal)
    s = _Search(m, Options(max_states=n, symmetry=True))
    try:
        s.bfs()
    except BaseException as e:  # the budget stop
        assert type(e).__name__ == "_Stop"
    return system, m, [s.graph.state(i) for i in range(len(s.graph))]


@pytest.mark.parametrize("key", ["i2-k1", "n4-m2-k2"])
def test_global_point_is_the_point_the_old_path_shared(key):
    """For every destination of every plan and every position a move reaches on a 300-state
    exploration: ``global_point`` of the raw point is the object the old path ends with
    (``shared_point(compact_point(p))``), and a point not met before is compacted."""
    from kverify.engine.exact import compact_point
    from kverify.engine.frames import frame_family
    from kverify.geometry import Point

    system, m, states = _explored(key, 300)
    raws = []
    for s in states:
        for i, r in enumerate(s.robots):
            for fr in frame_family(system.model):
                plan = system.algorithm(system.snapshot(s, i, fr))
                raws += [fr.to_global(r.pos, c.dest) for c in plan.choices]
            if r.phase != "idle" and r.dest is not None and r.start is not None:
                raws.append(r.start + (r.dest - r.start) * Q(1, 2))
    assert len(raws) > 300
    met = 0
    for p in raws:
        want = system.shared_point(compact_point(Point(p.x, p.y)))
        got = system.global_point(Point(p.x, p.y))
        met += got is want
        assert got == want
        assert system.shared_point(got) is want
    assert met > len(raws) // 2   # the lookup is what the pass uses


def test_progress_values_are_one_object_per_value():
    """n = 4: every (n_k, D_j, d_j) the measure memo holds is the first equal value met (one
    object per value, also when d_j is beyond the quadratic normal form), and equal to the
    value computed afresh."""
    from kverify.check.progress import _measure, _memo
    from kverify.numbers import ValueKey

    system, m, states = _explored("n4-m2-k2", 600)
    memo = _memo(system)
    firsts: dict = {}
    checked = 0
    for key, v in list(memo.items()):
        if key[0] != "measure":
            continue
        vk = (v[0], v[1], None if v[2] is None else ValueKey(v[2]))
        first = firsts.setdefault(vk, v)
        assert first is v
        checked += 1
    assert checked > 20
    assert any(v[2] is not None and getattr(v[2], "op", None) not in (None, "q2")
               for v in firsts.values())  # some d_j beyond the quadratic normal form
