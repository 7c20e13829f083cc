"""The ``kverify`` command line: parses arguments, calls one library function, picks a reporter.

Each subcommand lives in a module ``kverify/cli/cmd_<name>.py`` defining ``NAME``, ``HELP``,
``add_arguments(parser)`` and ``run(args) -> int``; heavy imports happen inside ``run`` so that
``kverify --help`` stays fast. Every command exits 0 on success, 2 on bad input with one line
``error: FILE: field: problem`` on stderr, and never prints a traceback (``KVERIFY_DEBUG=1``
shows one for internal errors). The exit statuses (:mod:`kverify.errors`): 0 success, 1 failure
(counterexample, failed search, no reproduction, a run stuck/unstable/with a collision), 2 bad
input, 3 incomplete (a budget ran out), 130 interrupted.
"""

from __future__ import annotations

import argparse
import importlib
import os
import pkgutil
import sys
from typing import NoReturn, Sequence

from .. import __version__
from ..errors import InputError, KverifyError

__all__ = ["main", "build_parser"]

_ORDER = ["show", "plot", "symmetry", "view", "classify", "enumerate", "simulate", "replay",
          "check", "search", "proofs"]


def _command_modules() -> list:
    names = [m.name[4:] for m in pkgutil.iter_modules(__path__) if m.name.startswith("cmd_")]
    names.sort(key=lambda n: (_ORDER.index(n) if n in _ORDER else len(_ORDER), n))
    return [importlib.import_module(f"{__name__}.cmd_{n}") for n in names]


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:  # one line, exit 2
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
        from ._common import EXIT_HELP

        p = sub.add_parser(mod.NAME, help=mod.HELP, description=getattr(mod, "DESCRIPTION",
                                                                         mod.HELP),
                           epilog=getattr(mod, "EPILOG", EXIT_HELP))
        mod.add_arguments(p)
        p.set_defaults(_run=mod.run)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "_run", None):
        parser.print_help()
        return 0
    try:
        return int(args._run(args) or 0)
    except InputError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return 0
    except KverifyError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    except Exception as e:  # noqa: BLE001 - last line of defence: never a traceback
        if os.environ.get("KVERIFY_DEBUG"):
            raise
        print(f"internal error: {type(e).__name__}: {e} (set KVERIFY_DEBUG=1 for a traceback)",
              file=sys.stderr)
        return 1


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
