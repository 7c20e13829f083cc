"""The model of a run and the schedulers (Sections 1.2 and 1.2.6).

The robot model is a :class:`kverify.models.spec.ModelSpec` (one name for one notion, issue 19):
a model key of the thesis (``one-axis``, ``no-axis``, ``opaque-zero-lights``, ``fat-one-axis``,
...) fixes agreement, visibility, knowledge, lights, fat robots, the shared unit, the frame
family, rho, the goal test and the impossibility criterion. This module only re-exports it for
the engine and names the schedulers.

Examples
--------
>>> m = model_spec("opaque-zero")
>>> m.visibility, m.lights
('obstructed', False)
>>> legacy_model({"agreement": "one-axis", "visibility": "unlimited"}).key
'one-axis'
"""

from __future__ import annotations

from ..models.spec import MODEL_SPECS, ModelSpec, legacy_model, model_spec

__all__ = ["ModelSpec", "model_spec", "legacy_model", "MODEL_SPECS", "SCHEDULERS",
           "DEFAULT_MODEL"]

SCHEDULERS = ("fsync", "ssync", "async")
"""Section 1.2.6."""

DEFAULT_MODEL = MODEL_SPECS["one-axis"]
"""Chapter 3's model: point robots agreeing on the y-axis, unlimited visibility."""
