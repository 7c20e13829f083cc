"""The scale ladder of benchmarks/scale_check.py: its instances and its records."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from kverify.check.instances import SCALE
from kverify.models.one_axis import thesis_verdict

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.parametrize("key", sorted(SCALE))
def test_ladder_instances_are_solvable_with_n_equal_km(key):
    c = SCALE[key]
    assert c.n == c.k * c.m and key == f"n{c.n}-m{c.m}-k{c.k}"
    assert thesis_verdict(c).verdict == "solvable"


def test_ladder_record_and_report(tmp_path):
    out = tmp_path / "scale.jsonl"
    cmd = [sys.executable, str(ROOT / "benchmarks" / "scale_check.py"), "--budget", "60",
           "--scheduler", "fsync", "n2-m2-k1", "--out", str(out)]
    subprocess.run(cmd, check=True, capture_output=True, cwd=tmp_path)
    rec = json.loads(out.read_text().splitlines()[0])
    assert rec["outcome"] == "verified" and rec["exhaustive"] and rec["states"] == 169
    assert rec["properties"]["termination (every fair run reaches a final configuration)"] == \
        "holds"  # decided on the reduced graph alone (--no-compare)
    table = subprocess.run(cmd[:2] + ["--report", "--out", str(out)], check=True,
                           capture_output=True, text=True).stdout
    assert ("| n2-m2-k1 | 2, 2, 1 | fsync | 60 s | verified (exhaustive); all properties "
            "decided | 169 |") in table


def test_report_names_what_an_incomplete_record_left_open():
    sys.path.insert(0, str(ROOT / "benchmarks"))
    try:
        import scale_check
    finally:
        sys.path.pop(0)
    term = "termination (every fair run reaches a final configuration)"
    assert scale_check._decided({"no possible collision": "holds", term: "unknown"}) == \
        "not decided: termination"
    assert scale_check._decided({"no possible collision": "unknown", term: "unknown",
                                 "final configuration reached": "witnessed"}) == \
        "no violation found, no property decided"
    assert scale_check._decided({"no possible collision": "holds", term: "holds"}) == \
        "all properties decided"


def test_ladder_rejects_unknown_instances(tmp_path):
    r = subprocess.run([sys.executable, str(ROOT / "benchmarks" / "scale_check.py"), "nope",
                        "--out", str(tmp_path / "x.jsonl")], capture_output=True, text=True)
    assert r.returncode == 2 and "unknown instance" in r.stderr
