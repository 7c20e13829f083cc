"""``kverify sweep``: run an algorithm from every placement of a small grid under many adversaries.

The work is :func:`kverify.engine.sweep.sweep` over a :class:`~kverify.engine.sweep.SweepSpec`;
runs that do not end final and stable, or that have a safety finding, are kept as finding pairs
in ``--out`` (the format of ``counterexamples/``).
"""

from __future__ import annotations

import argparse

from ._common import add_json_arg, check_output_dir, emit, nonneg_int

NAME = "sweep"
HELP = "run an algorithm from every placement of a small grid (FSYNC, SSYNC, seeded ASYNC)"


def add_arguments(p: argparse.ArgumentParser) -> None:
    from ..engine.sweep import LAYOUTS

    p.add_argument("--layout", default="2h", choices=sorted(LAYOUTS),
                   help="named fixed-point set (default 2h: (-3, 0), (3, 0))")
    p.add_argument("--k", type=nonneg_int, nargs="+", default=[1], help="values of k (default 1)")
    p.add_argument("--grid", default="-2:2:1,1:3:1",
                   help="robot positions: XLO:XHI:STEP,YLO:YHI:STEP (default -2:2:1,1:3:1)")
    p.add_argument("--algorithm", default="one-axis", help="registry key (default one-axis)")
    p.add_argument("--async-seeds", type=nonneg_int, default=5,
                   help="seeded ASYNC adversaries per configuration (default 5)")
    p.add_argument("--max-events", type=nonneg_int, default=4000,
                   help="events per run (default 4000)")
    p.add_argument("--extra-robots", type=int, default=0,
                   help="n = k m + this (negative for AlgoSlack, positive for AlgoSurplus)")
    p.add_argument("--out", default=None, help="folder for counterexample pairs")
    p.add_argument("--keep", type=nonneg_int, default=20, help="pairs kept at most (default 20)")
    p.add_argument("--sample", type=nonneg_int, default=0,
                   help="run a seeded random sample of this size")
    p.add_argument("--sample-seed", type=int, default=0)
    p.add_argument("--claim", default=None, help="claim id for kept findings")
    p.add_argument("--meaning", default=None, help="meaning text for kept findings")
    p.add_argument("--rigid", action="store_true", help="rigid moves (epoch observations)")
    p.add_argument("--fixed-frames", action="store_true", help="identity frames only")
    p.add_argument("--symmetric", type=int, default=-1, metavar="AXIS_ROBOTS",
                   help="sample mirror-symmetric placements with this many robots on the y-axis")
    add_json_arg(p)


def run(args: argparse.Namespace) -> int:
    from ..engine.sweep import KeepSpec, SweepSpec, grid_points, sweep

    check_output_dir(args.out, "--out")
    grid = tuple(grid_points(args.grid))
    spec = SweepSpec(layout=args.layout, ks=tuple(args.k), grid=grid, algorithm=args.algorithm,
                     async_seeds=args.async_seeds, max_events=args.max_events,
                     n_extra=args.extra_robots, sample=args.sample, sample_seed=args.sample_seed,
                     symmetric=args.symmetric, rigid=args.rigid,
                     random_frames=not args.fixed_frames)
    keep = None if args.out is None else KeepSpec(
        out=args.out, argv=("kverify", *args._argv), keep_max=args.keep,
        claim=args.claim, meaning=args.meaning)
    summary = sweep(spec, keep)
    emit(args, summary, _text)
    return 0 if not summary["failures"] else 1


def _text(s: dict) -> str:
    lines = [f"{s['algorithm']} on layout {s['layout']}: {s['configs']} configurations, "
             f"{s['runs']} runs, {s['ok']} final and stable without collision risk"]
    for key, count in sorted(s["failures"].items()):
        lines.append(f"  {count} runs ended {key}")
    for fid in s["kept"]:
        lines.append(f"  kept {fid}")
    lines.append(f"classes: {', '.join(f'{c} {n}' for c, n in sorted(s['classes'].items()))}")
    return "\n".join(lines)
