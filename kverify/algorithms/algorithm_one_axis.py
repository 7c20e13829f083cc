"""AlgorithmOneAxis (Algorithm 3.2, Section 3.4) with its subprocedures, exactly as stated.

* :func:`agreement_one_axis` -- AgreementOneAxis (Section 3.4.1): may the robots agree on the
  positive x-direction, and which one (cases 1, 2(a)-(d), 3, 4, 5).
* :func:`more_progress` -- Definition 3.4.1 (progress in one half-plane against the other).
* :func:`target_fp_selection` -- TargetFPSelection (Section 3.4.2).
* :func:`candidate_r_selection` -- CandidateRSelection (Section 3.4.3).
* :func:`algorithm_one_axis` -- Algorithm 3.2, calling MovetoDestination
  (:mod:`kverify.algorithms.movetodest`, Subprocedure 3.1).

Everything runs in the robot's local frame (a :class:`~kverify.algorithms.base.Snapshot`): the
y-direction and orientation are shared, so the y-axis is the vertical line through ``F_c`` of
the local fixed points, and an agreed positive x-direction is returned as ``xdir`` = +1 or -1
relative to the local ``+x`` (the adversary may have flipped it). Ranks follow Section 3.2
(``y`` first, then ``beta``: signed x when agreed, distance to the axis otherwise) and come from
:mod:`kverify.symmetry.one_axis_frame`.

Interpretations of unclear text are listed in docs/interpretations.md (sections 3.4.1-3.4.5).

Examples
--------
>>> from kverify.geometry import pt, ORIGIN
>>> from kverify.algorithms.base import Snapshot
>>> s = Snapshot(robots=(ORIGIN, pt(9, 9)), me=0, fixed=(pt(3, 0), pt(-3, 0)), k=1)
>>> plan = algorithm_one_axis(s)
>>> [c.dest for c in plan.choices], plan.reason.split(';')[0]
([Point(2, 0)], 'Algorithm 3.2 line 9 (agreement: 3.4.1 case 2(a): I2 unbalanced)')
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable
from functools import cached_property

from ..geometry import Point, norm2, pt
from ..geometry.radii import rho_one_axis
from ..numbers import Q, Real, sign, sqrt
from ..readings import Readings
from . import readings_ch3 as _readings
from ..symmetry.one_axis_frame import is_symmetric_about_y, mirror, y_axis_x
from .base import Plan, Snapshot
from ..models.goal import circle_status, is_final
from .movetodest import Target, move_straight, move_to_destination

__all__ = ["View", "Agreement", "make_view", "agreement_one_axis", "more_progress",
           "target_fp_selection", "candidate_r_selection", "algorithm_one_axis",
           "one_axis_step", "algorithm_one_axis_straight"]


@dataclass(frozen=True)
class View:
    """A snapshot with the derived quantities of Section 3.2 (local frame)."""

    R: tuple[Point, ...]
    me: int
    F: tuple[Point, ...]
    k: int
    rho: Real
    readings: Readings = Readings()
    """The readings of the run (:mod:`kverify.algorithms.readings_ch3`); defaults: today's."""

    @cached_property
    def x0(self) -> Real:
        """Abscissa of the y-axis (through ``F_c``)."""
        return y_axis_x(self.F)

    @cached_property
    def status(self):
        """Circle status of every fixed point (Section 3.2); indices and counts only, so it is
        memoized per configuration up to translation like the agreement (:func:`_config_memo`)."""
        return _per_config(self, "status",
                           lambda: circle_status(self.F, self.R, self.k, self.rho))

    def half(self, p: Point) -> int:
        """+1 / -1: the open half-plane of ``p`` relative to local +x; 0 on the y-axis."""
        return sign(p.x - self.x0)

    def f_in_half(self, f: Point, h: int) -> bool:
        """Fixed point ``f`` belongs to half-plane ``h`` (+1 / -1): the open half-plane, or the
        closed one under the reading ``halfplane.h1h2=closed`` (then F_y is in both)."""
        side = self.half(f)
        return side == h or (side == 0 and self.readings.get(_readings.HALFPLANE) == "closed")

    def unsaturated(self) -> list[int]:
        """Indices of the unsaturated fixed points."""
        return [s.index for s in self.status if s.status == "unsaturated"]

    def saturated_points(self) -> tuple[Point, ...]:
        """The saturated fixed points (exactly k robots on their circles)."""
        return tuple(self.F[s.index] for s in self.status if s.status == "saturated")

    @cached_property
    def r_symmetric(self) -> bool:
        """``R(t)`` is symmetric about the y-axis."""
        return is_symmetric_about_y(self.R, self.x0)

    @cached_property
    def f_symmetric(self) -> bool:
        """``F`` is symmetric about the y-axis."""
        return is_symmetric_about_y(self.F, self.x0)

    def one_axis_class(self) -> str:
        """``'I1'`` .. ``'I5'`` (Section 3.2), computed in the local frame."""
        if not self.f_symmetric:
            return "I1"
        if not self.r_symmetric:
            return "I2"
        if any(self.half(r) == 0 for r in self.R):
            return "I3"
        return "I5" if any(self.half(f) == 0 for f in self.F) else "I4"


def make_view(s: Snapshot, readings: Readings = Readings()) -> View:
    """The :class:`View` of a snapshot (``rho`` of Section 3.2 from the local fixed points).

    When ``rho_1`` and ``rho_2`` are both undefined (``m = 1``: the fixed point is ``F_c``, on the
    axis) the reading ``rho.m1`` decides: ``unit`` (default) takes ``rho = 1`` in the snapshot's
    unit (docs/interpretations.md, "3.2 Radius when rho_1 or rho_2 is undefined"; the value is
    arbitrary and not frame-invariant); ``undefined`` leaves ``rho`` None (the algorithms then
    stay: the text gives the robots no radius).
    """
    rho = rho_one_axis(s.fixed)  # not memoized: its expression (not only its value) reaches
    # the destinations, and a trace prints expressions
    if rho is None and readings.get(_readings.RHO_M1) == "unit":
        rho = Q(1)
    return View(tuple(s.robots), s.me, tuple(s.fixed), s.k, rho, readings)


def rank_key(v: View, p: Point, xdir: int) -> tuple[Real, Real]:
    """Configuration rank of Section 3.2 as a sort key ``(y, beta)``; higher sorts later.

    ``beta`` is ``xdir * (x - x0)`` when the robots agree (``xdir != 0``), else ``|x - x0|``.
    The y-origin is irrelevant for comparisons, so raw ``y`` is used.
    """
    b = p.x - v.x0
    beta = b * xdir if xdir else (b if sign(b) >= 0 else -b)
    return (p.y, beta)


def _cmp_rank(v: View, p: Point, q: Point, xdir: int) -> int:
    (yp, bp), (yq, bq) = rank_key(v, p, xdir), rank_key(v, q, xdir)
    s = sign(yp - yq)
    return s if s != 0 else sign(bp - bq)


def _best(v: View, items: list[int], pts, xdir: int, better) -> list[int]:
    """Items optimal under ``better(a, b) -> sign`` then highest rank; ties kept."""
    best: list[int] = []
    for i in items:
        if not best:
            best = [i]
            continue
        c = better(i, best[0])
        if c == 0:
            c = _cmp_rank(v, pts[i], pts[best[0]], xdir)
        if c > 0:
            best = [i]
        elif c == 0:
            best.append(i)
    return best


@dataclass(frozen=True)
class Agreement:
    """Outcome of AgreementOneAxis: ``xdir`` (+1/-1 local, 0 none), the case, ``move_up``."""

    xdir: int
    case: str
    cls: str
    move_up: bool = False


def _unsat_in_half(v: View, h: int) -> bool:
    return any(v.f_in_half(v.F[j], h) for j in v.unsaturated())


def _i1_direction(v: View) -> int:
    """Case 1: the topmost horizontal line with an asymmetric fixed point; the asymmetric point on
    it closest to the y-axis gives the positive x-direction."""
    asym = [f for f in v.F if not any(mirror(f, v.x0) == g for g in v.F)]
    top = max(f.y for f in asym)
    line = [f for f in asym if sign(f.y - top) == 0]
    best = min(line, key=lambda f: abs(f.x - v.x0))
    return v.half(best)


def _asymmetric_robot_half(v: View) -> int:
    """Half-plane of the highest-ranked robot without a mirror image (0 if R is symmetric)."""
    asym = [i for i, r in enumerate(v.R) if not any(mirror(r, v.x0) == q for q in v.R)]
    if not asym:
        return 0
    best = _best(v, asym, v.R, 0, lambda a, b: 0)
    return v.half(v.R[best[0]])


def _relative_key(v: View) -> tuple | None:
    """The view up to a translation: robots and fixed points relative to the first robot of the
    snapshot's canonical order (:func:`kverify.engine.snapshot.take_snapshot` sorts the robots by
    local ``(x, y)``, an order a translation keeps), so every robot of one configuration seen in
    one frame gives the same key. None when a coordinate is neither rational nor in a quadratic
    field's normal form (hashing it may need a minimal polynomial: no memo then)."""
    o = v.R[0]
    ox, oy = o.x, o.y
    # raw coordinate differences (exact numbers hash and compare without Point objects)
    key = (tuple(c for r in v.R for c in (r.x - ox, r.y - oy)),
           tuple(c for f in v.F for c in (f.x - ox, f.y - oy)), len(v.R), v.k, v.readings)
    for part in key[:2]:
        for c in part:
            if type(c) is not _MPQ and getattr(c, "op", None) != "q2":
                return None  # a number of higher degree: hashing and comparing it can cost a
                # minimal polynomial or a zero test, more than the memo saves
    return key


_MPQ = type(Q(0))


_CONFIG_MEMO: dict = {}
_CONFIG_MEMO_MAX = 10_000


def _config_memo(v: View) -> dict | None:
    """Per-configuration facts of the view (AgreementOneAxis, the final test), shared by the
    views of every robot of one configuration in one frame (issue 17, third pass;
    ``KVERIFY_LEGACY=check3`` turns it off).

    Both facts read the configuration only through differences of coordinates (signs of
    ``x - x0``, of ``y`` differences, distances), so they are exactly invariant under the
    translation that relates two robots' views; the robot itself (``v.me``) is never read.
    The frame's orientation is part of the key (a flipped view has other coordinates), so no
    equivariance under reflection is assumed. ``tests/test_check_perf.py`` compares plans with
    and without the memo.
    """
    d = v.__dict__
    if "_config_memo" in d:  # looked up once per view
        return d["_config_memo"]
    from ..numbers.legacy import legacy

    hit = None
    if not legacy("check3"):
        try:
            key = _relative_key(v)
            hit = None if key is None else _CONFIG_MEMO.get(key)
        except TypeError:  # unhashable readings: no memo
            key = None
        if hit is None and key is not None:
            if len(_CONFIG_MEMO) >= _CONFIG_MEMO_MAX:
                _CONFIG_MEMO.clear()
            hit = _CONFIG_MEMO[key] = {}
    d["_config_memo"] = hit
    return hit


def _per_config(v: View, name: str, compute: Callable[[], Any]) -> Any:
    """The fact ``name`` of the view's configuration: from :func:`_config_memo`, else
    ``compute()`` (stored there when the view has a memo)."""
    memo = _config_memo(v)
    if memo is None:
        return compute()
    hit = memo.get(name)
    if hit is None:
        hit = memo[name] = compute()
    return hit


def agreement_one_axis(v: View) -> Agreement:
    """AgreementOneAxis (Section 3.4.1, seed text lines ~459-494); memoized per configuration
    up to translation (:func:`_config_memo`)."""
    return _per_config(v, "agreement", lambda: _agreement_one_axis(v))


def _final_view(v: View) -> bool:
    """``is_final`` of the view (Section 3.2.1), memoized like the agreement."""
    return _per_config(v, "final", lambda: is_final(v.F, v.R, v.k, v.rho))


def _agreement_one_axis(v: View) -> Agreement:
    cls = v.one_axis_class()
    if cls == "I1":
        return Agreement(_i1_direction(v), "3.4.1 case 1: I1, from the fixed points", cls)
    unsat = {h: _unsat_in_half(v, h) for h in (1, -1)}
    if cls == "I2":
        return _agreement_i2(v, unsat)
    if cls == "I3" and unsat[1] and unsat[-1]:
        return Agreement(0, "3.4.1 case 3: I3, make it unbalanced (as 2(c))", cls, True)
    if cls == "I3" and v.readings.get(_readings.I3_MOVE) == "always":
        return Agreement(0, "3.4.1 case 3: I3, make it unbalanced (reading "
                            "agreement.i3-move=always)", cls, True)
    return Agreement(0, f"3.4.1 case {'3' if cls == 'I3' else cls[1]}: {cls}, no agreement", cls)


def _agreement_i2(v: View, unsat: dict[int, bool]) -> Agreement:
    total = sum(v.half(r) for r in v.R)
    if total != 0:
        return Agreement(1 if total > 0 else -1, "3.4.1 case 2(a): I2 unbalanced", "I2")
    if unsat[1] != unsat[-1]:
        return Agreement(-1 if unsat[1] else 1,
                         "3.4.1 case 2(b): I2 balanced, one half-plane all (over)saturated", "I2")
    if not unsat[1]:
        return Agreement(0, "3.4.1 case 2(b'): I2 balanced, both half-planes (over)saturated; "
                            "no agreement", "I2")
    if any(v.half(r) == 0 for r in v.R):
        return Agreement(0, "3.4.1 case 2(c): I2 balanced, R_y nonempty: make it unbalanced",
                         "I2", True)
    if v.k % 2 == 1 and any(v.half(f) == 0 for f in v.F):
        h = more_progress(v)
        if h != 0:
            return Agreement(h, "3.4.1 case 2(d)(i): more progress (Definition 3.4.1)", "I2")
        return Agreement(_asymmetric_robot_half(v),
                         "3.4.1 case 2(d)(i): same progress, highest asymmetric robot", "I2")
    return Agreement(0, "3.4.1 case 2(d)(ii): no agreement", "I2")


def _top_unsat_in_half(v: View, h: int, xdir: int = 0) -> int | None:
    cands = [j for j in v.unsaturated() if v.f_in_half(v.F[j], h)]
    if not cands:
        return None
    best = _best(v, cands, v.F, xdir, lambda a, b: 0)
    return best[0]


def more_progress(v: View) -> int:
    """Definition 3.4.1: +1 / -1 for the half-plane with more progress, 0 for the same progress.

    Compares the highest-ranked unsaturated fixed points ``f_i``, ``f_j`` of the two half-planes:
    lower rank, then smaller deficit ``D``, then smaller ``d(f, candidate)`` means more progress.
    """
    data = {}
    for h in (1, -1):
        j = _top_unsat_in_half(v, h)
        if j is None:
            return 0
        c = candidate_r_selection(v, j, _half_pool(v, h), 0)
        dist = norm2(v.R[c[0]] - v.F[j]) if c else None
        data[h] = (j, v.status[j].deficit, dist)
    (a, da, xa), (b, db, xb) = data[1], data[-1]
    cr = _cmp_rank(v, v.F[a], v.F[b], 0)
    if cr != 0:
        return 1 if cr < 0 else -1
    if da != db:
        return 1 if da < db else -1
    if xa is None or xb is None or sign(xa - xb) == 0:
        return 0
    return 1 if sign(xa - xb) < 0 else -1


def _half_pool(v: View, h: int) -> list[int]:
    return [i for i, r in enumerate(v.R) if v.half(r) == h]


def target_fp_selection(v: View, ag: Agreement) -> list[int]:
    """TargetFPSelection (Section 3.4.2): indices of one or two target fixed points.

    Agreed: the highest-ranked unsaturated fixed point. Not agreed: the topmost unsaturated one
    on the y-axis when every fixed point off the axis is (over)saturated, else the
    highest-ranked unsaturated one of each half-plane (+1 first, then -1).
    """
    unsat = v.unsaturated()
    if not unsat:
        return []
    if ag.xdir:
        return [_best(v, unsat, v.F, ag.xdir, lambda a, b: 0)[0]]
    off = [j for j in unsat if v.half(v.F[j]) != 0]
    if not off:
        return [max(unsat, key=lambda j: v.F[j].y)]
    return [j for j in (_top_unsat_in_half(v, 1), _top_unsat_in_half(v, -1)) if j is not None]


def candidate_r_selection(v: View, j: int, pool: list[int], xdir: int) -> list[int]:
    """CandidateRSelection (Section 3.4.3): the candidate robot(s) for target ``f_j``.

    Case 1: robots strictly inside ``C(f_j, rho)``: the one closest to the circle. Case 2: the
    robot closest to ``f_j`` that is neither on a saturated circle nor already on
    ``C(f_j, rho)``. Ties go to the highest rank; without agreement two mirror-image robots may
    tie (both returned).
    """
    f, r2 = v.F[j], v.rho * v.rho
    inside = [i for i in pool if sign(norm2(v.R[i] - f) - r2) < 0]
    if inside:
        return _best(v, inside, v.R, xdir, lambda a, b: sign(norm2(v.R[a] - f)
                                                                - norm2(v.R[b] - f)))
    sat = v.saturated_points()
    elig = [i for i in pool if sign(norm2(v.R[i] - f) - r2) != 0
            and not any(sign(norm2(v.R[i] - g) - r2) == 0 for g in sat)]
    return _best(v, elig, v.R, xdir, lambda a, b: -sign(norm2(v.R[a] - f) - norm2(v.R[b] - f)))


def _move_up(v: View) -> Plan:
    """Case 2(c) of Section 3.4.1: the topmost robot on the y-axis moves up, then aside."""
    on_axis = [i for i, r in enumerate(v.R) if v.half(r) == 0]
    r = max(on_axis, key=lambda i: v.R[i].y)
    why = "3.4.1 case 2(c): topmost robot on the y-axis"
    if r != v.me:
        return Plan.stay(why + " moves; others wait")
    others = [i for i in range(len(v.R)) if i != r] or [r]      # n = 1: lambda from r itself
    lam2 = max(norm2(v.R[i] - f) for i in others for f in v.F)
    top = max(f.y for f in v.F)
    p = pt(v.x0, top + 2 * sqrt(lam2))
    me = v.R[r]
    if sign(me.y - p.y) < 0:
        return _local(v, [p], why + ": up the y-axis to p (2 lambda above hline_s)")
    d = v.rho / 3
    return _local(v, [pt(v.x0 + d, me.y), pt(v.x0 - d, me.y)],
                  why + ": into a half-plane, rho/3 from the y-axis")


def _local(v: View, dests: list[Point], reason: str) -> Plan:
    """Plan with destinations relative to the robot (snapshots put the robot at the origin)."""
    me = v.R[v.me]
    return Plan.move([d - me for d in dests], reason)


def _mtd(v: View, j: int, side: int, straight: bool, why: str) -> Plan:
    me = v.R[v.me]
    others = tuple(r - me for i, r in enumerate(v.R) if i != v.me)
    sat = tuple(f - me for f in v.saturated_points() if not (f == v.F[j]))
    t = Target(v.F[j] - me, v.rho, others, sat, side, v.x0 - me.x,
               v.readings.get(_readings.LINE46), v.readings.get(_readings.OBSTACLES))
    dests, reason = (move_straight if straight else move_to_destination)(t)
    return Plan.move(dests, f"{why}; {reason}")


def one_axis_step(v: View, straight: bool = False) -> Plan:
    """Algorithm 3.2 for a non-final configuration (``straight``: the broken test variant)."""
    ag = agreement_one_axis(v)
    head = f"(agreement: {ag.case})"
    if ag.move_up:
        return _move_up(v)
    targets = target_fp_selection(v, ag)
    if not targets:
        return Plan.stay(f"Algorithm 3.2: no unsaturated fixed point {head}")
    if ag.xdir:
        cands = candidate_r_selection(v, targets[0], list(range(len(v.R))), ag.xdir)
        if v.me in cands:
            return _mtd(v, targets[0], 0, straight, f"Algorithm 3.2 line 9 {head}")
        return Plan.stay(f"Algorithm 3.2 line 8: not the candidate {head}")
    if len(targets) == 1 and v.half(v.F[targets[0]]) == 0:
        return _axis_target(v, targets[0], straight, head)
    h = v.half(v.R[v.me])
    mine = [j for j in targets if v.f_in_half(v.F[j], h)]
    if h == 0 or not mine:
        return Plan.stay(f"Algorithm 3.2 line 31: no target in my half-plane {head}")
    cands = candidate_r_selection(v, mine[0], _half_pool(v, h), 0)
    if v.me in cands:
        return _mtd(v, mine[0], h, straight, f"Algorithm 3.2 line 33 {head}")
    return Plan.stay(f"Algorithm 3.2 line 32: not the candidate of my half-plane {head}")


def _axis_target(v: View, j: int, straight: bool, head: str) -> Plan:
    """Algorithm 3.2 lines 12-25: unique target on the y-axis, no agreement."""
    cands = candidate_r_selection(v, j, list(range(len(v.R))), 0)
    if len(cands) == 2 and not v.r_symmetric:
        h = _asymmetric_robot_half(v)
        cands = [i for i in cands if v.half(v.R[i]) == h] or cands
    if v.me not in cands:
        return Plan.stay(f"Algorithm 3.2 line 18: not a candidate {head}")
    side = v.half(v.R[v.me]) if len(cands) == 2 else 0
    line = "22" if len(cands) == 2 else "18"
    return _mtd(v, j, side, straight, f"Algorithm 3.2 line {line} (target on the y-axis) {head}")


def algorithm_one_axis(s: Snapshot, readings: Readings = Readings()) -> Plan:
    """AlgorithmOneAxis (Algorithm 3.2): stay in a final configuration, else one step.

    Examples
    --------
    >>> from kverify.geometry import pt, ORIGIN
    >>> s = Snapshot(robots=(ORIGIN, pt(-6, 0)), me=0, fixed=(pt(1, 0), pt(-5, 0)), k=1)
    >>> algorithm_one_axis(s).reason
    'final configuration (Section 3.2.1): stay'
    """
    v = make_view(s, readings)
    if v.rho is None:
        return Plan.stay("rho undefined (a single fixed point on the y-axis): stay")
    if _final_view(v):
        return Plan.stay("final configuration (Section 3.2.1): stay")
    return one_axis_step(v)


def algorithm_one_axis_straight(s: Snapshot, readings: Readings = Readings()) -> Plan:
    """TEST VARIANT (deliberately broken): Algorithm 3.2 whose MovetoDestination always goes
    straight to ``p(t)`` without the collision-avoiding cases of Subprocedure 3.1."""
    v = make_view(s, readings)
    if v.rho is None or is_final(v.F, v.R, v.k, v.rho):
        return Plan.stay("final configuration (Section 3.2.1): stay")
    return one_axis_step(v, straight=True)
