"""Issue 14, o2-interior under repair-seen-fixed-q: the distance after a stop at exactly delta
is ``sqrt((g - delta)^2)`` rebuilt from coordinates; the expansion by quotients of
polynomials in the atoms (``kverify.numbers.polymemo``) now writes it as ``|g - delta|``, the
sign of ``g - delta`` proven by a rigorous ball, so ``g(t) - g(t') - delta = 0`` is proven by
the expansion instead of the tower or Calcium. Never a zero that is not one."""

from __future__ import annotations

import pytest

from kverify.numbers import Q, sign, sqrt
from kverify.numbers import polymemo
from kverify.numbers.algebraic import canonical

DELTA = Q(1, 10)
TINY = Q(1, 10 ** 40)


def _atoms():
    return canonical(sqrt(Q(2)) + sqrt(Q(3))), canonical(sqrt(5 + sqrt(Q(7))) + 1)


def _moved(eps=0):
    """A robot at ``p`` moved by exactly delta towards ``c``; its distance to ``c`` rebuilt."""
    p1, p2 = _atoms()
    cx, cy, px, py = p1, p2, p2 * 2, p1 - 3
    g = sqrt((cx - px) ** 2 + (cy - py) ** 2)
    t = DELTA / g
    nx, ny = px + t * (cx - px), py + t * (cy - py)
    return g, sqrt((cx - nx) ** 2 + (cy - ny) ** 2 + eps)


def test_square_of_a_root_minus_delta_is_denested():
    p1, p2 = _atoms()
    g = sqrt(p1 * p1 + p2)
    r = sqrt(g * g - 2 * DELTA * g + DELTA * DELTA)       # sqrt((g - delta)^2), g > delta
    assert polymemo.rational_zero(r - (g - DELTA))
    assert not polymemo.rational_zero(r - (DELTA - g))
    assert sign(r - (g - DELTA)) == 0 and sign(r - (DELTA - g)) > 0
    small = sqrt(Q(1, 10 ** 6) + sqrt(Q(2)) * 0 + p1 * 0 + sqrt(Q(3)) / 10 ** 4)   # < delta
    s = sqrt(small * small - 2 * DELTA * small + DELTA * DELTA)   # = delta - small
    assert polymemo.rational_zero(s - (DELTA - small))
    assert not polymemo.rational_zero(s - (small - DELTA))


def test_stop_at_exactly_delta_is_proven_by_the_expansion():
    g, g2 = _moved()
    before = polymemo.STATS["fraction"]
    assert polymemo.rational_zero(g - g2 - DELTA)
    assert polymemo.STATS["fraction"] == before + 1
    assert sign(g - g2 - DELTA) == 0


@pytest.mark.parametrize("eps", [TINY, -TINY])
def test_no_false_zero_next_to_a_denesting(eps):
    g, g2 = _moved(eps)
    assert not polymemo.rational_zero(g - g2 - DELTA)
    assert sign(g - g2 - DELTA) != 0
    p1, p2 = _atoms()
    h = sqrt(p1 * p1 + p2)
    r = sqrt(h * h - 2 * DELTA * h + DELTA * DELTA + eps)
    assert not polymemo.rational_zero(r - (h - DELTA))
    assert sign(r - (h - DELTA)) == (1 if eps > 0 else -1)


def test_not_a_square_stays_an_atom():
    p1, p2 = _atoms()
    g = sqrt(p1 * p1 + p2)
    r = sqrt(g * g - 3 * DELTA * g + DELTA * DELTA)        # no (u + v g)^2
    f = polymemo.expand_fraction(r)
    assert f is not None and any(k[0] == "r" for m in f[0] for k, _ in m)
