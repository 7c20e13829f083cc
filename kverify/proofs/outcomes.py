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

from ..vocabulary import Term

__all__ = ["ProofOutcome", "PROOF_OUTCOMES", "of_check", "ClaimStatus", "CLAIM_STATUSES"]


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
