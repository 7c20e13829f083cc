"""Table 5.2 (the phase transitions of OpaqueAlgorithm1, def-5.3.3.1-phases) as round
properties of the model checker, under both readings of ``opaque.table52-phase``
(docs/interpretations.md, 5.3.3.1 "Table 5.2 as a transition property"), their planted
violations and the registry's checks. Bounded by state counts, not by time."""

from __future__ import annotations

from kverify.algorithms.opaque_algorithm_1 import TABLE_5_2, table_5_2_allows
from kverify.check import Options, check
from kverify.check.opaque_properties import (SOME_PHASE, TABLE52_READINGS,
                                             table52_property_name)
from kverify.proofs import chapter5 as c5
from kverify.proofs import vacuity


def _run(key: str, readings: str, scheduler: str = "fsync", delta: str = c5.RIGID):
    m = c5.chapter5_model(c5.Instance5(key, scheduler, readings, delta))
    return check(m, Options(max_states=200, symmetry=True, stop_on_first=False))


def test_table_as_printed():
    assert TABLE_5_2["Phase1"] == ("Phase1", "Phase2")
    assert TABLE_5_2["Phase2"] == ("Phase2", "Phase3")
    assert TABLE_5_2["Phase3"] == ("Phase3", "Final")
    assert table_5_2_allows("Phase3", ("Phase1", "Final")) is True
    assert table_5_2_allows("Phase1", ("Phase3",)) == \
        "Table 5.2: Phase1 -> Phase3 (allowed: Phase1 or Phase2)"
    assert table_5_2_allows(None, ()) is True


def test_holds_on_the_repair_run_of_figure_5_6_under_both_readings():
    """o1-fasym-outside (Figure 5.6), repair readings, rigid: Phase1 -> Phase2 -> Phase3 ->
    final on the whole graph (10 states), every round inside Table 5.2."""
    for sched in ("fsync", "ssync"):
        r = _run("o1-fasym-outside", "repair", sched)
        assert r.states == 10
        for rd in TABLE52_READINGS:
            assert r.statuses[table52_property_name(rd)] == "holds", (sched, rd)
        assert r.statuses[SOME_PHASE] == "holds", sched


def test_default_readings_leave_phase1_for_phase3():
    """A finding under the default readings (opaque.p7-vacuous=literal): M1 puts a robot on
    the circle while another is inside C(F_c, xi), C(t') is partially suitable with a robot
    'in transit' (Phase3's third clause) and in no Phase1 clause: Phase1 -> Phase3."""
    r = _run("o1-fasym-outside", "default")
    for rd in TABLE52_READINGS:
        assert r.statuses[table52_property_name(rd)] == "violated", rd
    texts = [str(c.reason) for c in r.counterexamples if c.property.startswith("Table 5.2")]
    assert any("Phase1 -> Phase3" in t for t in texts)


def test_only_where_asked():
    """Without ``phase_tables`` (kverify check, the other chapters' runs) the properties are
    not added: outcomes and costs of every other run stay as they were."""
    from kverify.check.robots import robot_properties

    m = c5.chapter5_model(c5.Instance5("o1-fasym-outside", "fsync", "repair", c5.RIGID))
    names = {p.name for p in robot_properties(m)}
    assert table52_property_name("global") in names
    m.phase_tables = False
    assert not any(n.startswith("Table 5.2") for n in {p.name for p in robot_properties(m)})


def test_plants_are_caught_and_the_controls_are_not():
    for rd in TABLE52_READINGS:
        name = f"opaque-1-table-5.2-phase2-must-leave[{rd}]"
        (res,) = vacuity.run_planted([name])
        assert res["caught"], res
        caught, detail = vacuity.CONTROLS[name]()
        assert not caught, detail
        prop = table52_property_name(rd)
        assert [p.name for p in vacuity.planted_for("bounded-model-check", [prop])] == [name]


def test_registry_checks_and_variants():
    family, names, partial, extra = c5.claim_spec("def-5.3.3.1-phases", "observer")
    assert (family, names, partial, extra) == (
        "opaque-1", (table52_property_name("observer"), SOME_PHASE), True,
        ("opaque.table52-phase=observer",))
    assert c5.claim_spec("lem-5.4.7", "proof")[2] is False      # unchanged
    # round properties: the ASYNC rows are left out of the rigid family (no vacuous pass)
    assert not any(i.scheduler == "async" for i in c5.rigid_family("opaque-1", measures=True))
    assert "def-5.3.3.1-phases" in c5.GRID_CLAIMS


def test_correction_passes_where_the_printed_radius_fails():
    """proofs/corrections.toml, def-5.3.3.1-phases: under the proposed readings (repair and
    opaque.transit-radius=C) Table 5.2 holds on o1-fasym-outside FSYNC within 4 rounds
    (delta = 1/10); the printed radius fails there (the control)."""
    from kverify.proofs.checks import Budget
    from kverify.proofs.corrections import CORRECTION_CHECKS, table_52_corrected

    assert CORRECTION_CHECKS["opaque1-table-5.2-corrected"] is table_52_corrected
    r = table_52_corrected(Budget(), runs=(("o1-fasym-outside", "fsync"),))
    assert r["control"] == "fail", r["detail"]
    assert r["outcome"] == "pass", r["detail"]


def test_some_phase_plant_is_caught_and_its_control_is_not():
    """Section 5.3.3.1's coverage (every non-final C(t) in some phase): the plant drops
    Phase2's condition for the global observer on o1-fasym-outside (repair, rigid)."""
    name = "opaque-1-phase2-condition-dropped[some phase]"
    (res,) = vacuity.run_planted([name])
    assert res["caught"], res
    caught, detail = vacuity.CONTROLS[name]()
    assert not caught, detail
    assert [p.name for p in vacuity.planted_for("bounded-model-check", [SOME_PHASE])] == [name]
