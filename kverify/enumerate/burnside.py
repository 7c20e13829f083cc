"""Independent class counts by Burnside's lemma (the check of the enumerator's ``box``/``grid`` modes).

``box`` mode counts the orbits of the patch group ``G`` (D4 on the square, D2 on the rhombus) on
placements inside the patch. By Burnside's lemma the number of orbits is the mean, over
``g in G``, of the number of placements fixed by ``g``; a placement is fixed by ``g`` exactly when
each cycle of ``g`` on the cells is monochromatic (empty, robots, fixed points, or both when robots
may stand on fixed points), so ``fix(g)`` is a coefficient of the cycle-index polynomial, computed
here by dynamic programming over the cycles.

``grid`` mode counts the orbits of ``G`` on *translation classes* of placements that fit in the
patch (``g . [X] = [g X]``, a well defined action because ``g (X + t) = g X + g_lin t``). A class
``[X]`` is fixed by ``g`` iff ``g X = X + t`` for some ``t``; the isometry ``x -> g x - t`` then
maps ``X`` onto itself and therefore its bounding box ``B`` (``w x h`` cells) onto itself, so it is
the symmetry ``g_B`` of ``B`` with the linear part of ``g``. Hence

``fix(g) = sum over boxes B = [0, w) x [0, h) that g_lin maps onto a translate of themselves of
E(g_B, B)``,

where ``E`` counts the ``g_B``-invariant placements whose bounding box is exactly ``B``: by
inclusion-exclusion over the set ``S`` of sides of ``B`` that are *not* touched,
``E = sum_S (-1)^|S| inv(g_B, B minus S)``, and ``inv(g_B, U)`` (invariant placements inside
``U``) equals the cycle-index count on the largest ``g_B``-invariant subset of ``U``.

Nothing here enumerates placements: the counts are independent of :mod:`.orderly`.

Examples
--------
>>> from kverify.enumerate.lattice import SQUARE
>>> burnside_count(SQUARE, 6, 2, 1, "grid")
527
>>> burnside_count(SQUARE, 3, 1, 1, "box")   # (72 + 4 reflections x 6) / 8
12
"""

from __future__ import annotations

from itertools import combinations
from typing import Callable, Iterable

from ..errors import InputError
from .lattice import Cell, Lattice

__all__ = ["burnside_count", "fixed_counts", "cycle_colourings"]

_Map = Callable[[int, int], Cell]


def cycle_colourings(cycle_lengths: Iterable[int], n: int, m: int, on_fixed: bool) -> int:
    """Colourings with ``n`` robot cells and ``m`` fixed cells, constant on each cycle.

    A cycle of length ``L`` is empty, all robots (``L`` robots), all fixed points, or (when
    ``on_fixed``) robots standing on fixed points (``L`` of each).
    """
    dp: dict[tuple[int, int], int] = {(0, 0): 1}
    for length in cycle_lengths:
        nxt: dict[tuple[int, int], int] = {}
        for (r, f), ways in dp.items():
            options = [(0, 0), (length, 0), (0, length)] + ([(length, length)] if on_fixed else [])
            for dr, df in options:
                key = (r + dr, f + df)
                if key[0] <= n and key[1] <= m:
                    nxt[key] = nxt.get(key, 0) + ways
        dp = nxt
    return dp.get((n, m), 0)


def _linear_maps(lat: Lattice) -> list[tuple[str, Callable[[int, int, int, int], Cell]]]:
    """The patch group as functions ``(a, b, w, h) -> image`` on the box ``[0, w) x [0, h)``.

    Each is the symmetry of the box with the given linear part; the box must satisfy the
    compatibility condition returned by :func:`_compatible`.
    """
    if lat.t == 0:
        return [("id", lambda a, b, w, h: (a, b)),
                ("rot90", lambda a, b, w, h: (h - 1 - b, a)),
                ("rot180", lambda a, b, w, h: (w - 1 - a, h - 1 - b)),
                ("rot270", lambda a, b, w, h: (b, w - 1 - a)),
                ("diag", lambda a, b, w, h: (b, a)),
                ("flip-a", lambda a, b, w, h: (w - 1 - a, b)),
                ("anti", lambda a, b, w, h: (h - 1 - b, w - 1 - a)),
                ("flip-b", lambda a, b, w, h: (a, h - 1 - b))]
    return [("id", lambda a, b, w, h: (a, b)),
            ("swap", lambda a, b, w, h: (b, a)),
            ("rot180", lambda a, b, w, h: (w - 1 - a, h - 1 - b)),
            ("anti", lambda a, b, w, h: (h - 1 - b, w - 1 - a))]


def _compatible(name: str, w: int, h: int) -> bool:
    """Whether the map keeps the shape of a ``w x h`` box (maps it onto a translate)."""
    return name in ("id", "rot180", "flip-a", "flip-b") or w == h


def _cycles(cells: set[Cell], f: Callable[[int, int], Cell]) -> list[int]:
    """Cycle lengths of ``f`` on an invariant cell set."""
    seen: set[Cell] = set()
    out = []
    for c in sorted(cells):
        if c in seen:
            continue
        length, x = 0, c
        while x not in seen:
            seen.add(x)
            length += 1
            x = f(*x)
        out.append(length)
    return out


def _invariant_core(cells: set[Cell], f: Callable[[int, int], Cell]) -> set[Cell]:
    """The largest subset of ``cells`` that ``f`` (a permutation of a superset) maps onto itself."""
    core = set(cells)
    changed = True
    while changed:
        changed = False
        for c in list(core):
            if f(*c) not in core:
                core.discard(c)
                changed = True
    return core


def _exact_box(f: Callable[[int, int], Cell], w: int, h: int, n: int, m: int,
               on_fixed: bool) -> int:
    """Invariant placements whose bounding box is exactly ``[0, w) x [0, h)``."""
    box = {(a, b) for a in range(w) for b in range(h)}
    sides = [{c for c in box if c[0] == 0}, {c for c in box if c[0] == w - 1},
             {c for c in box if c[1] == 0}, {c for c in box if c[1] == h - 1}]
    total = 0
    for size in range(5):
        for subset in combinations(range(4), size):
            region = box.difference(*[sides[i] for i in subset])
            core = _invariant_core(region, f)
            total += (-1) ** size * cycle_colourings(_cycles(core, f), n, m, on_fixed)
    return total


def fixed_counts(lat: Lattice, s: int, n: int, m: int, mode: str,
                 on_fixed: bool = False) -> dict[str, int]:
    """``fix(g)`` for every element ``g`` of the patch group (Burnside's lemma)."""
    out = {}
    for name, g in _linear_maps(lat):
        if mode == "box":
            f = (lambda g_: lambda a, b: g_(a, b, s, s))(g)
            cells = {(a, b) for a in range(s) for b in range(s)}
            out[name] = cycle_colourings(_cycles(cells, f), n, m, on_fixed)
        elif mode == "grid":
            out[name] = sum(_exact_box((lambda g_, w_, h_: lambda a, b: g_(a, b, w_, h_))(g, w, h),
                                       w, h, n, m, on_fixed)
                            for w in range(1, s + 1) for h in range(1, s + 1)
                            if _compatible(name, w, h))
        else:
            raise InputError(None, "mode", f"Burnside counts exist for box and grid, not {mode!r}")
    return out


def burnside_count(lat: Lattice, s: int, n: int, m: int, mode: str = "grid",
                   on_fixed: bool = False) -> int:
    """The number of orbits (``box`` or ``grid`` mode) by Burnside's lemma."""
    fixes = fixed_counts(lat, s, n, m, mode, on_fixed)
    total = sum(fixes.values())
    if total % len(fixes):
        raise ArithmeticError(f"Burnside sum {total} not divisible by |G| = {len(fixes)}")
    return total // len(fixes)
