"""The circle radii of the thesis, exactly.

* Chapter 3 (Section 3.2): ``rho = 1/3 min(rho_1, rho_2)`` with ``rho_1`` the minimum distance
  between two fixed points and ``rho_2`` the minimum distance from a fixed point off the y-axis
  to the y-axis (the vertical line through ``F_c``).
* Chapter 4 (Section 4.2): ``rho = rho_1 / 3``.
* Chapter 6 (Section 6.2.2): ``rho = 1 / sin(pi/k)`` for unit-disk robots (1 for ``k = 1``),
  so that adjacent robots of a regular k-gon on the circle are exactly 2 apart.

Examples
--------
>>> from kverify.geometry import pt
>>> from kverify.numbers import to_str
>>> F = [pt(-3, 0), pt(3, 0), pt(0, 4)]
>>> to_str(rho_1(F)), to_str(rho_one_axis(F)), to_str(rho_no_axis(F))
('5', '1', '5/3')
>>> to_str(rho_fat(3)), to_str(rho_fat(4)), to_str(rho_fat(6))
('2*sqrt(3)/3', 'sqrt(2)', '2')
"""

from __future__ import annotations

from functools import lru_cache
from typing import Sequence

from ..numbers import Q, Real, sign, sqrt
from .constructions import centroid
from .point import Point, norm2

__all__ = ["rho_1", "rho_2", "rho_one_axis", "rho_no_axis", "rho_fat", "sin_pi_over",
           "cos_two_pi_over", "constructible_k"]


def rho_1(fixed: Sequence[Point]) -> Real | None:
    """Minimum distance between two fixed points (None when m = 1)."""
    best: Real | None = None
    for i, p in enumerate(fixed):
        for q in fixed[i + 1:]:
            d = norm2(p - q)
            if best is None or sign(d - best) < 0:
                best = d
    return None if best is None else sqrt(best)


def rho_2(fixed: Sequence[Point]) -> Real | None:
    """Minimum distance from a fixed point of ``F \\ F_y`` to the y-axis through ``F_c``."""
    fc = centroid(fixed)
    best: Real | None = None
    for p in fixed:
        d = abs(p.x - fc.x)
        if sign(d) != 0 and (best is None or sign(d - best) < 0):
            best = d
    return best


def _third_of_min(values: list[Real | None]) -> Real | None:
    present = [v for v in values if v is not None]
    if not present:
        return None
    best = present[0]
    for v in present[1:]:
        if sign(v - best) < 0:
            best = v
    return best / 3


def rho_one_axis(fixed: Sequence[Point]) -> Real | None:
    """``rho = 1/3 min(rho_1, rho_2)`` of Section 3.2 (None when neither is defined)."""
    return _third_of_min([rho_1(fixed), rho_2(fixed)])


def rho_no_axis(fixed: Sequence[Point]) -> Real | None:
    """``rho = rho_1 / 3`` of Section 4.2 (None when m = 1)."""
    return _third_of_min([rho_1(fixed)])


def constructible_k(k: int) -> bool:
    """True when ``sin(pi/k)`` is reached by the square-root tower kverify builds here.

    That is ``k = 2^a * b`` with ``b`` in {1, 3, 5, 15}; other k need cubic or higher
    radicals (e.g. k = 7, 9) which kverify does not construct.
    """
    if k < 1:
        return False
    while k % 2 == 0:
        k //= 2
    return k in (1, 3, 5, 15)


@lru_cache(maxsize=None)
def cos_two_pi_over(k: int) -> Real:
    """Exact ``cos(2 pi / k)`` for constructible k (see :func:`constructible_k`)."""
    if not constructible_k(k):
        raise ValueError(f"cos(2pi/{k}) is not built with square roots by kverify")
    base = {1: Q(1), 2: Q(-1), 3: Q(-1, 2), 4: Q(0), 5: (sqrt(Q(5)) - 1) / 4,
            15: (1 + sqrt(Q(5)) + sqrt(30 - 6 * sqrt(Q(5)))) / 8}
    if k in base:
        return base[k]
    # half-angle: cos(theta/2) = sqrt((1 + cos theta)/2), theta/2 in (0, pi/2]
    return sqrt((1 + cos_two_pi_over(k // 2)) / 2)


@lru_cache(maxsize=None)
def sin_pi_over(k: int) -> Real:
    """Exact ``sin(pi / k)`` for constructible k: ``sqrt((1 - cos(2 pi/k)) / 2)``."""
    return sqrt((1 - cos_two_pi_over(k)) / 2)


def rho_fat(k: int) -> Real:
    """``rho = 1 / sin(pi / k)`` of Section 6.2.2, and 1 for ``k = 1``."""
    if k == 1:
        return Q(1)
    return 1 / sin_pi_over(k)
