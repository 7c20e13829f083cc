"""``kverify classify CONFIG [--model KEY ...] [--json] [--explain]``: solvability per model.

Prints, for each model of Tables 1.1 and 7.1, the thesis's verdict (solvable / unsolvable /
open) with its class, theorems and witness, next to the independent symmetric-adversary
obstruction check, and whether the two agree. ``--json`` prints the JSON contract.
"""

from __future__ import annotations

import argparse

from ._common import add_config_arg, add_json_arg, emit, load_config

NAME = "classify"
HELP = "solvability of a configuration under every model: thesis verdict vs. obstruction check"


def add_arguments(p: argparse.ArgumentParser) -> None:
    add_config_arg(p)
    p.add_argument("--model", metavar="KEY", action="append", default=None,
                   help="restrict to this model (repeatable); default: all eight")
    add_json_arg(p)
    p.add_argument("--explain", action="store_true",
                   help="print the argument for each model in words")
    p.add_argument("--no-final", action="store_true",
                   help="do not build the symmetric final configuration witness (faster)")


def run(args: argparse.Namespace) -> int:
    from ..classify import classify_all
    from ..classify.explain import explain_all, summary_table
    from ..models import check_model_key

    config = load_config(args.config)
    models = [check_model_key(k) for k in args.model] if args.model else None
    result = classify_all(config, models, construct=not args.no_final)
    emit(args, result, explain_all if args.explain else summary_table)
    return 0
