"""The models of Tables 1.1 and 7.1: classes and the thesis's criteria, one module per model.

* :mod:`~kverify.models.keys` -- the model keys and :class:`ThesisVerdict`.
* :mod:`~kverify.models.one_axis` (Chapter 3), :mod:`~kverify.models.no_axis` (Chapter 4),
  :mod:`~kverify.models.opaque` (Chapter 5), :mod:`~kverify.models.fat` (Chapter 6, Table 7.1).

Layer 3 (models/classify).
"""

from __future__ import annotations

from .keys import MODEL_KEYS, MODELS, ModelInfo, ThesisVerdict, check_model_key

__all__ = ["MODEL_KEYS", "MODELS", "ModelInfo", "ThesisVerdict", "check_model_key"]
