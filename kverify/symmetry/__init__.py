"""Exact symmetry: automorphism groups, views, canonical forms and the notions of Section 4.2.

Layer 2: imports numbers, geometry and configurations only (never SymPy on the rational path).

* :func:`automorphism_group` (``O(N log N)``, Atallah-style) and :func:`brute_force_group` (the
  reference); :func:`configuration_group`, :func:`fixed_group`, :func:`orbit_labels`.
* Views of Section 4.2.1 (:func:`view_plus`, :func:`view_minus`, :func:`view`,
  :func:`configuration_view`, :func:`min_view`) and Lemmas 4.2.1 / 4.2.2 from views alone.
* :func:`canonical_form` up to isometry or similarity.
* :mod:`kverify.symmetry.notions`: ``L``, ``L'``, ``Z``, ``D``, ``L_R``, the agreements of
  Section 4.2.4, virtual robot positions (Definition 4.2.3), master rays (Definition 5.3.2).
"""

from __future__ import annotations

from .brute import brute_force_group
from .canonical import canonical_form
from .config_groups import configuration_group, fixed_group, orbit_labels
from .automorphisms import automorphism_group
from .group import Axis, SymmetryGroup
from .views import (configuration_view, lemma_421_line_of_symmetry, lemma_422_rotational,
                    min_view, view, view_minus, view_plus)

__all__ = ["Axis", "SymmetryGroup", "automorphism_group", "brute_force_group",
           "configuration_group", "fixed_group", "orbit_labels", "canonical_form",
           "view_plus", "view_minus", "view", "configuration_view", "min_view",
           "lemma_421_line_of_symmetry", "lemma_422_rotational"]
