"""The configuration file format and the CLI's handling of bad input (exit 2, one line)."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from kverify.cli import main
from kverify.configuration import Configuration
from kverify.errors import InputError
from kverify.fileformat import dumps, load, loads, write_json_atomic
from kverify.geometry import pt

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXAMPLE = os.path.join(ROOT, "examples", "two-fixed-points.json")


def test_round_trip_example():
    c = load(EXAMPLE)
    assert (c.n, c.m, c.k) == (4, 2, 2)
    assert loads(dumps(c)) == c


@pytest.mark.parametrize("text,field,problem", [
    ("{", None, "malformed JSON"),
    ("[]", None, "expected a JSON object"),
    ('{"k": 1, "fixed": [[0,0]]}', "robots", "missing"),
    ('{"k": 0, "fixed": [[0,0]], "robots": []}', "k", "at least 1"),
    ('{"k": -3, "fixed": [[0,0]], "robots": []}', "k", "at least 1"),
    ('{"k": "2", "fixed": [[0,0]], "robots": []}', "k", "must be an integer"),
    ('{"k": true, "fixed": [[0,0]], "robots": []}', "k", "must be an integer"),
    ('{"k": 1, "fixed": [], "robots": []}', "fixed", "at least one fixed point"),
    ('{"k": 1, "fixed": [[0,0]], "robots": [[1,1],[1,1]]}', "robots[1]", "duplicate"),
    ('{"k": 1, "fixed": [[0,0],["0/1","0.0"]], "robots": []}', "fixed[1]", "duplicate"),
    ('{"k": 1, "fixed": [[0,0]], "robots": [["x", 1]]}', "robots[0][0]", "unexpected"),
    ('{"k": 1, "fixed": [[0,0]], "robots": [["9**9**9**9", 1]]}', "robots[0][0]", "chained"),
    ('{"k": 1, "fixed": [[0,0]], "robots": [[1]]}', "robots[0]", "pair"),
    ('{"k": 1, "fixed": [[0,0]], "robots": [[1, 2.5]]}', "robots[0][1]", "expected a number"),
    ('{"k": 1, "fixed": [[0,0]], "robots": [], "colour": 1}', "colour", "unknown key"),
    ('{"k": 1, "fixed": [[0,0]], "robots": [[1,1]], "lights": []}', "lights", "one colour"),
    ('{"k": 1, "fixed": [[0,0]], "robots": [], "k2": NaN}', None, "malformed JSON"),
    ('{"k": 1, "fixed": "abc", "robots": []}', "fixed", "list"),
])
def test_bad_input_names_field(text, field, problem):
    with pytest.raises(InputError) as err:
        loads(text, "c.json")
    e = err.value
    assert e.file == "c.json"
    assert e.field == field
    assert problem in e.problem


def test_robot_on_fixed_point_allowed_and_n_not_km():
    c = loads('{"k": 2, "fixed": [[0,0]], "robots": [[0,0], [1, 0], [2, 0]]}')
    assert c.regime == "n>km"


def test_deep_json_is_refused(tmp_path):
    p = tmp_path / "deep.json"
    p.write_text("[" * 100000 + "]" * 100000)
    with pytest.raises(InputError):
        load(str(p))


def test_cli_bad_input_exit_2_one_line(tmp_path, capsys):
    p = tmp_path / "bad.json"
    p.write_text('{"k": 1, "fixed": [[0,0]], "robots": [[1,1],[1,1]]}')
    assert main(["show", str(p)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1
    assert err[0].startswith(f"error: {p}: robots[1]: duplicate")


def test_cli_missing_file(capsys):
    assert main(["show", "/nonexistent/x.json"]) == 2
    assert capsys.readouterr().err.startswith("error: /nonexistent/x.json: cannot read")


def test_cli_not_utf8(tmp_path, capsys):
    p = tmp_path / "b.json"
    p.write_bytes(b"\xff\xfe{")
    assert main(["show", str(p)]) == 2
    assert "not UTF-8" in capsys.readouterr().err


def test_show_json(capsys):
    assert main(["show", EXAMPLE, "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["n"] == 4 and d["centroid"] == ["0", "0"]
    assert d["rho"]["one-axis"]["exact"] == "4/3"   # min(rho_1 = 8, rho_2 = 4)/3
    assert d["rho"]["no-axis"]["exact"] == "8/3"
    assert d["rho"]["fat"]["exact"] == "1"          # 1/sin(pi/2)


def test_show_rational_path_does_not_import_sympy():
    code = ("import sys; from kverify.cli import main; main(['show', %r]); "
            "sys.exit(1 if 'sympy' in sys.modules else 0)" % EXAMPLE)
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stdout + r.stderr


def test_atomic_write(tmp_path):
    p = tmp_path / "sub" / "x.json"
    write_json_atomic(str(p), {"a": 1})
    assert json.loads(p.read_text()) == {"a": 1}
    assert [f for f in os.listdir(p.parent) if f.startswith(".tmp")] == []


@settings(max_examples=100, deadline=None)
@given(st.recursive(st.none() | st.booleans() | st.integers() | st.text(max_size=5),
                    lambda ch: st.lists(ch, max_size=3) | st.dictionaries(
                        st.sampled_from(["k", "fixed", "robots", "lights", "x"]), ch, max_size=4),
                    max_leaves=12))
def test_random_json_gives_input_error_only(data):
    try:
        loads(json.dumps(data))
    except InputError:
        pass


def test_configuration_validation_direct():
    with pytest.raises(InputError):
        Configuration(robots=(pt(0, 0),), fixed=(), k=1)
    c = Configuration(robots=(pt(0, 0),), fixed=(pt(1, 1),), k=1, lights=("red",))
    assert c.lights == ("red",)
