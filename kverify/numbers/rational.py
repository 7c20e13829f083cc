"""The rational fast path: ``gmpy2.mpq``, with no SymPy anywhere near it.

Rationals are plain ``gmpy2.mpq`` objects (hashable, exact, 5-6x faster than ``fractions.Fraction``
on small operands, see ``benchmarks/bench_numbers.py``). Python ``int`` and ``fractions.Fraction``
are accepted wherever a rational is expected and converted with :func:`Q`.

Examples
--------
>>> Q(1, 3) + Q("1/6")
mpq(1,2)
>>> sign_q(Q(-2, 7))
-1
"""

from __future__ import annotations

from fractions import Fraction

import gmpy2
from gmpy2 import mpq

__all__ = ["mpq", "Q", "is_rational", "sign_q", "isqrt_exact", "rational_sqrt"]

_RATIONAL_TYPES = (type(mpq(0)), int, Fraction)


def Q(num: object, den: object = 1) -> mpq:
    """Make an exact rational from ints, strings ``'a/b'``, ``Fraction`` or ``mpq``.

    Examples
    --------
    >>> Q(6, 4)
    mpq(3,2)
    """
    if den == 1:
        if isinstance(num, Fraction):
            return mpq(num.numerator, num.denominator)
        return mpq(num)
    return mpq(num, den)


def is_rational(x: object) -> bool:
    """True if ``x`` is a Python int, a Fraction or an mpq (bool excluded)."""
    return isinstance(x, _RATIONAL_TYPES) and not isinstance(x, bool)


def sign_q(x: mpq | int) -> int:
    """Sign of a rational: -1, 0 or 1."""
    return (x > 0) - (x < 0)


def isqrt_exact(n: int) -> int | None:
    """The integer square root of ``n`` if ``n`` is a perfect square, else None."""
    if n < 0:
        return None
    r = int(gmpy2.isqrt(n))
    return r if r * r == n else None


def rational_sqrt(x: mpq) -> mpq | None:
    """``sqrt(x)`` as a rational when it is one (``x`` >= 0), else None.

    Examples
    --------
    >>> rational_sqrt(Q(9, 4))
    mpq(3,2)
    >>> rational_sqrt(Q(2)) is None
    True
    """
    if x < 0:
        return None
    p = isqrt_exact(int(x.numerator))
    q = isqrt_exact(int(x.denominator))
    if p is None or q is None:
        return None
    return mpq(p, q)
