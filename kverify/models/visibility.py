"""Who sees whom: the visibility of the model (Sections 1.2.4, 5.2 and 6.2), exactly.

One definition, used by the engine's Look (:mod:`kverify.engine.snapshot`) and by the goal test
of opaque models (Section 5.2.2 asks ``VR_i(t) = n`` and ``VF_i(t) = m`` of every robot):

* unlimited visibility: every robot and fixed point is seen;
* obstructed (opaque point robots): robot ``j`` is hidden from ``i`` when another robot lies on
  the open segment ``r_i r_j``; with zero knowledge (Section 5.2) fixed points are hidden the
  same way, with complete knowledge they are always seen;
* fat robots (unit disks, Section 6.2) with obstructed visibility: ``j`` is hidden when the open
  segment between the centres meets the open unit disk of a third robot.

Layer 3 (models).

Examples
--------
>>> from kverify.geometry import pt
>>> R = [pt(0, 0), pt(1, 0), pt(2, 0)]
>>> [j for j in range(3) if visible(R, 0, j, "obstructed", False)]
[0, 1]
>>> mutually_visible(R, [pt(5, 5)], "obstructed", "full", False)
False
"""

from __future__ import annotations

from typing import Sequence

from ..geometry import Point, cross, dot, norm2, on_segment
from ..numbers import Real, sign

__all__ = ["segment_meets_open_disk", "visible", "fixed_visible", "mutually_visible"]


def _strictly_between(p: Point, a: Point, b: Point) -> bool:
    return on_segment(p, a, b) and not (p == a) and not (p == b)


def segment_meets_open_disk(a: Point, b: Point, c: Point, r2: Real) -> bool:
    """True when the open segment ``ab`` meets the open disk of centre ``c``, radius^2 ``r2``.

    Only the part of the segment whose nearest point to ``c`` is interior counts (an endpoint
    inside the disk is the robot itself, or a fixed point under a robot).
    """
    d = b - a
    dd = norm2(d)
    w = c - a
    t = dot(w, d)
    if sign(t) <= 0 or sign(t - dd) >= 0:   # nearest point is an endpoint (open segment)
        return False
    cr = cross(d, w)
    return sign(cr * cr - r2 * dd) < 0       # squared distance to the line < r2


def _blocks(c: Point, a: Point, b: Point, fat: bool) -> bool:
    return segment_meets_open_disk(a, b, c, 1) if fat else _strictly_between(c, a, b)


def visible(robots: Sequence[Point], i: int, j: int, visibility: str, fat: bool) -> bool:
    """Can robot ``i`` see robot ``j``? (always itself)"""
    if i == j or visibility == "unlimited":
        return True
    a, b = robots[i], robots[j]
    return not any(_blocks(c, a, b, fat) for k, c in enumerate(robots) if k not in (i, j))


def fixed_visible(robots: Sequence[Point], i: int, f: Point, visibility: str, knowledge: str,
                  fat: bool) -> bool:
    """Can robot ``i`` see fixed point ``f``? Hidden only with obstructed visibility and zero
    knowledge (Section 5.2)."""
    if visibility == "unlimited" or knowledge == "full":
        return True
    a = robots[i]
    return not any(_blocks(c, a, f, fat) for k, c in enumerate(robots) if k != i)


def mutually_visible(robots: Sequence[Point], fixed: Sequence[Point], visibility: str,
                     knowledge: str, fat: bool) -> bool:
    """Every robot sees all ``n`` robots and all ``m`` fixed points (Section 5.2.2, i)."""
    n = len(robots)
    return all(visible(robots, i, j, visibility, fat) for i in range(n) for j in range(i + 1, n)) \
        and all(fixed_visible(robots, i, f, visibility, knowledge, fat)
                for i in range(n) for f in fixed)
