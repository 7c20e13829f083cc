"""AlgoSlack (Section 3.7.2): k-circle formation with ``n < km`` robots.

With ``n = k p_1 + p_2`` the goal is *final with slack robots*: pairwise disjoint circles and
exactly ``p_1`` saturated circles (seed text lines ~1017-1026). "If the current configuration is
not a final with slack robots, then execute algorithm AlgorithmOneAxis. Else terminate."
``p_1 = n // k`` (see :func:`kverify.models.goal.slack_parts`).

Examples
--------
>>> from kverify.geometry import pt, ORIGIN
>>> from kverify.algorithms.base import Snapshot
>>> s = Snapshot(robots=(ORIGIN, pt(2, 0)), me=0, fixed=(pt(1, 0), pt(-5, 0)), k=2)
>>> algo_slack(s).reason
'final with slack robots (Section 3.7.2): terminate'
"""

from __future__ import annotations

from ..readings import Readings
from .base import Plan, Snapshot
from ..models.goal import is_final_slack
from .algorithm_one_axis import make_view, one_axis_step

__all__ = ["algo_slack"]


def algo_slack(s: Snapshot, readings: Readings = Readings()) -> Plan:
    """AlgoSlack: stay when final with slack robots, else one step of AlgorithmOneAxis."""
    v = make_view(s, readings)
    if v.rho is None:
        return Plan.stay("rho undefined (a single fixed point on the y-axis): stay")
    if is_final_slack(v.F, v.R, v.k, v.rho):
        return Plan.stay("final with slack robots (Section 3.7.2): terminate")
    return one_axis_step(v)
