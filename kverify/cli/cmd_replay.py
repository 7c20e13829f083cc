"""``kverify replay TRACE.json``: re-execute a trace exactly and check every step.

Exit 0 when every event reproduces (same destinations, positions, choices, result), 1 when
the trace does not reproduce (the first mismatch is printed), 2 on unreadable input. The trace's
model key (``one-axis`` for older traces that record none), goal and readings are used; a
trace of a forced run replays forced. ``--json`` carries ``outcome`` (``reproduced`` or
``mismatch``) and ``exit_code``.
"""

from __future__ import annotations

import argparse

from ._common import add_json_arg, emit

NAME = "replay"
HELP = "re-run a simulation trace exactly and check every step (exit 1 if it differs)"


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("trace", metavar="TRACE.json", help="a trace written by simulate --trace")
    p.add_argument("--plot", metavar="OUT.png", help="draw the paths of the trace")
    p.add_argument("--animate", metavar="OUT.gif", help="write an animation of the trace")
    add_json_arg(p)


def run(args: argparse.Namespace) -> int:
    from ..engine import load_trace, replay
    from ..errors import InputError

    trace = load_trace(args.trace)
    try:
        result = replay(trace)
    except InputError as e:
        raise InputError(args.trace, e.field, e.problem) from None
    if args.plot or args.animate:
        from ..plot.trace import animate_trace, plot_trace

        if args.plot:
            plot_trace(trace, args.plot)
        if args.animate:
            animate_trace(trace, args.animate)
    d = result.summary()
    d["outcome"] = "reproduced" if result.ok else "mismatch"
    d["exit_code"] = 0 if result.ok else 1
    emit(args, d, _text)
    return d["exit_code"]


def _text(d: dict) -> str:
    if d["ok"]:
        r = d.get("result") or {}
        return (f"ok: {d['events']} events reproduced exactly (final: {r.get('final')}, "
                f"stable: {r.get('stable')}, stopped: {r.get('stopped')})")
    m = d["mismatch"]
    return f"MISMATCH at event {m['event']} ({m.get('field')}): {m}"
