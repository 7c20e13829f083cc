"""``kverify proofs --json``: every claim reports its status, readings, instances, exercised and
bound, and no claim is ``verified`` without a check that carries the weight (exhaustive over a
named family, or at least ``min_exercised`` exercising instances) -- on the stored report itself
and on the status rule (issue 16, items 2 and 3)."""

from __future__ import annotations

import json

from kverify.cli import main
from kverify.proofs.claims import Claim
from kverify.proofs.run_claims import MIN_EXERCISED, _weights, instances_of, status_of, weight

KEYS = ("status", "readings", "instances", "exercised", "bound")


def _report(capsys) -> dict:
    assert main(["proofs", "--json"]) == 0
    return json.loads(capsys.readouterr().out)


def test_every_claim_reports_status_readings_instances_exercised_bound(capsys):
    out = _report(capsys)
    assert out["min_exercised"] == MIN_EXERCISED
    for c in out["claims"]:
        missing = [k for k in KEYS if k not in c]
        assert not missing, (c["id"], missing)
        assert isinstance(c["readings"], dict) and "depends_on" in c["readings"], c["id"]
        for k in ("instances", "exercised"):
            assert c[k] is None or (isinstance(c[k], int) and c[k] >= 0), (c["id"], k, c[k])
        if c["evidence"] and c["status"] != "not-checkable":
            # evidence that ran says how much it ran
            assert c["instances"] is not None or c["exercised"] is not None or all(
                e.get("method") == "finding" for e in c["evidence"]), c["id"]


def test_no_claim_is_verified_below_the_minimum(capsys):
    out = _report(capsys)
    verified = [c for c in out["claims"] if c["status"] == "verified"]
    assert verified                                   # the rule is exercised on real entries
    for c in verified:
        assert isinstance(c["instances"], int) and isinstance(c["exercised"], int), c["id"]
        assert c["bound"], c["id"]
        heavy = [e for e in c["evidence"] if weight(e)[0]]
        assert heavy, (c["id"], [weight(e)[1] for e in c["evidence"]])
        for e in heavy:
            assert e.get("exhaustive") or e["exercised"] >= out["min_exercised"], (c["id"], e)
        assert all(e["outcome"] == "pass" for e in c["evidence"]), c["id"]
        # the stored status is the one today's rule gives
        assert status_of(Claim(c["id"], c["title"], c.get("section", "")), c["evidence"]) == \
            "verified", c["id"]


def test_minimum_is_a_hard_edge():
    c = Claim("thm-x", "t", "s")
    base = {"check": "radius-gaps", "method": "hypothesis", "outcome": "pass"}
    assert status_of(c, [dict(base, exercised=MIN_EXERCISED - 1, instances=300)]) == "unchecked"
    assert status_of(c, [dict(base, exercised=MIN_EXERCISED, instances=300)]) == "verified"
    # many instances run but few exercised: not verified
    assert status_of(c, [dict(base, instances=10_000, exercised=3)]) == "unchecked"


def test_instances_fall_back_to_applicable_and_examples():
    """Cross-checks and Chapter 6 model checks report ``applicable``, worked examples
    ``examples``: the claim's ``instances`` counts them (it was None for verified claims)."""
    w = _weights([{"check": "implementation-cross-check", "outcome": "pass", "applicable": 2088,
                   "exercised": 2088, "bound": "grid"},
                  {"check": "worked-examples", "outcome": "pass", "examples": 5, "bound": "b"}])
    assert (w["instances"], w["exercised"], w["bound"]) == (2093, 2088, "grid; b")
    assert instances_of({"method": "finding"}) is None
    assert instances_of({"instances": True}) is None          # a flag is not a count


def test_only_the_named_checks_run_and_the_others_keep_their_evidence(tmp_path):
    """``kverify proofs --run --check NAME``: the claim's other checks keep the stored entries."""
    from pathlib import Path

    from kverify.proofs.checks import Budget
    from kverify.proofs.run_claims import run_claims

    marker = {"check": "sympy-radius-gaps", "method": "symbolic", "outcome": "pass",
              "detail": "stored before (a marker)"}
    previous = {"claims": [{"id": "def-3.2-radius", "evidence": [marker]}]}
    root = str(Path(__file__).resolve().parent.parent)
    out = run_claims(root, ["def-3.2-radius"], Budget(examples=3, save_findings=False),
                     run=True, previous=previous, only_checks=["radius-gaps"])
    ev = out["claims"][0]["evidence"]
    assert [e["check"] for e in ev] == ["sympy-radius-gaps", "radius-gaps"]
    assert ev[0]["detail"] == "stored before (a marker)"      # kept, not re-run
    assert ev[1]["examples"] <= 3                              # run now, with this budget


def test_check_needs_run_and_a_known_name(capsys):
    assert main(["proofs", "--check", "radius-gaps"]) == 2
    assert "--check" in capsys.readouterr().err
    assert main(["proofs", "--run", "--no-save", "--claim", "def-3.2-radius",
                 "--check", "no-such-check"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "no-such-check" in err[0]
