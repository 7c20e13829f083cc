"""Helpers shared by the subcommands: loading configurations, printing JSON or text."""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any, Callable

__all__ = ["add_config_arg", "add_json_arg", "load_config", "emit", "nonneg_int", "EXIT_HELP",
           "add_model_args", "model_from_args", "readings_from_args"]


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


EXIT_HELP = ("exit status: 0 success (verified / final and stable / reproduced), 1 failure "
             "(a counterexample, a failed search, a replay that does not reproduce, a run that "
             "ends stuck, unstable or with a collision), 2 bad input, 3 incomplete (a budget ran "
             "out), 130 interrupted")
"""The exit statuses every command documents in its ``--help`` epilog (README, "Exit status")."""


def add_model_args(p: argparse.ArgumentParser, legacy: bool = False) -> None:
    """``--model KEY``, ``--force`` and ``--reading NAME=VALUE`` (simulate, check).

    With ``legacy``, the older per-capability flags stay as shorthands for a model key
    (``--fat`` is ``fat-one-axis``, ``--agreement no-axis`` is ``no-axis``, ...).
    """
    from ..models.registry import MODEL_KEYS

    p.add_argument("--model", metavar="KEY", default=None,
                   help="robot model: " + ", ".join(MODEL_KEYS) + " (default one-axis); fixes "
                        "visibility, lights, fat robots, frames, rho, the goal test and the "
                        "impossibility criterion")
    p.add_argument("--force", action="store_true",
                   help="run an algorithm under a model it does not declare (the report says "
                        "so); without it that is refused with exit 2")
    p.add_argument("--reading", action="append", default=[], metavar="NAME=VALUE",
                   help="choose a reading of an ambiguous passage (docs/interpretations.md); "
                        "repeatable; recorded in traces")
    if legacy:
        g = p.add_argument_group("shorthands for --model (older flags)")
        g.add_argument("--agreement", default=None, choices=["one-axis", "no-axis"])
        g.add_argument("--visibility", default=None, choices=["unlimited", "obstructed"])
        g.add_argument("--zero-knowledge", action="store_true",
                       help="obstructed visibility also hides fixed points (Section 5.2)")
        g.add_argument("--lights", action="store_true", help="robots carry visible colours")
        g.add_argument("--fat", action="store_true", help="robots are unit disks (Section 6.2)")


def model_from_args(args: argparse.Namespace):
    """The :class:`~kverify.models.spec.ModelSpec` of ``--model`` (or of the shorthand flags)."""
    from ..errors import InputError
    from ..models.spec import legacy_model, model_spec

    flags = {}
    if getattr(args, "agreement", None):
        flags["agreement"] = args.agreement
    if getattr(args, "visibility", None):
        flags["visibility"] = args.visibility
    if getattr(args, "zero_knowledge", False):
        flags["knowledge"] = "zero"
    if getattr(args, "lights", False):
        flags["lights"] = True
    if getattr(args, "fat", False):
        flags["fat"] = True
    if args.model is not None:
        spec = model_spec(args.model)
        if flags and legacy_model(flags).key != spec.key:
            raise InputError(None, "--model", f"{spec.key} contradicts "
                             + ", ".join(f"--{k.replace('_', '-')}" for k in flags))
        return spec
    if flags:
        if flags.get("knowledge") == "zero":
            flags.setdefault("visibility", "obstructed")
        if flags.get("visibility") == "obstructed" or flags.get("lights"):
            flags.setdefault("agreement", "no-axis")   # the opaque models are disoriented
        if flags.get("fat") and flags.get("visibility") == "obstructed":
            flags.setdefault("knowledge", "zero")      # fat-opaque
        try:
            return legacy_model(flags)
        except InputError as e:
            raise InputError(None, "--model", e.problem + " (use --model KEY)") from None
    return model_spec("one-axis")


def readings_from_args(args: argparse.Namespace):
    """The :class:`~kverify.readings.Readings` of ``--reading NAME=VALUE`` (after the modules
    that register readings are imported)."""
    import kverify.algorithms  # noqa: F401  (registers the algorithms' readings)
    from ..readings import Readings

    return Readings.parse(getattr(args, "reading", None) or [])
