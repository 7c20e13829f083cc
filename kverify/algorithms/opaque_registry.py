"""Registration of the Chapter 5 algorithms: ``opaque-1`` (OpaqueAlgorithm1, Section 5.3.3,
model ``opaque-complete``) and ``opaque-2`` (OpaqueAlgorithm2, Section 5.4.2, model
``opaque-zero-lights``).

Examples
--------
>>> from kverify.algorithms.registry import ALGORITHM_SPECS
>>> ALGORITHM_SPECS["opaque-1"].models, ALGORITHM_SPECS["opaque-1"].section
(('opaque-complete',), '5.3.3')
"""

from __future__ import annotations

from .opaque_algorithm_1 import READINGS_1, build_opaque_1
from .opaque_algorithm_2 import READINGS_2, build_opaque_2
from .registry import AlgorithmSpec, register_algorithm

__all__ = ["OPAQUE_1", "OPAQUE_2"]

OPAQUE_1 = register_algorithm(AlgorithmSpec("opaque-1", build_opaque_1, ("opaque-complete",),
                                            "final", "5.3.3", READINGS_1,
                                            theorem="thm-5.3.14"))
OPAQUE_2 = register_algorithm(AlgorithmSpec("opaque-2", build_opaque_2, ("opaque-zero-lights",),
                                            "final", "5.4.2", READINGS_2,
                                            theorem="thm-5.4.16"))
