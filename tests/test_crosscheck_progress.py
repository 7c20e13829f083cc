"""Definition 4.4.10 (kverify/proofs/crosscheck_progress.py): g_i and N_1 of the MovetoLine
measures against a recount, the gap where the ray of a move misses L, the planted violations and
the correction's check. Bounded by item counts."""

from kverify.proofs import crosscheck_progress as cp
from kverify.proofs.corrections import CORRECTION_CHECKS
from kverify.proofs.crosscheck_defs import evidence_defs
from kverify.proofs.vacuity import PLANTED


def test_definition_4_4_10_agrees_with_the_recount_and_has_its_gap():
    e = evidence_defs("def-4.4.10", 600, max_items=1300)
    assert e["outcome"] in ("gap", "incomplete"), e["detail"]
    st = e["readings_checked"]
    for r in ("N_1 (surplus-robots)", "N_1 (excess)", "g_i (distance-to-x)", "g_i (not-judged)"):
        assert st[r]["bad"] == 0 and st[r]["positive"] > 0, (r, st[r])
    assert st["gap"]["positive"] > 0            # a move whose ray misses L: p_1 undefined


def test_definition_4_4_10_plants_are_caught():
    mine = [p for p in PLANTED["implementation-cross-check"] if p.target == "def-4.4.10"]
    assert len(mine) == 2
    for p in mine:
        caught, detail = p.run()
        assert caught, detail


def test_definition_4_4_10_correction_check_passes_on_its_family():
    assert "def-4.4.10-readings" in CORRECTION_CHECKS
    e = cp.proposal_evidence(time_limit=600, max_items=700)
    assert e["outcome"] in ("pass", "incomplete") and e["disagreements"] == 0, e["detail"]
    assert e["exercised"] > 0


def test_definition_4_4_15_key_agrees_with_the_recount_including_two_targets():
    from kverify.proofs.scanloop import run_scan

    sc = run_scan(cp.two_target_items(), cp.wedge_progress_checks, 600, max_items=300)
    st = sc["stats"]
    assert st["key"]["bad"] == 0 and st["key"]["checked"] > 0
    two = st["key (two targets, same progress)"]
    assert two["bad"] == 0 and two["checked"] > 0      # the text's "arbitrarily": either target
    e = evidence_defs("def-4.4.15", 600, max_items=400)
    assert e["outcome"] in ("pass", "incomplete") and "disagree" in e["detail"]


def test_definition_4_4_15_plant_is_caught():
    mine = [p for p in PLANTED["implementation-cross-check"] if p.target == "def-4.4.15"]
    assert [p.name for p in mine] == ["def-4.4.15-broken-no-deficit"]
    caught, detail = mine[0].run()
    assert caught, detail


def test_sections_4_4_2_1_phases_agree_with_the_recount_and_p5_needs_alpha():
    e = evidence_defs("def-4.4.2.1-phases", 600)
    assert e["outcome"] == "gap", e["detail"]           # P5 needs Definition 4.4.7's alpha
    st = e["readings_checked"]
    for r in ("P4", "P5", "candidate", "destination line T_{i+1}"):
        assert st[r]["bad"] == 0 and st[r]["positive"] > 0, (r, st[r])


def test_sections_4_4_2_1_plant_is_caught():
    mine = [p for p in PLANTED["implementation-cross-check"] if p.target == "def-4.4.2.1-phases"]
    assert [p.name for p in mine] == ["def-4.4.2.1-phases-broken-p4"]
    caught, detail = mine[0].run()
    assert caught, detail
