"""Tests of kverify.proofs: orbit count, literal criteria, symbolic proofs, status rule, CLI."""

from __future__ import annotations

import json
import os

import pytest

from kverify.cli import main
from kverify.proofs import STATUSES, Claim, status_of
from kverify.models import orbitcount as oc
from kverify.proofs import symbolic


def _brute_symmetric_final(n, k, m1, fy):
    """Independent brute force: try every number of saturated mirror pairs and axis circles."""
    need = oc.required_saturated(n, k, 2 * m1 + fy)
    for a in range(m1 + 1):
        for b in range(fy + 1):
            axis_ok = b == 0 or k % 2 == 0
            if axis_ok and 2 * a + b == need and k * (2 * a + b) <= n:
                return True
    return False


def test_orbit_count_matches_brute_force():
    for q in oc.parameter_tuples(5, 3, 3, 30):
        assert oc.symmetric_final_exists(q.n, q.k, q.m1, q.fy) == _brute_symmetric_final(
            q.n, q.k, q.m1, q.fy), q


def test_p_window_matches_the_unique_p_formulation():
    """docs/interpretations.md 3.7: exists p in [1, m_1] == unique p = floor(X/k) + 1 form."""
    for k in range(1, 8):
        for m1 in range(0, 5):
            for x2 in range(1, 80):
                if x2 % 2:
                    continue
                x = x2 // 2
                p = x // k + 1
                alt = x % k != 0 and 1 <= p <= m1 and x - k * (p - 1) >= (k + 1) // 2
                assert oc.p_window(x2, k, m1) == alt


def test_thesis_examples_arithmetic():
    # Figure 3.16(A): k = 2, |F| = 4, n = 6 -> unsolvable by Theorem 3.7.1
    assert oc.thesis_unsolvable(6, 2, 2, 0) == ("thm-3.7.1", True)
    # Figure 3.17(B): k = 1, n = 6 > 2 m_1 = 4 -> Theorem 3.7.3
    assert oc.thesis_unsolvable(6, 1, 2, 3) == ("thm-3.7.3", True)
    # n = km, I5, k odd: Theorem 3.3.1; k even: solvable
    assert oc.thesis_unsolvable(6, 3, 0, 2) == ("thm-3.3.1", True)
    assert oc.thesis_unsolvable(8, 2, 1, 2) == ("thm-3.5.10", False)
    assert oc.thesis_unsolvable(10, 2, 1, 2) == ("thm-3.6.2", False)


def test_disagreements_are_exactly_in_372_and_374():
    total, bad = oc.compare_all(6, 4, 3, 40)
    assert total > 1000
    assert {d.claim for d in bad} == {"thm-3.7.2", "thm-3.7.4"}
    assert all(d.thesis_unsolvable and d.symmetric_final for d in bad)
    # the boundary case of Theorem 3.7.4(1) named in docs/interpretations.md
    assert any((d.params.n, d.params.k, d.params.m1, d.params.fy) == (8, 3, 1, 1) for d in bad)


def test_witness_split_builds_a_final_configuration():
    a, b = oc.witness_split(8, 3, 1, 1)
    assert (a, b) == (1, 0) and 3 * (2 * a + b) <= 8 and 2 * a + b == 8 // 3


@pytest.mark.parametrize("fn", [symbolic.radius_one_axis, symbolic.radius_no_axis,
                                symbolic.fat_chord, symbolic.fat_separation])
def test_symbolic_proofs_hold(fn):
    p = fn()
    assert p.holds and len(p.steps) >= 2


def test_symbolic_proofs_reject_a_false_step():
    import sympy as sp

    r = sp.symbols("r", positive=True)
    p = symbolic.Proof("x", "false on purpose")
    p.step("r - 2 r >= 0", (r - 2 * r).is_nonnegative)
    p.step("unknown sign", (r - 1).is_nonnegative)
    assert not p.holds


def test_status_rule():
    c = Claim("thm-x", "t", "s")
    ok = {"check": "mirror-orbit-count", "method": "exhaustive", "outcome": "pass",
          "exhaustive": "every tuple"}
    few = {"check": "radius-gaps", "method": "hypothesis", "outcome": "pass", "exercised": 4}
    many = dict(few, exercised=50)
    assert status_of(c, []) == "unchecked"
    assert status_of(c, [ok]) == "verified"
    assert status_of(c, [few]) == "unchecked"                # 4 exercised < MIN_EXERCISED
    assert status_of(c, [many]) == "verified"
    assert status_of(c, [ok, {"outcome": "unavailable"}]) == "unchecked"
    assert status_of(c, [ok, {"outcome": "fail"}]) == "refuted"
    assert status_of(c, [dict(ok, partial=True)]) == "unchecked"
    assert status_of(c, [dict(ok, partial=True), ok]) == "verified"
    assert status_of(Claim("y", "t", "s", checkable=False), [ok]) == "not-checkable"
    assert status_of(c, [ok], gap=True) == "gap"
    # a run that ends in a step the text leaves undefined (kverify.proofs.chapter4)
    assert status_of(c, [ok, {"outcome": "gap"}]) == "gap"
    assert status_of(c, [{"outcome": "gap"}, {"outcome": "fail"}]) == "refuted"
    # a failure under one reading only
    assert status_of(c, [ok, {"outcome": "fail", "readings": {"subproc-3.1.line46": "stay"}},
                         {"outcome": "incomplete",
                          "readings": {"subproc-3.1.line46": "drop-rk-term"}}]) == \
        "reading-dependent"
    # a failure under every value of the reading
    assert status_of(c, [{"outcome": "fail", "readings": {"subproc-3.1.line46": v}}
                         for v in ("stay", "drop-rk-term")]) == "refuted"


def test_proofs_cli_json_contract(capsys):
    code = main(["proofs", "--run", "--no-save", "--claim", "thm-3.7.4", "--claim",
                 "def-4.2-radius", "--max-examples", "30", "--json"])
    assert code == 0
    out = json.loads(capsys.readouterr().out)
    by = {c["id"]: c for c in out["claims"]}
    assert set(by) == {"thm-3.7.4", "def-4.2-radius"}
    assert by["thm-3.7.4"]["status"] == "refuted"
    assert by["def-4.2-radius"]["status"] == "gap"          # rho_1 undefined for m = 1
    for c in out["claims"]:
        assert c["status"] in STATUSES
        assert {"readings", "instances", "exercised", "bound"} <= set(c)
        for e in c["evidence"]:
            assert e["outcome"] in ("pass", "fail", "incomplete", "unavailable", "error", "gap")
            assert "bound" in e or "examples" in e or e["method"] == "finding"


def test_unknown_claim_exits_2(capsys):
    assert main(["proofs", "--claim", "thm-0.0.0"]) == 2
    assert "unknown claim id" in capsys.readouterr().err


def test_every_claim_gets_a_status(capsys):
    assert main(["proofs", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert len(out["claims"]) >= 100
    assert all(c["status"] in STATUSES
               for c in out["claims"])


def test_grid_scan_small_bound_and_evidence():
    from kverify.proofs.exhaustive import grid_scan, scan_evidence

    scan = grid_scan(s=2, max_n=2, max_m=2, max_k=3, time_limit=float("inf"))  # bounded by counts
    assert scan["complete"] and scan["configurations"] > 10
    ev = scan_evidence("thm-3.7.5", scan, partial=True)
    assert ev["outcome"] == "pass" and ev["applicable"] > 0 and ev["partial"]
    stopped = grid_scan(s=3, max_n=3, max_m=2, max_k=1, time_limit=0.0)
    assert not stopped["complete"]
    assert scan_evidence("thm-3.7.5", stopped)["outcome"] == "incomplete"


def test_interrupted_run_keeps_the_claims_it_finished(tmp_path, monkeypatch):
    """``kverify proofs --run`` saves each claim as soon as it is known: a run interrupted
    during the second claim keeps the first one in proofs/results.json."""
    import shutil

    import importlib

    rc = importlib.import_module("kverify.proofs.run_claims")    # the module, not the function

    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

    root = tmp_path / "repo"
    (root / "proofs").mkdir(parents=True)
    shutil.copy(os.path.join(here, "proofs", "claims.toml"), root / "proofs" / "claims.toml")
    shutil.copy(os.path.join(here, "proofs", "corrections.toml"),
                root / "proofs" / "corrections.toml")
    seen = []
    real = rc._entry

    def entry(claim, evidence):
        if seen:
            raise KeyboardInterrupt        # ^C while the second claim is being decided
        seen.append(claim.id)
        return real(claim, evidence)

    monkeypatch.setattr(rc, "_entry", entry)
    code = main(["proofs", "--run", "--registry", str(root), "--claim", "def-3.2-radius",
                 "--claim", "def-4.2-radius", "--no-progress", "--json"])
    assert code == 130                     # interrupted
    stored = json.loads((root / "proofs" / "results.json").read_text())
    assert [e["id"] for e in stored["claims"]] == ["def-3.2-radius"]


def test_sigterm_stops_the_run_even_when_the_exploration_swallows_it(tmp_path, monkeypatch):
    """The explorer turns SIGTERM into an interrupted exploration and returns; ``kverify proofs
    --run`` must still stop before its next check (a ``kill`` once left a claims run going)."""
    import importlib
    import shutil
    import signal

    rc = importlib.import_module("kverify.proofs.run_claims")
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    root = tmp_path / "repo"
    (root / "proofs").mkdir(parents=True)
    for f in ("claims.toml", "corrections.toml"):
        shutil.copy(os.path.join(here, "proofs", f), root / "proofs" / f)
    calls = []

    def run_check(check, budget):
        calls.append(check.name)
        if len(calls) == 1:
            try:                                   # what the explorer does with the signal
                os.kill(os.getpid(), signal.SIGTERM)
            except KeyboardInterrupt:
                pass
        return {"check": check.name, "method": check.method, "outcome": "incomplete",
                "detail": "stub"}

    monkeypatch.setattr(rc, "_run_check", run_check)
    code = main(["proofs", "--run", "--registry", str(root), "--claim", "def-3.2-radius",
                 "--claim", "def-4.2-radius", "--no-progress", "--json"])
    assert code == 130
    assert len(calls) == 1
