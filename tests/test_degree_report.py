"""The degree in a run's report of its largest coordinate is bounded work (issue 14).

``kverify check ... --out`` on o2-phase4-k2 (script M42's z_iq) spent more than 10 minutes in
``engine.simulation._largest_report``: the degree came from the general minimal polynomial
(FLINT's composed resultants). :func:`kverify.engine.simulation.degree_report` computes it only
where it is cheap (the exact tower over at most 6 generators) and otherwise reports a proven
upper bound. The bound on the work is checked by refusing every unbounded exact computation
(composed resultants, qqbar, Calcium) during the call, never by a time.
"""

from __future__ import annotations

import glob
import os

import pytest

import kverify.numbers.algebraic as alg
from kverify.engine.exact import decode
from kverify.engine.simulation import degree_report
from kverify.fileformat import load_json
from kverify.numbers import Q, minimal_polynomial, sqrt

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PHASE4_K2 = os.path.join(ROOT, "counterexamples", "opaque", "repair-seen",
                         "check-opaque-2-opaque-zero-lights-fsync-b1d9f500-livelock-termination-"
                         "every-fair.trace.json")


@pytest.fixture
def bounded(monkeypatch):
    """Every unbounded exact computation raises while the fixture is active."""

    def refuse(*args, **kwargs):
        raise AssertionError("an unbounded exact computation was started")

    for name in ("composed", "squared_argument", "_qqbar_of", "_ca_of"):
        monkeypatch.setattr(alg, name, refuse)


def _nested(primes) -> object:
    x = Q(0)
    for p in primes:
        x = sqrt(x + p)
    return x


def test_the_z_iq_coordinates_of_o2_phase4_k2_are_reported_without_resultants(bounded):
    trace = load_json(PHASE4_K2)
    move = trace["events"][15]
    assert move["kind"] == "move" and move["robot"] == 7
    for c in move["pos"]:
        r = degree_report(decode(c, checked=False))   # kverify's own file: 7 square roots
        assert r["degree"] is None and r["degree_log2_at_most"] == 7
        assert "not computed" in r["degree_reason"]


def test_beyond_the_tower_only_a_bound_is_reported(bounded):
    r = degree_report(_nested((2, 3, 5, 7, 11, 13, 17, 19)))
    assert r["degree"] is None and r["degree_log2_at_most"] == 8
    x = sum((sqrt(Q(p)) for p in (2, 3, 5, 7, 11, 13, 17)), Q(0))
    r = degree_report(x)
    assert r["degree"] is None and r["degree_log2_at_most"] == 7   # the true degree is 2^7


def test_exact_degree_inside_the_tower_without_resultants(bounded):
    assert degree_report(Q(5, 3)) == {"degree": 1}
    assert degree_report(sqrt(Q(2)) + sqrt(Q(3))) == {"degree": 4}
    assert degree_report(_nested((2, 3, 5))) == {"degree": 8}
    x = sqrt(3 + 2 * sqrt(Q(2))) - sqrt(Q(2))                      # = 1
    assert degree_report(x) == {"degree": 1}


@pytest.mark.parametrize("make", [
    lambda: sqrt(Q(2)) + sqrt(Q(3)),
    lambda: _nested((2, 3)) * sqrt(Q(5)) - Q(1, 3),
    lambda: sqrt(3 + 2 * sqrt(Q(2))) - sqrt(Q(2)),
    lambda: (sqrt(Q(2)) + 1) / (sqrt(_nested((3, 7))) + 2),
])
def test_the_bound_without_the_tower_is_an_upper_bound(monkeypatch, make):
    """With the tower off (``KVERIFY_LEGACY=tower``) the report walks the expression; its bound
    is compared with the exact degree (small numbers: the resultants are cheap here)."""
    monkeypatch.setenv("KVERIFY_LEGACY", "tower")
    r = degree_report(make())
    exact = len(minimal_polynomial(make())) - 1
    assert r["degree"] in (None, exact)
    if r["degree"] is None:
        assert exact <= 2 ** r["degree_log2_at_most"]


def test_replaying_the_phase4_k2_trace_reports_without_unbounded_computation(monkeypatch):
    """``kverify replay`` runs the same loop (``run_system``, whose report hung). The run itself
    may decide signs exactly; the report at its end (``degree_report``) may not start any
    unbounded computation."""
    import kverify.engine.simulation as sim
    from kverify.engine.replay import replay

    calls = []
    inner = sim.degree_report

    def refuse(*args, **kwargs):
        raise AssertionError("an unbounded exact computation was started by the report")

    def guarded(x):
        saved = {n: getattr(alg, n) for n in ("composed", "squared_argument", "_qqbar_of",
                                              "_ca_of")}
        for n in saved:
            setattr(alg, n, refuse)
        try:
            out = inner(x)
        finally:
            for n, f in saved.items():
                setattr(alg, n, f)
        calls.append(out)
        return out

    monkeypatch.setattr(sim, "degree_report", guarded)
    res = replay(load_json(PHASE4_K2))
    assert res.ok and res.result is not None and res.result["stopped"] == "stuck"
    assert len(calls) == 1 and calls[0]["degree"] is None
