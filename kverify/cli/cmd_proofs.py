"""``kverify proofs [--run] [--claim ID] [--json]``: the claims table with the status of each.

Without ``--run`` the table comes from the stored ``proofs/results.json``; ``--run`` re-runs
the registered checks (and stores the results). ``--write-docs`` writes ``docs/claims.md`` and
``--write-readme`` writes ``counterexamples/README.md``, both generated from data.
"""

from __future__ import annotations

import argparse

from ._common import (DEFAULT_MAX_EXAMPLES, Progress, add_json_arg, add_progress_args, emit,
                      progress_on)

NAME = "proofs"
HELP = "the thesis's claims and their status (verified / refuted / not-checkable / unchecked)"


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--run", action="store_true", help="re-run the checks and store the results")
    p.add_argument("--claim", action="append", metavar="ID",
                   help="only this claim (repeatable)")
    p.add_argument("--max-examples", type=int, default=DEFAULT_MAX_EXAMPLES, metavar="N",
                   help="hypothesis examples per property")
    p.add_argument("--seed", type=int, default=0, help="hypothesis seed (default 0)")
    p.add_argument("--no-save", action="store_true",
                   help="with --run: do not write proofs/results.json or findings")
    p.add_argument("--write-docs", action="store_true", help="write docs/claims.md")
    p.add_argument("--write-readme", action="store_true", help="write counterexamples/README.md")
    add_progress_args(p)
    add_json_arg(p)


def run(args: argparse.Namespace) -> int:
    import os

    from ..errors import InputError
    from ..fileformat import write_text_atomic
    from ..proofs import (Budget, claims_markdown, load_results, readme_markdown, run_claims,
                          save_results, text_table)
    from ..search import repo_root

    if args.max_examples < 1:
        raise InputError(None, "--max-examples", f"must be >= 1, got {args.max_examples}")
    root = repo_root()
    budget = Budget(examples=args.max_examples, seed=args.seed, save_findings=not args.no_save)
    stored = load_results(root)
    with Progress(progress_on(args) and args.run, "proofs", " checks") as bar:
        done = [0]

        def tick(claim_id: str, n: int) -> None:
            bar.set_description(f"proofs: {claim_id}")
            bar.update(done[0])
            done[0] += 1

        results = run_claims(root, args.claim, budget, run=args.run, previous=stored,
                             progress=tick)
    if args.run and not args.no_save:
        save_results(root, results)
    if args.write_docs:
        write_text_atomic(os.path.join(root, "docs", "claims.md"),
                          claims_markdown(load_results(root) if not args.no_save else results))
    if args.write_readme:
        write_text_atomic(os.path.join(root, "counterexamples", "README.md"),
                          readme_markdown(root))
    emit(args, results, text_table)
    return 0
