"""The chunk log of an enumeration run (format 2): finished chunks as bytes, encoded by the workers.

Issue 17: with the keyed classification a class costs well under a millisecond, and the parent's
serial per-class work (decoding every chunk result, one JSON line per chunk in the log, reading
the log back and encoding one sorted JSON line per class for ``classes.jsonl``, counting every
record) was about a third of a run's CPU seconds. Now the worker that ran a chunk also encodes
it (:func:`entry`): the ``classes.jsonl`` lines of its records (without their ``id``, which
depends on the classes of the chunks before) and the summary counts of the chunk. The parent
appends the bytes to the log as chunks complete, and at the end copies them in chunk order into
``classes.jsonl``, writing each class's ``id`` at the place the entry names
(:func:`class_lines`): no JSON per class in the parent.

An *entry* of ``chunks.log`` is one header line (JSON) and ``bytes`` bytes of class lines::

    {"chunk": 3, "leaves": 12, "classes": 5, "seconds": ..., "cpu_seconds": ...,
     "counts": [[model, class, verdict, agree, count], ...], "by_aut": {"1": 4, "2": 1},
     "disagreements": 0, "classes_with": 0, "findings": [[j, record], ...],
     "cuts": [c_0, ..., c_4], "bytes": B, "crc": C}
    <B bytes: line j is the class's classes.jsonl line without the digits of its id, which
     belong at byte cuts[j] of the line (just after '"id": ')>

``crc`` is the CRC-32 of the ``B`` bytes; :func:`scan` accepts an entry only when its header
parses, its bytes are all there and their CRC matches, and cuts the log before the first entry
that does not (a write interrupted by a kill or a crash), so an interrupted run loses at most the
chunks that were being written. ``findings`` holds the full records of the classes in which some
model disagrees with the obstruction check (``j`` = index in the chunk), from which the parent
writes the findings.

Examples
--------
>>> recs = [{"robots": [[0, 0]], "fixed": [[1, 0]], "aut": 2,
...          "models": {"m": [{"class": "I5", "verdict": "open", "agree": None}]}}]
>>> meta, data = entry({"chunk": 0, "records": recs, "leaves": 1, "seconds": 0.0,
...                     "cpu_seconds": 0.0})
>>> header, blob = split_entry(data)
>>> line = class_lines(header, blob, 7).decode()
>>> json.loads(line)["id"], line.startswith('{"aut": 2, "fixed": [[1, 0]], "id": 7, "models"')
(7, True)
"""

from __future__ import annotations

import json
import os
import zlib
from itertools import chain
from typing import Any, Iterator

from .summary import Aggregator

__all__ = ["entry", "split_entry", "class_lines", "records", "scan", "read_entry",
           "LOG_NAME", "encode_record"]

LOG_NAME = "chunks.log"
"""The chunk log's file name (format 2; format 1 was ``chunks.jsonl``, one JSON line per chunk
with its records, converted when such a run is resumed)."""

_ID = "id"


_MODELS_JSON: dict[tuple, tuple[list, str]] = {}
_MAX_MODELS_JSON = 1 << 12


def _models_json(models: Any) -> str:
    """``json.dumps(models, sort_keys=True)`` for a record's ``{model: [summary, ...]}``,
    remembered per combination of summary *objects*: the keyed classification gives the
    classes with one key the same summary objects (:func:`kverify.enumerate.keyed._summary`;
    about 1,000 combinations for 18,411 classes of 5 x 5, n = 3, m = 2), so most records are
    encoded by one dictionary look-up. The entry holds the objects, so no other object can
    take their ids while it lives; summaries are never modified."""
    if not (isinstance(models, dict)
            and all(isinstance(k, str) and isinstance(v, list) for k, v in models.items())):
        return _ENCODE(models)
    vals = models.values()
    key = (tuple(models), tuple(map(len, vals)), tuple(map(id, chain.from_iterable(vals))))
    hit = _MODELS_JSON.get(key)
    if hit is not None:
        return hit[1]
    text = _ENCODE(models)
    if len(_MODELS_JSON) >= _MAX_MODELS_JSON:
        _MODELS_JSON.clear()
    _MODELS_JSON[key] = (list(chain.from_iterable(vals)), text)
    return text


_ENCODE = json.JSONEncoder(sort_keys=True).encode
"""``json.dumps(x, sort_keys=True)`` without building an encoder per call."""


def _object_json(d: dict[str, Any]) -> str:
    """``json.dumps(d, sort_keys=True)`` (string keys), a ``models`` value by
    :func:`_models_json`."""
    if "models" not in d:
        return _ENCODE(d)
    return "{" + ", ".join(_ENCODE(k) + ": " + (_models_json(v) if k == "models" else
                                                _ENCODE(v))
                           for k, v in sorted(d.items())) + "}"


def encode_record(rec: dict[str, Any]) -> tuple[bytes, int]:
    """The ``classes.jsonl`` line of ``rec`` (sorted keys, without ``disagree``) with the digits
    of its id left out, and the byte offset where they belong.

    ``line[:cut] + str(id) + line[cut:]`` is ``json.dumps(rec without "disagree", with "id",
    sort_keys=True) + "\\n"``, the line the runner wrote before (format 1).

    Examples
    --------
    >>> line, cut = encode_record({"robots": [[0, 0]], "fixed": [], "aut": None})
    >>> (line[:cut] + b"12" + line[cut:]).decode()
    '{"aut": null, "fixed": [], "id": 12, "robots": [[0, 0]]}\\n'
    >>> json.dumps({"robots": [[0, 0]], "fixed": [], "aut": None, "id": 12}, sort_keys=True)
    '{"aut": null, "fixed": [], "id": 12, "robots": [[0, 0]]}'
    """
    lo = {k: v for k, v in rec.items() if k < _ID and k != "disagree"}
    hi = {k: v for k, v in rec.items() if k > _ID and k != "disagree"}
    if not all(isinstance(k, str) for k in rec):
        raise TypeError("record keys must be strings")
    head = (_object_json(lo)[:-1] + ', "id": ') if lo else '{"id": '
    tail = (", " + _object_json(hi)[1:]) if hi else "}"
    a = head.encode("utf-8")
    return a + tail.encode("utf-8") + b"\n", len(a)


def entry(result: dict[str, Any]) -> tuple[dict[str, Any], bytes]:
    """Encode a chunk result of :func:`kverify.enumerate.work.run_chunk` (in the worker).

    Returns ``(meta, data)``: ``meta`` is what the parent keeps in memory (chunk, leaves,
    classes, seconds, cpu_seconds) and ``data`` the log entry (header line and class lines).
    """
    agg = Aggregator()
    lines, cuts, findings = [], [], []
    for j, rec in enumerate(result["records"]):
        agg.add(rec)
        line, cut = encode_record(rec)
        lines.append(line)
        cuts.append(cut)
        if rec.get("disagree"):
            findings.append([j, rec])
    blob = b"".join(lines)
    meta = {"chunk": result["chunk"], "leaves": result["leaves"], "classes": len(cuts),
            "seconds": result["seconds"], "cpu_seconds": result.get("cpu_seconds", 0.0)}
    header = dict(meta, **agg.export(), findings=findings, cuts=cuts, bytes=len(blob),
                  crc=zlib.crc32(blob))
    return meta, json.dumps(header, separators=(",", ":")).encode("utf-8") + b"\n" + blob


def split_entry(data: bytes) -> tuple[dict[str, Any], bytes]:
    """The header and the class lines of one entry (as :func:`entry` made it)."""
    end = data.index(b"\n")
    return json.loads(data[:end]), data[end + 1:]


def class_lines(header: dict[str, Any], blob: bytes, base: int) -> bytes:
    """The chunk's ``classes.jsonl`` lines, the class ids numbered from ``base``."""
    parts: list[bytes] = []
    add = parts.append
    start = 0
    for j, cut in enumerate(header["cuts"]):
        end = blob.index(b"\n", start) + 1
        add(blob[start:start + cut])
        add(b"%d" % (base + j))
        add(blob[start + cut:end])
        start = end
    return b"".join(parts)


def records(header: dict[str, Any], blob: bytes) -> list[dict[str, Any]]:
    """The chunk's records as ``classes.jsonl`` has them, with chunk-relative ids (tests)."""
    return [json.loads(x) for x in class_lines(header, blob, 0).splitlines()]


def _entries(fh: Any) -> Iterator[tuple[int, dict[str, Any], int]]:
    """``(offset, header, length)`` of every complete and intact entry, in file order."""
    offset = 0
    while True:
        line = fh.readline()
        if not line.endswith(b"\n"):
            return
        try:
            header = json.loads(line)
            size = header["bytes"]
            blob = fh.read(size)
            ok = (len(blob) == size and blob[-1:] in (b"\n", b"")
                  and zlib.crc32(blob) == header["crc"])
        except (ValueError, KeyError, TypeError):
            return
        if not ok:
            return
        yield offset, header, len(line) + size
        offset += len(line) + size


def scan(path: str) -> dict[int, dict[str, Any]]:
    """Index the log: chunk -> metadata, ``offset`` and ``length`` of its entry; a damaged or
    partial tail (an interrupted write) is cut off the file."""
    done: dict[int, dict[str, Any]] = {}
    if not os.path.exists(path):
        return done
    good = 0
    with open(path, "rb") as fh:
        for offset, header, length in _entries(fh):
            done[header["chunk"]] = {
                "chunk": header["chunk"], "leaves": header["leaves"],
                "classes": header["classes"], "seconds": header["seconds"],
                "cpu_seconds": header.get("cpu_seconds", 0.0), "offset": offset,
                "length": length}
            good = offset + length
    if good < os.path.getsize(path):
        with open(path, "r+b") as fh:
            fh.truncate(good)
    return done


def read_entry(fh: Any, meta: dict[str, Any]) -> tuple[dict[str, Any], bytes]:
    """The header and class lines of the entry ``meta`` names (``fh``: the log, binary)."""
    fh.seek(meta["offset"])
    return split_entry(fh.read(meta["length"]))
