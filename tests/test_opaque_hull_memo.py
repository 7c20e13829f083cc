"""The opaque hull memo keyed by the points' identity (kverify.algorithms.opaque_notions.
_hull_edges; KVERIFY_LEGACY=hull-by-value keeps the memo keyed by values): the same edges, and
the same outcome, state count and property statuses on bounded explorations, including the
claims run's order (the whole graph, then the depth-bounded rerun in the same process).
Bounded by state counts, not by time."""

from __future__ import annotations

from kverify.algorithms import opaque_notions as on
from kverify.check import Options, check
from kverify.geometry import Point
from kverify.numbers import Q, sqrt
from kverify.proofs.chapter5 import Instance5, chapter5_model


def test_equal_points_of_another_construction_get_the_same_edges(monkeypatch):
    a = (Point(Q(0), Q(0)), Point(Q(4), Q(0)), Point(sqrt(Q(2)), Q(3)))
    b = (Point(Q(0), Q(0)), Point(Q(4), Q(0)), Point(sqrt(Q(8)) / 2, Q(3)))
    want = on._hull_edges_of(a)
    assert len(want) == 3
    for legacy in ("hull-by-value", None):
        if legacy:
            monkeypatch.setenv("KVERIFY_LEGACY", legacy)
        else:
            monkeypatch.delenv("KVERIFY_LEGACY", raising=False)
        for pts in (a, b, a):
            got = on._hull_edges(pts)
            assert [(p == q, r == s) for (p, r), (q, s) in zip(got, want)] == \
                [(True, True)] * len(want)
    # a hit is the identical points only
    assert on._hull_edges(a) is on._hull_edges(a)


def _rows(key: str, sched: str, rs: str, n: int) -> list:
    out = []
    for depth in (None, 3):                 # as kverify.proofs.chapter5.chapter5_evidence
        r = check(chapter5_model(Instance5(key, sched, rs)),
                  Options(max_states=n, max_depth=depth, symmetry=True, stop_on_first=False))
        out.append((r.outcome.name, r.states, dict(sorted(r.statuses.items()))))
    return out


def test_verdicts_and_state_counts_unchanged(monkeypatch):
    on._HULL_MEMO.clear()
    on._HULL_MEMO_ID.clear()
    monkeypatch.setenv("KVERIFY_LEGACY", "hull-by-value")
    old = _rows("o2-fixed-outside", "fsync", "repair-seen", 80)
    monkeypatch.delenv("KVERIFY_LEGACY")
    new = _rows("o2-fixed-outside", "fsync", "repair-seen", 80)
    assert old == new
    assert new[0][1] == 80 and new[1][1] == 80
