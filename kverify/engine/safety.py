"""Exact safety checks (docs/engine.md, section 6): each finding names the event and robots.

* ``multiplicity`` -- two robots at one point (the problem forbids it, Section 3.2.1; AlgokEPF
  may gather robots on fixed points, Section 3.8);
* ``path-crossing`` -- a path just fixed by a Look meets the remaining path of a robot that may
  be moving at the same time (ASYNC: the adversary controls speeds, so they may collide);
* ``path-through-robot`` -- a path passes through a standing robot;
* ``disk-overlap`` -- fat robots (unit disks, Section 6.2) overlap.

Examples
--------
>>> from kverify.geometry import pt
>>> from kverify.engine.state import RobotState
>>> rs = (RobotState(pt(0, 0), "planned", pt(0, 0), pt(2, 2)), RobotState(pt(2, 0)))
>>> [f["kind"] for f in path_issues(rs, 1, (pt(2, 0), pt(0, 2)), 5)]
['path-crossing']
"""

from __future__ import annotations

from typing import Any, Sequence

from ..geometry import Point, norm2, segments_intersect
from ..numbers import sign
from .state import RobotState

__all__ = ["multiplicity_issues", "path_issues", "disk_issues"]


def _pt(p: Point) -> list[str]:
    return p.strs()


def multiplicity_issues(robots: Sequence[RobotState], i: int, event: int,
                        allowed: Sequence[Point] = ()) -> list[dict[str, Any]]:
    """Robots sharing robot ``i``'s position (except at points in ``allowed``)."""
    p = robots[i].pos
    if any(p == a for a in allowed):
        return []
    return [{"event": event, "kind": "multiplicity", "robots": sorted([i, j]), "point": _pt(p)}
            for j, r in enumerate(robots) if j != i and r.pos == p]


def _is_point(seg: tuple[Point, Point]) -> bool:
    return seg[0] == seg[1]


def path_issues(robots: Sequence[RobotState], i: int, path: tuple[Point, Point], event: int,
                allowed: Sequence[Point] = ()) -> list[dict[str, Any]]:
    """Conflicts of robot ``i``'s new path with every other robot's remaining path or position.

    ``allowed`` are points where meeting is permitted (AlgokEPF's fixed points): a conflict
    whose two paths end at the same allowed point is not reported.
    """
    out = []
    mine_point = _is_point(path)
    for j, r in enumerate(robots):
        if j == i:
            continue
        other = r.remaining()
        if not segments_intersect(path[0], path[1], other[0], other[1]):
            continue
        if (path[1] == other[1]) and any(path[1] == a for a in allowed):
            continue
        if mine_point and _is_point(other):
            continue  # same point: reported as a multiplicity
        kind = "path-through-robot" if (mine_point or _is_point(other)) else "path-crossing"
        out.append({"event": event, "kind": kind, "robots": sorted([i, j])})
    return out


def disk_issues(robots: Sequence[RobotState], i: int, event: int) -> list[dict[str, Any]]:
    """Unit disks (fat robots) overlapping robot ``i``'s disk: centres closer than 2."""
    p = robots[i].pos
    return [{"event": event, "kind": "disk-overlap", "robots": sorted([i, j])}
            for j, r in enumerate(robots) if j != i and sign(norm2(r.pos - p) - 4) < 0]
