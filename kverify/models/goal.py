"""THE goal test: when is a configuration final, for a model and an algorithm's goal.

One definition for the engine's run loop, the model checker, replay, the classifier's
symmetric final configurations and the algorithms themselves (they import the Chapter 3 tests
through :mod:`kverify.models.goal`). The goal keys are those of
:data:`kverify.algorithms.registry.GOALS`:

* ``final`` -- Section 3.2.1 (and 4.2.5): every robot on some circle ``C(f_j, rho)``, the
  circles pairwise disjoint, exactly ``k`` robots at distinct positions on each;
* ``surplus`` -- *final with surplus robots* (Section 3.6.2): disjoint circles, exactly ``k``
  distinct robots on each (the others anywhere);
* ``slack`` -- *final with slack robots* (Section 3.7.2): disjoint circles, exactly ``p_1``
  saturated ones, ``n = k p_1 + p_2``;
* ``kepf`` -- the k-EPF goal (Section 3.8): exactly ``k`` robots at each fixed point;
* ``uniform`` -- the uniform k-circles of fat robots (Section 6.2.1): unit disks pairwise
  disjoint, exactly ``k`` centres on each ``C(f, rho)`` with ``rho = 1/sin(pi/k)`` (``n >= km``,
  and every robot on a circle when ``n = km``; ``floor(n/k)`` such circles when ``n < km``),
  and the centres of a saturated circle pairwise at least 2 apart, which on that radius means a
  regular k-gon of side 2.

The model adds its own conditions: with obstructed visibility (Chapter 5) a final
configuration also needs mutual visibility, ``VR_i(t) = n`` and ``VF_i(t) = m`` for every robot
(Section 5.2.2, condition i; fixed points are hidden only under zero knowledge). The radius is
the model's (:meth:`kverify.models.spec.ModelSpec.rho`).

A plug-in that declares no goal is judged by :func:`default_goal`: ``uniform`` for fat models,
otherwise the goal of the configuration's regime (``n = km``: ``final``, ``n > km``:
``surplus``, ``n < km``: ``slack``).

All tests are exact (``on_circle`` is the sign of ``|r - f|^2 - rho^2``); robot lists may
contain repeated points (after a collision, or in k-EPF).

Layer 3 (models).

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
>>> explain_goal("final", F, R, 2, Q(1), visibility="obstructed")   # r0 hides r1 from r2
(False, 'some robot is hidden (mutual visibility fails, Section 5.2.2 i)')
>>> explain_goal("final", F, (pt(1, 0), pt(-1, 0), pt(10, 1), pt(10, -1)), 2, Q(1),
...              visibility="obstructed")[1]
'final: every circle holds exactly k = 2 robots, all robots mutually visible'
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Sequence

from ..geometry import Point, norm2, on_circle
from ..numbers import Real, sign
from .visibility import mutually_visible

__all__ = ["CircleStatus", "circle_status", "circles_disjoint", "is_final", "is_final_surplus",
           "is_final_slack", "slack_parts", "is_kepf_final", "on_which_circle", "is_uniform",
           "explain_goal", "default_goal", "GOAL_KEYS", "GoalTest"]

GOAL_KEYS = ("final", "surplus", "slack", "kepf", "uniform")
"""The goals (the same tuple as :data:`kverify.algorithms.registry.GOALS`)."""

GoalTest = Callable[[Sequence[Point]], bool]
"""A goal test bound to fixed points, k, rho and the model: positions -> final?"""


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
    """``on_circle(f, rho^2, r)``, memoized on the identity of the three objects (issue 17).

    A run asks again for every robot that did not move (1,432 repeats in 2,098
    ``on_which_circle`` calls of ``fig3.18A``). The cache keeps references to its keys, so an
    id is never reused while its entry lives; it is cleared when it reaches :data:`_ON_MAX`.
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


def _explain_uniform(fixed: Sequence[Point], robots: Sequence[Point], k: int,
                     rho: Real) -> tuple[bool, str]:
    R = list(robots)
    for i, a in enumerate(R):
        for j in range(i + 1, len(R)):
            if sign(norm2(R[j] - a) - 4) < 0:
                return False, f"the unit disks of r{i} and r{j} overlap"
    if not circles_disjoint(fixed, rho):
        return False, "two circles C(f, rho) meet"
    st = circle_status(fixed, R, k, rho)
    counts = [s.count for s in st]
    n, km = len(R), k * len(fixed)
    if n >= km and not all(x == k for x in counts):
        return False, f"circle counts {counts}, k = {k}"
    if n == km and sum(counts) != n:
        return False, "some robot is on no circle"
    sat = sum(1 for x in counts if x == k)
    if n < km and sat != n // k:
        return False, f"{sat} saturated circles, p1 = {n // k}"
    return True, f"uniform final: {sat} regular {k}-gon(s) of side 2, disks disjoint"


def is_uniform(fixed: Sequence[Point], robots: Sequence[Point], k: int, rho: Real) -> bool:
    """The uniform k-circles of Section 6.2.1 (see the module docstring)."""
    return rho is not None and _explain_uniform(fixed, robots, k, rho)[0]


def _explain_circles(goal: str, fixed: Sequence[Point], robots: Sequence[Point], k: int,
                     rho: Real) -> tuple[bool, str]:
    if not circles_disjoint(fixed, rho):
        return False, "two circles C(f, rho) meet"
    st = circle_status(fixed, robots, k, rho)
    counts = [s.count for s in st]
    if goal == "final":
        if any(on_which_circle(fixed, r, rho) is None for r in robots):
            return False, f"some robot is on no circle C(f, rho) (circle counts {counts})"
        if not is_final_surplus(fixed, robots, k, rho):
            return False, f"circle counts {counts} (with distinct robots), k = {k}"
        return True, f"final: every circle holds exactly k = {k} robots"
    if goal == "surplus":
        ok = is_final_surplus(fixed, robots, k, rho)
        return ok, (f"final with surplus: every circle holds exactly k = {k} robots" if ok
                    else f"circle counts {counts} (with distinct robots), k = {k}")
    p1, _ = slack_parts(len(robots), k)
    ok = is_final_slack(fixed, robots, k, rho)
    sat = sum(1 for s in st if s.status == "saturated")
    return ok, f"final with slack: {sat} saturated circle(s), p1 = {p1}"


def explain_goal(goal: str, fixed: Sequence[Point], robots: Sequence[Point], k: int,
                 rho: Real | None, visibility: str = "unlimited", knowledge: str = "full",
                 fat: bool = False) -> tuple[bool, str]:
    """``(final?, reason)`` for ``goal`` (see the module docstring).

    ``visibility``, ``knowledge`` and ``fat`` are the model's (:class:`~kverify.models.spec.
    ModelSpec` passes its own through :meth:`~kverify.models.spec.ModelSpec.explain_goal`);
    with obstructed visibility mutual visibility is required as well.
    """
    if goal not in GOAL_KEYS:
        raise ValueError(f"unknown goal {goal!r}; choose from {', '.join(GOAL_KEYS)}")
    if goal == "kepf":
        ok = is_kepf_final(fixed, robots, k)
        why = (f"k-EPF: exactly k = {k} robots at each fixed point" if ok
               else f"fixed point counts {[sum(1 for r in robots if r == f) for f in fixed]}, "
                    f"k = {k}, {len(robots)} robots")
    elif rho is None:
        return False, "the model's radius rho is undefined here"
    elif goal == "uniform":
        ok, why = _explain_uniform(fixed, robots, k, rho)
    else:
        ok, why = _explain_circles(goal, fixed, robots, k, rho)
    if ok and visibility == "obstructed":
        if not mutually_visible(robots, fixed, visibility, knowledge, fat):
            return False, "some robot is hidden (mutual visibility fails, Section 5.2.2 i)"
        why += ", all robots mutually visible"
    return ok, why


def default_goal(n: int, k: int, m: int, fat: bool = False) -> str:
    """The goal of a plug-in that declares none: ``uniform`` for fat robots, else the regime's
    (``final`` for ``n = km``, ``surplus`` for ``n > km``, ``slack`` for ``n < km``)."""
    if fat:
        return "uniform"
    km = k * m
    return "final" if n == km else ("surplus" if n > km else "slack")
