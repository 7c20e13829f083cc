"""Cross-checks of Definitions 4.2.1, 4.2.4, 5.2.1, 5.3.2 and 6.4.1: kverify.proofs.crosscheck_defs.

Work is bounded by counts (the first configurations of the scan), never by time."""

from __future__ import annotations

from kverify.configuration import Configuration
from kverify.geometry import pt
from kverify.proofs import crosscheck_defs as c4


def test_a_prefix_of_the_scan_agrees_and_is_never_exhaustive() -> None:
    for claim in ("def-4.2.1-view", "def-4.2.4-agreements", "def-5.3.2", "def-5.2.1-notation",
                  "def-6.4.1", "def-3.5-progress", "def-4.4.6", "def-5.2-model"):
        ev = c4.evidence_defs(claim, time_limit=1e9, max_items=120)
        assert ev["outcome"] == "incomplete" and "exhaustive" not in ev, claim
        assert ev["applicable"] > 120 and "0 disagree" in ev["detail"]
        assert all(s["bad"] == 0 for s in ev["readings_checked"].values())


def test_views_of_a_symmetric_configuration(recorder) -> None:
    # a square of fixed points with robots at two of its corners' mirror images: the two
    # robots are images of each other (equal views), a robot and a fixed point never are
    c = Configuration((pt(1, 2), pt(-1, 2)), (pt(2, 0), pt(0, 2), pt(-2, 0), pt(0, -2)), 1)
    seen, rec = recorder()
    c4.view_checks(c, rec)
    assert {"sweep", "symmetry", "frames"} <= set(seen)
    assert all(ok for rows in seen.values() for ok, _, _ in rows)
    assert any(pos for ok, pos, _ in seen["symmetry"])          # some equal views
    assert len(seen["frames"]) == len(c4.SIMILARITIES)


def test_frefl_with_every_fixed_point_on_the_line_is_a_gap(recorder) -> None:
    c = Configuration((pt(0, 0),), (pt(0, 1), pt(1, 1), pt(3, 1)), 1)
    seen, rec = recorder()
    c4.agreement_checks(c, rec)
    assert [pos for _, pos, _ in seen["gap"]] == [True]
    assert all(ok for ok, _, _ in seen["frames"])


def test_fchir_wedges_follow_a_reflection(recorder) -> None:
    # a parallelogram that is neither a rectangle nor a rhombus: rotation of order 2, no line
    c = Configuration((pt(0, 3),), (pt(0, 0), pt(2, 0), pt(3, 1), pt(1, 1)), 1)
    from kverify.symmetry.notions import NoAxisClass, f_partition

    assert f_partition(c) == NoAxisClass.FCHIR
    seen, rec = recorder()
    c4.agreement_checks(c, rec)
    assert len(seen["frames"]) == len(c4.SIMILARITIES)
    assert all(ok for ok, _, _ in seen["frames"])


def test_the_planted_broken_implementations_are_caught() -> None:
    from kverify.proofs.vacuity import PLANTED

    plants = [p for p in PLANTED["implementation-cross-check"]
              if p.target in ("def-4.2.1-view", "def-4.2.4-agreements", "def-5.3.2",
                              "def-5.2.1-notation", "def-6.4.1", "def-3.5-progress",
                              "def-4.4.6", "def-5.2-model")]
    assert len(plants) == 8
    for p in plants:
        caught, why = p.run()
        assert caught, why


def test_master_rays_of_a_square_are_its_four_rays_under_both_readings(recorder) -> None:
    # four fixed points of a square: one orbit, so both readings give the four rays
    c = Configuration((pt(1, 3),), (pt(2, 0), pt(0, 2), pt(-2, 0), pt(0, -2)), 1)
    seen, rec = recorder()
    c4.master_checks(c, rec)
    assert [pos for _, pos, _ in seen["orbit (minimum)"]] == [True]
    assert [pos for _, pos, _ in seen["orbit (highest)"]] == [True]
    assert len(seen["ray (minimum)"]) == 4
    assert all(ok for rows in seen.values() for ok, _, _ in rows)


def test_notation_of_two_fixed_points_on_one_ray(recorder) -> None:
    # F_c = (1, 0): (2, 0) and (3, 0) lie on one ray from F_c (farthest first); p > 1 for a far robot
    c = Configuration((pt(0, 5),), (pt(-2, 0), pt(2, 0), pt(3, 0)), 1)
    seen, rec = recorder()
    c4.notation_checks(c, rec)
    assert [pos for _, pos, _ in seen["rays"]] == [True]
    assert all(ok for rows in seen.values() for ok, _, _ in rows)
    assert [pos for _, pos, _ in seen["big circle p"]] == [True]


def test_a_disk_touching_the_strip_meets_it_only_when_closed(recorder) -> None:
    # the path (0, 0) -> (0, 2): a unit disk centred at (2, 1) touches the width-2 strip
    seen, rec = recorder()
    c4.strip_checks((pt(0, 0), pt(0, 2), pt(2, 1)), rec)
    assert all(ok for rows in seen.values() for ok, _, _ in rows)
    assert [pos for _, pos, _ in seen["destination, closed"]] == [True]
    from kverify.algorithms.fat.free_path import strip_robots
    from kverify.readings import Readings

    def meets(meet: str) -> bool:
        rd = Readings.parse(["fat.strip=destination", f"fat.intersects={meet}"])
        return strip_robots((pt(0, 0), pt(2, 1)), pt(0, 0), pt(0, 2), rd, (0,)) == (1,)
    assert meets("closed") and not meets("interior")
