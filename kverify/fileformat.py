"""The configuration file format (JSON), the contract other tools and tests rely on.

::

    {"k": 2, "fixed": [["0", "0"], ["8", "0"]],
     "robots": [["1/2", "3"], ["-4", "sqrt(3)/2"]],
     "lights": ["blue", "blue"], "name": "example", "notes": "optional"}

Coordinates are strings (read by :func:`kverify.numbers.parse_number`, never ``eval``) or
integers. ``lights``, ``name`` and ``notes`` are optional; any other key is an error that names it.
Every error is an :class:`~kverify.errors.InputError` naming the file, the field and the problem.

Every input file (configurations here, traces and claims files elsewhere) is read by
:func:`read_bounded`: only a regular file, at most :data:`~kverify.limits.MAX_FILE_BYTES`
(``/dev/zero``, a FIFO or a directory is refused without blocking); JSON is decoded by
:func:`loads_json`: duplicate keys, ``NaN``/``Infinity`` and nesting deeper than
:data:`~kverify.limits.MAX_JSON_DEPTH` are refused. The limits of :mod:`kverify.limits` apply to
every number, to ``k``, to the number of points and to the algebraic field of the whole
configuration (at most :data:`~kverify.limits.MAX_CONFIG_RADICALS` square roots).

Files are written atomically (:func:`write_json_atomic`): a temporary file in the same folder,
flushed and renamed over the target, so an interrupted run never leaves half a file.

Examples
--------
>>> c = loads('{"k": 1, "fixed": [[0, 0]], "robots": [["1/2", "sqrt(3)/2"]]}')
>>> dumps(c)
'{"k": 1, "fixed": [["0", "0"]], "robots": [["1/2", "sqrt(3)/2"]]}'
>>> loads('{"k": 0, "fixed": [[0, 0]], "robots": []}', "c.json")
Traceback (most recent call last):
...
kverify.errors.InputError: c.json: k: must be at least 1, got 0
"""

from __future__ import annotations

import json
import os
import stat
import tempfile
from typing import Any

from . import limits
from .configuration import Configuration
from .errors import InputError, NumberError
from .geometry import Point

__all__ = ["load", "loads", "dumps", "to_dict", "from_dict", "write_json_atomic",
           "write_text_atomic", "read_bounded", "read_text", "loads_json", "load_json",
           "MAX_FILE_BYTES", "MAX_POINTS"]

MAX_FILE_BYTES = limits.MAX_FILE_BYTES
MAX_POINTS = limits.MAX_POINTS
_KEYS = {"k", "fixed", "robots", "lights", "name", "notes"}


def read_bounded(path: str, limit: int = MAX_FILE_BYTES) -> bytes:
    """The bytes of the regular file ``path`` (at most ``limit``; InputError otherwise).

    The file is opened without blocking (``O_NONBLOCK``: a FIFO does not wait for a writer) and
    checked with ``fstat`` on the open descriptor (no race with a rename); a device, FIFO,
    socket or directory is refused, and at most ``limit + 1`` bytes are ever read, so
    ``/dev/zero`` or a growing file cannot exhaust memory.
    """
    try:
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
    except OSError as e:
        raise InputError(path, None, f"cannot read: {e.strerror or e}") from None
    try:
        st = os.fstat(fd)
        if stat.S_ISDIR(st.st_mode):
            raise InputError(path, None, "is a directory, not a file")
        if not stat.S_ISREG(st.st_mode):
            raise InputError(path, None, "not a regular file (a device, FIFO or socket is "
                                         "never read)")
        if st.st_size > limit:
            raise InputError(path, None, f"file larger than {limit} bytes")
        chunks, total = [], 0
        while total <= limit:
            chunk = os.read(fd, min(1 << 20, limit + 1 - total))
            if not chunk:
                break
            chunks.append(chunk)
            total += len(chunk)
        if total > limit:
            raise InputError(path, None, f"file larger than {limit} bytes")
        return b"".join(chunks)
    except OSError as e:
        raise InputError(path, None, f"cannot read: {e.strerror or e}") from None
    finally:
        os.close(fd)


def read_text(path: str, limit: int = MAX_FILE_BYTES) -> str:
    """:func:`read_bounded`, decoded as UTF-8 (InputError otherwise)."""
    try:
        return read_bounded(path, limit).decode("utf-8")
    except UnicodeDecodeError:
        raise InputError(path, None, "not UTF-8 text") from None


def load(path: str) -> Configuration:
    """Read and validate a configuration file."""
    return loads(read_text(path), path)


def loads_json(text: str, file: str = "<string>") -> Any:
    """Decode JSON strictly: duplicate keys, NaN/Infinity, over-deep nesting are InputErrors."""
    try:
        data = json.loads(text, parse_constant=_reject_constant, object_pairs_hook=_no_duplicates)
    except RecursionError:
        raise InputError(file, None, f"malformed JSON: nested deeper than "
                                     f"{limits.MAX_JSON_DEPTH} levels") from None
    except InputError as e:
        raise e.located(file=file) from None
    except ValueError as e:
        raise InputError(file, None, f"malformed JSON: {str(e)[:200]}") from None
    _check_depth(data, file)
    return data


def load_json(path: str) -> Any:
    """:func:`read_text` then :func:`loads_json`."""
    return loads_json(read_text(path), path)


def _check_depth(data: Any, file: str) -> None:
    stack = [(data, 1)]
    while stack:
        v, d = stack.pop()
        if isinstance(v, (list, dict)):
            if d > limits.MAX_JSON_DEPTH:
                raise InputError(file, None, f"malformed JSON: nested deeper than "
                                             f"{limits.MAX_JSON_DEPTH} levels")
            stack.extend((w, d + 1) for w in (v.values() if isinstance(v, dict) else v)
                         if isinstance(w, (list, dict)))


def _no_duplicates(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in pairs:
        if key in out:
            raise InputError(None, key[:80], "duplicate key in a JSON object")
        out[key] = value
    return out


def loads(text: str, file: str = "<string>") -> Configuration:
    """Parse a configuration from JSON text; ``file`` names the source in errors."""
    return from_dict(loads_json(text, file), file)


def _reject_constant(name: str) -> Any:
    raise InputError(None, None, f"malformed JSON: {name} is not allowed")


def from_dict(data: object, file: str = "<string>", allow_empty_robots: bool = False
              ) -> Configuration:
    """Build a configuration from decoded JSON, naming the field of every problem.

    A configuration file needs at least one robot (every command would have nothing to move);
    ``allow_empty_robots`` admits the fixed-point-only worked examples of ``proofs/``.
    """
    if not isinstance(data, dict):
        raise InputError(file, None, f"expected a JSON object, got {type(data).__name__}")
    unknown = sorted(set(data) - _KEYS)
    if unknown:
        raise InputError(file, unknown[0], f"unknown key (allowed: {', '.join(sorted(_KEYS))})")
    for key in ("k", "fixed", "robots"):
        if key not in data:
            raise InputError(file, key, "missing")
    k = data["k"]
    if isinstance(k, bool) or not isinstance(k, int):
        raise InputError(file, "k", f"must be an integer, got {_short(k)}")
    if k < 1:
        raise InputError(file, "k", f"must be at least 1, got {_short(k) if k < -10**9 else k}")
    if k > limits.MAX_K:
        raise InputError(file, "k", f"larger than {limits.MAX_K} (the limit of kverify.limits)")
    fixed = _points(data["fixed"], "fixed", file)
    robots = _points(data["robots"], "robots", file)
    _check_field(fixed + robots, file)
    lights = data.get("lights")
    if lights is not None and not isinstance(lights, list):
        raise InputError(file, "lights", "must be a list of colour names")
    for i, col in enumerate(lights or ()):
        if isinstance(col, str) and len(col) > limits.MAX_STRING:
            raise InputError(file, f"lights[{i}]", f"longer than {limits.MAX_STRING} characters")
    for key in ("name", "notes"):
        if data.get(key) is not None and not isinstance(data[key], str):
            raise InputError(file, key, "must be a string")
        if isinstance(data.get(key), str) and len(data[key]) > limits.MAX_STRING:
            raise InputError(file, key, f"longer than {limits.MAX_STRING} characters")
    try:
        c = Configuration(robots=tuple(robots), fixed=tuple(fixed), k=k,
                          lights=tuple(lights) if lights is not None else None,
                          name=data.get("name"), notes=data.get("notes"))
    except InputError as e:
        raise e.located(file=file) from None
    if not c.robots and not allow_empty_robots:
        raise InputError(file, "robots", "at least one robot is required (n >= 1)")
    return c


def _short(v: object) -> str:
    """A short repr for messages (never the whole of a huge value)."""
    if isinstance(v, int) and not isinstance(v, bool) and v.bit_length() > 200:
        return "an integer of more than 60 digits"
    text = repr(v) if not isinstance(v, (list, dict)) else type(v).__name__
    return text if len(text) <= 40 else text[:37] + "..."


def _check_field(points: list[Point], file: str) -> None:
    """At most MAX_CONFIG_RADICALS square roots over every coordinate of the configuration."""
    from .numbers.bounds import count_radicals, radical_keys

    keys: set = set()
    memo: dict = {}
    for p in points:
        keys |= radical_keys(p.x, memo)
        keys |= radical_keys(p.y, memo)
    n = count_radicals(keys)
    if n > limits.MAX_CONFIG_RADICALS:
        raise InputError(file, None, f"algebraic field too large: the coordinates involve {n} "
                                     f"independent square roots (at most "
                                     f"{limits.MAX_CONFIG_RADICALS})")


def _points(value: object, name: str, file: str) -> list[Point]:
    from .numbers import parse_number

    if not isinstance(value, list):
        raise InputError(file, name, "must be a list of [x, y] pairs")
    if len(value) > MAX_POINTS:
        raise InputError(file, name, f"more than {MAX_POINTS} points (the limit of "
                                     f"kverify.limits)")
    out = []
    for i, item in enumerate(value):
        if not isinstance(item, list) or len(item) != 2:
            raise InputError(file, f"{name}[{i}]", "must be a pair [x, y]")
        coords = []
        for j, s in enumerate(item):
            try:
                coords.append(parse_number(s))
            except NumberError as e:
                raise InputError(file, f"{name}[{i}][{j}]", e.problem) from None
        out.append(Point(coords[0], coords[1]))
    return out


def to_dict(c: Configuration) -> dict[str, Any]:
    """The JSON-ready dictionary of a configuration (exact coordinate strings)."""
    d: dict[str, Any] = {"k": c.k, "fixed": [p.strs() for p in c.fixed],
                         "robots": [p.strs() for p in c.robots]}
    if c.lights is not None:
        d["lights"] = list(c.lights)
    if c.name is not None:
        d["name"] = c.name
    if c.notes is not None:
        d["notes"] = c.notes
    return d


def dumps(c: Configuration, indent: int | None = None) -> str:
    """Serialize to JSON text that :func:`loads` reads back to an equal configuration."""
    return json.dumps(to_dict(c), indent=indent)


def _umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def write_text_atomic(path: str, text: str) -> None:
    """Write ``text`` to ``path`` atomically (temporary file, fsync, rename).

    The file gets the normal mode of a new file (``0666`` minus the umask, e.g. ``0644``), not
    the ``0600`` of the temporary file.
    """
    folder = os.path.dirname(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=".tmp-", dir=folder)
    try:
        os.fchmod(fd, 0o666 & ~_umask())
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(text)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def write_json_atomic(path: str, data: Any, indent: int | None = 2) -> None:
    """Write JSON atomically."""
    write_text_atomic(path, json.dumps(data, indent=indent) + "\n")
