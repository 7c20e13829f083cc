"""AlgokEPF (Section 3.8.1): the k-EPF problem (k robots reach and remain at each fixed point).

*Property 1* (seed text lines ~1043-1047): every robot lies within ``rho`` of some fixed point,
and no fixed point has more than ``k`` robots within ``rho``. Algorithm ``A``: a robot ``r_i`` with
``0 < d(r_i, f_j) <= rho`` moves along ``r_i f_j`` to ``f_j``. AlgokEPF: if Property 1 holds,
execute ``A``, else AlgorithmOneAxis. Multiplicity points are created only on fixed points; the
engine accepts them there for this algorithm (``allows_multiplicity_at_fixed``).

"Within rho" is read as ``d <= rho`` (robots on the circles qualify, as they must for a final
configuration of Section 3.2.1 to satisfy Property 1).

Examples
--------
>>> from kverify.geometry import pt, ORIGIN
>>> from kverify.algorithms.base import Snapshot
>>> s = Snapshot(robots=(ORIGIN, pt(-6, 0)), me=0, fixed=(pt(1, 0), pt(-5, 0)), k=1)
>>> p = algo_kepf(s); p.choices[0].dest, p.reason
(Point(1, 0), 'Property 1 holds (Section 3.8.1): algorithm A, straight to f_j')
"""

from __future__ import annotations

from ..geometry import norm2
from ..numbers import sign
from ..readings import Readings
from .base import Plan, Snapshot
from .algorithm_one_axis import algorithm_one_axis, make_view

__all__ = ["property_1", "algo_kepf"]

allows_multiplicity_at_fixed = True


def property_1(v) -> bool:
    """Property 1 of Section 3.8.1 (``d <= rho``), counting robots with multiplicity."""
    r2 = v.rho * v.rho
    near = [[i for i, r in enumerate(v.R) if sign(norm2(r - f) - r2) <= 0] for f in v.F]
    if any(len(x) > v.k for x in near):
        return False
    covered = {i for x in near for i in x}
    return len(covered) == len(v.R)


def algo_kepf(s: Snapshot, readings: Readings = Readings()) -> Plan:
    """AlgokEPF: algorithm ``A`` under Property 1, else AlgorithmOneAxis."""
    v = make_view(s, readings)
    if v.rho is None:
        return Plan.stay("rho undefined (a single fixed point on the y-axis): stay")
    if not property_1(v):
        return algorithm_one_axis(s, readings)
    me, r2 = v.R[v.me], v.rho * v.rho
    for f in v.F:
        d2 = norm2(me - f)
        if sign(d2) > 0 and sign(d2 - r2) <= 0:
            return Plan.move([f - me], "Property 1 holds (Section 3.8.1): algorithm A, "
                                       "straight to f_j")
    return Plan.stay("Property 1 holds (Section 3.8.1): at a fixed point, stay")
