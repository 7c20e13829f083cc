"""Exact numbers: field laws, exact signs against independent high-precision evaluation, hashing."""

from __future__ import annotations

import mpmath
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from kverify.numbers import (Q, Alg, arb_of, cmp, is_exact_rational, minimal_polynomial,
                             parse_number, quadratic_parts, sign, sqrt, to_rational, to_str)
from kverify.errors import NumberError

SETTINGS = settings(max_examples=150, deadline=None)

small = st.fractions(min_value=-50, max_value=50, max_denominator=12).map(Q)
squarefree = st.sampled_from([2, 3, 5, 6, 7])


@st.composite
def quadratic(draw):
    """a + b*sqrt(d) with small rational a, b."""
    a, b, d = draw(small), draw(small), draw(squarefree)
    return a + b * sqrt(Q(d))


REF_DPS = 120  # reference values carry about 10^-100 error, far below the tests' guards


@st.composite
def radical_expr(draw, depth=2):
    """A random nested-radical expression and its mpmath value, computed at REF_DPS digits."""
    if depth == 0 or draw(st.booleans()):
        q = draw(small)
        with mpmath.workdps(REF_DPS):
            return q, mpmath.mpf(int(q.numerator)) / int(q.denominator)
    op = draw(st.sampled_from(["add", "sub", "mul", "sqrt"]))
    x, xv = draw(radical_expr(depth=depth - 1))
    with mpmath.workdps(REF_DPS):
        if op == "sqrt":
            if sign(x) < 0:
                x, xv = -x, -xv
            return sqrt(x), mpmath.sqrt(xv)
    y, yv = draw(radical_expr(depth=depth - 1))
    with mpmath.workdps(REF_DPS):
        if op == "add":
            return x + y, xv + yv
        if op == "sub":
            return x - y, xv - yv
        return x * y, xv * yv


@SETTINGS
@given(quadratic(), quadratic(), quadratic())
def test_field_laws_quadratic(a, b, c):
    assert sign((a + b) + c - (a + (b + c))) == 0
    assert sign(a * (b + c) - (a * b + a * c)) == 0
    assert sign(a * b - b * a) == 0
    if sign(b) != 0:
        assert sign((a / b) * b - a) == 0


@SETTINGS
@given(small, small, small)
def test_field_laws_rational(a, b, c):
    assert (a + b) + c == a + (b + c)
    assert a * (b + c) == a * b + a * c


@settings(max_examples=120, deadline=None)
@given(radical_expr(depth=3))
def test_sign_matches_high_precision(pair):
    x, value = pair
    with mpmath.workdps(80):
        s = sign(x)
        if abs(value) > mpmath.mpf(10) ** -60:
            assert s == (1 if value > 0 else -1)
        else:  # either an exact zero or astronomically small: the exact field decided it
            assert s in (-1, 0, 1)


@pytest.mark.parametrize("text", [
    "sqrt(2)*sqrt(3) - sqrt(6)",
    "sqrt(3+2*sqrt(2)) - 1 - sqrt(2)",
    "sqrt(5+2*sqrt(6)) - sqrt(2) - sqrt(3)",
    "(sqrt(5)-1)/4*(sqrt(5)+1) - 1",
    "sqrt(2)**2 - 2",
    "sqrt(sqrt(16)) - 2",
])
def test_exact_zeros(text):
    assert sign(parse_number(text)) == 0


@pytest.mark.parametrize("text,expected", [
    ("sqrt(2) - 2", -1), ("sqrt(3) - 2", -1), ("2 - sqrt(3)", 1),
    ("sqrt(2) - 1414213562373095/1000000000000000", 1),
    ("sqrt(2) - 1414213562373096/1000000000000000", -1),
    ("sqrt(10**30 + 1) - 10**15", 1),  # needs more than float precision
])
def test_signs_that_fool_leading_coefficients(text, expected):
    # SymPy's AlgebraicField.is_positive calls sqrt(2) - 2 positive; kverify must not.
    assert sign(parse_number(text.replace("10**30", "(10**30)").replace("10**15", "(10**15)"))) \
        == expected


def test_tiny_nonzero_decided_exactly():
    x = parse_number("sqrt(10**60 + 1) - 10**30".replace("10**60", "(10**60)")
                     .replace("10**30", "(10**30)"))
    ball = arb_of(x, 64)
    assert not (ball > 0) and not (ball < 0)  # the 64-bit ball cannot decide: 5e-31
    assert sign(x) == 1


def test_equal_numbers_hash_equal():
    a = sqrt(Q(2)) * sqrt(Q(3))
    b = sqrt(Q(6))
    assert a == b and hash(a) == hash(b)
    assert not isinstance(sqrt(Q(2)) * sqrt(Q(2)), Alg)  # the quadratic path folds it
    one = sqrt(Q(3) + 2 * sqrt(Q(2))) - sqrt(Q(2))     # a nested radical equal to 1
    assert isinstance(one, Alg) and one == 1 and hash(one) == hash(Q(1))
    assert {one: "x"}[Q(1)] == "x"
    # a nested radical of degree 2 hashes like its quadratic normal form
    q = sqrt(Q(3) + 2 * sqrt(Q(2)))
    assert q.op != "q2" and q == 1 + sqrt(Q(2)) and hash(q) == hash(1 + sqrt(Q(2)))


def test_quadratic_fast_path():
    r3 = sqrt(Q(3))
    assert r3.op == "q2" and (r3 * r3) == 3 and not isinstance(r3 * r3, Alg)
    x = (1 + r3) / (2 - r3)          # = 5 + 3 sqrt(3)
    assert x.op == "q2" and x == 5 + 3 * r3
    assert sqrt(Q(12)) == 2 * r3 and sqrt(Q(2)) * sqrt(Q(6)) == 2 * r3
    assert (sqrt(Q(2)) * sqrt(Q(3))).op == "q2"
    assert sign(Q(97, 56) - r3) == 1 and sign(Q(1351, 780) - r3) == 1   # convergents above
    assert sign(Q(265, 153) - r3) == -1
    assert sqrt(Q(2)) != sqrt(Q(3)) and sqrt(Q(2)) + 1 != sqrt(Q(2))


def test_rational_folding_stays_rational():
    assert not isinstance(Q(1, 3) + Q(2, 3), Alg)
    assert sqrt(Q(9, 16)) == Q(3, 4) and not isinstance(sqrt(Q(9, 16)), Alg)


def test_sqrt_of_negative_is_refused():
    with pytest.raises(NumberError):
        sqrt(Q(-1))
    with pytest.raises(NumberError):
        sqrt(sqrt(Q(2)) - 2)


def test_division_by_exact_zero():
    with pytest.raises(ZeroDivisionError):
        _ = Q(1) / (sqrt(Q(2)) * sqrt(Q(2)) - 2)


def test_minimal_polynomial_and_quadratic_parts():
    x = sqrt(Q(2)) + sqrt(Q(3))
    assert minimal_polynomial(x) == [1, 0, -10, 0, 1]
    c, e, d = quadratic_parts(sqrt(Q(12)) / 3 - Q(1, 2))
    assert (c, e, d) == (Q(-1, 2), Q(2, 3), 3)
    assert to_rational(sqrt(Q(8)) / sqrt(Q(2))) == 2
    assert is_exact_rational(sqrt(Q(8)) / sqrt(Q(2)))


def test_cmp_and_ordering():
    vals = [sqrt(Q(3)), Q(1), sqrt(Q(2)), Q(7, 4), -sqrt(Q(5))]
    ordered = sorted(vals, key=lambda v: float(v))  # float only to build the expectation
    for a, b in zip(ordered, ordered[1:]):
        assert cmp(a, b) == -1 and a < b


@SETTINGS
@given(quadratic())
def test_to_str_round_trip_is_canonical(x):
    s = to_str(x)
    y = parse_number(s)
    assert sign(x - y) == 0
    assert to_str(y) == s


def test_deep_nested_zero_is_fast_and_exact():
    """A true zero at nesting depth 4 (qqbar alone needs degree-16 polynomials here)."""
    inner = sqrt(Q(5) + sqrt(Q(7)))
    x = sqrt(Q(2) + sqrt(Q(3) + inner))
    y = sqrt(Q(11) + x)
    z = y * y * y - y * (Q(11) + x)
    assert sign(z) == 0
    assert sign(y - 3) == 1 and sign(y - Q(37, 10)) == -1
    assert sign(x * x - 2 - sqrt(Q(3) + inner)) == 0


def test_exact_sign_below_every_filter():
    # 10**-2000-ish: nonzero, far below the 64-bit filter; decided by more bits or qqbar
    big = Q(10) ** 300
    x = sqrt(big * big + 1) - big
    assert sign(x) == 1
    assert sign(-x) == -1


@settings(max_examples=60, deadline=None)
@given(st.integers(1, 30), st.integers(1, 30), squarefree, st.integers(1, 9), squarefree)
def test_random_nested_zeros(a, b, d, c, e):
    """sqrt((a + b sqrt d)^2) - (a + b sqrt d) = 0, built through a generic nested radical, and
    the same inside a second radical level: exact zeros the filter alone cannot decide."""
    x = Q(a) + Q(b) * sqrt(Q(d))
    inner = Q(a * a + b * b * d) + Q(2 * a * b) * sqrt(Q(d))
    assert sign(sqrt(inner) - x) == 0
    y = sqrt(Q(c) + sqrt(Q(e)) * x)            # depth-2 nested radical
    assert sign(y * y - Q(c) - sqrt(Q(e)) * x) == 0
    with mpmath.workdps(60):
        yv = mpmath.sqrt(c + mpmath.sqrt(e) * (a + b * mpmath.sqrt(d)))
        assert sign(y - Q(3)) == (1 if yv > 3 else -1)


@settings(max_examples=100, deadline=None)
@given(radical_expr(depth=3))
def test_coarse_key_is_the_exact_floor(pair):
    from kverify.numbers import coarse_key

    x, value = pair
    with mpmath.workdps(80):
        key = coarse_key(x)
        scaled = value * 2 ** 16
        if abs(scaled - mpmath.nint(scaled)) > mpmath.mpf(10) ** -50:
            assert key == int(mpmath.floor(scaled))
        assert sign(x * 2 ** 16 - key) >= 0 and sign(x * 2 ** 16 - key - 1) < 0


def test_points_hash_by_value_whatever_the_representation():
    from kverify.geometry import Point

    one = sqrt(Q(3) + 2 * sqrt(Q(2))) - sqrt(Q(2))       # a nested radical equal to 1
    p, q = Point(one, sqrt(Q(2))), Point(Q(1), sqrt(Q(8)) / 2)
    assert p == q and hash(p) == hash(q)
    assert {p: 1}[q] == 1
