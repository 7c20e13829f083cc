"""Shared fixtures of the test suite (test modules never import each other).

``witness_check``
    Checks an automorphism group's witnesses by applying them: every element maps the
    coloured set onto itself, and the orbits are the unions of images.

Shared configurations live in :data:`kverify.check.instances.REFERENCE`, not here.
"""

from __future__ import annotations

import pytest



def _coloured_set(points, colours):
    return {(p, c) for p, c in zip(points, colours)}


def check_witnesses(g, points, colours=None):
    """Every element maps the coloured set onto itself; orbits are unions of images."""
    cols = list(colours) if colours is not None else [None] * len(points)
    target = _coloured_set(points, cols)
    for e in g.elements():
        assert _coloured_set([e.apply(p) for p in points], cols) == target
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


@pytest.fixture(scope="session")
def witness_check():
    """The witness checker (a session fixture, so hypothesis tests may use it)."""
    return check_witnesses

