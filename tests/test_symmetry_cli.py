"""``kverify symmetry`` / ``kverify view`` / ``kverify plot --symmetry`` end to end."""

from __future__ import annotations

import json

from kverify.cli import main
from kverify.geometry import Isometry, pt
from kverify.numbers import parse_number

HEX = {"k": 1,
       "fixed": [["1", "0"], ["1/2", "sqrt(3)/2"], ["-1/2", "sqrt(3)/2"], ["-1", "0"],
                 ["-1/2", "-sqrt(3)/2"], ["1/2", "-sqrt(3)/2"]],
       "robots": [["2", "0"], ["-2", "0"]]}


def _write(tmp_path, data, name="c.json"):
    p = tmp_path / name
    p.write_text(json.dumps(data))
    return str(p)


def test_symmetry_json_contract(tmp_path, capsys):
    assert main(["symmetry", _write(tmp_path, HEX), "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert (d["order"], d["rotation_order"]) == (4, 2)
    assert d["fixed"]["order"] == 12 and d["fixed"]["rotation_order"] == 6
    assert d["orbits"] == [["r0", "r1"], ["f0", "f3"], ["f1", "f2", "f4", "f5"]]
    assert d["axes"] == [{"point": ["0", "0"], "direction": ["1", "0"]},
                         {"point": ["0", "0"], "direction": ["0", "1"]}]
    orbit_size = {lab: len(o) for o in d["orbits"] for lab in o}
    assert all(orbit_size[lab] * st == d["order"] for lab, st in d["stabilizer_orders"].items())
    assert d["stabilizer_orders"]["r0"] == 2 and d["stabilizer_orders"]["f1"] == 1
    rot = d["fixed"]["rotations"][1]
    assert rot["angle"] == {"cos": "1/2", "sin": "sqrt(3)/2"}
    # the reported elements are witnesses: apply the rotation to F
    cos, sin = parse_number(rot["angle"]["cos"]), parse_number(rot["angle"]["sin"])
    g = Isometry(cos, -sin, sin, cos, parse_number("0"), parse_number("0"))
    fixed = {pt(0, 0).__class__(parse_number(x), parse_number(y)) for x, y in HEX["fixed"]}
    assert {g.apply(f) for f in fixed} == fixed


def test_view_json(tmp_path, capsys):
    assert main(["view", _write(tmp_path, HEX), "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["lemma_4_2_1_line_of_symmetry"] and d["lemma_4_2_2_rotational"]
    assert len(d["points"]) == 8 and d["points"][0]["plus"][0] == [0, "0", "4", "r"]
    assert d["min_view"] == ["f0", "f3"]   # d^2 = 1 first, then r on the same ray


def test_text_output_and_bad_input(tmp_path, capsys):
    assert main(["symmetry", _write(tmp_path, HEX)]) == 0
    assert "rotation order 2" in capsys.readouterr().out
    bad = _write(tmp_path, {"k": 1, "fixed": [["0", "0"]], "robots": [["1", "x"]]}, "bad.json")
    assert main(["symmetry", bad]) == 2
    assert main(["view", bad]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 2 and all(e.startswith("error: ") for e in err)


def test_plot_symmetry_overlay(tmp_path):
    out = tmp_path / "p.png"
    assert main(["plot", _write(tmp_path, HEX), "--symmetry", "-o", str(out)]) == 0
    assert out.stat().st_size > 1000


def test_view_fixed_only_master_rays(tmp_path, capsys):
    data = {"k": 1, "fixed": [["0", "0"], ["3", "0"], ["1", "2"], ["4", "4"]], "robots": [["9", "9"]]}
    assert main(["view", _write(tmp_path, data), "--fixed-only", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert [p["label"] for p in d["points"]] == ["f0", "f1", "f2", "f3"]
    lo, hi = d["master_rays"]["minimum"], d["master_rays"]["highest"]
    assert len(lo) == 1 and len(hi) == 1 and lo[0]["chosen"] != hi[0]["chosen"]
    assert d["min_view"] == [lo[0]["chosen"]]
