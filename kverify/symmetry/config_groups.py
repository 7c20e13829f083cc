"""Groups of configurations: ``Aut(C(t))`` over ``R u F`` and the group of ``F`` alone (Section 4.2).

Index ``i < n`` is robot ``r_i`` and index ``n + j`` is fixed point ``f_j``; colours are
``('r', light)`` (``light`` is None without lights or with ``lights=False``) and ``('f',)``.

Examples
--------
>>> from kverify.configuration import Configuration
>>> from kverify.geometry import pt
>>> c = Configuration(robots=(pt(1, 1), pt(-1, 1)), fixed=(pt(2, 0), pt(-2, 0)), k=1)
>>> g = configuration_group(c)
>>> g.order, orbit_labels(c, g)
(2, [['r0', 'r1'], ['f0', 'f1']])
>>> fixed_group(c).order
4
"""

from __future__ import annotations

from typing import Hashable

from ..configuration import Configuration
from ..geometry import Point
from .automorphisms import automorphism_group
from .group import SymmetryGroup

__all__ = ["configuration_colours", "configuration_group", "fixed_group", "orbit_labels",
           "label"]


def configuration_colours(c: Configuration, lights: bool = True) -> list[Hashable]:
    """Colours of ``robots + fixed``: ``('r', light)`` and ``('f',)``."""
    use = lights and c.lights is not None
    robots = [("r", c.lights[i] if use else None) for i in range(c.n)]  # type: ignore[index]
    return robots + [("f",)] * c.m


def configuration_group(c: Configuration, lights: bool = True) -> SymmetryGroup:
    """``Aut(C(t))``: isometries mapping ``R`` to ``R`` (same lights) and ``F`` to ``F``.

    Section 4.2, "Symmetry of a Configuration" (seed line 1133).
    """
    return automorphism_group(list(c.robots + c.fixed), configuration_colours(c, lights))


_FIXED_GROUPS: dict[tuple[Point, ...], SymmetryGroup] = {}


def fixed_group(c: Configuration) -> SymmetryGroup:
    """The automorphism group of ``F`` alone (indices ``j`` of ``c.fixed``), Section 4.2.2.

    Memoized on the exact fixed points (a robot's local frame changes them, a run does not:
    the Chapter 4 algorithm asks for it many times per snapshot); at most 4096 entries.
    """
    key = c.fixed
    hit = _FIXED_GROUPS.get(key)
    if hit is None:
        if len(_FIXED_GROUPS) >= 4096:
            _FIXED_GROUPS.clear()
        hit = _FIXED_GROUPS[key] = automorphism_group(list(c.fixed), None)
    return hit


def remember_fixed_group(fixed: tuple[Point, ...], group: SymmetryGroup) -> None:
    """Record ``group`` as :func:`fixed_group` of the fixed points ``fixed`` (a caller that
    obtained it another exact way, e.g. AlgorithmNoAxis translating a memoized group of the
    same ``F`` in another position: ``kverify.algorithms.no_axis.common``)."""
    if len(_FIXED_GROUPS) >= 4096:
        _FIXED_GROUPS.clear()
    _FIXED_GROUPS[fixed] = group


def label(c: Configuration, i: int) -> str:
    """``r<i>`` for ``i < n``, else ``f<i - n>``."""
    return f"r{i}" if i < c.n else f"f{i - c.n}"


def orbit_labels(c: Configuration, group: SymmetryGroup) -> list[list[str]]:
    """The orbits of a :func:`configuration_group` result as ``r<i>`` / ``f<j>`` labels.

    For a :func:`fixed_group` result (indices into ``F``) every label is ``f<j>``.
    """
    size = len(group.points)
    if size == c.m and size != c.n + c.m:
        return [[f"f{j}" for j in orb] for orb in group.orbits]
    return [[label(c, i) for i in orb] for orb in group.orbits]
