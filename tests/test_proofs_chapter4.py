"""Chapter 4 claims evidence (kverify/proofs/chapter4.py): readings in the registry's shape, an
undefined step of the text is a gap (with its passage), not a counterexample; the MovetoLine
progress properties on an unmutated run (their planted violations: tests/test_proofs_vacuity.py).
Every exploration here is bounded by a state count."""

import glob
import json
import os

import pytest

from kverify.check.instances import NO_AXIS
from kverify.check.no_axis_properties import G_PROPERTY, V_PROPERTY, check_no_axis
from kverify.configuration import Configuration
from kverify.engine.exact import decode
from kverify.geometry import pt
from kverify.numbers import Q
from kverify.proofs import chapter4
from kverify.proofs.claims import Claim
from kverify.proofs.run_claims import finding_evidence, status_of
from kverify.readings import Readings

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def test_evidence_readings_are_every_no_axis_reading_by_name():
    d = chapter4.default_readings()
    assert d["no-axis.D_j2"] == "second-farthest" and len(d) == 11
    assert d["no-axis.A1-members"] == "position"                 # Algorithm 4.1 lines 12, 28
    assert d["no-axis.area-Fc"] == "included" and d["no-axis.g-key"] == "line"
    assert d["no-axis.reached-circle"] == "any"                 # Definition 4.4.6 (ii)
    assert d["no-axis.x-at-r"] == "undefined"                  # the text (line 1397)
    assert chapter4.default_readings(("no-axis.D_j2=D",))["no-axis.D_j2"] == "D"


def test_reading_variants_are_registered_as_checks_of_their_own():
    added = []
    chapter4.register_checks(lambda claim, name, method, run: added.append((claim, name)))
    assert ("lem-4.4.2", "bounded-model-check[no-axis.D_j2=D]") in added
    assert ("lem-4.4.2", "bounded-model-check") in added


def test_x_equals_r_i_is_an_undefined_step_with_its_passage():
    # the last configuration of the grid-2 enumeration livelock (square2-n2m2k1-c0.0-axis(0,1))
    hits = chapter4.undefined_steps_at((pt(Q(2, 3), 0), pt(1, Q(1, 2))), (pt(1, 0), pt(1, 1)), 1,
                                       Readings())
    assert [h["robot"] for h in hits] == [1]
    assert hits[0]["line"] == 1397 and "perpendicular to L" in hits[0]["passage"]


def test_a_robot_with_a_movement_is_no_undefined_step():
    c = NO_AXIS["na-p5-k1"]
    assert chapter4.undefined_steps_at(c.robots, c.fixed, c.k, Readings()) == []


def test_every_annotated_finding_ends_in_its_undefined_step():
    seen = 0
    for f in sorted(glob.glob(os.path.join(ROOT, "counterexamples", "trace", "*.json"))):
        if f.endswith((".trace.json", ".config.json")):
            continue
        with open(f, encoding="utf-8") as fh:
            meta = json.load(fh)
        if "undefined_step" not in meta:
            continue
        with open(f[:-5] + ".trace.json", encoding="utf-8") as fh:
            t = json.load(fh)
        pos = [pt(decode(a), decode(b)) for a, b in t["config"]["robots"]]
        for e in t["events"]:
            if e["kind"] == "move":
                pos[e["robot"]] = pt(decode(e["pos"][0]), decode(e["pos"][1]))
        fixed = tuple(pt(decode(a), decode(b)) for a, b in t["config"]["fixed"])
        hits = chapter4.undefined_steps_at(tuple(pos), fixed, t["config"]["k"],
                                           Readings.from_dict(t.get("readings") or {}))
        assert any(h["robot"] == meta["undefined_step"]["robot"]
                   and h["line"] == meta["undefined_step"]["line"] for h in hits), f
        seen += 1
    assert seen >= 5


def test_an_undefined_step_finding_is_gap_evidence_not_a_refutation():
    ev = finding_evidence(ROOT).get("thm-4.5.4", [])
    gaps = [e for e in ev if e["outcome"] == "gap"]
    assert len(gaps) >= 5 and all("refutes" not in e and e["gap"]["line"] == 1397 for e in gaps)
    claim = Claim("thm-4.5.4", "t", "s")
    assert status_of(claim, [{"outcome": "incomplete"}] + gaps) == "gap"


def test_reading_dependent_failure_is_not_a_refutation():
    claim = Claim("lem-4.4.2", "t", "s")
    ev = [{"outcome": "fail", "readings": chapter4.default_readings()},
          {"outcome": "incomplete", "readings": chapter4.default_readings(("no-axis.D_j2=D",))}]
    assert status_of(claim, ev) == "reading-dependent"


def test_gap_outcome_quotes_the_passage_on_a_real_run():
    """na-p5-k1: the surplus robot walks to x = F_c and stays there (Section 4.4.2.4 has no
    movement for r_i = x): termination is violated, and the row is a gap, not a fail."""
    run = chapter4.NoAxisRun("na-p5-k1", "fsync")
    res = check_no_axis(NO_AXIS["na-p5-k1"], "fsync", max_states=30)
    o, why, gap = chapter4._outcome(res, run, (chapter4._TERM,))
    assert o == "gap", why
    assert gap["line"] == 1397 and gap["instance"] == run.label


@pytest.mark.parametrize("key", ["na-p5-k1"])
def test_progress_properties_hold_on_the_unmutated_algorithm(key):
    r = check_no_axis(NO_AXIS[key], "fsync", max_states=12, liveness=False)
    for p in (G_PROPERTY, V_PROPERTY, "Table 4.3 (AlgorithmNoAxis transitions)"):
        assert r.statuses[p] != "violated", (p, r.counterexamples)


def test_table_41_unmutated_under_d_j2_d_within_the_planted_budget():
    r = check_no_axis(NO_AXIS["na-sb-p1-k1"], "fsync", max_states=6, liveness=False,
                      readings=Readings.parse(["no-axis.D_j2=D"]))
    assert r.statuses["Table 4.1 (SymmetryBreaking transitions)"] != "violated"


def test_g_measure_of_a_ray_that_misses_the_line_is_the_distance_to_x():
    from kverify.algorithms.no_axis.common import Scene
    from kverify.check.no_axis_properties import g_of

    c = Configuration((pt(4, Q(8, 3)), pt(6, 7)), (pt(-4, 0), pt(4, 0)), 1)
    sc = Scene(c, 1, Readings())
    d = pt(-1, 0)                                     # a half-line from F_c = (0, 0)
    assert g_of(sc, pt(6, 7), pt(0, 0), d) == 85      # the ray meets it at F_c
    assert g_of(sc, pt(6, 7), pt(7, 7), d) == 85      # misses it: |x - r|^2, x = F_c


def test_safety_rows_pass_on_an_exhaustive_graph_whose_termination_fails():
    """na-p5-k1 with delta = 1: the whole graph (35 states) is explored and termination fails
    by the x = r_i gap; ``solvability preserved`` holds on every state, so its row is pass
    (before: incomplete, the outcome being a counterexample of another property)."""
    from kverify.numbers import Q

    run = chapter4.NoAxisRun("na-p5-k1", "fsync", delta="1")
    res = check_no_axis(NO_AXIS["na-p5-k1"], "fsync", delta=Q(1), max_states=200)
    assert res.frontier == 0 and res.statuses[chapter4._SOLV] == "holds"
    assert chapter4._outcome(res, run, (chapter4._SOLV,))[0] == "pass"
    assert chapter4._outcome(res, run, (chapter4._TERM,))[0] == "gap"
    cut = check_no_axis(NO_AXIS["na-p5-k1"], "fsync", delta=Q(1), max_states=10)
    assert chapter4._outcome(cut, run, (chapter4._SOLV,))[0] == "incomplete"


# --- grid families (every congruence class of a small grid; fifth session) -------------------

def test_grid_classes_of_the_3x3_grid_with_two_robots_and_two_fixed_points():
    fam = chapter4.GRID_FAMILIES["lem-4.5.3"][0]
    cl = chapter4.grid_classes(fam)
    assert len(cl) == 87                                      # kverify enumerate, as placed
    assert sum(1 for *_x, inside in cl if inside == "yes") == 78
    assert sum(1 for *_x, inside in cl if inside == "unsolvable") == 9
    p12 = chapter4.grid_classes(chapter4.GRID_FAMILIES["lem-4.4.3"][0])
    assert sum(1 for *_x, inside in p12 if inside == "yes") == 6


def test_grid_evidence_is_exhaustive_only_when_every_class_is_decided():
    fam = chapter4.GRID_FAMILIES["lem-4.5.2"][0]              # FCHIR, 8 classes, <= 6 states
    e = chapter4.grid_evidence("lem-4.5.2", fam, 120)
    assert e["outcome"] == "pass" and e["counts"]["pass"] == 8 == e["applicable"]
    assert "8 of 89" in e["exhaustive"] and "FCHIR" in e["bound"]
    assert e["readings"]["no-axis.D_j2"] == "second-farthest"
    from dataclasses import replace

    cut = chapter4.grid_evidence("lem-4.5.2", replace(fam, max_states=2), 120)
    assert cut["outcome"] == "incomplete" and "exhaustive" not in cut
    assert cut["counts"]["incomplete"] >= 1
    stopped = chapter4.grid_evidence("lem-4.5.2", fam, 120, time_limit=-1)
    assert stopped["outcome"] == "incomplete" and stopped["counts"]["not run"] == 8


def test_grid_evidence_weight_and_registration():
    from kverify.proofs.run_claims import weight

    added = []
    chapter4.register_checks(lambda claim, name, method, run: added.append((claim, name)))
    assert ("lem-4.5.2", "bounded-model-check[grid-3x3 n=4 m=4 k=1 FCHIR fsync delta=8]") \
        in added
    e = {"check": "bounded-model-check[grid-3x3 n=4 m=4 k=1 FCHIR fsync delta=8]",
         "outcome": "pass", "exhaustive": "every class of the family (8 of 89 classes)"}
    assert weight(e, "lem-4.5.2")[0]
    assert not weight({**e, "outcome": "incomplete"}, "lem-4.5.2")[0]


def test_p5_instance_where_movetoline_completes_is_verified():
    r = check_no_axis(NO_AXIS["na-p5-mtl-k1"], "fsync", delta=Q(1), max_states=100)
    assert r.outcome.name == "verified" and r.states == 15
    assert r.statuses[G_PROPERTY] == "holds" and r.statuses[V_PROPERTY] == "holds"
    runs = [x.label for x in chapter4.CH4_INSTANCES["mtl-solv"]]
    assert "na-p5-mtl-k1/no-axis/async(delta=1)" in runs
    assert not any("async" in x.label for x in chapter4.CH4_INSTANCES["mtl"])   # 4.4.11/12


# --- MovetoLine grid families (Lemmas 4.4.11/4.4.12; sixth session) -------------------------

def _mtl_family(claim, label_part):
    fams = [f for f in chapter4.GRID_FAMILIES[claim] if f.label.endswith(label_part)]
    assert len(fams) == 1, [f.label for f in chapter4.GRID_FAMILIES[claim]]
    return fams[0]


def test_p4_family_judges_lemma_4_4_11_only_with_non_rigid_moves():
    # delta = 1/2: every FCHIR class of the 3x3 grid decided (<= 47 states each), g_i judged
    # on the 4 classes whose runs reach P4; delta = 8: every move rigid, g_i judged nowhere
    fam = _mtl_family("lem-4.4.11", "FCHIR-P4 fsync delta=1/2")
    e = chapter4.grid_evidence("lem-4.4.11", fam, 300)
    assert e["outcome"] == "pass" and e["counts"]["pass"] == 8 == e["applicable"]
    assert e["exercised"] == 4 and "8 of 89" in e["exhaustive"]
    rigid = chapter4.grid_evidence("lem-4.4.11", _mtl_family("lem-4.4.11",
                                                             "FCHIR-P4 fsync delta=8"), 300)
    assert rigid["outcome"] == "pass" and rigid["exercised"] == 0
    assert "exhaustive" not in rigid and "vacuous" in rigid
    from kverify.proofs.run_claims import weight

    e["check"] = f"bounded-model-check[{fam.label}]"
    rigid["check"] = "bounded-model-check[grid-3x3 n=4 m=4 k=1 FCHIR-P4 fsync delta=8]"
    assert weight(e, "lem-4.4.11")[0], weight(e, "lem-4.4.11")
    assert not weight(rigid, "lem-4.4.11")[0]


def test_w2_family_of_lemma_4_4_12_depends_on_the_n1_reading():
    fam = _mtl_family("lem-4.4.12", "FMULT-P4vP5 fsync delta=8")
    assert not fam.readings
    e = chapter4.grid_evidence("lem-4.4.12", fam, 300)
    assert e["outcome"] == "fail" and e["counts"]["fail"] == 1 and e["applicable"] == 32
    assert "square4-n2m2k1-c8.32" in e["detail"] and "N_1 of wedge" in e["detail"]
    assert e["readings"]["no-axis.N1-count"] == "surplus-robots"
    assert e["refutes"] == "argument" and "line 1498" in e["detail"]
    ex = chapter4.grid_evidence("lem-4.4.12", _mtl_family(
        "lem-4.4.12", "FMULT-P4vP5 fsync delta=8 [no-axis.N1-count=excess]"), 300)
    assert ex["outcome"] == "pass" and ex["readings"]["no-axis.N1-count"] == "excess"
    assert ex["exercised"] >= 29 and "exhaustive" in ex


def test_m4_onto_a_saturated_circle_grows_n1_under_the_default_reading():
    # class c8.32 of the 4x4 grid: r1 on C(f_0, sqrt 2), r0 inside it moves onto it by m4(i)
    c = Configuration((pt(0, 1), pt(1, 1)), (pt(0, 0), pt(3, 3)), 1)
    d = check_no_axis(c, "fsync", delta=Q(8), max_states=50)
    assert d.statuses[V_PROPERTY] == "violated" and d.states == 3
    assert any("grew from 1 to 2" in x.reason for x in d.counterexamples
               if x.property == V_PROPERTY)
    ex = check_no_axis(c, "fsync", delta=Q(8), max_states=50,
                       readings=Readings.parse(["no-axis.N1-count=excess"]))
    assert ex.statuses[V_PROPERTY] == "holds" and ex.model.mtl_judged[V_PROPERTY] >= 1
    f = os.path.join(ROOT, "counterexamples", "trace",
                     "check-no-axis-no-axis-fsync-f71a5861-transition-movetoline-v-k.json")
    meta = json.load(open(f))
    assert meta["claim"] == "lem-4.4.12"
    assert meta["readings"] == {"no-axis.N1-count": "surplus-robots"}


def test_theorem_431_negative_controls_are_decided_with_delta_2():
    # the mirror-symmetric adversary keeps R u F symmetric and never final; with delta = 2
    # the graphs are whole (na-thm431-k1 with delta = 1 or 1/10 stops at the budget)
    for key, states in (("na-thm431-k1", 5), ("na-thm431-far-k1", 22)):
        r = check_no_axis(NO_AXIS[key], symmetric_adversary=True, delta=Q(2), max_states=200)
        assert r.outcome.name == "verified" and r.states == states, key
        assert r.statuses["configuration stays symmetric about the axis"] == "holds"
        assert r.statuses["no final configuration is reached"] == "holds"
    runs = [x.label for x in chapter4.CH4_INSTANCES["negative-rational"]]
    assert "na-thm431-sb-k1/no-axis/mirror(delta=2)" in runs and len(runs) == 6
    added = []
    chapter4.register_checks(lambda claim, name, method, run: added.append((claim, name)))
    assert ("thm-4.3.1", "bounded-model-check[mirror delta=2,5]") in added
    assert ("thm-4.3.1", "bounded-model-check") in added          # the undecided runs stay


def test_m4_destination_nearer_than_delta_breaks_the_w2_form_of_lemma_4_4_11():
    # class c1.2 of the 3x3 grid: r1 is stopped after delta = 1 on its way to q on the
    # saturated circle, then reaches q (nearer than delta): g_i drops by less than delta
    c = Configuration((pt(0, 0), pt(0, 1)), (pt(1, 0), pt(2, 0)), 1)
    r = check_no_axis(c, "fsync", delta=Q(1), max_states=50)
    assert r.states == 7 and r.statuses[G_PROPERTY] == "violated"
    why = [x.reason for x in r.counterexamples if x.property == G_PROPERTY]
    assert why and "17/4 - sqrt(13)" in why[0] and "13/36" in why[0]
    rigid = check_no_axis(c, "fsync", delta=Q(8), max_states=50)   # rigid: (0, 1) -> q, 1.2 < 8
    assert rigid.statuses[G_PROPERTY] == "violated"
    assert any("g_i(t)^2 = 13/4" in x.reason for x in rigid.counterexamples
               if x.property == G_PROPERTY)
    f = os.path.join(ROOT, "counterexamples", "trace",
                     "check-no-axis-no-axis-fsync-b916c9fd-transition-movetoline-g-i-t.json")
    assert json.load(open(f))["claim"] == "lem-4.4.11"


def test_lemma_4_4_12_in_p4_depends_on_the_n1_reading():
    c = NO_AXIS["na-p4-m4-k1"]                       # FCHIR, P4 at t = 0, candidate in c1
    d = check_no_axis(c, "fsync", delta=Q(8), max_states=50)
    assert d.states == 3 and d.statuses[V_PROPERTY] == "violated"
    assert any("grew from 1 to 2 (P4)" in x.reason for x in d.counterexamples
               if x.property == V_PROPERTY)
    ex = check_no_axis(c, "fsync", delta=Q(8), max_states=50,
                       readings=Readings.parse(["no-axis.N1-count=excess"]))
    assert ex.statuses[V_PROPERTY] == "holds" and ex.model.mtl_judged[V_PROPERTY] >= 1
    f = os.path.join(ROOT, "counterexamples", "trace",
                     "check-no-axis-no-axis-fsync-a6a245af-transition-movetoline-v-k.json")
    meta = json.load(open(f))
    assert meta["claim"] == "lem-4.4.12" and meta["readings"] == {
        "no-axis.N1-count": "surplus-robots"}


def test_lemma_4_4_11_in_p4_fails_when_the_destination_is_nearer_than_delta():
    c = NO_AXIS["na-p4-near-k1"]                     # FCHIR, P4 at t = 0, candidate in c1
    r = check_no_axis(c, "fsync", delta=Q(8), max_states=50)
    assert r.statuses[G_PROPERTY] == "violated"
    assert any("g_i(t)^2 = 305/4" in x.reason and "(P4)" in x.reason
               for x in r.counterexamples if x.property == G_PROPERTY)
    f = os.path.join(ROOT, "counterexamples", "trace",
                     "check-no-axis-no-axis-fsync-b7236457-transition-movetoline-g-i-t.json")
    assert json.load(open(f))["claim"] == "lem-4.4.11"


# --- Lemma 4.4.13: MovetoLine ends (seventh session) -----------------------------------------

def test_lemma_4_4_13_property_is_read_from_c0_in_p4_or_p5_only():
    from kverify.check.no_axis_properties import X_PROPERTY

    assert X_PROPERTY == chapter4._X
    done = check_no_axis(NO_AXIS["na-p5-mtl-k1"], "fsync", delta=Q(1), max_states=100)
    assert done.statuses[X_PROPERTY] == "holds"              # P5 -> final in 15 states
    stuck = check_no_axis(NO_AXIS["na-p4-m4-k1"], "fsync", delta=Q(8), max_states=50)
    assert stuck.statuses[X_PROPERTY] == "violated"          # stays in P4: x = r_i
    g = chapter4.gap_in(stuck, NO_AXIS["na-p4-m4-k1"], (), X_PROPERTY, "na-p4-m4-k1")
    assert g is not None and g["line"] == 1397
    other = check_no_axis(NO_AXIS["na-fmult-p11-k1"], "fsync", delta=Q(1), max_states=100)
    assert X_PROPERTY not in other.statuses                  # C(0) in P11: no hypothesis
    assert X_PROPERTY not in chapter4._names(other, chapter4._ALL_BUT_TABLES)


def test_lemma_4_4_13_grid_family_separates_leaving_p45_from_termination():
    fams = chapter4.GRID_FAMILIES["lem-4.4.13"]
    assert len(fams) == 8 and all(f.properties == (chapter4._X,) for f in fams)
    assert sum(1 for f in fams if f.points == "fchir3x3-rho") == 4     # the P4-start families
    fam = _mtl_family("lem-4.4.13", "FMULT-P4vP5 fsync delta=8")
    e = chapter4.grid_evidence("lem-4.4.13", fam, 300)
    assert e["applicable"] == 32 and e["counts"]["fail"] == 0
    assert e["counts"]["pass"] == 16 and e["counts"]["gap"] == 16 and e["outcome"] == "gap"
    assert e["gap"]["line"] == 1397
    # 13 classes leave P5 into SymmetryBreaking and then stop in m2 (line 1256): the lemma
    # holds there although the whole algorithm does not terminate
    assert e["termination"]["gap (line 1256)"] == 13
    added = []
    chapter4.register_checks(lambda claim, name, method, run: added.append((claim, name)))
    assert ("lem-4.4.13", f"bounded-model-check[{fam.label}]") in added
    assert ("lem-4.4.13", "bounded-model-check[C(0) in P4 v P5 delta=1,8]") in added
    from kverify.proofs.vacuity import uncovered

    assert chapter4.check_properties("lem-4.4.13", f"bounded-model-check[{fam.label}]") == (
        chapter4._X,)
    assert uncovered("lem-4.4.13", f"bounded-model-check[{fam.label}]") == []


def test_lemma_4_4_11_on_c1_5_depends_on_the_reading_of_an_undefined_g():
    # class c1.5 of the 3x3 grid: m_4(ii) sends the candidate towards z on the saturated
    # circle; the ray r_i z misses both destination half-lines (p_1(t) undefined)
    c = Configuration((pt(0, 0), pt(0, 1)), (pt(1, 1), pt(1, 2)), 1)
    d = check_no_axis(c, "fsync", delta=Q(1), max_states=50)
    assert d.states == 7 and d.statuses[G_PROPERTY] == "violated"
    assert any("g_i(t)^2 = 13/4" in x.reason for x in d.counterexamples
               if x.property == G_PROPERTY)
    nj = check_no_axis(c, "fsync", delta=Q(1), max_states=50,
                       readings=Readings.parse(["no-axis.g-miss=not-judged"]))
    assert nj.statuses[G_PROPERTY] == "holds" and nj.states == 7
    # the reading-independent finding stays: c1.2 (a destination nearer than delta)
    c12 = Configuration((pt(0, 0), pt(0, 1)), (pt(1, 0), pt(2, 0)), 1)
    assert check_no_axis(c12, "fsync", delta=Q(1), max_states=50, readings=Readings.parse(
        ["no-axis.g-miss=not-judged"])).statuses[G_PROPERTY] == "violated"
    f = os.path.join(ROOT, "counterexamples", "trace",
                     "check-no-axis-no-axis-fsync-79c20838-transition-movetoline-g-i-t.json")
    meta = json.load(open(f))
    assert meta["claim"] == "lem-4.4.11"
    assert meta["readings"] == {"no-axis.g-miss": "distance-to-x"}
    labels = [x.label for x in chapter4.GRID_FAMILIES["lem-4.4.11"]]
    assert "grid-3x3 n=2 m=2 k=1 FMULT-notSB fsync delta=1 [no-axis.g-miss=not-judged]" in labels


def test_g_of_a_ray_that_misses_the_line_is_none_when_not_judged():
    from kverify.algorithms.no_axis.common import Scene
    from kverify.check.no_axis_properties import g_of, line_destinations, mtl_candidates

    c = Configuration((pt(0, 0), pt(Q(2, 3), 1)), (pt(1, 1), pt(1, 2)), 1)   # c1.5 at t = 1
    for rd, want in (([], Q(13, 4)), (["no-axis.g-miss=not-judged"], None)):
        sc = Scene(c, 0, Readings.parse(rd))
        (_w, cand, d, _n), *_ = mtl_candidates(sc)
        z = line_destinations(sc, cand, d)[0]                  # m_4(ii)'s z
        assert g_of(sc, c.robots[cand], z, d) == want, rd


def test_the_fchir_shapes_are_the_fchir_fixed_sets_of_the_3x3_grid_up_to_congruence():
    """FCHIR_SHAPES_3X3 (the P4-start placement space): every FCHIR set of 4 points of the
    3x3 grid is one of the two shapes under a symmetry of the square and a translation, and
    both occur."""
    import itertools

    from kverify.symmetry.notions import f_partition

    pts = [(a, b) for a in range(3) for b in range(3)]
    maps = [lambda x, y: (x, y), lambda x, y: (-y, x), lambda x, y: (-x, -y),
            lambda x, y: (y, -x), lambda x, y: (x, -y), lambda x, y: (y, x),
            lambda x, y: (-x, y), lambda x, y: (-y, -x)]

    def norm(s):
        mx, my = min(x for x, _ in s), min(y for _, y in s)
        return tuple(sorted((x - mx, y - my) for x, y in s))

    shapes = {norm(s): tag for tag, s in chapter4.FCHIR_SHAPES_3X3}
    seen = set()
    for fs in itertools.combinations(pts, 4):
        c = Configuration((pt(5, 5),), tuple(pt(a, b) for a, b in fs), 1)
        if str(f_partition(c).value if hasattr(f_partition(c), "value")
               else f_partition(c)) != "FCHIR":
            continue
        tags = {shapes.get(norm([m(x, y) for x, y in fs])) for m in maps} - {None}
        assert len(tags) == 1, fs
        seen |= tags
    assert seen == {"a", "b"}


def test_the_p4_start_space_has_classes_in_p4_at_t0():
    """The placement space fchir3x3-rho: 980 classes, 294 of them in ¬P7 ∧ P4 at t = 0 (the
    P4-start families of Lemmas 4.4.11-4.4.13); the 3x3 patch has none."""
    fam = next(f for f in chapter4.GRID_FAMILIES["lem-4.4.13"] if f.points)
    rows = chapter4.grid_classes(fam)
    assert len(rows) == 980
    members = [c for _n, c, _v, inside in rows if inside == "yes"]
    assert len(members) == 294
    assert fam.label.startswith("fchir3x3-rho n=4 m=4 k=1 FCHIR-P4-start")
    labels = {f.label for f in chapter4.GRID_FAMILIES["lem-4.4.11"] if f.points}
    assert any("[no-axis.g-miss=not-judged]" in x for x in labels) and len(labels) == 8
    assert {f.delta for f in chapter4.GRID_FAMILIES["lem-4.4.11"] if f.points} == {"8", "1"}
    v12 = {(f.delta, f.readings) for f in chapter4.GRID_FAMILIES["lem-4.4.12"] if f.points}
    assert {(d, r) for d in ("8", "1") for r in ((), ("no-axis.g-miss=not-judged",),
                                                 ("no-axis.N1-count=excess",))} == v12


def test_lemma_4_4_11_corrected_progress_excepts_reached_destinations_and_missing_p1():
    """The corrected measure (G_CORRECTED) holds where the printed one fails for the two
    reasons the corrections name: na-p4-near-k1 (a destination nearer than delta = 8) and
    class c1.5 under distance-to-x (p_1(t) does not exist), and is judged on some step."""
    from kverify.check.no_axis_properties import G_CORRECTED

    r = check_no_axis(NO_AXIS["na-p4-near-k1"], "fsync", delta=Q(1), max_states=200)
    assert r.statuses[G_PROPERTY] == "violated" and r.statuses[G_CORRECTED] == "holds"
    assert r.model.mtl_judged[G_CORRECTED] > 0
    c15 = Configuration((pt(0, 0), pt(0, 1)), (pt(1, 1), pt(1, 2)), 1)
    r = check_no_axis(c15, "fsync", delta=Q(1), max_states=50)
    assert r.statuses[G_PROPERTY] == "violated" and r.statuses[G_CORRECTED] == "holds"
    assert G_CORRECTED not in chapter4._names(r, ("*",))       # never read by Theorem 4.5.4


def test_mirror_induction_proves_the_negative_control_for_every_delta():
    """Theorem 4.3.1's negative control as an induction: hypothesis, goal lemma (on is_final
    itself) and the step identity, the latter on the first 3 states of the mirror graph."""
    r = chapter4.mirror_induction("na-thm431-k1", "1", max_states=3, timeout=600)
    assert r["outcome"] == "pass", r
    assert "pointwise" in r["parts"]["hypothesis"] and r["states"] == 3
    assert r["parts"]["goal"].startswith("holds") and r["final"] == 0


def test_mirror_induction_step_fails_with_unmirrored_frames(monkeypatch):
    """Vacuity of the step: if the partner robot took the same frame instead of the mirrored
    one, the snapshots and destinations differ and the check fails."""
    from kverify.check.mirror import MirrorAdversary

    monkeypatch.setattr(MirrorAdversary, "_partner_frame", lambda self, frame: frame)
    r = chapter4.mirror_induction("na-thm431-k1", "1", max_states=2, timeout=600)
    assert r["outcome"] == "fail" and r["parts"]["step"].startswith("fails"), r


@pytest.mark.parametrize("variant", chapter4.SHADOWS)
def test_a_shadow_reading_gives_the_run_under_that_reading(variant):
    """A grid family under a checker-only reading reads the measures evaluated under it on the
    default-readings exploration (chapter4._ShadowView): the same statuses and exercise counts
    as an exploration under the reading itself (class c1.5, where g-miss matters, and
    na-p4-m4-k1, where N1-count does)."""
    from kverify.check.no_axis_properties import G_CORRECTED, shadow_suffix

    c15 = Configuration((pt(0, 0), pt(0, 1)), (pt(1, 1), pt(1, 2)), 1)
    for c, d in ((c15, Q(1)), (NO_AXIS["na-p4-m4-k1"], Q(1))):
        own = check_no_axis(c, "fsync", delta=d, max_states=100,
                            readings=Readings.parse(list(variant)))
        both = check_no_axis(c, "fsync", delta=d, max_states=100, shadows=chapter4.SHADOWS)
        view = chapter4._ShadowView(both, shadow_suffix(variant))
        for p in (G_PROPERTY, V_PROPERTY, G_CORRECTED):
            assert view.statuses[p] == own.statuses[p], (variant, p)
            assert view.model.mtl_judged[p] == own.model.mtl_judged[p], (variant, p)
        assert {x.property for x in view.counterexamples} == {
            x.property for x in own.counterexamples}
        assert both.statuses[G_PROPERTY] == check_no_axis(
            c, "fsync", delta=d, max_states=100).statuses[G_PROPERTY]


def test_budget_note_names_what_stopped_an_exploration():
    from types import SimpleNamespace as NS

    from kverify.check.outcome import Incomplete

    assert chapter4.budget_note(NS(outcome=Incomplete("timeout", 89), states=89, frontier=4)) \
        == " (timeout after 89 states, 4 unexplored)"
    cut = NS(outcome=NS(name="counterexample"), states=562, frontier=30)
    assert chapter4.budget_note(cut) == " (a budget ran out after 562 states, 30 unexplored)"
    assert chapter4.budget_note(NS(outcome=NS(name="verified"), states=5, frontier=0)) == ""


# -- the P8 deadlock of the P4-start classes (issue 13, ninth session) ----------------------------
_C527 = "fchir3x3-rho-a-n4k1-c527"


def _p4_class(name):
    return dict(chapter4.fchir_rho_classes(4, 1))[name]


def test_p4_start_class_deadlocks_in_p8_with_no_undefined_step():
    """fchir3x3-rho-a-n4k1-c527 (FSYNC, delta = 8): m_4(i) puts the free robot (6, 6) on the
    saturated circle C((6, 3), 1) at (6, 4), still in the upper wedge; P4 ends, P8's A1 runs in
    the lower wedge with the single robot (5, 3) and nobody moves. Termination is violated with
    no undefined step of the text (a counterexample, not a gap), under either value of the
    algorithm's readings that could matter here (A1's axis, the x = r_i rule)."""
    from kverify.algorithms.no_axis.algorithm_no_axis import phase
    from kverify.algorithms.no_axis.common import Scene

    c = _p4_class(_C527)
    for rd in ((), ("no-axis.A1-axis=centroid",), ("no-axis.x-at-r=along-line",)):
        r = check_no_axis(c, "fsync", delta=Q(8), max_states=50, readings=Readings.parse(rd))
        assert chapter4._termination_of(r, c, _C527, rd) == "violated", rd
    (cx,) = [x for x in r.counterexamples if x.property == chapter4._TERM]
    last = tuple(s.pos for s in cx.path[-1].state.robots)
    assert pt(6, 4) in last and pt(6, 6) not in last
    sc = Scene(Configuration(last, c.fixed, 1), 0)
    assert phase(sc) == "P8" and chapter4.undefined_steps_at(last, c.fixed, 1, Readings()) == []


def test_reached_circle_wedge_reading_keeps_p4_after_m4_onto_the_next_wedges_circle():
    """Under no-axis.reached-circle=wedge (Definition 4.4.6 (ii): no circle of the wedge's own
    fixed points) the robot at (6, 4) is still a surplus robot of its wedge: P4 holds and the
    run terminates; the shape-b class c28 still deadlocks (its candidate ends on the fixed
    point of T_{i+1}, inside its saturated circle)."""
    from kverify.algorithms.no_axis.algorithm_no_axis import phase
    from kverify.algorithms.no_axis.common import Scene

    c = _p4_class(_C527)
    after = (pt(2, 3), pt(2, 6), pt(5, 3), pt(6, 4))
    conf = Configuration(after, c.fixed, 1)
    wedge = Readings.parse(["no-axis.reached-circle=wedge"])
    assert phase(Scene(conf, 0)) == "P8" and phase(Scene(conf, 0, wedge)) == "P4"
    rw = ("no-axis.reached-circle=wedge",)
    r = check_no_axis(c, "fsync", delta=Q(8), max_states=50, readings=wedge)
    assert chapter4._termination_of(r, c, _C527, rw) == "holds"
    b = _p4_class("fchir3x3-rho-b-n4k1-c28")
    r = check_no_axis(b, "fsync", delta=Q(8), max_states=50, readings=wedge)
    assert chapter4._termination_of(r, b, "c28", rw) == "violated"


def test_p8_deadlock_findings_are_failing_evidence_of_theorem_4_5_4():
    ev = {e["check"]: e for e in finding_evidence(ROOT)["thm-4.5.4"]}
    for fid, value in (("no-axis-p8-deadlock-fchir3x3-rho-a-c527", "any"),
                       ("no-axis-p8-deadlock-fchir3x3-rho-b-c28", "any"),
                       ("no-axis-p8-deadlock-fchir3x3-rho-b-c28-reached-circle-wedge", "wedge")):
        e = ev[fid]
        assert e["outcome"] == "fail" and e["refutes"] == "statement" and "gap" not in e
        assert e["readings"]["no-axis.reached-circle"] == value
        assert e["readings"]["frames.scale"] == "fixed"
    labels = [f.label for f in chapter4.GRID_FAMILIES["thm-4.5.4"] if f.points]
    assert len(labels) == 10 and sum("reached-circle=wedge" in x for x in labels) == 2
    assert sum("A1-members=circle" in x for x in labels) == 4          # twelfth session
    assert sum("x-at-r=along-line" in x for x in labels) == 4


def test_a1_members_circle_ends_the_p8_deadlock():
    """Under no-axis.A1-members=circle (Algorithm 4.1 line 12's robots read by the circles of
    the wedge's fixed points) c527 and c28 terminate (FSYNC, delta = 8)."""
    rd = ("no-axis.A1-members=circle",)
    for name in (_C527, "fchir3x3-rho-b-n4k1-c28"):
        c = _p4_class(name)
        r = check_no_axis(c, "fsync", delta=Q(8), max_states=50, readings=Readings.parse(rd))
        assert chapter4._termination_of(r, c, name, rd) == "holds", name


# --- Table 4.2 (def-4.4.2.1-phases; eleventh session) ---------------------------------------

def test_table_4_2_holds_where_movetoline_runs_and_is_judged_on_fsync_ssync_only():
    from kverify.check.no_axis_properties import T42_PROPERTY

    for sched in ("fsync", "ssync"):
        r = check_no_axis(NO_AXIS["na-p5-mtl-k1"], sched, delta=Q(1), max_states=100)
        assert r.outcome.name == "verified" and r.statuses[T42_PROPERTY] == "holds"
        assert r.model.mtl_judged[T42_PROPERTY] > 0          # not vacuous
    r = check_no_axis(NO_AXIS["na-p5-mtl-k1"], "async", delta=Q(1), max_states=200)
    assert r.statuses[T42_PROPERTY] == "not-applicable"
    assert r.model.mtl_judged[T42_PROPERTY] == 0
    # P4 (FCHIR): the candidate of m_4 (i) follows its row too
    r = check_no_axis(NO_AXIS["na-p4-m4-k1"], "fsync", delta=Q(1), max_states=100)
    assert r.statuses[T42_PROPERTY] == "holds" and r.model.mtl_judged[T42_PROPERTY] > 0


def test_table_4_2_plants_are_caught():
    from kverify.proofs.vacuity import PLANTED

    mine = {p.name: p for p in PLANTED["bounded-model-check"]
            if p.target == "4: Table 4.2 (MovetoLine transitions)"}
    assert set(mine) == {"no-axis-table-4.2-c3-m5", "no-axis-movetoline-farthest-candidate"}
    for p in mine.values():
        caught, detail = p.run()
        assert caught, detail


def test_recounted_candidate_is_the_closest_to_the_half_line_then_the_farthest_from_fc():
    from kverify.algorithms.no_axis.common import Scene
    from kverify.check.no_axis_properties import recount_candidates

    # F_c = (0, 0); the half-line +x: (3, 1) and (5, 1) are 1 from it (ties: farther (5, 1)),
    # (-1, 0) is 1 from F_c (behind it), (2, 3) is 3 from it
    c = Configuration((pt(3, 1), pt(5, 1), pt(-1, 0), pt(2, 3)), (pt(-4, 0), pt(4, 0)), 1)
    sc = Scene(c, 0)
    assert recount_candidates(sc, [0, 1, 2, 3], pt(1, 0)) == [1]
    assert recount_candidates(sc, [0, 2], pt(1, 0)) == [0]
    assert recount_candidates(sc, [2, 3], pt(1, 0)) == [2]
    assert recount_candidates(sc, [], pt(1, 0)) == []


def test_table_4_2_claim_is_registered_partial_with_its_grid_families():
    added = []
    chapter4.register_checks(lambda claim, name, method, run: added.append((claim, name)))
    mine = [n for c, n in added if c == "def-4.4.2.1-phases"]
    assert "bounded-model-check" in mine and len(mine) == 1 + len(chapter4.T42_FAMILIES)
    assert chapter4.CLAIM_PROPERTIES["def-4.4.2.1-phases"][2] is True      # partial
    assert "def-4.4.2.1-phases" in chapter4.PARTIAL_GRID
    assert not any(r.delta == "1/10" or r.scheduler == "async"
                   for r in chapter4.CH4_INSTANCES["mtl-t42"])
