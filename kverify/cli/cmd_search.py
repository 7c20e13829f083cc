"""``kverify search --claim ID``: hypothesis search for a counterexample to a claim's property.

A failure is shrunk and saved to ``--out`` (default ``counterexamples/search/`` inside a kverify
repository, ``kverify-out/search/`` elsewhere: configuration, metadata with the replay command,
plot). ``--replay FILE`` checks the property on one stored configuration.
Saved findings of the same claim and property are re-checked first; ``--no-seed`` runs also use
the hypothesis example database ``.hypothesis-kverify/`` at the repository root.
"""

from __future__ import annotations

import argparse

from ._common import (DEFAULT_MAX_EXAMPLES, EXIT_HELP, Progress, add_json_arg,
                      add_progress_args, add_reading_arg, emit, progress_on,
                      readings_from_args)

NAME = "search"
HELP = "search for (and shrink) counterexamples to a claim's property with hypothesis"

EPILOG = (EXIT_HELP + "; for search: 0 no failing example found (or --replay/--list ran: "
          "--replay reports in its output whether the property holds), 1 a failing example "
          "found (a failed search)")


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--claim", metavar="ID", help="claim id, e.g. thm-3.7.4")
    p.add_argument("--max-examples", type=int, default=DEFAULT_MAX_EXAMPLES, metavar="N",
                   help="hypothesis examples per property")
    p.add_argument("--seed", type=int, default=0, help="hypothesis seed (default 0)")
    p.add_argument("--no-seed", action="store_true",
                   help="unseeded run: random examples, hypothesis database .hypothesis-kverify/")
    p.add_argument("--property", metavar="NAME", help="only this property of the claim")
    p.add_argument("--replay", metavar="CONFIG", help="check the property on this configuration")
    p.add_argument("--no-save", action="store_true", help="do not save a finding")
    p.add_argument("--out", "--findings", dest="out", metavar="DIR",
                   help="folder for findings (default: counterexamples/search inside a kverify "
                        "repository, else kverify-out/search in the current folder)")
    p.add_argument("--list", action="store_true", help="list the claims with a property")
    add_progress_args(p)
    add_reading_arg(p)
    add_json_arg(p)


def run(args: argparse.Namespace) -> int:
    from ..errors import InputError
    from ..search import PROPERTIES, replay_config, run_search

    if args.list:
        emit(args, {k: {p.name: p.description for p in v} for k, v in sorted(PROPERTIES.items())},
             lambda d: "\n".join(f"{k} {n}: {t}" for k, v in d.items() for n, t in v.items()))
        return 0
    if not args.claim:
        raise InputError(None, "--claim", "required (see --list)")
    readings = readings_from_args(args)
    if args.replay:
        emit(args, replay_config(args.claim, args.replay, args.property, readings),
             _replay_text)
        return 0
    if args.max_examples < 1:
        raise InputError(None, "--max-examples", f"must be >= 1, got {args.max_examples}")
    seed_value = None if args.no_seed else args.seed
    with Progress(progress_on(args), f"search {args.claim}", " examples") as bar:
        def tick(name: str, n: int) -> None:
            bar.set_description(f"search {args.claim} / {name}")
            bar.update(n)

        result = run_search(args.claim, max_examples=args.max_examples, seed_value=seed_value,
                            save=not args.no_save, name=args.property, progress=tick,
                            out=args.out, readings=readings)
    from ..errors import EXIT_FAILURE, EXIT_OK

    code = EXIT_FAILURE if result.get("outcome") == "fail" else EXIT_OK   # a failed search: 1
    result["exit_code"] = code
    emit(args, result, _text)
    return code


def _replay_text(d: dict) -> str:
    return "\n".join(f"{d['claim']} / {r['property']} on {d['config']}: "
                     f"{'holds' if r['holds'] else 'FAILS'} ({r['reason']})"
                     for r in d["properties"])


def _text(d: dict) -> str:
    lines = []
    for r in d["results"]:
        lines.append(f"{r['claim']} / {r['property']}: {r['outcome']} "
                     f"({r['calls']} examples run, seed {r['seed']}, {r['seconds']} s)")
        if r["outcome"] == "fail":
            lines += [f"  counterexample: {r['reason']}",
                      f"  saved: {r.get('finding', '(not saved)')}"]
    return "\n".join(lines)
