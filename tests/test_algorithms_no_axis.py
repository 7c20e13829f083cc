"""AlgorithmNoAxis (Chapter 4): predicates P1-P11, movements m1-m6, Tables 4.1-4.3, A1 in a
wedge frame, equivariance under rotations/reflections/scales, and the examples of
examples/thesis/fig4.*.json run once each (rigid FSYNC, exact)."""

from __future__ import annotations

import glob
import json
import os
import random

import pytest

from kverify.algorithms import get_algorithm
from kverify.algorithms.base import Snapshot
from kverify.models.goal import is_final
from kverify.algorithms.no_axis import algorithm_no_axis as ana
from kverify.algorithms.no_axis import move_to_line as mtl
from kverify.algorithms.no_axis import symmetry_breaking as sb
from kverify.algorithms.no_axis.common import Scene, in_wedge, within_angle
from kverify.algorithms.registry import ALGORITHM_SPECS
from kverify.configuration import Configuration
from kverify.engine.frames import PYTHAGOREAN, Frame
from kverify.fileformat import from_dict
from kverify.geometry import Point, cross, dot, norm2, pt
from kverify.numbers import Q, sign, sqrt
from kverify.readings import Readings

EX = os.path.join(os.path.dirname(__file__), "..", "examples", "thesis")
F2 = (pt(-4, 0), pt(4, 0))           # FMULT, rho_1 = 8, rho = 8/3, unit (rho1) = 8


def scene(robots, fixed, k=1, me=0, **readings):
    c = Configuration(tuple(pt(*r) if isinstance(r, tuple) else r for r in robots),
                      tuple(pt(*f) if isinstance(f, tuple) else f for f in fixed), k)
    rd = Readings(tuple((k_.replace("_", "-", 0), v) for k_, v in readings.items()))
    return Scene(c, me, rd)


def snap(c: Configuration, i: int, frame: Frame | None = None) -> Snapshot:
    me = c.robots[i]
    f = frame or Frame()
    return Snapshot(tuple(f.to_local(me, r) for r in c.robots), i,
                    tuple(f.to_local(me, q) for q in c.fixed), c.k, agreement="no-axis")


def run_rigid(c: Configuration, steps: int = 40):
    """Rigid FSYNC run in the global frame; returns (configurations, last plans)."""
    seen = [c]
    for _ in range(steps):
        plans = [ana.algorithm_no_axis(snap(c, i)) for i in range(c.n)]
        new = tuple(r + p.choices[0].dest for r, p in zip(c.robots, plans))
        if new == c.robots:
            return seen, plans
        if len(set(new)) < len(new):
            return seen + ["collision"], plans
        c = Configuration(new, c.fixed, c.k)
        seen.append(c)
    return seen, None


# -- exact angle tests (common) -----------------------------------------------------------------
@pytest.mark.parametrize("v,m,inside", [((1, 1), 4, True), ((1, 2), 4, False), ((0, 1), 2, True),
                                        ((-1, 1), 2, False), ((-1, 0), 1, True),
                                        ((1, -1), 4, True), ((3, 1), 6, True),
                                        ((1, 1), 5, False)])
def test_within_angle_matches_the_angle(v, m, inside):
    assert within_angle(pt(1, 0), pt(*v), m) is inside


# -- SymmetryBreaking (Section 4.4.1) ----------------------------------------------------------
def test_p1_then_m1_moves_out_along_h_j_to_D_plus_2():
    sc = scene([(0, 1), (0, -3)], F2, me=1)        # symmetric about x = 0, both robots on it
    assert sb.symmetric_lines_with_robots(sc) and sb.p1(sc) and not sb.p2(sc)
    assert sb.big_d(sc) == 0                         # R \ Z empty: reading no-axis.D-empty=zero
    plan = sb.m1(sc)
    assert [c.dest for c in plan.choices] == [pt(0, -13)]   # to (0, -16): D + 2 rho_1 = 16
    assert sb.m1(scene([(0, 1), (0, -3)], F2, me=0)) is None  # r0 is not in L_R


def test_p2_and_m2_two_tangent_points_on_h_plus_minus():
    sc = scene([(0, 1), (0, -16)], F2, me=1)
    assert sb.p2(sc) and not sb.p1(sc) and sb.sb_phase(sc) == "¬P1∧P2"
    reg = sb.region(sc, pt(0, -1))
    assert reg.m == 4                                # alpha = pi/2, p = 2 (f at pi/2 is within)
    dests = {c.dest for c in sb.m2(sc).choices}
    assert dests == {pt(16, 0), pt(-16, 0)}          # (+-16, -16) relative to r1 = (0, -16)


def test_p3_and_m3a_towards_f_c_to_D_j2_plus_2():
    sc = scene([(0, 1), (16, -16)], F2, me=1)
    assert not sb.p1(sc) and not sb.p2(sc) and sb.p3(sc)
    plan = sb.m3(sc)
    (d,) = [c.dest for c in plan.choices]
    p = pt(16, -16) + d
    assert sign(norm2(p) - 17 * 17) == 0 and sign(cross(p, pt(1, -1))) == 0   # D_j2 + 2 = 17
    assert "m3(a)" in plan.reason


def test_d_j2_readings_change_p3():
    base = [(0, 1), (16, -16)]
    assert sb.p3(scene(base, F2, me=1))
    sc_d = Scene(scene(base, F2).c, 1, Readings((("no-axis.D_j2", "D"),)))
    assert sb.d_j2(sc_d, sb.region(sc_d, pt(1, 0))) == sb.big_d(sc_d)
    lone = [(5, 1), (-5, -7)]                       # Region(-x) (x <= 0) holds r1 alone
    sc0 = Scene(scene(lone, F2).c, 1, Readings((("no-axis.D_j2", "second-farthest-zero"),)))
    reg = sb.region(sc0, pt(-1, 0))
    assert sb.d_j2(scene(lone, F2, me=1), reg) is None and sb.d_j2(sc0, reg) == 0


def test_m3b_avoids_a_virtual_position_on_the_path():
    # r1 = (24, 10), D_j1 - D_j2 = 26 - 13/2 > 16; the virtual position (6, 5/2) (mirror of
    # r0 = (6, -5/2) in the x-axis, a line of L') lies on the segment r1 F_c.
    sc = scene([(6, Q(-5, 2)), (24, 10)], F2, me=1)
    assert sb.p3(sc) and not sb.p1(sc) and not sb.p2(sc)
    plan = sb.m3(sc)
    assert "m3(b)" in plan.reason
    for c in plan.choices:
        p = pt(24, 10) + c.dest
        assert sign(cross(p, pt(24, 10))) != 0          # off the blocked ray
        assert sign(norm2(p) - (Q(13, 2) + 16) ** 2) == 0  # d(F_c, p3) = D_j2 + 2


def test_table_4_1_rows():
    assert sb.TABLE_4_1["P1"] == ("P1", "¬P1∧P2")
    assert "¬(P1∨P2∨P3)" in sb.TABLE_4_1["¬P1∧¬P2∧P3"]


# -- MovetoLine (Section 4.4.2) ----------------------------------------------------------------
FPAR = ((0, 0), (4, 0), (5, 2), (1, 2))            # parallelogram: FCHIR, l = 2


def test_w1_wedges_partition_the_plane():
    sc = scene([(0, 1), (-1, 0), (4, -1), (7, 3)], FPAR)
    ws = mtl.w1(sc)
    assert sc.cls == "FCHIR" and len(ws) == 2
    for p in [pt(0, 1), pt(-1, 0), pt(4, -1), pt(7, 3), pt(9, -9), pt(Q(5, 2), 1) + pt(3, 0)]:
        assert sum(mtl.in_v(w, p) for w in ws) == 1


def _p4_config():
    """FCHIR parallelogram: wedge V_i with both fixed points saturated and a surplus robot."""
    base = scene([(0, 1)], FPAR)
    ws = mtl.w1(base)
    rho = base.rho
    i = 0
    fixed = [j for j, f in enumerate(base.c.fixed) if mtl.in_v(ws[i], f)
             and sign(norm2(f - base.fc)) != 0]
    robots = []
    for j in fixed:
        f = base.c.fixed[j]
        for off in (Point(rho, Q(0)), Point(-rho, Q(0)), Point(Q(0), rho), Point(Q(0), -rho)):
            if mtl.in_v(ws[i], f + off):
                robots.append(f + off)
                break
    far = base.fc + ws[i].y_axis * 3            # deep inside V_i, on no circle
    other = base.fc - ws[i].y_axis * 3          # in the other wedge
    c = Configuration(tuple(robots) + (far, other), base.c.fixed, 1)
    return Scene(c, len(robots)), i


def test_p4_surplus_wedge_destination_line_and_movement():
    sc, i = _p4_config()
    ws = mtl.w1(sc)
    assert sc.cls == "FCHIR" and mtl.p4(sc) and mtl.surplus_w1(sc, ws[i])
    assert not mtl.surplus_w1(sc, ws[1 - i])
    (d,) = mtl.destination_lines(sc, ws, i, True)
    assert d == ws[i].end                                      # T_{i+1}
    pool = mtl.surplus_robots(sc, mtl.v_members(sc, ws[i])[1])
    assert pool == [sc.me] and mtl.candidates(sc, pool, d) == [sc.me]
    me = sc.c.robots[sc.me]
    x = mtl.foot(sc, me, d)
    assert sign(dot(x - me, d)) == 0                           # perpendicular foot on T_{i+1}
    cond = mtl.condition(sc, x)
    plan = mtl.move_to_line(sc, ws, i, True)
    assert not plan.is_stay() and mtl.TABLE_4_2[("P4", cond)][0] in plan.reason
    assert ana.phase(sc) == "P4"


def test_conditions_c1_c2_c3():
    sc, i = _p4_config()
    me = sc.c.robots[sc.me]
    sat = [sc.c.fixed[j] for j in sc.saturated()]
    assert sat and mtl.c1(sc, sat[0])                          # through a saturated circle
    assert mtl.condition(sc, sat[0]) == "c1"
    near = me + (me - sc.fc) * Q(1, 100)                         # a step away from F_c: clear
    assert mtl.c3(sc, near) and not mtl.c2(sc, near)
    other = sc.c.robots[-1]
    beyond = me + (other - me) * 2                               # r_i x passes through a robot
    assert mtl.condition(sc, beyond) in ("c1", "c2")
    if not mtl.c1(sc, beyond):
        assert mtl.c2(sc, beyond)


# -- AlgorithmNoAxis (Section 4.4.3) -----------------------------------------------------------
def load(name: str) -> Configuration:
    with open(os.path.join(EX, name + ".json")) as fh:
        return from_dict(json.load(fh))


def test_phases_p6_to_p11_on_the_examples():
    assert ana.phase(Scene(load("fig4.2A-fasym"), 0)) == "P6"
    assert ana.phase(Scene(load("fig4.2B-frefl"), 0)) == "P6"
    assert ana.phase(Scene(load("fig4.2D-fchir"), 0)) == "P8"
    assert ana.phase(Scene(load("fig4.2F-fmult"), 0)) == "P11"
    assert ana.phase(Scene(load("fig4.8-symmetry-breaking"), 0)) == "A2"
    sc = Scene(load("fig4.17-p9-centre"), 0)
    assert ana.phase(sc) == "P9" and ana.p9(sc) and not ana.p7(sc)


def test_p10_fixed_point_on_a_wedge_boundary():
    # F: (+-4, 0), (0, +-2) (lines: the axes, both in L') and (+-3, +-3) on the bisectors B
    F = [(4, 0), (-4, 0), (0, 2), (0, -2), (3, 3), (-3, 3), (3, -3), (-3, -3)]
    base = scene([(10, 1)], F)
    r = pt(4, 0) + Point(base.rho, Q(0))                          # saturates (4, 0)
    sc = scene([r, (10, 1)], F)
    assert sc.cls == "FMULT" and ana.p10(sc) and ana.p11(sc)
    ws = mtl.w2(sc)
    (i,) = ana.p10_wedges(sc)
    assert mtl.fixed_in_w2(sc, ws[i]) == [0]
    assert sorted(ana.boundary_fixed(sc, ws[i])) == [4, 6]


def test_a1_members_reading_on_the_p8_deadlock():
    # the P8 deadlock of fchir3x3-rho-a-n4k1-c527 after its m_4 (i) step: (6, 4) lies on
    # C((6, 3), 1) but in V_up; V_down u T_right holds (6, 0) (unsaturated) and (6, 3)
    F = (pt(3, 3), pt(3, 6), pt(6, 0), pt(6, 3))
    c = Configuration((pt(2, 3), pt(2, 6), pt(5, 3), pt(6, 4)), F, 1)
    moves = {}
    for value in ("position", "circle"):
        rd = Readings((("no-axis.A1-members", value),))
        sc = Scene(c, 0, rd)
        assert sc.cls == "FCHIR" and ana.phase(sc) == "P8"
        moves[value] = [i for i in range(c.n) if any(
            not ch.is_stay() for ch in ana.algorithm_no_axis(
                Snapshot(robots=c.robots, me=i, fixed=F, k=1, agreement="no-axis"), rd).choices)]
    assert moves["position"] == []                 # the deadlock: nobody moves
    assert moves["circle"] != []                   # A1 sees both robots of C((6, 3), 1)
    assert "no-axis.A1-members" in ALGORITHM_SPECS["no-axis"].readings


def test_table_4_3_transitions():
    a = Scene(load("fig4.8-symmetry-breaking"), 0)
    b = Scene(load("fig4.2F-fmult"), 0)
    assert ana.table_4_3_allows(a, b) is True              # A2 -> P11
    assert ana.table_4_3_allows(b, a) is not True          # P11 -> A2 is outside Table 4.3
    assert ana.TABLE_4_3["P6"] == ("P6",)


def test_a1_in_a_wedge_uses_the_chapter4_radius():
    c = load("fig4.2F-fmult")
    seen, _ = run_rigid(c)
    last = seen[-1]
    rho = sqrt(norm2(c.fixed[0] - c.fixed[1])) / 3
    assert is_final(last.fixed, last.robots, last.k, rho)


def test_registered_with_its_readings():
    spec = ALGORITHM_SPECS["no-axis"]
    assert spec.models == ("no-axis",) and spec.goal == "final" and spec.section == "4.4"
    assert "no-axis.D_j2" in spec.readings
    alg = spec.build(Readings((("no-axis.P7-frame", "stay"),)))
    s = snap(load("fig4.17-p9-centre"), 0)
    assert alg(s).is_stay() and not get_algorithm("no-axis")(s).is_stay()


# -- equivariance (the robots are completely disoriented) -------------------------------------
def _frames(rng: random.Random, n: int):
    out = []
    for _ in range(n):
        co, si = rng.choice(PYTHAGOREAN)
        if rng.random() < 0.5:
            si = -si
        m = (co, -si, si, co)
        if rng.random() < 0.5:
            m = (-m[0], m[1], -m[2], m[3])
        out.append(Frame(Q(rng.randint(1, 9), rng.randint(1, 9)), m))
    return out


def _states():
    out = []
    for name in ("fig4.2A-fasym", "fig4.2B-frefl", "fig4.2D-fchir", "fig4.2F-fmult",
                 "fig4.8-symmetry-breaking", "fig4.17-p9-centre"):
        seen, _ = run_rigid(load(name), steps=8)
        out.extend(s for s in seen if isinstance(s, Configuration))
    return out


def test_plans_are_equivariant_under_rotation_reflection_scale():
    rng = random.Random(4)
    states = _states()
    assert len(states) >= 15
    checked = 0
    for c in states:
        for i in range(c.n):
            ref = ana.algorithm_no_axis(snap(c, i))
            ref_d = {r for r in (c.robots[i] + ch.dest for ch in ref.choices)}
            for fr in _frames(rng, 2):
                p = ana.algorithm_no_axis(snap(c, i, fr))
                got = {fr.to_global(c.robots[i], ch.dest) for ch in p.choices}
                assert got == ref_d, (c, i, fr, ref.reason, p.reason)
                checked += 1
    assert checked >= 60


def test_local_unit_reading_is_not_scale_invariant():
    c = load("fig4.8-symmetry-breaking")
    alg = ALGORITHM_SPECS["no-axis"].build(Readings((("no-axis.unit", "local"),)))
    a = alg(snap(c, 1))
    b = alg(snap(c, 1, Frame(Q(1, 4))))
    fr = Frame(Q(1, 4))
    assert {c.robots[1] + ch.dest for ch in a.choices} != {
        fr.to_global(c.robots[1], ch.dest) for ch in b.choices}


# -- the examples, run once each ---------------------------------------------------------------
@pytest.mark.parametrize("path", sorted(glob.glob(os.path.join(EX, "fig4.*.json")))
                         + [os.path.join(EX, "thm4.3.1-k1.json")])
def test_example_runs(path):
    name = os.path.basename(path)[:-5]
    c = load(name)
    seen, plans = run_rigid(c)
    last = seen[-1]
    if name == "thm4.3.1-k1":             # Theorem 4.3.1 under the symmetric (FSYNC) schedule
        assert last == "collision"
        return
    if name == "fig4.8-symmetry-breaking":   # finding: MovetoLine in a half-plane wedge (m = 2)
        assert isinstance(last, Configuration) and plans is not None
        assert any("x = r_i" in p.reason for p in plans)
        assert [ana.phase(Scene(s, 0)) for s in seen[:4]] == ["A2", "A2", "A2", "P11"]
        return
    rho = sqrt(min(norm2(f - g) for f in c.fixed for g in c.fixed if f != g)) / 3
    assert is_final(last.fixed, last.robots, last.k, rho), name


def test_seeded_fixed_group_equals_the_computed_group():
    """``seed_fixed_group`` (the group of F - f_0, memoized on its rational key, translated back)
    gives exactly the group ``automorphism_group`` computes on the local, algebraic F: FMULT,
    FREFL, FASYM, FCHIR, a fixed point at F_c, a square; robot offsets with square roots;
    identity, rotation and reflected-rotation frames."""
    from kverify.algorithms.no_axis.common import seed_fixed_group
    from kverify.configuration import Configuration
    from kverify.geometry import pt
    from kverify.numbers import Q, sqrt
    from kverify.symmetry.automorphisms import automorphism_group
    from kverify.symmetry.config_groups import fixed_group

    fs = [((-4, 0), (4, 0)), ((-4, 0), (4, 0), (0, 6)), ((-4, 0), (5, 0), (0, 6)),
          ((0, 0), (4, 0), (5, 2), (1, 2)), ((-4, 0), (4, 0), (0, 0)),
          ((1, 1), (-1, 1), (-1, -1), (1, -1))]
    shifts = [(sqrt(Q(2)), Q(1, 3)), (Q(3), sqrt(Q(5)) - 1), (sqrt(Q(3)) + sqrt(Q(2)), Q(0))]
    frames = [(1, 0, 0, 1), (Q(3, 5), Q(-4, 5), Q(4, 5), Q(3, 5)),
              (Q(-6, 5), Q(-8, 5), Q(-8, 5), Q(6, 5))]
    kinds = set()
    for F in fs:
        for sx, sy in shifts:
            for a, b, c, d in frames:
                loc = tuple(pt(a * (x - sx) + b * (y - sy), c * (x - sx) + d * (y - sy))
                            for x, y in F)
                ref = automorphism_group(list(loc), None)
                assert seed_fixed_group(loc)
                got = fixed_group(Configuration((pt(99, 99),), loc, 1))
                assert got == ref and got.points == ref.points, (F, sx, sy, a)
                kinds.add((ref.order, len(ref.axes)))
    assert len(kinds) >= 4          # not vacuous: several group types
    assert not seed_fixed_group((pt(sqrt(Q(2)), 0), pt(0, 0)))   # F - f_0 irrational: no seed
