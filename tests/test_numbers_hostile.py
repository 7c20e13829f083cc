"""Exact arithmetic never loops on precision (issue 20): large and near-degenerate inputs.

Termination is asserted by counts, never by seconds: the number of ``arb`` evaluations and of
exact (``qqbar``) sign decisions each operation may use is bounded, and the results are checked
against an independent exact computation (integer square roots, or the defining identity).
"""

from __future__ import annotations

from math import isqrt

import pytest
from gmpy2 import mpq
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import kverify.numbers.algebraic as alg
from kverify import limits
from kverify.errors import NumberError
from kverify.numbers import Q, STATS, coarse_key, parse_number, sign, sqrt
from kverify.numbers.algebraic import COARSE_PRECISIONS, Alg
from kverify.numbers.bounds import degree_bound, height, radicals

SQUAREFREE = [2, 3, 5, 6, 7, 10, 11, 13, 14, 15, 17, 19, 21, 22, 23, 29, 31, 10007,
              1000003, 2 * 3 * 5 * 7 * 11 * 13 * 17 * 19 * 23]
PRIMES = [2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47]
SETTINGS = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def floor_quad(a: mpq, b: mpq, d: int, bits: int) -> int:
    """``floor((a + b sqrt(d)) 2**bits)`` by integer arithmetic (independent reference)."""
    A, B = a * 2 ** bits, b * 2 ** bits
    den = int(A.denominator * B.denominator)
    P, R = int(A * den), int(B * den)
    t = isqrt(R * R * d)  # Python's integer square root, independent of gmpy2's
    top = P + t if R > 0 else P - t - 1
    return top // den


big_int = st.integers(min_value=-10 ** 399, max_value=10 ** 399)
big_rat = st.builds(lambda p, q: mpq(p, q), big_int, st.integers(1, 10 ** 60))


@SETTINGS
@given(big_rat, big_rat.filter(lambda b: b != 0), st.sampled_from(SQUAREFREE),
       st.sampled_from([0, 16, 64]))
def test_quad_floor_large_inputs_exact_and_loop_free(a, b, d, bits):
    x = Alg("q2", a, b, d)
    before = STATS["exact"]
    got = coarse_key(x, bits)
    assert got == floor_quad(a, b, d, bits)
    assert STATS["exact"] == before  # no exact sign: integer arithmetic only
    # independently: the same value as a generic DAG, floored by balls (bounded precisions)
    generic = Alg("add", a, Alg("mul", b, Alg("sqrt", mpq(d))))
    assert alg._arb_floor(generic, bits) == got


def _convergents(d: int, n: int):
    """Continued-fraction convergents p/q of sqrt(d): p - q sqrt(d) is near zero."""
    a0 = isqrt(d)
    m, den, a = 0, 1, a0
    p0, p1, q0, q1 = 1, a0, 0, 1
    out = [(p1, q1)]
    for _ in range(n):
        m = den * a - m
        den = (d - m * m) // den
        a = (a0 + m) // den
        p0, p1 = p1, a * p1 + p0
        q0, q1 = q1, a * q1 + q0
        out.append((p1, q1))
    return out


@SETTINGS
@given(st.sampled_from([2, 3, 5, 7, 13, 61, 109]), st.integers(1, 120),
       st.sampled_from([0, 16, 200]), st.integers(-3, 3))
def test_near_degenerate_quadratics(d, n, bits, shift):
    p, q = _convergents(d, n)[-1]
    x = Alg("q2", mpq(p + shift), mpq(-q), d)  # |p - q sqrt(d)| ~ 1/(2pq): nearly an integer
    assert coarse_key(x, bits) == floor_quad(mpq(p + shift), mpq(-q), d, bits)
    # p' - q sqrt(d) > 0  iff  p' > 0 and p'^2 > q^2 d (never zero: sqrt(d) is irrational)
    pp = p + shift
    assert sign(x) == (1 if pp > 0 and pp * pp > q * q * d else -1)


@SETTINGS
@given(st.sampled_from([2, 3, 5, 7, 13]), st.integers(1, 60), st.sampled_from([0, 16, 64]))
def test_general_floor_is_bounded_by_the_precision_list(d, n, bits):
    """A near-integer non-quadratic number: floor found within len(COARSE_PRECISIONS) balls."""
    p, q = _convergents(d, n)[-1]
    # the same value as a generic DAG (no q2 fast path): p - q * sqrt(d) via a 'sqrt' node
    x = Alg("sub", mpq(p), Alg("mul", mpq(q), Alg("sqrt", mpq(d))))
    calls = {"n": 0}
    real = alg.arb_of

    def counted(v, prec=64):
        calls["n"] += 1
        return real(v, prec)

    alg.arb_of = counted
    try:
        got = alg._arb_floor(x, bits)
    finally:
        alg.arb_of = real
    assert got == floor_quad(mpq(p), mpq(-q), d, bits)
    assert calls["n"] <= len(COARSE_PRECISIONS)


@SETTINGS
@given(st.lists(st.sampled_from(PRIMES), min_size=1, max_size=3, unique=True),
       st.integers(0, 40))
def test_sums_of_square_roots_of_primes(ps, digits):
    """sum sqrt(p) against its decimal truncation: sign decided, a bounded number of exact
    decisions; the parser admits up to MAX_RADICALS of them and refuses one more."""
    text = "+".join(f"sqrt({p})" for p in ps)
    x = parse_number(text)
    assert radicals(x) == len(ps) and degree_bound(x) == 2 ** len(ps)
    approx = mpq(int(float(sum(p ** 0.5 for p in ps)) * 10 ** 6), 10 ** 6)
    before = STATS["exact"]
    assert sign(x - approx) == 1
    assert sign(x - approx - mpq(1, 10 ** 5)) == -1
    assert STATS["exact"] - before <= 2
    more = [p for p in PRIMES if p not in ps][: limits.MAX_RADICALS + 1 - len(ps)]
    with pytest.raises(NumberError, match="algebraic degree too high"):
        parse_number("+".join(f"sqrt({p})" for p in ps + more))


@SETTINGS
@given(st.integers(1, 10 ** 6), st.integers(1, 10 ** 6), st.sampled_from(SQUAREFREE[:12]))
def test_nested_radicals_denest_and_terminate(u, v, d):
    """sqrt((u + v sqrt(d))**2) == |u + v sqrt(d)| exactly (a nested radical equal to a
    quadratic number: the zero test must prove it)."""
    inner = Q(u) + Q(v) * sqrt(Q(d))
    sq = inner * inner
    nested = sqrt(sq)
    before = STATS["exact"]
    assert sign(nested - inner) == 0
    assert coarse_key(nested, 16) == coarse_key(inner, 16)
    assert STATS["exact"] - before <= 3


@SETTINGS
@given(st.integers(1, limits.MAX_EXPONENT), st.sampled_from([2, 3, 5]),
       st.integers(1, limits.MAX_EXPONENT))
def test_powers_up_to_the_limits_answer_or_refuse(e1, d, e2):
    text = f"((1+sqrt({d}))**{e1})**{e2}"
    try:
        x = parse_number(text)
    except NumberError as e:
        assert "too large" in e.problem
        return
    assert height(x) <= limits.MAX_BITS
    assert coarse_key(x, 16) == floor_quad(x.a, x.b, x.d, 16)


def test_issue_examples_answer():
    x = parse_number("140000000000+sqrt(2)")
    assert coarse_key(x, 16) == (140_000_000_001 << 16) + 27145
    assert coarse_key(parse_number("sqrt(2)*10**12"), 0) == 1_414_213_562_373
    y = parse_number("((1+sqrt(2))**64)**64")
    assert coarse_key(y, 16) == floor_quad(y.a, y.b, y.d, 16)
    with pytest.raises(NumberError, match="degree"):
        parse_number("sqrt(2)+sqrt(3)+sqrt(5)+sqrt(7)")


def test_trace_numbers_admit_the_engines_own_degree_but_not_more():
    """A trace number may carry up to MAX_TRACE_RADICALS independent roots (the engine's own
    positions exceed the configuration limit of 3); one more is refused."""
    from kverify import limits
    from kverify.engine.exact import decode

    def dag(primes):
        nodes = [["sqrt", str(p)] for p in primes]
        acc = 0
        for i in range(1, len(primes)):
            nodes.append(["add", acc, i])
            acc = len(nodes) - 1
        return {"dag": nodes}

    primes = [2, 3, 5, 7, 11, 13, 17]
    assert limits.MAX_TRACE_RADICALS == 6 > limits.MAX_CONFIG_RADICALS
    decode(dag(primes[:4]))
    with pytest.raises(ValueError, match="independent square roots"):
        decode(dag(primes[:limits.MAX_TRACE_RADICALS + 1]))
