"""The float filter of kverify.numbers.filter and kverify.geometry.predicates.

Every filtered predicate must equal its exact reference (``*_exact``) on every input, the
enclosures must contain the exact values (checked exactly with ``mpq(f) +- mpq(e)``), and
near-degenerate, huge and tiny inputs must reach the exact fallback.
"""

from __future__ import annotations

import pickle

import pytest
from gmpy2 import mpq
from hypothesis import given, settings
from hypothesis import strategies as st

from kverify.geometry import predicates as P
from kverify.geometry.point import Point
from kverify.numbers import Alg, Q, arb_of, enclose, sign, sqrt
from kverify.numbers import filter as flt
from kverify.numbers.filter import FILTER_STATS, reset_stats

SET = settings(max_examples=80, deadline=None)
SET_SLOW = settings(max_examples=30, deadline=None)

ints = st.integers(-10**6, 10**6)
rats = st.builds(lambda n, d: mpq(n, d), st.integers(-10**12, 10**12), st.integers(1, 10**6))
small = st.builds(lambda n, d: mpq(n, d), st.integers(-6, 6), st.integers(1, 3))


def q2(d: int, coeff=rats):
    """``a + b sqrt(d)`` with rational a, b (a rational when b = 0)."""
    return st.builds(lambda a, b: a + b * sqrt(Q(d)), coeff, coeff)


any_q2 = st.sampled_from([2, 3, 5]).flatmap(q2)
mixed = st.one_of(rats, q2(2), q2(3), q2(5))


def points(coord):
    return st.builds(Point, coord, coord)


def field_points(d_coord):
    """Three points whose coordinates all lie in one field Q(sqrt d), d in {1, 2, 3, 5}."""
    return st.sampled_from([0, 2, 3, 5]).flatmap(
        lambda d: st.tuples(*([points(rats if d == 0 else q2(d, d_coord))] * 3)))


# -- enclosures ------------------------------------------------------------------------------
def contains(x, fe) -> bool:
    f, e = fe
    return sign(x - (mpq(f) - mpq(e))) >= 0 and sign(x - (mpq(f) + mpq(e))) <= 0


@SET
@given(st.one_of(rats, st.integers(-2**60, 2**60).map(mpq), any_q2))
def test_enclosure_contains_value(x):
    fe = enclose(x)
    assert fe is not None
    assert contains(x, fe)
    size = abs(float(x.a)) + abs(float(x.b)) * x.d ** 0.5 if isinstance(x, Alg) else abs(float(x))
    assert fe[1] <= size * 2.0 ** -45  # and it is tight (relative to the parts, not the value)


@pytest.mark.parametrize("x", [mpq(2**53), mpq(-2**53), mpq(2**53 + 1), mpq(2**54 + 3),
                               mpq(1, 3), mpq(-2, 3), mpq(10**40 + 1, 3),
                               mpq(3**100, 2**150), mpq(1, 10**149)])
def test_enclosure_boundary_rationals(x):
    fe = enclose(x)
    assert fe is not None and contains(x, fe)


def test_enclosure_zero_is_exact_and_nonzero_has_error():
    assert enclose(mpq(0)) == (0.0, 0.0)
    assert enclose(mpq(2**53 + 1))[1] > 0  # not representable: an error bound is needed
    assert flt._enclose_q(mpq(1, 3)) == enclose(mpq(1, 3))  # the dict cache changes nothing


@pytest.mark.parametrize("x", [mpq(10**200), mpq(-10**200), mpq(1, 10**200), mpq(10**400),
                               mpq(1, 10**400), Q(10**200) * sqrt(Q(2)),
                               Q(1, 10**200) + sqrt(Q(3)), Alg("q2", mpq(1), mpq(1), 2**61 - 1)])
def test_enclosure_refuses_out_of_range(x):
    assert enclose(x) is None


def test_enclosure_general_nodes_use_cached_ball():
    x = sqrt(Q(2)) + sqrt(Q(3))  # mixed fields: a general "add" node
    y = sqrt(1 + sqrt(Q(2)))  # nested radical: a "sqrt" node
    for v in (x, y):
        assert isinstance(v, Alg) and v.op != "q2"
        assert enclose(v) is None  # no ball computed yet
        arb_of(v, 64)
        fe = enclose(v)
        assert fe is not None and contains(v, fe)
        assert v._fe == fe  # cached


general = st.one_of(st.builds(lambda x, y: x + y, q2(2, small), q2(3, small)),
                    st.builds(lambda x: sqrt(2 + x * x), q2(2, small)))


@SET_SLOW
@given(general, st.sampled_from([64, 256]))
def test_enclosure_of_general_nodes_contains_value(x, prec):
    if isinstance(x, Alg) and x.op != "q2":
        arb_of(x, prec)
    fe = enclose(x)
    assert fe is not None and contains(x, fe)


@SET_SLOW
@given(points(st.one_of(general, small)), points(st.one_of(general, small)),
       points(st.one_of(general, small)), st.booleans())
def test_general_nodes_in_predicates(p, q, r, warm):
    """Coordinates outside one quadratic field: filtered with cached balls, else exact."""
    if warm:
        for v in (p, q, r):
            for c in v:
                if isinstance(c, Alg):
                    arb_of(c, 64)
    check_all(p, q, r)


def test_enclosure_cache_does_not_travel_in_pickles():
    x = 1 + sqrt(Q(2))
    assert enclose(x) is not None and x._fe is not None
    y = pickle.loads(pickle.dumps(x))
    assert y._fe is None and y == x and enclose(y) == enclose(x)


# -- filtered predicates equal the exact ones ---------------------------------------------------
def check_all(p, q, r, s=None):
    """Every filtered predicate on these points equals its exact reference."""
    o = P.orient_exact(p, q, r)
    assert P.orient(p, q, r) == o
    assert P._orient_float(p, q, r) in (0, o)  # the float filter alone (also on rationals)
    assert P._dot_float(r, p, q) in (0, P.dot_sign_exact(r, p, q))
    assert P.on_segment(r, p, q) == P.on_segment_exact(r, p, q)
    assert P.compare_dist(p, q, r) == P.compare_dist_exact(p, q, r)
    r2 = (q.x - p.x) * (q.x - p.x) + (q.y - p.y) * (q.y - p.y)
    assert P.side_of_circle(p, r2, r) == P.side_of_circle_exact(p, r2, r)
    assert P._dot_sign(r, p, q) == P.dot_sign_exact(r, p, q)
    if s is not None:
        assert P.segments_intersect(p, q, r, s) == P.segments_intersect_exact(p, q, r, s)


@SET
@given(points(rats), points(rats), points(rats), points(rats))
def test_rationals(p, q, r, s):
    check_all(p, q, r, s)


@SET
@given(points(small), points(small), points(small), points(small))
def test_small_grid_degenerate(p, q, r, s):
    """Few values: shared endpoints, collinear overlaps, zeros are frequent."""
    check_all(p, q, r, s)


@SET
@given(field_points(rats))
def test_quadratic_one_field(pts):
    check_all(*pts)


@SET
@given(field_points(small), field_points(small))
def test_quadratic_segments(ab, cd):
    check_all(ab[0], ab[1], cd[0], cd[1])
    check_all(ab[0], ab[1], ab[2], cd[2])


@SET_SLOW
@given(points(mixed), points(mixed), points(mixed), points(mixed))
def test_mixed_fields(p, q, r, s):
    check_all(p, q, r, s)


# -- near-degenerate: exactly collinear / cocircular, or 1/10^30 away -----------------------
EPS = mpq(1, 10**30)


@SET
@given(st.one_of(points(rats), points(any_q2)), st.one_of(points(rats), points(any_q2)),
       st.one_of(rats, small), st.sampled_from([0, 1, -1]))
def test_near_collinear(p, q, t, k):
    r = Point(p.x + t * (q.x - p.x), p.y + t * (q.y - p.y) + k * EPS)
    check_all(p, q, r)
    assert (P.orient(p, q, r) == 0) == (k == 0 or p.x == q.x)


@SET
@given(st.one_of(points(rats), points(any_q2)), st.one_of(points(rats), points(any_q2)),
       st.sampled_from([0, 1, -1]))
def test_near_cocircular(c, p, k):
    q = Point(c.x - (p.y - c.y) + k * EPS, c.y + (p.x - c.x))  # p rotated by 90 degrees about c
    r2 = (p.x - c.x) ** 2 + (p.y - c.y) ** 2
    assert P.compare_dist(c, p, q) == P.compare_dist_exact(c, p, q)
    assert P.side_of_circle(c, r2, q) == P.side_of_circle_exact(c, r2, q)
    if k == 0:
        assert P.compare_dist(c, p, q) == 0 and P.side_of_circle(c, r2, q) == 0


def test_near_degenerate_hits_exact_fallback():
    p, q = Point(Q(1, 3), sqrt(Q(2))), Point(Q(7, 5), 1 + sqrt(Q(2)))
    r = Point(p.x + 3 * (q.x - p.x), p.y + 3 * (q.y - p.y) + EPS)
    reset_stats()
    assert P.orient(p, q, r) == P.orient_exact(p, q, r) == 1  # r is just left of pq
    assert FILTER_STATS["orient_exact"] == 1 and FILTER_STATS["orient_filter"] == 0
    r_far = Point(r.x, r.y + 1)
    assert P.orient(p, q, r_far) == 1
    assert FILTER_STATS["orient_filter"] == 1 and FILTER_STATS["orient_exact"] == 1


def test_exact_zero_always_falls_back():
    p = Point(Q(0), Q(0))
    reset_stats()
    r3 = sqrt(Q(3))
    assert P.orient(p, Point(r3, Q(2)), Point(2 * r3, Q(4))) == 0
    assert P._orient_float(p, Point(Q(1), Q(2)), Point(Q(2), Q(4))) == 0  # undecided
    assert P.compare_dist(p, Point(Q(3), Q(4)), Point(Q(5), Q(0))) == 0
    assert P.side_of_circle(p, Q(25), Point(Q(0), Q(-5))) == 0
    assert FILTER_STATS["orient_exact"] == FILTER_STATS["compare_dist_exact"] == 1
    assert FILTER_STATS["side_of_circle_exact"] == 1


@SET
@given(points(small), points(small), points(small), st.sampled_from([200, -200]),
       st.sampled_from([0, 2]))
def test_huge_and_tiny_fall_back(p, q, r, e, d):
    s = mpq(10) ** e
    big = [Point(v.x * s, v.y * s) for v in (p, q, r)]
    if d:  # x = (x + y sqrt 2) 10^e: Q(sqrt 2) coordinates out of the filter's range
        big = [Point(v.x + v.y * sqrt(Q(d)), v.y) for v in big]
    reset_stats()
    check_all(*big)
    assert FILTER_STATS["orient_filter"] == FILTER_STATS["compare_dist_filter"] == 0
    assert FILTER_STATS["dot_filter"] == FILTER_STATS["side_of_circle_filter"] == 0
    if any(isinstance(v.x, Alg) for v in big):  # no enclosure: exact code or a proved zero
        assert FILTER_STATS["orient_exact"] + FILTER_STATS["orient_zero"] >= 1


@SET
@given(points(small), points(small), points(small))
def test_exact_zero_coordinates(p, q, r):
    z = Point(Q(0), Q(0))
    for pts in ((z, q, r), (p, z, z), (z, z, z), (Point(Q(0), p.y), Point(Q(0), q.y), r)):
        check_all(*pts)


def test_equal_coordinates_prove_zero_without_exact_code():
    p, r = Point(1 + sqrt(Q(2)), Q(1, 3)), Point(Q(5), sqrt(Q(3)))
    p_copy = Point(Alg("q2", mpq(1), mpq(1), 2), Q(1, 3))  # equal values, other objects
    reset_stats()
    for args in ((p, p, r), (p, r, r), (p, r, p), (p, p_copy, r), (r, p, p_copy)):
        assert P.orient(*args) == P.orient_exact(*args) == 0
    assert FILTER_STATS["orient_zero"] == 5 and FILTER_STATS["orient_exact"] == 0
    # one shared coordinate in each product: a_x = 0 and b_x = 0 (a vertical line)
    v1, v2 = Point(p.x, Q(7)), Point(p.x, Q(-2))
    assert P.orient(p, v1, v2) == 0 and FILTER_STATS["orient_zero"] == 6


@SET
@given(points(small), points(small), points(small), st.sampled_from([0, 2, 3]))
def test_orient_zero_is_sound(p, q, r, d):
    """Whenever equal coordinates "prove" a zero orientation, the exact orientation is zero."""
    if d:
        p, q, r = (Point(v.x + v.y * sqrt(Q(d)), v.y) for v in (p, q, r))
    if P._orient_zero(p, q, r):
        assert P.orient_exact(p, q, r) == 0


def test_disabled_filter_goes_straight_to_exact(monkeypatch):
    monkeypatch.setattr(flt, "ENABLED", False)
    reset_stats()
    a, b, c, d = Point(Q(0), Q(0)), Point(Q(1), Q(0)), Point(Q(0), Q(1)), Point(Q(1), sqrt(Q(2)))
    assert P.orient(a, b, c) == 1 and P.orient(a, b, d) == 1
    assert P.segments_intersect(a, d, b, c) is True and P.on_segment(c, a, d) is False
    assert sum(FILTER_STATS.values()) == 0


def test_filter_decides_ordinary_cases():
    reset_stats()
    a, b = Point(Q(0), Q(0)), Point(Q(4), Q(0))
    c, d = Point(Q(1), Q(-1)), Point(Q(2), sqrt(Q(3)))
    assert P.segments_intersect(a, b, c, d) is True
    assert FILTER_STATS["orient_filter"] == 3 and FILTER_STATS["orient_exact"] == 0
    assert FILTER_STATS["orient_rational"] == 1  # orient(a, b, c): all rational


def test_rational_inputs_take_the_exact_mpq_path():
    reset_stats()
    a, b, c = Point(Q(0), Q(0)), Point(Q(1, 3), Q(1, 7)), Point(Q(2, 3), Q(2, 7))
    assert P.orient(a, b, c) == 0 and P.on_segment(b, a, c) is True
    assert FILTER_STATS["orient_rational"] == 2 and FILTER_STATS["dot_rational"] == 1
    assert FILTER_STATS["orient_filter"] + FILTER_STATS["orient_exact"] == 0


def test_kettner_grid_where_naive_floats_fail():
    """The classic failure grid (Kettner et al. 2008): p = (1/2 + i u, 1/2 + j u), u = 2^-53,
    q = (12, 12), r = (24, 24). Naive float orientation is wrong on most of it; the filter
    never is (here it declines every case: the determinants are below its error bound), also
    translated into Q(sqrt 2)."""
    u = mpq(1, 2**53)
    q, r = Point(Q(12), Q(12)), Point(Q(24), Q(24))
    s2 = sqrt(Q(2))
    naive_wrong = 0
    for i in range(24):
        for j in range(24):
            p = Point(Q(1, 2) + i * u, Q(1, 2) + j * u)
            exact = P.orient_exact(p, q, r)
            px, py = float(p.x), float(p.y)
            naive = (12 - px) * (24 - py) - (12 - py) * (24 - px)
            naive_wrong += (naive > 0) - (naive < 0) != exact
            got = P._orient_float(p, q, r)
            assert got in (0, exact)
            if (i + j) % 5 == 0:  # the same triangle translated by (sqrt 2, sqrt 2)
                t = [Point(v.x + s2, v.y + s2) for v in (p, q, r)]
                assert P.orient(*t) == P.orient_exact(*t) == exact
    assert naive_wrong > 100  # the grid is hard: floats alone decide wrongly (408 of 576)
