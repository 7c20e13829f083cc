"""Counterexample search: hypothesis properties attached to claims, shrunk failures as findings.

* :data:`PROPERTIES` -- claim id -> :class:`Property` (strategy + exact predicate).
* :func:`run_search` -- run one claim's property, seedable, with a project-local example
  database; a failure is shrunk and saved under ``counterexamples/search/``.
* :func:`replay_config` -- the property on one stored configuration (used by replays).
"""

from __future__ import annotations

from .properties import PROPERTIES, Property, Verdict, get_property, mirror_parameters
from .campaign import (DATABASE_DIR, FINDINGS_DIR, replay_config, repo_root, run_property,
                     run_search, save_finding)

__all__ = ["PROPERTIES", "Property", "Verdict", "get_property", "mirror_parameters",
           "run_search", "run_property",
           "replay_config", "save_finding", "repo_root", "DATABASE_DIR", "FINDINGS_DIR"]
