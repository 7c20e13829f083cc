"""The scan loop the definition cross-checks share: run a check over items, count per reading.

A check is called as ``fn(item, rec)`` and reports each comparison with
``rec(claim, reading, ok, what, positive=False)``; the loop stops at ``max_items`` items (a
count, for tests) or after ``time_limit`` CPU seconds, and says whether it completed. Used by
:func:`kverify.proofs.crosscheck_defs.scan_defs` (a claim's own grid) and
:func:`kverify.proofs.crosscheck_regions.proposal_evidence` (the family of a correction's
proposal), whose evidence :func:`proposal_summary` words.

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

__all__ = ["run_scan", "proposal_summary"]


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


def proposal_summary(sc: dict, family: str,
                     note: Callable[[dict], str] | None = None) -> dict:
    """The evidence of a correction's check from its scan ``sc`` (:func:`run_scan`) over
    ``family``: ``pass`` when no comparison disagrees on the whole family, ``fail`` on a
    disagreement, ``incomplete`` when the scan stopped first (or compared nothing); ``note``
    adds a clause to the detail from the scan's stats (the gap cases it counted)."""
    stats, done, complete = sc["stats"], sc["items"], sc["complete"]
    examples = [e for r, st in stats.items() if r != "gap" for e in st["examples"]][:3]
    bad = sum(st["bad"] for st in stats.values())
    compared = sum(st["checked"] for r, st in stats.items() if r != "gap")
    outcome = "fail" if bad else ("pass" if complete and compared else "incomplete")
    parts = "; ".join(f"{r}: {st['checked']} comparisons, {st['bad']} disagree "
                      f"({st['positive']} non-trivial)"
                      for r, st in sorted(stats.items()) if r != "gap")
    out = {"outcome": outcome,
           "detail": f"{done} items{'' if complete else ' (scan stopped)'} of {family}: {parts}"
                     + (f"; {note(stats)}" if note is not None else ""),
           "bound": family, "disagreements": bad, "instances": done, "exercised": compared,
           "seconds": sc["seconds"]}
    if examples:
        out["examples"] = examples
    return out

