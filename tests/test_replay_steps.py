"""``kverify replay --steps``: every committed counterexample trace lists its violating step.

For every ``counterexamples/*/*.trace.json`` the step listing (text and ``--json``) has one entry
per event and at least one marked event (a violation, a livelock's cycle, a stuck fixpoint, or
the final configuration a claimed impossibility reaches), and the marker sits where the trace's
own record says it happens (a collision's ``event``, the ``check`` section's cycle start, the
result's ``final_at``). Pictures and animations of them are produced without pyplot.
"""

from __future__ import annotations

import contextlib
import glob
import io
import json
import os
import sys

import pytest

from kverify.cli import main
from kverify.engine.exact import same_value

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TRACES = sorted(glob.glob(os.path.join(ROOT, "counterexamples", "*", "*.trace.json")))


def _run(argv: list[str]) -> tuple[int, str]:
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        code = main(argv)
    return code, out.getvalue()


def test_there_are_committed_traces():
    assert len(TRACES) >= 5


@pytest.mark.parametrize("path", TRACES, ids=[os.path.basename(p)[:50] for p in TRACES])
def test_replay_steps_marks_the_violation(path):
    trace = json.load(open(path, encoding="utf-8"))
    code, out = _run(["replay", path, "--steps", "--json"])
    assert code == 0
    d = json.loads(out)
    steps = d["steps"]
    assert len(steps) == len(trace["events"])
    assert [s["event"] for s in steps] == list(range(len(steps)))
    marked = {s["event"]: [m["kind"] for m in s["marks"]] for s in steps if s["marks"]}
    assert marked, "no marked step"
    res, chk = trace["result"], trace.get("check") or {}
    for c in res["collisions"]:
        assert "violation" in marked[c["event"]]
    if chk.get("kind") == "livelock":
        assert "cycle-start" in marked[min(chk["cycle_start_event"], len(steps) - 1)]
    if chk.get("kind") == "transition":
        assert "violation" in marked[len(steps) - 1]
    if res["stopped"] == "stuck":
        assert "stuck" in marked[len(steps) - 1]
    if res.get("final_at"):
        assert "final" in marked[res["final_at"] - 1]
    # every look names its robot, the snapshot, the plan and the reason the algorithm gave
    for s, ev in zip(steps, trace["events"]):
        assert s["kind"] == ev["kind"]
        if s["kind"] == "look":
            assert s["robot"] == ev["robot"] and s["plan"]["reason"] == ev["reason"]
            assert 1 <= s["snapshot"]["robots"] <= s["snapshot"]["of"]
        if s["kind"] == "move":   # the same position (its exact encoding may differ)
            assert all(same_value(a, b) for a, b in zip(ev["pos"], s["positions"][s["robot"]]))
    # the text listing shows the same marker on the same event
    code, text = _run(["replay", path, "--steps"])
    assert code == 0
    first = min(marked)
    block = text.split(f"[{first:>4}]", 1)[1].split("\n[", 1)[0]
    assert ">>>" in block


def test_plain_replay_names_the_collision():
    path = [p for p in TRACES if "no-collision-avoidance" in p][0]
    code, out = _run(["replay", path])
    assert code == 0
    assert "event 0: VIOLATION: path-through-robot (r0, r1)" in out


def test_counterexample_picture_and_animation(tmp_path):
    path = [p for p in TRACES if "livelock" in p][0]
    png, gif = str(tmp_path / "c.png"), str(tmp_path / "c.gif")
    before = set(sys.modules)
    code, _ = _run(["replay", path, "--plot", png, "--animate", gif])
    assert code == 0
    assert "matplotlib.pyplot" not in set(sys.modules) - before
    assert os.path.getsize(png) > 5000 and oct(os.stat(png).st_mode & 0o777) == "0o644"
    from PIL import Image

    with Image.open(gif) as im:
        frames = im.n_frames
    trace = json.load(open(path))
    assert frames == len(trace["events"]) + 1      # the initial frame + one per event


def test_animation_states_its_sampling(tmp_path):
    from kverify.plot.trace_plot import animate_trace

    path = [p for p in TRACES if "ssync-s1" in p][0]
    trace = json.load(open(path))
    info = animate_trace(trace, str(tmp_path / "a.gif"), max_frames=10)
    assert info["events"] == len(trace["events"]) and info["every"] > 1
    assert info["frames"] <= 10 + 1 + 10 // 4 + 1


def test_trace_overlay_of_a_collision():
    from kverify.plot.trace_plot import trace_overlay

    path = [p for p in TRACES if "no-collision-avoidance" in p][0]
    _, ov = trace_overlay(json.load(open(path)))
    assert len(ov.violations) == 1 and len(ov.planned) == 1
    (p, text), = ov.violations
    assert (int(p.x), int(p.y)) == (4, 0) and "path-through-robot" in text
