"""Tests of kverify.strategies: exactness, symmetry by construction, regimes, shrinking."""

from __future__ import annotations

from decimal import Decimal, getcontext

import pytest
from hypothesis import HealthCheck, find, given, settings
from hypothesis import strategies as st

from kverify import strategies as S
from kverify.configuration import Configuration
from kverify.geometry import norm2
from kverify.numbers import Q, is_rational, sign, to_rational

LOAD_OK = [HealthCheck.too_slow]   # the shared 2-core machine is often heavily loaded
FAST = settings(max_examples=25, deadline=None, suppress_health_check=LOAD_OK)


def _dec(x) -> Decimal:
    r = to_rational(x)
    return Decimal(int(r.numerator)) / Decimal(int(r.denominator))


@FAST
@given(S.rationals())
def test_rationals_are_exact_mpq(x):
    assert is_rational(x)
    assert x.denominator <= 6 and abs(x.numerator) <= 20


@FAST
@given(S.exact_zeros())
def test_exact_zeros_have_sign_zero(z):
    assert sign(z) == 0


@FAST
@given(S.rationals(bound=10, max_den=4), S.rationals(bound=10, max_den=4).filter(bool),
       st.sampled_from([2, 3, 5, 6, 7]))
def test_quadratic_sign_matches_decimal(a, b, d):
    """Independent check: 60-digit Decimal evaluation of a + b sqrt(d) (never zero)."""
    from kverify.numbers import sqrt

    getcontext().prec = 60
    approx = _dec(a) + _dec(b) * Decimal(d).sqrt()
    assert sign(a + b * sqrt(Q(d))) == (1 if approx > 0 else -1)


@FAST
@given(S.algebraic_numbers())
def test_algebraic_numbers_are_decided(x):
    assert sign(x) in (-1, 0, 1)
    assert sign(x - x) == 0


@FAST
@given(S.rational_isometries(), S.points(), S.points())
def test_rational_isometries_preserve_distances(g, p, q):
    assert sign(norm2(g.apply(p) - g.apply(q)) - norm2(p - q)) == 0
    assert g.apply(p).is_rational()


def test_square_and_hexagonal_groups_are_closed():
    for group in (S.square_symmetries(), S.hexagonal_rotations(), S.symmetry_group("dih3")):
        for a in group:
            for b in group:
                assert any((a @ b) == c for c in group)


@pytest.mark.parametrize("name,order", [("none", 1), ("mirror", 2), ("rot2", 2), ("rot3", 3),
                                        ("rot4", 4), ("rot6", 6), ("dih2", 4), ("dih3", 6),
                                        ("dih4", 8), ("dih6", 12)])
def test_group_orders(name, order):
    g = S.symmetry_group(name)
    assert len(g) == order
    assert sum(1 for x in g if x.is_reflection()) == (order // 2 if name[0] in "md" else 0)


def test_unknown_group_names_the_argument():
    with pytest.raises(ValueError, match="symmetry='rot5'"):
        S.symmetry_group("rot5")


@pytest.mark.parametrize("sym", S.SYMMETRIES)
@pytest.mark.parametrize("regime", S.REGIMES)
def test_symmetric_configurations_are_invariant(sym, regime):
    # filter_too_much: the strategy rejects draws whose generators share an orbit or lie on an
    # axis; with dih4 and many orbits about 3 % of 6-example runs hit the health check
    @settings(max_examples=6, deadline=None,
              suppress_health_check=LOAD_OK + [HealthCheck.filter_too_much])
    @given(S.symmetric_configurations(symmetry=sym, regime=regime))
    def check(c: Configuration):
        assert c.regime == regime
        for g in S.symmetry_group(sym):
            assert set(map(g.apply, c.robots)) == set(c.robots)
            assert set(map(g.apply, c.fixed)) == set(c.fixed)

    check()


@FAST
@given(S.symmetric_configurations("rot3", transform=True))
def test_transformed_configurations_keep_a_threefold_rotation(c):
    """The rotation centre moves with the isometry: it is the centroid of the fixed points."""
    fc = c.centroid()
    rot = S.symmetry_group("rot3", fc)[1]
    assert set(map(rot.apply, c.robots)) == set(c.robots)


@FAST
@given(S.symmetric_configurations("mirror", robot_on_axis=False, robot_at_centre=False,
                                  fixed_on_axis=True))
def test_axis_flags_are_respected(c):
    assert all(sign(r.x) != 0 for r in c.robots)
    assert any(sign(f.x) == 0 for f in c.fixed)


def _mirror_pairs_ok(pts, ax) -> bool:
    """Independent mirror test: sorted coordinate lists of the set and its image agree."""
    key = lambda p: (to_rational(p.x), to_rational(p.y))  # noqa: E731
    return sorted(map(key, pts)) == sorted((2 * to_rational(ax) - x, y)
                                           for x, y in map(key, pts))


@pytest.mark.parametrize("cls", S.ONE_AXIS_CLASSES)
def test_one_axis_classes_are_what_they_say(cls):
    # I1 and I2 come from near-symmetric configurations filtered by an exact class test (a
    # horizontal move of a fixed point, or any move with m = 1, keeps F symmetric): with some
    # seeds hypothesis filters 50 draws before 8 pass and fails its filter_too_much health
    # check (seeds 26 and 39 did); the filter is the strategy's design, so it is allowed here.
    @settings(max_examples=8, deadline=None,
              suppress_health_check=[*LOAD_OK, HealthCheck.filter_too_much])
    @given(S.one_axis_configurations(cls=cls))
    def check(c):
        ax = c.centroid().x
        f_sym, r_sym = _mirror_pairs_ok(c.fixed, ax), _mirror_pairs_ok(c.robots, ax)
        ry = any(r.x == ax for r in c.robots)
        fy = any(f.x == ax for f in c.fixed)
        expected = {"I1": not f_sym, "I2": f_sym and not r_sym, "I3": f_sym and r_sym and ry,
                    "I4": f_sym and r_sym and not ry and not fy,
                    "I5": f_sym and r_sym and not ry and fy}
        assert expected[cls]

    check()


@FAST
@given(S.near_symmetric(S.symmetric_configurations("dih2")))
def test_near_symmetric_moves_one_coordinate(c):
    assert "moved" in c.name
    assert len(set(c.robots)) == c.n


def test_shrinking_gives_small_readable_configurations():
    """Quality: the minimal mirror configuration with >= 4 robots has tiny coordinates."""
    c = find(S.symmetric_configurations("mirror"), lambda c: c.n >= 4,
             settings=settings(max_examples=300, database=None, derandomize=True,
                               suppress_health_check=LOAD_OK))
    assert c.n == 4
    coords = [abs(to_rational(v)) for p in c.robots + c.fixed for v in p]
    assert max(coords) <= 2, c


def test_shrinking_numbers_and_schedules():
    x = find(S.rationals(), lambda v: v > 3, settings=settings(database=None, derandomize=True))
    assert x == 4
    s = find(S.schedules(), lambda s: len(s["choices"]) >= 2,
             settings=settings(database=None, derandomize=True))
    assert s["choices"] == [0, 0] and s["seed"] == 0


@FAST
@given(S.asymmetric_configurations(regime="n<km"))
def test_asymmetric_regimes(c):
    assert c.regime == "n<km" and c.n >= 1
