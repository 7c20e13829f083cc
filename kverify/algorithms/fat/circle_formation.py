"""CircleFormation (Section 6.4.3, seed lines ~2582-2640) and perfect circles (Definition 6.4.2).

* :func:`polygon` -- the regular k-gon ``P_i`` of side 2 on ``C(f_i, rho)`` (Section 6.2.2,
  l.2490; its rotation is reading ``fat.polygon``; the pivot circle has the pivot as a vertex).
* :func:`A_set` -- ``A_i(t)``: robots on the circles of fixed points of rank ``>= gamma(f_i)``
  (reading ``fat.A_i``).
* :func:`f_low`, :func:`c1`, :func:`c2`, :func:`B_set` -- ``f_l`` (the minimum-rank fixed point),
  conditions C1 (not the pivot) and C2 (``y(R_j) >= y(f_l) - (rho + 1)``), and
  ``B_i(t) = {R_j not in A_i satisfying C1 and C2}``.
* :func:`empty_vertices`, :func:`top_empty_vertex` -- ``beta_c``: the empty vertex of maximum rank
  (optionally within one half-plane).
* :func:`is_perfect` -- Definition 6.4.2 (every robot on the circle is on a vertex, and no empty
  vertex ranks above an occupied one).
* :func:`a_point` -- ``a_j``: the point of ``HL_j(t)`` closest to ``R_j`` whose strip to ``beta``
  is empty (reading ``fat.a_j``: on a grid anchored at the y-axis; the exact point is a root of a
  degree-6 polynomial that kverify's numbers do not build).
* :func:`circle_formation` -- case 1 (x-axis agreement or ``f_i`` not on the y-axis: (a)-(d)) and
  case 2 (no agreement, ``f_i in F_y``: (a)-(d) with one vertex per half-plane).

Raises :class:`Undefined` where the text defines no action (recorded as a finding by the
dispatch).

Examples
--------
>>> from kverify.geometry import pt
>>> from .view import FatView
>>> v = FatView.of((pt(3, 3), pt(5, -9)), 0, (pt(0, 4),), 1)
>>> polygon(v, 0)
(Point(0, 5),)
>>> sorted(B_set(v, 0, range(2)))
[0]
>>> [(m.robot, m.dests) for m in circle_formation(v, 0, range(2), axis_case=False)]
[(0, (Point(0, 5),))]
"""

from __future__ import annotations

from typing import Iterable, Sequence

from ...geometry import Point, norm2, rotate_vector
from ...geometry.radii import cos_two_pi_over, sin_pi_over
from ...numbers import Q, Real, sign, sqrt
from .downward_movement import downward_movement
from .free_path import strip_empty
from .view import FatView, Move, best, cmp_rank

__all__ = ["Undefined", "polygon", "A_set", "f_low", "c1", "c2", "B_set", "empty_vertices",
           "top_empty_vertex", "is_perfect", "a_point", "circle_formation"]


class Undefined(Exception):
    """The thesis defines no action here (the dispatch stays and reports the passage)."""


def _is_pivot_circle(v: FatView, j: int) -> bool:
    return v.pivot is not None and v.on_circle(v.R[v.pivot], v.F[j])


def polygon(v: FatView, j: int) -> tuple[Point, ...]:
    """The vertices of ``P_j`` (memoized per view, :func:`_polygon`)."""
    key = ("P", j)
    hit = v.memo.get(key)
    if hit is None:
        hit = v.memo[key] = _polygon(v, j)
    return hit


def _polygon(v: FatView, j: int) -> tuple[Point, ...]:
    """The vertices of ``P_j`` (Section 6.2.2): side 2 on ``C(f_j, rho)``.

    The pivot circle has the pivot robot's position as a vertex (Definition 6.2.1, so that a
    final configuration keeps the pivot). Otherwise (reading ``fat.polygon``) a vertex straight
    above ``f_j``, or for even k under ``top-edge-if-even`` the k-gon turned by ``pi/k``.
    """
    f, k, rho = v.F[j], v.k, v.rho
    if _is_pivot_circle(v, j):
        u = v.R[v.pivot] - f   # type: ignore[index]
    elif k % 2 == 0 and v.reading("fat.polygon") == "top-edge-if-even":
        sp = sin_pi_over(k)
        u = Point(Q(1), rho * sqrt(1 - sp * sp))         # rho (sin(pi/k), cos(pi/k))
    else:
        u = Point(Q(0), rho)
    if k == 1:
        return (f + u,)
    c = cos_two_pi_over(k)
    s = 2 * sin_pi_over(k) * sqrt(1 - sin_pi_over(k) ** 2)   # sin(2 pi / k)
    out = []
    for _ in range(k):
        out.append(f + u)
        u = rotate_vector(u, c, s)
    return tuple(out)


def A_set(v: FatView, i: int) -> frozenset[int]:
    """``A_i(t)`` (memoized per view, :func:`_A_set`)."""
    key = ("A", i)
    hit = v.memo.get(key)
    if hit is None:
        hit = v.memo[key] = _A_set(v, i)
    return hit


def _A_set(v: FatView, i: int) -> frozenset[int]:
    """``A_i(t)`` (l.2584); reading ``fat.A_i``: ``rank`` (circles of ``f_a`` with
    ``gamma(f_a) >= gamma(f_i)``) or ``saturated`` (``C(f_i)`` and the saturated circles)."""
    if v.reading("fat.A_i") == "rank":
        fs = [a for a in range(len(v.F)) if cmp_rank(v, v.F[a], v.F[i]) >= 0]
    else:
        fs = [a for a in range(len(v.F)) if a == i or v.saturated(a)]
    return frozenset(r for a in fs for r in v.on_circle_of(a))


def f_low(v: FatView) -> int:
    """``f_l``: a fixed point of minimum rank (l.2585)."""
    hit = v.memo.get("f_l")
    if hit is None:
        hit = v.memo["f_l"] = best(range(len(v.F)), lambda a, b: -cmp_rank(v, v.F[a], v.F[b]))[0]
    return hit


def c1(v: FatView, j: int) -> bool:
    """Condition C1: ``R_j`` is not the pivot robot (l.2586)."""
    return v.pivot != j


def c2(v: FatView, j: int) -> bool:
    """Condition C2: ``y(R_j(t)) >= y(f_l) - (rho + 1)`` (l.2587)."""
    return sign(v.R[j].y - (v.F[f_low(v)].y - v.rho - 1)) >= 0


def B_set(v: FatView, i: int, pool: Iterable[int]) -> frozenset[int]:
    """``B_i(t)``: robots of ``pool`` not in ``A_i`` that satisfy C1 and C2 (l.2588)."""
    pool = tuple(pool)
    key = ("B", i, pool)
    hit = v.memo.get(key)
    if hit is None:
        A = A_set(v, i)
        hit = v.memo[key] = frozenset(j for j in pool if j not in A and c1(v, j) and c2(v, j))
    return hit


def empty_vertices(v: FatView, P: Sequence[Point], side: int | None = None) -> list[int]:
    """Indices of the vertices of ``P`` with no robot centre on them (in the open half-plane
    ``side`` when given)."""
    pts = set(v.R)
    return [b for b, p in enumerate(P) if p not in pts and (side is None or v.half(p) == side)]


def top_empty_vertex(v: FatView, P: Sequence[Point], side: int | None = None) -> list[int]:
    """The empty vertices of maximum rank (several only on a tie)."""
    return best(empty_vertices(v, P, side), lambda a, b: cmp_rank(v, P[a], P[b]))


def is_perfect(v: FatView, i: int, P: Sequence[Point] | None = None) -> bool:
    """Definition 6.4.2: every robot on ``C(f_i, rho)`` is on a vertex of ``P_i``, and no empty
    vertex has a higher rank than an occupied one."""
    P = polygon(v, i) if P is None else P
    empty = empty_vertices(v, P)
    for r in v.on_circle_of(i):
        at = [b for b, p in enumerate(P) if p == v.R[r]]
        if not at:
            return False
        if any(cmp_rank(v, P[e], P[at[0]]) > 0 for e in empty):
            return False
    return True


def _grid(v: FatView) -> Real:
    return Q(1, 4) if v.reading("fat.a_j") == "grid-1/4" else Q(1)


def a_point(v: FatView, j: int, beta: Point) -> tuple[Point, ...]:
    """``a_j`` (l.2590): the points of ``HL_j(t)`` on the grid ``x0 + g Z`` closest to ``R_j``
    such that ``R(a_j beta)`` is empty (``R_j``'s own disk excluded); two on a tie, none when no
    grid point within the configuration's span (plus ``2(k + 1) + 4``) qualifies.

    The grid points are visited in exact order of distance (two monotone sequences merged).
    """
    r, g = v.R[j], _grid(v)
    span = Q(0)
    for p in v.R + v.F:
        d = abs(p.x - r.x)
        if sign(d - span) > 0:
            span = d
    limit = span + 2 * (v.k + 1) + 4
    lo = _floor((r.x - v.x0) / g)
    li, ri = 0, 0
    while True:
        left = Point(v.x0 + g * (lo - li), r.y)
        right = Point(v.x0 + g * (lo + 1 + ri), r.y)
        dl, dr = r.x - left.x, right.x - r.x
        c = sign(dl - dr)
        nearest = dl if c <= 0 else dr
        if sign(nearest - limit) > 0:
            return ()
        group = [left] if c < 0 else [right] if c > 0 else [left, right]
        found = tuple(p for p in group if strip_empty(v.R, p, beta, v.readings, (j,)))
        if found:
            return found
        if c <= 0:
            li += 1
        if c >= 0:
            ri += 1


def _floor(x: Real) -> int:
    """``floor(x)`` exactly (a rational's floor, or a ball's floor corrected by exact signs)."""
    import math

    from ...numbers import arb_of, to_rational

    q = to_rational(x)
    if q is not None:
        return math.floor(q)
    f = math.floor(float(arb_of(x, 128).mid()))
    while sign(x - f) < 0:
        f -= 1
    while sign(x - (f + 1)) >= 0:
        f += 1
    return f


def _closest(v: FatView, cands: Iterable[int], p: Point) -> list[int]:
    """Closest to ``p``; a tie goes to the maximum rank (several only if still tied)."""
    def better(a: int, b: int) -> int:
        c = -sign(norm2(v.R[a] - p) - norm2(v.R[b] - p))
        return c if c != 0 else cmp_rank(v, v.R[a], v.R[b])
    return best(sorted(cands), better)


def _go_or_down(v: FatView, j: int, beta: Point, case: str) -> tuple[Move, ...]:
    if strip_empty(v.R, v.R[j], beta, v.readings, (j,)):
        v.note("towards", (j, beta))
        return (Move(j, (beta,), f"{case}: R(R_j beta_c) empty, robot {j} moves to beta_c"),)
    return tuple(Move(m.robot, m.dests, f"{case}: R(R_j beta_c) non-empty; {m.reason}")
                 for m in downward_movement(v, j))


def _go_or_aside(v: FatView, j: int, beta: Point, case: str) -> tuple[Move, ...]:
    v.note("towards", (j, beta))
    if strip_empty(v.R, v.R[j], beta, v.readings, (j,)):
        return (Move(j, (beta,), f"{case}: R(R_j beta_c) empty, robot {j} moves to beta_c"),)
    a = a_point(v, j, beta)
    if not a:
        raise Undefined(f"{case}: R(R_j beta_c) non-empty and no a_j on HL_j (l.2590)")
    return (Move(j, a, f"{case}: R(R_j beta_c) non-empty, robot {j} moves to a_j"),)


def _on_circle_below(v: FatView, i: int, beta: Point, case: str) -> tuple[Move, ...]:
    cands = [r for r in v.on_circle_of(i) if cmp_rank(v, v.R[r], beta) < 0]
    if not cands:
        raise Undefined(f"{case}: imperfect circle with no robot of lower rank than beta_c")
    movers = _closest(v, cands, beta)
    for r in movers:
        v.note("towards", (r, beta))
    return tuple(Move(r, (beta,), f"{case}: robot {r} on the circle moves to beta_c")
                 for r in movers)


def _down_top(v: FatView, B: frozenset[int], case: str) -> tuple[Move, ...]:
    top = best(sorted(B), lambda a, b: cmp_rank(v, v.R[a], v.R[b]))
    out: list[Move] = []
    for j in top:
        out.extend(Move(m.robot, m.dests, f"{case}: robot {j} of maximum rank in B_i; "
                                          f"{m.reason}") for m in downward_movement(v, j))
    return tuple(out)


def circle_formation(v: FatView, i: int, pool: Iterable[int], axis_case: bool
                     ) -> tuple[Move, ...]:
    """CircleFormation(C(t), f_i) (l.2596-2640): the moves of every selected robot.

    ``pool`` are the robots the sub-configuration recruits (reading ``fat.pool``);
    ``axis_case`` selects case 2 (no x-axis agreement and ``f_i in F_y``).
    """
    pool = sorted(pool)
    P = polygon(v, i)
    B = B_set(v, i, pool)
    A = A_set(v, i)
    if not axis_case:
        tops = top_empty_vertex(v, P)
        if not tops:
            raise Undefined("CircleFormation: no empty vertex on an unsaturated circle")
        beta = P[tops[0]]
        if len(B) > 1:
            return _down_top(v, B, "6.4.3 CircleFormation 1(a): |B_i| > 1")
        if len(B) == 1:
            (j,) = B
            return _go_or_down(v, j, beta, "6.4.3 CircleFormation 1(b): |B_i| = 1")
        if not is_perfect(v, i, P):
            return _on_circle_below(v, i, beta, "6.4.3 CircleFormation 1(c): imperfect")
        cands = [j for j in pool if j not in A]
        if not cands:
            raise Undefined("6.4.3 CircleFormation 1(d): R \\ A_i is empty")
        out: list[Move] = []
        for j in _closest(v, cands, beta):
            out.extend(_go_or_aside(v, j, beta, "6.4.3 CircleFormation 1(d): perfect"))
        return tuple(out)
    # case 2: no agreement, f_i on the y-axis; one vertex per open half-plane
    sides = [(h, P[t[0]]) for h in (1, -1) for t in [top_empty_vertex(v, P, h)] if t]
    if not sides:
        raise Undefined("6.4.3 CircleFormation 2: no empty vertex off the y-axis (a vertex of "
                        "P_i on the y-axis is never filled)")
    if len(B) > 2:
        return _down_top(v, B, "6.4.3 CircleFormation 2(a): |B_i| > 2")
    perfect = is_perfect(v, i, P)
    if not B and not perfect:
        out = []
        for h, beta in sides:
            out.extend(_on_circle_below(v, i, beta, f"6.4.3 CircleFormation 2(c) (H{h:+d})"))
        return tuple(out)
    src = sorted(B) if B else [j for j in pool if j not in A]
    if not src:
        raise Undefined("6.4.3 CircleFormation 2(d): R \\ A_i is empty")
    picks = {h: _closest(v, src, beta) for h, beta in sides}
    out = []
    for h, beta in sides:
        for j in picks[h]:
            other = [b for g, b in sides if g != h and j in picks[g]]
            if other and sign(norm2(v.R[j] - other[0]) - norm2(v.R[j] - beta)) < 0:
                continue   # "If R_j = R_k ... select the ... closest" (l.2637): the other one
            case = (f"6.4.3 CircleFormation 2({'b' if B else 'd'}) (H{h:+d})")
            out.extend(_go_or_down(v, j, beta, case) if B else _go_or_aside(v, j, beta, case))
    return tuple(out)
