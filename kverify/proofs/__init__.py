"""The claims registry runner: every claim of Chapters 3-6, the checks bound to it, its status.

* :func:`load_claims` -- ``proofs/claims.toml``.
* :func:`registry` -- claim id -> checks (symbolic SymPy proofs, exhaustive orbit counts,
  grid scans, hypothesis properties, worked examples).
* :func:`run_claims`, :func:`save_results`, :func:`load_results` -- ``proofs/results.json``.
* :func:`text_table`, :func:`claims_markdown`, :func:`readme_markdown` -- the reports.
"""

from __future__ import annotations

from .claims import Claim, load_claims, loads_claims
from .checks import Budget, Check, checks_for, registry
from .render import claims_markdown, findings, readme_markdown, summary_line, text_table
from .run_claims import STATUSES, load_results, run_claims, save_results, status_of

__all__ = ["Claim", "load_claims", "loads_claims", "registry", "Budget", "Check", "checks_for",
           "run_claims", "save_results", "load_results", "status_of", "STATUSES", "text_table",
           "claims_markdown", "readme_markdown", "findings", "summary_line"]
