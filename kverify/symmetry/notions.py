"""The symmetry notions the Chapter 4 and 5 algorithms use, one small function each.

Section 4.2.2 (the partition FASYM / FREFL / FCHIR / FMULT), Section 4.2.3 (``L``, ``L'``,
``Z``, ``D``, ``L_R``), Section 4.2.4 (the global y-axis for FASYM and FREFL, the wedges ``W1``
with the agreed chirality for FCHIR, the wedges ``W2`` for FMULT and their local y-axes),
Definition 4.2.3 (virtual robot positions) and Definition 5.3.2 (master rays).

Conventions: every direction is an exact vector (not normalised); the views used to break ties
are computed from the fixed points alone (``docs/interpretations.md``, "4.2.4 views in the
agreements"). ``F`` with a single point has infinitely many lines of symmetry; the functions that
would need them say so (``ValueError``) instead of inventing a finite list.

Examples
--------
>>> from kverify.configuration import Configuration
>>> from kverify.geometry import pt
>>> c = Configuration(robots=(pt(0, 3), pt(1, 1), pt(3, 1), pt(0, -1)),
...                   fixed=(pt(2, 0), pt(-2, 0), pt(0, 1), pt(0, -1)), k=1)
>>> f_partition(c), len(lines_of_symmetry_F(c)), len(lines_with_fixed_points(c))
('FMULT', 2, 2)
>>> [c.robots.index(r) for r in z_set(c)], [c.robots.index(r) for r in l_r_set(c)]
([0, 3], [0])
>>> d_radius(c)                      # R \\ Z = {(1, 1), (3, 1)}
mpq(1,1)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

from ..configuration import Configuration
from ..geometry import (Isometry, Point, angle_cmp, bisector_direction, cross, dot, norm2,
                        point_on_ray, reflection)
from ..numbers import Q, Real, sign, sqrt
from ..vocabulary import Term
from .config_groups import fixed_group
from .group import Axis
from .mec import minimum_enclosing_circle
from .views import View, fixed_view, view_minus, view_plus

__all__ = ["NoAxisClass", "NO_AXIS_CLASSES", "f_c", "f_partition", "lines_of_symmetry_F", "lines_with_fixed_points",
           "half_lines", "z_set", "d_radius", "l_r_set", "YAxis", "Wedge", "global_y_axis",
           "wedges_w1", "wedges_w2", "VirtualPosition", "virtual_robot_positions",
           "MasterRay", "master_rays"]


class NoAxisClass(Term):
    """The partition of Section 4.2.2 by the symmetries of the fixed points ``F``."""

    FASYM = "FASYM"
    """No symmetry."""
    FREFL = "FREFL"
    """Exactly one line of symmetry."""
    FCHIR = "FCHIR"
    """Rotations only (no line of symmetry)."""
    FMULT = "FMULT"
    """Two or more lines of symmetry (a single fixed point: every line through it)."""


NO_AXIS_CLASSES: tuple[NoAxisClass, ...] = tuple(NoAxisClass)
"""The classes of Section 4.2.2 in order: ``('FASYM', 'FREFL', 'FCHIR', 'FMULT')``."""


def f_c(c: Configuration) -> Point:
    """``F_c``, the centre of gravity of the fixed points (Section 3.2)."""
    return c.centroid()


def _single_point(c: Configuration) -> bool:
    return c.m == 1


def f_partition(c: Configuration) -> NoAxisClass:
    """The class of Section 4.2.2: ``'FASYM'``, ``'FREFL'``, ``'FCHIR'`` or ``'FMULT'``.

    Depends on ``F`` only. A single fixed point has every line through it as a line of
    symmetry: ``'FMULT'``.
    """
    g = fixed_group(c)
    if g.is_infinite():
        return NoAxisClass.FMULT
    if len(g.axes) >= 2:
        return NoAxisClass.FMULT
    if len(g.axes) == 1:
        return NoAxisClass.FREFL
    return NoAxisClass.FCHIR if g.rotation_order > 1 else NoAxisClass.FASYM


def lines_of_symmetry_F(c: Configuration) -> tuple[Axis, ...]:
    """``L``: all the lines of symmetry of ``F`` (Section 4.2.3), each through ``F_c``.

    Raises ValueError when ``m = 1`` (infinitely many lines).
    """
    if _single_point(c):
        raise ValueError("F is a single point: every line through it is a line of symmetry")
    return fixed_group(c).axes


def _on_line(axis: Axis, p: Point) -> bool:
    return sign(cross(axis.direction, p - axis.point)) == 0


def lines_with_fixed_points(c: Configuration) -> tuple[Axis, ...]:
    """``L' = {L in L : L meets F}`` (Section 4.2.3)."""
    return tuple(a for a in lines_of_symmetry_F(c) if any(_on_line(a, f) for f in c.fixed))


def half_lines(c: Configuration, axes: Sequence[Axis] | None = None) -> tuple[Point, ...]:
    """Directions of the half-lines ``h_j`` from ``F_c`` along the lines (default ``L``)."""
    lines = lines_of_symmetry_F(c) if axes is None else axes
    return tuple(d for a in lines for d in (a.direction, -a.direction))


def _farthest(fc: Point, pts: Sequence[Point]) -> list[Point]:
    if not pts:
        return []
    d2 = [norm2(p - fc) for p in pts]
    top = max(d2)
    return [p for p, d in zip(pts, d2) if sign(d - top) == 0]


def z_set(c: Configuration) -> tuple[Point, ...]:
    """``Z``: on every half-line ``h_j`` along a line of ``L``, the robots farthest from ``F_c``.

    Section 4.2.3. A half-line starts at ``F_c`` and includes it (a robot at ``F_c`` is in ``Z``
    when some half-line carries no other robot). ``Z`` is empty when ``L`` is; for ``m = 1``
    every half-line from ``F_c`` lies along a line of symmetry. Returned in robot order.
    """
    fc = f_c(c)
    if _single_point(c):
        dirs = [r - fc for r in c.robots if sign(norm2(r - fc)) != 0]
        dirs.append(_free_direction(c, fc))
    else:
        dirs = list(half_lines(c))
    chosen: set[Point] = set()
    for d in dirs:
        chosen.update(_farthest(fc, [r for r in c.robots if point_on_ray(fc, d, r)]))
    return tuple(r for r in c.robots if r in chosen)


def _free_direction(c: Configuration, fc: Point) -> Point:
    """A direction from ``F_c`` carrying no robot except one at ``F_c`` (m = 1 only)."""
    used = [r - fc for r in c.robots if sign(norm2(r - fc)) != 0]
    k = 0
    while True:
        cand = Point(Q(1), Q(k))
        if not any(sign(cross(cand, u)) == 0 and sign(dot(cand, u)) > 0 for u in used):
            return cand
        k += 1


def d_radius(c: Configuration) -> Real | None:
    """``D``: the radius of the minimum enclosing circle of ``R \\ Z`` (Section 4.2.3).

    Exact (rational or a square root); None when ``R \\ Z`` is empty.
    """
    z = set(z_set(c))
    rest = [r for r in c.robots if r not in z]
    mec = minimum_enclosing_circle(rest)
    return None if mec is None else sqrt(mec[1])


def l_r_set(c: Configuration) -> tuple[Point, ...]:
    """``L_R``: the robots of ``Z`` farthest from ``F_c`` (Section 4.2.3)."""
    z = z_set(c)
    far = set(_farthest(f_c(c), list(z)))
    return tuple(r for r in z if r in far)


# -- agreements of Section 4.2.4 -------------------------------------------------------------
@dataclass(frozen=True)
class YAxis:
    """An agreed y-axis: origin ``F_c``, positive direction, and the fixed points that fixed it."""

    origin: Point
    direction: Point
    reason: str
    witnesses: tuple[int, ...]
    extrapolated: bool = False


def _vk(views: list[View | None], j: int) -> View:
    """The view of fixed point ``j`` (which must not lie at ``F_c``)."""
    v = views[j]
    if v is None:
        raise ValueError(f"fixed point {j} lies at F_c and has no view")
    return v


def _fixed_views(c: Configuration) -> list[View | None]:
    fc = f_c(c)
    return [None if sign(norm2(f - fc)) == 0 else fixed_view(c, j)
            for j, f in enumerate(c.fixed)]


def global_y_axis(c: Configuration) -> YAxis | None:
    """The global y-axis of Section 4.2.4 for FASYM (item 1) and FREFL (item 2).

    FASYM: the farthest fixed point from ``F_c`` (ties: minimum view) gives the positive
    direction. FREFL: the y-axis is ``L``; among the symmetric pairs of fixed points not
    collinear with ``F_c``, the farthest pair (ties: the pair closest to the axis, then the one
    with the minimum view) gives the positive direction ``F_c -> midpoint``. Returns None when
    the class is neither.

    Notes
    -----
    When FREFL has no such pair (for instance every fixed point on ``L``) the thesis leaves the
    direction undefined; kverify then points it at the farthest fixed point on ``L`` (ties: the
    minimum view) and sets ``extrapolated`` (``docs/interpretations.md``, "4.2.4 FREFL with all
    fixed points on the line of symmetry").
    """
    cls = f_partition(c)
    if cls == NoAxisClass.FASYM:
        return _y_axis_asym(c)
    if cls == NoAxisClass.FREFL:
        return _y_axis_refl(c)
    return None


def _y_axis_asym(c: Configuration) -> YAxis:
    fc = f_c(c)
    far = _farthest(fc, list(c.fixed))
    views = _fixed_views(c)
    j = min((c.fixed.index(f) for f in far), key=lambda j: _vk(views, j))
    return YAxis(fc, c.fixed[j] - fc, "4.2.4(1): farthest fixed point, ties by minimum view",
                 (j,))


def _mirror_pairs(c: Configuration, g: Isometry, fc: Point) -> list[tuple[int, int]]:
    index = {f: j for j, f in enumerate(c.fixed)}
    pairs = []
    for i, f in enumerate(c.fixed):
        j = index[g.apply(f)]
        if i < j and sign(cross(f - fc, c.fixed[j] - fc)) != 0:
            pairs.append((i, j))
    return pairs


def _y_axis_refl(c: Configuration) -> YAxis | None:
    fc = f_c(c)
    grp = fixed_group(c)
    axis, g = grp.axes[0], grp.reflections[0]
    pairs = _mirror_pairs(c, g, fc)
    if not pairs:
        return _y_axis_on_line(c, axis, fc)
    dist = [norm2(c.fixed[i] - fc) for i, _ in pairs]
    top = max(dist)
    pairs = [p for p, d in zip(pairs, dist) if sign(d - top) == 0]
    gap = [norm2(c.fixed[i] - c.fixed[j]) for i, j in pairs]   # closer to the axis: smaller
    low = min(gap)
    pairs = [p for p, d in zip(pairs, gap) if sign(d - low) == 0]
    views = _fixed_views(c)
    i, j = min(pairs, key=lambda ij: min(_vk(views, ij[0]), _vk(views, ij[1])))
    mid = (c.fixed[i] + c.fixed[j]) / 2
    return YAxis(fc, _along(axis.direction, mid - fc),
                 "4.2.4(2): farthest symmetric pair, ties by axis distance then view", (i, j))


def _y_axis_on_line(c: Configuration, axis: Axis, fc: Point) -> YAxis | None:
    on = [j for j, f in enumerate(c.fixed) if _on_line(axis, f) and sign(norm2(f - fc)) != 0]
    if not on:
        return None
    far = set(_farthest(fc, [c.fixed[j] for j in on]))
    views = _fixed_views(c)
    j = min((j for j in on if c.fixed[j] in far), key=lambda j: _vk(views, j))
    return YAxis(fc, _along(axis.direction, c.fixed[j] - fc),
                 "extrapolated: no symmetric pair off F_c; farthest fixed point on L, ties by "
                 "minimum view", (j,), extrapolated=True)


def _along(d: Point, v: Point) -> Point:
    """``d`` or ``-d``, whichever points the way of ``v`` (``v`` lies on the line of ``d``)."""
    return d if sign(dot(d, v)) >= 0 else -d


@dataclass(frozen=True)
class Wedge:
    """A wedge at ``F_c`` from boundary ``start`` to ``end`` swept ``clockwise`` (true sense).

    ``y_axis`` is the local positive y-direction (the wedge bisector, away from ``F_c``).
    ``includes_start``: the boundary half-line ``start`` belongs to the wedge (``V_i u T_i``).
    """

    apex: Point
    start: Point
    end: Point
    clockwise: bool
    y_axis: Point
    includes_start: bool


def _sweep_bisector(a: Point, b: Point, clockwise: bool) -> Point:
    """The bisector of the angle swept from ``a`` to ``b`` (clockwise or counter-clockwise)."""
    cr = cross(a, b)
    s = -sign(cr) if clockwise else sign(cr)
    if s == 0:                                    # half-turn (or full turn for one boundary)
        return Point(a.y, -a.x) if clockwise else Point(-a.y, a.x)
    inner = bisector_direction(a, b)
    return inner if s > 0 else -inner


def _ccw_sorted(dirs: Sequence[Point]) -> list[Point]:
    from functools import cmp_to_key

    return sorted(dirs, key=cmp_to_key(angle_cmp))


def wedges_w1(c: Configuration) -> tuple[tuple[Wedge, ...], bool] | None:
    """``W1`` for FCHIR (Section 4.2.4 item 3) and the agreed chirality.

    ``f`` is the fixed point of minimum view (fixed points only), ``Hf`` its orbit under the
    rotations of ``F``; the half-lines ``T_i`` through ``Hf`` bound the wedges ``V_i``, each
    swept in the agreed clockwise sense from ``T_i``. Returns ``(wedges, agreed_is_clockwise)``:
    the agreed clockwise sense is the true one when ``V(f) = V+(f)``. None unless FCHIR.
    """
    if f_partition(c) != NoAxisClass.FCHIR:
        return None
    fc = f_c(c)
    views = _fixed_views(c)
    j = min((i for i, v in enumerate(views) if v is not None), key=lambda i: _vk(views, i))
    f_only = Configuration(robots=(), fixed=c.fixed, k=c.k)
    clockwise = view_plus(f_only, j) < view_minus(f_only, j)
    orbit = fixed_group(c).orbit_of(j)
    dirs = _ccw_sorted([c.fixed[i] - fc for i in orbit])
    if clockwise:
        dirs = [dirs[0]] + dirs[:0:-1]
    wedges = tuple(Wedge(fc, a, b, clockwise, _sweep_bisector(a, b, clockwise), True)
                   for a, b in zip(dirs, dirs[1:] + dirs[:1]))
    return wedges, clockwise


def wedges_w2(c: Configuration) -> tuple[Wedge, ...] | None:
    """``W2`` for FMULT (Section 4.2.4 item 4); None unless FMULT with finitely many lines.

    With ``L' != {}``: the half-lines ``h_i`` along ``L'``, the bisectors ``B_i`` of
    ``h_i F_c h_{i+1}``, and the wedges between ``B_{i-1}`` and ``B_i``. With ``L' = {}``: the
    half-lines along ``L`` are the wedge boundaries. Swept counter-clockwise (no chirality).
    """
    if f_partition(c) != NoAxisClass.FMULT or _single_point(c):
        return None
    fc = f_c(c)
    lp = lines_with_fixed_points(c)
    hs = _ccw_sorted(half_lines(c, lp if lp else None))
    if lp:
        bis = [_sweep_bisector(a, b, False) for a, b in zip(hs, hs[1:] + hs[:1])]
        bounds = bis[-1:] + bis[:-1]
        pairs = list(zip(bounds, bis))
    else:
        pairs = list(zip(hs, hs[1:] + hs[:1]))
    return tuple(Wedge(fc, a, b, False, _sweep_bisector(a, b, False), True) for a, b in pairs)


# -- Definition 4.2.3 and Definition 5.3.2 ---------------------------------------------------
@dataclass(frozen=True)
class VirtualPosition:
    """A mirror image of robot ``robot`` in the line ``axis`` of ``L'`` (Definition 4.2.3)."""

    point: Point
    robot: int
    axis: int
    occupied: bool


def virtual_robot_positions(c: Configuration) -> tuple[VirtualPosition, ...]:
    """Definition 4.2.3: points symmetric to some robot about a line of ``L'``.

    Every pair (robot, line) gives one record; ``occupied`` says whether the image is itself a
    robot position (for a robot on the line it is the robot). Raises ValueError for ``m = 1``.
    """
    robots = set(c.robots)
    out = []
    for a_i, axis in enumerate(lines_with_fixed_points(c)):
        g = reflection(axis.point, axis.direction)
        for r_i, r in enumerate(c.robots):
            p = g.apply(r)
            out.append(VirtualPosition(p, r_i, a_i, p in robots))
    return tuple(out)


@dataclass(frozen=True)
class MasterRay:
    """A master ray (Definition 5.3.2): direction from ``F_c`` and the fixed points on it."""

    direction: Point
    fixed: tuple[int, ...]
    chosen: int


def master_rays(c: Configuration, highest: bool = False) -> tuple[MasterRay, ...]:
    """Definition 5.3.2: rays from ``F_c`` through a fixed point of extreme view.

    Views are computed from the fixed points only. By default the *minimum* view (seed line
    1924, "the fixed point with the minimum configuration view", consistent with Chapter 4);
    ``highest=True`` is the literal Definition 5.3.2 ("highest configuration view", line 1811).
    See ``docs/interpretations.md``, "5.3.2 Master ray". Several rays when views tie.
    """
    fc = f_c(c)
    views = _fixed_views(c)
    valid = [j for j, v in enumerate(views) if v is not None]
    if not valid:
        return ()
    best = (max if highest else min)(_vk(views, j) for j in valid)
    out = []
    for j in valid:
        if views[j] == best:
            d = c.fixed[j] - fc
            on = tuple(i for i in valid if point_on_ray(fc, d, c.fixed[i]))
            out.append(MasterRay(d, on, j))
    return tuple(out)
