"""Issue 14: the rigid runs (delta = 1000, a bound) and the grid checks of kverify.proofs.chapter5,
and what they decide on the Chapter 5 instances.

Bounds are state and class counts, never seconds.
"""

from __future__ import annotations

from types import SimpleNamespace

import pytest

from kverify.check import Options, check
from kverify.check.opaque_properties import measure_property_name
from kverify.proofs import chapter5 as c5
from kverify.check.instances import CHAPTER5
from kverify.numbers import Q


def _run(key: str, sched: str, rs: str, max_states: int):
    inst = c5.Instance5(key, sched, rs, c5.RIGID)
    return check(c5.chapter5_model(inst), Options(max_states=max_states, symmetry=True,
                                                 stop_on_first=False))


def test_rigid_families_leave_out_the_skipped_instances_and_async_for_measures():
    for fam in c5.INSTANCES5:
        rows = c5.rigid_family(fam)
        assert all(i.delta == c5.RIGID and i.key not in c5.RIGID_SKIP for i in rows)
        assert not any(i.scheduler == "async" for i in c5.rigid_family(fam, measures=True))
    o2 = c5.rigid_family("opaque-2")
    assert {i.key for i in o2} == {"o2-interior", "o2-fchir-k1", "o2-k2", "o2-phase4-red",
                                   "o2-m2-foot", "o2-phase4-k2"}
    assert set(c5.NONRIGID_SKIP) == {"o2-m2-foot"}     # rigid rows only (o2-phase4-k2: both)
    assert not any(i.key in c5.NONRIGID_SKIP and i.scheduler == "async" for i in o2)
    assert {i.scheduler for i in o2} == {"fsync", "ssync", "async"}


def test_check_names_of_the_rigid_and_grid_checks_carry_no_bogus_readings():
    from kverify.proofs.checks import check_tag

    assert check_tag(c5.check_name("opaque-1", "default", c5.RIGID)) == {}
    assert check_tag(c5.check_name("opaque-1", "repair", c5.RIGID)) == \
        dict(p.split("=") for p in c5.READING_SETS["repair"])
    for claim in c5.GRID_CLAIMS:
        assert check_tag(c5.grid_check_name(claim, "default")) == {}
    assert c5.check_name("opaque-1", "default") == "bounded-model-check"   # unchanged


def _fake(statuses: dict, exhaustive: bool):
    bound = {"exhaustive": exhaustive}
    return SimpleNamespace(statuses=statuses, outcome=SimpleNamespace(name="x", bound=bound))


def test_outcome_vacuous_only_on_an_exhaustive_graph_and_never_for_async_measures():
    z = measure_property_name("opaque-1", "Phase2")
    assert c5._outcome(_fake({z: "not-applicable"}, True), (z,), "lem-5.3.8")[0] == "pass"
    assert c5._outcome(_fake({z: "not-applicable"}, False), (z,), "lem-5.3.8")[0] == \
        "incomplete"
    assert c5._outcome(_fake({z: "not-applicable"}, True), (z,), "lem-5.3.8",
                       "async")[0] == "incomplete"
    assert c5._outcome(_fake({z: "violated"}, False), (z,), "lem-5.3.8")[0] == "fail"
    why = c5._outcome(_fake({z: "not-applicable"}, True), (z,), "lem-5.3.8")[1]
    assert not c5._exercised(why, (z,))


def test_rigid_fig56_instance_is_exhaustive_and_decides_the_phase2_measure():
    """o1-fasym-outside (Figure 5.6), FSYNC, rigid: under the repair readings the whole graph
    (10 states) reaches a final configuration with Z_1 and Z_2 holding; under the defaults
    Z_2 is violated (Lemma 5.3.11 Case 1, the finding of the delta = 1/10 runs)."""
    z1, z2 = (measure_property_name("opaque-1", p) for p in ("Phase1", "Phase2"))
    r = _run("o1-fasym-outside", "fsync", "repair", 200)
    assert r.outcome.name == "verified" and r.states <= 20
    assert r.statuses[z1] == r.statuses[z2] == "holds"
    assert r.statuses["final configuration reached"] == "witnessed"
    d = _run("o1-fasym-outside", "fsync", "default", 200)
    assert d.statuses[z2] == "violated"


def test_rigid_phase4_red_exercises_z6_and_v5_on_a_decided_graph():
    """o2-phase4-red (repair-seen), FSYNC, rigid: every property decided within 50 states;
    Z_6 (PHASE4) and V_i (PHASE5) are met and hold; the run then deadlocks (termination)."""
    r = _run("o2-phase4-red", "fsync", "repair-seen", 50)
    for phase in ("PHASE4", "PHASE5"):
        assert r.statuses[measure_property_name("opaque-2", phase)] == "holds"
    assert r.statuses["no multiplicity point"] == "holds"
    assert r.statuses["termination (every fair run reaches a final configuration)"] == \
        "violated"


def test_two_robot_hull_script_m2_pushes_the_robots_apart_without_end():
    """Finding (issue 14): with n = 2 (H(t) a segment, no interior), opaque-2's PHASE2 never
    ends on o2-u1-k1: script M2 moves a robot 7 further out every round (FSYNC, rigid), so
    the graph is infinite and no bound makes it exhaustive."""
    from kverify.engine.frames import IDENTITY

    inst = c5.Instance5("o2-u1-k1", "fsync", "default", c5.RIGID)
    m = c5.chapter5_model(inst)
    s = m.init_states()[0]
    ys = []
    for _ in range(4):
        ys.append(m.positions(s)[0].y)
        acts = m.actions(s)
        assert len(acts) == 1
        s = m.next_state(s, acts[0])
    assert [b - a for a, b in zip(ys, ys[1:])] == [7, 7, 7]
    plan, _ = m.system.plan(s, 0, IDENTITY)
    assert "script M2" in plan.reason


@pytest.fixture
def tiny_grid(monkeypatch):
    monkeypatch.setitem(c5.GRIDS5, "t-g2", c5.Grid5("opaque-1", 2, 1, 1, 1))
    monkeypatch.setitem(c5.GRID_CLAIMS, "lem-5.3.6", (("t-g2",), "outside-U1"))
    monkeypatch.setitem(c5.GRID_CLAIMS, "thm-5.3.14", (("t-g2",), "outside-U1"))
    monkeypatch.setattr(c5, "_GRID_CACHE", {})


def test_grid_evidence_is_exhaustive_only_when_every_class_is_decided(tiny_grid):
    ev = c5.grid5_evidence("thm-5.3.14", "default", class_timeout=600, time_limit=600)
    assert ev["applicable"] == 2 * len(c5.grid5_run("t-g2", "fsync", "default", 600,
                                                   600)["rows"]) > 0
    assert ev["outcome"] in ("pass", "fail")
    assert ev.get("exhaustive")
    c5._GRID_CACHE.clear()
    cut = c5.grid5_evidence("thm-5.3.14", "default", class_timeout=600, time_limit=-1)
    assert cut["outcome"] == "incomplete" and not cut.get("exhaustive")


def test_grid_evidence_that_exercises_nothing_is_not_exhaustive(tiny_grid):
    """m = 1 leaves rho undefined: no class of the tiny grid meets Phase1, so Z_1 passes
    vacuously on every decided class and the grid check carries no weight (issue 14, eleventh
    pass)."""
    ev = c5.grid5_evidence("lem-5.3.6", "default", class_timeout=600, time_limit=600)
    assert ev["outcome"] == "pass" and ev["exercised"] == 0
    assert not ev.get("exhaustive")


def test_opaque2_grid_family_runs_the_classes_that_need_no_phase2(monkeypatch):
    """The opaque-2 grids (issue 14, eleventh pass): n = 6, m = 3, k = 2 on the 3x3 patch has
    16 classes, 3 of them solvable with no fixed point outside H(0) and the robots not
    collinear (``solvable-inside``); under the default readings each deadlocks at t = 0 (P1
    needs n): the termination claim fails on every admitted class, every class decided."""
    from kverify.enumerate import SQUARE, Spec, leaves
    from kverify.enumerate.convert import to_configuration

    g = c5.GRIDS5["o2-g3-n6m3"]
    sp = Spec(SQUARE, g.s, g.n, g.m, "congruence")
    cls = [to_configuration(x, sp, g.k, name="c") for x in leaves(sp)]
    admitted = [c for c in cls if "solvable-inside" in c5._grid_filter(g, c)]
    assert (len(cls), len(admitted)) == (16, 3)
    monkeypatch.setitem(c5.GRID_CLAIMS, "thm-5.4.16", (("o2-g3-n6m3",), "solvable-inside"))
    monkeypatch.setattr(c5, "_GRID_CACHE", {})
    ev = c5.grid5_evidence("thm-5.4.16", "default", class_timeout=600, time_limit=600)
    assert (ev["outcome"], ev["applicable"]) == ("fail", 6)
    assert ev.get("exhaustive")
    assert set(c5.O2_GRID_CLAIMS) <= set(c5.GRID_CLAIMS)


def test_boundary_fixed_point_leaves_the_hull_under_ssync():
    """o2-g3-n4m2 class 130 (R = (0,0), (0,1), (2,0), (2,2), F = (1,0), (1,1), k = 2): f0 lies
    on the side r0 r2, so P_19 is false and PHASE3 starts; under SSYNC (repair-seen, rigid) lone
    moves to C take f0 out of H(t) (9 states); under FSYNC it stays inside (docs/interpretations.md
    5.4.2.2)."""
    from kverify.check import Options, check
    from kverify.check.decide import build_system
    from kverify.check.robots import RobotSystem
    from kverify.configuration import Configuration
    from kverify.geometry import pt
    from kverify.readings import Readings

    c = Configuration(tuple(pt(*p) for p in ((0, 0), (0, 1), (2, 0), (2, 2))),
                      (pt(1, 0), pt(1, 1)), 2, name="o2-g3-n4m2-c130")
    prop = "fixed points once inside H(t) stay inside"
    for sched, want in (("ssync", "violated"), ("fsync", "holds")):
        system = build_system(c, "opaque-2", sched, model="opaque-zero-lights",
                              delta=c5._delta(c5.RIGID),
                              readings=Readings.parse(list(c5.READING_SETS["repair-seen"])))
        m = RobotSystem(system, c, "opaque-2", frames="identity", liveness=True)
        r = check(m, Options(max_states=40, symmetry=True))
        assert r.statuses[prop] == want, (sched, r.statuses[prop])


def test_two_robot_hull_m2_undefined_reading_deadlocks():
    """Under opaque2.m2-degenerate=undefined the same configuration deadlocks at t = 0: the
    graph is exhaustive (1 state) and never final (Theorem 5.4.2's negative control)."""
    r = _run("o2-u1-k1", "fsync", "m2-undefined", 20)
    assert r.states == 1
    assert r.statuses["no multiplicity point"] == "holds"
    assert r.statuses["final configuration reached"] == "not-witnessed"


def test_script_m2_never_brings_the_fixed_point_inside_in_one_round():
    """Finding (issue 14): script M2 moves r_2 by d_2 along the bisector of the vertically
    opposite angle (line 2205), which moves the side's line out by d_2 sin(theta/2) < d_2, so
    the fixed point that set d_2 stays in OutH(t). Exact (rational) round on the triangle
    (0,0), (14,0), (7,24) (half-angle cosines 4/5, 4/5, 24/25) with f = (6,-1) beyond its
    base: both base vertices move by 1 to (-4/5,-3/5) and (74/5,-3/5), the apex stays, and f is
    still outside, now 2/5 from the base (the distance shrinks by a factor, never to 0)."""
    from kverify.algorithms.opaque_notions import in_out_h
    from kverify.check.decide import build_system
    from kverify.configuration import Configuration
    from kverify.engine.frames import IDENTITY
    from kverify.geometry import pt
    from kverify.numbers import Q
    from kverify.readings import Readings

    f = pt(6, -1)
    c = Configuration((pt(0, 0), pt(14, 0), pt(7, 24)), (f, pt(7, 10), pt(9, 5)), 1)
    system = build_system(c, "opaque-2", "fsync", model="opaque-zero-lights", delta=Q(1000),
                          readings=Readings.parse([]))
    s = system.initial_state(c)
    dests = []
    for i in range(3):
        plan, d = system.plan(s, i, IDENTITY)
        assert plan.reason.startswith("PHASE2: script M2")
        dests.append(d[0] if not plan.is_stay() else c.robots[i])
    assert dests == [pt(Q(-4, 5), Q(-3, 5)), pt(Q(74, 5), Q(-3, 5)), pt(7, 24)]
    assert in_out_h(tuple(dests), f)
    assert in_out_h(c.robots, f)


@pytest.mark.parametrize("sched, states", [("fsync", 2), ("ssync", 4)])
@pytest.mark.parametrize("rs", ["default", "repair-seen"])
def test_m2_foot_reaches_phase2_on_a_decided_graph(sched, states, rs):
    """o2-m2-foot (issue 14, third round), rigid: the two top vertices run script M2 (PHASE2,
    the moves (-120, 160) and (120, 160) are rational), the fixed point (0, 224) stays in
    OutH(t) (the finding below), and the middle top robot is then in IntH(t) right above the
    middle bottom robot: its nearest side is the bottom one and the foot p1 is that robot,
    script M1 is undefined (r4 at p1) and every robot stays. The whole graph is explored (FSYNC:
    2 states, SSYNC: 4, every subset of the two movers), Lemma 5.4.7's property (Z_4's count)
    is met and holds, and the run never becomes final (termination violated: a deadlock)."""
    from kverify.engine.frames import IDENTITY

    r = _run("o2-m2-foot", sched, rs, 50)
    assert r.states == states
    # "holds" is reported only on an exhaustive graph (a counterexample outcome has no bound)
    assert r.statuses[measure_property_name("opaque-2", "PHASE2")] == "holds"
    assert r.statuses["fixed points once inside H(t) stay inside"] == "holds"
    assert r.statuses["no multiplicity point"] == "holds"
    assert r.statuses["termination (every fair run reaches a final configuration)"] == \
        "violated"
    m = c5.chapter5_model(c5.Instance5("o2-m2-foot", sched, rs, c5.RIGID))
    s0 = m.init_states()[0]
    reasons = [m.system.plan(s0, i, IDENTITY)[0].reason for i in (3, 5)]
    assert all(x.startswith("PHASE2: script M2") for x in reasons)
    moved = [t for t in (m.next_state(s0, a) for a in m.actions(s0))
             if m.positions(t) != m.positions(s0)]
    # FSYNC: both top vertices; SSYNC: {r3}, {r5} or both (every other robot stays)
    assert len({tuple(m.positions(t)) for t in moved}) == states - 1
    for t in moved:
        assert "r4 lies at the foot p1" in m.system.plan(t, 4, IDENTITY)[0].reason


def _farthest_beyond(R, F):
    from kverify.algorithms.opaque_algorithm_2 import _dist2_line, _hull_sides
    from kverify.algorithms.opaque_notions import in_out_h
    from kverify.geometry import orient
    from kverify.numbers import sign

    best = None
    for a, b in _hull_sides(R):
        for f in F:
            if in_out_h(R, f) and orient(a, b, f) < 0:
                d = _dist2_line(f, a, b)
                if best is None or sign(d - best[0]) > 0:
                    best = (d, f)
    return best


@pytest.mark.parametrize("rs, seed", [("default", 5), ("repair-seen", 7)])
def test_phase2_round_never_brings_the_farthest_fixed_point_inside(rs, seed):
    """Finding (issue 14, third round; docs/interpretations.md "script M2 moves a side out by
    less than the distance it aims at"): let f* be the fixed point of OutH(t) farthest (d*)
    beyond a side s* of H(t). Every script M2 move is at most d* long; a vertex of s* moves
    along the bisector of the vertically opposite angle, d sin(theta/2) < d beyond the line of
    s*, every other robot starts strictly inside it, and script M1 moves onto a side of H(t):
    so f* is in OutH(t') after any round, whichever robots move and wherever they stop (robots
    hide only robots behind robots, which changes no robot's side lines). Under
    opaque2.counts=assume-seen a robot that sees no fixed point outside may take PHASE3 (not
    covered by the argument): the sample asserts that none does. Checked exactly on 200 seeded
    PHASE2 configurations per reading set (3-5 robots on their hull, 1-3 fixed points, a fixed
    point outside), every subset of the movers, rigid and half-way stops, every choice."""
    import itertools
    import random

    from kverify.algorithms.opaque_notions import in_out_h, on_hull_boundary
    from kverify.check.decide import build_system
    from kverify.configuration import Configuration
    from kverify.engine.frames import IDENTITY
    from kverify.geometry import pt
    from kverify.numbers import Q
    from kverify.readings import Readings

    rng = random.Random(seed)
    tried = m2_moves = 0
    while tried < 200:
        n, m = rng.choice((3, 4, 5)), rng.choice((1, 2, 3))
        pts: set = set()
        while len(pts) < n + m:
            pts.add((rng.randint(-9, 9), rng.randint(-9, 9)))
        order = sorted(pts)
        rng.shuffle(order)
        R = tuple(pt(*p) for p in order[:n])
        F = tuple(pt(*p) for p in order[n:])
        if not all(on_hull_boundary(R, i) for i in range(n)):
            continue
        fb = _farthest_beyond(R, F)
        if fb is None:
            continue
        tried += 1
        c = Configuration(R, F, 1)
        system = build_system(c, "opaque-2", "fsync", model="opaque-zero-lights",
                              delta=Q(1000),
                              readings=Readings.parse(list(c5.READING_SETS[rs])))
        s = system.initial_state(c)
        moves = {}
        for i in range(n):
            plan, dests = system.plan(s, i, IDENTITY)
            if not plan.is_stay():
                assert plan.reason.startswith(("PHASE1: script M1", "PHASE2: script M2"))
                moves[i] = list(dests)
                m2_moves += plan.reason.startswith("PHASE2: script M2")
        keys = list(moves)
        for mask in range(1, 2 ** len(keys)):
            movers = [i for j, i in enumerate(keys) if mask >> j & 1]
            for fr in (Q(1), Q(1, 2)):
                for choice in itertools.product(*(moves[i] for i in movers)):
                    new = list(R)
                    for i, q in zip(movers, choice):
                        new[i] = R[i] + (q - R[i]) * fr
                    assert in_out_h(tuple(new), fb[1]), (R, F, movers, fr)
    assert m2_moves >= 200        # the sample exercises script M2 (about 2.8 movers a class)


@pytest.mark.slow   # 15-90 s: keeps .ci/run under 15 minutes; run with -m slow
def test_phase4_k_even_runs_script_m42_on_a_decided_graph():
    """o2-phase4-k2 (issue 14, third round; k = 2, FREFL, n = 8), rigid FSYNC, repair-seen: the
    robot in transit is M42's mover (PHASE4's second clause) for either of two z_iq (both sides
    of a master ray, c2), it reaches it and N_7 drops; then every robot is on C, PHASE4's first
    clause holds and no robot is within xi of F_c (p = 2): nobody moves. The whole graph is 3
    states; Z_6 (Lemmas 5.4.10-5.4.13) is met and holds. Under the default readings P1/P16 are
    undecidable: a deadlock at t = 0 (1 state), Z_6 not met."""
    from kverify.engine.frames import IDENTITY

    z6 = measure_property_name("opaque-2", "PHASE4")
    r = _run("o2-phase4-k2", "fsync", "repair-seen", 50)
    assert r.states == 3
    assert r.statuses[z6] == "holds"
    assert r.statuses["no multiplicity point"] == "holds"
    assert r.statuses["C(t) never in U1 u U2"] == "holds"
    assert r.statuses["termination (every fair run reaches a final configuration)"] == \
        "violated"
    m = c5.chapter5_model(c5.Instance5("o2-phase4-k2", "fsync", "repair-seen", c5.RIGID))
    s0 = m.init_states()[0]
    plan, dests = m.system.plan(s0, 7, IDENTITY)
    assert plan.reason.startswith("PHASE4: script M42: to z_iq") and len(dests) == 2
    for a in m.actions(s0):
        t = m.next_state(s0, a)
        if m.positions(t) == m.positions(s0):
            continue
        for i in range(8):
            assert m.system.plan(t, i, IDENTITY)[0].reason == \
                "PHASE4: script M42: not the robot that moves"
    d = _run("o2-phase4-k2", "fsync", "default", 20)
    assert d.states == 1 and d.statuses[z6] == "not-applicable"


def test_phase4_first_clause_has_no_mover_for_k_at_least_2():
    """Finding (issue 14, third round): in PHASE4's first clause every robot is on C = C(F_c,
    p xi) and M41-M43's mover needs d(F_c, r_k) <= xi (line 2222), so p = 1, i.e. F_c is the
    centre of the minimum enclosing circle of F; then the farthest fixed point of some ray lies
    on C, z_i0 = f_1, and for k >= 2 the slot z_i1 (t = ceil(1/k) = 1) is undefined under every
    reading of the slot construction. The square F (p = 1, k = 2) has no slots; with p = 2 the
    robots on C are 2 xi from F_c (o2-phase4-k2 after its move, above)."""
    from kverify.algorithms.opaque_algorithm_1 import O1View
    from kverify.algorithms.opaque_notions import Undefined
    from kverify.geometry import pt
    from kverify.readings import Readings

    F = (pt(6, 0), pt(-6, 0), pt(0, 6), pt(0, -6))
    for rs in ([], ["opaque.omega-p=from-1"], ["opaque.omega-end=near"],
               ["opaque.angle-fraction=exact"]):
        v = O1View((pt(Q(18, 5), Q(24, 5)),), 0, F, 2, Readings.parse(rs))
        assert v.circle[2] == 1
        with pytest.raises(Undefined, match="z_i0 = f|not constructible"):
            v.slots
    v = O1View((), 0, CHAPTER5["o2-phase4-k2"].fixed, 2, Readings())
    assert v.circle[2] == 2 and len(v.slots) == 8


def test_depth_bounded_delta_rows_decide_safety_and_measures_not_termination():
    """Issue 14, sixth pass: a delta = 1/10 row whose whole graph is not explored is explored
    again within c5.DEPTH5 rounds (bounded by the depth and the state budget, not by time). On
    o1-fmult-k2 FSYNC (default) the bounded graph is complete (16 states, depth 3): Z_1 holds
    within it, termination is not decided by the bound; on o1-fchir-k1 SSYNC (repair) the
    bounded graph holds a fair cycle of non-final states, a counterexample to termination."""
    z1 = measure_property_name("opaque-1", "Phase1")
    r = c5.instance5_depth_result(c5.Instance5("o1-fmult-k2", "fsync", "default"), 10 ** 6)
    assert (r.outcome.name, r.states, r.max_depth) == ("verified", 16, 3)
    assert r.statuses["no multiplicity point"] == "holds-within-bound"
    assert c5._depth_outcome(r, (z1,), "lem-5.3.7", 3)[0] == "pass"
    assert c5._depth_outcome(r, (), "thm-5.3.14", 3)[0] == "incomplete"
    c = c5.instance5_depth_result(c5.Instance5("o1-fchir-k1", "ssync", "repair"), 10 ** 6)
    assert c.statuses["termination (every fair run reaches a final configuration)"] == "violated"
    assert c5._depth_outcome(c, (), "thm-5.3.14", 3)[0] == "fail"


PHASE4_K2_FINDING = ("counterexamples/opaque/repair-seen/check-opaque-2-opaque-zero-lights-fsync-"
                     "b1d9f500-livelock-termination-every-fair")


def test_phase4_k2_finding_replays_and_reaches_the_lemma_5_4_12_evidence():
    """The committed o2-phase4-k2 trace (rigid FSYNC, repair-seen; written by the ``found_by``
    command once the report of its largest coordinate was bounded) replays exactly: the robot in
    transit runs script M42 to z_iq, then every robot's plan is "not the robot that moves" and
    the run is stuck, not final. The claims registry lists it as evidence of lem-5.4.12 (under
    the trace's readings), refuting the argument, not the statement of an algorithm theorem."""
    import os

    from kverify.engine.replay import replay
    from kverify.fileformat import load_json
    from kverify.proofs.run_claims import finding_evidence

    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    meta = load_json(os.path.join(root, PHASE4_K2_FINDING + ".json"))
    trace = load_json(os.path.join(root, PHASE4_K2_FINDING + ".trace.json"))
    assert meta["claim"] == "lem-5.4.12" and meta["replay"][1] == PHASE4_K2_FINDING + ".trace.json"
    assert trace["readings"]["opaque2.counts"] == "assume-seen"
    res = replay(trace)
    assert res.ok and res.result == {**trace["result"], "stopped": "stuck", "final": False}
    looks = [e for e in trace["events"] if e["kind"] == "look"]
    assert len(looks) == 16
    assert looks[7]["robot"] == 7 and looks[7]["reason"].startswith("PHASE4: script M42: to z_iq")
    assert all(e["reason"] == "PHASE4: script M42: not the robot that moves"
               for e in looks[:7] + looks[8:])
    move = trace["events"][15]
    assert move["robot"] == 7 and move["end"] and move["frac"] == "1"
    assert move["pos"] == looks[7]["dest"] == looks[15]["start"]
    ev = [e for e in finding_evidence(root).get("lem-5.4.12", [])
          if e["check"] == meta["id"]]
    assert len(ev) == 1 and ev[0]["outcome"] == "fail" and ev[0]["refutes"] == "argument"
    assert ev[0]["readings"]["opaque2.counts"] == "assume-seen"


@pytest.mark.parametrize("path, key", [("examples/thesis/lem5.4.7-phase2-m2.json", "o2-m2-foot"),
                                       ("examples/thesis/lem5.4.12-phase4-k2.json",
                                        "o2-phase4-k2")])
def test_examples_are_the_checked_instances(path, key):
    """The two examples of the third round are the instances the tests above decide (so each
    example is run: FSYNC and SSYNC for o2-m2-foot, FSYNC for o2-phase4-k2)."""
    import os

    from kverify.cli._common import load_config

    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    c, ref = load_config(os.path.join(root, path)), CHAPTER5[key]
    assert (c.robots, c.fixed, c.k, c.lights) == (ref.robots, ref.fixed, ref.k, ref.lights)


def test_resumable_enumeration_driver_continues_after_the_last_class(tmp_path):
    """benchmarks/opaque_enumerate_resumable.py (the bounded opaque-2 n = m = 3 run of
    counterexamples/opaque/enumerate-rigid/): each run appends one record per class it checks,
    a second run skips the recorded classes, and --summary counts every record once."""
    import json
    import os
    import subprocess
    import sys

    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    out = str(tmp_path / "o2-n1m1")
    cmd = [sys.executable, os.path.join(root, "benchmarks", "opaque_enumerate_resumable.py"),
           "--grid", "2", "--robots", "1", "--fixed", "1", "--out", out, "--max-states", "20",
           "--timeout", "60", "--kill", "600", "--limit", "1"]
    env = dict(os.environ, PYTHONPATH=root)
    for _ in range(2):
        subprocess.run(cmd, check=True, env=env, capture_output=True, timeout=900)
    subprocess.run(cmd[:-2] + ["--limit", "0", "--summary"], check=True, env=env,
                   capture_output=True, timeout=900)
    recs = [json.loads(x) for x in open(out + ".jsonl")]
    assert len(recs) == 2 and len({r["name"] for r in recs}) == 2
    summary = json.load(open(out + ".summary.json"))
    assert summary["summary"]["instances"] == 2 and summary["summary"]["classes"] == 2
    assert {r["outcome"] for r in summary["instances"]} <= {"verified", "counterexample",
                                                           "incomplete"}


def test_z4_second_component_on_m2_foot_depends_on_the_reading_of_g():
    """Lemma 5.4.7's g (docs/interpretations.md 5.4.3 "Z_4's second component"), by hand on
    o2-m2-foot's FSYNC round, r_i = (-60, 24), r_j = (60, 24) (the side the fixed point
    f = (0, 224) is beyond), p(t) the foot of f on r_i r_j: N_5 stays 1, and g = d(r_i, p) (the
    definition, line 2335) grows from 60 to 180, while g = d(f_j, p) (the proof, line 2344)
    falls from 200 to 40. So Z_4(t') < Z_4(t) holds as proved and fails as defined."""
    from kverify.algorithms.opaque_notions import in_out_h
    from kverify.engine.frames import IDENTITY
    from kverify.geometry import dot, norm2, pt

    m = c5.chapter5_model(c5.Instance5("o2-m2-foot", "fsync", "default", c5.RIGID))
    s0 = m.init_states()[0]
    (a,) = m.actions(s0)
    s1 = m.next_state(s0, a)
    R0, R1 = m.positions(s0), m.positions(s1)
    f = pt(0, 224)

    def foot(p, a, b):
        e = b - a
        return a + e * (dot(p - a, e) / norm2(e))

    assert R1[3] == m.system.plan(s0, 3, IDENTITY)[1][0] == pt(-180, 184)
    n5 = [sum(1 for g in CHAPTER5["o2-m2-foot"].fixed if in_out_h(tuple(R), g)) for R in (R0, R1)]
    assert n5 == [1, 1]
    p0, p1 = foot(f, R0[3], R0[5]), foot(f, R1[3], R1[5])
    assert (norm2(R0[3] - p0), norm2(R1[3] - p1)) == (60 ** 2, 180 ** 2)      # definition
    assert (norm2(f - p0), norm2(f - p1)) == (200 ** 2, 40 ** 2)               # proof


def test_z4_readings_on_m2_foot_as_the_checker_decides_them():
    """Both readings of Lemma 5.4.7's g (reading ``opaque2.z4-g``, docs/interpretations.md
    5.4.3) as checker properties on one exploration of o2-m2-foot (rigid, decided graphs:
    FSYNC 2 states, SSYNC 4): ``definition`` (g = d(r_i, p), line 2335) is violated on the
    script M2 round, ``proof`` (g = d(f_j, p), line 2344) holds; the count alone holds. The
    pair (r_j, f_j) is the top side's other end and the fixed point beyond it."""
    from kverify.algorithms.opaque_algorithm_2 import z4_g2, z4_sides
    from kverify.check import Options, check
    from kverify.check.opaque_properties import measure_property_name, z4_property_name
    from kverify.geometry import pt

    cfg = CHAPTER5["o2-m2-foot"]
    assert z4_sides(cfg.robots, 3, cfg.fixed) == [(5, pt(0, 224))]
    assert [z4_g2(cfg.robots[3], cfg.robots[5], pt(0, 224), g) for g in ("definition", "proof")] \
        == [60 ** 2, 200 ** 2]
    for sched, states in (("fsync", 2), ("ssync", 4)):
        m = c5.chapter5_model(c5.Instance5("o2-m2-foot", sched, "default", c5.RIGID))
        r = check(m, Options(max_states=50, symmetry=True, stop_on_first=False))
        assert r.states == states
        assert r.statuses[z4_property_name("definition")] == "violated"
        assert r.statuses[z4_property_name("proof")] == "holds"
        assert r.statuses[measure_property_name("opaque-2", "PHASE2")] == "holds"


def test_lemma_5_4_7_has_one_check_per_reading_of_g():
    """The registry runs Lemma 5.4.7 under both values of ``opaque2.z4-g`` for every reading set
    and delta of its family (kverify.proofs.chapter5.CLAIM_VARIANTS), each with the reading in
    its name and its evidence."""
    from kverify.proofs.checks import check_tag

    names = []
    c5.register_chapter5(lambda claim, name, method, fn: names.append((claim, name)),
                         lambda b: 1.0)
    mine = [n for c, n in names if c == "lem-5.4.7"]
    sets = dict.fromkeys(i.readings for i in c5.INSTANCES5["opaque-2"])
    assert len(mine) == len(sets) * 2 * 2 and len(set(mine)) == len(mine)
    assert {check_tag(n)["opaque2.z4-g"] for n in mine} == {"definition", "proof"}
    assert c5.claim_spec("lem-5.4.7", "proof")[2] is False     # the whole measure: not partial


@pytest.mark.slow   # 15-90 s: keeps .ci/run under 15 minutes; run with -m slow
def test_check_out_writes_the_phase4_k2_finding_without_its_png(tmp_path, capsys):
    """``kverify check --out`` on o2-phase4-k2 (the found_by command of the committed finding)
    writes the trace and its metadata; the PNG is skipped with one stderr line (z_iq has 7 square
    roots, more than the plot's file decoder admits), and the run ends (it hung in the report of
    the largest coordinate before)."""
    import os

    from kverify.cli import main
    from kverify.fileformat import load_json

    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    cfg = os.path.join(root, "counterexamples", "opaque", "check-input-o2-phase4-k2.config.json")
    args = ["check", cfg, "--model", "opaque-zero-lights", "--algorithm", "opaque-2",
            "--scheduler", "fsync", "--frames", "identity", "--delta", "1000",
            "--max-states", "400", "--no-checkpoint", "--out", str(tmp_path), "--json"]
    for r in c5.READING_SETS["repair-seen"]:
        args += ["--reading", r]
    assert main(args) == 1
    err = capsys.readouterr().err
    name = os.path.basename(PHASE4_K2_FINDING)
    assert "plot skipped" in err and name + ".png" in err
    assert sorted(os.listdir(tmp_path)) == [name + ".json", name + ".trace.json"]
    meta = load_json(str(tmp_path / (name + ".json")))
    assert meta["claim"] == "thm-5.4.16"          # the checker's own claim; committed: lem-5.4.12
    committed = load_json(os.path.join(root, PHASE4_K2_FINDING + ".trace.json"))
    assert load_json(str(tmp_path / (name + ".trace.json")))["events"] == committed["events"]


def test_o2_phase4_k2_delta_tenth_rows_are_registered_and_name_their_budget(monkeypatch):
    """Issue 14, ninth pass: o2-phase4-k2 is in the delta = 1/10 rows of every opaque-2 claim
    again; a row that the budget stopped says which budget (the exploration is replaced by its
    recorded outcome, Incomplete('timeout', 3): measured in docs/modelcheck.md, Chapter 5,
    ninth pass)."""
    from kverify.check.outcome import Incomplete

    z6 = measure_property_name("opaque-2", "PHASE4")
    rows = [i for i in c5.INSTANCES5["opaque-2"] if i.key == "o2-phase4-k2"]
    assert len(rows) == 6 and {i.delta for i in rows} == {"1/10"}
    monkeypatch.setitem(c5.INSTANCES5, "opaque-2", tuple(rows))
    cut = SimpleNamespace(outcome=Incomplete("timeout", 3), states=3, statuses={z6: "unknown"})
    monkeypatch.setattr(c5, "instance5_result", lambda inst, t, max_states=4000: cut)
    monkeypatch.setattr(c5, "instance5_depth_result", lambda inst, t, depth=3, max_states=4000: cut)
    ev = c5.chapter5_evidence("lem-5.4.12", 30.0, "repair-seen")
    assert "o2-phase4-k2" not in ev["bound"]          # no longer "left out"
    assert "timeout 30 s and 4000 states per exploration" in ev["bound"]
    for sched in ("fsync", "ssync"):
        assert (f"o2-phase4-k2/opaque-2/{sched}/repair-seen: incomplete (3 states; {z6}: unknown; "
                "graph not exhaustive; stopped by timeout at 3 states (budget: timeout 30 s, "
                "4000 states)); within 3 rounds: incomplete") in ev["detail"]
    assert ev["outcome"] == "incomplete"


def test_o2_phase4_k2_delta_tenth_default_deadlocks_at_the_start():
    """The delta = 1/10 FSYNC row under the defaults is decided (P1/P16 undecidable: no robot
    moves, a deadlock at t = 0 on a one-state graph), as the rigid row is."""
    inst = c5.Instance5("o2-phase4-k2", "fsync", "default")
    r = check(c5.chapter5_model(inst), Options(max_states=20, symmetry=True, stop_on_first=False))
    assert (r.outcome.name, r.states) == ("counterexample", 1)
    assert r.statuses["termination (every fair run reaches a final configuration)"] == "violated"
    assert c5.budget_text(r, 30) == ""
