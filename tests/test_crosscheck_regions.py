"""Definitions 4.4.1, 4.4.5 and 6.2.1, the phases of Section 4.4.1.1 and Section 6.4.3's
notation under every reading of their undefined symbols: kverify.proofs.crosscheck_regions and
crosscheck_pivots. Work is bounded by counts, never by time."""

from __future__ import annotations

from kverify.configuration import Configuration
from kverify.geometry import pt
from kverify.proofs import crosscheck_defs as cd
from kverify.proofs import crosscheck_regions as cr


# a 2:1 rectangle of fixed points: |L| = 2, the corners at atan(1/2) ~ 26.6 degrees from +x
RECT = (pt(2, 1), pt(-2, 1), pt(-2, -1), pt(2, -1))


def test_the_two_readings_of_alpha_give_different_regions(recorder) -> None:
    # half-line-gap: alpha = pi/2, p = 4 (pi/8 = 22.5 degrees < 26.6); nearest-fixed: half of
    # 26.6 degrees. The robot at atan(1/3) ~ 18.4 degrees lies between the two boundaries.
    c = Configuration((pt(3, 1), pt(-5, 0)), RECT, 1)
    h = pt(1, 0)
    assert cr.recount_p(c, h, 2) == 4
    gap_members, p = cr.recount_members(c, h, "half-line-gap", 2)   # type: ignore[misc]
    near_members, q = cr.recount_members(c, h, "nearest-fixed", 2)  # type: ignore[misc]
    assert (gap_members, p) == ([0], 4) and (near_members, q) == ([], None)
    seen, rec = recorder()
    cr.region_checks(c, rec)
    assert all(ok for rows in seen.values() for ok, _, _ in rows)
    assert [pos for _, pos, _ in seen["readings differ"]] == [True]
    assert len(seen["frames (half-line-gap)"]) == 4 * len(cd.SIMILARITIES)   # 4 half-lines


def test_phases_of_the_worked_example_agree_with_the_recount(recorder) -> None:
    # the module example of SymmetryBreaking: symmetric about the y-axis, both robots on it
    c = Configuration((pt(0, 1), pt(0, -5)), (pt(-2, 0), pt(2, 0)), 1)
    assert cr.recount_phases(c, "half-line-gap", "second-farthest", "rho1", "zero") == (
        True, False, False)
    seen, rec = recorder()
    cr.phase_checks(c, rec)
    assert [pos for _, pos, _ in seen["gap"]] == [True]
    phases = [k for k in seen if k.startswith("phases (")]
    assert len(phases) == 2 * 3 * 3                                   # every combination
    assert all(ok for rows in seen.values() for ok, _, _ in rows)
    # the literal unit: D + 2 in the robot's own unit changes with the scale 7/3 (5 < 0 + 2
    # fails before, 35/3 < 2 fails after: the same here), so it is counted, not asserted
    assert "local unit under similarities" in seen


def test_a_prefix_of_the_scans_agrees_and_is_never_exhaustive() -> None:
    for claim in ("def-4.4.1", "def-4.4.1.1-phases", "def-4.4.5", "def-6.2.1",
                  "def-6.4.3-circleformation", "def-6.4.2", "def-6.4.1-downward",
                  "def-6.4.2-pivotsel", "def-6.2-model"):
        ev = cd.evidence_defs(claim, time_limit=1e9, max_items=150)
        assert ev["outcome"] == "incomplete" and "exhaustive" not in ev, claim
        assert all(s["bad"] == 0 for s in ev["readings_checked"].values())
        if claim != "def-6.4.2":                     # fully defined: no gap
            assert ev["readings_checked"]["gap"]["positive"] > 0


def test_a_proposal_check_cut_short_is_incomplete_not_pass() -> None:
    for claim in ("def-4.4.1", "def-4.4.1.1-phases", "def-4.4.5", "def-6.2.1",
                  "def-6.4.3-circleformation", "def-6.4.1-downward", "def-6.4.2-pivotsel"):
        ev = cr.proposal_evidence(claim, time_limit=1e9, max_items=40)
        assert ev["outcome"] == "incomplete" and ev["disagreements"] == 0, claim
        assert "scan stopped" in ev["detail"] and ev["exercised"] > 0


def test_the_proposal_checks_are_registered_corrections() -> None:
    from kverify.proofs.corrections import CORRECTION_CHECKS, load_corrections

    rows = {r["claim"]: r for r in load_corrections("proofs/corrections.toml")}
    assert rows["def-4.4.1"]["check"] == "def-4.4.1-alpha-readings"
    assert rows["def-4.4.1.1-phases"]["check"] == "def-4.4.1.1-phase-readings"
    assert rows["def-4.4.5"]["check"] == "def-4.4.5-alpha-readings"
    assert rows["def-6.2.1"]["check"] == "def-6.2.1-pivot-readings"
    assert rows["def-6.4.3-circleformation"]["check"] == "def-6.4.3-notation-readings"
    assert {"def-4.4.1-alpha-readings", "def-4.4.1.1-phase-readings",
            "def-4.4.5-alpha-readings", "def-6.2.1-pivot-readings",
            "def-6.4.3-notation-readings"} <= set(CORRECTION_CHECKS)


def test_area_under_nearest_fixed_excludes_a_robot_on_m2(recorder) -> None:
    # F = {(0, 1), (2, 1)}: L' is the line y = 1, W_0 the half-plane x >= 1. From B = -y the
    # nearest fixed point of the left wedge is (0, 1) at 90 degrees: under nearest-fixed M_2
    # bisects it (45 degrees) and the robot at (0, 0) lies on M_2, outside the open Area;
    # under half-line-gap alpha = pi, p = 3, M_2 at 60 degrees and the robot is inside.
    from kverify.algorithms.no_axis.move_to_line import area_members, w2

    c = Configuration((pt(0, 0),), (pt(0, 1), pt(2, 1)), 1)
    ws = w2(cr.scene_with(c))
    assert (ws[0].start, ws[0].end) == (pt(0, -1), pt(0, 1))
    assert cr.recount_area(c, ws, 0, "half-line-gap") == ([1], [0])
    assert cr.recount_area(c, ws, 0, "nearest-fixed") == ([1], [])
    for alpha, robots in (("half-line-gap", [0]), ("nearest-fixed", [])):
        sc = cr.scene_with(c, **{"no-axis.alpha": alpha})
        assert area_members(sc, w2(sc), 0) == ([1], robots), alpha
    seen, rec = recorder()
    cr.area_checks(c, rec)
    assert all(ok for rows in seen.values() for ok, _, _ in rows)
    assert [pos for _, pos, _ in seen["readings differ"]] == [True]


def test_pivot_positions_and_the_two_readings_of_unsafe(recorder) -> None:
    # F = {(0, 0), (0, 2)} on the y-axis (J3), k = 3 (odd): unsafe under fat.unsafe=J3; the
    # single robot off the axis makes R asymmetric, so not under the literal I3. The pivot
    # positions sit on C((0, 2), rho), rho = 2/sqrt(3), at x = +-1/2 above f:
    # y = 2 + sqrt(4/3 - 1/4) = 2 + sqrt(13/12).
    from kverify.numbers import Q, sign, sqrt
    from kverify.proofs import crosscheck_pivots as cp

    R, F = (pt(1, 0),), (pt(0, 0), pt(0, 2))
    assert cp.recount_unsafe(R, F, 3, "J3") and not cp.recount_unsafe(R, F, 3, "I3")
    assert not cp.recount_unsafe(R, F, 2, "J3")                    # k even: never unsafe
    plus, minus = cp.recount_pivots(F, 3)                          # type: ignore[misc]
    assert sign(plus.x - Q(1, 2)) == 0 and sign(minus.x + Q(1, 2)) == 0
    assert sign(plus.y - 2 - sqrt(Q(13, 12))) == 0 and plus.y == minus.y
    # fat.pivot-intersection=lower: the points below f, y = 2 - sqrt(13/12)
    lplus, lminus = cp.recount_pivots(F, 3, "lower")             # type: ignore[misc]
    assert (lplus.x, lminus.x) == (plus.x, minus.x) and sign(lplus.y - 2 + sqrt(Q(13, 12))) == 0
    seen, rec = recorder()
    cp.pivot_checks((Configuration(R, F, 1), 3), rec)
    assert all(ok for rows in seen.values() for ok, _, _ in rows)
    assert [pos for _, pos, _ in seen["readings differ"]] == [True]
    assert [pos for _, pos, _ in seen["gap"]] == [True]
    # the mirror and a translation, under each reading of fat.pivot-intersection
    assert len(seen["frames"]) == 4 and len(seen["pivot positions (algorithm)"]) == 2
    assert len(seen["on C(f, rho), x = x(f) +- 1/2, above f"]) == 1
    assert len(seen["on C(f, rho), x = x(f) +- 1/2, below f"]) == 1


def test_circleformation_notation_of_one_filled_circle(recorder) -> None:
    # F = {(0, 0), (0, 8)}, k = 2: the upper fixed point's circle holds both vertices of its
    # polygon, the lower one is empty; the free robot stands at y(f_l) - (rho + 1) (C2 holds
    # with equality). Under fat.A_i=rank A_i of the lower point holds the robots of both
    # circles (the upper ranks higher); B_i is the free robot; a_j is found by brute force.
    from kverify.algorithms.fat.circle_formation import A_set, B_set, polygon
    from kverify.algorithms.fat.view import FatView
    from kverify.numbers import Q
    from kverify.proofs import crosscheck_pivots as cp

    F = (pt(0, 0), pt(0, 8))
    top = polygon(FatView.of((), 0, F, 2), 1)
    R = tuple(top) + (pt(Q(1, 2), -2),)                # rho = 1 for k = 2: y = 0 - 2
    v = FatView.of(R, 0, F, 2)
    assert A_set(v, 0) == frozenset({0, 1}) and B_set(v, 0, range(3)) == frozenset({2})
    seen, rec = recorder()
    cp.notation_checks((Configuration(R, F, 1), 2), rec)
    assert all(ok for rows in seen.values() for ok, _, _ in rows)
    assert [pos for _, pos, _ in seen["C2"]] == [True, True]      # equality, both readings
    assert seen["a_j (grid-1/4)"] and seen["a_j (grid-1)"]
    assert [pos for _, pos, _ in seen["gap"]] == [True]


def test_a_circle_filled_from_its_lowest_vertex_is_not_perfect(recorder) -> None:
    # k = 3, F = {(0, 0)}: P_0 has its top vertex straight above f. One robot on the top
    # vertex: perfect; one robot on a lower vertex with the top vertex empty: imperfect; a
    # robot on the circle off the vertices: imperfect.
    from kverify.algorithms.fat.circle_formation import is_perfect, polygon
    from kverify.algorithms.fat.view import FatView
    from kverify.numbers import Q
    from kverify.proofs import crosscheck_pivots as cp

    F = (pt(0, 0),)
    v0 = FatView.of((), 0, F, 3)
    P, rho = polygon(v0, 0), v0.rho
    from kverify.geometry import Point

    top = Point(Q(0), rho)                                   # odd k: a vertex straight above f
    assert top in P
    low = [p for p in P if p != top][0]
    off = Point(rho * Q(3, 5), rho * Q(4, 5))
    for R, want in (((top,), True), ((low,), False), ((off,), False)):
        assert cp.recount_perfect(R, F[0], P, rho, Q(0)) is want
        assert is_perfect(FatView.of(R, 0, F, 3), 0) is want
    seen, rec = recorder()
    cp.perfect_checks((Configuration((low,), F, 1), 3), rec)
    assert all(ok for rows in seen.values() for ok, _, _ in rows)
    assert any(pos for _, pos, _ in seen["perfect (top-vertex)"])


def test_downward_chain_of_a_column_and_the_pivot_case(recorder) -> None:
    # three robots in a column of step 2 on the y-axis x = 2: R_0 at the top. Under
    # fat.intersects=closed the disks touch the strips below, so M_0 = {1, 2} (R_1 meets R_0's
    # strip, R_2 meets R_1's: the constructor case); the minimum-rank robot R_2 moves down.
    # With R_1 the pivot (in M_0), N_0 decides: R_0's sideways strips touch R_1 (closed), whose
    # own strips touch R_2, so the farthest member R_2 moves to q_2: on the axis, both sides
    # are offered (the gap).
    from kverify.algorithms.fat.downward_movement import chain, downward_movement
    from kverify.algorithms.fat.view import FatView
    from kverify.numbers import Q
    from kverify.proofs import crosscheck_pivots as cp
    from kverify.readings import Readings

    R = (pt(2, 4), pt(2, 2), pt(2, 0))
    rd = Readings((("fat.intersects", "closed"),))
    v = FatView.of(R, 0, (pt(2, 30),), 1, rd)
    assert chain(v, 0, "p") == frozenset({1, 2})
    assert [(m.robot, m.dests) for m in downward_movement(v, 0)] == [(2, (pt(2, -2),))]
    moves = downward_movement(v.with_(pivot=1), 0)
    assert [(m.robot, len(m.dests)) for m in moves] == [(2, 2)]
    seen, rec = recorder()
    cp.downward_checks(R, rec, axis=Q(2))
    assert all(ok for rows in seen.values() for ok, _, _ in rows)
    assert [pos for _, pos, _ in seen["gap"]] == [True, True, True]    # three robots on the axis


def test_pivot_selection_on_the_grid_agrees_and_finds_the_u4_gap(recorder) -> None:
    # two robots mirrored about the y-axis x = 2, none on it: equal distances to the two pivot
    # positions and R symmetric with R_y empty: C(t) is in U4, where case 2 defines no move
    from kverify.proofs import crosscheck_pivots as cp

    seen, rec = recorder()
    cp.pivotsel_checks(((pt(0, 0), pt(4, 0)), 3), rec)
    assert all(ok for rows in seen.values() for ok, _, _ in rows)
    assert [pos for _, pos, _ in seen["gap"]] == [True]
    # one robot off the axis: case 1, no gap
    seen, rec = recorder()
    cp.pivotsel_checks(((pt(4, 0),), 1), rec)
    assert all(ok for rows in seen.values() for ok, _, _ in rows) and "gap" not in seen


def test_fat_model_symmetry_ranks_and_overlapping_disks(recorder) -> None:
    # F = {(0, 0), (2, 0)}: the y-axis x = 1. Robots (0, 1), (2, 1) are mirror images (equal
    # rank, C(t) symmetric); 1 apart on a grid of step 1 the unit disks would overlap.
    from kverify.proofs import crosscheck_pivots as cp

    for R, overlap in (((pt(0, 3), pt(2, 3)), False), ((pt(0, 3), pt(1, 3)), True)):
        seen, rec = recorder()
        cp.model_checks((Configuration(R, (pt(0, 0), pt(2, 0)), 1), 1), rec)
        assert all(ok for rows in seen.values() for ok, _, _ in rows)
        assert [pos for _, pos, _ in seen["overlap reported"]] == [overlap]
        assert ("gap" in seen) is overlap
    assert [pos for _, pos, _ in seen["equal rank iff mirror images"]] == [False]
