"""Brute-force reference for the automorphism group (independent of the fast engine).

Every automorphism fixes the centroid ``c`` of the point set. Choose one site ``p0 != c``;
an isometry fixing ``c`` is determined by the image ``q`` of ``p0`` and by whether it keeps or
reverses orientation. So try, for every site ``q`` with the colour of ``p0`` and
``|q - c| = |p0 - c|``, the rotation about ``c`` taking ``p0`` to ``q`` (``cos = u.v/|u|^2``,
``sin = (u x v)/|u|^2``) and the reflection in the bisector of ``u`` and ``v``, and keep those
that map every site onto a site of the same colour (checked by exact hashing). ``O(N^2)``
exact work; used by the tests as the reference, never on large inputs.

Examples
--------
>>> from kverify.geometry import pt
>>> brute_force_group([pt(0, 0), pt(2, 0), pt(1, 1)]).order    # isosceles triangle
2
"""

from __future__ import annotations

from typing import Hashable, Sequence

from ..geometry import Isometry, Point, centroid, cross, dot, norm2, reflection, rotation
from ..numbers import sign
from .group import (SymmetryGroup, Sites, assemble, infinite_group, lift_site_perm,
                    make_sites)

__all__ = ["brute_force_group", "candidate_isometries"]


def candidate_isometries(c: Point, u: Point, v: Point) -> list[Isometry]:
    """The rotation and the reflection fixing ``c`` that send ``c + u`` to ``c + v``.

    Requires ``|u| = |v| > 0``.
    """
    n2 = norm2(u)
    rot = rotation(c, dot(u, v) / n2, cross(u, v) / n2)
    s = u + v
    d = s if (sign(s.x) != 0 or sign(s.y) != 0) else Point(-u.y, u.x)
    return [rot, reflection(c, d)]


def _site_perm(g: Isometry, sites: Sites, where: dict[Point, int]) -> list[int] | None:
    perm = []
    for p, col in zip(sites.points, sites.colours):
        j = where.get(g.apply(p))
        if j is None or sites.colours[j] != col:
            return None
        perm.append(j)
    return perm


def brute_force_group(points: Sequence[Point], colours: Sequence[Hashable] | None = None
                      ) -> SymmetryGroup:
    """The automorphism group by trying every candidate isometry (reference implementation).

    Parameters
    ----------
    points, colours
        As for :func:`kverify.symmetry.automorphism_group`.
    """
    sites = make_sites(points, colours)
    if len(sites.points) <= 1:
        return infinite_group(points, colours, sites)
    c = centroid(list(points))
    s0 = next(i for i, p in enumerate(sites.points) if p != c)
    u = sites.points[s0] - c
    n2u = norm2(u)
    where = {p: i for i, p in enumerate(sites.points)}
    rots: list[Isometry] = []
    refs: list[Isometry] = []
    perms: list[list[int]] = []
    for t, q in enumerate(sites.points):
        if sites.colours[t] != sites.colours[s0] or sign(norm2(q - c) - n2u) != 0:
            continue
        for g in candidate_isometries(c, u, q - c):
            perm = _site_perm(g, sites, where)
            if perm is not None:
                (refs if g.is_reflection() else rots).append(g)
                perms.append(lift_site_perm(sites, perm))
    return assemble(points, colours, c, rots, refs, perms)
