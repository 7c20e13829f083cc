"""The automorphism group of a coloured point set, as exact witness objects (Section 4.2).

"An automorphism of C(t) is an isometry from R^2 to R^2 that maps R(t) to R(t) and F to F"
(Section 4.2, seed line 1133). This module holds the result type :class:`SymmetryGroup` and the
helpers shared by the two engines that compute it: the fast one
(:mod:`kverify.symmetry.automorphisms`, Atallah-style string matching) and the brute-force reference
(:mod:`kverify.symmetry.brute`).

Points may coincide only when their colours differ (a robot standing on a fixed point); such
points are merged into one *site* whose colour is the sorted tuple of their colours. Orbits are
reported per input index.

Examples
--------
>>> from kverify.geometry import pt
>>> from kverify.symmetry import automorphism_group
>>> g = automorphism_group([pt(1, 0), pt(0, 1), pt(-1, 0), pt(0, -1)])
>>> g.order, g.rotation_order, g.kind
(8, 4, 'dihedral')
>>> all(sorted(map(tuple, (e.apply(p) for p in g.points))) ==
...     sorted(map(tuple, g.points)) for e in g.elements())
True
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cmp_to_key
from typing import Hashable, Sequence

from ..geometry import Isometry, Point, angle_cmp, centroid, half_plane
from ..numbers import Q, Real, known_rational, sign

__all__ = ["Axis", "SymmetryGroup", "Sites", "make_sites", "axis_of", "assemble",
           "infinite_group"]


@dataclass(frozen=True)
class Axis:
    """A line of symmetry: it passes through ``point`` with ``direction`` (exact, nonzero).

    The direction is canonical: for the reflection with linear part ``[[a, b], [b, -a]]`` it is
    ``(1, t)`` with ``t = b / (1 + a)`` (the tangent of the axis angle), as a primitive integer
    vector when ``t`` is rational, or ``(0, 1)`` when ``a = -1``; turned into the half-plane of
    angles ``[0, pi)``. So both engines produce equal axes for equal reflections.
    """

    point: Point
    direction: Point


@dataclass(frozen=True)
class Sites:
    """Distinct positions with merged colours, and the map from input indices to sites."""

    points: tuple[Point, ...]
    colours: tuple[tuple[Hashable, ...], ...]
    members: tuple[tuple[tuple[Hashable, int], ...], ...]   # per site: (colour, input index)
    site_of: tuple[int, ...]                                  # input index -> site


def _colour_key(c: Hashable) -> str:
    return repr(c)


def make_sites(points: Sequence[Point], colours: Sequence[Hashable] | None) -> Sites:
    """Merge coincident points; raise ValueError when two coincide with the same colour."""
    cols = list(colours) if colours is not None else [None] * len(points)
    if len(cols) != len(points):
        raise ValueError(f"colours: {len(cols)} colours for {len(points)} points")
    # the points themselves: exact equality, and a hash by floor(2**16 x), floor(2**16 y)
    # (coarse_key) that never computes a minimal polynomial (a bare coordinate beyond the tower
    # of square roots hashes by its minimal polynomial: minutes of resultants on a long
    # delta = 1 run of AlgorithmNoAxis)
    keys = list(points)
    if len(set(keys)) == len(keys):          # fast path: all positions distinct
        return Sites(tuple(points), tuple((col,) for col in cols),
                     tuple(((col, i),) for i, col in enumerate(cols)), tuple(range(len(cols))))
    index: dict[Point, int] = {}
    members: list[list[tuple[Hashable, int]]] = []
    pts: list[Point] = []
    site_of: list[int] = []
    for i, (p, col, key) in enumerate(zip(points, cols, keys)):
        s = index.get(key)
        if s is None:
            s = index[key] = len(members)
            members.append([(col, i)])
            pts.append(p)
        elif any(c == col for c, _ in members[s]):
            raise ValueError(f"points[{i}] coincides with another point of the same colour")
        else:
            members[s].append((col, i))
            members[s].sort(key=lambda ci: _colour_key(ci[0]))
        site_of.append(s)
    return Sites(tuple(pts), tuple(tuple(c for c, _ in ms) for ms in members),
                 tuple(tuple(ms) for ms in members), tuple(site_of))


def axis_of(g: Isometry, centre: Point) -> Axis:
    """The line of symmetry of the reflection ``g`` (which fixes ``centre``)."""
    a, b = g.a, g.b
    if sign(1 + a) == 0:
        return Axis(centre, Point(Q(0), Q(1)))
    t = b / (1 + a)                       # tan of the axis angle
    # a rational slope gives an integer direction when that is known cheaply; otherwise
    # (1, t), the same line (to_rational would compute the minimal polynomial of t, minutes
    # of resultants for a slope beyond the tower of square roots)
    tq = known_rational(t)
    d = Point(Q(tq.denominator), Q(tq.numerator)) if tq is not None else Point(Q(1), t)
    return Axis(centre, -d if half_plane(d) == 1 else d)


def _rot_key(g: Isometry) -> Point:
    return Point(g.a, g.c)


def _sorted_rotations(rots: Sequence[Isometry]) -> tuple[Isometry, ...]:
    return tuple(sorted(rots, key=lambda g: cmp_to_key(angle_cmp)(_rot_key(g))))


def _sorted_reflections(refs: Sequence[Isometry], centre: Point
                        ) -> tuple[tuple[Isometry, ...], tuple[Axis, ...]]:
    pairs = [(axis_of(g, centre), g) for g in refs]
    pairs.sort(key=lambda ag: cmp_to_key(angle_cmp)(ag[0].direction))
    return tuple(g for _, g in pairs), tuple(a for a, _ in pairs)


@dataclass(frozen=True)
class SymmetryGroup:
    """The automorphism group of a coloured point set, with every element as an exact witness.

    ``rotations`` holds every rotation including the identity, by increasing angle in
    ``[0, 2 pi)``; ``reflections`` one element per line of symmetry, ordered like ``axes`` (by
    the angle of the axis direction in ``[0, pi)``). ``order = len(rotations) +
    len(reflections)`` and ``rotation_order = len(rotations)`` (the symmetricity).

    Notes
    -----
    A set with at most one distinct position has the infinite group O(2) (every rotation about
    the point and every line through it). It is reported with ``kind = 'infinite'``,
    ``order = rotation_order = 0``, ``rotations = (identity,)``, no reflections and one orbit
    per site; see ``docs/interpretations.md`` ("4.2 infinite automorphism groups").
    """

    order: int
    rotation_order: int
    centre: Point | None
    rotations: tuple[Isometry, ...]
    reflections: tuple[Isometry, ...]
    axes: tuple[Axis, ...]
    kind: str
    orbits: tuple[tuple[int, ...], ...]
    points: tuple[Point, ...] = field(default=(), repr=False, compare=False)
    colours: tuple[Hashable, ...] = field(default=(), repr=False, compare=False)

    def elements(self) -> tuple[Isometry, ...]:
        """All group elements: the rotations, then the reflections."""
        return self.rotations + self.reflections

    def is_trivial(self) -> bool:
        """True when the only automorphism is the identity (an asymmetric set)."""
        return self.order == 1

    def is_infinite(self) -> bool:
        """True for the group O(2) of a set with at most one distinct position."""
        return self.kind == "infinite"

    def orbit_of(self, i: int) -> tuple[int, ...]:
        """The orbit (input indices, sorted) containing index ``i``."""
        for orb in self.orbits:
            if i in orb:
                return orb
        raise IndexError(f"index {i} out of range")

    def permutation(self, g: Isometry) -> tuple[int, ...]:
        """Where ``g`` sends each input index (``g`` must be an element of the group)."""
        where = {(p, col): i for i, (p, col) in enumerate(zip(self.points, self.colours))}
        out = []
        for p, col in zip(self.points, self.colours):
            j = where.get((g.apply(p), col))
            if j is None:
                raise ValueError("g does not map the point set onto itself")
            out.append(j)
        return tuple(out)

    def stabilizer(self, i: int) -> tuple[Isometry, ...]:
        """The elements fixing point ``i`` (for the infinite group: the listed elements)."""
        p = self.points[i]
        return tuple(g for g in self.elements() if g.apply(p) == p)


def _orbits(n: int, perms: Sequence[Sequence[int]]) -> tuple[tuple[int, ...], ...]:
    parent = list(range(n))

    def find(x: int) -> int:
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    for perm in perms:
        for i, j in enumerate(perm):
            ri, rj = find(i), find(j)
            if ri != rj:
                parent[max(ri, rj)] = min(ri, rj)
    groups: dict[int, list[int]] = {}
    for i in range(n):
        groups.setdefault(find(i), []).append(i)
    return tuple(sorted(tuple(g) for g in groups.values()))


def lift_site_perm(sites: Sites, site_perm: Sequence[int]) -> list[int]:
    """Turn a permutation of sites into one of input indices (colours travel with points)."""
    out = [0] * len(sites.site_of)
    for s, t in enumerate(site_perm):
        target = dict(sites.members[t])
        for col, i in sites.members[s]:
            out[i] = target[col]
    return out


def assemble(points: Sequence[Point], colours: Sequence[Hashable] | None, centre: Point,
             rotations: Sequence[Isometry], reflections: Sequence[Isometry],
             index_perms: Sequence[Sequence[int]],
             orbits: tuple[tuple[int, ...], ...] | None = None) -> SymmetryGroup:
    """Build a :class:`SymmetryGroup` from its elements and generating index permutations
    (or from ``orbits`` already computed)."""
    rots = _sorted_rotations(rotations)
    refs, axes = _sorted_reflections(reflections, centre)
    order = len(rots) + len(refs)
    kind = "trivial" if order == 1 else ("dihedral" if refs else "cyclic")
    cols = tuple(colours) if colours is not None else (None,) * len(points)
    return SymmetryGroup(order, len(rots), centre, rots, refs, axes, kind,
                         orbits if orbits is not None else _orbits(len(points), index_perms),
                         tuple(points), cols)


def infinite_group(points: Sequence[Point], colours: Sequence[Hashable] | None,
                   sites: Sites) -> SymmetryGroup:
    """The group O(2) of a set with at most one distinct position (see the class Notes)."""
    from ..geometry import identity

    centre = centroid(list(points)) if points else None
    cols = tuple(colours) if colours is not None else (None,) * len(points)
    orbits = tuple((i,) for i in range(len(points)))   # one site: colours tell points apart
    return SymmetryGroup(0, 0, centre, (identity(),), (), (), "infinite", orbits,
                         tuple(points), cols)
