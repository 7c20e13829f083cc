"""The fast engine agrees with the brute-force reference, exhaustively and on hypothesis families.

Families: exhaustive small grids (robots, fixed points, robots on fixed points), mirror images,
rotations of order 2, 3, 4, 6 (orders 3 and 6 with exact sqrt(3)), dihedral sets, near-misses
one coordinate away from symmetric, and invariance under random exact isometries and scalings.
"""

from __future__ import annotations

import itertools

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from kverify.configuration import Configuration
from kverify.geometry import Point, pt, scaling
from kverify.numbers import Q, sqrt
from kverify.strategies import (SYMMETRIES, near_symmetric, rational_isometries,
                                symmetric_configurations, symmetry_group)
from kverify.symmetry import automorphism_group, brute_force_group, configuration_group
from kverify.symmetry.config_groups import configuration_colours
from kverify.symmetry.automorphisms import kmp_occurrences


SLOW_OK = [HealthCheck.too_slow, HealthCheck.filter_too_much]  # shared, loaded machine
FAST = settings(max_examples=25, deadline=None,
                     suppress_health_check=SLOW_OK)


def same_group(a, b):
    assert (a.order, a.rotation_order, a.kind) == (b.order, b.rotation_order, b.kind)
    assert a.centre == b.centre
    assert list(a.rotations) == list(b.rotations)
    assert list(a.reflections) == list(b.reflections)
    assert list(a.axes) == list(b.axes)
    assert a.orbits == b.orbits


@pytest.fixture(scope="session")
def both(witness_check):
    """Fast group == brute force, witnesses checked; returns the fast group."""
    def run(points, colours=None):
        fast, ref = automorphism_group(points, colours), brute_force_group(points, colours)
        same_group(fast, ref)
        witness_check(fast, points, colours)
        return fast
    return run


def test_kmp_occurrences():
    assert kmp_occurrences([1, 2, 1], [1, 2, 1, 2, 1, 3, 1, 2, 1]) == [0, 2, 6]
    assert kmp_occurrences([5], [1, 2]) == []


@settings(max_examples=200, deadline=None,
                     suppress_health_check=SLOW_OK)
@given(st.lists(st.integers(0, 2), min_size=1, max_size=4), st.integers(1, 6),
       st.booleans())
def test_shift_search_matches_kmp(block, reps, mirror):
    """The one-search shortcut (rotations a subgroup, mirrors a coset) against full KMP."""
    from kverify.symmetry.automorphisms import CyclicWord, _shifts

    half = block + (block[::-1] if mirror else [])
    word = tuple(v + (3 if i % 2 else 0) for i, v in enumerate(half * reps * 2))
    w = CyclicWord(pt(0, 0), None, tuple((i,) for i in range(len(word) // 2)), word,
                   lambda s: pt(1, 0))
    rots, refs = _shifts(w)
    size = len(word)
    lw = list(word)
    want_rot = [p // 2 for p in kmp_occurrences(lw, lw + lw[:-1])]
    rev = lw[::-1]
    want_ref = sorted(((size - 1 - s) % size) // 2 for s in kmp_occurrences(lw, rev + rev[:-1]))
    assert rots == want_rot and refs == want_ref


def _grid_cells(w, h):
    return [pt(x, y) for x in range(w) for y in range(h)]


def test_exhaustive_grid_2x3_robots_fixed_and_both(both):
    """Every cell of a 2x3 grid empty / robot / fixed point / robot on a fixed point."""
    cells = _grid_cells(2, 3)
    count = 0
    for states in itertools.product(range(4), repeat=len(cells)):
        pts, cols = [], []
        for p, s in zip(cells, states):
            if s & 1:
                pts.append(p); cols.append("r")
            if s & 2:
                pts.append(p); cols.append("f")
        if pts:
            both(pts, cols)
            count += 1
    assert count == 4 ** 6 - 1


def test_exhaustive_grid_3x3_subsets(both):
    cells = _grid_cells(3, 3)
    orders = {}
    for mask in range(1, 2 ** 9):
        pts = [p for i, p in enumerate(cells) if mask >> i & 1]
        g = both(pts)
        orders[g.order] = orders.get(g.order, 0) + 1
    assert orders.get(8, 0) > 0 and orders.get(1, 0) > 0   # the full grid and asymmetric sets


def test_exhaustive_triangular_lattice_subsets(both):
    """Subsets of the centred hexagon (sqrt(3) coordinates): orders 3, 6, 12 occur."""
    h = sqrt(Q(3)) / 2
    cells = [pt(0, 0), pt(1, 0), Point(Q(1, 2), h), Point(Q(-1, 2), h), pt(-1, 0),
             Point(Q(-1, 2), -h), Point(Q(1, 2), -h)]
    seen = set()
    for mask in range(1, 2 ** 7):
        pts = [p for i, p in enumerate(cells) if mask >> i & 1]
        seen.add(both(pts).order)
    assert {0, 1, 2, 4, 6, 12} <= seen


@pytest.mark.parametrize("name", [s for s in SYMMETRIES if s != "none"])
def test_symmetric_families(both, name):
    expected = len(symmetry_group(name))

    @settings(max_examples=10 if name.endswith(("3", "6")) else 25, deadline=None,
                     suppress_health_check=SLOW_OK)
    @given(symmetric_configurations(symmetry=name, transform=True))
    def check(c):
        pts, cols = list(c.robots + c.fixed), configuration_colours(c)
        g = both(pts, cols)
        assert g.order % expected == 0     # at least the built-in group (a subgroup)
    check()


@FAST
@given(near_symmetric(symmetric_configurations(symmetry="dih4", transform=True)))
def test_near_misses_dih4(both, c):
    both(list(c.robots + c.fixed), configuration_colours(c))


@FAST
@given(near_symmetric(symmetric_configurations(symmetry="rot3")))
def test_near_misses_rot3(both, c):
    both(list(c.robots + c.fixed), configuration_colours(c))


@FAST
@given(near_symmetric(symmetric_configurations(symmetry="mirror"), max_den=1000))
def test_near_misses_tiny_moves(both, c):
    """A move of 1/1000 of a unit: a tolerance-based detector would call it symmetric."""
    both(list(c.robots + c.fixed), configuration_colours(c))


@FAST
@given(st.sampled_from(["mirror", "rot2", "dih3", "rot4", "dih6"]).flatmap(
           lambda name: symmetric_configurations(symmetry=name)),
       rational_isometries(), st.integers(1, 7), st.integers(1, 5))
def test_invariant_under_isometries_and_scalings(witness_check, c, iso, num, den):
    pts, cols = list(c.robots + c.fixed), configuration_colours(c)
    g0 = automorphism_group(pts, cols)
    move = scaling(pt(0, 0), Q(num, den)) @ iso
    moved = [move.apply(p) for p in pts]
    g1 = automorphism_group(moved, cols)
    assert (g1.order, g1.rotation_order, g1.kind, g1.orbits) == (g0.order, g0.rotation_order,
                                                                 g0.kind, g0.orbits)
    assert g1.centre == move.apply(g0.centre)
    witness_check(g1, moved, cols)


def test_near_miss_one_coordinate_exact(both):
    """A square with one vertex moved by 10^-30: exactly asymmetric except one mirror."""
    eps = Q(1, 10 ** 30)
    pts = [pt(1, 0), pt(0, 1), pt(-1, 0), Point(Q(0), Q(-1) + eps)]
    g = both(pts)
    assert g.order == 2 and g.rotation_order == 1
    assert g.axes[0].direction == pt(0, 1)


def test_configuration_group_regular_polygon_orbits():
    pts = [pt(1, 0), pt(0, 1), pt(-1, 0), pt(0, -1)]
    c = Configuration(robots=tuple(p * 2 for p in pts), fixed=tuple(pts), k=1)
    g = configuration_group(c)
    assert g.order == 8 and g.orbits == ((0, 1, 2, 3), (4, 5, 6, 7))


@pytest.mark.slow
def test_exhaustive_grid_3x3_robots_fixed_and_both_slow(both):
    """Every 3x3 grid configuration with cells empty / robot / fixed / both (262,143 sets)."""
    cells = _grid_cells(3, 3)
    for states in itertools.product(range(4), repeat=len(cells)):
        pts, cols = [], []
        for p, s in zip(cells, states):
            if s & 1:
                pts.append(p); cols.append("r")
            if s & 2:
                pts.append(p); cols.append("f")
        if pts:
            both(pts, cols)


@settings(max_examples=10, deadline=None, suppress_health_check=SLOW_OK)
@given(symmetric_configurations(symmetry="dih2"), st.integers(1, 4))
def test_invariant_under_an_irrational_rotation(both, c, num):
    """Rotating a rational configuration by 30 degrees (sqrt(3) entries) and scaling it moves it
    to the algebraic path; the group is the same, element for element conjugated."""
    from kverify.geometry import rotation

    pts, cols = list(c.robots + c.fixed), configuration_colours(c)
    g0 = automorphism_group(pts, cols)
    move = scaling(pt(0, 0), Q(num, 3)) @ rotation(pt(1, 2), sqrt(Q(3)) / 2, Q(1, 2))
    moved = [move.apply(p) for p in pts]
    g1 = both(moved, cols)
    assert (g1.order, g1.rotation_order, g1.orbits) == (g0.order, g0.rotation_order, g0.orbits)
    inv = move.inverse()
    for e in g1.elements():
        conj = inv @ e @ move
        assert any(conj == f for f in g0.elements())
