"""Issue 17 / 19 in the checker: compact stored states, the own SCC algorithm, the
TransitionSystem base class, frozen Options and the Instance/Budget records.

Every change here is representation only: the tests compare against an independent reference
(networkx for the components, the engine state itself for the encoding, the duck-typed model
for the base class, ``check_instance`` for ``decide``), and the pinned state counts of
tests/test_check_core.py, test_check_robots.py and test_counterexamples.py stay as they were.
No test depends on time.
"""

from __future__ import annotations

import dataclasses
import random

import networkx as nx
import pytest

from kverify.check import check
from kverify.check.decide import Budget, Instance, build_system, check_instance, decide
from kverify.check.explore import Options, _Search
from kverify.check.instances import REFERENCE
from kverify.check.liveness import strongly_connected_components
from kverify.check.protocol import Property, TransitionSystem, as_system
from kverify.check.robots import RobotSystem
from kverify.check.toy import TinyRobots, TwoPhaseCommit


def test_scc_matches_networkx_on_random_graphs():
    for seed in range(300):
        rnd = random.Random(seed)
        n = rnd.randint(1, 40)
        succ = {u: {v: () for v in rnd.sample(range(n), rnd.randint(0, min(4, n)))}
                for u in range(n)}
        nodes = set(rnd.sample(range(n), rnd.randint(1, n)))
        g = nx.DiGraph()
        g.add_nodes_from(nodes)
        for u in nodes:
            g.add_edges_from((u, v) for v in succ[u] if v in nodes)
        want = sorted(sorted(c) for c in nx.strongly_connected_components(g))
        got = sorted(sorted(c) for c in strongly_connected_components(succ, nodes))
        assert got == want, seed


def test_scc_deep_chain_needs_no_recursion():
    n = 20_000
    succ = {i: [(i + 1) % n] for i in range(n)}
    comps = strongly_connected_components(succ, range(n))
    assert len(comps) == 1 and len(comps[0]) == n


@pytest.mark.parametrize("scheduler", ["async", "ssync"])
def test_encode_decode_round_trip_on_explored_states(scheduler):
    cfg = REFERENCE["i4-k1"]
    system = build_system(cfg, "one-axis", scheduler)
    m = RobotSystem(system, cfg, "one-axis", goal=system.resolved.goal)
    s = _Search(m, Options(max_states=400))
    try:
        s.bfs()
    except BaseException as e:  # the budget stop
        assert type(e).__name__ == "_Stop"
    g = s.graph
    assert len(g) == 400
    for i in range(len(g)):
        code = g.states[i]
        # issue 17, fourth pass: the small integers packed into one integer
        from kverify.check.robots import _unpack
        raw = _unpack(code) if isinstance(code, int) else code
        assert isinstance(raw, tuple) and all(isinstance(x, int) for x in raw)
        st = m.decode(code)
        assert m.encode(st) == code
        assert st == m.decode(m.encode(st))
        # every field, the counters and the plans' reasons included (not compared by ==)
        assert st.__dict__.keys() == m.decode(code).__dict__.keys()
        assert [r.reason for r in st.robots] == [r.reason for r in m.decode(code).robots]
        assert g.index[s.key(st)] == i


def test_key_is_small_ints_with_the_old_equality():
    cfg = REFERENCE["i4-k1"]
    system = build_system(cfg, "one-axis", "async")
    m = RobotSystem(system, cfg, "one-axis", goal=system.resolved.goal)
    s0 = m.init_states()[0]
    succ = [m.next_state(s0, a) for a in m.actions(s0)]
    keys = [m.key(t) for t in succ]
    assert all(isinstance(x, int) for k in keys for x in k)
    for t, k in zip(succ, keys):
        for t2, k2 in zip(succ, keys):
            assert (k == k2) == (t.key() == t2.key() and t.ghost == t2.ghost)


class _DuckTPC:
    """TwoPhaseCommit without the base class: every hook found by the adapter."""

    def __init__(self, n):
        self.inner = TwoPhaseCommit(n)

    def __getattr__(self, name):
        if name in ("init_states", "actions", "next_state", "properties", "representative"):
            return getattr(self.inner, name)
        raise AttributeError(name)


def test_base_class_and_duck_typed_model_give_the_same_results():
    for sym in (False, True):
        a = check(TwoPhaseCommit(3), symmetry=sym)
        b = check(_DuckTPC(3), symmetry=sym)
        assert (a.outcome.name, a.states, a.statuses) == (b.outcome.name, b.states, b.statuses)
    assert check(TwoPhaseCommit(3)).states == 288
    live = check(TinyRobots(4, 2, stuck=True), symmetry=True)
    assert live.outcome.kind == "livelock"


def test_base_class_defaults():
    class Two(TransitionSystem):
        def init_states(self):
            return [0]

        def actions(self, s):
            return [1] if s == 0 else []

        def next_state(self, s, a):
            return s + a

        def properties(self):
            return [Property.eventually("ends", lambda m, s: s == 1)]

    t = Two()
    assert as_system(t) is t
    assert (t.key(3), t.representative(3), t.intern(3), t.encode(3), t.decode(3)) == (3,) * 5
    assert t.within_boundary(0) and t.fair(frozenset()) and tuple(t.fairness_labels(0, 1)) == ()
    r = check(t, symmetry=True)
    assert r.outcome.name == "verified" and r.states == 2
    with pytest.raises(TypeError, match="not a transition system"):
        as_system(object())


def test_options_are_frozen_and_check_copies_them():
    opts = Options(max_states=10)
    with pytest.raises(dataclasses.FrozenInstanceError):
        opts.symmetry = True  # type: ignore[misc]
    r = check(TwoPhaseCommit(3), opts, symmetry=True, max_states=None)
    assert opts.symmetry is False and opts.max_states == 10
    assert r.symmetry is True and r.outcome.name == "verified"
    with pytest.raises(TypeError, match="unknown option"):
        check(TwoPhaseCommit(3), opts, colour="red")


def test_decide_with_records_equals_check_instance():
    cfg = REFERENCE["i4-k1"]
    a = check_instance(cfg, "one-axis", "fsync")
    b = decide(Instance(cfg, "one-axis", "fsync"))
    assert (a.outcome, a.states, a.states_without_reduction, a.statuses) == (
        b.outcome, b.states, b.states_without_reduction, b.statuses)
    assert (a.states, a.states_without_reduction) == (169, 315)
    c = decide(dataclasses.replace(Instance(cfg, "one-axis"), scheduler="ssync"),
               Budget(compare=False))
    assert (c.outcome, c.states, c.states_without_reduction) == ("verified", 276, None)
