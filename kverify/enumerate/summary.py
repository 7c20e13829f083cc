"""Aggregated counts, the Markdown summary and the findings of an enumeration run.

A *disagreement* is one (class, model) pair whose classification has ``agree == false``: the
thesis's verdict and the independent obstruction check differ. Every disagreement becomes a
finding in ``counterexamples/`` (the shared format: ``<id>.json`` metadata and
``<id>.config.json``), replayed by ``kverify classify <config> --json``.

Examples
--------
>>> claim_of({"theorems": ["Theorem 3.3.1"]})
'thm-3.3.1'
>>> claim_of({"theorems": ["lem-4.2.1"]})
'lem-4.2.1'
>>> claim_of({})
'obs-enumerate'
"""

from __future__ import annotations

import os
import re
from typing import Any

from ..fileformat import write_json_atomic

__all__ = ["Aggregator", "command_for", "markdown_summary", "write_findings", "claim_of", "run_name",
           "MAX_LISTED"]

MAX_LISTED = 50
_CLAIM = re.compile(r"^(thm|lem|def|obs|cor|prop)-[0-9A-Za-z.\-]+$")
_NUMBER = re.compile(r"(\d+(?:\.\d+)+)")


def run_name(spec: dict[str, Any]) -> str:
    """A short name of the run's parameters, e.g. ``square-s4-n2-m1-k1``."""
    name = f"{spec['lattice']}-s{spec['s']}-n{spec['n']}-m{spec['m']}-k{spec['k']}"
    if spec.get("mode", "congruence") != "congruence":
        name += f"-{spec['mode']}"
    if spec.get("allow_on_fixed"):
        name += "-onfixed"
    if not spec.get("orientations", True):
        name += "-asplaced"
    if spec.get("symmetric_only"):
        name += "-symonly"
    if spec.get("models"):
        name += "-" + "+".join(spec["models"])
    if spec.get("classifier") is None:
        name += "-noclassify"
    elif spec["classifier"] != "kverify.classify:classify_all":
        import hashlib

        name += "-c" + hashlib.sha1(spec["classifier"].encode()).hexdigest()[:6]
    return name


class Aggregator:
    """Counts per model, class and verdict (``by_model``), per ``|Aut|``, and disagreements,
    accumulated one record at a time (runs are streamed, never held in memory).

    One flat count per ``(model, class, verdict, agree)`` while streaming; the nested
    ``by_model`` and ``agreement`` tables are built from it once (issue 17: building them per
    result was a third of the parent's work on 33,417 classes).

    Examples
    --------
    >>> agg = Aggregator()
    >>> agg.add({"aut": 2, "models": {"m": [{"class": "I5", "verdict": "unsolvable",
    ...                                       "agree": True}]}})
    >>> agg.by_model, agg.agreement["m"]
    ({'m': {'I5': {'unsolvable': 1}}}, {'agree': 1, 'disagree': 0, 'unknown': 0})
    """

    def __init__(self) -> None:
        self._counts: dict[tuple[Any, Any, Any, Any], int] = {}
        self.by_aut: dict[str, int] = {}
        self.classes = self.disagreements = self.classes_with = 0

    def add(self, rec: dict[str, Any]) -> None:
        """Count one class record."""
        self.classes += 1
        key = "infinite" if rec.get("aut") is None else str(rec["aut"])
        self.by_aut[key] = self.by_aut.get(key, 0) + 1
        bad = 0
        counts = self._counts
        for model, entries in rec.get("models", {}).items():
            for res in entries:
                agree = res.get("agree")
                k = (model, res.get("class"), res.get("verdict"), agree)
                counts[k] = counts.get(k, 0) + 1
                bad += agree is False
        self.disagreements += bad
        self.classes_with += bad > 0

    def export(self) -> dict[str, Any]:
        """The counts as JSON-ready data (a worker's counts of one chunk, for :meth:`merge`).

        Examples
        --------
        >>> a, b = Aggregator(), Aggregator()
        >>> a.add({"aut": None, "models": {"m": [{"class": "X", "verdict": "v", "agree": False}]}})
        >>> b.merge(a.export()); b.merge(a.export())
        >>> b.classes, b.by_aut, b.disagreements, b.agreement["m"]["disagree"]
        (2, {'infinite': 2}, 2, 2)
        """
        return {"counts": [[*k, n] for k, n in self._counts.items()], "by_aut": self.by_aut,
                "disagreements": self.disagreements, "classes_with": self.classes_with,
                "classes": self.classes}

    def merge(self, data: dict[str, Any]) -> None:
        """Add counts exported by :meth:`export` (the result is that of adding the records)."""
        counts = self._counts
        for model, cls, verdict, agree, n in data["counts"]:
            k = (model, cls, verdict, agree)
            counts[k] = counts.get(k, 0) + n
        for key, n in data["by_aut"].items():
            self.by_aut[key] = self.by_aut.get(key, 0) + n
        self.classes += data["classes"]
        self.disagreements += data["disagreements"]
        self.classes_with += data["classes_with"]

    @property
    def by_model(self) -> dict[str, dict[str, dict[str, int]]]:
        """``model -> class -> verdict -> count`` (classes and verdicts as strings)."""
        out: dict[str, dict[str, dict[str, int]]] = {}
        for (model, cls, verdict, _), n in self._counts.items():
            cell = out.setdefault(model, {}).setdefault(str(cls), {})
            cell[str(verdict)] = cell.get(str(verdict), 0) + n
        return out

    @property
    def agreement(self) -> dict[str, dict[str, int]]:
        """``model -> {"agree", "disagree", "unknown"} -> count``."""
        out: dict[str, dict[str, int]] = {}
        for (model, _, _, agree), n in self._counts.items():
            tag = {True: "agree", False: "disagree"}.get(agree, "unknown")
            out.setdefault(model, {"agree": 0, "disagree": 0, "unknown": 0})[tag] += n
        return out

    def result(self, spec: dict[str, Any], enumerated: int) -> dict[str, Any]:
        """The summary dictionary (the ``--json`` contract)."""
        return {"spec": spec, "name": run_name(spec), "classes": self.classes,
                "enumerated": enumerated,
                "symmetric": sum(v for k, v in self.by_aut.items() if k != "1"),
                "by_aut": dict(sorted(self.by_aut.items(), key=lambda kv: _aut_key(kv[0]))),
                "by_model": _sorted_nested(self.by_model),
                "agreement": dict(sorted(self.agreement.items())),
                "disagreements": self.disagreements,
                "classes_with_disagreement": self.classes_with}


def command_for(spec: dict[str, Any]) -> list[str]:
    """The ``kverify enumerate`` argv that runs ``spec`` (the findings' ``found_by``)."""
    argv = ["enumerate", "--grid", str(spec["s"]), "--robots", str(spec["n"]), "--fixed",
            str(spec["m"]), "--k", str(spec["k"]), "--lattice", spec["lattice"]]
    flags = [("mode", "--mode"), ("symmetric_only", "--symmetric-only"),
             ("allow_on_fixed", "--allow-on-fixed")]
    for key, flag in flags:
        if key == "mode":
            if spec.get("mode", "congruence") != "congruence":
                argv += [flag, spec["mode"]]
        elif spec.get(key):
            argv.append(flag)
    if not spec.get("orientations", True):
        argv.append("--as-placed")
    if spec.get("models"):
        argv += ["--models", ",".join(spec["models"])]
    if not spec.get("classifier"):
        argv.append("--no-classify")
    return argv + ["--json"]


def _aut_key(k: str) -> tuple[int, int]:
    return (1, 0) if k == "infinite" else (0, int(k))


def _sorted_nested(d: dict) -> dict:
    return {k: _sorted_nested(v) if isinstance(v, dict) else v for k, v in sorted(d.items())}


def claim_of(model_result: dict[str, Any]) -> str:
    """The claim id (``thm-X.Y.Z``) of the first theorem a model result cites."""
    for th in model_result.get("theorems") or []:
        text = str(th)
        if _CLAIM.match(text):
            return text
        m = _NUMBER.search(text)
        if m:
            low = text.lower()
            kind = ("lem" if low.startswith("lem") else "def" if low.startswith("def")
                    else "obs" if low.startswith("obs") else "thm")
            return f"{kind}-{m.group(1)}"
    return "obs-enumerate"


def write_findings(spec: dict[str, Any], records: list[dict], folder: str,
                   found_by: list[str]) -> dict[str, Any]:
    """Write one finding per disagreement into ``folder``; returns the count and listed ids."""
    ids = []
    for rec in records:
        for bad in rec.get("disagree") or []:
            ids.append(_write_one(spec, rec, bad, folder, found_by))
    return {"dir": folder, "count": len(ids), "ids": ids[:MAX_LISTED]}


def _write_one(spec: dict[str, Any], rec: dict, bad: dict, folder: str,
               found_by: list[str]) -> str:
    model, full = bad["model"], bad["result"]
    suffix = "" if bad["orientation"] == "any" else f"-o{bad['index']}"
    fid = f"enum-{run_name(spec)}-c{rec['id']:06d}-{model}{suffix}"
    cfg = dict(bad["config"])
    cfg["name"] = fid
    cfg_path = os.path.join(folder, f"{fid}.config.json")
    write_json_atomic(cfg_path, cfg)
    verdict, cls = full.get("verdict"), full.get("class")
    meta = {"id": fid, "claim": claim_of(full), "kind": "enumerate", "found_by": found_by,
            "replay": ["classify", os.path.relpath(cfg_path), "--json"],
            "expect": {f"models.{model}.agree": False, f"models.{model}.verdict": verdict},
            "summary": (f"{model}: thesis says {verdict} (class {cls}, "
                        f"{', '.join(map(str, full.get('theorems') or [])) or 'no theorem'}) "
                        f"but the obstruction check disagrees"),
            "meaning": _meaning(model, full, rec, bad["orientation"]),
            "cells": {"lattice": spec["lattice"], "s": spec["s"], "robots": rec["robots"],
                      "fixed": rec["fixed"], "aut": rec.get("aut"),
                      "orientation": bad["orientation"]},
            "thesis": {"model": model, "class": cls, "verdict": verdict,
                       "theorems": list(full.get("theorems") or []),
                       "reason": full.get("reason")},
            "obstruction": full.get("obstruction")}
    write_json_atomic(os.path.join(folder, f"{fid}.json"), meta)
    return fid


def _meaning(model: str, full: dict, rec: dict, orientation: str) -> str:
    obs = full.get("obstruction") or {}
    found = obs.get("found")
    where = ("" if orientation == "any" else
             f", placed with its direction {orientation[5:-1] if orientation.startswith('axis(') else 'in general position'} "
             f"along the agreed y-axis")
    return (f"Found by exhaustive enumeration{where}: for this configuration (|Aut| = "
            f"{rec.get('aut') if rec.get('aut') is not None else 'infinite'}) the thesis's "
            f"criterion for the {model} model gives '{full.get('verdict')}' (class "
            f"{full.get('class')}), while the symmetry-obstruction check "
            f"{'finds an obstruction' if found else 'finds no obstruction'}. Either the "
            f"criterion as stated misses (or over-claims) this case, or kverify's reading of "
            f"it does; the replay command shows both results.")


def markdown_summary(summary: dict[str, Any]) -> str:
    """The Markdown report of one run: parameters, counts per model/class/verdict, findings."""
    sp = summary["spec"]
    lines = [f"### {summary['name']}", "",
             f"{sp['lattice']} lattice, {sp['s']}x{sp['s']} patch, n = {sp['n']} robots, "
             f"m = {sp['m']} fixed points, k = {sp['k']}, mode {sp['mode']}"
             f"{', symmetric classes only' if sp['symmetric_only'] else ''}"
             f"{', robots may stand on fixed points' if sp['allow_on_fixed'] else ''}.", "",
             f"* classes enumerated: {summary['enumerated']}; reported: {summary['classes']}; "
             f"symmetric (|Aut| > 1): {summary['symmetric']}",
             "* |Aut| distribution: " + ", ".join(f"{k}: {v}" for k, v in
                                                  summary["by_aut"].items()),
             f"* disagreements (class, model): {summary['disagreements']} in "
             f"{summary['classes_with_disagreement']} classes", ""]
    if sp.get("orientations", True) and summary["by_model"]:
        lines += ["Models with an agreed y-axis (one-axis, fat-one-axis) are counted once per "
                  "placement of the axis (each line of symmetry of F in both directions up to "
                  "Aut(C), plus one generic placement).", ""]
    lines += _model_table(summary)
    lines += _findings_lines(summary)
    return "\n".join(lines).rstrip() + "\n"


def _model_table(summary: dict[str, Any]) -> list[str]:
    if not summary["by_model"]:
        return ["(no classification: run without --no-classify to classify)", ""]
    verdicts = sorted({v for classes in summary["by_model"].values() for c in classes.values()
                       for v in c})
    out = ["| model | class | " + " | ".join(verdicts) + " | disagree |",
           "|---|---|" + "---|" * (len(verdicts) + 1)]
    for model, classes in summary["by_model"].items():
        for cls, cell in classes.items():
            out.append(f"| {model} | {cls} | " + " | ".join(str(cell.get(v, 0)) for v in verdicts)
                       + " | |")
        out.append(f"| {model} | *all* | " + " | ".join(
            str(sum(c.get(v, 0) for c in classes.values())) for v in verdicts)
            + f" | {summary['agreement'].get(model, {}).get('disagree', 0)} |")
    return out + [""]


def _findings_lines(summary: dict[str, Any]) -> list[str]:
    f = summary.get("findings") or {}
    if not f.get("count"):
        return []
    out = [f"Findings written to `{f['dir']}`: {f['count']}"]
    out += [f"* `{i}`" for i in f["ids"]]
    if f["count"] > len(f["ids"]):
        out.append(f"* ... and {f['count'] - len(f['ids'])} more")
    return out + [""]
