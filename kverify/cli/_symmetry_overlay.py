"""Plot overlay for ``kverify plot --symmetry``: lines of symmetry, rotation centre, orbits."""

from __future__ import annotations

import argparse

__all__ = ["symmetry_overlay"]


def symmetry_overlay(config, args: argparse.Namespace, overlay) -> None:
    """Fill ``overlay`` with the axes (named ``L1..Lk`` as in the thesis's figures), the rotation
    centre and the orbits (one colour each)."""
    from ..symmetry import configuration_group, orbit_labels

    g = configuration_group(config)
    overlay.axes = list(overlay.axes) + [(a.point, a.direction, f"L{i + 1}")
                                         for i, a in enumerate(g.axes)]
    if g.rotation_order > 1 and g.centre is not None:
        overlay.centres = list(overlay.centres) + [g.centre]
    overlay.orbits = orbit_labels(config, g)
    overlay.notes.append(f"Aut: order {g.order}, rotation order {g.rotation_order} ({g.kind})")
