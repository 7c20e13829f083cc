"""Select the code paths kverify had before the speed work of issue 17 (for benchmarks).

``KVERIFY_LEGACY`` is a comma-separated list of parts (``classify``, ``engine``, ``check``, or
``all``). A part listed there runs its previous implementation, so ``benchmarks/`` can measure
old and new side by side in one process on a shared machine, and tests can compare their
outputs. The variable is read on every call (benchmarks switch it between runs).

Examples
--------
>>> import os
>>> os.environ["KVERIFY_LEGACY"] = "engine"
>>> legacy("engine"), legacy("classify")
(True, False)
>>> del os.environ["KVERIFY_LEGACY"]
>>> legacy("engine")
False
"""

from __future__ import annotations

import os

__all__ = ["legacy", "PARTS"]

PARTS = ("classify", "keyed", "engine", "check", "tower", "no-axis")  # check: no hash-consed points;
# keyed: the first-pass classification (no memo on combinatorial keys) (issue 17);
# no-axis: AlgorithmNoAxis without the translated group of F (issue 13)


def legacy(part: str) -> bool:
    """True when ``KVERIFY_LEGACY`` selects the old implementation of ``part``."""
    raw = os.environ.get("KVERIFY_LEGACY")
    if not raw:
        return False
    names = {s.strip() for s in raw.split(",")}
    return part in names or "all" in names
