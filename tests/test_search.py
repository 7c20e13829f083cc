"""Tests of kverify.search: properties, shrinking, findings, replay, and planted bugs."""

from __future__ import annotations

import json
import os

import pytest

from kverify.cli import main
from kverify.fileformat import load
from kverify.models import orbitcount
from kverify.search import PROPERTIES, replay_config, run_search


@pytest.fixture
def tmp_root(tmp_path, monkeypatch):
    (tmp_path / "proofs").mkdir()
    (tmp_path / "proofs" / "claims.toml").write_text("")
    monkeypatch.setenv("KVERIFY_ROOT", str(tmp_path))
    return tmp_path


def test_passing_properties_pass():
    for claim in ("thm-3.7.1", "thm-3.7.3", "def-3.2-radius", "def-4.2-radius", "thm-3.3.1"):
        r = run_search(claim, max_examples=40, seed_value=3, save=False, use_database=False)
        assert r["outcome"] == "pass", r


def test_search_finds_and_saves_a_shrunk_counterexample(tmp_root):
    r = run_search("thm-3.7.4", max_examples=200, seed_value=0, name="mirror-orbit-count")
    assert r["outcome"] == "fail"
    r = r["results"][0]
    meta = json.loads((tmp_root / r["finding"]).read_text())
    assert meta["claim"] == "thm-3.7.4" and meta["expect"] == {"holds": False}
    cfg = tmp_root / meta["replay"][meta["replay"].index("--replay") + 1]
    c = load(str(cfg))
    assert c.n <= 4 and c.m <= 3, c        # shrunk to a small configuration
    # the witness: replaying the property on the saved file fails again, for the same reason
    assert replay_config("thm-3.7.4", str(cfg))["holds"] is False
    assert (tmp_root / meta["plot"]).exists()


def test_replay_through_cli(tmp_root, capsys, monkeypatch):
    r = run_search("thm-3.7.2", max_examples=200, seed_value=1,
                   name="mirror-orbit-count")["results"][0]
    meta = json.loads((tmp_root / r["finding"]).read_text())
    monkeypatch.chdir(tmp_root)
    assert main(meta["replay"]) == 0
    assert json.loads(capsys.readouterr().out)["holds"] is False


def test_search_is_deterministic_for_a_seed():
    kw = dict(max_examples=60, seed_value=1, save=False, use_database=False,
              name="mirror-orbit-count")
    a, b = run_search("thm-3.7.2", **kw), run_search("thm-3.7.2", **kw)
    assert [r.get("config") for r in a["results"]] == [r.get("config") for r in b["results"]]


def test_unknown_claim_is_an_input_error(capsys):
    assert main(["search", "--claim", "thm-9.9.9", "--no-save"]) == 2
    assert "no search property" in capsys.readouterr().err


def test_planted_bug_flipped_inequality_is_found_and_shrunk(monkeypatch):
    """Quality: flip '>' to '>=' in Theorem 3.7.3's criterion (n > 2 m_1): search must catch it.

    With the flip, n = 2 m_1 (e.g. two robots, one mirror pair of fixed points, k = 1) is
    declared unsolvable although the mirror pair of circles can be saturated symmetrically.
    """
    def flipped(q):
        return q.cls == "I5" and q.k == 1 and q.n >= 2 * q.m1

    monkeypatch.setattr(orbitcount, "criterion_373", flipped)
    monkeypatch.setattr(orbitcount, "_SLACK", tuple((c, flipped if c == "thm-3.7.3" else f)
                                                    for c, f in orbitcount._SLACK))
    r = run_search("thm-3.7.3", max_examples=300, seed_value=0, save=False, use_database=False,
                   name="mirror-orbit-count")["results"][0]
    assert r["outcome"] == "fail"
    d = r["data"]
    assert d["n"] == 2 * d["m1"] and d["k"] == 1
    assert d["n"] <= 4 and len(r["config"]["fixed"]) <= 5   # small and readable


def test_every_property_names_a_claim_of_the_registry():
    import tomllib

    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    with open(os.path.join(root, "proofs", "claims.toml"), "rb") as fh:
        ids = {c["id"] for c in tomllib.load(fh)["claim"]}
    assert set(PROPERTIES) <= ids


def test_brute_force_symmetries_on_constructed_configurations():
    """The independent brute force finds the symmetry every construction puts in."""
    from hypothesis import given, settings

    from kverify import strategies as S
    from kverify.search.properties import brute_symmetries

    @settings(max_examples=10, deadline=None, database=None)
    @given(S.symmetric_configurations("dih3", transform=True))
    def dihedral(c):
        assert brute_symmetries(c) == (True, True)

    @settings(max_examples=10, deadline=None, database=None)
    @given(S.symmetric_configurations("mirror", transform=True))
    def mirror(c):
        assert brute_symmetries(c)[0]

    dihedral()
    mirror()


def test_views_lemmas_and_observations_hold_on_small_runs():
    for claim in ("lem-4.2.1", "lem-4.2.2", "obs-4.4.1.4-1"):
        r = run_search(claim, max_examples=25, seed_value=2, save=False, use_database=False)
        assert r["outcome"] == "pass", r
        assert all(x["applicable"] > 0 for x in r["results"])


def test_targeted_strategies_exercise_theorem_373():
    r = run_search("thm-3.7.3", max_examples=80, seed_value=0, save=False, use_database=False)
    assert all(x["applicable"] > 0 for x in r["results"]), r


def test_saved_findings_are_retried_first(tmp_root):
    first = run_search("thm-3.7.4", max_examples=100, seed_value=0,
                       name="mirror-orbit-count")["results"][0]
    again = run_search("thm-3.7.4", max_examples=1, seed_value=5,
                       name="mirror-orbit-count")["results"][0]
    assert again["outcome"] == "fail"
    assert [k["finding"] for k in again["retried"]] == [first["finding"]]
    assert again["retried"][0]["holds"] is False


def test_unseeded_runs_use_the_project_database(tmp_root):
    run_search("thm-3.7.4", max_examples=100, seed_value=None, name="mirror-orbit-count",
               save=False)
    assert (tmp_root / ".hypothesis-kverify").is_dir()


def test_fat_u4_strategy_draws_configurations_where_theorem_631_applies():
    """thm-6.3.1's obstruction property samples U4 (k odd, a fixed point and no robot on the
    y-axis, R symmetric), scaled so that Chapter 6's model assumptions hold: every draw is
    classified unsolvable by Theorem 6.3.1 (the unscaled small configurations exercised 4 of 100)."""
    from hypothesis import HealthCheck, given, settings

    from kverify.classify import classify_all
    from kverify.models.fat import in_u4
    from kverify.models.one_axis import one_axis_facts
    from kverify.search.properties import _fat_u4_like

    seen = []

    @settings(max_examples=12, deadline=None, derandomize=True,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
    @given(_fat_u4_like())
    def check(c):
        assert in_u4(one_axis_facts(c)) is not None
        r = classify_all(c, ["fat-one-axis"])["models"]["fat-one-axis"]
        assert r["verdict"] == "unsolvable" and "6.3.1" in r["theorems"], r["reason"]
        assert r["agree"] is not False
        seen.append(c.n)

    check()
    assert len(seen) == 12
