"""Placements of the agreed y-axis on a congruence class (models with one-axis agreement).

In Chapter 3 (and Chapter 6) the robots agree on the direction and orientation of the y-axis
(seed lines 397, 461), and the classes I1-I5 are defined by symmetry about the vertical line
through ``F_c``. A verdict of these models is therefore *not* a function of the congruence class:
the same class placed with a different line of symmetry of ``F`` vertical can move from I5
(unsolvable for odd k) to I3 (solvable). An exhaustive check over congruence classes must classify
each class once per essentially different placement of the axis:

* every line of symmetry ``L`` of ``F`` (of ``Aut(C)`` through the fixed point when ``m = 1``), in
  both directions, up to the action of ``Aut(C)`` on directed lines (two placements are the same
  oriented configuration iff an automorphism maps one directed axis onto the other; the robots do
  not agree on the x-direction, so mirror images in the vertical line are the same);
* one *generic* orientation in which no line of symmetry of ``F`` is vertical (all of them give
  the same classes; the placement as enumerated is used when it is generic, else a rotation by a
  Pythagorean angle).

The rotated copies are exact (coordinates in ``Q(sqrt(|d|^2))`` for an axis direction ``d``).

Examples
--------
>>> from kverify.configuration import Configuration
>>> from kverify.geometry import pt
>>> c = Configuration(robots=(pt(-1, 1), pt(1, 1)), fixed=(pt(0, 0), pt(0, 2)), k=1)
>>> placements = axis_placements(c)
>>> [name for name, _ in placements]
['axis(1,0)', 'axis(0,1)', 'generic']
>>> placements[0][1].fixed          # the line y = 1 of c turned vertical, F_c kept
(Point(1, 1), Point(-1, 1))
"""

from __future__ import annotations

from math import gcd, lcm
from typing import Any, cast

from gmpy2 import mpq

from ..configuration import Configuration
from ..geometry import Point, cross, dot, norm2, rotation
from ..numbers import Q, sign, sqrt, to_str
from ..symmetry import configuration_group, fixed_group
from .lattice import Lattice, LatticeMap
from .orderly import Placement, Spec

__all__ = ["axis_placements", "lattice_axis_placements", "lattice_axis_directions",
           "axis_facts", "axis_classes", "integer_frame", "directions_from_automorphisms",
           "PYTHAGOREAN"]

PYTHAGOREAN = [(Q(3, 5), Q(4, 5)), (Q(5, 13), Q(12, 13)), (Q(8, 17), Q(15, 17)),
               (Q(7, 25), Q(24, 25)), (Q(20, 29), Q(21, 29)), (Q(12, 37), Q(35, 37))]


def _axis_directions(c: Configuration) -> list[Point]:
    fg = fixed_group(c)
    if not fg.is_infinite():
        return [a.direction for a in fg.axes]
    cg = configuration_group(c)
    return [] if cg.is_infinite() else [a.direction for a in cg.axes]


def _same_direction(u: Point, v: Point) -> bool:
    return sign(cross(u, v)) == 0 and sign(dot(u, v)) > 0


def _directed_axes(c: Configuration, dirs: list[Point]) -> list[Point]:
    """Directed axes up to ``Aut(C)`` (one representative per orbit, in a fixed order)."""
    group = configuration_group(c)
    elements = () if group.is_infinite() else group.elements()
    reps: list[Point] = []
    for d in dirs:
        for e in (d, -d):
            if not any(_same_direction(g.linear(r), e) for r in reps for g in elements):
                reps.append(e)
    return reps


def _rotate_up(c: Configuration, d: Point) -> Configuration:
    """``c`` rotated about ``F_c`` so that the direction ``d`` points up (exact)."""
    length = sqrt(norm2(d))
    return _rotated(c, d.y / length, d.x / length)


def _similar_up(c: Configuration, d: Point) -> Configuration:
    """``c`` turned about ``F_c`` so that ``d`` points up *and scaled by* ``|d|``: the map
    ``v -> (d_y v_x - d_x v_y, d_x v_x + d_y v_y)`` about ``F_c``, i.e. ``|d|`` times the rotation
    of :func:`_rotate_up`. Its entries are ``d``'s coordinates, so a lattice configuration stays
    in the lattice's field (integers stay integers: no ``sqrt(|d|^2)``). Only for models whose
    verdicts and algorithms are invariant under similarity (the one-axis model: the robots share
    the direction of the y-axis, not a unit of length); the scale ``|d|`` must be stated where an
    absolute length (the adversary's delta) is used."""
    cx = c.centroid()

    def f(v: Point) -> Point:
        u = v - cx
        return Point(d.y * u.x - d.x * u.y + cx.x, d.x * u.x + d.y * u.y + cx.y)

    return Configuration(robots=tuple(f(p) for p in c.robots), fixed=tuple(f(p) for p in c.fixed),
                         k=c.k, lights=c.lights, name=c.name)


def _rotated(c: Configuration, cos: object, sin: object) -> Configuration:
    rot = rotation(c.centroid(), cos, sin)
    return Configuration(robots=tuple(rot.apply(p) for p in c.robots),
                         fixed=tuple(rot.apply(p) for p in c.fixed), k=c.k,
                         lights=c.lights, name=c.name)


def _vertical(d: Point) -> bool:
    return sign(d.x) == 0


def _generic(c: Configuration, dirs: list[Point]) -> Configuration:
    """``c`` itself when no axis is vertical, else rotated so that none is."""
    if not any(_vertical(d) for d in dirs):
        return c
    for cos, sin in PYTHAGOREAN:
        if not any(sign(d.x * cos - d.y * sin) == 0 for d in dirs):
            return _rotated(c, cos, sin)
    raise AssertionError("no generic Pythagorean rotation")  # pragma: no cover - finite axes


def axis_placements(c: Configuration) -> list[tuple[str, Configuration]]:
    """The essentially different placements of the agreed y-axis: ``(name, configuration)``.

    Names are ``axis(dx,dy)`` (the direction of ``c`` that is turned upwards) and ``generic``.
    A configuration with a single distinct position has only ``generic`` (itself).
    """
    dirs = _axis_directions(c)
    out = [(f"axis({to_str(d.x)},{to_str(d.y)})", _rotate_up(c, d))
           for d in _directed_axes(c, dirs)]
    return out + [("generic", _generic(c, dirs))]


# --------------------------------------------------------------------------- lattice fast path

def _axis_vector(lat: Lattice, g: LatticeMap) -> tuple[int, int]:
    """A lattice vector along the axis of the reflection ``z -> u conj(z) / den``.

    ``1 + u/den`` is fixed by ``z -> (u/den) conj(z)``; when ``u = -den`` the axis is
    perpendicular to the real axis: ``i`` on the square lattice, ``2 w - 1`` on the triangular.
    """
    u0, u1 = g.u
    if (u0, u1) == (-g.den, 0):
        return (0, 1) if lat.t == 0 else (-1, 2)
    a, b = u0 + g.den, u1
    d = gcd(a, b)
    return (a // d, b // d)


def similar_up(c: Configuration, d: Point) -> Configuration:
    """``c`` turned about ``F_c`` so that ``d`` points up *and scaled by* ``|d|``.

    The map ``v -> (d.y v.x - d.x v.y, d.x v.x + d.y v.y)`` (relative to ``F_c``) is the
    rotation of :func:`_rotate_up` times ``|d|``: no square root, so coordinates stay in the
    field of ``c``. Only for scale-invariant facts (the one-axis classes, ``y_axis_group``, the
    obstruction), never for distances.
    """
    o = c.centroid()

    def turn(p: Point) -> Point:
        vx, vy = p.x - o.x, p.y - o.y
        return Point(o.x + d.y * vx - d.x * vy, o.y + d.x * vx + d.y * vy)

    return Configuration(robots=tuple(turn(p) for p in c.robots),
                         fixed=tuple(turn(p) for p in c.fixed), k=c.k, lights=c.lights,
                         name=c.name)


def axis_facts(c: Configuration, d: Point, ints: Any = None) -> tuple[Any, Any] | None:
    """The one-axis facts and ``y_axis_group`` of ``similar_up(c, d)``, read off ``c`` itself.

    Relative to ``F_c``, the turned copy has ``x' = d.y v.x - d.x v.y`` and
    ``y' = d.x v.x + d.y v.y``; the mirror in its y-axis is ``(x', y') -> (-x', y')``. Classes
    I1-I5 (Section 3.2), ``F_y``, ``R_y`` and the reflection as a permutation follow with
    integer arithmetic and hashing, without building the copy. ``x0`` is that of the copy
    (``F_c.x``: the turn keeps ``F_c``). None when a coordinate is irrational (the caller then
    uses the copy). ``ints`` is :func:`integer_frame` of ``c`` (computed once per class).
    ``tests/test_enumerate_fast.py`` compares the result with
    :func:`kverify.models.one_axis.one_axis_facts` and
    :func:`kverify.classify.obstruction.y_axis_group` on the copies.

    Examples
    --------
    >>> from kverify.geometry import pt
    >>> c = Configuration(robots=(pt(-1, 1), pt(1, 1)), fixed=(pt(0, 0), pt(0, 2)), k=1)
    >>> fa, g = axis_facts(c, pt(0, 1))
    >>> fa.cls, fa.fy, fa.ry, [e.perm for e in g.elements]
    ('I5', (0, 1), (), [(0, 1, 2, 3), (1, 0, 2, 3)])
    """
    from ..classify.obstruction import Element, PermGroup
    from ..models.one_axis import OneAxisFacts
    from ..numbers import is_rational

    if ints is None:
        ints = integer_frame(c)
    if ints is None or not (is_rational(d.x) and is_rational(d.y)):
        return None
    vs, x0 = ints
    n, m = c.n, c.m
    ddx, ddy = cast(mpq, d.x), cast(mpq, d.y)     # rational (checked above)
    dd = lcm(int(ddx.denominator), int(ddy.denominator))
    cls, fy, ry, phi = axis_classes(vs, n, int(ddx * dd), int(ddy * dd))
    ident = Element(tuple(range(n + m)), False, None)
    if phi is None:
        group = PermGroup(n, m, (ident,), "y-reflection")
    else:
        group = PermGroup(n, m, (ident, Element(phi, True, None)), "y-reflection")
    return OneAxisFacts(x0=x0, cls=cls, fy=fy, ry=ry, n=n, m=m, k=c.k), group


def axis_classes(vs: list[tuple[int, int]], n: int, dx: int, dy: int
                 ) -> tuple[str, tuple[int, ...], tuple[int, ...], tuple[int, ...] | None]:
    """``(class, F_y, R_y, phi)`` of the points ``vs`` (integer vectors from ``F_c``, robots
    first, then the ``len(vs) - n`` fixed points) turned so that ``(dx, dy)`` points up and
    scaled by its length: the classes I1-I5 of Section 3.2, the indices on the y-axis, and the
    reflection in the y-axis as a permutation (None unless F and R are both symmetric: I3-I5).
    Integer arithmetic and hashing only (the core of :func:`axis_facts`).

    Examples
    --------
    >>> axis_classes([(-2, 0), (2, 0), (0, -2), (0, 2)], 2, 0, 1)   # robots (-1,1), (1,1)
    ('I5', (0, 1), (), (1, 0, 2, 3))
    """
    turned = [(dy * vx - dx * vy, dx * vx + dy * vy) for vx, vy in vs]
    rob = {q: i for i, q in enumerate(turned[:n])}
    fix = {q: j for j, q in enumerate(turned[n:])}
    fy = tuple(j for j, q in enumerate(turned[n:]) if q[0] == 0)
    ry = tuple(i for i, q in enumerate(turned[:n]) if q[0] == 0)
    f_img = [fix.get((-a, b)) for a, b in turned[n:]]
    if None in f_img:
        return "I1", fy, ry, None
    r_img = [rob.get((-a, b)) for a, b in turned[:n]]
    if None in r_img:
        return "I2", fy, ry, None
    cls = "I3" if ry else ("I5" if fy else "I4")
    images = [cast(int, i) for i in r_img] + [n + cast(int, j) for j in f_img]
    return cls, fy, ry, tuple(images)


def integer_frame(c: Configuration) -> tuple[list[tuple[int, int]], Any] | None:
    """``(vectors, F_c.x)``: the points of ``c`` (robots, then fixed) relative to ``F_c``, as
    integers (scaled by ``m`` and the common denominator); None for irrational coordinates."""
    from ..numbers import is_rational

    pts = c.robots + c.fixed
    if not all(is_rational(p.x) and is_rational(p.y) for p in pts):
        return None
    m = c.m
    qs = [(cast(mpq, p.x), cast(mpq, p.y)) for p in pts]   # rational (checked above)
    den = lcm(*(int(v.denominator) for xy in qs for v in xy))
    xs = [int(x * den) for x, _ in qs]
    ys = [int(y * den) for _, y in qs]
    sx, sy = sum(xs[c.n:]), sum(ys[c.n:])
    return [(m * px - sx, m * py - sy) for px, py in zip(xs, ys)], c.centroid().x


def lattice_axis_directions(x: Placement, sp: Spec, k: int
                            ) -> tuple[Configuration, list[tuple[str, Point]]]:
    """The enumerated configuration and, per y-axis placement of
    :func:`lattice_axis_placements`, its name and the direction of ``c`` that points up in it
    (for ``generic``: ``(0, 1)``, or ``(sin, cos)`` of the Pythagorean turn)."""
    from .convert import to_configuration
    from .orderly import automorphisms

    c = to_configuration(x, sp, k)
    return c, directions_from_automorphisms(sp.lattice, automorphisms(((), x[1]), sp),
                                            automorphisms(x, sp))


def directions_from_automorphisms(lat: Lattice, f_auts: Any, all_auts: Any
                                  ) -> list[tuple[str, Point]]:
    """The directions of :func:`lattice_axis_directions` from ``Aut(F)`` and ``Aut(C)`` as
    lattice maps (:func:`kverify.enumerate.orderly.automorphisms`; None = infinite). Reads
    ``F``'s reflections in their order and the linear parts of ``Aut(C)`` as a set."""
    up = Point(Q(0), Q(1))
    if f_auts is None:
        if all_auts is None:
            return [("generic", up)]
        refl = [g for g, _, _ in all_auts if g.reflect]
    else:
        refl = [g for g, _, _ in f_auts if g.reflect]
    c_auts = all_auts or []
    dirs = _distinct_lines([_axis_vector(lat, g) for g in refl])
    reps: list[tuple[int, int]] = []
    for dd in dirs:
        for e in (dd, (-dd[0], -dd[1])):
            if not any(_same_dir_int(g.apply(lat, r), e) for r in reps for g, _, _ in c_auts):
                reps.append(e)
    points = [lat.to_point(dd) for dd in dirs]
    out = [(f"axis({to_str(p.x)},{to_str(p.y)})", p) for p in (lat.to_point(e) for e in reps)]
    gen = up
    if any(_vertical(dd) for dd in points):
        for cos, sin in PYTHAGOREAN:
            if not any(sign(dd.x * cos - dd.y * sin) == 0 for dd in points):
                gen = Point(sin, cos)
                break
        else:  # pragma: no cover - finitely many axes
            raise AssertionError("no generic Pythagorean rotation")
    return out + [("generic", gen)]


def lattice_axis_placements(x: Placement, sp: Spec, k: int, similar: bool = False
                            ) -> list[tuple[str, Configuration]]:
    """:func:`axis_placements` computed from lattice automorphisms (integer arithmetic).

    With ``similar`` an axis direction ``d`` is turned up by :func:`_similar_up` (the rotation
    times ``|d|``: coordinates stay in the lattice's field) instead of the rotation, and the name
    says so (``axis(a,b)x|d|^2=N`` when ``|d| != 1``).

    The axes of ``F`` (of ``C`` when ``m = 1``) and the action of ``Aut(C)`` on directed axes are
    found with :func:`kverify.enumerate.orderly.automorphisms` on lattice vectors; only the final
    rotation uses exact real numbers. Tests check it against :func:`axis_placements`.
    """
    from .convert import to_configuration
    from .orderly import automorphisms

    lat = sp.lattice
    c = to_configuration(x, sp, k)
    f_auts = automorphisms(((), x[1]), sp)
    all_auts = automorphisms(x, sp)
    if f_auts is None:
        if all_auts is None:
            return [("generic", c)]
        refl = [g for g, _, _ in all_auts if g.reflect]
    else:
        refl = [g for g, _, _ in f_auts if g.reflect]
    c_auts = all_auts or []
    dirs = _distinct_lines([_axis_vector(lat, g) for g in refl])
    reps: list[tuple[int, int]] = []
    for d in dirs:
        for e in (d, (-d[0], -d[1])):
            if not any(_same_dir_int(g.apply(lat, r), e) for r in reps for g, _, _ in c_auts):
                reps.append(e)
    points = [lat.to_point(d) for d in dirs]
    if similar:
        out = [(f"axis({to_str(p.x)},{to_str(p.y)})" + _scale_tag(p), _similar_up(c, p))
               for p in (lat.to_point(e) for e in reps)]
    else:
        out = [(f"axis({to_str(p.x)},{to_str(p.y)})", _rotate_up(c, p))
               for p in (lat.to_point(e) for e in reps)]
    return out + [("generic", _generic(c, points))]


def _scale_tag(d: Point) -> str:
    n2 = norm2(d)
    return "" if sign(n2 - 1) == 0 else f"-scaled|d|^2={to_str(n2)}"


def _distinct_lines(vs: list[tuple[int, int]]) -> list[tuple[int, int]]:
    out: list[tuple[int, int]] = []
    for v in vs:
        if not any(v[0] * w[1] - v[1] * w[0] == 0 for w in out):
            out.append(v)
    return out


def _same_dir_int(u: tuple[int, int] | None, v: tuple[int, int]) -> bool:
    if u is None:
        return False
    # parallel in lattice coordinates iff parallel in the plane (a linear change of basis)
    if u[0] * v[1] - u[1] * v[0] != 0:
        return False
    return u[0] * v[0] + u[1] * v[1] > 0 if (u[0] or v[0]) else u[1] * v[1] > 0
