"""The cross-check of Subprocedure 3.1 (kverify.proofs.crosscheck_move): recounts of the
branches whose destination the text fixes. Bounded by counts (the whole scan is 1,486 items)."""

from __future__ import annotations

from kverify.geometry import Point, pt
from kverify.numbers import Q, sign, sqrt
from kverify.proofs import crosscheck_move as cm


def test_the_recount_of_the_first_crossing_solves_the_quadratic() -> None:
    # segment (0, 0) -> (3, 0), C((2, 0), 1): crossings at t = 1/3 and 1; the nearest is (1, 0).
    # C((1, 1), 1) is tangent to the segment at (1, 0) (a double root, counted as a cut)
    assert cm.recount_cut(pt(3, 0), Q(1), (pt(2, 0),)) == pt(1, 0)
    assert cm.recount_cut(pt(3, 0), Q(1), (pt(1, 1),)) == pt(1, 0)
    assert cm.recount_cut(pt(3, 0), Q(1), (pt(0, 3),)) is None
    # rho = 3/2 around (2, 2) on the diagonal to (3, 3): the first crossing is
    # (2 - 3/(2 sqrt 2)) (1, 1)
    p = cm.recount_cut(pt(3, 3), Q(3, 2), (pt(2, 2),))
    assert p is not None and sign(p.x - p.y) == 0
    assert sign((p.x - 2) ** 2 + (p.y - 2) ** 2 - Q(9, 4)) == 0 and sign(p.x - 2) < 0
    assert sign(p.x - (2 - Q(3, 2) / sqrt(Q(2)))) == 0


def test_each_branch_agrees_with_its_recount_on_the_whole_family(recorder) -> None:
    seen, rec = recorder("def-3.4.4-move")
    items = list(cm.move_items())
    assert len(items) == 1486
    for it in items:
        cm.move_checks(it, rec)
    assert all(ok for rows in seen.values() for ok, _, _ in rows)
    counts = {k: len(v) for k, v in seen.items()}
    assert counts == {"line 25: p(t) on the segment r_i f_j": 829,
                      "line 43: the nearest crossing of a saturated circle": 470,
                      "line 5: q on l_ji beyond r_i": 123, "on C(f_j, rho): stay": 64}


def test_a_move_that_ignores_the_saturated_circle_is_caught(recorder) -> None:
    # the plant of kverify.proofs.vacuity (def-3.4.4-move-no-cut) on one item: the straight move
    # to p(t) through C((2, 0), 1) disagrees with the recount of line 43
    import kverify.algorithms.movetodest as md

    real = md.first_saturated_cut
    seen, rec = recorder("def-3.4.4-move")
    try:
        md.first_saturated_cut = lambda t: None  # type: ignore[assignment]
        cm.move_checks((pt(3, 0), Q(1), (Point(Q(2), Q(0)),)), rec)
    finally:
        md.first_saturated_cut = real
    assert [ok for ok, _, _ in seen["line 43: the nearest crossing of a saturated circle"]] == \
        [False]


def test_the_registry_evidence_is_partial_and_exercised() -> None:
    from kverify.proofs.crosscheck_defs import evidence_defs

    ev = evidence_defs("def-3.4.4-move", time_limit=1e9)
    assert ev["outcome"] == "pass" and ev["partial"] is True
    assert ev["exercised"] == 1486 and "exhaustive" in ev
