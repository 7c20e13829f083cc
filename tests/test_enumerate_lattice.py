"""Lattice arithmetic, congruence witnesses and automorphism groups of the enumerator.

Witnesses are checked, not trusted: every congruence the enumerator uses is turned into an exact
Cartesian isometry (:class:`kverify.geometry.Isometry`) and applied to the exact points.
"""

from __future__ import annotations

import pytest
from hypothesis import given, settings, strategies as st

from kverify.enumerate.convert import (placement_from_record, placement_record,
                                       to_configuration)
from kverify.enumerate.lattice import SQUARE, TRIANGULAR, LatticeMap, get_lattice, patch_group
from kverify.enumerate.orderly import (Spec, aut_order, automorphisms, congruent_images,
                                       is_grid_min, leaves, normalize)
from kverify.errors import InputError
from kverify.geometry import norm2
from kverify.numbers import sign

LATS = [SQUARE, TRIANGULAR]
ints = st.integers(-6, 6)
vecs = st.tuples(ints, ints)


@settings(max_examples=60, deadline=None)
@given(st.sampled_from(LATS), vecs, vecs)
def test_ring_norm_is_multiplicative_and_exact(lat, x, y):
    assert lat.norm(lat.mul(x, y)) == lat.norm(x) * lat.norm(y)
    assert lat.conj(lat.conj(x)) == x
    assert lat.norm(lat.conj(x)) == lat.norm(x)
    # the integer norm is the exact Euclidean squared length of the Cartesian point
    assert sign(norm2(lat.to_point(x)) - lat.norm(x)) == 0


@pytest.mark.parametrize("lat", LATS, ids=lambda x: x.name)
def test_point_group_maps_are_isometries(lat):
    group = lat.point_group()
    assert len(group) == lat.order
    for g in group:
        assert g.is_lattice_automorphism(lat)
        iso = g.to_isometry(lat, (0, 0), (0, 0))
        for v in [(1, 0), (0, 1), (2, -3)]:
            assert iso.apply(lat.to_point(v)) == lat.to_point(g.apply(lat, v))
            assert sign(norm2(iso.apply(lat.to_point(v))) - lat.norm(v)) == 0


@pytest.mark.parametrize("lat", LATS, ids=lambda x: x.name)
def test_patch_group_is_exact_isometries_of_patch(lat):
    s = 4
    perms = patch_group(lat, s)
    assert len(perms) == (8 if lat is SQUARE else 4)
    cells = [divmod(i, s) for i in range(s * s)]
    for perm in perms:
        assert sorted(perm) == list(range(s * s))
        for x in cells:
            for y in cells:
                gx, gy = divmod(perm[x[0] * s + x[1]], s), divmod(perm[y[0] * s + y[1]], s)
                assert lat.norm((gx[0] - gy[0], gx[1] - gy[1])) == lat.norm(
                    (x[0] - y[0], x[1] - y[1]))


def _check_witness(sp, x, y, g, p, p2):
    iso = g.to_isometry(sp.lattice, p, p2)
    cx, cy = to_configuration(x, sp, 1), to_configuration(y, sp, 1)
    assert {iso.apply(q) for q in cx.robots} == set(cy.robots)
    assert {iso.apply(q) for q in cx.fixed} == set(cy.fixed)


@pytest.mark.parametrize("lat", LATS, ids=lambda x: x.name)
def test_congruent_images_witnesses(lat):
    sp = Spec(lat, 4, 2, 1)
    n_checked = 0
    for x in leaves(Spec(lat, 4, 2, 1, "box")):
        for y, g, p, p2 in congruent_images(x, sp):
            _check_witness(sp, x, y, g, p, p2)
            assert normalize(y, sp.s) == y
            n_checked += 1
    assert n_checked > 100


def test_congruence_differs_from_grid_symmetry_square():
    """4x4, 2 robots, 1 fixed point: 87 grid classes but 86 congruence classes. The merged pair
    is congruent only through a rotation with cos = 3/5 or 4/5 (not a lattice automorphism)."""
    grid = Spec(SQUARE, 4, 2, 1, "grid")
    cong = Spec(SQUARE, 4, 2, 1, "congruence")
    lost = sorted(set(leaves(grid)) - set(leaves(cong)))
    assert len(lost) == 1
    x = lost[0]
    smaller = [(y, g, p, p2) for y, g, p, p2 in congruent_images(x, cong) if y < x]
    assert smaller
    for y, g, p, p2 in smaller:
        _check_witness(cong, x, y, g, p, p2)
        assert not g.is_lattice_automorphism(SQUARE)
    rep = min(y for y, *_ in smaller)
    assert rep in set(leaves(cong))
    # rep and x are two different grid classes (rep's grid-minimal form differs from x)
    grid_forms = {normalize((tuple(sorted(g[i] for i in rep[0])),
                             tuple(sorted(g[i] for i in rep[1]))), 4) for g in grid.perms}
    assert x not in grid_forms
    assert placement_record(x, cong) == {"robots": [[0, 1], [1, 3]], "fixed": [[2, 0]]}
    assert placement_record(rep, cong) == {"robots": [[0, 0], [1, 2]], "fixed": [[3, 1]]}


def test_notes_example_5_0_vs_3_4_congruent():
    """(0,0)-(5,0) is congruent to (0,0)-(3,4) (NOTES.md) with one fixed point at the origin."""
    sp = Spec(SQUARE, 6, 1, 1)
    a = placement_from_record({"robots": [[5, 0]], "fixed": [[0, 0]]}, sp)
    b = placement_from_record({"robots": [[3, 4]], "fixed": [[0, 0]]}, sp)
    images = {y: w for y, *w in congruent_images(a, sp)}
    assert b in images
    _check_witness(sp, a, b, *images[b])
    assert b not in {normalize(((g[a[0][0]],), (g[a[1][0]],)), 6) for g in sp.perms}


@pytest.mark.parametrize("lat", LATS, ids=lambda x: x.name)
def test_automorphisms_witnessed_and_match_symmetry_module(lat):
    from kverify.symmetry import configuration_group

    for n, m, on in [(2, 1, False), (2, 2, True), (3, 1, False)]:
        sp = Spec(lat, 3, n, m, "congruence", on)
        for x in leaves(sp):
            auts = automorphisms(x, sp)
            c = to_configuration(x, sp, 1)
            grp = configuration_group(c)
            if auts is None:
                assert grp.is_infinite()
                continue
            assert len(auts) == grp.order, placement_record(x, sp)
            for g, p, p2 in auts:
                iso = g.to_isometry(lat, p, p2)
                assert {iso.apply(q) for q in c.robots} == set(c.robots)
                assert {iso.apply(q) for q in c.fixed} == set(c.fixed)


def test_automorphism_orders_of_known_shapes():
    sp = Spec(TRIANGULAR, 3, 6, 1)
    # hexagon of robots around a fixed point: the dihedral group of order 12
    hexagon = placement_from_record({"robots": [[2, 1], [0, 1], [1, 2], [1, 0], [2, 0], [0, 2]],
                                     "fixed": [[1, 1]]}, sp)
    assert aut_order(hexagon, sp) == 12
    sq = Spec(SQUARE, 3, 4, 1)
    square = placement_from_record({"robots": [[0, 0], [0, 2], [2, 0], [2, 2]],
                                    "fixed": [[1, 1]]}, sq)
    assert aut_order(square, sq) == 8
    one = placement_from_record({"robots": [], "fixed": [[1, 1]]}, Spec(SQUARE, 3, 0, 1))
    assert aut_order(one, Spec(SQUARE, 3, 0, 1)) is None  # O(2)


def test_bad_specs_raise_input_errors():
    with pytest.raises(InputError, match="grid"):
        Spec(SQUARE, 2, 4, 1)
    with pytest.raises(InputError, match="fixed"):
        Spec(SQUARE, 3, 1, 0)
    with pytest.raises(InputError, match="lattice"):
        get_lattice("hexagonal")
    with pytest.raises(InputError, match="robots"):
        placement_from_record({"robots": [[9, 0]], "fixed": []}, Spec(SQUARE, 3, 1, 1))


def test_lattice_map_rejects_non_lattice_images():
    g = LatticeMap((4, 3), False, 5)  # rotation with cos 4/5, sin 3/5
    assert g.apply(SQUARE, (5, 0)) == (4, 3)
    assert g.apply(SQUARE, (1, 0)) is None
