"""``kverify experiment NAME``: the targeted experiments behind docs/findings-engine.md.

Each experiment (:data:`kverify.engine.experiments.INSTANCES`) checks its own evidence (the
criterion holds, symmetry at every event, the run's outcome) and writes its finding pair
``<id>.json`` + ``<id>.trace.json`` atomically into ``--out``.
"""

from __future__ import annotations

import argparse

from ._common import add_json_arg, check_output_dir, emit

NAME = "experiment"
HELP = "run a targeted experiment of docs/findings-engine.md and write its finding pair"


def add_arguments(p: argparse.ArgumentParser) -> None:
    from ..engine.experiments import INSTANCES

    p.add_argument("name", choices=sorted(INSTANCES), help="the experiment")
    p.add_argument("--out", default="counterexamples/trace",
                   help="folder of the finding pair (default counterexamples/trace)")
    p.add_argument("--seed", type=int, default=0, help="seed of the run (default 0)")
    add_json_arg(p)


def run(args: argparse.Namespace) -> int:
    from ..engine.experiments import run_experiment

    check_output_dir(args.out, "--out")
    meta = run_experiment(args.name, args.out, ["kverify", *args._argv],
                          args.seed)
    emit(args, meta, lambda m: f"wrote {m['id']} ({m['claim']}): {m['summary']}")
    return 0
