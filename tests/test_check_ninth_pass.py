"""Issue 17, ninth pass of the checker: the ASYNC progress measure's verdict at a cycle's end
memoized on (ghost entry, positions and lights at the end, robot); no value changes.

``KVERIFY_LEGACY=check9`` selects the path before the pass (the final test, the candidate's
plan, the measure and the comparison looked up again on every transition that ends a cycle).
Every comparison runs both paths on the same instance through the shared ``legacy_pair``
fixture (tests/conftest.py): outcome, statuses, both state counts (reduced and unreduced where
the run makes both) and the counterexample (property, kind, length, cycle start, reason, and
the robots and kinds of its steps). No test depends on time (work is bounded by state counts).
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
    """Old path (check9) and current path, summarised to the counterexample's path
    (``run=``: another checker than ``check_instance``, see tests/conftest.py)."""
    return lambda *args, **kw: legacy_pair("check9", *args, detail="path", **kw)


def test_i4_async_both_runs_same_as_before(_both):
    """The whole check as ``kverify check`` runs it: reduced and unreduced runs."""
    old, new = _both(REFERENCE["i4-k1"], "one-axis", "async")
    assert old == new
    assert new[:3] == ("verified", 3270, 6461)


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
    """4,000 states of the reduced run (an incomplete reduced run makes no unreduced one)."""
    old, new = _both(REFERENCE["i2-k1"], "one-axis", "async", max_states=4000)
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


def _explore(monkeypatch, legacy, key, n):
    if legacy:
        monkeypatch.setenv("KVERIFY_LEGACY", legacy)
    else:
        monkeypatch.delenv("KVERIFY_LEGACY", raising=False)
    cfg = REFERENCE.get(key) or SCALE[key]
    system = build_system(cfg, "one-axis", "async")
    m = RobotSystem(system, cfg, "one-axis", goal=system.resolved.goal)
    s = _Search(m, Options(max_states=n, symmetry=True))
    try:
        s.bfs()
    except BaseException as e:  # the budget stop
        assert type(e).__name__ == "_Stop"
    return m, s


@pytest.mark.parametrize("key,n", [("i2-k1", 3000), ("n4-m2-k2", 800)])
def test_memoized_verdicts_are_the_recomputed_ones(monkeypatch, key, n):
    """On every transition of the stored states of an exploration that ends a candidate's
    cycle: the memoized verdict (hit or miss) is the verdict recomputed on the old path; the
    number of judged cycle ends (``progress_applied``) is the same on both paths; the memo is
    the path taken and hits (else nothing is compared)."""
    from kverify.check import progress

    old_m, old_s = _explore(monkeypatch, "check9", key, n)
    new_m, new_s = _explore(monkeypatch, None, key, n)
    assert not old_m.cycle_memo_ok and new_m.cycle_memo_ok
    assert old_m.__dict__.get("progress_applied") == new_m.__dict__.get("progress_applied") > 0
    assert old_s.generated == new_s.generated
    memo = progress._cycle_memo(new_m)
    assert memo
    judged = hits = 0
    g = new_s.graph
    for u in range(len(g)):
        s = g.state(u)
        for a in new_m.actions(s):
            t = new_m.next_state(s, a)
            if t is None or a.kind != "move" or not a.end or s.ghost[a.robot] is None:
                continue
            assert not new_m.cycle_memo_lights  # one-axis: no lights, not in the key
            key_ = (id(s.ghost[a.robot]), new_m.positions(t), a.robot)
            hits += key_ in memo
            got = progress.cycle_progress(new_m, s, a, t)
            monkeypatch.setattr(new_m, "cycle_memo_ok", False)
            want = progress.cycle_progress(new_m, s, a, t)
            monkeypatch.setattr(new_m, "cycle_memo_ok", True)
            assert got == want
            judged += 1
    assert judged > 200 and hits > judged // 2
