"""Issue 12: every robot model runs end to end -- one model spec, one goal, honest exit codes.

Hand-made plug-ins (defined here, loaded as ``test_models_e2e:NAME`` like any user plug-in)
violate each model's safety, and both ``simulate`` and ``check`` catch them with the event and a
trace that ``replay`` reproduces:

* fat robots: a disk grazing a standing disk along its path (never at an end point);
* opaque robots: a robot moves to a point it believes free, where a robot it cannot see stands;
* lights: a colour change without a move is an action, never "stuck", and the checker's
  states carry the colours.

Plus: declared models are enforced (exit 2, one line; ``--force`` runs and says so); the trace
records the model key, goal and readings; check and simulate agree on "final" on every trace of
``counterexamples/``; exit codes 0/1/2/3.
"""

from __future__ import annotations

import glob
import json
import os

import pytest

from kverify.algorithms import Plan, Snapshot
from kverify.cli import main
from kverify.configuration import Configuration
from kverify.engine import replay, simulate
from kverify.engine.replay import events_from_trace, load_trace, system_from_trace
from kverify.errors import InputError
from kverify.fileformat import to_dict
from kverify.geometry import Point, pt
from kverify.models.spec import MODEL_SPECS, model_spec
from kverify.numbers import Q, sign

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


# -- hand-made plug-ins ------------------------------------------------------------------------

def _named(trace):
    """The plug-in a user names to replay ``trace`` (a trace never imports one by itself)."""
    if isinstance(trace, str):
        trace = json.load(open(trace))
    alg = trace.get("algorithm", "")
    return alg if ":" in alg else None


def _named_arg(trace):
    alg = _named(trace)
    return ["--algorithm", alg] if alg else []

def graze(s: Snapshot) -> Plan:
    """The lowest robot moves up by 12 (one-axis frames keep the y-axis; fat: no scale)."""
    me = s.robots[s.me]
    if all(sign(me.y - p.y) < 0 or p == me for p in s.robots):
        return Plan.move([Point(Q(0), Q(12))], "lowest: up by 12")
    return Plan.stay("not the lowest")


graze.models = ("fat-one-axis", "one-axis")  # type: ignore[attr-defined]
graze.goal = "uniform"  # type: ignore[attr-defined]


def jump(s: Snapshot) -> Plan:
    """A robot that sees exactly one other robot moves to twice its position (local frame):
    it believes the point free; under obstructed visibility a hidden robot may stand there."""
    others = [p for i, p in enumerate(s.robots) if i != s.me]
    if len(others) == 1:
        return Plan.move([others[0] * 2], "the point behind my only neighbour looks free")
    return Plan.stay("I see several robots")


jump.models = ("opaque-complete",)  # type: ignore[attr-defined]


def flip(s: Snapshot) -> Plan:
    """Change colour forever without moving (Blue <-> Red)."""
    mine = s.lights[s.me] if s.lights else None
    return Plan.stay("flip", light="Red" if mine == "Blue" else "Blue")


flip.models = ("opaque-zero-lights",)  # type: ignore[attr-defined]


def flip_once(s: Snapshot) -> Plan:
    """Turn Red once, then stay (a colour change, then a fixpoint)."""
    return Plan.stay("turn red", light="Red")


flip_once.models = ("opaque-zero-lights",)  # type: ignore[attr-defined]

GRAZE = Configuration((pt(Q(3, 2), -10), pt(0, 0)), (pt(0, 30), pt(0, -30)), 1,
                      name="r0 passes 3/2 from r1 on its way up")
HIDDEN = Configuration((pt(0, 0), pt(1, 0), pt(2, 0)), (pt(0, 9),), 3,
                       name="r1 hides r2 from r0")
LIGHTS = Configuration((pt(0, 0), pt(5, 1)), (pt(0, 9), pt(9, 0)), 1, lights=("Blue", "Blue"))


@pytest.fixture
def files(tmp_path, monkeypatch):
    """Write configurations to JSON files (the CLI loads plug-ins from the working folder)."""
    monkeypatch.chdir(os.path.dirname(os.path.abspath(__file__)))

    def write(c: Configuration, name: str) -> str:
        p = tmp_path / f"{name}.json"
        p.write_text(json.dumps(to_dict(c)))
        return str(p)

    return write


def _run(argv, capsys):
    code = main(argv)
    out = capsys.readouterr()
    return code, (json.loads(out.out) if "--json" in argv and out.out.strip() else out.out), \
        out.err


# -- fat robots: swept disks -------------------------------------------------------------------
def test_fat_disk_grazing_along_its_path_is_caught_by_simulate():
    r = simulate(GRAZE, "test_models_e2e:graze", model="fat-one-axis", scheduler="async",
                 seed=3, max_events=60)
    kinds = {c["kind"] for c in r.collisions}
    assert "disk-path-through-robot" in kinds and "disk-overlap" in kinds
    first = r.collisions[0]
    assert first["robots"] == [0, 1] and r.trace["events"][first["event"]]["kind"] == "look"
    assert r.outcome() == "failure" and r.trace["model"] == "fat-one-axis"
    assert replay(r.trace, plugin=_named(r.trace)).ok
    # point robots on the same paths never meet: the finding is the disks'
    p = simulate(GRAZE, "test_models_e2e:graze", model="one-axis", scheduler="async", seed=3,
                 max_events=60)
    assert p.collisions == []


def test_fat_grazing_is_caught_by_check_with_a_replayable_trace(files, capsys, tmp_path):
    cfg = files(GRAZE, "graze")
    out = tmp_path / "cex"
    code, d, _ = _run(["check", cfg, "--algorithm", "test_models_e2e:graze", "--model",
                       "fat-one-axis", "--scheduler", "async", "--max-states", "3000",
                       "--out", str(out), "--json"], capsys)
    assert code == 1 and d["outcome"] == "counterexample" and d["exit_code"] == 1
    assert d["violation"]["property"] == "no possible collision"
    assert "disk-" in d["violation"]["reason"] and d["instance"]["model"] == "fat-one-axis"
    meta = json.load(open(d["counterexample"]))
    trace = meta["replay"][1]
    assert load_trace(trace)["model"] == "fat-one-axis"
    code, r, _ = _run(["replay", trace, *_named_arg(trace), "--json"], capsys)
    assert code == 0 and r["ok"] and r["outcome"] == "reproduced"
    assert r["result"]["collisions"][0]["kind"].startswith("disk-")


def test_swept_disk_predicates_are_exact():
    from kverify.engine.safety import segment_point_closer, segments_closer

    up = (pt(Q(3, 2), -10), pt(Q(3, 2), 2))
    assert segment_point_closer(up, pt(0, 0), 4)                    # 3/2 < 2
    assert not segment_point_closer(up, pt(-Q(1, 2), 0), 4)          # exactly 2: touching
    assert not segment_point_closer(up, pt(0, 5), 4)                 # beyond the end (3/2, 2)
    assert segment_point_closer(up, pt(Q(3, 2), Q(39, 10)), 4)       # 1.9 past the end
    # two moving capsules (ASYNC): parallel paths 2 apart touch, 199/100 apart overlap
    assert not segments_closer((pt(0, 0), pt(0, 5)), (pt(2, 0), pt(2, 5)), 4)
    assert segments_closer((pt(0, 0), pt(0, 5)), (pt(Q(199, 100), 0), pt(2, 5)), 4)
    assert segments_closer((pt(0, 0), pt(4, 4)), (pt(0, 4), pt(4, 0)), 4)  # they cross


def test_fat_frames_share_the_unit():
    import random

    from kverify.engine.frames import frame_family, random_frame

    rng = random.Random(1)
    for key in ("fat-one-axis", "fat-no-axis", "fat-opaque"):
        assert all(f.scale == 1 for f in frame_family(key))
        assert all(random_frame(key, rng).scale == 1 for _ in range(20))
    assert any(random_frame("one-axis", rng).scale != 1 for _ in range(20))
    # disoriented families rotate by Pythagorean angles (not only the square's symmetries)
    fam = frame_family("no-axis")
    assert any(f.m[0] not in (-1, 0, 1) for f in fam) and {f.scale for f in fam} == {1, 2}


# -- opaque robots: a move to a point that only looks free --------------------------------------
def test_opaque_robot_moving_to_a_hidden_robot_is_caught(files, capsys):
    r = simulate(HIDDEN, "test_models_e2e:jump", model="opaque-complete", scheduler="fsync",
                 max_events=20)
    kinds = [c["kind"] for c in r.collisions]
    assert "path-through-robot" in kinds or "multiplicity" in kinds
    assert r.outcome() == "failure" and replay(r.trace, plugin=_named(r.trace)).ok
    look = next(e for e in r.trace["events"] if e["kind"] == "look" and e.get("issues"))
    assert "looks free" in look["reason"]
    cfg = files(HIDDEN, "hidden")
    out = os.path.join(os.path.dirname(cfg), "cex")
    code, d, _ = _run(["check", cfg, "--algorithm", "test_models_e2e:jump", "--model",
                       "opaque-complete", "--scheduler", "fsync", "--max-states", "500",
                       "--out", out, "--json"], capsys)
    assert code == 1 and d["violation"]["property"] in ("no possible collision",
                                                        "no multiplicity point")
    trace = json.load(open(d["counterexample"]))["replay"][1]
    code, r, _ = _run(["replay", trace, *_named_arg(trace), "--json"], capsys)
    assert code == 0 and r["ok"] and load_trace(trace)["model"] == "opaque-complete"


# -- lights: a colour change is an action -------------------------------------------------------
def test_light_flip_is_never_stuck():
    r = simulate(LIGHTS, "test_models_e2e:flip", model="opaque-zero-lights", scheduler="async",
                 max_events=40)
    assert r.stopped == "max-events" and r.outcome() == "incomplete"   # never "stuck"
    looks = [e for e in r.trace["events"] if e["kind"] == "look"]
    assert all(e["light_changed"] for e in looks)
    assert replay(r.trace, plugin=_named(r.trace)).ok
    once = simulate(LIGHTS, "test_models_e2e:flip_once", model="opaque-zero-lights",
                    scheduler="async", max_events=200)
    assert once.stopped == "stuck" and once.outcome() == "failure"
    evs = once.trace["events"]
    last_change = max(i for i, e in enumerate(evs) if e.get("light_changed"))
    later_looks = {e["robot"] for e in evs[last_change + 1:] if e["kind"] == "look"}
    assert later_looks == {0, 1}   # stuck only after every robot saw the final colours


def test_checker_states_carry_the_lights(files, capsys):
    cfg = files(LIGHTS, "lights")
    out = os.path.join(os.path.dirname(cfg), "cex")
    code, d, _ = _run(["check", cfg, "--algorithm", "test_models_e2e:flip", "--model",
                       "opaque-zero-lights", "--scheduler", "fsync", "--out", out, "--json"],
                      capsys)
    # positions never change, colours alternate: 2 states (Blue/Blue, Red/Red) -- a livelock
    assert code == 1 and d["violation"]["kind"] == "livelock"
    assert d["states_without_reduction"] == 2
    trace = json.load(open(d["counterexample"]))["replay"][1]
    t = load_trace(trace)
    assert [e["light"] for e in t["events"] if e["kind"] == "look"][:2] == ["Red", "Red"]
    code, r, _ = _run(["replay", trace, *_named_arg(trace), "--json"], capsys)
    assert code == 0 and r["ok"]


# -- declared models, --force, exit codes, traces ---------------------------------------------
def test_undeclared_model_is_refused_with_one_line(files, capsys):
    cfg = files(GRAZE, "graze")
    for cmd in (["simulate", cfg], ["check", cfg, "--max-states", "10"]):
        code, _, err = _run(cmd + ["--algorithm", "one-axis", "--model", "fat-one-axis"], capsys)
        assert code == 2 and err.count("\n") == 1 and "--force" in err
    code, _, err = _run(["simulate", cfg, "--fat"], capsys)   # the first example
    assert code == 2 and "fat-one-axis" in err
    code, _, err = _run(["simulate", cfg, "--algorithm", "test_models_e2e:jump"], capsys)
    assert code == 2 and "opaque-complete" in err             # a plug-in's declared models


def test_force_runs_and_says_so(files, capsys, tmp_path):
    cfg = files(GRAZE, "graze")
    trace = str(tmp_path / "t.json")
    code, d, _ = _run(["simulate", cfg, "--algorithm", "one-axis", "--model", "fat-one-axis",
                       "--force", "--max-events", "50", "--trace", trace, "--json"], capsys)
    assert d["forced"] is True and d["model"] == "fat-one-axis" and code == d["exit_code"]
    t = json.load(open(trace))
    assert t["forced"] is True and t["declared_models"] == ["one-axis"]
    assert replay(t, plugin=_named(t)).ok
    code, out, _ = _run(["simulate", cfg, "--algorithm", "one-axis", "--model", "fat-one-axis",
                         "--force", "--max-events", "50"], capsys)
    assert "FORCED" in out


def test_simulate_exit_codes(files, capsys):
    final = Configuration((pt(0, 0), pt(9, 9)), (pt(3, 0), pt(-3, 0)), 1)
    cfg = files(final, "final")
    code, d, _ = _run(["simulate", cfg, "--scheduler", "fsync", "--json"], capsys)
    assert code == 0 and d["outcome"] == "success" and d["goal"] == "final"
    code, d, _ = _run(["simulate", cfg, "--scheduler", "fsync", "--max-events", "2", "--json"],
                      capsys)
    assert code == 3 and d["outcome"] == "incomplete"
    stuck = files(Configuration((pt(4, 0), pt(10, 0)), (pt(3, 0), pt(-3, 0)), 1), "stuck")
    code, d, _ = _run(["simulate", stuck, "--scheduler", "fsync", "--json"], capsys)
    assert code == 1 and d["stopped"] == "stuck" and d["outcome"] == "failure"


def test_help_documents_exit_codes(capsys):
    for cmd in ("simulate", "check", "replay", "search", "classify"):
        assert main([cmd, "--help"]) == 0     # --help: exit 0 (main returns it, no SystemExit)
        out = " ".join(capsys.readouterr().out.split())
        assert "130 interrupted" in out and "3 incomplete" in out and "2 bad input" in out


def test_old_traces_replay_as_one_axis():
    t = load_trace(os.path.join(ROOT, "counterexamples", "trace",
                                "one-axis-fsync-s0-6eb5a3571c.trace.json"))
    assert isinstance(t["model"], dict)         # written before model keys
    assert system_from_trace(t, plugin=_named(t)).model.key == "one-axis"
    del t["model"]
    assert system_from_trace(t, plugin=_named(t)).model.key == "one-axis" and replay(t, plugin=_named(t)).ok
    from kverify.models.spec import legacy_model

    assert legacy_model({"agreement": "one-axis", "fat": True}).key == "fat-one-axis"
    t["model"] = {"agreement": "one-axis", "fat": True, "visibility": "unlimited"}
    with pytest.raises(InputError, match="--force"):   # one-axis is not declared for it
        system_from_trace(t, plugin=_named(t))
    t["model"] = {"agreement": "one-axis", "lights": True}
    with pytest.raises(InputError, match="model"):
        system_from_trace(t, plugin=_named(t))


def test_readings_are_passed_to_the_algorithm_and_recorded(files, capsys, tmp_path):
    from kverify.algorithms.registry import ALGORITHM_SPECS, ALGORITHMS, AlgorithmSpec, \
        register_algorithm
    from kverify.readings import Reading, register, unregister

    register(Reading("test.issue12", "0", "a test reading", ("stay", "up"), "stay"))

    def build(readings):
        up = readings.get("test.issue12") == "up"
        return lambda s: (Plan.move([Point(Q(0), Q(1))], "up") if up else Plan.stay("stay"))

    register_algorithm(AlgorithmSpec("test-issue12", build, ("one-axis",), "final"))
    try:
        cfg = files(GRAZE, "graze")
        trace = str(tmp_path / "t.json")
        code, d, _ = _run(["simulate", cfg, "--algorithm", "test-issue12", "--reading",
                           "test.issue12=up", "--max-events", "6", "--trace", trace, "--json"],
                          capsys)
        assert d["readings"] == {"test.issue12": "up"} and sum(d["distances"]) > 0
        t = json.load(open(trace))
        assert t["readings"] == {"test.issue12": "up"} and replay(t, plugin=_named(t)).ok
        code, d, _ = _run(["simulate", cfg, "--algorithm", "test-issue12", "--max-events", "6",
                           "--json"], capsys)
        assert d["stopped"] == "stuck" and sum(d["distances"]) == 0
        code, _, err = _run(["simulate", cfg, "--reading", "test.issue12=down"], capsys)
        assert code == 2 and "--reading" in err
        code, d, _ = _run(["check", cfg, "--algorithm", "test-issue12", "--reading",
                           "test.issue12=up", "--scheduler", "fsync", "--depth", "2",
                           "--no-write", "--json"], capsys)
        assert d["instance"]["readings"] == {"test.issue12": "up"}
    finally:
        ALGORITHM_SPECS.pop("test-issue12", None)
        ALGORITHMS.pop("test-issue12", None)
        unregister("test.issue12")


# -- one goal: check and simulate agree on "final" on every counterexample trace ---------------
TRACES = sorted(glob.glob(os.path.join(ROOT, "counterexamples", "*", "*.trace.json")))


@pytest.mark.parametrize("path", TRACES, ids=[os.path.basename(p) for p in TRACES])
def test_check_and_simulate_agree_on_final(path):
    from kverify.check.robots import RobotSystem
    from kverify.fileformat import from_dict

    trace = load_trace(path)
    system = system_from_trace(trace, plugin=_named(trace))
    config = from_dict(trace["config"], "trace")
    checker = RobotSystem(system, config, str(trace["algorithm"]), liveness=False,
                          progress_measure=False)
    run = replay(trace, plugin=_named(trace))
    assert run.ok
    state = system.initial_state(config)
    first = 0 if checker.is_final(state) else None
    for i, ev in enumerate(events_from_trace(trace)):
        state = system.apply(state, ev).state
        if first is None and checker.is_final(state):
            first = i + 1
    assert run.result["final"] == checker.is_final(state)
    assert run.result["final_at"] == first


def test_every_model_has_rho_goal_criterion_and_frames():
    F = (pt(-20, 0), pt(20, 0))
    c = Configuration((pt(0, 5), pt(1, 9)), F, 1)
    for key, spec in MODEL_SPECS.items():
        assert spec.rho(F, 1) is not None
        assert spec.thesis_verdict(c).model == key
        assert spec.goal_for(None, 2, 1, 2) == ("uniform" if spec.fat else "final")
        assert model_spec(key).frame_matrices()


def stay(s: Snapshot) -> Plan:
    """A plug-in that declares nothing and never moves."""
    return Plan.stay("stay")


@pytest.mark.parametrize("key", list(MODEL_SPECS))
def test_every_model_runs_end_to_end(key, files, capsys, tmp_path):
    """A final configuration of the model (its own rho and goal) is final and stable for a
    robot that stays: simulate exits 0, check verifies it, the trace replays with the key."""
    spec = model_spec(key)
    F = (pt(-20, 0), pt(20, 0))
    rho = spec.rho(F, 1)
    c = Configuration((Point(Q(-20), rho), Point(Q(20), -rho)), F, 1,
                      lights=("Blue", "Blue") if spec.lights else None)
    assert spec.explain_goal(spec.goal_for(None, 2, 1, 2), F, c.robots, 1)[0]
    cfg = files(c, key)
    trace = str(tmp_path / "t.json")
    code, d, _ = _run(["simulate", cfg, "--algorithm", "test_models_e2e:stay", "--model", key,
                       "--trace", trace, "--json"], capsys)
    assert code == 0 and d["outcome"] == "success" and d["model"] == key
    assert d["goal"] == ("uniform" if spec.fat else "final")
    code, r, _ = _run(["replay", trace, *_named_arg(trace), "--json"], capsys)
    assert code == 0 and r["ok"]
    code, d, _ = _run(["check", cfg, "--algorithm", "test_models_e2e:stay", "--model", key,
                       "--scheduler", "ssync", "--no-write", "--json"], capsys)
    assert code == 0 and d["outcome"] == "verified" and d["instance"]["model"] == key
    # moved off the circle by 1/2, the same robots are not final: stuck, exit 1
    off = files(c.with_robots((Point(Q(-20), rho + Q(1, 2)), c.robots[1])), key + "-off")
    code, d, _ = _run(["simulate", off, "--algorithm", "test_models_e2e:stay", "--model", key,
                       "--json"], capsys)
    assert code == 1 and d["stopped"] == "stuck"


def test_replay_model_flag(capsys, tmp_path):
    src = os.path.join(ROOT, "counterexamples", "trace", "one-axis-fsync-s0-6eb5a3571c.trace.json")
    t = load_trace(src)
    del t["model"]                                   # a trace that records no model
    p = tmp_path / "t.json"
    p.write_text(json.dumps(t))
    assert _run(["replay", str(p), "--model", "one-axis", "--json"], capsys)[0] == 0
    code, _, err = _run(["replay", str(p), "--model", "fat-one-axis"], capsys)
    assert code == 2 and "--force" in err            # one-axis is not declared for fat robots
    code, _, err = _run(["replay", src, "--model", "no-axis"], capsys)
    assert code == 2 and "recorded under model one-axis" in err


def dress(s: Snapshot) -> Plan:
    """Move one unit up and turn Red in the same Look (a light set with a move)."""
    mine = s.lights[s.me] if s.lights else None
    if mine == "Red":
        return Plan.stay("done")
    return Plan.move([Point(Q(0), Q(1))], "up and red", light="Red")


def test_a_light_set_with_a_move(capsys):
    r = simulate(LIGHTS, "test_models_e2e:dress", model="opaque-zero-lights",
                 scheduler="fsync", max_events=20)
    looks = [e for e in r.trace["events"] if e["kind"] == "look"]
    assert looks[0]["light"] == "Red" and looks[0]["light_changed"] and looks[0]["dest"] != \
        looks[0]["start"]
    assert r.stopped == "stuck" and replay(r.trace, plugin=_named(r.trace)).ok     # then nothing changes any more


def test_replay_compares_positions_by_value_not_by_text():
    """A position written in another exact form (a DAG of one engine version, the canonical
    number of another) reproduces; a different value does not."""
    import copy

    t = load_trace(os.path.join(ROOT, "counterexamples", "trace",
                                "no-axis-fig4.8-movetoline-x-equals-r.trace.json"))
    assert replay(t).ok
    i = next(j for j, e in enumerate(t["events"]) if e["kind"] == "look")
    same, other = copy.deepcopy(t), copy.deepcopy(t)
    x, y = same["events"][i]["start"]
    same["events"][i]["start"] = [{"dag": [["add", x, "0"]]}, y]   # x + 0: equal, other text
    assert replay(same).ok
    other["events"][i]["start"] = [{"dag": [["add", x, "1"]]}, y]
    bad = replay(other)
    assert not bad.ok and bad.mismatch["field"] == "start" and bad.mismatch["event"] == i
