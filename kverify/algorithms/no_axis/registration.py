"""Registers AlgorithmNoAxis as ``--algorithm no-axis`` (model ``no-axis``, Section 4.4)."""

from __future__ import annotations

from ..registry import AlgorithmSpec, register_algorithm
from .algorithm_no_axis import build

READINGS = ("no-axis.unit", "no-axis.alpha", "no-axis.D_j2", "no-axis.D-empty",
            "no-axis.A1-axis", "no-axis.P7-frame", "no-axis.x-at-r", "no-axis.reached-circle",
            "no-axis.area-Fc", "no-axis.g-key", "no-axis.A1-members")
"""The readings AlgorithmNoAxis consults (docs/interpretations.md, Chapter 4). ``area-Fc``
(Definition 4.4.7) and ``g-key`` (Definition 4.4.14) were missing until the eleventh session,
so the evidence of the Chapter 4 claims did not record them (every run used their defaults)."""

SPEC = register_algorithm(AlgorithmSpec("no-axis", build, models=("no-axis",), goal="final",
                                        section="4.4", readings=READINGS,
                                        theorem="thm-4.5.4"))
