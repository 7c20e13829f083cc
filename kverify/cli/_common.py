"""Helpers shared by the subcommands: loading configurations, printing JSON or text."""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any, Callable

__all__ = ["add_config_arg", "add_json_arg", "load_config", "emit", "nonneg_int",
           "check_output_file", "check_output_dir", "jobs_arg"]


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
    if len(text) > 20:
        raise argparse.ArgumentTypeError(f"not a small integer: {text[:20]!r}...")
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not an integer: {text!r}") from None
    if v < 0:
        raise argparse.ArgumentTypeError(f"must be >= 0, got {v}")
    return v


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
