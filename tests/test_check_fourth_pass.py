"""Issue 17, fourth pass of the checker: memory (compact successor rows, shared plans and
progress values, array-based Tarjan) that must change no verdict.

``KVERIFY_LEGACY=check4`` selects the path before the pass. Every comparison runs both paths on
the same instance: outcome, statuses, both state counts, the counterexample. No test depends on
time (work is bounded by state counts).
"""

from __future__ import annotations

import random

import pytest

from kverify.check.graph import Graph, SuccRows
from kverify.check.instances import REFERENCE
from kverify.check.liveness import strongly_connected_components
from kverify.numbers import Q


@pytest.fixture
def _both(legacy_pair):
    """Old path (check4) and current path, summarised to the counterexample's cycle."""
    return lambda *args, **kw: legacy_pair("check4", *args, detail="cycle", **kw)


@pytest.mark.parametrize("algorithm", ["one-axis", "one-axis-no-collision-avoidance"])
@pytest.mark.parametrize("scheduler", ["fsync", "async"])
def test_counterexamples_same_as_before(_both, algorithm, scheduler):
    old, new = _both(REFERENCE["saturated-collinear"], algorithm, scheduler)
    assert old == new and new[0] == "counterexample"


def test_livelock_without_progress_measure_same_as_before(_both):
    """The livelock (termination) counterexample comes from the termination analysis (Tarjan
    on the compact rows, cyclic components only)."""
    old, new = _both(REFERENCE["saturated-collinear"], "one-axis", "async",
                     progress_measure=False)
    assert old == new
    assert new[0] == "counterexample" and new[4][1] == "livelock"


def test_i2_async_prefix_same_as_before(_both):
    old, new = _both(REFERENCE["i2-k1"], "one-axis", "async", max_states=1500,
                     compare=False)
    assert old == new
    assert new[1] == 1500


def test_fat_async_same_as_before(monkeypatch):
    from kverify.check.fat_properties import check_fat
    from kverify.check.instances import FAT
    from kverify.readings import Readings

    def run():
        r = check_fat(FAT["fat-j1-chain-k1"], "async", Readings(), delta=Q(1), max_states=2000,
                      compare=False)
        return type(r.outcome).__name__, r.states, sorted(r.statuses.items())

    monkeypatch.setenv("KVERIFY_LEGACY", "check4")
    old = run()
    monkeypatch.delenv("KVERIFY_LEGACY")
    assert run() == old


def test_succ_rows_behave_as_a_list_of_dicts():
    rng = random.Random(7)
    ref: list[dict] = []
    rows = SuccRows()
    for u in range(200):
        ref.append({})
        rows.append({})
        for _ in range(rng.randrange(6)):
            v = rng.randrange(200)
            payload = (("p", rng.randrange(3)),)
            ref[u][v] = payload
            rows.open_row(u)[v] = payload
        rows.freeze(u)
    assert len(rows) == 200 and [rows[u] for u in range(200)] == ref == list(rows)
    rows.open_row(5)[199] = ("late",)  # a re-expanded state adds an edge
    ref[5][199] = ("late",)
    rows.freeze(5)
    assert rows[5] == ref[5]
    rows.truncate(100)
    want = [{v: a for v, a in row.items() if v < 100} for row in ref[:100]]
    assert list(rows) == want


def test_graph_rows_and_edge_payloads():
    g = Graph(record_edges=True)
    assert isinstance(g.succ, SuccRows)
    for i in range(3):
        g.add(i, i, -1, None, 0)
    a = frozenset({0})
    g.edge(0, 1, "x", a)
    g.edge(0, 1, "y", a)          # same labels: the first action is kept
    g.edge(0, 1, "z", frozenset())
    g.edge(0, 2, "w", frozenset())
    g.done(0)
    assert g.succ[0] == {1: ((a, "x"), (frozenset(), "z")), 2: ((frozenset(), "w"),)}
    assert g.succ[1] == {} and not g.succ[1]


@pytest.mark.parametrize("seed", range(40))
def test_array_tarjan_equals_the_dict_one(seed):
    rng = random.Random(seed)
    n = rng.randrange(1, 60)
    succ = {u: [rng.randrange(n) for _ in range(rng.randrange(4))] for u in range(n)}
    nodes = [u for u in range(n) if rng.random() < 0.8]
    full = strongly_connected_components(succ, nodes)
    cyclic = [c for c in full if len(c) > 1 or any(u in succ[u] for u in c)]
    assert strongly_connected_components(succ, nodes, size=n) == full
    assert strongly_connected_components(succ, nodes, size=n, cyclic_only=True) == cyclic
    assert strongly_connected_components(succ, nodes, cyclic_only=True) == cyclic


def test_packed_codes_round_trip_and_fall_back():
    from kverify.check.robots import _pack, _unpack

    for code in [(0,), (3, 0, 70000, -1, 12), (5, -1, -1), tuple(range(40))]:
        packed = _pack(code)
        assert isinstance(packed, int) and _unpack(packed) == code
    big = (1, 1 << 40)
    assert _pack(big) is big  # does not fit in 32 bits: kept as the tuple
    assert len({_pack(c) for c in [(1, 2), (2, 1), (1, 2, -1), (0, 1, 2)]}) == 4


def test_resume_with_compact_rows_and_packed_codes():
    """A checkpoint holds plain dicts and decoded states; a resumed ASYNC run (reduced, with the
    termination analysis) ends as the uninterrupted one."""
    from kverify.check.decide import build_system
    from kverify.check.explore import Options, check
    from kverify.check.robots import RobotSystem

    cfg = REFERENCE["i4-k1"]

    def model():
        system = build_system(cfg, "one-axis", "async")
        return RobotSystem(system, cfg, "one-axis", goal=system.resolved.goal)

    whole = check(model(), Options(symmetry=True))
    snaps = []
    part = check(model(), Options(symmetry=True, max_states=1200, checkpoint=snaps.append,
                                  checkpoint_every=400))
    assert part.outcome.name == "incomplete" and snaps
    snap = snaps[-1]
    assert all(type(row) is dict for row in snap["graph"]["succ"])
    rest = check(model(), Options(symmetry=True, resume=snap))
    assert (rest.outcome.name, rest.states, sorted(rest.statuses.items())) == (
        whole.outcome.name, whole.states, sorted(whole.statuses.items()))
    assert whole.states == 3270
