"""Basic automorphism-group tests: known groups, witnesses checked by applying them."""

from __future__ import annotations

import pytest

from kverify.configuration import Configuration
from kverify.geometry import Point, pt
from kverify.numbers import Q, sqrt
from kverify.symmetry import (automorphism_group, brute_force_group, configuration_group,
                              fixed_group, orbit_labels)

S3 = sqrt(Q(3))


def coloured_set(points, colours):
    return {(p, c) for p, c in zip(points, colours)}


def check_witnesses(g, points, colours=None):
    """Every element maps the coloured set onto itself; orbits are unions of images."""
    cols = list(colours) if colours is not None else [None] * len(points)
    target = coloured_set(points, cols)
    for e in g.elements():
        assert coloured_set([e.apply(p) for p in points], cols) == target
    if g.is_infinite():
        assert len({p for p in points}) <= 1
        return
    assert g.order == len(g.elements())
    assert g.rotation_order == len(g.rotations)
    assert g.rotations[0].is_identity()
    for e in g.reflections:
        assert e.is_reflection()
    for e in g.rotations:
        assert not e.is_reflection()
    for i in range(len(points)):
        images = {g.permutation(e)[i] for e in g.elements()}
        assert tuple(sorted(images)) == g.orbit_of(i)


def hexagon():
    return [pt(1, 0), Point(Q(1, 2), S3 / 2), Point(Q(-1, 2), S3 / 2), pt(-1, 0),
            Point(Q(-1, 2), -S3 / 2), Point(Q(1, 2), -S3 / 2)]


@pytest.mark.parametrize("engine", [automorphism_group, brute_force_group])
@pytest.mark.parametrize("points,order,rot,kind", [
    ([pt(1, 0), pt(0, 1), pt(-1, 0), pt(0, -1)], 8, 4, "dihedral"),
    ([pt(0, 0), pt(2, 0), pt(1, 1)], 2, 1, "dihedral"),
    ([pt(0, 0), pt(3, 0), pt(1, 1)], 1, 1, "trivial"),
    ([pt(2, 1), pt(-1, 2), pt(-2, -1), pt(1, -2)], 8, 4, "dihedral"),
    ([pt(2, 1), pt(-1, 2), pt(-2, -1), pt(1, -2), pt(2, 0), pt(0, 2), pt(-2, 0), pt(0, -2)],
     4, 4, "cyclic"),
    ([pt(1, 0), pt(-1, 0)], 4, 2, "dihedral"),
    ([pt(0, 0), pt(1, 0), pt(-1, 0)], 4, 2, "dihedral"),
    ([pt(0, 0), pt(1, 0), pt(3, 0)], 2, 1, "dihedral"),
])
def test_known_groups(engine, points, order, rot, kind):
    g = engine(points)
    assert (g.order, g.rotation_order, g.kind) == (order, rot, kind)
    check_witnesses(g, points)


@pytest.mark.parametrize("engine", [automorphism_group, brute_force_group])
def test_hexagon_needs_sqrt3(engine):
    g = engine(hexagon())
    assert (g.order, g.rotation_order) == (12, 6)
    assert g.rotations[1].a == Q(1, 2) and g.rotations[1].c == S3 / 2
    check_witnesses(g, hexagon())


@pytest.mark.parametrize("engine", [automorphism_group, brute_force_group])
def test_colours_break_symmetry(engine):
    pts = [pt(1, 0), pt(0, 1), pt(-1, 0), pt(0, -1)]
    g = engine(pts, ["a", "b", "a", "b"])
    assert (g.order, g.rotation_order) == (4, 2)
    assert g.orbits == ((0, 2), (1, 3))
    check_witnesses(g, pts, ["a", "b", "a", "b"])


@pytest.mark.parametrize("engine", [automorphism_group, brute_force_group])
def test_coincident_points_of_different_colours(engine):
    pts = [pt(1, 0), pt(-1, 0), pt(1, 0), pt(-1, 0)]
    cols = [("r", None), ("r", None), ("f",), ("f",)]
    g = engine(pts, cols)
    assert g.order == 4
    assert g.orbits == ((0, 1), (2, 3))
    check_witnesses(g, pts, cols)


def test_coincident_points_of_same_colour_rejected():
    with pytest.raises(ValueError):
        automorphism_group([pt(1, 0), pt(1, 0)], ["a", "a"])


@pytest.mark.parametrize("engine", [automorphism_group, brute_force_group])
def test_single_point_is_infinite(engine):
    g = engine([pt(3, 4)])
    assert g.kind == "infinite" and g.is_infinite() and g.order == 0
    assert g.orbits == ((0,),)


def test_configuration_and_fixed_groups():
    c = Configuration(robots=(pt(1, 1), pt(-1, 1)), fixed=(pt(2, 0), pt(-2, 0)), k=1)
    g = configuration_group(c)
    assert g.order == 2 and g.kind == "dihedral"
    assert orbit_labels(c, g) == [["r0", "r1"], ["f0", "f1"]]
    assert g.axes[0].direction == pt(0, 1)
    f = fixed_group(c)
    assert f.order == 4
    assert orbit_labels(c, f) == [["f0", "f1"]]


def test_lights_are_colours():
    c = Configuration(robots=(pt(1, 1), pt(-1, 1)), fixed=(pt(2, 0), pt(-2, 0)), k=1,
                      lights=("red", "blue"))
    assert configuration_group(c).order == 1
    assert configuration_group(c, lights=False).order == 2
