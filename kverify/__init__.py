"""kverify: exact-geometry verification of k-circle formation by autonomous mobile robots.

Layers import downward only (a test enforces it)::

    numbers -> geometry (+ configuration, fileformat) -> symmetry -> models/classify
      -> algorithms -> engine -> check -> enumerate/search/strategies/proofs/plot -> cli

The rational path never imports SymPy.
"""

__version__ = "0.1.0"
__all__ = ["__version__"]
