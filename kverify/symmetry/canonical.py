"""Canonical forms of configurations up to isometry (or similarity), without square roots.

Two configurations get equal forms exactly when an isometry (resp. a similarity) of the plane maps
robots to robots (with their lights), fixed points to fixed points, and their ``k`` agree. The
enumerator and the model checker merge equivalent states with it (Section 4.2: "Equivalent
robots are indistinguishable by any algorithm").

Method (``/work/shared/NOTES.md``, "A canonical form without square roots"): take the centroid
``c`` of all points (fixed by every isometry between the two sets), and the *reference set*: the
points farthest from ``c`` having the smallest colour among those (an isometry-invariant set).
For every reference vector ``u`` and each orientation ``s = +-1``, write every point ``v`` (relative
to ``c``) as the pair ``(u . v, s (u x v))`` with its colour, sorted; the form is the smallest
such tuple, together with ``|u|^2``. Since ``v = ((u.v) u + (u x v) u_perp) / |u|^2``, the pairs
and ``|u|^2`` determine the points up to the isometry taking ``u`` to the x-axis; conversely an
isometry maps reference sets onto each other. For similarity the pairs are divided by ``|u|^2``.

Examples
--------
>>> from kverify.configuration import Configuration
>>> from kverify.geometry import pt
>>> a = Configuration(robots=(pt(0, 0), pt(0, 5)), fixed=(pt(-5, 5),), k=1)
>>> b = Configuration(robots=(pt(0, 0), pt(3, 4)), fixed=(pt(-1, 7),), k=1)   # a, rotated
>>> canonical_form(a) == canonical_form(b)
True
>>> canonical_form(a) == canonical_form(b.with_robots((pt(0, 0), pt(4, 3))))
False
"""

from __future__ import annotations

from typing import Hashable

from ..configuration import Configuration
from ..numbers import Real, sign

__all__ = ["canonical_form", "colour_codes"]


def colour_codes(c: Configuration) -> list[tuple[int, str]]:
    """Comparable colours of ``robots + fixed``: ``(0, light)`` and ``(1, '')``."""
    lights = c.lights if c.lights is not None else ("",) * c.n
    return [(0, lights[i]) for i in range(c.n)] + [(1, "")] * c.m


def _relative(c: Configuration) -> tuple[list[Real], list[Real]]:
    pts = c.robots + c.fixed
    total = len(pts)
    cx = sum((p.x for p in pts), start=0 * pts[0].x) / total
    cy = sum((p.y for p in pts), start=0 * pts[0].y) / total
    return [p.x - cx for p in pts], [p.y - cy for p in pts]


def _references(xs: list[Real], ys: list[Real], cols: list[tuple[int, str]]) -> list[int]:
    n2 = [x * x + y * y for x, y in zip(xs, ys)]
    top = max(n2)                          # exact comparisons (mpq or Alg)
    far = [i for i in range(len(n2)) if sign(n2[i] - top) == 0]
    low = min(cols[i] for i in far)
    return [i for i in far if cols[i] == low]


def _frame(xs: list[Real], ys: list[Real], cols: list[tuple[int, str]], r: int, orient: int,
           scale: Real | None) -> tuple[tuple[Real, Real, tuple[int, str]], ...]:
    ux, uy = xs[r], ys[r]
    rows = []
    for x, y, col in zip(xs, ys, cols):
        a, b = ux * x + uy * y, ux * y - uy * x
        if scale is not None:
            a, b = a / scale, b / scale
        rows.append((a, b if orient > 0 else -b, col))
    rows.sort()
    return tuple(rows)


def canonical_form(c: Configuration, similarity: bool = False) -> tuple[Hashable, ...]:
    """A hashable exact form, equal iff the configurations are congruent (resp. similar).

    Parameters
    ----------
    c
        The configuration; robots, fixed points, lights and ``k`` all count.
    similarity
        Compare up to similarities (isometries and scalings) instead of isometries.

    Notes
    -----
    For irrational coordinates the entries are :class:`~kverify.numbers.Alg` values (exact,
    hashable by minimal polynomial, slow); rational configurations stay on ``mpq``.
    """
    cols = colour_codes(c)
    head = ("similar" if similarity else "congruent", c.k, c.n, c.m)
    xs, ys = _relative(c)
    if all(sign(x) == 0 and sign(y) == 0 for x, y in zip(xs, ys)):
        return head + ("point", tuple(sorted(cols)))
    refs = _references(xs, ys, cols)
    n2 = xs[refs[0]] ** 2 + ys[refs[0]] ** 2
    scale = n2 if similarity else None
    best = min(_frame(xs, ys, cols, r, o, scale) for r in refs for o in (1, -1))
    return head + (None if similarity else n2, best)
