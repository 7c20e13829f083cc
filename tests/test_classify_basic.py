"""Basic tests of the classifier: JSON contract, doctests of the model and classify modules."""

from __future__ import annotations

import doctest
import json

import pytest

import kverify.classify.core as core
import kverify.classify.explain as explain_mod
import kverify.classify.final_witness as final_mod
import kverify.classify.findings as findings_mod
import kverify.classify.obstruction as obstruction_mod
import kverify.models.fat as fat_mod
import kverify.models.no_axis as no_axis_mod
import kverify.models.one_axis as one_axis_mod
import kverify.models.opaque as opaque_mod
import kverify.models.keys as registry_mod
from kverify.classify import classify, classify_all
from kverify.configuration import Configuration
from kverify.errors import InputError
from kverify.geometry import pt
from kverify.models import MODEL_KEYS


@pytest.mark.parametrize("mod", [core, obstruction_mod, fat_mod, no_axis_mod, one_axis_mod,
                                 opaque_mod, registry_mod, explain_mod, final_mod, findings_mod])
def test_doctests(mod) -> None:
    assert doctest.testmod(mod).failed == 0


def _c(robots, fixed, k):
    return Configuration(robots=tuple(pt(*r) for r in robots),
                         fixed=tuple(pt(*f) for f in fixed), k=k)


def test_contract_has_all_eight_models_and_is_json() -> None:
    c = _c([(-1, 1), (1, 1), (5, 7), (-3, 2)], [(0, 3), (4, 0)], 2)
    out = classify_all(c)
    assert set(out["models"]) == set(MODEL_KEYS) and len(MODEL_KEYS) == 8
    assert {"n", "m", "k", "sets", "models"} <= set(out)
    assert set(out["sets"]) == {"U1", "U2", "U4"}
    for rep in out["models"].values():
        assert rep["verdict"] in ("solvable", "unsolvable", "open")
        assert {"class", "verdict", "theorems", "witness", "obstruction", "agree"} <= set(rep)
        assert isinstance(rep["obstruction"]["found"], bool)
    json.dumps(out)


def test_unknown_model_is_input_error() -> None:
    c = _c([(1, 1)], [(0, 0)], 1)
    with pytest.raises(InputError):
        classify(c, "two-axis")


def test_i5_odd_k_all_models() -> None:
    # F = {(0,2), (0,-2)} on the axis, two mirror robots: I5, k = 1
    c = _c([(-1, 1), (1, 1)], [(0, 2), (0, -2)], 1)
    out = classify_all(c)["models"]
    assert out["one-axis"]["verdict"] == "unsolvable" and out["one-axis"]["agree"] is True
    assert out["no-axis"]["verdict"] == "unsolvable" and out["no-axis"]["theorems"] == ["4.3.1"]
    assert out["opaque-complete"]["theorems"] == ["5.3.1"]
    assert out["opaque-zero"]["agree"] is None
    assert out["fat-no-axis"]["verdict"] == "open"


def test_asymmetric_is_solvable_everywhere_with_no_obstruction() -> None:
    c = _c([(1, 0), (7, 3), (2, 9)], [(0, 0), (10, 1), (3, 17)], 1)
    out = classify_all(c)["models"]
    for key in ("one-axis", "no-axis", "opaque-complete", "opaque-zero-lights"):
        assert out[key]["verdict"] == "solvable", key
        assert out[key]["obstruction"]["found"] is False
        assert out[key]["agree"] is True


def test_two_fixed_points_odd_k_asymmetric_robots_is_u2() -> None:
    # m = 2: the line through both fixed points is in L' with 2 (even) fixed points on it,
    # and C is asymmetric about it: U2, so opaque-zero-lights is open (Section 5.4.1)
    c = _c([(1, 0), (7, 3)], [(0, 0), (10, 1)], 1)
    out = classify_all(c)
    assert out["sets"]["U2"] is True and out["sets"]["U1"] is False
    assert out["models"]["opaque-zero-lights"]["verdict"] == "open"
    assert out["models"]["opaque-zero-lights"]["agree"] is None


def test_u2_config_is_solvable_in_opaque_complete() -> None:
    # Section 5.3 uses U1 only (M_21's mention of U2 is ignored, docs/interpretations.md 5.3.3.2)
    c = _c([(1, 0), (7, 3)], [(0, 0), (10, 1)], 1)
    rep = classify_all(c, ["opaque-complete"])["models"]["opaque-complete"]
    assert rep["verdict"] == "solvable" and rep["theorems"] == ["5.3.14"]


def test_single_fixed_point_is_fmult() -> None:
    # m = 1: infinitely many lines of symmetry of F (FMULT); robots mirror images in a line
    # through f, k = 2: Theorem 4.3.1 needs k odd, so solvable
    c = _c([(1, 1), (-1, 1)], [(0, 0)], 2)
    out = classify_all(c)
    assert out["models"]["no-axis"]["class"] == "FMULT"
    assert out["models"]["no-axis"]["verdict"] == "solvable"
    assert out["sets"]["U2"] is False      # each line through f holds one (odd) fixed point


def test_unsafe_readings_and_pivot_positions() -> None:
    from kverify.geometry import Point, norm2
    from kverify.geometry.radii import rho_fat
    from kverify.numbers import Q, parse_number, sign

    # J3 (fixed points on the axis), k = 3 odd, a robot on the y-axis: I3, unsafe both ways
    c = _c([(0, 20), (-6, 0), (6, 0)], [(0, 10), (0, -10)], 1)
    c = Configuration(robots=c.robots + (pt(-6, 5), pt(6, 5), pt(0, -20)), fixed=c.fixed, k=3)
    w = classify_all(c, ["fat-one-axis"])["models"]["fat-one-axis"]["witness"]
    assert w["unsafe"] == {"literal_I3": True, "J3_reading": True}
    piv = w["pivot_positions"]
    assert [p["name"] for p in piv] == ["rho_1", "rho_2"] and piv[0]["fixed"] == "f0"
    rho = rho_fat(3)
    f = pt(0, 10)
    for p in piv:
        q = Point(parse_number(p["point"][0]), parse_number(p["point"][1]))
        assert sign(norm2(q - f) - rho * rho) == 0           # on C(f, eta) with eta = rho
        assert sign(abs(q.x - f.x) - Q(1, 2)) == 0 and sign(q.y - f.y) > 0
    # symmetric robots, none on the axis: U4, literal "unsafe" false but the J3 reading true
    d = _c([(-6, 0), (6, 0), (-6, 5), (6, 5), (-6, -5), (6, -5)], [(0, 10), (0, -10)], 3)
    rep = classify_all(d, ["fat-one-axis"])["models"]["fat-one-axis"]
    assert rep["witness"]["unsafe"] == {"literal_I3": False, "J3_reading": True}
    assert rep["verdict"] == "unsolvable" and rep["theorems"] == ["6.3.1"]


def test_fat_failed_precondition_is_open_with_witness() -> None:
    c = _c([(0, 5), (1, 5)], [(0, 0), (0, 3)], 1)      # disks overlap, fixed points close
    rep = classify_all(c, ["fat-one-axis"])["models"]["fat-one-axis"]
    assert rep["verdict"] == "open" and rep["agree"] is None
    assert any("overlap" in s for s in rep["witness"]["failed_preconditions"])
    assert any("closer than 2(rho + 1)" in s for s in rep["witness"]["failed_preconditions"])


def test_lights_break_u1_only_in_the_lights_model() -> None:
    base = _c([(-1, 1), (1, 1)], [(0, 2), (0, -2)], 1)
    same = Configuration(robots=base.robots, fixed=base.fixed, k=1, lights=("Blue", "Blue"))
    diff = Configuration(robots=base.robots, fixed=base.fixed, k=1, lights=("Blue", "Red"))
    r_same = classify_all(same)["models"]
    assert r_same["opaque-zero-lights"]["verdict"] == "unsolvable"
    assert r_same["opaque-zero-lights"]["agree"] is True
    r_diff = classify_all(diff)["models"]
    lz = r_diff["opaque-zero-lights"]
    assert lz["verdict"] == "open" and lz["obstruction"]["found"] is False
    assert lz["obstruction"]["group"]["order"] == 1          # colours break the mirror
    # robots without lights do not see colours: no-axis is unchanged
    assert r_diff["no-axis"]["verdict"] == "unsolvable" and r_diff["no-axis"]["agree"] is True


def test_classify_all_runs_in_a_process_pool() -> None:
    import pickle
    from concurrent.futures import ProcessPoolExecutor

    cs = [_c([(-1, 1), (1, 1)], [(0, 2), (0, -2)], 1), _c([(1, 0), (7, 3)], [(0, 0), (10, 1)], 1)]
    assert all(pickle.loads(pickle.dumps(c)) == c for c in cs)
    with ProcessPoolExecutor(max_workers=2) as pool:
        remote = list(pool.map(classify_all, cs))
    assert remote == [classify_all(c) for c in cs]
