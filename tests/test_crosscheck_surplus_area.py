"""Definition 4.4.7 (W_i contains a surplus robot) and the reading no-axis.area-Fc of the fixed
point at F_c in Area(W_i) (docs/interpretations.md, "4.4.2 Definition 4.4.7: a fixed point at F_c
in Area(W_i)"): kverify.proofs.crosscheck_regions.surplus_area_checks. Work is bounded by counts,
never by time."""

from __future__ import annotations

import pytest

from kverify.configuration import Configuration
from kverify.geometry import pt
from kverify.numbers import Q
from kverify.proofs import crosscheck_defs as cd
from kverify.proofs import crosscheck_regions as cr

# na-p9-centre-k1's fixed points: collinear, F_c = (0, 0) a fixed point, rho = 4/3; W_2 has four
# wedges (boundaries along the diagonals), W_3 the lower one, between (-1, -1) and (1, -1)
F = (pt(-4, 0), pt(4, 0), pt(0, 0))
RHO = Q(4, 3)
# two robots on C(F_c, rho) (oversaturated, k = 1), one free robot at (-5, 1)
OVER = Configuration((pt(0, RHO), pt(RHO * Q(3, 5), -RHO * Q(4, 5)), pt(-5, 1)), F, 1)


def test_the_reading_is_registered_with_the_text_as_default() -> None:
    from kverify.algorithms.no_axis.move_to_line import AREA_FC
    from kverify.readings import Readings

    assert AREA_FC.name == "no-axis.area-Fc" and AREA_FC.section == "4.4.2"
    assert AREA_FC.default == "included" and AREA_FC.values == ("included", "excluded")
    assert Readings().get("no-axis.area-Fc") == "included"


def test_the_fixed_point_at_fc_is_in_every_area_only_under_included() -> None:
    from kverify.algorithms.no_axis.move_to_line import area_members, w2

    for value, centre in (("included", True), ("excluded", False)):
        sc = cr.scene_with(OVER, **{"no-axis.area-Fc": value})
        ws = w2(sc)
        assert len(ws) == 4
        for i in range(len(ws)):
            fixed = area_members(sc, ws, i)[0]
            assert (2 in fixed) == centre, (value, i)
            assert cr.recount_area(OVER, ws, i, "half-line-gap", value)[0] == fixed  # type: ignore[index]


def test_an_oversaturated_centre_gives_the_empty_wedges_a_surplus_robot_under_the_text(recorder) -> None:
    from kverify.algorithms.no_axis.move_to_line import p5, surplus_w2, w2

    got = {}
    for value in cr.AREA_FC_VALUES:
        sc = cr.scene_with(OVER, **{"no-axis.area-Fc": value})
        ws = w2(sc)
        got[value] = [surplus_w2(sc, ws, i) for i in range(len(ws))]
        for i in range(len(ws)):
            assert cr.recount_surplus_w2(OVER, ws, i, "half-line-gap", "any", value) == \
                got[value][i]
        assert p5(sc) == any(got[value])
    # the wedges with fixed points hold an unsaturated one; the upper and lower wedges W_1, W_3
    # hold no fixed point and one robot each on the oversaturated C(F_c, rho): a surplus robot
    # only when the fixed point at F_c is in their Area
    assert got["included"] == [False, True, False, True]
    assert got["excluded"] == [False, False, False, False]
    seen, rec = recorder()
    cr.surplus_area_checks(OVER, rec)
    assert all(ok for rows in seen.values() for ok, _, _ in rows)
    assert [pos for _, pos, _ in seen["readings differ"]] == [True]
    assert [pos for _, pos, _ in seen["fixed point at F_c"]] == [True]
    assert len([k for k in seen if k.startswith("surplus (")]) == 8          # 2 x 2 x 2 readings


def test_an_unsaturated_centre_blocks_every_wedge_under_the_text() -> None:
    from kverify.algorithms.no_axis.move_to_line import surplus_w2, w2

    # (-4, 0) and (4, 0) saturated, (0, -5) free, the centre empty. Both lines of F's symmetry
    # hold a fixed point (alpha = pi/2), and a wedge next to W_3, which has no fixed point, has
    # p = 1: its Area takes all of W_3, so (0, -5) is in the Areas of W_0, W_2 and W_3
    c = Configuration((pt(-4, RHO), pt(4, RHO), pt(0, -5)), F, 1)
    for value, want in (("included", [False] * 4), ("excluded", [True, False, True, True])):
        sc = cr.scene_with(c, **{"no-axis.area-Fc": value})
        ws = w2(sc)
        assert [surplus_w2(sc, ws, i) for i in range(len(ws))] == want, value


def test_a_prefix_of_the_scan_agrees_and_is_never_exhaustive() -> None:
    ev = cd.evidence_defs("def-4.4.7", time_limit=1e9, max_items=30)
    assert ev["outcome"] == "incomplete" and "exhaustive" not in ev
    st = ev["readings_checked"]
    assert all(s["bad"] == 0 for s in st.values())
    assert st["gap"]["positive"] > 0 and st["fixed point at F_c"]["positive"] > 0
    ev = cr.proposal_evidence("def-4.4.7", time_limit=1e9, max_items=10)
    assert ev["outcome"] == "incomplete" and ev["disagreements"] == 0 and ev["exercised"] > 0


def test_the_items_put_the_sets_with_a_fixed_point_at_fc_first() -> None:
    items = list(cr.surplus_area_items())
    assert len(items) == 1229
    centred = [c.centroid() in c.fixed for c in items]
    assert centred[0] and centred.index(False) == sum(centred)


def test_the_checks_are_registered() -> None:
    from kverify.proofs.corrections import CORRECTION_CHECKS, load_corrections
    from kverify.proofs.vacuity import PLANTED

    assert cd._CLAIMS["def-4.4.7"] is cr.surplus_area_checks              # noqa: SLF001
    names = {p.name for p in PLANTED["implementation-cross-check"]}
    assert {"def-4.4.7-broken-area-is-wedge", "def-4.4.7-broken-centre-never",
            "def-4.4.8-broken", "def-4.4.14-broken"} <= names
    assert cd._CLAIMS["def-4.4.8"] is cr.destination_checks                # noqa: SLF001
    assert cd._CLAIMS["def-4.4.14"] is cr.progress_checks                  # noqa: SLF001
    rows = {r["claim"]: r for r in load_corrections("proofs/corrections.toml")}
    assert rows["def-4.4.7"]["check"] == "def-4.4.7-readings" in CORRECTION_CHECKS
    assert rows["def-4.4.14"]["check"] == "def-4.4.14-readings" in CORRECTION_CHECKS


@pytest.mark.slow   # 15-90 s: keeps .ci/run under 15 minutes; run with -m slow
def test_p9_centre_instance_ends_in_the_x_equals_r_gap_only_under_the_text() -> None:
    from kverify.check.instances import NO_AXIS
    from kverify.check.no_axis_properties import check_no_axis
    from kverify.readings import Readings

    term = "termination (every fair run reaches a final configuration)"
    out = {}
    for value in cr.AREA_FC_VALUES:
        r = check_no_axis(NO_AXIS["na-p9-centre-k1"], "fsync", delta=Q(1), max_states=200,
                          timeout=None, readings=Readings.parse([f"no-axis.area-Fc={value}"]))
        out[value] = (r.outcome.name, r.states, r.statuses[term])
    assert out["excluded"] == ("verified", 56, "holds")
    assert out["included"][2] == "violated" and out["included"][1] == 66


def test_definition_4_4_8_ties_give_two_destination_lines(recorder) -> None:
    # F on the line y = 1 with F_c = (1, 1): W_2 has four wedges; the centre and (2, 1) are
    # saturated, (0, 1) is not; the free robot lies in the wedge of (2, 1). Neither adjacent
    # wedge holds a fixed point (case (a)); both boundaries are one wedge away from the wedge
    # of (0, 1) (Definition 4.4.8), so both M_1 and M_2 are destination lines.
    from kverify.algorithms.no_axis.move_to_line import destination_lines, surplus_w2, w2

    c = Configuration((pt(Q(4, 3), 1), pt(Q(7, 3), 1), pt(Q(301, 50), Q(-199, 50))),
                      (pt(0, 1), pt(1, 1), pt(2, 1)), 1)
    sc = cr.scene_with(c)
    ws = w2(sc)
    assert len(ws) == 4 and surplus_w2(sc, ws, 0)
    assert cr.recount_destination_sides(c, ws, 0) == {"end", "start"}
    assert cr._case_a(c, ws, 0)                                             # noqa: SLF001
    assert len(destination_lines(sc, ws, 0, False)) == 2
    seen, rec = recorder()
    cr.destination_checks(c, rec)
    assert all(ok for rows in seen.values() for ok, _, _ in rows)
    # W_0 and W_3 contain a surplus robot; W_3 gets one destination line; both alphas
    assert [pos for _, pos, _ in seen["two destination lines"]] == [True, False] * 2


def test_definition_4_4_8_prefix_scan_agrees() -> None:
    ev = cd.evidence_defs("def-4.4.8", time_limit=1e9, max_items=60)
    assert ev["outcome"] == "incomplete" and "exhaustive" not in ev
    st = ev["readings_checked"]
    assert all(s["bad"] == 0 for s in st.values()) and st["sides (half-line-gap)"]["checked"] > 0


def test_definition_4_4_14_key_agrees_with_the_recount_under_both_g_keys(recorder) -> None:
    from kverify.algorithms.no_axis.algorithm_no_axis import G_KEY
    from kverify.geometry import Point

    assert G_KEY.name == "no-axis.g-key" and G_KEY.default == "line"
    # a move from (3, 1) by (1, 1) away from L = the +x half-line from (0, 0): the lines meet at
    # (2, 0), behind the robot; under distance-to-x g = d(r, x) = 1
    fc, r, d = pt(0, 0), pt(3, 1), pt(1, 0)
    assert cr.recount_g2(fc, r, Point(Q(1), Q(1)), d, "line") == (2, False)
    assert cr.recount_g2(fc, r, Point(Q(1), Q(1)), d, "distance-to-x") == (1, False)
    assert cr.recount_g2(fc, r, Point(Q(-1), Q(-1)), d, "distance-to-x") == (2, True)
    seen, rec = recorder()
    for c in list(cr.surplus_area_items())[::40]:
        cr.progress_checks(c, rec)
    rows = [row for k, v in seen.items() if k.startswith("V_i (") for row in v]
    assert rows and all(ok for ok, _, _ in rows)
    assert len([k for k in seen if k.startswith("V_i (")]) == 16       # 2 x 2 x 2 x 2 readings
    assert any(pos for _, pos, _ in seen["gap"])


def test_definition_4_4_14_prefix_scan_is_not_exhaustive() -> None:
    ev = cd.evidence_defs("def-4.4.14", time_limit=1e9, max_items=40)
    assert ev["outcome"] == "incomplete" and "exhaustive" not in ev
    assert all(s["bad"] == 0 for s in ev["readings_checked"].values())
