"""Quality tests: the search finds and shrinks planted bugs to small, readable examples.

1. A classifier with one theorem's inequality flipped (Theorem 3.7.3: ``n > 2 m_1`` becomes
   ``n >= 2 m_1``), monkeypatched into ``kverify.models.one_axis``: the property
   ``classifier-literal`` (classifier against kverify's own literal reading) must fail on a
   configuration with exactly ``n = 2 m_1``.
2. An algorithm variant with a broken tie-break (AlgorithmOneAxis whose rank tie-break is
   replaced by the robot's *local* x order, which depends on the frame the adversary picks),
   registered through the plug-in interface as ``test_search_planted:broken_tie_break`` (this
   module is on ``sys.path`` under pytest), not in kverify's algorithm registry.
"""

from __future__ import annotations

import pytest

from kverify import strategies as S
from kverify.numbers import sign
from kverify.search import PROPERTIES, run_property
from kverify.search.properties import Property, simulation_check


def broken_tie_break(snapshot):
    """PLANTED BUG: AlgorithmOneAxis with ties broken by local x instead of the rank."""
    from kverify.algorithms import algorithm_one_axis as oneaxis

    saved = oneaxis._cmp_rank
    oneaxis._cmp_rank = lambda v, p, q, xdir: sign(q.x - p.x) or sign(p.y - q.y)
    try:
        return oneaxis.algorithm_one_axis(snapshot)
    finally:
        oneaxis._cmp_rank = saved


def _prop(claim: str, name: str) -> Property:
    return next(p for p in PROPERTIES[claim] if p.name == name)


def test_flipped_inequality_in_the_classifier_is_found_and_shrunk(monkeypatch):
    from kverify.models import one_axis

    def flipped(fa):
        if fa.cls == "I5" and not fa.ry and fa.k == 1 and fa.n >= 2 * fa.m1:   # planted: >=
            return {"m1": str(fa.m1), "2m1": str(2 * fa.m1)}
        return None

    prop = _prop("thm-3.7.3", "classifier-literal")
    clean = run_property(prop, max_examples=60, seed_value=0, save=False, use_database=False)
    assert clean["outcome"] == "pass", clean
    monkeypatch.setattr(one_axis, "crit_3_7_3", flipped)
    monkeypatch.setattr(one_axis, "_SLACK", tuple((num, flipped if num == "3.7.3" else crit)
                                                  for num, crit in one_axis._SLACK))
    r = run_property(prop, max_examples=300, seed_value=0, save=False, use_database=False)
    assert r["outcome"] == "fail", r
    d, cfg = r["data"], r["config"]
    assert d["classifier_verdict"] == "unsolvable" and d["literal_verdict"] == "solvable"
    assert d["classifier_theorems"] == ["3.7.3"]
    assert cfg["k"] == 1 and len(cfg["robots"]) <= 4 and len(cfg["fixed"]) <= 5, cfg
    coords = [abs(int(x)) for p in cfg["robots"] + cfg["fixed"] for x in p if "/" not in x]
    assert max(coords) <= 3, cfg                              # small integers


@pytest.mark.slow
def test_broken_tie_break_algorithm_is_found_and_shrunk():
    """Minutes under load: simulations of AlgorithmOneAxis and of the broken variant."""
    def strategy():
        return st_one_axis().filter(lambda c: c.m >= 2)

    spec = "test_search_planted:broken_tie_break"
    broken = Property("thm-3.5.10", "planted-tie-break", "planted", strategy,
                      simulation_check(spec, seeds=(0,), max_events=1500), partial=True)
    r = run_property(broken, max_examples=100, seed_value=0, save=False, use_database=False)
    assert r["outcome"] == "fail", r
    assert len(r["config"]["robots"]) <= 4 and len(r["config"]["fixed"]) <= 4, r["config"]
    good = Property("thm-3.5.10", "one-axis", "reference", strategy,
                    simulation_check("one-axis", seeds=(0,), max_events=1500), partial=True)
    assert run_property(good, max_examples=100, seed_value=0, save=False,
                        use_database=False)["outcome"] == "pass"


def st_one_axis():
    from hypothesis import strategies as st

    return st.one_of(*[S.one_axis_configurations(c, "n=km", max_k=2, bound=5)
                       for c in ("I1", "I2", "I3", "I4", "I5")])
