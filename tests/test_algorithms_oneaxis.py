"""AlgorithmOneAxis (Section 3.4): agreement, targets, candidates, Subprocedure 3.1 witnesses."""

from __future__ import annotations

import pytest

from kverify.algorithms import ALGORITHMS, Plan, Snapshot, get_algorithm, load_plugin
from kverify.models.goal import (circle_status, is_final, is_final_slack, is_final_surplus,
                                      is_kepf_final, slack_parts)
from kverify.algorithms.kepf import algo_kepf
from kverify.algorithms.movetodest import Target, move_straight, move_to_destination
from kverify.algorithms.algorithm_one_axis import (View, agreement_one_axis, algorithm_one_axis,
                                        candidate_r_selection, make_view, more_progress,
                                        target_fp_selection)
from kverify.errors import InputError
from kverify.geometry import ORIGIN, compare_angles, cross, dot, norm2, on_circle, pt
from kverify.numbers import Q, sign


def view(robots, fixed, k, me=0):
    return make_view(Snapshot(tuple(robots), me, tuple(fixed), k))


F2 = (pt(-3, 0), pt(3, 0))          # F_c = (0, 0); rho = 1


# -- AgreementOneAxis (Section 3.4.1) ---------------------------------------------------------
def test_agreement_i1_uses_topmost_asymmetric_fixed_point():
    v = view([pt(0, 9)], (pt(-3, 0), pt(3, 0), pt(5, 4)), 1)   # F_c.x = 5/3
    ag = agreement_one_axis(v)
    assert ag.cls == "I1" and ag.xdir == 1                      # (5, 4) is right of x = 5/3


def test_agreement_i1_flipped_frame_gives_opposite_local_direction():
    v = view([pt(0, 9)], (pt(3, 0), pt(-3, 0), pt(-5, 4)), 1)
    assert agreement_one_axis(v).xdir == -1


def test_agreement_i2_unbalanced_towards_more_robots():
    ag = agreement_one_axis(view([pt(1, 5), pt(2, 7), pt(-1, 1), pt(0, 3)], F2, 2))
    assert (ag.cls, ag.xdir) == ("I2", 1) and "2(a)" in ag.case


def test_agreement_i2_balanced_saturated_half_plane():
    # left circle saturated (k = 1: one robot on C((-3,0), 1)), right unsaturated, balanced
    ag = agreement_one_axis(view([pt(-4, 0), pt(5, 5)], F2, 1))
    assert ag.xdir == -1 and "2(b)" in ag.case


def test_agreement_i2_balanced_with_axis_robot_moves_up():
    v = view([pt(0, 1), pt(-5, 5), pt(5, 6)], F2, 1)
    ag = agreement_one_axis(v)
    assert ag.move_up and "2(c)" in ag.case


def test_move_up_goes_two_lambda_above_top_line():
    # robots: axis robot (0,1) [me], (-5,5), (5,6): lambda = max distance others-fixed
    snap = Snapshot((ORIGIN, pt(-5, 4), pt(5, 5)), 0, (pt(-3, -1), pt(3, -1)), 1)
    plan = algorithm_one_axis(snap)
    d = plan.choices[0].dest
    lam2 = max(norm2(r - f) for r in (pt(-5, 4), pt(5, 5)) for f in (pt(-3, -1), pt(3, -1)))
    assert sign(d.x) == 0 and sign((d.y - (-1)) ** 2 - 4 * lam2) == 0


def test_agreement_i4_none():
    ag = agreement_one_axis(view([pt(-1, 5), pt(1, 5)], F2, 1))
    assert ag.cls == "I4" and ag.xdir == 0 and not ag.move_up


def test_agreement_2d_i_progress_definition_341():
    # k odd, F_y nonempty, balanced, R_y empty; left half: its circle saturated -> lower target
    F = (pt(-3, 0), pt(3, 0), pt(-3, 6), pt(3, 6), pt(0, 12))
    R = [pt(-3, 7), pt(4, 9), pt(-9, 2), pt(9, 2), pt(-1, 20)]
    v = view(R, F, 1)
    assert v.one_axis_class() == "I2"
    assert more_progress(v) == -1                    # (-3,6) saturated: target lower on the left
    assert agreement_one_axis(v).xdir == -1


# -- TargetFPSelection / CandidateRSelection ------------------------------------------------
def test_target_highest_rank_when_agreed():
    v = view([pt(1, 5), pt(2, 7), pt(-1, 1), pt(0, 3)], (pt(-3, 0), pt(3, 0), pt(-3, 6)), 1)
    ag = agreement_one_axis(v)
    assert [v.F[j] for j in target_fp_selection(v, ag)] == [pt(-3, 6)]


def test_candidate_prefers_robot_inside_circle_and_skips_placed_robots():
    F = (pt(-3, 0), pt(3, 0))
    R = [pt(3, 1), pt(16, 5), pt(4, 0), pt(3, Q(1, 2))]     # (3,1), (4,0) on C(f1); (3,1/2) inside
    v = view(R, F, 3)
    assert candidate_r_selection(v, 1, list(range(4)), 1) == [3]
    v2 = view(R[:3], F, 3)
    assert candidate_r_selection(v2, 1, list(range(3)), 1) == [1]


def test_candidate_not_on_saturated_circle():
    R = [pt(-2, 0), pt(10, 0)]                               # (-2,0) saturates f0 (k = 1)
    v = view(R, F2, 1)
    assert candidate_r_selection(v, 1, [0, 1], 1) == [1]


# -- MovetoDestination (Subprocedure 3.1) witnesses -----------------------------------------
def _dests(f, others, sat=(), rho=Q(1)):
    return move_to_destination(Target(f, rho, tuple(others), tuple(sat)))


def test_line_25_straight_to_p():
    (d,), why = _dests(pt(5, 0), [])
    assert d == pt(4, 0) and "line 25" in why


def test_line_28_tangent_when_p_occupied():
    f = pt(5, 0)
    ds, why = _dests(f, [pt(4, 0)])
    assert "line 28" in why and len(ds) == 2
    for q in ds:
        assert on_circle(f, Q(1), q) and sign(dot(q - f, q)) == 0       # tangent: (q-f).(q-r)=0


def test_line_34_bisector_towards_nearest_robot():
    f = pt(5, 0)
    rk = f + pt(Q(-3, 5), Q(4, 5))                          # on the circle, not collinear
    (q,), why = _dests(f, [pt(4, 0), rk])
    assert "line 34" in why and on_circle(f, Q(1), q)
    assert compare_angles(f, q, q, rk) == 0                 # B_1 bisects angle(f, r_k)
    assert not (q == rk)


def test_line_43_stops_on_first_saturated_circle():
    (q,), why = _dests(pt(10, 0), [], sat=[pt(5, 0)])
    assert q == pt(4, 0) and "line 43" in why


def test_line_47_avoids_robot_on_saturated_circle():
    fu, f = pt(5, 0), pt(10, 0)
    (q,), why = _dests(f, [pt(4, 0), pt(5, 1)], sat=[fu])
    assert "line 47" in why and on_circle(fu, Q(1), q) and sign(cross(f, q)) != 0


def test_inside_line_5_and_line_9():
    f = pt(Q(1, 2), 0)                                       # robot inside, q = (-1/2, 0)
    (q,), why = _dests(f, [])
    assert q == pt(Q(-1, 2), 0) and "line 5" in why
    ds, why = _dests(f, [pt(Q(-1, 2), 0)])
    assert "line 9" in why and len(ds) == 2
    u = pt(-1, 0)
    for d in ds:
        assert on_circle(f, Q(1), d)
        assert sign(dot(u, d)) > 0 and sign(dot(u, d) ** 2 - cross(u, d) ** 2) == 0  # 45 degrees


def test_broken_variant_ignores_obstacles():
    t = Target(pt(10, 0), Q(1), (pt(4, 0),), (pt(5, 0),))
    assert move_straight(t)[0] == [pt(9, 0)]
    assert move_to_destination(t)[0] != [pt(9, 0)]


# -- final configurations --------------------------------------------------------------------
def test_final_tests():
    R = (pt(-2, 0), pt(-4, 0), pt(2, 0), pt(4, 0))
    assert is_final(F2, R, 2, Q(1))
    assert not is_final(F2, R[:3] + (pt(0, 9),), 2, Q(1))
    assert is_final_surplus(F2, R + (pt(0, 9),), 2, Q(1))
    assert is_final_slack(F2, R[:3], 2, Q(1)) and slack_parts(3, 2) == (1, 1)
    assert not is_final(F2, R, 2, Q(3, 2))                  # robots are not on C(f, 3/2)
    assert [s.deficit for s in circle_status(F2, R[:3], 2, Q(1))] == [0, 1]
    assert is_kepf_final(F2, (pt(-3, 0), pt(3, 0)), 1)


def test_algorithm_stays_in_final_configuration():
    snap = Snapshot((ORIGIN, pt(-2, 0), pt(6, 0), pt(4, 0)), 0, (pt(-1, 0), pt(5, 0)), 2)
    assert algorithm_one_axis(snap).is_stay()


def test_kepf_property_1_moves_to_fixed_point():
    snap = Snapshot((ORIGIN, pt(-6, 0)), 0, (pt(1, 0), pt(-5, 0)), 1)
    assert algo_kepf(snap).choices[0].dest == pt(1, 0)


# -- registry ---------------------------------------------------------------------------------
def test_registry_and_plugins():
    assert get_algorithm("one-axis") is ALGORITHMS["one-axis"]
    assert get_algorithm("examples.plugins.nearest_circle:go_to_nearest_circle")
    with pytest.raises(InputError):
        get_algorithm("no_such_module_xyz:f")
    with pytest.raises(InputError):
        load_plugin("kverify.algorithms:not_there")
    with pytest.raises(InputError):
        get_algorithm("bogus")


# -- interpretation pins (docs/interpretations.md) -----------------------------------------
def test_i2b_both_half_planes_saturated_no_agreement_axis_target():
    F = (pt(-3, 0), pt(3, 0), pt(0, 6))
    v = view([pt(-4, 0), pt(3, 1), pt(0, 20)], F, 1)     # both halves saturated, f=(0,6) open
    ag = agreement_one_axis(v)
    assert ag.xdir == 0 and not ag.move_up and "2(b')" in ag.case
    assert [v.F[j] for j in target_fp_selection(v, ag)] == [pt(0, 6)]


def test_axis_robot_moves_aside_with_both_sides_offered():
    # the axis robot is already above p: it moves horizontally to +-rho/3 (two choices)
    snap = Snapshot((ORIGIN, pt(-5, -100), pt(5, -99)), 0, (pt(-3, -101), pt(3, -101)), 1)
    plan = algorithm_one_axis(snap)
    assert sorted(c.dest.strs() for c in plan.choices) == [["-1/3", "0"], ["1/3", "0"]]


def test_2d_i_same_progress_uses_highest_asymmetric_robot():
    F = (pt(-3, 0), pt(3, 0), pt(0, 6))
    R = [pt(-10, 0), pt(10, 0), pt(1, 30)]                   # mirror pair + asymmetric (1, 30)
    v = view(R, F, 1)
    assert v.one_axis_class() == "I2" and more_progress(v) == 0
    assert agreement_one_axis(v).xdir == 1


def test_robot_at_target_fixed_point_goes_up():
    (q,), why = _dests(ORIGIN, [])
    assert q == pt(0, 1) and "+y" in why


def test_tied_candidates_for_axis_target_use_asymmetric_robot():
    F = (pt(-3, 0), pt(3, 0), pt(0, 6))
    R = [pt(-4, 0), pt(3, 1), pt(-1, 9), pt(1, 9), pt(0, 30)]   # k = 1: halves saturated
    v = view(R, F, 1)                                     # balanced; highest asymmetric: (3, 1)
    assert agreement_one_axis(v).xdir == 0
    assert candidate_r_selection(v, 2, list(range(5)), 0) == [2, 3]
    for me, moves in ((2, False), (3, True)):
        snap_robots = tuple(r - R[me] for r in R)
        s = Snapshot(snap_robots, me, tuple(f - R[me] for f in F), 1)
        assert (not algorithm_one_axis(s).is_stay()) is moves


def test_cut_includes_tangency():
    from kverify.algorithms.movetodest import first_saturated_cut
    t = Target(pt(10, 0), Q(1), (), (pt(5, 1),))          # segment y = 0 touches C((5,1), 1)
    assert first_saturated_cut(t) == (pt(5, 1), pt(5, 0))


def test_single_fixed_point_uses_unit_radius():
    snap = Snapshot((ORIGIN,), 0, (pt(5, 0),), 1)
    assert algorithm_one_axis(snap).choices[0].dest == pt(4, 0)


def test_surplus_runs_i5_branch_for_odd_k():
    from kverify.algorithms.surplus_slack import algo_surplus
    F = (pt(-3, 0), pt(3, 0), pt(0, 6))
    R = (pt(-5, 2), pt(5, 2), pt(-6, 9), pt(6, 9))         # symmetric, no robot on the axis
    s = Snapshot(tuple(r - R[0] for r in R), 0, tuple(f - R[0] for f in F), 1)
    assert make_view(s).one_axis_class() == "I5"
    assert isinstance(algo_surplus(s), Plan)


def test_line_46_without_non_collinear_robot_stays():
    """Subprocedure 3.1 line 46 claims a non-collinear robot always exists on the saturated
    circle; for k = 1 it does not (the only robot is on the segment r_i f_j). kverify keeps the
    step undefined (stay): the livelock is a finding (docs/findings-engine.md)."""
    (q,), why = _dests(pt(-13, 0), [pt(-6, 0)], sat=[pt(-7, 0)])
    assert q == ORIGIN and "line 46" in why
    snap = Snapshot((ORIGIN, pt(-6, 0)), 0, (pt(-7, 0), pt(-13, 0)), 1)   # r_i = (10,0) globally
    assert algorithm_one_axis(snap).is_stay()
