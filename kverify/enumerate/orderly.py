"""Orderly generation of placements on a patch, one per class, without global memory.

A *placement* is a pair ``X = (R, F)`` of sorted tuples of cell codes (see
:mod:`kverify.enumerate.lattice`): ``n`` robot cells and ``m`` fixed-point cells, disjoint unless
robots may stand on fixed points. Placements are ordered as Python tuples ``(R, F)``. Three
equivalences are enumerated, each by accepting exactly the *smallest* placement of every class:

``box``
    orbits of the patch group (D4 on the square, D2 on the rhombus) acting on placements in the
    patch; no translations.
``grid``
    orbits of the patch group together with lattice translations: ``X ~ Y`` when
    ``Y = g X + t`` stays in the patch. The smallest member is *normalized* (its minimum ``a`` and
    minimum ``b`` are 0).
``congruence``
    congruence under every isometry of the plane (translations, rotations, reflections,
    Section 4.2 of the thesis, seed line 1131), colours kept: robots to robots, fixed points to
    fixed points. The smallest member is normalized and grid-minimal.

Correctness (the proof is in ``docs/exhaustive.md``): classes partition the placements, so the
minimum of each class is accepted exactly once. The test for a leaf ``X`` lists every normalized
patch placement congruent to ``X``: an isometry ``T`` with ``T(X)`` in the lattice is fixed by
the image of one pair ``p != q`` of ``X`` and its orientation; ``T(q) - T(p)`` is a lattice vector
``w`` with ``N(w) = N(q - p)``; so the candidates are the finitely many ``w`` of that norm, two
orientations each (:func:`congruent_images`). Pruning inside the tree uses only the patch group,
for which minimality is hereditary (deleting the largest robot of a robots-only prefix, or the
largest fixed point, keeps a minimal placement minimal), and the necessary condition that the
smallest member is normalized.

Examples
--------
>>> from kverify.enumerate.lattice import SQUARE
>>> sp = Spec(SQUARE, 3, 2, 1)
>>> sum(1 for _ in leaves(sp))
23
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from typing import Iterator

from ..errors import InputError
from .lattice import Cell, Lattice, LatticeMap, patch_group

__all__ = ["Spec", "Placement", "MODES", "leaves", "prefixes", "expand", "normalize",
           "is_box_min", "is_grid_min", "is_congruence_min", "congruent_images",
           "automorphisms", "aut_order", "MAX_SIDE"]

Placement = tuple[tuple[int, ...], tuple[int, ...]]
MODES = ("congruence", "grid", "box")
MAX_SIDE = 64


@dataclass(frozen=True)
class Spec:
    """What to enumerate: lattice, patch side ``s``, ``n`` robots, ``m`` fixed points, mode."""

    lattice: Lattice
    s: int
    n: int
    m: int
    mode: str = "congruence"
    allow_on_fixed: bool = False
    perms: tuple[tuple[int, ...], ...] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        _check_spec(self)
        object.__setattr__(self, "perms", tuple(patch_group(self.lattice, self.s)))

    @cached_property
    def cells(self) -> int:
        """Number of cells of the patch."""
        return self.s * self.s

    @property
    def size(self) -> int:
        """Length ``n + m`` of a complete placement sequence."""
        return self.n + self.m


def _check_spec(sp: Spec) -> None:
    for name, v, lo in (("grid", sp.s, 1), ("robots", sp.n, 0), ("fixed", sp.m, 1)):
        if isinstance(v, bool) or not isinstance(v, int) or v < lo:
            raise InputError(None, name, f"must be an integer >= {lo}, got {v!r}")
    if sp.s > MAX_SIDE:
        raise InputError(None, "grid", f"at most {MAX_SIDE}, got {sp.s}")
    if sp.mode not in MODES:
        raise InputError(None, "mode", f"unknown mode {sp.mode!r} (choose from {MODES})")
    cells = sp.s * sp.s
    if sp.m > cells or (sp.n > cells) or (not sp.allow_on_fixed and sp.n + sp.m > cells):
        raise InputError(None, "grid", f"{sp.s}x{sp.s} patch has only {cells} cells for "
                                       f"{sp.n} robots and {sp.m} fixed points")


# --------------------------------------------------------------------------- patch group

def _img(perm: tuple[int, ...], xs: tuple[int, ...]) -> tuple[int, ...]:
    return tuple(sorted([perm[i] for i in xs]))


def normalize(x: Placement, s: int) -> Placement:
    """Translate a placement so that its minimum ``a`` and minimum ``b`` are 0."""
    r, f = x
    allc = r + f
    shift = min(allc) // s * s + min(i % s for i in allc)
    if shift == 0:
        return x
    return tuple(i - shift for i in r), tuple(i - shift for i in f)


def is_box_min(x: Placement, perms: tuple[tuple[int, ...], ...]) -> bool:
    """True if no patch-group image of ``x`` is smaller (mode ``box``)."""
    r, f = x
    for g in perms[1:]:
        y = (_img(g, r), _img(g, f))
        if y < x:
            return False
    return True


def is_grid_min(x: Placement, sp: Spec) -> bool:
    """True if ``x`` is normalized and no normalized patch-group image is smaller (``grid``)."""
    if normalize(x, sp.s) != x:
        return False
    r, f = x
    for g in sp.perms[1:]:
        if normalize((_img(g, r), _img(g, f)), sp.s) < x:
            return False
    return True


# --------------------------------------------------------------------------- congruence

def _points(x: Placement, s: int) -> tuple[list[Cell], list[Cell]]:
    return [divmod(i, s) for i in x[0]], [divmod(i, s) for i in x[1]]


def _distinct_points(r: list[Cell], f: list[Cell]) -> list[Cell]:
    seen: dict[Cell, None] = {}
    for c in r + f:
        seen.setdefault(c, None)
    return list(seen)


def _best_pair(lat: Lattice, pts: list[Cell]) -> tuple[Cell, Cell, int]:
    """The pair ``(p, q)`` whose squared distance has the fewest lattice vectors."""
    best: tuple[int, Cell, Cell, int] | None = None
    p0 = pts[0]
    for q in pts[1:]:
        d = lat.norm((q[0] - p0[0], q[1] - p0[1]))
        cnt = len(lat.vectors_of_norm(d))
        if best is None or cnt < best[0]:
            best = (cnt, p0, q, d)
            if cnt == len(lat.units()):
                break
    assert best is not None
    return best[1], best[2], best[3]


def _candidate_maps(lat: Lattice, v: Cell, d: int) -> Iterator[LatticeMap]:
    """Linear parts of isometries sending the vector ``v`` (norm ``d``) to lattice vectors."""
    vc = lat.conj(v)
    for w in lat.vectors_of_norm(d):
        yield LatticeMap(lat.mul(w, vc), False, d)
        yield LatticeMap(lat.mul(w, v), True, d)


def _map_placement(lat: Lattice, s: int, g: LatticeMap, p: Cell, r: list[Cell],
                   f: list[Cell]) -> Placement | None:
    """Normalized image of ``(r, f)`` under ``z -> g(z - p)``, or None if it leaves the patch."""
    got = _map_with_target(lat, s, g, p, r, f)
    return None if got is None else got[0]


def _map_with_target(lat: Lattice, s: int, g: LatticeMap, p: Cell, r: list[Cell],
                     f: list[Cell]) -> tuple[Placement, Cell] | None:
    """As :func:`_map_placement`, also returning the image of ``p`` after normalizing."""
    out = []
    for c in r + f:
        y = g.apply(lat, (c[0] - p[0], c[1] - p[1]))
        if y is None:
            return None
        out.append(y)
    amin = min(y[0] for y in out)
    bmin = min(y[1] for y in out)
    codes = []
    for a, b in out:
        a -= amin
        b -= bmin
        if a >= s or b >= s:
            return None
        codes.append(a * s + b)
    return (tuple(sorted(codes[:len(r)])), tuple(sorted(codes[len(r):]))), (-amin, -bmin)


def congruent_images(x: Placement, sp: Spec
                     ) -> Iterator[tuple[Placement, LatticeMap, Cell, Cell]]:
    """Every normalized patch placement congruent to ``x``, with its witness.

    Yields ``(y, g, p, p2)``: ``y`` is the image of ``x`` under the isometry
    ``z -> p2 + g(z - p)``. Every normalized patch placement congruent to ``x`` occurs at least
    once. With fewer than two distinct points, only the normalized placement is congruent.
    """
    lat, s = sp.lattice, sp.s
    r, f = _points(x, s)
    pts = _distinct_points(r, f)
    if len(pts) < 2:
        yield normalize(x, s), LatticeMap((1, 0), False, 1), pts[0], (0, 0)
        return
    p, q, d = _best_pair(lat, pts)
    for g in _candidate_maps(lat, (q[0] - p[0], q[1] - p[1]), d):
        got = _map_with_target(lat, s, g, p, r, f)
        if got is not None:
            yield got[0], g, p, got[1]


def is_congruence_min(x: Placement, sp: Spec) -> bool:
    """True if ``x`` is the smallest normalized patch placement congruent to it.

    Assumes ``x`` is grid-minimal (checked first, it is cheaper). On the square lattice, when the
    chosen pair's distance is *rigid* (its only lattice vectors are the 4 unit multiples of one),
    every candidate is a lattice automorphism, already covered by grid-minimality.
    """
    lat, s = sp.lattice, sp.s
    r, f = _points(x, s)
    pts = _distinct_points(r, f)
    if len(pts) < 2:
        return True
    p, q, d = _best_pair(lat, pts)
    nunits = len(lat.units())
    if lat.t == 0 and len(lat.vectors_of_norm(d)) == nunits:
        return True
    for g in _candidate_maps(lat, (q[0] - p[0], q[1] - p[1]), d):
        y = _map_placement(lat, s, g, p, r, f)
        if y is not None and y < x:
            return False
    return True


# --------------------------------------------------------------------------- automorphisms

def automorphisms(x: Placement, sp: Spec) -> list[tuple[LatticeMap, Cell, Cell]] | None:
    """All isometries of the plane mapping ``R`` to ``R`` and ``F`` to ``F`` (Aut(C), seed 1131).

    Each is ``(g, p, p2)``: ``z -> p2 + g(z - p)``. Returns None when the group is infinite (a
    single distinct point: every rotation about it is an automorphism).
    """
    lat, s = sp.lattice, sp.s
    r, f = _points(x, s)
    pts = _distinct_points(r, f)
    if len(pts) < 2:
        return None
    rs, fs = set(r), set(f)
    colour = {c: (c in rs) + 2 * (c in fs) for c in pts}
    p, q = pts[0], pts[1]
    v = (q[0] - p[0], q[1] - p[1])
    d = lat.norm(v)
    out = []
    for p2 in pts:
        if colour[p2] != colour[p]:
            continue
        for q2 in pts:
            if q2 == p2 or colour[q2] != colour[q]:
                continue
            w = (q2[0] - p2[0], q2[1] - p2[1])
            if lat.norm(w) != d:
                continue
            for g in (LatticeMap(lat.mul(w, lat.conj(v)), False, d),
                      LatticeMap(lat.mul(w, v), True, d)):
                if _maps_onto(lat, g, p, p2, pts, colour):
                    out.append((g, p, p2))
    return out


def _maps_onto(lat: Lattice, g: LatticeMap, p: Cell, p2: Cell, pts: list[Cell],
               colour: dict[Cell, int]) -> bool:
    for c in pts:
        y = g.apply(lat, (c[0] - p[0], c[1] - p[1]))
        if y is None:
            return False
        img = (y[0] + p2[0], y[1] + p2[1])
        if colour.get(img) != colour[c]:
            return False
    return True


def aut_order(x: Placement, sp: Spec) -> int | None:
    """``|Aut(C)|`` of the placement (None = infinite)."""
    a = automorphisms(x, sp)
    return None if a is None else len(a)


# --------------------------------------------------------------------------- the tree

def _children(prefix: tuple[int, ...], sp: Spec, stab: tuple[tuple[int, ...], ...] | None
              ) -> Iterator[tuple[int, ...]]:
    """The children of a tree node that survive pruning (hereditary patch-group minimality)."""
    j = len(prefix)
    n, s = sp.n, sp.s
    if j < n:  # a robot
        start = prefix[-1] + 1 if j else 0
        for c in range(start, sp.cells - (n - 1 - j)):
            r = prefix + (c,)
            if is_box_min((r, ()), sp.perms):
                yield r
        return
    r = prefix[:n]
    f = prefix[n:]
    start = f[-1] + 1 if f else 0
    rset = set(r)
    need_a0 = (sp.mode != "box" and not f and (not r or r[0] >= s))
    stop = s if need_a0 else sp.cells - (sp.m - 1 - len(f))
    for c in range(start, stop):
        if c in rset and not sp.allow_on_fixed:
            continue
        f2 = f + (c,)
        if _stab_min(r, f2, stab):
            yield r + f2


def _stab_min(r: tuple[int, ...], f: tuple[int, ...],
              stab: tuple[tuple[int, ...], ...] | None) -> bool:
    for g in stab or ():
        if _img(g, f) < f:
            return False
    return True


def _stabilizer(r: tuple[int, ...], sp: Spec) -> tuple[tuple[int, ...], ...]:
    return tuple(g for g in sp.perms[1:] if _img(g, r) == r)


def _accept(x: Placement, sp: Spec) -> bool:
    if sp.mode == "box":
        return True  # pruning already guarantees box-minimality
    if not is_grid_min(x, sp):
        return False
    return sp.mode == "grid" or is_congruence_min(x, sp)


def expand(prefix: tuple[int, ...], sp: Spec) -> Iterator[Placement]:
    """All accepted placements in the subtree below ``prefix`` (a node of :func:`prefixes`)."""
    stack = [prefix]
    n = sp.n
    # iterative depth-first search in increasing order: children are pushed reversed
    while stack:
        node = stack.pop()
        if len(node) == sp.size:
            x = (node[:n], node[n:])
            if _accept(x, sp):
                yield x
            continue
        stab = _stabilizer(node[:n], sp) if len(node) >= n else None
        kids = list(_children(node, sp, stab))
        kids.reverse()
        stack.extend(kids)


def prefixes(sp: Spec, depth: int) -> Iterator[tuple[int, ...]]:
    """The surviving tree nodes with ``depth`` cells, in generation order."""
    depth = min(depth, sp.size)
    stack: list[tuple[int, ...]] = [()]
    n = sp.n
    while stack:
        node = stack.pop()
        if len(node) == depth:
            yield node
            continue
        stab = _stabilizer(node[:n], sp) if len(node) >= n else None
        kids = list(_children(node, sp, stab))
        kids.reverse()
        stack.extend(kids)


def leaves(sp: Spec) -> Iterator[Placement]:
    """Every accepted placement (one per class of ``sp.mode``), in increasing order."""
    return expand((), sp)
