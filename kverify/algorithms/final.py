"""Final configurations of Chapter 3: saturation of circles, deficits, and the final tests.

* Section 3.2: a fixed point ``f_j`` and its circle ``C(f_j, rho)`` are *unsaturated* (fewer than
  ``k`` robots on the circle; the deficit is ``D_j = k - count``), *saturated* (exactly ``k``) or
  *oversaturated* (more than ``k``).
* Section 3.2.1: a configuration is *final* when every robot is on some circle ``C(f_j, rho)``,
  the circles are pairwise disjoint and each holds exactly ``k`` robots at distinct positions.
* Section 3.6.2: *final with surplus robots*: disjoint circles, each with exactly ``k`` robots.
* Section 3.7.2: *final with slack robots*: disjoint circles and exactly ``p_1`` saturated circles,
  ``n = k p_1 + p_2``.
* Section 3.8: the k-EPF goal: exactly ``k`` robots at each fixed point.

All tests are exact (``on_circle`` is the sign of ``|r - f|^2 - rho^2``). The functions take
plain point sequences, so they work in a robot's local frame as well as globally; robot lists
may contain repeated points (after a collision, or in k-EPF).

Examples
--------
>>> from kverify.geometry import pt
>>> from kverify.numbers import Q
>>> F = (pt(0, 0), pt(10, 0))
>>> R = (pt(1, 0), pt(-1, 0), pt(11, 0), pt(10, 1))
>>> [s.status for s in circle_status(F, R, 2, Q(1))]
['saturated', 'saturated']
>>> is_final(F, R, 2, Q(1)), is_final(F, R[:3] + (pt(5, 5),), 2, Q(1))
(True, False)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

from ..geometry import Point, norm2, on_circle
from ..numbers import Real, sign

__all__ = ["CircleStatus", "circle_status", "circles_disjoint", "is_final", "is_final_surplus",
           "is_final_slack", "slack_parts", "is_kepf_final", "on_which_circle"]


@dataclass(frozen=True)
class CircleStatus:
    """The robots on ``C(f, rho)`` and the saturation of ``f`` (Section 3.2)."""

    index: int
    robots: tuple[int, ...]
    status: str
    deficit: int

    @property
    def count(self) -> int:
        """Number of robots on the circle (with multiplicity)."""
        return len(self.robots)


def _status(count: int, k: int) -> str:
    return "unsaturated" if count < k else ("saturated" if count == k else "oversaturated")


def circle_status(fixed: Sequence[Point], robots: Sequence[Point], k: int,
                  rho: Real) -> tuple[CircleStatus, ...]:
    """Per fixed point: the indices of the robots on ``C(f_j, rho)``, status and ``D_j``.

    ``D_j = max(0, k - count)`` is the deficit of Section 3.2.
    """
    out = []
    for j, f in enumerate(fixed):
        on = tuple(i for i, r in enumerate(robots) if _on(f, rho, r))
        out.append(CircleStatus(j, on, _status(len(on), k), max(0, k - len(on))))
    return tuple(out)


def circles_disjoint(fixed: Sequence[Point], rho: Real) -> bool:
    """``C(f_i, rho) n C(f_j, rho) = {}`` for ``f_i != f_j`` (equal radii: ``|f_i f_j| > 2 rho``)."""
    lim = 4 * rho * rho
    return all(sign(norm2(p - q) - lim) > 0 for i, p in enumerate(fixed) for q in fixed[i + 1:])


def on_which_circle(fixed: Sequence[Point], r: Point, rho: Real) -> int | None:
    """Index of a circle ``C(f_j, rho)`` through ``r`` (the first one), or None."""
    for j, f in enumerate(fixed):
        if _on(f, rho, r):
            return j
    return None


def _on(f: Point, rho: Real, r: Point) -> bool:
    """``on_circle(f, rho^2, r)``, memoized on the identity of the three objects.

    A run asks again for every robot that did not move (issue 17 counted 1,432 repeats in
    2,098 ``on_which_circle`` calls). The cache keeps references to its keys, so an id is
    never reused while its entry lives; it is cleared when it reaches :data:`_ON_MAX`.
    """
    key = (id(f), id(rho), id(r))
    hit = _ON_CACHE.get(key)
    if hit is not None and hit[0] is f and hit[1] is rho and hit[2] is r:
        return hit[3]
    got = on_circle(f, rho * rho, r)
    if len(_ON_CACHE) >= _ON_MAX:
        _ON_CACHE.clear()
    _ON_CACHE[key] = (f, rho, r, got)
    return got


_ON_CACHE: dict[tuple[int, int, int], tuple] = {}
_ON_MAX = 1 << 14


def _distinct(points: Sequence[Point]) -> bool:
    pts = list(points)
    return all(not (p == q) for i, p in enumerate(pts) for q in pts[i + 1:])


def is_final(fixed: Sequence[Point], robots: Sequence[Point], k: int, rho: Real) -> bool:
    """The final configuration of Section 3.2.1 (every robot on a circle, k per circle)."""
    if rho is None or not circles_disjoint(fixed, rho):
        return False
    if any(on_which_circle(fixed, r, rho) is None for r in robots):
        return False
    return is_final_surplus(fixed, robots, k, rho)


def is_final_surplus(fixed: Sequence[Point], robots: Sequence[Point], k: int, rho: Real) -> bool:
    """*Final with surplus robots* (Section 3.6.2): disjoint circles, exactly k distinct on each."""
    if rho is None or not circles_disjoint(fixed, rho):
        return False
    for s in circle_status(fixed, robots, k, rho):
        if s.count != k or not _distinct([robots[i] for i in s.robots]):
            return False
    return True


def slack_parts(n: int, k: int) -> tuple[int, int]:
    """``(p_1, p_2)`` with ``n = k p_1 + p_2`` and ``0 <= p_2 < k`` (Section 3.7.2, see
    docs/interpretations.md: the text allows ``p_2 = k``, which would make ``p_1`` ambiguous)."""
    return n // k, n % k


def is_final_slack(fixed: Sequence[Point], robots: Sequence[Point], k: int, rho: Real) -> bool:
    """*Final with slack robots* (Section 3.7.2): disjoint circles, exactly ``p_1`` saturated."""
    if rho is None or not circles_disjoint(fixed, rho):
        return False
    p1, _ = slack_parts(len(robots), k)
    sat = [s for s in circle_status(fixed, robots, k, rho) if s.status == "saturated"]
    return len(sat) == p1 and all(_distinct([robots[i] for i in s.robots]) for s in sat)


def is_kepf_final(fixed: Sequence[Point], robots: Sequence[Point], k: int) -> bool:
    """The k-EPF goal (Section 3.8): exactly ``k`` robots at each fixed point, none elsewhere."""
    counts = [sum(1 for r in robots if r == f) for f in fixed]
    return all(c == k for c in counts) and sum(counts) == len(robots)
