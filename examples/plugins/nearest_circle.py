"""A tiny user algorithm for kverify (see docs/plugins.md).

Every robot that is not yet on a circle ``C(f, rho)`` moves straight to the nearest point of the
circle around its nearest fixed point, unless that circle already has ``k`` robots. It is *not*
a correct k-circle formation algorithm (it ignores symmetry and collisions): it shows the
interface, and kverify's safety checks will report its collisions.

Run it with::

    kverify simulate CONFIG --algorithm examples.plugins.nearest_circle:go_to_nearest_circle
"""

from __future__ import annotations

from kverify.algorithms import Plan, Snapshot
from kverify.models.goal import circle_status
from kverify.geometry import ORIGIN, norm2
from kverify.geometry.constructions import project_to_circle
from kverify.geometry.radii import rho_one_axis
from kverify.numbers import sign

__all__ = ["go_to_nearest_circle"]


def go_to_nearest_circle(s: Snapshot) -> Plan:
    """Move to the nearest unsaturated circle's nearest point (local frame: I am at ORIGIN)."""
    rho = rho_one_axis(s.fixed)
    if rho is None:
        return Plan.stay("rho undefined")
    status = circle_status(s.fixed, s.robots, s.k, rho)
    if any(s.me in st.robots for st in status):
        return Plan.stay("already on a circle")
    open_ = [st.index for st in status if st.status == "unsaturated"]
    if not open_:
        return Plan.stay("every circle has k robots")
    j = min(open_, key=lambda i: norm2(s.fixed[i]))            # exact comparisons
    f = s.fixed[j]
    if sign(norm2(f)) == 0:
        return Plan.stay("standing on the fixed point")
    return Plan.move([project_to_circle(ORIGIN, f, rho)], "nearest unsaturated circle")
