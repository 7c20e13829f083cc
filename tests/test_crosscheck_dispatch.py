"""Algorithm 6.1's dispatch (Section 6.4.4) against the recount from the prose
(kverify.proofs.crosscheck_dispatch); bounded by counts."""

from __future__ import annotations

from kverify.geometry import Point, pt
from kverify.numbers import Q
from kverify.proofs import crosscheck_defs as cd
from kverify.proofs import crosscheck_dispatch as cx
from kverify.proofs.crosscheck_pivots import recount_pivots

DEFAULTS = {"fat.unsafe": "J3", "fat.pool": "all", "fat.target-order": "rank",
            "fat.pivot-intersection": "upper"}


def test_case_1_turns_towards_the_topmost_asymmetric_fixed_point() -> None:
    # F_c = (1, 2): the y-axis is x = 1; (2, 4) is the topmost asymmetric point, on local +x
    F = (pt(0, 0), pt(2, 4), pt(1, 2))
    R = (pt(5, 5),)
    want = cx.recount_dispatch(R, F, 1, DEFAULTS)
    assert want["cls"] == "J1" and want["xdir"] == 1
    assert want["calls"] == [(1, (0,), False)]          # the topmost unsaturated point
    mirrored = tuple(Point(-p.x, p.y) for p in F)
    assert cx.recount_dispatch(tuple(Point(-p.x, p.y) for p in R), mirrored, 1,
                               DEFAULTS)["xdir"] == -1


def test_case_2_serves_each_half_plane_and_the_pool_reading() -> None:
    F = (pt(0, 0), pt(4, 0), pt(0, 3), pt(4, 3))       # J2 about x = 2
    R = (pt(1, 3), pt(3, 7), pt(5, 8), pt(9, 9))        # (1, 3) is on C((0, 3), 1)
    want = cx.recount_dispatch(R, F, 1, DEFAULTS)
    assert want["cls"] == "J2"
    # left: (0, 3) is saturated, so (0, 0); right: (4, 3)
    assert want["calls"] == sorted([(0, (0, 1, 2, 3), False), (3, (0, 1, 2, 3), False)])
    own = cx.recount_dispatch(R, F, 1, {**DEFAULTS, "fat.pool": "own-half"})
    assert own["calls"] == sorted([(0, (0,), False), (3, (1, 2, 3), False)])


def test_unsafe_without_and_with_a_pivot_robot() -> None:
    F = (pt(0, 0), pt(0, 3))                            # J3, both on the axis x = 0
    R = (pt(2, 0), pt(5, 5))
    assert cx.recount_dispatch(R, F, 1, DEFAULTS)["calls"] is None      # PivotSelection
    pos = recount_pivots(F, 1)
    placed = (pos[1], pt(5, 5))                         # a robot on the local -x position
    want = cx.recount_dispatch(placed, F, 1, DEFAULTS)
    assert want["case"] == "3(b) pivot placed" and want["xdir"] == -1
    # under fat.unsafe=I3 (R not symmetric) no case applies: a gap, never a disagreement
    i3 = cx.recount_dispatch(R, F, 1, {**DEFAULTS, "fat.unsafe": "I3"})
    assert i3["calls"] == "undefined" and i3["gap"]


def test_the_implementation_agrees_on_a_prefix_and_counts_the_gaps(recorder) -> None:
    seen, rec = recorder()
    n = 0
    for item in cx.dispatch_items():
        cx.dispatch_checks(item, rec)
        n += 1
        if n == 300:
            break
    assert all(ok for r in seen for ok, _, _ in seen[r])
    assert any(pos for _, pos, _ in seen["frames"])
    assert seen["gap"]                                   # J3, k odd, not unsafe under I3


def test_both_pivots_occupied_is_counted_and_frame_dependent(recorder) -> None:
    F = (pt(0, 0), pt(0, 3))
    pos = recount_pivots(F, 1)
    seen, rec = recorder()
    cx.dispatch_checks(((pos[0], pos[1], pt(4, -1)), F, 1), rec)
    both = seen["both pivots occupied: kverify's choice frame-dependent"]
    assert any(pos for _, pos, _ in both)               # the mirror changes kverify's pivot
    assert all(ok for r, v in seen.items() for ok, _, _ in v)


def test_a_prefix_of_the_scan_is_never_exhaustive() -> None:
    ev = cd.evidence_defs("def-6.4.4-algo", time_limit=1e9, max_items=40)
    assert ev["outcome"] == "incomplete" and "exhaustive" not in ev
    assert all(s["bad"] == 0 for s in ev["readings_checked"].values())


def test_the_planted_broken_dispatches_are_caught() -> None:
    from kverify.proofs.vacuity import PLANTED

    plants = [p for p in PLANTED["implementation-cross-check"] if p.target == "def-6.4.4-algo"]
    assert len(plants) == 2
    for p in plants:
        caught, why = p.run()
        assert caught, why


def test_the_rho_table_is_one_over_sin_squared() -> None:
    from kverify.geometry.radii import rho_fat
    from kverify.numbers import sign

    for k, r2 in cx.RHO2.items():
        rho = rho_fat(k)
        assert sign(rho * rho - r2) == 0, k
    assert cx.RHO2[1] == Q(1)
