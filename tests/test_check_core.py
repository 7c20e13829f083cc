"""The generic checker core: pinned state counts, outcomes, budgets, liveness, witnesses."""

from __future__ import annotations

import doctest
import math
from itertools import permutations

import pytest
from hypothesis import given, settings, strategies as st

import kverify.check.explore as explore_mod
import kverify.check.liveness as liveness_mod
import kverify.check.protocol as model_mod
import kverify.check.outcome as outcome_mod
import kverify.check.toy as toy_mod
from kverify.check import Counterexample, Incomplete, Property, Verified, check
from kverify.check.toy import TinyRobots, TwoPhaseCommit


# -- pinned counts against stateright (examples/2pc.rs) ---------------------------------------
@pytest.mark.parametrize("n,expected", [(3, 288), (5, 8832)])
@pytest.mark.parametrize("strategy", ["bfs", "dfs"])
def test_2pc_counts_match_stateright(n, expected, strategy):
    r = check(TwoPhaseCommit(n), strategy=strategy)
    assert isinstance(r.outcome, Verified) and r.outcome.bound["exhaustive"]
    assert r.states == expected
    assert r.statuses == {"consistent": "holds", "abort agreement": "witnessed",
                          "commit agreement": "witnessed"}


def test_2pc_stateright_symmetry_count_665():
    r = check(TwoPhaseCommit(5, "stateright"), symmetry=True, strategy="dfs")
    assert r.states == 665 and isinstance(r.outcome, Verified)


def _orbits(model, states):
    seen, count = set(), 0
    perms = list(permutations(range(model.n)))
    for s in states:
        if s in seen:
            continue
        count += 1
        seen.update(model.permute(s, p) for p in perms)
    return count


def test_2pc_canonical_symmetry_counts_orbits_exactly():
    model = TwoPhaseCommit(4)
    full = check(model)
    reduced = check(model, symmetry=True)
    # independent count: orbits of the full reachable set under all 4! renamings
    from kverify.check.explore import _Search, Options
    s = _Search(model, Options())
    s.bfs()
    assert len(s.graph.states) == full.states
    assert reduced.states == _orbits(model, [s.graph.state(i) for i in range(len(s.graph))])
    assert reduced.states < full.states


def test_tiny_robots_closed_form_counts():
    for cells, robots in [(4, 2), (5, 3), (6, 2)]:
        full = check(TinyRobots(cells, robots))
        red = check(TinyRobots(cells, robots), symmetry=True)
        assert full.states == math.perm(cells, robots)
        assert red.states == math.comb(cells, robots)
        assert full.statuses["termination"] == "holds"
        assert isinstance(full.outcome, Verified) and isinstance(red.outcome, Verified)


# -- counterexamples are checked, not just reported ---------------------------------------------
def _replays(model, path):
    """Every step's state is next_state of the previous state under its action."""
    assert path[0].action is None and path[0].state in model.init_states()
    for a, b in zip(path, path[1:]):
        assert b.action in list(model.actions(a.state))
        assert model.next_state(a.state, b.action) == b.state


def test_broken_variant_gives_shortest_collision():
    model = TinyRobots(5, 3, broken=True)
    r = check(model)
    cex = r.outcome
    assert isinstance(cex, Counterexample) and cex.kind == "always"
    assert cex.property == "no collision" and cex.length == 1
    _replays(model, cex.path)
    last = cex.path[-1].state
    assert len(set(last)) < len(last)


def test_bfs_counterexample_is_shortest_dfs_may_be_longer():
    model = TinyRobots(6, 2, broken=True)
    bfs = check(model).outcome
    dfs = check(model, strategy="dfs").outcome
    assert bfs.length == 1 and dfs.length >= bfs.length
    _replays(model, dfs.path)


def test_livelock_is_a_fair_replayable_lasso():
    model = TinyRobots(5, 3, stuck=True)
    cex = check(model).outcome
    assert cex.kind == "livelock" and cex.property == "termination"
    _replays(model, cex.path)
    cyc = cex.path[cex.cycle_start:]
    assert cyc[0].state == cyc[-1].state
    assert {s.action[1] for s in cyc[1:]} == {0, 1, 2}  # every robot activated: fair
    assert not any(model.is_final(s.state) for s in cex.path)


def test_fair_livelock_found_under_symmetry_is_concrete():
    """The quotient cycle is unfolded into a concrete, fair, exactly replayable lasso."""
    model = TinyRobots(5, 3, stuck=True)
    r = check(model, symmetry=True)
    assert r.statuses["termination"] == "violated"
    cex = r.outcome
    assert cex.kind == "livelock" and cex.exact_replay
    _replays(model, cex.path)
    cyc = cex.path[cex.cycle_start:]
    assert cyc[0].state == cyc[-1].state
    assert {s.action[1] for s in cyc[1:]} == {0, 1, 2}


@pytest.mark.parametrize("cells,robots,stuck", [(4, 2, False), (5, 3, False), (6, 3, False),
                                                (4, 2, True), (5, 2, True), (6, 3, True)])
def test_termination_under_symmetry_agrees_with_full_run(cells, robots, stuck):
    full = check(TinyRobots(cells, robots, stuck=stuck))
    red = check(TinyRobots(cells, robots, stuck=stuck), symmetry=True)
    assert red.statuses["termination"] == full.statuses["termination"]
    assert red.statuses["termination"] == ("violated" if stuck else "holds")


def test_unfair_self_loops_do_not_make_a_livelock_under_symmetry():
    """Blocked robots make null moves (self-loops labelled with one robot): not fair."""
    r = check(TinyRobots(6, 3), symmetry=True)
    assert r.cycles > 0  # the quotient has cycles ...
    assert r.statuses["termination"] == "holds"  # ... none of them fair


def test_key_hook_merges_states():
    class Counters(_Line):
        def next_state(self, s, a):
            return (s[0] + 1) % 3, s[1] + 1   # (value, event counter)

        def init_states(self):
            return [(0, 0)]

        def key(self, s):
            return s[0]

        def properties(self):
            return []

    r = check(Counters())
    assert r.states == 3 and r.outcome.bound["exhaustive"]


def test_unfair_cycles_are_not_livelocks():
    # every blocked robot makes null moves (self-loops) but the others progress: not a livelock
    r = check(TinyRobots(5, 3))
    assert r.cycles > 0 and r.statuses["termination"] == "holds"


class _Deadlock:
    def init_states(self):
        return [0]

    def actions(self, s):
        return [1] if s < 2 else []

    def next_state(self, s, a):
        return s + a

    def properties(self):
        return [Property.eventually("reach 5", lambda m, s: s == 5)]


def test_deadlock_found():
    cex = check(_Deadlock()).outcome
    assert cex.kind == "deadlock" and [s.state for s in cex.path] == [0, 1, 2]


class _Line:
    """0 -> 1 -> 2 -> ... (infinite), with an invariant that fails at ``bad``."""

    def __init__(self, bad=None, branching=1):
        self.bad, self.b = bad, branching

    def init_states(self):
        return [0]

    def actions(self, s):
        return range(self.b)

    def next_state(self, s, a):
        return s * self.b + a + 1

    def properties(self):
        return [Property.always("not bad", lambda m, s: s != m.bad),
                Property.eventually("reach 10", lambda m, s: s >= 10)]


def test_depth_bound_is_reported_and_not_exhaustive():
    r = check(_Line(), max_depth=5)
    assert isinstance(r.outcome, Verified)
    assert r.outcome.bound["depth"] == 5 and not r.outcome.bound["exhaustive"]
    assert r.statuses["not bad"] == "holds-within-bound"
    assert r.statuses["reach 10"] == "holds-within-bound"
    assert r.frontier == 1 and r.states == 6


def test_state_budget_gives_incomplete_never_verified():
    r = check(_Line(), max_states=50)
    assert isinstance(r.outcome, Incomplete) and r.outcome.reason == "max-states"
    assert r.outcome.explored == 50
    assert r.statuses["not bad"] == "unknown"


def test_timeout_gives_incomplete():
    r = check(_Line(branching=2), timeout=0.05)
    assert isinstance(r.outcome, Incomplete) and r.outcome.reason == "timeout"


def test_timeout_skips_the_termination_analysis(monkeypatch):
    """A timeout bounds the whole check: no liveness analysis runs after it (it could take
    longer than the exploration on a large graph)."""
    def boom(search, g):
        raise AssertionError("termination analysis ran after the timeout")

    monkeypatch.setattr(explore_mod, "_analyse_eventually_all", boom)
    r = check(_Line(branching=2), timeout=0.05)
    assert isinstance(r.outcome, Incomplete) and r.outcome.reason == "timeout"
    assert r.statuses["reach 10"] == "unknown"


def test_termination_analysis_runs_under_the_deadline(monkeypatch):
    """An exploration that finishes in time but whose termination analysis outlives the
    deadline is incomplete, with termination unknown and the safety verdicts kept."""
    import time as time_mod

    finished = []

    def slow(search, g):
        time_mod.sleep(5)  # SIGALRM interrupts the sleep
        finished.append(True)
        return 0

    monkeypatch.setattr(explore_mod, "_analyse_eventually_all", slow)
    r = check(_Deadlock(), timeout=0.3)
    assert not finished   # the deadline stopped the analysis (no wall-clock assertion)
    assert isinstance(r.outcome, Incomplete)
    assert "termination analysis" in r.outcome.reason and "reach 5" in r.outcome.reason
    assert r.statuses["reach 5"] == "unknown"


def test_timeout_tick_inside_a_finalizer_is_deferred():
    """Python drops exceptions raised in finalizers and gc callbacks; the alarm handler leaves
    those frames alone (the repeating timer stops the run at its next tick)."""
    import gc
    import types

    def gc_hook(phase, info):  # a registered gc callback, as Hypothesis installs one
        pass

    def frame_of(code):
        return types.SimpleNamespace(f_code=code)

    gc.callbacks.append(gc_hook)
    try:
        assert explore_mod._raise_timeout(14, frame_of(gc_hook.__code__)) is None
    finally:
        gc.callbacks.remove(gc_hook)
    named_del = types.SimpleNamespace(co_name="__del__")
    assert explore_mod._raise_timeout(14, frame_of(named_del)) is None
    with pytest.raises(explore_mod._Stop):  # an ordinary frame, and a callback no longer registered
        explore_mod._raise_timeout(14, frame_of(gc_hook.__code__))


def test_interrupt_gives_incomplete():
    calls = []
    r = check(_Line(), should_stop=lambda: calls.append(1) or len(calls) > 3)
    assert isinstance(r.outcome, Incomplete) and r.outcome.reason == "interrupted"


def test_stop_all_stops_the_next_exploration_before_it_starts():
    """After :func:`stop_all` (the CLI's SIGTERM handler) an exploration returns at once as
    interrupted, without expanding a state; :func:`clear_stop_all` re-arms the process."""
    from kverify.check.explore import clear_stop_all, stop_all

    whole = check(_Line(), max_states=50)          # the line is infinite: a state budget
    assert whole.outcome.reason == "max-states" and whole.outcome.explored == 50
    stop_all()
    try:
        r = check(_Line(), max_states=50)
    finally:
        clear_stop_all()
    assert isinstance(r.outcome, Incomplete) and r.outcome.reason == "interrupted"
    assert r.outcome.explored <= 1
    again = check(_Line(), max_states=50)
    assert again.outcome.reason == "max-states" and again.outcome.explored == 50


def test_violation_found_before_budget():
    r = check(_Line(bad=7), max_states=1000)
    assert isinstance(r.outcome, Counterexample) and r.outcome.length == 7


def test_transition_property_and_boundary():
    class M(_Line):
        def properties(self):
            return [Property.transition("increase", lambda m, s, a, t: t > s),
                    Property.transition("small steps", lambda m, s, a, t: t - s < 2
                                        or f"jump {s}->{t}")]

        def within_boundary(self, s):
            return s < 20

    r = check(M())
    assert r.statuses == {"increase": "holds-within-bound", "small steps": "holds-within-bound"}
    assert isinstance(r.outcome, Verified) and not r.outcome.bound["exhaustive"]
    r2 = check(M(branching=2))
    assert isinstance(r2.outcome, Counterexample) and r2.outcome.kind == "transition"
    assert r2.outcome.reason.startswith("jump")


def test_collect_all_violations():
    r = check(TinyRobots(5, 3, broken=True, stuck=True), stop_on_first=False)
    kinds = {c.property for c in r.counterexamples}
    assert "no collision" in kinds
    assert r.outcome.property == "no collision"  # safety first, then the shortest


def test_sometimes_witness_path_is_a_run():
    model = TwoPhaseCommit(3)
    r = check(model)
    path = r.witnesses["commit agreement"]
    _replays(model, path)
    assert all(x == "committed" for x in path[-1].state.rm_state)


def test_bad_options_named():
    with pytest.raises(TypeError, match="max_dept"):
        check(_Line(), max_dept=3)
    with pytest.raises(ValueError, match="strategy='bogus'"):
        check(_Line(), strategy="bogus")


@settings(max_examples=25, deadline=None)
@given(cells=st.integers(2, 6), robots=st.integers(1, 3), depth=st.integers(0, 6))
def test_bfs_and_dfs_agree_on_depth_bounded_counts(cells, robots, depth):
    robots = min(robots, cells)
    a = check(TinyRobots(cells, robots), max_depth=depth)
    b = check(TinyRobots(cells, robots), max_depth=depth, strategy="dfs")
    assert a.states == b.states
    assert a.outcome.name == b.outcome.name == "verified"


@pytest.mark.parametrize("mod", [explore_mod, liveness_mod, model_mod, outcome_mod, toy_mod,
                                 "kverify.check.instances", "kverify.check.mirror",
                                 "kverify.check.decide", "kverify.check.robots"])
def test_doctests(mod):
    import importlib

    if isinstance(mod, str):
        mod = importlib.import_module(mod)
    res = doctest.testmod(mod)
    assert res.failed == 0 and res.attempted > 0


def test_budget_stop_mid_expansion_is_not_a_deadlock():
    # the state being expanded when the budget runs out is open, not a deadlock
    for n in range(2, 8):
        r = check(_Line(), max_states=n)
        assert isinstance(r.outcome, Incomplete), (n, r.outcome)
        assert r.statuses["reach 10"] == "unknown"


def test_memory_budget_stops_as_incomplete():
    r = check(TwoPhaseCommit(5), max_memory_mb=1)  # any process is above 1 MiB
    assert isinstance(r.outcome, Incomplete) and r.outcome.reason == "max-memory"
    assert r.statuses["consistent"] == "unknown"


class _Carousel:
    """Robots on a ring of ``cells`` that all step one cell clockwise together; the goal (all
    on cell 0) is never reached. Symmetry: rotations of the ring (one class per pattern)."""

    def __init__(self, cells, robots):
        self.cells, self.robots = cells, robots

    def init_states(self):
        return [tuple(range(self.robots))]

    def actions(self, s):
        yield "step"

    def next_state(self, s, a):
        return tuple((p + 1) % self.cells for p in s)

    def properties(self):
        return [Property.eventually("goal", lambda m, s: all(p == 0 for p in s))]

    def representative(self, s):
        return min(tuple(sorted((p + r) % self.cells for p in s)) for r in range(self.cells))

    def fairness_labels(self, s, a):
        return tuple(range(self.robots))

    def fair(self, labels):
        return len(labels) == self.robots


def test_quotient_self_loop_unfolds_into_the_concrete_cycle():
    """The quotient is one class with a self-loop; the concrete livelock has `cells` states."""
    model = _Carousel(5, 2)
    red = check(model, symmetry=True)
    assert red.states == 1
    cex = red.outcome
    assert isinstance(cex, Counterexample) and cex.kind == "livelock" and cex.exact_replay
    _replays(model, cex.path)
    cyc = cex.path[cex.cycle_start:]
    assert cyc[0].state == cyc[-1].state and len(cyc) - 1 == 5
    assert check(model).outcome.kind == "livelock"  # the unreduced run agrees
