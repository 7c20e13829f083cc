"""DownwardMovement (Section 6.4.1, seed lines ~2533-2566) and its measures Z7, Z8 (Section
6.5.2.1, lines ~2727-2745).

"Assume that R_j has been selected for downward movement ... However, if the pivot robot falls in
its path, then it can not move downwards. In such a case, it would move one unit horizontally."

* :func:`p_point` -- ``p_j(t)`` on the vertical line ``VL_j(t)``, below ``R_j`` with
  ``d(R_j, p_j) = 2`` (reading ``fat.step``: 2, or the prose's one unit).
* :func:`q_points` -- ``q_j(t)`` on the horizontal line ``HL_j(t)`` with
  ``gamma(R_j) < gamma(q_j)``: towards the agreed positive x-direction, otherwise away from the
  y-axis (both sides for a robot on the y-axis, where either side raises ``beta = |x|``).
* :func:`chain` -- ``M_j(t)`` (with ``p``) and ``N_j(t)`` (with ``q``): base case the robots whose
  disk intersects ``R(R_j p_j)``, constructor case those intersecting ``R(R_i p_i)`` for some
  ``R_i`` already in the set (a fixed point). ``R_j`` itself is never a member ("the robots that
  must be moved downwards before R_j can move", l.2553).
* :func:`downward_movement` -- the cases 1, 2(a), 2(b) (l.2560-2566) as :class:`~.view.Move`
  values.
* :func:`z7`, :func:`z8` -- ``Z_7 = (k_1, |M_j|, d_1)``, ``Z_8 = (k_2, |N_j|, d_2)`` with
  squared distances (the same order). ``s_4`` in ``d_2 = d(R_b, s_4)`` is undefined; read as
  ``q_b`` (docs/interpretations.md "6.5.2.1 Z7, Z8"). ``p_j``/``q_j`` may be given (a ghost of
  the moment ``R_j`` was selected): recomputed from ``R_j(t)`` they are constant.

Examples
--------
>>> from kverify.geometry import pt
>>> from .view import FatView
>>> v = FatView.of((pt(0, 0), pt(1, -2), pt(1, -5)), 0, (pt(10, 20), pt(-10, 20)), 1)
>>> sorted(chain(v, 0, "p"))
[1, 2]
>>> [(m.robot, m.dests) for m in downward_movement(v, 0)]
[(2, (Point(1, -7),))]
"""

from __future__ import annotations

from typing import Literal

from ...geometry import Point, norm2
from ...numbers import Q, Real, sign
from .free_path import strip_robots
from .view import FatView, Move, best, cmp_rank

__all__ = ["step", "p_point", "q_points", "chain", "downward_movement", "z7", "z8"]


def step(v: FatView) -> Real:
    """The length of a DownwardMovement step (reading ``fat.step``)."""
    return Q(int(v.reading("fat.step")))


def p_point(v: FatView, j: int) -> Point:
    """``p_j(t)``: ``step`` below ``R_j(t)`` on ``VL_j(t)`` (l.2537)."""
    r = v.R[j]
    return Point(r.x, r.y - step(v))


def q_points(v: FatView, j: int) -> tuple[Point, ...]:
    """``q_j(t)`` on ``HL_j(t)`` with ``gamma(R_j) < gamma(q_j)`` at distance ``step`` (l.2553).

    With an agreed x-direction: towards it. Without: away from the y-axis (``beta = |x - x0|``);
    both sides for a robot on the y-axis.
    """
    r, s = v.R[j], step(v)
    d = v.xdir if v.xdir else v.half(r)
    if d == 0:
        return (Point(r.x + s, r.y), Point(r.x - s, r.y))
    return (Point(r.x + d * s, r.y),)


def _ends(v: FatView, i: int, kind: str) -> tuple[Point, ...]:
    return (p_point(v, i),) if kind == "p" else q_points(v, i)


def chain(v: FatView, j: int, kind: Literal["p", "q"]) -> frozenset[int]:
    """``M_j(t)`` (``kind = "p"``) or ``N_j(t)`` (``"q"``): the least set closed under the base
    and constructor cases of l.2541-2557."""
    members: set[int] = set()
    todo = [j]
    seen = {j}
    while todo:
        i = todo.pop()
        for end in _ends(v, i, kind):
            for b in strip_robots(v.R, v.R[i], end, v.readings, exclude=(i,)):
                if b != j and b not in members:
                    members.add(b)
                if b not in seen:
                    seen.add(b)
                    todo.append(b)
    return frozenset(members)


def downward_movement(v: FatView, j: int) -> tuple[Move, ...]:
    """DownwardMovement(R_j) (l.2560-2566): who moves where.

    1. ``M_j = {}``: ``R_j`` moves to ``p_j``.
    2. (a) ``M_j`` contains the pivot robot: ``N_j = {}``: ``R_j`` moves to ``q_j``; else the
       robots of ``N_j`` farthest from ``R_j`` move to their ``q``.
       (b) otherwise the robots of ``M_j`` of minimum rank move to their ``p`` ("If there are
       multiple such robots, then all of them would perform the required vertical movement").
    """
    v.note("downward", j)
    M = chain(v, j, "p")
    if not M:
        return (Move(j, (p_point(v, j),), f"6.4.1 DownwardMovement case 1: M_j empty, robot {j} "
                                          "moves down to p_j"),)
    if v.pivot is not None and v.pivot in M:
        N = chain(v, j, "q")
        if not N:
            return (Move(j, q_points(v, j), "6.4.1 DownwardMovement case 2(a): the pivot is in "
                                            "M_j, N_j empty: move to q_j"),)
        far = best(sorted(N), lambda a, b: sign(norm2(v.R[a] - v.R[j]) - norm2(v.R[b] - v.R[j])))
        return tuple(Move(a, q_points(v, a), f"6.4.1 DownwardMovement case 2(a): the pivot is "
                                             f"in M_j; robot {a} of N_j farthest from R_j moves "
                                             "to q_a") for a in far)
    low = best(sorted(M), lambda a, b: -cmp_rank(v, v.R[a], v.R[b]))
    return tuple(Move(a, (p_point(v, a),), f"6.4.1 DownwardMovement case 2(b): robot {a}, of "
                                           "minimum rank in M_j, moves down to p_a")
                 for a in low)


def _ref(v: FatView, at: FatView | None) -> FatView:
    return v if at is None else at


def _nearest(r: Point, pts: tuple[Point, ...]) -> Real:
    """The least squared distance from ``r`` to ``pts``."""
    out = norm2(r - pts[0])
    for p in pts[1:]:
        d = norm2(r - p)
        if sign(d - out) < 0:
            out = d
    return out


def z7(v: FatView, j: int, p_j: Point | None = None, at: FatView | None = None
       ) -> tuple[Real, int, Real]:
    """``Z_7(t) = (k_1, |M_j|, d_1)`` (l.2727): ``k_1 = d(R_j, p_j)``, ``d_1 = d(R_a, p_a)`` for
    the minimum-rank ``R_a`` in ``M_j`` (0 when empty); squared distances.

    ``at``: the view whose points ``p_j``, ``p_a`` are used (the moment ``t`` the points were
    fixed, reading ``fat.progress-points=fixed``); ``M_j`` and ``R_a`` are always of ``v``."""
    ref = _ref(v, at)
    p = p_point(ref, j) if p_j is None else p_j
    M = chain(v, j, "p")
    d1: Real = Q(0)
    if M:
        a = best(sorted(M), lambda x, y: -cmp_rank(v, v.R[x], v.R[y]))[0]
        d1 = norm2(v.R[a] - p_point(ref, a))
    return (norm2(v.R[j] - p), len(M), d1)


def z8(v: FatView, j: int, q_j: Point | None = None, at: FatView | None = None
       ) -> tuple[Real, int, Real]:
    """``Z_8(t) = (k_2, |N_j|, d_2)`` (l.2728): ``k_2 = d(R_j, q_j)``, ``d_2 = d(R_b, s_4)`` read
    as ``d(R_b, q_b)`` for the ``R_b`` of ``N_j`` farthest from ``R_j``; squared distances.

    A robot on the y-axis without agreement has two points ``q`` (either side): the distance
    is to the nearer one. ``at`` as for :func:`z7`."""
    ref = _ref(v, at)
    N = chain(v, j, "q")
    d2: Real = Q(0)
    if N:
        b = best(sorted(N), lambda x, y: sign(norm2(v.R[x] - v.R[j]) - norm2(v.R[y] - v.R[j])))[0]
        d2 = _nearest(v.R[b], q_points(ref, b))
    k2 = norm2(v.R[j] - q_j) if q_j is not None else _nearest(v.R[j], q_points(ref, j))
    return (k2, len(N), d2)
