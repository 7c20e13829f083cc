"""Layer 4: the algorithms of Chapter 3 as pure ``Snapshot -> Plan`` functions.

* :mod:`.base` -- :class:`Snapshot`, :class:`Plan`, :class:`Choice` (the interface).
* :mod:`.final` -- saturation, deficits, final configurations (Sections 3.2, 3.6-3.8).
* :mod:`.oneaxis` -- AlgorithmOneAxis (Algorithm 3.2) and its subprocedures (Section 3.4).
* :mod:`.movetodest` -- MovetoDestination (Subprocedure 3.1).
* :mod:`.surplus`, :mod:`.slack`, :mod:`.kepf` -- Sections 3.6.2, 3.7.2, 3.8.1.
* :mod:`.registry` -- names for the command line and ``package.module:function`` plug-ins.

The engine (layer 5) imports this package; nothing here imports the engine.
"""

from __future__ import annotations

from .base import AGREEMENTS, VISIBILITIES, Algorithm, Choice, Plan, Snapshot
from .registry import (ALGORITHMS, TEST_VARIANTS, allows_multiplicity_at_fixed, get_algorithm,
                       load_plugin)

__all__ = ["Snapshot", "Plan", "Choice", "Algorithm", "AGREEMENTS", "VISIBILITIES",
           "ALGORITHMS", "TEST_VARIANTS", "get_algorithm", "load_plugin",
           "allows_multiplicity_at_fixed"]
