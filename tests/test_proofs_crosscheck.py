"""Tests of kverify.proofs.crosscheck (definition cross-checks) and kverify.proofs.modelcheck.

Each check is shown to pass on kverify's code and to *fail* when the implementation under test
is deliberately broken (monkeypatched), so a pass is not vacuous.
"""

from __future__ import annotations

from types import SimpleNamespace

import pytest

from kverify.configuration import Configuration
from kverify.geometry import pt
from kverify.numbers import Q
from kverify.proofs import crosscheck as cc
from kverify.proofs import modelcheck as mc
from kverify.proofs.checks import checks_for

NO_CLOCK = float("inf")
"""No wall-clock budget: each scan is bounded by its family (no test depends on speed)."""


@pytest.fixture
def fresh():
    """Empty scan caches before and after a test that breaks an implementation on purpose."""
    cc._CACHE.clear()
    mc._CACHE.clear()
    yield
    cc._CACHE.clear()
    mc._CACHE.clear()


def test_independent_class_examples():
    F = (pt(-2, 0), pt(2, 0), pt(0, 3))
    R = (pt(-1, 1), pt(1, 1), pt(-5, 2), pt(5, 2), pt(-3, 7), pt(3, 7))
    assert cc.independent_one_axis_class(F, R) == "I5"
    F2 = (pt(-2, 0), pt(2, 0))
    assert cc.independent_one_axis_class(F2, (pt(0, 1), pt(1, 1))) == "I2"
    assert cc.independent_one_axis_class(F2, (pt(-1, 1), pt(1, 1))) == "I4"
    assert cc.independent_one_axis_class(F2, (pt(0, 1), pt(-1, 1), pt(1, 1))) == "I3"
    assert cc.independent_one_axis_class((pt(0, 0), pt(3, 1)), (pt(0, 1),)) == "I1"


def test_y_reflection_single_point():
    assert cc.y_reflection_in([pt(2, 5)], Q(2))
    assert not cc.y_reflection_in([pt(2, 5)], Q(1))
    assert cc.y_reflection_in([pt(0, 1), pt(4, 1)], Q(2))
    assert not cc.y_reflection_in([pt(0, 1), pt(4, 2)], Q(2))


def test_f_class_brute():
    assert cc.f_class_brute((pt(0, 0),)) == "FMULT"
    assert cc.f_class_brute((pt(0, 0), pt(2, 0), pt(0, 2), pt(2, 2))) == "FMULT"
    assert cc.f_class_brute((pt(0, 0), pt(2, 0), pt(1, 3))) == "FREFL"
    assert cc.f_class_brute((pt(0, 0), pt(3, 0), pt(1, 2))) == "FASYM"
    assert cc.f_class_brute((pt(2, 1), pt(-1, 2), pt(-2, -1), pt(1, -2))) == "FMULT"  # square
    # two squares turned against each other: rotations of order 4, no line of symmetry
    chiral = (pt(2, 0), pt(0, 2), pt(-2, 0), pt(0, -2), pt(3, 1), pt(-1, 3), pt(-3, -1),
              pt(1, -3))
    assert cc.f_class_brute(chiral) == "FCHIR"


def test_recount_final_example():
    F = (pt(0, 0), pt(10, 0))
    R = (pt(1, 0), pt(-1, 0), pt(11, 0), pt(10, 1))
    r = cc.recount_final(F, R, 2, Q(1))
    assert r["final"] and r["surplus"] and r["slack"] and r["counts"] == [2, 2]
    r = cc.recount_final(F, R[:3] + (pt(5, 5),), 2, Q(1))
    assert not r["final"] and not r["surplus"] and r["status"] == ["saturated", "unsaturated"]
    assert r["deficit"] == [0, 1]
    r = cc.recount_final(F, (pt(1, 0), pt(1, 0), pt(11, 0), pt(10, 1)), 2, Q(1))
    assert not r["final"]                                   # positions not distinct
    assert not cc.recount_final(F, R, 2, Q(5))["final"]      # circles overlap


@pytest.mark.parametrize("claim", ["def-4.2.2-classes", "def-3.2.1-final",
                                   "def-3.6.2-surplus", "def-3.7.2-slack",
                                   "def-3.2-saturation"])
def test_crosscheck_passes(claim):
    ev = cc.crosscheck_evidence(claim, 0, NO_CLOCK)
    assert ev["outcome"] == "pass", ev
    assert ev["applicable"] > 100 and "implementation cross-check" in ev["detail"]


def test_crosscheck_one_axis_scan_passes():
    # bounded by a count of items, never by seconds (no test depends on the machine's speed)
    n = 400
    sc = cc.scan("one-axis", 0, float("inf"), max_items=n)
    assert sc["items"] == n
    for claim in ("def-3.2-classes", "def-3.2-symmetry", "def-3.2-config", "def-3.2-rank"):
        st = sc["stats"][claim]
        assert st["checked"] > 0 and st["positive"] > 0 and st["bad"] == 0, (claim, st)
        ev = cc.crosscheck_evidence(claim, 0, float("inf"), max_items=n)
        assert ev["outcome"] == "incomplete" and "of at most 400" in ev["bound"], ev


def test_crosscheck_catches_broken_f_partition(monkeypatch, fresh):
    import kverify.symmetry.notions as notions

    monkeypatch.setattr(notions, "f_partition", lambda c: "FASYM")
    ev = cc.crosscheck_evidence("def-4.2.2-classes", 0, NO_CLOCK)
    assert ev["outcome"] == "fail" and ev["refutes"] == "implementation"
    assert "FASYM" in ev["examples_of_disagreement"][0]


def test_crosscheck_catches_broken_final(monkeypatch, fresh):
    import kverify.models.goal as final

    real = final.is_final
    # forget condition (1): a robot off every circle no longer matters
    monkeypatch.setattr(final, "is_final", lambda F, R, k, rho: final.is_final_surplus(F, R, k,
                                                                                        rho))
    ev = cc.crosscheck_evidence("def-3.2.1-final", 0, NO_CLOCK)
    assert ev["outcome"] == "fail", ev
    assert real is not final.is_final


def test_crosscheck_catches_broken_class(monkeypatch, fresh):
    import kverify.symmetry.one_axis_frame as oneaxis

    real = oneaxis.one_axis_class
    monkeypatch.setattr(oneaxis, "one_axis_class",
                        lambda c: "I4" if real(c) == "I5" else real(c))   # drops F_y
    ev = cc.crosscheck_evidence("def-3.2-classes", 0, float("inf"), max_items=400)
    assert ev["outcome"] == "fail" and "I4" in ev["examples_of_disagreement"][0]


def test_crosscheck_time_box_is_incomplete(fresh):
    ev = cc.crosscheck_evidence("def-4.2.2-classes", time_limit=-1.0)
    assert ev["outcome"] == "incomplete" and "stopped after 0" in ev["bound"]


def _fake(outcome, statuses, exhaustive, reason=""):
    return SimpleNamespace(outcome=outcome, statuses=statuses, bound={"exhaustive": exhaustive},
                           reason=reason, states=3, states_without_reduction=4)


def test_property_outcome_rules():
    po = mc.property_outcome
    assert po(_fake("verified", {"a": "holds"}, True), ("a",))[0] == "pass"
    # "holds" is given only on an exhaustive graph: another property's counterexample (the
    # merged bound then not exhaustive) leaves it decided; "holds within bound" does not
    assert po(_fake("counterexample", {"a": "holds"}, False), ("a",))[0] == "pass"
    assert po(_fake("counterexample", {"a": "unknown"}, False), ("a",))[0] == "incomplete"
    assert po(_fake("verified", {"a": "holds-within-bound"}, False), ("a",))[0] == "incomplete"
    assert po(_fake("verified", {"a": "violated"}, True), ("a",))[0] == "fail"
    assert po(_fake("verified", {}, True), ("a",))[0] == "incomplete"      # absent property
    assert po(_fake("incomplete", {}, False), ())[0] == "incomplete"
    assert po(_fake("counterexample", {}, False), ())[0] == "fail"


def test_modelcheck_lemma_3_5_3_on_i4(fresh):
    mc_inst = (mc.Instance("i4-k1", "one-axis", "fsync"),)
    old = mc.INSTANCES["one-axis"]
    try:
        mc.INSTANCES["one-axis"] = mc_inst
        ev = mc.modelcheck_evidence("lem-3.5.3")
    finally:
        mc.INSTANCES["one-axis"] = old
    assert ev["outcome"] == "pass" and "169 reduced / 315 full" in ev["detail"]
    assert not ev.get("partial")


def test_modelcheck_termination_fails_on_the_livelock(monkeypatch, fresh):
    monkeypatch.setitem(mc.INSTANCES, "one-axis",
                        (mc.Instance("saturated-collinear", "one-axis", "fsync"),))
    ev = mc.modelcheck_evidence("thm-3.5.10")
    assert ev["outcome"] == "fail" and ev["refutes"] == "statement"
    # the candidate that stays at line 46 now violates the progress measure (a transition
    # property, found before the livelock, which test_check_robots finds under ASYNC)
    assert "progress measure" in ev["reproduce"] or "termination" in ev["reproduce"]
    res = mc.instance_result(mc.Instance("saturated-collinear", "one-axis", "fsync"), 60.0)
    assert res.statuses["progress measure V_j decreases (Lemmas 3.5.4-3.5.9)"] == "violated"
    # without the progress measure the whole reachable graph (1 state, the livelock) is
    # explored: collision-free on all of it, though termination is violated
    ev = mc.modelcheck_evidence("lem-3.5.2")
    assert ev["outcome"] == "pass" and ev["partial"] is True, ev["detail"]


def test_extra_instances_are_in_their_regime():
    from kverify.models.one_axis import thesis_verdict

    for fam, theorem in (("surplus", "3.6.2"), ("slack", "3.7.5"), ("kepf", "3.5.10")):
        for inst in mc.INSTANCES[fam]:
            v = thesis_verdict(mc.instance_configuration(inst.key))
            assert v.verdict == "solvable" and theorem in v.theorems, (inst, v)


def test_registry_binds_new_checks():
    for claim in list(cc.CROSSCHECKS) + list(mc.CLAIM_PROPERTIES):
        names = [c.name for c in checks_for(claim)]
        assert "implementation-cross-check" in names or "bounded-model-check" in names, claim


def test_configuration_shape():
    c = mc.instance_configuration("surplus-i4-k1")
    assert isinstance(c, Configuration) and c.n == 4 and c.k == 1


def test_brute_mec():
    assert cc.brute_mec_r2([pt(0, 0), pt(2, 0)]) == 1
    assert cc.brute_mec_r2([pt(0, 0), pt(2, 0), pt(1, 5)]) == Q(169, 25)   # circumcircle
    assert cc.brute_mec_r2([pt(0, 0), pt(4, 0), pt(2, 1)]) == 4            # a diameter
    assert cc.brute_mec_r2([pt(3, 3)]) == 0


def test_lines_crosscheck_passes_and_catches_broken_z(monkeypatch, fresh):
    for claim in ("def-4.2.3-L", "def-4.2.3"):
        assert cc.crosscheck_evidence(claim, 0, NO_CLOCK)["outcome"] == "pass"
    cc._CACHE.clear()
    import kverify.symmetry.notions as notions

    monkeypatch.setattr(notions, "z_set", lambda c: ())
    assert cc.crosscheck_evidence("def-4.2.3-L", 0, NO_CLOCK)["outcome"] == "fail"


def test_global_agreement_and_final_exception():
    c = Configuration((pt(4, 0), pt(0, 5)), (pt(3, 0), pt(-3, 0)), 1)
    assert mc.global_agreement(c, c.robots) == 1                      # I2 unbalanced: case 2(a)
    # final, balanced, both half-planes saturated: case 2(b') gives no agreement, which is why
    # Lemma 3.5.1 is checked only on steps into non-final configurations
    assert mc.global_agreement(c, (pt(4, 0), pt(-2, 0))) == 0


def test_lemma_3_5_1_on_one_instance(monkeypatch, fresh):
    monkeypatch.setattr(mc, "_AGREEMENT_INSTANCES", (mc.Instance("i3-k1", "one-axis", "fsync"),))
    ev = mc.modelcheck_evidence("lem-3.5.1")
    assert ev["outcome"] == "pass" and ev["applicable"] > 0
    assert "into a final C(t')" in ev["detail"]


def test_criterion_4_3_1_brute():
    F = (pt(0, 2), pt(0, -2))
    c = Configuration((pt(-1, 1), pt(1, 1)), F, 1)
    assert cc.criterion_4_3_1_brute(c)                       # the y-axis: fixed points, no robot
    assert not cc.criterion_4_3_1_brute(Configuration(c.robots, F, 2))       # k even
    assert not cc.criterion_4_3_1_brute(Configuration((pt(-1, 1), pt(0, 1)), F, 1))  # no line


def test_def_4_3_2_and_observations(monkeypatch, fresh):
    assert cc.crosscheck_evidence("def-4.3.2", 0, NO_CLOCK)["outcome"] == "pass"
    ev = cc.crosscheck_evidence("obs-4.4.1.4-2", 0, NO_CLOCK)
    assert ev["outcome"] == "pass" and ev["partial"] is True
    assert ev["detail"].startswith("necessary condition")
    cc._CACHE.clear()
    import kverify.models.no_axis as no_axis

    monkeypatch.setattr(no_axis, "crit_4_3_1", lambda fa: None)
    ev = cc.crosscheck_evidence("def-4.3.2", 0, NO_CLOCK)
    assert ev["outcome"] == "fail" and ev["refutes"] == "implementation"


def test_fat_classes_and_u4_catch_a_broken_class(monkeypatch, fresh):
    # bounded by a count of items (400), not by seconds
    sc = cc.scan("one-axis", 0, float("inf"), max_items=400)
    for claim in ("def-6.2-classes", "def-6.3-U4"):
        st = sc["stats"][claim]
        assert st["checked"] > 0 and st["positive"] > 0 and st["bad"] == 0, (claim, st)
    cc._CACHE.clear()
    import kverify.models.fat as fat

    monkeypatch.setattr(fat, "fat_class", lambda fa: "J2" if fa.cls != "I1" else "J1")
    assert cc.crosscheck_evidence("def-6.2-classes", 0, float("inf"),
                                  max_items=400)["outcome"] == "fail"


def test_u1_u2_crosscheck(monkeypatch, fresh):
    F = (pt(0, 2), pt(0, -2))
    assert not cc.u2_brute(Configuration((pt(-1, 1), pt(1, 1)), F, 1))    # in U1, not U2
    assert cc.u2_brute(Configuration((pt(0, 1), pt(1, 1)), F, 1))         # asymmetric C(0)
    assert not cc.u2_brute(Configuration((pt(0, 1), pt(1, 1)), F, 2))     # k even
    for claim in ("def-5.3-U1", "def-5.4-U2"):
        assert cc.crosscheck_evidence(claim, 0, NO_CLOCK)["outcome"] == "pass"
    cc._CACHE.clear()
    import kverify.models.opaque as opaque

    monkeypatch.setattr(opaque, "in_u2", lambda fa: None)
    assert cc.crosscheck_evidence("def-5.4-U2", 0, NO_CLOCK)["outcome"] == "fail"
