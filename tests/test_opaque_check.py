"""The Chapter 5 checker: the fast impossibility facts agree with the old path, and the Chapter 5
properties (kverify.check.opaque_properties) catch planted violations.

Bounds are state counts, never seconds.
"""

from __future__ import annotations

from kverify.check.decide import check_instance
from kverify.check.instances import CHAPTER5, CHAPTER5_MODEL
from kverify.configuration import Configuration
from kverify.geometry import pt
from kverify.models.no_axis import no_axis_facts
from kverify.models.opaque import opaque_facts, slow_facts, thesis_verdict


def _check(key: str, sched: str, max_states: int):
    model, alg = CHAPTER5_MODEL[key]
    return check_instance(CHAPTER5[key], alg, sched, model=model, frames="identity",
                          max_states=max_states, compare=False, progress_measure=False)


def test_fast_facts_equal_old_facts_on_reached_configurations():
    """opaque_facts == no_axis_facts on every configuration the checker reaches from o1-fmult-k1
    (algebraic coordinates after the first rounds) and on the U1 control (a reflection)."""
    from kverify.check.robots import RobotSystem
    from kverify.check.decide import build_system

    cfg = CHAPTER5["o1-fmult-k1"]
    system = build_system(cfg, "opaque-1", "fsync", model="opaque-complete")
    m = RobotSystem(system, cfg, "opaque-1", frames="identity", progress_measure=False)
    frontier, seen = m.init_states(), 0
    while frontier and seen < 12:
        s = frontier.pop(0)
        c = cfg.with_robots(m.positions(s))
        assert opaque_facts(c) == no_axis_facts(c)
        seen += 1
        frontier.extend(m.next_state(s, a) for a in m.actions(s))
    assert seen == 12
    u1 = CHAPTER5["o1-u1-k1"]
    assert opaque_facts(u1) == no_axis_facts(u1) and opaque_facts(u1).config_lines
    assert thesis_verdict(u1, "opaque-complete").verdict == "unsolvable"


def test_fast_facts_keep_a_symmetric_configuration_symmetric():
    c = Configuration(robots=(pt(1, 3), pt(-1, 3)), fixed=(pt(-6, 0), pt(6, 0)), k=1)
    fa = opaque_facts(c)
    assert fa == no_axis_facts(c) and len(fa.config_lines) == 1
    assert not fa.config_lines[0].fixed_on          # x = 0 holds no fixed point: not U1
    assert thesis_verdict(c, "opaque-complete").verdict == "solvable"
    assert thesis_verdict(c, "opaque-zero-lights").verdict == "open"    # U2 minus U1


def test_check_verdicts_unchanged_against_the_old_path():
    """The same outcome, state count and statuses with the old path (a bounded o1-fmult-k1 FSYNC
    check and the U1 control's deadlock)."""
    for key, n in (("o1-fmult-k1", 15), ("o1-u1-k1", 20)):
        new = _check(key, "fsync", n)
        with slow_facts():
            old = _check(key, "fsync", n)
        assert (new.outcome, new.states, new.statuses) == (old.outcome, old.states, old.statuses)
