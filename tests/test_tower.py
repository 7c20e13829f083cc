"""The explicit tower of square roots (kverify.numbers.tower) decides exactly what the old path
decides: signs against Calcium/qqbar (``KVERIFY_LEGACY=tower``), minimal polynomials against the
resultant construction, and traces of the engine byte for byte."""

from __future__ import annotations

import hashlib
import json
import random

import pytest

from kverify.numbers import Q, minimal_polynomial, sign, sqrt
from kverify.numbers import tower
from kverify.numbers.algebraic import Alg, _decide_sign, canonical

_OPS = ("add", "sub", "mul", "div", "sqrt", "sqrt")


def _build(rng: random.Random, depth: int, leaves: list):
    """A random expression (as a recipe, so it can be built twice as fresh objects)."""
    if depth == 0 or rng.random() < 0.25:
        return ("leaf", rng.choice(leaves))
    op = rng.choice(_OPS)
    if op == "sqrt":
        return ("sqrt", _build(rng, depth - 1, leaves))
    return (op, _build(rng, depth - 1, leaves), _build(rng, depth - 1, leaves))


def _make(recipe):
    op = recipe[0]
    if op == "leaf":
        v = recipe[1]
        return Q(*v) if isinstance(v, tuple) else Q(v)
    if op == "sqrt":
        v = _make(recipe[1])
        return sqrt(v if sign(v) >= 0 else -v)
    a, b = _make(recipe[1]), _make(recipe[2])
    if op == "div":
        return a / b if sign(b) != 0 else a - b
    return a + b if op == "add" else a - b if op == "sub" else a * b


_LEAVES = [1, 2, 3, -1, (1, 2), (5, 3), 7, -4, 10, (2, 9)]


def _old_sign(x) -> int:
    if not isinstance(x, Alg):
        return sign(x)
    return _decide_sign(x)


def _cases(seed: int, count: int):
    rng = random.Random(seed)
    for _ in range(count):
        r1 = _build(rng, 4, _LEAVES)
        r2 = _build(rng, 3, _LEAVES)
        yield ("sub", r1, r1)           # an exact zero built from two fresh copies
        yield ("sub", ("mul", r1, r2), ("mul", r2, r1))
        yield r1
        yield ("sub", r1, r2)


def test_tower_signs_equal_the_old_exact_signs(monkeypatch):
    """Every sign of the tower equals Calcium/arb/qqbar's on a fresh copy (zeros included)."""
    zeros = decided = 0
    for recipe in _cases(11, 60):
        monkeypatch.delenv("KVERIFY_LEGACY", raising=False)
        x = _make(recipe)
        new = tower.tower_sign(x) if isinstance(x, Alg) else None
        monkeypatch.setenv("KVERIFY_LEGACY", "tower")
        old = _old_sign(_make(recipe))
        if new is not None:
            decided += 1
            zeros += new == 0
            assert new == old, recipe
    assert decided >= 100 and zeros >= 30, (decided, zeros)


def test_denesting_zero_and_near_zero():
    r2 = sqrt(Q(2))
    nested = sqrt(3 + 2 * r2)                  # = 1 + sqrt 2: an improper tower
    assert tower.tower_sign(nested - 1 - r2) == 0
    assert tower.tower_sign(nested - 1 - r2 - Q(1, 10 ** 40)) == -1
    assert tower.tower_sign(sqrt(Q(2)) * sqrt(Q(3)) - sqrt(Q(6))) == 0
    # a + b t with a, b of opposite signs and a^2 = b^2 alpha: the squaring decides 0
    x = sqrt(5 + sqrt(Q(7))) * sqrt(5 - sqrt(Q(7))) - sqrt(Q(18))
    assert tower.tower_sign(x) == 0 and sign(x) == 0


def test_zero_divisor_falls_back_and_sign_stays_exact(monkeypatch):
    """sqrt 2 sqrt 3 and sqrt 6 are three generators of a ring that is not a field: the norm of
    t_2 t_3 + t_6 is the zero element, so the tower refuses 1 / (t_2 t_3 + t_6) and the old path
    decides."""
    monkeypatch.delenv("KVERIFY_LEGACY", raising=False)
    r2, r3, r6 = sqrt(Q(2)), sqrt(Q(3)), sqrt(Q(6))
    y = (1 + r2) * (1 + r3) - (1 + r2 + r3) + r6            # = 2 sqrt 6, as t_2 t_3 + t_6
    z = 1 / y - r6 / 12
    assert tower.element_of(y) is not None and tower.element_of(z) is None
    assert sign(z) == 0


def test_minimal_polynomials_equal_the_resultant_path(monkeypatch):
    count = 0
    for recipe in _cases(7, 25):
        monkeypatch.delenv("KVERIFY_LEGACY", raising=False)
        x = _make(recipe)
        if not isinstance(x, Alg):
            continue
        before = tower.STATS["minpoly"]
        new = minimal_polynomial(x)
        count += tower.STATS["minpoly"] > before
        monkeypatch.setenv("KVERIFY_LEGACY", "tower")
        assert minimal_polynomial(_make(recipe)) == new, recipe
    assert count >= 30, count


def test_canonical_nodes_go_through_the_tower(monkeypatch):
    monkeypatch.delenv("KVERIFY_LEGACY", raising=False)
    p = canonical(sqrt(sqrt(Q(2)) + 3) + sqrt(Q(5)))
    assert p._qq is None                    # the qqbar value is not computed up front
    q = canonical(p * p - 2 * sqrt(Q(5)) * p)
    zero = q - (p * p - 2 * sqrt(Q(5)) * p)
    assert tower.tower_sign(zero) == 0 and sign(zero) == 0
    new = minimal_polynomial(q)
    monkeypatch.setenv("KVERIFY_LEGACY", "tower")
    assert minimal_polynomial(sqrt(sqrt(Q(2)) + 3) + sqrt(Q(5))) == minimal_polynomial(p)
    r = sqrt(sqrt(Q(2)) + 3) + sqrt(Q(5))
    assert minimal_polynomial(r * r - 2 * sqrt(Q(5)) * r) == new


def test_legacy_switch_turns_the_tower_off(monkeypatch):
    monkeypatch.setenv("KVERIFY_LEGACY", "tower")
    before = dict(tower.STATS)
    x = sqrt(sqrt(Q(2)) + 3) - sqrt(sqrt(Q(2)) + 3 - Q(1, 10 ** 30))
    assert sign(x) == 1 and minimal_polynomial(sqrt(Q(2)) + sqrt(Q(3))) == [1, 0, -10, 0, 1]
    assert tower.STATS == before


@pytest.mark.parametrize("seed", [2])
def test_engine_trace_identical_with_and_without_the_tower(monkeypatch, seed):
    from kverify.cli._common import load_config
    from kverify.engine import simulate

    digests = []
    for legacy in ("tower", None):
        if legacy:
            monkeypatch.setenv("KVERIFY_LEGACY", legacy)
        else:
            monkeypatch.delenv("KVERIFY_LEGACY", raising=False)
        r = simulate(load_config("examples/thesis/fig3.18A.json"), "one-axis", scheduler="async",
                     seed=seed, max_events=300)
        digests.append(hashlib.sha256(json.dumps(r.trace, sort_keys=True).encode()).hexdigest())
    assert digests[0] == digests[1]


def test_a_square_root_inside_the_ring_is_no_new_generator():
    """sqrt((d - 1/10)^2) for a distance d = sqrt(alpha): denested to d - 1/10 (verified)."""
    d = sqrt(5 + sqrt(Q(3)))
    x = sqrt(d * d - d / 5 + Q(1, 100))
    e = tower.element_of(x)
    assert e is not None and tower._support(e) == tower._support(tower.element_of(d))
    assert tower.tower_sign(x - d + Q(1, 10)) == 0
    nested = sqrt(3 + 2 * sqrt(Q(2)))
    assert tower._support(tower.element_of(nested)) == tower._support(tower.element_of(sqrt(Q(2))))
    assert tower.tower_sign(sqrt(Q(2)) + sqrt(Q(3)) - sqrt(5 + 2 * sqrt(Q(6)))) == 0


@pytest.mark.parametrize("key", ["i4-k1", "i3-k1", "i5-odd-k1"])
def test_check_verdicts_identical_with_and_without_the_tower(monkeypatch, key):
    """FSYNC checks of the reference instances: outcome, state counts (with and without
    reduction) and every property's status are the same on both paths."""
    from kverify.check.decide import check_instance
    from kverify.check.instances import REFERENCE

    results = []
    for legacy in ("tower", None):
        if legacy:
            monkeypatch.setenv("KVERIFY_LEGACY", legacy)
        else:
            monkeypatch.delenv("KVERIFY_LEGACY", raising=False)
        r = check_instance(REFERENCE[key], "one-axis", "fsync", max_states=5000, timeout=86400)
        results.append((r.outcome, r.states, r.states_without_reduction,
                        sorted(r.statuses.items())))
    assert results[0] == results[1]
