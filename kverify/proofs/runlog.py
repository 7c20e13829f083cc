"""The per-class result log of a grid family: long ``kverify proofs --run`` runs resume.

A Chapter 3 grid family is hundreds of explorations (the AlgoSurplus family: 756 classes per
scheduler); ``kverify proofs --run`` saves a claim only when all its checks are done, so a run cut
by a kill, a crash or the end of a session used to lose every class it had decided. Each decided
exploration is now appended to a log as soon as it is known, and the next run with the same code
and the same budget reads it back instead of exploring again.

**When a stored result is used.** The log's file is named by

* the *code fingerprint*: the SHA-256 of every ``.py`` file of the installed ``kverify`` package
  (path and bytes), so any change of the code starts a new log;
* the family (its label: grid, n, m, k, algorithm, scheduler, readings) and the budget of one
  exploration (seconds and states).

Only decided results are used again (``verified`` or ``counterexample``): an incomplete
exploration (a budget ran out, perhaps because the machine was loaded) is run again.

**Format.** One JSON object per line, ``{"name": class, "outcome": ..., "reason": ...,
"properties": {...}, "bound": {...}, "states": N}``, each line written whole, flushed and
fsynced; a line that does not parse (a write cut by a kill) is ignored, as is any line whose
class or outcome is not a string. The files live in ``kverify-out/proofs-log/`` of the checkout
(never committed); deleting them only costs time. Nothing in them is executed: they are read as
data, and a stored result only stands in for an exploration of the same named class.

Examples
--------
>>> import tempfile
>>> d = tempfile.mkdtemp()
>>> log = ResultLog(d, {"family": "f", "timeout": 60})
>>> log.append("c0.0", {"outcome": "verified", "reason": "", "properties": {}, "bound": {},
...                     "states": 3})
>>> log.append("c0.1", {"outcome": "incomplete", "reason": "timeout", "properties": {},
...                     "bound": {}, "states": 9})
>>> sorted(ResultLog(d, {"family": "f", "timeout": 60}).decided())
['c0.0']
>>> ResultLog(d, {"family": "f", "timeout": 120}).decided()
{}
"""

from __future__ import annotations

import hashlib
import json
import os
from typing import Any

__all__ = ["ResultLog", "code_fingerprint", "DECIDED"]

DECIDED = ("verified", "counterexample")
"""The outcomes a later run takes from the log (an incomplete one is explored again)."""

_FINGERPRINT: list[str] = []


def code_fingerprint() -> str:
    """SHA-256 (hex, 16 digits) of every ``.py`` file of the ``kverify`` package, path and bytes
    (computed once per process)."""
    if not _FINGERPRINT:
        base = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
        h = hashlib.sha256()
        for d, dirs, files in os.walk(base):
            dirs[:] = sorted(x for x in dirs if x != "__pycache__")
            for f in sorted(files):
                if f.endswith(".py"):
                    p = os.path.join(d, f)
                    h.update(os.path.relpath(p, base).encode())
                    with open(p, "rb") as fh:
                        h.update(hashlib.sha256(fh.read()).digest())
        _FINGERPRINT.append(h.hexdigest()[:16])
    return _FINGERPRINT[0]


class ResultLog:
    """The result log of one family under one budget, in ``directory``."""

    def __init__(self, directory: str, key: dict[str, Any]) -> None:
        k = json.dumps(key, sort_keys=True, default=str)
        self.key = key
        self.path = os.path.join(directory, code_fingerprint(),
                                 hashlib.sha256(k.encode()).hexdigest()[:20] + ".jsonl")

    def decided(self) -> dict[str, dict]:
        """class name -> its stored record, for the decided ones (the last line of a class wins)."""
        out: dict[str, dict] = {}
        try:
            fh = open(self.path, encoding="utf-8")
        except OSError:
            return out
        with fh:
            for line in fh:
                try:
                    rec = json.loads(line)
                except ValueError:
                    continue                    # a line cut by a kill
                if not isinstance(rec, dict) or not isinstance(rec.get("name"), str):
                    continue
                if rec.get("outcome") in DECIDED:
                    out[rec["name"]] = rec
                else:
                    out.pop(rec["name"], None)
        return out

    def append(self, name: str, record: dict[str, Any]) -> None:
        """Append one class's record (a whole line, flushed and fsynced)."""
        os.makedirs(os.path.dirname(self.path), exist_ok=True)
        if not os.path.exists(self.path + ".key"):          # what the log is of (for people)
            from ..fileformat import write_json_atomic

            write_json_atomic(self.path + ".key", {**self.key, "code": code_fingerprint()})
        line = json.dumps({"name": name, **record}, sort_keys=True, default=str) + "\n"
        with open(self.path, "a", encoding="utf-8") as fh:
            fh.write(line)
            fh.flush()
            os.fsync(fh.fileno())
