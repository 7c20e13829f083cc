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


def test_definition_4_4_15_plants_are_caught():
    mine = [p for p in PLANTED["implementation-cross-check"] if p.target == "def-4.4.15"]
    assert [p.name for p in mine] == ["def-4.4.15-broken-no-deficit",
                                      "def-4.4.15-broken-p10-one-boundary",
                                      "def-4.4.15-broken-two-targets-no-progress"]
    for p in mine:
        caught, detail = p.run()
        assert caught, detail


def test_definition_4_4_15_covers_p10_wedges():
    from kverify.proofs.scanloop import run_scan

    sc = run_scan(cp.p10_items(), cp.wedge_progress_checks, 600, max_items=600)
    st = sc["stats"]
    for r in ("P10 wedges", "B_{i-1} u B_i", "P10 key"):
        assert st[r]["bad"] == 0 and st[r]["positive"] > 0, (r, st[r])


def test_p10_two_targets_follow_definition_3_4_1():
    # a P10 wedge whose two boundary targets differ in Definition 3.4.1's progress: the key is
    # the target of the half-plane with more progress, not the smaller key (found by the P10
    # cross-check; the eleventh session's key took the other target)
    from kverify.algorithms.no_axis import algorithm_no_axis as ana
    from kverify.algorithms.no_axis.common import Scene
    from kverify.algorithms.no_axis.move_to_line import w2
    from kverify.models.spec import model_spec

    hit = 0
    for c in cp.p10_items():
        if c.fixed[0].x != 5 or c.n != 2:
            continue
        sc = Scene(c, 0)
        if sc.cls != "FMULT" or ana.phase(sc) != "P10":
            continue
        ws = w2(sc)
        bounds, want = cp.recount_p10(c, ws, model_spec("no-axis").rho(c.fixed, c.k))
        for i in want:
            allowed = cp.recount_wedge_keys(sc, bounds[i], list(range(c.n)), ws[i])
            fv, d, k = ana.wedge_progress_key(sc, bounds[i], list(range(c.n)), ws[i])
            assert any(a[1] == d and a[2] == k.x for a in allowed)
            hit += 1
    assert hit > 0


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
