"""Run the registered checks of the claims and store the results in ``proofs/results.json``.

Status of a claim (the rule is applied mechanically, in this order):

* ``not-checkable`` -- ``checkable = false`` in ``proofs/claims.toml`` (the reason is its
  ``why_not``);
* ``refuted`` -- some check failed; the evidence names the counterexample and says whether it
  refutes the statement or only the thesis's argument (``refutes``);
* ``verified`` -- at least one check ran, every registered check passed (each within the
  bound recorded in its evidence; planned kinds of check with no binding are listed in
  ``not_run``), and at least one of them covers the claim itself rather than a necessary
  condition of it (evidence marked ``partial``, e.g. "no symmetric-adversary obstruction" for
  a theorem that says an algorithm works);
* ``unchecked`` -- otherwise: no check is registered, one did not complete, or only partial
  checks ran.

Examples
--------
>>> from kverify.proofs.claims import Claim
>>> status_of(Claim("x", "t", "s"), [{"outcome": "pass"}, {"outcome": "incomplete"}])
'unchecked'
"""

from __future__ import annotations

import os
import time
import traceback
from datetime import datetime, timezone
from typing import Any, Iterable

from ..errors import InputError
from ..fileformat import write_json_atomic
from .claims import Claim, load_claims
from .registry import Budget, checks_for

__all__ = ["status_of", "run_claims", "finding_evidence", "claims_path", "results_path", "load_results",
           "save_results", "STATUSES"]

STATUSES = ("verified", "refuted", "not-checkable", "unchecked")


def claims_path(root: str) -> str:
    return os.path.join(root, "proofs", "claims.toml")


def results_path(root: str) -> str:
    return os.path.join(root, "proofs", "results.json")


def status_of(claim: Claim, evidence: list[dict]) -> str:
    """The status of ``claim`` from its evidence (see the module docstring)."""
    if not claim.checkable:
        return "not-checkable"
    outcomes = [e.get("outcome") for e in evidence]
    if "fail" in outcomes:
        return "refuted"
    if outcomes and all(o == "pass" for o in outcomes) and \
            any(not e.get("partial") for e in evidence):
        return "verified"
    return "unchecked"


def _run_check(check, budget: Budget) -> dict:
    start = time.perf_counter()
    try:
        ev = check.run(budget)
    except Exception as e:  # noqa: BLE001 - a crashing check is evidence of nothing
        ev = {"outcome": "error", "detail": f"{type(e).__name__}: {e}",
              "trace": traceback.format_exc(limit=3)}
    ev = {"check": check.name, "method": check.method, **ev,
          "seconds": round(time.perf_counter() - start, 3)}
    return {k: v for k, v in ev.items() if v is not None}


_ALGORITHM_THEOREMS = frozenset({"thm-3.5.10", "thm-3.6.2", "thm-3.7.5", "thm-3.8.3", "thm-4.5.4",
                                 "thm-5.3.14", "thm-5.4.16", "thm-6.5.7"})


def finding_evidence(root: str) -> dict[str, list[dict]]:
    """Findings of other kinds (classifier, enumerate, trace) as evidence, by claim id.

    Findings of kind ``search`` are this runner's own and already appear as check evidence.
    A finding on a theorem, lemma or observation is failing evidence; it refutes the statement
    when it is an engine/model-checking trace against an algorithm theorem (the algorithm, as
    kverify reads it, fails), and otherwise the thesis's argument. Findings on definitions are
    listed without changing the status, and so are findings about deliberately broken test
    variants (evidence that kverify's checkers work, not about the thesis).
    """
    from .report import findings

    out: dict[str, list[dict]] = {}
    for m in findings(root):
        if m.get("kind") == "search" or not m.get("claim"):
            continue
        claim = m["claim"]
        theorem_like = claim.startswith(("thm-", "lem-", "obs-", "prop-")) and \
            not _about_test_variant(m)
        ev = {"check": m.get("id"), "method": "finding", "outcome": "fail" if theorem_like
              else "note", "counterexample": m["_path"], "detail": m.get("summary", ""),
              "found_by": m.get("found_by"), "kind": m.get("kind")}
        if theorem_like:
            ev["refutes"] = ("statement" if m.get("kind") == "trace"
                             and claim in _ALGORITHM_THEOREMS else "argument")
        out.setdefault(claim, []).append(ev)
    return out


def _about_test_variant(meta: dict) -> bool:
    """A finding on a deliberately broken test variant is evidence about kverify's checkers."""
    from ..algorithms.registry import TEST_VARIANTS

    text = f"{meta.get('found_by', '')} {meta.get('summary', '')}"
    return any(f"--algorithm {v}" in text or text.split("/")[0].strip() == v
               or f" {v} " in f" {meta.get('summary', '')} " for v in TEST_VARIANTS)


def _entry(claim: Claim, evidence: list[dict]) -> dict:
    notes = [e for e in evidence if e.get("outcome") == "note"]
    evidence = [e for e in evidence if e.get("outcome") != "note"]
    ran = {e["method"] for e in evidence}
    status = status_of(claim, evidence)
    entry = {"id": claim.id, "title": claim.title, "kind": claim.kind,
             "section": claim.section, "chapter": claim.chapter, "status": status,
             "evidence": evidence, "not_run": [c for c in claim.checks if c not in ran]}
    if notes:
        entry["findings"] = notes
    if status == "not-checkable":
        entry["why"] = claim.why_not or "marked not checkable in proofs/claims.toml"
    elif not evidence:
        entry["why"] = ("no check is bound to this claim in kverify yet (planned: "
                        f"{', '.join(claim.checks) or 'none'})")
    elif status == "unchecked":
        partial = all(e.get("partial") for e in evidence)
        entry["why"] = ("only partial evidence ran (a necessary condition, or a model-checked "
                        "property that covers part of the claim or whose premise is not "
                        "confirmed to occur; see the evidence)" if partial
                        else "a check did not complete: " + ", ".join(
                            f"{e['check']} ({e['outcome']})" for e in evidence
                            if e.get("outcome") != "pass"))
    return entry


def run_claims(root: str, ids: Iterable[str] | None = None, budget: Budget | None = None,
               run: bool = True, previous: dict | None = None, progress: Any = None) -> dict:
    """Results for the claims ``ids`` (all when None): re-run the checks or reuse ``previous``.

    ``progress(claim_id, checks_done)`` is called before every check that is run (progress
    bars only)."""
    claims = load_claims(claims_path(root))
    wanted = list(ids) if ids else None
    known = {c.id for c in claims}
    for cid in wanted or []:
        if cid not in known:
            raise InputError(claims_path(root), "--claim", f"unknown claim id {cid!r}")
    old = {e["id"]: e for e in (previous or {}).get("claims", [])}
    b = budget or Budget()
    external = finding_evidence(root)
    out = []
    for claim in claims:
        if wanted and claim.id not in wanted:
            continue
        if run:
            evidence: list[dict] = []
            for ch in checks_for(claim.id):
                if progress is not None:
                    progress(claim.id, len(evidence))
                evidence.append(_run_check(ch, b))
        else:
            evidence = [e for e in old.get(claim.id, {}).get("evidence", [])
                        if e.get("method") != "finding"]
        out.append(_entry(claim, evidence + external.get(claim.id, [])))
    return {"claims": out, "budget": b.__dict__,
            "generated": datetime.now(timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")}


def load_results(root: str) -> dict:
    """The stored results (empty when none were saved yet)."""
    import json

    path = results_path(root)
    if not os.path.exists(path):
        return {"claims": []}
    try:
        with open(path, encoding="utf-8") as fh:
            return json.load(fh)
    except ValueError as e:
        raise InputError(path, None, f"malformed JSON: {e}") from None


def save_results(root: str, results: dict) -> None:
    """Merge ``results`` into ``proofs/results.json`` (atomic), keeping other claims' entries."""
    stored = load_results(root)
    by_id = {e["id"]: e for e in stored.get("claims", [])}
    for e in results["claims"]:
        by_id[e["id"]] = e
    order = [c.id for c in load_claims(claims_path(root))]
    merged = [by_id[i] for i in order if i in by_id]
    write_json_atomic(results_path(root), {**results, "claims": merged})
