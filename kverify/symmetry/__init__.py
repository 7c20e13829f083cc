"""Exact symmetry: automorphism groups, views, canonical forms and the notions of Section 4.2.

Layer 2: imports numbers, geometry and configurations only.

* :func:`automorphism_group` (fast, Atallah-style) and :func:`brute_force_group` (reference);
  :func:`configuration_group`, :func:`fixed_group`, :func:`orbit_labels`.
"""

from __future__ import annotations

from .brute import brute_force_group
from .config_groups import configuration_group, fixed_group, orbit_labels
from .engine import automorphism_group
from .group import Axis, SymmetryGroup

__all__ = ["Axis", "SymmetryGroup", "automorphism_group", "brute_force_group",
           "configuration_group", "fixed_group", "orbit_labels"]
