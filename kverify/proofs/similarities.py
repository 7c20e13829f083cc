"""The four similarities the definition cross-checks move every configuration by (rotations by
rational angles, a reflection, a scaling, translations), and the maps they need.

Split from :mod:`kverify.proofs.crosscheck_defs` so that every cross-check module can import them
without an import circle."""

from __future__ import annotations

from typing import Any

from ..geometry import Point, cross, dot
from ..numbers import Q, sign

__all__ = ["SIMILARITIES", "linear", "transformed", "same_direction"]

_M = tuple[Any, Any, Any, Any]
SIMILARITIES: tuple[tuple[str, _M, Any, Point], ...] = (
    ("rotation (3/5, 4/5)", (Q(3, 5), Q(-4, 5), Q(4, 5), Q(3, 5)), Q(1), Point(Q(0), Q(0))),
    ("rotation (5/13, -12/13) + translation",
     (Q(5, 13), Q(12, 13), Q(-12, 13), Q(5, 13)), Q(1), Point(Q(1, 2), Q(-2))),
    ("reflection x -> -x", (Q(-1), Q(0), Q(0), Q(1)), Q(1), Point(Q(0), Q(0))),
    ("scaling 7/3 + translation", (Q(1), Q(0), Q(0), Q(1)), Q(7, 3), Point(Q(-3), Q(5, 7))),
)
"""(name, orthogonal matrix (a, b, c, d) acting as (x, y) -> (a x + b y, c x + d y), scale,
translation)."""


def linear(m: _M, p: Point) -> Point:
    """``p`` under the matrix ``m = (a, b, c, d)``: ``(a x + b y, c x + d y)``."""
    return Point(m[0] * p.x + m[1] * p.y, m[2] * p.x + m[3] * p.y)


def transformed(c: Any, g: tuple[str, _M, Any, Point]) -> Any:
    """The configuration ``c`` moved by the similarity ``g`` of :data:`SIMILARITIES`."""
    from ..configuration import Configuration

    _, m, s, t = g
    return Configuration(tuple(linear(m, r) * s + t for r in c.robots),
                         tuple(linear(m, f) * s + t for f in c.fixed), c.k)


def same_direction(a: Point, b: Point) -> bool:
    """``a`` and ``b`` point the same way (parallel, positive dot product)."""
    return sign(cross(a, b)) == 0 and sign(dot(a, b)) > 0
