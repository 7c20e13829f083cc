"""Placements of the agreed y-axis (models one-axis, fat-one-axis) and helper-2's canonical form.

The one-axis verdict is not a congruence invariant: these tests pin that fact with the classifier
and check every placement the enumerator classifies (congruent to the class, the intended line
vertical, Aut(C)-orbits counted once).
"""

from __future__ import annotations

import itertools

import pytest

from kverify.classify import classify_all
from kverify.configuration import Configuration
from kverify.enumerate.convert import to_configuration
from kverify.enumerate.lattice import SQUARE, TRIANGULAR
from kverify.enumerate.orderly import Spec, leaves
from kverify.enumerate.orient import axis_placements
from kverify.geometry import pt, reflection
from kverify.numbers import sign
from kverify.symmetry import canonical_form, configuration_group, fixed_group


def test_one_axis_verdict_depends_on_which_axis_is_vertical():
    """Same congruence class: I5 (unsolvable, Theorem 3.3.1, k odd) with the line through the
    fixed points vertical, I3 (solvable) with their bisector vertical."""
    c = Configuration(robots=(pt(-1, 1), pt(1, 1)), fixed=(pt(0, 0), pt(0, 2)), k=1)
    got = {name: classify_all(cc, models=["one-axis"])["models"]["one-axis"]
           for name, cc in axis_placements(c)}
    assert {n: (r["class"], r["verdict"]) for n, r in got.items()} == {
        "axis(0,1)": ("I5", "unsolvable"), "axis(1,0)": ("I3", "solvable"),
        "generic": ("I1", "solvable")}


def _check_placements(c):
    placements = axis_placements(c)
    form = canonical_form(c)
    for name, cc in placements:
        assert canonical_form(cc) == form, name  # congruent (helper-2's exact canonical form)
        fc = cc.centroid()
        vertical = reflection(fc, pt(0, 1))
        sym_f = set(map(vertical.apply, cc.fixed)) == set(cc.fixed)
        if name == "generic":
            assert not any(sign(a.direction.x) == 0 for a in _axes(cc)), name
        else:
            assert sym_f or fixed_group(c).is_infinite(), name
    return placements


def _axes(c):
    fg = fixed_group(c)
    return configuration_group(c).axes if fg.is_infinite() else fg.axes


@pytest.mark.parametrize("lat", [SQUARE, TRIANGULAR], ids=lambda x: x.name)
def test_every_placement_is_congruent_and_has_the_axis_vertical(lat):
    sp = Spec(lat, 3, 2, 2)
    checked = 0
    for x in itertools.islice(leaves(sp), 0, None, 3):
        _check_placements(to_configuration(x, sp, 1))
        checked += 1
    assert checked > 20


def test_directed_axes_counted_up_to_automorphisms():
    # a square of fixed points with a robot at the centre: D4; the 8 directed axes form two
    # orbits (edge bisectors and diagonals)
    c = Configuration(robots=(pt(1, 1),), fixed=(pt(0, 0), pt(2, 0), pt(0, 2), pt(2, 2)), k=1)
    names = [n for n, _ in _check_placements(c)]
    assert len(names) == 3 and names[-1] == "generic"
    # the same fixed points with an asymmetric robot: Aut(C) trivial, all 8 directed axes
    c2 = Configuration(robots=(pt(1, 0), pt(5, 7)), fixed=c.fixed, k=1)
    assert len(_check_placements(c2)) == 9


def test_single_point_and_m1():
    assert [n for n, _ in axis_placements(Configuration(robots=(), fixed=(pt(0, 0),), k=1))] == [
        "generic"]
    # m = 1: the lines of symmetry of the whole configuration through the fixed point
    c = Configuration(robots=(pt(1, 0), pt(-1, 0)), fixed=(pt(0, 0),), k=2)
    names = [n for n, _ in _check_placements(c)]
    assert names == ["axis(1,0)", "axis(0,1)", "generic"]


@pytest.mark.parametrize("lat", [SQUARE, TRIANGULAR], ids=lambda x: x.name)
def test_congruence_classes_match_helper2_canonical_form(lat):
    """Brute force with kverify.symmetry.canonical_form (an independent exact canonical form)."""
    s, n, m = 3, 2, 1
    cells = [(a, b) for a in range(s) for b in range(s)]
    forms = set()
    for r in itertools.combinations(cells, n):
        for f in itertools.combinations([c for c in cells if c not in r], m):
            forms.add(canonical_form(Configuration(
                robots=tuple(map(lat.to_point, r)), fixed=tuple(map(lat.to_point, f)), k=1)))
    sp = Spec(lat, s, n, m)
    reps = [canonical_form(to_configuration(x, sp, 1)) for x in leaves(sp)]
    assert len(reps) == len(set(reps)) == len(forms)
    assert set(reps) == forms


def _oriented_key(placements):
    out = []
    for _, c in placements:
        r = classify_all(c, models=["one-axis", "fat-one-axis"])["models"]
        out.append(tuple((k, v["class"], v["verdict"]) for k, v in sorted(r.items())))
    return sorted(out)


@pytest.mark.parametrize("lat", [SQUARE, TRIANGULAR], ids=lambda x: x.name)
@pytest.mark.parametrize("case", [(3, 2, 1), (3, 0, 3), (4, 1, 2), (3, 3, 1)])
def test_lattice_fast_path_matches_general_placements(lat, case):
    from kverify.enumerate.orient import lattice_axis_placements

    sp = Spec(lat, *case)
    for x in leaves(sp):
        a = axis_placements(to_configuration(x, sp, 1))
        b = lattice_axis_placements(x, sp, 1)
        assert len(a) == len(b)
        assert [canonical_form(c) for _, c in b] == [canonical_form(a[0][1])] * len(b)
        assert _oriented_key(a) == _oriented_key(b)


# (lattice, s, n, m): (classes, symmetric classes, (class, y-axis placement) pairs)
PINNED = {("square", 3, 2, 1): (23, 9, 41), ("square", 3, 2, 2): (87, 27, 400),
          ("square", 4, 2, 1): (86, 21, 128), ("square", 3, 3, 1): (56, 15, 86),
          ("triangular", 3, 2, 1): (28, 10, 48), ("triangular", 3, 2, 2): (123, 29, 575),
          ("triangular", 4, 2, 1): (107, 25, 157), ("triangular", 3, 3, 1): (80, 16, 112)}


@pytest.mark.parametrize("key", sorted(PINNED))
def test_pinned_placement_counts(key):
    from kverify.enumerate.lattice import get_lattice
    from kverify.enumerate.orderly import aut_order
    from kverify.enumerate.orient import lattice_axis_placements

    sp = Spec(get_lattice(key[0]), *key[1:])
    xs = list(leaves(sp))
    got = (len(xs), sum(1 for x in xs if aut_order(x, sp) != 1),
           sum(len(lattice_axis_placements(x, sp, 1)) for x in xs))
    assert got == PINNED[key]
