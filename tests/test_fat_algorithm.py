"""AlgorithmFatRobot (Chapter 6, Section 6.4): every predicate and movement on hand-built
configurations, the chapter's worked figures (examples/thesis/fig6.*.json), and runs."""

from __future__ import annotations

import os

import pytest

from kverify.algorithms import ALGORITHMS
from kverify.algorithms.base import Snapshot
from kverify.algorithms.fat import algorithm_fat_robot as afr
from kverify.algorithms.fat.circle_formation import (A_set, B_set, Undefined, a_point, c2,
                                                     circle_formation, is_perfect, polygon,
                                                     top_empty_vertex)
from kverify.algorithms.fat.downward_movement import (chain, downward_movement, p_point,
                                                      q_points, z7, z8)
from kverify.algorithms.fat.free_path import free_path, strip_end, strip_robots
from kverify.algorithms.fat.pivot_selection import (nearest_robot, pivot_positions,
                                                    pivot_robot, pivot_selection)
from kverify.algorithms.fat.view import FatView
from kverify.algorithms.registry import ALGORITHM_SPECS
from kverify.fileformat import load
from kverify.geometry import Point, norm2, pt
from kverify.geometry.strips import capsule_disk_sign, strip_disk_sign
from kverify.numbers import Q, sign, sqrt
from kverify.readings import READINGS, Readings

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EX = os.path.join(ROOT, "examples", "thesis")
DEF = Readings()


def _ex(name: str):
    return load(os.path.join(EX, f"{name}.json"))


def _view(c, me: int = 0, readings: Readings = DEF, **kw) -> FatView:
    v = FatView.of(c.robots, me, c.fixed, c.k, readings)
    return v.with_(**kw) if kw else v


def run_sequential(c, readings: Readings = DEF, steps: int = 300):
    """Exact centralised run in the global frame: each step, the first robot (by index) whose
    Compute moves goes rigidly to its first choice. Returns (steps, positions, why)."""
    alg = afr.make_algorithm(readings)
    R = list(c.robots)
    for t in range(steps):
        v = FatView(tuple(R), 0, tuple(c.fixed), c.k, readings)
        if afr.is_uniform_final(v):
            return t, R, "final"
        for i, me in enumerate(R):
            s = Snapshot(tuple(r - me for r in R), i, tuple(f - me for f in c.fixed), c.k,
                         fat=True)
            p = alg(s)
            if not p.is_stay():
                new = me + p.choices[0].dest
                assert all(sign(norm2(new - r) - 4) >= 0 for j, r in enumerate(R) if j != i), \
                    f"step {t}: robot {i} lands on another disk ({p.reason})"
                R[i] = new
                break
        else:
            why = " | ".join(sorted({alg(Snapshot(tuple(r - me for r in R), i,
                                                 tuple(f - me for f in c.fixed), c.k,
                                                 fat=True)).reason
                                     for i, me in enumerate(R)}))
            return t, R, "stuck: " + why
    return steps, R, "budget"


# -- exact strip / capsule predicates (kverify.geometry.strips) -----------------------------

def test_strip_disk_sign_regions():
    a, b = pt(0, 0), pt(0, -2)
    assert strip_disk_sign(pt(2, -1), a, b) == 0          # beside, touching
    assert strip_disk_sign(pt(Q(19, 10), -1), a, b) == -1  # beside, overlapping
    assert strip_disk_sign(pt(0, -3), a, b) == 0          # beyond the end, touching
    assert strip_disk_sign(pt(Q(3, 2), Q(-5, 2)), a, b) == -1   # corner region, inside
    assert strip_disk_sign(pt(Q(7, 4), Q(-11, 4)), a, b) == 1   # corner region, outside
    # an oblique strip: one unit straight beyond the corner b + n (n the unit normal): touching
    c = pt(3, 4) + Point(Q(-4, 5), Q(3, 5)) + Point(Q(3, 5), Q(4, 5))
    assert strip_disk_sign(c, pt(0, 0), pt(3, 4)) == 0
    assert strip_disk_sign(c + Point(Q(1, 100), 0), pt(0, 0), pt(3, 4)) == 1


def test_capsule_contains_strip_plus_end_disks():
    a, b = pt(0, 0), pt(4, 0)
    for c in (pt(2, 2), pt(6, 0), pt(-2, 0), pt(5, 1)):
        s, k = strip_disk_sign(c, a, b), capsule_disk_sign(c, a, b)
        if s < 0:
            assert k < 0   # meeting the strip means overlapping the swept disk
    assert capsule_disk_sign(pt(5, 1), a, b) == -1 and strip_disk_sign(pt(5, 1), a, b) == 0


# -- Definition 6.4.1 (free path) and Figure 6.4 ---------------------------------------------

def test_fig64_free_path_readings():
    A, B = _ex("fig6.4A"), _ex("fig6.4B")
    p = pt(0, -2)
    assert free_path(A.robots, 0, p, DEF)          # Figure 6.4(A): empty
    assert not free_path(B.robots, 0, p, DEF)      # Figure 6.4(B): non-empty
    closed = DEF.set("fat.intersects", "closed")
    assert not free_path(A.robots, 0, p, closed)   # the touching disk counts when closed
    assert strip_end(pt(0, 0), p, DEF) == pt(0, -3)
    assert strip_end(pt(0, 0), p, DEF.set("fat.strip", "destination")) == p


def test_strip_plus_one_sees_beyond_destination():
    R = (pt(0, 0), pt(0, Q(-7, 2)))
    assert strip_robots(R, R[0], pt(0, -2), DEF, (0,)) == (1,)
    assert strip_robots(R, R[0], pt(0, -2), DEF.set("fat.strip", "destination"), (0,)) == ()


# -- DownwardMovement (6.4.1) and Figure 6.5 -------------------------------------------------

def test_fig65a_chain_M_j():
    v = _view(_ex("fig6.5A"))
    assert chain(v, 0, "p") == frozenset({1, 2, 3, 4})
    assert p_point(v, 0) == pt(0, 8)
    moves = downward_movement(v, 0)
    assert [(m.robot, m.dests) for m in moves] == [(4, (pt(3, Q(3, 2)),))]   # case 2(b)
    assert "2(b)" in moves[0].reason


def test_fig65b_chain_N_j_with_pivot():
    c = _ex("fig6.5B")
    R = c.robots + (pt(0, -3),)                      # the pivot right below R_j
    v = FatView(R, 0, c.fixed, c.k, DEF, xdir=1, pivot=5)
    assert 5 in chain(v, 0, "p")
    assert chain(v, 0, "q") == frozenset({1, 2, 3, 4})
    moves = downward_movement(v, 0)                  # case 2(a): the farthest of N_j moves
    assert [(m.robot, m.dests) for m in moves] == [(4, (pt(Q(17, 2), -2),))]


def test_downward_case1_and_2a_empty_N():
    v = FatView.of((pt(0, 0), pt(9, 9)), 0, (pt(20, 20), pt(-20, 20)), 1)
    assert [(m.robot, m.dests) for m in downward_movement(v, 0)] == [(0, (pt(0, -2),))]
    assert downward_movement(v.with_(), 0)[0].reason.startswith("6.4.1 DownwardMovement case 1")
    w = FatView((pt(0, 0), pt(0, -2)), 0, (pt(20, 20), pt(-20, 20)), 1, DEF, xdir=-1, pivot=1)
    assert [(m.robot, m.dests) for m in downward_movement(w, 0)] == [(0, (pt(-2, 0),))]
    one = DEF.set("fat.step", "1")
    u = FatView.of((pt(0, 0),), 0, (pt(20, 20), pt(-20, 20)), 1, one)
    assert p_point(u, 0) == pt(0, -1)


def test_q_points_away_from_axis_without_agreement():
    v = FatView.of((pt(3, 0), pt(0, 5), pt(-3, 0)), 0, (pt(5, 9), pt(-5, 9)), 1)
    assert q_points(v, 0) == (pt(5, 0),)
    assert q_points(v, 2) == (pt(-5, 0),)
    assert set(q_points(v, 1)) == {pt(2, 5), pt(-2, 5)}


def test_z7_z8_measures():
    v = _view(_ex("fig6.5A"))
    k1, size, d1 = z7(v, 0)
    assert (k1, size, d1) == (4, 4, 4)               # squared distances; p recomputed: constant
    ghost = pt(0, 7)                                  # p_j fixed when R_j was selected
    assert z7(v, 0, ghost)[0] == 9
    c = _ex("fig6.5B")
    w = FatView(c.robots, 0, c.fixed, c.k, DEF, xdir=1)
    assert z8(w, 0)[1] == 4


# -- PivotSelection (6.4.2), Definition 6.2.1 and Figure 6.8 --------------------------------

def test_pivot_positions_on_circle():
    v = _view(_ex("fig6.8"))
    p1, p2 = pivot_positions(v)
    f = pt(0, 5)
    assert sign(norm2(p1 - f) - v.rho ** 2) == 0 and p1.x == Q(1, 2) and p2.x == Q(-1, 2)
    assert sign(p1.y - f.y) > 0


def test_pivot_intersection_reading_upper_and_lower():
    # Definition 6.2.1: C(f, rho) meets x = x(f) +- 1/2 twice; reading fat.pivot-intersection
    # (docs/interpretations.md 6.2) picks the point above f (default) or below it, the same
    # in the algorithm's view, the classifier's witness and in the robots' frames (identity,
    # x-flip: the y-axis direction is agreed, l.2450)
    from kverify.configuration import Configuration
    from kverify.models.fat import pivot_positions as model_pivots
    from kverify.models.one_axis import one_axis_facts
    from kverify.numbers import parse_number

    c = _ex("fig6.8")
    f = pt(0, 5)
    low = DEF.set("fat.pivot-intersection", "lower")
    up = pivot_positions(FatView.of(c.robots, 0, c.fixed, c.k))
    down = pivot_positions(FatView.of(c.robots, 0, c.fixed, c.k, low))
    assert up == pivot_positions(FatView.of(c.robots, 0, c.fixed, c.k, DEF))
    rho2 = FatView.of(c.robots, 0, c.fixed, c.k).rho ** 2
    for pos, s in ((up, 1), (down, -1)):
        assert [p.x for p in pos] == [Q(1, 2), Q(-1, 2)]
        assert all(sign(norm2(p - f) - rho2) == 0 and sign(p.y - f.y) == s for p in pos)
    assert [p.y for p in down] == [2 * f.y - p.y for p in up]     # the mirror in y = y(f)
    conf = Configuration(c.robots, c.fixed, c.k)
    for side, pos in (("upper", up), ("lower", down)):
        got = model_pivots(conf, one_axis_facts(conf), side)
        assert [Point(parse_number(p["point"][0]), parse_number(p["point"][1]))
                for p in got] == list(pos)
    # an x-flipped frame (the other frame of the model) sees the same two points, exchanged
    flip = FatView.of(tuple(Point(-r.x, r.y) for r in c.robots), 0,
                      tuple(Point(-g.x, g.y) for g in c.fixed), c.k, low)
    assert [Point(-p.x, p.y) for p in pivot_positions(flip)] == [down[1], down[0]]
    # PivotSelection sends the closest robot to the reading's pivot position
    moves = pivot_selection(FatView.of(c.robots, 0, c.fixed, c.k, low))
    assert moves and all(set(m.dests) <= set(down) for m in moves)


def test_fig68_closest_robot_goes_to_rho2():
    v = _view(_ex("fig6.8"))
    pos = pivot_positions(v)
    assert nearest_robot(v, pos[1]) == [2]
    moves = pivot_selection(v)
    assert [(m.robot, m.dests) for m in moves] == [(2, (pos[1],))]
    assert moves[0].reason.startswith("6.4.2 PivotSelection case 1")


def test_pivot_case2_topmost_asymmetric_side():
    F = (pt(0, 10), pt(0, -10))
    v = FatView.of((pt(-3, 0), pt(3, 0), pt(7, -6)), 0, F, 1)  # R_a = R_b at equal distance
    moves = pivot_selection(v)
    assert "case 2" in moves[0].reason and moves[0].dests[0].x == Q(1, 2)


def test_pivot_case3_axis_robot_steps_aside_or_moves_down():
    F = (pt(0, 10), pt(0, -10))
    v = FatView.of((pt(-3, 0), pt(3, 0), pt(0, 4)), 0, F, 1)   # symmetric, R_y = {r2}
    moves = pivot_selection(v)
    assert [m.robot for m in moves] == [2] and set(moves[0].dests) == {pt(Q(1, 2), 4),
                                                                      pt(Q(-1, 2), 4)}
    # boxed in: neighbours at distance 2 on both sides, the step aside has no free path
    w = FatView.of((pt(-2, 4), pt(2, 4), pt(0, 4)), 0, F, 1)
    moves = pivot_selection(w)
    assert [(m.robot, m.dests) for m in moves] == [(2, (pt(0, 2),))]
    assert "no axis robot can step aside" in moves[0].reason


def test_u4_is_undefined_for_pivot_selection():
    v = _view(_ex("fig6.3"))
    with pytest.raises(Undefined):
        pivot_selection(v)


def test_pivot_robot_detected_and_gives_agreement():
    c = _ex("fig6.8")
    v = _view(c)
    pos = pivot_positions(v)
    R = list(c.robots)
    R[2] = pos[1]
    w = FatView.of(R, 0, c.fixed, c.k)
    assert pivot_robot(w) == (2, -1)


# -- CircleFormation (6.4.3), Definition 6.4.2 ----------------------------------------------

def test_polygon_side_two_and_readings():
    for k in (1, 2, 3, 4, 6):
        v = FatView.of((pt(0, 0),), 0, (pt(0, 0), pt(30, 0)), k)
        P = polygon(v, 0)
        assert len(P) == k
        assert all(sign(norm2(p) - v.rho ** 2) == 0 for p in P)
        if k > 1:
            assert all(sign(norm2(P[i] - P[(i + 1) % k]) - 4) == 0 for i in range(k))
    v2 = FatView.of((pt(0, 0),), 0, (pt(0, 0), pt(30, 0)), 2)
    assert set(polygon(v2, 0)) == {pt(1, 0), pt(-1, 0)}
    top = FatView.of((pt(0, 0),), 0, (pt(0, 0), pt(30, 0)), 2, DEF.set("fat.polygon",
                                                                       "top-vertex"))
    assert set(polygon(top, 0)) == {pt(0, 1), pt(0, -1)}


def test_pivot_circle_has_pivot_vertex_on_top():
    c = _ex("fig6.8")
    v = _view(c)
    pos = pivot_positions(v)
    R = list(c.robots)
    R[2] = pos[1]
    w = FatView.of(R, 0, c.fixed, c.k).with_(xdir=-1, pivot=2)
    P = polygon(w, 0)
    assert pos[1] in P
    assert top_empty_vertex(w, P) != [P.index(pos[1])]
    assert is_perfect(w, 0, P)        # the pivot sits on the highest vertex


def test_A_B_C2_sets():
    F = (pt(0, 4), pt(8, 0))                       # J1; f0 ranks above f1
    R = (pt(0, 5), pt(3, 3), pt(5, -9), pt(9, 0))  # r0 on C(f0), r3 on C(f1)
    v = FatView.of(R, 0, F, 1).with_(xdir=1)
    assert A_set(v, 1) == frozenset({0, 3})
    assert A_set(v, 0) == frozenset({0})
    assert c2(v, 1) and not c2(v, 2)               # y >= y(f_l) - (rho + 1) = -2
    assert B_set(v, 1, range(4)) == frozenset({1})
    sat = DEF.set("fat.A_i", "saturated")
    w = FatView.of(R, 0, F, 1, sat).with_(xdir=1)
    assert A_set(w, 1) == frozenset({0, 3})


def test_perfect_circle_definition():
    F = (pt(0, 0), pt(30, 0))
    # P_0 = {(1, 0), (-1, 0)}; the y-axis is x = 15, so (-1, 0) ranks higher (beta = |x - 15|)
    v = FatView.of((pt(-1, 0), pt(20, 20)), 0, F, 2)
    assert is_perfect(v, 0)
    u = FatView.of((pt(1, 0), pt(20, 20)), 0, F, 2)        # an empty vertex ranks above it
    assert not is_perfect(u, 0)
    w = FatView.of((pt(0, 1), pt(20, 20)), 0, F, 2)        # on the circle, not on a vertex
    assert not is_perfect(w, 0)


def test_circle_formation_cases_1a_1b_1d():
    F = (pt(0, 4), pt(9, 8))
    v = FatView.of((pt(8, 6), pt(3, 9), pt(-5, -9)), 0, F, 1).with_(xdir=1)
    # target f1 (highest); B = {r0, r1}: 1(a), DownwardMovement of the top robot r1
    ms = circle_formation(v, 1, range(3), axis_case=False)
    assert [m.robot for m in ms] == [1] and "1(a)" in ms[0].reason
    w = FatView.of((pt(3, 9), pt(-5, -9)), 0, F, 1).with_(xdir=1)
    ms = circle_formation(w, 1, range(2), axis_case=False)   # 1(b): free, straight to beta
    assert [(m.robot, m.dests) for m in ms] == [(0, (pt(9, 9),))]
    # r1 on C(f0) is not in A_1 (f0 ranks below f1): it is in B_1 (1(b)), literally
    u = FatView.of((pt(-5, -9), pt(0, 5)), 0, F, 1).with_(xdir=1)
    ms = circle_formation(u, 1, range(2), axis_case=False)
    assert ms[0].robot == 1 and "1(b)" in ms[0].reason
    d = FatView.of((pt(-5, -9), pt(6, -9)), 0, F, 1).with_(xdir=1)
    ms = circle_formation(d, 1, range(2), axis_case=False)   # 1(d): the closest from below
    assert [(m.robot, m.dests) for m in ms] == [(1, (pt(9, 9),))] and "1(d)" in ms[0].reason


def test_a_j_on_the_grid_and_exact_emptiness():
    F = (pt(0, 10), pt(30, 10))
    R = (pt(0, -10), pt(0, 0))                       # r1 blocks the vertical path to (0, 11)
    v = FatView.of(R, 0, F, 1).with_(xdir=1)
    beta = pt(0, 11)
    assert not free_path(v.R, 0, beta, DEF)
    a = a_point(v, 0, beta)
    assert a and all(p.y == -10 for p in a)
    for p in a:
        assert sign(p.x * 4 - int(p.x * 4)) == 0     # on the 1/4 grid
        from kverify.algorithms.fat.free_path import strip_empty
        assert strip_empty(v.R, p, beta, DEF, (0,))
        closer = Point(p.x - sign(p.x) * Q(1, 4), p.y)
        assert not strip_empty(v.R, closer, beta, DEF, (0,))
    assert len(a) == 2                               # mirror tie: both (adversary)


def test_circle_formation_case2_two_vertices():
    F = (pt(0, 5), pt(0, -5))
    v = FatView.of((pt(-6, 7), pt(6, 8)), 0, F, 2)   # J3, k = 2 even, target f0 on F_y
    ms = circle_formation(v, 0, range(2), axis_case=True)
    dests = {m.robot: m.dests for m in ms}
    assert dests == {0: (pt(-1, 5),), 1: (pt(1, 5),)}


# -- Algorithm 6.1: dispatch, registration, readings -----------------------------------------

def test_registered_with_readings_and_model():
    spec = ALGORITHM_SPECS["fat-robot"]
    assert spec.models == ("fat-one-axis",) and spec.goal == "uniform" and spec.section == "6.4"
    assert "fat-robot" in ALGORITHMS
    for name in spec.readings:
        assert READINGS[name].scope == ("fat-robot",)
    doc = open(os.path.join(ROOT, "docs", "interpretations.md"), encoding="utf-8").read()
    for name in spec.readings:
        assert f"`{name}`" in doc, f"reading {name} not written up in docs/interpretations.md"


@pytest.mark.parametrize("name,cls", [("fig6.1A", "J1"), ("fig6.1B", "J2"), ("fig6.1C", "J3"),
                                      ("fig6.3", "J3"), ("fig6.8", "J3")])
def test_classes(name, cls):
    assert _view(_ex(name)).cls == cls


def test_final_configuration_stays():
    F = (pt(0, 0), pt(10, 0))
    R = (pt(1, 0), pt(-1, 0), pt(11, 0), pt(9, 0))
    s = Snapshot(R, 0, F, 2, fat=True)
    assert afr.algorithm_fat_robot(s).reason.startswith("final configuration")


def test_u4_stays_with_a_finding():
    c = _ex("fig6.3")
    v = _view(c)
    p = afr.fat_step(v)
    assert p.is_stay() and p.reason.startswith("undefined step")


def test_unsafe_reading_I3_has_no_branch_once_asymmetric():
    c = _ex("fig6.8")
    v = _view(c, readings=DEF.set("fat.unsafe", "I3"))
    p = afr.fat_step(v)
    assert p.is_stay() and "no branch" in p.reason


def test_frame_flip_equivariance():
    """One-axis robots may disagree on +x: mirrored snapshots give mirrored plans."""
    for name in ("fig6.1A", "fig6.1B", "fig6.1C", "fig6.8"):
        c = _ex(name)
        for i, me in enumerate(c.robots):
            s = Snapshot(tuple(r - me for r in c.robots), i, tuple(f - me for f in c.fixed),
                         c.k, fat=True)
            flip = lambda p: Point(-p.x, p.y)   # noqa: E731
            t = Snapshot(tuple(flip(r) for r in s.robots), i, tuple(flip(f) for f in s.fixed),
                         c.k, fat=True)
            a, b = afr.algorithm_fat_robot(s), afr.algorithm_fat_robot(t)
            assert {flip(ch.dest) for ch in a.choices} == {ch.dest for ch in b.choices}


# -- the worked figures, run once each ------------------------------------------------------

@pytest.mark.parametrize("name", ["fig6.1A", "fig6.1B"])
def test_figure_runs_to_uniform_final(name):
    t, R, why = run_sequential(_ex(name))
    assert why == "final", why
    assert t > 0


def test_finding_fig61C_move_to_a_j_lands_on_a_disk():
    """CircleFormation 2(d) moves R_j to a_j along HL_j without any free-path test (l.2634):
    in Figure 6.1(C) rebuilt, the horizontal move crosses and lands on a parked robot's disk.
    Under fat.free-path-guard=always the robot waits for ever instead (a deadlock)."""
    with pytest.raises(AssertionError, match="moves to a_j"):
        run_sequential(_ex("fig6.1C"))
    t, R, why = run_sequential(_ex("fig6.1C"), DEF.set("fat.free-path-guard", "always"))
    assert why.startswith("stuck") and "no free path" in why


def test_finding_fig68_no_a_j_under_plus_one_strip():
    """With the strip of Definition 6.4.1 (1 beyond the destination), the second vertex of the
    pivot circle (k = 3) cannot be reached from below: no a_j exists (l.2590). With the strip
    ending at the destination a robot moves onto another disk (the strip does not cover the
    destination disk); with the swept disk the run completes."""
    t, R, why = run_sequential(_ex("fig6.8"))
    assert why.startswith("stuck") and "no a_j" in why
    with pytest.raises(AssertionError, match="lands on another disk"):
        run_sequential(_ex("fig6.8"), DEF.set("fat.strip", "destination"))
    t, R, why = run_sequential(_ex("fig6.8"), DEF.set("fat.strip", "swept"))
    assert why == "final", why


@pytest.mark.parametrize("reading", [("fat.pool", "own-half"), ("fat.strip", "destination"),
                                     ("fat.polygon", "top-vertex"), ("fat.step", "1")])
def test_fig61B_under_other_readings(reading):
    t, R, why = run_sequential(_ex("fig6.1B"), DEF.set(*reading))
    assert why == "final", why


def test_fig63_never_moves():
    c = _ex("fig6.3")
    t, R, why = run_sequential(c, steps=5)
    assert t == 0 and why.startswith("stuck") and tuple(R) == c.robots


@pytest.mark.parametrize("name", ["fig6.4A", "fig6.4B", "fig6.5A", "fig6.5B"])
def test_procedure_figures_run_once(name):
    """The procedure figures are not n = km instances: one Compute per robot, no exception."""
    c = _ex(name)
    for i, me in enumerate(c.robots):
        s = Snapshot(tuple(r - me for r in c.robots), i, tuple(f - me for f in c.fixed), c.k,
                     fat=True)
        assert afr.algorithm_fat_robot(s).choices


def test_is_uniform_final_on_coinciding_robots_is_false_not_an_error() -> None:
    # a run can reach two robots at one position (a broken variant, a collision the checker
    # reports); the goal test then says "not final" instead of refusing the configuration
    from kverify.classify.final_witness import is_fat_final
    from kverify.configuration import Configuration
    from kverify.geometry.radii import rho_fat

    rho = rho_fat(1)
    F = (pt(-6, 0), pt(6, 0))
    final = (Point(F[0].x, F[0].y + rho), Point(F[1].x, F[1].y + rho))
    assert afr.is_uniform_final(FatView(final, 0, F, 1, DEF))
    assert is_fat_final(Configuration(robots=final, fixed=F, k=1))[0]
    same = (final[0], final[0])
    assert afr.is_uniform_final(FatView(same, 0, F, 1, DEF)) is False
