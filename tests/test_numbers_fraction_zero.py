"""The exact zero test by quotients of polynomials in the atoms (kverify.numbers.polymemo,
issue 14, seventh pass) against the path without it (``KVERIFY_LEGACY=fraction-zero``): the
same sign, equality and hash on hard cases (nested radicals, equal numbers built differently,
canonical-value nodes, near-equal distinct numbers), and never a zero that is not one."""

from __future__ import annotations

import random
from typing import Callable

import pytest

from kverify.geometry import Point
from kverify.numbers import Q, sign, sqrt
from kverify.numbers.algebraic import Alg, arb_of, canonical
from kverify.numbers import polymemo

TINY = Q(1, 10 ** 40)


def _p() -> Alg:
    return canonical(sqrt(Q(2)) + sqrt(Q(3)))


def _q() -> Alg:
    return canonical(sqrt(5 + sqrt(Q(7))) + 1)


def _stop_at_delta(eps: object = 0) -> object:
    """A stop at exactly delta = 1/10 along a path of squared length p^2 + q (rebuilt)."""
    p, q = _p(), _q()
    f = Q(1, 10) / sqrt(p * p + q)
    return f * f * (p * p + q) - Q(1, 100) + eps


def _foot_on_edge(eps: object = 0) -> object:
    """A destination on the line through (-20, -20) and (0, 30) whose two coordinates were
    canonicalized one by one: the orientation test of o2-interior (one level down)."""
    p, q = _p(), _q()
    t = (p * 20 + q * 50 + 7) / (sqrt(p + q) * 2900)
    x = canonical(-20 + 20 * t)
    y = canonical(-20 + 50 * t)
    return (-20) * (y - (-20)) - (-50) * (x - (-20)) + eps


def _nested(eps: object = 0) -> object:
    """sqrt(3 + 2 sqrt 2) = 1 + sqrt 2 inside canonical values."""
    a = canonical(sqrt(3 + 2 * sqrt(Q(2))))
    return a * a - 3 - 2 * sqrt(Q(2)) + eps


def _two_roots(eps: object = 0) -> object:
    """Two square roots of one radicand built twice: the same principal root."""
    p, q = _p(), _q()
    return sqrt(p * q + 1) - sqrt(q * p + 1) + eps


def _product_identity(eps: object = 0) -> object:
    p, q = _p(), _q()
    return (p + q) * (p - q) / (p * p - q * q) - 1 + eps


CASES: dict[str, Callable[..., object]] = {
    "stop-at-delta": _stop_at_delta, "foot-on-edge": _foot_on_edge, "nested": _nested,
    "two-roots": _two_roots, "product-identity": _product_identity,
}


def _decide(monkeypatch: pytest.MonkeyPatch, legacy: bool, build: Callable[..., object],
            eps: object) -> tuple[int, bool, bool]:
    if legacy:
        monkeypatch.setenv("KVERIFY_LEGACY", "fraction-zero")
    else:
        monkeypatch.delenv("KVERIFY_LEGACY", raising=False)
    x = build(eps)                       # fresh objects: no cached sign from the other path
    y = build(eps)
    a, b = Point(x, Q(0)), Point(Q(0) if eps == 0 else y, Q(0))
    return sign(x), a == Point(Q(0), Q(0)), hash(a) == hash(b) if eps == 0 else sign(y) == sign(x)


@pytest.mark.parametrize("name", sorted(CASES))
@pytest.mark.parametrize("eps", [0, TINY, -TINY], ids=["zero", "plus-tiny", "minus-tiny"])
def test_old_and_new_agree(monkeypatch: pytest.MonkeyPatch, name: str, eps: object) -> None:
    build = CASES[name]
    new = _decide(monkeypatch, False, build, eps)
    old = _decide(monkeypatch, True, build, eps)
    assert new == old
    expected = 0 if eps == 0 else (1 if eps == TINY else -1)
    assert new[0] == expected
    assert new[1] == (eps == 0)


@pytest.mark.parametrize("name", ["stop-at-delta", "foot-on-edge", "two-roots", "product-identity"])
def test_zero_is_proven_by_fractions(monkeypatch: pytest.MonkeyPatch, name: str) -> None:
    # the new path proves these zeros itself (without Calcium), the near-equal ones it does not
    monkeypatch.delenv("KVERIFY_LEGACY", raising=False)
    assert polymemo.rational_zero(CASES[name]())
    assert not polymemo.rational_zero(CASES[name](TINY))


def test_division_by_an_unproven_divisor_is_an_atom() -> None:
    # a div node whose divisor has no proven sign is not expanded as a quotient
    p = _p()
    d = Alg("sub", p, Q(0))
    assert d._sign is None
    node = Alg("div", Q(1), d)
    n, den = polymemo.expand_fraction(node * d - 1)   # not 1/d * d: the node is an atom
    assert n and den == {(): Q(1)}


def _random_expr(rng: random.Random, atoms: list[object], depth: int) -> object:
    if depth == 0 or rng.random() < 0.2:
        return rng.choice(atoms)
    a = _random_expr(rng, atoms, depth - 1)
    b = _random_expr(rng, atoms, depth - 1)
    op = rng.choice(["add", "sub", "mul", "div", "sqrt", "canon"])
    if op == "add":
        return a + b
    if op == "sub":
        return a - b
    if op == "mul":
        return a * b
    if op == "div":
        return a / b if sign(b) != 0 else a
    if op == "sqrt":
        return sqrt(a * a + 1)
    return canonical(a)


def test_random_expressions_never_a_false_zero() -> None:
    # rational_zero says True only for numbers whose 256-bit ball contains zero (a sound test
    # never proves a nonzero number zero); x - x rebuilt is always proven zero or left undecided
    rng = random.Random(5)
    atoms: list[object] = [Q(2), Q(-3, 7), _p(), _q(), canonical(sqrt(Q(11)) - 2)]
    found = 0
    for _ in range(150):
        x = _random_expr(rng, atoms, 3)
        y = _random_expr(rng, atoms, 3)
        for z in (x - y, x * y - y * x + TINY):
            if isinstance(z, Alg) and polymemo.rational_zero(z):
                assert arb_of(z, 256).contains(0)
                assert sign(z) == 0
        w = x * (y + 1) - x * y - x
        if isinstance(w, Alg):
            found += polymemo.rational_zero(w)
            assert sign(w) == 0
    assert found > 50


def test_roots_of_equal_quotients_are_one_atom_and_scale_matters() -> None:
    p, q = _p(), _q()
    a = sqrt((p * p + 1) / (q + 2))
    b = sqrt((1 + p * p) / (2 + q))
    c = sqrt((2 * p * p + 2) / (q + 2))       # sqrt(2) times a: not the same atom
    assert polymemo.rational_zero(a - b)
    assert not polymemo.rational_zero(c - a)
    assert sign(c - a) > 0


# -- hash-consing of canonical values (kverify.numbers.algebraic.canonical) ---------------------
def _fresh(expr: Callable[[], object]) -> object:
    from kverify.numbers.algebraic import minimal_polynomial
    x = expr()
    minimal_polynomial(x)                 # what kverify.engine.exact.compact caches first
    return x


def test_equal_canonical_values_are_one_node(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("KVERIFY_LEGACY", raising=False)
    a = canonical(_fresh(lambda: sqrt(Q(2)) + sqrt(Q(3)) + Q(1, 7)))
    b = canonical(_fresh(lambda: sqrt(5 + 2 * sqrt(Q(6))) + Q(1, 7)))    # equal, built otherwise
    c = canonical(_fresh(lambda: sqrt(Q(3)) - sqrt(Q(2)) + Q(1, 7)))     # a conjugate
    d = canonical(_fresh(lambda: sqrt(Q(2)) + sqrt(Q(3)) + Q(1, 7) + TINY))   # near-equal
    assert b is a
    assert c is not a and d is not a
    assert sign(d - a) > 0 and sign(c - a) < 0 and sign(b - a) == 0
    # the same value through a quotient identity: proven by rational_zero, no polynomial needed
    p = _p()
    e = canonical((p * p - 1) / (p + 1))
    f = canonical(p - 1 + Q(0) * p)
    g = canonical(Alg("sub", p, Q(1)))
    assert g is e or f is e or sign(g - e) == 0


def test_legacy_intern_keeps_nodes_apart(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("KVERIFY_LEGACY", "intern")
    a = canonical(_fresh(lambda: sqrt(Q(2)) + sqrt(Q(3)) + Q(2, 9)))
    b = canonical(_fresh(lambda: sqrt(5 + 2 * sqrt(Q(6))) + Q(2, 9)))
    assert a is not b and sign(a - b) == 0
    monkeypatch.delenv("KVERIFY_LEGACY")
    pa, pb = Point(a, Q(1)), Point(b, Q(1))
    assert pa == pb and hash(pa) == hash(pb)


def test_same_root_uses_isolated_roots_only() -> None:
    from kverify.numbers.algebraic import _same_root, minimal_polynomial
    x = _fresh(lambda: sqrt(Q(2)) + sqrt(Q(3)))
    y = _fresh(lambda: sqrt(5 + 2 * sqrt(Q(6))))
    z = _fresh(lambda: sqrt(Q(3)) - sqrt(Q(2)))
    w = sqrt(Q(11)) + sqrt(Q(13)) + sqrt(Q(17))     # no minimal polynomial cached: no answer
    assert minimal_polynomial(x) == minimal_polynomial(z)
    assert _same_root(x, y) is True
    assert _same_root(x, z) is False
    assert _same_root(x, w) is None


@pytest.mark.parametrize("eps", [0, TINY, -TINY], ids=["zero", "plus-tiny", "minus-tiny"])
def test_difference_rules_agree_with_the_old_path(monkeypatch: pytest.MonkeyPatch,
                                                  eps: object) -> None:
    # equal-length paths from different (equal-valued) destinations: delta / sqrt(L2) twice;
    # and each shape of _difference_sign: sqrt, div, mul, add, sub
    def build() -> list[object]:
        p, q = _p(), _q()
        d1 = canonical(Alg("add", p, q))
        d2 = canonical(Alg("add", q, Alg("add", p, Q(0) + eps)))
        l1, l2 = (d1 - 1) * (d1 - 1) + 4, (d2 - 1) * (d2 - 1) + 4
        f1, f2 = Q(1, 10) / sqrt(l1), Q(1, 10) / sqrt(l2)
        return [f1 - f2, sqrt(l1) - sqrt(l2), p * l1 - p * l2, (l1 + p) - (l2 + p),
                (p - l1) - (p - l2), (l1 - q) - (l2 - q), l1 * q - q * l2]

    monkeypatch.delenv("KVERIFY_LEGACY", raising=False)
    new = [sign(v) for v in build()]
    monkeypatch.setenv("KVERIFY_LEGACY", "fraction-zero,intern")
    old = [sign(v) for v in build()]
    assert new == old
    if eps == 0:
        assert new == [0] * 7
    else:
        assert 0 not in new
