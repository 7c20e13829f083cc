"""Printing exact numbers as strings that :func:`kverify.numbers.parse_number` reads back.

Rationals print as ``a`` or ``a/b``; numbers of degree 2 print in the canonical form
``c + p*sqrt(d)/q`` with ``d`` square-free (so equal numbers print equally); numbers of higher
degree print as their expression (exact, parseable, but not canonical).

Examples
--------
>>> from kverify.numbers import Q, sqrt
>>> to_str(Q(6, 4))
'3/2'
>>> to_str(sqrt(Q(3)) / 2)
'sqrt(3)/2'
>>> to_str(sqrt(Q(12)) - 1)
'-1 + 2*sqrt(3)'
>>> to_str(sqrt(Q(3) + 2 * sqrt(Q(2))))
'1 + sqrt(2)'
"""

from __future__ import annotations

from gmpy2 import mpq

from .algebraic import Alg, Real, quadratic_of, to_rational

__all__ = ["to_str", "rational_str", "quadratic_parts"]

_MPQ = type(mpq(0))


def rational_str(x: mpq) -> str:
    """``'a'`` or ``'a/b'``."""
    return str(x.numerator) if x.denominator == 1 else f"{x.numerator}/{x.denominator}"


def to_str(x: Real) -> str:
    """A string that parses back to exactly ``x`` (canonical up to degree 2)."""
    if isinstance(x, _MPQ):
        return rational_str(x)
    if isinstance(x, int):
        return str(x)
    r = to_rational(x)
    if r is not None:
        return rational_str(r)
    parts = quadratic_parts(x)
    if parts is not None:
        return _quadratic_str(*parts)
    return _expr_str(x)


def quadratic_parts(x: Real) -> tuple[mpq, mpq, int] | None:
    """``(c, e, d)`` with ``x = c + e*sqrt(d)``, ``d`` square-free > 1, if ``x`` has degree 2."""
    if isinstance(x, _MPQ) or to_rational(x) is not None:
        return None
    return quadratic_of(x)


def _quadratic_str(centre: mpq, coeff: mpq, d: int) -> str:
    p, q = abs(coeff.numerator), coeff.denominator
    term = "sqrt(%d)" % d if p == 1 else "%d*sqrt(%d)" % (p, d)
    if q != 1:
        term += "/%d" % q
    if centre == 0:
        return term if coeff > 0 else "-" + term
    return f"{rational_str(centre)} {'+' if coeff > 0 else '-'} {term}"


_ATOMIC = ("sqrt",)


def _is_atomic(x: Alg) -> bool:
    while x.op == "qq":             # a canonical-value node prints as its expression
        if not isinstance(x.a, Alg):
            return True
        x = x.a
    return x.op in _ATOMIC or (x.op == "q2" and x.a == 0 and x.b == 1)


def _expr_str(x: Real) -> str:
    while isinstance(x, Alg) and x.op == "qq":
        x = x.a
    if not isinstance(x, Alg):
        return rational_str(x)
    op = x.op
    if op == "q2":
        return _quadratic_str(x.a, x.b, x.d)
    if op == "sqrt":
        return f"sqrt({_expr_str(x.a)})"
    if op == "neg":
        return f"-{_wrap(x.a)}"
    symbol = {"add": " + ", "sub": " - ", "mul": "*", "div": "/"}[op]
    left = _expr_str(x.a) if op in ("add", "sub") else _wrap(x.a)
    return f"{left}{symbol}{_wrap(x.b)}"


def _wrap(x: Real) -> str:
    if isinstance(x, Alg):
        return _expr_str(x) if _is_atomic(x) else f"({_expr_str(x)})"
    if x.denominator == 1 and x >= 0:
        return rational_str(x)
    return f"({rational_str(x)})"
