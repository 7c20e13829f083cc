"""The automorphism group (placeholder wiring: the brute-force reference until the fast engine)."""

from __future__ import annotations

from typing import Hashable, Sequence

from ..geometry import Point
from .brute import brute_force_group
from .group import SymmetryGroup

__all__ = ["automorphism_group"]


def automorphism_group(points: Sequence[Point], colours: Sequence[Hashable] | None = None
                       ) -> SymmetryGroup:
    """Every isometry mapping each point to a point of the same colour (Section 4.2)."""
    return brute_force_group(points, colours)
