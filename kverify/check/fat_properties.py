"""Model checking AlgorithmFatRobot (Chapter 6): the uniform goal and the lemmas of Section 6.5.

:class:`FatRobotSystem` is the checker's :class:`~kverify.check.robots.RobotSystem` for unit-disk
robots with one-axis agreement and a shared unit (frames: identity and x-flip, scale 1), whose
goal is the uniform final configuration of Section 6.2.1 (regular k-gons of side 2 on
``C(f, 1/sin(pi/k))``), with the properties the chapter states:

* ``no multiplicity point``;
* ``no two disks overlap along any swept path (Lemma 6.5.6)`` -- for every step, a moving disk
  against every static one (its segment within 2 of the centre), and two disks moving in the
  same round against each other (their segments within 2: at some relative speed they meet,
  non-rigid moves with any speeds, Section 1.2.5); initial disks may touch;
* ``C(t) never in U4 (Lemmas 6.5.1, 6.5.2)`` -- when ``C(0)`` is not in U4;
* ``the pivot never moves once placed (Lemma 6.5.4)`` and ``pivot placed (Lemma 6.5.4)``
  (eventually) -- unsafe instances (k odd, J3);
* ``final configurations stay final``, ``final configuration reached`` (witness),
  ``termination (Theorem 6.5.7)`` (every fair run reaches a uniform final configuration);
* the flowcharts of CircleFormation (Figures 6.6, 6.7, rebuilt as decision tables in
  :mod:`kverify.algorithms.fat.flowcharts`, reading ``fat.flowchart``): every CircleFormation
  move follows a row, every case change is a transition of the table
  (:func:`flowchart_properties`);
* ``saturated circles keep their robots`` (:func:`saturated_keep`; no claim of the thesis
  states it, docs/interpretations.md "6.4.3 Saturated circles keep their robots").

Every property gets its own verdict (the search does not stop at the first violation).

:func:`check_fat` explores an instance with and without symmetry reduction and merges the runs
as :func:`kverify.check.decide.check_instance` does; with ``symmetric_adversary`` it explores the
mirror adversary of Theorem 6.3.1 (the negative control: no final configuration is reached).

Layer 6 (check).
"""

from __future__ import annotations

import time
from typing import Any, Callable, Sequence

from ..configuration import Configuration
from ..geometry import Point
from ..numbers import Q, mpq, to_str
from ..readings import Readings
from .protocol import Property
from .robots import RobotSystem

__all__ = ["FLOWCHART_MOVES", "FLOWCHART_STEPS", "SATURATED_KEEP", "uniform_final_test",
           "fat_system", "FatRobotSystem", "fat_properties", "flowchart_properties",
           "saturated_keep", "progress_properties", "first_kind_name", "second_kind_name",
           "PROGRESS_POINTS", "PROGRESS_PROPERTIES",
           "check_fat", "FAT_PROPERTIES"]

FLOWCHART_MOVES = "CircleFormation moves follow the decision tables (Figures 6.6, 6.7)"
FLOWCHART_STEPS = "CircleFormation cases change along the flowcharts (Figures 6.6, 6.7)"
SATURATED_KEEP = "saturated circles keep their robots"

FAT_PROPERTIES: tuple[str, ...] = ("no multiplicity point",
                  "no two disks overlap along any swept path (Lemma 6.5.6)",
                  "C(t) never in U4 (Lemmas 6.5.1, 6.5.2)",
                  "the pivot never moves once placed (Lemma 6.5.4)",
                  "pivot placed (Lemma 6.5.4)",
                  "final configurations stay final",
                  "termination (Theorem 6.5.7)",
                  FLOWCHART_MOVES, FLOWCHART_STEPS, SATURATED_KEEP)
"""The property names (claims read them by name)."""


def uniform_final_test(config: Configuration) -> Callable[[Sequence[Point]], bool]:
    """Section 6.2.1 on global positions (:func:`kverify.classify.final_witness.is_fat_final`); an
    independent check of the model's goal test (``models/goal.py``, used by the checker)."""
    from ..classify.final_witness import is_fat_final

    def test(R: Sequence[Point]) -> bool:
        return is_fat_final(config.with_robots(tuple(R)))[0]
    return test


def fat_system(config: Configuration, readings: Readings, scheduler: str,
               delta: mpq | None = None) -> Any:
    """The engine system: AlgorithmFatRobot for ``readings`` under model ``fat-one-axis``
    (unit disks, one-axis agreement, the shared unit: frames never scale)."""
    from .decide import build_system

    return build_system(config, "fat-robot", scheduler, "fat-one-axis",
                        delta if delta is not None else Q(1, 10), readings)


def _facts(config: Configuration, R: Sequence[Point]) -> Any:
    from ..models.one_axis import one_axis_facts

    return one_axis_facts(config.with_robots(tuple(R)))


class FatRobotSystem(RobotSystem):
    """:class:`RobotSystem` with the uniform goal and the properties of Section 6.5."""

    def __init__(self, system: Any, config: Configuration, readings: Readings,
                 liveness: bool = True, progress: bool = False) -> None:
        super().__init__(system, config, "fat-robot", liveness=liveness,
                         progress_measure=False)
        self.readings = readings
        self.progress = progress
        """Whether the progress properties of Lemmas 6.5.3 and 6.5.5 are checked
        (:func:`progress_properties`; the claims' explorations ask for them)."""
        assert self.goal == "uniform", self.goal   # the model's goal test (models/goal.py)

    def properties(self) -> list[Property]:
        return fat_properties(self)

    def is_final(self, state: Any) -> bool:
        """Final for Section 6.2.1 *and settled*: no robot has a pending move. Under ASYNC a
        robot moving through ``C(f, rho)`` can make the positions final for an instant; the
        problem asks to "reach and remain in a final configuration" (l.2477), so such a state
        does not count (docs/interpretations.md "6.2.1 Final configurations under ASYNC")."""
        if not super().is_final(state):
            return False
        return all(r.phase == "idle" or (r.dest is not None and r.dest == r.pos)
                   for r in state.robots)


def _swept(m: RobotSystem, s: Any, a: Any, t: Any) -> Any:
    from ..geometry.strips import capsule_disk_sign, segments_within_two_sign

    P, Q_ = m.positions(s), m.positions(t)
    movers = [i for i in range(len(P)) if not (P[i] == Q_[i])]
    for x, i in enumerate(movers):
        for j in range(len(P)):
            if j == i:
                continue
            if j in movers:
                if j < i:
                    continue
                sg = segments_within_two_sign(P[i], Q_[i], P[j], Q_[j])
            else:
                sg = capsule_disk_sign(P[j], P[i], Q_[i])
            if sg < 0:
                return (f"the disk of r{i} moving ({', '.join(P[i].strs())}) -> "
                        f"({', '.join(Q_[i].strs())}) may overlap the disk of r{j}")
    return True


def _u4_property(m: FatRobotSystem) -> Property | None:
    from ..models.fat import in_u4

    if in_u4(_facts(m.config, m.config.robots)) is not None:
        return None  # the lemmas' hypothesis C(0) not in U4 fails
    cache: dict = {}

    def test(mm: Any, s: Any) -> Any:
        pos = mm.positions(s)
        if len(set(pos)) < len(pos):
            return True
        hit = cache.get(pos)
        if hit is None:
            hit = True if in_u4(_facts(mm.config, pos)) is None else "C(t) is in U4"
            cache[pos] = hit
        return hit

    return Property.always("C(t) never in U4 (Lemmas 6.5.1, 6.5.2)", test, "lem-6.5.2")


def _pivot_positions_global(config: Configuration,
                            readings: Readings | None) -> tuple[Point, Point] | None:
    """The pivot positions in global coordinates under the run's ``readings`` (the same view
    the robots build, so ``fat.pivot-intersection`` picks the same intersection)."""
    from ..algorithms.fat.pivot_selection import pivot_positions
    from ..algorithms.fat.view import FatView

    v = FatView.of(config.robots, 0, config.fixed, config.k, readings)
    return pivot_positions(v)


def _unsafe(config: Configuration, readings: Readings) -> bool:
    from ..algorithms.fat.algorithm_fat_robot import is_unsafe
    from ..algorithms.fat.view import FatView

    return is_unsafe(FatView.of(config.robots, 0, config.fixed, config.k, readings))


class _Dispatch:
    """Algorithm 6.1's CircleFormation calls per configuration (cached on the exact positions):
    ``(view, calls)``, ``calls`` ``None`` when the configuration is final, in PivotSelection or
    undefined."""

    def __init__(self, m: Any) -> None:
        self.config, self.readings = m.config, m.readings
        self.cache: dict = {}

    def __call__(self, pos: tuple) -> Any:
        hit = self.cache.get(pos)
        if hit is None:
            from ..algorithms.fat.algorithm_fat_robot import formation_calls, is_uniform_final
            from ..algorithms.fat.circle_formation import Undefined
            from ..algorithms.fat.view import FatView

            v = FatView.of(pos, 0, self.config.fixed, self.config.k, self.readings)
            calls = None
            if len(set(pos)) == len(pos) and not is_uniform_final(v):
                try:
                    v, calls, _ = formation_calls(v)
                except Undefined:
                    calls = None
            hit = (v, calls)
            if len(self.cache) > 100_000:
                self.cache.clear()
            self.cache[pos] = hit
        return hit


def _looks(action: Any) -> list:
    from .rounds import Round

    events = action.events if isinstance(action, Round) else (action,)
    return [e for e in events if e.kind == "look"]


def flowchart_properties(m: Any, tables: dict | None = None) -> list[Property]:
    """The CircleFormation flowcharts (Figures 6.6, 6.7, rebuilt as decision tables in
    :mod:`kverify.algorithms.fat.flowcharts`) as two ``TRANSITION`` properties:

    * ``FLOWCHART_MOVES``: every move a robot decides in a CircleFormation case follows a row of
      the table: the case it names is the case of C(t) (the conditions evaluated exactly on the
      configuration it looked at), the action is the row's, and the destination is the row's
      (a top empty vertex, a point of HL_j, a robot of A_i only in case (c));
    * ``FLOWCHART_STEPS``: for every CircleFormation call of C(s) whose target f_i is still a
      target in C(t), the case of f_i in C(t) is a successor of its case in C(s) in the table;
      a target that stops being one is saturated in C(t).

    ``tables`` replaces the tables (``{"6.6": rows, "6.7": rows}``: the planted violations of
    :mod:`kverify.proofs.vacuity`).
    """
    from ..algorithms.fat.flowcharts import (SATURATED, TABLES, Row, case_of, row_for,
                                             successors)
    from ..algorithms.fat.view import FatView

    tabs = tables or TABLES
    dispatch = _Dispatch(m)

    def moves(mm: Any, s: Any, a: Any, t: Any) -> Any:
        pos = mm.positions(s)
        for ev in _looks(a):
            plan, dests = mm.system.plan(s, ev.robot, ev.frame)
            reason = plan.choices[ev.choice].reason
            if "CircleFormation" not in reason:
                continue
            v, calls = dispatch(pos)
            if not calls:
                return (f"r{ev.robot} made a CircleFormation move ({reason[:80]}) where "
                        "Algorithm 6.1 makes no CircleFormation call")
            why = []
            for i, pool, axis in calls:
                got = row_for(v, i, pool, axis, ev.robot, dests[ev.choice], reason,
                              tabs["6.7" if axis else "6.6"])
                if isinstance(got, Row):
                    break
                why.append(got)
            else:
                return f"r{ev.robot}: {'; '.join(why)} (reason: {reason[:120]})"
        return True

    def steps(mm: Any, s: Any, a: Any, t: Any) -> Any:
        ps, pt_ = mm.positions(s), mm.positions(t)
        if ps == pt_:
            return True
        vs, cs = dispatch(ps)
        if not cs:
            return True
        vt, ct = dispatch(pt_)
        later = {i: (pool, axis) for i, pool, axis in (ct or ())}
        if ct is None:
            vt = FatView(pt_, 0, vs.F, vs.k, vs.readings, vs.xdir, vs.pivot)
        for i, pool, axis in cs:
            before = case_of(vs, i, pool, axis)
            p2, a2 = later.get(i, (pool, axis))
            after = case_of(vt, i, p2, a2)
            if i not in later and after != SATURATED and ct is not None:
                return (f"target f{i} abandoned in case {after} (from {before}): not saturated")
            table = tabs["6.7" if axis else "6.6"]
            if after not in successors(before, table, vs.reading("fat.flowchart")):
                return f"target f{i}: case {before} -> {after} is no transition of Figure " \
                       f"{'6.7' if axis else '6.6'}"
        return True

    return [Property.transition(FLOWCHART_MOVES, moves, "lem-6.5.5"),
            Property.transition(FLOWCHART_STEPS, steps, "lem-6.5.5")]


def saturated_keep(m: Any, s: Any, a: Any, t: Any) -> Any:
    """A circle ``C(f, rho)`` with k robots in C(s) keeps every one of them in C(t).

    A robot counts for a circle when its centre is on it and it is idle or looked from the
    circle (its path starts there): under ASYNC a robot whose move, decided elsewhere, only
    passes through ``C(f, rho)`` does not make the circle saturated (as a final configuration
    counts only when settled, :meth:`FatRobotSystem.is_final`)."""
    from ..algorithms.fat.view import FatView

    ps, pt_ = m.positions(s), m.positions(t)
    if ps == pt_:
        return True
    vs = FatView.of(ps, 0, m.config.fixed, m.config.k)
    for j in range(len(vs.F)):
        f = vs.F[j]
        on = [r for r in vs.on_circle_of(j)
              if s.robots[r].phase == "idle" or vs.on_circle(s.robots[r].start, f)]
        if len(on) >= vs.k:
            for r in on:
                if not vs.on_circle(pt_[r], f):
                    return f"r{r} left the saturated circle C(f{j}, rho)"
    return True


# -- progress of first and second kind (Section 6.5.2, Lemmas 6.5.3 and 6.5.5) ----------------
PROGRESS_POINTS = ("recomputed", "fixed")
"""The values of reading ``fat.progress-points`` (docs/interpretations.md "6.5.2 Progress of
first and second kind as properties"): each has a property of its own per lemma, decided on
the same exploration (the reading changes what is judged, not what runs)."""


def first_kind_name(reading: str) -> str:
    """The checker's name of Lemma 6.5.3 under ``fat.progress-points=reading``.

    >>> first_kind_name("fixed")
    'progress of first kind during DownwardMovement (Lemma 6.5.3; fat.progress-points=fixed)'
    """
    return f"progress of first kind during DownwardMovement (Lemma 6.5.3; " \
           f"fat.progress-points={reading})"


def second_kind_name(reading: str) -> str:
    """The checker's name of Lemma 6.5.5 under ``fat.progress-points=reading``."""
    return f"progress of first or second kind during CircleFormation (Lemma 6.5.5; " \
           f"fat.progress-points={reading})"


PROPOSAL_655 = ("progress of first or second kind during CircleFormation with E_j the length "
                "of the path via a_j (kverify's proposal for Lemma 6.5.5, not the thesis; "
                "fat.progress-points=fixed)")
"""Lemma 6.5.5 with kverify's corrected E_j (proofs/corrections.toml): while R(R_j beta_k) is
non-empty, E_j = d(R_j, a_j) + d(a_j, beta_k), so that reaching a_j is progress."""

PROGRESS_PROPERTIES = tuple(f(r) for f in (first_kind_name, second_kind_name)
                            for r in PROGRESS_POINTS) + (PROPOSAL_655,)
"""The progress properties (left out of Theorem 6.5.7's merged outcome)."""
FAT_PROPERTIES += PROGRESS_PROPERTIES


class _Procedures:
    """What Algorithm 6.1 runs on a configuration (cached on the exact positions):
    ``(view, circle_formation, downward, towards)`` -- the view with its agreement and pivot,
    whether a CircleFormation is called, the subjects ``j`` of the DownwardMovement(R_j) calls,
    and ``(robot, target, vertex)`` of the CircleFormation moves towards a vertex (or towards
    ``a_j`` on the way to it); ``None`` when the configuration is final, has a multiplicity
    point, or its step is undefined (a finding of its own, never judged here)."""

    def __init__(self, m: Any) -> None:
        self.config, self.readings = m.config, m.readings
        self.cache: dict = {}

    def __call__(self, pos: tuple) -> Any:
        if pos not in self.cache:
            if len(self.cache) > 100_000:
                self.cache.clear()
            self.cache[pos] = self._compute(pos)
        return self.cache[pos]

    def _compute(self, pos: tuple) -> Any:
        from ..algorithms.fat.algorithm_fat_robot import decide, is_uniform_final
        from ..algorithms.fat.circle_formation import Undefined, polygon
        from ..algorithms.fat.view import FatView

        v = FatView.of(pos, 0, self.config.fixed, self.config.k, self.readings)
        if len(set(pos)) < len(pos) or is_uniform_final(v):
            return None
        try:
            v, moves, _ = decide(v)
        except Undefined:
            return None
        towards = []
        for j, beta in sorted(v.noted("towards"), key=lambda x: (x[0], x[1].strs())):
            ts = sorted({t for t, mv in moves if t is not None and mv.robot == j
                         and beta in polygon(v, t)})
            towards += [(j, t, beta) for t in ts]
        cf = any(t is not None for t, _ in moves)
        return v, cf, tuple(sorted(v.noted("downward"))), tuple(towards)


def _lex_less(a: tuple, b: tuple) -> bool:
    """``a < b`` lexicographically, exactly; a ``None`` component (undefined) decides nothing
    and ends the comparison as not smaller."""
    from ..numbers import sign

    for x, y in zip(a, b):
        if x is None or y is None:
            return False
        c = sign(x - y)
        if c:
            return c < 0
    return False


def _first_kind(vs: Any, vt: Any, j: int, fixed: bool) -> bool:
    """``Z_7(t') < Z_7(t)`` or ``Z_8(t') < Z_8(t)`` for DownwardMovement(R_j) (l.2730)."""
    from ..algorithms.fat.downward_movement import z7, z8

    at = vs if fixed else None
    return (_lex_less(z7(vt, j, at=at), z7(vs, j))
            or _lex_less(z8(vt, j, at=at), z8(vs, j)))


def _E(v: Any, j: int, beta: Point, a_j: tuple | None) -> Any:
    """``E_j`` (l.2766), squared: to ``beta`` when ``R(R_j beta)`` is empty, else to the nearest
    ``a_j`` (``a_j`` given: fixed at t; else recomputed on ``v``); None when there is none."""
    from ..algorithms.fat.circle_formation import a_point
    from ..algorithms.fat.free_path import strip_empty
    from ..geometry import norm2
    from ..numbers import sign

    r = v.R[j]
    if strip_empty(v.R, r, beta, v.readings, (j,)):
        return norm2(r - beta)
    pts = a_point(v, j, beta) if a_j is None else a_j
    best = None
    for p in pts:
        d = norm2(r - p)
        if best is None or sign(d - best) < 0:
            best = d
    return best


def _E_path(v: Any, j: int, beta: Point, a_j: tuple) -> Any:
    """kverify's proposed ``E_j`` (:data:`PROPOSAL_655`): ``d(R_j, beta)`` when
    ``R(R_j beta)`` is empty, else ``min over a_j of d(R_j, a_j) + d(a_j, beta)`` (exact
    distances); None without ``a_j``."""
    from ..algorithms.fat.free_path import strip_empty
    from ..geometry import norm
    from ..numbers import sign

    r = v.R[j]
    if strip_empty(v.R, r, beta, v.readings, (j,)):
        return norm(r - beta)
    best = None
    for p in a_j:
        d = norm(r - p) + norm(p - beta)
        if best is None or sign(d - best) < 0:
            best = d
    return best


def _V(v: Any, j: int, i: int, beta: Point, a_j: tuple | None, path: bool = False) -> tuple:
    """``V_j = (n_k, D_i, E_j)`` (l.2770, read as in its second writing); ``path``: the
    proposed ``E_j`` (:func:`_E_path`); ``a_j`` None: computed on ``v``."""
    from ..algorithms.fat.circle_formation import a_point

    if path:
        e = _E_path(v, j, beta, a_j if a_j is not None else a_point(v, j, beta))
    else:
        e = _E(v, j, beta, a_j)
    return (len(v.unsaturated), v.k - len(v.on_circle_of(i)), e)


def _second_kind(vs: Any, vt: Any, j: int, i: int, beta: Point, fixed: bool,
                 path: bool = False) -> bool:
    """``V_j(t') < V_j(t)`` for the robot ``R_j`` selected towards ``beta`` of ``P_i``."""
    from ..algorithms.fat.circle_formation import a_point
    from ..algorithms.fat.free_path import strip_empty

    # a_j(t) exists only while R(R_j(t) beta_k) is non-empty; a strip that becomes non-empty
    # by t' gets the a_j of t' under both readings
    a_s = None if strip_empty(vs.R, vs.R[j], beta, vs.readings, (j,)) else a_point(vs, j, beta)
    a_t = a_s if fixed and a_s is not None else (a_point(vt, j, beta) if path else None)
    return _lex_less(_V(vt, j, i, beta, a_t, path), _V(vs, j, i, beta, a_s, path))


def _full_round(a: Any, n: int) -> bool:
    from .rounds import Round

    return isinstance(a, Round) and set(a.robots) == set(range(n))


def progress_properties(m: Any) -> list[Property]:
    """Lemmas 6.5.3 and 6.5.5 as round properties, one per value of ``fat.progress-points``.

    Judged on FSYNC/SSYNC rounds that activate *every* robot: ``t`` the round's start (a
    configuration of the synchronous model), ``t'`` its end, the first time at which each
    robot has completed an LCM cycle begun at ``t`` (under FSYNC every round; the SSYNC
    intervals of several rounds are not judged; under ASYNC nothing is: not-applicable).

    * Lemma 6.5.3: for every subject ``R_j`` of a DownwardMovement(R_j) call of Algorithm 6.1
      on C(t) (CircleFormation or PivotSelection), ``Z_7(t') < Z_7(t)`` or ``Z_8(t') < Z_8(t)``.
    * Lemma 6.5.5: when Algorithm 6.1 calls CircleFormation on C(t): progress of first kind for
      some DownwardMovement subject, or ``V_j(t') < V_j(t)`` for some robot selected towards a
      vertex of its target's P_i ("either ... or").

    Configurations that are final, have a multiplicity point, or whose step is undefined are
    not judged; neither is a round ending in a multiplicity point (another property's
    violation). Agreement and pivot at ``t'`` are those of ``t`` (Lemma 6.5.4: the pivot stays).
    """
    from ..algorithms.fat.view import FatView

    procs = _Procedures(m)
    counts: dict = m.__dict__.setdefault("fat_progress_applied", {})

    def judged(mm: Any, s: Any, a: Any, t: Any) -> Any:
        n = len(s.robots)
        if not _full_round(a, n):
            return None
        info = procs(mm.positions(s))
        pt_ = mm.positions(t)
        if info is None or len(set(pt_)) < n:
            return None
        vs = info[0]
        vt = FatView(pt_, 0, vs.F, vs.k, vs.readings, vs.xdir, vs.pivot)
        return info, vs, vt

    def first(reading: str) -> Callable[..., Any]:
        name, fixed = first_kind_name(reading), reading == "fixed"

        def test(mm: Any, s: Any, a: Any, t: Any) -> Any:
            got = judged(mm, s, a, t)
            if got is None or not got[0][2]:
                return True
            (v, cf, down, towards), vs, vt = got
            counts[name] = counts.get(name, 0) + 1
            bad = [j for j in down if not _first_kind(vs, vt, j, fixed)]
            if bad:
                return (f"DownwardMovement(R_j) for j in {bad}: neither Z_7 nor Z_8 decreased "
                        f"over a round of every robot (Lemma 6.5.3, {reading} points)")
            return True
        return test

    def second(reading: str, path: bool = False) -> Callable[..., Any]:
        name, fixed = (PROPOSAL_655 if path else second_kind_name(reading)), reading == "fixed"

        def test(mm: Any, s: Any, a: Any, t: Any) -> Any:
            got = judged(mm, s, a, t)
            if got is None or not got[0][1]:
                return True
            (v, cf, down, towards), vs, vt = got
            counts[name] = counts.get(name, 0) + 1
            if any(_first_kind(vs, vt, j, fixed) for j in down):
                return True
            if any(_second_kind(vs, vt, j, i, beta, fixed, path) for j, i, beta in towards):
                return True
            return (f"CircleFormation: no progress of first kind (DownwardMovement subjects "
                    f"{list(down)}) nor of second kind (robots towards a vertex "
                    f"{[j for j, _, _ in towards]}) over a round of every robot (Lemma 6.5.5, "
                    f"{reading} points)")
        return test

    def applied(name: str) -> Callable[[Any], bool]:
        return lambda mm: mm.__dict__.get("fat_progress_applied", {}).get(name, 0) > 0

    out = []
    for rd in PROGRESS_POINTS:
        out.append(Property.transition(first_kind_name(rd), first(rd), "lem-6.5.3",
                                       applied(first_kind_name(rd))))
        out.append(Property.transition(second_kind_name(rd), second(rd), "lem-6.5.5",
                                       applied(second_kind_name(rd))))
    out.append(Property.transition(PROPOSAL_655, second("fixed", True), None,
                                   applied(PROPOSAL_655)))
    return out


def fat_properties(m: FatRobotSystem) -> list[Property]:
    """The properties of Section 6.5 for one instance (see the module docstring)."""
    from .robots import final_stays, no_multiplicity

    props = [Property.always("no multiplicity point", no_multiplicity, "lem-6.5.6"),
             Property.transition("no two disks overlap along any swept path (Lemma 6.5.6)",
                                 _swept, "lem-6.5.6")]
    u4 = _u4_property(m)
    if u4 is not None:
        props.append(u4)
    pos = _pivot_positions_global(m.config, m.readings)
    if pos is not None and _unsafe(m.config, m.readings):
        def on_pivot(mm: Any, s: Any) -> int | None:
            for i, p in enumerate(mm.positions(s)):
                if p == pos[0] or p == pos[1]:
                    return i
            return None

        def stays(mm: Any, s: Any, a: Any, t: Any) -> Any:
            i = on_pivot(mm, s)
            if i is None:
                return True
            if not (mm.positions(t)[i] == mm.positions(s)[i]):
                return f"the pivot robot r{i} left its pivot position"
            return True

        props.append(Property.transition("the pivot never moves once placed (Lemma 6.5.4)",
                                         stays, "lem-6.5.4"))
        if m.liveness:
            props.append(Property.eventually("pivot placed (Lemma 6.5.4)",
                                             lambda mm, s: on_pivot(mm, s) is not None,
                                             "lem-6.5.4"))
    props += flowchart_properties(m)
    props.append(Property.transition(SATURATED_KEEP, saturated_keep))   # no claim states it
    if getattr(m, "progress", False):
        props += progress_properties(m)
    props += [Property.transition("final configurations stay final", final_stays, "thm-6.5.7"),
              Property.sometimes("final configuration reached", lambda mm, s: mm.is_final(s))]
    if m.liveness:
        props.append(Property.eventually("termination (Theorem 6.5.7)",
                                         lambda mm, s: mm.is_final(s), "thm-6.5.7"))
    return props


class _FatMirror:
    """The mirror adversary of Theorem 6.3.1 with the uniform goal."""

    @staticmethod
    def make(system: Any, config: Configuration) -> Any:
        from .mirror import MirrorAdversary

        m = MirrorAdversary(system, config, "fat-robot")
        assert m.goal == "uniform", m.goal
        return m


def check_fat(config: Configuration, scheduler: str = "fsync", readings: Readings | None = None,
              *, delta: mpq | None = None, max_states: int | None = None,
              timeout: float | None = None, depth: int | None = None, symmetry: bool = True,
              compare: bool = True, liveness: bool = True,
              symmetric_adversary: bool = False, clock: str = "wall",
              progress: bool = False) -> Any:
    """Check AlgorithmFatRobot on ``config`` (an :class:`~kverify.check.decide.InstanceResult`).

    Parameters are those of :func:`kverify.check.decide.check_instance`; ``readings`` selects the
    readings of Chapter 6 (``docs/interpretations.md``); ``clock='cpu'``: ``timeout`` counts the
    process's CPU seconds (both runs share it); ``progress``: also the progress properties of
    Lemmas 6.5.3 and 6.5.5 (:func:`progress_properties`; off by default, so that ``kverify
    check`` and the grid families report what they did before: the literal reading of the
    measures fails wherever DownwardMovement runs).
    """
    from .explore import Options, check, clock_of
    from .decide import STOP_FAMILY, merge_runs

    readings = readings or Readings()
    now = clock_of(clock)
    t0, wall0 = now(), time.monotonic()
    sched = "ssync" if symmetric_adversary else scheduler
    system = fat_system(config, readings, sched, delta)

    def make(live: bool) -> Any:
        if symmetric_adversary:
            return _FatMirror.make(system, config)
        return FatRobotSystem(system, config, readings, liveness=live, progress=progress)

    runs: dict = {}
    deadline = None if timeout is None else t0 + timeout
    for name, sym in (("reduced", True), ("full", False)):
        if (sym and not symmetry) or (not sym and symmetry and not compare):
            continue
        left = None if deadline is None else deadline - now()
        if left is not None and left <= 0:
            break
        # every property gets its own verdict (a flowchart rebuilt from the text may miss a
        # transition without stopping the other checks): one counterexample per property
        opts = Options(symmetry=sym, max_depth=depth, max_states=max_states, timeout=left,
                       clock=clock, stop_on_first=False)
        runs[name] = check(make(liveness), opts)
    result = merge_runs(runs, depth, max_states, timeout, "bfs", clock=clock)
    result.model = make(liveness)
    result.instance = {"name": config.name, "n": config.n, "m": config.m, "k": config.k,
                       "algorithm": "fat-robot", "scheduler": sched,
                       "model": "fat-one-axis", "delta": to_str(system.delta),
                       "readings": readings.to_dict(),
                       "adversary": "mirror-symmetric" if symmetric_adversary else "all"}
    result.bound.update({"scheduler": sched, "frames": "family (identity, x-flip; scale 1)",
                         "stops": STOP_FAMILY, "delta": to_str(system.delta)})
    result.seconds = time.monotonic() - wall0
    return result
