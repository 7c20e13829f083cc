"""AlgorithmFatRobot (Algorithm 6.1, Section 6.4.4, seed lines ~2641-2690): the dispatch.

* :func:`is_uniform_final` -- Section 6.2.1 (every robot on a circle, k per circle, each a
  regular k-gon; disks disjoint), in the snapshot's frame.
* :func:`j1_direction` -- 6.4.4 case 1: "Let f be the topmost asymmetric fixed point. In case
  there are multiple such fixed points, select the one that has the minimum rank. The direction
  from the y-axis towards f is considered to be the positive x-axis direction."
* :func:`is_unsafe` -- Definition 6.2.1 (reading ``fat.unsafe``).
* :func:`select_target` -- the unsaturated fixed point of maximum rank (cases 1, 2, 3(a)(ii),
  3(b)); reading ``fat.target-order`` for the pivot's half-plane first (Lemma 6.5.2).
* :func:`decide` -- Algorithm 6.1 over J1, J2, J3 (k even and not unsafe: (i) the topmost
  unsaturated ``F_y`` point, (ii) one target per half-plane), unsafe (PivotSelection until a
  pivot position is occupied, then as case 1 with the pivot's x-direction): every
  :class:`~.view.Move` of the configuration, with the case.
* :func:`algorithm_fat_robot` -- ``Snapshot -> Plan`` for a :class:`~kverify.readings.Readings`.

Robots are unit disks that know their radius (l.2448): the snapshot's unit is the shared one
(the model ``fat-one-axis`` has ``shared_unit``), and the y-axis direction and orientation are
agreed (one-axis).

Examples
--------
>>> from kverify.geometry import pt, ORIGIN
>>> from kverify.algorithms.base import Snapshot
>>> s = Snapshot(robots=(ORIGIN, pt(6, -9)), me=0, fixed=(pt(0, 4), pt(9, 8)), k=1, fat=True)
>>> plan = algorithm_fat_robot(s)
>>> [c.dest for c in plan.choices], plan.reason.split(':')[0]
([Point(9, 9)], 'Algorithm 6.1 J1 (target f1)')
"""

from __future__ import annotations

from typing import Callable

from ...geometry import norm2
from ...numbers import sign
from ...readings import Readings
from ...symmetry.one_axis_frame import mirror
from ..base import Plan, Snapshot
from .circle_formation import Undefined, circle_formation
from .free_path import free_path
from .pivot_selection import pivot_robot, pivot_selection
from .view import FatView, Move, best, cmp_rank

__all__ = ["is_uniform_final", "j1_direction", "is_unsafe", "select_target", "formation_calls",
           "decide",
           "algorithm_fat_robot", "make_algorithm"]


def is_uniform_final(v: FatView) -> bool:
    """Section 6.2.1 in the view's frame: THE goal test, as
    :func:`kverify.classify.final_witness.is_fat_final` runs it, on the view's positions
    directly (a :class:`~kverify.configuration.Configuration` would refuse two robots at one
    position, which a run can reach: such a view is not final, the disks overlap)."""
    from ...models.spec import model_spec

    return model_spec("fat-one-axis").explain_goal("uniform", v.F, v.R, v.k)[0]


def j1_direction(v: FatView) -> int:
    """+1 / -1 (local x): towards the topmost asymmetric fixed point, ties the one of minimum
    rank (closest to the y-axis)."""
    pts = set(v.F)
    asym = [j for j, f in enumerate(v.F) if mirror(f, v.x0) not in pts]
    top = best(asym, lambda a, b: sign(v.F[a].y - v.F[b].y))
    low = best(top, lambda a, b: -cmp_rank(v, v.F[a], v.F[b], 0))
    return v.half(v.F[low[0]])


def is_unsafe(v: FatView) -> bool:
    """Definition 6.2.1: k odd and J3 (reading ``J3``) or k odd and I_3 (reading ``I3``: F and R
    symmetric about the y-axis with a robot on it)."""
    if v.k % 2 == 0 or v.cls != "J3":
        return False
    if v.reading("fat.unsafe") == "J3":
        return True
    return v.r_symmetric and bool(v.on_axis())


def select_target(v: FatView, among: list[int] | None = None) -> list[int]:
    """The unsaturated fixed points (of ``among``) of maximum rank (several only on a tie
    without agreement). With a pivot and reading ``pivot-half-first``, the pivot's open
    half-plane is served first."""
    cands = [j for j in v.unsaturated if among is None or j in among]
    if v.pivot is not None and v.reading("fat.target-order") == "pivot-half-first":
        mine = [j for j in cands if v.half(v.F[j]) == v.xdir]
        cands = mine or cands
    return best(cands, lambda a, b: cmp_rank(v, v.F[a], v.F[b]))


def _pool(v: FatView, side: int) -> list[int]:
    if v.reading("fat.pool") == "all":
        return list(range(len(v.R)))
    return [i for i, r in enumerate(v.R) if v.half(r) == side]


Call = tuple[int, tuple[int, ...], bool]
"""One ``CircleFormation(C(t), f_i)`` of the dispatch: ``(i, pool, axis_case)``."""


def _two_halves(v: FatView, head: str) -> tuple[list[Call], str]:
    out: list[Call] = []
    names = []
    for h in (1, -1):
        half = [j for j in range(len(v.F)) if v.half(v.F[j]) == h]
        t = select_target(v, half)
        if not t:
            continue
        names.append(f"f{t[0]}")
        out.append((t[0], tuple(_pool(v, h)), False))
    return out, f"{head} (targets {', '.join(names) or 'none'})"


def formation_calls(v: FatView) -> tuple[FatView, list[Call] | None, str]:
    """Algorithm 6.1's dispatch on a non-final configuration: the view with its agreement and
    pivot, the CircleFormation calls ``(target, pool, axis_case)`` (``None``: PivotSelection,
    line 17) and the case. Raises :class:`Undefined` where no action is defined.

    The flowchart properties (:mod:`.flowcharts`) read the same calls.
    """
    everyone = tuple(range(len(v.R)))
    if v.cls == "J1":
        v = v.with_(xdir=j1_direction(v))
        t = select_target(v)
        if not t:
            raise Undefined("Algorithm 6.1 J1: no unsaturated fixed point (n != km?)")
        return v, [(t[0], everyone, False)], f"Algorithm 6.1 J1 (target f{t[0]})"
    if v.cls == "J2":
        calls, head = _two_halves(v, "Algorithm 6.1 J2")
        return v, calls, head
    if is_unsafe(v):
        pr = pivot_robot(v)
        if pr is None:
            return v, None, "Algorithm 6.1 line 17 (unsafe)"
        v = v.with_(xdir=pr[1], pivot=pr[0])
        t = select_target(v)
        if not t:
            raise Undefined("Algorithm 6.1 unsafe: no unsaturated fixed point (n != km?)")
        return v, [(t[0], everyone, False)], (f"Algorithm 6.1 unsafe, pivot r{pr[0]} placed "
                                              f"(6.4.4 case 3(b), target f{t[0]})")
    if v.k % 2 == 1:
        raise Undefined("Algorithm 6.1: J3 with k odd that is not unsafe (reading fat.unsafe="
                        f"{v.reading('fat.unsafe')}): no branch")
    fy = [j for j in v.unsaturated if v.half(v.F[j]) == 0]
    if fy:
        top = best(fy, lambda a, b: sign(v.F[a].y - v.F[b].y))[0]
        return v, [(top, everyone, True)], (f"Algorithm 6.1 line 11 J3, k even (target "
                                            f"f{top} on F_y)")
    calls, head = _two_halves(v, "Algorithm 6.1 line 14 J3, k even, F_y saturated")
    return v, calls, head


def decide(v: FatView) -> tuple[FatView, list[tuple[int | None, Move]], str]:
    """Algorithm 6.1 on a non-final configuration: the view with its agreement and pivot, every
    ``(target, move)`` and the case. Raises :class:`Undefined` where no action is defined."""
    v, calls, head = formation_calls(v)
    if calls is None:
        return v, [(None, m) for m in pivot_selection(v)], head
    return v, [(t, m) for t, pool, axis in calls
               for m in circle_formation(v, t, pool, axis_case=axis)], head


def _mine(v: FatView, moves: list[tuple[int | None, Move]]) -> list[tuple[int | None, Move]]:
    mine = [(t, m) for t, m in moves if m.robot == v.me]
    targets = {t for t, _ in mine}
    if len(targets) <= 1:
        return mine
    # chosen by two concurrent CircleFormations: the closer target fixed point (l.2637)
    me = v.R[v.me]
    near = best(sorted(t for t in targets if t is not None),
                lambda a, b: -sign(norm2(v.F[a] - me) - norm2(v.F[b] - me)))
    return [(t, m) for t, m in mine if t in near]


def fat_step(v: FatView) -> Plan:
    """One Compute of AlgorithmFatRobot for the observer ``v.me``."""
    if is_uniform_final(v):
        return Plan.stay("final configuration (Section 6.2.1): stay")
    try:
        v, moves, head = decide(v)
    except Undefined as e:
        return Plan.stay(f"undefined step, stay: {e}")
    mine = _mine(v, moves)
    if not mine:
        return Plan.stay(f"{head}: not selected")
    dests, reasons = [], []
    for _, m in mine:
        for d in m.dests:
            if d not in dests:
                dests.append(d)
        if m.reason not in reasons:
            reasons.append(m.reason)
    if v.reading("fat.free-path-guard") == "always":
        dests = [d for d in dests if free_path(v.R, v.me, d, v.readings)]
        if not dests:
            return Plan.stay(f"{head}: {'; '.join(reasons)}; no free path (Definition 6.4.1): "
                             "wait")
    me = v.R[v.me]
    return Plan.move([d - me for d in dests], f"{head}: {'; '.join(reasons)}")


def make_algorithm(readings: Readings) -> Callable[[Snapshot], Plan]:
    """AlgorithmFatRobot for the chosen readings (``AlgorithmSpec.build``)."""
    def algorithm_fat_robot(s: Snapshot) -> Plan:
        """AlgorithmFatRobot (Algorithm 6.1) for one snapshot (shared unit, one-axis)."""
        return fat_step(FatView(tuple(s.robots), s.me, tuple(s.fixed), s.k, readings))
    algorithm_fat_robot.readings = readings  # type: ignore[attr-defined]
    return algorithm_fat_robot


algorithm_fat_robot = make_algorithm(Readings())
"""AlgorithmFatRobot under the default readings."""
