"""Lemma 3.8.2 (no robot moves when Property 1 first holds) as a model-checking property.

Work is bounded by counts: small ASYNC instances explored to the end."""

from __future__ import annotations

from kverify.proofs.modelcheck import Instance, lemma_382_evidence, property_1_global
from kverify.proofs.vacuity import uncovered


def test_lemma_382_holds_on_i4_k1_with_entries_checked() -> None:
    ev = lemma_382_evidence(600.0, instances=(Instance("i4-k1", "one-axis", "async"),))
    assert ev["outcome"] == "pass" and ev["exhaustive"]
    assert ev["applicable"] > 0                  # steps into Property 1 were checked
    assert "6461 states" in ev["detail"]         # the full ASYNC graph of i4-k1


def test_a_robot_still_moving_is_caught_and_the_plant_is_registered() -> None:
    from kverify.proofs.vacuity import _overshoot_382

    caught, why = _overshoot_382()
    assert caught, why
    assert uncovered("lem-3.8.2", "bounded-model-check") == []


def test_property_1_global_counts_robots_within_rho() -> None:
    from kverify.check.instances import REFERENCE

    c = REFERENCE["i4-k1"]                       # fixed points (3, 0), (-3, 0): rho = 2
    assert not property_1_global(c, c.robots)
    f0, f1 = c.fixed
    assert property_1_global(c, (f0, f1))
    assert not property_1_global(c, (f0, f0))    # two robots within rho of one fixed point


def test_lemma_356_holds_on_i4_k1_and_the_plant_is_caught() -> None:
    from kverify.check import Options, check
    from kverify.configuration import Configuration
    from kverify.geometry import pt
    from kverify.proofs.modelcheck import candidate_model, lemma_356_evidence
    from kverify.proofs.vacuity import _farthest_356

    ev = lemma_356_evidence(600.0, instances=(Instance("i4-k1", "one-axis", "ssync"),))
    assert ev["outcome"] == "pass" and ev["applicable"] > 0 and ev["exhaustive"]
    # the plant's configuration passes with the real CandidateRSelection ...
    config = Configuration((pt(5, 2), pt(7, 4)), (pt(3, 0), pt(-3, 0)), 1)
    counter = {"judged": 0}
    r = check(candidate_model(config, "one-axis", "ssync", counter), Options(max_states=200_000))
    assert r.outcome.name == "verified" and counter["judged"] > 0
    # ... and fails with the farthest robot as the candidate
    caught, why = _farthest_356()
    assert caught, why
    assert uncovered("lem-3.5.6", "bounded-model-check") == []


def test_lemma_354_holds_on_i4_k1_under_every_scheduler_and_the_plant_is_caught() -> None:
    from kverify.proofs.modelcheck import lemma_354_evidence
    from kverify.proofs.vacuity import _overshoot_354

    ev = lemma_354_evidence(600.0, instances=(Instance("i4-k1", "one-axis", "fsync"),
                                              Instance("i4-k1", "one-axis", "async")))
    assert ev["outcome"] == "pass" and ev["exhaustive"], ev["detail"]
    assert ev["applicable"] > 1000 and ev["exercised"] == 2
    caught, why = _overshoot_354()
    assert caught and "d_j = ~0.9 at its Look" in why, why
    assert "reached q(t)" in ev["detail"]
    assert uncovered("lem-3.5.4", "bounded-model-check") == []


def test_lemma_354_judges_only_cycles_that_end_short_with_the_same_target() -> None:
    from kverify.check import Options, check
    from kverify.check.instances import REFERENCE
    from kverify.proofs.modelcheck import dj_model

    counter: dict = {}
    r = check(dj_model(REFERENCE["i4-k1"], "one-axis", "ssync", counter),
              Options(max_states=200_000))
    assert r.outcome.name == "verified"
    # cycles that reach q(t) are outside the lemma and counted apart
    assert counter["judged"] > 0 and counter["reached q(t)"] > 0
    assert set(counter) == {"judged", "reached q(t)", "not the candidate of f_j at t'"}
