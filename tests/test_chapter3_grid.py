"""Chapter 3 grid families (kverify.proofs.chapter3): the similarity placements and the evidence.

Work is bounded by counts (a few classes, small state graphs), never by time."""

from __future__ import annotations

import pytest

from kverify.configuration import Configuration
from kverify.enumerate.instances import enumerated_instances
from kverify.models.one_axis import thesis_verdict
from kverify.numbers import Q
from kverify.proofs import chapter3
from kverify.proofs.chapter3 import GRID_FAMILIES_3, OneAxisGrid, grid_classes_3, grid_evidence_3


def _rational(c: Configuration) -> bool:
    from kverify.numbers import known_rational

    return all(known_rational(v) is not None for p in c.robots + c.fixed for v in (p.x, p.y))


def test_similar_placements_are_rational_and_classify_like_the_rotations() -> None:
    rotated = list(enumerated_instances("square", 3, 2, 2, 1, orient=True))
    similar = list(enumerated_instances("square", 3, 2, 2, 1, orient=True, similar=True))
    assert len(rotated) == len(similar) == 400
    scaled = 0
    for (na, ca), (nb, cb) in zip(rotated, similar):
        assert nb.split("-scaled")[0] == na.split("-scaled")[0]
        assert _rational(cb)
        va, vb = thesis_verdict(ca), thesis_verdict(cb)
        assert (va.cls, va.verdict, va.theorems) == (vb.cls, vb.verdict, vb.theorems), na
        scaled += "-scaled" in nb
    assert scaled > 0 and any(not _rational(c) for _, c in rotated)


def test_a_scaled_instance_has_the_same_state_graph_with_delta_scaled() -> None:
    # the one-axis robots share no unit of length: scaling C and delta alike changes nothing
    from kverify.check.decide import check_instance
    from kverify.check.instances import REFERENCE

    c = REFERENCE["i4-k1"]
    big = Configuration(tuple(p * 3 for p in c.robots), tuple(f * 3 for f in c.fixed), c.k)
    a = check_instance(c, "one-axis", "fsync", delta=Q(1, 10), progress_measure=False)
    b = check_instance(big, "one-axis", "fsync", delta=Q(3, 10), progress_measure=False)
    assert (a.outcome, a.states, a.states_without_reduction) == \
        (b.outcome, b.states, b.states_without_reduction)
    assert a.statuses == b.statuses and a.states > 50


def test_family_is_the_solvable_placements_with_n_equal_km() -> None:
    classes, counts = grid_classes_3(OneAxisGrid("fsync"))
    assert counts["placements"] == 400
    assert len(classes) + counts["other"] == 400
    assert len(classes) == 385                   # 15 placements in I5 with k = 1 odd
    assert all(thesis_verdict(c).verdict == "solvable" for _, c in classes)


@pytest.mark.parametrize("claim", ["lem-3.5.1", "lem-3.5.2", "lem-3.5.3", "thm-3.5.10"])
def test_grid_evidence_on_a_prefix_is_never_exhaustive(claim: str) -> None:
    fam = GRID_FAMILIES_3[claim][0]
    ev = grid_evidence_3(claim, fam, timeout=600, limit=2)
    assert ev["applicable"] == 2
    assert "exhaustive" not in ev
    assert ev["outcome"] in ("pass", "fail", "incomplete")
    assert "the first 2 here" in ev["bound"]
    if claim == "lem-3.5.1":
        assert "agreed_steps" in ev["grid_counts"]


def test_a_violated_class_fails_the_family(monkeypatch: pytest.MonkeyPatch) -> None:
    real = chapter3._class_outcome
    calls = []

    def broken(fam, name, c, names, timeout):  # type: ignore[no-untyped-def]
        calls.append(name)
        if len(calls) == 2:
            return "fail", "planted", 1, 1
        return real(fam, name, c, names, timeout)

    monkeypatch.setattr(chapter3, "_class_outcome", broken)
    ev = grid_evidence_3("lem-3.5.3", OneAxisGrid("fsync"), timeout=600, limit=2)
    assert ev["outcome"] == "fail" and ev["refutes"] == "statement"
    assert "planted" in ev["reproduce"] and "exhaustive" not in ev


@pytest.mark.parametrize("claim,algorithm,size", [("thm-3.6.2", "surplus", 756),
                                                  ("thm-3.7.5", "slack", 386),
                                                  ("thm-3.8.3", "kepf", 385)])
def test_families_of_the_other_regimes(claim: str, algorithm: str, size: int) -> None:
    fam = GRID_FAMILIES_3[claim][0]
    assert fam.algorithm == algorithm
    classes, counts = grid_classes_3(fam)
    assert len(classes) == size
    ev = grid_evidence_3(claim, fam, timeout=600, limit=1)
    assert ev["applicable"] == 1 and "exhaustive" not in ev
    assert ev["outcome"] in ("pass", "fail", "incomplete")


def test_an_agreement_run_cut_by_its_budget_is_incomplete() -> None:
    fam = OneAxisGrid("fsync", max_states=5, retry_states=None)
    classes, _ = grid_classes_3(fam)
    name, c = classes[2]                       # 1,628 states in full
    outcome, _, states, _ = chapter3._class_outcome(fam, name, c, None, 600.0)
    assert (outcome, states) == ("incomplete", 5)


def test_algoslack_deadlocks_on_a_balanced_i2_configuration_theorem_375_finding() -> None:
    # the finding of counterexamples/trace/check-slack-fsync-931ec57b-...: one robot per
    # half-plane, k = 2, no agreement (case 2(d)(ii)): neither circle can ever be saturated
    from kverify.check.decide import check_instance
    from kverify.check.outcome import HOLDS, VIOLATED
    from kverify.fileformat import load

    c = load("counterexamples/trace/thm-3.7.5-slack-i2-k2-deadlock.config.json")
    v = thesis_verdict(c)
    assert (str(v.cls), v.verdict, v.theorems) == ("I2", "solvable", ("3.7.5",))
    r = check_instance(c, "slack", "fsync", progress_measure=False)
    assert r.outcome == "counterexample"
    term = [n for n in r.statuses if n.startswith("termination")]
    assert term and r.statuses[term[0]] == VIOLATED
    assert r.statuses["no possible collision"] == HOLDS


@pytest.mark.slow   # 15-90 s: keeps .ci/run under 15 minutes; run with -m slow
def test_i3_move_reading_decides_the_surplus_livelock() -> None:
    # counterexamples/trace/check-surplus-fsync-94697607-...: both fixed points on the y-axis,
    # I3, k = 1, n = 3 > km: the default reading of case 3 leaves the symmetry unbroken
    from kverify.check.decide import check_instance
    from kverify.fileformat import load
    from kverify.readings import Readings

    c = load("counterexamples/trace/thm-3.6.2-surplus-i3-k1-livelock.config.json")
    assert str(thesis_verdict(c).cls) == "I3" and thesis_verdict(c).verdict == "solvable"
    default = check_instance(c, "surplus", "fsync", progress_measure=False)
    always = check_instance(c, "surplus", "fsync", progress_measure=False,
                            readings=Readings.parse(["agreement.i3-move=always"]))
    assert default.outcome == "counterexample"
    assert always.outcome == "verified" and always.bound.get("exhaustive")


@pytest.mark.slow   # 15-90 s: keeps .ci/run under 15 minutes; run with -m slow
def test_reading_contrast_of_the_surplus_finding() -> None:
    # the finding's instance under the other reading of case 3 is verified (FSYNC and SSYNC),
    # and under the reading it was found with the same check fails: the contrast decides
    from dataclasses import replace

    from kverify.proofs.chapter3 import CONTRASTS_3, contrast_evidence
    from kverify.proofs.checks import check_tag, checks_for

    rc = next(r for r in CONTRASTS_3 if r.claim == "thm-3.6.2")
    ev = contrast_evidence(rc, timeout=600)
    assert ev["outcome"] == "pass", ev["detail"]
    assert ev["readings"]["agreement.i3-move"] == "always"
    bad = contrast_evidence(replace(rc, reading="agreement.i3-move=as-2c",
                                    schedulers=("fsync",)), timeout=600)
    assert bad["outcome"] == "fail" and bad["refutes"] == "statement"
    assert bad["readings"]["agreement.i3-move"] == "as-2c"
    names = [c.name for c in checks_for("thm-3.6.2")]
    tagged = [check_tag(n) for n in names if "always" in n]
    assert len(tagged) == 3 and all(t == {"agreement.i3-move": "always"} for t in tagged)


def test_a_family_under_a_reading_runs_under_it() -> None:
    from kverify.proofs.chapter3 import GRID_FAMILIES_3

    fams = [f for f in GRID_FAMILIES_3["thm-3.6.2"] if f.readings]
    assert {f.scheduler for f in fams} == {"fsync", "ssync"}
    r = fams[0].parsed_readings()
    assert r is not None and dict(r.chosen) == {"agreement.i3-move": "always"}
    assert "--reading agreement.i3-move=always" in fams[0].command
    assert [f.parsed_readings() for f in GRID_FAMILIES_3["thm-3.5.10"]] == [None, None]


@pytest.mark.slow   # 15-90 s: keeps .ci/run under 15 minutes; run with -m slow
def test_a_family_on_two_processes_gives_the_serial_evidence(monkeypatch: pytest.MonkeyPatch
                                                             ) -> None:
    # kverify proofs --jobs 2: the explorations run on a process pool (check.batch.check_many),
    # the evidence is the serial one (same outcomes, states and rows, in the family's order)
    fam = GRID_FAMILIES_3["thm-3.5.10"][0]
    monkeypatch.setattr(chapter3, "_RUNS", {})
    serial = grid_evidence_3("thm-3.5.10", fam, timeout=600, limit=3)
    monkeypatch.setattr(chapter3, "_RUNS", {})
    pooled = grid_evidence_3("thm-3.5.10", fam, timeout=600, limit=3, jobs=2)
    assert len(chapter3._RUNS) == 3
    keep = ("outcome", "detail", "applicable", "grid_counts", "bound")
    assert {k: pooled[k] for k in keep} == {k: serial[k] for k in keep}
    assert serial["grid_counts"]["states"] > 0
    # the records are those of check_instance on the configurations themselves
    from kverify.check.decide import check_instance

    classes, _ = grid_classes_3(fam)
    for name, c in classes[:3]:
        direct = check_instance(c, "one-axis", "fsync", timeout=600, max_states=fam.max_states,
                                progress_measure=False)
        rec = chapter3._RUNS[(fam, name, False, 600)]
        assert (rec["outcome"], rec["states"]) == (direct.outcome, direct.states), name


def test_the_agreement_family_on_two_processes_gives_the_serial_evidence(
        monkeypatch: pytest.MonkeyPatch) -> None:
    fam = GRID_FAMILIES_3["lem-3.5.1"][0]
    monkeypatch.setattr(chapter3, "_RUNS", {})
    serial = grid_evidence_3("lem-3.5.1", fam, timeout=600, limit=2)
    monkeypatch.setattr(chapter3, "_RUNS", {})
    pooled = grid_evidence_3("lem-3.5.1", fam, timeout=600, limit=2, jobs=2)
    keep = ("outcome", "detail", "applicable", "grid_counts")
    assert {k: pooled[k] for k in keep} == {k: serial[k] for k in keep}
    assert serial["grid_counts"]["agreed_steps"] > 0


def test_proofs_budget_does_not_store_where_it_ran() -> None:
    from kverify.proofs.checks import Budget

    rec = Budget(jobs=2, dask="tcp://127.0.0.1:8786").stored()
    assert "jobs" not in rec and "dask" not in rec and rec["model_timeout"] == 60.0


def test_a_family_resumes_from_its_result_log(monkeypatch: pytest.MonkeyPatch, tmp_path) -> None:
    # kverify proofs --run logs each decided exploration (kverify.proofs.runlog); the next run
    # of the same code and budget takes them from the log and explores nothing again
    import kverify.check.decide as decide

    fam = GRID_FAMILIES_3["thm-3.5.10"][0]
    monkeypatch.setattr(chapter3, "_RUNS", {})
    monkeypatch.setattr(chapter3, "_LOGS", {})
    first = grid_evidence_3("thm-3.5.10", fam, timeout=600, limit=2, log_dir=str(tmp_path))
    logs = list(tmp_path.rglob("*.jsonl"))
    assert len(logs) == 1 and len(logs[0].read_text().splitlines()) == 2
    with open(logs[0], "a", encoding="utf-8") as fh:
        fh.write('{"name": "cut by a kill", "outc')            # a torn last line is ignored
    monkeypatch.setattr(chapter3, "_RUNS", {})
    monkeypatch.setattr(chapter3, "_LOGS", {})

    def no_exploration(*a, **k):  # type: ignore[no-untyped-def]
        raise AssertionError("explored again")

    monkeypatch.setattr(decide, "check_instance", no_exploration)
    again = grid_evidence_3("thm-3.5.10", fam, timeout=600, limit=2, log_dir=str(tmp_path))
    keep = ("outcome", "detail", "applicable", "grid_counts")
    assert {k: again[k] for k in keep} == {k: first[k] for k in keep}
    # another budget is another log: it explores
    monkeypatch.setattr(chapter3, "_RUNS", {})
    monkeypatch.setattr(chapter3, "_LOGS", {})
    with pytest.raises(AssertionError, match="explored again"):
        grid_evidence_3("thm-3.5.10", fam, timeout=500, limit=2, log_dir=str(tmp_path))


def test_a_class_stopped_by_its_state_bound_is_explored_again(monkeypatch: pytest.MonkeyPatch,
                                                              tmp_path) -> None:
    # OneAxisGrid.retry_states: a class left incomplete at max_states is explored again with the
    # larger bound; its record is then check_instance's at that bound, and the retry is logged
    # in its own result log (a resumed run explores nothing)
    import dataclasses

    import kverify.check.decide as decide
    from kverify.check.decide import check_instance

    base = GRID_FAMILIES_3["thm-3.5.10"][0]
    fam = dataclasses.replace(base, max_states=12, retry_states=5_000)
    never = dataclasses.replace(base, max_states=12, retry_states=None)
    classes, _ = grid_classes_3(base)
    monkeypatch.setattr(chapter3, "_RUNS", {})
    monkeypatch.setattr(chapter3, "_LOGS", {})
    ev = grid_evidence_3("thm-3.5.10", fam, timeout=600, limit=3, log_dir=str(tmp_path))
    stuck = grid_evidence_3("thm-3.5.10", never, timeout=600, limit=3)
    cut = stuck["grid_counts"]["incomplete"]
    assert cut >= 2 and stuck["grid_counts"]["retried"] == 0
    assert ev["grid_counts"]["retried"] == cut and ev["grid_counts"]["pass"] == 3
    assert "explored again with at most 5000" in ev["detail"]
    assert "explored again with at most 5000 states" in ev["bound"]
    for name, c in classes[:3]:
        rec = chapter3._record(fam, name, (), 600)
        if "retried" not in rec:
            assert rec["states"] < 12
            continue
        direct = check_instance(c, "one-axis", "fsync", timeout=2400, clock="cpu", max_states=5_000,
                                progress_measure=False)
        assert (rec["outcome"], rec["states"]) == (direct.outcome, direct.states), name
        assert direct.states > 12
    logs = sorted(len(p.read_text().splitlines()) for p in tmp_path.rglob("*.jsonl"))
    assert logs == [cut, 3]                  # the first explorations and the retries
    monkeypatch.setattr(chapter3, "_RUNS", {})
    monkeypatch.setattr(chapter3, "_LOGS", {})

    def no_exploration(*a, **k):  # type: ignore[no-untyped-def]
        raise AssertionError("explored again")

    monkeypatch.setattr(decide, "check_instance", no_exploration)
    again = grid_evidence_3("thm-3.5.10", fam, timeout=600, limit=3, log_dir=str(tmp_path))
    assert again["grid_counts"] == ev["grid_counts"] and again["detail"] == ev["detail"]


def test_a_lemma_property_left_undecided_beside_a_violation_is_explored_again(
        monkeypatch: pytest.MonkeyPatch) -> None:
    # AlgoSlack's c0.0-axis(2,1) (k = 2, FSYNC) livelocks: at 12 states the termination analysis
    # already finds a fair cycle on the explored part (merged outcome: counterexample), while
    # "solvability preserved" is still unknown. The class must be retried for Lemma 3.5.3's
    # property all the same (it holds on the whole graph of 1,628 states); the merged outcome
    # (decided: fail) keeps reading the first exploration, whatever ran before it.
    import dataclasses

    from kverify.check.outcome import HOLDS, UNKNOWN, VIOLATED

    base = OneAxisGrid("fsync", k=2, algorithm="slack")
    fam = dataclasses.replace(base, max_states=12, retry_states=5_000)
    classes, counts = grid_classes_3(base)
    name = classes[2][0]
    assert "c0.0-axis(2,1)" in name
    # the family's other classes cost up to a minute of CPU each: only this one is explored
    monkeypatch.setattr(chapter3, "grid_classes_3", lambda f: ([classes[2]], counts))
    monkeypatch.setattr(chapter3, "_RUNS", {})
    monkeypatch.setattr(chapter3, "_LOGS", {})
    merged_first = grid_evidence_3("thm-3.5.10", fam, timeout=600)
    first = chapter3._RUNS[(fam, name, False, 600)]
    assert first["outcome"] == "counterexample" and first["states"] == 12
    assert first["properties"]["solvability preserved"] == UNKNOWN
    assert first["properties"]["termination (every fair run reaches a final configuration)"] \
        == VIOLATED
    ev = grid_evidence_3("lem-3.5.3", fam, timeout=600)
    assert ev["outcome"] == "pass" and ev["grid_counts"]["retried"] == 1, ev["detail"]
    again = chapter3._RUNS[(fam, name, False, 600, "retry")]
    assert again["properties"]["solvability preserved"] == HOLDS and again["states"] == 1628
    assert f"{name}: pass (1628 states, explored again with at most 5000" in ev["detail"]
    merged_after = grid_evidence_3("thm-3.5.10", fam, timeout=600)
    keep = ("outcome", "detail", "grid_counts")
    assert {k: merged_after[k] for k in keep} == {k: merged_first[k] for k in keep}
    assert merged_first["outcome"] == "fail" and merged_first["grid_counts"]["retried"] == 0
