"""Basic automorphism-group tests: known groups, witnesses checked by applying them."""

from __future__ import annotations

import pytest

from kverify.configuration import Configuration
from kverify.geometry import Point, pt
from kverify.numbers import Q, sqrt
from kverify.symmetry import (automorphism_group, brute_force_group, configuration_group,
                              fixed_group, orbit_labels)

S3 = sqrt(Q(3))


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
def test_known_groups(witness_check, engine, points, order, rot, kind):
    g = engine(points)
    assert (g.order, g.rotation_order, g.kind) == (order, rot, kind)
    witness_check(g, points)


@pytest.mark.parametrize("engine", [automorphism_group, brute_force_group])
def test_hexagon_needs_sqrt3(witness_check, engine):
    g = engine(hexagon())
    assert (g.order, g.rotation_order) == (12, 6)
    assert g.rotations[1].a == Q(1, 2) and g.rotations[1].c == S3 / 2
    witness_check(g, hexagon())


@pytest.mark.parametrize("engine", [automorphism_group, brute_force_group])
def test_colours_break_symmetry(witness_check, engine):
    pts = [pt(1, 0), pt(0, 1), pt(-1, 0), pt(0, -1)]
    g = engine(pts, ["a", "b", "a", "b"])
    assert (g.order, g.rotation_order) == (4, 2)
    assert g.orbits == ((0, 2), (1, 3))
    witness_check(g, pts, ["a", "b", "a", "b"])


@pytest.mark.parametrize("engine", [automorphism_group, brute_force_group])
def test_coincident_points_of_different_colours(witness_check, engine):
    pts = [pt(1, 0), pt(-1, 0), pt(1, 0), pt(-1, 0)]
    cols = [("r", None), ("r", None), ("f",), ("f",)]
    g = engine(pts, cols)
    assert g.order == 4
    assert g.orbits == ((0, 1), (2, 3))
    witness_check(g, pts, cols)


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
