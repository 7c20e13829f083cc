"""AlgoSurplus (Section 3.6.2) and AlgoSlack (Section 3.7.2): AlgorithmOneAxis until the goal.

Both algorithms are one rule, with their own goal test (:func:`one_axis_until_final`):

* **AlgoSurplus**, ``n > km``: "If the current configuration is not a *final with surplus*
  robots, then the robots will execute AlgorithmOneAxis. Else terminate." (seed text lines
  ~952-956). A final configuration with surplus robots has pairwise disjoint circles, each with
  exactly k robots at distinct positions; the ``n - km`` surplus robots may be anywhere else.
* **AlgoSlack**, ``n < km``: with ``n = k p_1 + p_2`` the goal is *final with slack robots*:
  pairwise disjoint circles and exactly ``p_1`` saturated circles (seed text lines ~1017-1026).
  "If the current configuration is not a final with slack robots, then execute algorithm
  AlgorithmOneAxis. Else terminate." ``p_1 = n // k`` (see :func:`kverify.models.goal.slack_parts`).

Examples
--------
>>> from kverify.geometry import pt, ORIGIN
>>> from kverify.algorithms.base import Snapshot
>>> s = Snapshot(robots=(ORIGIN, pt(-6, 0), pt(-2, 7)), me=2, fixed=(pt(1, 0), pt(-5, 0)), k=1)
>>> algo_surplus(s).reason
'final with surplus robots (Section 3.6.2): terminate'
>>> s = Snapshot(robots=(ORIGIN, pt(2, 0)), me=0, fixed=(pt(1, 0), pt(-5, 0)), k=2)
>>> algo_slack(s).reason
'final with slack robots (Section 3.7.2): terminate'
"""

from __future__ import annotations

from typing import Callable, Sequence

from ..geometry import Point
from ..models.goal import is_final_slack, is_final_surplus
from ..numbers import Real
from ..readings import Readings
from .algorithm_one_axis import make_view, one_axis_step
from .base import Plan, Snapshot

__all__ = ["algo_surplus", "algo_slack", "one_axis_until_final"]

GoalTest = Callable[[Sequence[Point], Sequence[Point], int, Real], bool]
"""``is_final(F, R, k, rho)``: the goal of an algorithm (:mod:`kverify.models.goal`)."""


def one_axis_until_final(s: Snapshot, readings: Readings, is_final: GoalTest, done: str) -> Plan:
    """Stay (with the reason ``done``) when ``is_final`` holds, else one step of AlgorithmOneAxis."""
    v = make_view(s, readings)
    if v.rho is None:
        return Plan.stay("rho undefined (a single fixed point on the y-axis): stay")
    if is_final(v.F, v.R, v.k, v.rho):
        return Plan.stay(done)
    return one_axis_step(v)


def algo_surplus(s: Snapshot, readings: Readings = Readings()) -> Plan:
    """AlgoSurplus: stay when final with surplus robots, else one step of AlgorithmOneAxis."""
    return one_axis_until_final(s, readings, is_final_surplus,
                                "final with surplus robots (Section 3.6.2): terminate")


def algo_slack(s: Snapshot, readings: Readings = Readings()) -> Plan:
    """AlgoSlack: stay when final with slack robots, else one step of AlgorithmOneAxis."""
    return one_axis_until_final(s, readings, is_final_slack,
                                "final with slack robots (Section 3.7.2): terminate")
