"""Chapter 6 grid families (kverify.proofs.chapter6): every class of the doubled 3 x 3 patch as
placed, inside the model, in the lemma's class; exhaustive evidence only when every class passes."""

from __future__ import annotations

from kverify.proofs import chapter6 as ch6
from kverify.proofs.run_claims import weight


def test_grid_families_partition_the_classes_of_the_grid():
    j12, c1 = ch6.grid_classes_6(ch6.FatGrid("J1 u J2", "fsync"))
    j3, c2 = ch6.grid_classes_6(ch6.FatGrid("J3 not U4", "fsync"))
    assert c1["classes"] == c2["classes"] == 87
    assert c1["outside-model"] == c2["outside-model"] == 43       # docs/modelcheck.md
    # the 44 classes inside the model: J1 u J2, J3 outside U4, and the one U4 class
    assert (len(j12), len(j3)) == (35, 8)
    assert not {n for n, _ in j12} & {n for n, _ in j3}


def test_grid_evidence_is_exhaustive_only_when_every_class_passes():
    fam = ch6.FatGrid("J3 not U4", "fsync")
    name = {"check": f"bounded-model-check[grid {fam.label}]", "method": "modelcheck"}
    ev = {**name, **ch6.grid_evidence_6("lem-6.5.2", fam, timeout=600)}
    assert ev["outcome"] == "pass" and ev["applicable"] == 8
    assert ev["exhaustive"].startswith("every class of grid-3x3")
    assert weight(ev, "lem-6.5.2") == (True, "")
    # an incomplete class (a state budget of 1) makes the evidence incomplete, without weight
    tiny = ch6.FatGrid("J3 not U4", "fsync", max_states=1, retry_states=None)
    ev = {**name, **ch6.grid_evidence_6("lem-6.5.2", tiny, timeout=600)}
    assert ev["outcome"] == "incomplete" and "exhaustive" not in ev
    assert weight(ev, "lem-6.5.2")[0] is False


def test_grid_checks_are_registered_for_the_lemmas_and_both_schedulers():
    from kverify.proofs.checks import checks_for

    names = {(claim, c.name) for claim in ("lem-6.5.1", "lem-6.5.2", "lem-6.5.4")
             for c in checks_for(claim)}
    for claim in ("lem-6.5.1", "lem-6.5.2", "lem-6.5.4"):
        for sched in ("fsync", "ssync"):
            assert any(cl == claim and n.startswith("bounded-model-check[grid ") and
                       n.endswith(f", {sched}]") for cl, n in names), (claim, sched)


def test_theorem_657_reads_the_lemmas_families_and_shares_their_explorations(monkeypatch):
    # thm-6.5.7 (the merged outcome) has the J1 u J2 and J3-not-U4 families of both schedulers;
    # a family explored for a lemma is not explored again for the theorem (same budget)
    import kverify.check.fat_properties as fp

    assert len(ch6.GRID_FAMILIES_6["thm-6.5.7"]) == 16           # 2 classes x 2 schedulers x 4 readings
    monkeypatch.setattr(ch6, "_GRID_RUNS", {})
    calls = []
    real = fp.check_fat

    def counted(*a, **k):  # type: ignore[no-untyped-def]
        calls.append(k.get("clock"))
        return real(*a, **k)

    monkeypatch.setattr(fp, "check_fat", counted)
    fam = ch6.FatGrid("J3 not U4", "fsync")
    lemma = ch6.grid_evidence_6("lem-6.5.2", fam, timeout=600)
    n = len(calls)
    theorem = ch6.grid_evidence_6("thm-6.5.7", fam, timeout=600)
    assert n == lemma["applicable"] == 8 and len(calls) == n      # no second exploration
    assert set(calls) == {"cpu"}                                  # CPU-second budgets
    assert theorem["applicable"] == 8
    # under the default fat.free-path-guard=as-stated one class collides (Lemma 6.5.6's finding,
    # which fat.free-path-guard=always avoids): the theorem's merged outcome fails there
    assert theorem["outcome"] == "fail" and "Lemma 6.5.6" in theorem["detail"]
    assert theorem["readings"]["fat.free-path-guard"] == "as-stated"


def test_the_j1_family_of_the_theorem_657_proposal_is_the_j1_part_of_the_lemma_family():
    # proofs/corrections.toml restricts Theorem 6.5.7 to J1; its check (fat-657-j1) runs the
    # J1 classes of the J1 u J2 family
    j1, counts = ch6.grid_classes_6(ch6.FatGrid("J1", "fsync"))
    both, _ = ch6.grid_classes_6(ch6.FatGrid("J1 u J2", "fsync"))
    assert len(j1) == 27 and len(both) == 35 and counts["classes"] == 87
    assert {n for n, _ in j1} < {n for n, _ in both}
    from kverify.proofs.corrections import CORRECTION_CHECKS

    assert "fat-657-j1" in CORRECTION_CHECKS


def test_a_class_stopped_by_its_state_bound_is_explored_again_once(monkeypatch):
    # FatGrid.retry_states (kverify.proofs.retry, as the Chapter 3 families): a class whose
    # exploration stops at max_states undecided is explored once more with the larger bound and
    # retry_factor times the CPU seconds; a retry that runs out too stays incomplete. The 8
    # classes of J3 not U4 under FSYNC have 8-25 states (c13.1: 11 states, a collision), so a
    # first bound of 12 stops 6 of them; work is bounded by these counts, not by time.
    import dataclasses

    import kverify.check.fat_properties as fp
    from kverify.numbers import Q
    from kverify.readings import Readings

    base = ch6.FatGrid("J3 not U4", "fsync", max_states=12)
    enough = dataclasses.replace(base, retry_states=100)
    short = dataclasses.replace(base, retry_states=20)
    never = dataclasses.replace(base, retry_states=None)
    calls: list[tuple[object, ...]] = []
    real = fp.check_fat

    def counted(*a, **k):  # type: ignore[no-untyped-def]
        calls.append((k["max_states"], k["timeout"], k["clock"]))
        return real(*a, **k)

    monkeypatch.setattr(ch6, "_GRID_RUNS", {})
    monkeypatch.setattr(ch6, "_GRID_RETRIES", {})
    monkeypatch.setattr(fp, "check_fat", counted)
    stuck = ch6.grid_evidence_6("lem-6.5.2", never, timeout=600)
    assert stuck["outcome"] == "incomplete" and "exhaustive" not in stuck
    assert stuck["grid_counts"]["incomplete"] == 6 and stuck["grid_counts"]["retried"] == 0
    assert "explored again" not in stuck["bound"] + stuck["detail"]
    assert calls == [(12, 600.0, "cpu")] * 8

    calls.clear()
    ev = ch6.grid_evidence_6("lem-6.5.2", enough, timeout=600)
    assert ev["outcome"] == "pass" and ev["exhaustive"].startswith("every class of grid-3x3")
    assert ev["grid_counts"]["retried"] == 6 and ev["grid_counts"]["pass"] == 8
    assert calls.count((12, 600.0, "cpu")) == 8 and calls.count((100, 2400.0, "cpu")) == 6
    assert "a class stopped at 12 states is explored again with at most 100 states and " \
        "2400 CPU s" in ev["bound"]
    assert "6 explored again beyond 12 states" in ev["detail"]
    assert ev["detail"].count(": pass (") == 5 and "explored again with at most 100" in ev["detail"]
    # the class's result is the retry's, equal to a direct run at the larger bound; the first
    # exploration is kept apart
    classes, _ = ch6.grid_classes_6(base)
    for name, c in classes:
        key = (enough, name, 600)
        first = ch6._GRID_RUNS[key]
        if key not in ch6._GRID_RETRIES:
            assert first.states < 12
            continue
        again, cpu = ch6._GRID_RETRIES[key]
        assert first.states == 12 and not first.bound["exhaustive"] and cpu >= 0
        direct = real(c, "fsync", Readings(), delta=Q(1), max_states=100, timeout=2400,
                      clock="cpu")
        assert again.states == direct.states > 12 and again.bound["exhaustive"], name

    calls.clear()
    cut = ch6.grid_evidence_6("lem-6.5.2", short, timeout=600)
    assert calls.count((20, 2400.0, "cpu")) == 6 and len(calls) == 14   # retried once, no more
    assert cut["outcome"] == "incomplete" and "exhaustive" not in cut
    assert cut["grid_counts"]["retried"] == 6
    assert (cut["grid_counts"]["pass"], cut["grid_counts"]["incomplete"]) == (5, 3)
    assert cut["detail"].count(": incomplete (20 states, explored again with at most 20") == 3
    assert weight({"check": "bounded-model-check[grid x]", "method": "modelcheck", **cut},
                  "lem-6.5.2")[0] is False


def test_a_class_cut_with_a_counterexample_of_another_property_is_explored_again(monkeypatch):
    # the search goes on after a violation (stop_on_first=False): class c13.1 (a collision,
    # Lemma 6.5.6) cut at 5 states has a counterexample outcome but leaves "C(t) never in U4"
    # undecided; it is retried like any class stopped at its state bound (so was c10.5 of the
    # J1 u J2 family: a fair cycle within its first 20,000 states, U4 undecided)
    monkeypatch.setattr(ch6, "_GRID_RUNS", {})
    monkeypatch.setattr(ch6, "_GRID_RETRIES", {})
    fam = ch6.FatGrid("J3 not U4", "fsync", max_states=5, retry_states=100)
    ev = ch6.grid_evidence_6("lem-6.5.2", fam, timeout=600)
    key = (fam, "square3-n2m2k1-c13.1-as-placed-x2", 600)
    first, (again, _) = ch6._GRID_RUNS[key], ch6._GRID_RETRIES[key]
    assert first.outcome == "counterexample" and first.states == 5
    assert first.statuses["C(t) never in U4 (Lemmas 6.5.1, 6.5.2)"] == "unknown"
    assert again.states == 11 and again.statuses["C(t) never in U4 (Lemmas 6.5.1, 6.5.2)"] == "holds"
    assert ev["outcome"] == "pass" and ev["grid_counts"]["retried"] == 8
