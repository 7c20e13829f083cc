"""Implementation cross-check of Definition 5.2.1 (Section 5.2.1.1): boundary and vertex robots.

kverify decides "``r_i`` is on the boundary of ``H(t)``" by the definition's own test (some line
``r_j r_i`` leaves an open half-plane empty; :func:`kverify.algorithms.opaque_notions.on_hull_boundary`)
and "vertex robot" by the angle of its adjacent boundary robots
(:func:`~kverify.algorithms.opaque_notions.hull_vertex`). The second reading here builds the
convex hull itself (Andrew's monotone chain with exact orientations): a robot is on the boundary
iff it lies on a hull edge (or is the hull), and a vertex iff it is a corner of the hull, where
its adjacent boundary points make an angle below pi (for a hull that is a segment: its two ends;
a single robot is its own hull and a vertex).

The items are every nonempty set of points of the 3x3 square patch and every set of 1 to 5
points of the 4x4 patch (all subsets, not classes: positions in the plane, exact integers), each
robot of each set compared.
"""

from __future__ import annotations

from itertools import combinations
from typing import Any, Callable, Iterator, Sequence

from ..geometry import Point, pt
from ..numbers import sign

__all__ = ["hull_corners", "independent_boundary", "hull_items", "check_hull", "HULL_BOUND"]

HULL_BOUND = ("every nonempty set of points of the 3x3 square patch (511) and every set of 1 to "
              "5 points of the 4x4 patch (6,884), every robot of each set")


def _cross(o: Point, a: Point, b: Point) -> int:
    return sign((a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x))


def hull_corners(points: Sequence[Point]) -> list[Point]:
    """The corners of the convex hull, counter-clockwise (Andrew's monotone chain; collinear
    points are not corners; a segment gives its two ends, a point itself)."""
    pts = sorted(set(points), key=lambda p: (p.x, p.y))      # integer coordinates: exact
    if len(pts) <= 2:
        return pts
    lower: list[Point] = []
    for p in pts:
        while len(lower) >= 2 and _cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    upper: list[Point] = []
    for p in reversed(pts):
        while len(upper) >= 2 and _cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def _on_segment(p: Point, a: Point, b: Point) -> bool:
    return _cross(a, b, p) == 0 and sign((p.x - a.x) * (p.x - b.x)) <= 0 and \
        sign((p.y - a.y) * (p.y - b.y)) <= 0


def independent_boundary(points: Sequence[Point], i: int) -> tuple[bool, bool]:
    """(on the boundary of the hull, a vertex robot) for ``points[i]``, from the hull."""
    corners = hull_corners(points)
    p = points[i]
    if len(corners) <= 2:
        ends = corners
        return True, any(p == c for c in ends)
    edges = list(zip(corners, corners[1:] + corners[:1]))
    return any(_on_segment(p, a, b) for a, b in edges), any(p == c for c in corners)


def hull_items() -> Iterator[tuple[Point, ...]]:
    """The point sets of :data:`HULL_BOUND`."""
    g3 = [pt(x, y) for x in range(3) for y in range(3)]
    for size in range(1, 10):
        yield from combinations(g3, size)
    g4 = [pt(x, y) for x in range(4) for y in range(4)]
    for size in range(1, 6):
        yield from combinations(g4, size)


def check_hull(points: tuple[Point, ...], rec: Callable[..., Any]) -> None:
    """Compare both readings on every robot of one point set."""
    from ..algorithms.opaque_notions import hull_vertex, on_hull_boundary

    for i in range(len(points)):
        want_b, want_v = independent_boundary(points, i)
        got_b, got_v = on_hull_boundary(points, i), hull_vertex(points, i)
        ok = (got_b, got_v) == (want_b, want_v)
        rec("def-5.2.1", ok, "" if ok else
            f"R = {[p.strs() for p in points]}, r_{i}: on_hull_boundary {got_b}, hull_vertex "
            f"{got_v}; hull: boundary {want_b}, vertex {want_v}", want_b and not want_v)
