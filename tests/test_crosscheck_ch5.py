"""The convex-hull reading of Definition 5.2.1 (kverify.proofs.crosscheck_ch5)."""

from __future__ import annotations

from kverify.geometry import pt
from kverify.proofs import crosscheck as cc
from kverify.proofs.crosscheck_ch5 import hull_corners, independent_boundary


def test_hull_corners_skip_collinear_points() -> None:
    R = [pt(0, 0), pt(2, 0), pt(4, 0), pt(4, 4), pt(0, 4), pt(1, 1)]
    assert set(hull_corners(R)) == {pt(0, 0), pt(4, 0), pt(4, 4), pt(0, 4)}
    assert independent_boundary(R, 1) == (True, False)      # on an edge, angle pi
    assert independent_boundary(R, 5) == (False, False)     # inside
    assert independent_boundary(R, 3) == (True, True)


def test_a_segment_has_two_vertices_and_a_point_is_one() -> None:
    R = [pt(0, 0), pt(1, 1), pt(3, 3)]
    assert [independent_boundary(R, i) for i in range(3)] == [(True, True), (True, False),
                                                             (True, True)]
    assert independent_boundary([pt(2, 5)], 0) == (True, True)


def test_scan_prefix_agrees_with_opaque_notions() -> None:
    sc = cc.scan("hull", 0, 1e9, max_items=600)
    st = sc["stats"]["def-5.2.1"]
    assert st["checked"] > 1000 and st["bad"] == 0 and st["positive"] > 50


def test_opaque_final_needs_mutual_visibility_no_axis_final_does_not() -> None:
    from kverify.models.spec import model_spec
    from kverify.numbers import Q

    F = (pt(0, 0), pt(1, 0), pt(2, 0))
    R = (pt(Q(1, 3), 0), pt(Q(4, 3), 0), pt(Q(7, 3), 0))      # one line: the middle robot hides
    rho = Q(1, 3)
    assert model_spec("no-axis").explain_goal("final", F, R, 1, rho)[0]
    assert not model_spec("opaque-complete").explain_goal("final", F, R, 1, rho)[0]
    assert cc._strictly_between(R[1], R[0], R[2]) and not cc._strictly_between(R[0], R[1], R[2])
    sc = cc.scan("final", 0, 1e9, max_items=10)
    for claim in ("def-4.2.5-final", "def-5.2.2-final"):
        assert sc["stats"][claim]["bad"] == 0 and sc["stats"][claim]["positive"] > 0
