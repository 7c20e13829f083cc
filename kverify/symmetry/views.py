"""Configuration views (Section 4.2.1, after Cicerone et al. [12]) and Lemmas 4.2.1, 4.2.2.

For ``s_i`` in ``S = R(t) u F``, the clockwise view ``V+(s_i)`` lists every point of ``S`` in the
order a ray from ``F_c`` through ``s_i`` meets them when turned clockwise by ``2 pi``: entries
``(alpha_j, d_j, x(s_j))`` with ``x = r < f``, closest first on a ray, a robot before the fixed
point it stands on (seed lines 1099-1111). Here every entry is exact:

* ``alpha`` is an exact order-preserving *angle key* ``(q, t)``: the quadrant ``q`` of the
  swept angle and a number increasing with the angle inside it (``y/x`` or ``-x/y`` in the
  frame of ``s_i``'s ray), no trigonometry;
* ``d`` is the squared distance ``d(F_c, s_j)^2`` (order-preserving, no square root);
* ``x`` is 0 for a robot and 1 for a fixed point (``r < f``).

Interpretations (``docs/interpretations.md``): the view of ``s_i`` starts with ``s_i`` itself,
then the other points of its ray (closest first), then the later rays; points at ``F_c`` have no
ray and no view of their own, and they come first in every view with ``alpha = d = 0``.

Examples
--------
>>> from kverify.configuration import Configuration
>>> from kverify.geometry import pt
>>> c = Configuration(robots=(pt(1, 1), pt(-1, 1)), fixed=(pt(2, 0), pt(-2, 0)), k=1)
>>> view_plus(c, 0) == view_minus(c, 1)      # the y-axis is a line of symmetry
True
>>> lemma_421_line_of_symmetry(c), lemma_422_rotational(c)
(True, False)
"""

from __future__ import annotations

from typing import Sequence

from ..numbers import Real

from ..configuration import Configuration
from ..geometry import Point, cross, dot, norm2
from ..numbers import Q, Real, sign

__all__ = ["View", "angle_key", "view_plus", "view_minus", "view", "configuration_view",
           "min_view", "fixed_view", "view_plus_ray_start", "lemma_421_line_of_symmetry", "lemma_422_rotational",
           "points_of", "at_centre"]

ViewEntry = tuple[int, Real, Real, int]
"""One entry ``(q, t, d2, x)`` of a view: the angle key, the squared distance, robot (0) or
fixed point (1)."""
View = tuple[ViewEntry, ...]
"""A view: a tuple of entries ``(q, t, d2, x)`` (exact, compared lexicographically)."""

_ZERO = Q(0)


def angle_key(x: Real, y: Real) -> tuple[int, Real]:
    """Exact key of the angle of the nonzero vector ``(x, y)`` in ``[0, 2 pi)``, order-preserving.

    Examples
    --------
    >>> angle_key(Q(1), Q(0)) < angle_key(Q(1), Q(1)) < angle_key(Q(0), Q(1)) < angle_key(Q(0), Q(-1))
    True
    """
    sx, sy = sign(x), sign(y)
    if sx > 0 and sy >= 0:
        return 0, y / x
    if sx <= 0 and sy > 0:
        return 1, -x / y
    if sx < 0 and sy <= 0:
        return 2, y / x
    if sx == 0 and sy == 0:
        raise ValueError("the zero vector has no angle")
    return 3, -x / y


def points_of(c: Configuration) -> tuple[list[Point], list[int]]:
    """``S = R u F`` as a list (robots first) and the values of ``x``: 0 = r, 1 = f."""
    return list(c.robots + c.fixed), [0] * c.n + [1] * c.m


def at_centre(c: Configuration, i: int) -> bool:
    """True when point ``i`` of ``R u F`` lies at ``F_c`` (it has no ray)."""
    pts, _ = points_of(c)
    return sign(norm2(pts[i] - c.centroid())) == 0


def _swept(u: Point, w: Point, clockwise: bool) -> tuple[int, Real]:
    """Angle key of the angle swept from direction ``u`` to ``w`` (clockwise or not)."""
    cr = cross(u, w)
    return angle_key(dot(u, w), -cr if clockwise else cr)


def _view(c: Configuration, i: int, clockwise: bool, start: str = "self") -> View:
    pts, xs = points_of(c)
    fc = c.centroid()
    u = pts[i] - fc
    if sign(norm2(u)) == 0:
        raise ValueError(f"point {i} lies at F_c and has no ray (no view)")
    centre, first, rest = [], [], []
    for j, (p, x) in enumerate(zip(pts, xs)):
        w = p - fc
        d2 = norm2(w)
        if sign(d2) == 0:
            centre.append((0, _ZERO, _ZERO, x))
        elif j == i and start == "self":
            first.append((0, _ZERO, d2, x))
        else:
            q, t = _swept(u, w, clockwise)
            rest.append((q, t, d2, x))
    centre.sort()
    rest.sort()
    return tuple(centre + first + rest)


def view_plus(c: Configuration, i: int) -> View:
    """``V+(s_i)``: the clockwise view of point ``i`` of ``R u F`` (Section 4.2.1)."""
    return _view(c, i, clockwise=True)


def view_plus_ray_start(c: Configuration, i: int) -> View:
    """The rejected reading of ``V+(s_i)``: the starting ray listed closest first (no ``s_i`` first).

    Kept to pin the interpretation: with it two points of one ray share a view, so Lemma 4.2.2
    would report a rotation that does not exist (``tests/test_views.py``).
    """
    return _view(c, i, clockwise=True, start="ray")


def view_minus(c: Configuration, i: int) -> View:
    """``V-(s_i)``: the counter-clockwise view of point ``i`` (Section 4.2.1)."""
    return _view(c, i, clockwise=False)


def view(c: Configuration, i: int) -> View:
    """``V(p) = min(V+(p), V-(p))`` (Section 4.2.1)."""
    return min(view_plus(c, i), view_minus(c, i))


def _with_ray(c: Configuration) -> list[int]:
    return [i for i in range(c.n + c.m) if not at_centre(c, i)]


def configuration_view(c: Configuration) -> tuple[View, ...]:
    """``V(C(t))``: the views of all points with a ray, as a sorted tuple (a multiset).

    The thesis writes a union of the views ``V(p)``; the sorted tuple keeps multiplicities and
    is the same for every robot whatever its chirality.
    """
    return tuple(sorted(view(c, i) for i in _with_ray(c)))


def min_view(c: Configuration, indices: Sequence[int]) -> View:
    """``V(S) = min over s in S of min(V+(s), V-(s))`` for a set of indices of ``R u F``."""
    views = [view(c, i) for i in indices if not at_centre(c, i)]
    if not views:
        raise ValueError("no point of the set has a view (all lie at F_c)")
    return min(views)


def fixed_view(c: Configuration, j: int) -> View:
    """The view of ``f_j`` computed from the fixed points only (Definition 5.3.2)."""
    f_only = Configuration(robots=(), fixed=c.fixed, k=c.k)
    return view(f_only, j)


def lemma_421_line_of_symmetry(c: Configuration) -> bool:
    """Lemma 4.2.1: a line of symmetry iff ``V+(p) = V-(q)`` for some ``p, q`` (maybe equal)."""
    idx = _with_ray(c)
    plus = {view_plus(c, i) for i in idx}
    return any(view_minus(c, i) in plus for i in idx)


def lemma_422_rotational(c: Configuration) -> bool:
    """Lemma 4.2.2: rotational symmetry iff ``V+(p) = V+(q)`` for distinct ``p, q``."""
    views = [view_plus(c, i) for i in _with_ray(c)]
    return len(set(views)) < len(views)
