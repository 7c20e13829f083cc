"""The one-axis frame of Section 3.2: the agreed y-axis through ``F_c``, ranks, classes I1-I5.

In Chapter 3 the robots agree on the direction and orientation of the y-axis, and the y-axis is
taken to pass through ``F_c``, the centre of gravity of the fixed points (Section 3.2, seed text
line ~390). Everything here is computed relative to that vertical line, so the functions work in
any input frame that shares the y-direction and its orientation: translations, positive scalings
and the flip ``x -> -x`` change no answer (except the sign of :func:`half_plane` and of an agreed
``beta``, which are relative to the ``+x`` direction of the input coordinates).

* :func:`y_axis_x` -- the x-coordinate of the y-axis (``F_c.x``).
* :func:`on_y_axis`, :func:`mirror` (``phi``), :func:`half_plane` (+1 / -1 / 0).
* :func:`rank` -- the configuration rank ``gamma = (beta, y)``; :func:`rank_key` orders by ``y``
  first and then ``beta``, as Section 3.2 says; :func:`compare_rank`.
* :func:`is_symmetric_about_y`, :func:`balanced`, :func:`F_y`, :func:`R_y`.
* :func:`one_axis_class` -- ``'I1'`` .. ``'I5'`` with the exact Section 3.2 definitions.

Layer 2 (symmetry): imports numbers, geometry and configurations only.

Examples
--------
>>> from kverify.geometry import pt
>>> from kverify.configuration import Configuration
>>> F = (pt(-2, 0), pt(2, 0), pt(0, 3))          # F_c = (0, 1)
>>> y_axis_x(F), mirror(pt(1, 5), F), half_plane(pt(-1, 0), F)
(mpq(0,1), Point(-1, 5), -1)
>>> c = Configuration(robots=(pt(-1, 1), pt(1, 1), pt(-5, 2), pt(5, 2), pt(-3, 7), pt(3, 7)),
...                   fixed=F, k=2)
>>> one_axis_class(c)                             # symmetric, f = (0, 3) on the axis, no robot
'I5'
"""

from __future__ import annotations

from typing import Sequence

from ..configuration import Configuration
from ..geometry import Point
from ..numbers import Q, Real, sign
from ..vocabulary import Term

__all__ = ["y_axis_x", "on_y_axis", "mirror", "half_plane", "rank", "rank_key", "compare_rank",
           "is_symmetric_about_y", "balanced", "F_y", "R_y", "one_axis_class", "OneAxisClass",
           "ONE_AXIS_CLASSES"]


class OneAxisClass(Term):
    """The disjoint classes of Section 3.2 (seed text lines ~411-419); see :func:`one_axis_class`."""

    I1 = "I1"
    I2 = "I2"
    I3 = "I3"
    I4 = "I4"
    I5 = "I5"


ONE_AXIS_CLASSES: tuple[OneAxisClass, ...] = tuple(OneAxisClass)
"""The classes of Section 3.2 in order: ``('I1', 'I2', 'I3', 'I4', 'I5')``."""


def y_axis_x(F: Sequence[Point]) -> Real:
    """The x-coordinate of the y-axis: the vertical line through ``F_c`` (Section 3.2).

    Parameters
    ----------
    F : sequence of Point
        The fixed points (nonempty).

    Returns
    -------
    Real
        ``F_c.x``, the mean of the x-coordinates of ``F``.

    Examples
    --------
    >>> from kverify.geometry import pt
    >>> y_axis_x([pt(0, 0), pt(3, 5)])
    mpq(3,2)
    """
    if not F:
        raise ValueError("the y-axis needs at least one fixed point")
    s: Real = Q(0)
    for f in F:
        s = s + f.x
    return s / Q(len(F))


def _axis(F: Sequence[Point] | Real) -> Real:
    """Accept either the fixed points or an already computed axis abscissa."""
    if isinstance(F, (list, tuple)):
        return y_axis_x(F)
    return F


def half_plane(p: Point, F: Sequence[Point] | Real) -> int:
    """Which open half-plane of the y-axis holds ``p``: +1 (``+x`` side), -1, or 0 (on the axis).

    Examples
    --------
    >>> from kverify.geometry import pt
    >>> F = [pt(-1, 0), pt(1, 0)]
    >>> half_plane(pt(2, 9), F), half_plane(pt(0, 9), F), half_plane(pt(-2, 9), F)
    (1, 0, -1)
    """
    return sign(p.x - _axis(F))


def on_y_axis(p: Point, F: Sequence[Point] | Real) -> bool:
    """True when ``p`` lies on the y-axis (the vertical line through ``F_c``)."""
    return half_plane(p, F) == 0


def mirror(p: Point, F: Sequence[Point] | Real) -> Point:
    """``phi(p)``: the mirror image of ``p`` in the y-axis (Section 3.2).

    Examples
    --------
    >>> from kverify.geometry import pt
    >>> mirror(pt(3, 1), [pt(0, 0), pt(2, 0)])
    Point(-1, 1)
    """
    x0 = _axis(F)
    return Point(x0 + x0 - p.x, p.y)


def rank(p: Point, F: Sequence[Point] | Real, x_agreed: bool) -> tuple[Real, Real]:
    """The configuration rank ``gamma(p) = (beta(p), y(p))`` of Section 3.2.

    ``beta`` is the x-coordinate relative to the y-axis when the robots agree on the positive
    x-direction (``x_agreed``), otherwise the distance to the y-axis. ``y`` is taken relative to
    ``F_c`` (the thesis puts the origin at ``F_c``). Only the order of ranks matters; compare with
    :func:`rank_key` or :func:`compare_rank` (``y`` first, then ``beta``).

    Notes
    -----
    When ``F`` is given as the axis abscissa (a number) instead of the fixed points, ``y`` is
    the raw coordinate (``F_c.y`` is unknown); orders are the same either way.

    Examples
    --------
    >>> from kverify.geometry import pt
    >>> F = [pt(0, 0), pt(2, 2)]                   # F_c = (1, 1)
    >>> rank(pt(0, 3), F, True), rank(pt(0, 3), F, False)
    ((mpq(-1,1), mpq(2,1)), (mpq(1,1), mpq(2,1)))
    """
    fc_y = _mean_y(F) if isinstance(F, (list, tuple)) else Q(0)
    beta = p.x - _axis(F)
    if not x_agreed and sign(beta) < 0:
        beta = -beta
    return (beta, p.y - fc_y)


def _mean_y(F: Sequence[Point]) -> Real:
    s: Real = Q(0)
    for f in F:
        s = s + f.y
    return s / Q(len(F))


def rank_key(p: Point, F: Sequence[Point] | Real, x_agreed: bool) -> tuple[Real, Real]:
    """A sort key for configuration rank: ``(y, beta)`` (higher rank sorts later).

    Section 3.2: ``s_i`` has higher rank than ``s_j`` if ``y(s_i) > y(s_j)``, or
    ``y(s_i) = y(s_j)`` and ``beta(s_i) > beta(s_j)``.
    """
    beta, y = rank(p, F, x_agreed)
    return (y, beta)


def compare_rank(p: Point, q: Point, F: Sequence[Point] | Real, x_agreed: bool) -> int:
    """Sign of ``rank(p) - rank(q)`` in the order of Section 3.2 (0: same rank).

    Examples
    --------
    >>> from kverify.geometry import pt
    >>> F = [pt(-1, 0), pt(1, 0)]
    >>> compare_rank(pt(-2, 1), pt(2, 1), F, False), compare_rank(pt(-2, 1), pt(2, 1), F, True)
    (0, -1)
    """
    (bp, yp), (bq, yq) = rank(p, F, x_agreed), rank(q, F, x_agreed)
    s = sign(yp - yq)
    return s if s != 0 else sign(bp - bq)


def is_symmetric_about_y(points: Sequence[Point], F: Sequence[Point] | Real) -> bool:
    """True when every point of ``points`` has its mirror image ``phi(p)`` in ``points``.

    Exact: the mirrored list and the original list are sorted by ``(y, x)`` and compared
    element by element (no hashing of algebraic numbers).

    Examples
    --------
    >>> from kverify.geometry import pt
    >>> F = [pt(-1, 0), pt(1, 0)]
    >>> is_symmetric_about_y([pt(-3, 1), pt(3, 1), pt(0, 2)], F)
    True
    >>> is_symmetric_about_y([pt(-3, 1), pt(2, 1)], F)
    False
    """
    x0 = _axis(F)
    pts = list(points)
    if all(p.is_rational() for p in pts) and _is_rational(x0):
        own = {(p.x, p.y) for p in pts}
        return all((x0 + x0 - p.x, p.y) in own for p in pts)
    a = sorted(pts, key=lambda p: (p.y, p.x))
    b = sorted((mirror(p, x0) for p in pts), key=lambda p: (p.y, p.x))
    return all(p == q for p, q in zip(a, b))


def _is_rational(x: Real) -> bool:
    from ..numbers import is_rational

    return is_rational(x)


def balanced(R: Sequence[Point], F: Sequence[Point] | Real) -> bool:
    """True when both open half-planes of the y-axis hold the same number of robots (Sec. 3.2).

    Examples
    --------
    >>> from kverify.geometry import pt
    >>> F = [pt(-1, 0), pt(1, 0)]
    >>> balanced([pt(-2, 0), pt(0, 5), pt(3, 3)], F), balanced([pt(-2, 0), pt(0, 5)], F)
    (True, False)
    """
    x0 = _axis(F)
    total = sum(sign(p.x - x0) for p in R)
    return total == 0


def F_y(F: Sequence[Point]) -> tuple[Point, ...]:
    """The fixed points on the y-axis (Section 3.2), in input order."""
    x0 = y_axis_x(F)
    return tuple(f for f in F if sign(f.x - x0) == 0)


def R_y(R: Sequence[Point], F: Sequence[Point] | Real) -> tuple[Point, ...]:
    """The robot positions on the y-axis (Section 3.2), in input order."""
    x0 = _axis(F)
    return tuple(r for r in R if sign(r.x - x0) == 0)


def one_axis_class(config: Configuration) -> OneAxisClass:
    """The class ``'I1'`` .. ``'I5'`` of Section 3.2 (seed text lines ~411-419).

    * I1: the y-axis is not a line of symmetry for ``F``;
    * I2: it is one for ``F`` but not for ``R``;
    * I3: it is one for ``F`` and ``R`` and ``R_y`` is nonempty;
    * I4: it is one for ``F`` and ``R``, ``F_y`` and ``R_y`` are empty;
    * I5: it is one for ``F`` and ``R``, ``F_y`` nonempty and ``R_y`` empty.

    "Line of symmetry for ``F u R(t)``" is read as in the *look*-phase rule of Section 3.2
    (line ~405): both ``F`` and ``R(t)`` are symmetric, each onto itself. Lights are ignored
    (Chapter 3 robots have none).

    Examples
    --------
    >>> from kverify.geometry import pt
    >>> F = (pt(-2, 0), pt(2, 0))
    >>> one_axis_class(Configuration(robots=(pt(0, 1), pt(1, 1)), fixed=F, k=1))
    'I2'
    >>> one_axis_class(Configuration(robots=(pt(-1, 1), pt(1, 1)), fixed=F, k=1))
    'I4'
    """
    F = config.fixed
    x0 = y_axis_x(F)
    if not is_symmetric_about_y(F, x0):
        return OneAxisClass.I1
    if not is_symmetric_about_y(config.robots, x0):
        return OneAxisClass.I2
    if R_y(config.robots, x0):
        return OneAxisClass.I3
    return OneAxisClass.I5 if any(sign(f.x - x0) == 0 for f in F) else OneAxisClass.I4
