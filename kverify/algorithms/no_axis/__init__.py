"""AlgorithmNoAxis of Chapter 4 (completely disoriented robots), one module per procedure.

* :mod:`.common` -- the scene a robot reconstructs, exact angle tests, wedges, action A1;
* :mod:`.symmetry_breaking` -- SymmetryBreaking (Section 4.4.1);
* :mod:`.move_to_line` -- MovetoLine (Section 4.4.2);
* :mod:`.algorithm_no_axis` -- AlgorithmNoAxis (Section 4.4.3, Algorithm 4.1).

The function :func:`~kverify.algorithms.no_axis.algorithm_no_axis.algorithm_no_axis` lives in
the module of the same name (not re-exported here, so that the module stays importable as
``kverify.algorithms.no_axis.algorithm_no_axis``).
"""

from .algorithm_no_axis import build, phase

__all__ = ["build", "phase"]
