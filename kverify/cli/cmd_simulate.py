"""``kverify simulate CONFIG --algorithm one-axis [--model KEY]``: run an algorithm under a scheduler.

Reports whether a final configuration (THE goal test of the model, for the algorithm's goal) was
reached and stayed final, the number of events, rounds and epochs, the collisions found by the
exact safety checks and the distances travelled. ``--trace`` writes the run as a replayable
JSON trace (docs/engine.md) recording the model key, goal and readings.

Exit status: 0 final and stable without a safety issue, 1 stuck / left the final configuration /
multiplicity / any collision, 2 bad input (also an algorithm run under a model it does not
declare, without ``--force``), 3 the event budget ran out first, 130 interrupted.
"""

from __future__ import annotations

import argparse

from ._common import (EXIT_HELP, Progress, add_config_arg, add_json_arg, add_model_args,
                      add_progress_args, emit, load_config, model_from_args, progress_on,
                      readings_from_args)

NAME = "simulate"
HELP = "run an algorithm on a configuration under FSYNC/SSYNC/ASYNC in a model, exactly"
EPILOG = EXIT_HELP + "; 3 here means --max-events ran out before a stable final configuration"


def add_arguments(p: argparse.ArgumentParser) -> None:
    add_config_arg(p)
    p.add_argument("--algorithm", default="one-axis", metavar="NAME",
                   help="one-axis, surplus, slack, kepf, one-axis-no-collision-avoidance "
                        "(test variant), or package.module:function")
    p.add_argument("--scheduler", default="async", choices=["fsync", "ssync", "async"])
    p.add_argument("--seed", type=int, default=0, help="seed of the random adversary")
    p.add_argument("--delta", default="1/10", help="non-rigid minimum move (rational)")
    p.add_argument("--max-events", type=_events, default=10000, dest="max_events",
                   help="stop after this many events (at most MAX_EVENTS)")
    add_model_args(p, legacy=True)
    p.add_argument("--frames", choices=["random", "identity"], default="random",
                   help="local frames of the Looks: random (within the model's frame family) or "
                        "the identity frame at every Look")
    p.add_argument("--fixed-frames", dest="frames", action="store_const", const="identity",
                   help="deprecated alias of --frames identity")
    p.add_argument("--trace", metavar="OUT.json", help="write the trace (atomically)")
    p.add_argument("--plot", metavar="OUT.png", help="draw the paths of the run")
    p.add_argument("--animate", metavar="OUT.gif", help="write an animation of the run")
    add_progress_args(p)
    add_json_arg(p)


def _events(text: str) -> int:
    from ..limits import MAX_EVENTS
    from ._common import nonneg_int

    v = nonneg_int(text)
    if v > MAX_EVENTS:
        raise argparse.ArgumentTypeError(f"at most {MAX_EVENTS} events, got {v}")
    return v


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
    from ..engine import simulate
    from ..engine.simulation import OUTCOME_EXIT
    from ..fileformat import write_json_atomic
    from ._common import check_output_file

    check_output_file(args.trace, "--trace")
    check_output_file(args.plot, "--plot", (".png", ".svg", ".pdf"))
    check_output_file(args.animate, "--animate", (".gif",))
    config = load_config(args.config)
    model = model_from_args(args)
    with Progress(progress_on(args), "simulate", " events", total=args.max_events) as bar:
        def tick(n: int) -> None:
            if n % 10 == 0:
                bar.update(n)

        result = simulate(config, args.algorithm, scheduler=args.scheduler, seed=args.seed,
                          delta=_delta(args.delta), max_events=args.max_events, model=model,
                          random_frames=args.frames == "random",
                          readings=readings_from_args(args), force=args.force, on_event=tick)
    if args.trace:
        write_json_atomic(args.trace, result.trace)
    if args.plot or args.animate:
        from ..plot.trace_plot import animate_trace, plot_trace

        plugin = args.algorithm if ":" in args.algorithm else None   # named by the user
        if args.plot:
            plot_trace(result.trace, args.plot, plugin=plugin)
        if args.animate:
            with Progress(progress_on(args), "animate", " frames") as bar:
                animate_trace(result.trace, args.animate, on_frame=bar.update, plugin=plugin)
    emit(args, result.summary(), _text)
    return OUTCOME_EXIT[result.outcome()]


def _text(d: dict) -> str:
    lines = [f"{d['algorithm']} under model {d['model']} (goal: {d['goal']})"
             + ("  FORCED: the algorithm does not declare this model" if d.get("forced") else ""),
             f"outcome: {d['outcome'].upper()}",
             f"final: {d['final']}  stable: {d['stable']}  (stopped: {d['stopped']})",
             f"events: {d['events']}  rounds: {d['rounds']}  epochs: {d['epochs']}  "
             f"time: {d['seconds']} s",
             f"collisions: {len(d['collisions'])}"]
    for c in d["collisions"][:10]:
        lines.append(f"  event {c['event']}: {c['kind']} robots {c['robots']}")
    lines.append("distances: " + ", ".join(f"r{i}={x:.4g}" for i, x in enumerate(d["distances"])))
    big = d.get("largest_coordinate") or {}
    if big:
        deg = big["degree"] if big.get("degree") is not None else \
            f"not computed (at most 2^{big.get('degree_log2_at_most')})"
        lines.append(f"largest coordinate: degree {deg}, "
                     f"{big['expression_size']} expression nodes, {big['dag_size']} live "
                     f"(max over the run: {d.get('max_dag_size')})")
    return "\n".join(lines)
