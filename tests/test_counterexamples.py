"""Replay the findings in counterexamples/ (at any depth; a sample of each enumeration folder) through the CLI and check its expectations.

Each metadata file names a ``replay`` argv for ``kverify`` and an ``expect`` object mapping
dotted paths into the replay's ``--json`` output to expected values. The test passes when there
are no findings and fails as soon as one expectation breaks.
"""

from __future__ import annotations

import contextlib
import glob
import io
import json
import os

import pytest

from kverify.cli import main

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ALL_META = sorted(p for p in glob.glob(os.path.join(ROOT, "counterexamples", "**", "*.json"),
                                       recursive=True)
                  if not p.endswith((".config.json", ".trace.json", "summary.json", "index.json")))
SAMPLE_PER_FOLDER = 3


def _replayed(paths: list[str]) -> list[str]:
    """Every finding the registry lists (``kverify.proofs.render.findings``), and of each
    enumeration folder (the output of one ``kverify check --enumerate`` run, hundreds of
    findings of one kind: :func:`kverify.proofs.render.is_enumeration_folder`) the first
    :data:`SAMPLE_PER_FOLDER` by name; :func:`test_every_finding_replays_from_a_file_of_the_checkout`
    checks the replay path of every finding."""
    from kverify.proofs.render import is_enumeration_folder

    out, per_folder = [], {}
    for p in paths:
        folder = os.path.dirname(p)
        if not is_enumeration_folder(folder):
            out.append(p)
        elif per_folder.setdefault(folder, 0) < SAMPLE_PER_FOLDER:
            per_folder[folder] += 1
            out.append(p)
    return out


META = _replayed(ALL_META)
REQUIRED = ("id", "claim", "kind", "found_by", "replay", "expect", "summary", "meaning")


def dotted(data, path: str):
    """Follow ``a.b.0.c`` through dicts (keys) and lists (integer indices)."""
    cur = data
    for part in path.split("."):
        if isinstance(cur, list):
            cur = cur[int(part)]
        elif isinstance(cur, dict) and part in cur:
            cur = cur[part]
        else:
            raise KeyError(f"{path}: no {part!r}")
    return cur


def replay(meta: dict) -> dict:
    out = io.StringIO()
    cwd = os.getcwd()
    os.chdir(ROOT)
    try:
        with contextlib.redirect_stdout(out):
            code = main(list(meta["replay"]))
    finally:
        os.chdir(cwd)
    assert code == 0, f"replay exited {code}"
    return json.loads(out.getvalue())


def check_expectations(meta: dict, output: dict) -> list[str]:
    bad = []
    for path, want in meta["expect"].items():
        try:
            got = dotted(output, path)
        except (KeyError, IndexError, ValueError) as e:
            bad.append(f"{path}: missing ({e})")
            continue
        if got != want:
            bad.append(f"{path}: expected {want!r}, got {got!r}")
    return bad


@pytest.mark.parametrize("path", META, ids=[os.path.relpath(p, ROOT) for p in META])
def test_finding_replays(path):
    with open(path, encoding="utf-8") as fh:
        meta = json.load(fh)
    missing = [k for k in REQUIRED if k not in meta]
    assert not missing, f"metadata lacks {missing}"
    assert meta["expect"], "a finding must expect something"
    assert not check_expectations(meta, replay(meta))


def test_a_broken_expectation_is_detected():
    """The checker itself: a wrong expected value or a missing path is reported."""
    out = {"models": {"no-axis": {"agree": False}}, "claims": [{"status": "refuted"}]}
    assert check_expectations({"expect": {"models.no-axis.agree": False,
                                          "claims.0.status": "refuted"}}, out) == []
    assert check_expectations({"expect": {"models.no-axis.agree": True}}, out)
    assert check_expectations({"expect": {"models.one-axis.agree": False}}, out)


def test_every_algorithm_of_the_thesis_names_its_own_correctness_theorem():
    """A safety/termination counterexample is filed against the algorithm's own theorem (the
    opaque findings were once filed against Theorem 3.5.10, AlgorithmOneAxis's)."""
    import os

    import kverify.algorithms  # noqa: F401  (registers every algorithm)
    from kverify.algorithms.registry import ALGORITHM_SPECS
    from kverify.check.robots import correctness_theorem
    from kverify.proofs.claims import claims_path, load_claims

    ids = {c.id for c in load_claims(claims_path(os.path.dirname(os.path.dirname(
        os.path.abspath(__file__)))))}
    thms = {k: correctness_theorem(k) for k in ALGORITHM_SPECS}
    assert thms["opaque-1"] == "thm-5.3.14" and thms["opaque-2"] == "thm-5.4.16"
    assert thms["no-axis"] == "thm-4.5.4" and thms["one-axis"] == "thm-3.5.10"
    assert all(t in ids for t in thms.values() if t), thms
    assert correctness_theorem("not-an-algorithm") is None


def test_every_finding_replays_from_a_file_of_the_checkout():
    """A finding's replay names a trace or configuration inside the checkout (the opaque
    enumerate findings once named ``../../../tmp/...``, where they were first written)."""
    bad = []
    for path in ALL_META:
        with open(path, encoding="utf-8") as fh:
            argv = json.load(fh)["replay"]
        files = [a for a in argv[1:2] if not a.startswith("-")]
        for f in files:
            full = os.path.normpath(os.path.join(ROOT, f))
            if not full.startswith(ROOT + os.sep) or not os.path.exists(full):
                bad.append(f"{os.path.relpath(path, ROOT)}: {f}")
    assert not bad, bad


def test_replay_path_never_climbs_out_of_the_working_folder(tmp_path):
    from kverify.check.counterexample import replay_path

    inside = tmp_path / "repo" / "counterexamples" / "t.trace.json"
    assert replay_path(str(inside), cwd=str(tmp_path / "repo")) == os.path.join(
        "counterexamples", "t.trace.json")
    outside = tmp_path / "elsewhere" / "t.trace.json"
    assert replay_path(str(outside), cwd=str(tmp_path / "repo")) == str(outside)


def test_the_registry_lists_every_finding_outside_enumeration_folders():
    from kverify.proofs.render import enumeration_folders, findings, is_enumeration_folder

    listed = {os.path.join(ROOT, m["_path"]) for m in findings(ROOT)}
    outside = {p for p in ALL_META if not is_enumeration_folder(os.path.dirname(p))}
    assert listed == outside
    folders = enumeration_folders(ROOT)
    assert all(f["summary"].get("instances") for f in folders)
