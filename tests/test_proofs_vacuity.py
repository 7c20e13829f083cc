"""Vacuity: every planted violation (kverify/proofs/vacuity.py) is caught by its check, and the
status rule gives no weight to a check without one."""

import pytest

from kverify.proofs.claims import Claim
from kverify.proofs.run_claims import status_of, weight
from kverify.proofs.vacuity import PLANTED, planted_for

ALL = [p for plist in PLANTED.values() for p in plist]


@pytest.mark.parametrize("planted", ALL, ids=[f"{p.check}/{p.name}" for p in ALL])
def test_planted_violation_is_caught(planted):
    caught, detail = planted.run()
    assert caught, f"{planted.check} did not catch {planted.name}: {detail}"


def test_every_kind_of_check_has_a_planted_violation():
    for check in ("sympy-radius-gaps", "mirror-orbit-count", "grid-scan", "classifier-literal",
                  "obstruction-one-axis", "radius-gaps", "simulate-one-axis",
                  "views-vs-brute-force", "worked-examples", "implementation-cross-check",
                  "bounded-model-check", "sympy-chord-2", "sympy-separation"):
        assert planted_for(check), check
    assert planted_for("simulate-one-axis[frames.scale=fixed,rho.m1=unit]")
    assert planted_for("bounded-model-check[line46: subproc-3.1.line46=stay]")


def test_a_check_without_a_planted_violation_cannot_verify():
    c = Claim("thm-x", "t", "s")
    good = {"check": "mirror-orbit-count", "method": "exhaustive", "outcome": "pass",
            "exhaustive": "all tuples"}
    assert status_of(c, [good]) == "verified"
    unplanted = dict(good, check="some-new-check")
    assert status_of(c, [unplanted]) == "unchecked"
    assert "no planted violation" in weight(unplanted)[1]


# -- Chapter 5: every property a Chapter 5 check reads has a planted violation it catches ------
from kverify.proofs.chapter5 import CHAPTER5_CLAIMS                      # noqa: E402
from kverify.proofs.vacuity import (MERGED, NOT_YET_PLANTED, UNPLANTABLE,  # noqa: E402
                                    chapter5_run)

CH5_PLANTS = [p for p in PLANTED["bounded-model-check"] if p.property is not None]


def test_every_chapter5_property_has_a_planted_violation_or_a_reason():
    from kverify.proofs.chapter5 import CLAIM_VARIANTS

    props = {n for _, names, _ in CHAPTER5_CLAIMS.values() for n in (names or (MERGED,))}
    props |= {v[3] for vs in CLAIM_VARIANTS.values() for v in vs}
    planted = {p.property for p in CH5_PLANTS}
    lacking = set(UNPLANTABLE) | set(NOT_YET_PLANTED)
    assert props - planted <= lacking, props - planted - lacking
    assert not planted & lacking
    assert planted <= props                                    # no plant of an unread property
    for claim, (_, names, _) in CHAPTER5_CLAIMS.items():
        covered = planted_for("bounded-model-check", list(names or (MERGED,)))
        assert bool(covered) == (not set(names) & lacking), claim
    for claim, variants in CLAIM_VARIANTS.items():       # Lemma 5.4.7 under each reading of g
        _, names, _ = CHAPTER5_CLAIMS[claim]
        for _, _, old, new in variants:
            read = [new if n == old else n for n in names]
            assert planted_for("bounded-model-check", read), (claim, new)


def test_z4_plants_are_caught_and_the_proof_reading_control_is_not():
    """Lemma 5.4.7 (opaque2.z4-g): each reading's plant is caught on its 2-state budget; the
    unmutated script M2 on o2-m2-foot does not violate Z_4 with g = d(f_j, p)."""
    from kverify.check.opaque_properties import z4_property_name
    from kverify.proofs.vacuity import CONTROLS

    plants = {p.property: p for p in CH5_PLANTS if p.name.startswith("opaque-2-PHASE2-reversed[g")}
    assert set(plants) == {z4_property_name("proof"), z4_property_name("definition")}
    for p in plants.values():
        caught, detail = p.run()
        assert caught, detail
    violated, detail = CONTROLS["opaque-2-PHASE2-reversed[g: proof]"]()
    assert not violated, detail


def test_chapter5_evidence_without_a_plant_of_each_property_carries_no_weight():
    c = Claim("lem-x", "t", "s")
    ev = {"check": "bounded-model-check", "method": "modelcheck", "outcome": "pass",
          "exhaustive": "every instance of the family", "properties": ["C(t) never in U1"]}
    assert status_of(c, [ev]) == "verified"
    lacking = dict(ev, properties=["C(t) never in U1 u U2"])
    assert status_of(c, [lacking]) == "unchecked"
    assert "each property it reads" in weight(lacking)[1]
    assert status_of(c, [dict(ev, properties=["C(t) never in U1", "no such property"])]) == \
        "unchecked"


# the unmutated algorithm on each plant's instance and budget (the plant's catch is its own)
_CONTROLS = {
    "opaque-1-into-U1[C(t) never in U1]": ("o1-fmult-k1", "C(t) never in U1",
                                          ("opaque.phase1-clause2=notP7",
                                           "opaque.m21-mover=unplaced",
                                           "opaque.p7-vacuous=nonempty")),
    "opaque-1-Phase1-reversed": ("o1-fasym-outside", "Phase1", ()),
}
"""(The hull and colour plants' control is tests/test_opaque_check.py::
test_real_algorithms_pass_the_planted_checks_first_rounds; the unmutated runs of o2-interior
are too slow for a control here.)"""


@pytest.mark.parametrize("name", sorted(_CONTROLS))
def test_unmutated_algorithm_does_not_violate_what_its_plant_violates(name):
    from kverify.check.opaque_properties import MEASURES, measure_property_name

    key, prop, readings = _CONTROLS[name]
    alg = "opaque-1" if key.startswith("o1") else "opaque-2"
    if prop in MEASURES[alg]:
        prop = measure_property_name(alg, prop)
    st = chapter5_run(key, None, readings=readings, max_states=3).statuses
    assert prop in st and st[prop] != "violated", (name, st.get(prop))


def test_phase2_plant_control_real_algorithm_exercises_z2_without_violating_it():
    """Issue 14: the Phase2 plant (o1-fasym-outside, repair readings) is caught at its own budget
    (40 states), where the unmutated OpaqueAlgorithm1 runs M21(a) rounds (Z_2 met, not
    'not-applicable') and never violates Z_2."""
    from kverify.check.opaque_properties import measure_property_name
    from kverify.proofs.vacuity import CH5_REPAIR

    prop = measure_property_name("opaque-1", "Phase2")
    plant = [p for p in CH5_PLANTS if p.name == "opaque-1-Phase2-reversed"]
    assert len(plant) == 1 and plant[0].property == prop
    st = chapter5_run("o1-fasym-outside", None, readings=CH5_REPAIR, max_states=40).statuses
    assert st[prop] not in ("violated", "not-applicable", "absent"), st[prop]


@pytest.mark.slow   # 15-90 s: keeps .ci/run under 15 minutes; run with -m slow
def test_phase4_phase5_plants_control_real_algorithm_exercises_z6_and_v5():
    """Issue 14: o2-phase4-red (every robot Red on C, p = 1): the unmutated OpaqueAlgorithm2
    moves in PHASE4 (script M41) and PHASE5 (script M5) within 150 states (both measures met,
    neither violated); the reversed plants of both phases are registered."""
    from kverify.check.opaque_properties import measure_property_name
    from kverify.proofs.vacuity import CH5_REPAIR

    names = {p.name: p.property for p in CH5_PLANTS}
    rd = CH5_REPAIR + ("opaque2.counts=assume-seen",)
    st = chapter5_run("o2-phase4-red", None, readings=rd, max_states=150,
                      stop_on_first=False).statuses
    for phase in ("PHASE4", "PHASE5"):
        prop = measure_property_name("opaque-2", phase)
        assert names[f"opaque-2-{phase}-reversed"] == prop
        assert st[prop] not in ("violated", "not-applicable", "absent"), (phase, st[prop])


# -- the audit (issue 16): every registered check outside Chapter 5 has a plant of what it reads --
from kverify.proofs.vacuity import CONTROLS, NOT_YET_PLANTED_346, audit  # noqa: E402


def test_audit_every_check_outside_chapter5_has_a_planted_violation_or_a_reason():
    rows = audit()
    assert {r["method"] for r in rows} >= {"symbolic", "exhaustive", "hypothesis", "example",
                                           "modelcheck"}
    missing = {t for r in rows if not r["claim"].split("-")[1].startswith("5")
               for t in r["missing"]}
    assert missing <= set(NOT_YET_PLANTED_346), sorted(missing - set(NOT_YET_PLANTED_346))
    for r in rows:                       # every gap of the audit says why
        assert set(r["missing"]) == set(r["reasons"]), (r["claim"], r["check"], r["missing"])
    from kverify.proofs.crosscheck import CROSSCHECKS

    for claim in CROSSCHECKS:            # one plant per cross-checked implementation
        assert any(p.target == claim for p in PLANTED["implementation-cross-check"]), claim


def test_audit_targets_of_a_merged_outcome_are_its_properties():
    (row,) = [r for r in audit() if r["claim"] == "thm-4.5.4" and r["check"] ==
              "bounded-model-check"]
    assert "4: termination" in row["targets"] and "4: no possible collision" in row["targets"]
    assert not row["missing"] and all(row["covered"].values())


@pytest.mark.parametrize("name", sorted(CONTROLS))
def test_real_algorithm_does_not_violate_what_its_plant_violates(name):
    violated, detail = CONTROLS[name]()
    assert not violated, f"{name}: the unmutated run violates the property: {detail}"


def test_a_plant_of_another_claim_or_property_gives_no_weight():
    ev = {"check": "implementation-cross-check", "method": "exhaustive", "outcome": "pass",
          "exhaustive": "every grid"}
    assert status_of(Claim("def-3.2-rank", "t", "s"), [ev]) == "verified"
    # a cross-checked definition whose own implementation no plant breaks
    assert status_of(Claim("def-9.9-new", "t", "s"), [ev]) == "unchecked"
    assert "no planted violation of what it reads" in weight(ev, "def-9.9-new")[1]
    mc = {"check": "bounded-model-check", "method": "modelcheck", "outcome": "pass",
          "exhaustive": "every instance"}
    assert status_of(Claim("lem-3.5.3", "t", "s"), [mc]) == "verified"   # solvability planted
    # Theorem 4.3.1's mirror-adversary properties: planted (a mutated adversary and criterion);
    # without those plants the same evidence carries no weight
    assert status_of(Claim("thm-4.3.1", "t", "s"), [mc]) == "verified"
    import kverify.proofs.vacuity as vac

    kept = [p for p in vac.PLANTED["bounded-model-check"] if not p.name.startswith("mirror-")]
    real = vac.PLANTED["bounded-model-check"]
    vac.PLANTED["bounded-model-check"] = kept
    try:
        assert status_of(Claim("thm-4.3.1", "t", "s"), [mc]) == "unchecked"
    finally:
        vac.PLANTED["bounded-model-check"] = real
