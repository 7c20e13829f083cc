"""Traces: reading them back and replaying them exactly (docs/engine.md, section 5).

:func:`replay` rebuilds the system from the trace (configuration, model, algorithm, readings,
goal, scheduler, delta), re-executes every recorded event with the same semantics and compares every recorded
``start``, ``dest``, ``pos`` and number of choices exactly (numbers are strings or DAG objects,
:func:`~kverify.engine.exact.encode`; identical text is equal, otherwise equality is decided by
``sign`` of the difference). The regenerated trace must
also be identical to the recorded one, text for text ("bit for bit").

The model is the trace's ``model`` key; traces written before model keys recorded either no
model or the attribute dictionary of a model (:func:`kverify.models.spec.legacy_model`): both
still replay, as one-axis or as the model with those attributes. A trace of a forced run
(``--force``: an algorithm under a model it does not declare) replays forced.

Examples
--------
>>> from kverify.configuration import Configuration
>>> from kverify.geometry import pt
>>> from kverify.engine.simulation import simulate
>>> c = Configuration(robots=(pt(0, 0), pt(9, 9)), fixed=(pt(3, 0), pt(-3, 0)), k=1)
>>> t = simulate(c, "one-axis", seed=2).trace
>>> r = replay(t); r.ok, r.events == len(t["events"])
(True, True)
>>> t["events"][0]["dest"] = ["5", "5"]
>>> replay(t).mismatch["event"]
0
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from .. import limits
from ..algorithms.registry import algorithm_from_file, resolve_algorithm
from ..errors import InputError, NumberError
from ..fileformat import from_dict, load_json
from ..geometry import Point
from ..numbers import mpq, parse_number, sign
from .adversary import ScriptedAdversary
from .exact import decode, same_value
from .frames import Frame
from ..readings import Readings
from .schedulers import SCHEDULERS, legacy_model
from .simulation import TRACE_FORMAT, goal_key, run_system
from .semantics import Event, SemanticsError, System

__all__ = ["ReplayResult", "load_trace", "events_from_trace", "system_from_trace", "replay"]


@dataclass
class ReplayResult:
    """``ok`` when every event re-executes to the recorded values."""

    ok: bool
    events: int
    mismatch: dict[str, Any] | None
    result: dict[str, Any] | None

    def summary(self) -> dict[str, Any]:
        """The ``--json`` report of ``kverify replay``."""
        d: dict[str, Any] = {"ok": self.ok, "events": self.events}
        if self.mismatch:
            d["mismatch"] = self.mismatch
        if self.result:
            d["result"] = self.result
        return d


def load_trace(path: str) -> dict[str, Any]:
    """Read a trace file (InputError on unreadable or malformed JSON, or beyond the limits:
    :func:`kverify.fileformat.load_json` reads at most MAX_FILE_BYTES of a regular file, and a
    trace holds at most :data:`~kverify.limits.MAX_EVENTS` events)."""
    data = load_json(path)
    if not isinstance(data, dict) or data.get("format") != TRACE_FORMAT:
        raise InputError(path, "format", f"not a kverify trace (expected {TRACE_FORMAT!r})")
    evs = data.get("events")
    if isinstance(evs, list) and len(evs) > limits.MAX_EVENTS:
        raise InputError(path, "events", f"more than {limits.MAX_EVENTS} events")
    return data


def _num(s: Any, where: str) -> Any:
    try:
        return parse_number(s)
    except NumberError as e:
        raise InputError(None, where, e.problem) from None


def _event(d: Any, i: int) -> Event:
    where = f"events[{i}]"
    if not isinstance(d, dict) or d.get("kind") not in ("look", "move", "go"):
        raise InputError(None, where, "kind must be look, move or go")
    if d["kind"] == "go":
        return Event("go")
    robot = d.get("robot")
    if isinstance(robot, bool) or not isinstance(robot, int):
        raise InputError(None, f"{where}.robot", "must be an integer")
    if d["kind"] == "look":
        choice = d.get("choice", 0)
        if isinstance(choice, bool) or not isinstance(choice, int):
            raise InputError(None, f"{where}.choice", "must be an integer")
        return Event("look", robot, Frame.from_dict(d.get("frame"), f"{where}.frame"), choice)
    try:
        frac = decode(d.get("frac"))
    except (ValueError, NumberError, ZeroDivisionError) as e:
        raise InputError(None, f"{where}.frac", f"bad number: {e}") from None
    return Event("move", robot, frac=frac, end=bool(d.get("end", True)))


def events_from_trace(trace: dict[str, Any]) -> list[Event]:
    """The recorded events as :class:`Event` values."""
    evs = trace.get("events")
    if not isinstance(evs, list):
        raise InputError(None, "events", "must be a list")
    return [_event(d, i) for i, d in enumerate(evs)]


def system_from_trace(trace: dict[str, Any], model: str | None = None,
                      plugin: str | None = None) -> System:
    """The :class:`System` a trace was recorded with (``model``: see :func:`replay`).

    The trace's ``algorithm`` must be a built-in key, or the plug-in ``plugin`` the user named
    on the command line (:func:`kverify.algorithms.registry.algorithm_from_file`): a module
    named only inside the trace is never imported.
    """
    return _system_and_goal(trace, model, plugin)[0]


def _model_of(trace: dict[str, Any], model: str | None) -> Any:
    """The trace's model; ``model`` (``replay --model KEY``) names it for a trace that records
    none and must agree with one that does."""
    spec = legacy_model(trace.get("model"))
    if model is None:
        return spec
    from ..models.spec import model_spec

    wanted = model_spec(model)
    if "model" in trace and wanted.key != spec.key:
        raise InputError(None, "--model", f"the trace was recorded under model {spec.key}, "
                                          f"not {wanted.key}")
    return wanted


def _system_and_goal(trace: dict[str, Any], model: str | None = None,
                     plugin: str | None = None) -> tuple[System, str]:
    config = from_dict(trace.get("config"), "trace")
    sched = trace.get("scheduler")
    if sched not in SCHEDULERS:
        raise InputError(None, "scheduler", f"must be one of {', '.join(SCHEDULERS)}")
    delta = _num(trace.get("delta"), "delta")
    if not isinstance(delta, mpq) or sign(delta) <= 0:
        raise InputError(None, "delta", "must be a positive rational")
    spec = _model_of(trace, model)
    readings = Readings.from_dict(trace.get("readings", {}))
    name = trace.get("algorithm")
    algorithm_from_file(name, plugin)  # refuses a plug-in named only inside the trace
    alg = resolve_algorithm(str(name), spec.key, readings,
                            force=bool(trace.get("forced", False)))
    system = System(config.fixed, config.k, alg.fn, spec, delta, sched)
    goal = trace.get("goal")
    if goal is None:
        goal = goal_key(system, config, alg.goal)
    elif not isinstance(goal, str):
        raise InputError(None, "goal", "must be a goal key")
    else:
        goal = spec.goal_for(goal, config.n, config.k, config.m)
    return system, goal


def _same(recorded: Any, actual: list, where: str) -> bool:
    if not isinstance(recorded, list) or len(recorded) != 2:
        raise InputError(None, where, "must be a pair of numbers")
    try:
        return all(same_value(a, b) for a, b in zip(recorded, actual))
    except (ValueError, NumberError) as e:
        raise InputError(None, where, f"bad number: {e}") from None


def _compare(rec: dict[str, Any], new: dict[str, Any], i: int) -> dict[str, Any] | None:
    for key in ("start", "dest", "pos"):
        if key in rec or key in new:
            if key not in rec or key not in new or not _same(rec[key], new[key],
                                                             f"events[{i}].{key}"):
                return {"event": i, "field": key, "recorded": rec.get(key),
                        "replayed": new.get(key)}
    if rec.get("choices", new.get("choices")) != new.get("choices"):
        return {"event": i, "field": "choices", "recorded": rec.get("choices"),
                "replayed": new.get("choices")}
    # the positions were compared by value above (an encoding may change: a DAG recorded by
    # one version of the engine is the canonical number of another); the rest must be equal
    diff = sorted(k for k in set(rec) | set(new)
                  if k not in ("start", "dest", "pos") and rec.get(k) != new.get(k))
    if diff:
        return {"event": i, "field": diff[0], "recorded": rec.get(diff[0]),
                "replayed": new.get(diff[0])}
    return None


def replay(trace: dict[str, Any], model: str | None = None, plugin: str | None = None
           ) -> ReplayResult:
    """Re-execute a trace and compare every step exactly (see module docstring).

    ``model`` is a model key for a trace that records none (traces older than model keys are
    otherwise one-axis); for a trace that records one it must be the same (else an
    :class:`InputError`). ``plugin``: the ``module:function`` the user named (``kverify replay
    --algorithm``), needed when the trace was recorded with a plug-in; it must equal the trace's
    ``algorithm``.
    """
    system, goal = _system_and_goal(trace, model, plugin)
    config = from_dict(trace.get("config"), "trace")
    events = events_from_trace(trace)
    adv = ScriptedAdversary(events)
    meta: dict[str, Any] = {k: trace[k] for k in ("algorithm", "seed", "random_frames", "p_reach",
                                               "p_min", "adversary", "readings", "forced",
                                               "declared_models") if k in trace}
    try:
        run = run_system(system, config, adv, len(events), goal, meta)
    except SemanticsError as e:
        return ReplayResult(False, adv.position - 1, {"event": adv.position - 1,
                                                      "field": "event", "problem": str(e)}, None)
    except IndexError:
        run = None
    if run is None:
        return ReplayResult(False, len(events), {"event": len(events), "field": "events",
                                                 "problem": "the run went on past the trace"},
                            None)
    new = run.trace["events"]
    for i, rec in enumerate(trace["events"]):
        if i >= len(new):
            return ReplayResult(False, len(new), {"event": i, "field": "events",
                                                  "problem": "the replay stopped earlier"}, None)
        m = _compare(rec, new[i], i)
        if m:
            return ReplayResult(False, i, m, run.trace["result"])
    res = run.trace["result"]
    if "result" in trace and trace["result"] != res:
        return ReplayResult(False, len(new), {"event": len(new), "field": "result",
                                              "recorded": trace["result"], "replayed": res}, res)
    return ReplayResult(True, len(new), None, res)
