"""MovetoDestination (Subprocedure 3.1, Section 3.4.4): the candidate's destination and path.

The candidate robot ``r_i`` sits at the origin of its local frame (the snapshot's frame); the
target fixed point is ``f_j``. Three cases of the subprocedure (seed text lines ~560-612):

* ``d(r_i, f_j) < rho`` (lines 1-20): move outwards along ``l_ji`` to ``q`` on ``C(f_j, rho)``;
  if ``q`` is occupied, turn by ``pi/4`` (line 9) or by half the angle towards the nearest
  robot ``r_u`` on the circle, at most ``pi/4`` (line 15).
* ``d > rho`` and ``r_i f_j`` cuts no saturated circle (lines 22-38): straight to ``p(t)``; if
  ``p(t)`` is occupied, along one of the tangents (line 28) or the bisector towards the nearest
  robot ``r_k`` on the circle (line 34).
* ``d > rho`` and ``r_i f_j`` cuts a saturated circle ``C(f_u, rho)`` (lines 40-50): to the first
  crossing ``q``; if occupied, along the bisector of half the smaller of the angles to the tangent
  ``t^a`` (from ``r_i`` to ``C(f_u, rho)``, on the side of ``r_k``) and to ``r_k`` (line 47).

Where the text allows several outcomes ("one of the tangents", a turn by ``pi/4`` to either
side, two nearest robots at the same angle) the plan lists every allowed destination and the
adversary picks. The choices made where the text is unclear are in docs/interpretations.md
(section 3.4.4).

Also here: :func:`move_straight`, the deliberately broken test variant that always moves
straight to ``p(t)`` (or ``q``), with no collision avoidance.

Exactness: directions at ``pi/4`` are rational (``u +- perp(u)``); bisectors are
``u |w| + w |u|``; intersections with circles take one square root.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

from ..geometry import (ORIGIN, Point, compare_angles, cross, dot, norm2, on_circle, pt,
                        ray_circle, segment_circle, tangent_points)
from ..geometry.constructions import bisector_direction, project_to_circle
from ..numbers import Real, sign

__all__ = ["Target", "move_to_destination", "move_straight", "first_saturated_cut"]


@dataclass(frozen=True)
class Target:
    """The data Subprocedure 3.1 needs, in the candidate's local frame (candidate at origin).

    Attributes
    ----------
    f : Point
        The target fixed point ``f_j``.
    rho : Real
        The radius of the circles.
    others : tuple of Point
        The other robots' positions.
    saturated : tuple of Point
        The saturated fixed points (their circles are obstacles, lines 23 and 40).
    side : int
        0: no restriction. +1 / -1: the candidate must stay in the half-plane ``x > x0`` /
        ``x < x0`` (two candidates in different half-planes, last paragraph of Section 3.4.4).
    x0 : Real
        Abscissa of the y-axis (used only when ``side != 0``).
    """

    f: Point
    rho: Real
    others: tuple[Point, ...]
    saturated: tuple[Point, ...] = ()
    side: int = 0
    x0: Real = 0
    line46: str = "stay"
    """Reading ``subproc-3.1.line46`` (docs/interpretations.md, "3.4.4 Subprocedure 3.1 line 46
    ..."): ``stay`` (no ``r_k`` exists: the step is undefined, the robot stays) or
    ``drop-rk-term`` (the minimum of line 47 without its missing ``r_k`` term: half the angle
    to the tangent ``t^a``, either tangent a choice)."""
    obstacles: str = "closed"
    """Reading ``subproc-3.1.halfplane`` (l.650): a half-plane-restricted candidate considers
    the robots of its ``closed`` half-plane (axis robots are obstacles) or of the ``open`` one."""


def _occupied(t: Target, p: Point) -> bool:
    return any(p == r for r in t.others)


def _ray_hit(d: Point, c: Point, r2: Real) -> Point | None:
    """The nearest point of the circle on the open ray from the origin in direction ``d``."""
    hits = [q for q in ray_circle(ORIGIN, d, c, r2) if sign(norm2(q)) > 0]
    return hits[0] if hits else None


def _perp_towards(u: Point, w: Point) -> Point:
    """``u`` turned by 90 degrees towards the side of ``w``."""
    p = Point(-u.y, u.x)
    return p if sign(cross(u, w)) >= 0 else -p


def _in_side(t: Target, p: Point) -> bool:
    return t.side == 0 or sign(p.x - t.x0) * t.side >= 0


def _side_filter(t: Target, pts: Sequence[Point]) -> list[Point]:
    """Robot positions relevant to a half-plane-restricted candidate (its closed half-plane;
    the open one under the reading ``subproc-3.1.halfplane=open``)."""
    if t.side != 0 and t.obstacles == "open":
        return [p for p in pts if sign(p.x - t.x0) * t.side > 0]
    return [p for p in pts if _in_side(t, p)]


def _keep_side(t: Target, dests: list[Point]) -> list[Point]:
    kept = [d for d in dests if _in_side(t, d)]
    return kept or dests


def _not_collinear(pts: Sequence[Point], u: Point) -> list[Point]:
    return [p for p in pts if sign(cross(u, p)) != 0]


def _smallest_angle(u: Point, pts: Sequence[Point]) -> list[Point]:
    """The points ``p`` minimising the angle between ``u`` and ``p`` (ties: all of them)."""
    best: list[Point] = []
    for p in pts:
        if not best:
            best = [p]
            continue
        c = compare_angles(u, p, u, best[0])
        if c < 0:
            best = [p]
        elif c == 0:
            best.append(p)
    return best


def _on_target_circle(t: Target) -> list[Point]:
    r2 = t.rho * t.rho
    return [r for r in t.others if on_circle(t.f, r2, r)]


def move_to_destination(t: Target) -> tuple[list[Point], str]:
    """Subprocedure 3.1: the allowed destinations (local frame) and the line that chose them.

    Parameters
    ----------
    t : Target
        The candidate's view (candidate at the origin).

    Returns
    -------
    (list of Point, str)
        One or more destinations (the adversary picks) and a reason citing the line.
    """
    r2 = t.rho * t.rho
    s = sign(norm2(t.f) - r2)
    if s < 0:
        return _inside(t)
    if s == 0:
        return [ORIGIN], "Subprocedure 3.1: already on C(f_j, rho) (no case applies; stay)"
    cut = first_saturated_cut(t)
    if cut is None:
        return _outside_free(t)
    return _outside_cut(t, *cut)


def _inside(t: Target) -> tuple[list[Point], str]:
    r2 = t.rho * t.rho
    if sign(norm2(t.f)) == 0:
        q = t.f + pt(0, t.rho)
        if not _occupied(t, q):
            return [q], "Subprocedure 3.1 line 2: r_i = f_j, l_ji taken upwards (+y)"
        u = q
    else:
        q = project_to_circle(ORIGIN, t.f, t.rho)
        if not _occupied(t, q):
            return [q], "Subprocedure 3.1 line 5: q on l_ji"
        u = q  # direction r_i -> q
    on = _not_collinear(_side_filter(t, _on_target_circle(t)), u)
    if not on:
        dirs = [u + Point(-u.y, u.x), u - Point(-u.y, u.x)]
        hits = [h for h in (_ray_hit(d, t.f, r2) for d in dirs) if h is not None]
        return _keep_side(t, hits), "Subprocedure 3.1 line 9: B_1 at pi/4 from l_ji"
    out = []
    for ru in _smallest_angle(u, on):
        if sign(dot(u, ru)) > 0:             # angle < pi/2: half of it
            d = bisector_direction(u, ru)
        else:                                # angle >= pi/2: half of pi/2
            p = _perp_towards(u, ru)
            d = u + p
        h = _ray_hit(d, t.f, r2)
        if h is not None:
            out.append(h)
    return _keep_side(t, out), "Subprocedure 3.1 line 15: B_2 at min(pi/2, angle r_u)/2"


def _outside_free(t: Target) -> tuple[list[Point], str]:
    r2 = t.rho * t.rho
    p = project_to_circle(ORIGIN, t.f, t.rho)
    if not _occupied(t, p):
        return [p], "Subprocedure 3.1 line 25: q(t) = p(t)"
    on = _not_collinear(_side_filter(t, _on_target_circle(t)), t.f)
    if not on:
        tps = tangent_points(ORIGIN, t.f, r2)
        return _keep_side(t, tps), "Subprocedure 3.1 line 28: one of the tangents t^a"
    out = []
    for rk in _smallest_angle(t.f, on):
        h = _ray_hit(bisector_direction(t.f, rk), t.f, r2)
        if h is not None:
            out.append(h)
    return _keep_side(t, out), "Subprocedure 3.1 line 34: bisector B_1 towards r_k"


def first_saturated_cut(t: Target) -> tuple[Point, Point] | None:
    """``(f_u, q)``: the first saturated circle met by the segment ``r_i f_j`` and the nearest
    crossing ``q`` (Subprocedure 3.1 lines 40-41), or None when no saturated circle is cut.

    A circle counts as cut when the segment meets it at a point other than ``r_i`` (tangency
    included; see docs/interpretations.md).
    """
    r2 = t.rho * t.rho
    best: tuple[Point, Point] | None = None
    for fu in t.saturated:
        hits = [q for q in segment_circle(ORIGIN, t.f, fu, r2) if sign(norm2(q)) > 0]
        if hits and (best is None or sign(norm2(hits[0]) - norm2(best[1])) < 0):
            best = (fu, hits[0])
    return best


def _outside_cut(t: Target, fu: Point, q: Point) -> tuple[list[Point], str]:
    r2 = t.rho * t.rho
    if not _occupied(t, q):
        return [q], "Subprocedure 3.1 line 43: q on the first saturated circle C(f_u)"
    on_u = [r for r in t.others if on_circle(fu, r2, r)]
    cand = _not_collinear(_side_filter(t, on_u), t.f)
    out = []
    for rk in _smallest_angle(t.f, cand):
        tas = [p for p in tangent_points(ORIGIN, fu, r2) if sign(cross(t.f, p))
               == sign(cross(t.f, rk))]
        w = rk
        if tas and compare_angles(t.f, tas[0], t.f, rk) < 0:
            w = tas[0]
        h = _ray_hit(bisector_direction(t.f, w), fu, r2)
        if h is not None:
            out.append(h)
    if not out and t.line46 == "drop-rk-term":
        for ta in tangent_points(ORIGIN, fu, r2):
            h = _ray_hit(bisector_direction(t.f, ta), fu, r2)
            if h is not None and not _occupied(t, h):
                out.append(h)
        if out:
            return (_keep_side(t, out), "Subprocedure 3.1 line 47 without r_k (reading "
                    "subproc-3.1.line46=drop-rk-term): B_1 half the angle to t^a on C(f_u)")
    if not out:
        return [ORIGIN], "Subprocedure 3.1 line 46: no r_k found on C(f_u) (stay)"
    return _keep_side(t, out), "Subprocedure 3.1 line 47: B_1 half of min(t^a, r_k) on C(f_u)"


def move_straight(t: Target) -> tuple[list[Point], str]:
    """TEST VARIANT (deliberately broken): Subprocedure 3.1 without collision avoidance.

    Always moves straight to ``p(t)`` (outside) or ``q`` on ``l_ji`` (inside), whatever robots or
    saturated circles are in the way. Used only by the model checker's quality test.
    """
    if sign(norm2(t.f)) == 0:
        return [t.f + pt(t.rho, 0)], "TEST VARIANT: straight (at f_j: +x)"
    p = project_to_circle(ORIGIN, t.f, t.rho)
    return [p], "TEST VARIANT: straight to p(t), no collision avoidance"
