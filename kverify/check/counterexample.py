"""Writing counterexamples: an engine trace ``kverify replay`` re-runs, a plot, a finding record.

A counterexample's path becomes the list of engine events (rounds are flattened into their
``look``/``go``/``move`` events) and is re-executed by the engine's own loop
(:func:`kverify.engine.simulation.run_system` with a :class:`~kverify.engine.adversary.ScriptedAdversary`),
so the trace file is exactly what ``kverify replay`` reproduces, event for event. Next to it:

* ``<id>.trace.json`` -- the trace (plus a ``check`` section: property, kind, cycle start);
* ``<id>.png`` -- the paths, drawn by the ``plotter`` the caller passes (the command line uses
  :func:`kverify.plot.trace_plot.plot_trace`);
* ``<id>.json`` -- the finding metadata shared by every engineer (id, claim, kind, found_by,
  replay, expect, summary, meaning), written with :func:`kverify.fileformat.write_json_atomic`.

The ``expect`` values are read off the replay itself (:func:`kverify.engine.replay.replay`), so a
regression test that replays the finding checks what was actually observed.

Layer 6 (check).
"""

from __future__ import annotations

import hashlib
import os
import re
from typing import Any, Callable

from ..fileformat import dumps, write_json_atomic
from .robots import Round

__all__ = ["counterexample_events", "write_counterexample", "finding_id"]


def counterexample_events(path: tuple) -> list:
    """The engine events of a path (rounds flattened)."""
    out: list = []
    for step in path[1:]:
        a = step.action
        out.extend(a.events if isinstance(a, Round) else (a,))
    return out


def _slug(text: str) -> str:
    return re.sub(r"[^a-z0-9]+", "-", text.lower()).strip("-")[:40]


def finding_id(result: Any) -> str:
    """``check-<algorithm>-<scheduler>-<config digest>-<kind>`` (deterministic)."""
    inst = result.instance
    digest = hashlib.sha1(dumps(result.model.config).encode()).hexdigest()[:8]
    cex = result.counterexample
    adv = "-mirror" if inst.get("adversary") == "mirror-symmetric" else ""
    words = " ".join(cex.property.split()[:3])
    model = inst.get("model", "one-axis")
    mod = "" if model == "one-axis" else f"-{_slug(model)}"   # Chapter 3 ids unchanged
    return (f"check-{_slug(inst['algorithm'])}{mod}-{inst['scheduler']}{adv}-{digest}-"
            f"{_slug(cex.kind)}-{_slug(words)}")


def counterexample_trace(result: Any) -> dict:
    from ..engine.adversary import ScriptedAdversary
    from ..engine.simulation import run_system

    model = result.model
    events = counterexample_events(result.counterexample.path)
    inst = result.instance
    meta: dict = {"algorithm": inst["algorithm"], "seed": None,
                  "readings": inst.get("readings", {})}
    if inst.get("forced"):
        meta["forced"] = True
        meta["declared_models"] = inst.get("declared_models", [])
    run = run_system(model.system, model.config, ScriptedAdversary(events), len(events),
                     model.goal, meta)
    trace = run.trace
    cex = result.counterexample
    start = None
    if cex.cycle_start is not None:
        start = len(counterexample_events(cex.path[:cex.cycle_start + 1]))
    trace["check"] = {"property": cex.property, "kind": cex.kind, "claim": cex.claim,
                      "reason": cex.reason, "cycle_start_event": start,
                      "events_in_path": len(events), "exact_replay": cex.exact_replay}
    return trace


def _expect(trace_path: str, algorithm: str | None = None) -> dict:
    from ..engine.replay import load_trace, replay

    # a plug-in the user named on the command line is named again for the replay (a trace
    # alone never makes kverify import a module)
    plugin = algorithm if algorithm is not None and ":" in algorithm else None
    out = replay(load_trace(trace_path), plugin=plugin).summary()
    exp: dict = {"ok": out["ok"], "events": out["events"]}
    res = out.get("result") or {}
    for key in ("final", "stopped"):
        if key in res:
            exp[f"result.{key}"] = res[key]
    if res.get("collisions"):
        exp["result.collisions.0.kind"] = res["collisions"][0]["kind"]
    return exp


def _reasons(trace: dict) -> list[str]:
    seen: list[str] = []
    for ev in trace["events"]:
        r = ev.get("reason")
        if ev.get("kind") == "look" and r and r not in seen:
            seen.append(r)
    return seen


def _meaning(result: Any, trace: dict) -> str:
    from ..algorithms import TEST_VARIANTS

    cex = result.counterexample
    alg = result.instance["algorithm"]
    why = "; ".join(_reasons(trace)[:3])
    if alg in TEST_VARIANTS:
        return (f"{alg} is a deliberately broken test variant: the checker catches it with a "
                f"{cex.length}-step counterexample ({cex.property}). This is evidence that "
                f"kverify's checker works, not a finding about the thesis. Plans: {why}.")
    if cex.kind == "livelock":
        return (f"A fair run (every robot completes an LCM cycle on the repeating part) never "
                f"reaches a final configuration, against {cex.claim or 'the termination claim'} "
                f"as implemented literally. The plans on the cycle are: {why}.")
    if cex.kind == "deadlock":
        return (f"A run stops in a non-final state with no enabled event, against "
                f"{cex.claim}. Plans: {why}.")
    return (f"The property '{cex.property}' ({cex.claim}) fails after {cex.length} steps: "
            f"{cex.reason}. Plans: {why}.")


def replay_path(path: str, cwd: str | None = None) -> str:
    """The trace path a finding's ``replay`` argv names: relative to the working folder when
    the trace lies inside it (a finding written into ``counterexamples/`` from the checkout
    replays from the checkout), else absolute (a relative path that climbs out of the folder,
    such as ``../../../tmp/x.trace.json``, replays from nowhere else).

    Examples
    --------
    >>> replay_path("/repo/counterexamples/a.trace.json", cwd="/repo")
    'counterexamples/a.trace.json'
    >>> replay_path("/tmp/out/a.trace.json", cwd="/repo")
    '/tmp/out/a.trace.json'
    """
    here = os.path.abspath(cwd if cwd is not None else os.getcwd())
    full = os.path.abspath(os.path.join(here, path))
    rel = os.path.relpath(full, here)
    return full if rel == os.pardir or rel.startswith(os.pardir + os.sep) else rel


def write_counterexample(result: Any, out_dir: str, found_by: str,
                         plotter: Callable[[dict, str], None] | None = None) -> str:
    """Write trace, plot and finding metadata for ``result.counterexample``; returns the
    metadata path. ``plotter(trace, path)`` draws the PNG (the command line passes
    :func:`kverify.plot.trace_plot.plot_trace`, a higher layer)."""
    os.makedirs(out_dir, exist_ok=True)
    fid = finding_id(result)
    trace = counterexample_trace(result)
    tpath = os.path.join(out_dir, f"{fid}.trace.json")
    write_json_atomic(tpath, trace)
    if plotter is not None:
        plotter(trace, os.path.join(out_dir, f"{fid}.png"))
    cex = result.counterexample
    rel = replay_path(tpath)
    alg = result.instance["algorithm"]
    plugin = ["--algorithm", alg] if ":" in alg else []
    meta = {"id": fid, "claim": cex.claim, "kind": "trace",
            "found_by": found_by, "replay": ["replay", rel, *plugin, "--json"],
            "expect": _expect(tpath, alg),
            "summary": (f"{result.instance['algorithm']} / {result.instance['scheduler']}: "
                        f"{cex.kind} of '{cex.property}' in {cex.length} steps "
                        f"({len(trace['events'])} events)"),
            "meaning": _meaning(result, trace)}
    mpath = os.path.join(out_dir, f"{fid}.json")
    write_json_atomic(mpath, meta)
    return mpath

