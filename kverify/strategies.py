"""Hypothesis strategies for kverify: exact numbers, points, isometries and configurations.

Public and usable from a user's own property tests. Everything drawn is exact (``mpq`` or
:class:`~kverify.numbers.Alg`); no float enters any value. Shrinking moves toward small,
readable examples: integers shrink to 0, denominators to 1, lists to few elements, group orders
and ``k`` to the first (smallest) admissible value.

Configurations with a prescribed symmetry are built as *orbits of generator points under an
exact group* (:func:`symmetry_group`), so they are symmetric by construction and do not rely on
kverify's symmetry detector (which the tests then check against). The groups are the ones the
thesis needs: the mirror of Chapter 3 (reflection in the y-axis, Section 3.2), rotations of order
2, 3, 4, 6 and the dihedral groups of Chapter 4 (Lemmas 4.2.1 and 4.2.2; orders 3 and 6 use
exact ``sqrt(3)`` coordinates).

Examples
--------
>>> from hypothesis import given, settings
>>> @settings(max_examples=5, deadline=None)
... @given(symmetric_configurations(symmetry="rot3"))
... def t(c):
...     g = symmetry_group("rot3")
...     assert all(set(map(s.apply, c.robots)) == set(c.robots) for s in g)
>>> t()

Notes
-----
* Orbits of different generators can coincide; such draws are rejected with ``assume`` (rare
  with the default coordinate ranges), so every drawn configuration has exactly the requested
  counts and is a valid :class:`~kverify.configuration.Configuration`.
* Schedules and adversaries for the engine are drawn as plain data (a seed and a list of
  event choices); see :func:`schedules`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Sequence

from hypothesis import assume
from hypothesis import strategies as st

from .configuration import REGIMES, Configuration
from .geometry import Isometry, Point, identity, pt, reflection, rotation, translation
from .numbers import Q, Real, sign, sqrt
from .symmetry.one_axis_frame import ONE_AXIS_CLASSES

__all__ = ["small_integers", "rationals", "quadratic_irrationals", "nested_radicals",
           "exact_zeros", "algebraic_numbers", "points", "pythagorean_rotations",
           "square_symmetries", "hexagonal_rotations", "rational_isometries", "SYMMETRIES",
           "symmetry_group", "orbit", "OrbitSpec", "symmetric_configurations",
           "near_symmetric", "asymmetric_configurations", "one_axis_configurations",
           "configurations", "schedules", "mirror_image_y", "is_mirror_symmetric_y",
           "REGIMES", "ONE_AXIS_CLASSES"]


_SQUAREFREE = (2, 3, 5, 6, 7)


# -- numbers ---------------------------------------------------------------------------------
def small_integers(bound: int = 10) -> st.SearchStrategy[int]:
    """Integers in ``[-bound, bound]``, shrinking to 0."""
    return st.integers(min_value=-bound, max_value=bound)


@st.composite
def rationals(draw: Callable, bound: int = 20, max_den: int = 6) -> Real:
    """Exact rationals ``a/b`` with ``|a| <= bound``, ``1 <= b <= max_den``; shrink to ``0``, ``1``.

    Examples
    --------
    >>> from hypothesis import find
    >>> find(rationals(), lambda x: x > 3)
    mpq(4,1)
    """
    num = draw(small_integers(bound))
    den = draw(st.integers(min_value=1, max_value=max_den))
    return Q(num, den)


@st.composite
def quadratic_irrationals(draw: Callable, bound: int = 10,
                          radicands: Sequence[int] = _SQUAREFREE) -> Real:
    """``a + b sqrt(d)`` with rational ``a``, nonzero rational ``b``, square-free ``d`` (an Alg)."""
    a = draw(rationals(bound=bound, max_den=4))
    b = draw(rationals(bound=bound, max_den=4).filter(lambda v: v != 0))
    d = draw(st.sampled_from(list(radicands)))
    return a + b * sqrt(Q(d))


@st.composite
def nested_radicals(draw: Callable, bound: int = 6) -> Real:
    """``sqrt(a + b sqrt(d))`` with ``a + b sqrt(d) > 0`` (degree up to 4)."""
    inner = draw(quadratic_irrationals(bound=bound))
    assume(sign(inner) > 0)
    return sqrt(inner)


def _zero_products(p: int, q: int) -> Real:
    return sqrt(Q(p)) * sqrt(Q(q)) - sqrt(Q(p * q))


def _zero_denest(a: int) -> Real:
    # (1 + sqrt(a))^2 = 1 + a + 2 sqrt(a), so sqrt(1 + a + 2 sqrt(a)) - 1 - sqrt(a) = 0
    return sqrt(Q(1 + a) + 2 * sqrt(Q(a))) - 1 - sqrt(Q(a))


def _zero_sum_of_roots(a: int) -> Real:
    # sqrt(4a) = 2 sqrt(a)
    return sqrt(Q(4 * a)) - sqrt(Q(a)) - sqrt(Q(a))


@st.composite
def exact_zeros(draw: Callable) -> Real:
    """Expressions that are exactly zero but not syntactically so.

    For instance ``sqrt(2) sqrt(3) - sqrt(6)`` or ``sqrt(3 + 2 sqrt(2)) - 1 - sqrt(2)``; any
    sign routine must return 0 for every one of them.
    """
    kind = draw(st.sampled_from(["product", "denest", "sum"]))
    p = draw(st.sampled_from(list(_SQUAREFREE)))
    if kind == "product":
        q = draw(st.sampled_from([d for d in _SQUAREFREE if d != p]))
        return _zero_products(p, q)
    return _zero_denest(p) if kind == "denest" else _zero_sum_of_roots(p)


def algebraic_numbers(bound: int = 10) -> st.SearchStrategy[Real]:
    """Rationals (first, so shrinking prefers them), quadratic irrationals and nested radicals."""
    return st.one_of(rationals(bound=bound), quadratic_irrationals(bound=bound),
                     nested_radicals(bound=min(bound, 6)))


@st.composite
def points(draw: Callable, coords: st.SearchStrategy[Real] | None = None) -> Point:
    """Exact points; coordinates from ``coords`` (default: small integers as rationals)."""
    c = coords if coords is not None else small_integers(10).map(Q)
    return Point(draw(c), draw(c))


# -- isometries ------------------------------------------------------------------------------
@st.composite
def pythagorean_rotations(draw: Callable, centre: Point | None = None,
                          max_m: int = 6) -> Isometry:
    """Rotations with rational cosine and sine from the triple ``(u^2 - v^2, 2uv, u^2 + v^2)``."""
    u = draw(st.integers(min_value=1, max_value=max_m))
    v = draw(st.integers(min_value=0, max_value=u - 1))
    h = u * u + v * v
    c, s = Q(u * u - v * v, h), Q(2 * u * v, h)
    quadrant = draw(st.integers(min_value=0, max_value=3))
    for _ in range(quadrant):  # multiply by i: (c, s) -> (-s, c)
        c, s = -s, c
    return rotation(centre or pt(0, 0), c, s)


def square_symmetries(centre: Point | None = None) -> list[Isometry]:
    """The 8 symmetries of the square (dihedral group of order 8) about ``centre``."""
    return _dihedral(4, centre or pt(0, 0))


def hexagonal_rotations(centre: Point | None = None) -> list[Isometry]:
    """The 6 rotations by multiples of 60 degrees, with exact ``sqrt(3)/2`` entries."""
    return _cyclic(6, centre or pt(0, 0))


@st.composite
def rational_isometries(draw: Callable, reflect: bool | None = None) -> Isometry:
    """A Pythagorean rotation, optionally a mirror, then a small rational translation."""
    r = draw(pythagorean_rotations())
    if reflect if reflect is not None else draw(st.booleans()):
        r = r @ reflection(pt(0, 0), pt(1, 0))
    t = draw(points())
    return translation(t) @ r


# -- groups and orbits -----------------------------------------------------------------------
def _cos_sin(order: int, j: int) -> tuple[Real, Real]:
    """Exact ``(cos, sin)`` of ``2 pi j / order`` for ``order`` in 1, 2, 3, 4, 6."""
    h = sqrt(Q(3)) / 2
    table = {1: [(Q(1), Q(0))],
             2: [(Q(1), Q(0)), (Q(-1), Q(0))],
             3: [(Q(1), Q(0)), (Q(-1, 2), h), (Q(-1, 2), -h)],
             4: [(Q(1), Q(0)), (Q(0), Q(1)), (Q(-1), Q(0)), (Q(0), Q(-1))],
             6: [(Q(1), Q(0)), (Q(1, 2), h), (Q(-1, 2), h), (Q(-1), Q(0)), (Q(-1, 2), -h),
                 (Q(1, 2), -h)]}
    if order not in table:
        raise ValueError(f"order={order!r}: only 1, 2, 3, 4, 6 have exact rotations here")
    return table[order][j % order]


def _cyclic(order: int, centre: Point) -> list[Isometry]:
    return [rotation(centre, *_cos_sin(order, j)) for j in range(order)]


def _dihedral(order: int, centre: Point) -> list[Isometry]:
    """Rotations of ``order`` plus the mirrors ``R^j S`` with ``S`` the mirror in the y-axis."""
    mirror = reflection(centre, pt(0, 1))
    rots = _cyclic(order, centre)
    return rots + [r @ mirror for r in rots]


SYMMETRIES = ("none", "mirror", "rot2", "rot3", "rot4", "rot6", "dih2", "dih3", "dih4", "dih6")
"""Names accepted by :func:`symmetry_group`: ``mirror`` is the reflection in the vertical line
through the centre (the y-axis of Chapter 3); ``rotP`` the cyclic group of order P; ``dihP`` the
dihedral group of order 2P containing that mirror."""


def symmetry_group(name: str, centre: Point | None = None) -> list[Isometry]:
    """The exact group called ``name`` (see :data:`SYMMETRIES`) about ``centre`` (default origin).

    Examples
    --------
    >>> len(symmetry_group("dih3")), len(symmetry_group("rot4"))
    (6, 4)
    """
    c = centre or pt(0, 0)
    if name not in SYMMETRIES:
        raise ValueError(f"symmetry={name!r}: expected one of {', '.join(SYMMETRIES)}")
    if name == "none":
        return [identity()]
    if name == "mirror":
        return _dihedral(1, c)
    if name.startswith("rot"):
        return _cyclic(int(name[3:]), c)
    if name.startswith("dih"):
        return _dihedral(int(name[3:]), c)
    raise ValueError(f"symmetry={name!r}: expected one of {', '.join(SYMMETRIES)}")


def orbit(p: Point, group: Sequence[Isometry]) -> list[Point]:
    """The distinct images of ``p`` under ``group``, in the group's order."""
    seen: dict[Point, None] = {}
    for g in group:
        seen.setdefault(g.apply(p), None)
    return list(seen)


def _orbits(gens: Sequence[Point], group: Sequence[Isometry]) -> list[Point]:
    seen: dict[Point, None] = {}
    for p in gens:
        for q in orbit(p, group):
            seen.setdefault(q, None)
    return list(seen)


# -- orbit bookkeeping -----------------------------------------------------------------------
@dataclass(frozen=True)
class OrbitSpec:
    """How many generator points of each kind: free orbits, orbits on a mirror axis, centre."""

    free: int
    axis: int
    centre: bool

    def size(self, group_name: str) -> int:
        """The number of points these orbits contain under the group ``group_name``."""
        g, a = _orbit_sizes(group_name)
        return self.free * g + self.axis * a + int(self.centre)


def _orbit_sizes(name: str) -> tuple[int, int]:
    """(size of a free orbit, size of an orbit of a point on a mirror axis; 0 if no mirror)."""
    g = len(symmetry_group(name))
    has_mirror = name == "mirror" or name.startswith("dih")
    return g, (g // 2 if has_mirror else 0)


def _decompositions(total: int, name: str, centre_ok: bool) -> list[OrbitSpec]:
    """All orbit specs whose sizes add up to ``total`` (few orbits first)."""
    g, a = _orbit_sizes(name)
    out = []
    for centre in ((False, True) if centre_ok else (False,)):
        rest = total - int(centre)
        for axis in range(0, (rest // a if a else 0) + 1):
            left = rest - axis * a
            if left >= 0 and left % g == 0:
                out.append(OrbitSpec(left // g, axis, centre))
    out.sort(key=lambda s: (s.free + s.axis + s.centre, s.centre, s.axis))
    return out


@st.composite
def _generators(draw: Callable, spec: OrbitSpec, name: str, bound: int,
                axis_dir: Point) -> list[Point]:
    """Generator points: free ones (off every axis), ones on the axis, and the centre."""
    coord = small_integers(bound).map(Q)
    gens: list[Point] = []
    if spec.centre:
        gens.append(pt(0, 0))
    for _ in range(spec.axis):
        t = draw(st.integers(min_value=1, max_value=bound))
        gens.append(Point(axis_dir.x * t, axis_dir.y * t))
    for _ in range(spec.free):
        gens.append(Point(draw(coord), draw(coord)))
    return gens


def _exact_orbits(gens: Sequence[Point], group: Sequence[Isometry], expected: int) -> list[Point]:
    pts = _orbits(gens, group)
    assume(len(pts) == expected)
    return pts


# -- configurations --------------------------------------------------------------------------
def _robot_total(k: int, m: int, regime: str, delta: int) -> int:
    if regime == "n=km":
        return k * m
    if regime == "n>km":
        return k * m + delta
    if regime == "n<km":
        return k * m - delta
    raise ValueError(f"regime={regime!r}: expected one of {', '.join(REGIMES)}")


@st.composite
def symmetric_configurations(draw: Callable, symmetry: str = "mirror", regime: str = "n=km",
                             max_k: int = 3, max_fixed_orbits: int = 2, bound: int = 8,
                             robot_on_axis: bool | None = None,
                             robot_at_centre: bool | None = None,
                             fixed_on_axis: bool | None = None,
                             fixed_at_centre: bool | None = False,
                             transform: bool = False,
                             ks: Sequence[int] | None = None) -> Configuration:
    """Configurations invariant under :func:`symmetry_group` ``(symmetry)`` by construction.

    Fixed points and robots are unions of orbits of generator points. ``robot_on_axis`` /
    ``robot_at_centre`` / ``fixed_on_axis`` / ``fixed_at_centre`` force (True), forbid (False)
    or leave free (None) points on a mirror axis (the y-axis for ``mirror``) or at the centre
    (for ``mirror`` the centre is just a point of the axis, and fixed points never use it). ``regime`` is one of
    :data:`REGIMES`; ``ks`` restricts ``k`` (e.g. odd values only). With ``transform`` an
    exact rational isometry moves the whole
    configuration (the symmetry is kept, about a moved centre); Chapter 3 tests keep the
    y-axis and leave it False.
    """
    group = symmetry_group(symmetry)
    fspec = draw(_fixed_spec(symmetry, max_fixed_orbits, fixed_on_axis, fixed_at_centre))
    m = fspec.size(symmetry)
    k, n, rspec = draw(_robot_plan(symmetry, m, regime, max_k, robot_on_axis, robot_at_centre,
                                   fspec.centre, ks))
    axis_dir = pt(0, 1)
    fixed = _exact_orbits(draw(_generators(fspec, symmetry, bound, axis_dir)), group, m)
    robots = _exact_orbits(draw(_generators(rspec, symmetry, bound, axis_dir)), group, n)
    c = Configuration(robots=tuple(robots), fixed=tuple(fixed), k=k,
                      name=f"{symmetry}, {regime}")
    return _moved(c, draw(rational_isometries(reflect=False))) if transform else c


def _allowed(flag: bool | None) -> tuple[bool, ...]:
    return (False, True) if flag is None else (flag,)


@st.composite
def _fixed_spec(draw: Callable, symmetry: str, max_orbits: int, on_axis: bool | None,
                at_centre: bool | None) -> OrbitSpec:
    _, a = _orbit_sizes(symmetry)
    want_axis = draw(st.sampled_from(_allowed(on_axis) if a else (False,)))
    axis = draw(st.integers(1, max_orbits)) if want_axis else 0
    centre = draw(st.sampled_from(_allowed(at_centre))) if symmetry != "mirror" else False
    free = draw(st.integers(0 if (axis or centre) else 1, max_orbits))
    return OrbitSpec(free, axis, centre)


@st.composite
def _robot_plan(draw: Callable, symmetry: str, m: int, regime: str, max_k: int,
                on_axis: bool | None, at_centre: bool | None, fixed_centre: bool,
                ks: Sequence[int] | None = None) -> tuple[int, int, OrbitSpec]:
    """Draw ``k`` and the robot orbits; only plans that realize the requested counts."""
    g, a = _orbit_sizes(symmetry)
    plans = []
    for k in (ks if ks is not None else range(1, max_k + 1)):
        for delta in range(1, g + 2):
            n = _robot_total(k, m, regime, delta)
            for spec in (_decompositions(n, symmetry, centre_ok=True) if n > 0 else []):
                if _spec_ok(spec, a, on_axis, at_centre):
                    plans.append((k, n, spec))
            if regime == "n=km":
                break
    assume(plans)
    return draw(st.sampled_from(plans))


def _spec_ok(spec: OrbitSpec, axis_size: int, on_axis: bool | None,
             at_centre: bool | None) -> bool:
    if on_axis is not None and (spec.axis > 0) != on_axis:
        return False
    if at_centre is not None and spec.centre != at_centre:
        return False
    return axis_size > 0 or spec.axis == 0


def _moved(c: Configuration, g: Isometry) -> Configuration:
    return Configuration(robots=tuple(map(g.apply, c.robots)),
                         fixed=tuple(map(g.apply, c.fixed)), k=c.k, name=c.name)


@st.composite
def near_symmetric(draw: Callable, base: st.SearchStrategy[Configuration] | None = None,
                   max_den: int = 4, which: str | None = None) -> Configuration:
    """A symmetric configuration with one coordinate of one point moved by ``1/d``.

    The moved point is a robot or a fixed point (``which`` = ``"robot"`` / ``"fixed"`` / None
    for either); the result keeps distinct positions. The result is usually, not always,
    asymmetric (moving a point of an axis along the axis keeps a mirror): callers that need
    asymmetry check it.
    """
    c = draw(base if base is not None else symmetric_configurations())
    kinds = [which] if which else (["robot", "fixed"] if c.robots else ["fixed"])
    which = draw(st.sampled_from(kinds))
    pts = list(c.robots if which == "robot" else c.fixed)
    i = draw(st.integers(0, len(pts) - 1))
    d = Q(draw(st.sampled_from([1, -1])), draw(st.integers(1, max_den)))
    p = pts[i]
    pts[i] = Point(p.x + d, p.y) if draw(st.booleans()) else Point(p.x, p.y + d)
    assume(len(set(pts)) == len(pts))
    robots, fixed = (pts, c.fixed) if which == "robot" else (c.robots, pts)
    return Configuration(robots=tuple(robots), fixed=tuple(fixed), k=c.k,
                         name=f"near {c.name}: {which}[{i}] moved")


@st.composite
def asymmetric_configurations(draw: Callable, regime: str = "n=km", max_k: int = 3,
                              max_m: int = 4, bound: int = 8) -> Configuration:
    """Configurations of random distinct integer points (no symmetry imposed or excluded)."""
    m = draw(st.integers(1, max_m))
    k = draw(st.integers(1, max_k))
    if regime == "n<km":
        assume(k * m > 1)
    delta = draw(st.integers(1, 3 if regime != "n<km" else min(3, k * m - 1)))
    n = _robot_total(k, m, regime, delta)
    coord = small_integers(bound).map(Q)
    pair = st.tuples(coord, coord).map(lambda t: Point(*t))
    fixed = draw(st.lists(pair, min_size=m, max_size=m, unique=True))
    robots = draw(st.lists(pair, min_size=n, max_size=n, unique=True))
    return Configuration(robots=tuple(robots), fixed=tuple(fixed), k=k, name=f"random, {regime}")


def configurations(regime: str = "n=km", max_k: int = 3) -> st.SearchStrategy[Configuration]:
    """Any configuration: random ones first (they shrink best), then symmetric ones."""
    return st.one_of(asymmetric_configurations(regime=regime, max_k=max_k),
                     st.sampled_from(SYMMETRIES[1:]).flatmap(
                         lambda s: symmetric_configurations(symmetry=s, regime=regime,
                                                            max_k=max_k)))


# -- Chapter 3: the partition I1..I5 about the y-axis through F_c (Section 3.2) ---------------
def mirror_image_y(p: Point, axis_x: Real) -> Point:
    """The mirror image of ``p`` in the vertical line ``x = axis_x`` (``phi`` of Section 3.2)."""
    return Point(2 * axis_x - p.x, p.y)


def is_mirror_symmetric_y(pts: Sequence[Point], axis_x: Real) -> bool:
    """Every point has its mirror image in the set (exact set equality)."""
    s = set(pts)
    return all(mirror_image_y(p, axis_x) in s for p in pts)


@st.composite
def one_axis_configurations(draw: Callable, cls: str = "I5", regime: str = "n=km",
                            max_k: int = 3, bound: int = 8,
                            ks: Sequence[int] | None = None,
                            max_fixed_orbits: int = 2) -> Configuration:
    """Configurations of the class ``cls`` of Section 3.2 (y-axis = vertical line through F_c).

    I1: F not symmetric about the y-axis. I2: F symmetric, R not. I3: both symmetric, a robot on
    the y-axis. I4: both symmetric, no fixed point or robot on the y-axis. I5: both symmetric,
    a fixed point on the y-axis, no robot on it. Membership is re-checked exactly with
    :func:`is_mirror_symmetric_y` (independent of :mod:`kverify.symmetry`).
    """
    flags = {"I3": (None, True), "I4": (False, False), "I5": (True, False)}
    if cls in flags:
        fy, ry = flags[cls]
        c = draw(symmetric_configurations("mirror", regime, max_k, max_fixed_orbits,
                                          bound=bound, robot_on_axis=ry, robot_at_centre=False,
                                          fixed_on_axis=fy, ks=ks))
    elif cls in ("I1", "I2"):
        base = symmetric_configurations("mirror", regime, max_k, bound=bound, ks=ks)
        c = draw(near_symmetric(base, which="fixed" if cls == "I1" else "robot"))
    else:
        raise ValueError(f"cls={cls!r}: expected one of {', '.join(ONE_AXIS_CLASSES)}")
    assume(_one_axis_class(c) == cls)
    return c


def _one_axis_class(c: Configuration) -> str:
    ax = c.centroid().x
    if not is_mirror_symmetric_y(c.fixed, ax):
        return "I1"
    if not is_mirror_symmetric_y(c.robots, ax):
        return "I2"
    if any(sign(r.x - ax) == 0 for r in c.robots):
        return "I3"
    return "I5" if any(sign(f.x - ax) == 0 for f in c.fixed) else "I4"


# -- engine schedules ------------------------------------------------------------------------
@st.composite
def schedules(draw: Callable, max_events: int = 40, max_choice: int = 7) -> dict:
    """An engine schedule as data: ``{"seed": int, "choices": [int, ...]}``.

    ``seed`` drives a seeded scheduler/adversary; ``choices`` is an explicit event-choice list
    (index of the enabled event to fire, taken modulo the number enabled) that shrinks toward
    short lists of zeros (the first enabled event, i.e. a round-robin-like order).
    """
    seed = draw(st.integers(min_value=0, max_value=2 ** 32 - 1))
    choices = draw(st.lists(st.integers(min_value=0, max_value=max_choice), max_size=max_events))
    return {"seed": seed, "choices": choices}
