"""The stop family memoized on the path (kverify.engine.semantics) and the opaque hull memoized
on the robots (kverify.algorithms.opaque_notions) change no verdict: the same outcome, state
count and property statuses as the previous code (``KVERIFY_LEGACY=stops,opaque-hull``) on
count-bounded explorations, and the same stop fractions and non-rigid answers record by record
(issue 14, o2-fixed-outside; benchmarks/bench_opaque_stops.py)."""

from __future__ import annotations

import os

import pytest

from kverify.check import Options, check
from kverify.engine.semantics import System
from kverify.engine.state import RobotState
from kverify.geometry import pt
from kverify.numbers import Q, sqrt
from kverify.proofs.chapter5 import Instance5, chapter5_model

OLD = "stops,opaque-hull"


def _run(inst: Instance5, max_states: int, old: bool) -> tuple:
    prev = os.environ.get("KVERIFY_LEGACY")
    if old:
        os.environ["KVERIFY_LEGACY"] = OLD
    else:
        os.environ.pop("KVERIFY_LEGACY", None)
    try:
        r = check(chapter5_model(inst), Options(max_states=max_states, symmetry=True,
                                                stop_on_first=False))
    finally:
        if prev is None:
            os.environ.pop("KVERIFY_LEGACY", None)
        else:
            os.environ["KVERIFY_LEGACY"] = prev
    return r.outcome.name, r.states, dict(r.statuses)


@pytest.mark.parametrize("inst,max_states", [
    (Instance5("o2-fixed-outside", "fsync", "default"), 60),
    (Instance5("o2-fixed-outside", "ssync", "default"), 30),
    (Instance5("o2-interior", "fsync", "repair-seen"), 40),
    (Instance5("o1-fasym-outside", "ssync", "repair"), 30),
])
def test_memoized_stops_and_hull_keep_every_verdict(inst, max_states):
    new = _run(inst, max_states, old=False)
    old = _run(inst, max_states, old=True)
    assert new == old


def _record(start, dest, frac=Q(0)) -> RobotState:
    return RobotState(start, phase="planned", start=start, dest=dest, frac=frac)


def test_stop_family_and_may_end_agree_with_the_exact_rule_record_by_record():
    def alg(s):  # never called
        raise AssertionError

    system = System((pt(0, 0),), 1, alg, delta=Q(1, 10), scheduler="ssync")
    paths = [(pt(0, 0), pt(3, 4)), (pt(0, 0), pt(Q(1, 10), 0)), (pt(0, 0), pt(Q(1, 5), 0)),
             (pt(1, 1), pt(1 + sqrt(2), 2)), (pt(0, 0), pt(Q(3, 40), Q(1, 10)))]
    for start, dest in paths:
        for frac in (Q(0), Q(1, 4), sqrt(2) / 10):
            r = _record(start, dest, frac)
            fresh = _record(pt(start.x, start.y), pt(dest.x, dest.y), frac)  # equal, new objects
            for rec in (r, fresh, r):
                state = type("S", (), {"robots": (rec,)})()
                new = system.stop_fracs(state, 0)
                ends = [system.may_end(rec, f) for f in new]
                os.environ["KVERIFY_LEGACY"] = "stops"
                try:
                    old = system.stop_fracs(state, 0)
                    old_ends = [system.may_end(rec, f) for f in old]
                finally:
                    os.environ.pop("KVERIFY_LEGACY", None)
                assert len(new) == len(old) and all(a == b for a, b in zip(new, old))
                assert ends == old_ends
    # the second record of a path gets the first one's fraction objects (equal events are then
    # identical: no exact equality proof in the checker's event table)
    a = _record(pt(0, 0), pt(1 + sqrt(2), 2))
    b = _record(pt(0, 0), pt(1 + sqrt(2), 2))
    sa = system.stop_fracs(type("S", (), {"robots": (a,)})(), 0)
    sb = system.stop_fracs(type("S", (), {"robots": (b,)})(), 0)
    assert len(sa) == 3 and all(x is y for x, y in zip(sa, sb))


@pytest.mark.parametrize("inst,max_states", [
    (Instance5("o1-fasym-outside", "fsync", "fixed-q"), 40),
    (Instance5("o1-fasym-outside", "ssync", "default"), 25),
    (Instance5("o2-phase4-red", "fsync", "repair-seen-fixed-q"), 40),
])
def test_measure_from_the_stop_fraction_keeps_every_verdict(inst, max_states):
    """When q_i(t') = q_i(t), g_i(t) - g_i(t') - delta is decided from the stop fraction and the
    non-rigid rule (exact by construction: the move is along the straight path to q_i(t));
    ``KVERIFY_LEGACY=measure-stop`` decides it from the distances. Same outcome, states and
    statuses, with the measure met (not vacuous)."""
    from kverify.check.opaque_properties import MEASURES, measure_property_name

    prev = os.environ.get("KVERIFY_LEGACY")
    out = []
    try:
        for legacy in ("measure-stop", None):
            if legacy:
                os.environ["KVERIFY_LEGACY"] = legacy
            else:
                os.environ.pop("KVERIFY_LEGACY", None)
            r = check(chapter5_model(inst), Options(max_states=max_states, symmetry=True,
                                                    stop_on_first=False))
            out.append((r.outcome.name, r.states, dict(r.statuses)))
    finally:
        if prev is None:
            os.environ.pop("KVERIFY_LEGACY", None)
        else:
            os.environ["KVERIFY_LEGACY"] = prev
    assert out[0] == out[1]
    alg = inst.model_algorithm[1]
    met = [measure_property_name(alg, p) for p in MEASURES[alg]
           if out[1][2].get(measure_property_name(alg, p)) not in ("not-applicable", None)]
    assert met, out[1][2]
