"""Exact sort keys: ``min``/``max``/``sorted`` over exact reals, decided by proven signs.

Python's ``min(xs)`` on :class:`~kverify.numbers.algebraic.Alg` values already compares exactly;
:class:`ExactKey` is the ``key=`` wrapper for values computed per item (``min(pool,
key=lambda r: ExactKey(norm2(r - t)))``), the one ordering helper of every layer.

Layer 0 (numbers).

Examples
--------
>>> from kverify.numbers import Q, sqrt
>>> max([Q(3, 2), sqrt(Q(2)), Q(1)], key=ExactKey)
mpq(3,2)
>>> sorted([sqrt(Q(3)), Q(1), sqrt(Q(2))], key=ExactKey)[0]
mpq(1,1)
"""

from __future__ import annotations

from typing import Any

from .algebraic import sign

__all__ = ["ExactKey"]


class ExactKey:
    """Orders exact reals by the proven sign of their difference (never a float)."""

    __slots__ = ("v",)

    def __init__(self, v: Any) -> None:
        self.v = v

    def __lt__(self, o: "ExactKey") -> bool:
        return sign(self.v - o.v) < 0
