"""Proven size bounds of exact numbers: bits (height) and distinct square roots (degree).

The input limits of :mod:`kverify.limits` are enforced with these measures, computed in one
pass over the expression DAG (no arithmetic, no sign):

* :func:`height` bounds the bits of every value in the DAG: for a rational ``p/q`` it is
  ``bits(p) + bits(q)``; ``a + b sqrt(d)`` adds the three; ``+ -`` add one bit to the larger,
  ``* /`` add the heights, ``sqrt`` halves (plus one). It bounds both the magnitude (and the
  inverse magnitude) of the value and the size of its rational leaves, so a chain of 40
  self-squarings has height ``~2**40`` and is refused at once.
* :func:`radicals` counts the square roots of non-squares: the ``sqrt(d)`` of the quadratic
  normal forms count as the rank of their radicands over GF(2) (``Q(sqrt(d_1), ...)`` has degree
  ``2**rank`` of the square-free ``d_i`` as vectors of prime exponents mod 2; so ``sqrt(6)``
  adds nothing to ``sqrt(2)`` and ``sqrt(3)``), and every other ``sqrt`` node counts one (by
  identity). A number built with ``r`` of them lies in a tower of ``r`` quadratic extensions of
  Q, so its algebraic degree is at most ``2**r`` (:func:`degree_bound`).

Both take an optional ``memo`` dictionary (by node identity) so that building a number step by
step costs each node once.

Examples
--------
>>> from kverify.numbers import Q, sqrt
>>> x = sqrt(Q(2)) + sqrt(Q(3)) + sqrt(Q(5)) + sqrt(Q(7))
>>> sorted(radical_keys(x), key=str)[:2], degree_bound(x)
([('q2', 2), ('q2', 3)], 16)
>>> radicals(sqrt(5 + 2 * sqrt(Q(6))) - sqrt(Q(2)) - sqrt(Q(3)))
3
>>> height(Q(3, 4)), height(Q(2) ** 64) > 64
(5, True)
"""

from __future__ import annotations

from typing import Hashable, Iterable, cast

from gmpy2 import mpq

from .algebraic import Alg, Real, topological_order

__all__ = ["height", "radical_keys", "count_radicals", "radicals", "degree_bound"]

_MPQ = type(mpq(0))

RadicalKey = tuple[str, int]
"""A square root of a non-square: ``('q2', d)`` or ``('sqrt', n)`` (see :func:`radical_keys`)."""

RadicalMemo = dict[Hashable, object]
"""What :func:`radical_keys` remembers between calls: per node id ``(keys, structure number)``,
and under ``"structure"`` the table numbering the distinct expression trees."""

_Entry = tuple[frozenset[RadicalKey], int | None]


def _qbits(x: mpq) -> int:
    return int(x.numerator).bit_length() + int(x.denominator).bit_length()


def height(x: Real, memo: dict[int, int] | None = None) -> int:
    """A proven bound on the bits of ``x`` and of every value below it (see module doc)."""
    if isinstance(x, _MPQ):
        return _qbits(x)
    if not isinstance(x, Alg):
        return _qbits(mpq(x))
    memo = {} if memo is None else memo
    if id(x) in memo:
        return memo[id(x)]

    def h(v: Real | None) -> int:
        return _qbits(v) if isinstance(v, _MPQ) else memo[id(v)]

    for node in topological_order(x, lambda n: id(n) in memo):
        op = node.op
        if op == "qq":      # a canonical-value node: the bound of the number it stands for
            val = height(node.a, memo)
        elif op == "q2":
            val = h(node.a) + h(node.b) + int(node.d).bit_length()
        elif op == "neg":
            val = h(node.a)
        elif op == "sqrt":
            val = h(node.a) // 2 + 1
        elif op in ("add", "sub"):
            val = max(h(node.a), h(node.b)) + 1
        else:  # mul, div
            val = h(node.a) + h(node.b)
        memo[id(node)] = val
    return memo[id(x)]


def radical_keys(x: Real, memo: RadicalMemo | None = None) -> frozenset[RadicalKey]:
    """The distinct square roots of non-squares in ``x``: ``('q2', d)`` or ``('sqrt', n)``.

    A ``sqrt`` node is identified by its structure (``n`` numbers the distinct expression
    trees met with the same ``memo``), so the same radical written in two coordinates counts
    once; equal structure means equal value, so this never undercounts the field.
    """
    if not isinstance(x, Alg):
        return frozenset()
    memo = {} if memo is None else memo
    if id(x) in memo:
        return cast(_Entry, memo[id(x)])[0]
    table = cast(dict[Hashable, int], memo.setdefault("structure", {}))

    def entry(v: Alg) -> _Entry:
        return cast(_Entry, memo[id(v)])

    def r(v: Real | None) -> frozenset[RadicalKey]:
        return entry(v)[0] if isinstance(v, Alg) else frozenset()

    def sid(v: Real | None) -> Hashable:
        if isinstance(v, _MPQ):
            return ("q", int(v.numerator), int(v.denominator))
        return entry(v)[1] if isinstance(v, Alg) else None

    for node in topological_order(x, lambda n: id(n) in memo):
        op = node.op
        if op == "qq":      # a canonical-value node: the radicals of the number it stands for
            radical_keys(node.a, memo)
            memo[id(node)] = entry(node.a) if isinstance(node.a, Alg) else (frozenset(), None)
            continue
        struct = table.setdefault((op, sid(node.a), sid(node.b), int(node.d)), len(table))
        if op == "q2":
            val: frozenset[RadicalKey] = frozenset({("q2", int(node.d))})
        elif op == "sqrt":
            val = r(node.a) | {("sqrt", struct)}
        else:
            val = r(node.a) | (r(node.b) if node.b is not None else frozenset())
        memo[id(node)] = (val, struct)
    return cast(_Entry, memo[id(x)])[0]


def count_radicals(keys: Iterable[RadicalKey]) -> int:
    """The number of quadratic steps of the tower the radicals ``keys`` generate (see above)."""
    keys = list(keys)
    ds = [d for kind, d in keys if kind == "q2"]
    return _gf2_rank(ds) + sum(1 for kind, _ in keys if kind != "q2")


_PRIMES: dict[int, int] = {}


def _mask(d: int) -> int:
    """The set of primes dividing the square-free ``d``, as a bit mask over a growing index."""
    import flint

    mask = 0
    for p, e in flint.fmpz(d).factor():
        if e % 2:
            mask |= 1 << _PRIMES.setdefault(int(p), len(_PRIMES))
    return mask


def _gf2_rank(ds: list[int]) -> int:
    basis: list[int] = []
    for d in ds:
        v = _mask(d)
        for b in basis:
            v = min(v, v ^ b)
        if v:
            basis.append(v)
    return len(basis)


def radicals(x: Real) -> int:
    """How many quadratic steps the square roots of non-squares in ``x`` need (degree exponent)."""
    return count_radicals(radical_keys(x))


def degree_bound(x: Real) -> int:
    """A proven upper bound on the algebraic degree of ``x``: ``2**radicals(x)``."""
    return int(2 ** radicals(x))
