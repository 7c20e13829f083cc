"""Findings of the classifier: the format, a tiny scan that must rediscover the known
disagreements, and a replay of every committed finding in counterexamples/classifier/."""

from __future__ import annotations

import contextlib
import glob
import io
import json
import os

import pytest

from kverify.classify.findings import scan, symmetric_instances, write_findings
from kverify.cli import main

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
KEYS = {"id", "claim", "kind", "found_by", "replay", "expect", "summary", "meaning"}


def _replay(argv: list[str], cwd: str) -> dict:
    out = io.StringIO()
    old = os.getcwd()
    try:
        os.chdir(cwd)
        with contextlib.redirect_stdout(out):
            assert main(argv) == 0
    finally:
        os.chdir(old)
    return json.loads(out.getvalue())


def _dig(data: dict, dotted: str):
    # model keys contain dashes but no dots, so a dotted path splits cleanly
    for part in dotted.split("."):
        data = data[part]
    return data


def test_small_scan_rediscovers_theorems_3_7_2_and_3_7_4(tmp_path) -> None:
    groups = ["D1-vertical", "D2"]
    total, ds = scan(symmetric_instances(groups=groups, radius=1, max_points=8))
    assert total > 500
    kinds = {d.key for d in ds}
    assert ("one-axis", ("3.7.2",), "no-obstruction") in kinds
    assert ("one-axis", ("3.7.4",), "no-obstruction") in kinds
    assert all(d.model == "one-axis" for d in ds)
    ids = write_findings(ds, str(tmp_path), "pytest small scan")
    assert len(set(ids)) == len(ids) and len(kinds) <= len(ids) <= 2 * len(kinds)
    for fid in ids:
        meta = json.load(open(tmp_path / "counterexamples" / "classifier" / f"{fid}.json"))
        assert KEYS <= set(meta) and meta["kind"] == "classifier"
        assert meta["claim"].startswith("thm-3.7.")
        data = _replay(meta["replay"], str(tmp_path))
        for path, want in meta["expect"].items():
            assert _dig(data, path) == want


COMMITTED = sorted(glob.glob(os.path.join(ROOT, "counterexamples", "classifier", "*.json")))
COMMITTED = [p for p in COMMITTED if not p.endswith(".config.json")]


@pytest.mark.parametrize("path", COMMITTED, ids=[os.path.basename(p) for p in COMMITTED])
def test_committed_finding_replays(path: str) -> None:
    meta = json.load(open(path))
    assert KEYS <= set(meta)
    data = _replay(meta["replay"], ROOT)
    for dotted, want in meta["expect"].items():
        assert _dig(data, dotted) == want, dotted
