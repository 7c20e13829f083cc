"""The checker over the engine: pinned counts, quality tests, the mirror-symmetric adversary."""

from __future__ import annotations

import pytest
from hypothesis import given, settings, strategies as st

from kverify.check.mirror import mirror_pairs, one_axis_mirror
from kverify.check.robots import Round, problem_symmetries
from kverify.check.decide import build_system, check_instance
from kverify.check.instances import REFERENCE
from kverify.configuration import Configuration
from kverify.errors import InputError
from kverify.geometry import pt
from kverify.numbers import Q

F2 = (pt(3, 0), pt(-3, 0))
I4 = REFERENCE["i4-k1"]
BROKEN = REFERENCE["saturated-collinear"]    # f1 saturated, r1 behind it
I5_ODD = REFERENCE["i5-odd-k1"]


def _events(action):
    return action.events if isinstance(action, Round) else (action,)


def replay_path(config, algorithm, scheduler, path):
    """Re-run a counterexample with the engine itself; returns (final state, all issues)."""
    system = build_system(config, algorithm, scheduler)
    s = system.initial_state(config)
    assert s.key() == path[0].state.key()
    issues = []
    for step in path[1:]:
        for ev in _events(step.action):
            st = system.apply(s, ev)
            s = st.state
            issues.extend(st.issues)
        assert s.key() == step.state.key()
    return s, issues


# -- pinned state counts (with and without symmetry reduction) --------------------------------
@pytest.mark.parametrize("scheduler,reduced,full", [("fsync", 169, 315), ("ssync", 276, 529)])
def test_pinned_counts_i4(scheduler, reduced, full):
    r = check_instance(I4, "one-axis", scheduler)
    assert (r.states, r.states_without_reduction) == (reduced, full)
    assert r.outcome == "verified" and r.bound["exhaustive"]
    assert r.statuses["termination (every fair run reaches a final configuration)"] == "holds"


def test_pinned_counts_async_depth_bound():
    r = check_instance(I4, "one-axis", "async", depth=6, progress_measure=False)
    assert (r.states, r.states_without_reduction) == (134, 258)
    g = check_instance(I4, "one-axis", "async", depth=6)  # with the ghost of V_j
    assert (g.states, g.states_without_reduction) == (148, 286)
    assert g.statuses["progress measure V_j decreases (Lemmas 3.5.4-3.5.9)"] == \
        "holds-within-bound"
    assert r.outcome == "verified" and not r.bound["exhaustive"] and r.bound["depth"] == 6
    assert r.statuses["no possible collision"] == "holds-within-bound"


def test_problem_symmetries_one_axis_never_rotations():
    F = (pt(0, 0), pt(4, 0), pt(2, 2), pt(2, -2))  # a square: 8 symmetries, only 2 keep +y
    c = Configuration((pt(9, 9),), F, 1)
    gs = problem_symmetries(c, "one-axis")
    assert len(gs) == 2
    for g in gs:
        assert g.linear(pt(0, 1)) == pt(0, 1)
        assert {g.apply(f) for f in F} == set(F)


# -- quality: the deliberately broken variant is caught with a short counterexample ----------
@pytest.mark.parametrize("scheduler", ["fsync", "ssync", "async"])
def test_broken_variant_caught(scheduler):
    alg = "one-axis-no-collision-avoidance"
    r = check_instance(BROKEN, alg, scheduler)
    assert r.outcome == "counterexample"
    cex = r.counterexample
    assert cex.property == "no possible collision" and cex.length == 1 and cex.exact_replay
    _, issues = replay_path(BROKEN, alg, scheduler, cex.path)
    assert any(i["kind"] in ("path-through-robot", "multiplicity") for i in issues)


def test_thesis_algorithm_is_collision_free_on_the_same_instance():
    # without the progress measure, whose violation (a staying candidate, issue 12) would stop
    # the search first: see test_progress_measure_sees_a_candidate_that_stays
    r = check_instance(BROKEN, "one-axis", "async", progress_measure=False)
    for prop in ("no possible collision", "no multiplicity point"):
        assert r.statuses[prop] == "holds"


def test_livelock_of_subprocedure_3_1_line_46_replays():
    # the only robot on the saturated circle is collinear with r_i and f_j: no r_k exists,
    # contrary to "such a robot position always exists on it" (seed text line ~636)
    r = check_instance(BROKEN, "one-axis", "async", progress_measure=False)
    cex = r.counterexample
    assert r.outcome == "counterexample" and cex.kind == "livelock"
    end, _ = replay_path(BROKEN, "one-axis", "async", cex.path)
    cyc = cex.path[cex.cycle_start:]
    assert cyc[0].state.key() == cyc[-1].state.key()
    finished = {st.action.robot for st in cyc[1:] if st.action.kind == "move" and st.action.end}
    assert finished == {0, 1}  # fair: every robot completes an LCM cycle on the cycle
    model = r.model
    assert not any(model.is_final(st.state) for st in cex.path)


@pytest.mark.parametrize("scheduler", ["fsync", "async"])
def test_progress_measure_sees_a_candidate_that_stays(scheduler):
    # issue 12: the candidate r1 stays ("no r_k found", Subprocedure 3.1 line 46), so V_j cannot
    # decrease over its cycle; the measure used to skip null moves and printed "holds"
    r = check_instance(BROKEN, "one-axis", scheduler)
    prop = "progress measure V_j decreases (Lemmas 3.5.4-3.5.9)"
    assert r.outcome == "counterexample" and r.statuses[prop] == "violated"
    assert r.counterexample.property == prop and "r1" in r.counterexample.reason


def test_progress_measure_not_applicable_is_not_holds():
    # issue 12: a measure that never judged a candidate is "not-applicable", never "holds";
    # here the configuration is final from the start (rho = 1), so no robot is a candidate
    c = Configuration((pt(3, 1), pt(-3, 1)), F2, 1)
    prop = "progress measure V_j decreases (Lemmas 3.5.4-3.5.9)"
    for sched in ("fsync", "async"):
        r = check_instance(c, "one-axis", sched)
        assert r.outcome == "verified" and r.statuses[prop] == "not-applicable"
    r = check_instance(I4, "one-axis", "fsync")   # candidates move: the measure applies
    assert r.statuses[prop] == "holds"


# -- the mirror-symmetric adversary of Theorem 3.3.1 ------------------------------------------
def test_mirror_adversary_keeps_i5_odd_k_symmetric():
    r = check_instance(I5_ODD, "one-axis", symmetric_adversary=True, depth=3)
    assert r.outcome == "verified" and r.bound["depth"] == 3
    assert r.statuses["configuration stays symmetric about the axis"] == "holds-within-bound"
    assert r.statuses["no final configuration is reached"] == "holds-within-bound"
    sigma = one_axis_mirror(I5_ODD)
    full = r.runs["full"]
    assert full.states > 3  # the robots do move
    m = r.model
    from kverify.check import check
    res = check(m, max_depth=3)
    # certificate: every explored state is mapped onto itself by the reflection
    from kverify.check.explore import _Search, Options
    s = _Search(m, Options(max_depth=3))
    s.bfs()
    for st in (s.graph.state(i) for i in range(len(s.graph))):
        pos = st.positions()
        assert {sigma.apply(p) for p in pos} == set(pos)
    assert res.statuses["no final configuration is reached"] == "holds-within-bound"


def test_mirror_adversary_needs_the_theorem_setting():
    with pytest.raises(InputError, match="symmetric"):
        mirror_pairs(BROKEN, one_axis_mirror(BROKEN))
    on_axis = Configuration((pt(0, 1), pt(1, 1), pt(-1, 1)), (pt(0, 2), pt(0, -2)), 1)
    with pytest.raises(InputError, match="on the axis"):
        mirror_pairs(on_axis, one_axis_mirror(on_axis))


@settings(max_examples=3, deadline=None)
@given(st.sampled_from([Q(2), Q(1, 3), Q(5, 2), Q(7)]))
def test_scaling_invariance_one_global_unit(s):
    # docs/interpretations.md 4.2: one global unit; scaling everything (and delta) changes nothing
    big = Configuration(tuple(pt(s * p.x, s * p.y) for p in I4.robots),
                        tuple(pt(s * f.x, s * f.y) for f in I4.fixed), 1)
    a = check_instance(I4, "one-axis", "fsync", depth=4)
    b = check_instance(big, "one-axis", "fsync", delta=Q(1, 10) * s, depth=4)
    assert (a.states, a.states_without_reduction, a.outcome, a.statuses) == \
        (b.states, b.states_without_reduction, b.outcome, b.statuses)


def test_solvability_property_is_the_literal_criterion_on_c_t():
    # Lemma 3.5.3 read literally: C(t) must not satisfy "C(t) in I5 and k odd"
    from kverify.check.robots import RobotSystem
    from kverify.engine.state import RobotState, State

    F = (pt(0, 2), pt(0, -2))
    c0 = Configuration((pt(-1, 1), pt(2, 1)), F, 1)   # I2: solvable
    m = RobotSystem(build_system(c0, "one-axis", "async"), c0, "one-axis")
    prop = next(p for p in m.properties() if p.name == "solvability preserved")
    assert prop.test(m, m.init_states()[0]) is True
    sym = State((RobotState(pt(-1, 1)), RobotState(pt(1, 1))))   # I5, k = 1
    why = prop.test(m, sym)
    assert isinstance(why, str) and "3.3.1" in why
    # unsolvable C(0): the lemma's hypothesis fails, so the property is not checked
    m5 = RobotSystem(build_system(I5_ODD, "one-axis", "async"), I5_ODD, "one-axis")
    assert "solvability preserved" not in [p.name for p in m5.properties()]


# -- the progress measure of Lemmas 3.5.4-3.5.9 (synchronous rounds) ---------------------------
def crawl(snapshot):
    """A plug-in: AlgorithmOneAxis, but a candidate only goes 1/1000 of the way (no progress)."""
    from kverify.algorithms.base import Plan
    from kverify.algorithms.algorithm_one_axis import algorithm_one_axis

    p = algorithm_one_axis(snapshot)
    if "Subprocedure 3.1" in p.reason and not p.is_stay():
        return Plan.move([p.choices[0].dest * Q(1, 1000)], p.reason + " (crawling)")
    return p


crawl.one_axis_progress = True


def test_progress_measure_holds_for_the_thesis_algorithm():
    r = check_instance(I4, "one-axis", "fsync")
    assert r.statuses["progress measure V_j decreases (Lemmas 3.5.4-3.5.9)"] == "holds"


def test_progress_measure_catches_a_crawling_candidate():
    r = check_instance(I4, "test_check_robots:crawl", "fsync", depth=3)
    cex = r.counterexample
    assert r.outcome == "counterexample"
    assert cex.property.startswith("progress measure") and cex.kind == "transition"
    assert "no significant progress" in cex.reason and cex.length <= 2


def test_progress_measure_under_async_holds_for_the_thesis_algorithm():
    r = check_instance(I4, "one-axis", "async", compare=False)
    assert r.outcome == "verified" and r.bound["exhaustive"]
    assert r.statuses["progress measure V_j decreases (Lemmas 3.5.4-3.5.9)"] == "holds"


def test_progress_measure_under_async_catches_a_crawling_candidate():
    """V_j is recorded at the candidate's Look (ghost) and compared when its cycle ends."""
    r = check_instance(I4, "test_check_robots:crawl", "async", depth=4)
    cex = r.counterexample
    assert r.outcome == "counterexample" and cex.exact_replay
    assert cex.property.startswith("progress measure") and cex.kind == "transition"
    assert "at its Look" in cex.reason
    last = cex.path[-1].action
    assert last.kind == "move" and last.end  # found when the candidate's cycle ends
    replay_path(I4, "test_check_robots:crawl", "async", cex.path)


def test_single_fixed_point_uses_rho_one_like_the_engine():
    # m = 1: rho_1, rho_2 undefined; the algorithm and the engine use rho = 1
    c = Configuration((pt(0, 3), pt(2, 0)), (pt(0, 0),), 2)
    r = check_instance(c, "one-axis", "fsync", depth=6)
    assert r.statuses["final configuration reached"] == "witnessed"
    assert r.outcome != "counterexample"


# -- termination decided on the quotient graph agrees with the unreduced run ----------------
TERM = "termination (every fair run reaches a final configuration)"


@pytest.mark.parametrize("config,scheduler", [(I4, "fsync"), (I4, "ssync"), (I4, "async"),
                                              (BROKEN, "async"), (BROKEN, "fsync")])
def test_termination_on_quotient_agrees_with_full_run(config, scheduler):
    # the subject is termination: without the progress measure, whose violation on BROKEN (a
    # staying candidate, issue 12) would stop the search before the termination analysis
    red = check_instance(config, "one-axis", scheduler, compare=False, progress_measure=False)
    full = check_instance(config, "one-axis", scheduler, symmetry=False, progress_measure=False)
    assert red.statuses[TERM] == full.statuses[TERM]
    assert red.runs.keys() == {"reduced"}
    if red.counterexample is not None:  # the quotient's livelock is unfolded into a real one
        cex = red.counterexample
        assert cex.kind == "livelock" and cex.exact_replay
        replay_path(config, "one-axis", scheduler, cex.path)
        assert cex.path[cex.cycle_start].state.key() == cex.path[-1].state.key()


def test_stopped_unreduced_run_only_loses_its_count():
    """The reduced run (3,160 states) decides every property; the unreduced one (6,241) is
    stopped by the state budget: still verified, and the count is reported as a lower bound."""
    r = check_instance(I4, "one-axis", "async", max_states=3200, progress_measure=False)
    assert r.runs["reduced"].outcome.name == "verified"
    assert r.runs["full"].outcome.name == "incomplete"
    assert r.outcome == "verified" and r.bound["exhaustive"]
    assert r.states == 3160 and r.states_without_reduction is None
    d = r.to_json()
    assert d["states_without_reduction_at_least"] == 3200 and "reduction_factor" not in d
    assert "lower bound" in d["reason"]


def test_representative_classes_equal_the_reference_form():
    """The compact key (numbered records, least image) induces the same classes as the
    reference key (the set of images of the multiset of records)."""
    from itertools import combinations

    from kverify.check.robots import RobotSystem

    system = build_system(I4, "one-axis", "async")
    model = RobotSystem(system, I4, "one-axis")
    frontier, states = model.init_states(), []
    for _ in range(5):
        nxt = []
        for s in frontier:
            states.append(s)
            nxt.extend(model.next_state(s, a) for a in model.actions(s))
        frontier = nxt[:40]
    assert len(states) > 40
    ref = [frozenset(model._image(s, g) for g in model.group) for s in states]
    rep = [model.representative(s) for s in states]
    merged = 0
    for i, j in combinations(range(len(states)), 2):
        assert (rep[i] == rep[j]) == (ref[i] == ref[j])
        merged += ref[i] == ref[j] and states[i].key() != states[j].key()
    assert merged > 0  # some mirror images / renamings were really merged
def test_timeout_is_shared_by_both_runs():
    i2 = Configuration((pt(-3, 4), pt(3, 6)), F2, 1, name="I2, k = 1")
    r = check_instance(i2, "one-axis", "async", timeout=1)
    assert r.outcome == "incomplete" and r.runs["reduced"].outcome.reason == "timeout"
    assert "full" not in r.runs  # nothing was left of the budget for the unreduced run
