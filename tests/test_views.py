"""Views of Section 4.2.1 and Lemmas 4.2.1 / 4.2.2 against the group computation."""

from __future__ import annotations

import itertools

import pytest

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from kverify.configuration import Configuration
from kverify.geometry import Point, pt
from kverify.numbers import Q, sqrt
from kverify.strategies import near_symmetric, rational_isometries, symmetric_configurations
from kverify.symmetry import configuration_group
from kverify.symmetry.views import (angle_key, configuration_view, lemma_421_line_of_symmetry,
                                    lemma_422_rotational, min_view, view, view_minus, view_plus)

SLOW_OK = [HealthCheck.too_slow, HealthCheck.filter_too_much]  # shared, loaded machine
FAST = settings(max_examples=25, deadline=None,
                     suppress_health_check=SLOW_OK)


def lemmas_agree(c):
    g = configuration_group(c, lights=False)
    if g.is_infinite():        # every point at F_c: no point has a view
        return
    assert lemma_421_line_of_symmetry(c) == bool(g.reflections), c
    assert lemma_422_rotational(c) == (g.rotation_order > 1), c


def test_angle_key_orders_sixteen_directions():
    dirs = [(1, 0), (2, 1), (1, 1), (1, 2), (0, 1), (-1, 2), (-1, 1), (-2, 1), (-1, 0),
            (-2, -1), (-1, -1), (-1, -2), (0, -1), (1, -2), (1, -1), (2, -1)]
    keys = [angle_key(Q(x), Q(y)) for x, y in dirs]
    assert keys == sorted(keys) and len(set(keys)) == 16


def test_view_starts_with_the_point_and_has_every_point():
    c = Configuration(robots=(pt(1, 0), pt(3, 0), pt(0, 2)), fixed=(pt(2, 0), pt(-2, 0)), k=1)
    v = view_plus(c, 1)                           # r1 = (3, 0), F_c = (0, 0)
    assert v[0] == (0, 0, 9, 0) and len(v) == 5
    assert v[1] == (0, 0, 1, 0) and v[2] == (0, 0, 4, 1)   # same ray, closest first
    assert [e[0] for e in v[3:]] == [1, 3] or [e[0] for e in v[3:]] == [2, 3]


def test_robot_before_fixed_point_it_stands_on():
    c = Configuration(robots=(pt(2, 0),), fixed=(pt(2, 0), pt(-2, 0)), k=1)
    v = view_plus(c, 2)           # from f1 = (-2, 0)
    assert v[1][:3] == v[2][:3] and (v[1][3], v[2][3]) == (0, 1)


def test_clockwise_and_counter_clockwise_differ_in_direction():
    c = Configuration(robots=(pt(0, 1),), fixed=(pt(1, 0), pt(-1, 0)), k=1)
    # from f0 = (1, 0): clockwise the next point is (0, -1)? none; r0 is a quarter turn ccw
    assert view_minus(c, 1)[1][0] == 1 and view_plus(c, 1)[1][0] == 2
    assert view(c, 1) == min(view_plus(c, 1), view_minus(c, 1))
    assert min_view(c, [0, 1, 2]) == min(view(c, i) for i in range(3))
    assert len(configuration_view(c)) == 3


def test_lemmas_exhaustive_small_grid():
    """Every 2x3 grid cell empty / robot / fixed / robot on fixed, at least one fixed point."""
    cells = [pt(x, y) for x in range(3) for y in range(2)]
    n_checked = 0
    for states in itertools.product(range(4), repeat=len(cells)):
        robots = tuple(p for p, s in zip(cells, states) if s & 1)
        fixed = tuple(p for p, s in zip(cells, states) if s & 2)
        if not fixed:
            continue
        lemmas_agree(Configuration(robots=robots, fixed=fixed, k=1))
        n_checked += 1
    assert n_checked == 4 ** 6 - 2 ** 6


def test_lemmas_on_hexagon_with_sqrt3():
    h = sqrt(Q(3)) / 2
    hexagon = (pt(1, 0), Point(Q(1, 2), h), Point(Q(-1, 2), h), pt(-1, 0),
               Point(Q(-1, 2), -h), Point(Q(1, 2), -h))
    for mask in range(64):
        robots = tuple(p * 2 for i, p in enumerate(hexagon) if mask >> i & 1)
        lemmas_agree(Configuration(robots=robots, fixed=hexagon, k=1))


@FAST
@given(st.sampled_from(["mirror", "rot2", "rot3", "rot4", "dih2", "dih4"]).flatmap(
    lambda s: symmetric_configurations(symmetry=s, transform=True)))
def test_lemmas_symmetric_families(c):
    lemmas_agree(c)


@FAST
@given(near_symmetric(symmetric_configurations(symmetry="dih4")))
def test_lemmas_near_misses(c):
    lemmas_agree(c)


@FAST
@given(symmetric_configurations(symmetry="dih2"), rational_isometries())
def test_views_invariant_under_isometries(c, g):
    moved = Configuration(robots=tuple(map(g.apply, c.robots)),
                          fixed=tuple(map(g.apply, c.fixed)), k=c.k)
    same = configuration_view(moved) == configuration_view(c)
    assert same
    for i in range(c.n + c.m):
        try:
            v0, v1 = view(c, i), view(moved, i)
        except ValueError:
            continue
        assert v0 == v1


def test_interpretation_view_starts_at_the_point_itself():
    """Two robots on one ray: reading 'closest first' on the starting ray would give them equal
    clockwise views, and Lemma 4.2.2 would then claim a rotation of an asymmetric set."""
    from kverify.symmetry.views import view_plus_ray_start

    c = Configuration(robots=(pt(3, 0), pt(5, 0), pt(2, 3)), fixed=(pt(0, 0), pt(4, 0)), k=1)
    assert c.centroid() == pt(2, 0)
    assert configuration_group(c, lights=False).order == 1
    assert view_plus_ray_start(c, 0) == view_plus_ray_start(c, 1)
    assert view_plus(c, 0) != view_plus(c, 1)
    assert not lemma_422_rotational(c)


def _view_partition_agrees_with_orbits(c):
    """Points have equal views V(p) exactly when they lie in one orbit of Aut(C(t))."""
    g = configuration_group(c, lights=False)
    if g.is_infinite():
        return
    from kverify.symmetry.views import at_centre

    idx = [i for i in range(c.n + c.m) if not at_centre(c, i)]
    by_view = {}
    for i in idx:
        by_view.setdefault(view(c, i), []).append(i)
    classes = sorted(tuple(v) for v in by_view.values())
    orbits = sorted(o for o in g.orbits if o[0] in idx)
    assert classes == orbits, c


def test_equal_views_iff_same_orbit_small_grid():
    cells = [pt(x, y) for x in range(3) for y in range(2)]
    for states in itertools.product(range(4), repeat=len(cells)):
        robots = tuple(p for p, s in zip(cells, states) if s & 1)
        fixed = tuple(p for p, s in zip(cells, states) if s & 2)
        if fixed:
            _view_partition_agrees_with_orbits(Configuration(robots=robots, fixed=fixed, k=1))


@FAST
@given(st.sampled_from(["mirror", "rot2", "rot3", "dih2", "dih4"]).flatmap(
    lambda s: symmetric_configurations(symmetry=s, transform=True)))
def test_equal_views_iff_same_orbit_symmetric_families(c):
    _view_partition_agrees_with_orbits(c)


@pytest.mark.slow
def test_lemmas_exhaustive_3x3_grid_slow():
    """Every 3x3 grid configuration (cells empty / robot / fixed / both), at least one fixed."""
    cells = [pt(x, y) for x in range(3) for y in range(3)]
    count = 0
    for states in itertools.product(range(4), repeat=len(cells)):
        robots = tuple(p for p, s in zip(cells, states) if s & 1)
        fixed = tuple(p for p, s in zip(cells, states) if s & 2)
        if fixed:
            c = Configuration(robots=robots, fixed=fixed, k=1)
            lemmas_agree(c)
            _view_partition_agrees_with_orbits(c)
            count += 1
    assert count == 4 ** 9 - 2 ** 9
