"""kverify.numbers.flint_adapter: minimal polynomials from python-flint's polynomial API,
checked against SymPy (an independent implementation) and by their defining properties."""

from __future__ import annotations

import flint
import pytest

from kverify.numbers import Q, minimal_polynomial, sign, sqrt, to_rational
from kverify.numbers.algebraic import Alg, arb_of, canonical
from kverify.numbers.flint_adapter import (composed, exact_sign, irreducible_factors, negated,
                                           qqbar_field, squared_argument, vanishing_factor)

R2, R3, R5 = sqrt(Q(2)), sqrt(Q(3)), sqrt(Q(5))

CASES = [
    R2 + R3,
    R2 * R3 + R5,
    sqrt(R2 + 1),
    sqrt(R2 + 1) - sqrt(R3 + 2),
    (R2 + R3) / (R5 - 1),
    sqrt(sqrt(Q(7)) + R3) * R2,
    -(R2 + R5),
    canonical(R3 + R5) * R2,
]


@pytest.mark.parametrize("x", CASES, ids=range(len(CASES)))
def test_minimal_polynomial_matches_sympy(x):
    sp = pytest.importorskip("sympy")
    from kverify.numbers import to_str

    t = sp.Symbol("t")
    theirs = sp.Poly(sp.minimal_polynomial(sp.sympify(to_str(x)), t), t)
    mine = minimal_polynomial(x)
    assert list(reversed(mine)) == [int(c) for c in theirs.all_coeffs()] or \
        list(reversed(mine)) == [-int(c) for c in theirs.all_coeffs()]


@pytest.mark.parametrize("x", CASES, ids=range(len(CASES)))
def test_minimal_polynomial_is_primitive_irreducible_and_vanishes(x):
    p = minimal_polynomial(x)
    assert p[-1] > 0 and len(irreducible_factors(tuple(p))) == 1
    assert flint.fmpz_poly(p)(arb_of(x, 256)).contains(0)


def test_hidden_rationals_are_found():
    x = (R2 + R3) * (R3 - R2)                   # = 1, built as a general DAG
    assert isinstance(x, Alg) and to_rational(x) == 1 and minimal_polynomial(x) == [-1, 1]
    y = sqrt(R2 * R2 + 7) / 3                   # = 1
    assert to_rational(y) == 1
    assert to_rational(R2 + R3) is None


def test_hash_follows_the_value():
    a = (R2 + R3) * (R2 + R3)
    b = 5 + 2 * sqrt(Q(6))
    assert sign(a - b) == 0 and hash(a) == hash(b)
    assert hash(sqrt(R2 + 1)) == hash(canonical(sqrt(R2 + 1)))


def test_composed_and_friends():
    assert composed((-2, 0, 1), (-3, 0, 1), "mul") == (36, 0, -12, 0, 1)            # (t^2 - 6)^2
    assert irreducible_factors(composed((-2, 0, 1), (-3, 0, 1), "mul")) == [(-6, 0, 1)]
    assert irreducible_factors(composed((-1, 1), (-2, 1), "div")) == [(-1, 2)]     # 1/2
    assert irreducible_factors(composed((-1, 1), (-2, 1), "sub")) == [(1, 1)]      # -1
    assert negated((-3, 1)) == (3, 1)
    assert squared_argument((-2, 1)) == (-2, 0, 1)
    with pytest.raises(ValueError):
        composed((-1, 1), (-1, 1), "pow")


def test_vanishing_factor_asks_the_exact_test_when_balls_cannot_separate():
    asked = []

    def wide(prec):
        return flint.arb(0, 10)                  # contains both sqrt(2) and sqrt(3)

    def is_root(f):
        asked.append(f)
        return f == (-2, 0, 1)

    assert vanishing_factor([(-3, 0, 1), (-2, 0, 1)], wide, is_root) == (-2, 0, 1)
    assert asked == [(-3, 0, 1), (-2, 0, 1)]
    with pytest.raises(ArithmeticError):
        vanishing_factor([(-3, 0, 1), (-2, 0, 1)], wide, lambda f: False)


def test_exact_sign_in_qqbar():
    R = qqbar_field()
    assert exact_sign(R(2).sqrt() * R(3).sqrt() - R(6).sqrt()) == 0
    assert exact_sign(R(3).sqrt() - R(2)) == -1 and exact_sign(R(5).sqrt() - R(2)) == 1
