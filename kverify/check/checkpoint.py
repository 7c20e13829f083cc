"""Checkpoints of a model-checking search: written atomically and periodically, resumed safely.

A checkpoint file is one JSON header line (format, fingerprint of the instance, which run, the
number of states) followed by a pickle of the search (the explored graph, the pending queue,
the finished runs). It is written to a temporary file in the same folder, flushed, fsynced and
renamed over the target (a SIGKILL at any moment leaves the previous checkpoint intact), every
:data:`EVERY_STATES` new states or :data:`EVERY_SECONDS` seconds, and once more when a run is
stopped (SIGTERM, Ctrl-C, a budget).

**Safety.** Resuming never runs code named inside the file: the header's fingerprint must equal
the one of the command line's instance (configuration text, algorithm, scheduler, bounds)
*before* anything is unpickled, and the unpickler (:class:`_SafeUnpickler`) resolves only plain
data classes of kverify modules already imported, a few built-in containers and the two
number constructors (gmpy2's ``from_binary``, kverify's ``Alg`` rebuild). It imports nothing:
any other global is refused with an :class:`~kverify.errors.InputError`.

Layer 6 (check).

Examples
--------
>>> import os, tempfile
>>> path = os.path.join(tempfile.mkdtemp(), "c.ckpt")
>>> save_checkpoint(path, "abc", {"run": "reduced", "states": 3, "x": (1, 2)})
>>> load_checkpoint(path, "abc")["x"]
(1, 2)
>>> load_checkpoint(path, "other")
Traceback (most recent call last):
...
kverify.errors.InputError: ...c.ckpt: fingerprint: the checkpoint is of another instance or other options (resume with the same command line, or remove it)
"""

from __future__ import annotations

import builtins
import dataclasses
import enum
import hashlib
import io
import json
import os
import pickle
import sys
import tempfile
from typing import Any

from .._version import __version__
from ..errors import InputError
from ..limits import MAX_CHECKPOINT_BYTES

__all__ = ["FORMAT", "EVERY_STATES", "EVERY_SECONDS", "fingerprint", "save_checkpoint",
           "load_checkpoint", "default_path"]

FORMAT = "kverify-check-checkpoint/1"
EVERY_STATES = 20_000
"""A checkpoint is written after this many new states ..."""
EVERY_SECONDS = 30.0
"""... or after this many seconds since the last one, whichever comes first."""


def fingerprint(instance: dict) -> str:
    """A digest of what determines the explored graph (not the budgets: those may grow)."""
    text = json.dumps({"version": __version__, **instance}, sort_keys=True, default=str)
    return hashlib.sha256(text.encode()).hexdigest()[:24]


def default_path(fp: str) -> str:
    """``kverify-check-<fingerprint>.ckpt`` in the working folder."""
    return f"kverify-check-{fp[:12]}.ckpt"


def save_checkpoint(path: str, fp: str, payload: dict) -> None:
    """Write ``payload`` atomically (temporary file in the same folder, fsync, rename)."""
    folder = os.path.dirname(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)
    header = {"format": FORMAT, "fingerprint": fp, "run": payload.get("run"),
              "states": payload.get("states")}
    fd, tmp = tempfile.mkstemp(prefix=".tmp-ckpt-", dir=folder)
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write((json.dumps(header) + "\n").encode())
            pickle.dump(payload, fh, protocol=4)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def load_checkpoint(path: str, fp: str) -> dict:
    """Read a checkpoint written by :func:`save_checkpoint` for the fingerprint ``fp``."""
    from ..fileformat import read_bounded

    data = read_bounded(path, MAX_CHECKPOINT_BYTES)
    line, sep, body = data.partition(b"\n")
    try:
        header = json.loads(line.decode("utf-8")) if sep else None
    except (UnicodeDecodeError, ValueError):
        header = None
    if not isinstance(header, dict) or header.get("format") != FORMAT:
        raise InputError(path, "format", f"not a kverify check checkpoint (expected {FORMAT!r})")
    if header.get("fingerprint") != fp:
        raise InputError(path, "fingerprint", "the checkpoint is of another instance or other "
                                              "options (resume with the same command line, or "
                                              "remove it)")
    try:
        payload = _SafeUnpickler(io.BytesIO(body)).load()
    except InputError as e:
        raise e.located(file=path) from None
    except Exception as e:  # noqa: BLE001 - truncated or corrupted data
        raise InputError(path, None, f"corrupted checkpoint: {type(e).__name__}") from None
    if not isinstance(payload, dict) or "run" not in payload:
        raise InputError(path, None, "corrupted checkpoint: no run")
    return payload


_BUILTINS = frozenset({"set", "frozenset", "tuple", "list", "dict", "int", "float", "str",
                       "bytes", "bool", "complex", "slice", "range"})
_FUNCTIONS = frozenset({("gmpy2.gmpy2", "from_binary"), ("gmpy2", "from_binary"),
                        ("kverify.numbers.algebraic", "_rebuild"), ("collections", "deque"),
                        ("kverify.geometry.point", "Point")})


class _SafeUnpickler(pickle.Unpickler):
    """Resolves only data classes of already-imported kverify modules and plain containers."""

    def find_class(self, module: str, name: str) -> Any:
        if module == "builtins" and name in _BUILTINS:
            return getattr(builtins, name)
        if (module, name) in _FUNCTIONS and module in sys.modules:
            return getattr(sys.modules[module], name)
        if module.startswith("kverify.") and module in sys.modules and "." not in name:
            obj = getattr(sys.modules[module], name, None)
            if isinstance(obj, type) and not issubclass(obj, BaseException) and (
                    dataclasses.is_dataclass(obj) or issubclass(obj, enum.Enum)):
                return obj
        raise InputError(None, None, f"refused to load {module[:60]}.{name[:60]} from a "
                                     f"checkpoint (only kverify data classes are allowed)")
