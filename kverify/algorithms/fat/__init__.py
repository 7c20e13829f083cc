"""AlgorithmFatRobot (Chapter 6, Section 6.4): unit-disk robots forming uniform k-circles.

One module per named procedure of the thesis:

* :mod:`.view` -- the snapshot with the quantities of Section 6.2 (classes J1-J3, rank).
* :mod:`.free_path` -- free path (Definition 6.4.1).
* :mod:`.downward_movement` -- DownwardMovement (Section 6.4.1), measures Z7/Z8 (6.5.2.1).
* :mod:`.pivot_selection` -- PivotSelection (Section 6.4.2), pivot positions (Definition 6.2.1).
* :mod:`.circle_formation` -- CircleFormation (Section 6.4.3), perfect circles (Definition
  6.4.2).
* :mod:`.algorithm_fat_robot` -- AlgorithmFatRobot (Algorithm 6.1, Section 6.4.4).
* :mod:`.flowcharts` -- Figures 6.6 and 6.7 (lost) rebuilt as decision tables of CircleFormation
  (checked by :mod:`kverify.check.fat_properties`).
* :mod:`.readings_ch6` -- the readings of the chapter (docs/interpretations.md, 6.x entries).

Importing the package registers ``fat-robot`` (model ``fat-one-axis``, goal ``uniform``).
"""

from __future__ import annotations

from ..registry import AlgorithmSpec, register_algorithm
from .algorithm_fat_robot import make_algorithm
from .readings_ch6 import FAT_READINGS

__all__ = ["make_algorithm", "FAT_SPEC"]

FAT_SPEC = register_algorithm(AlgorithmSpec(
    "fat-robot", make_algorithm, models=("fat-one-axis",), goal="uniform", section="6.4",
    readings=tuple(r.name for r in FAT_READINGS), theorem="thm-6.5.7"))
