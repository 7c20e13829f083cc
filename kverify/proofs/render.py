"""Render the claims table (text and ``docs/claims.md``) and ``counterexamples/README.md``.

Both files are generated from data (``proofs/results.json`` and the findings' metadata), never
typed by hand: ``kverify proofs --write-docs`` and ``kverify proofs --write-readme``.
"""

from __future__ import annotations

import json
import os
from collections import Counter

__all__ = ["summary_line", "evidence_line", "text_table", "claims_markdown",
           "findings", "readme_markdown", "reading_summary"]


def _readings_text(r: dict | None) -> str:
    return ", ".join(f"{k}={v}" for k, v in (r or {}).items())


DETAIL_CHARS = 6000
"""docs/claims.md prints at most this many characters of one piece of evidence's detail (the whole
detail stays in proofs/results.json)."""


def evidence_line(e: dict) -> str:
    """One line per piece of evidence: method, check, outcome, bound/examples/seed, weight
    (instances run / exercised), readings, detail."""
    where = e.get("bound") or (f"{e['examples']} examples, seed {e.get('seed')}"
                               if "examples" in e else "")
    if e.get("instances") is not None or e.get("exercised") is not None:
        ran = e.get("instances", e.get("applicable", "?"))     # applicable: those it ran on
        where += (f"; {ran} instances, {e.get('exercised', '?')} exercised"
                  + (", exhaustive" if e.get("exhaustive") else ""))
    if e.get("readings"):
        where += f"; readings {_readings_text(e['readings'])}"
    refutes = f" [refutes the {e['refutes']}]" if e.get("outcome") == "fail" and \
        e.get("refutes") else ""
    cx = f" -> {e['counterexample']}" if e.get("counterexample") else ""
    detail = str(e.get("detail", ""))
    if len(detail) > DETAIL_CHARS:
        detail = (detail[:DETAIL_CHARS] + f" ... ({len(detail) - DETAIL_CHARS} more characters "
                  "in proofs/results.json)")
    return (f"{e.get('method')}/{e.get('check')}: {e.get('outcome')}{refutes} "
            f"({where}; {e.get('seconds', 0)} s) {detail}{cx}")


def _status_text(c: dict) -> str:
    s = c["status"]
    if s == "refuted":
        kinds = {e.get("refutes") for e in c["evidence"] if e.get("outcome") == "fail"}
        return "refuted (statement)" if "statement" in kinds else "refuted (argument)"
    return s


_ORDER = ("verified", "refuted", "reading-dependent", "gap", "unchecked", "not-checkable")


def summary_line(results: dict) -> str:
    counts = Counter(c["status"] for c in results.get("claims", []))
    return ", ".join(f"{counts.get(s, 0)} {s}" for s in _ORDER)


def _weight_text(c: dict) -> str:
    return (f"instances {c.get('instances')}, exercised {c.get('exercised')}"
            + (f", weight from {', '.join(c['weighty'])}" if c.get("weighty") else ""))


def _split_text(c: dict) -> str:
    r = c.get("readings") or {}
    parts = []
    for key in ("fail", "pass", "undecided"):
        if r.get(key):
            parts.append(f"{key}: " + " | ".join(_readings_text(x) for x in r[key]))
    return "; ".join(parts)


def reading_summary(c: dict) -> dict | None:
    """Which readings hold and which fail for a claim whose status depends on them: the
    combinations of the readings its evidence varies, counted (``fail``, ``hold``,
    ``undecided``), per value of each reading, and the failing evidence with its readings.
    None when the entry has no reading split.

    Examples
    --------
    >>> s = reading_summary({"readings": {"fail": [{"a": "1"}], "pass": [{"a": "2"}],
    ...                                   "undecided": []}, "evidence": []})
    >>> s["counts"], s["by_value"]["a=1"]
    ({'fail': 1, 'hold': 1, 'undecided': 0}, {'fail': 1, 'hold': 0, 'undecided': 0})
    """
    r = c.get("readings") or {}
    if not any(k in r for k in ("fail", "pass", "undecided")):
        return None
    groups = {"fail": r.get("fail") or [], "hold": r.get("pass") or [],
              "undecided": r.get("undecided") or []}
    names = sorted({n for g in groups.values() for combo in g for n in combo})
    by_value: dict[str, dict[str, int]] = {}
    for key, combos in groups.items():
        for combo in combos:
            for n, v in combo.items():
                d = by_value.setdefault(f"{n}={v}", {"fail": 0, "hold": 0, "undecided": 0})
                d[key] += 1
    failing = [e for e in c.get("evidence", []) if e.get("outcome") == "fail"]
    return {"names": names, "counts": {k: len(v) for k, v in groups.items()},
            "groups": groups, "by_value": dict(sorted(by_value.items())),
            "failing": [(e.get("check"), e.get("readings") or {}) for e in failing]}


def _readings_md(c: dict, limit: int = 8) -> str:
    """The reading block of a claim in ``docs/claims.md`` (see :func:`reading_summary`)."""
    s = reading_summary(c)
    if s is None:
        return ""
    n = s["counts"]
    total = sum(n.values())
    out = [f"**Readings:** {total} combination(s) of the {len(s['names'])} reading(s) the "
           f"evidence varies ({', '.join(s['names'])}): **{n['fail']} fail**, "
           f"**{n['hold']} hold** (every check run under it passed, at least one of them not "
           f"partial), {n['undecided']} undecided (no evidence under it, a check incomplete, or "
           "only partial checks).\n\n"]
    for key, label in (("fail", "Fail"), ("hold", "Hold"), ("undecided", "Undecided")):
        combos = s["groups"][key]
        shown = "; ".join(_readings_text(x) for x in combos[:limit]) or "none"
        more = f" (and {len(combos) - limit} more)" if len(combos) > limit else ""
        out.append(f"* {label} ({len(combos)}): {_md_cell(shown)}{more}\n")
    out.append("* By value (fail / hold / undecided combinations): " + _md_cell("; ".join(
        f"{k}: {d['fail']} / {d['hold']} / {d['undecided']}"
        for k, d in s["by_value"].items())) + "\n")
    if s["failing"]:
        out.append(f"* Failing evidence ({len(s['failing'])}): " + _md_cell("; ".join(
            f"{ch} ({_readings_text({k: v for k, v in rd.items() if k in s['names']})})"
            for ch, rd in s["failing"][:limit]))
            + (f" (and {len(s['failing']) - limit} more)" if len(s["failing"]) > limit else "")
            + "\n")
    return "".join(out) + "\n"


def _gap_text(g: dict) -> str:
    where = f"l.{g['line']}: " if g.get("line") else ""
    quote = f"\"{g['passage']}\"" if g.get("passage") else ""
    checks = "; ".join(
        f"{x.get('check')}: " + (f"\"{x['passage']}\"" if x.get("passage") else "")
        + (f" -- missing: {x['missing']}" if x.get("missing") else "")
        + (f" ({x['cases']} cases)" if x.get("cases") else "")
        + (f" -- {x['undefined_step']}" if isinstance(x.get("undefined_step"), str) else "")
        for x in g.get("checks", []) if isinstance(x, dict)
        and any(x.get(k) for k in ("passage", "missing", "cases", "undefined_step")))
    return (f"{where}{quote}" + (f" -- {g['what']}" if g.get("what") else "")
            + (f" (findings: {', '.join(g['findings'])})" if g.get("findings") else "")
            + (("; " if where or quote else "") + checks if checks else ""))


def text_table(results: dict) -> str:
    """The table printed by ``kverify proofs``."""
    rows = results.get("claims", [])
    width = max([len(c["id"]) for c in rows] + [5])
    lines = [f"{'claim':<{width}}  {'status':<19}  title"]
    for c in rows:
        lines.append(f"{c['id']:<{width}}  {_status_text(c):<19}  {c['title']}")
        for e in c["evidence"]:
            lines.append(f"{'':<{width}}    {evidence_line(e)}")
        for e in c.get("findings", []):
            lines.append(f"{'':<{width}}    finding (note{'' if e.get('test_variant') else ', a definition: gap'}): "
                         f"{evidence_line(e)}")
        if c.get("why") and c["status"] in ("not-checkable", "unchecked"):
            lines.append(f"{'':<{width}}    why: {c['why']}")
        if c.get("gap"):
            lines.append(f"{'':<{width}}    gap: {_gap_text(c['gap'])}")
        if _split_text(c):
            n = (reading_summary(c) or {}).get("counts", {})
            lines.append(f"{'':<{width}}    readings ({n.get('fail', 0)} fail, "
                         f"{n.get('hold', 0)} hold, {n.get('undecided', 0)} undecided): "
                         f"{_split_text(c)}")
        if c.get("evidence"):
            lines.append(f"{'':<{width}}    weight: {_weight_text(c)}")
    for k in results.get("corrections", []):
        lines.append(f"correction of {k['claim']} ({k['kind']}): {k['status']}: "
                     f"{k['statement']}")
    lines.append(f"\n{summary_line(results)} (of {len(rows)} claims)")
    return "\n".join(lines)


_HEADER = """# Claims of the thesis and their status in kverify

Generated by `kverify proofs --write-docs` from `proofs/results.json` (do not edit by hand);
claims come from `proofs/claims.toml`. Results generated {generated}.

Status rule (mechanical, `kverify/proofs/run_claims.py`): **not-checkable** when the claim is marked
so (reason given); **refuted** when a check failed independently of every reading (the evidence
says whether the failure refutes the *statement* or only the thesis's *argument*, and names the
counterexample file), or failed under every combination of the claim's readings;
**reading-dependent** when checks failed under some readings only (`kverify proofs
--list-readings`; the entry lists the readings that fail, pass, or stay undecided);
**gap** when nothing failed but the text leaves a step undefined (the passage is quoted) or a
finding names the definition; **verified** when every registered check passed and at least one
carries weight: it checks the claim itself (evidence marked *partial* -- a necessary condition
such as "no symmetric-adversary obstruction" or a few seeded simulations of an algorithm --
never does), a planted violation of it is caught by the tests (`kverify proofs --vacuity`,
`kverify/proofs/vacuity.py`), and it is exhaustive over a named family (a symbolic proof, every
tuple or grid class of a bound) or exercised the claim on at least {min_exercised} instances;
**unchecked** otherwise (the reason says which condition is missing). Every claim lists its
*instances* (run) and *exercised* (its hypothesis held, or the algorithm entered the phase).
"Verified" is never more than "within the stated bound"; planned kinds of check that kverify
does not run for a claim are listed as *not run*. Findings of other kinds
(`counterexamples/classifier`, `trace`, `enumerate`) that name a theorem are failing evidence
for it: against an algorithm theorem an engine or model-checking trace refutes the *statement*
as kverify reads the algorithm (under the readings it ran with); anything else refutes the
*argument*. Findings about deliberately broken test variants change nothing.

Corrected statements and missing rules (`proofs/corrections.toml`) are listed after the
evidence of each claim and together at the end, each with the check that tests it: *checked*
(its own exhaustive check passed), *supported* (the evidence under the proposed rule passed),
*undecided*, *contradicted* or *unchecked*.

Reproduce: `kverify proofs --run --max-examples 100 --seed 0 --write-docs --write-readme`
(seeded, so deterministic; saved findings in `counterexamples/search/` are re-checked first;
expensive properties cap their examples and the evidence records the number actually run and
how many exercised the claim).

Summary: {summary} (of {total} claims).

| claim | status | title | evidence |
|---|---|---|---|
"""


def _md_cell(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", " ")


def claims_markdown(results: dict) -> str:
    """``docs/claims.md``: the table plus one section per claim with checks."""
    rows = results.get("claims", [])
    out = [_HEADER.format(generated=results.get("generated", "?"), summary=summary_line(results),
                          total=len(rows), min_exercised=results.get("min_exercised", 50))]
    corrections: dict[str, list[dict]] = {}
    for k in results.get("corrections", []):
        corrections.setdefault(k["claim"], []).append(k)
    for c in rows:
        ev = "; ".join(f"{e.get('method')}: {e.get('outcome')}" for e in c["evidence"])
        if not ev:
            ev = c.get("why", "")
        out.append(f"| {c['id']} | {_status_text(c)} | {_md_cell(c['title'])} | "
                   f"{_md_cell(ev)} |\n")
    out.append("\n## Evidence\n")
    for c in rows:
        if not c["evidence"] and not c.get("findings") and c["id"] not in corrections:
            continue
        out.append(f"\n### {c['id']} — {_status_text(c)}\n\n{c['title']}\n\n")
        if c.get("evidence"):
            out.append(f"Weight: {_weight_text(c)}.\n\n")
        if c.get("gap"):
            out.append(f"Gap: {_md_cell(_gap_text(c['gap']))}\n\n")
        if reading_summary(c) is not None:
            out.append(_readings_md(c))
        if c.get("why") and c["status"] in ("unchecked",):
            out.append(f"Why: {_md_cell(c['why'])}\n\n")
        for e in c["evidence"]:
            out.append(f"* {_md_cell(evidence_line(e))}\n")
            for x in e.get("examples_of_disagreement", []):
                out.append(f"  * {_md_cell(x)}\n")
        for e in c.get("findings", []):
            out.append(f"* finding ({'a test variant: no status change' if e.get('test_variant') else 'on a definition: makes it a gap'}): "
                       f"{_md_cell(evidence_line(e))}\n")
        if c.get("not_run"):
            out.append(f"* not run: {', '.join(c['not_run'])}\n")
        for k in corrections.get(c["id"], []):
            out.append(_correction_md(k))
    if results.get("corrections"):
        out.append("\n## Corrected statements and missing rules\n\n"
                   "| claim | original status | proposal | status of the proposal |\n"
                   "|---|---|---|---|\n")
        for k in results["corrections"]:
            out.append(f"| {k['claim']} | {k.get('original_status')} | "
                       f"{_md_cell(k['kind'] + ': ' + k['statement'])} | {k['status']} |\n")
    return "".join(out)


def _correction_md(k: dict) -> str:
    lines = [f"\n**Proposed {k['kind']}** ({k['status']}): {_md_cell(k['statement'])}\n"]
    if k.get("why"):
        lines.append(f"\n*Why:* {_md_cell(k['why'])}\n")
    for e in k.get("evidence", []):
        role = " (shows the original failing)" if e.get("role") == "problem" else ""
        lines.append(f"* {_md_cell(evidence_line(e))}{role}\n")
    return "".join(lines)


def findings(root: str) -> list[dict]:
    """Every finding's metadata under ``counterexamples/`` (sorted by path), at any depth
    (``counterexamples/<kind>/<id>.json`` and deeper, e.g. ``counterexamples/opaque/repair/``).

    A finding's metadata is a JSON object with ``id``, ``claim`` and ``kind``; other JSON files
    (``*.config.json``, ``*.trace.json``, a command's ``summary.json``) are not findings. Files
    are read as data only (bounded, never imported or executed); symbolic links are not
    followed. A malformed metadata file is an :class:`~kverify.errors.InputError` naming it.
    """
    from ..errors import InputError
    from ..fileformat import loads_json, read_text

    base = os.path.join(root, "counterexamples")
    paths = []
    for d, dirs, files in os.walk(base):           # followlinks=False
        dirs.sort()
        if is_enumeration_folder(d):
            dirs[:] = []                       # its findings are counted, not listed
            continue
        paths += [os.path.join(d, f) for f in files if f.endswith(".json")
                  and not f.endswith((".config.json", ".trace.json"))
                  and not os.path.islink(os.path.join(d, f))]
    out = []
    for path in sorted(paths):
        meta = loads_json(read_text(path), path)
        if not isinstance(meta, dict) or not all(isinstance(meta.get(k), str) and meta.get(k)
                                                 for k in ("id", "kind")) \
                or "claim" not in meta:
            continue                                   # not a finding (e.g. summary.json)
        if not isinstance(meta.get("claim"), (str, type(None))):
            raise InputError(path, "claim", "not a string")
        meta["_path"] = os.path.relpath(path, root)
        meta["_abs"] = os.path.abspath(path)
        out.append(meta)
    return out


def is_enumeration_folder(d: str) -> bool:
    """A folder below ``counterexamples/<kind>/`` holding the output of one ``kverify check
    --enumerate`` run: a ``<folder>.summary.json`` beside it (the command's ``--json`` output).
    Its findings (one per class, hundreds of them) are not registry findings one by one: the
    claims read the same classes through their grid checks (e.g. ``kverify.proofs.chapter5``'s
    ``grid5_evidence``), ``counterexamples/README.md`` lists the folder with its counts
    (:func:`enumeration_folders`), and ``tests/test_counterexamples.py`` replays a sample."""
    return os.path.isfile(d.rstrip(os.sep) + ".summary.json")


def enumeration_folders(root: str) -> list[dict]:
    """``{"path", "summary"}`` of every enumeration folder (:func:`is_enumeration_folder`),
    its summary read as data (bounded)."""
    from ..fileformat import loads_json, read_text

    out = []
    for d, dirs, _ in os.walk(os.path.join(root, "counterexamples")):
        dirs.sort()
        if is_enumeration_folder(d):
            dirs[:] = []
            path = d.rstrip(os.sep) + ".summary.json"
            data = loads_json(read_text(path), path)
            summ = data.get("summary") if isinstance(data, dict) else None
            out.append({"path": os.path.relpath(d, root),
                        "summary": summ if isinstance(summ, dict) else {}})
    return sorted(out, key=lambda e: e["path"])


def readme_markdown(root: str) -> str:
    """``counterexamples/README.md`` from the findings' metadata."""
    fs = findings(root)
    folders = enumeration_folders(root)
    out = ["# Counterexamples and findings\n\n",
           "Generated by `kverify proofs --write-readme` from the metadata files "
           "`counterexamples/<kind>/<id>.json` (do not edit by hand). Each finding is produced "
           "by running kverify; `tests/test_counterexamples.py` replays every one and checks "
           "its `expect` entries.\n\n",
           f"{len(fs)} finding(s).\n"]
    for m in fs:
        replay = "kverify " + " ".join(m.get("replay", []))
        out.append(f"\n## {m.get('id')}\n\n"
                   f"* **Claim:** {m.get('claim')}\n"
                   f"* **Kind:** {m.get('kind')} (`{m['_path']}`)\n"
                   f"* **Found by:** `{m.get('found_by')}`\n"
                   f"* **Replay:** `{replay}` (expect {json.dumps(m.get('expect'))})\n"
                   f"* **Summary:** {m.get('summary')}\n"
                   f"* **Meaning:** {m.get('meaning')}\n")
    if folders:
        out.append("\n## Enumeration folders\n\n"
                   "The output of one `kverify check --enumerate` run each (a counterexample per "
                   "class; the folder's own README or summary says what they mean). The claims "
                   "read these classes through their grid checks; the replay test replays a "
                   "sample of each folder.\n\n| folder | classes | outcomes | states |\n"
                   "|---|---|---|---|\n")
        for e in folders:
            sm = e["summary"]
            outs = ", ".join(f"{k}: {v}" for k, v in sorted((sm.get("outcomes") or {}).items()))
            out.append(f"| `{e['path']}` | {sm.get('instances', '?')} | {outs} | "
                       f"{sm.get('states', '?')} |\n")
    return "".join(out)
