"""Layer 4: the algorithms of the thesis as pure ``Snapshot -> Plan`` functions.

* :mod:`.base` -- :class:`Snapshot`, :class:`Plan`, :class:`Choice` (the interface).
* :mod:`.final` -- saturation, deficits, final configurations (Sections 3.2, 3.6-3.8).
* :mod:`.oneaxis` -- AlgorithmOneAxis (Algorithm 3.2) and its subprocedures (Section 3.4).
* :mod:`.movetodest` -- MovetoDestination (Subprocedure 3.1).
* :mod:`.surplus_slack` (AlgoSurplus, AlgoSlack), :mod:`.kepf` -- Sections 3.6.2, 3.7.2, 3.8.1.
* :mod:`.no_axis` -- AlgorithmNoAxis (Algorithm 4.1, Chapter 4).
* :mod:`.opaque_algorithm_1`, :mod:`.opaque_algorithm_2` -- OpaqueAlgorithm1/2 (Chapter 5).
* :mod:`.fat` -- AlgorithmFatRobot (Algorithm 6.1, Chapter 6).
* :mod:`.registry` -- names for the command line and ``package.module:function`` plug-ins.

Importing the package registers every algorithm of the thesis (the Chapter 3 ones in the
registry itself, the others by their registration modules, imported here after the registry:
the registry never imports an algorithm module that imports it).

The engine (layer 5) imports this package; nothing here imports the engine.
"""

from __future__ import annotations

from .base import AGREEMENTS, VISIBILITIES, Algorithm, Choice, Plan, Snapshot
from .registry import (ALGORITHMS, TEST_VARIANTS, allows_multiplicity_at_fixed, get_algorithm,
                       load_plugin)
from .no_axis import registration as _no_axis_registration  # noqa: F401,E402  (Chapter 4)
from . import opaque_registry as _opaque_registry  # noqa: F401,E402  (Chapter 5)
from . import fat as _fat  # noqa: F401,E402  (Chapter 6)

__all__ = ["Snapshot", "Plan", "Choice", "Algorithm", "AGREEMENTS", "VISIBILITIES",
           "ALGORITHMS", "TEST_VARIANTS", "get_algorithm", "load_plugin",
           "allows_multiplicity_at_fixed"]
