"""The solvability classifier: the thesis's verdict per model and an independent obstruction.

* :func:`classify`, :func:`classify_all` (the JSON contract of ``kverify classify --json``).
* :mod:`kverify.classify.obstruction` -- the symmetric-adversary obstruction by orbit counting.
* :mod:`kverify.classify.final_witness` -- exact symmetric final configurations (the "no obstruction"
  witness) and an independent final-configuration check.
* :mod:`kverify.classify.explain` -- the argument in words; :mod:`kverify.classify.findings`
  -- disagreements written to ``counterexamples/classifier/``.

Layer 3 (models/classify).
"""

from __future__ import annotations

from .core import Context, agreement, classify, classify_all

__all__ = ["Context", "agreement", "classify", "classify_all"]
