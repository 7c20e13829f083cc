"""The scan loop the definition cross-checks share: run a check over items, count per reading.

A check is called as ``fn(item, rec)`` and reports each comparison with
``rec(claim, reading, ok, what, positive=False)``; the loop stops at ``max_items`` items (a
count, for tests) or after ``time_limit`` CPU seconds, and says whether it completed. Used by
:func:`kverify.proofs.crosscheck_defs.scan_defs` (a claim's own grid) and
:func:`kverify.proofs.crosscheck_regions.proposal_evidence` (the family of a correction's
proposal).

>>> def fn(x, rec):
...     rec("c", "even", x % 2 == 0, f"{x} is odd", positive=x > 0)
>>> out = run_scan(range(4), fn, time_limit=1e9, max_items=3)
>>> out["items"], out["complete"], out["stats"]["even"]["checked"], out["stats"]["even"]["bad"]
(3, False, 3, 1)
>>> out["stats"]["even"]["examples"]
['1 is odd']
"""

from __future__ import annotations

import time
from typing import Any, Callable, Iterable

__all__ = ["run_scan"]


def run_scan(items: Iterable[Any], fn: Callable[[Any, Callable[..., None]], None],
             time_limit: float, max_items: int | None = None) -> dict:
    """``{items, complete, stats, seconds}``: ``stats`` per reading ``{checked, bad, positive,
    examples}`` (the first 3 disagreements, and the first 3 cases of the reading ``gap``)."""
    stats: dict[str, dict] = {}

    def rec(_claim: str, reading: str, ok: bool, what: str, positive: bool = False) -> None:
        st = stats.setdefault(reading, {"checked": 0, "bad": 0, "positive": 0,
                                        "examples": []})
        st["checked"] += 1
        st["positive"] += bool(positive)
        if (not ok or reading == "gap") and len(st["examples"]) < 3:
            st["examples"].append(what)
        st["bad"] += not ok

    start, done, complete = time.process_time(), 0, True
    for item in items:
        if (max_items is not None and done >= max_items) or \
                time.process_time() - start > time_limit:
            complete = False
            break
        fn(item, rec)
        done += 1
    return {"items": done, "complete": complete, "stats": stats,
            "seconds": round(time.process_time() - start, 1)}
