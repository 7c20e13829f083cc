"""``kverify check``: JSON contract, counterexample files that replay, batch mode, bad input."""

from __future__ import annotations

import contextlib
import io
import json
import os

import pytest

from kverify.cli import main
from kverify.fileformat import to_dict, write_json_atomic

from kverify.check.instances import REFERENCE

I4 = REFERENCE["i4-k1"]
BROKEN = REFERENCE["saturated-collinear"]    # f1 saturated, r1 behind it
I5_ODD = REFERENCE["i5-odd-k1"]


def _run(argv, cwd=None):
    out, err = io.StringIO(), io.StringIO()
    old = os.getcwd()
    if cwd:
        os.chdir(cwd)
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            code = main(argv)
    finally:
        os.chdir(old)
    return code, out.getvalue(), err.getvalue()


@pytest.fixture
def cfg(tmp_path):
    def write(config, name="c.json"):
        p = tmp_path / name
        write_json_atomic(str(p), to_dict(config))
        return str(p)
    return write


def test_json_contract_verified(cfg):
    code, out, _ = _run(["check", cfg(I4), "--algorithm", "one-axis", "--scheduler", "fsync",
                         "--json"])
    d = json.loads(out)
    assert code == 0
    assert d["outcome"] == "verified" and d["counterexample"] is None
    assert (d["states"], d["states_without_reduction"]) == (169, 315)
    assert d["bound"]["exhaustive"] is True and d["bound"]["scheduler"] == "fsync"
    assert d["reduction_factor"] == round(315 / 169, 3)


def test_no_compare_still_decides_termination(cfg):
    code, out, _ = _run(["check", cfg(I4), "--algorithm", "one-axis", "--scheduler", "async",
                         "--no-compare", "--json"])
    d = json.loads(out)
    assert code == 0 and d["outcome"] == "verified" and d["bound"]["exhaustive"]
    assert d["states_without_reduction"] is None and "reduction_factor" not in d
    assert d["properties"]["termination (every fair run reaches a final configuration)"] == \
        "holds"
    assert d["properties"]["progress measure V_j decreases (Lemmas 3.5.4-3.5.9)"] == "holds"
    assert list(d["runs"]) == ["reduced"]


def test_counterexample_written_and_replays(cfg, tmp_path):
    out_dir = tmp_path / "cex"
    code, out, _ = _run(["check", cfg(BROKEN), "--algorithm", "one-axis-no-collision-avoidance",
                         "--scheduler", "ssync", "--out", str(out_dir), "--json"])
    d = json.loads(out)
    assert code == 1 and d["outcome"] == "counterexample" and d["exit_code"] == 1  # issue 12
    meta = json.load(open(d["counterexample"]))
    for key in ("id", "claim", "kind", "found_by", "replay", "expect", "summary", "meaning"):
        assert key in meta
    assert os.path.exists(d["counterexample"][:-5] + ".png")
    code, rout, _ = _run(meta["replay"])
    r = json.loads(rout)
    assert code == 0 and r["ok"] is True
    assert r["result"]["collisions"][0]["kind"] == meta["expect"]["result.collisions.0.kind"]


def test_symmetric_adversary_cli(cfg):
    code, out, _ = _run(["check", cfg(I5_ODD), "--algorithm", "one-axis",
                         "--symmetric-adversary", "--depth", "2", "--json"])
    d = json.loads(out)
    assert code == 0 and d["outcome"] == "verified" and d["bound"]["depth"] == 2
    assert d["instance"]["adversary"] == "mirror-symmetric"
    assert d["properties"]["no final configuration is reached"] == "holds-within-bound"


def test_budget_gives_incomplete_and_text_report(cfg):
    code, out, _ = _run(["check", cfg(I4), "--algorithm", "one-axis", "--max-states", "20"])
    assert code == 3   # issue 12: incomplete exits 3
    assert "outcome: INCOMPLETE" in out and "max-states" in out


@pytest.mark.parametrize("argv,field", [
    (["--algorithm", "nope"], "--algorithm"),
    (["--algorithm", "one-axis", "--delta", "-1"], "--delta"),
    (["--algorithm", "one-axis", "--delta", "__import__('os')"], "--delta"),
])
def test_bad_input_exit_2(cfg, argv, field):
    code, _, err = _run(["check", cfg(I4)] + argv)
    assert code == 2 and field in err and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1


def test_missing_and_bad_files_exit_2(tmp_path):
    code, _, err = _run(["check", str(tmp_path / "none.json"), "--algorithm", "one-axis"])
    assert code == 2 and "cannot read" in err
    bad = tmp_path / "bad.json"
    bad.write_text('{"k": 1, "fixed": [[0, 0]], "robots": [["1", "x"]]}')
    code, _, err = _run(["check", str(bad), "--algorithm", "one-axis"])
    assert code == 2 and "Traceback" not in err
    code, _, err = _run(["check", str(bad), "--algorithm", "one-axis",
                         "--symmetric-adversary"])
    assert code == 2


def test_symmetric_adversary_rejects_asymmetric(cfg):
    code, _, err = _run(["check", cfg(BROKEN), "--algorithm", "one-axis",
                         "--symmetric-adversary"])
    assert code == 2 and "--symmetric-adversary" in err


def test_batch_mode_process_pool(tmp_path):
    base = ["check", "--enumerate", "--grid", "3", "--robots", "1", "--fixed", "1", "--k", "1",
            "--algorithm", "one-axis", "--scheduler", "fsync", "--limit", "4",
            "--max-states", "500", "--json"]
    code, out, _ = _run(base + ["--jobs", "2", "--out", str(tmp_path)])
    d = json.loads(out)
    assert code == d["exit_code"] == {"verified": 0, "counterexample": 1, "incomplete": 3}[
        d["summary"]["outcome"]] and d["summary"]["instances"] == 4
    serial = json.loads(_run(base + ["--jobs", "1", "--no-write"])[1])
    strip = [(r["name"], r["outcome"], r["states"]) for r in d["instances"]]
    assert strip == [(r["name"], r["outcome"], r["states"]) for r in serial["instances"]]


def test_batch_mode_dask_local_cluster(tmp_path):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=False,
                                  dashboard_address=None) as cluster:
        argv = ["check", "--enumerate", "--grid", "3", "--robots", "1", "--fixed", "1",
                "--k", "1", "--algorithm", "one-axis", "--scheduler", "fsync", "--limit", "2",
                "--max-states", "300", "--dask", cluster.scheduler_address, "--no-write",
                "--json"]
        code, out, _ = _run(argv)
    d = json.loads(out)
    assert code == d["exit_code"] and d["summary"]["instances"] == 2
    assert all(r["outcome"] in ("verified", "counterexample", "incomplete")
               for r in d["instances"])


def test_interrupt_saves_what_was_established(cfg, tmp_path, monkeypatch):
    import kverify.check.explore as ex

    calls = {"n": 0}
    real = ex._Search._poll

    def poll(self):
        calls["n"] += 1
        if calls["n"] == 30:
            raise KeyboardInterrupt
        return real(self)

    monkeypatch.setattr(ex._Search, "_poll", poll)
    monkeypatch.chdir(tmp_path)  # the interrupted run keeps its default checkpoint here
    save = tmp_path / "partial.json"
    code, out, err = _run(["check", cfg(I4), "--algorithm", "one-axis", "--save", str(save),
                           "--json"])
    d = json.loads(out)
    assert code == 130 and d["outcome"] == "incomplete" and "interrupted" in d["reason"]
    assert json.load(open(save))["states"] == d["states"] > 0
