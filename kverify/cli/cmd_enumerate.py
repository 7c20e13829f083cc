"""``kverify enumerate``: every congruence class of small grid instances, classified under every model.

Examples
--------
``kverify enumerate --grid 4 --robots 2 --fixed 1 --k 1 --out /tmp/e --json``
"""

from __future__ import annotations

import argparse
import sys

from ._common import add_json_arg, emit, jobs_arg, nonneg_int

NAME = "enumerate"
HELP = "enumerate all congruence classes of n robots and m fixed points on a small grid"
DESCRIPTION = (
    "Enumerate every configuration of N robots and M fixed points on an S x S patch of the "
    "square grid (or an S x S rhombus of the triangular lattice), each congruence class exactly "
    "once (orderly generation, no global memory), classify each under every model and report "
    "counts per model, class and verdict, and every disagreement between the thesis and the "
    "obstruction check (written to OUT/counterexamples/ with a replay command). Results are "
    "streamed to OUT/chunks.log; --resume continues an interrupted run.")



def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--grid", type=nonneg_int, required=True, metavar="S", help="patch side S")
    p.add_argument("--robots", type=nonneg_int, required=True, metavar="N", help="robots n")
    p.add_argument("--fixed", type=nonneg_int, required=True, metavar="M", help="fixed points m")
    p.add_argument("--k", type=nonneg_int, required=True, metavar="K", help="robots per circle k")
    p.add_argument("--lattice", choices=["square", "triangular"], default="square")
    p.add_argument("--mode", choices=["congruence", "grid", "box"], default="congruence",
                   help="classes up to all isometries (default), the grid's symmetries and "
                        "translations, or the patch's symmetries only")
    p.add_argument("--symmetric-only", action="store_true",
                   help="report only classes with a nontrivial automorphism group")
    p.add_argument("--allow-on-fixed", action="store_true",
                   help="robots may stand on fixed points")
    p.add_argument("--jobs", type=jobs_arg, default=1, metavar="J",
                   help="local worker processes (0: one per CPU; at most MAX_JOBS = 64)")
    p.add_argument("--dask", metavar="ADDRESS", help="run on a Dask cluster (tcp://host:port)")
    p.add_argument("--out", metavar="DIR", help="output folder (default enumerate-out/NAME)")
    p.add_argument("--resume", action="store_true", help="continue the run in --out")
    p.add_argument("--no-classify", action="store_true", help="enumerate and count only")
    p.add_argument("--as-placed", action="store_true",
                   help="classify the y-axis models only in the enumerated placement, not once "
                        "per placement of the agreed y-axis")
    p.add_argument("--models", metavar="LIST", help="comma-separated model keys (default all)")
    p.add_argument("--chunks", type=nonneg_int, default=256, metavar="C",
                   help="target number of work chunks (default 256)")
    p.add_argument("--findings", metavar="DIR",
                   help="folder for findings (default OUT/counterexamples)")
    p.add_argument("--classifier", default=None, help=argparse.SUPPRESS)
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    add_json_arg(p)


def run(args: argparse.Namespace) -> int:
    import os

    from ..enumerate.summary import command_for, run_name
    from ..enumerate.execution import run as run_enumeration
    from ..enumerate.work import DEFAULT_CLASSIFIER, make_spec
    from ..errors import InputError

    models = [m.strip() for m in args.models.split(",") if m.strip()] if args.models else None
    if models:
        _check_models(models)
    classifier = None if args.no_classify else (args.classifier or DEFAULT_CLASSIFIER)
    spec = make_spec(args.lattice, args.grid, args.robots, args.fixed, args.k, args.mode,
                     args.symmetric_only, args.allow_on_fixed, classifier, models,
                     orientations=not args.as_placed)
    if args.jobs == 0:
        args.jobs = os.cpu_count() or 1
    if args.chunks < 1:
        raise InputError(None, "--chunks", "must be at least 1")
    out = args.out or os.path.join("enumerate-out", run_name(spec))
    from ._common import check_output_dir

    check_output_dir(out, "--out")
    check_output_dir(args.findings, "--findings")
    try:
        summary = run_enumeration(spec, out, jobs=args.jobs, dask=args.dask,
                                  resume=args.resume,
                                  progress=not args.no_progress and sys.stderr.isatty(),
                                  target_chunks=args.chunks, found_by=command_for(spec),
                                  findings_dir=args.findings)
    except KeyboardInterrupt:
        print(f"finished chunks are kept in {out}/chunks.log; continue with the same "
              f"command and --resume", file=sys.stderr)
        raise
    summary["out"] = out
    emit(args, summary, _text)
    return 0


def _check_models(models: list[str]) -> None:
    from ..models.keys import MODEL_KEYS
    from ..errors import InputError

    for m in models:
        if m not in MODEL_KEYS:
            raise InputError(None, "--models", f"unknown model {m!r} (choose from "
                                               f"{', '.join(MODEL_KEYS)})")


def _text(summary: dict) -> str:
    from ..enumerate.summary import markdown_summary

    t = summary["timing"]
    rate = t.get("classes_per_second_per_worker")
    return (markdown_summary(summary) + f"\nwritten to {summary['out']}/ "
            f"(summary.md, summary.json, classes.jsonl); {t['wall_seconds']} s wall"
            + (f", {rate} classes/s per worker" if rate else "") + "\n")
