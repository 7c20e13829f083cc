"""The obstruction check: known cases, its witnesses (replayed), and its agreement with the
thesis for n = km (Theorems 3.3.1, 4.3.1, 5.3.1, 6.3.1 should coincide with it)."""

from __future__ import annotations

from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from kverify.classify import classify_all
from kverify.classify.final_witness import construct_final, is_final, model_rho
from kverify.classify.findings import GROUPS, orbit
from kverify.classify.obstruction import (aut_group, is_free_on_robots, obstruction, subgroups,
                                          subset_sum, y_axis_group)
from kverify.configuration import Configuration
from kverify.geometry import Point, pt
from kverify.numbers import Q, sqrt

# --------------------------------------------------------------------------- strategies

seeds = st.tuples(st.integers(-3, 3), st.integers(-3, 3))


@st.composite
def symmetric_configs(draw, regime: str | None = "n=km"):
    """A union of orbits of one of the rational point groups, maybe translated and scaled."""
    gname = draw(st.sampled_from(sorted(GROUPS)))
    gens = GROUPS[gname]
    fixed: list[tuple[int, int]] = []
    for s in draw(st.lists(seeds, min_size=1, max_size=2)):
        fixed += [p for p in orbit(s, gens) if p not in fixed]
    robots: list[tuple[int, int]] = []
    for s in draw(st.lists(seeds, min_size=1, max_size=3)):
        robots += [p for p in orbit(s, gens) if p not in robots]
    assume(len(robots) + len(fixed) <= 12)
    n, m = len(robots), len(fixed)
    if regime == "n=km":
        assume(n % m == 0)
        k = n // m
    else:
        k = draw(st.integers(1, 4))
    scale = Q(draw(st.integers(1, 3)), draw(st.integers(1, 2)))
    sx, sy = Q(draw(st.integers(-5, 5)), 3), Q(draw(st.integers(-5, 5)), 2)
    mk = lambda xy: Point(Q(xy[0]) * scale + sx, Q(xy[1]) * scale + sy)  # noqa: E731
    return Configuration(robots=tuple(map(mk, robots)), fixed=tuple(map(mk, fixed)), k=k)


# --------------------------------------------------------------------------- known cases


def _c(robots, fixed, k):
    return Configuration(robots=tuple(pt(*r) for r in robots),
                         fixed=tuple(pt(*f) for f in fixed), k=k)


def test_mirror_pair_around_on_axis_fixed_point_odd_k() -> None:
    c = _c([(-1, 1), (1, 1)], [(0, 2), (0, -2)], 1)
    ob = obstruction(c, y_axis_group(c))
    assert ob.found and ob.adversary[1].reflection
    assert {lab for lab, _ in ob.offending} == {"f0", "f1"}


def test_robot_on_axis_breaks_the_reflection() -> None:
    c = _c([(-1, 1), (1, 1), (0, 5)], [(0, 2), (0, -2), (0, -5)], 1)
    ob = obstruction(c, y_axis_group(c))
    assert not ob.found
    assert ob.unfree_robots == ("r2",)
    assert len(ob.adversary) == 1


def test_subgroup_adversary_when_some_robot_is_on_another_axis() -> None:
    # D2 (axes x = 0 and y = 0): fixed points on the y-axis, robots (+-2, 0) on the x-axis and
    # a free orbit. The whole group fixes (+-2, 0) but the reflection in x = 0 moves every robot
    # and fixes the fixed points on it: Theorem 4.3.1 and the obstruction both apply.
    c = _c([(-2, 0), (2, 0), (1, 1), (-1, 1), (1, -1), (-1, -1)], [(0, 3), (0, -3)], 3)
    G = aut_group(c, lights=False)
    assert G.order == 4
    ob = obstruction(c, G)
    assert ob.found and len(ob.adversary) == 2 and "r0" in ob.unfree_robots
    rep = classify_all(c, ["no-axis"])["models"]["no-axis"]
    assert rep["verdict"] == "unsolvable" and rep["agree"] is True


def test_slack_subset_sum() -> None:
    assert subset_sum([1, 2, 2], 4) == (1, 2)
    assert subset_sum([2, 2], 1) is None
    assert subset_sum([], 0) == ()


def test_i4_slack_parity_obstruction_matches_theorem_3_7_1() -> None:
    # I4, k = 2, m = 4 (two mirror pairs), n = 6: p1 = 3 is odd, so no symmetric choice of
    # saturated circles exists (Figure 3.16(A)'s numbers)
    c = _c([(-1, 0), (1, 0), (-5, 0), (5, 0), (-5, 6), (5, 6)],
           [(-3, 3), (3, 3), (-3, -3), (3, -3)], 2)
    rep = classify_all(c, ["one-axis"])["models"]["one-axis"]
    assert rep["verdict"] == "unsolvable" and rep["theorems"] == ["3.7.1"]
    assert rep["obstruction"]["found"] and rep["obstruction"]["p1"] == 3
    assert rep["agree"] is True


def test_subgroups_of_d4() -> None:
    c = _c([(2, 1), (1, 2), (-1, 2), (-2, 1), (-2, -1), (-1, -2), (1, -2), (2, -1)],
           [(3, 0), (0, 3), (-3, 0), (0, -3)], 2)
    G = aut_group(c, lights=False)
    assert G.order == 8
    orders = sorted(len(H) for H in subgroups(G))
    # D4 has 10 subgroups: 1, five of order 2, three of order 4, itself
    assert orders == [1, 2, 2, 2, 2, 2, 4, 4, 4, 8]
    assert all(is_free_on_robots(H, c.n) for H in subgroups(G))


def test_algebraic_coordinates_rotation_of_order_three() -> None:
    # F: an equilateral triangle; R: a free C3-orbit; k = 1 -- built with sqrt(3)
    h = sqrt(Q(3)) / 2
    F = (Point(Q(4), Q(0)), Point(Q(-2), 4 * h), Point(Q(-2), -4 * h))

    def rot(p: Point) -> Point:
        return Point(-p.x / 2 - h * p.y, h * p.x - p.y / 2)

    r0 = Point(Q(1), Q(2))
    R = (r0, rot(r0), rot(rot(r0)))
    c = Configuration(robots=R, fixed=F, k=1)
    G = aut_group(c, lights=False)
    assert G.order == 3
    ob = obstruction(c, G)
    assert not ob.found and len(ob.adversary) == 3
    d = construct_final(c, ob, model_rho(c, "no-axis"))
    assert is_final(d, model_rho(c, "no-axis"), c.n)[0]
    _assert_invariant_and_free(d, ob)


# --------------------------------------------------------------------------- witnesses


def _assert_invariant_and_free(d: Configuration, ob) -> None:
    robots = list(d.robots)
    for e in ob.adversary:
        images = [e.iso.apply(r) for r in robots]
        assert all(any(q == r for r in robots) for q in images), "not invariant"
        if not e.is_identity():
            assert all(q != r for q, r in zip(images, robots)), "a robot is fixed"
    for e in ob.adversary:
        assert all(e.iso.apply(f) in d.fixed for f in d.fixed)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.filter_too_much,
                                                                 HealthCheck.too_slow])
@given(symmetric_configs(regime=None))
def test_no_obstruction_comes_with_a_checked_symmetric_final_configuration(c) -> None:
    for model, G in (("one-axis", y_axis_group(c)), ("no-axis", aut_group(c, lights=False))):
        ob = obstruction(c, G)
        if ob.found:
            continue
        rho = model_rho(c, model)
        d = construct_final(c, ob, rho)
        ok, why = is_final(d, rho, c.n)
        assert ok, why
        _assert_invariant_and_free(d, ob)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.filter_too_much,
                                                                 HealthCheck.too_slow])
@given(symmetric_configs(regime=None))
def test_found_obstruction_evidence_is_consistent(c) -> None:
    for G in (y_axis_group(c), aut_group(c, lights=False)):
        ob = obstruction(c, G)
        if not ob.found:
            continue
        H = ob.adversary
        assert is_free_on_robots(H, c.n) and len(H) > 1
        if c.n >= c.k * c.m:
            assert ob.offending and all(c.k % s != 0 for _, s in ob.offending)
        else:
            good = [len(o) for o, s in ob.orbits if c.k % s == 0]
            assert subset_sum(good, c.n // c.k) is None


# --------------------------------------------------------------------------- agreement


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.filter_too_much,
                                                                  HealthCheck.too_slow])
@given(symmetric_configs(regime="n=km"))
def test_for_n_equals_km_thesis_and_obstruction_coincide(c) -> None:
    rep = classify_all(c, ["one-axis", "no-axis", "opaque-complete", "opaque-zero-lights",
                           "fat-one-axis"])
    for key, mr in rep["models"].items():
        assert mr["agree"] in (True, None), (key, mr["verdict"], mr["obstruction"]["argument"])
        if key in ("one-axis", "no-axis", "opaque-complete"):
            assert mr["agree"] is True


def test_centre_fixed_point_rotation_cannot_obstruct_at_n_equals_km() -> None:
    # The lead's suspected gap of Theorem 4.3.1 (a rotation about a fixed point at F_c whose
    # order does not divide k) needs |H| | n = km and m = 1 (mod |H|) for a cyclic H, hence
    # |H| | k: exhaustively over C4-symmetric instances with the centre as a fixed point.
    from kverify.classify.findings import symmetric_instances

    count = 0
    for c in symmetric_instances(groups=["C4", "C2", "D2", "D4"], radius=2, max_points=9,
                                 ks=(1, 2, 3, 4)):
        if c.n != c.k * c.m or Point(Q(0), Q(0)) not in c.fixed:
            continue
        count += 1
        ob = obstruction(c, aut_group(c, lights=False))
        if ob.found:   # then a reflection through a fixed point does it (Theorem 4.3.1)
            assert any(e.reflection for e in ob.adversary)
    assert count > 50


def test_rotation_only_obstruction_outside_n_equals_km_is_reported_with_open_verdict() -> None:
    # F: square corners and the centre; R: a chiral C4-orbit, so Aut(C) = C4 (no reflection).
    # n = 4 < km = 10, p1 = 2: the only good orbit is the square (4 points), and the centre has
    # |H_f| = 4, which does not divide k = 2: the rotation alone obstructs. Chapter 4 covers
    # only n = km, so the verdict is open and agree is None.
    c = _c([(-2, -1), (-1, 2), (1, -2), (2, 1)], [(-2, -2), (-2, 2), (2, -2), (2, 2), (0, 0)], 2)
    rep = classify_all(c, ["no-axis"])["models"]["no-axis"]
    ob = rep["obstruction"]
    assert ob["found"] and ob["adversary"]["kind"] == "cyclic" and ob["adversary"]["order"] == 4
    assert ob["p1"] == 2 and {"fixed": "f4", "stabilizer": 4} in ob["offending"]
    assert rep["verdict"] == "open" and rep["agree"] is None


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.filter_too_much,
                                                                 HealthCheck.too_slow])
@given(symmetric_configs(regime=None), st.sampled_from([1, 2, 3, 4, 6]))
def test_fat_symmetric_final_is_uniform_invariant_and_free(c, k) -> None:
    from kverify.classify.final_witness import construct_fat_final, is_fat_final

    # spread the fixed points so that regular k-gons of side 2 fit (Section 6.2.2 spacing)
    big = Configuration(robots=tuple(Point(p.x * 16, p.y * 16) for p in c.robots),
                        fixed=tuple(Point(p.x * 16, p.y * 16) for p in c.fixed), k=k)
    for G in (y_axis_group(big), aut_group(big, lights=False)):
        ob = obstruction(big, G)
        if ob.found:
            continue
        d = construct_fat_final(big, ob)
        ok, why = is_fat_final(d, big.n)
        assert ok, why
        _assert_invariant_and_free(d, ob)


def _hex_rot(p: Point, times: int) -> Point:
    h = sqrt(Q(3)) / 2
    for _ in range(times):
        p = Point(p.x / 2 - h * p.y, h * p.x + p.y / 2)      # rotation by 60 degrees
    return p


def test_order_three_rotation_about_a_centre_fixed_point_with_algebraic_coordinates() -> None:
    # F: an equilateral triangle and its centre; R: one free C3-orbit (chiral). n = 3 < km.
    tri = tuple(_hex_rot(Point(Q(6), Q(0)), 2 * i) for i in range(3))
    robots = tuple(_hex_rot(Point(Q(2), Q(1)), 2 * i) for i in range(3))
    fixed = tri + (Point(Q(0), Q(0)),)
    for k, found in ((1, False), (2, True)):
        c = Configuration(robots=robots, fixed=fixed, k=k)
        rep = classify_all(c, ["no-axis"], construct=True)["models"]["no-axis"]
        ob = rep["obstruction"]
        assert ob["group"]["order"] == 3 and ob["found"] is found, k
        assert rep["verdict"] == "open" and rep["agree"] is None
        if found:      # p1 = 1: the triangle orbit has 3 points, the centre has |H_f| = 3 > k
            assert ob["p1"] == 1 and {"fixed": "f3", "stabilizer": 3} in ob["offending"]
        else:          # p1 = 3: the triangle; the symmetric final configuration is built
            assert ob["final"]["built"] and ob["final"]["is_final"]


def test_dihedral_three_with_algebraic_coordinates_agrees_at_n_equals_km() -> None:
    # F: an equilateral triangle (each vertex on an axis, |H_f| = 2); R: a free D3-orbit.
    tri = tuple(_hex_rot(Point(Q(6), Q(0)), 2 * i) for i in range(3))
    seed = Point(Q(2), Q(1))
    mirror = Point(Q(2), Q(-1))
    robots = tuple(_hex_rot(p, 2 * i) for p in (seed, mirror) for i in range(3))
    c = Configuration(robots=robots, fixed=tri, k=2)
    rep = classify_all(c, ["no-axis", "opaque-complete"])["models"]
    for key in ("no-axis", "opaque-complete"):
        assert rep[key]["verdict"] == "solvable" and rep[key]["agree"] is True
        assert rep[key]["obstruction"]["group"]["order"] == 6
