"""Lemmas 6.5.3 and 6.5.5 as properties: progress of first and second kind (Section 6.5.2),
under both readings of ``fat.progress-points`` (docs/interpretations.md 6.5.2)."""

from kverify.algorithms.fat.downward_movement import p_point, z7
from kverify.algorithms.fat.view import FatView
from kverify.check.fat_properties import (PROGRESS_PROPERTIES, PROPOSAL_655, check_fat,
                                          first_kind_name, second_kind_name)
from kverify.check.instances import FAT
from kverify.geometry import pt
from kverify.numbers import Q
from kverify.proofs import chapter6
from kverify.readings import Readings


def _statuses(key: str, scheduler: str = "fsync") -> dict:
    r = check_fat(FAT[key], scheduler, delta=Q(1), timeout=600, compare=False, progress=True)
    return {p: r.statuses.get(p) for p in PROGRESS_PROPERTIES}


def test_the_claims_read_the_checkers_property_names():
    names = {chapter6._Z_RECOMPUTED, chapter6._Z_FIXED, chapter6._V_RECOMPUTED,
             chapter6._V_FIXED, chapter6._V_PROPOSAL}
    assert names == set(PROGRESS_PROPERTIES)
    assert chapter6.CLAIM_PROPERTIES_6["lem-6.5.3"] == ("fat-all", (first_kind_name(
        "recomputed"),), False)
    assert Readings().get("fat.progress-points") == "recomputed"


def test_z7_with_the_points_of_time_t_drops_when_r_j_moves_down():
    F = (pt(10, 20), pt(-10, 20))
    before = FatView.of((pt(0, 0), pt(5, 5)), 0, F, 1)
    after = FatView.of((pt(0, -1), pt(5, 5)), 0, F, 1)
    assert z7(before, 0) == (4, 0, 0) == z7(after, 0)          # recomputed: constant
    assert z7(after, 0, at=before) == (1, 0, 0)                # p_j(t) = (0, -2) kept
    assert p_point(before, 0) == pt(0, -2)


def test_first_kind_fails_recomputed_and_holds_fixed_on_the_chain_instance():
    st = _statuses("fat-j1-chain-k1")
    assert st[first_kind_name("recomputed")] == "violated"
    assert st[first_kind_name("fixed")] == "holds"
    assert st[second_kind_name("fixed")] == "holds"


def test_second_kind_fails_under_both_readings_at_a_j_and_the_proposal_holds():
    st = _statuses("fat-j3-k2")
    assert st[second_kind_name("recomputed")] == "violated"
    assert st[second_kind_name("fixed")] == "violated"
    assert st[PROPOSAL_655] == "holds"
    assert st[first_kind_name("fixed")] == "holds"


def test_no_downward_movement_is_not_applicable():
    st = _statuses("fat-unsafe-k1")
    assert st[first_kind_name("fixed")] == "not-applicable"
    assert st[second_kind_name("recomputed")] == "holds"


def test_the_plants_are_caught_and_their_controls_are_not():
    from kverify.proofs.vacuity import CONTROLS, NOT_YET_PLANTED_346, run_planted

    names = ["fat-downward-stays[fixed]", "fat-circleformation-reversed[recomputed]",
             "fat-circleformation-reversed[fixed]", "fat-circleformation-reversed[proposal]"]
    rows = run_planted(names)
    assert len(rows) == 4 and all(r["caught"] for r in rows), rows
    for n in names:
        violated, detail = CONTROLS[n]()
        assert not violated, detail
    assert f"6: {first_kind_name('recomputed')}" in NOT_YET_PLANTED_346


def test_progress_evidence_carries_the_reading_and_counts_exercised_rows():
    ev = chapter6.fat_evidence("lem-6.5.3", 600.0, progress=0)
    assert ev["outcome"] == "pass" and ev["readings"]["fat.progress-points"] == "fixed"
    assert ev["exercised"] == 6 and ev["applicable"] == 10
    ev = chapter6.fat_evidence("lem-6.5.5", 600.0, progress=1)
    assert ev["outcome"] == "pass" and ev["partial"] is True
