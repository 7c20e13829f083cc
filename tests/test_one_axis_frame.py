"""Tests of the one-axis frame (Section 3.2): axis, mirror, rank, classes I1-I5."""

from __future__ import annotations

import doctest

from hypothesis import given, settings
from hypothesis import strategies as st

from kverify.configuration import Configuration
from kverify.geometry import Point, pt
from kverify.numbers import Q, sqrt
from kverify.symmetry import one_axis_frame as oa
from kverify.symmetry.one_axis_frame import (F_y, R_y, balanced, compare_rank, half_plane,
                                      is_symmetric_about_y, mirror, on_y_axis, one_axis_class,
                                      rank_key, y_axis_x)

F_SYM = (pt(-2, 0), pt(2, 0), pt(0, 3))  # F_c = (0, 1), f2 on the axis
F_SYM_EVEN = (pt(-2, 0), pt(2, 0))
F_ASYM = (pt(-2, 0), pt(3, 0), pt(0, 3))


def test_doctests() -> None:
    assert doctest.testmod(oa).failed == 0


def test_axis_through_centroid() -> None:
    assert y_axis_x(F_ASYM) == Q(1, 3)
    assert on_y_axis(pt(Q(1, 3), 7), F_ASYM)
    assert not on_y_axis(pt(0, 7), F_ASYM)


def test_mirror_is_involution_and_fixes_axis() -> None:
    p = pt(Q(5, 7), -2)
    assert mirror(mirror(p, F_ASYM), F_ASYM) == p
    assert mirror(pt(Q(1, 3), 4), F_ASYM) == pt(Q(1, 3), 4)
    assert half_plane(mirror(p, F_ASYM), F_ASYM) == -half_plane(p, F_ASYM)


def test_rank_orders_y_first() -> None:
    # higher y wins even with smaller beta
    assert compare_rank(pt(0, 5), pt(100, 4), F_SYM_EVEN, True) == 1
    # same y: beta decides; unagreed x makes mirror images equal rank
    assert compare_rank(pt(3, 1), pt(-3, 1), F_SYM_EVEN, True) == 1
    assert compare_rank(pt(3, 1), pt(-3, 1), F_SYM_EVEN, False) == 0
    pts = [pt(1, 2), pt(-5, 2), pt(0, -1)]
    order = sorted(pts, key=lambda p: rank_key(p, F_SYM_EVEN, False))
    assert order == [pt(0, -1), pt(1, 2), pt(-5, 2)]


def test_symmetry_with_algebraic_coordinates() -> None:
    s = sqrt(Q(2))
    F = (Point(-s, Q(0)), Point(s, Q(0)))
    assert is_symmetric_about_y([Point(-s, Q(1)), Point(s, Q(1))], F)
    assert not is_symmetric_about_y([Point(-s, Q(1)), Point(s + Q(1, 10**9), Q(1))], F)


def _cfg(robots, fixed, k=1) -> Configuration:
    return Configuration(robots=tuple(robots), fixed=tuple(fixed), k=k)


def test_all_five_classes() -> None:
    assert one_axis_class(_cfg([pt(0, 5), pt(1, 5), pt(2, 5)], F_ASYM)) == "I1"
    assert one_axis_class(_cfg([pt(1, 5), pt(-1, 6), pt(0, 9)], F_SYM)) == "I2"
    assert one_axis_class(_cfg([pt(1, 5), pt(-1, 5), pt(0, 9)], F_SYM)) == "I3"
    assert one_axis_class(_cfg([pt(1, 5), pt(-1, 5)], F_SYM_EVEN)) == "I4"
    r = [pt(1, 5), pt(-1, 5), pt(3, 6), pt(-3, 6)]
    assert one_axis_class(_cfg(r, F_SYM + (pt(0, -3),))) == "I5"


def test_robot_on_fixed_point_on_axis_is_I3() -> None:
    # a robot standing on f on the y-axis is a robot position on the y-axis
    c = _cfg([pt(0, 3), pt(1, 1), pt(-1, 1)], F_SYM)
    assert one_axis_class(c) == "I3"
    assert R_y(c.robots, c.fixed) == (pt(0, 3),)
    assert F_y(c.fixed) == (pt(0, 3),)


def test_balanced() -> None:
    assert balanced([pt(-1, 0), pt(1, 0), pt(0, 4)], F_SYM_EVEN)
    assert not balanced([pt(-1, 0), pt(-1, 5), pt(1, 0)], F_SYM_EVEN)


coords = st.integers(-6, 6)


@st.composite
def configs(draw):
    half_f = draw(st.lists(st.tuples(st.integers(1, 6), coords), min_size=1, max_size=2,
                           unique=True))
    fixed = [pt(x, y) for x, y in half_f] + [pt(-x, y) for x, y in half_f]
    if draw(st.booleans()):
        fixed.append(pt(0, draw(st.integers(7, 9))))
    if draw(st.booleans()):
        fixed[0] = fixed[0] + pt(0, 20)  # break the symmetry of F
    half_r = draw(st.lists(st.tuples(st.integers(1, 6), coords), min_size=1, max_size=3,
                           unique=True))
    robots = [pt(x, y) for x, y in half_r] + [pt(-x, y) for x, y in half_r]
    if draw(st.booleans()):
        robots.append(pt(0, -10))
    if draw(st.booleans()):
        robots[0] = robots[0] + pt(0, 30)
    # centre the axis of the robots on F_c
    fc = sum((f.x for f in fixed), Q(0)) / len(fixed)
    robots = [pt(r.x + fc, r.y) for r in robots]
    return _cfg(robots, fixed)


def _transform(c: Configuration, a: Q, b: Q, s: Q, flip: bool) -> Configuration:
    def t(p: Point) -> Point:
        x = -p.x if flip else p.x
        return Point(s * x + a, s * p.y + b)

    return _cfg([t(p) for p in c.robots], [t(f) for f in c.fixed])


@settings(max_examples=60, deadline=None)
@given(configs(), st.integers(-5, 5), st.integers(-5, 5), st.integers(1, 4), st.booleans())
def test_class_invariant_under_y_preserving_maps(c, a, b, s, flip) -> None:
    d = _transform(c, Q(a, 3), Q(b, 7), Q(s, 3), flip)
    assert one_axis_class(d) == one_axis_class(c)


@settings(max_examples=60, deadline=None)
@given(configs())
def test_class_matches_definition_by_brute_force(c) -> None:
    x0 = y_axis_x(c.fixed)

    def sym(ps):
        return all(any(q == Point(2 * x0 - p.x, p.y) for q in ps) for p in ps)

    cls = one_axis_class(c)
    if not sym(c.fixed):
        assert cls == "I1"
    elif not sym(c.robots):
        assert cls == "I2"
    elif any(r.x == x0 for r in c.robots):
        assert cls == "I3"
    elif any(f.x == x0 for f in c.fixed):
        assert cls == "I5"
    else:
        assert cls == "I4"
