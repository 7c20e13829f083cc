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
from functools import cached_property, lru_cache
from typing import Iterator

from ..errors import InputError
from .lattice import Cell, Lattice, LatticeMap, patch_group

__all__ = ["Spec", "Placement", "MODES", "leaves", "prefixes", "expand", "normalize",
           "is_box_min", "is_grid_min", "is_congruence_min", "congruent_images",
           "automorphisms", "aut_order", "MAX_SIDE"]

Placement = tuple[tuple[int, ...], tuple[int, ...]]
_Mat = tuple[int, int, int, int, int]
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


def _candidate_maps(lat: Lattice, v: Cell, d: int) -> tuple[tuple[LatticeMap, _Mat], ...]:
    """Linear parts of isometries sending the vector ``v`` (norm ``d``) to lattice vectors.

    Each comes with its integer matrix in lattice coordinates (see :func:`_matrix`).
    """
    return _candidates_cached(lat, v, d)


@lru_cache(maxsize=65536)
def _candidates_cached(lat: Lattice, v: Cell, d: int) -> tuple[tuple[LatticeMap, _Mat], ...]:
    vc = lat.conj(v)
    out = []
    for w in lat.vectors_of_norm(d):
        for g in (LatticeMap(lat.mul(w, vc), False, d), LatticeMap(lat.mul(w, v), True, d)):
            out.append((g, _matrix(lat, g)))
    return tuple(out)


def _matrix(lat: Lattice, g: LatticeMap) -> _Mat:
    """``(m00, m01, m10, m11, den)``: ``g(a, b) = (m00 a + m01 b, m10 a + m11 b) / den``."""
    e1, e2 = (1, 0), (0, 1)
    if g.reflect:
        e1, e2 = lat.conj(e1), lat.conj(e2)
    c1, c2 = lat.mul(g.u, e1), lat.mul(g.u, e2)
    return (c1[0], c2[0], c1[1], c2[1], g.den)


def _apply_matrix(mat: _Mat, rel: list[Cell], nr: int, s: int
                  ) -> tuple[Placement, Cell] | None:
    """Normalized image of the relative points ``rel`` (robots first), or None.

    None when an image is not a lattice point or the image does not fit in the patch. Also
    returns the image of the origin of ``rel`` after normalizing.
    """
    m00, m01, m10, m11, den = mat
    xs, ys = [], []
    for a, b in rel:
        x = m00 * a + m01 * b
        y = m10 * a + m11 * b
        if den != 1:
            if x % den or y % den:
                return None
            x //= den
            y //= den
        xs.append(x)
        ys.append(y)
    amin, bmin = min(xs), min(ys)
    if max(xs) - amin >= s or max(ys) - bmin >= s:
        return None
    codes = [(x - amin) * s + (y - bmin) for x, y in zip(xs, ys)]
    return (tuple(sorted(codes[:nr])), tuple(sorted(codes[nr:]))), (-amin, -bmin)


def _relative(r: list[Cell], f: list[Cell], p: Cell) -> list[Cell]:
    return [(c[0] - p[0], c[1] - p[1]) for c in r + f]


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
    rel = _relative(r, f, p)
    for g, mat in _candidate_maps(lat, (q[0] - p[0], q[1] - p[1]), d):
        got = _apply_matrix(mat, rel, len(r), s)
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
    if lat.t == 0 and len(lat.vectors_of_norm(d)) == 4:
        return True
    rel = _relative(r, f, p)
    nr = len(r)
    for _, mat in _candidate_maps(lat, (q[0] - p[0], q[1] - p[1]), d):
        got = _apply_matrix(mat, rel, nr, s)
        if got is not None and got[0] < x:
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
