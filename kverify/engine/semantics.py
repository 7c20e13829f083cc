"""LCM semantics: events, enabled events per scheduler, and the pure transition ``apply``.

This is the single definition of an execution that the simulator, the replayer and the bounded
model checker share (docs/engine.md, section 4). Sections 1.2.5 (Look-Compute-Move, non-rigid
moves with the minimum distance ``delta``) and 1.2.6 (FSYNC, SSYNC, ASYNC schedulers).

Examples
--------
>>> from kverify.configuration import Configuration
>>> from kverify.geometry import pt
>>> from kverify.algorithms import get_algorithm
>>> c = Configuration(robots=(pt(0, 0), pt(9, 9)), fixed=(pt(3, 0), pt(-3, 0)), k=1)
>>> sysm = System(c.fixed, 1, get_algorithm("one-axis"), scheduler="async")
>>> s0 = sysm.initial_state(c)
>>> [(e.kind, e.robot) for e in sysm.enabled_events(s0)]
[('look', 0), ('look', 1)]
>>> step = sysm.apply(s0, Event("look", 0, IDENTITY, 0))
>>> step.state.robots[0].phase, step.state.robots[0].dest
('planned', Point(2, 0))
>>> [e.frac for e in sysm.enabled_events(step.state) if e.robot == 0 and e.end]
[mpq(1,1), mpq(1,2), mpq(1,20)]
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable, Sequence

from ..algorithms.base import Plan, Snapshot
from ..algorithms.registry import allows_multiplicity_at_fixed
from ..configuration import Configuration
from ..geometry import Point, norm2
from ..numbers import Q, Real, ValueKey, coarse_key, is_rational, mpq, sign, sqrt
from .exact import compact_point
from .frames import IDENTITY, Frame
from ..numbers.legacy import legacy
from .schedulers import DEFAULT_MODEL, SCHEDULERS, ModelSpec
from .safety import disk_issues, disk_path_issues, multiplicity_issues, path_issues
from .snapshot import take_snapshot
from .state import RobotState, State, fast_replace

__all__ = ["Event", "Step", "System", "enabled_events", "apply", "SemanticsError"]


_UNSET = object()


class SemanticsError(ValueError):
    """An event that the semantics does not allow in the given state."""


@dataclass(frozen=True)
class Event:
    """One step of an execution (docs/engine.md, section 4)."""

    kind: str
    robot: int = -1
    frame: Frame | None = None
    choice: int = 0
    frac: mpq | None = None
    end: bool = True

    def __hash__(self) -> int:
        # the field hash, computed once per event object (the checker hashes each event in its
        # caches and edge tables; issue 17, third pass); equal events hash equally
        h = self.__dict__.get("_hash")
        if h is None:
            # frac by coarse_key (value-consistent, never a minimal polynomial: a stop at
            # exactly delta along a path beyond the tower of square roots has such a fraction)
            fr = None if self.frac is None else coarse_key(self.frac)
            h = hash((self.kind, self.robot, self.frame, self.choice, fr, self.end))
            self.__dict__["_hash"] = h
        return h

    def __getstate__(self) -> dict:
        # string hashes differ between processes: a pickled event (checkpoint) drops its hash
        return {k: v for k, v in self.__dict__.items() if k != "_hash"}


@dataclass(frozen=True)
class Step:
    """The result of :meth:`System.apply`: the new state, the plan (looks) and safety issues."""

    state: State
    plan: Plan | None = None
    global_dests: tuple[Point, ...] = ()
    issues: tuple[dict[str, Any], ...] = ()


def _step(state: State, plan: Plan | None, dests: tuple, issues: tuple) -> Step:
    """``Step(state, plan, dests, issues)`` without the frozen dataclass's ``__init__`` (the
    same value in half the time; one per transition of the model checker, issue 17)."""
    s = object.__new__(Step)
    d = s.__dict__
    d["state"] = state
    d["plan"] = plan
    d["global_dests"] = dests
    d["issues"] = issues
    return s


@dataclass
class System:
    """The constants of a run and the pure transition functions over :class:`State`.

    Parameters
    ----------
    fixed : sequence of Point
        The fixed points.
    k : int
        Robots per circle.
    algorithm : callable
        ``Snapshot -> Plan``.
    model : ModelSpec
        The robot model (:class:`kverify.models.spec.ModelSpec`): agreement, visibility,
        knowledge, lights, fat robots, shared unit.
    delta : mpq
        The non-rigid minimum distance of Section 1.2.5.
    scheduler : str
        ``"fsync"``, ``"ssync"`` or ``"async"``.
    """

    fixed: tuple[Point, ...]
    k: int
    algorithm: Callable[[Snapshot], Plan]
    model: ModelSpec = DEFAULT_MODEL
    delta: mpq = field(default_factory=lambda: Q(1, 10))
    scheduler: str = "async"
    _plans: dict = field(default_factory=dict, repr=False)

    def __post_init__(self) -> None:
        self.fixed = tuple(self.fixed)
        if self.scheduler not in SCHEDULERS:
            raise SemanticsError(f"unknown scheduler {self.scheduler!r}")
        if not is_rational(self.delta) or sign(self.delta) <= 0:
            raise SemanticsError("delta must be a positive rational")
        self._allowed = self.fixed if allows_multiplicity_at_fixed(self.algorithm) else ()

    # -- states -----------------------------------------------------------------------------
    def initial_state(self, config: Configuration) -> State:
        """All robots idle at the configuration's positions (Section 3.2: stationary)."""
        lights = config.lights or (None,) * config.n
        return State(tuple(RobotState(p, light=c) for p, c in zip(config.robots, lights)))

    # -- look -------------------------------------------------------------------------------
    def snapshot(self, state: State, i: int, frame: Frame) -> Snapshot:
        """Robot ``i``'s snapshot in ``frame``."""
        lights = [r.light for r in state.robots]
        return take_snapshot(state.positions(), lights, i, self.fixed, self.k, self.model, frame)

    def plan(self, state: State, i: int, frame: Frame) -> tuple[Plan, tuple[Point, ...]]:
        """The algorithm's plan for robot ``i`` and its destinations in global coordinates.

        Cached per (state object, robot, frame) so that listing events and applying one does
        not run the algorithm twice.
        """
        key = (id(state), i, frame)
        hit = self._plans.get(key)
        if hit is not None and hit[0] is state:
            return hit[1], hit[2]
        if frame.preserves_y() is False and self.model.agreement == "one-axis":
            raise SemanticsError("a one-axis frame must keep the y-axis")
        if self.model.shared_unit and frame.scale != 1:
            raise SemanticsError("robots that share the unit of length see frames of scale 1")
        p = self.algorithm(self.snapshot(state, i, frame))
        if not isinstance(p, Plan):
            raise SemanticsError(f"the algorithm returned {type(p).__name__}, not a Plan")
        me = state.robots[i].pos
        dests = tuple(self.global_point(frame.to_global(me, c.dest)) for c in p.choices)
        if len(self._plans) > 64:
            self._plans.clear()
        self._plans[key] = (state, p, dests)
        return p, dests

    # -- stop family ------------------------------------------------------------------------
    def path_length2(self, r: RobotState) -> Real:
        """``L^2`` for the robot's current path (0 for a null move)."""
        assert r.start is not None and r.dest is not None
        return norm2(r.dest - r.start)

    def may_end(self, r: RobotState, frac: mpq) -> bool:
        """Non-rigid rule: a cycle may end at ``frac`` if ``frac = 1`` or ``frac L >= delta``.

        For a fraction :meth:`stop_fracs` returned for this path the answer is read from its
        memo (:meth:`_stop_options`), computed once per path (issue 14)."""
        if not legacy("stops"):
            hit = self._stop_hit(r)
            if hit is not None:
                for f, ends in hit:
                    if f is frac:
                        return ends
            fracs = self.__dict__.get("_delta_fracs")
            if fracs is not None and not is_rational(frac) and \
                    fracs.get(ValueKey(self.path_length2(r))) is frac:
                return True              # delta / L of this path's length: (delta / L) L = delta
        if frac == 1:
            return True
        return sign(frac * frac * self.path_length2(r) - self.delta * self.delta) >= 0

    def stop_fracs(self, state: State, i: int) -> list[Real]:
        """The finite stop family: 1, 1/2 and ``delta / L`` (those beyond the progress)."""
        r = state.robots[i]
        if legacy("stops"):
            return self._stop_fracs_of(r)
        hit = self._stop_hit(r)
        if hit is None:
            hit = self._stop_options(r)
        return [f for f, _ in hit]

    # the stop family of a path, memoized on its value (issue 14, o2-fixed-outside: 79% of a run
    # was Calcium proving, for each new record of a path already seen, that its new delta / L
    # equals the old one -- in the checker's table of equal events -- and that
    # (delta / L)^2 L^2 - delta^2 is zero, in may_end). Equal paths now share one list of
    # fraction objects, so equal events compare by identity, and may_end reads the rule's
    # answer: for delta / L it holds with equality by construction (L^2 > delta^2 > 0, so
    # (delta / L) L = delta exactly), for 1/2 and 1 it is decided once per path.
    # KVERIFY_LEGACY=stops: the previous code (benchmarks/bench_opaque_stops.py).
    _STOP_MEMO_SIZE = 20_000

    def _stop_key(self, r: RobotState) -> tuple | None:
        fr = r.frac
        if r.start is None or r.dest is None:
            return None
        # a rational progress keys by value; an algebraic one (an earlier stop at delta) by
        # identity, kept alive in the entry
        return (r.start, r.dest, fr if is_rational(fr) else ("id", id(fr)))

    def _stop_hit(self, r: RobotState) -> list[tuple[Real, bool]] | None:
        memo = self.__dict__.get("_stop_memo")
        key = self._stop_key(r)
        if memo is None or key is None:
            return None
        hit = memo.get(key)
        if hit is None or (not is_rational(r.frac) and hit[0] is not r.frac):
            return None
        return hit[1]

    def _stop_options(self, r: RobotState) -> list[tuple[Real, bool]]:
        """``[(frac, may_end)]`` over :meth:`_stop_fracs_of`, memoized on the path's value."""
        L2 = self.path_length2(r)
        d2 = self.delta * self.delta
        out: list[tuple[Real, bool]] = []
        for f, kind in self._stop_fracs_of(r, kinds=True):
            if kind == "delta":
                ends = True              # (delta / L) L = delta: the rule holds with equality
            elif kind == "end":
                ends = True
            else:
                ends = sign(f * f * L2 - d2) >= 0
            out.append((f, ends))
        key = self._stop_key(r)
        if key is not None:
            memo = self.__dict__.get("_stop_memo")
            if memo is None or len(memo) >= self._STOP_MEMO_SIZE:
                memo = self.__dict__["_stop_memo"] = {}
            memo[key] = (r.frac, out)    # keeps r.frac alive: its id is not reused meanwhile
        return out

    def _delta_frac(self, L2: Real) -> Real:
        """``delta / L``, one object per value of ``L^2`` (paths of equal length -- a path and
        its mirror image under the symmetry reduction, or the same path in two records -- share
        it, so their events are equal by identity and may_end finds it in its memo). Equal keys
        are proved equal on ``L^2`` (no square root, no quotient), never on ``delta / L``."""
        memo = self.__dict__.get("_delta_fracs")
        if memo is None or len(memo) >= self._STOP_MEMO_SIZE:
            memo = self.__dict__["_delta_fracs"] = {}
        key = ValueKey(L2)
        f = memo.get(key)
        if f is None:
            f = memo[key] = self.delta / sqrt(L2)
        return f

    def _stop_fracs_of(self, r: RobotState, kinds: bool = False) -> list[Any]:
        """The stop family as it always was (``KVERIFY_LEGACY=stops``); with ``kinds`` each
        fraction comes with what it is (``"end"``, ``"half"``, ``"delta"``)."""
        L2 = self.path_length2(r)
        out: list[Real] = [Q(1)]
        kind = ["end"]
        if sign(L2) == 0 or sign(L2 - self.delta * self.delta) <= 0:
            return list(zip(out, kind)) if kinds else out
        for f, k in ((Q(1, 2), "half"), (self._delta_frac(L2) if kinds else self.delta / sqrt(L2),
                                         "delta")):
            if sign(f - r.frac) > 0 and sign(f - 1) < 0 and not any(sign(f - g) == 0 for g in out):
                out.append(f)
                kind.append(k)
        return list(zip(out, kind)) if kinds else out

    # -- enabled events ---------------------------------------------------------------------
    def enabled_events(self, state: State, frames: Sequence[Frame] | None = None) -> list[Event]:
        """Every event the scheduler allows (looks branch over ``frames`` and plan choices)."""
        frames = list(frames) if frames else [IDENTITY]
        sched = self.scheduler
        if sched == "async":
            return self._async_events(state, frames)
        return self._sync_events(state, frames, sched)

    def _looks(self, state: State, i: int, frames: Sequence[Frame]) -> list[Event]:
        out: list[Event] = []
        for fr in frames:
            plan, _ = self.plan(state, i, fr)
            out.extend(Event("look", i, fr, c) for c in range(len(plan.choices)))
        return out

    def _moves(self, state: State, i: int, visible_stops: bool) -> list[Event]:
        r = state.robots[i]
        out = []
        for f in self.stop_fracs(state, i):
            if self.may_end(r, f):
                out.append(Event("move", i, frac=f, end=True))
            if visible_stops and sign(f - 1) < 0:
                out.append(Event("move", i, frac=f, end=False))
        return out

    def _async_events(self, state: State, frames: Sequence[Frame]) -> list[Event]:
        out: list[Event] = []
        for i, r in enumerate(state.robots):
            out.extend(self._looks(state, i, frames) if r.phase == "idle"
                       else self._moves(state, i, True))
        return out

    def _sync_events(self, state: State, frames: Sequence[Frame], sched: str) -> list[Event]:
        n = len(state.robots)
        if state.stage == "look":
            if sched == "fsync":
                rest = [i for i in range(n) if i not in state.looked]
                return self._looks(state, rest[0], frames)
            last = max(state.looked) if state.looked else -1
            out = [e for i in range(last + 1, n) for e in self._looks(state, i, frames)]
            if state.looked:
                out.append(Event("go"))
            return out
        return [e for i in sorted(state.looked) if state.robots[i].phase != "idle"
                for e in self._moves(state, i, False)]

    # -- apply ------------------------------------------------------------------------------
    def apply(self, state: State, ev: Event) -> Step:
        """The successor state of ``ev`` (raises :class:`SemanticsError` if not enabled)."""
        if ev.kind == "look":
            return self._apply_look(state, ev)
        if ev.kind == "move":
            return self._apply_move(state, ev)
        if ev.kind == "go":
            if self.scheduler != "ssync" or state.stage != "look" or not state.looked:
                raise SemanticsError("'go' is only allowed in an SSYNC look stage")
            return Step(fast_replace(state, stage="move", events=state.events + 1))
        raise SemanticsError(f"unknown event kind {ev.kind!r}")

    def _check_look(self, state: State, ev: Event) -> None:
        if not 0 <= ev.robot < len(state.robots):
            raise SemanticsError(f"no robot {ev.robot}")
        if state.robots[ev.robot].phase != "idle":
            raise SemanticsError(f"robot {ev.robot} is not idle")
        if self.scheduler != "async":
            if state.stage != "look" or ev.robot in state.looked:
                raise SemanticsError(f"robot {ev.robot} cannot look now")
            if self.scheduler == "ssync" and state.looked and ev.robot < max(state.looked):
                raise SemanticsError("SSYNC looks of a round come in increasing robot order")
            if self.scheduler == "fsync" and any(j not in state.looked for j in range(ev.robot)):
                raise SemanticsError("FSYNC looks come in robot order")
        if ev.frame is None:
            raise SemanticsError("a look needs a frame")

    def _apply_look(self, state: State, ev: Event) -> Step:
        self._check_look(state, ev)
        i = ev.robot
        plan, dests = self.plan(state, i, ev.frame)  # type: ignore[arg-type]
        if not 0 <= ev.choice < len(dests):
            raise SemanticsError(f"choice {ev.choice} out of range ({len(dests)} choices)")
        c = plan.choices[ev.choice]
        r = self._looked(state.robots[i], dests[ev.choice],
                         c.light if self.model.lights else None, c.reason)
        robots = state.robots[:i] + (r,) + state.robots[i + 1:]
        if self.model.fat:
            issues = disk_path_issues(robots, i, (r.pos, r.dest), state.events)  # type: ignore
        else:
            issues = path_issues(robots, i, (r.pos, r.dest), state.events,  # type: ignore
                                 self._allowed, self.segments_meet())
        looked = state.looked | {i} if self.scheduler != "async" else state.looked
        new = fast_replace(state, robots=robots, looked=looked, events=state.events + 1)
        if not self.legacy6():
            # a Look moves nobody: the positions (the tuple object State.positions caches) are
            # the state's, so the caches keyed by them hit on identity (issue 17, sixth pass)
            pos = state.__dict__.get("_positions")
            if pos is not None:
                new.__dict__["_positions"] = pos
        if self.scheduler == "fsync" and len(looked) == len(robots):
            new = fast_replace(new, stage="move")
        return _step(new, plan, dests, tuple(issues))

    def _moved(self, r: RobotState, ev: Event) -> RobotState:
        """Robot ``r`` after the move event ``ev`` (checked against its path and the non-rigid
        rule); memoized on the identity of ``r`` and ``ev`` (issue 17, third pass: the checker
        shares records and events, so the same pair recurs in many states; the entry keeps both
        alive, so an id is not reused while it lives; ``KVERIFY_LEGACY=check3`` turns it off)."""
        memo = self.__dict__.get("_moved_memo", _UNSET)
        if memo is _UNSET:
            memo = self.__dict__["_moved_memo"] = None if self.legacy3() else {}
        if memo is None:
            return self._moved_uncached(r, ev)
        key = (id(r), id(ev))
        hit = memo.get(key)
        if hit is not None and hit[0] is r and hit[1] is ev:
            return hit[2]
        nr = self._moved_uncached(r, ev)
        if len(memo) >= 20_000:
            memo.clear()
        memo[key] = (r, ev, nr)
        return nr

    def _looked(self, r: RobotState, dest: Point, light: str | None,
                reason: str) -> RobotState:
        """Robot ``r`` after a Look that fixed ``dest`` (the model checker's system memoizes
        it, :class:`kverify.check.memo.MemoSystem`)."""
        return r.look(dest, light, reason)

    def legacy6(self) -> bool:
        """``KVERIFY_LEGACY=check6`` (read once per system): the path before the sixth pass of
        issue 17 (docs/modelcheck.md)."""
        v = self.__dict__.get("_legacy6")
        if v is None:
            from ..numbers.legacy import legacy

            v = self.__dict__["_legacy6"] = legacy("check6")
        return v

    def shares_points(self) -> bool:
        """Whether every point this system puts into a robot record is hash-consed
        (:meth:`shared_point`): False here (the engine's own runs keep each coordinate as it
        was computed); the model checker's system says True."""
        return False

    def global_point(self, p: Point) -> Point:
        """A point the system computed (a plan's destination in global coordinates, the position
        a move reaches) in the form its states keep: :func:`compact_point` here; the model
        checker's system first looks it up among the points it hash-consed
        (:meth:`kverify.check.memo.MemoSystem.global_point`, issue 17, seventh pass)."""
        return compact_point(p)

    def legacy7(self) -> bool:
        """``KVERIFY_LEGACY=check7`` (read once per system): the path before the seventh pass of
        issue 17 (docs/modelcheck.md)."""
        v = self.__dict__.get("_legacy7")
        if v is None:
            from ..numbers.legacy import legacy

            v = self.__dict__["_legacy7"] = legacy("check7")
        return v

    def legacy3(self) -> bool:
        """``KVERIFY_LEGACY=check3`` (read once per system): the path before the third pass of
        issue 17 (no move memo, no hash-consed positions in the engine)."""
        v = self.__dict__.get("_legacy3")
        if v is None:
            from ..numbers.legacy import legacy

            v = self.__dict__["_legacy3"] = legacy("check3")
        return v

    def segments_meet(self) -> Any:
        """The segment test of the Look's path checks (:func:`path_issues`): None, the plain
        :func:`kverify.geometry.segments_intersect`; the model checker's system memoizes it."""
        return None

    def shared_point(self, p: Point) -> Point:
        """The first point met equal to ``p`` (hash-consing: equal points become one object, so
        caches keyed by positions hit on identity; exact equality decides, so no value
        changes). The model checker's system (:class:`kverify.check.memo.MemoSystem`) shares
        its moves' and plans' points through it; the engine's own runs do not (a simulation's
        trace prints each coordinate as it was computed)."""
        table = self.__dict__.get("_points_table")
        if table is None or len(table) > 1_000_000:
            table = self.__dict__["_points_table"] = {}
        return table.setdefault(p, p)

    @staticmethod
    def _check_frac(r: RobotState, ev: Event) -> None:
        f = ev.frac
        if f is None:
            raise SemanticsError("a move needs frac")
        if sign(f - r.frac) < 0 or sign(f - 1) > 0 or (sign(f - r.frac) == 0 and not ev.end):
            raise SemanticsError(f"frac {f} must be in (progress, 1]")

    def _moved_uncached(self, r: RobotState, ev: Event) -> RobotState:
        self._check_frac(r, ev)
        f = ev.frac
        if ev.end and not self.may_end(r, f):
            raise SemanticsError("non-rigid rule: the robot has not moved delta yet")
        assert r.start is not None and r.dest is not None
        pos = r.dest if f == 1 else self.global_point(r.start + (r.dest - r.start) * f)
        if ev.end:
            return RobotState(pos, light=r.light)
        return fast_replace(r, pos=pos, frac=f, phase="moving")

    def _apply_move(self, state: State, ev: Event) -> Step:
        i = ev.robot
        if not 0 <= i < len(state.robots) or state.robots[i].phase == "idle":
            raise SemanticsError(f"robot {i} has no path to move along")
        r = state.robots[i]
        if self.scheduler != "async" and (state.stage != "move" or not ev.end):
            self._check_frac(r, ev)  # the errors in their previous order
            raise SemanticsError("synchronous moves happen in the move stage and end the cycle")
        nr = self._moved(r, ev)
        pos = nr.pos
        robots = state.robots[:i] + (nr,) + state.robots[i + 1:]
        issues = multiplicity_issues(robots, i, state.events, self._allowed)
        if self.model.fat:
            issues += disk_issues(robots, i, state.events, swept=(r.pos, pos))
        if ev.end and self.scheduler == "async":  # _end_cycle in the same copy
            cycles = state.cycles | {i}
            epochs = state.epochs
            if len(cycles) == len(robots):
                cycles, epochs = frozenset(), epochs + 1
            new = fast_replace(state, robots=robots, events=state.events + 1, cycles=cycles,
                               epochs=epochs)
            return _step(new, None, (), tuple(issues))
        new = fast_replace(state, robots=robots, events=state.events + 1)
        if ev.end:
            new = self._end_cycle(new, i)
        return _step(new, None, (), tuple(issues))

    def _end_cycle(self, state: State, i: int) -> State:
        cycles = state.cycles | {i}
        epochs = state.epochs
        if len(cycles) == len(state.robots):
            cycles, epochs = frozenset(), epochs + 1
        state = fast_replace(state, cycles=cycles, epochs=epochs)
        if self.scheduler != "async" and all(state.robots[j].phase == "idle"
                                             for j in state.looked):
            state = fast_replace(state, stage="look", looked=frozenset(), rounds=state.rounds + 1)
        return state


def enabled_events(system: System, state: State, frames: Sequence[Frame] | None = None
                   ) -> list[Event]:
    """Module-level alias of :meth:`System.enabled_events`."""
    return system.enabled_events(state, frames)


def apply(system: System, state: State, event: Event) -> Step:
    """Module-level alias of :meth:`System.apply`."""
    return system.apply(state, event)
