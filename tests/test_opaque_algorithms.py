"""OpaqueAlgorithm1 / OpaqueAlgorithm2 (Chapter 5): notions, predicates, phases, movements,
readings, equivariance, and the rebuilt figures (examples/thesis/fig5.*.json).

Each test rebuilds a configuration by hand (from the chapter's worked numbers where they
survive) and asserts what the text implies or what kverify found, with the reading named.
"""

from __future__ import annotations

import json
import os
import random

import pytest

from kverify.algorithms.base import Snapshot
from kverify.algorithms.opaque_algorithm_1 import (
    O1View, TABLE_5_2, build_opaque_1, final_phase, m1, opaque_algorithm_1_view, p1, p6, p7,
    p9, p10, p11, phase1, phase3, phase_of, phases_holding, transit_robots)
from kverify.algorithms.opaque_algorithm_2 import (BLUE, RED, TABLE_5_4, build_opaque_2,
                                                   colour_switch_condition, mm1, mm2, p14, p15,
                                                   p18, p19)
from kverify.algorithms.opaque_notions import (Undefined, agreed_ccw, big_circle, fixed_rays,
                                               hull_vertex, in_int_h, in_out_h,
                                               on_hull_boundary, position_chain)
from kverify.algorithms.registry import ALGORITHM_SPECS
from kverify.configuration import Configuration
from kverify.engine.schedulers import model_spec
from kverify.engine.snapshot import fixed_visible, visible
from kverify.geometry import Point, pt
from kverify.numbers import Q, sign
from kverify.readings import Readings

HERE = os.path.dirname(__file__)
EX = os.path.join(HERE, os.pardir, "examples", "thesis")

F3 = (pt(-6, 0), pt(5, 0), pt(0, 10))                  # FASYM, the slots exist (chord)
REPAIR = Readings.parse(["opaque.phase1-clause2=notP7", "opaque.m21-mover=unplaced",
                         "opaque.p7-vacuous=nonempty"])
OPAQUE = model_spec("opaque-complete")


def _load(name: str) -> dict:
    with open(os.path.join(EX, name), encoding="utf-8") as fh:
        return json.load(fh)


def _pts(rows) -> list[Point]:
    return [pt(Q(a), Q(b)) for a, b in rows]


def views_of(R, F, k, readings=Readings(), model=OPAQUE) -> list[O1View]:
    """Each robot's view, translated so that it sits at the origin (as a snapshot)."""
    out = []
    for i in range(len(R)):
        seen = [j for j in range(len(R)) if visible(R, i, j, model)]
        out.append(O1View(tuple(R[j] - R[i] for j in seen), seen.index(i),
                          tuple(f - R[i] for f in F), k, readings))
    return out


def fsync(R, F, k, readings, rounds):
    """FSYNC rounds with identity frames; returns the reasons of the last round and R."""
    R = list(R)
    for _ in range(rounds):
        plans = [opaque_algorithm_1_view(v) for v in views_of(R, F, k, readings)]
        new = [R[i] + plans[i].choices[0].dest for i in range(len(R))]
        if all(a == b for a, b in zip(new, R)):
            return [p.reason for p in plans], R
        R = new
    return [p.reason for p in plans], R


# -- Section 5.2: visibility and the hull --------------------------------------------------
def test_fig51b_vf_sets_seed_line_1731():
    d = _load("fig5.1B.json")
    R, F = _pts(d["robots"]), _pts(d["fixed"])
    zero = model_spec("opaque-zero")
    vf = [{j + 1 for j, f in enumerate(F) if fixed_visible(R, i, f, zero)} for i in range(6)]
    assert vf == [{3}, {1, 2, 3}, {1, 2, 3}, {1, 2}, {2}, {2, 3}]
    full = model_spec("opaque-complete")
    assert all(fixed_visible(R, i, f, full) for i in range(6) for f in F)


def test_fig52_hull_definition_521():
    d = _load("fig5.2.json")
    R, F = _pts(d["robots"]), _pts(d["fixed"])
    assert [on_hull_boundary(R, i) for i in range(8)] == [True] * 5 + [False] * 3
    assert [in_int_h(R, f) for f in F] == [True, True, False]
    assert [in_out_h(R, f) for f in F] == [False, False, True]
    assert all(hull_vertex(R, i) for i in range(5))


def test_hull_non_vertex_robot():
    R = [pt(0, 0), pt(2, 0), pt(4, 0), pt(2, 3)]
    assert on_hull_boundary(R, 1) and not hull_vertex(R, 1)
    assert hull_vertex(R, 0) and hull_vertex(R, 2)


def test_big_circle_p_is_smallest_integer():
    fc, r2, p = big_circle((pt(-4, 0), pt(4, 0)), [pt(9, 0)])
    assert p == 3 and r2 == 144
    assert big_circle((pt(-4, 0), pt(4, 0)), [pt(12, 0)])[2] == 3      # closed disk


def test_rays_beta_order():
    rays = fixed_rays((pt(-2, 0), pt(4, 0), pt(8, 0), pt(-10, 0)))     # F_c = 0
    assert sorted(r.beta for r in rays) == [2, 2]
    for r in rays:   # f_1 farthest first (line 1797)
        assert sign(abs(r.fixed[0].x) - abs(r.fixed[-1].x)) > 0


# -- Section 5.3.2: the slots, under the angle reading --------------------------------------
def test_slots_two_fixed_points_exact_trisection_misses_the_circle():
    """m = 2: alpha_m = pi; at pi/3 the segment F_c z misses C(f, rho) (d sin 60 > rho):
    omega_i(beta k) does not exist. Under the chord reading it does."""
    F = (pt(-6, 0), pt(6, 0))
    rays = fixed_rays(F)
    _, r2, _ = big_circle(F, [pt(0, 12)])
    rho = Q(4)
    with pytest.raises(Undefined):
        position_chain(rays, 0, 1, 1, r2, rho, F, (), angle_reading="exact")
    # exact needs q a power of two: 1/3 is reported undefined before any geometry
    chain = position_chain(rays, 0, 1, 1, r2, rho, F, (), angle_reading="chord")
    assert len(chain) == 1 and chain[0].j == 1


def test_slots_fasym_chord_distinct_and_on_C():
    v = O1View((pt(20, 1), pt(-15, 10), pt(3, -18)), 0, F3, 1)
    zs = [s.z for s in v.slots]
    assert len(zs) == 3 and len(set(zs)) == 3
    assert all(v.on_C(z) for z in zs)
    assert all(v.on_some_fixed_circle(s.omega) for s in v.slots)


def test_agreed_ccw_flips_under_reflection():
    assert agreed_ccw(F3) in (1, -1)
    mirrored = tuple(pt(-f.x, f.y) for f in F3)
    assert agreed_ccw(mirrored) == -agreed_ccw(F3)
    assert agreed_ccw((pt(-1, 0), pt(1, 0), pt(0, 3))) is None          # FREFL


# -- Table 5.1 from the deciding robot -------------------------------------------------------
def test_p9_needs_every_robot_seen():
    R = [pt(20, 1), pt(-15, 10), pt(3, -18)]
    vs = views_of(R, F3, 1)
    assert not any(p9(v) for v in vs)                # no robot on C yet
    hidden = [pt(0, 20), pt(0, 21), pt(0, 22)]        # collinear: the ends do not see each other
    vs = views_of(hidden, F3, 1)
    assert [len(v.R) for v in vs] == [2, 3, 2] and [p1(v) for v in vs] == [False, True, False]
    assert not any(p9(v) for v in vs)


def test_robots_disagree_only_when_someone_misses_a_robot():
    """Whole-configuration predicates (reading opaque.whole-config=visible): robots that see all
    n robots agree on every predicate; a robot that sees fewer may differ."""
    R = [pt(20, 1), pt(-15, 10), pt(3, -18)]
    vs = views_of(R, F3, 1)
    assert all(len(v.R) == 3 for v in vs)
    for fn in (p1, p6, p7, p9, p10, p11, phase1, phase3, final_phase):
        assert len({fn(v) for v in vs}) == 1, fn.__name__
    assert len({phase_of(v) for v in vs}) == 1
    R = [pt(0, 2), pt(0, 5), pt(0, 8)]                 # the middle robot hides the ends
    vs = views_of(R, F3, 1)
    assert [len(v.R) for v in vs] == [2, 3, 2]
    # the F-derived notions never differ
    assert len({v.cls for v in vs}) == 1 and len({v.rho for v in vs}) == 1


def test_p7_vacuous_at_start_is_a_reading():
    R = [pt(20, 1), pt(-15, 10), pt(3, -18)]
    lit = views_of(R, F3, 1, REPAIR.set("opaque.p7-vacuous", "literal"))[0]
    assert p7(lit) and phase_of(lit) == "Phase3"      # nobody on C: c1 holds vacuously
    rep = views_of(R, F3, 1, REPAIR)[0]
    assert not p7(rep) and phase_of(rep) == "Phase1"


def test_transit_literal_and_intended():
    R = [pt(1, 1), pt(-15, 10), pt(3, -18)]
    v = views_of(R, F3, 1)[0]
    assert len(transit_robots(v)) == 1 and p10(v)
    lit = views_of(R, F3, 1, Readings.parse(["opaque.transit=literal"]))[0]
    R0 = [pt(20, 1), pt(-15, 10), pt(3, -18)]
    lit0 = views_of(R0, F3, 1, Readings.parse(["opaque.transit=literal"]))[0]
    assert p11(lit0) and not p11(views_of(R0, F3, 1)[0])   # 'at most two' includes zero
    assert p11(lit)


def test_phase1_literal_overlaps_phase3():
    """Finding (reading opaque.phase1-clause2=literal): once a robot has left C for its circle,
    Phase1's second clause and Phase3's second clause both hold; Algorithm 5.1 runs M1."""
    R = [pt(20, 1), pt(-15, 10), pt(3, -18)]
    literal = REPAIR.set("opaque.phase1-clause2", "literal")
    for _ in range(12):
        vs = views_of(R, F3, 1, REPAIR)
        on_circle = [v.on_some_fixed_circle(v.R[v.me]) for v in vs]
        if any(on_circle) and not all(on_circle):
            break
        plans = [opaque_algorithm_1_view(v) for v in vs]
        R = [R[i] + plans[i].choices[0].dest for i in range(3)]
    else:
        pytest.fail("no robot reached its circle")
    lit = views_of(R, F3, 1, literal)
    assert all({"Phase1", "Phase3"} <= set(phases_holding(v)) for v in lit)
    assert all(phase_of(v) == "Phase1" for v in lit)
    assert all(phase_of(v) == "Phase3" for v in views_of(R, F3, 1, REPAIR))


def test_fig56_run_reaches_final_under_repair_readings():
    d = _load("fig5.6.json")
    R, F = _pts(d["robots"]), _pts(d["fixed"])
    reasons, R = fsync(R, F, 1, REPAIR, 14)
    assert all(r.startswith("final configuration") for r in reasons)
    v = views_of(R, F, 1, REPAIR)[0]
    assert all(v.on_some_fixed_circle(r) for r in v.R)


def test_fig56_default_readings_stop_before_final():
    d = _load("fig5.6.json")
    R, F = _pts(d["robots"]), _pts(d["fixed"])
    reasons, R2 = fsync(R, F, 1, Readings(), 6)
    assert not all(r.startswith("final") for r in reasons)


def test_m1_moves_only_the_nearest_robot_radially():
    R = [pt(20, 1), pt(-15, 10), pt(3, -18)]
    vs = views_of(R, F3, 1, REPAIR)
    plans = [m1(v) for v in vs]
    movers = [i for i, p in enumerate(plans) if not p.is_stay()]
    assert movers == [2]
    dest = plans[2].choices[0].dest + R[2]
    v = vs[2]
    assert v.on_C(dest - R[2])
    fc = v.fc + R[2]
    assert sign((dest - fc).x * (R[2] - fc).y - (dest - fc).y * (R[2] - fc).x) == 0


def test_tables_52_54_shape():
    assert TABLE_5_2["Phase1"] == ("Phase1", "Phase2")
    assert "FINAL" in TABLE_5_4["PHASE5"]


# -- equivariance (disoriented robots) --------------------------------------------------------
_PYTH = [(Q(3, 5), Q(4, 5)), (Q(5, 13), Q(12, 13)), (Q(8, 17), Q(15, 17)), (Q(1), Q(0))]


def _same_points(xs, ys) -> bool:
    """Equal as multisets, by exact equality (expression forms of one number may differ)."""
    ys = list(ys)
    for x in xs:
        for j, y in enumerate(ys):
            if x == y:
                del ys[j]
                break
        else:
            return False
    return not ys


def _frame(rng: random.Random):
    c, s = rng.choice(_PYTH)
    s = s if rng.random() < 0.5 else -s
    refl = rng.random() < 0.5
    scale = Q(rng.randint(1, 7), rng.randint(1, 7))

    def apply(p: Point) -> Point:
        x, y = p.x, (-p.y if refl else p.y)
        return pt((c * x - s * y) * scale, (s * x + c * y) * scale)
    return apply


@pytest.mark.parametrize("seed", range(4))
def test_plans_equivariant_under_rotation_reflection_scale(seed):
    rng = random.Random(seed)
    alg = build_opaque_1(REPAIR)
    R = [pt(20, 1), pt(-15, 10), pt(3, -18)]
    states = [R, [pt(25, 0), pt(-15, 10), pt(3, -18)]]
    for R in states:
        for i in range(len(R)):
            seen = [j for j in range(len(R)) if visible(R, i, j, OPAQUE)]
            loc = [R[j] - R[i] for j in seen]
            fx = [f - R[i] for f in F3]
            g = _frame(rng)
            s0 = Snapshot(tuple(loc), seen.index(i), tuple(fx), 1, "no-axis", None, "obstructed")
            s1 = Snapshot(tuple(g(p) for p in loc), seen.index(i), tuple(g(f) for f in fx), 1,
                          "no-axis", None, "obstructed")
            a, b = alg(s0), alg(s1)
            assert a.reason == b.reason
            assert _same_points([g(c.dest) for c in a.choices], [c.dest for c in b.choices])


# -- OpaqueAlgorithm2 -------------------------------------------------------------------------
def _snap(R, i, F, lights, k=1):
    zero = model_spec("opaque-zero-lights")
    seen = [j for j in range(len(R)) if visible(R, i, j, zero)]
    fx = [f - R[i] for f in F if fixed_visible(R, i, f, zero)]
    return Snapshot(tuple(R[j] - R[i] for j in seen), seen.index(i), tuple(fx), k, "no-axis",
                    tuple(lights[j] for j in seen), "obstructed")


def test_opaque2_phase1_interior_robot_moves_to_a_side():
    R = [pt(0, 0), pt(12, 0), pt(0, 12), pt(2, 3)]
    s = _snap(R, 3, [pt(20, 20)], [BLUE] * 4)
    assert p14(s) and p18(s) and p19(s) and not p15(s)
    plan = mm1(s)
    d = plan.choices[0].dest + R[3]
    assert sign(d.x) == 0 or sign(d.y) == 0                # on a side of H(t)
    assert mm1(_snap(R, 0, [pt(20, 20)], [BLUE] * 4)).is_stay()


def test_opaque2_phase2_vertex_moves_outwards():
    R = [pt(0, 0), pt(6, 0), pt(0, 6)]
    s = _snap(R, 1, [pt(10, 5), pt(1, 1)], [BLUE] * 3)
    assert not p18(s) and p19(s)
    plan = mm2(s)
    assert not plan.is_stay()
    d = plan.choices[0].dest
    assert sign(d.x) > 0                                      # away from the hull


def test_opaque2_undecidable_counts_is_a_finding():
    R = [pt(0, 0), pt(6, 0), pt(0, 6)]
    s = _snap(R, 1, [pt(1, 1)], [BLUE] * 3)
    plan = build_opaque_2(Readings())(s)
    assert plan.is_stay() and plan.reason.startswith("undefined: P1")


def test_opaque2_colour_switch_only_blue_to_red():
    d = _load("fig5.6.json")
    F = _pts(d["fixed"])
    rd = REPAIR.set("opaque2.counts", "assume-seen")
    reasons, R = fsync([pt(40, -20), pt(-40, -21), pt(1, 50)], F, 1, REPAIR, 3)
    assert all(p9(v) and not p6(v) for v in views_of(R, F, 1, REPAIR))   # on C, not suitable
    alg = build_opaque_2(rd)
    seen_switch = False
    for i in range(3):
        s = _snap(R, i, F, [BLUE] * 3)
        if colour_switch_condition(s, rd):
            plan = alg(s)
            assert plan.is_stay() and all(c.light == RED for c in plan.choices)
            seen_switch = True
        s_red = _snap(R, i, F, [RED] * 3)
        assert all(c.light in (None, RED) for c in alg(s_red).choices)
    assert seen_switch


def test_registry_keys_and_models():
    assert ALGORITHM_SPECS["opaque-1"].models == ("opaque-complete",)
    assert ALGORITHM_SPECS["opaque-2"].models == ("opaque-zero-lights",)
    assert "opaque.phase1-clause2" in ALGORITHM_SPECS["opaque-1"].readings


@pytest.mark.parametrize("name", ["fig5.1B.json", "fig5.2.json", "fig5.3B.json", "fig5.6.json"])
def test_examples_load_and_run_once(name):
    d = _load(name)
    c = Configuration(tuple(_pts(d["robots"])), tuple(_pts(d["fixed"])), d["k"])
    alg = build_opaque_1(Readings())
    for i in range(c.n):
        seen = [j for j in range(c.n) if visible(c.robots, i, j, OPAQUE)]
        s = Snapshot(tuple(c.robots[j] - c.robots[i] for j in seen), seen.index(i),
                     tuple(f - c.robots[i] for f in c.fixed), c.k, "no-axis", None,
                     "obstructed")
        plan = alg(s)
        assert plan.choices and plan.reason


def test_every_chapter5_reading_is_written_up():
    from kverify.algorithms.opaque_algorithm_2 import READINGS_2
    from kverify.algorithms.opaque_algorithm_1 import READINGS_1
    with open(os.path.join(HERE, os.pardir, "docs", "interpretations.md"), encoding="utf-8") as fh:
        text = fh.read()
    for name in set(READINGS_1) | set(READINGS_2):
        assert f"`{name}`" in text, name


def test_chapter5_model_check_u1_negative_control_never_final():
    """Theorem 5.3.1 (U1): under every adversary of the bound no final configuration is
    reached (here the robots cannot even pick a master ray: the configuration is symmetric)."""
    from kverify.proofs.chapter5 import Instance5, _outcome, instance5_result
    r = instance5_result(Instance5("o1-u1-k1", "fsync", "default"), 60, 50)
    assert r.statuses["final configuration reached"] == "not-witnessed"
    outcome, _ = _outcome(r, ("final configuration reached",), "thm-5.3.1")
    assert outcome == "pass"                        # a deadlock at t = 0: the graph is exhaustive


def test_chapter5_opaque2_model_has_u2_and_colour_properties():
    from kverify.proofs.chapter5 import Instance5, chapter5_model
    names = [p.name for p in chapter5_model(Instance5("o2-fixed-outside", "fsync")).properties()]
    assert "colour changes only Blue -> Red at the colour switch" in names
    assert "C(t) never in U1 u U2" in names and "fixed points once inside H(t) stay inside" in names
    assert any(n.startswith("measure Z_4 decreases in PHASE2") for n in names)
    names = [p.name for p in chapter5_model(Instance5("o2-u2-k1", "fsync")).properties()]
    assert "C(t) never in U1 u U2" not in names     # the lemma's hypothesis fails there


@pytest.mark.parametrize("seed", range(3))
def test_opaque2_plans_equivariant(seed):
    rng = random.Random(seed)
    alg = build_opaque_2(Readings())
    for R, F in (([pt(0, 0), pt(12, 0), pt(0, 12), pt(2, 3)], [pt(20, 20)]),
                 ([pt(0, 0), pt(6, 0), pt(0, 6)], [pt(10, 5), pt(1, 1)])):
        for i in range(len(R)):
            s0 = _snap(R, i, F, [BLUE] * len(R))
            g = _frame(rng)
            s1 = Snapshot(tuple(g(p) for p in s0.robots), s0.me, tuple(g(f) for f in s0.fixed),
                          1, "no-axis", s0.lights, "obstructed")
            a, b = alg(s0), alg(s1)
            assert a.reason == b.reason
            assert _same_points([g(c.dest) for c in a.choices], [c.dest for c in b.choices])
