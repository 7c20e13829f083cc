"""Helpers shared by the subcommands: loading configurations, printing JSON or text."""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any, Callable

__all__ = ["add_config_arg", "add_json_arg", "load_config", "emit", "nonneg_int",
           "add_reading_arg", "parse_readings"]


def add_config_arg(p: argparse.ArgumentParser) -> None:
    p.add_argument("config", metavar="CONFIG", help="configuration file (JSON, see README)")


def add_json_arg(p: argparse.ArgumentParser) -> None:
    p.add_argument("--json", action="store_true", help="print machine-readable JSON")


def load_config(path: str):
    from ..fileformat import load

    return load(path)


def emit(args: argparse.Namespace, data: Any, text: Callable[[Any], str]) -> None:
    """Print ``data`` as JSON with ``--json``, else the human-readable ``text(data)``."""
    if getattr(args, "json", False):
        json.dump(data, sys.stdout, indent=2)
        sys.stdout.write("\n")
    else:
        sys.stdout.write(text(data).rstrip("\n") + "\n")


def nonneg_int(text: str) -> int:
    """argparse type: an integer >= 0 (argparse turns the error into one line, exit 2)."""
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not an integer: {text!r}") from None
    if v < 0:
        raise argparse.ArgumentTypeError(f"must be >= 0, got {v}")
    return v


def add_reading_arg(p: argparse.ArgumentParser) -> None:
    """``--reading NAME=VALUE`` (repeatable): a named reading of an ambiguous passage."""
    if any("--reading" in a.option_strings for a in p._actions):
        return  # already added (another helper's overlay)
    p.add_argument("--reading", action="append", metavar="NAME=VALUE", default=None,
                   help="choose a reading of an ambiguous passage (repeatable; "
                        "docs/interpretations.md; `kverify proofs --list-readings`)")


def parse_readings(args: argparse.Namespace):
    """The :class:`kverify.readings.Readings` of ``--reading`` (every reading registered)."""
    import kverify.algorithms  # noqa: F401  (registers the algorithms' readings)
    from ..readings import Readings

    return Readings.parse(getattr(args, "reading", None))
