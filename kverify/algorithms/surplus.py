"""AlgoSurplus (Section 3.6.2): k-circle formation with ``n > km`` robots.

"If the current configuration is not a *final with surplus* robots, then the robots will execute
AlgorithmOneAxis. Else terminate." (seed text lines ~952-956). A final configuration with surplus
robots has pairwise disjoint circles, each with exactly k robots at distinct positions; the
``n - km`` surplus robots may be anywhere else.

Examples
--------
>>> from kverify.geometry import pt, ORIGIN
>>> from kverify.algorithms.base import Snapshot
>>> s = Snapshot(robots=(ORIGIN, pt(-6, 0), pt(-2, 7)), me=2, fixed=(pt(1, 0), pt(-5, 0)), k=1)
>>> algo_surplus(s).reason
'final with surplus robots (Section 3.6.2): terminate'
"""

from __future__ import annotations

from ..readings import Readings
from .base import Plan, Snapshot
from ..models.goal import is_final_surplus
from .algorithm_one_axis import make_view, one_axis_step

__all__ = ["algo_surplus"]


def algo_surplus(s: Snapshot, readings: Readings = Readings()) -> Plan:
    """AlgoSurplus: stay when final with surplus robots, else one step of AlgorithmOneAxis."""
    v = make_view(s, readings)
    if v.rho is None:
        return Plan.stay("rho undefined (a single fixed point on the y-axis): stay")
    if is_final_surplus(v.F, v.R, v.k, v.rho):
        return Plan.stay("final with surplus robots (Section 3.6.2): terminate")
    return one_axis_step(v)
