"""The second reading of TargetFPSelection / CandidateRSelection (kverify.proofs.crosscheck_ch3)
on hand-made cases, and its scan against AlgorithmOneAxis on a prefix (bounded by a count)."""

from __future__ import annotations

from kverify.geometry import pt
from kverify.numbers import Q
from kverify.proofs import crosscheck as cc
from kverify.proofs.crosscheck_ch3 import independent_candidates, independent_targets

F = (pt(-3, 0), pt(3, 0))


def test_agreed_target_is_the_highest_rank_and_its_closest_robot() -> None:
    R = (pt(-5, 0), pt(5, 0))
    assert independent_targets(F, R, 1, Q(1), 1) == {1}       # beta = +x: (3, 0) ranks higher
    assert independent_targets(F, R, 1, Q(1), -1) == {0}
    assert independent_candidates(F, R, 1, Q(1), 1) == {1}


def test_without_agreement_one_target_and_one_candidate_per_half_plane() -> None:
    R = (pt(-5, 0), pt(5, 0))
    assert independent_targets(F, R, 1, Q(1), 0) == {0, 1}
    assert independent_candidates(F, R, 1, Q(1), 0) == {0, 1}


def test_a_robot_inside_the_disc_is_the_candidate_case_1() -> None:
    R = (pt(5, 0), pt(3, Q(1, 2)))
    assert independent_candidates(F, R, 1, Q(1), 1) == {1}
    # on the circle instead: (3, 1) saturates f_1, the target moves to f_0, the free robot goes
    R2 = (pt(5, 0), pt(3, 1))
    assert independent_targets(F, R2, 1, Q(1), 1) == {0}
    assert independent_candidates(F, R2, 1, Q(1), 1) == {0}


def test_on_axis_target_tie_goes_to_the_half_plane_of_the_asymmetric_robot() -> None:
    Fy = (pt(0, 0), pt(0, 6))                                # both on the y-axis (x0 = 0)
    R = (pt(-2, 1), pt(2, 1), pt(1, 9))                      # (1, 9): no mirror image, x > 0
    assert independent_targets(Fy, R, 1, Q(1), 0) == {1}     # topmost unsaturated on the axis
    # (-2, 1) and (2, 1) tie for f = (0, 6)?  no: (1, 9) is closer; move it away to tie them
    R = (pt(-2, 4), pt(2, 4), pt(1, -9))
    assert independent_candidates(Fy, R, 1, Q(1), 0) == {1}


def test_scan_prefix_agrees_and_exercises_both_definitions() -> None:
    sc = cc.scan("selection", 0, 1e9, max_items=500)
    assert not sc["complete"] and sc["items"] == 500
    for claim, positive in (("def-3.4.2-target", 1), ("def-3.4.3-candidate", 1),
                            ("def-3.4.1", 1)):
        st = sc["stats"][claim]
        assert st["checked"] > 100 and st["bad"] == 0 and st["positive"] >= positive, st
    ev = cc.crosscheck_evidence("def-3.4.3-candidate", 0, 1e9, max_items=500)
    assert ev["outcome"] == "incomplete" and not ev.get("exhaustive")


def test_definition_341_lower_rank_then_deficit_then_candidate_distance() -> None:
    from kverify.proofs.crosscheck_ch3 import independent_progress

    F4 = (pt(-3, 0), pt(3, 0), pt(-3, 4), pt(3, 4))
    R = (pt(-5, 0), pt(5, 0), pt(-3, 5), pt(6, 9))
    # (-3, 4) is saturated by (-3, 5): H_2's top unsaturated point is (-3, 0), lower than H_1's
    # (3, 4): more progress in H_2 (x < 0)
    assert independent_progress(F4, R, 1, Q(1)) == -1
    # mirror-image tops, equal deficits: the closer candidate decides
    R2 = (pt(-6, 0), pt(5, 0), pt(-7, 9), pt(8, 9))
    assert independent_progress(F, R2, 1, Q(1)) == 1
    R3 = (pt(-5, 0), pt(5, 0))
    assert independent_progress(F, R3, 1, Q(1)) == 0
    assert independent_progress(F, (pt(-5, 0), pt(3, 1)), 1, Q(1)) is None   # f_1 saturated


def test_agreement_one_axis_cases_of_section_341() -> None:
    from kverify.proofs.crosscheck_ch3 import independent_agreement

    # case 1 (I1): (2, 5) is the topmost fixed point without a mirror image: towards x > 0
    F1 = (pt(-3, 0), pt(3, 0), pt(2, 5))
    assert independent_agreement(F1, (pt(-9, 9), pt(9, 8), pt(0, -4)), 1, Q(1, 3))[0] == 1
    # case 2(a): more robots in x < 0
    assert independent_agreement(F, (pt(-5, 0), pt(-5, 3), pt(5, 1)), 1, Q(1)) == (-1, False)
    # case 2(c): balanced, a robot on the y-axis, both half-planes unsaturated: move up
    assert independent_agreement(F, (pt(-5, 0), pt(5, 2), pt(0, 4)), 2, Q(1)) == (0, True)
    # I4: symmetric, nothing on the axis: no agreement
    assert independent_agreement(F, (pt(-5, 1), pt(5, 1)), 1, Q(1)) == (0, False)


def test_m1_is_the_count_of_fixed_points_per_open_half_plane() -> None:
    sc = cc.scan("one-axis", 0, 1e9, max_items=300)
    st = sc["stats"]["def-3.7.1-m1"]
    assert st["checked"] > 50 and st["bad"] == 0 and st["positive"] > 0


def test_property_1_counts_robots_on_the_circles_and_at_most_k_per_disc() -> None:
    from kverify.proofs.crosscheck_ch3 import independent_property_1

    assert independent_property_1(F, (pt(-3, 1), pt(3, Q(1, 2))), 1, Q(1))        # on / inside
    assert not independent_property_1(F, (pt(-3, 1), pt(5, 0)), 1, Q(1))          # (5, 0) far
    assert not independent_property_1(F, (pt(-3, 1), pt(-3, Q(1, 2))), 1, Q(1))   # 2 > k at f_0
    assert independent_property_1(F, (pt(-3, 1), pt(-3, Q(1, 2))), 2, Q(1))
    sc = cc.scan("kepf", 0, 1e9, max_items=200)
    st = sc["stats"]["prop-3.8.1-1"]
    assert st["checked"] == 200 and st["bad"] == 0 and st["positive"] > 20
