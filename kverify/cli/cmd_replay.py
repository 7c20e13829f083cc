"""``kverify replay TRACE.json``: re-execute a trace exactly and check every step.

Exit 0 when every event reproduces (same destinations, positions, choices, result), 1 when
the trace does not reproduce (the first mismatch is printed), 2 on unreadable input.

A trace is data: its ``algorithm`` must be a built-in key. A trace recorded with a plug-in is
replayed only when you name the same plug-in with ``--algorithm module:function``; nothing named
only inside the trace is ever imported.
"""

from __future__ import annotations

import argparse

from ._common import add_json_arg, emit

NAME = "replay"
HELP = "re-run a simulation trace exactly and check every step (exit 1 if it differs)"


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("trace", metavar="TRACE.json", help="a trace written by simulate --trace")
    p.add_argument("--algorithm", metavar="MODULE:FUNCTION", default=None,
                   help="the plug-in the trace was recorded with (must equal the trace's "
                        "algorithm; a plug-in is never imported because a file names it)")
    p.add_argument("--plot", metavar="OUT.png", help="draw the paths of the trace")
    p.add_argument("--animate", metavar="OUT.gif", help="write an animation of the trace")
    add_json_arg(p)


def run(args: argparse.Namespace) -> int:
    from ..engine import load_trace, replay
    from ..errors import InputError
    from ._common import check_output_file

    check_output_file(args.plot, "--plot", (".png", ".svg"))
    check_output_file(args.animate, "--animate", (".gif",))
    trace = load_trace(args.trace)
    try:
        result = replay(trace, plugin=args.algorithm)
    except InputError as e:
        raise InputError(args.trace, e.field, e.problem) from None
    if args.plot or args.animate:
        from ..plot.trace import animate_trace, plot_trace

        if args.plot:
            plot_trace(trace, args.plot)
        if args.animate:
            animate_trace(trace, args.animate)
    emit(args, result.summary(), _text)
    return 0 if result.ok else 1


def _text(d: dict) -> str:
    if d["ok"]:
        r = d.get("result") or {}
        return (f"ok: {d['events']} events reproduced exactly (final: {r.get('final')}, "
                f"stable: {r.get('stable')})")
    m = d["mismatch"]
    return f"MISMATCH at event {m['event']} ({m.get('field')}): {m}"
