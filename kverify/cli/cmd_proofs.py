"""``kverify proofs [--run] [--claim ID] [--reading N=V] [--registry DIR] [--json]``: the claims
table with the status of each.

Without ``--run`` the table comes from the stored ``proofs/results.json``; ``--run`` re-runs
the registered checks (and stores the results). The registry is read from ``--registry DIR`` (a
checkout: ``DIR/proofs/claims.toml``), else from the checkout containing the working folder,
else from the copy installed with the package (then nothing is written). ``--write-docs``
writes ``docs/claims.md`` and ``--write-readme`` writes ``counterexamples/README.md``, both
generated from data. ``--vacuity`` runs the planted violations of every check kind
(:mod:`kverify.proofs.vacuity`); ``--list-readings`` lists the readings.
"""

from __future__ import annotations

import argparse

from ._common import (DEFAULT_MAX_EXAMPLES, Progress, add_json_arg, add_progress_args,
                      add_reading_arg, emit, jobs_arg, progress_on, readings_from_args,
                      seconds_arg)

NAME = "proofs"
HELP = ("the thesis's claims and their status (verified / refuted / reading-dependent / gap / "
        "unchecked / not-checkable)")


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--run", action="store_true", help="re-run the checks and store the results")
    p.add_argument("--claim", action="append", metavar="ID",
                   help="only this claim (repeatable)")
    p.add_argument("--check", action="append", metavar="NAME",
                   help="with --run: only the checks so named (repeatable; a name also matches "
                        "its reading variants, e.g. simulate-kepf); the claim's other checks "
                        "keep their stored evidence")
    p.add_argument("--max-examples", type=int, default=DEFAULT_MAX_EXAMPLES, metavar="N",
                   help="hypothesis examples per property")
    p.add_argument("--seed", type=int, default=0, help="hypothesis seed (default 0)")
    p.add_argument("--model-timeout", type=seconds_arg, default=60.0, metavar="S",
                   help="seconds per model-checking exploration: CPU seconds for the "
                        "Chapter 3 reference instances and grid families, wall-clock "
                        "seconds for the Chapter 4-6 checks (a budget: a run that hits it is "
                        "reported incomplete, never verified)")
    p.add_argument("--scan-seconds", type=seconds_arg, default=None, metavar="S",
                   help="seconds for each exhaustive scan (the grid scan, default 240, and each "
                        "implementation cross-check, default 600); a scan that hits it is "
                        "reported incomplete, never verified")
    p.add_argument("--no-save", action="store_true",
                   help="with --run: do not write proofs/results.json or findings")
    p.add_argument("--registry", metavar="DIR",
                   help="a checkout whose proofs/claims.toml to use (default: the checkout of "
                        "the working folder, else the registry installed with kverify)")
    p.add_argument("--write-docs", action="store_true", help="write docs/claims.md")
    p.add_argument("--write-readme", action="store_true", help="write counterexamples/README.md")
    add_progress_args(p)
    p.add_argument("--vacuity", action="store_true",
                   help="run every planted violation and report whether its check caught it")
    p.add_argument("--list-readings", action="store_true",
                   help="list the registered readings (names, values, defaults, passages)")
    p.add_argument("--jobs", type=jobs_arg, default=1, metavar="J",
                   help="local worker processes for the grid families' explorations (0: one "
                        "per CPU; at most MAX_JOBS = 64); the results are those of one process")
    p.add_argument("--dask", metavar="ADDRESS",
                   help="run the grid families' explorations on this Dask scheduler")
    p.add_argument("--no-log", action="store_true",
                   help="with --run: explore every grid class again instead of taking the "
                        "decided ones of an earlier run of the same code and budget from "
                        "kverify-out/proofs-log/ (each decided class is logged as soon as known, "
                        "so an interrupted run resumes)")
    add_reading_arg(p)
    add_json_arg(p)


def run(args: argparse.Namespace) -> int:
    import os

    from ..errors import InputError
    from ..fileformat import write_text_atomic
    from ..proofs import (Budget, claims_markdown, load_results, readme_markdown, run_claims,
                          save_results, text_table)
    from ..proofs.run_claims import MIN_EXERCISED, is_checkout
    from ..search import repo_root

    readings = readings_from_args(args)
    if args.list_readings:
        from ..readings import READINGS

        data = {n: {"section": r.section, "values": list(r.values), "default": r.default,
                    "meaning": dict(r.meaning), "scope": list(r.scope), "passage": r.passage}
                for n, r in sorted(READINGS.items())}
        emit(args, data, lambda d: "\n".join(
            f"{n} ({v['section']}): {' | '.join(v['values'])} (default {v['default']})"
            for n, v in d.items()))
        return 0
    if args.vacuity:
        from ..proofs.vacuity import run_planted

        rows = run_planted()
        emit(args, {"planted": rows, "caught": sum(r["caught"] for r in rows),
                    "total": len(rows)},
             lambda d: "\n".join(f"{r['check']} / {r['planted']}: "
                                 f"{'caught' if r['caught'] else 'NOT CAUGHT'} ({r['detail']})"
                                 for r in d["planted"]) + f"\n{d['caught']} of {d['total']} caught")
        return 0 if all(r["caught"] for r in rows) else 1
    if args.max_examples < 1:
        raise InputError(None, "--max-examples", f"must be >= 1, got {args.max_examples}")
    if args.registry:
        root = os.path.abspath(args.registry)
        if os.path.basename(root) == "proofs" and not is_checkout(root):
            root = os.path.dirname(root)
        if not is_checkout(root):
            raise InputError(args.registry, "--registry", "no proofs/claims.toml in this folder")
    else:
        root = repo_root()
    writable = is_checkout(root)
    if args.check:
        if not args.run:
            raise InputError(None, "--check", "needs --run")
        from ..proofs.checks import checks_for
        from ..proofs.claims import load_claims
        from ..proofs.run_claims import claims_path

        ids = args.claim or [c.id for c in load_claims(claims_path(root))]
        known = {n for cid in ids for ch in checks_for(cid)
                 for n in (ch.name, ch.name.split("[", 1)[0])}
        for name in args.check:
            if name not in known:
                raise InputError(None, "--check", f"no check named {name!r} for "
                                                  f"{'the claims given' if args.claim else 'any claim'}")
    save = args.run and not args.no_save and writable
    scans = {} if args.scan_seconds is None else {"grid_seconds": args.scan_seconds,
                                                  "crosscheck_seconds": args.scan_seconds}
    budget = Budget(examples=args.max_examples, seed=args.seed, save_findings=save,
                    readings=tuple(readings.chosen), model_timeout=args.model_timeout,
                    jobs=args.jobs, dask=args.dask,
                    log_dir=(os.path.join(root, "kverify-out", "proofs-log")
                             if save and not args.no_log else None), **scans)
    stored = load_results(root)
    with Progress(progress_on(args) and args.run, "proofs", " checks") as bar, \
            _StopOnSignal() as stop:
        done = [0]

        def tick(claim_id: str, n: int) -> None:
            # the explorer turns SIGTERM / Ctrl-C into an interrupted (incomplete) exploration
            # and returns; the run itself stops here, before its next check (the claims already
            # decided are saved; the claim in flight is not)
            if stop.fired:
                raise KeyboardInterrupt
            bar.set_description(f"proofs: {claim_id}")
            bar.update(done[0])
            done[0] += 1

        def keep(entry: dict) -> None:       # saved as soon as known: ^C keeps it
            save_results(root, {"claims": [entry], "corrections": [],
                                "budget": budget.stored(), "min_exercised": MIN_EXERCISED})

        results = run_claims(root, args.claim, budget, run=args.run, previous=stored,
                             progress=tick, on_claim=keep if save else None,
                             only_checks=args.check)
    results["registry"] = (os.path.join(root, "proofs") if writable
                           else "installed package (kverify/proofs/data)")
    if readings.chosen:
        results["readings_fixed"] = readings.to_dict()
    if save:   # the file is committed: no machine's absolute path in it
        save_results(root, {**results, "registry": "proofs/ of this checkout" if writable
                            else results["registry"]})
    if (args.write_docs or args.write_readme) and not writable:
        raise InputError(None, "--write-docs", "needs a checkout (--registry DIR)")
    if args.write_docs:
        write_text_atomic(os.path.join(root, "docs", "claims.md"),
                          claims_markdown(load_results(root) if save else results))
    if args.write_readme:
        write_text_atomic(os.path.join(root, "counterexamples", "README.md"),
                          readme_markdown(root))
    emit(args, results, text_table)
    return 0


class _StopOnSignal:
    """SIGTERM and SIGINT raise ``KeyboardInterrupt`` (stopping the exploration in flight) and
    are remembered in ``fired``, so that ``kverify proofs --run`` stops before its next check
    instead of going on with the next instance (found when a ``kill`` left a claims run going).
    They also call :func:`kverify.check.explore.stop_all`, so that the check in flight does not
    start the remaining explorations of its instance family either (each returns at once as
    ``Incomplete('interrupted')``); leaving the block re-arms the process."""

    def __init__(self) -> None:
        self.fired = False
        self.old: dict = {}

    def __enter__(self) -> "_StopOnSignal":
        import signal

        from ..check.explore import stop_all

        def handler(signum, frame):  # noqa: ANN001
            self.fired = True
            stop_all()  # the check in flight skips the rest of its family's explorations
            raise KeyboardInterrupt

        for sig in (signal.SIGTERM, signal.SIGINT):
            try:
                self.old[sig] = signal.signal(sig, handler)
            except ValueError:  # not the main thread
                pass
        return self

    def __exit__(self, *exc) -> None:
        import signal

        from ..check.explore import clear_stop_all

        clear_stop_all()
        for sig, h in self.old.items():
            signal.signal(sig, h)
