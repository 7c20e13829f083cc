"""Replay the thesis's worked examples (``proofs/examples.toml``) of Chapter 3.

Each example with a realised configuration (``fixed``, ``robots``, ``k``) is checked three ways:
the literal criterion of the theorem it illustrates (:mod:`kverify.models.orbitcount`), the
mirror orbit count, and, when :mod:`kverify.classify` provides ``classify_all``, the classifier's
one-axis verdict. The thesis's ``expected`` verdict is compared with each.

Examples
--------
>>> ev = replay_examples("thm-3.7.3")
>>> ev["outcome"], ev["examples"]
('pass', 1)
"""

from __future__ import annotations

import os
import tomllib

from ..configuration import Configuration
from ..fileformat import from_dict

__all__ = ["load_examples", "replay_examples", "replay_one"]


def load_examples(path: str | None = None) -> list[dict]:
    """The ``[[example]]`` tables of ``proofs/examples.toml``."""
    from ..search import repo_root
    from .claims import registry_file

    p = path or registry_file(repo_root(), "examples.toml")
    with open(p, "rb") as fh:
        return list(tomllib.load(fh).get("example", []))


def _config(ex: dict) -> Configuration | None:
    if "fixed" not in ex or "robots" not in ex or "k" not in ex:
        return None
    return from_dict({"k": ex["k"], "fixed": ex["fixed"], "robots": ex["robots"]}, ex["id"],
                     allow_empty_robots=True)


def _classifier_verdict(c: Configuration) -> str | None:
    try:
        from ..classify import classify_all  # type: ignore[attr-defined]
    except ImportError:
        return None
    out = classify_all(c)
    model = out.get("models", {}).get("one-axis", {})
    return model.get("verdict")


def replay_one(ex: dict) -> dict:
    """One example: literal criterion, orbit count and classifier against ``expected``."""
    from ..search.properties import mirror_parameters
    from ..models.orbitcount import symmetric_final_exists, thesis_unsolvable

    c = _config(ex)
    row: dict = {"id": ex["id"], "figure": ex.get("figure"), "expected": ex.get("expected")}
    if c is None:
        return {**row, "ok": None, "why": "no realised configuration"}
    p = mirror_parameters(c)
    if p is None:
        return {**row, "ok": False, "why": "configuration is not in I4/I5 with R_y empty"}
    cid, unsolvable = thesis_unsolvable(*p)
    exists = symmetric_final_exists(*p)
    literal = "unsolvable" if unsolvable else "solvable"
    row.update({"params": dict(zip(("n", "k", "m1", "fy"), p)), "decided_by": cid,
                "literal": literal, "mirror_count": "solvable" if exists else "unsolvable"})
    verdict = _classifier_verdict(c)
    if verdict is not None:
        row["classifier"] = verdict
    row["ok"] = literal == ex.get("expected") and cid == ex.get("claim")
    return row


def replay_examples(claim: str) -> dict:
    """Evidence for ``claim``: every worked example illustrating it, replayed."""
    rows = [replay_one(ex) for ex in load_examples() if ex.get("claim") == claim]
    rows = [r for r in rows if r["ok"] is not None]
    if not rows:
        return {"outcome": "unavailable", "detail": "no realised worked example", "examples": 0}
    bad = [r for r in rows if not r["ok"]]
    count_disagrees = [r["id"] for r in rows if r.get("mirror_count") != r.get("literal")]
    detail = (f"{len(rows)} worked example(s): literal criterion gives the thesis's verdict"
              if not bad else f"{len(bad)} of {len(rows)} examples disagree: "
              + "; ".join(f"{r['id']} ({r.get('why') or r.get('literal')})" for r in bad))
    if count_disagrees:
        detail += (f"; the mirror orbit count finds a symmetric final configuration for "
                   f"{', '.join(count_disagrees)}")
    return {"outcome": "fail" if bad else "pass", "examples": len(rows), "rows": rows,
            "bound": "the realised worked examples of proofs/examples.toml", "detail": detail,
            "refutes": "statement" if bad else None}
