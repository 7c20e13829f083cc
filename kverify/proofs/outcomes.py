"""The proofs layer's two vocabularies: one check's outcome, and a claim's status.

* :class:`ProofOutcome` -- what one check of a claim found: ``pass``, ``fail``, ``incomplete``
  (a budget ran out, or the check covered too little: never counted as a pass) or ``gap``;
  :func:`of_check` translates a model-checking outcome (:class:`kverify.check.outcome.OutcomeName`).
* :class:`ClaimStatus` -- what the registry concludes of a claim over all its checks and readings
  (:func:`kverify.proofs.run_claims.status_of`).

Both are :class:`kverify.vocabulary.Term` enumerations: members equal their strings, and JSON
output is the same as with the bare strings.

Examples
--------
>>> of_check("verified"), of_check("counterexample"), of_check("incomplete")
('pass', 'fail', 'incomplete')
>>> ClaimStatus("reading-dependent") is ClaimStatus.READING_DEPENDENT
True
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields
from typing import Any, Iterable, Mapping

from ..vocabulary import Term

__all__ = ["ProofOutcome", "PROOF_OUTCOMES", "of_check", "combine", "Evidence", "ClaimStatus",
           "CLAIM_STATUSES"]


class ProofOutcome(Term):
    """The outcome of one check of a claim."""

    PASS = "pass"
    FAIL = "fail"
    INCOMPLETE = "incomplete"
    GAP = "gap"
    """The run ends in a step the text leaves undefined (the evidence quotes the passage)."""


PROOF_OUTCOMES: tuple[ProofOutcome, ...] = tuple(ProofOutcome)
"""``('pass', 'fail', 'incomplete', 'gap')``."""

_OF_CHECK = {"verified": ProofOutcome.PASS, "counterexample": ProofOutcome.FAIL}


def of_check(outcome_name: str) -> ProofOutcome:
    """``verified`` -> ``pass``, ``counterexample`` -> ``fail``, anything else -> ``incomplete``."""
    return _OF_CHECK.get(outcome_name, ProofOutcome.INCOMPLETE)


def combine(outcomes: Iterable[str]) -> ProofOutcome:
    """The outcome of a check over several instances: ``fail`` if one fails, else ``gap`` if
    one ends in an undefined step, else ``pass`` if every one (at least one) passes, else
    ``incomplete``.

    Examples
    --------
    >>> combine(["pass", "incomplete", "gap"]), combine(["pass", "pass"]), combine([])
    ('gap', 'pass', 'incomplete')
    """
    seen = [str(o) for o in outcomes]
    for worst in (ProofOutcome.FAIL, ProofOutcome.GAP):
        if worst in seen:
            return worst
    return ProofOutcome.PASS if seen and all(o == ProofOutcome.PASS for o in seen) else \
        ProofOutcome.INCOMPLETE


@dataclass(frozen=True)
class Evidence:
    """What one check of a claim found: the record every check returns, JSON only at the edge
    (:meth:`to_json`, the shape of ``proofs/results.json``).

    ``applicable`` instances were run, ``exercised`` of them exercised the claim (its
    hypothesis held, the algorithm entered the phase; default: ``applicable``); ``partial``: the
    check covers part of the statement; ``refutes``: what a failure refutes (``statement`` or
    ``argument``); ``extra``: the check's own fields (per-reading tables, rows, ...).

    Examples
    --------
    >>> Evidence("pass", "holds", bound="2 instances", applicable=2).to_json()
    {'outcome': 'pass', 'bound': '2 instances', 'applicable': 2, 'exercised': 2, 'detail': 'holds'}
    """

    outcome: str
    detail: str = ""
    bound: str | None = None
    property: str | None = None
    applicable: int | None = None
    exercised: int | None = None
    instances: int | None = None
    readings: Mapping[str, str] | None = None
    readings_note: str | None = None
    partial: bool | None = None
    refutes: str | None = None
    reproduce: str | None = None
    model_seconds: float | None = None
    extra: Mapping[str, Any] = field(default_factory=dict)

    def to_json(self) -> dict[str, Any]:
        """The JSON record (``None`` fields left out; ``exercised`` defaults to
        ``applicable``; ``detail`` last but ``extra``)."""
        out: dict[str, Any] = {"outcome": str(self.outcome)}
        for f in fields(self):
            if f.name in ("outcome", "detail", "extra"):
                continue
            v = getattr(self, f.name)
            if f.name == "exercised" and v is None:
                v = self.applicable
            if v is not None:
                out[f.name] = dict(v) if f.name == "readings" else v
        out["detail"] = self.detail
        out.update(self.extra)
        return out


class ClaimStatus(Term):
    """The status of a claim in the registry (``docs/claims.md``)."""

    VERIFIED = "verified"
    REFUTED = "refuted"
    READING_DEPENDENT = "reading-dependent"
    GAP = "gap"
    UNCHECKED = "unchecked"
    NOT_CHECKABLE = "not-checkable"


CLAIM_STATUSES: tuple[ClaimStatus, ...] = tuple(ClaimStatus)
"""The statuses in the registry's order."""
