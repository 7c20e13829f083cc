"""``kverify simulate CONFIG --algorithm one-axis``: run an algorithm under a scheduler.

Reports whether a final configuration was reached and stayed final, the number of events,
rounds and epochs, the collisions found by the exact safety checks and the distances travelled.
``--trace`` writes the run as a replayable JSON trace (docs/engine.md).
"""

from __future__ import annotations

import argparse

from ._common import (Progress, add_config_arg, add_json_arg, add_progress_args, emit,
                      load_config, progress_on)

NAME = "simulate"
HELP = "run an algorithm (Chapter 3) on a configuration under FSYNC/SSYNC/ASYNC, exactly"


def add_arguments(p: argparse.ArgumentParser) -> None:
    add_config_arg(p)
    p.add_argument("--algorithm", default="one-axis", metavar="NAME",
                   help="one-axis, surplus, slack, kepf, one-axis-no-collision-avoidance "
                        "(test variant), or package.module:function")
    p.add_argument("--scheduler", default="async", choices=["fsync", "ssync", "async"])
    p.add_argument("--seed", type=int, default=0, help="seed of the random adversary")
    p.add_argument("--delta", default="1/10", help="non-rigid minimum move (rational)")
    p.add_argument("--max-events", type=int, default=10000, dest="max_events")
    p.add_argument("--agreement", default="one-axis", choices=["one-axis", "no-axis"])
    p.add_argument("--visibility", default="unlimited", choices=["unlimited", "obstructed"])
    p.add_argument("--zero-knowledge", action="store_true",
                   help="obstructed visibility also hides fixed points (Section 5.2)")
    p.add_argument("--lights", action="store_true", help="robots carry visible colours")
    p.add_argument("--fat", action="store_true", help="robots are unit disks (Section 6.2)")
    p.add_argument("--frames", choices=["random", "identity"], default="random",
                   help="local frames of the Looks: random (scale, x-flip per the model) or "
                        "the identity frame at every Look")
    p.add_argument("--fixed-frames", dest="frames", action="store_const", const="identity",
                   help="deprecated alias of --frames identity")
    p.add_argument("--trace", metavar="OUT.json", help="write the trace (atomically)")
    p.add_argument("--plot", metavar="OUT.png", help="draw the paths of the run")
    p.add_argument("--animate", metavar="OUT.gif", help="write an animation of the run")
    add_progress_args(p)
    add_json_arg(p)


def _delta(text: str):
    from ..errors import InputError, NumberError
    from ..numbers import is_rational, parse_number

    try:
        d = parse_number(text)
    except NumberError as e:
        raise InputError(None, "--delta", e.problem) from None
    if not is_rational(d):
        raise InputError(None, "--delta", "must be rational")
    return d


def run(args: argparse.Namespace) -> int:
    from ..engine import Model, simulate
    from ..fileformat import write_json_atomic

    config = load_config(args.config)
    model = Model(args.agreement, args.visibility, "zero" if args.zero_knowledge else "full",
                  args.lights, args.fat)
    with Progress(progress_on(args), "simulate", " events", total=args.max_events) as bar:
        def tick(n: int) -> None:
            if n % 10 == 0:
                bar.update(n)

        result = simulate(config, args.algorithm, scheduler=args.scheduler, seed=args.seed,
                          delta=_delta(args.delta), max_events=args.max_events, model=model,
                          random_frames=args.frames == "random",
                          on_event=tick)
    if args.trace:
        write_json_atomic(args.trace, result.trace)
    if args.plot or args.animate:
        from ..plot.trace import animate_trace, plot_trace

        if args.plot:
            plot_trace(result.trace, args.plot)
        if args.animate:
            with Progress(progress_on(args), "animate", " frames") as bar:
                animate_trace(result.trace, args.animate, on_frame=bar.update)
    emit(args, result.summary(), _text)
    return 0


def _text(d: dict) -> str:
    lines = [f"final: {d['final']}  stable: {d['stable']}  (stopped: {d['stopped']})",
             f"events: {d['events']}  rounds: {d['rounds']}  epochs: {d['epochs']}  "
             f"time: {d['seconds']} s",
             f"collisions: {len(d['collisions'])}"]
    for c in d["collisions"][:10]:
        lines.append(f"  event {c['event']}: {c['kind']} robots {c['robots']}")
    lines.append("distances: " + ", ".join(f"r{i}={x:.4g}" for i, x in enumerate(d["distances"])))
    return "\n".join(lines)
