"""The exact sign tries the tower's normal form right after the polynomial memo (lead, 18
December) against the old order (``KVERIFY_LEGACY=tower-first``: the expansion by quotients in
the atoms and Calcium first): the same sign on hard cases and on random expressions, the zero
of a rotated point against its compacted twin found without the expansion, and a number
beyond the tower still decided by the old means."""

from __future__ import annotations

import random

import pytest

from kverify.engine.exact import compact_point
from kverify.geometry import Point
from kverify.numbers import Q, sign, sqrt
from kverify.numbers import polymemo
from kverify.numbers.algebraic import canonical

from test_numbers_fraction_zero import CASES, TINY, _random_expr


def _order(monkeypatch: pytest.MonkeyPatch, old: bool) -> None:
    if old:
        monkeypatch.setenv("KVERIFY_LEGACY", "tower-first")
    else:
        monkeypatch.delenv("KVERIFY_LEGACY", raising=False)


@pytest.mark.parametrize("name", sorted(CASES))
@pytest.mark.parametrize("eps", [0, TINY, -TINY], ids=["zero", "plus-tiny", "minus-tiny"])
def test_both_orders_give_the_true_sign(monkeypatch: pytest.MonkeyPatch, name: str,
                                        eps: object) -> None:
    expected = 0 if eps == 0 else (1 if eps == TINY else -1)
    for old in (False, True):
        _order(monkeypatch, old)
        assert sign(CASES[name](eps)) == expected      # fresh objects: no cached sign


def _rotated(p: Point) -> Point:
    """``p`` seen in a frame whose y-axis is along (1, 1), then mapped back (the destinations
    of a grid class placed with a rotated y-axis): the same point as a different expression."""
    c = sqrt(Q(2)) / 2
    u, v = c * (p.x + p.y), c * (p.y - p.x)          # local coordinates
    return Point(c * (u - v), c * (u + v))           # back to global


def _tower_point() -> Point:
    r = sqrt(Q(3)) + sqrt(Q(5)) / 7
    return Point(Q(1, 3) + r / 10, Q(-2) + sqrt(Q(2)) * r / 10)


def test_rotated_point_equals_its_twin_without_the_expansion(monkeypatch: pytest.MonkeyPatch
                                                             ) -> None:
    calls = []
    real = polymemo.rational_zero

    def counting(x: object) -> bool:
        calls.append(x)
        return real(x)

    monkeypatch.setattr(polymemo, "rational_zero", counting)
    _order(monkeypatch, False)
    p = _tower_point()
    assert _rotated(p) == compact_point(p)
    assert calls == []
    assert not (_rotated(p) == Point(p.x + TINY, p.y))
    _order(monkeypatch, True)
    calls.clear()
    q = _tower_point()                                # fresh objects
    assert _rotated(q) == compact_point(q)
    assert calls                                      # the old order expands first


def test_beyond_the_tower_falls_back(monkeypatch: pytest.MonkeyPatch) -> None:
    # a canonical-value node of degree 3 is not a tower element: the old means decide
    _order(monkeypatch, False)
    from kverify.numbers.tower import element_of

    a = canonical(sqrt(Q(2)) + sqrt(Q(3)))
    cube = canonical(a * a * a)
    assert element_of(cube - a * a * a) is None or sign(cube - a * a * a) == 0
    assert sign(cube - a * a * a) == 0
    assert sign(cube - a * a * a + TINY) == 1


def test_random_expressions_same_sign_both_orders(monkeypatch: pytest.MonkeyPatch) -> None:
    rng = random.Random(20261218)
    atoms = [Q(1), Q(2), Q(-3, 7), sqrt(Q(2)), sqrt(Q(3)), sqrt(Q(5)) + 1]
    for _ in range(40):
        seed, other = rng.randrange(1 << 30), rng.randrange(1 << 30)
        signs = []
        for old in (False, True):
            _order(monkeypatch, old)
            # rebuilt from the seeds on each path: fresh nodes, no sign cached across paths;
            # x and y are one expression built twice (equal, distinct objects)
            x = _random_expr(random.Random(seed), atoms, 4)
            y = _random_expr(random.Random(seed), atoms, 4)
            z = _random_expr(random.Random(other), atoms, 4)
            signs.append((sign(x - y), sign(x - z), sign(z - y)))
        assert signs[0] == signs[1]
        assert signs[0][0] == 0 and signs[0][1] == -signs[0][2]
