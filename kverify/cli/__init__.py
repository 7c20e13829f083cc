"""The ``kverify`` command line: parses arguments, calls one library function, picks a reporter.

Each subcommand lives in a module ``kverify/cli/cmd_<name>.py`` defining ``NAME``, ``HELP``,
``add_arguments(parser)`` and ``run(args) -> int``; heavy imports happen inside ``run`` so that
``kverify --help`` stays fast. Every command exits 0 on success, 2 on bad input with one line
``error: FILE: field: problem`` on stderr, and never prints a traceback (``KVERIFY_DEBUG=1``
shows one for internal errors). The exit statuses (:mod:`kverify.errors`): 0 success, 1 failure
(counterexample, failed search, no reproduction, a run stuck/unstable/with a collision), 2 bad
input, 3 incomplete (a budget ran out), 130 interrupted. With ``--json`` an error is also a JSON
object on stdout (``{"error": {...}, "exit": N}``, :func:`kverify.cli._common.json_error`), so a
script reading stdout always gets JSON. ``--help`` shows every option's default.
"""

from __future__ import annotations

import argparse
import importlib
import os
import pkgutil
import sys
from typing import NoReturn, Sequence

from .._version import __version__
from ..errors import InputError, KverifyError
from ._common import EXIT_HELP, HelpFormatter, json_error, wants_json

__all__ = ["main", "build_parser"]

_ORDER = ["show", "plot", "symmetry", "view", "classify", "enumerate", "simulate", "replay",
          "check", "search", "proofs"]


def _command_modules() -> list:
    names = [m.name[4:] for m in pkgutil.iter_modules(__path__) if m.name.startswith("cmd_")]
    names.sort(key=lambda n: (_ORDER.index(n) if n in _ORDER else len(_ORDER), n))
    return [importlib.import_module(f"{__name__}.cmd_{n}") for n in names]


class _Parser(argparse.ArgumentParser):
    json_errors = False

    def error(self, message: str) -> NoReturn:  # one line, exit 2
        if _Parser.json_errors:
            json_error("usage", f"{self.prog}: {message}", 2)
        self.exit(2, f"error: {self.prog}: {message}\n")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="kverify", description=(
        "Exact verification toolkit for k-circle formation by mobile robots: classify "
        "configurations under every model of the thesis, compute exact symmetry, run and "
        "model-check the algorithms, enumerate small instances, search for counterexamples."),
        epilog="Run 'kverify COMMAND --help' for the options of a command. Exit status of every "
               "command: 0 success (verified, final and stable, reproduced), 1 failure (a "
               "counterexample, a failed search, a replay that does not reproduce, a simulation "
               "that ends stuck, unstable or with a collision), 2 bad input, 3 incomplete (a "
               "budget ran out), 130 interrupted.")
    parser.add_argument("--version", action="version", version=f"kverify {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for mod in _command_modules():
        p = sub.add_parser(mod.NAME, help=mod.HELP, formatter_class=HelpFormatter,
                           description=getattr(mod, "DESCRIPTION", mod.HELP),
                           epilog=getattr(mod, "EPILOG", EXIT_HELP))
        mod.add_arguments(p)
        for action in p._actions:   # an option without help text still shows its default
            if action.help is None and action.default not in (None, False, argparse.SUPPRESS):
                action.help = "default: %(default)s"
        p.set_defaults(_run=mod.run)
    return parser


def _sigterm(signum, frame):  # noqa: ANN001 - SIGTERM ends a run like Ctrl-C: exit 130
    raise KeyboardInterrupt


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    as_json = wants_json(argv)
    _Parser.json_errors = as_json
    try:
        args = parser.parse_args(argv)
    except SystemExit as e:  # argparse: --help, --version (0) or a bad option (2, one line)
        return int(e.code or 0) if not isinstance(e.code, str) else 2
    finally:
        _Parser.json_errors = False
    if not getattr(args, "_run", None):
        parser.print_help()
        return 0
    # the command line as parsed (``sys.argv[1:]`` when run as a program, the list given
    # otherwise): what a command records as ``found_by`` / ``argv``, never ``sys.argv``
    args._argv = list(sys.argv[1:] if argv is None else argv)
    import signal
    import threading

    old = None
    if threading.current_thread() is threading.main_thread():
        old = signal.signal(signal.SIGTERM, _sigterm)
    try:
        return int(args._run(args) or 0)
    except InputError as e:
        print(f"error: {_one_line(str(e))}", file=sys.stderr)
        if as_json:
            json_error("input", str(e), 2, e)
        return 2
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except RecursionError:
        print("error: input nested too deeply", file=sys.stderr)
        return 2
    except MemoryError:
        print("error: out of memory (see the limits in the README)", file=sys.stderr)
        return 1
    except BrokenPipeError:
        return 0
    except KverifyError as e:
        print(f"error: {_one_line(str(e))}", file=sys.stderr)
        if as_json:
            json_error("error", str(e), 1)
        return 1
    except Exception as e:  # noqa: BLE001 - last line of defence: never a traceback
        if os.environ.get("KVERIFY_DEBUG"):
            raise
        print(f"internal error: {type(e).__name__}: {_one_line(str(e))} (set KVERIFY_DEBUG=1 "
              f"for a traceback)", file=sys.stderr)
        return 1
    finally:
        if old is not None:
            signal.signal(signal.SIGTERM, old)


def _one_line(text: str, limit: int = 500) -> str:
    """A message on one line, at most ``limit`` characters (hostile input can be long)."""
    text = " ".join(text.split())
    return text if len(text) <= limit else text[:limit - 3] + "..."


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
