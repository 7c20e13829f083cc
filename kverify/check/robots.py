"""The robot model for the checker: the engine's LCM semantics as a :class:`~kverify.check.TransitionSystem`.

:class:`RobotSystem` explores everything the adversary of Section 1.2 controls, through a finite
family of choices:

* **scheduling** -- ASYNC (Section 1.2.6): any idle robot may Look, any planned or moving robot
  may move, and a robot may Look while others are mid-move. SSYNC: one *round* per action, any
  nonempty subset of robots Looks at the same configuration and then moves; FSYNC: every robot.
  Rounds are macro-steps built from the engine's ``look``/``go``/``move`` events, so the states
  of the synchronous schedulers are the configurations between rounds.
* **non-rigid moves** (Section 1.2.5) -- the engine's finite stop family
  (``System.stop_fracs``: the destination, half way, and exactly ``delta`` along the path), and
  under ASYNC also intermediate stops where the robot stays visibly in motion.
* **local frames** (Section 1.2.3) -- the model's ``frame_family``
  (:meth:`kverify.models.spec.ModelSpec.frame_matrices`: identity and x-flip for one-axis
  robots; for disoriented ones the square's symmetries composed with Pythagorean rotations, at
  scales 1 and 2 unless the unit is shared); only frames that change the destination or the
  light give distinct actions.
* **arbitrary choices** of a plan (``Plan.choices``, e.g. "one of the tangents", Subprocedure 3.1
  line 28) -- every choice.

Properties (see :func:`robot_properties`): no multiplicity point, no possible collision as the
engine's safety checks define it (:data:`ISSUE_KINDS`), solvability preserved (Lemma 3.5.3: the
configuration never satisfies the impossibility criterion of the model,
:meth:`kverify.models.spec.ModelSpec.thesis_verdict`), final configurations stay final (THE
goal test of the model, :mod:`kverify.models.goal`), and termination (Theorem 3.5.10: every fair
run reaches a final configuration) with the fairness of Section 1.2.6. The model comes from the
system (``system.model``, a :class:`~kverify.models.spec.ModelSpec`); states carry the lights.

Symmetry reduction (:meth:`RobotSystem.representative`): robots are anonymous, so a state is
the multiset of per-robot records (position, phase, path, progress, light); and an isometry
``g`` with ``g(F) = F`` whose linear part lies in the frame family's group (identity and the
x-flip for one-axis: no rotation is a symmetry of that problem) maps runs to runs, so the key is
the set of the images of that multiset under those isometries.

Layer 6 (check).
"""

from __future__ import annotations

from collections import Counter
import dataclasses
from dataclasses import dataclass
from itertools import combinations, product
from typing import Any, Callable, Iterator, Sequence

from ..configuration import Configuration
from ..engine.safety import multiplicity_issues
from ..engine.semantics import Event
from ..engine.state import State, fast_replace
from ..geometry import Isometry, Point
from ..numbers import Q, ValueKey, sign
from .progress import measure, target_of
from .protocol import Property, TransitionSystem
from .rounds import Round

__all__ = ["RobotSystem", "Round", "GhostState", "robot_properties", "final_test",
           "problem_symmetries", "ISSUE_KINDS"]

_PACK_LIMIT = 1 << 32
"""Record numbers below this are packed into integer keys (:meth:`RobotSystem.representative`)."""

_SHARED_TABLES = ("interning tables of both runs",)
"""The key of the shared record and ghost tables in a shared ``expansions`` dict."""

SHARED_EXPANSIONS_MAX = 50_000
"""At most this many expanded states are kept for the other run (memory: their successors)."""

REP_MEMO_MAX = 20_000
"""Entries per generation of the identity memos of :meth:`RobotSystem.representative` and
:meth:`RobotSystem.key` (:class:`_IdMemo`: at most twice this many; i2-k1 ASYNC, measured: a
single table of 100,000 entries cost 30 MB for fewer hits than two of 20,000)."""

ISSUE_KINDS = ("multiplicity", "path-crossing", "path-through-robot", "disk-overlap",
               "disk-path-crossing", "disk-path-through-robot")


@dataclass(frozen=True)
class GhostState(State):
    """An engine state plus the checker's *ghost* record for the ASYNC progress measure.

    ``ghost[i]`` is ``None``, or ``(V_j(t), f_j)`` recorded when robot ``i`` Looked at time
    ``t`` as the candidate of the target ``f_j`` (its plan came from MovetoDestination), kept
    until its cycle ends. The engine builds successors with ``dataclasses.replace``, so the
    ghost travels with the state; ``State.key()`` (what traces replay) ignores it, the
    checker's visited-set key and symmetry classes include it.
    """

    ghost: tuple = ()


def final_test(algorithm_name: str, config: Configuration, model: Any = None
               ) -> Callable[[Sequence[Point]], bool]:
    """THE goal test (:meth:`kverify.models.spec.ModelSpec.goal_test`) for the goal the
    algorithm declares under ``model`` (a spec or key; default one-axis). A plug-in that
    declares no goal gets the model's default (the regime's goal, ``uniform`` for fat robots).
    """
    from ..algorithms.registry import algorithm_goal
    from ..models.spec import ModelSpec, model_spec

    spec = model if isinstance(model, ModelSpec) else model_spec(model or "one-axis")
    goal = spec.goal_for(algorithm_goal(algorithm_name), config.n, config.k, config.m)
    return spec.goal_test(goal, config.fixed, config.k)


def problem_symmetries(config: Configuration, agreement: Any) -> list[Isometry]:
    """Isometries ``g`` with ``g(F) = F`` whose linear part is in the frame family's group.

    ``agreement`` is a model spec, a model key or an agreement. One-axis agreement (Chapters 3
    and 6): the identity and, when ``F`` is symmetric about the y-axis (the vertical line
    through ``F_c``, Section 3.2), the reflection in it. Disoriented robots: the symmetries of
    ``F`` whose linear part is one of the eight symmetries of the square (the model's frame
    family is closed under right multiplication by those, so they map runs to runs).

    Examples
    --------
    >>> from kverify.geometry import pt
    >>> c = Configuration((pt(9, 9),), (pt(0, 0), pt(4, 0), pt(2, 2), pt(2, -2)), 1)
    >>> len(problem_symmetries(c, "one-axis")), len(problem_symmetries(c, "no-axis"))
    (2, 8)
    """
    from ..geometry import identity
    from ..models.spec import MODEL_SPECS

    if not isinstance(agreement, str):
        agreement = agreement.agreement
    elif agreement in MODEL_SPECS:
        agreement = MODEL_SPECS[agreement].agreement
    out = [identity()]
    if agreement == "one-axis":
        from ..symmetry.one_axis_frame import is_symmetric_about_y, y_axis_x

        if is_symmetric_about_y(config.fixed, config.fixed):
            x0 = y_axis_x(config.fixed)
            out.append(Isometry(Q(-1), Q(0), Q(0), Q(1), 2 * x0, Q(0)))
        return out
    from ..symmetry import fixed_group

    group = fixed_group(config)
    for g in list(group.rotations) + list(group.reflections):
        lin = (g.a, g.b, g.c, g.d)
        if all(sign(x) == 0 or sign(x * x - 1) == 0 for x in lin) and not g.is_identity():
            out.append(g)
    return out


def _maps_set(g: Isometry, pts: Sequence[Point]) -> bool:
    s = set(pts)
    return all(g.apply(p) in s for p in pts)


class RobotSystem(TransitionSystem):
    """The engine's semantics for one configuration, algorithm, model and scheduler.

    Parameters
    ----------
    system : kverify.engine.System
        The engine constants (fixed points, k, model, algorithm, delta, scheduler).
    config : Configuration
        The initial configuration.
    algorithm_name : str
        Registry key or plug-in spec (for reports, and its declared goal).
    goal : str, optional
        The goal key (default: the algorithm's declared goal, else the model's default).
    solvability : bool
        Check "solvability preserved" (the model's impossibility criterion on every C(t); for
        disoriented models it computes the symmetry group of every configuration, which costs
        seconds per configuration with algebraic coordinates).
    frames : str
        ``'family'`` (branch over the engine's frame family) or ``'identity'``.
    liveness : bool
        Include the ``eventually`` termination property.
    expansions : dict, optional
        A table shared with another ``RobotSystem`` of the same system, frames and options (the
        other run of one check): the actions and successors of every expanded state, keyed by
        the state's whole value, so the second run does not apply them again (issue 17, third
        pass; ``KVERIFY_LEGACY=check3`` ignores it).
    progress_measure : bool
        Check the progress measure of Lemmas 3.5.4-3.5.9: per round under FSYNC/SSYNC, and under
        ASYNC over each candidate's cycle (this adds the ghost record of :class:`GhostState` to
        the states, so the state count grows; ``False`` gives the plain engine states and no
        progress property).

    Stored states are kept as tuples of small integers (:meth:`encode`): one number for the
    scheduler bookkeeping and counters, one per robot record and one per ghost entry, each
    indexing a table of the distinct values met (exact equality); :meth:`decode` rebuilds the
    state. The visited-set key (:meth:`key`) is such a tuple too.
    """

    has_representative = True
    has_fairness = True

    def __init__(self, system: Any, config: Configuration, algorithm_name: str,
                 frames: str = "family", liveness: bool = True,
                 progress_measure: bool = True, goal: str | None = None,
                 solvability: bool = True, expansions: dict | None = None) -> None:
        from ..algorithms.registry import algorithm_goal
        from ..engine.frames import IDENTITY, frame_family

        self.system = system
        self.config = config
        self.algorithm_name = algorithm_name
        self.scheduler = system.scheduler
        self.spec = system.model
        self.agreement = self.spec.agreement
        self.frames = frame_family(self.spec) if frames == "family" else [IDENTITY]
        if goal is None:
            goal = algorithm_goal(algorithm_name)
        self.goal = self.spec.goal_for(goal, config.n, config.k, config.m)
        self.is_final_positions = self.spec.goal_test(self.goal, config.fixed, config.k)
        self.liveness = liveness
        self.group = problem_symmetries(config, self.spec)
        self._cache_state: Any = None
        self._cache: dict = {}
        self._final_cache: dict = {}
        self._record_cache: dict = {}
        self._rec_ids: dict = {}
        self._interned: dict = {}
        self._events: dict = {}
        self._tables = _Tables()
        self._points: dict = {}
        from ..numbers.legacy import legacy

        self.share_points = not legacy("check")  # KVERIFY_LEGACY=check: the previous path
        # third pass (issue 17; KVERIFY_LEGACY=check3 turns it off): per-record memo of the
        # move events (they depend only on the moving robot's record)
        self.fast = not legacy("check3")
        # expansions shared with the other run of the same check (decide: the reduced and the
        # unreduced run), fast path only: value of a state -> (actions, step cache)
        self.expansions = expansions if self.fast else None
        # fourth pass (KVERIFY_LEGACY=check4 turns it off): integer visited-set keys
        self.pack_keys = self.fast and not legacy("check4")
        # sixth pass (KVERIFY_LEGACY=check6 turns it off): a system that hash-conses every
        # point it puts into a record (MemoSystem) needs no second pass over the records
        self._rep_memo: _IdMemo | None = (_IdMemo(REP_MEMO_MAX) if self.fast
                                          and not legacy("check6") else None)
        self._key_memo: _IdMemo | None = (_IdMemo(REP_MEMO_MAX) if self._rep_memo is not None
                                          else None)
        self._fair_memo: dict | None = {} if self._rep_memo is not None else None
        self._points_shared = self.fast and bool(getattr(system, "shares_points",
                                                         lambda: False)())
        # eighth pass (issue 17; KVERIFY_LEGACY=check8 turns it off): an ASYNC Move applied in
        # one step here (_apply_move_fused) instead of the engine's copy, the interning of the
        # changed record and the ghost update, each a copy or a lookup of its own
        self._fused_moves: dict | None = (
            {} if (self._rep_memo is not None and self._points_shared
                   and self.scheduler == "async" and not self.spec.fat
                   and _engine_move(system) and _plain_steps(type(self))
                   and not legacy("check8")) else None)
        self._key_heads: dict = {}
        self._moves: dict = {}
        self._looks: dict = {}
        self._rinfo: dict = {}
        self._ghost_objs: dict = {}
        self._final_last: tuple = (None, False, None, False)
        self._cache_actions: list = []
        self.n = config.n
        self.progress_measure = progress_measure
        self.solvability = solvability
        self.async_progress = (progress_measure and self.scheduler == "async"
                               and self.agreement == "one-axis" and _has_progress_measure(self))
        # sixth pass: the two runs of one check intern records and ghost entries in one table,
        # so equal states of the two runs hold the same objects and the shared expansions are
        # found by the objects' identities (the entry keeps them alive)
        self._vkey_ids = self.expansions is not None and self._rep_memo is not None
        if self._vkey_ids:
            tables = self.expansions.get(_SHARED_TABLES)  # type: ignore[union-attr]
            if tables is None:
                tables = self.expansions[_SHARED_TABLES] = ({}, {})  # type: ignore[index]
            self._interned, self._ghost_objs = tables

    # -- the TransitionSystem interface ------------------------------------------------------------------
    def init_states(self) -> list:
        s = self.system.initial_state(self.config)
        if self.async_progress:
            s = GhostState(s.robots, ghost=(None,) * self.n)
        if self.fast and self.share_points:
            shared = tuple(self.system.shared_point(r.pos) for r in s.robots)
            if any(p is not r.pos for p, r in zip(shared, s.robots)):
                s = fast_replace(s, robots=tuple(fast_replace(r, pos=p)
                                                 for p, r in zip(shared, s.robots)))
            return [s]
        for r in s.robots:
            self._points.setdefault(r.pos, r.pos)
        return [s]

    def key(self, state: Any) -> Any:
        """The state without the engine's counters (the content of ``State.key()``) as a tuple
        of small integers: the same equality (exact), each robot record and ghost entry
        numbered on first appearance (:class:`_Tables`); memoized on the identities of the
        record and ghost objects like :meth:`representative` (sixth pass)."""
        memo = self._key_memo
        if memo is not None:
            robots = state.robots
            ghost = getattr(state, "ghost", None) or ()
            ids = (state.stage, state.looked, *map(id, robots), *map(id, ghost))
            hit = memo.get(ids)
            if hit is not None:
                return hit[0]
            k = self._key(state)
            memo.put(ids, (k, robots, ghost))
            return k
        return self._key(state)

    def _key(self, state: Any) -> Any:
        t = self._tables
        ids = t.raw_ids
        head = ids.setdefault((state.stage, state.looked), len(ids))
        out = [head]
        if self.fast:
            info = self._rinfo
            for r in state.robots:
                hit = info.get(id(r))
                if hit is None or hit[0] is not r:
                    hit = self._info(r)
                k = hit[2]
                if k is None:
                    k = hit[2] = ids.setdefault(hit[1], len(ids))
                out.append(k)
        else:
            for r in state.robots:
                raw = _raw_record(r)
                out.append(ids.setdefault(raw, len(ids)))
        for g in getattr(state, "ghost", ()):
            out.append(-1 if g is None else ids.setdefault(("ghost", _ghost_key(g)), len(ids)))
        return tuple(out)

    def _info(self, r: Any) -> list:
        """The identity cache of a record object: ``[r, raw record, key id, code id, interned record, images with the last ghost entry]`` (the
        ids filled on first use; the entry keeps ``r`` alive, so its id is not reused while
        it lives; bounded)."""
        info = self._rinfo
        if len(info) >= 30_000:
            info.clear()
        hit = info[id(r)] = [r, _raw_record(r), None, None, None, None]
        return hit

    def encode(self, state: Any) -> tuple:
        """The stored form of ``state``: ``(head, record ids..., ghost ids...)``, small integers
        indexing the tables of distinct heads (state type, stage, looked, counters), robot
        records (with the plan's reason) and ghost entries; ``decode(encode(s)) == s`` with
        every field equal."""
        if self.fast:
            code = self._tables.encode(state, self)
            if self.pack_keys:
                return _pack(code)
            return code
        return self._tables.encode(state)

    def decode(self, code: Any) -> Any:
        """The state of :meth:`encode`'s ``code`` (its robot records are the shared ones)."""
        if type(code) is int:
            code = _unpack(code)
        return self._tables.decode(code, self.n)

    def actions(self, state: Any) -> list:
        shared = self.expansions
        if shared is not None:  # the other run of this check expanded an equal state
            vkey = self._value_key(state)
            hit = shared.get(vkey)
            if hit is not None:
                self._cache_state, self._cache = state, hit[1]
                self._cache_actions = hit[0]
                return hit[0]
        self._cache_state, self._cache = state, {}
        if self.scheduler == "async":  # events recur: share them (the graph keeps one per edge)
            if self.fast:  # the look and move events are already shared (memoized)
                out = list(self._async_events(state))
            else:
                table = self._events
                out = [table.setdefault(e, e) for e in self._async_events(state)]
        else:
            out = list(self._rounds(state))
        if self.fast:
            self._cache_actions = out  # keeps them alive: the step cache is keyed by id
            if shared is not None and len(shared) < SHARED_EXPANSIONS_MAX:
                # the step cache fills in as the exploration applies the actions; the other
                # run reuses it for a state of equal value (counters and reasons included,
                # so the successors are the same values)
                # (with the state's records and ghost: the identity key keeps them alive)
                shared[vkey] = (out, self._cache, state.robots, state.__dict__.get("ghost"))
        return out

    def _value_key(self, state: Any) -> tuple:
        """The whole value of ``state``: its type, scheduler fields and counters, every robot
        record with its plan's reason, the ghost (exact equality). Sixth pass: the type, the
        fields and the identities of the record and ghost objects, which the two runs intern
        in one table (equal records are one object)."""
        d = state.__dict__
        cls = type(state)
        if self._vkey_ids:
            return (cls, *[d[f] for f in self._tables._head_fields(cls)],
                    *map(id, state.robots), *map(id, d.get("ghost", ())))
        info = self._rinfo
        recs = []
        for r in state.robots:
            hit = info.get(id(r))
            if hit is None or hit[0] is not r:
                hit = self._info(r)
            recs.append((hit[1], r.reason))
        return ((cls,) + tuple(d[f] for f in self._tables._head_fields(cls)), tuple(recs),
                tuple(_ghost_key(g) for g in d.get("ghost", ())))

    def _step(self, state: Any, action: Any) -> Any:
        """The cached ``(successor, issues)`` of ``action`` from the state of :meth:`actions`
        (keyed by the action object's identity in the fast path; its list keeps it alive)."""
        if state is not self._cache_state:
            return None
        if self.fast:
            hit = self._cache.get(id(action))
            return hit[1] if hit is not None and hit[0] is action else None
        return self._cache.get(action)

    def next_state(self, state: Any, action: Any) -> Any:
        hit = self._step(state, action)
        if hit is None:
            hit = self._apply(state, action)
            if state is self._cache_state:
                if self.fast:
                    self._cache[id(action)] = (action, hit)
                else:
                    self._cache[action] = hit
        return hit[0]

    def step_issues(self, state: Any, action: Any) -> list:
        """The engine's safety findings of the step (cached from :meth:`next_state`)."""
        hit = self._step(state, action)
        if hit is None:
            hit = self._apply(state, action)
        return hit[1]

    def properties(self) -> list[Property]:
        return robot_properties(self)

    def fairness_labels(self, state: Any, action: Any) -> Any:
        """Robots that complete an LCM cycle in the step (Section 1.2.6 fairness): a tuple, or
        (sixth pass) one frozenset per event object, which ``frozenset()`` returns as it is."""
        if isinstance(action, Round):
            return action.robots
        memo = self._fair_memo
        if memo is not None:
            hit = memo.get(id(action))
            if hit is not None and hit[0] is action:
                return hit[1]
            lab = frozenset((action.robot,) if action.kind == "move" and action.end else ())
            if len(memo) >= 20_000:
                memo.clear()
            memo[id(action)] = (action, lab)  # keeps the event alive: its id is not reused
            return lab
        if action.kind == "move" and action.end:
            return (action.robot,)
        return ()

    def fair(self, labels: frozenset) -> bool:
        """A cycle is a fair run when every robot completes a cycle along it."""
        return len(labels) == self.n

    def intern(self, state: Any) -> Any:
        """``state`` with its robot records shared with the stored states that have equal ones
        (records recur in many states; exact equality of coordinates and the plan's reason)."""
        table = self._interned
        robots = []
        if self.fast:
            info = self._rinfo
            same = True
            for r in state.robots:
                hit = info.get(id(r))
                if hit is None or hit[0] is not r:
                    hit = self._info(r)
                if hit[4] is None:
                    k = (hit[1], r.reason)
                    got = table.get(k)
                    if got is None:
                        got = table[k] = r
                    hit[4] = got
                robots.append(hit[4])
                same = same and hit[4] is r
            return state if same else fast_replace(state, robots=tuple(robots))
        for r in state.robots:
            k = (_raw_record(r), r.reason)
            hit = table.get(k)
            if hit is None:
                hit = table[k] = r
            robots.append(hit)
        return fast_replace(state, robots=tuple(robots))

    def representative(self, state: Any) -> Any:
        """Key of the class of ``state`` under renaming robots and the problem's symmetries.

        Each robot record's image under each symmetry gets a number (its first appearance in
        this model: exact equality of records, never an order on algebraic numbers); a state's
        image under ``g`` is the sorted tuple of its records' numbers, and the key is the least
        image over the group, so equivalent states get equal keys (the set of images of a
        class is the same from every member) and the key is a small tuple of ints. The images
        are memoized on the record's exact coordinates (records recur in many states).

        Sixth pass of issue 17 (``KVERIFY_LEGACY=check6`` turns it off): the key is memoized
        on the identities of the state's record and ghost objects (the engine's Look and Move
        memos and the interned records make them recur), the entry keeping those objects alive,
        so an id in a memo key is never reused while the entry lives.
        """
        memo = self._rep_memo
        if memo is not None:
            robots = state.robots
            ghost = getattr(state, "ghost", None) or ()
            ids = (state.stage, len(state.looked), *map(id, robots), *map(id, ghost))
            hit = memo.get(ids)
            if hit is not None:
                return hit[0]
            k = self._representative(state)
            memo.put(ids, (k, robots, ghost))
            return k
        return self._representative(state)

    def _representative(self, state: Any) -> Any:
        cache = self._record_cache
        if len(cache) > 500_000:
            cache.clear()  # the numbering (self._rec_ids) is kept, so keys stay consistent
        ids = self._rec_ids
        images: list[list[int]] = [[] for _ in self.group]
        ghost = getattr(state, "ghost", None) or (None,) * len(state.robots)
        fast = self.fast
        info = self._rinfo
        for r, gh in zip(state.robots, ghost):
            if fast:
                hit = info.get(id(r))
                if hit is None or hit[0] is not r:
                    hit = self._info(r)
                assert hit is not None
                got = hit[5]  # the images of this record object with the last ghost entry
                if got is not None and got[0] is gh:
                    for img, rec in zip(images, got[1]):
                        img.append(rec)
                    continue
                raw = (hit[1], _ghost_key(gh))
            else:
                raw = (_raw_record(r), _ghost_key(gh))
            recs = cache.get(raw)
            if recs is None:
                recs = tuple(ids.setdefault(rec, len(ids)) for rec in
                             ((_record(r, g), _ghost_image(gh, g)) for g in self.group))
                cache[raw] = recs
            if fast and hit is not None:
                hit[5] = (gh, recs)
            for img, rec in zip(images, recs):
                img.append(rec)
        head = (state.stage, len(state.looked))
        if self.pack_keys and len(ids) < _PACK_LIMIT:
            # fourth pass (issue 17): the key as one integer, 32 bits per record number
            # after the head's number (a 4-tuple is 72 bytes, the integer 36-44); any total
            # order gives a canonical least image, and the classes are the same
            heads = self._key_heads
            k0 = heads.get(head)
            if k0 is None:
                k0 = heads[head] = len(heads) + 1
            best = -1
            for img in images:
                img.sort()
                k = k0
                for x in img:
                    k = (k << 32) | x
                if best < 0 or k < best:
                    best = k
            return best
        return min(head + tuple(sorted(img)) for img in images)

    # -- final configurations ----------------------------------------------------------------
    def positions(self, state: Any) -> tuple[Point, ...]:
        """The robot positions (global) in ``state``."""
        if self.fast and isinstance(state, State):
            return state.positions()  # cached on the state object
        return tuple(r.pos for r in state.robots)

    def is_final(self, state: Any) -> bool:
        """Whether the configuration is final for the algorithm's goal (exact)."""
        if self.fast:  # asked several times per transition about the same two states
            last = self._final_last
            if last[0] is state:
                return last[1]
            if last[2] is state:
                return last[3]
            v = self._is_final(state)
            self._final_last = (state, v, last[0], last[1])
            return v
        return self._is_final(state)

    def _is_final(self, state: Any) -> bool:
        pos = self.positions(state)
        hit = self._final_cache.get(pos)
        if hit is None:
            hit = bool(self.is_final_positions(pos))
            if len(self._final_cache) > 200_000:
                self._final_cache.clear()
            self._final_cache[pos] = hit
        return hit

    # -- actions -----------------------------------------------------------------------------
    def _look_options(self, state: Any, i: int) -> list:
        """Look events of robot ``i``: one per distinct (destination, light) over frames and
        choices."""
        seen: set = set()
        out = []
        looks = self._looks
        for fi, frame in enumerate(self.frames):
            plan, dests = self.system.plan(state, i, frame)
            for c, choice in enumerate(plan.choices):
                key = (dests[c], choice.light)
                if key not in seen:
                    seen.add(key)
                    if self.fast:
                        ev = looks.get((i, fi, c))
                        if ev is None:
                            ev = Event("look", i, frame, c)
                            ev = looks[(i, fi, c)] = self._events.setdefault(ev, ev)
                        out.append(ev)
                    else:
                        out.append(Event("look", i, frame, c))
        return out

    def _move_options(self, state: Any, i: int, allow_open: bool) -> list:
        """Move events of robot ``i`` over the engine's finite stop family (memoized on the
        record and the index: the stop family and the non-rigid rule read only robot ``i``'s
        path, but each event names its robot, and with symmetry reduction or hash-consed records
        the same record object is robot 0 in one state and robot 1 in another)."""
        r = state.robots[i]
        if self.fast:
            key = (id(r), i, allow_open)
            hit = self._moves.get(key)
            if hit is not None and hit[0] is r:
                return hit[1]
            table = self._events  # equal events are one object (memory: the graph keeps them)
            out = [table.setdefault(e, e) for e in self._move_options_of(state, i, r, allow_open)]
            if len(self._moves) >= 20_000:
                self._moves.clear()
            self._moves[key] = (r, out)  # keeps r alive: its id is not reused meanwhile
            return out
        return self._move_options_of(state, i, r, allow_open)

    def _move_options_of(self, state: Any, i: int, r: Any, allow_open: bool) -> list:
        out = []
        for f in self.system.stop_fracs(state, i):
            if self.system.may_end(r, f):
                out.append(Event("move", i, frac=f, end=True))
            if allow_open and sign(f - 1) < 0:
                out.append(Event("move", i, frac=f, end=False))
        return out

    def _async_events(self, state: Any) -> Iterator:
        for i, r in enumerate(state.robots):
            if r.phase == "idle":
                yield from self._look_options(state, i)
            else:
                yield from self._move_options(state, i, allow_open=True)

    def _subsets(self) -> Iterator[tuple[int, ...]]:
        idx = range(self.n)
        if self.scheduler == "fsync":
            yield tuple(idx)
            return
        for size in range(1, self.n + 1):
            yield from combinations(idx, size)

    def _rounds(self, state: Any) -> Iterator[Round]:
        for subset in self._subsets():
            looks = [self._look_options(state, i) for i in subset]
            for combo in product(*looks):
                mid, events = self._apply_events(state, combo)
                if self.scheduler == "ssync":
                    mid, events = self._go(mid, events)
                moves = [self._move_options(mid[0], i, allow_open=False) for i in subset]
                for mv in product(*moves):
                    yield Round(tuple(events) + tuple(mv), tuple(subset))

    def _go(self, mid: tuple, events: list) -> tuple[tuple, list]:
        ev = Event("go")
        step = self.system.apply(mid[0], ev)
        return (step.state, mid[1] + list(step.issues)), events + [ev]

    def _apply_events(self, state: Any, events: Sequence) -> tuple[tuple, list]:
        issues: list = []
        for ev in events:
            step = self.system.apply(state, ev)
            state = step.state
            issues.extend(step.issues)
        return (state, issues), list(events)

    def _apply(self, state: Any, action: Any) -> tuple[Any, list]:
        if isinstance(action, Round):
            (t, issues), _ = self._apply_events(state, action.events)
            return self._share_points(state, t), issues
        if self._fused_moves is not None and action.kind == "move":
            hit = self._apply_move_fused(state, action)
            if hit is not None:
                return hit
        step = self.system.apply(state, action)
        t = self._share_points(state, step.state)
        if self._rep_memo is not None:
            t = self._intern_changed(state, t)
        if self.async_progress:
            t = self._update_ghost(state, action, t)
        return t, list(step.issues)

    def _apply_move_fused(self, s: Any, ev: Any) -> tuple[Any, list] | None:
        """An ASYNC Move in one copy of the state (issue 17, eighth pass): the value the
        engine's ``System._apply_move`` followed by :meth:`_intern_changed` and
        :meth:`_update_ghost` give, field by field (the moved record is the engine's
        ``System._moved``, then the interned equal one; the same multiplicity findings on the
        engine's record; ``events + 1``; the cycle bookkeeping of the end of a cycle; the
        ghost entry of the robot cleared at its end). The interned record is memoized on the
        identities of the record and the event (the entry keeps both alive, so an id is not
        reused while it lives). None (the engine path, which raises) for an idle robot."""
        i = ev.robot
        robots = s.robots
        if not 0 <= i < len(robots):
            return None
        r = robots[i]
        if r.phase == "idle":
            return None
        memo = self._fused_moves
        assert memo is not None
        key = (id(r), id(ev))
        hit = memo.get(key)
        if hit is not None and hit[0] is r and hit[1] is ev:
            nr0, nr = hit[2], hit[3]
        else:
            nr0 = self.system._moved(r, ev)
            info = self._rinfo
            h = info.get(id(nr0))
            if h is None or h[0] is not nr0:
                h = self._info(nr0)
            nr = h[4]
            if nr is None:
                k = (h[1], nr0.reason)
                table = self._interned
                nr = table.get(k)
                if nr is None:
                    nr = table[k] = nr0
                h[4] = nr
            if len(memo) >= 20_000:
                memo.clear()
            memo[key] = (r, ev, nr0, nr)
        engine_robots = robots[:i] + (nr0,) + robots[i + 1:]
        issues = multiplicity_issues(engine_robots, i, s.events, self.system._allowed)
        new = object.__new__(type(s))
        d = new.__dict__
        d.update(s.__dict__)
        d.pop("_positions", None)
        d["robots"] = engine_robots if nr is nr0 else robots[:i] + (nr,) + robots[i + 1:]
        d["events"] = s.events + 1
        if ev.end:
            cycles = s.cycles | {i}
            epochs = s.epochs
            if len(cycles) == len(robots):
                cycles, epochs = frozenset(), epochs + 1
            d["cycles"] = cycles
            d["epochs"] = epochs
            if self.async_progress:
                ghost = list(s.ghost)
                ghost[i] = None
                d["ghost"] = tuple(ghost)
        return new, issues

    def _intern_changed(self, s: Any, t: Any) -> Any:
        """``t`` with the robot records the step changed replaced by the interned equal ones
        (:meth:`intern`: exact equality of the record and its reason), so that equal states
        reached from different predecessors hold the same record objects and the identity
        memos of :meth:`key` and :meth:`representative` hit (issue 17, sixth pass)."""
        robots = None
        same_pos = True
        table = self._interned
        info = self._rinfo
        for i, (r, old) in enumerate(zip(t.robots, s.robots)):
            if r is old:
                continue
            hit = info.get(id(r))
            if hit is None or hit[0] is not r:
                hit = self._info(r)
            got = hit[4]
            if got is None:
                k = (hit[1], r.reason)
                got = table.get(k)
                if got is None:
                    got = table[k] = r
                hit[4] = got
            if got is not r:
                if robots is None:
                    robots = list(t.robots)
                robots[i] = got
                same_pos = same_pos and got.pos is r.pos
        if robots is None:
            return t
        # t is the engine's new state, not yet seen by anyone: set its records in place (a
        # copy costs a microsecond per transition); the positions' cache stays valid only if
        # every position is the same object
        d = t.__dict__
        d["robots"] = tuple(robots)
        if not same_pos:
            d.pop("_positions", None)
        return t

    def _share_points(self, s: Any, t: Any) -> Any:
        """``t`` with the points of its changed robot records replaced by the equal points met
        before (hash-consing, issue 17): equal points are then one object, so every later cache
        lookup on them (final test, plans, progress measure, keys) succeeds on identity instead
        of an exact comparison. Exact equality decides the sharing, so no value changes."""
        if not self.share_points or self._points_shared:
            return t
        table = self._points
        if len(table) > 1_000_000:
            table.clear()
        robots = None
        fast = self.fast
        if fast:  # one table with the engine's and the other run's (System.shared_point)
            share = self.system.shared_point
        else:
            share = lambda p: table.setdefault(p, p)  # noqa: E731
        for i, (r, old) in enumerate(zip(t.robots, s.robots)):
            if r is old:
                continue
            pos = share(r.pos)
            start, dest = r.start, r.dest
            # a path the step kept (a move) or took from the old position (a Look's start) is
            # already shared: skip hashing it again
            if start is not None and not (fast and (start is old.start or start is old.pos)):
                start = share(start)
            if dest is not None and not (fast and dest is old.dest):
                dest = share(dest)
            if pos is not r.pos or start is not r.start or dest is not r.dest:
                if robots is None:
                    robots = list(t.robots)
                robots[i] = fast_replace(r, pos=pos, start=start, dest=dest)
        return t if robots is None else fast_replace(t, robots=tuple(robots))

    def _update_ghost(self, s: Any, action: Any, t: Any) -> Any:
        """Record ``V_j`` at a candidate's Look; forget it when its cycle ends."""
        i = action.robot
        ghost = list(t.ghost)
        if action.kind == "look":
            r = t.robots[i]
            ghost[i] = None
            if "Subprocedure 3.1" in r.reason and r.dest is not None:  # staying candidates too
                f = target_of(self.system, s, i)
                if f is not None:
                    g = (measure(self.system, s, i, f, r.dest), f)
                    if self.fast:  # one object per distinct entry (identity caches hit)
                        key = (id(g[0]), id(f))
                        hit = self._ghost_objs.get(key)
                        if hit is None or hit[0] is not g[0] or hit[1] is not f:
                            if len(self._ghost_objs) >= 50_000:
                                self._ghost_objs.clear()
                            hit = self._ghost_objs[key] = g
                        g = hit
                    ghost[i] = g
        elif action.kind == "move" and action.end:
            ghost[i] = None
        else:
            return t
        if self._rep_memo is not None:
            # sixth pass: t is the engine's new state, not yet seen by anyone (the step cache
            # stores it after this): set the ghost in place instead of copying the state
            t.__dict__["ghost"] = tuple(ghost)
            return t
        return fast_replace(t, ghost=tuple(ghost))

    # -- symmetry ----------------------------------------------------------------------------
    def _image(self, state: Any, g: Isometry) -> tuple:
        """The class key of ``state`` seen through ``g`` (the uncached form of
        :meth:`representative`, kept as its reference)."""
        ghost = getattr(state, "ghost", None) or (None,) * len(state.robots)
        recs = Counter((_record(r, g), _ghost_image(gh, g))
                       for r, gh in zip(state.robots, ghost))
        return (state.stage, len(state.looked), frozenset(recs.items()))


def _engine_move(system: Any) -> bool:
    """The system's ASYNC Move is the engine's own (no subclass changes it)."""
    from ..engine.semantics import System

    cls = type(system)
    return all(getattr(cls, name) is getattr(System, name)
               for name in ("apply", "_apply_move", "_moved"))


def _plain_steps(cls: type) -> bool:
    """The model's step hooks are :class:`RobotSystem`'s (what the fused Move replaces)."""
    return all(getattr(cls, name) is getattr(RobotSystem, name)
               for name in ("_apply", "_share_points", "_intern_changed", "_update_ghost",
                            "_info"))


class _IdMemo:
    """A bounded memo in two generations: when the newer table is full it becomes the older
    one (the oldest entries are dropped), and a hit in the older table moves to the newer, so
    the entries in use survive (issue 17, sixth pass).

    Examples
    --------
    >>> m = _IdMemo(2)
    >>> m.put(1, "a"); m.put(2, "b"); m.put(3, "c")   # 1 and 2 are now the older generation
    >>> m.get(1), m.get(4), len(m)   # 1 moved to the newer table (and stays in the older)
    ('a', None, 4)
    """

    __slots__ = ("new", "old", "cap")

    def __init__(self, cap: int) -> None:
        self.new: dict = {}
        self.old: dict = {}
        self.cap = cap

    def get(self, k: Any) -> Any:
        hit = self.new.get(k)
        if hit is None:
            hit = self.old.get(k)
            if hit is not None:
                self.put(k, hit)
        return hit

    def put(self, k: Any, v: Any) -> None:
        if len(self.new) >= self.cap:
            self.old = self.new
            self.new = {}
        self.new[k] = v

    def __len__(self) -> int:
        return len(self.new) + len(self.old)


def _pack(code: tuple) -> Any:
    """``code`` (small integers, ``-1`` allowed) as one integer: a leading 1, then 32 bits per
    entry holding ``entry + 1`` (fourth pass of issue 17: a 5-tuple is 80 bytes, the integer
    44); the tuple itself when an entry does not fit.

    Examples
    --------
    >>> _unpack(_pack((3, 0, 70000, -1, 12)))
    (3, 0, 70000, -1, 12)
    """
    k = 1
    for x in code:
        if not -1 <= x < _PACK_LIMIT - 1:
            return code
        k = (k << 32) | (x + 1)
    return k


def _unpack(k: int) -> tuple:
    out = []
    while k > 1:
        out.append((k & 0xFFFFFFFF) - 1)
        k >>= 32
    return tuple(reversed(out))


class _Tables:
    """Interning tables of :meth:`RobotSystem.encode` / :meth:`RobotSystem.key`."""

    def __init__(self) -> None:
        self.raw_ids: dict = {}
        self.head_ids: dict = {}
        self.heads: list = []
        self.rec_ids: dict = {}
        self.recs: list = []
        self.ghost_ids: dict = {}
        self.ghosts: list = []
        self.fields: dict = {}

    def _head_fields(self, cls: type) -> tuple:
        """The fields of a state class other than the robots and the ghost."""
        hit = self.fields.get(cls)
        if hit is None:
            hit = self.fields[cls] = tuple(f.name for f in dataclasses.fields(cls)
                                           if f.name not in ("robots", "ghost"))
        return hit

    @staticmethod
    def _number(ids: dict, table: list, k: Any, value: Any) -> int:
        i = ids.get(k)
        if i is None:
            i = ids[k] = len(table)
            table.append(value)
        return i

    def encode(self, state: Any, system: Any = None) -> tuple:
        d = state.__dict__
        cls = type(state)
        hk = (cls,) + tuple(d[f] for f in self._head_fields(cls))
        out = [self._number(self.head_ids, self.heads, hk, hk)]
        if system is not None:  # the record identity cache of RobotSystem (fast path)
            info = system._rinfo
            for r in state.robots:
                hit = info.get(id(r))
                if hit is None or hit[0] is not r:
                    hit = system._info(r)
                c = hit[3]
                if c is None:
                    c = hit[3] = self._number(self.rec_ids, self.recs, (hit[1], r.reason), r)
                out.append(c)
        else:
            for r in state.robots:
                out.append(self._number(self.rec_ids, self.recs, (_raw_record(r), r.reason),
                                        r))
        for g in d.get("ghost", ()):
            out.append(-1 if g is None else self._number(self.ghost_ids, self.ghosts,
                                                          _ghost_key(g), g))
        return tuple(out)

    def decode(self, code: tuple, n: int) -> Any:
        head = self.heads[code[0]]
        cls = head[0]
        new = object.__new__(cls)
        d = new.__dict__
        d["robots"] = tuple(self.recs[i] for i in code[1:n + 1])
        for f, v in zip(self._head_fields(cls), head[1:]):
            d[f] = v
        if len(code) > n + 1 or "ghost" in cls.__dataclass_fields__:
            d["ghost"] = tuple(None if i < 0 else self.ghosts[i] for i in code[n + 1:])
        return new


def _xy(p: Point) -> Point:
    """A position as a key: the :class:`Point` itself, which hashes by ``floor(2**16 x)``,
    ``floor(2**16 y)`` (:func:`kverify.numbers.coarse_key`) and compares exactly. Hashing the
    bare coordinates would ask :meth:`Alg.__hash__` for the number's minimal polynomial, which
    for a coordinate beyond the tower of square roots (a long delta = 1 run of AlgorithmNoAxis)
    is a resultant computation that ran for more than 10 minutes in one FLINT call."""
    return p


def _ghost_key(gh: Any) -> Any:
    return None if gh is None else (gh[0], _xy(gh[1]))


def _ghost_image(gh: Any, g: Isometry) -> Any:
    """V_j is made of counts and a distance (isometry-invariant); the target moves with g."""
    return None if gh is None else (gh[0], _xy(g.apply(gh[1])))


_MPQ_T = type(Q(0))


def _fr(x: Any) -> Any:
    """A path fraction as a key: itself when rational, else a :class:`ValueKey` (a stop at
    exactly delta along a path of irrational length has an algebraic fraction; see :func:`_xy`)."""
    return x if type(x) is _MPQ_T else ValueKey(x)


def _raw_record(r: Any) -> tuple:
    if r.phase == "idle":
        return (_xy(r.pos), r.light)
    return (_xy(r.pos), r.phase, _xy(r.start), _xy(r.dest), _fr(r.frac), r.light)


def _record(r: Any, g: Isometry) -> tuple:
    if r.phase == "idle":
        return (_xy(g.apply(r.pos)), r.light)
    return (_xy(g.apply(r.pos)), r.phase, _xy(g.apply(r.start)), _xy(g.apply(r.dest)),
            _fr(r.frac), r.light)


# -- properties ------------------------------------------------------------------------------
def robot_properties(m: RobotSystem) -> list[Property]:
    """The properties of issue 7 for one robot model (see the module docstring)."""
    thm = correctness_theorem(m.algorithm_name)
    props = [
        Property.always("no multiplicity point", no_multiplicity, thm),
        Property.transition("no possible collision", _no_issue, thm),
        Property.transition("final configurations stay final", final_stays, thm),
        Property.sometimes("final configuration reached", lambda mm, s: mm.is_final(s)),
    ]
    solv = _solvability_property(m) if getattr(m, "solvability", True) else None
    if solv is not None:
        props.insert(1, solv)
    if _has_progress_measure(m) and m.scheduler in ("fsync", "ssync") \
            and m.agreement == "one-axis" and getattr(m, "progress_measure", True):
        from .progress import round_progress

        from .progress import applied

        props.append(Property.transition("progress measure V_j decreases (Lemmas 3.5.4-3.5.9)",
                                         round_progress, "lem-3.5.5", applied))
    if m.async_progress:
        from .progress import cycle_progress

        from .progress import applied

        props.append(Property.transition("progress measure V_j decreases (Lemmas 3.5.4-3.5.9)",
                                         cycle_progress, "lem-3.5.5", applied))
    from .opaque_properties import opaque_properties   # Chapter 5 (empty for other models)

    props.extend(opaque_properties(m))
    if m.liveness:
        props.append(Property.eventually("termination (every fair run reaches a final "
                                         "configuration)", lambda mm, s: mm.is_final(s),
                                         thm))
    return props


def correctness_theorem(algorithm_name: str) -> str | None:
    """The claim a safety or termination counterexample of ``algorithm_name`` is filed against:
    the correctness theorem of its registry entry (``AlgorithmSpec.theorem``: Theorem 3.5.10
    for AlgorithmOneAxis, 5.3.14 for OpaqueAlgorithm1, ...); None for an algorithm the thesis
    does not state (a plug-in), whose findings name no claim.

    Examples
    --------
    >>> correctness_theorem("opaque-1"), correctness_theorem("one-axis")
    ('thm-5.3.14', 'thm-3.5.10')
    """
    from ..algorithms.registry import ALGORITHM_SPECS

    spec = ALGORITHM_SPECS.get(algorithm_name)
    return (spec.theorem or None) if spec is not None else None


def _has_progress_measure(m: RobotSystem) -> bool:
    """AlgorithmOneAxis and its variants (or a plug-in marked ``one_axis_progress = True``)."""
    from ..algorithms import get_algorithm

    return m.algorithm_name in ("one-axis", "one-axis-no-collision-avoidance") or bool(
        getattr(get_algorithm(m.algorithm_name), "one_axis_progress", False))


def _allowed_multiplicity(m: RobotSystem, p: Point) -> bool:
    return bool(m.system._allowed) and p in m.config.fixed  # AlgokEPF: on fixed points only


def no_multiplicity(m: RobotSystem, s: Any) -> Any:
    seen: dict = {}
    for i, p in enumerate(m.positions(s)):
        if p in seen and not _allowed_multiplicity(m, p):
            return f"robots r{seen[p]} and r{i} share the point ({', '.join(p.strs())})"
        seen.setdefault(p, i)
    return True


def _no_issue(m: RobotSystem, s: Any, a: Any, t: Any) -> Any:
    issues = m.step_issues(s, a)
    if issues:
        i = issues[0]
        return (f"engine safety check: {i['kind']} of robots "
                f"{', '.join('r%d' % j for j in i['robots'])}")
    return True


def final_stays(m: RobotSystem, s: Any, a: Any, t: Any) -> Any:
    if m.is_final(s) and not m.is_final(t):
        return "a final configuration became non-final"
    return True


_SOLVABILITY_CLAIM = {"one-axis": "lem-3.5.3"}
"""The claim each model's "solvability preserved" property checks (Lemma 3.5.3); other models
check the same property against their own impossibility criterion (Lemma 4.5.2 states it only
for FCHIR) without naming a claim."""


def _current(m: RobotSystem, s: Any, pos: tuple) -> Configuration:
    """C(t): the current positions, and the current lights in a model with lights."""
    from dataclasses import replace

    c = m.config.with_robots(pos)
    if m.spec.lights and all(r.light is not None for r in s.robots):
        c = replace(c, lights=tuple(r.light for r in s.robots))
    return c


def _solvability_property(m: RobotSystem) -> Property | None:
    """C(t) never satisfies the impossibility criterion of the model
    (:meth:`kverify.models.spec.ModelSpec.thesis_verdict`: Theorems 3.3.1/3.6.1/3.7.x for
    one-axis, Lemma 3.5.3; 4.3.1 for no-axis; U1/U2 for opaque robots; U4 for fat robots)."""
    spec = m.spec
    if spec.thesis_verdict(m.config).verdict == "unsolvable":
        return None  # the lemma's hypothesis (C(0) solvable) fails
    cache: dict = {}
    # a model may pass a cheap exact sufficient test for "C(t) is not unsolvable" (e.g. no line
    # of symmetry of F maps R onto R, kverify.check.no_axis_properties.not_unsolvable_431): when
    # it holds the verdict is not computed; otherwise the full verdict decides (same results)
    prefilter = getattr(m, "solvability_prefilter", None)

    def test(mm: RobotSystem, s: Any) -> Any:
        pos = mm.positions(s)
        if len(set(pos)) < len(pos):
            return True  # a multiplicity point is reported by its own property
        key = (pos, tuple(r.light for r in s.robots)) if spec.lights else pos
        hit = cache.get(key)
        if hit is None:
            if len(cache) > 200_000:
                cache.clear()
            cur = _current(mm, s, pos)
            if prefilter is not None and prefilter(cur):
                cache[key] = True
                return True
            v = spec.thesis_verdict(cur)
            hit = True if v.verdict != "unsolvable" else (
                f"C(t) satisfies the criterion of Theorem {', '.join(v.theorems)}: {v.reason}")
            cache[key] = hit
        return hit

    return Property.always("solvability preserved", test, _SOLVABILITY_CLAIM.get(spec.key))
