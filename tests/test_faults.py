"""Faults (issue 20): nothing is lost. ``check`` checkpoints and resumes, SIGTERM/SIGKILL do not
lose the search, workers die with their parent, temporary files are cleaned on resume, and an
interrupted run exits 130.

Waiting loops poll for files or processes with a generous limit that only guards against a
hang; no assertion depends on the machine's speed.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time

import pytest

from kverify.check.checkpoint import FORMAT, load_checkpoint, save_checkpoint
from kverify.check.explore import check
from kverify.check.toy import TwoPhaseCommit

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
GUARD = 300.0  # seconds: a hang guard for polling loops, never an assertion
ENV = dict(os.environ, PYTHONPATH=ROOT)


def _wait(pred, what: str) -> None:
    end = time.monotonic() + GUARD
    while not pred():
        if time.monotonic() > end:
            pytest.fail(f"hang guard: {what}")
        time.sleep(0.05)


@pytest.mark.parametrize("strategy", ["bfs", "dfs"])
@pytest.mark.parametrize("symmetry", [False, True])
def test_explore_resumes_from_a_checkpoint_to_the_same_result(strategy, symmetry, tmp_path):
    whole = check(TwoPhaseCommit(3), strategy=strategy, symmetry=symmetry)
    snaps: list[dict] = []
    path = str(tmp_path / "c.ckpt")

    def write(snap: dict) -> None:
        save_checkpoint(path, "fp", {"run": "reduced", "states": snap["states"], "s": snap})
        snaps.append(snap)

    half, every = whole.states // 2, max(3, whole.states // 8)
    part = check(TwoPhaseCommit(3), strategy=strategy, symmetry=symmetry, max_states=half,
                 checkpoint=write, checkpoint_every=every)
    assert part.outcome.name == "incomplete" and part.states == half
    assert len(snaps) >= 3  # periodic (every `every` states) and once more when stopped
    snap = load_checkpoint(path, "fp")["s"]  # through the file and the safe unpickler
    assert snap["states"] == half
    rest = check(TwoPhaseCommit(3), strategy=strategy, symmetry=symmetry, resume=snap)
    assert rest.outcome.name == whole.outcome.name == "verified"
    assert rest.states == whole.states and rest.statuses == whole.statuses


def _check_argv(ckpt: str, *extra: str) -> list[str]:
    cfg = os.path.join(ROOT, "counterexamples", "trace", "check-input-i4-k1.config.json")
    return ["check", cfg, "--algorithm", "one-axis", "--scheduler", "ssync", "--no-write",
            "--checkpoint", ckpt, "--json", *extra]


def _header(path: str) -> dict:
    with open(path, "rb") as fh:
        return json.loads(fh.readline())


def test_sigterm_then_sigkill_then_resume_loses_nothing(tmp_path):
    from kverify.check.instances import REFERENCE
    from kverify.check.decide import check_instance

    ckpt = str(tmp_path / "run.ckpt")
    cmd = [sys.executable, "-m", "kverify"] + _check_argv(ckpt, "--checkpoint-every", "20")
    # 1. SIGTERM: the run stops, keeps its checkpoint and exits 130
    p = subprocess.Popen(cmd, env=ENV, cwd=str(tmp_path), stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE)
    _wait(lambda: os.path.exists(ckpt) or p.poll() is not None, "first checkpoint")
    p.send_signal(signal.SIGTERM)
    out, err = p.communicate(timeout=GUARD)
    assert p.returncode == 130, err.decode()
    assert b"Traceback" not in err
    first = _header(ckpt)
    assert first["format"] == FORMAT and first["states"] >= 20
    # 2. resumed, then SIGKILL: the checkpoint on disk is still whole (atomic writes)
    p = subprocess.Popen(cmd + ["--resume"], env=ENV, cwd=str(tmp_path),
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    _wait(lambda: (os.path.exists(ckpt) and _header(ckpt)["states"] != first["states"])
          or p.poll() is not None, "a later checkpoint")
    p.kill()
    p.communicate(timeout=GUARD)
    # a stray temporary file, as a kill inside a write would leave
    (tmp_path / ".tmp-ckpt-stray").write_bytes(b"partial")
    # 3. resumed to the end in-process: the same result as an uninterrupted check
    res = check_instance(REFERENCE["i4-k1"], "one-axis", "ssync", checkpoint=ckpt, resume=True)
    whole = check_instance(REFERENCE["i4-k1"], "one-axis", "ssync")
    assert res.outcome == whole.outcome == "verified"
    assert (res.states, res.states_without_reduction) == (whole.states,
                                                          whole.states_without_reduction)
    assert res.statuses == whole.statuses
    assert not os.path.exists(ckpt)  # decided: nothing left to resume
    assert not (tmp_path / ".tmp-ckpt-stray").exists()


def test_resume_refuses_another_instance(tmp_path):
    from kverify.check.instances import REFERENCE
    from kverify.check.decide import check_instance
    from kverify.errors import InputError

    ckpt = str(tmp_path / "c.ckpt")
    r = check_instance(REFERENCE["i4-k1"], "one-axis", "fsync", checkpoint=ckpt, max_states=50,
                       compare=False)
    assert r.outcome == "incomplete" and os.path.exists(ckpt)
    with pytest.raises(InputError, match="another instance"):
        check_instance(REFERENCE["i4-k1"], "one-axis", "ssync", checkpoint=ckpt, resume=True)
    with pytest.raises(InputError, match="another instance"):
        check_instance(REFERENCE["i4-k1"], "one-axis", "fsync", checkpoint=ckpt, resume=True,
                       depth=3, compare=False)
    # raising the budget is allowed: the same instance continues to the end
    r2 = check_instance(REFERENCE["i4-k1"], "one-axis", "fsync", checkpoint=ckpt, resume=True,
                        compare=False)
    assert r2.outcome == "verified" and r2.states == 169


_POOL_CHILD = r"""
import os, sys, time
from concurrent.futures import ProcessPoolExecutor
from kverify.util import worker_init

def job(_):
    time.sleep(600)
    return os.getpid()

if __name__ == "__main__":
    ex = ProcessPoolExecutor(max_workers=2, initializer=worker_init, initargs=(os.getpid(),))
    futs = [ex.submit(job, i) for i in range(2)]
    time.sleep(0.5)
    print(" ".join(str(p) for p in ex._processes), flush=True)
    time.sleep(600)
"""


def _alive(pid: int) -> bool:
    try:
        with open(f"/proc/{pid}/stat") as fh:
            return fh.read().split(")")[-1].split()[0] not in ("Z", "X")
    except FileNotFoundError:
        return False


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="/proc")
@pytest.mark.parametrize("sig", [signal.SIGKILL, signal.SIGTERM])
def test_workers_die_with_their_parent(tmp_path, sig):
    script = tmp_path / "pool.py"
    script.write_text(_POOL_CHILD)
    p = subprocess.Popen([sys.executable, str(script)], env=ENV, stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    line = p.stdout.readline()
    pids = [int(x) for x in line.split()]
    assert len(pids) == 2 and all(_alive(q) for q in pids)
    p.send_signal(sig)
    p.wait(timeout=GUARD)
    _wait(lambda: not any(_alive(q) for q in pids), "workers still alive after the parent")


def test_enumerate_resume_removes_stale_temporary_files(tmp_path):
    from kverify.cli import main

    out = tmp_path / "e"
    argv = ["enumerate", "--grid", "2", "--robots", "1", "--fixed", "1", "--k", "1",
            "--no-classify", "--out", str(out), "--no-progress", "--json"]
    assert main(argv) == 0
    stray = out / ".tmp-abc123"
    stray.write_text("{half a file")
    assert main(argv + ["--resume"]) == 0
    assert not stray.exists()


def test_interrupted_check_exits_130(tmp_path, monkeypatch):
    import kverify.check.explore as ex
    from kverify.cli import main

    calls = {"n": 0}
    real = ex._Search._poll

    def poll(self):
        calls["n"] += 1
        if calls["n"] == 40:
            raise KeyboardInterrupt
        return real(self)

    monkeypatch.setattr(ex._Search, "_poll", poll)
    monkeypatch.chdir(tmp_path)
    ckpt = str(tmp_path / "i.ckpt")
    assert main(_check_argv(ckpt)) == 130
    assert os.path.exists(ckpt) and _header(ckpt)["states"] > 0
