"""Verdicts are invariant under exact isometries and scalings of the input.

One-axis models (one-axis, fat-one-axis): only maps preserving the y-direction and its
orientation -- translations, positive scalings (not for fat robots, which have a unit size)
and the flip x -> -x. Disoriented models: every isometry (rational rotations from Pythagorean
triples, reflections, translations) and scalings.
"""

from __future__ import annotations

from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from kverify.classify import classify_all
from kverify.classify.findings import GROUPS, orbit
from kverify.configuration import Configuration
from kverify.geometry import Point
from kverify.numbers import Q

seeds = st.tuples(st.integers(-3, 3), st.integers(-3, 3))
ONE_AXIS = ["one-axis", "fat-one-axis"]
NO_AXIS = ["no-axis", "opaque-complete", "opaque-zero", "opaque-zero-lights", "fat-no-axis",
           "fat-opaque"]


@st.composite
def configs(draw):
    gens = GROUPS[draw(st.sampled_from(sorted(GROUPS)))]
    fixed: list = []
    for s in draw(st.lists(seeds, min_size=1, max_size=2)):
        fixed += [p for p in orbit(s, gens) if p not in fixed]
    robots: list = []
    for s in draw(st.lists(seeds, min_size=1, max_size=2)):
        robots += [p for p in orbit(s, gens) if p not in robots]
    assume(len(robots) + len(fixed) <= 10)
    k = draw(st.sampled_from([None, 1, 2, 3]))
    if k is None:
        assume(len(robots) % len(fixed) == 0)
        k = len(robots) // len(fixed)
    scale = Q(draw(st.integers(2, 4)))          # spread out so fat preconditions vary
    mk = lambda p: Point(Q(p[0]) * scale, Q(p[1]) * scale)  # noqa: E731
    return Configuration(robots=tuple(map(mk, robots)), fixed=tuple(map(mk, fixed)), k=k)


def _key(result: dict) -> dict:
    return {m: (r["class"], r["verdict"], tuple(r["theorems"]), r["obstruction"]["found"],
                r["agree"]) for m, r in result["models"].items()}


def _map(c: Configuration, f) -> Configuration:
    return Configuration(robots=tuple(map(f, c.robots)), fixed=tuple(map(f, c.fixed)), k=c.k)


SETTINGS = settings(max_examples=40, deadline=None,
                    suppress_health_check=[HealthCheck.filter_too_much, HealthCheck.too_slow])


@SETTINGS
@given(configs(), st.integers(-7, 7), st.integers(-7, 7), st.booleans())
def test_one_axis_models_invariant_under_translation_and_flip(c, a, b, flip) -> None:
    def f(p: Point) -> Point:
        return Point((-p.x if flip else p.x) + Q(a, 3), p.y + Q(b, 5))

    assert _key(classify_all(_map(c, f), ONE_AXIS)) == _key(classify_all(c, ONE_AXIS))


@SETTINGS
@given(configs(), st.integers(1, 5), st.integers(1, 3))
def test_point_one_axis_invariant_under_scaling(c, num, den) -> None:
    s = Q(num, den)
    d = _map(c, lambda p: Point(p.x * s, p.y * s))
    assert _key(classify_all(d, ["one-axis"])) == _key(classify_all(c, ["one-axis"]))


ROTATIONS = [(Q(1), Q(0)), (Q(0), Q(1)), (Q(3, 5), Q(4, 5)), (Q(-5, 13), Q(12, 13)),
             (Q(-8, 17), Q(-15, 17))]


@SETTINGS
@given(configs(), st.sampled_from(ROTATIONS), st.booleans(), st.integers(-5, 5),
       st.integers(1, 3))
def test_disoriented_models_invariant_under_isometries_and_scaling(c, rot, refl, t, s) -> None:
    cos, sin = rot
    sc = Q(s)

    def f(p: Point) -> Point:
        x, y = p.x, (-p.y if refl else p.y)
        return Point(cos * x - sin * y + Q(t, 7), sin * x + cos * y - Q(t, 3))

    point_models = ["no-axis", "opaque-complete", "opaque-zero", "opaque-zero-lights"]
    assert _key(classify_all(_map(c, f), NO_AXIS)) == _key(classify_all(c, NO_AXIS))
    d = _map(c, lambda p: Point(p.x * sc, p.y * sc))
    assert _key(classify_all(d, point_models)) == _key(classify_all(c, point_models))
