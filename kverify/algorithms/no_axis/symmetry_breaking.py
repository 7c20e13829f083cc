"""SymmetryBreaking (Section 4.4.1, seed lines ~1240-1300): Definition 4.4.1, phases P1-P3,
movements m1-m3 and Table 4.1.

* :func:`region` -- Definition 4.4.1: ``h_j^+``, ``h_j^-``, ``Region(h_j)`` (the angle ``alpha``
  is never defined: reading ``no-axis.alpha``), :func:`d_j1`, :func:`d_j2` (``D_j2`` is used
  but never defined: reading ``no-axis.D_j2``).
* :func:`p1`, :func:`p2`, :func:`p3` -- the phases of Section 4.4.1.1 (seed lines 1251-1253).
* :func:`m1`, :func:`m2`, :func:`m3` -- the movements of Section 4.4.1.2 (seed lines 1259-1267).
* :data:`TABLE_4_1`, :func:`sb_phase`, :func:`symmetry_breaking`.

``D`` (the radius of the minimum enclosing circle of ``R \\ Z``) is undefined when ``R = Z``:
reading ``no-axis.D-empty``. The absolute ``2`` is ``2 * unit`` (reading ``no-axis.unit``).

Examples
--------
>>> from kverify.configuration import Configuration
>>> from kverify.geometry import pt
>>> from kverify.algorithms.no_axis.common import Scene
>>> c = Configuration(robots=(pt(0, 1), pt(0, -5)), fixed=(pt(-2, 0), pt(2, 0)), k=1)
>>> sc = Scene(c, 1)                   # symmetric about the y-axis, both robots on it
>>> p1(sc), p2(sc), sb_phase(sc)       # L_R = {r1}, D = 0, d(F_c, r1) = 5 < D + 2 rho_1 = 8
(True, False, 'P1')
>>> m1(sc).choices[0].dest             # out along h_j to distance 8
Point(0, -3)
"""

from __future__ import annotations

from dataclasses import dataclass
from ...geometry import Point, bisector_direction, compare_angles, cross, dot, norm, norm2, reflection
from ...geometry.radii import constructible_k, cos_two_pi_over
from ...numbers import Q, Real, sign, sqrt
from ...numbers.order import ExactKey
from ...readings import Reading, register
from ...symmetry.notions import (d_radius, half_lines, l_r_set, lines_of_symmetry_F,
                                 virtual_robot_positions)
from ..base import Plan
from .common import Scene, within_angle

__all__ = ["ALPHA", "D_J2", "D_EMPTY", "Region", "region", "robots_in_region", "d_j1", "d_j2",
           "big_d", "symmetric_lines_with_robots", "p1", "p2", "p3", "m1", "m2", "m3",
           "TABLE_4_1", "sb_phase", "symmetry_breaking", "virtual_points", "dist"]

ALPHA = register(Reading(
    "no-axis.alpha", "4.4.1",
    "Definition 4.4.1: \"h_j^+ ... makes an angle alpha/p from h_j ... where p is the smallest "
    "positive integer for which there are no fixed points within alpha/p from h_j\"; alpha is "
    "never defined",
    values=("half-line-gap", "nearest-fixed"), default="half-line-gap",
    meaning={"half-line-gap": "alpha = pi/|L|, the angle between h_j and the neighbouring "
                              "half-lines along the lines of L",
             "nearest-fixed": "alpha = the angle between h_j and the nearest fixed point off "
                              "h_j (so p = 2: half of it)"},
    scope=("no-axis",)))

D_J2 = register(Reading(
    "no-axis.D_j2", "4.4.1",
    "P3: \"D_j1 - D_j2 > 2\"; Definition 4.4.1 defines D_j1 only",
    values=("second-farthest", "second-farthest-zero", "D"), default="second-farthest",
    meaning={"second-farthest": "D_j2 = the distance from F_c of the second robot of "
                                "Region(h_j) in decreasing distance (ties count); undefined "
                                "(P3 false in that region) with a single robot",
             "second-farthest-zero": "as second-farthest, D_j2 = 0 with a single robot",
             "D": "D_j2 = D (the radius of the MEC of R \\ Z, Section 4.2.3)"},
    scope=("no-axis",)))

D_EMPTY = register(Reading(
    "no-axis.D-empty", "4.2.3",
    "\"D denotes the radius of the minimum enclosing circle for R(t) \\ Z\": undefined when "
    "every robot is in Z",
    values=("zero", "undefined"), default="zero",
    meaning={"zero": "D = 0 (the enclosing circle of no point)",
             "undefined": "P1, P2 are false (no phase defined through D)"},
    scope=("no-axis",)))

_P_MAX = 4096


def dist(a: Point, b: Point) -> Real:
    """Euclidean distance (exact: a square root)."""
    return sqrt(norm2(a - b))


@dataclass(frozen=True)
class Region:
    """``Region(h_j)`` (Definition 4.4.1): half-line ``h`` from ``F_c`` and half-angle data.

    ``m`` is set for ``alpha = pi/|L|`` (half-angle ``pi/m``); ``bis`` for the nearest-fixed
    reading (the boundary ``h^+`` is the bisector of ``h`` and the nearest fixed point).
    """

    apex: Point
    h: Point
    m: int | None = None
    bis: Point | None = None

    def contains(self, p: Point) -> bool:
        """Closed region, ``F_c`` included."""
        v = p - self.apex
        if sign(norm2(v)) == 0:
            return True
        if self.m is not None:
            return within_angle(self.h, v, self.m)
        assert self.bis is not None
        return compare_angles(self.h, v, self.h, self.bis) <= 0

    def boundaries(self) -> tuple[Point, Point]:
        """Directions of ``h_j^+`` and ``h_j^-`` (either order; exact)."""
        if self.bis is not None:
            b = self.bis
            # mirror of b in the line of h
            hh = norm2(self.h)
            t = 2 * dot(b, self.h) / hh
            return b, self.h * t - b
        assert self.m is not None   # a half-line either bisects (bis) or has an angle pi/m
        if not constructible_k(2 * self.m):
            raise ValueError(f"h_j^+ at angle pi/{self.m}: not constructible with square roots")
        co = cos_two_pi_over(2 * self.m)
        si = sqrt(1 - co * co)
        h = self.h
        return (Point(h.x * co - h.y * si, h.x * si + h.y * co),
                Point(h.x * co + h.y * si, -h.x * si + h.y * co))


def region(sc: Scene, h: Point) -> Region:
    """``Region(h_j)`` of Definition 4.4.1 under the reading ``no-axis.alpha``."""
    return sc.cached(("region", h), lambda: _region(sc, h))   # a Point key: never a minimal polynomial


def _region(sc: Scene, h: Point) -> Region:
    fc = sc.fc
    offs = [f - fc for f in sc.c.fixed if sign(norm2(f - fc)) != 0
            and not (sign(cross(h, f - fc)) == 0 and sign(dot(h, f - fc)) > 0)]
    if sc.readings.get("no-axis.alpha") == "nearest-fixed":
        if not offs:
            return Region(fc, h, bis=Point(-h.y, h.x))
        best = offs[0]
        for v in offs[1:]:
            if compare_angles(h, v, h, best) < 0:
                best = v
        return Region(fc, h, bis=bisector_direction(h, best))
    n = len(lines_of_symmetry_F(sc.c))
    for p in range(1, _P_MAX):
        if not any(within_angle(h, v, n * p) for v in offs):
            return Region(fc, h, m=n * p)
    raise ValueError("Definition 4.4.1: no p below the bound")


def robots_in_region(sc: Scene, reg: Region) -> list[int]:
    """Indices of the robots in ``Region(h_j)``."""
    return sc.cached(("in-region", reg), lambda: [i for i, r in enumerate(sc.c.robots)
                                                   if reg.contains(r)])


def d_j1(sc: Scene, reg: Region) -> Real | None:
    """``D_j1``: distance from ``F_c`` of a farthest robot in ``Region(h_j)`` (None: empty)."""
    ds = sorted((norm2(sc.c.robots[i] - sc.fc) for i in robots_in_region(sc, reg)), reverse=True)
    return sqrt(ds[0]) if ds else None


def big_d(sc: Scene) -> Real | None:
    """``D`` (Section 4.2.3), with reading ``no-axis.D-empty`` when ``R = Z``."""
    d = sc.cached("D", lambda: d_radius(sc.c))
    if d is None and sc.readings.get("no-axis.D-empty") == "zero":
        return Q(0)
    return d


def d_j2(sc: Scene, reg: Region) -> Real | None:
    """``D_j2`` under the reading ``no-axis.D_j2`` (None: undefined)."""
    r = sc.readings.get("no-axis.D_j2")
    if r == "D":
        return big_d(sc)
    ds = sorted((norm2(sc.c.robots[i] - sc.fc) for i in robots_in_region(sc, reg)), key=_k,
                reverse=True)
    if len(ds) >= 2:
        return sqrt(ds[1])
    return Q(0) if (ds and r == "second-farthest-zero") else None


def _k(x: Real) -> ExactKey:
    return ExactKey(x)


def symmetric_lines_with_robots(sc: Scene) -> list:
    """Lines ``L`` of ``L`` (Section 4.2.3) about which ``C(t)`` is symmetric and ``L n R != {}``."""
    return sc.cached("sym-lines", lambda: _sym_lines(sc))


def _sym_lines(sc: Scene) -> list:
    out = []
    rs = set(sc.c.robots)
    for ax in lines_of_symmetry_F(sc.c):
        g = reflection(ax.point, ax.direction)
        if all(g.apply(r) in rs for r in sc.c.robots) and any(
                sign(cross(ax.direction, r - ax.point)) == 0 for r in sc.c.robots):
            out.append(ax)
    return out


def _close(sc: Scene) -> tuple[list[Point], list[Point]] | None:
    """``L_R`` split into robots with ``d(F_c, r) < D + 2`` and the others (None: D undefined)."""
    return sc.cached("close", lambda: _close_split(sc))


def _close_split(sc: Scene) -> tuple[list[Point], list[Point]] | None:
    d = big_d(sc)
    if d is None:
        return None
    lr = l_r_set(sc.c)
    lim = d + 2 * sc.unit
    near = [r for r in lr if sign(dist(r, sc.fc) - lim) < 0]
    return near, [r for r in lr if r not in near]


def p1(sc: Scene) -> bool:
    """P1 (seed line 1251): symmetric about some ``L`` with a robot on it, and some ``r`` in
    ``L_R`` with ``d(F_c, r) < D + 2``. FMULT only (SymmetryBreaking, Section 4.4.1)."""
    if sc.cls != "FMULT" or not symmetric_lines_with_robots(sc):
        return False
    split = _close(sc)
    return split is not None and bool(split[0])


def p2(sc: Scene) -> bool:
    """P2 (seed line 1252): as P1 but every ``r`` in ``L_R`` has ``d(F_c, r) >= D + 2``."""
    if sc.cls != "FMULT" or not symmetric_lines_with_robots(sc):
        return False
    split = _close(sc)
    return split is not None and not split[0] and bool(split[1])


def _gaps(sc: Scene) -> list[tuple[Region, int, Real]]:
    """Regions ``Region(h_j)`` with ``D_j1 - D_j2 > 2``: (region, farthest robot, D_j2)."""
    out: list[tuple[Region, int, Real]] = []
    for h in half_lines(sc.c):
        reg = region(sc, h)
        d1, d2 = d_j1(sc, reg), d_j2(sc, reg)
        if d1 is None or d2 is None or sign(d1 - d2 - 2 * sc.unit) <= 0:
            continue
        idx = robots_in_region(sc, reg)
        far = [i for i in idx if sign(dist(sc.c.robots[i], sc.fc) - d1) == 0]
        out.extend((reg, i, d2) for i in far)   # several only when D_j2 is not the 2nd farthest
    return out


def p3(sc: Scene) -> bool:
    """P3 (seed line 1253): some ``Region(h_j)`` along a line of ``L`` with ``D_j1 - D_j2 > 2``."""
    return sc.cls == "FMULT" and bool(sc.cached("gaps", lambda: _gaps(sc)))


def virtual_points(sc: Scene) -> list[Point]:
    """The virtual robot positions (Definition 4.2.3), distinct points."""
    return sc.cached("virtual", lambda: _virtual(sc))


def _virtual(sc: Scene) -> list[Point]:
    if sc.cls not in ("FMULT", "FREFL"):
        return []
    out: list[Point] = []
    for v in virtual_robot_positions(sc.c):
        if v.point not in out:
            out.append(v.point)
    return out


def _along(sc: Scene, r: Point, length: Real) -> Point:
    return sc.fc + (r - sc.fc) * (length / dist(r, sc.fc))


def m1(sc: Scene) -> Plan | None:
    """m1 (seed line 1259): a robot of ``L_R`` with ``d < D + 2`` moves out along its half-line
    to the point ``p`` with ``d(F_c, p) = D + 2``. None: I am not a candidate."""
    split = _close(sc)
    me = sc.c.robots[sc.me]
    if split is None or me not in split[0]:
        return None
    lim = big_d(sc) + 2 * sc.unit
    if sign(norm2(me - sc.fc)) == 0:
        dests = [sc.fc + h * (lim / norm(h)) for h in half_lines(sc.c)]
    else:
        dests = [_along(sc, me, lim)]
    return Plan.move([d - me for d in dests], "4.4.1.2 m1: along h_j to d(F_c, p) = D + 2")


def m2(sc: Scene) -> Plan | None:
    """m2 (seed line 1261): a robot of ``L_R`` (``d >= D + 2``) moves along the tangent to
    ``C(F_c, d(F_c, r_i))`` to its crossing ``p1`` or ``p2`` with ``h_j^+`` / ``h_j^-``."""
    split = _close(sc)
    me = sc.c.robots[sc.me]
    if split is None or me not in split[1]:
        return None
    u = me - sc.fc
    h = next(h for h in half_lines(sc.c) if sign(cross(h, u)) == 0 and sign(dot(h, u)) > 0)
    try:
        bounds = region(sc, h).boundaries()
    except ValueError as e:
        return Plan.stay(f"4.4.1.2 m2: undefined ({e})")
    dests = []
    for b in bounds:
        den = dot(b, u)
        if sign(den) <= 0:
            return Plan.stay("4.4.1.2 m2: undefined (the tangent T does not meet h_j^+/h_j^-: "
                             "angle alpha/p >= pi/2)")
        dests.append(sc.fc + b * (norm2(u) / den))
    return Plan.move([d - me for d in dests], "4.4.1.2 m2: along the tangent T to p1 or p2 "
                                               "(arbitrary: the adversary picks)")


def m3(sc: Scene) -> Plan | None:
    """m3 (seed lines 1263-1267): the farthest robot of a ``Region(h_j)`` with
    ``D_j1 - D_j2 > 2`` moves towards ``F_c`` to ``d(F_c, p) = D_j2 + 2``, case (a); case (b)
    (a virtual robot position on ``r_i F_c``) along the ray ``B`` to ``p_3``."""
    me = sc.c.robots[sc.me]
    virt = virtual_points(sc)
    dests: list[Point] = []
    why = ""
    for reg, i, d2 in sc.cached("gaps", lambda: _gaps(sc)):
        if i != sc.me:
            continue
        target = d2 + 2 * sc.unit
        on_path = [v for v in virt if not v == me and _on_seg(v, sc.fc, me)]
        if not on_path:
            dests.append(_along(sc, me, target))
            why = "4.4.1.2 m3(a): towards F_c to d(F_c, p) = D_j2 + 2"
            continue
        u = me - sc.fc
        cands = [p - sc.fc for p in list(sc.c.robots) + virt
                 if reg.contains(p) and sign(norm2(p - sc.fc)) != 0
                 and not (sign(cross(u, p - sc.fc)) == 0 and sign(dot(u, p - sc.fc)) > 0)]
        if not (sign(cross(u, reg.h)) == 0 and sign(dot(u, reg.h)) > 0):
            cands.append(reg.h)
        if not cands:
            return Plan.stay("4.4.1.2 m3(b): undefined (no r_v and r_i on h_j)")
        best = [cands[0]]
        for w in cands[1:]:
            c = compare_angles(u, w, u, best[0])
            if c < 0:
                best = [w]
            elif c == 0 and not any(sign(cross(w, b)) == 0 and sign(dot(w, b)) > 0 for b in best):
                best.append(w)
        for w in best:
            b = bisector_direction(u, w)
            dests.append(sc.fc + b * (target / norm(b)))
        why = "4.4.1.2 m3(b): along B (half the angle to r_v or h_j) to p3"
    if not dests:
        return None
    return Plan.move([d - me for d in dests], why)


def _on_seg(p: Point, a: Point, b: Point) -> bool:
    from ...geometry import on_segment
    return on_segment(p, a, b)


TABLE_4_1 = {
    "P1": ("P1", "¬P1∧P2"),
    "¬P1∧P2": ("¬P1∧P2", "¬P1∧¬P2∧P3"),
    "¬P1∧¬P2∧P3": ("¬P1∧¬P2∧P3", "¬(P1∨P2∨P3)"),
}
"""Table 4.1 (seed line ~1276): phase -> phases allowed after the movement."""


def sb_phase(sc: Scene) -> str:
    """The SymmetryBreaking phase label of Table 4.1 (``¬(P1∨P2∨P3)`` when none)."""
    if p1(sc):
        return "P1"
    if p2(sc):
        return "¬P1∧P2"
    if p3(sc):
        return "¬P1∧¬P2∧P3"
    return "¬(P1∨P2∨P3)"


def symmetry_breaking(sc: Scene) -> Plan:
    """SymmetryBreaking (Section 4.4.1): the movement of the current phase, or stay."""
    ph = sb_phase(sc)
    mv = {"P1": m1, "¬P1∧P2": m2, "¬P1∧¬P2∧P3": m3}.get(ph)
    if mv is None:
        return Plan.stay("SymmetryBreaking: not in P1 v P2 v P3")
    plan = mv(sc)
    if plan is None:
        return Plan.stay(f"SymmetryBreaking ({ph}): not a candidate robot")
    return plan

