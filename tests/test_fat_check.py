"""Model checking AlgorithmFatRobot (kverify.check.fat_properties) on the small instances of Chapter 6, and
the Chapter 6 claims evidence (kverify.proofs.chapter6). Work is bounded by state counts."""

from __future__ import annotations

from kverify.check.fat_properties import FAT_PROPERTIES, check_fat
from kverify.check.instances import FAT
from kverify.geometry import pt
from kverify.numbers import Q
from kverify.proofs.chapter6 import CLAIM_PROPERTIES_6, FAMILIES, variant_readings
from kverify.readings import Readings


def test_unsafe_instance_places_the_pivot_and_terminates_fsync():
    r = check_fat(FAT["fat-unsafe-axis-k1"], "fsync", delta=Q(1), max_states=2000)
    assert r.outcome == "verified", r.reason
    assert r.states == 29 and r.states_without_reduction == 29
    for name in ("the pivot never moves once placed (Lemma 6.5.4)", "pivot placed (Lemma 6.5.4)",
                 "termination (Theorem 6.5.7)",
                 "no two disks overlap along any swept path (Lemma 6.5.6)"):
        assert r.statuses[name] == "holds"


def test_u4_never_final_normal_and_mirror_adversary():
    c = FAT["fat-u4-k1"]
    r = check_fat(c, "fsync", delta=Q(1), max_states=100)
    assert r.outcome == "counterexample"
    assert r.statuses["termination (Theorem 6.5.7)"] == "violated"
    assert "C(t) never in U4 (Lemmas 6.5.1, 6.5.2)" not in r.statuses   # hypothesis fails
    m = check_fat(c, "ssync", delta=Q(1), max_states=100, symmetric_adversary=True)
    assert m.statuses["no final configuration is reached"] == "holds"


def test_swept_disk_property_catches_a_collision():
    """Under fat.strip=destination a move may end on another disk (Figure 6.8's finding): the
    swept-disk property must see such a step on a small instance built for it."""
    from kverify.configuration import Configuration

    c = Configuration((pt(0, 3), pt(0, 0)), (pt(10, -10), pt(-10, -8)), 1, name="chain")
    bad = check_fat(c, "fsync", Readings().set("fat.strip", "destination"), delta=Q(1),
                    max_states=300, liveness=False, compare=False)
    good = check_fat(c, "fsync", delta=Q(1), max_states=300, liveness=False, compare=False)
    assert bad.statuses["no two disks overlap along any swept path (Lemma 6.5.6)"] == "violated"
    assert good.statuses["no two disks overlap along any swept path (Lemma 6.5.6)"] != "violated"


def test_chapter6_claim_map_is_consistent():
    names = set(FAT_PROPERTIES) | {"no final configuration is reached"}
    for claim, (family, props, partial) in CLAIM_PROPERTIES_6.items():
        assert family in FAMILIES and FAMILIES[family]
        assert set(props) <= names, claim
        for inst in FAMILIES[family]:
            assert inst.key in FAT
    assert "fat.strip=destination" in variant_readings()


def test_enumerate_with_spacing_cli(capsys):
    import json

    from kverify.cli import main

    code = main(["check", "--enumerate", "--grid", "3", "--robots", "2", "--fixed", "2", "--k",
                 "1", "--spacing", "2", "--model", "fat-one-axis", "--algorithm", "fat-robot",
                 "--scheduler", "fsync", "--delta", "1", "--limit", "2", "--jobs", "1",
                 "--no-write", "--no-progress", "--json"])
    out = json.loads(capsys.readouterr().out)
    assert code in (0, 1, 3)
    assert out["summary"]["instances"] == 2
    assert all(r["name"].endswith("-x2") for r in out["instances"])
    assert all(r["thesis"]["verdict"] == "solvable" for r in out["instances"])


def test_j2_livelock_depends_on_the_pool_reading():
    """fat.pool=all (C_i(t) contains every robot): two robots crossing the C2 line together are
    pushed down again, a fair cycle; fat.pool=own-half: verified."""
    c = FAT["fat-j2-pool-k1"]
    bad = check_fat(c, "fsync", delta=Q(1), max_states=300, compare=False)
    assert bad.statuses["termination (Theorem 6.5.7)"] == "violated"
    good = check_fat(c, "fsync", Readings().set("fat.pool", "own-half"), delta=Q(1),
                     max_states=300)
    assert good.outcome == "verified" and good.states == 5


# -- the flowcharts of Figures 6.6/6.7 and saturated circles (issue 15, item 1) ---------------
def test_flowchart_tables_cover_every_case_and_action():
    from kverify.algorithms.fat.flowcharts import FIGURE_6_6, FIGURE_6_7, SATURATED, successors

    assert {r.case for r in FIGURE_6_6} == {"1(a)", "1(b)", "1(c)", "1(d)"}
    assert {r.case for r in FIGURE_6_7} == {"2(a)", "2(b)", "2(c)", "2(d)"}
    assert {r.action for r in FIGURE_6_6} == {"downward", "to-beta", "circle-to-beta", "to-a_j"}
    assert SATURATED not in successors("1(a)")                  # the text's reading
    assert SATURATED in successors("1(a)", flowchart="landing")
    assert successors("1(d)") >= {"1(b)", SATURATED}


def test_flowchart_and_saturated_properties_hold_on_the_chain_instance():
    from kverify.check.fat_properties import FLOWCHART_MOVES, FLOWCHART_STEPS, SATURATED_KEEP

    r = check_fat(FAT["fat-j1-chain-k1"], "fsync", delta=Q(1), max_states=2000)
    assert r.outcome == "verified", r.reason
    for name in (FLOWCHART_MOVES, FLOWCHART_STEPS, SATURATED_KEEP):
        assert r.statuses[name] == "holds", name


def test_downward_landing_on_the_circle_is_missing_from_the_text_flowchart():
    """fat-j2-k1: a DownwardMovement of case 1(a) ends on C(f0, 1) and saturates it (k = 1);
    the transitions the text states have no 1(a) -> saturated (a finding under
    fat.flowchart=text, the transition exists under landing). Every other property keeps its
    own verdict (one counterexample per property)."""
    from kverify.check.fat_properties import FLOWCHART_STEPS

    text = check_fat(FAT["fat-j2-k1"], "fsync", delta=Q(1), max_states=2000)
    assert text.statuses[FLOWCHART_STEPS] == "violated"
    assert "1(a) -> saturated" in text.reason
    assert text.statuses["termination (Theorem 6.5.7)"] == "holds"
    assert text.states == 99
    landing = check_fat(FAT["fat-j2-k1"], "fsync", Readings().set("fat.flowchart", "landing"),
                        delta=Q(1), max_states=2000)
    assert landing.outcome == "verified", landing.reason


def test_flowchart_planted_violations_are_caught():
    from kverify.proofs.vacuity import run_planted

    names = ["case-a-minimum-rank", "figure-6.6-without-saturation", "A_i-empty"]
    rows = run_planted(names)
    assert sorted(r["planted"] for r in rows) == sorted(names)
    for r in rows:
        assert r["caught"], r


def test_view_caches_keep_the_verdicts_of_the_uncached_path(monkeypatch):
    """The per-view caches (robots on each circle, P_i, A_i, B_i, f_l) change no verdict: the
    ASYNC exploration of a small instance gives the same states and statuses with every cache
    disabled (the computation before the caches)."""
    from kverify.algorithms.fat.view import FatView

    fast = check_fat(FAT["fat-unsafe-axis-k1"], "async", delta=Q(1), max_states=3000,
                     compare=False)
    monkeypatch.setattr(FatView, "memo", property(lambda self: {}))
    monkeypatch.setattr(FatView, "on_circle_of", lambda self, j: tuple(
        i for i, r in enumerate(self.R) if self.on_circle(r, self.F[j])))
    monkeypatch.setattr(FatView, "saturated",
                        lambda self, j: len(self.on_circle_of(j)) >= self.k)
    slow = check_fat(FAT["fat-unsafe-axis-k1"], "async", delta=Q(1), max_states=3000,
                     compare=False)
    assert (fast.outcome, fast.states, fast.statuses) == (slow.outcome, slow.states,
                                                          slow.statuses)
    assert fast.outcome == "verified" and fast.states == 194


def test_a_lower_rank_saturated_circle_loses_its_robot_under_A_i_rank():
    """fat-n3-j1-k1 (n = 3): a robot stops on the top vertex of the lower-rank circle C(f2)
    and, not in A_1 under fat.A_i=rank, is pushed down again (docs/interpretations.md 6.4.3)."""
    from kverify.check.fat_properties import SATURATED_KEEP

    r = check_fat(FAT["fat-n3-j1-k1"], "fsync", delta=Q(1), max_states=2000, compare=False)
    assert r.statuses[SATURATED_KEEP] == "violated"
    assert "left the saturated circle C(f2, rho)" in r.reason
    assert r.statuses["termination (Theorem 6.5.7)"] == "holds" and r.states == 329


def test_enumerate_as_placed_spaced_for_disks_cli(capsys):
    """`kverify check --enumerate ... --spacing 4 --as-placed --model fat-one-axis`: the grid
    spaced by 2(rho + 1) = 4 (k = 1), so every instance is inside Chapter 6's model, each class
    once as placed (rational coordinates); the counterexample command names the model."""
    import json

    from kverify.cli import main
    from kverify.models.fat import preconditions

    code = main(["check", "--enumerate", "--grid", "3", "--robots", "2", "--fixed", "2", "--k",
                 "1", "--spacing", "4", "--as-placed", "--model", "fat-one-axis", "--algorithm",
                 "fat-robot", "--scheduler", "fsync", "--delta", "1", "--max-states", "2000",
                 "--limit", "2", "--jobs", "1", "--no-save", "--no-progress", "--json"])
    out = json.loads(capsys.readouterr().out)
    assert code in (0, 1, 3)
    assert out["summary"]["instances"] == 2
    assert all(r["name"].endswith("-as-placed-x4") for r in out["instances"])
    from kverify.enumerate.instances import enumerated_instances

    for _, c in enumerated_instances("square", 3, 2, 2, 1, orient=False, limit=5, spacing=4):
        assert preconditions(c) == []


def test_chapter6_evidence_reads_each_property_beside_a_flowchart_violation():
    """fat-j2-k1 violates the text flowchart (1(a) -> saturated), which is no claim: the claims
    reading Lemma 6.5.6's properties, termination and Theorem 6.5.7's merged outcome pass."""
    from kverify.proofs.chapter6 import _SAFE, _TERM, _outcome

    r = check_fat(FAT["fat-j2-k1"], "fsync", delta=Q(1), max_states=2000)
    assert r.outcome == "counterexample"
    assert _outcome(r, _SAFE)[0] == "pass"
    assert _outcome(r, (_TERM,))[0] == "pass"
    assert _outcome(r, ())[0] == "pass"


def test_lemma_6_5_6_touching_disks_collide_as_stated_and_not_under_the_always_guard():
    """The collision of PivotSelection case 3(i) (counterexamples/fat/*880e325e*) is a reading
    question: the free-path test as stated is skipped there; applied always, no disk overlaps
    (the robot then never moves, so Theorem 6.5.7 fails instead). Both checks carry their
    readings, so lem-6.5.6 is reading-dependent, not refuted."""
    from kverify.proofs.chapter6 import fat_evidence
    from kverify.proofs.claims import claims_path, load_claims
    from kverify.proofs.run_claims import _entry

    as_stated = fat_evidence("lem-6.5.6", 60.0, "fat-touching", ())
    always = fat_evidence("lem-6.5.6", 60.0, "fat-touching", ("fat.free-path-guard=always",))
    assert as_stated["outcome"] == "fail" and always["outcome"] == "pass"
    assert as_stated["readings"]["fat.free-path-guard"] == "as-stated"
    assert always["readings"]["fat.free-path-guard"] == "always"
    claim = {c.id: c for c in load_claims(claims_path(None))}["lem-6.5.6"]
    ev = [{"check": "a", "method": "modelcheck", **as_stated},
          {"check": "b", "method": "modelcheck", **always}]
    entry = _entry(claim, ev)
    assert entry["status"] == "reading-dependent"
    assert [c["fat.free-path-guard"] for c in entry["readings"]["fail"]] == ["as-stated"]
    assert [c["fat.free-path-guard"] for c in entry["readings"]["pass"]] == ["always"]


def test_pivot_properties_use_the_runs_reading_of_the_pivot_intersection():
    # kverify.check.fat_properties builds its pivot positions from the run's readings: under
    # fat.pivot-intersection=lower the robots place the pivot below the topmost F_y point, and
    # "pivot placed" / "the pivot never moves" look there (with a view without readings the
    # checker looked above f and reported a false livelock of "pivot placed")
    import kverify.check.fat_properties as fp

    c = FAT["fat-unsafe-k1"]
    top = max((f for f in c.fixed if f.x == 0), key=lambda f: f.y)
    for side, s in (("upper", 1), ("lower", -1)):
        rd = Readings.parse([f"fat.pivot-intersection={side}"])
        pos = fp._pivot_positions_global(c, rd)
        assert pos is not None and all((p.y > top.y) == (s > 0) for p in pos)
        r = check_fat(c, "fsync", rd, delta=Q(1), max_states=2000)
        assert r.outcome == "verified", (side, r.reason)
        for name in ("the pivot never moves once placed (Lemma 6.5.4)",
                     "pivot placed (Lemma 6.5.4)", "termination (Theorem 6.5.7)"):
            assert r.statuses[name] == "holds", (side, name)
        assert r.instance["readings"]["fat.pivot-intersection"] == side
