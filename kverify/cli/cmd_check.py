"""``kverify check CONFIG --algorithm KEY``: bounded model checking over the engine's semantics.

Explores every schedule, non-rigid stop (the engine's finite family), local frame and plan
choice up to the bounds, with and without symmetry reduction, and reports ``verified`` (within
the stated bound), ``counterexample`` (written to ``--out`` as a trace ``kverify replay``
re-runs, a plot and a finding record) or ``incomplete`` (a budget ran out: never verified).
``--enumerate`` checks every class of a small grid (batch mode, ``--jobs`` or ``--dask``).

``--model KEY`` picks the robot model (frames, visibility, lights, fat robots, the goal test and
the solvability criterion); an algorithm is refused under a model it does not declare unless
``--force``.

Exit status: 0 verified, 1 counterexample, 2 bad input, 3 incomplete (a budget ran out), 130
interrupted (Ctrl-C or SIGTERM; what was established is printed and saved). With
``--enumerate``: 1 when some instance has a counterexample, else 3 when some is incomplete.

Examples
--------
``kverify check examples/two-fixed-points.json --algorithm one-axis --scheduler fsync --depth 3``
"""

from __future__ import annotations

import argparse
import os
import sys
from typing import Any

from ._common import (EXIT_HELP, add_json_arg, add_model_args, emit, jobs_arg, model_from_args,
                      nonneg_int, readings_from_args, seconds_arg)

NAME = "check"
HELP = "bounded model checking of an algorithm on a configuration (or a grid of them)"
EPILOG = (EXIT_HELP + "; for check: 0 verified within the bound, 1 counterexample, 3 "
          "incomplete")

DEFAULT_OUT = "kverify-out/check"
"""Where counterexamples go without ``--out`` (never ``counterexamples/``: that folder holds the
repository's committed findings, written only when asked for with ``--out``)."""



def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("config", metavar="CONFIG", nargs="?", help="configuration file (JSON)")
    p.add_argument("--algorithm", required=True, metavar="KEY",
                   help="registry key (one-axis, surplus, slack, kepf, ...) or "
                        "package.module:function")
    p.add_argument("--scheduler", choices=["fsync", "ssync", "async"], default=None,
                   help="scheduler (default: async; ssync with --symmetric-adversary, which "
                        "refuses any other)")
    p.add_argument("--depth", type=nonneg_int, metavar="D", help="depth bound (actions)")
    p.add_argument("--max-states", type=nonneg_int, metavar="N", help="state budget per run")
    p.add_argument("--timeout", type=seconds_arg, metavar="S",
                   help="time budget of the whole check in seconds (both runs together)")
    p.add_argument("--clock", choices=["wall", "cpu"], default="wall",
                   help="what --timeout counts: wall-clock seconds, or CPU seconds of the "
                        "process (a loaded machine does not shorten a CPU budget)")
    p.add_argument("--max-memory", type=nonneg_int, metavar="MB",
                   help="stop as incomplete once the peak resident memory exceeds MB MiB")
    p.add_argument("--symmetric-adversary", action="store_true",
                   help="explore only the mirror-symmetric adversary of Theorem 3.3.1 (an "
                        "SSYNC adversary: implies --scheduler ssync)")
    p.add_argument("--strategy", choices=["bfs", "dfs"], default="bfs")
    p.add_argument("--delta", default="1/10", metavar="Q",
                   help="non-rigid minimum distance (rational, default 1/10)")
    add_model_args(p)
    p.add_argument("--agreement", choices=["one-axis", "no-axis"], default=None,
                   help="shorthand: --agreement no-axis is --model no-axis")
    p.add_argument("--frames", choices=["family", "identity"], default="family",
                   help="branch over the engine's frame family (default) or not")
    p.add_argument("--no-symmetry", action="store_true", help="no symmetry reduction")
    p.add_argument("--no-compare", action="store_true",
                   help="skip the run without reduction (no unreduced count; termination is "
                        "then decided on the quotient graph, or left unknown where only the "
                        "unreduced run could decide it)")
    p.add_argument("--no-progress-measure", action="store_true",
                   help="do not check the progress measure V_j (per round under FSYNC/SSYNC; "
                        "under ASYNC over each candidate's cycle, whose ghost record then goes, "
                        "so there are fewer states)")
    p.add_argument("--no-solvability", action="store_true",
                   help="do not check 'solvability preserved' (the model's impossibility "
                        "criterion on every C(t): for disoriented models a symmetry group per "
                        "configuration, seconds each with algebraic coordinates)")
    p.add_argument("--safety-only", action="store_true",
                   help="do not check termination (eventually final)")
    p.add_argument("--out", default=DEFAULT_OUT, metavar="DIR",
                   help="folder for counterexample files (trace, picture, finding record); "
                        "relative to the current folder")
    p.add_argument("--no-save", action="store_true", help="do not write counterexample files")
    p.add_argument("--no-write", dest="no_save", action="store_true",
                   help="deprecated alias of --no-save")
    p.add_argument("--save", metavar="FILE", help="also save the JSON result to FILE")
    p.add_argument("--checkpoint", metavar="FILE", default=None,
                   help="checkpoint the search to FILE (atomically, every 20000 new states or "
                        "30 s, and when stopped; kept when a budget stops the run, removed once "
                        "the check is decided). Default: kverify-check-<digest>.ckpt in the "
                        "--out folder, kept only after an interruption or a kill")
    p.add_argument("--checkpoint-every", type=nonneg_int, metavar="N", default=None,
                   help="checkpoint after every N new states (default 20000)")
    p.add_argument("--no-checkpoint", action="store_true", help="do not checkpoint the search")
    p.add_argument("--resume", action="store_true",
                   help="continue from the checkpoint of the same command line (the budgets "
                        "--max-states/--timeout may be raised)")
    p.add_argument("--progress", action="store_true", default=None,
                   help="progress bar on stderr (default: when stderr is a terminal)")
    p.add_argument("--no-progress", dest="progress", action="store_false")
    g = p.add_argument_group("batch mode (--enumerate)")
    g.add_argument("--enumerate", action="store_true",
                   help="check every class of a small grid (see kverify enumerate)")
    g.add_argument("--grid", type=nonneg_int, metavar="S")
    g.add_argument("--robots", type=nonneg_int, metavar="N")
    g.add_argument("--fixed", type=nonneg_int, metavar="M")
    g.add_argument("--k", type=nonneg_int, metavar="K")
    g.add_argument("--lattice", choices=["square", "triangular"], default="square")
    g.add_argument("--symmetric-only", action="store_true")
    g.add_argument("--limit", type=nonneg_int, metavar="L", help="at most L instances")
    g.add_argument("--jobs", type=jobs_arg, default=1, metavar="J",
                   help="local worker processes (0: one per CPU; at most MAX_JOBS = 64)")
    g.add_argument("--spacing", type=nonneg_int, metavar="D", default=1,
                   help="scale the grid by D (fat robots: D >= 2 so that unit disks fit)")
    g.add_argument("--as-placed", action="store_true",
                   help="only the enumerated placement of each class (the y-axis vertical in "
                        "the grid: coordinates stay rational), not every y-axis placement")
    g.add_argument("--dask", metavar="ADDRESS", help="Dask scheduler address")
    add_json_arg(p)


def _kwargs(args: argparse.Namespace) -> dict:
    from ..errors import InputError
    from ..numbers import is_rational, parse_number, sign

    try:
        delta = parse_number(args.delta)
    except Exception as e:  # NumberError (an InputError) or anything the parser raises
        raise InputError(None, "--delta", f"not a number: {args.delta!r} ({e})") from None
    if not is_rational(delta) or sign(delta) <= 0:
        raise InputError(None, "--delta", f"must be a positive rational, got {args.delta!r}")
    return {"model": model_from_args(args), "readings": readings_from_args(args),
            "force": args.force, "delta": delta, "depth": args.depth,
            "max_states": args.max_states, "timeout": args.timeout, "clock": args.clock,
            "max_memory_mb": args.max_memory,
            "symmetry": not args.no_symmetry, "compare": not args.no_compare,
            "liveness": not args.safety_only, "symmetric_adversary": args.symmetric_adversary,
            "strategy": args.strategy, "frames": args.frames,
            "progress_measure": not args.no_progress_measure,
            "solvability": not args.no_solvability}


def run(args: argparse.Namespace) -> int:
    from ..algorithms.registry import resolve_algorithm
    from ..errors import InputError

    # InputError early for an unknown key, or a model the algorithm does not declare
    resolve_algorithm(args.algorithm, model_from_args(args).key, readings_from_args(args),
                      args.force)
    if args.progress is None and args.json:
        args.progress = False      # --json: machine output, no bar
    if args.symmetric_adversary:
        if args.scheduler not in (None, "ssync"):
            raise InputError(None, "--scheduler", (
                f"--symmetric-adversary is the SSYNC mirror adversary of Theorem 3.3.1; "
                f"it cannot run under {args.scheduler} (pass --scheduler ssync or omit it)"))
        if args.scheduler is None and not args.json:
            print("note: --symmetric-adversary runs under SSYNC (Theorem 3.3.1)",
                  file=sys.stderr)
        args.scheduler = "ssync"
    elif args.scheduler is None:
        args.scheduler = "async"
    from ._common import check_output_dir, check_output_file

    if not args.no_save or not (args.no_checkpoint or args.checkpoint):
        check_output_dir(args.out, "--out")  # before the work (it also holds the checkpoint)
    check_output_file(args.save, "--save")
    check_output_file(args.checkpoint, "--checkpoint")
    if args.enumerate:
        return _run_batch(args)
    if args.config is None:
        raise InputError(None, "CONFIG", "a configuration file is required (or --enumerate)")
    return _run_single(args)


def _found_by(args: argparse.Namespace) -> str:
    argv = getattr(args, "_argv", None)
    return "kverify " + " ".join(argv) if argv and argv[0] == "check" else \
        f"kverify check {args.config} --algorithm {args.algorithm} --scheduler {args.scheduler}"


def _run_single(args: argparse.Namespace) -> int:
    from ..check.counterexample import write_counterexample
    from ..check.decide import check_instance
    from ..errors import InputError
    from ._common import load_config

    config = load_config(args.config)
    kw = _kwargs(args)
    ckpt: str | None = None if args.no_checkpoint else (
        args.checkpoint or _default_checkpoint(config, args))
    if args.resume and ckpt is None:
        raise InputError(None, "--resume", "needs a checkpoint (not with --no-checkpoint)")
    if args.resume and ckpt is not None and not os.path.exists(ckpt):
        raise InputError(ckpt, "--resume", "no checkpoint to resume from")
    with _Interrupts() as intr, _Bar(args.progress) as bar:
        res = check_instance(config, args.algorithm, args.scheduler, progress=bar.update,
                             should_stop=intr.stopped, checkpoint=ckpt, resume=args.resume,
                             checkpoint_every=args.checkpoint_every or None, **kw)
    if res.counterexample is not None and not args.no_save:
        from ..plot.trace_plot import plot_trace

        plugin = args.algorithm if ":" in args.algorithm else None   # named by the user
        def plotter(trace: dict, path: str) -> None:
            # the picture only: a coordinate a trace file may not carry (more square roots
            # than limits.MAX_TRACE_RADICALS, decoded as file content) skips the PNG, not the
            # trace and its finding (issue 14: o2-phase4-k2's z_iq has 7)
            try:
                plot_trace(trace, path, plugin=plugin)
            except ValueError as exc:
                print(f"{path}: plot skipped: {exc}", file=sys.stderr)

        res.counterexample_file = write_counterexample(res, args.out, _found_by(args),
                                                       plotter=plotter)
    data = res.to_json()
    data["instance"]["file"] = args.config
    interrupted = intr.fired or res.outcome == "incomplete" and "interrupted" in res.reason
    code = check_exit(res.outcome, interrupted)
    data["exit_code"] = code
    if (ckpt is not None and args.checkpoint is None and not interrupted
            and os.path.exists(ckpt)):
        os.unlink(ckpt)  # the default checkpoint outlives only an interrupted (or killed) run
    if ckpt is not None and os.path.exists(ckpt):
        data["checkpoint"] = ckpt
        print(f"checkpoint: {ckpt} (continue with the same command and --resume)",
              file=sys.stderr)
    _save(args, data, interrupted)
    emit(args, data, _text)
    return code


def check_exit(outcome: str, interrupted: bool = False) -> int:
    """Exit status of a check: verified 0, counterexample 1, incomplete 3, interrupted 130
    (a counterexample found before the interruption still exits 1)."""
    from ..errors import EXIT_FAILURE, EXIT_INCOMPLETE, EXIT_INTERRUPTED, EXIT_OK

    if outcome == "counterexample":
        return EXIT_FAILURE
    if interrupted:
        return EXIT_INTERRUPTED
    return EXIT_OK if outcome == "verified" else EXIT_INCOMPLETE


def _default_checkpoint(config: Any, args: argparse.Namespace) -> str:
    import hashlib

    from ..fileformat import dumps

    text = "|".join([dumps(config), args.algorithm, args.scheduler, str(args.depth),
                     args.delta, model_from_args(args).key, args.frames, args.strategy,
                     repr(sorted(readings_from_args(args).to_dict().items())), str(args.force),
                     str(args.no_symmetry), str(args.no_compare), str(args.safety_only),
                     str(args.symmetric_adversary), str(args.no_progress_measure)])
    name = f"kverify-check-{hashlib.sha256(text.encode()).hexdigest()[:12]}.ckpt"
    return os.path.join(args.out, name)  # with the run's other outputs, not the working folder


def _save(args: argparse.Namespace, data: dict, interrupted: bool) -> None:
    from ..fileformat import write_json_atomic

    path = args.save
    if path:
        write_json_atomic(path, data)
        print(f"saved: {path}", file=sys.stderr)


def _run_batch(args: argparse.Namespace) -> int:
    from ..check.batch import check_many, summarize
    from ..errors import InputError

    for name in ("grid", "robots", "fixed", "k"):
        if getattr(args, name) is None:
            raise InputError(None, f"--{name}", "required with --enumerate")
    from ..enumerate.instances import enumerated_instances

    items = list(enumerated_instances(args.lattice, args.grid, args.robots, args.fixed, args.k,
                                      args.symmetric_only, limit=args.limit,
                                      spacing=args.spacing or 1,
                                      orient=not getattr(args, "as_placed", False)))
    kw = _kwargs(args)
    kw.update(algorithm=args.algorithm, scheduler=args.scheduler,
              out=None if args.no_save else args.out,
              found_by=f"kverify check --enumerate --grid {args.grid} --robots {args.robots} "
                       f"--fixed {args.fixed} --k {args.k} --spacing {args.spacing} "
                       + ("--as-placed " if getattr(args, "as_placed", False) else "")
                       + (f"--model {args.model} " if getattr(args, "model", None) else "")
                       + f"--algorithm {args.algorithm} "
                       f"--scheduler {args.scheduler}")
    done: list = []

    def step(rec: dict) -> None:
        done.append(rec)
        bar.update("batch", {"states": 1})
        if intr.fired:   # SIGTERM: stop after the instance in flight (bounded by its budget)
            raise KeyboardInterrupt

    interrupted = False
    with _Interrupts() as intr, _Bar(args.progress, total=len(items)) as bar:
        from ..util import clamp_jobs

        jobs = clamp_jobs(args.jobs)
        try:
            records = check_many(items, kw, jobs=jobs, dask_address=args.dask, progress=step)
        except KeyboardInterrupt:  # keep and report the instances already checked
            records, interrupted = done, True
    data: dict[str, Any] = {"summary": summarize(records), "instances": records}
    if interrupted:
        data["summary"]["interrupted"] = f"{len(records)} of {len(items)} instances checked"
    outcomes = {r.get("outcome") for r in records}
    worst = ("counterexample" if "counterexample" in outcomes else
             "incomplete" if (outcomes - {"verified"}) or not records else "verified")
    code = check_exit(worst, interrupted)
    data["summary"]["outcome"], data["exit_code"] = worst, code
    _save(args, data, interrupted)
    emit(args, data, _batch_text)
    return code


class _Interrupts:
    """SIGTERM (and Ctrl-C, caught by the explorer) stop the run; what it established is kept."""

    def __init__(self) -> None:
        self.fired: bool = False
        self.old: Any = None

    def stopped(self) -> bool:
        return self.fired

    def __enter__(self) -> "_Interrupts":
        import signal

        def handler(signum, frame):  # noqa: ANN001
            self.fired = True

        try:
            self.old = signal.signal(signal.SIGTERM, handler)
        except ValueError:  # not the main thread
            self.old = None
        return self

    def __exit__(self, *exc) -> None:
        import signal

        if self.old is not None:
            signal.signal(signal.SIGTERM, self.old)


class _Bar:
    """A tqdm progress bar on stderr (only with --progress)."""

    def __init__(self, on: bool | None, total: int | None = None) -> None:
        if on is None:
            on = sys.stderr.isatty()
        self.on, self.total, self.bar, self.run = on, total, None, None

    def __enter__(self) -> "_Bar":
        if self.on:
            from tqdm import tqdm

            self.bar = tqdm(total=self.total,
                            unit=" states" if self.total is None else " instances",
                            desc="check", file=sys.stderr, dynamic_ncols=True)
        return self

    def update(self, run: str, d: dict) -> None:
        if self.bar is None:
            return
        if self.total is not None:
            self.bar.update(1)
            return
        if run != self.run:
            self.run = run
            self.bar.reset()
            self.bar.set_description_str(f"check ({run} run)")
        self.bar.n = d.get("states", 0)
        self.bar.set_postfix(depth=d.get("depth"), refresh=False)
        self.bar.refresh()

    def __exit__(self, *exc) -> None:
        if self.bar is not None:
            self.bar.close()


def _text(d: dict) -> str:
    inst = d["instance"]
    b = d["bound"]
    lines = [f"{inst['algorithm']} / {inst['scheduler']} on {inst.get('file') or inst['name']} "
             f"(n={inst['n']}, m={inst['m']}, k={inst['k']}, adversary: {inst['adversary']}, "
             f"model: {inst.get('model')}, goal: {inst.get('goal')})"
             + ("\nFORCED: the algorithm does not declare this model" if inst.get("forced")
                else ""),
             f"outcome: {d['outcome'].upper()}"
             + (f" within depth {b['depth']}" if b.get("depth") is not None
                and d["outcome"] == "verified" else "")
             + (" (exhaustive)" if b.get("exhaustive") else ""),
             f"states: {d['states']} (with symmetry reduction), "
             + (f"{d['states_without_reduction']} without" if d["states_without_reduction"]
                is not None else
                f"at least {d['states_without_reduction_at_least']} without (stopped)"
                if d.get("states_without_reduction_at_least") is not None
                else "not counted without")]
    if d.get("reason"):
        lines.append(f"reason: {d['reason']}")
    if b.get("not_checked_on_request"):
        lines.append("not checked (on request): " + ", ".join(b["not_checked_on_request"]))
    for name, st in d["properties"].items():
        lines.append(f"  {st:>20}  {name}")
    if d.get("violation"):
        v = d["violation"]
        lines.append(f"counterexample: {v['kind']} of '{v['property']}' in {v['length']} steps"
                     + (f", cycle from step {v['cycle_start']}" if v["cycle_start"] is not None
                        else ""))
    if d.get("counterexample"):
        lines.append(f"written: {d['counterexample']} (kverify replay "
                     f"{d['counterexample'][:-5]}.trace.json)")
    lines.append(f"time: {d['seconds']} s")
    return "\n".join(lines)


def _batch_text(d: dict) -> str:
    s = d["summary"]
    full = (f"{s['states_without_reduction']} without reduction"
            if s["states_without_reduction"] is not None else
            f"without reduction counted on {s['instances_counted_without_reduction']} of them")
    lines = [f"instances: {s['instances']}, states: {s['states']} ({full}), {s['seconds']} s"]
    for key, n in sorted(s["outcomes"].items()):
        lines.append(f"  {n:>6}  thesis {key.replace('/', ' -> check ')}")
    for c in s["counterexamples"][:20]:
        lines.append(f"  counterexample: {c['name']}: {c['kind']} of '{c['property']}' "
                     f"({c['length']} steps; thesis says {c['thesis']})")
    return "\n".join(lines)
