"""Registers AlgorithmNoAxis as ``--algorithm no-axis`` (model ``no-axis``, Section 4.4)."""

from __future__ import annotations

from ..registry import AlgorithmSpec, register_algorithm
from .algorithm_no_axis import build

READINGS = ("no-axis.unit", "no-axis.alpha", "no-axis.D_j2", "no-axis.D-empty",
            "no-axis.A1-axis", "no-axis.P7-frame", "no-axis.x-at-r", "no-axis.reached-circle")
"""The readings AlgorithmNoAxis consults (docs/interpretations.md, Chapter 4)."""

SPEC = register_algorithm(AlgorithmSpec("no-axis", build, models=("no-axis",), goal="final",
                                        section="4.4", readings=READINGS,
                                        theorem="thm-4.5.4"))
