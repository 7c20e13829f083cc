"""Keeping exact positions small: compaction of degree-2 numbers, and size/degree measures.

Every destination on a circle takes a square root of an expression in earlier positions, and a
snapshot in a local frame rebuilds every coordinate, so expression DAGs grow along a run even
when the value stays in a quadratic field. :func:`compact` rewrites a number of degree <= 2 as
``c + e*sqrt(d)`` (canonical, a handful of nodes), which keeps both the DAG and the printed trace
small; higher degrees are left as they are. (Arithmetic inside one quadratic field is already
kept in normal form by :mod:`kverify.numbers`; compaction catches values that only turn out to be
quadratic, such as ``sqrt(3 + 2 sqrt(2)) = 1 + sqrt(2)`` or a mapped-back destination.) :func:`dag_size` and :func:`degree` measure.

Examples
--------
>>> from kverify.numbers import Q, sqrt
>>> x = sqrt(3 + 2 * sqrt(Q(2))) * (sqrt(Q(3)) + 1) - sqrt(Q(3)) * sqrt(3 + 2 * sqrt(Q(2)))
>>> dag_size(x) > dag_size(compact(x)), compact(x) == 1 + sqrt(Q(2))
(True, True)
"""

from __future__ import annotations

from ..geometry import Point
from ..numbers import Alg, Q, Real, is_rational, minimal_polynomial, quadratic_parts, sqrt

__all__ = ["compact", "compact_point", "dag_size", "degree", "COMPACT_MIN_SIZE"]

COMPACT_MIN_SIZE = 6
"""DAGs smaller than this are left alone (already small)."""


def dag_size(x: Real) -> int:
    """Number of nodes of the expression tree of ``x`` (1 for a rational)."""
    return x._size if isinstance(x, Alg) else 1


def degree(x: Real) -> int:
    """Algebraic degree of ``x`` (exact, via the minimal polynomial; costly for high degrees)."""
    if is_rational(x):
        return 1
    return len(minimal_polynomial(x)) - 1


def compact(x: Real) -> Real:
    """``x`` itself, or an equal canonical ``c + e*sqrt(d)`` when ``x`` has degree <= 2."""
    if not isinstance(x, Alg) or x._size < COMPACT_MIN_SIZE:
        return x
    from ..numbers import to_rational

    r = to_rational(x)
    if r is not None:
        return r
    parts = quadratic_parts(x)
    if parts is None:
        return x
    c, e, d = parts
    return c + e * sqrt(Q(d))


def compact_point(p: Point) -> Point:
    """Both coordinates compacted."""
    return Point(compact(p.x), compact(p.y))
