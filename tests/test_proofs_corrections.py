"""Corrected statements and missing rules (proofs/corrections.toml, kverify/proofs/corrections.py):
the proposals are well-formed, their checks exist, the missing rule of Section 4.4.2.4 that
kverify proposes (reading no-axis.x-at-r=along-line) gives the stuck robot a movement and makes
na-p5-k1 terminate, and docs/claims.md shows each proposal next to its claim. Every exploration
is bounded by a state count."""

from __future__ import annotations

import pytest

import os

from kverify.geometry import pt
from kverify.numbers import Q
from kverify.proofs import chapter4
from kverify.proofs.checks import Budget
from kverify.proofs.claims import claims_path, load_claims
from kverify.proofs.corrections import (CORRECTION_CHECKS, X_AT_R, check_names, evaluate_corrections,
                                        load_corrections, no_axis_x_at_r)
from kverify.proofs.render import claims_markdown
from kverify.readings import Readings

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ROWS = load_corrections(os.path.join(ROOT, "proofs", "corrections.toml"))

# the last configuration of the grid-2 enumeration livelock (square2-n2m2k1-c0.0-axis(0,1))
STUCK = ((pt(Q(2, 3), 0), pt(1, Q(1, 2))), (pt(1, 0), pt(1, 1)), 1)


def test_every_proposal_names_a_claim_and_a_check_that_exist():
    ids = {c.id for c in load_claims(claims_path(ROOT))}
    for r in ROWS:
        assert r["claim"] in ids, r["claim"]
        assert all(c in CORRECTION_CHECKS for c in check_names(r)), r["check"]
        assert r.get("check") or r.get("evidence") or r["claim"] == "def-4.2-radius", r
    mine = [r for r in ROWS if r.get("check") == "no-axis-x-at-r-along-line"]
    assert {r["claim"] for r in mine} == {"thm-4.5.4", "lem-4.4.13"}
    assert all("not the thesis" in r["statement"] for r in mine)   # labelled as kverify's


def test_x_at_r_along_line_moves_the_stuck_robot():
    robots, fixed, k = STUCK
    hits = chapter4.undefined_steps_at(robots, fixed, k, Readings())
    assert [h["robot"] for h in hits] == [1] and hits[0]["line"] == 1397    # the text: stuck
    assert chapter4.undefined_steps_at(robots, fixed, k, Readings.parse(list(X_AT_R))) == []


def test_x_at_r_correction_terminates_on_na_p5_k1_fsync():
    """The rule checked as the gap was found (FSYNC here; the registry runs FSYNC, SSYNC and
    ASYNC): exhaustive, every property holds, termination included; the text's reading, the
    control, still fails on the same instance."""
    ev = no_axis_x_at_r(Budget(model_timeout=600.0), schedulers=("fsync",))
    assert ev["outcome"] == "pass", ev["detail"]
    assert ev["readings"]["no-axis.x-at-r"] == "along-line" and ev["instances"] == 1
    assert "control, the text (no-axis.x-at-r=undefined): na-p5-k1/fsync(delta=1): fail" in \
        ev["detail"]


def test_a_failing_or_incomplete_check_decides_the_proposal_status():
    rows = [{"claim": "thm-x", "kind": "missing rule", "statement": "s", "check": "c"}]
    claims = [{"id": "thm-x", "status": "gap", "evidence": []}]
    for outcome, status in (("pass", "checked"), ("fail", "contradicted"),
                            ("incomplete", "undecided")):
        CORRECTION_CHECKS["c"] = lambda b, o=outcome: {"outcome": o, "detail": ""}
        try:
            out = evaluate_corrections(rows, claims, Budget())
        finally:
            del CORRECTION_CHECKS["c"]
        assert out[0]["status"] == status and out[0]["original_status"] == "gap"


def test_claims_md_shows_the_proposal_next_to_the_claim():
    results = {"claims": [{"id": "thm-4.5.4", "title": "AlgorithmNoAxis", "status": "gap",
                           "evidence": [{"check": "x", "method": "modelcheck",
                                         "outcome": "gap", "detail": ""}]}],
               "corrections": [{"claim": "thm-4.5.4", "kind": "missing rule",
                                "statement": "Proposed by kverify, not the thesis: r_i moves "
                                             "along L", "status": "checked",
                                "original_status": "gap",
                                "evidence": [{"check": "no-axis-x-at-r-along-line",
                                              "method": "exhaustive", "outcome": "pass",
                                              "detail": "na-p5-k1"}]}]}
    md = claims_markdown(results)
    section = md[md.index("### thm-4.5.4"):]
    assert "**Proposed missing rule** (checked): Proposed by kverify" in section
    assert "no-axis-x-at-r-along-line: pass" in section


# -- the corrections of issue 16 item 4 (def-4.2-radius, def-4.4.3.1-phases, def-6.2-halfplanes,
#    def-6.2.1-final): each is checked, and each check fails on the original or a planted wrong
#    version (its negative control) --------------------------------------------------------------
def test_every_refuted_claim_and_gap_has_a_proposal_with_a_check():
    import json

    with open(os.path.join(ROOT, "proofs", "results.json"), encoding="utf-8") as fh:
        stored = json.load(fh)
    need = {c["id"] for c in stored["claims"] if c["status"] in ("refuted", "gap")}
    have = {r["claim"] for r in ROWS if r.get("check") or r.get("evidence")}
    assert need <= have, sorted(need - have)
    for cid in ("def-4.2-radius", "def-4.4.3.1-phases", "def-6.2-halfplanes",
                "def-6.2.1-final"):
        (row,) = [r for r in ROWS if r["claim"] == cid]
        assert row["check"] in CORRECTION_CHECKS and "seed line" in row["statement"], cid


def test_radius_frames_holds_and_its_controls_fail():
    from kverify.proofs.corrections import radius_frames

    ev = radius_frames(Budget(), max_m=2, side=3)
    t = ev["tally"]
    assert ev["outcome"] == "pass", ev["detail"]
    assert t["text, m = 1"] == {"undefined": 9}                    # the gap: no radius
    assert t["rho_1/3, m >= 2"] == {"agree": 36}
    assert t["control: constant 1 in the robot's own unit, m >= 2"] == {"disagree": 36}
    assert t["control: constant 1 without a common unit, m = 1"] == {"disagree": 9}


def test_radius_frames_catches_a_planted_non_equivariant_radius(monkeypatch):
    import kverify.geometry.radii as radii
    from kverify.proofs.corrections import radius_frames

    real = radii.rho_no_axis
    monkeypatch.setattr(radii, "rho_no_axis",
                        lambda F: None if real(F) is None else real(F) + Q(1, 100))
    assert radius_frames(Budget(), max_m=2, side=2)["outcome"] == "fail"


def test_table_43_row_context_restores_the_printed_table():
    import kverify.algorithms.no_axis.algorithm_no_axis as alg
    from kverify.proofs.corrections import TABLE_43_A2_CORRECTED, _table_43

    printed = alg.TABLE_4_3["A2"]
    assert "A2" not in printed and set(printed) < set(TABLE_43_A2_CORRECTED)
    with _table_43(TABLE_43_A2_CORRECTED):
        assert alg.TABLE_4_3["A2"] == TABLE_43_A2_CORRECTED
    assert alg.TABLE_4_3["A2"] == printed


def test_corrected_a2_row_admits_the_step_the_printed_row_rejects():
    """na-sb-p1-k1, FSYNC, delta = 1, 40 states: the printed row fails at the first step
    (P1 -> ¬P1∧P2, Table 4.1's own transition); the corrected row does not fail there (the
    graph is cut by the state budget: incomplete, never pass)."""
    from kverify.proofs.corrections import table_43_a2

    ev = table_43_a2(Budget(), runs=(("na-sb-p1-k1", "fsync"),), max_states=40)
    assert ev["control"] == "fail", ev["detail"]
    assert ev["outcome"] == "incomplete", ev["detail"]
    assert "Table 4.3 (AlgorithmNoAxis transitions): violated" not in \
        ev["detail"].split(" | ")[0]


def test_fat_final_settled_holds_where_positions_alone_fail():
    from kverify.proofs.corrections import OWN_HALF, fat_final_settled

    ev = fat_final_settled(Budget(), runs=(("fat-j2-pool-k1", OWN_HALF),), max_states=400)
    assert ev["outcome"] == "pass" and ev["control"] == "fail", ev["detail"]


def test_fat_pool_own_half_scope_and_controls():
    from kverify.proofs.corrections import balanced, fat_pool_own_half
    from kverify.check.instances import FAT

    assert balanced(FAT["fat-j2-k1"]) and balanced(FAT["fat-j2-pool-k1"])
    ev = fat_pool_own_half(Budget(), max_states=3000)
    assert ev["outcome"] == "pass", ev["detail"]
    assert ev["control"] == "fail"                       # the printed C_i(t) livelocks
    # out of scope: own-half alone does not serve them (the rule the text still needs)
    assert ev["out_of_scope"] == {"j2-one-side": "fail", "j2-axis-robot": "fail"}
    assert set(ev["out_of_scope_printed"]) == {"j2-one-side", "j2-axis-robot"}


def test_slack_exception_covers_the_found_deadlocks_and_nothing_unbalanced():
    from kverify.configuration import Configuration
    from kverify.fileformat import load
    from kverify.geometry import pt
    from kverify.proofs.corrections import in_slack_2dii_exception, slack_2dii_exception

    c = load(os.path.join(ROOT, "counterexamples", "trace",
                          "thm-3.7.5-slack-i2-k2-deadlock.config.json"))
    assert in_slack_2dii_exception(c)
    F = c.fixed
    assert not in_slack_2dii_exception(Configuration((pt(3, -1), pt(4, -1)), F, 2))  # unbalanced
    assert not in_slack_2dii_exception(Configuration(c.robots, F, 1))                 # k odd
    ev = slack_2dii_exception(Budget())
    assert ev["outcome"] == "pass" and ev["instances"] >= 3, ev["detail"]


def test_lemma_4_4_11_findings_end_at_the_destination():
    # the reading-independent findings (b916c9fd: class c1.2, b7236457: na-p4-near-k1) end at
    # m4(i)'s destination, as the proposal says; the c1.5 finding (79c20838: a delta-stop
    # towards m_4(ii)'s z with g_i(t) read as d(r_i, x), no-axis.g-miss=distance-to-x) does
    # not: the proposal does not cover it under that reading (it does not exist under
    # not-judged), so the check fails and names it with its readings
    from kverify.proofs.corrections import mtl_destination_reached

    ev = mtl_destination_reached(Budget())
    assert ev["outcome"] == "fail" and ev["instances"] == 3, ev["detail"]
    good, _, outside = ev["detail"].partition("; outside the proposal's exception: ")
    assert "b916c9fd" in good and "b7236457" in good and "79c20838" not in good
    assert outside.startswith("check-no-axis-no-axis-fsync-79c20838")
    assert "'no-axis.g-miss': 'distance-to-x'" in outside


def test_a_proposal_may_name_several_checks_and_each_decides_its_status():
    rows = [{"claim": "thm-x", "kind": "corrected statement", "statement": "s",
             "check": ["slack-2dii-exception", "slack-2dii-family"]}]
    assert check_names(rows[0]) == ["slack-2dii-exception", "slack-2dii-family"]
    prev = [{"claim": "thm-x", "statement": "s", "evidence": [
        {"check": "slack-2dii-exception", "outcome": "pass"},
        {"check": "slack-2dii-family", "outcome": "incomplete"}]}]
    got = evaluate_corrections(rows, [], Budget(), run=False, previous=prev)[0]
    assert [e["check"] for e in got["evidence"]] == check_names(rows[0])
    assert got["status"] == "undecided"          # one of its own checks did not decide
    prev[0]["evidence"][1]["outcome"] = "fail"
    assert evaluate_corrections(rows, [], Budget(), run=False, previous=prev)[0]["status"] == \
        "contradicted"


@pytest.mark.slow   # 15-90 s: keeps .ci/run under 15 minutes; run with -m slow
def test_the_slack_exception_on_a_family_prefix_is_never_a_pass():
    # the first classes of the AlgoSlack grid family (FSYNC and SSYNC): outside the exception
    # they are verified, and a prefix never passes the proposal
    from kverify.proofs.corrections import slack_2dii_family

    ev = slack_2dii_family(Budget(model_timeout=600), limit=2)
    assert ev["instances"] == 4 and ev["outcome"] in ("incomplete", "fail")
    assert "the first 2 of each" in ev["bound"]
    assert ev["outcome"] == "incomplete", ev["detail"]
