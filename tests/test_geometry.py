"""Exact predicates and constructions, and their invariance under exact isometries."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from kverify.geometry import (Point, angle_cmp, bisector_direction, centroid, circle_circle,
                              compare_angles, compare_dist, cross, dot, line_circle, norm2,
                              on_circle, on_segment, orient, perpendicular_foot, point_along,
                              pt, reflection, rotation, segment_intersection, segments_intersect,
                              side_of_circle, tangent_points, translation)
from kverify.geometry.radii import rho_fat, rho_one_axis, sin_pi_over
from kverify.numbers import Q, sign, sqrt

SET = settings(max_examples=100, deadline=None)
coord = st.integers(-20, 20).map(Q)
points = st.builds(Point, coord, coord)
PYTHAGOREAN = [(3, 4, 5), (5, 12, 13), (8, 15, 17), (7, 24, 25), (20, 21, 29)]


@st.composite
def isometries(draw):
    a, b, c = draw(st.sampled_from(PYTHAGOREAN))
    sx, sy = draw(st.sampled_from([(1, 1), (1, -1), (-1, 1), (-1, -1)]))
    g = rotation(draw(points), Q(sx * a, c), Q(sy * b, c))
    if draw(st.booleans()):
        g = reflection(draw(points), draw(points.filter(lambda p: p != Point(Q(0), Q(0))))) @ g
    return translation(draw(points)) @ g


@SET
@given(points, points, points, isometries())
def test_orientation_invariant(p, q, r, g):
    s = orient(p, q, r)
    assert orient(g(p), g(q), g(r)) == (-s if g.is_reflection() else s)


@SET
@given(points, points, points, isometries())
def test_distances_invariant(c, p, q, g):
    assert compare_dist(g(c), g(p), g(q)) == compare_dist(c, p, q)
    assert sign(norm2(g(p) - g(q)) - norm2(p - q)) == 0


@SET
@given(points, points, points, points, isometries())
def test_segment_intersection_invariant(a, b, c, d, g):
    assert segments_intersect(g(a), g(b), g(c), g(d)) == segments_intersect(a, b, c, d)


@SET
@given(points, points, points, points, isometries())
def test_angle_comparison_invariant(u1, v1, u2, v2, g):
    zero = Point(Q(0), Q(0))
    if zero in (u1, v1, u2, v2):
        return
    assert compare_angles(g.linear(u1), g.linear(v1), g.linear(u2), g.linear(v2)) == \
        compare_angles(u1, v1, u2, v2)


def test_angle_order_is_total_and_correct():
    vs = [pt(1, 0), pt(1, 1), pt(0, 1), pt(-1, 1), pt(-1, 0), pt(-1, -1), pt(0, -1), pt(1, -1)]
    for i, u in enumerate(vs):
        for j, v in enumerate(vs):
            assert angle_cmp(u, v) == (i > j) - (i < j)


@SET
@given(points, points.filter(lambda d: d != Point(Q(0), Q(0))), points,
       st.integers(1, 400).map(Q))
def test_line_circle_points_lie_on_both(p, d, c, r2):
    for q in line_circle(p, d, c, r2):
        assert on_circle(c, r2, q)
        assert sign(cross(q - p, d)) == 0


@SET
@given(points, points, st.integers(1, 100).map(Q))
def test_tangent_points_are_tangent(p, c, r2):
    for t in tangent_points(p, c, r2):
        assert on_circle(c, r2, t)
        assert sign(dot(t - c, t - p)) == 0  # radius perpendicular to tangent
    assert (side_of_circle(c, r2, p) < 0) == (tangent_points(p, c, r2) == [])


@SET
@given(points, st.integers(1, 100).map(Q), points, st.integers(1, 100).map(Q))
def test_circle_circle(c1, r1, c2, r2):
    for q in circle_circle(c1, r1, c2, r2):
        assert on_circle(c1, r1, q) and on_circle(c2, r2, q)


@SET
@given(points, points, points, points)
def test_segment_intersection_point(a, b, c, d):
    x = segment_intersection(a, b, c, d)
    if x is not None:
        assert on_segment(x, a, b) and on_segment(x, c, d)


@SET
@given(points, points)
def test_bisector_halves_the_angle(u, v):
    zero = Point(Q(0), Q(0))
    if u == zero or v == zero or (sign(cross(u, v)) == 0 and sign(dot(u, v)) < 0):
        return
    w = bisector_direction(u, v)
    assert compare_angles(u, w, w, v) == 0


def test_point_along_and_foot():
    p = point_along(pt(0, 0), pt(3, 4), Q(10))
    assert p == pt(6, 8)
    assert perpendicular_foot(pt(2, 5), pt(0, 0), pt(1, 0)) == pt(2, 0)


def test_isometry_algebra():
    r = rotation(pt(1, 1), Q(3, 5), Q(4, 5))
    assert (r @ r.inverse()).is_identity()
    m = reflection(pt(0, 1), pt(2, 1))
    assert (m @ m).is_identity() and m.is_reflection()
    c60 = rotation(pt(0, 0), Q(1, 2), sqrt(Q(3)) / 2)
    g = c60
    for _ in range(5):
        g = g @ c60
    assert g.is_identity()


def test_radii():
    F = [pt(-6, 0), pt(6, 0), pt(0, 3)]
    assert rho_one_axis(F) == 2   # min(rho_1 = sqrt(45), rho_2 = 6) / 3
    assert centroid(F) == pt(0, 1)
    for k in (2, 3, 4, 5, 6, 8, 10, 12, 15, 16):
        r = rho_fat(k)
        # adjacent vertices of a regular k-gon of circumradius rho are exactly 2 apart
        assert sign(4 * r * r * sin_pi_over(k) ** 2 - 4) == 0
