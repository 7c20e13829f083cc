"""Exact numbers: rationals (``gmpy2.mpq``) and real algebraic numbers (:class:`Alg`).

This layer imports nothing from the rest of kverify but :mod:`kverify.errors`, and never SymPy.

* :func:`Q` makes rationals; :func:`sqrt` makes square roots (rational when possible);
  ``+ - * /`` and comparisons work on both kinds and are exact.
* :func:`sign` is the one place a sign is decided: a rigorous ball (``arb``) when it excludes
  zero, the exact field ``qqbar`` otherwise. Never a float, never a tolerance.
* :func:`parse_number` reads user strings safely; :func:`to_str` prints strings it reads back.
* :mod:`.flint_adapter` is the one module over python-flint's exact fields (``qqbar``, Calcium)
  and the resultants and factoring that give minimal polynomials (:func:`minimal_polynomial`).
* :func:`enclose` gives float pairs ``(f, e)`` with ``|x - f| <= e`` for the predicates' float filter
  (it only filters; the exact sign decides whatever it cannot prove).

Examples
--------
>>> x = parse_number("sqrt(3+2*sqrt(2))") - 1 - sqrt(Q(2))
>>> sign(x)
0
>>> cmp(sqrt(Q(2)), Q(141421, 100000))
1
"""

from __future__ import annotations

from .algebraic import (STATS, Alg, Real, ValueKey, arb_of, as_real, coarse_key, known_rational, is_exact_rational,
                        minimal_polynomial, sign, sqrt, to_rational)
from .filter import FILTER_STATS, enclose
from .format import quadratic_parts, rational_str, to_str
from .parse import parse_number
from .rational import Q, is_rational, mpq, rational_sqrt, sign_q
from . import algebraic as _algebraic

_algebraic.REPR = lambda x: f"Alg({to_str(x)!r})"   # the kernel prints with its formatter

__all__ = ["Alg", "Real", "Q", "mpq", "sign", "sign_q", "cmp", "sqrt", "as_real", "is_rational",
           "is_exact_rational", "to_rational", "rational_sqrt", "arb_of", "to_float",
           "minimal_polynomial", "coarse_key", "ValueKey", "known_rational", "parse_number", "to_str", "rational_str", "quadratic_parts",
           "STATS", "enclose", "FILTER_STATS"]


def cmp(a: object, b: object) -> int:
    """Exact three-way comparison: -1, 0 or 1."""
    return sign(as_real(a) - as_real(b))


def to_float(x: object) -> float:
    """A float approximation, for drawing pictures and progress output only."""
    return float(as_real(x))
