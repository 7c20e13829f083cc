"""The research commands that used to be module mains: ``sweep``, ``experiment``, ``scan``."""

from __future__ import annotations

import io
import json
from contextlib import redirect_stderr, redirect_stdout

import pytest

from kverify.cli import main
from kverify.engine.sweep import SweepSpec, grid_points, sweep


def _run(argv):
    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        try:
            code = main(argv)
        except SystemExit as e:      # argparse's own errors
            code = e.code
    return code, out.getvalue(), err.getvalue()


def test_sweep_json_counts_every_run():
    code, out, _ = _run(["sweep", "--layout", "2h", "--k", "1", "--grid=-1:1:1,1:2:1",
                         "--async-seeds", "1", "--max-events", "300", "--json"])
    s = json.loads(out)
    assert code == (0 if not s["failures"] else 1)
    assert s["configs"] == sum(s["classes"].values()) > 0
    assert s["runs"] == 3 * s["configs"]          # FSYNC, SSYNC and one ASYNC seed each


def test_sweep_spec_is_the_cli_run():
    spec = SweepSpec(layout="2h", ks=(1,), grid=tuple(grid_points("-1:1:1,1:2:1")),
                     async_seeds=1, max_events=300)
    s = sweep(spec)
    code, out, _ = _run(["sweep", "--k", "1", "--grid=-1:1:1,1:2:1", "--async-seeds", "1",
                         "--max-events", "300", "--json"])
    t = json.loads(out)
    s.pop("seconds"), t.pop("seconds")
    assert s == t


def test_sweep_keeps_findings_with_a_replayable_found_by(tmp_path):
    argv = ["sweep", "--algorithm", "one-axis-no-collision-avoidance", "--k", "1",
            "--grid=3:5:1,0:1:1", "--async-seeds", "0", "--max-events", "200",
            "--out", str(tmp_path), "--keep", "1", "--json"]
    code, out, _ = _run(argv)
    s = json.loads(out)
    assert s["failures"], "the broken variant collides on this grid: a run must be kept"
    assert code == 1 and len(s["kept"]) == 1
    meta = json.loads((tmp_path / f"{s['kept'][0]}.json").read_text())
    # the command as given, not the test runner's own command line (sys.argv)
    assert meta["found_by"] == " ".join(["kverify", *argv])
    assert (tmp_path / f"{s['kept'][0]}.trace.json").exists()


@pytest.mark.parametrize("grid", ["0:99999999999:1,0:1:1", "0:9:0,0:1:1", "0:9,0:1:1",
                                  "a:b:c,0:1:1", "0:2000:1,0:2:1"])
def test_sweep_hostile_grid_exit_2_one_line(grid):
    code, out, err = _run(["sweep", f"--grid={grid}"])
    assert code == 2 and out == ""
    assert len(err.strip().splitlines()) == 1 and "--grid" in err


def test_scan_dry_run_counts_and_writes_nothing(tmp_path):
    code, out, _ = _run(["scan", "--radius", "1", "--max-points", "4", "--ks", "1",
                         "--root", str(tmp_path), "--dry-run", "--json"])
    d = json.loads(out)
    assert code == 0 and d["classified"] > 0 and "written" not in d
    assert d["disagreements"] == sum(d["by_kind"].values())
    assert list(tmp_path.iterdir()) == []


def test_scan_unknown_model_exit_2():
    code, _, err = _run(["scan", "--models", "nope"])
    assert code == 2 and "--models" in err


def test_experiment_names_are_the_instances():
    from kverify.engine.experiments import INSTANCES

    code, _, err = _run(["experiment", "no-such-experiment"])
    assert code == 2 and all(name in err for name in INSTANCES)
