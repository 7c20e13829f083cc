"""Vacuity: every planted violation (kverify/proofs/vacuity.py) is caught by its check, and the
status rule gives no weight to a check without one."""

import pytest

from kverify.proofs.claims import Claim
from kverify.proofs.run_claims import status_of, weight
from kverify.proofs.vacuity import PLANTED, planted_for

ALL = [p for plist in PLANTED.values() for p in plist]


@pytest.mark.parametrize("planted", ALL, ids=[f"{p.check}/{p.name}" for p in ALL])
def test_planted_violation_is_caught(planted):
    caught, detail = planted.run()
    assert caught, f"{planted.check} did not catch {planted.name}: {detail}"


def test_every_kind_of_check_has_a_planted_violation():
    for check in ("sympy-radius-gaps", "mirror-orbit-count", "grid-scan", "classifier-literal",
                  "obstruction-one-axis", "radius-gaps", "simulate-one-axis",
                  "views-vs-brute-force", "worked-examples", "implementation-cross-check",
                  "bounded-model-check"):
        assert planted_for(check), check
    assert planted_for("simulate-one-axis[frames.scale=fixed,rho.m1=unit]")
    assert planted_for("bounded-model-check[line46: subproc-3.1.line46=stay]")


def test_a_check_without_a_planted_violation_cannot_verify():
    c = Claim("thm-x", "t", "s")
    good = {"check": "mirror-orbit-count", "method": "exhaustive", "outcome": "pass",
            "exhaustive": "all tuples"}
    assert status_of(c, [good]) == "verified"
    unplanted = dict(good, check="some-new-check")
    assert status_of(c, [unplanted]) == "unchecked"
    assert "no planted violation" in weight(unplanted)[1]
