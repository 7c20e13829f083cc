"""Exhaustive scan of small grid configurations for the theorems of Chapters 3-5.

Every congruence class of placements on the ``s x s`` square patch (``kverify.enumerate``,
orderly generation, one placement per class) with ``1 <= n <= max_n`` robots,
``1 <= m <= max_m`` fixed points and ``1 <= k <= max_k`` is classified. For the one-axis model
every essentially different placement of the agreed y-axis is used
(``kverify.enumerate.axis_placements``, docs/interpretations.md 3.2). Two comparisons per
configuration:

* one-axis: the classifier's verdict against kverify's own literal reading of the criteria of
  Theorems 3.3.1, 3.6.1, 3.7.1-3.7.4 (:mod:`kverify.models.orbitcount`);
* every model: a verdict resting on a symmetry theorem against the symmetric-adversary
  obstruction (``agree`` of the classifier's JSON contract).

The scan is time-boxed: when the limit is hit the evidence says ``incomplete`` and how far it
got, and the claim is never verified from it.
"""

from __future__ import annotations

import time
from collections import defaultdict
from typing import Any

__all__ = ["grid_scan", "scan_evidence", "SCAN_MODELS", "grid_configurations"]

SCAN_MODELS = ("one-axis", "no-axis", "opaque-complete")
_CACHE: dict[tuple, dict] = {}


def _bound(s: int, max_n: int, max_m: int, max_k: int) -> str:
    return (f"every congruence class on the {s}x{s} square patch with 1 <= n <= {max_n}, "
            f"1 <= m <= {max_m}, 1 <= k <= {max_k} (robots off fixed points); one-axis: every "
            "placement of the y-axis")


def grid_configurations(s: int, max_n: int, max_m: int, max_k: int):
    from ..enumerate import SQUARE, Spec, leaves
    from ..enumerate.convert import to_configuration

    for n in range(1, max_n + 1):
        for m in range(1, max_m + 1):
            sp = Spec(SQUARE, s, n, m, "congruence")
            for x in leaves(sp):
                for k in range(1, max_k + 1):
                    yield to_configuration(x, sp, k)


def _record(stats: dict, key: str, ok: bool, what: str) -> None:
    st = stats[key]
    st["checked"] += 1
    if not ok:
        st["bad"] += 1
        if len(st["examples"]) < 3:
            st["examples"].append(what)


def _scan_one(c, stats: dict) -> None:
    from ..classify import classify_all
    from ..enumerate import axis_placements
    from ..fileformat import dumps
    from ..search.properties import literal_one_axis

    for _, cc in axis_placements(c):
        r = classify_all(cc, ["one-axis"])["models"]["one-axis"]
        cid, unsolvable = literal_one_axis(cc)
        mine = "unsolvable" if unsolvable else "solvable"
        for t in set(r["theorems"]) | {cid[4:]}:
            ok = r["verdict"] == mine and cid[4:] in r["theorems"]
            _record(stats, f"literal:thm-{t}", ok, f"{dumps(cc)}: classifier {r['verdict']} "
                    f"({r['theorems']}), literal {mine} ({cid})")
        for t in r["theorems"]:
            _record(stats, f"agree:one-axis:thm-{t}", r["agree"] is not False,
                    f"{dumps(cc)}: {r['verdict']} by {t}, obstruction "
                    f"{r['obstruction'].get('found')}")
    out = classify_all(c, list(SCAN_MODELS[1:]))["models"]
    for model, r in out.items():
        for t in r["theorems"]:
            _record(stats, f"agree:{model}:thm-{t}", r["agree"] is not False,
                    f"{dumps(c)}: {r['verdict']} by {t}, obstruction "
                    f"{r['obstruction'].get('found')}")


def grid_scan(s: int = 3, max_n: int = 4, max_m: int = 3, max_k: int = 3,
              time_limit: float = 240.0) -> dict[str, Any]:
    """Run (once per bound; cached) the scan; per-comparison counts and first disagreements."""
    key = (s, max_n, max_m, max_k, time_limit)
    if key in _CACHE:
        return _CACHE[key]
    stats: dict = defaultdict(lambda: {"checked": 0, "bad": 0, "examples": []})
    start, done, complete = time.perf_counter(), 0, True
    for c in grid_configurations(s, max_n, max_m, max_k):
        if time.perf_counter() - start > time_limit:
            complete = False
            break
        _scan_one(c, stats)
        done += 1
    result = {"bound": _bound(s, max_n, max_m, max_k), "configurations": done,
              "complete": complete, "seconds": round(time.perf_counter() - start, 1),
              "stats": {k: dict(v) for k, v in stats.items()}}
    _CACHE[key] = result
    return result


def scan_evidence(claim: str, scan: dict[str, Any], partial: bool = False) -> dict[str, Any]:
    """The evidence of the scan for ``claim`` (all comparisons that mention it)."""
    rows = {k: v for k, v in scan["stats"].items() if k.split(":")[-1] == claim}
    checked = sum(v["checked"] for v in rows.values())
    bad = {k: v for k, v in rows.items() if v["bad"]}
    if bad:
        outcome = "fail"
    elif not scan["complete"] or checked == 0:
        outcome = "incomplete"
    else:
        outcome = "pass"
    parts = [f"{k.rsplit(':', 1)[0]}: {v['checked']} checked, {v['bad']} disagree"
             for k, v in sorted(rows.items())]
    ev = {"outcome": outcome, "bound": scan["bound"] + ("" if scan["complete"] else
                                                         f" (stopped after "
                                                         f"{scan['configurations']} configurations)"),
          "applicable": checked, "partial": partial or None,
          "instances": scan.get("configurations"), "exercised": checked,
          "exhaustive": (f"every congruence class of the bound ({scan.get('configurations')} "
                         "configurations)") if scan["complete"] else None,
          "detail": "; ".join(parts) or "no configuration in the bound rests on this claim"}
    if bad:
        ev["refutes"] = "argument" if any(k.startswith("agree") for k in bad) else "statement"
        ev["examples_of_disagreement"] = [x for v in bad.values() for x in v["examples"]][:3]
    return ev
