"""Shared pieces of AlgorithmNoAxis (Chapter 4): the scene a disoriented robot reconstructs,
exact angle tests, wedge membership, virtual robot positions, and action A1 in a wedge frame.

Everything is computed from the snapshot alone (local frame: origin at the robot, arbitrary
rotation, reflection and scale) and only from what is invariant under those: the partition of
Section 4.2.2, ``F_c``, the lines of symmetry of ``F``, the views of Section 4.2.1 (orientation
free: ``min(V+, V-)``), ratios of lengths. Absolute constants of the text (the ``2`` of
``D + 2``) are measured in the unit of the reading ``no-axis.unit`` (default ``rho_1``,
``docs/interpretations.md`` "4.4.1 Absolute constants without a shared unit").

Seed file: Section 4.2 (lines ~1088-1230) and Section 4.4 (lines ~1232-1600).

Examples
--------
>>> from kverify.geometry import pt
>>> within_angle(pt(1, 0), pt(1, 1), 4), within_angle(pt(1, 0), pt(1, 2), 4)
(True, False)
"""

from __future__ import annotations

from dataclasses import dataclass, field
from dataclasses import replace as dc_replace
from functools import cached_property
from typing import Sequence

from ...configuration import Configuration
from ...errors import InputError
from ...geometry import Point, cross, dot, norm2, on_segment
from ...geometry.radii import rho_1
from ...numbers import Q, Real, sign, sqrt
from ...readings import Reading, Readings, register
from ...geometry.transforms import Isometry
from ...symmetry.automorphisms import automorphism_group
from ...symmetry.config_groups import remember_fixed_group
from ...symmetry.group import Axis, SymmetryGroup
from ...symmetry.notions import Wedge, f_partition
from ...symmetry.views import angle_key
from ..base import Plan, Snapshot
from ...models.goal import circle_status
from ..algorithm_one_axis import View, one_axis_step

__all__ = ["Scene", "scene_of", "seed_fixed_group", "within_angle", "swept_key", "in_wedge", "on_open_segment",
           "AxisView", "sub_view", "run_a1", "UNIT", "A1_AXIS", "P7_FRAME"]

UNIT = register(Reading(
    "no-axis.unit", "4.4.1",
    "\"d(F_c, r) < D + 2\", \"D_j1 - D_j2 > 2\" (Sections 4.4.1.1-4.4.1.2): absolute constants, "
    "but the disoriented robots share no unit of length (Section 4.2)",
    values=("rho1", "rho", "local"), default="rho1",
    meaning={"rho1": "2 means 2 rho_1 (rho_1: minimum distance between two fixed points, the "
                     "length every robot measures alike up to its own scale)",
             "rho": "2 means 2 rho = 2 rho_1 / 3 (the common radius of Section 4.2)",
             "local": "2 in each robot's own unit (literal; not scale-invariant: robots with "
                      "different scales disagree)"},
    scope=("no-axis",)))

A1_AXIS = register(Reading(
    "no-axis.A1-axis", "4.2.4",
    "\"The direction away from F_c and along the wedge bisector is considered as the positive "
    "y-axis direction in a wedge\" (Section 4.2.4) vs Chapter 3, whose y-axis passes through the "
    "centroid of the fixed points it is given",
    values=("bisector", "centroid"), default="bisector",
    meaning={"bisector": "A1 in a wedge: the y-axis is the wedge bisector through the global "
                         "F_c, positive away from F_c",
             "centroid": "A1 in a wedge: the y-axis is parallel to the bisector, positive away "
                         "from F_c, through the centroid of the wedge's fixed points (Chapter 3 "
                         "applied to the sub-configuration)"},
    scope=("no-axis",)))

P7_FRAME = register(Reading(
    "no-axis.P7-frame", "4.4.3",
    "\"Action A1 is executed in the configuration consisting of R(t) u {f}\" (P7, P9): f is "
    "F_c, so no y-axis of Section 4.2.4 applies to this configuration",
    values=("own-wedge", "stay"), default="own-wedge",
    meaning={"own-wedge": "each robot runs A1 on R(t) u {f} with the local y-axis of the "
                          "wedge(s) containing it (several wedges: every plan, the adversary "
                          "picks)",
             "stay": "undefined step: the robots stay (a finding, no progress)"},
    scope=("no-axis",)))


def within_angle(h: Point, v: Point, m: int) -> bool:
    """True when the unsigned angle between nonzero ``h`` and ``v`` is at most ``pi / m``.

    Exact and trigonometry-free: with ``z = (h.v, |h x v|)`` (the angle ``theta`` in
    ``[0, pi]``), ``theta <= pi/m`` iff ``Im(z^j) >= 0`` for ``j = 1..m`` (``j theta`` never
    passes ``pi``). ``m >= 1``.
    """
    if m < 1:
        raise ValueError("m must be positive")
    a, b = dot(h, v), cross(h, v)
    if sign(b) < 0:
        b = -b
    if sign(b) == 0:
        return sign(a) > 0 or m == 1
    if m <= 2:
        return m == 1 or sign(a) >= 0
    if m == 4:
        return sign(a) > 0 and sign(a * a - b * b) >= 0
    x, y = a, b
    for _ in range(1, m):
        x, y = x * a - y * b, x * b + y * a
        if sign(y) < 0:
            return False
    return True


def swept_key(u: Point, w: Point, clockwise: bool) -> tuple:
    """Exact order key of the angle swept from ``u`` to ``w`` (clockwise or not), in [0, 2 pi)."""
    cr = cross(u, w)
    return angle_key(dot(u, w), -cr if clockwise else cr)


def in_wedge(w: Wedge, p: Point, closed_end: bool) -> bool:
    """``p`` in the wedge ``w`` (its apex included; ``start`` per ``w.includes_start``, ``end``
    when ``closed_end``)."""
    v = p - w.apex
    if sign(norm2(v)) == 0:
        return True
    kp = swept_key(w.start, v, w.clockwise)
    if kp == (0, 0):
        return w.includes_start
    ke = swept_key(w.start, w.end, w.clockwise)
    if ke == (0, 0):  # a single boundary: the wedge is the whole turn
        return True
    c = (kp > ke) - (kp < ke) if kp[0] != ke[0] else sign(kp[1] - ke[1])
    return c < 0 or (c == 0 and closed_end)


def on_open_segment(p: Point, a: Point, b: Point) -> bool:
    """``p`` on the segment ``ab`` but not an endpoint."""
    return on_segment(p, a, b) and not p == a and not p == b


@dataclass(frozen=True)
class Scene:
    """The configuration a robot reconstructs from its snapshot (local frame)."""

    c: Configuration
    me: int
    readings: Readings = field(default_factory=Readings)

    @cached_property
    def memo(self) -> dict:
        """Per-scene memo of derived objects (wedges, regions, memberships)."""
        return {}

    def cached(self, key, fn):
        """``fn()`` computed once per scene for ``key``."""
        m = self.memo
        if key not in m:
            m[key] = fn()
        return m[key]

    @cached_property
    def fc(self) -> Point:
        """``F_c``."""
        return self.c.centroid()

    @cached_property
    def cls(self) -> str:
        """FASYM / FREFL / FCHIR / FMULT (Section 4.2.2)."""
        seed_fixed_group(self.c.fixed)
        return f_partition(self.c)

    @cached_property
    def rho1(self) -> Real:
        """``rho_1`` (minimum distance between two fixed points)."""
        r = rho_1(self.c.fixed)
        if r is None:
            raise ValueError("rho_1 undefined (m = 1)")
        return r

    @cached_property
    def rho(self) -> Real:
        """``rho = rho_1 / 3`` (Section 4.2)."""
        return self.rho1 / 3

    @cached_property
    def unit(self) -> Real:
        """The unit of the text's absolute constants (reading ``no-axis.unit``)."""
        r = self.readings.get("no-axis.unit")
        return self.rho1 if r == "rho1" else (self.rho if r == "rho" else Q(1))

    @cached_property
    def status(self):
        """Circle status of every fixed point with ``rho = rho_1/3``."""
        return circle_status(self.c.fixed, self.c.robots, self.c.k, self.rho)

    def on_circle_of(self, p: Point) -> list[int]:
        """Indices of the fixed points whose circle ``C(f, rho)`` carries ``p``."""
        r2 = self.rho * self.rho
        return [j for j, f in enumerate(self.c.fixed) if sign(norm2(p - f) - r2) == 0]

    def unsaturated(self) -> list[int]:
        return [s.index for s in self.status if s.status == "unsaturated"]

    def saturated(self) -> list[int]:
        return [s.index for s in self.status if s.status == "saturated"]

    def oversaturated(self) -> list[int]:
        return [s.index for s in self.status if s.status == "oversaturated"]


_REL_GROUPS: dict[tuple, SymmetryGroup] = {}


def _rational(x: Real):
    """``x`` as an ``mpq`` when its tower normal form is a constant, else None (exact: the
    normal form is a ring homomorphism onto the values, :mod:`kverify.numbers.tower`)."""
    if isinstance(x, type(Q(0))):
        return x
    from ...numbers.tower import element_of

    e = element_of(x)
    if e is None or any(m != () for m in e):
        return None
    return e.get((), Q(0))


def _shift(g: Isometry, o: Point) -> Isometry:
    """``x -> g(x - o) + o``: ``g`` conjugated by the translation by ``o``."""
    return Isometry(g.a, g.b, g.c, g.d, g.tx + o.x - (g.a * o.x + g.b * o.y),
                    g.ty + o.y - (g.c * o.x + g.d * o.y))


def seed_fixed_group(fixed: tuple[Point, ...]) -> bool:
    """Give :func:`~kverify.symmetry.config_groups.fixed_group` of ``fixed`` (a snapshot's
    fixed points, local frame) without computing it on algebraic coordinates.

    In a local frame ``F`` is ``s R (F_global - r)``: algebraic when the robot's position is,
    so the group of ``F`` would be computed afresh for every robot, state and frame. But
    ``F - f_0`` is rational (``s``, ``R`` and ``F_global`` are); its group is memoized on that
    rational key and translated back by ``f_0`` (each element conjugated, the centre and the
    axes moved; linear parts, the order of the elements and the orbits do not change). The
    result is the group :func:`~kverify.symmetry.automorphisms.automorphism_group` gives for
    ``fixed`` (tests/test_algorithms_no_axis.py). False (nothing recorded) when ``F - f_0`` is
    not provably rational, ``m < 2``, or ``KVERIFY_LEGACY`` names ``no-axis``.

    Examples
    --------
    >>> from kverify.geometry import pt
    >>> from kverify.numbers import sqrt
    >>> from kverify.symmetry.config_groups import fixed_group
    >>> F = tuple(pt(x - sqrt(Q(2)), y) for x, y in ((-4, 0), (4, 0)))
    >>> seed_fixed_group(F), len(fixed_group(Configuration((pt(9, 9),), F, 1)).axes)
    (True, 2)
    """
    from ...numbers.legacy import legacy

    if legacy("no-axis") or len(fixed) < 2:
        return False
    o = fixed[0]
    rel = []
    for f in fixed:
        d = f - o
        x, y = _rational(d.x), _rational(d.y)
        if x is None or y is None:
            return False
        rel.append((x, y))
    key = tuple(rel)
    g = _REL_GROUPS.get(key)
    if g is None:
        if len(_REL_GROUPS) >= 1024:
            _REL_GROUPS.clear()
        g = _REL_GROUPS[key] = automorphism_group([Point(x, y) for x, y in rel], None)
    if g.is_infinite():
        return False
    pts = tuple(Point(p.x + o.x, p.y + o.y) for p in g.points)
    shifted = dc_replace(
        g, centre=None if g.centre is None else Point(g.centre.x + o.x, g.centre.y + o.y),
        rotations=tuple(_shift(h, o) for h in g.rotations),
        reflections=tuple(_shift(h, o) for h in g.reflections),
        axes=tuple(Axis(Point(a.point.x + o.x, a.point.y + o.y), a.direction) for a in g.axes),
        points=pts)
    remember_fixed_group(tuple(fixed), shifted)
    return True


def scene_of(s: Snapshot, readings: Readings) -> Scene | str:
    """The :class:`Scene` of a snapshot, or the reason it has none (a multiplicity, m = 1)."""
    try:
        c = Configuration(robots=tuple(s.robots), fixed=tuple(s.fixed), k=s.k)
    except InputError as e:
        return f"no configuration: {e.problem}"
    if c.m < 2:
        return ("m = 1: rho_1 (hence rho = rho_1/3, Section 4.2) is undefined; the thesis "
                "gives no radius")
    return Scene(c, s.me, readings)


@dataclass(frozen=True)
class AxisView(View):
    """Chapter 3's :class:`~kverify.algorithms.algorithm_one_axis.View` with a given y-axis abscissa."""

    axis_x: Real = Q(0)

    @property
    def x0(self) -> Real:  # type: ignore[override]
        return self.axis_x


def _fwd(y: Point, p: Point) -> Point:
    """The similarity taking direction ``y`` to ``+y`` (scale ``|y|``, no square root)."""
    return Point(y.y * p.x - y.x * p.y, y.x * p.x + y.y * p.y)


def _back(y: Point, n2: Real, d: Point) -> Point:
    return Point((y.y * d.x + y.x * d.y) / n2, (-y.x * d.x + y.y * d.y) / n2)


def sub_view(sc: Scene, fixed_idx: Sequence[int], robot_idx: Sequence[int], ydir: Point
             ) -> tuple[AxisView | None, list[int], list[int]]:
    """Chapter 3's view of a sub-configuration in the y-up frame of ``ydir`` (see
    :func:`run_a1`), with the maps from its indices to the scene's fixed points and robots.
    ``me`` is the observer when it belongs to ``robot_idx``, else 0. None when no fixed point."""
    fixed_idx, robot_idx = list(fixed_idx), list(robot_idx)
    if not fixed_idx:
        return None, fixed_idx, robot_idx
    n2 = norm2(ydir)
    R = tuple(_fwd(ydir, sc.c.robots[i]) for i in robot_idx)
    F = tuple(_fwd(ydir, sc.c.fixed[j]) for j in fixed_idx)
    rho = sc.rho * sqrt(n2)
    if sc.readings.get("no-axis.A1-axis") == "bisector":
        ax = _fwd(ydir, sc.fc).x
    else:
        ax = sum((f.x for f in F), Q(0)) / len(F)
    me = robot_idx.index(sc.me) if sc.me in robot_idx else 0
    return AxisView(R, me, F, sc.c.k, rho, axis_x=ax), fixed_idx, robot_idx


def run_a1(sc: Scene, fixed_idx: Sequence[int], robot_idx: Sequence[int], ydir: Point,
           why: str) -> Plan:
    """Action A1 (AlgorithmOneAxis, Algorithm 3.2) on a sub-configuration, in a y-up frame.

    ``fixed_idx`` / ``robot_idx`` select the fixed points and robots of the sub-configuration;
    ``ydir`` is the agreed positive y-direction (a wedge's bisector, away from ``F_c``, or the
    global y-axis of Section 4.2.4). The frame is the similarity taking ``ydir`` to ``+y``
    (rational, scale ``|ydir|``). The radius is the Chapter 4 one, ``rho_1/3`` of the whole
    ``F``. The y-axis passes through ``F_c`` (reading ``no-axis.A1-axis=bisector``) or through
    the centroid of the sub-configuration's fixed points (``centroid``). The robot's plan is
    mapped back to the snapshot frame.
    """
    robot_idx = list(robot_idx)
    if sc.me not in robot_idx:
        return Plan.stay(f"{why}: I am not in the configuration A1 runs in")
    v, _, _ = sub_view(sc, fixed_idx, robot_idx, ydir)
    if v is None:
        return Plan.stay(f"{why}: no fixed point")
    if not v.unsaturated():
        return Plan.stay(f"{why}: no unsaturated fixed point in it")
    n2 = norm2(ydir)
    plan = one_axis_step(v)
    return Plan(tuple(type(ch)(_back(ydir, n2, ch.dest), f"{why}; {ch.reason}", ch.light)
                      for ch in plan.choices), f"{why}; {plan.reason}")
