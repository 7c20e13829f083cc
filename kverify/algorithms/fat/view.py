"""What a fat robot derives from its snapshot (Section 6.2, seed lines ~2448-2493).

* :class:`FatView` -- the snapshot (local frame, the shared unit: robots are unit disks and know
  their radius, l.2448) with the y-axis (the vertical line through ``F_c``, Section 3.2), the
  radius ``rho = 1/sin(pi/k)`` (Section 6.2.2), the class J1/J2/J3, the agreed positive x-direction
  (``xdir``: +1/-1 relative to local +x, 0 none) and the pivot robot.
* :func:`rank_key` -- the configuration rank of Section 3.2 (``y`` first, then ``beta``:
  signed x when agreed, distance to the y-axis otherwise; in a half-plane sub-configuration the
  positive x-direction points away from the y-axis, l.2467, which is the same ``|x - x0|``).
* :class:`Move` -- one robot's movement decided by a procedure (view coordinates).

Layer 4 (algorithms).

Examples
--------
>>> from kverify.geometry import pt
>>> v = FatView.of((pt(0, 0), pt(5, 3)), 0, (pt(3, 0), pt(-3, 0)), 1)
>>> v.cls, v.x0, v.rho
('J2', mpq(0,1), mpq(1,1))
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from typing import Callable, Iterable, Sequence

from ...geometry import Point, norm2
from ...geometry.radii import rho_fat
from ...numbers import Q, Real, sign
from ...readings import Readings
from ...symmetry.one_axis_frame import is_symmetric_about_y, mirror, y_axis_x

__all__ = ["FatView", "Move", "rank_key", "cmp_rank", "best", "fat_class"]


@dataclass(frozen=True)
class Move:
    """Robot ``robot`` moves to one of ``dests`` (several: the adversary picks), because
    ``reason`` (section and case of the thesis)."""

    robot: int
    dests: tuple[Point, ...]
    reason: str


def fat_class(F: Sequence[Point], x0: Real) -> str:
    """J1 (F asymmetric about the y-axis), J2 (symmetric, ``F_y = {}``), J3 (symmetric,
    ``F_y != {}``): Section 6.2 (2), l.2455-2462."""
    if not is_symmetric_about_y(F, x0):
        return "J1"
    return "J3" if any(sign(f.x - x0) == 0 for f in F) else "J2"


_FRAME_FREE = ("x0", "rho", "cls", "circles", "unsaturated", "r_symmetric")
"""Cached quantities of a view that do not depend on ``xdir`` or ``pivot``."""


@dataclass(frozen=True)
class FatView:
    """A fat robot's snapshot with the quantities of Section 6.2 (local frame, shared unit).

    ``xdir`` and ``pivot`` are filled by the dispatch (:mod:`.algorithm_fat_robot`) once the
    agreement is known (J1: from F; unsafe: from the pivot robot).
    """

    R: tuple[Point, ...]
    me: int
    F: tuple[Point, ...]
    k: int
    readings: Readings = field(default_factory=Readings)
    xdir: int = 0
    pivot: int | None = None

    @staticmethod
    def of(R: Iterable[Point], me: int, F: Iterable[Point], k: int,
           readings: Readings | None = None) -> "FatView":
        """A view without agreement or pivot."""
        return FatView(tuple(R), me, tuple(F), k, readings or Readings())

    def with_(self, xdir: int | None = None, pivot: int | None = None) -> "FatView":
        """A copy with the agreement and the pivot robot set (the quantities that do not depend
        on them, e.g. the y-axis and the robots on each circle, are carried over)."""
        out = FatView(self.R, self.me, self.F, self.k, self.readings,
                      self.xdir if xdir is None else xdir,
                      self.pivot if pivot is None else pivot)
        for name in _FRAME_FREE:
            if name in self.__dict__:
                out.__dict__[name] = self.__dict__[name]
        return out

    @cached_property
    def memo(self) -> dict:
        """Per-view memo of the procedures' sets (``A_i``, ``B_i``, ``P_i``, perfect): a view is
        immutable, so each is computed once per Compute."""
        return {}

    def note(self, key: str, item: object) -> None:
        """Record that a procedure ran on this view: ``"downward"`` -- the subject ``j`` of a
        DownwardMovement(R_j) call; ``"towards"`` -- ``(robot, vertex)`` of a CircleFormation
        move towards a vertex of P_i (or towards ``a_j`` on the way to it). Read by the progress
        properties of Lemmas 6.5.3 and 6.5.5 (:meth:`noted`); the algorithm never reads them."""
        self.memo.setdefault(("noted", key), set()).add(item)

    def noted(self, key: str) -> frozenset:
        """What :meth:`note` recorded under ``key`` on this view."""
        return frozenset(self.memo.get(("noted", key), ()))

    def reading(self, name: str) -> str:
        """The value of reading ``name`` in this run."""
        return self.readings.get(name)

    @cached_property
    def x0(self) -> Real:
        """Abscissa of the y-axis (the vertical line through ``F_c``)."""
        return y_axis_x(self.F)

    @cached_property
    def rho(self) -> Real:
        """``rho = 1/sin(pi/k)``, 1 for k = 1 (Section 6.2.2, l.2480-2488)."""
        return rho_fat(self.k)

    @cached_property
    def cls(self) -> str:
        """J1 / J2 / J3 (Section 6.2)."""
        return fat_class(self.F, self.x0)

    def half(self, p: Point) -> int:
        """+1 / -1: the open half-plane of ``p`` (relative to local +x); 0 on the y-axis."""
        return sign(p.x - self.x0)

    def on_circle(self, r: Point, f: Point) -> bool:
        """``r in C(f, rho)`` (the centre on the circle, l.2454)."""
        return sign(norm2(r - f) - self.rho * self.rho) == 0

    @cached_property
    def circles(self) -> tuple[tuple[int, ...], ...]:
        """For each fixed point ``f_j``, the robots on ``C(f_j, rho)`` (computed once per view:
        with algebraic coordinates each test is an exact sign)."""
        rr = self.rho * self.rho
        return tuple(tuple(i for i, r in enumerate(self.R) if sign(norm2(r - f) - rr) == 0)
                     for f in self.F)

    def on_circle_of(self, j: int) -> tuple[int, ...]:
        """The robots on ``C(f_j, rho)``."""
        return self.circles[j]

    def saturated(self, j: int) -> bool:
        """``|C(f_j, rho) n R(t)| >= k`` (Section 3.2: saturated or oversaturated)."""
        return len(self.circles[j]) >= self.k

    @cached_property
    def unsaturated(self) -> tuple[int, ...]:
        """Indices of the unsaturated fixed points."""
        return tuple(j for j in range(len(self.F)) if not self.saturated(j))

    @cached_property
    def r_symmetric(self) -> bool:
        """``R(t)`` symmetric about the y-axis."""
        return is_symmetric_about_y(self.R, self.x0)

    def on_axis(self) -> tuple[int, ...]:
        """``R_y(t)``: the robots on the y-axis."""
        return tuple(i for i, r in enumerate(self.R) if self.half(r) == 0)

    def asymmetric_robots(self) -> tuple[int, ...]:
        """Robots whose mirror image in the y-axis is not a robot position."""
        pts = set(self.R)
        return tuple(i for i, r in enumerate(self.R) if mirror(r, self.x0) not in pts)


def rank_key(v: FatView, p: Point, xdir: int | None = None) -> tuple[Real, Real]:
    """The rank of Section 3.2 as ``(y, beta)`` (compare y first); ``xdir`` defaults to the
    view's agreement."""
    d = v.xdir if xdir is None else xdir
    b = p.x - v.x0
    beta = b * d if d else (b if sign(b) >= 0 else -b)
    return (p.y, beta)


def cmp_rank(v: FatView, p: Point, q: Point, xdir: int | None = None) -> int:
    """-1 / 0 / +1: ``gamma(p)`` below, equal to, above ``gamma(q)``."""
    (yp, bp), (yq, bq) = rank_key(v, p, xdir), rank_key(v, q, xdir)
    s = sign(yp - yq)
    return s if s != 0 else sign(bp - bq)


def best(items: Iterable[int], better: Callable[[int, int], int]) -> list[int]:
    """The items maximal under ``better(a, b) -> sign`` (ties kept, input order)."""
    out: list[int] = []
    for i in items:
        if not out:
            out = [i]
            continue
        c = better(i, out[0])
        if c > 0:
            out = [i]
        elif c == 0:
            out.append(i)
    return out
