"""The enumeration runner: CLI contract, determinism, resume, Dask, findings, errors."""

from __future__ import annotations

import contextlib
import io
import json
import os

import pytest

from kverify.cli import main
from kverify.enumerate.execution import read_log, run
from kverify.enumerate.work import make_spec, plan, run_chunk
from kverify.errors import InputError
from kverify.fileformat import load
from kverify.symmetry import configuration_group


def _cli(argv):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = main(argv)
        except SystemExit as e:  # argparse errors exit 2 with one line
            code = e.code
    return code, out.getvalue(), err.getvalue()


def _classes(out):
    with open(os.path.join(out, "classes.jsonl"), encoding="utf-8") as fh:
        return fh.read()


# a test double for the classifier (the real one is exercised below): it disagrees exactly on
# symmetric configurations, so that findings are produced deterministically
def fake_classifier(config, models=None):
    sym = not configuration_group(config).is_trivial()
    return {"models": {"one-axis": {"class": "I5" if sym else "I1",
                                    "verdict": "unsolvable" if sym else "solvable",
                                    "theorems": ["3.3.1"] if sym else [],
                                    "obstruction": {"found": False}, "agree": not sym}}}


FAKE = f"{__name__}:fake_classifier"


def test_cli_json_contract_real_classifier(tmp_path):
    out = tmp_path / "run"
    code, stdout, err = _cli(["enumerate", "--grid", "3", "--robots", "2", "--fixed", "1",
                              "--k", "1", "--out", str(out), "--json", "--no-progress"])
    assert code == 0, err
    d = json.loads(stdout)
    assert d["classes"] == 23
    assert set(d["by_model"]) == {"one-axis", "no-axis", "opaque-complete", "opaque-zero",
                                  "opaque-zero-lights", "fat-one-axis", "fat-no-axis",
                                  "fat-opaque"}
    for model, classes in d["by_model"].items():
        total = sum(sum(c.values()) for c in classes.values())
        # y-axis models: once per axis placement (41 pinned in test_enumerate_orient.py)
        assert total == (41 if model in ("one-axis", "fat-one-axis") else 23), model
    lines = [json.loads(x) for x in _classes(out).splitlines()]
    assert [r["id"] for r in lines] == list(range(23))
    bad = sum(1 for r in lines for es in r["models"].values() for v in es if v["agree"] is False)
    assert d["disagreements"] == bad
    for r in lines:
        assert len(r["models"]["no-axis"]) == 1 and r["models"]["no-axis"][0]["orientation"] == "any"
        names = [e["orientation"] for e in r["models"]["one-axis"]]
        assert names[-1] == "generic" and len(names) == len(set(names))
    assert (out / "summary.md").read_text().startswith("### square-s3-n2-m1-k1")


def test_symmetric_only_filters_by_automorphism_group(tmp_path):
    full = run(make_spec("square", 4, 2, 1, 1, classifier=None), str(tmp_path / "a"),
               progress=False)
    sym = run(make_spec("square", 4, 2, 1, 1, symmetric_only=True, classifier=None),
              str(tmp_path / "b"), progress=False)
    assert (full["classes"], full["symmetric"], sym["classes"]) == (86, 21, 21)
    assert sym["enumerated"] == 86
    recs = [json.loads(x) for x in _classes(tmp_path / "b").splitlines()]
    assert all(r["aut"] != 1 for r in recs)
    tri = run(make_spec("triangular", 3, 3, 1, 1, symmetric_only=True, classifier=None),
              str(tmp_path / "c"), progress=False)
    assert "6" in tri["by_aut"]  # an equilateral triangle around its centre fixed point


def test_process_pool_output_identical_to_serial(tmp_path):
    sp = make_spec("triangular", 4, 2, 2, 1, classifier=None)
    a = run(sp, str(tmp_path / "a"), jobs=1, progress=False, target_chunks=16)
    b = run(sp, str(tmp_path / "b"), jobs=2, progress=False, target_chunks=16)
    assert a["classes"] == b["classes"] == 1088
    assert _classes(tmp_path / "a") == _classes(tmp_path / "b")


class _Stop(Exception):
    pass


def test_interrupted_run_resumes_and_loses_nothing(tmp_path):
    sp = make_spec("square", 4, 3, 1, 1, classifier=None)
    ref = run(sp, str(tmp_path / "ref"), progress=False, target_chunks=12)
    out = str(tmp_path / "run")
    seen = []

    def stop_after_three(result):
        seen.append(result["chunk"])
        if len(seen) == 3:
            raise _Stop

    with pytest.raises(_Stop):
        run(sp, out, progress=False, target_chunks=12, on_chunk=stop_after_three)
    assert sorted(read_log(os.path.join(out, "chunks.log"))) == sorted(seen)
    # a crash in the middle of a write leaves a partial entry: it is dropped on resume
    with open(os.path.join(out, "chunks.log"), "a", encoding="utf-8") as fh:
        fh.write('{"chunk": 7, "records": [')
    # the same command again continues the run (--resume is implied for the same parameters)
    res = run(sp, out, progress=False, target_chunks=12)
    assert res["timing"]["chunks_run_now"] == 12 - 3
    assert res["classes"] == ref["classes"] == 501
    assert _classes(out) == _classes(tmp_path / "ref")


def test_rerunning_a_finished_run_reports_it(tmp_path):
    out = str(tmp_path / "run")
    sp = make_spec("square", 3, 2, 1, 1, classifier=None)
    first = run(sp, out, progress=False)
    again = run(sp, out, progress=False)
    assert again.get("reused") is True and "reused" not in first
    assert again["classes"] == first["classes"] and again["manifest"] == first["manifest"]


def test_default_folders_differ_by_parameters():
    from kverify.enumerate.summary import run_name

    a = make_spec("square", 3, 2, 1, 1)
    b = make_spec("square", 3, 2, 1, 1, symmetric_only=True)
    c = make_spec("square", 3, 2, 1, 1, models=["one-axis"])
    assert len({run_name(a), run_name(b), run_name(c)}) == 3


def test_resume_with_other_parameters_is_refused(tmp_path):
    out = str(tmp_path / "run")
    run(make_spec("square", 3, 2, 1, 1, classifier=None), out, progress=False)
    with pytest.raises(InputError, match="manifest.json: spec"):
        run(make_spec("square", 3, 2, 1, 2, classifier=None), out, resume=True, progress=False)


def test_dask_local_cluster_same_output(tmp_path):
    distributed = pytest.importorskip("dask.distributed")
    sp = make_spec("square", 4, 2, 2, 1, classifier=None)
    ref = run(sp, str(tmp_path / "ref"), progress=False, target_chunks=20)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=False,
                                  dashboard_address=None) as cluster:
        code, stdout, err = _cli(["enumerate", "--grid", "4", "--robots", "2", "--fixed", "2",
                                  "--k", "1", "--no-classify", "--chunks", "20", "--dask",
                                  cluster.scheduler_address, "--out", str(tmp_path / "dask"),
                                  "--json", "--no-progress"])
    assert code == 0, err
    d = json.loads(stdout)
    assert d["classes"] == ref["classes"] == 771
    assert d["timing"]["workers"] == 2
    assert d["timing"]["classes_per_second_per_worker"] > 0
    assert _classes(tmp_path / "dask") == _classes(tmp_path / "ref")


def test_findings_are_written_in_the_shared_format(tmp_path):
    out = str(tmp_path / "run")
    s = run(make_spec("square", 3, 2, 1, 1, classifier=FAKE), out, progress=False,
            found_by=["enumerate", "--grid", "3"])
    recs = [json.loads(x) for x in _classes(out).splitlines()]
    bad = [(r["id"], e["orientation"]) for r in recs for e in r["models"]["one-axis"]
           if e["agree"] is False]
    # the fake disagrees exactly on symmetric placements: every class with |Aut| > 1 has one
    assert {i for i, _ in bad} == {r["id"] for r in recs if r["aut"] != 1}
    assert s["disagreements"] == len(bad) == s["findings"]["count"] > 0
    folder = os.path.join(out, "counterexamples")
    metas = sorted(f for f in os.listdir(folder) if not f.endswith(".config.json"))
    assert len(metas) == len(bad)
    with open(os.path.join(folder, metas[0]), encoding="utf-8") as fh:
        meta = json.load(fh)
    for key in ("id", "claim", "kind", "found_by", "replay", "expect", "summary", "meaning"):
        assert key in meta
    assert meta["claim"] == "thm-3.3.1" and meta["kind"] == "enumerate"
    assert meta["replay"][0] == "classify" and meta["replay"][-1] == "--json"
    assert meta["expect"] == {"models.one-axis.agree": False,
                              "models.one-axis.verdict": "unsolvable"}
    cfg = load(meta["replay"][1])
    assert cfg.name == meta["id"] and cfg.n == 2 and cfg.m == 1
    assert not configuration_group(cfg).is_trivial()
    assert fake_classifier(cfg)["models"]["one-axis"]["agree"] is False  # replays


def test_plan_is_deterministic_and_covers_everything():
    sp = make_spec("square", 4, 2, 1, 1, classifier=None)
    p1, p2 = plan(sp, 8), plan(sp, 8)
    assert p1 == p2 and len(p1["chunks"]) == 8
    total = sum(len(run_chunk(sp, i, c)["records"]) for i, c in enumerate(p1["chunks"]))
    assert total == 86


@pytest.mark.parametrize("argv, needle", [
    (["--grid", "2", "--robots", "5", "--fixed", "1", "--k", "1"], "grid: 2x2 patch"),
    (["--grid", "3", "--robots", "1", "--fixed", "0", "--k", "1"], "fixed"),
    (["--grid", "3", "--robots", "1", "--fixed", "1", "--k", "0"], "k"),
    (["--grid", "3", "--robots", "1", "--fixed", "1", "--k", "1", "--jobs", "-1"], "--jobs"),
    (["--grid", "3", "--robots", "1", "--fixed", "1", "--k", "1", "--models", "x"], "--models"),
    (["--grid", "x", "--robots", "1", "--fixed", "1", "--k", "1"], "--grid"),
])
def test_cli_bad_input_one_line_exit_2(tmp_path, argv, needle):
    code, stdout, err = _cli(["enumerate", *argv, "--out", str(tmp_path / "o")])
    assert code == 2
    assert err.count("\n") == 1 and err.startswith("error:") and needle in err


def test_interrupted_process_pool_run_resumes(tmp_path):
    sp = make_spec("square", 4, 2, 2, 1, classifier=None)
    ref = run(sp, str(tmp_path / "ref"), progress=False, target_chunks=16)
    out = str(tmp_path / "run")
    seen = []

    def stop(result):
        seen.append(result["chunk"])
        if len(seen) == 2:
            raise _Stop

    with pytest.raises(_Stop):
        run(sp, out, jobs=2, progress=False, target_chunks=16, on_chunk=stop)
    assert len(read_log(os.path.join(out, "chunks.log"))) == 2
    res = run(sp, out, jobs=2, resume=True, progress=False, target_chunks=16)
    assert res["classes"] == ref["classes"] and res["timing"]["chunks_run_now"] == 14
    assert _classes(out) == _classes(tmp_path / "ref")


def test_found_by_reproduces_the_run():
    from kverify.enumerate.summary import command_for

    spec = make_spec("triangular", 4, 3, 1, 2, symmetric_only=True, orientations=False)
    argv = command_for(spec)
    assert argv[:2] == ["enumerate", "--grid"] and "--symmetric-only" in argv
    assert "--as-placed" in argv and argv[-1] == "--json"


@pytest.mark.parametrize("mode, count", [("grid", 527), ("congruence", 515), ("box", 2715)])
def test_cli_modes_match_pinned_counts(tmp_path, mode, count):
    code, stdout, err = _cli(["enumerate", "--grid", "6", "--robots", "2", "--fixed", "1", "--k",
                              "1", "--mode", mode, "--no-classify", "--out",
                              str(tmp_path / mode), "--json"])
    assert code == 0, err
    assert json.loads(stdout)["classes"] == count


def test_cli_text_report(tmp_path):
    code, stdout, err = _cli(["enumerate", "--grid", "3", "--robots", "1", "--fixed", "1",
                              "--k", "1", "--out", str(tmp_path / "t")])
    assert code == 0, err
    assert "| one-axis |" in stdout and "classes enumerated: 5" in stdout
    assert "placement of the axis" in stdout


def _summary(out):
    with open(os.path.join(out, "summary.json"), encoding="utf-8") as fh:
        d = json.load(fh)
    d.pop("timing")
    d["findings"].pop("dir")
    return d


def _findings(out):
    folder = os.path.join(out, "counterexamples")
    if not os.path.isdir(folder):
        return {}
    names = sorted(os.listdir(folder))
    # the replay command names the file relative to the working folder (summary.py): normalise
    # that spelling too (it contains the absolute path only when the folder is not under /tmp)
    rel = os.path.relpath(str(out))
    return {n: load_text(os.path.join(folder, n)).replace(rel, "OUT").replace(str(out), "OUT")
            for n in names}


def load_text(path):
    with open(path, encoding="utf-8") as fh:
        return fh.read()


@pytest.mark.parametrize("classifier", [None, FAKE, "kverify.classify:classify_all"])
def test_serial_pool_and_dask_write_the_same_files(tmp_path, classifier):
    """classes.jsonl, the summary (counts, disagreements) and the findings are the same with
    --jobs 1, --jobs 2 and a Dask cluster (the workers encode the chunks, issue 17)."""
    distributed = pytest.importorskip("dask.distributed")
    sp = make_spec("square", 4, 2, 1, 1, classifier=classifier)
    outs = [str(tmp_path / name) for name in ("serial", "pool", "dask")]
    run(sp, outs[0], jobs=1, progress=False, target_chunks=20, found_by=["x"])
    run(sp, outs[1], jobs=2, progress=False, target_chunks=20, found_by=["x"])
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=False,
                                  dashboard_address=None) as cluster:
        s = run(sp, outs[2], dask=cluster.scheduler_address, progress=False,
                target_chunks=20, found_by=["x"])
    assert s["classes"] == 86 and s["timing"]["workers"] == 2
    if classifier == FAKE:
        assert s["disagreements"] > 0 and s["findings"]["count"] == s["disagreements"]
    ref = (_classes(outs[0]), _summary(outs[0]))
    for out in outs[1:]:
        assert (_classes(out), _summary(out)) == ref
        assert {n: t.replace(out, "OUT") for n, t in _findings(out).items()} == \
            {n: t.replace(outs[0], "OUT") for n, t in _findings(outs[0]).items()}


def test_class_lines_equal_the_json_of_each_record():
    """The worker's encoding (line without the id digits, and where they go) gives exactly
    ``json.dumps(record, sort_keys=True)`` of format 1, for records with every kind of key."""
    from kverify.enumerate import chunklog

    sp = make_spec("square", 3, 2, 1, 1, classifier=FAKE)
    recs = [r for i, c in enumerate(plan(sp, 4)["chunks"]) for r in run_chunk(sp, i, c)["records"]]
    recs.append({"robots": [], "fixed": [[0, 1]], "aut": None, "zeta": "\u00e9\n"})
    assert any(r.get("disagree") for r in recs)
    for i, rec in enumerate(recs):
        line, cut = chunklog.encode_record(rec)
        want = json.dumps(dict({k: v for k, v in rec.items() if k != "disagree"}, id=i + 1000),
                          sort_keys=True) + "\n"
        assert (line[:cut] + str(i + 1000).encode() + line[cut:]).decode() == want


def test_damaged_log_entry_is_cut_and_recomputed(tmp_path):
    sp = make_spec("square", 4, 2, 1, 1, classifier=None)
    ref = run(sp, str(tmp_path / "ref"), progress=False, target_chunks=8)
    out = str(tmp_path / "run")
    seen = []

    def stop(result):
        seen.append(result["chunk"])
        if len(seen) == 4:
            raise _Stop

    with pytest.raises(_Stop):
        run(sp, out, progress=False, target_chunks=8, on_chunk=stop)
    log = os.path.join(out, "chunks.log")
    data = bytearray(open(log, "rb").read())
    data[-3] ^= 1                    # a flipped byte in the last entry's class lines (crc)
    with open(log, "wb") as fh:
        fh.write(bytes(data))
    assert len(read_log(log)) == 3
    res = run(sp, out, progress=False, target_chunks=8)
    assert res["timing"]["chunks_run_now"] == 5
    assert _classes(out) == _classes(tmp_path / "ref") and res["classes"] == ref["classes"]


def test_format_1_folder_is_converted_and_resumed(tmp_path):
    """A run folder of format 1 (chunks.jsonl: one JSON line per chunk with its records, as
    the runner wrote before issue 17's last pass) resumes: its chunks are kept, not rerun."""
    sp = make_spec("square", 3, 2, 1, 1, classifier=FAKE)
    ref = run(sp, str(tmp_path / "ref"), progress=False, target_chunks=6, found_by=["x"])
    out = tmp_path / "old"
    run(sp, str(out), progress=False, target_chunks=6)          # the manifest, then format 1:
    man = json.loads((out / "manifest.json").read_text())
    man["format"] = 1
    for name in ("chunks.log", "classes.jsonl", "summary.json", "summary.md"):
        (out / name).unlink()
    (out / "manifest.json").write_text(json.dumps(man))
    chunks = plan(sp, 6)["chunks"]
    with open(out / "chunks.jsonl", "w", encoding="utf-8") as fh:
        for i in (4, 0, 2):
            fh.write(json.dumps(run_chunk(sp, i, chunks[i]), separators=(",", ":")) + "\n")
        fh.write('{"chunk": 5, "rec')                             # an interrupted line
    res = run(sp, str(out), progress=False, target_chunks=6, found_by=["x"])
    assert res["timing"]["chunks_run_now"] == 3
    assert not (out / "chunks.jsonl").exists()
    assert json.loads((out / "manifest.json").read_text())["format"] == 2
    assert _classes(out) == _classes(tmp_path / "ref")
    assert _summary(out) == _summary(str(tmp_path / "ref")) and res["disagreements"] > 0


def test_plan_fingerprint_is_that_of_format_1_runs():
    # the manifest of `kverify enumerate --grid 4 --robots 2 --fixed 2 --k 1` before issue 17's
    # last pass: a folder made then still resumes
    assert plan(make_spec("square", 4, 2, 2, 1))["fingerprint"] == "b8853d1c67f959c3"


def test_class_lines_with_fresh_and_shared_summaries():
    """The worker remembers the JSON of a record's models per combination of summary objects
    (chunklog._models_json): fresh objects (ids of freed objects reused) and shared ones,
    beyond the memo's size, still give exactly json.dumps of each record."""
    from kverify.enumerate import chunklog

    shared = [{"agree": None, "class": f"C{i}", "orientation": "any", "verdict": "open"}
              for i in range(3)]
    for i in range(5000):
        fresh = {"agree": i % 3 == 0 or None, "class": f"X{i % 7}", "orientation": "any",
                 "verdict": ["open", "solvable"][i % 2]}
        models = {"b": [shared[i % 3], fresh], "a": [shared[(i + 1) % 3]] * (i % 3)}
        rec = {"robots": [[0, i % 5]], "fixed": [], "aut": i % 4 or None, "models": models}
        line, cut = chunklog.encode_record(rec)
        assert (line[:cut] + b"1" + line[cut:]).decode() == \
            json.dumps(dict(rec, id=1), sort_keys=True) + "\n"
