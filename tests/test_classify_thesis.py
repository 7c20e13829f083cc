"""The thesis's worked examples (Figures 3.15-3.18, 6.3 and the numbers under Theorems
3.7.1-3.7.4) rebuilt as fixtures in examples/thesis/, with the stated expectation, and what
kverify reports where the thesis's own example contradicts its theorem."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

from kverify.classify import classify_all
from kverify.fileformat import load

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EX = os.path.join(ROOT, "examples", "thesis")

# fixture -> (class, verdict, theorems, obstruction found, agree) in the one-axis model
ONE_AXIS = {
    "class-I1": ("I1", "solvable", ["3.5.10"], False, True),
    "class-I2": ("I2", "solvable", ["3.5.10"], False, True),
    "class-I3": ("I3", "solvable", ["3.5.10"], False, True),
    "class-I4": ("I4", "solvable", ["3.5.10"], False, True),
    "class-I5": ("I5", "unsolvable", ["3.3.1"], True, True),
    # Figure 3.15 (n > km, k = 1): Theorem 3.6.1, stated unsolvable; the mirror argument agrees
    "fig3.15A": ("I5", "unsolvable", ["3.6.1"], True, True),
    "fig3.15B": ("I5", "unsolvable", ["3.6.1"], True, True),
    # Figure 3.16 (n < km, I4): Theorem 3.7.1
    "fig3.16A": ("I4", "unsolvable", ["3.7.1"], True, True),
    "fig3.16B-n10": ("I4", "unsolvable", ["3.7.1"], True, True),
    # Figure 3.16(B) as printed (n/2 = 4): the criterion fails (4 - 3 = 1 < 2), so the thesis's
    # own theorems call it solvable (3.7.5) although the example is offered as unsolvable; the
    # obstruction agrees with the theorem, not with the example (floor(8/3) = 2 is even).
    "fig3.16B-n8": ("I4", "solvable", ["3.7.5"], False, True),
    # Figure 3.17(A): Theorem 3.7.2 says unsolvable, but a symmetric final-with-slack
    # configuration exists (1 axis circle + 2 per half-plane): the two disagree (a finding)
    "fig3.17A": ("I5", "unsolvable", ["3.7.2"], False, False),
    "fig3.17B": ("I5", "unsolvable", ["3.7.3"], True, True),
    "fig3.18A": ("I5", "unsolvable", ["3.7.4"], True, True),
    "fig3.18B": ("I5", "unsolvable", ["3.7.4"], True, True),
    # Theorem 3.7.4(1) with 2km_1 < n < 2km_1 + k: over-broad (a finding)
    "thm3.7.4-cond1-n8": ("I5", "unsolvable", ["3.7.4"], False, False),
    "fig6.3": ("I5", "unsolvable", ["3.3.1"], True, True),
}


def _report(name: str, model: str = "one-axis") -> dict:
    return classify_all(load(os.path.join(EX, f"{name}.json")), [model])["models"][model]


@pytest.mark.parametrize("name", sorted(ONE_AXIS))
def test_one_axis_fixture(name: str) -> None:
    cls, verdict, theorems, found, agree = ONE_AXIS[name]
    rep = _report(name)
    assert (rep["class"], rep["verdict"], rep["theorems"]) == (cls, verdict, theorems)
    assert rep["obstruction"]["found"] is found
    assert rep["agree"] is agree


def test_fig3_16A_worked_numbers() -> None:
    w = _report("fig3.16A")["witness"]["criteria"]["3.7.1"]
    assert (w["p"], w["m1"], w["n/2"]) == (2, "2", "3")


def test_fig3_17A_worked_numbers_and_symmetric_final() -> None:
    rep = classify_all(load(os.path.join(EX, "fig3.17A.json")), ["one-axis"],
                       construct=True)["models"]["one-axis"]
    w = rep["witness"]["criteria"]["3.7.2"]
    assert (w["p"], w["(n-k|F_y|)/2"]) == (2, "3")
    fin = rep["obstruction"]["final"]
    assert fin["built"] and fin["is_final"]
    assert rep["obstruction"]["p1"] == 5
    # the plan saturates exactly one of the two axis fixed points and two mirror pairs
    sizes = sorted(len(o) for o in rep["obstruction"]["plan"])
    assert sizes == [1, 2, 2]


def test_fig3_18_conditions() -> None:
    assert _report("fig3.18A")["witness"]["criteria"]["3.7.4"]["condition"] == 1
    w = _report("fig3.18B")["witness"]["criteria"]["3.7.4"]
    assert (w["condition"], w["p"]) == (2, 1)
    assert _report("thm3.7.4-cond1-n8")["witness"]["criteria"]["3.7.4"]["condition"] == 1


def test_fig3_17B_numbers() -> None:
    w = _report("fig3.17B")["witness"]["criteria"]["3.7.3"]
    assert (w["m1"], w["2m1"]) == ("2", "4")


def test_fig6_3_fat_u4_and_preconditions() -> None:
    rep = _report("fig6.3", "fat-one-axis")
    assert (rep["class"], rep["verdict"], rep["theorems"]) == ("J3", "unsolvable", ["6.3.1"])
    assert rep["witness"]["failed_preconditions"] == []
    assert rep["obstruction"]["found"] and rep["agree"] is True
    out = classify_all(load(os.path.join(EX, "fig6.3.json")))
    assert out["sets"]["U4"] is True


def test_cli_json_and_explain_on_a_fixture() -> None:
    path = os.path.join(EX, "thm3.7.4-cond1-n8.json")
    p = subprocess.run([sys.executable, "-m", "kverify", "classify", path, "--json"],
                       capture_output=True, text=True, cwd=ROOT)
    assert p.returncode == 0, p.stderr
    data = json.loads(p.stdout)
    assert (data["n"], data["m"], data["k"]) == (8, 4, 3)
    assert len(data["models"]) == 8
    one = data["models"]["one-axis"]
    assert (one["class"], one["verdict"], one["theorems"], one["agree"]) == \
        ("I5", "unsolvable", ["3.7.4"], False)
    p = subprocess.run([sys.executable, "-m", "kverify", "classify", path, "--explain",
                        "--model", "one-axis"], capture_output=True, text=True, cwd=ROOT)
    assert p.returncode == 0 and "agree: NO" in p.stdout and "Theorem 3.7.4" in p.stdout


def test_cli_bad_input_one_line_exit_2(tmp_path) -> None:
    bad = tmp_path / "bad.json"
    bad.write_text('{"k": 1, "fixed": [[0, 0]], "robots": [["x", 1]]}')
    p = subprocess.run([sys.executable, "-m", "kverify", "classify", str(bad)],
                       capture_output=True, text=True, cwd=ROOT)
    assert p.returncode == 2 and p.stderr.count("\n") == 1 and "Traceback" not in p.stderr
    p = subprocess.run([sys.executable, "-m", "kverify", "classify",
                        os.path.join(EX, "fig6.3.json"), "--model", "nope"],
                       capture_output=True, text=True, cwd=ROOT)
    assert p.returncode == 2 and "unknown model" in p.stderr
