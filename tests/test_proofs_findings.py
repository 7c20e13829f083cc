"""Committed findings as claims evidence (kverify.proofs.render.findings,
kverify.proofs.run_claims.finding_evidence): every metadata file under counterexamples/, at any
depth, is read as data (never executed); the readings a trace ran under come from its trace file;
a run that ends in an undefined plan is gap evidence; a run from a configuration the thesis
declares unsolvable is a negative control, not a counterexample (issue 16)."""

from __future__ import annotations

import json
import os

import pytest

from kverify.errors import InputError
from kverify.proofs.render import findings
from kverify.proofs.run_claims import finding_evidence

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def _metadata_files(root: str, enumerations: bool = False) -> set[str]:
    """Finding metadata files; those of enumeration folders only with ``enumerations``."""
    from kverify.proofs.render import is_enumeration_folder

    out = set()
    for d, _, files in os.walk(os.path.join(root, "counterexamples")):
        if not enumerations and any(is_enumeration_folder(a) for a in _ancestors(d, root)):
            continue
        for f in files:
            if f.endswith(".json") and not f.endswith((".config.json", ".trace.json")):
                with open(os.path.join(d, f), encoding="utf-8") as fh:
                    meta = json.load(fh)
                if isinstance(meta, dict) and meta.get("id") and meta.get("claim"):
                    out.add(os.path.relpath(os.path.join(d, f), root))
    return out


def _ancestors(d: str, root: str) -> list[str]:
    out, base = [], os.path.join(root, "counterexamples")
    while len(d) > len(base):
        out.append(d)
        d = os.path.dirname(d)
    return out


def test_every_committed_finding_is_read_at_any_depth():
    """Every finding outside an enumeration folder is a registry finding; the findings of an
    enumeration folder (one ``kverify check --enumerate`` output) are counted by the folder's
    summary, not read one by one (``kverify.proofs.render.is_enumeration_folder``)."""
    from kverify.proofs.render import enumeration_folders

    got = {m["_path"] for m in findings(ROOT)}
    want = _metadata_files(ROOT)
    assert want == got, sorted(want ^ got)
    bulk = _metadata_files(ROOT, enumerations=True) - want
    folders = [f["path"] for f in enumeration_folders(ROOT)]
    assert all(any(p.startswith(f + os.sep) for f in folders) for p in bulk)
    deep = [p for p in want if p.count(os.sep) >= 3]           # counterexamples/a/b/x.json
    assert deep, "the checkout has findings in deeper folders (counterexamples/opaque/...)"
    assert not any(p.endswith("summary.json") for p in got)    # a command's output, no finding
    ev = finding_evidence(ROOT)
    ids = {e["check"] for evs in ev.values() for e in evs}
    for m in findings(ROOT):
        if m.get("kind") != "search" and m.get("claim"):
            assert m["id"] in ids, m["_path"]


def test_committed_u1_runs_are_negative_controls_and_undefined_plans_are_gaps():
    ev = finding_evidence(ROOT)["thm-5.3.14"]
    u1 = [e for e in ev if "066ae08f" in e["check"]]           # o1-u1-k1: C(0) in U1
    assert u1 and all(e["outcome"] == "note" and "unsolvable" in e["negative_control"]
                      for e in u1)
    m21 = [e for e in ev if "32efe201-livelock" in e["check"]]  # repair: M21 has no case
    assert m21 and all(e["outcome"] == "gap" and "M21" in e["gap"]["plan"] for e in m21)
    assert all(e["readings"]["opaque.p7-vacuous"] == "nonempty" for e in m21)  # from the trace
    stuck = [e for e in ev if "121a8908" in e["check"]]        # every robot 'not the mover'
    assert stuck and stuck[0]["outcome"] == "fail"


def _write(path: str, data: object) -> None:
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", encoding="utf-8") as fh:
        json.dump(data, fh) if not isinstance(data, str) else fh.write(data)


def _trace(reason: str, readings: dict) -> dict:
    return {"format": "kverify-trace", "model": "no-axis", "readings": readings,
            "config": {"k": 1, "fixed": [["-4", "0"], ["4", "0"]],
                       "robots": [["4", "8/3"], ["6", "7"]]},
            "events": [{"kind": "look", "robot": 0, "reason": reason}],
            "result": {"stopped": "stuck"}, "check": {"kind": "livelock"}}


def test_nested_findings_in_a_tree(tmp_path):
    root = str(tmp_path)
    deep = os.path.join(root, "counterexamples", "x", "y")
    for name, reason in (("stuck", "Phase2: not the robot that moves"),
                         ("undef", "Phase2: undefined: no case applies")):
        _write(os.path.join(deep, f"{name}.json"),
               {"id": name, "claim": "thm-4.5.4", "kind": "trace", "found_by": "kverify check c.json --algorithm no-axis",
                "replay": ["replay", f"counterexamples/x/y/{name}.trace.json", "--json"],
                "expect": {}, "summary": name, "meaning": ""})
        _write(os.path.join(deep, f"{name}.trace.json"),
               _trace(reason, {"no-axis.D_j2": "D"}))
    _write(os.path.join(deep, "summary.json"), {"instances": 3})           # not a finding
    _write(os.path.join(deep, "a.config.json"), {"k": 1})
    os.symlink(os.path.join(deep, "stuck.json"), os.path.join(deep, "link.json"))
    got = findings(root)
    assert [m["_path"] for m in got] == [os.path.join("counterexamples", "x", "y", f)
                                         for f in ("stuck.json", "undef.json")]
    ev = {e["check"]: e for e in finding_evidence(root)["thm-4.5.4"]}
    assert ev["stuck"]["outcome"] == "fail" and ev["stuck"]["refutes"] == "statement"
    assert ev["stuck"]["readings"]["no-axis.D_j2"] == "D"                  # from its trace
    assert ev["undef"]["outcome"] == "gap" and "undefined" in ev["undef"]["gap"]["plan"]


def test_a_replay_path_outside_the_tree_is_not_followed(tmp_path):
    root = str(tmp_path)
    outside = os.path.join(root, "elsewhere.trace.json")
    _write(outside, _trace("x: undefined: y", {"no-axis.D_j2": "D"}))
    _write(os.path.join(root, "counterexamples", "t", "f.json"),
           {"id": "f", "claim": "thm-4.5.4", "kind": "trace",
            "replay": ["replay", "elsewhere.trace.json"], "summary": "s"})
    (e,) = finding_evidence(root)["thm-4.5.4"]
    assert e["outcome"] == "fail" and "gap" not in e        # the outside trace was not read


def test_malformed_metadata_is_an_input_error(tmp_path):
    _write(os.path.join(str(tmp_path), "counterexamples", "a", "b", "bad.json"), "{not json")
    with pytest.raises(InputError) as e:
        findings(str(tmp_path))
    assert "bad.json" in str(e.value)
