"""Running an algorithm: the simulation loop, its result, and the trace it records.

:func:`simulate` drives a :class:`~kverify.engine.semantics.System` with an adversary until the
configuration is final and stable, a multiplicity point appears, the run is stuck (every robot
has looked at the current, non-final positions and decided to stay: a fixpoint of the
algorithm), or ``max_events``.

"Final" is THE goal test of the model (:meth:`kverify.models.spec.ModelSpec.goal_test`) for the
goal the algorithm declares (:class:`kverify.algorithms.registry.AlgorithmSpec`: Section 3.2.1
for ``one-axis``, 3.6.2 for ``surplus``, 3.7.2 for ``slack``, 3.8 for ``kepf``, 6.2.1 for the
uniform circles of fat robots; a plug-in without a declared goal gets the regime's goal), with
the model's radius and, for opaque robots, mutual visibility. "Stable": after the first final
configuration every robot completes one more LCM cycle and the configuration stays final at
every event.

A Look whose plan changes the robot's light is an action (the configuration others see has
changed), never "standing": a run is ``stuck`` only when every robot has looked at the current
configuration, with the current lights, and decided to change nothing.

The outcome (:meth:`RunResult.outcome`): ``success`` (final and stable, no safety issue; exit
0), ``failure`` (stuck, left the final configuration, multiplicity point or any safety issue;
exit 1), ``incomplete`` (the event budget ran out first; exit 3).

Examples
--------
>>> from kverify.configuration import Configuration
>>> from kverify.geometry import pt
>>> c = Configuration(robots=(pt(0, 0), pt(9, 9)), fixed=(pt(3, 0), pt(-3, 0)), k=1)
>>> r = simulate(c, "one-axis", scheduler="fsync", seed=1)
>>> r.final, r.stable, r.collisions, r.stopped, r.outcome(), r.trace["model"]
(True, True, [], 'stable', 'success', 'one-axis')
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any, Callable

from ..algorithms.registry import Resolved, resolve_algorithm
from ..configuration import Configuration
from ..errors import EXIT_FAILURE, EXIT_INCOMPLETE, EXIT_OK, InputError
from ..fileformat import to_dict
from ..geometry import Point, norm2
from ..numbers import Q, Real, mpq, sign, sqrt, to_float, to_str
from ..readings import Readings
from .adversary import RandomAdversary
from .exact import dag_size, degree, encode, expr_size
from .schedulers import DEFAULT_MODEL, SCHEDULERS, ModelSpec, model_spec
from .semantics import Event, Step, System
from .state import State

__all__ = ["RunResult", "simulate", "run_system", "goal_key", "event_to_dict", "degree_report",
           "TRACE_FORMAT", "TRACE_VERSION", "OUTCOME_EXIT"]

OUTCOME_EXIT = {"success": EXIT_OK, "failure": EXIT_FAILURE, "incomplete": EXIT_INCOMPLETE}
"""Exit status of ``kverify simulate`` per :meth:`RunResult.outcome`."""

TRACE_FORMAT = "kverify-trace"
TRACE_VERSION = 1


@dataclass
class RunResult:
    """What happened in a run (all counts exact; distances are floats for reporting only)."""

    final: bool
    stable: bool
    events: int
    rounds: int
    epochs: int
    collisions: list[dict[str, Any]]
    stopped: str
    distances: list[float]
    trace: dict[str, Any]
    final_at: int | None = None
    seconds: float = 0.0
    epochs_at_final: int | None = None
    event_costs: list[float] = field(default_factory=list)
    sizes: list[int] = field(default_factory=list)
    degrees: list[int] = field(default_factory=list)
    largest: dict[str, Any] = field(default_factory=dict)

    def outcome(self) -> str:
        """``success`` (final and stable, no issue), ``failure`` (stuck, left the final
        configuration, multiplicity, or any safety issue) or ``incomplete`` (budget)."""
        if self.collisions or self.stopped in ("stuck", "final-left", "multiplicity"):
            return "failure"
        return "success" if self.stable else "incomplete"

    def summary(self) -> dict[str, Any]:
        """The ``--json`` report of ``kverify simulate``."""
        t = self.trace
        return {"outcome": self.outcome(), "exit_code": OUTCOME_EXIT[self.outcome()],
                "algorithm": t.get("algorithm"), "model": t.get("model"),
                "goal": t.get("goal"), "forced": bool(t.get("forced", False)),
                "readings": t.get("readings", {}),
                "final": self.final, "stable": self.stable, "events": self.events,
                "rounds": self.rounds, "epochs": self.epochs, "collisions": self.collisions,
                "stopped": self.stopped, "final_at": self.final_at,
                "epochs_at_final": self.epochs_at_final,
                "distances": [round(d, 6) for d in self.distances],
                "seconds": round(self.seconds, 3),
                "max_dag_size": max(self.sizes) if self.sizes else 1,
                "largest_coordinate": dict(self.largest)}


def goal_key(system: System, config: Configuration, declared: str | None) -> str:
    """The goal of a run: the algorithm's declared goal, or the model's default for a plug-in
    that declares none (:meth:`kverify.models.spec.ModelSpec.goal_for`)."""
    return system.model.goal_for(declared, config.n, config.k, config.m)


class _FinalCache:
    """The goal test memoised on the identity of the position tuple's points."""

    def __init__(self, test: Callable[[tuple[Point, ...]], bool]) -> None:
        self.test = test
        self.last: tuple | None = None
        self.value = False

    def __call__(self, positions: tuple[Point, ...]) -> bool:
        ids = tuple(id(p) for p in positions)
        if ids != self.last:
            self.last, self.value = ids, bool(self.test(positions))
            self._keep = positions
        return self.value


def event_to_dict(ev: Event, step: Step, before: State, lights: bool = False
                  ) -> dict[str, Any]:
    """The trace record of one event (exact strings; with ``lights`` a look also records the
    colour the robot shows from then on)."""
    if ev.kind == "go":
        return {"kind": "go"}
    r = step.state.robots[ev.robot]
    if ev.kind == "look":
        d = {"kind": "look", "robot": ev.robot, "frame": ev.frame.to_dict(),  # type: ignore
             "choice": ev.choice, "choices": len(step.global_dests),
             "start": _xy(r.pos), "dest": _xy(step.global_dests[ev.choice]),
             "reason": step.plan.reason if step.plan else ""}
        if lights and r.light is not None:   # the colour the robot shows from now on
            d["light"] = r.light
            if r.light != before.robots[ev.robot].light:
                d["light_changed"] = True
    else:
        d = {"kind": "move", "robot": ev.robot, "frac": encode(ev.frac), "end": ev.end,  # type: ignore
             "pos": _xy(r.pos)}
    if step.issues:
        d["issues"] = list(step.issues)
    return d


def _xy(p: Point) -> list:
    """Exact coordinates for a trace (strings, or DAG objects for degree > 2: see ``encode``)."""
    return [encode(p.x), encode(p.y)]


def _max_size(state: State) -> int:
    return max(max(dag_size(r.pos.x), dag_size(r.pos.y)) for r in state.robots)


def _largest(state: State) -> Real:
    """The coordinate of a current position with the largest expression (ties: first)."""
    best, size = Q(0), 0
    for r in state.robots:
        for v in (r.pos.x, r.pos.y):
            n = expr_size(v)
            if n > size:
                best, size = v, n
    return best


def _largest_report(state: State) -> dict[str, Any]:
    """Degree (:func:`degree_report`: bounded work), live DAG nodes and whole expression nodes
    of the largest coordinate."""
    v = _largest(state)
    return {**degree_report(v), "dag_size": dag_size(v), "expression_size": expr_size(v)}


def degree_report(x: Real) -> dict[str, Any]:
    """The algebraic degree of ``x`` for a report, with a bounded amount of work.

    ``{"degree": d}`` when ``d`` is known or cheap to know exactly: a rational, a ``q2`` node, a
    cached minimal polynomial, or an element of the exact tower of square roots
    (:mod:`kverify.numbers.tower`) over at most ``MAX_MINPOLY_GENS`` = 6 generators (its
    annihilator of degree <= 64 by linear algebra, then the factor that vanishes at ``x``).
    Otherwise ``{"degree": None, "degree_log2_at_most": b, "degree_reason": ...}``: the degree
    is not computed and is at most ``2^b``, where ``b`` is the tower's generator count, or else
    one walk over the distinct nodes of the expression: ``x`` lies in the field generated by the
    values of its square-root nodes (degree <= 2 each over the ones below) and of the nodes whose
    minimal polynomial is already known (their degree each), so ``[Q(x):Q]`` is at most the
    product. The general minimal polynomial (FLINT's composed resultants, degree ``2^7`` and
    more) is never started: it took more than 10 minutes for one coordinate (issue 14,
    o2-phase4-k2). Display information only: nothing is decided by it, and no float is used.

    Examples
    --------
    >>> from kverify.numbers import Q, sqrt
    >>> degree_report(Q(3, 4)), degree_report(sqrt(Q(2)) + sqrt(Q(3)))
    ({'degree': 1}, {'degree': 4})
    >>> x = Q(0)
    >>> for p in (2, 3, 5, 7, 11, 13, 17, 19):
    ...     x = sqrt(x + p)
    >>> r = degree_report(x)
    >>> r["degree"], r["degree_log2_at_most"]
    (None, 8)
    """
    from math import ceil, log2

    from ..numbers import Alg, arb_of
    from ..numbers.flint_adapter import irreducible_factors, vanishing_factor
    from ..numbers.legacy import legacy
    from ..numbers.tower import MAX_MINPOLY_GENS, element_of, support_size, tower_annihilator

    if not isinstance(x, Alg):
        return {"degree": 1}
    if x._mp is not None:
        return {"degree": len(x._mp) - 1}
    if x.op == "q2":
        return {"degree": 2}
    e = None if legacy("tower") or legacy("engine") else element_of(x)
    if e is not None and support_size(e) <= MAX_MINPOLY_GENS:
        multiple = tower_annihilator(x)        # degree <= 2^6, by linear algebra
        if multiple is not None:               # its factor that vanishes at x (balls, then
            f = vanishing_factor(irreducible_factors(multiple), lambda prec: arb_of(x, prec),
                                 lambda f: sign(_horner(f, x)) == 0)   # a tower sign)
            return {"degree": len(f) - 1}
    if e is not None:
        return {"degree": None, "degree_log2_at_most": support_size(e),
                "degree_reason": f"not computed: an element of the exact tower over "
                                 f"{support_size(e)} square-root generators (more than "
                                 f"{MAX_MINPOLY_GENS})"}
    bits, radicands, seen, stack = 0, set(), set(), [x]
    while stack:                               # each distinct node once
        node = stack.pop()
        if id(node) in seen:
            continue
        seen.add(id(node))
        if node._mp is not None:
            bits += ceil(log2(len(node._mp) - 1))
            continue
        if node.op == "q2":
            radicands.add(("q2", node.d))
            continue
        if node.op == "sqrt":
            if isinstance(node.a, Alg):
                bits += 1
            else:
                radicands.add(("q", node.a))
        stack.extend(c for c in (node.a, node.b) if isinstance(c, Alg) and id(c) not in seen)
    bits += len(radicands)
    return {"degree": None, "degree_log2_at_most": bits,
            "degree_reason": "not computed: not representable in the exact tower of square "
                             f"roots; at most 2^{bits} (square-root nodes of its expression)"}


def _horner(f: Any, x: Real) -> Real:
    """``f(x)`` exactly (coefficients lowest degree first)."""
    out: Real = Q(0)
    for c in reversed(f):
        out = out * x + Q(c)
    return out


def run_system(system: System, config: Configuration, adversary, max_events: int,
               goal: str, meta: dict[str, Any], measure: bool = False,
               on_event: Callable[[int], None] | None = None) -> RunResult:
    """The simulation loop over any adversary with a ``next_event(system, state)`` method.

    ``goal`` is a goal key (:data:`kverify.models.goal.GOAL_KEYS`); "final" is
    ``system.model.goal_test(goal, ...)``, the one goal test. ``on_event(events_so_far)`` is
    called after every event (progress reporting only).
    """
    t0 = time.perf_counter()
    state = system.initial_state(config)
    is_goal = _FinalCache(system.model.goal_test(goal, system.fixed, system.k))
    records: list[dict[str, Any]] = []
    issues: list[dict[str, Any]] = []
    dist = [0.0] * config.n
    costs: list[float] = []
    sizes: list[int] = []
    degrees: list[int] = []
    done_after: set[int] = set()
    final_at, stable, stopped = None, True, "max-events"
    epochs_at_final: int | None = None
    confirmed: set[int] = set()   # robots whose last Look saw the current positions: stay
    if is_goal(state.positions()):
        final_at, epochs_at_final = 0, 0
    while state.events < max_events:
        te = time.perf_counter()
        ev = adversary.next_event(system, state)
        step = system.apply(state, ev)
        if measure:
            costs.append(time.perf_counter() - te)
            degrees.append(degree(_largest(step.state)))
        sizes.append(_max_size(step.state))
        records.append(event_to_dict(ev, step, state, system.model.lights))
        issues.extend(step.issues)
        if ev.kind == "move":
            a, b = state.robots[ev.robot].pos, step.state.robots[ev.robot].pos
            if not (a == b):
                dist[ev.robot] += to_float(sqrt(norm2(b - a)))
                confirmed = set()
        elif ev.kind == "look":
            r = step.state.robots[ev.robot]
            if r.light != state.robots[ev.robot].light:
                confirmed = set()        # a colour change is an action others can see
            elif r.is_standing():
                confirmed.add(ev.robot)
            else:
                confirmed.discard(ev.robot)
        state = step.state
        if on_event is not None:
            on_event(state.events)
        if any(x["kind"] == "multiplicity" for x in step.issues):
            stopped = "multiplicity"
            break
        now_final = is_goal(state.positions())
        if final_at is None and now_final:
            final_at, done_after, epochs_at_final = state.events, set(), state.epochs
        elif final_at is not None and not now_final:
            stable = False
        if final_at is not None and ev.kind == "move" and ev.end:
            done_after.add(ev.robot)
            if len(done_after) == config.n:
                stopped = "stable" if stable else "final-left"
                break
        if len(confirmed) == config.n and not now_final:
            stopped = "stuck"
            break
    final = final_at is not None and is_goal(state.positions())
    result = RunResult(final=final, stable=final and stable and stopped == "stable",
                       events=state.events, rounds=state.rounds, epochs=state.epochs,
                       collisions=issues, stopped=stopped, distances=dist, trace={},
                       final_at=final_at, seconds=time.perf_counter() - t0, event_costs=costs,
                       sizes=sizes, epochs_at_final=epochs_at_final, degrees=degrees,
                       largest=_largest_report(state))
    result.trace = dict(meta, format=TRACE_FORMAT, version=TRACE_VERSION, config=to_dict(config),
                        model=system.model.key, goal=goal, scheduler=system.scheduler,
                        delta=to_str(system.delta), max_events=max_events, events=records,
                        result=_trace_result(result))
    return result


def _trace_result(r: RunResult) -> dict[str, Any]:
    return {"final": r.final, "stable": r.stable, "events": r.events, "rounds": r.rounds,
            "epochs": r.epochs, "collisions": r.collisions, "stopped": r.stopped,
            "final_at": r.final_at}


def simulate(config: Configuration, algorithm: str = "one-axis", *, scheduler: str = "async",
             seed: int = 0, delta: mpq | None = None, max_events: int = 10000,
             model: ModelSpec | str | None = None, random_frames: bool = True,
             p_reach: float = 0.5, measure: bool = False, p_min: float = 0.0,
             readings: Readings | None = None, force: bool = False,
             on_event: Callable[[int], None] | None = None) -> RunResult:
    """Run ``algorithm`` (a registry key or ``package.module:function``) on ``config``.

    Parameters
    ----------
    config : Configuration
        The initial configuration (robots stationary, Section 3.2).
    algorithm : str
        Registry key or plug-in spec.
    scheduler : str
        ``fsync``, ``ssync`` or ``async``.
    seed : int
        Seed of the random adversary (runs are deterministic for a given seed).
    delta : mpq, optional
        Non-rigid minimum distance (Section 1.2.5); default ``1/10``.
    max_events : int
        Budget of events.
    model : ModelSpec or str, optional
        The model (a spec or a model key); default ``one-axis``.
    readings : Readings, optional
        The readings the algorithm is built for (``--reading NAME=VALUE``); recorded in the
        trace.
    force : bool
        Run an algorithm under a model it does not declare (the trace and report say so);
        otherwise that is an :class:`~kverify.errors.InputError`.
    on_event : callable, optional
        Called with the number of events so far after every event (progress bars).
    """
    if scheduler not in SCHEDULERS:
        raise InputError(None, "--scheduler", f"must be one of {', '.join(SCHEDULERS)}")
    delta = Q(1, 10) if delta is None else delta
    if sign(delta) <= 0:
        raise InputError(None, "--delta", "must be positive")
    if max_events < 1:
        raise InputError(None, "--max-events", "must be at least 1")
    spec = model_spec(model) if isinstance(model, str) else (model or DEFAULT_MODEL)
    readings = readings or Readings()
    alg = resolve_algorithm(algorithm, spec.key, readings, force)
    system = System(config.fixed, config.k, alg.fn, spec, delta, scheduler)
    goal = goal_key(system, config, alg.goal)
    check_goal_defined(system, config, goal)
    adv = RandomAdversary(seed, p_reach=p_reach, random_frames=random_frames, p_min=p_min)
    meta = run_meta(alg, readings, seed=seed, random_frames=random_frames, p_reach=p_reach,
                    p_min=p_min)
    return run_system(system, config, adv, max_events, goal, meta, measure, on_event)


def run_meta(alg: Resolved, readings: Readings, **extra: Any) -> dict[str, Any]:
    """The trace fields naming the algorithm, the readings and whether the run was forced."""
    meta: dict[str, Any] = {"algorithm": alg.name}
    meta.update(extra)
    meta["readings"] = readings.to_dict()
    if alg.forced:
        meta["forced"] = True
        meta["declared_models"] = list(alg.models or ())
    return meta


def check_goal_defined(system: System, config: Configuration, goal: str) -> None:
    """An :class:`InputError` when the model's radius is undefined for the configuration (fat
    robots with a ``k`` whose ``sin(pi/k)`` kverify does not build with square roots)."""
    if goal != "kepf" and system.model.rho(config.fixed, config.k) is None:
        raise InputError(None, "k", f"model {system.model.key}: rho = 1/sin(pi/{config.k}) is "
                                    f"not built with square roots by kverify")
