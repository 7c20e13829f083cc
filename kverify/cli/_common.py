"""Helpers shared by the subcommands: loading configurations, printing JSON or text."""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any, Callable, Sequence

__all__ = ["add_config_arg", "add_json_arg", "load_config", "emit", "nonneg_int", "EXIT_HELP",
           "add_model_args", "model_from_args", "readings_from_args", "HelpFormatter",
           "DEFAULT_MAX_EXAMPLES", "json_error", "wants_json", "add_progress_args", "progress_on",
           "Progress", "check_output_file", "check_output_dir", "jobs_arg", "add_reading_arg"]

DEFAULT_MAX_EXAMPLES = 200
"""Hypothesis examples per property, the same for ``search`` and ``proofs --run``."""


class HelpFormatter(argparse.ArgumentDefaultsHelpFormatter):
    """Shows ``(default: X)`` after every option that has a meaningful default (not for flags
    that are off, options without a default, or help that already names its default)."""

    def _get_help_string(self, action: argparse.Action) -> str:
        text = action.help or ""
        d = action.default
        if (d is None or d is False or d is argparse.SUPPRESS or "default" in text.lower()
                or isinstance(action, (argparse._StoreTrueAction, argparse._StoreConstAction,
                                       argparse._HelpAction, argparse._VersionAction))
                or (not action.option_strings and action.nargs is None)):
            return text
        return text + " (default: %(default)s)"


def wants_json(argv: "Sequence[str] | None") -> bool:
    """Did the command line ask for ``--json``?"""
    return "--json" in (sys.argv[1:] if argv is None else list(argv))


def json_error(kind: str, message: str, code: int, error: Any = None) -> None:
    """Print the JSON error object of a failed ``--json`` command on stdout.

    ``{"error": {"kind", "message", "file", "field", "problem"}, "exit": code}``; the one-line
    message on stderr is printed as well, by the caller.
    """
    e: dict[str, Any] = {"kind": kind, "message": message}
    for key in ("file", "field", "problem"):
        if error is not None and hasattr(error, key):
            e[key] = getattr(error, key)
    json.dump({"error": e, "exit": code}, sys.stdout, indent=2)
    sys.stdout.write("\n")


def add_config_arg(p: argparse.ArgumentParser) -> None:
    p.add_argument("config", metavar="CONFIG",
                   help="configuration file (JSON, see README), or example:NAME for a shipped "
                        "example (example:fig3.17A; an unknown NAME lists them)")


EXAMPLE_PREFIX = "example:"


def examples_dir() -> str:
    """The shipped examples (``kverify/examples``: the repository's ``examples/``)."""
    import os

    return os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "examples")


def example_names() -> list[str]:
    """The names ``example:NAME`` accepts (thesis figures first)."""
    import glob
    import os

    d = examples_dir()
    out = [os.path.splitext(os.path.basename(p))[0]
           for p in sorted(glob.glob(os.path.join(d, "thesis", "*.json")))]
    out += [os.path.splitext(os.path.basename(p))[0]
            for p in sorted(glob.glob(os.path.join(d, "*.json")))]
    return out


def resolve_config(path: str) -> str:
    """``example:NAME`` -> the shipped file; anything else unchanged."""
    import os

    from ..errors import InputError

    if not path.startswith(EXAMPLE_PREFIX):
        return path
    name = path[len(EXAMPLE_PREFIX):]
    names = example_names()
    if name not in names:
        raise InputError(path, None, "unknown example; choose from " + ", ".join(names))
    d = examples_dir()
    for cand in (os.path.join(d, "thesis", f"{name}.json"), os.path.join(d, f"{name}.json")):
        if os.path.isfile(cand):
            return cand
    raise InputError(path, None, "example file missing from the installation")


def add_json_arg(p: argparse.ArgumentParser) -> None:
    p.add_argument("--json", action="store_true", help="print machine-readable JSON")


def load_config(path: str):
    """Load a configuration file or a shipped ``example:NAME``."""
    from ..fileformat import load

    return load(resolve_config(path))


def emit(args: argparse.Namespace, data: Any, text: Callable[[Any], str]) -> None:
    """Print ``data`` as JSON with ``--json``, else the human-readable ``text(data)``."""
    if getattr(args, "json", False):
        json.dump(data, sys.stdout, indent=2)
        sys.stdout.write("\n")
    else:
        sys.stdout.write(text(data).rstrip("\n") + "\n")


def seconds_arg(text: str) -> float:
    """argparse type: a positive number of seconds (a budget: it bounds work, it decides
    nothing), at most :data:`kverify.limits.MAX_SECONDS`."""
    from ..limits import MAX_SECONDS

    if len(text) > 20:
        raise argparse.ArgumentTypeError(f"not a number of seconds: {text[:20]!r}...")
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number of seconds: {text!r}") from None
    if not 0 < v <= MAX_SECONDS:
        raise argparse.ArgumentTypeError(f"must be positive (and at most {MAX_SECONDS} s), "
                                         f"got {text}")
    return v


def nonneg_int(text: str) -> int:
    """argparse type: an integer >= 0 (argparse turns the error into one line, exit 2)."""
    if len(text) > 20:
        raise argparse.ArgumentTypeError(f"not a small integer: {text[:20]!r}...")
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
    from ..models.keys import MODEL_KEYS

    p.add_argument("--model", metavar="KEY", default=None,
                   help="robot model: " + ", ".join(MODEL_KEYS) + " (default one-axis); fixes "
                        "visibility, lights, fat robots, frames, rho, the goal test and the "
                        "impossibility criterion")
    p.add_argument("--force", action="store_true",
                   help="run an algorithm under a model it does not declare (the report says "
                        "so); without it that is refused with exit 2")
    add_reading_arg(p)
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


def add_reading_arg(p: argparse.ArgumentParser) -> None:
    """``--reading NAME=VALUE`` (repeatable): a named reading of an ambiguous passage."""
    if any("--reading" in a.option_strings for a in p._actions):
        return  # already added
    p.add_argument("--reading", action="append", metavar="NAME=VALUE", default=[],
                   help="choose a reading of an ambiguous passage (repeatable; recorded in "
                        "traces; docs/interpretations.md, `kverify proofs --list-readings`)")


def readings_from_args(args: argparse.Namespace):
    """The :class:`~kverify.readings.Readings` of ``--reading NAME=VALUE`` (after the modules
    that register readings are imported)."""
    import kverify.algorithms  # noqa: F401  (registers the algorithms' readings)
    from ..readings import Readings

    return Readings.parse(getattr(args, "reading", None) or [])


def add_progress_args(p: argparse.ArgumentParser) -> None:
    """``--progress`` / ``--no-progress`` (default: a bar when stderr is a terminal and the
    output is not ``--json``)."""
    p.add_argument("--progress", action="store_true", default=None,
                   help="progress bar on stderr (default: when stderr is a terminal and "
                        "without --json)")
    p.add_argument("--no-progress", dest="progress", action="store_false",
                   help="no progress bar")


def progress_on(args: argparse.Namespace) -> bool:
    """Whether to draw a progress bar for ``args`` (see :func:`add_progress_args`)."""
    on = getattr(args, "progress", None)
    if on is None:
        return not getattr(args, "json", False) and sys.stderr.isatty()
    return bool(on)


class Progress:
    """A tqdm bar on stderr, or nothing (``on`` False). ``update(n)`` sets the count."""

    def __init__(self, on: bool, desc: str, unit: str, total: int | None = None) -> None:
        self.bar = None
        if on:
            from tqdm import tqdm

            self.bar = tqdm(total=total, desc=desc, unit=unit, file=sys.stderr,
                            dynamic_ncols=True, leave=False)

    def __enter__(self) -> "Progress":
        return self

    def update(self, n: int, **postfix: Any) -> None:
        if self.bar is None:
            return
        self.bar.n = n
        if postfix:
            self.bar.set_postfix(refresh=False, **postfix)
        self.bar.refresh()

    def set_description(self, text: str) -> None:
        if self.bar is not None:
            self.bar.set_description_str(text)

    def __exit__(self, *exc: Any) -> None:
        if self.bar is not None:
            self.bar.close()


# -- output paths: validated before any work starts (exit 2 at once, not after a long run) ------
def _probe_folder(folder: str, option: str) -> None:
    """InputError unless a file can be created in ``folder`` (or in the nearest existing
    ancestor, when ``folder`` does not exist yet: it will be created)."""
    import os
    import tempfile

    from ..errors import InputError

    probe = os.path.abspath(folder or ".")
    while not os.path.exists(probe):
        parent = os.path.dirname(probe)
        if parent == probe:
            break
        probe = parent
    if not os.path.isdir(probe):
        raise InputError(None, option, f"{probe} is a file, not a folder")
    try:
        fd, tmp = tempfile.mkstemp(prefix=".tmp-probe-", dir=probe)
        os.close(fd)
        os.unlink(tmp)
    except OSError as e:
        raise InputError(None, option, f"cannot write in {probe}: {e.strerror or e}") from None


def check_output_file(path: str | None, option: str, exts: tuple[str, ...] | None = None) -> None:
    """Refuse an output file that cannot be written: a directory, a wrong extension, a parent
    that is a file, a folder without write permission (InputError: exit 2 before the work)."""
    import os

    from ..errors import InputError

    if path is None:
        return
    if not path:
        raise InputError(None, option, "empty file name")
    if exts is not None and os.path.splitext(path)[1].lower() not in exts:
        raise InputError(path, option, f"output must end in {' or '.join(exts)}")
    if os.path.isdir(path):
        raise InputError(path, option, "is a directory, not a file")
    if os.path.exists(path) and not os.path.isfile(path):
        raise InputError(path, option, "exists and is not a regular file")
    _probe_folder(os.path.dirname(os.path.abspath(path)), option)


def check_output_dir(path: str | None, option: str) -> None:
    """Refuse an output folder that is a file or cannot be written (InputError: exit 2)."""
    import os

    from ..errors import InputError

    if path is None:
        return
    if not path:
        raise InputError(None, option, "empty folder name")
    if os.path.exists(path) and not os.path.isdir(path):
        raise InputError(path, option, "is a file, not a folder")
    _probe_folder(path, option)


def jobs_arg(text: str) -> int:
    """argparse type for ``--jobs``: 0 <= J <= MAX_JOBS (kverify.limits)."""
    from ..limits import MAX_JOBS

    v = nonneg_int(text)
    if v > MAX_JOBS:
        raise argparse.ArgumentTypeError(f"at most {MAX_JOBS} worker processes, got {v}")
    return v
