"""Issue 17, tenth pass of the checker: the snapshot's short path under unlimited visibility.

``KVERIFY_LEGACY=check10`` selects the path before the pass: every robot and fixed point goes
through ``visible`` / ``fixed_visible`` (which return True under unlimited visibility before
reading anything) and the robots are ordered by ``list.sort`` with ``cmp_to_key``; the short
path skips the tests and orders two robots by the one comparison that sort makes. Every
comparison runs both paths: the snapshots themselves, field by field, on random
configurations (ties included); outcome, statuses, both state counts and the counterexample
step by step on the reference instances and the committed findings; the fig3.18A trace byte
for byte. No test depends on time (work is bounded by counts).
"""

from __future__ import annotations

import json
import random

import pytest

from kverify.check.instances import FINDINGS, REFERENCE, SCALE
from kverify.engine.frames import FLIP, IDENTITY, Frame
from kverify.engine.snapshot import take_snapshot
from kverify.geometry import pt
from kverify.models.spec import model_spec
from kverify.numbers import Q, sqrt


@pytest.fixture
def _both(legacy_pair):
    return lambda *args, **kw: legacy_pair("check10", *args, detail="path", **kw)


def _fields(s) -> tuple:
    return (s.robots, s.me, s.fixed, s.k, s.agreement, s.lights, s.visibility, s.fat)


def _same_objects_types(a, b) -> bool:
    """Equal coordinates of the same number types (the trace prints expressions)."""
    return all(type(p.x) is type(q.x) and type(p.y) is type(q.y) and p == q
               for p, q in zip(a.robots + a.fixed, b.robots + b.fixed))


@pytest.mark.parametrize("model_key", ["one-axis", "no-axis", "fat-one-axis",
                                       "opaque-complete"])
def test_snapshots_equal_on_both_paths(monkeypatch, model_key):
    """600 random configurations (2-4 robots, coincident robots and equal x included; rational
    and quadratic coordinates), each robot, in the identity, the x-flip and a rotated scaled
    frame: the same snapshot on both paths, with numbers of the same types."""
    model = model_spec(model_key)
    rnd = random.Random(10)
    r5 = sqrt(Q(5))
    frames = [IDENTITY, FLIP, Frame(Q(2, 3), (Q(0), Q(-1), Q(1), Q(0)))]
    vals = [Q(v) for v in range(-3, 4)] + [Q(1, 2), r5, r5 - 1]
    checked = 0
    for _ in range(600):
        n = rnd.choice([2, 2, 2, 3, 4])
        robots = [pt(rnd.choice(vals), rnd.choice(vals)) for _ in range(n)]
        if rnd.random() < 0.2:
            robots[1] = robots[0]  # a tie: the stable order keeps the input order
        fixed = [pt(rnd.choice(vals), rnd.choice(vals)) for _ in range(rnd.choice([1, 2, 3]))]
        lights = [rnd.choice(["a", "b", None]) for _ in range(n)]
        for i in range(n):
            for fr in frames:
                monkeypatch.setenv("KVERIFY_LEGACY", "check10")
                old = take_snapshot(robots, lights, i, fixed, 1, model, fr)
                monkeypatch.delenv("KVERIFY_LEGACY")
                new = take_snapshot(robots, lights, i, fixed, 1, model, fr)
                assert _fields(old) == _fields(new)
                assert _same_objects_types(old, new)
                checked += 1
    assert checked > 2000


def test_i4_async_both_runs_same_as_before(_both):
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


def test_i2_async_prefix_same_as_before(_both):
    old, new = _both(REFERENCE["i2-k1"], "one-axis", "async", max_states=4000,
                     compare=False)
    assert old == new
    assert new[1] == 4000


def test_n4_async_prefix_same_as_before(_both):
    old, new = _both(SCALE["n4-m2-k2"], "one-axis", "async", max_states=1500,
                     compare=False)
    assert old == new
    assert new[1] == 1500


def test_fig318_trace_byte_identical(monkeypatch):
    """The engine's own run (the snapshot is the engine's): the whole 300-event fig3.18A trace
    is the same JSON on both paths."""
    from kverify.cli._common import load_config
    from kverify.engine import simulate

    def run() -> str:
        r = simulate(load_config("examples/thesis/fig3.18A.json"), "one-axis",
                     scheduler="async", seed=1, max_events=300)
        return json.dumps(r.trace, sort_keys=True)

    monkeypatch.setenv("KVERIFY_LEGACY", "check10")
    old = run()
    monkeypatch.delenv("KVERIFY_LEGACY")
    assert run() == old
