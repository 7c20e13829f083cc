"""Unit disks against rectangular strips and swept paths, exactly (Section 6.4, Definition 6.4.1).

The strip ``R(a b)`` of Definition 6.4.1 (seed lines ~2521-2524) is the rectangle of width two
units around the segment ``ab`` (one unit on each side of the path). A unit disk ``U(c)`` and the
strip *intersect* when the distance from ``c`` to the closed rectangle is below 1 (their
interiors meet; a rectangle is convex with non-empty interior, so an open disk meeting the closed
rectangle meets its interior) or at most 1 (the closed sets meet, touching counts).

:func:`strip_disk_sign` decides ``sign(dist(c, rectangle) - 1)`` with rational operations on the
coordinates only (squared comparisons; no square root, no float):

* ``t = (c - a).(b - a)``, ``s = (b - a) x (c - a)``, ``dd = |b - a|^2``;
* beside the segment (``0 <= t <= dd``): ``sign(s^2 - 4 dd)``;
* beyond an end (``tt = t`` or ``t - dd``), within the strip's width (``s^2 <= dd``):
  ``sign(tt^2 - dd)``; otherwise the nearest point is a corner: ``sign((tt^2 + s^2)^2 - 4 s^2 dd)``.

:func:`capsule_disk_sign` is the swept disk: ``sign(dist(c, segment ab) - 2)`` (a moving unit
disk along ``ab`` overlaps the unit disk at ``c`` iff the distance is below 2).

Layer 1 (geometry).

Examples
--------
>>> from kverify.geometry import pt
>>> a, b = pt(0, 0), pt(0, -2)
>>> strip_disk_sign(pt(2, -1), a, b), strip_disk_sign(pt(1, -1), a, b)
(0, -1)
>>> strip_disk_sign(pt(0, -3), a, b), strip_disk_sign(pt(0, -4), a, b)
(0, 1)
>>> capsule_disk_sign(pt(2, -1), a, b), capsule_disk_sign(pt(0, 5), a, b)
(0, 1)
"""

from __future__ import annotations

from ..numbers import sign
from .point import Point, cross, dot, norm2

__all__ = ["strip_disk_sign", "capsule_disk_sign", "disk_meets_strip", "segments_within_two_sign"]


def strip_disk_sign(c: Point, a: Point, b: Point) -> int:
    """``sign(dist(c, R(ab)) - 1)``: -1 when the open unit disk at ``c`` meets the strip of
    half-width 1 around ``ab``, 0 when it only touches it, +1 when it misses it.

    A degenerate strip (``a = b``) is the point ``a``: ``sign(|c - a| - 1)``.
    """
    d = b - a
    dd = norm2(d)
    w = c - a
    if sign(dd) == 0:
        return sign(norm2(w) - 1)
    t = dot(w, d)
    s = cross(d, w)
    s2 = s * s
    if sign(t) >= 0 and sign(t - dd) <= 0:
        return sign(s2 - 4 * dd)
    tt = t if sign(t) < 0 else t - dd
    if sign(s2 - dd) <= 0:
        return sign(tt * tt - dd)
    e = tt * tt + s2
    return sign(e * e - 4 * s2 * dd)


def disk_meets_strip(c: Point, a: Point, b: Point, closed: bool = False) -> bool:
    """True when the unit disk at ``c`` intersects the strip ``R(ab)`` (interiors, or the closed
    sets when ``closed``)."""
    s = strip_disk_sign(c, a, b)
    return s <= 0 if closed else s < 0


def capsule_disk_sign(c: Point, a: Point, b: Point) -> int:
    """``sign(dist(c, segment ab) - 2)``: a unit disk swept along ``ab`` overlaps the unit disk
    at ``c`` (-1), touches it (0) or misses it (+1)."""
    d = b - a
    dd = norm2(d)
    w = c - a
    t = dot(w, d)
    if sign(dd) == 0 or sign(t) <= 0:
        return sign(norm2(w) - 4)
    if sign(t - dd) >= 0:
        return sign(norm2(c - b) - 4)
    s = cross(d, w)
    return sign(s * s - 4 * dd)


def segments_within_two_sign(a: Point, b: Point, c: Point, d: Point) -> int:
    """``sign(dist(segment ab, segment cd) - 2)``: two unit disks moving along ``ab`` and ``cd``
    at arbitrary relative speeds may overlap (-1), may touch (0), or never meet (+1).

    Non-intersecting segments reach their distance at an endpoint of one of them.

    Examples
    --------
    >>> from kverify.geometry import pt
    >>> segments_within_two_sign(pt(0, 0), pt(4, 0), pt(0, 3), pt(4, 3))
    1
    >>> segments_within_two_sign(pt(0, 0), pt(4, 0), pt(2, -1), pt(2, 1))
    -1
    """
    from .predicates import segments_intersect

    if segments_intersect(a, b, c, d):
        return -1
    return min(capsule_disk_sign(c, a, b), capsule_disk_sign(d, a, b),
               capsule_disk_sign(a, c, d), capsule_disk_sign(b, c, d))
