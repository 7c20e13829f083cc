"""One flag vocabulary: defaults in --help, JSON errors, aliases, modes of written files."""

from __future__ import annotations

import contextlib
import io
import json
import os

import pytest

from kverify.cli import build_parser, main

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CFG = os.path.join(ROOT, "counterexamples", "trace", "check-input-saturated-collinear.config.json")


def _run(argv):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = main(argv)
        except SystemExit as e:   # argparse
            code = e.code
    return code, out.getvalue(), err.getvalue()


def _sub(name):
    p = build_parser()
    return next(a for a in p._actions if a.dest == "command").choices[name]


@pytest.mark.parametrize("cmd,needle", [("simulate", "default: async"),
                                        ("simulate", "default: 10000"),
                                        ("check", "(default: kverify-out/check)"),
                                        ("check", "(default: 1)"),
                                        ("search", "(default: 200)"),
                                        ("proofs", "(default: 200)"),
                                        ("plot", "(default: 150)")])
def test_help_shows_defaults(cmd, needle):
    assert needle in " ".join(_sub(cmd).format_help().split())


@pytest.mark.parametrize("cmd", ["show", "plot", "symmetry", "view", "classify", "enumerate",
                                 "simulate", "replay", "check", "search", "proofs"])
def test_every_command_has_json(cmd):
    assert "--json" in _sub(cmd).format_help()


def test_json_error_object_on_stdout(tmp_path):
    code, out, err = _run(["classify", str(tmp_path / "missing.json"), "--json"])
    assert code == 2 and err.startswith("error:")
    d = json.loads(out)
    assert d["exit"] == 2 and d["error"]["kind"] == "input"
    assert d["error"]["file"].endswith("missing.json") and "cannot read" in d["error"]["problem"]
    code, out, err = _run(["simulate", CFG, "--scheduler", "nope", "--json"])
    assert code == 2 and json.loads(out)["error"]["kind"] == "usage"
    code, out, _ = _run(["classify", str(tmp_path / "missing.json")])
    assert code == 2 and out == ""                       # no JSON without --json


def test_symmetric_adversary_refuses_another_scheduler():
    code, _, err = _run(["check", CFG, "--algorithm", "one-axis", "--symmetric-adversary",
                         "--scheduler", "async", "--no-save", "--depth", "1"])
    assert code == 2 and "--scheduler" in err and "SSYNC" in err


def test_check_writes_under_its_default_out_with_normal_modes(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    code, out, _ = _run(["check", CFG, "--algorithm", "one-axis-no-collision-avoidance",
                         "--scheduler", "async", "--depth", "2", "--json", "--no-progress"])
    assert code == 1          # a counterexample (README, "Exit status")
    d = json.loads(out)
    assert d["counterexample"].startswith("kverify-out/check/")
    assert not os.path.exists(tmp_path / "counterexamples")
    for name in os.listdir(tmp_path / "kverify-out" / "check"):
        mode = os.stat(tmp_path / "kverify-out" / "check" / name).st_mode & 0o777
        assert mode == 0o666 & ~_umask(), (name, oct(mode))


def _umask():
    m = os.umask(0o022)
    os.umask(m)
    return m


def test_no_write_is_an_alias_of_no_save(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    for flag in ("--no-save", "--no-write"):
        code, out, _ = _run(["check", CFG, "--algorithm", "one-axis-no-collision-avoidance",
                             "--depth", "2", "--json", flag])
        assert code == 1 and json.loads(out)["counterexample"] is None  # found, not written
    assert not os.path.exists(tmp_path / "kverify-out")


def test_frames_and_fixed_frames_alias(tmp_path):
    a, b = str(tmp_path / "a.json"), str(tmp_path / "b.json")
    # CFG is the Subprocedure 3.1 line-46 finding: the run ends stuck (exit 1), as it should
    assert _run(["simulate", CFG, "--frames", "identity", "--trace", a, "--json"])[0] == 1
    assert _run(["simulate", CFG, "--fixed-frames", "--trace", b, "--json"])[0] == 1
    ta, tb = json.load(open(a)), json.load(open(b))
    assert ta["events"] == tb["events"] and ta["random_frames"] is False


def test_write_json_atomic_mode(tmp_path):
    from kverify.fileformat import write_json_atomic

    p = tmp_path / "x.json"
    write_json_atomic(str(p), {"a": 1})
    assert os.stat(p).st_mode & 0o777 == 0o666 & ~_umask()


def test_shipped_examples_work_from_any_folder(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    code, out, _ = _run(["classify", "example:fig3.17A", "--model", "one-axis", "--json"])
    assert code == 0 and json.loads(out)["n"] == 10
    code, out, err = _run(["show", "example:nope"])
    assert code == 2 and "fig3.15A" in err and "\n" not in err.strip()
    import kverify

    assert kverify.load("example:two-fixed-points").k == 2
    # the package data that ships them (kverify/examples -> ../examples)
    assert os.path.isdir(os.path.join(ROOT, "kverify", "examples", "thesis"))
    text = open(os.path.join(ROOT, "pyproject.toml"), encoding="utf-8").read()
    assert '"examples/thesis/*.json"' in text


def test_progress_bar_only_when_asked_or_on_a_terminal(tmp_path):
    code, out, err = _run(["simulate", CFG, "--scheduler", "fsync", "--progress"])
    assert code == 1 and "simulate" in err and "events" in err        # stuck: exit 1
    code, out, err = _run(["simulate", CFG, "--scheduler", "fsync", "--json"])
    assert code == 1 and err == "" and json.loads(out)["events"] >= 1
    code, out, err = _run(["check", CFG, "--algorithm", "one-axis", "--scheduler", "fsync",
                           "--progress", "--no-save"])
    assert code in (0, 1) and "check (" in err and " states" in err and ": :" not in err
