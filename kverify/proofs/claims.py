"""Read the claims registry ``proofs/claims.toml`` (every numbered result of Chapters 3-6).

Each ``[[claim]]`` has ``id``, ``kind``, ``section``, ``chapter``, ``title``, ``statement``,
``model``, ``checks`` (planned kinds of check), ``checkable``, ``why_not`` and ``notes``;
errors name the file, the claim and the field.

Examples
--------
>>> cs = loads_claims('[[claim]]\\nid = "thm-3.3.1"\\ntitle = "t"\\nstatement = "s"\\n'
...                   'checkable = true\\n')
>>> cs[0].id, cs[0].checkable
('thm-3.3.1', True)
"""

from __future__ import annotations

import os
import tomllib
from dataclasses import dataclass, field

from ..errors import InputError

__all__ = ["Claim", "load_claims", "loads_claims", "packaged", "registry_file", "is_checkout",
           "claims_path", "results_path"]


@dataclass(frozen=True)
class Claim:
    """One claim of the thesis, as extracted into ``proofs/claims.toml``."""

    id: str
    title: str
    statement: str
    kind: str = ""
    section: str = ""
    chapter: int = 0
    model: str = ""
    checks: tuple[str, ...] = ()
    checkable: bool = True
    why_not: str = ""
    notes: str = ""
    line: int | None = None
    extra: dict = field(default_factory=dict, compare=False)


_FIELDS = {"id": str, "title": str, "statement": str, "kind": str, "section": str,
           "chapter": int, "model": str, "checks": list, "checkable": bool, "why_not": str,
           "notes": str, "line": int}


def loads_claims(text: str, file: str = "<string>") -> list[Claim]:
    """Parse TOML text with ``[[claim]]`` tables; ids must be unique."""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise InputError(file, None, f"malformed TOML: {e}") from None
    except RecursionError:
        raise InputError(file, None, "malformed TOML: nested too deeply") from None
    rows = data.get("claim")
    if not isinstance(rows, list):
        raise InputError(file, "claim", "expected [[claim]] tables")
    out, seen = [], set()
    for i, row in enumerate(rows):
        if not isinstance(row, dict):
            raise InputError(file, f"claim[{i}]", "expected a [[claim]] table")
        c = _claim(row, f"claim[{i}]", file)
        if c.id in seen:
            raise InputError(file, f"claim[{i}].id", f"duplicate id {c.id!r}")
        seen.add(c.id)
        out.append(c)
    return out


def _claim(row: dict, where: str, file: str) -> Claim:
    for key in ("id", "title", "statement"):
        if not isinstance(row.get(key), str) or not row[key]:
            raise InputError(file, f"{where}.{key}", "missing or not a nonempty string")
    kw: dict = {}
    extra = {}
    for key, value in row.items():
        want = _FIELDS.get(key)
        if want is None:
            extra[key] = value
            continue
        if not isinstance(value, want) or (want is int and isinstance(value, bool)):
            raise InputError(file, f"{where}.{key}", f"expected {want.__name__}, got {value!r:.40}")
        kw[key] = tuple(value) if isinstance(value, list) else value
    return Claim(extra=extra, **kw)


def load_claims(path: str) -> list[Claim]:
    """Read ``proofs/claims.toml`` (or another file in the same format; a regular file of at
    most MAX_FILE_BYTES, :func:`kverify.fileformat.read_text`)."""
    from ..fileformat import read_text

    return loads_claims(read_text(path), path)


# -- where the registry files are: a checkout, or the copy installed with the package --------

def packaged(name: str) -> str:
    """The path of a registry file shipped with the package (``kverify/proofs/data/``)."""
    return os.path.join(os.path.dirname(os.path.abspath(__file__)), "data", name)


def registry_file(root: str | None, name: str) -> str:
    """``<root>/proofs/<name>`` in a checkout, else the copy installed with the package."""
    if root:
        p = os.path.join(root, "proofs", name)
        if os.path.exists(p) or is_checkout(root):
            return p
    return packaged(name)


def is_checkout(root: str | None) -> bool:
    """True when ``root`` holds a registry (``proofs/claims.toml``): results may be saved."""
    return root is not None and os.path.isfile(os.path.join(root, "proofs", "claims.toml"))


def claims_path(root: str | None) -> str:
    return registry_file(root, "claims.toml")


def results_path(root: str | None) -> str:
    return registry_file(root, "results.json")
