"""Exhaustive enumeration of small instances (issue 5).

* :mod:`.lattice` -- the square and triangular lattices in integer coordinates, patches, patch
  groups, exact lattice maps.
* :mod:`.orderly` -- orderly generation: one placement per class (``box``, ``grid`` or
  ``congruence``), no global memory; automorphism groups with witnesses.
* :mod:`.burnside` -- independent class counts by Burnside's lemma.
* :mod:`.orient` -- placements of the agreed y-axis for the one-axis models.
* :mod:`.instances` -- every class as named configurations, for ``kverify check --enumerate``.
* :mod:`.work`, :mod:`.execution`, :mod:`.summary` -- chunks, process pool / Dask, streamed and
  resumable runs, summaries and findings (``kverify enumerate``).

Layer 7: imports numbers, geometry, configurations, symmetry and (inside the workers) classify.

Examples
--------
>>> from kverify.enumerate import SQUARE, Spec, burnside_count, leaves
>>> sum(1 for _ in leaves(Spec(SQUARE, 6, 2, 1, "grid"))), burnside_count(SQUARE, 6, 2, 1)
(527, 527)
"""

from __future__ import annotations

from .burnside import burnside_count
from .lattice import SQUARE, TRIANGULAR, get_lattice
from .orderly import MODES, Spec, automorphisms, congruent_images, leaves
from .orient import axis_placements
from .execution import run
from .work import make_spec

__all__ = ["SQUARE", "TRIANGULAR", "MODES", "Spec", "get_lattice", "leaves", "congruent_images",
           "automorphisms", "burnside_count", "axis_placements", "make_spec", "run"]
