"""PivotSelection (Section 6.4.2, seed lines ~2567-2581) and the pivot positions (Definition
6.2.1, l.2492).

"Suppose f in F_y be the topmost fixed point. Let rho_1 in H_1 be the point such that rho_1 in
C(f, eta) and x(rho_1) - x(f) = 1/2 unit distance. Similarly, let rho_2 be such a point in H_2."
``eta`` is undefined: read as ``rho``, the upper intersection by default (reading
``fat.pivot-intersection``; docs/interpretations.md "6.2 Pivot position"), so the pivot robot is
a vertex of a regular k-gon on ``C(f, rho)``.

* :func:`pivot_positions` -- ``(rho_+, rho_-)``: the pivot positions on the local +x and -x sides.
* :func:`pivot_robot` -- the robot on a pivot position, and its side (the agreed x-direction,
  6.4.4 case 3(b): "The direction from the y-axis towards the pivot robot is considered as the
  positive x-axis direction").
* :func:`nearest_robot` -- ``R_a`` (resp. ``R_b``): closest to a pivot position, ties topmost,
  then closest to the y-axis.
* :func:`pivot_selection` -- cases 1, 2, 3(i), 3(ii) as :class:`~.view.Move` values.

Examples
--------
>>> from kverify.geometry import pt
>>> from .view import FatView
>>> v = FatView.of((pt(-3, 0), pt(4, 0), pt(-4, -4)), 0, (pt(0, 10), pt(0, -10)), 1)
>>> [m.reason.split(':')[0] for m in pivot_selection(v)]
['6.4.2 PivotSelection case 1']
"""

from __future__ import annotations

from ...geometry import Point, norm2
from ...numbers import Q, Real, sign, sqrt
from .circle_formation import Undefined
from .downward_movement import downward_movement
from .free_path import free_path
from .view import FatView, Move, best, cmp_rank

__all__ = ["pivot_positions", "pivot_robot", "nearest_robot", "escape_length",
           "pivot_selection"]


def pivot_positions(v: FatView) -> tuple[Point, Point] | None:
    """``(rho_+, rho_-)`` of Definition 6.2.1 (``eta = rho``; the intersection above or below
    the topmost ``F_y`` point by reading ``fat.pivot-intersection``, along the agreed y-axis
    direction, which is the view's +y), local +x side first; None when ``F_y`` is empty.

    Examples
    --------
    >>> from kverify.geometry import pt
    >>> from kverify.readings import Readings
    >>> F = (pt(0, 0), pt(-4, 0), pt(4, 0))
    >>> [p.strs() for p in pivot_positions(FatView.of((), 0, F, 1))]
    [['1/2', 'sqrt(3)/2'], ['-1/2', 'sqrt(3)/2']]
    >>> low = Readings.parse(["fat.pivot-intersection=lower"])
    >>> [p.strs() for p in pivot_positions(FatView.of((), 0, F, 1, low))]
    [['1/2', '-sqrt(3)/2'], ['-1/2', '-sqrt(3)/2']]
    """
    fy = [f for f in v.F if v.half(f) == 0]
    if not fy:
        return None
    top = fy[0]
    for f in fy[1:]:
        if sign(f.y - top.y) > 0:
            top = f
    half = Q(1, 2)
    dy = sqrt(v.rho * v.rho - half * half)
    if v.reading("fat.pivot-intersection") == "lower":
        dy = -dy
    return (Point(top.x + half, top.y + dy), Point(top.x - half, top.y + dy))


def pivot_robot(v: FatView) -> tuple[int, int] | None:
    """``(index, side)`` of the robot on a pivot position (side +1 / -1 in local x), or None."""
    pos = pivot_positions(v)
    if pos is None:
        return None
    for side, p in ((1, pos[0]), (-1, pos[1])):
        for i, r in enumerate(v.R):
            if r == p:
                return (i, side)
    return None


def nearest_robot(v: FatView, p: Point) -> list[int]:
    """The robots closest to ``p``; ties: the topmost, then the closest to the y-axis (l.2569)."""
    def better(a: int, b: int) -> int:
        ra, rb = v.R[a], v.R[b]
        c = -sign(norm2(ra - p) - norm2(rb - p))
        if c == 0:
            c = sign(ra.y - rb.y)
        if c == 0:
            c = -sign(abs(ra.x - v.x0) - abs(rb.x - v.x0))
        return c
    return best(range(len(v.R)), better)


def escape_length(v: FatView) -> Real:
    """How far an axis robot steps aside (reading ``fat.escape``)."""
    return Q(1, 2) if v.reading("fat.escape") == "1/2" else Q(1)


def _topmost_asymmetric_side(v: FatView) -> int:
    asym = list(v.asymmetric_robots())
    if not asym:
        raise Undefined("6.4.2 PivotSelection case 2: R(t) symmetric with R_y = {} (C(t) in U4, "
                        "which the case excludes: 'Since C(t) not in U4, it must be asymmetric')")
    top = best(asym, lambda a, b: sign(v.R[a].y - v.R[b].y))
    near = best(top, lambda a, b: -sign(abs(v.R[a].x - v.x0) - abs(v.R[b].x - v.x0)))
    return v.half(v.R[near[0]])


def pivot_selection(v: FatView) -> tuple[Move, ...]:
    """PivotSelection(C(t)) (l.2567-2581), for an unsafe configuration with no pivot placed.

    1. ``d(R_a, rho_1) != d(R_b, rho_2)``: the closer of the two moves to its pivot position.
    2. equal, ``R_y = {}``: the configuration is asymmetric; with ``R_l`` the topmost asymmetric
       robot (ties: closest to the y-axis), the robot of ``R_l``'s side moves to its position.
    3. equal, ``R_y != {}``: (i) asymmetric: as case 2; (ii) symmetric: the topmost robot of
       ``R_y`` that can move horizontally half a unit away from the y-axis (free path,
       Definition 6.4.1) does so (either side: the adversary picks); if none can, the
       minimum-rank robot of ``R_y`` executes DownwardMovement.
    """
    pos = pivot_positions(v)
    assert pos is not None, "PivotSelection needs F_y non-empty"
    ra, rb = nearest_robot(v, pos[0]), nearest_robot(v, pos[1])
    da, db = norm2(v.R[ra[0]] - pos[0]), norm2(v.R[rb[0]] - pos[1])
    c = sign(da - db)
    if c != 0:
        who, p = (ra, pos[0]) if c < 0 else (rb, pos[1])
        return tuple(Move(i, (p,), "6.4.2 PivotSelection case 1: the robot closest to a pivot "
                                   "position moves there") for i in who)
    axis = v.on_axis()
    if not axis or not v.r_symmetric:
        side = _topmost_asymmetric_side(v)
        who, p = (ra, pos[0]) if side > 0 else (rb, pos[1])
        case = "2" if not axis else "3(i)"
        return tuple(Move(i, (p,), f"6.4.2 PivotSelection case {case}: equal distances; the "
                                   "side of the topmost asymmetric robot") for i in who)
    e = escape_length(v)
    movable = []
    for i in axis:
        r = v.R[i]
        dests = tuple(d for d in (Point(r.x + e, r.y), Point(r.x - e, r.y))
                      if free_path(v.R, i, d, v.readings))
        if dests:
            movable.append((i, dests))
    if movable:
        top = best(range(len(movable)), lambda a, b: sign(v.R[movable[a][0]].y
                                                          - v.R[movable[b][0]].y))
        return tuple(Move(movable[t][0], movable[t][1], "6.4.2 PivotSelection case 3(ii): the "
                                                        "topmost axis robot steps aside")
                     for t in top)
    low = best(axis, lambda a, b: -cmp_rank(v, v.R[a], v.R[b]))
    out: list[Move] = []
    for i in low:
        for m in downward_movement(v, i):
            out.append(Move(m.robot, m.dests, "6.4.2 PivotSelection case 3(ii): no axis robot "
                                              f"can step aside; {m.reason}"))
    return tuple(out)
