"""AlgorithmNoAxis of Chapter 4 (completely disoriented robots), one module per procedure.

* :mod:`.common` -- the scene a robot reconstructs, exact angle tests, wedges, action A1;
* :mod:`.symmetry_breaking` -- SymmetryBreaking (Section 4.4.1);
* :mod:`.move_to_line` -- MovetoLine (Section 4.4.2);
* :mod:`.algorithm_no_axis` -- AlgorithmNoAxis (Section 4.4.3, Algorithm 4.1).
"""

from .algorithm_no_axis import algorithm_no_axis, build, phase

__all__ = ["algorithm_no_axis", "build", "phase"]
