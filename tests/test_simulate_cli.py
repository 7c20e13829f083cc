"""``kverify simulate`` and ``kverify replay`` from the command line (exit codes, JSON, files)."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

from kverify.cli import main

CONFIG = {"k": 2, "fixed": [["-3", "0"], ["3", "0"]],
          "robots": [["0", "5"], ["1", "7"], ["-2", "3"], ["4", "-1"]]}


@pytest.fixture
def cfg(tmp_path):
    p = tmp_path / "c.json"
    p.write_text(json.dumps(CONFIG))
    return str(p)


def _json(capsys):
    return json.loads(capsys.readouterr().out)


def test_simulate_json_and_replay(cfg, tmp_path, capsys):
    trace = str(tmp_path / "t.json")
    assert main(["simulate", cfg, "--algorithm", "one-axis", "--seed", "4", "--trace", trace,
                 "--json"]) == 0
    d = _json(capsys)
    assert {"final", "stable", "events", "epochs", "collisions"} <= set(d)
    assert d["final"] is True and d["stable"] is True and d["collisions"] == []
    assert main(["replay", trace, "--json"]) == 0
    r = _json(capsys)
    assert r["ok"] is True and r["events"] == d["events"]


def test_replay_exit_1_on_tampered_trace(cfg, tmp_path, capsys):
    trace = tmp_path / "t.json"
    assert main(["simulate", cfg, "--scheduler", "fsync", "--trace", str(trace), "--json"]) == 0
    capsys.readouterr()
    t = json.loads(trace.read_text())
    last = [e for e in t["events"] if e["kind"] == "look"][-1]
    last["dest"] = ["123", "0"]
    trace.write_text(json.dumps(t))
    assert main(["replay", str(trace), "--json"]) == 1
    assert _json(capsys)["ok"] is False


@pytest.mark.parametrize("argv, field", [
    (["--delta", "sqrt(2)"], "--delta"),
    (["--delta", "1/0"], "--delta"),
    (["--algorithm", "nope"], "--algorithm"),
    (["--algorithm", "os:nope"], "--algorithm"),
    (["--max-events", "0"], "--max-events"),
])
def test_bad_input_exit_2_one_line(cfg, capsys, argv, field):
    assert main(["simulate", cfg] + argv) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("error:") and field in err and "\n" not in err


def test_replay_bad_file(tmp_path, capsys):
    bad = tmp_path / "x.json"
    bad.write_text('{"format": "other"}')
    assert main(["replay", str(bad)]) == 2
    assert "not a kverify trace" in capsys.readouterr().err
    assert main(["replay", str(tmp_path / "missing.json")]) == 2


def test_plot_and_animation(cfg, tmp_path, capsys):
    from kverify.plot.trace_plot import animate_trace, trace_paths

    png, gif, trace = str(tmp_path / "p.png"), str(tmp_path / "a.gif"), str(tmp_path / "t.json")
    assert main(["simulate", cfg, "--scheduler", "fsync", "--plot", png, "--trace", trace]) == 0
    assert os.path.getsize(png) > 1000
    t = json.loads(open(trace).read())
    paths, final = trace_paths(t)
    assert len(final) == 4 and paths                       # every robot's last position
    animate_trace(t, gif, max_frames=5)
    assert os.path.getsize(gif) > 1000
    with open(gif, "rb") as fh:
        assert fh.read(6) in (b"GIF89a", b"GIF87a")


def test_plugin_from_the_command_line(cfg, capsys):
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    out = subprocess.run([sys.executable, "-m", "kverify", "simulate", cfg, "--algorithm",
                          "examples.plugins.nearest_circle:go_to_nearest_circle", "--json",
                          "--scheduler", "fsync"], cwd=root, capture_output=True, text=True,
                         timeout=900)  # a hang guard only
    assert out.returncode == 0, out.stderr
    d = json.loads(out.stdout)
    assert d["events"] > 0 and isinstance(d["collisions"], list)
