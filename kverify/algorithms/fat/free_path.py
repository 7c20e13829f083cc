"""Free path (Definition 6.4.1, Section 6.4, seed lines ~2519-2524).

"Let p be the destination point computed by R_j. Let q be the point such that p in R_j(t)q and
d(p, q) = 1. The rectangular strip ABCD between R_j(t) and q having width of two units is denoted
by R(R_j(t)q). If there is no R_i in R such that U_i(t) intersects R(R_j(t)q), then R(R_j(t)q) is
said to be empty. ... If R(R_j(t)q) is empty, then R_j is said to have a free path for movement
towards p."

* :func:`strip_end` -- the far end of the strip written ``R(R_j X)`` for a named point ``X``
  (reading ``fat.strip``: 1 beyond ``X``, Definition 6.4.1, or ``X`` itself; or the disk swept
  from ``R_j`` to ``X``).
* :func:`strip_robots` -- the robots ``R_i`` (``i`` not in ``exclude``) whose unit disk intersects
  the strip (reading ``fat.intersects``: interiors, or closed sets).
* :func:`strip_empty`, :func:`free_path` -- the definition.

All exact (:mod:`kverify.geometry.strips`); the unit is shared (l.2448).

Examples
--------
>>> from kverify.geometry import pt
>>> from kverify.numbers import Q
>>> from kverify.readings import Readings
>>> R = (pt(0, 0), pt(0, Q(-7, 2)), pt(3, -1))
>>> strip_robots(R, pt(0, 0), pt(0, -2), Readings(), exclude=(0,))
(1,)
>>> strip_robots(R, pt(0, 0), pt(0, -2), Readings().set("fat.strip", "destination"), (0,))
()
>>> free_path(R, 0, pt(0, -2), Readings())
False
"""

from __future__ import annotations

from typing import Sequence

from ...geometry import Point, norm2
from ...geometry.strips import capsule_disk_sign, disk_meets_strip
from ...numbers import sign, sqrt
from ...readings import Readings

__all__ = ["strip_end", "strip_robots", "strip_empty", "free_path"]


def strip_end(a: Point, x: Point, readings: Readings) -> Point:
    """The far end of ``R(a x)``: ``q`` with ``x`` on ``aq`` and ``d(x, q) = 1`` (reading
    ``fat.strip = plus-one``), or ``x`` (``destination``, ``swept``). ``a = x`` gives ``x``."""
    if readings.get("fat.strip") in ("destination", "swept"):
        return x
    d = x - a
    dd = norm2(d)
    if sign(dd) == 0:
        return x
    return x + d / sqrt(dd)


def strip_robots(R: Sequence[Point], a: Point, x: Point, readings: Readings,
                 exclude: Sequence[int] = ()) -> tuple[int, ...]:
    """Indices of the robots (not in ``exclude``) whose unit disk intersects ``R(a x)``.

    Under ``fat.strip = swept`` the region is the disk swept from ``a`` to ``x`` (the strip up to
    ``x`` and the unit disk at ``x``): a disk meets it iff its centre is within 2 of the segment.
    """
    closed = readings.get("fat.intersects") == "closed"
    if readings.get("fat.strip") == "swept":
        return tuple(i for i, c in enumerate(R) if i not in exclude
                     and (capsule_disk_sign(c, a, x) <= 0 if closed
                          else capsule_disk_sign(c, a, x) < 0))
    q = strip_end(a, x, readings)
    return tuple(i for i, c in enumerate(R) if i not in exclude
                 and disk_meets_strip(c, a, q, closed))


def strip_empty(R: Sequence[Point], a: Point, x: Point, readings: Readings,
                exclude: Sequence[int] = ()) -> bool:
    """``R(a x)`` is empty: no disk of a robot outside ``exclude`` intersects it."""
    return not strip_robots(R, a, x, readings, exclude)


def free_path(R: Sequence[Point], j: int, p: Point, readings: Readings) -> bool:
    """Definition 6.4.1: ``R_j`` has a free path towards ``p`` (its own disk excluded)."""
    return strip_empty(R, R[j], p, readings, (j,))
