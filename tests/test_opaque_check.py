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


def test_compact_beyond_the_tower_keeps_verdicts_and_state_counts(monkeypatch):
    """Issue 14: engine.exact.compact no longer computes the degree of coordinates beyond the
    exact tower (KVERIFY_LEGACY=compact restores it). Same outcome, state count and statuses
    on bounded explorations (bounded by states) that both paths finish, every reading set
    that reaches Phase2 rounds or the fixed-point-outside case of opaque-2."""
    from kverify.check import Options as Opts, check as run_check
    from kverify.proofs.chapter5 import Instance5, chapter5_model

    import kverify.engine.exact as exact

    short, real = [], exact._beyond_tower
    monkeypatch.setattr(exact, "_beyond_tower", lambda x: short.append(real(x)) or short[-1])

    def once(inst, n):
        r = run_check(chapter5_model(inst), Opts(max_states=n, symmetry=True,
                                                  stop_on_first=False))
        return r.outcome.name, r.states, dict(r.statuses)

    # (since the checker's seventh pass and the hash-consed canonical values of issue 14,
    # o1-fmult-k1 no longer meets a coordinate beyond the tower within 24 states;
    # o2-fixed-outside does within 60)
    for inst, n in ((Instance5("o1-fasym-outside", "fsync", "default"), 24),
                    (Instance5("o1-fmult-k1", "ssync", "default"), 24),
                    (Instance5("o2-fixed-outside", "fsync", "repair-seen"), 60)):
        monkeypatch.delenv("KVERIFY_LEGACY", raising=False)
        new = once(inst, n)
        monkeypatch.setenv("KVERIFY_LEGACY", "compact")
        old = once(inst, n)
        monkeypatch.delenv("KVERIFY_LEGACY")
        assert new == old, inst.label
        assert new[1] == n
    assert any(v is not None for v in short)      # the new rule was used (o2-fixed-outside)


# -- planted violations: each Chapter 5 property must catch one ---------------------------------
from kverify.algorithms.base import Plan                      # noqa: E402
from kverify.algorithms.opaque_algorithm_1 import build_opaque_1  # noqa: E402
from kverify.algorithms.opaque_algorithm_2 import RED, build_opaque_2  # noqa: E402
from kverify.check.explore import Options, check               # noqa: E402
from kverify.numbers import Q                                  # noqa: E402
from kverify.readings import Readings                          # noqa: E402


def _planted_run(key: str, fn, sched: str = "fsync", max_states: int = 40):
    """Check a planted variant of the instance's algorithm (same model, registry name for
    the properties) and return the statuses ("solvability preserved" left out, so that the
    Chapter 5 property is the one that reports a U1 state)."""
    from kverify.check.memo import MemoSystem
    from kverify.check.robots import RobotSystem
    from kverify.engine.schedulers import model_spec

    cfg = CHAPTER5[key]
    model, alg = CHAPTER5_MODEL[key]
    system = MemoSystem(cfg.fixed, cfg.k, fn, model=model_spec(model), delta=Q(1, 10),
                        scheduler=sched)
    system.readings = Readings()
    m = RobotSystem(system, cfg, alg, frames="identity", liveness=False, solvability=False)
    return check(m, Options(max_states=max_states, symmetry=True)).statuses



def test_planted_reversed_m1_breaks_z1():
    """M1 sent away from C (the reversed destination): Z_1 = (N_2, g_i) does not decrease."""
    real = build_opaque_1(Readings())

    def reversed_m1(s):
        p = real(s)
        if p.reason.startswith("Phase1") and not p.is_stay():
            return Plan.move([c.dest * -1 for c in p.choices], "M1: planted, away from C")
        return p

    st = _planted_run("o1-fasym-outside", reversed_m1)
    assert st["measure Z_1 decreases in Phase1 (N_2: robots not on C; Lemmas 5.3.6, 5.3.7)"] \
        == "violated"


def test_planted_move_into_u1_is_caught():
    """o1-fmult-k1: r at (-4, -2) jumps to (1, -3), the mirror of (1, 3) about the line of F:
    C(1) in U1."""
    def into_u1(s):
        me = pt(-6, 0) - s.fixed[0]
        if me == pt(-4, -2):
            return Plan.move([pt(1, -3) - me], "planted: to the mirror image")
        return Plan.stay("planted: stay")

    assert _planted_run("o1-fmult-k1", into_u1)["C(t) never in U1"] == "violated"


def test_planted_hull_shrink_and_colour_flip_are_caught():
    """o2-interior: the top vertex (0, 30) drops to (0, -10), leaving f = (0, 10) outside H;
    and a robot turning Red outside the colour switch."""
    def shrink(s):
        me = pt(-6, 0) - s.fixed[0]
        if me == pt(0, 30):
            return Plan.move([pt(0, -10) - me], "planted: inwards")
        return Plan.stay("planted: stay")

    st = _planted_run("o2-interior", shrink)
    assert st["fixed points once inside H(t) stay inside"] == "violated"

    def red(s):
        return Plan.stay("planted: Red without the switch", light=RED)

    st = _planted_run("o2-interior", red)
    assert st["colour changes only Blue -> Red at the colour switch"] == "violated"


def test_real_algorithms_pass_the_planted_checks_first_rounds():
    """Control: the unplanted algorithm keeps the hull and colour properties on the first
    states of o2-fixed-outside (the statuses are not 'violated')."""
    st = _planted_run("o2-fixed-outside", build_opaque_2(Readings()), max_states=10)
    assert st["fixed points once inside H(t) stay inside"] != "violated"
    assert st["colour changes only Blue -> Red at the colour switch"] != "violated"
