"""A readable listing of a trace: every event, what the robot saw and planned, where it is.

:func:`trace_steps` re-executes a trace with the engine's own semantics
(:meth:`~kverify.engine.semantics.System.apply`, the single definition of an execution) and
records, for every event, the robot, a summary of its snapshot (Look), its plan with the reason
the algorithm gave and the choice the adversary took, the exact positions of every robot after
the event, the safety issues found at that event, and *markers*: where a violation happens.
This is the counterpart of SPIN's ``spin -t`` for kverify traces (``kverify replay --steps``).

Markers (``step["marks"]``, each ``{"kind": ..., "text": ...}``):

* ``violation`` -- a safety issue of the engine at this event (``path-through-robot``,
  ``multiplicity``, disk overlaps of fat robots), or the last event of a model-checking
  counterexample of kind ``transition`` (the property named in the trace's ``check`` section);
* ``cycle-start`` -- the first event of the repeating part of a livelock counterexample
  (``check.cycle_start_event``); the events from here to the end repeat forever;
* ``stuck`` -- the run stopped because every robot looked at the current, non-final positions and
  decided to stay (a fixpoint of the algorithm: the run never becomes final);
* ``deadlock`` -- a checker counterexample that stops in a non-final state;
* ``final`` -- the event after which the configuration is final (Section 3.2.1 goal test of the
  algorithm); a finding when the thesis says the instance is unsolvable.

Floats never decide anything here: ``approx`` strings are for reading only.

Layer 5 (engine).

Examples
--------
>>> from kverify.configuration import Configuration
>>> from kverify.geometry import pt
>>> from kverify.engine.simulation import simulate
>>> c = Configuration(robots=(pt(0, 0), pt(9, 9)), fixed=(pt(3, 0), pt(-3, 0)), k=1)
>>> t = simulate(c, "one-axis", scheduler="fsync", seed=1).trace
>>> s = trace_steps(t)
>>> s[0]["kind"], s[0]["robot"], s[0]["snapshot"]["robots"], s[0]["plan"]["choices"]
('look', 0, 2, 1)
>>> [m["kind"] for st in s for m in st["marks"]]
['final']
"""

from __future__ import annotations

from typing import Any

from ..fileformat import from_dict
from ..numbers import is_rational, to_float, to_str
from .exact import encode
from .semantics import SemanticsError
from .replay import events_from_trace, system_from_trace

__all__ = ["trace_steps", "format_steps", "violation_events"]


def _approx(x: Any) -> str:
    if is_rational(x):
        return to_str(x)
    return f"~{to_float(x):.6g}"


def _pt_text(p: Any) -> str:
    return f"({_approx(p.x)}, {_approx(p.y)})"


def _frame_text(fr: Any) -> str:
    a, b, c, d = fr.m
    if (a, b, c, d) == (1, 0, 0, 1):
        m = "axes as global"
    elif (a, b, c, d) == (-1, 0, 0, 1):
        m = "x mirrored"
    else:
        m = "M=[" + ", ".join(to_str(v) for v in fr.m) + "]"
    return f"scale {to_str(fr.scale)}, {m}"


def _issue_text(issue: dict[str, Any]) -> str:
    robots = ", ".join(f"r{j}" for j in issue.get("robots", []))
    return f"{issue.get('kind')} ({robots})" if robots else str(issue.get("kind"))


def trace_steps(trace: dict[str, Any], plugin: str | None = None, model: str | None = None
                ) -> list[dict[str, Any]]:
    """Every event of ``trace`` with snapshot summary, plan, positions and markers.

    Parameters
    ----------
    trace : dict
        A trace as written by ``kverify simulate --trace`` or ``kverify check``.

    Returns
    -------
    list of dict
        One entry per event: ``event`` (0-based index), ``kind``, ``robot``, ``snapshot`` (Look:
        ``robots`` and ``fixed`` seen, ``frame``), ``plan`` (Look: ``reason``, ``choice``,
        ``choices``, ``dest``), ``positions`` (exact JSON values of every robot after the
        event), ``issues`` and ``marks`` (see the module docstring). A trace that does not
        re-execute ends with an entry of kind ``error``.
    """
    system = system_from_trace(trace, model, plugin)
    config = from_dict(trace.get("config"), "trace")
    events = events_from_trace(trace)
    state = system.initial_state(config)
    n, m = config.n, config.m
    out: list[dict[str, Any]] = []
    for i, ev in enumerate(events):
        entry: dict[str, Any] = {"event": i, "kind": ev.kind}
        if ev.kind != "go":
            entry["robot"] = ev.robot
        try:
            if ev.kind == "look":
                snap = system.snapshot(state, ev.robot, ev.frame)  # type: ignore[arg-type]
                entry["snapshot"] = {"robots": len(snap.robots), "of": n,
                                     "fixed": len(snap.fixed), "of_fixed": m,
                                     "frame": _frame_text(ev.frame)}
                if snap.lights is not None:
                    entry["snapshot"]["lights"] = list(snap.lights)
            step = system.apply(state, ev)
        except SemanticsError as e:
            out.append({"event": i, "kind": "error", "problem": str(e), "marks": [
                {"kind": "error", "text": f"the trace does not re-execute here: {e}"}]})
            return out
        if ev.kind == "look" and step.plan is not None:
            ch = step.plan.choices[ev.choice]
            entry["plan"] = {"reason": step.plan.reason or ch.reason,
                             "choice": ev.choice, "choices": len(step.plan.choices),
                             "dest": [encode(step.global_dests[ev.choice].x),
                                      encode(step.global_dests[ev.choice].y)],
                             "dest_text": _pt_text(step.global_dests[ev.choice])}
            if ch.reason and ch.reason != entry["plan"]["reason"]:
                entry["plan"]["choice_reason"] = ch.reason
        elif ev.kind == "move":
            entry["frac"] = _approx(ev.frac)
            entry["end"] = ev.end
        state = step.state
        entry["positions"] = [[encode(r.pos.x), encode(r.pos.y)] for r in state.robots]
        entry["positions_text"] = [_pt_text(r.pos) for r in state.robots]
        entry["issues"] = list(step.issues)
        entry["marks"] = [{"kind": "violation", "text": f"VIOLATION: {_issue_text(x)}"}
                          for x in step.issues]
        out.append(entry)
    _mark_outcome(trace, out)
    return out


def _mark_outcome(trace: dict[str, Any], out: list[dict[str, Any]]) -> None:
    if not out:
        return
    last = out[-1]
    res = trace.get("result") or {}
    chk = trace.get("check") or {}
    kind = chk.get("kind")
    if kind == "livelock" and chk.get("cycle_start_event") is not None:
        c = min(int(chk["cycle_start_event"]), len(out) - 1)
        out[c]["marks"].append({"kind": "cycle-start", "text": (
            f"CYCLE starts here: events {c}..{len(out) - 1} repeat forever, never final "
            f"({chk.get('property')})")})
    if kind == "transition" and not any(mk["kind"] == "violation" for mk in last["marks"]):
        last["marks"].append({"kind": "violation", "text": (
            f"VIOLATION of '{chk.get('property')}': {chk.get('reason')}")})
    if kind == "deadlock":
        last["marks"].append({"kind": "deadlock", "text": (
            f"DEADLOCK: no enabled event, not final ({chk.get('property')})")})
    if res.get("stopped") == "stuck":
        last["marks"].append({"kind": "stuck", "text": (
            "STUCK: every robot looked at these non-final positions and stays "
            "(the run never becomes final)")})
    fa = res.get("final_at")
    if isinstance(fa, int) and not isinstance(fa, bool) and 0 < fa <= len(out):
        out[fa - 1]["marks"].append({"kind": "final", "text": (
            "FINAL: the configuration is final after this event")})


def violation_events(steps: list[dict[str, Any]]) -> list[int]:
    """The indices of the events that carry a marker."""
    return [s["event"] for s in steps if s.get("marks")]


def format_steps(steps: list[dict[str, Any]], show_positions: bool | None = None) -> str:
    """The text listing of :func:`trace_steps` (one block per event, markers in capitals).

    ``show_positions`` prints every robot's position after each event; by default they are
    printed after the marked events only (and in full for at most twelve robots).
    """
    lines: list[str] = []
    for s in steps:
        who = f" r{s['robot']}" if "robot" in s else ""
        head = f"[{s['event']:>4}] {s['kind']:<4}{who}"
        if s["kind"] == "look":
            sn, pl = s["snapshot"], s["plan"]
            pick = (f" (choice {pl['choice'] + 1} of {pl['choices']})"
                    if pl["choices"] > 1 else "")
            lines.append(f"{head}: sees {sn['robots']}/{sn['of']} robots, "
                         f"{sn['fixed']}/{sn['of_fixed']} fixed points; frame {sn['frame']}")
            lines.append(f"        plan -> {pl['dest_text']}{pick}: {pl['reason']}")
            if pl.get("choice_reason"):
                lines.append(f"        choice: {pl['choice_reason']}")
        elif s["kind"] == "move":
            how = "ends its cycle" if s["end"] else "stops (cycle goes on)"
            lines.append(f"{head}: moves to fraction {s['frac']} of its path and {how}, "
                         f"now at {s['positions_text'][s['robot']]}")
        elif s["kind"] == "go":
            lines.append(f"{head}: the SSYNC round's looks end; the looking robots move")
        else:
            lines.append(f"{head}: {s.get('problem')}")
        pos = s.get("positions_text")
        if pos and (show_positions or (show_positions is None and s.get("marks")
                                       and len(pos) <= 12)):
            lines.append("        positions: " + "  ".join(f"r{j} {p}"
                                                          for j, p in enumerate(pos)))
        for mk in s.get("marks", []):
            lines.append(f"   >>>  {mk['text']}")
    return "\n".join(lines)
