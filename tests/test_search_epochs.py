"""The epoch counts of Section 3.5's observations (kverify.search.properties.epoch_check), under
rigid motion; bounded by event counts."""

from __future__ import annotations

from kverify.fileformat import from_dict
from kverify.geometry import pt
from kverify.numbers import Q
from kverify.proofs.vacuity import EPOCH_PLANT_CONFIG
from kverify.search.properties import PROPERTIES, _crossed, epoch_check


def test_counted_from_the_moving_look_every_candidate_takes_one_epoch() -> None:
    v = epoch_check("look")(from_dict(EPOCH_PLANT_CONFIG))
    assert v.holds and v.applies
    assert len(v.data["spans"]) == 6            # 3 seeds x 2 targets, each saturated once
    assert all(1 <= s <= 3 for s in v.data["spans"])           # k(2m-1) = 3
    assert v.data["journeys"] and all(c == 0 and e <= 1 for c, e in v.data["journeys"])


def test_counted_from_the_candidacy_a_stale_null_cycle_costs_an_epoch() -> None:
    # seed 0: robot 1 Looks (stay) just before robot 0 lands, becomes the candidate, finishes
    # its null cycle in the next epoch and lands at the end of the one after: 2 epochs
    v = epoch_check("candidate")(from_dict(EPOCH_PLANT_CONFIG))
    assert not v.holds
    assert v.data["seed"] == 0 and v.data["journeys"][-1] == (0, 2)


def test_m_equal_one_is_not_exercised() -> None:
    # rho is undefined for m = 1 (rho.m1): kverify's fallback changes with the frame
    v = epoch_check()(from_dict({"k": 1, "fixed": [["0", "1"]], "robots": [["0", "1"]]}))
    assert v.holds and not v.applies


def test_n_not_km_is_not_exercised() -> None:
    c = from_dict({"k": 1, "fixed": [["0", "0"], ["3", "1"]], "robots": [["6", "7"]]})
    assert not epoch_check()(c).applies


def test_crossed_counts_the_circles_the_straight_path_meets() -> None:
    start, f = pt(0, 0), pt(10, 0)
    others = [pt(5, 1), pt(5, 3), pt(12, 0), pt(-2, 0)]
    assert _crossed(start, f, others, Q(1)) == 1        # (5, 1) at distance 1: touching counts
    assert _crossed(start, f, others, Q(4)) == 3        # radius 2: also (12, 0), (-2, 0)


def test_the_observation_has_a_property_per_reading() -> None:
    props = PROPERTIES["obs-3.5-epochs"]
    assert sorted(p.name for p in props) == ["rigid-epochs[epochs.start=candidate]",
                                             "rigid-epochs[epochs.start=look]"]
    assert all(not p.partial and p.cap == 60 for p in props)
