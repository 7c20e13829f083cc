"""The epoch counts of Section 3.5's observations (kverify.search.properties.epoch_check), under
rigid motion; bounded by event counts."""

from __future__ import annotations

from kverify.fileformat import from_dict
from kverify.proofs.vacuity import EPOCH_PLANT_CONFIG
from kverify.search.properties import PROPERTIES, epoch_check


def test_rigid_runs_of_a_solvable_configuration_count_their_targets_epochs() -> None:
    v = epoch_check()(from_dict(EPOCH_PLANT_CONFIG))
    assert v.holds and v.applies
    spans = v.data["spans"]
    assert len(spans) == 6                      # 3 seeds x 2 targets, each saturated once
    assert all(1 <= s <= 3 for s in spans)      # k(2m-1) = 3


def test_m_equal_one_is_not_exercised() -> None:
    # rho is undefined for m = 1 (rho.m1): kverify's fallback changes with the frame
    v = epoch_check()(from_dict({"k": 1, "fixed": [["0", "1"]], "robots": [["0", "1"]]}))
    assert v.holds and not v.applies


def test_n_not_km_is_not_exercised() -> None:
    c = from_dict({"k": 1, "fixed": [["0", "0"], ["3", "1"]], "robots": [["6", "7"]]})
    assert not epoch_check()(c).applies


def test_the_observation_has_its_property_and_it_is_partial() -> None:
    (p,) = PROPERTIES["obs-3.5-epochs"]
    assert p.partial and p.cap == 20
