"""Canonical forms: equal iff congruent (resp. similar), checked against an independent test."""

from __future__ import annotations

import itertools

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from kverify.configuration import Configuration
from kverify.geometry import centroid, pt, scaling, translation
from kverify.numbers import Q, sign
from kverify.strategies import (asymmetric_configurations, near_symmetric, rational_isometries,
                                symmetric_configurations)
from kverify.symmetry import canonical_form
from kverify.symmetry.brute import candidate_isometries
from kverify.symmetry.canonical import colour_codes

SLOW_OK = [HealthCheck.too_slow, HealthCheck.filter_too_much]  # shared, loaded machine
FAST = settings(max_examples=40, deadline=None,
                     suppress_health_check=SLOW_OK)


def _coloured(c):
    return sorted(zip(((p.x, p.y) for p in c.robots + c.fixed), colour_codes(c)))


def congruent(a, b):
    """Independent reference: try every isometry sending a's centroid to b's and one point of a
    (not at the centroid) to each point of b of the same colour and distance."""
    if (a.k, a.n, a.m) != (b.k, b.n, b.m):
        return False
    pa, pb = list(a.robots + a.fixed), list(b.robots + b.fixed)
    ca, cb = centroid(pa), centroid(pb)
    ta = [p - ca for p in pa]
    tb = [p - cb for p in pb]
    cols_a, cols_b = colour_codes(a), colour_codes(b)
    target = sorted(zip(((p.x, p.y) for p in tb), cols_b))
    i0 = next((i for i, v in enumerate(ta) if sign(v.x) or sign(v.y)), None)
    if i0 is None:
        return target == sorted(zip(((p.x, p.y) for p in ta), cols_a))
    u = ta[i0]
    for v, col in zip(tb, cols_b):
        if col != cols_a[i0] or sign(u.x ** 2 + u.y ** 2 - v.x ** 2 - v.y ** 2):
            continue
        for g in candidate_isometries(pt(0, 0), u, v):
            if sorted(zip(((q.x, q.y) for q in map(g.apply, ta)), cols_a)) == target:
                return True
    return False


def moved(c, g):
    return Configuration(robots=tuple(map(g.apply, c.robots)),
                         fixed=tuple(map(g.apply, c.fixed)), k=c.k, lights=c.lights)


@FAST
@given(st.one_of(asymmetric_configurations(), symmetric_configurations(symmetry="dih4"),
                 symmetric_configurations(symmetry="rot2")), rational_isometries())
def test_invariant_under_isometries(c, g):
    assert canonical_form(moved(c, g)) == canonical_form(c)
    assert congruent(c, moved(c, g))


@FAST
@given(asymmetric_configurations(), rational_isometries(), st.integers(2, 9))
def test_similarity_form_ignores_scale(c, g, s):
    big = moved(moved(c, g), scaling(pt(1, 1), Q(s, 3)))
    assert canonical_form(big, similarity=True) == canonical_form(c, similarity=True)
    if len(set(c.robots + c.fixed)) > 1 and s != 3:
        assert canonical_form(big) != canonical_form(c)


@FAST
@given(near_symmetric(symmetric_configurations(symmetry="mirror")), rational_isometries())
def test_equal_iff_congruent_near_misses(c, g):
    base = Configuration(robots=tuple(reversed(c.robots)), fixed=c.fixed, k=c.k)
    other = moved(base, g)
    assert (canonical_form(c) == canonical_form(other)) == congruent(c, other)


@FAST
@given(asymmetric_configurations(max_m=2), asymmetric_configurations(max_m=2))
def test_equal_iff_congruent_random_pairs(a, b):
    assert (canonical_form(a) == canonical_form(b)) == congruent(a, b)


def test_lights_and_k_count():
    a = Configuration(robots=(pt(0, 1), pt(0, -1)), fixed=(pt(0, 0),), k=1, lights=("a", "b"))
    b = Configuration(robots=(pt(0, 1), pt(0, -1)), fixed=(pt(0, 0),), k=1, lights=("b", "a"))
    c = Configuration(robots=(pt(0, 1), pt(0, -1)), fixed=(pt(0, 0),), k=2, lights=("b", "a"))
    assert canonical_form(a) == canonical_form(b) != canonical_form(c)


def test_grid_6x6_two_robots_one_fixed_point_classes():
    """Exhaustive: 2 robots and 1 fixed point on a 6x6 grid (robots may stand on the fixed
    point). Forms give exactly the classes of the independent congruence test, and
    (0,0)-(5,0) is congruent to (0,0)-(3,4) (NOTES.md)."""
    cells = [pt(x, y) for x in range(6) for y in range(6)]
    forms, apart = {}, set()
    for r0, r1 in itertools.combinations(cells, 2):
        for f in cells:
            c = Configuration(robots=(r0, r1), fixed=(f,), k=1)
            form = canonical_form(c)
            forms.setdefault(form, c)
            if f not in (r0, r1):
                apart.add(form)
    assert len(apart) == 515          # the count measured independently in NOTES.md
    assert len(forms) == 534          # robots may also stand on the fixed point
    reps = list(forms.values())
    # independent check: class representatives are pairwise non-congruent (by invariants first)
    by_inv = {}
    for c in reps:
        pts = c.robots + c.fixed
        inv = tuple(sorted((p - q).x ** 2 + (p - q).y ** 2 for p in pts for q in pts))
        by_inv.setdefault(inv, []).append(c)
    for group in by_inv.values():
        for a, b in itertools.combinations(group, 2):
            assert not congruent(a, b)
    a = Configuration(robots=(pt(0, 0), pt(5, 0)), fixed=(pt(0, 0),), k=1)
    b = Configuration(robots=(pt(0, 0), pt(3, 4)), fixed=(pt(0, 0),), k=1)
    assert canonical_form(a) == canonical_form(b)


def test_sqrt3_configurations_and_hexagonal_rotation():
    from kverify.geometry import Point, rotation
    from kverify.numbers import sqrt

    h = sqrt(Q(3)) / 2
    c = Configuration(robots=(pt(2, 0), Point(Q(1, 2), h)), fixed=(pt(0, 0), pt(-1, 0)), k=1)
    g = rotation(pt(1, 1), Q(1, 2), h)                       # 60 degrees about (1, 1)
    assert canonical_form(moved(c, g)) == canonical_form(c)
    assert congruent(c, moved(c, g))
    other = c.with_robots((pt(2, 0), Point(Q(1, 2), -h * 0 + h + Q(1, 10 ** 6))))
    assert canonical_form(other) != canonical_form(c) and not congruent(c, other)
