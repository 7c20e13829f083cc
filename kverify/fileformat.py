"""The configuration file format (JSON), the contract other tools and tests rely on.

::

    {"k": 2, "fixed": [["0", "0"], ["8", "0"]],
     "robots": [["1/2", "3"], ["-4", "sqrt(3)/2"]],
     "lights": ["blue", "blue"], "name": "example", "notes": "optional"}

Coordinates are strings (read by :func:`kverify.numbers.parse_number`, never ``eval``) or
integers. ``lights``, ``name`` and ``notes`` are optional; any other key is an error that names it.
Every error is an :class:`~kverify.errors.InputError` naming the file, the field and the problem.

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
import tempfile
from typing import Any

from .configuration import Configuration
from .errors import InputError, NumberError
from .geometry import Point

__all__ = ["load", "loads", "dumps", "to_dict", "from_dict", "write_json_atomic",
           "write_text_atomic", "MAX_FILE_BYTES", "MAX_POINTS"]

MAX_FILE_BYTES = 20_000_000
MAX_POINTS = 200_000
_KEYS = {"k", "fixed", "robots", "lights", "name", "notes"}


def load(path: str) -> Configuration:
    """Read and validate a configuration file."""
    try:
        size = os.path.getsize(path)
        if size > MAX_FILE_BYTES:
            raise InputError(path, None, f"file larger than {MAX_FILE_BYTES} bytes")
        with open(path, "rb") as fh:
            data = fh.read()
    except OSError as e:
        raise InputError(path, None, f"cannot read: {e.strerror or e}") from None
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        raise InputError(path, None, "not UTF-8 text") from None
    return loads(text, path)


def loads(text: str, file: str = "<string>") -> Configuration:
    """Parse a configuration from JSON text; ``file`` names the source in errors."""
    try:
        data = json.loads(text, parse_constant=_reject_constant)
    except RecursionError:
        raise InputError(file, None, "malformed JSON: nested too deeply") from None
    except InputError as e:
        raise e.located(file=file) from None
    except ValueError as e:
        raise InputError(file, None, f"malformed JSON: {e}") from None
    return from_dict(data, file)


def _reject_constant(name: str) -> Any:
    raise InputError(None, None, f"malformed JSON: {name} is not allowed")


def from_dict(data: object, file: str = "<string>") -> Configuration:
    """Build a configuration from decoded JSON, naming the field of every problem."""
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
        raise InputError(file, "k", f"must be an integer, got {k!r:.40}")
    fixed = _points(data["fixed"], "fixed", file)
    robots = _points(data["robots"], "robots", file)
    lights = data.get("lights")
    if lights is not None and not isinstance(lights, list):
        raise InputError(file, "lights", "must be a list of colour names")
    for key in ("name", "notes"):
        if data.get(key) is not None and not isinstance(data[key], str):
            raise InputError(file, key, "must be a string")
    try:
        return Configuration(robots=tuple(robots), fixed=tuple(fixed), k=k,
                             lights=tuple(lights) if lights is not None else None,
                             name=data.get("name"), notes=data.get("notes"))
    except InputError as e:
        raise e.located(file=file) from None


def _points(value: object, name: str, file: str) -> list[Point]:
    from .numbers import parse_number

    if not isinstance(value, list):
        raise InputError(file, name, "must be a list of [x, y] pairs")
    if len(value) > MAX_POINTS:
        raise InputError(file, name, f"more than {MAX_POINTS} points")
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
