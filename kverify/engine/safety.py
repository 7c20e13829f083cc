"""Exact safety checks (docs/engine.md, section 6): each finding names the event and robots.

* ``multiplicity`` -- two robots at one point (the problem forbids it, Section 3.2.1; AlgokEPF
  may gather robots on fixed points, Section 3.8);
* ``path-crossing`` -- a path just fixed by a Look meets the remaining path of a robot that may
  be moving at the same time (ASYNC: the adversary controls speeds, so they may collide);
* ``path-through-robot`` -- a path passes through a standing robot;
* ``disk-overlap`` -- fat robots (unit disks, Section 6.2) overlap: a move sweeps the moving
  disk along the segment it covers in that event, and the swept disk comes closer than 2 to
  the centre of another robot (a moving disk against a standing one: in an interleaving
  execution every other robot stands still during the event);
* ``disk-path-crossing`` -- fat robots, at a Look: the capsule of the new path (the disk swept
  from its position to its destination) meets the capsule of the remaining path of a robot that
  may be moving at the same time (ASYNC: the adversary controls speeds, so any two points of
  the two paths may be occupied at the same moment): the two segments are closer than 2;
* ``disk-path-through-robot`` -- fat robots, at a Look: the capsule of the new path meets the
  disk of a standing robot (or a moving capsule meets the new robot's disk).

All distance tests are exact: squared distances between segments compared with 4 (the sum of
the two radii, squared); touching disks (distance exactly 2, the side of the uniform k-gon of
Section 6.2.1) do not overlap.

Examples
--------
>>> from kverify.geometry import pt
>>> from kverify.engine.state import RobotState
>>> rs = (RobotState(pt(0, 0), "planned", pt(0, 0), pt(2, 2)), RobotState(pt(2, 0)))
>>> [f["kind"] for f in path_issues(rs, 1, (pt(2, 0), pt(0, 2)), 5)]
['path-crossing']
>>> from kverify.numbers import Q
>>> segment_point_closer((pt(Q(3, 2), -10), pt(Q(3, 2), 2)), pt(0, 0), 4)   # passes 3/2 away
True
>>> segments_closer((pt(0, 0), pt(0, 5)), (pt(2, 0), pt(2, 5)), 4)         # exactly 2 apart
False
"""

from __future__ import annotations

from typing import Any, Sequence

from ..geometry import Point, cross, dot, norm2, segments_intersect
from ..numbers import Real, sign
from .state import RobotState

__all__ = ["multiplicity_issues", "path_issues", "disk_issues", "disk_path_issues",
           "segment_point_closer", "segments_closer"]


def _pt(p: Point) -> list[str]:
    return p.strs()


def multiplicity_issues(robots: Sequence[RobotState], i: int, event: int,
                        allowed: Sequence[Point] = ()) -> list[dict[str, Any]]:
    """Robots sharing robot ``i``'s position (except at points in ``allowed``)."""
    p = robots[i].pos
    if allowed and any(p == a for a in allowed):
        return []
    h = hash(p)  # equal points hash equally (Point.__hash__): a cheap exact pre-test
    return [{"event": event, "kind": "multiplicity", "robots": sorted([i, j]), "point": _pt(p)}
            for j, r in enumerate(robots)
            if j != i and (r.pos is p or (hash(r.pos) == h and r.pos == p))]


def _is_point(seg: tuple[Point, Point]) -> bool:
    return seg[0] == seg[1]


def path_issues(robots: Sequence[RobotState], i: int, path: tuple[Point, Point], event: int,
                allowed: Sequence[Point] = (), meet: Any = None) -> list[dict[str, Any]]:
    """Conflicts of robot ``i``'s new path with every other robot's remaining path or position.

    ``allowed`` are points where meeting is permitted (AlgokEPF's fixed points): a conflict
    whose two paths end at the same allowed point is not reported. ``meet`` is the segment
    test (default :func:`kverify.geometry.segments_intersect`; the model checker passes the
    same test memoized on its hash-consed points).
    """
    out = []
    mine_point = _is_point(path)
    if meet is None:
        meet = segments_intersect
    for j, r in enumerate(robots):
        if j == i:
            continue
        other = r.remaining()
        if not meet(path[0], path[1], other[0], other[1]):
            continue
        if (path[1] == other[1]) and any(path[1] == a for a in allowed):
            continue
        if mine_point and _is_point(other):
            continue  # same point: reported as a multiplicity
        kind = "path-through-robot" if (mine_point or _is_point(other)) else "path-crossing"
        out.append({"event": event, "kind": kind, "robots": sorted([i, j])})
    return out


def segment_point_closer(seg: tuple[Point, Point], p: Point, r2: Real) -> bool:
    """``dist(p, seg)^2 < r2``, exactly (no square root: the projection's parameter and the
    cross product decide)."""
    a, b = seg
    d = b - a
    w = p - a
    dd = norm2(d)
    if sign(dd) == 0:
        return sign(norm2(w) - r2) < 0
    t = dot(w, d)
    if sign(t) <= 0:
        return sign(norm2(w) - r2) < 0
    if sign(t - dd) >= 0:
        return sign(norm2(p - b) - r2) < 0
    c = cross(d, w)
    return sign(c * c - r2 * dd) < 0


def segments_closer(s1: tuple[Point, Point], s2: tuple[Point, Point], r2: Real) -> bool:
    """``dist(s1, s2)^2 < r2`` for two closed segments (points allowed), exactly.

    Two segments that do not meet are closest at an endpoint of one of them, so the distance is
    0 (they meet) or the least of the four endpoint-to-segment distances.
    """
    if segments_intersect(s1[0], s1[1], s2[0], s2[1]):
        return sign(r2) > 0
    return (segment_point_closer(s1, s2[0], r2) or segment_point_closer(s1, s2[1], r2)
            or segment_point_closer(s2, s1[0], r2) or segment_point_closer(s2, s1[1], r2))


def disk_issues(robots: Sequence[RobotState], i: int, event: int,
                swept: tuple[Point, Point] | None = None) -> list[dict[str, Any]]:
    """Unit disks (fat robots) overlapping robot ``i``'s disk during a move event.

    ``swept`` is the segment robot ``i``'s centre covered in the event (default: only its new
    position); every other robot stands during the event, so a disk is hit when its centre is
    closer than 2 to that segment.
    """
    seg = swept if swept is not None else (robots[i].pos, robots[i].pos)
    return [{"event": event, "kind": "disk-overlap", "robots": sorted([i, j])}
            for j, r in enumerate(robots) if j != i and segment_point_closer(seg, r.pos, 4)]


def disk_path_issues(robots: Sequence[RobotState], i: int, path: tuple[Point, Point],
                     event: int) -> list[dict[str, Any]]:
    """Fat robots at a Look: robot ``i``'s new path against every other robot's remaining path
    (or position): capsules of radius 1 meet when the segments are closer than 2."""
    out = []
    for j, r in enumerate(robots):
        if j == i:
            continue
        other = r.remaining()
        if not segments_closer(path, other, 4):
            continue
        if _is_point(path) and _is_point(other):
            continue  # two standing disks: an overlap, reported by the move that made it
        kind = ("disk-path-through-robot" if (_is_point(path) or _is_point(other))
                else "disk-path-crossing")
        out.append({"event": event, "kind": kind, "robots": sorted([i, j])})
    return out
