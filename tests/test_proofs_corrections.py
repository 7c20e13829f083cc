"""Corrected statements and missing rules (proofs/corrections.toml, kverify/proofs/corrections.py):
the proposals are well-formed, their checks exist, the missing rule of Section 4.4.2.4 that
kverify proposes (reading no-axis.x-at-r=along-line) gives the stuck robot a movement and makes
na-p5-k1 terminate, and docs/claims.md shows each proposal next to its claim. Every exploration
is bounded by a state count."""

from __future__ import annotations

import os

from kverify.geometry import pt
from kverify.numbers import Q
from kverify.proofs import chapter4
from kverify.proofs.checks import Budget
from kverify.proofs.claims import claims_path, load_claims
from kverify.proofs.corrections import (CORRECTION_CHECKS, X_AT_R, evaluate_corrections,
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
        assert r.get("check") is None or r["check"] in CORRECTION_CHECKS, r["check"]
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
