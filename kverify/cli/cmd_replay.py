"""``kverify replay TRACE.json``: re-execute a trace exactly and check every step.

Exit 0 when every event reproduces (same destinations, positions, choices, result), 1 when
the trace does not reproduce (the first mismatch is printed), 2 on unreadable input. The trace's
model key (``one-axis`` for older traces that record none), goal and readings are used; a
trace of a forced run replays forced. ``--json`` carries ``outcome`` (``reproduced`` or
``mismatch``) and ``exit_code``. ``--steps`` lists every event (robot, snapshot summary, plan
and reason, positions) with the violation marked where it happens
(:mod:`kverify.engine.steps`); with ``--json`` the listing is the ``steps`` list of the report.

A trace is data: its ``algorithm`` must be a built-in key. A trace recorded with a plug-in is
replayed only when you name the same plug-in with ``--algorithm module:function``; nothing named
only inside the trace is ever imported.
"""

from __future__ import annotations

import argparse

from ._common import add_json_arg, add_progress_args, emit

NAME = "replay"
HELP = "re-run a simulation trace exactly and check every step (exit 1 if it differs)"


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("trace", metavar="TRACE.json", help="a trace written by simulate --trace")
    p.add_argument("--steps", action="store_true",
                   help="list every event: robot, snapshot, plan and reason, positions, and "
                        "the violation marked where it happens")
    p.add_argument("--plot", metavar="OUT.png",
                   help="draw the paths, the violation point and a livelock's cycle "
                        "(.png, .svg or .pdf)")
    p.add_argument("--animate", metavar="OUT.gif",
                   help="write an animation of the trace (one frame per event, step counter)")
    p.add_argument("--max-frames", type=int, default=400, metavar="N",
                   help="animation: at most N frames (longer traces are sampled evenly, and "
                        "the sampling is written on every frame)")
    p.add_argument("--algorithm", metavar="MODULE:FUNCTION", default=None,
                   help="the plug-in the trace was recorded with (must equal the trace's "
                        "algorithm; a plug-in is never imported because a file names it)")
    p.add_argument("--model", metavar="KEY", default=None,
                   help="the model of a trace that records none (older traces: default "
                        "one-axis); for a trace that records its model it must agree")
    add_progress_args(p)
    add_json_arg(p)


def run(args: argparse.Namespace) -> int:
    from ..engine import load_trace, replay
    from ..engine.steps import trace_steps
    from ..errors import InputError
    from ._common import check_output_file

    check_output_file(args.plot, "--plot", (".png", ".svg", ".pdf"))
    check_output_file(args.animate, "--animate", (".gif",))
    trace = load_trace(args.trace)
    try:
        result = replay(trace, args.model, plugin=args.algorithm)
        steps = trace_steps(trace, plugin=args.algorithm, model=args.model)
    except InputError as e:
        raise InputError(args.trace, e.field, e.problem) from None
    if args.plot or args.animate:
        from ..plot.trace_plot import animate_trace, plot_trace

        if args.plot:
            plot_trace(trace, args.plot, steps=steps)
        if args.animate:
            from ._common import Progress, progress_on

            with Progress(progress_on(args), "animate", " frames") as bar:
                animate_trace(trace, args.animate, max_frames=args.max_frames, steps=steps,
                              on_frame=bar.update)
    data = result.summary()
    data["outcome"] = "reproduced" if result.ok else "mismatch"
    data["exit_code"] = 0 if result.ok else 1
    data["marks"] = [dict(mk, event=s["event"]) for s in steps for mk in s.get("marks", [])]
    if args.steps:
        data["steps"] = steps
    emit(args, data, lambda d: _text(d, steps if args.steps else None))
    return data["exit_code"]


def _text(d: dict, steps: list | None) -> str:
    from ..engine.steps import format_steps

    out = []
    if steps is not None:
        out.append(format_steps(steps))
    if d["ok"]:
        r = d.get("result") or {}
        out.append(f"ok: {d['events']} events reproduced exactly (final: {r.get('final')}, "
                   f"stable: {r.get('stable')}, stopped: {r.get('stopped')})")
    else:
        m = d["mismatch"]
        out.append(f"MISMATCH at event {m['event']} ({m.get('field')}): {m}")
    for mk in d.get("marks", []):
        out.append(f"event {mk['event']}: {mk['text']}")
    return "\n".join(out)
