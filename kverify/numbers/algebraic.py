"""Real algebraic numbers: lazy expression DAGs with a rigorous interval filter and an exact fallback.

An :class:`Alg` is a node ``op(a, b)`` over rationals (``gmpy2.mpq`` leaves) with the operations
``+ - * /`` and ``sqrt`` of a positive number. Every sign is decided in two stages:

1. **Filter.** The node is evaluated in ball arithmetic (python-flint ``arb``, rigorous error
   bounds) at 64 bits. If the ball excludes zero, its sign is the sign of the number: this is a
   proof, not an estimate.
2. **Exact.** Otherwise FLINT's Calcium field (``ca``) is asked whether the number is zero; it
   answers yes only with a proof (and fast, even for deep nested radicals). Otherwise more bits
   of ``arb`` (up to 16384) try to separate it from zero; if they cannot, the node is evaluated
   in FLINT's exact field of real algebraic numbers (``qqbar``: minimal polynomial plus
   isolating ball), where the sign is decided exactly.

Numbers ``a + b sqrt(d)`` (rational ``a, b``, square-free ``d``) are kept in that normal form
(op ``"q2"``): their arithmetic closes within ``Q(sqrt(d))``, their sign is decided by cases with
rational arithmetic only, and they hash and print canonically.

A node ``Alg("qq", x)`` (:func:`canonical`) has the value of ``x`` but is evaluated through
``x``'s canonical ``qqbar`` value (minimal polynomial and isolating ball), computed once: the
exact evaluators (Calcium, ``qqbar``) treat it as a leaf and never walk ``x`` again, so numbers
built on top of it stay small however long the history of ``x`` (issue 17: a position after 150
events of a run was a 6,273-node DAG of degree 8). Its ``arb`` balls still come from ``x``
(cached per node), and printing and pickling see ``x``.

No float and no tolerance decides anything. Arithmetic between rationals stays rational
(``mpq``); an :class:`Alg` is only made when a square root of a non-square appears.

Notes
-----
* FLINT's ``qqbar`` and Calcium are reached through :mod:`kverify.numbers.flint_adapter` (over
  python-flint 0.9.0's experimental module ``flint.types._gr``; the version is pinned in
  ``pyproject.toml``), used here by :func:`_qqbar_of` and :func:`_ca_of` only. Minimal
  polynomials (:func:`minimal_polynomial`, :func:`to_rational`) are computed node by node with
  the adapter's resultants and factoring, never read from FLINT's printed output.
  ``tests/test_numbers.py`` property-tests all of them against independent ``mpmath`` evaluation.
* Nested constructions grow in degree (each square root can double it); ``qqbar`` at degree 16
  costs seconds. Callers that build long chains should keep degrees small; input numbers are
  held to degree <= 8 by :mod:`kverify.limits` (:mod:`kverify.numbers.bounds`).
* Every loop that refines precision is bounded with a proven exit: :func:`_exact_sign` tries a
  fixed list of precisions and then decides exactly; :func:`coarse_key` floors ``a + b sqrt(d)``
  with integer square roots (no loop) and any other number within the fixed list
  :data:`COARSE_PRECISIONS` (a ball narrower than 1 leaves two candidates, one exact sign picks
  one), raising :class:`~kverify.errors.NumberError` rather than looping.

Examples
--------
>>> from kverify.numbers.rational import Q
>>> r2 = sqrt(Q(2)); r3 = sqrt(Q(3)); r6 = sqrt(Q(6))
>>> sign(r2 * r3 - r6)
0
>>> sign(r2 - Q(3, 2))
-1
"""

from __future__ import annotations

from typing import Any, Callable, Union

import flint
from gmpy2 import mpq

from ..errors import NumberError
from ..limits import MAX_DIFF_DEPTH
from .flint_adapter import (Field, FieldElement, Poly, ca_field, composed, exact_leaf, exact_sign,
                            irreducible_factors, negated, qqbar_field, quadratic_polynomial,
                            rational_polynomial, square_free_split, squared_argument,
                            vanishing_factor)
from .rational import Q, is_rational, rational_sqrt, sign_q

REPR: Callable[["Alg"], str] | None = None
"""How an :class:`Alg` prints: set by :mod:`kverify.numbers` (the package face) to the exact
formatter of :mod:`kverify.numbers.format`, which imports this module (so this one cannot)."""

__all__ = ["Alg", "Real", "sign", "sqrt", "as_real", "is_exact_rational", "to_rational",
           "arb_of", "coarse_key", "canonical", "STATS"]

Real = Union[mpq, "Alg"]

_MPQ = type(mpq(0))
_FILTER_PRECISIONS = (64, 256, 1024)
STATS = {"filter": 0, "zero_test": 0, "exact": 0}
"""Counters: signs decided by the 64-bit filter, signs that needed the zero test, and signs
that needed the exact field ``qqbar``."""


def as_real(x: object) -> Real:
    """Coerce an int / Fraction / mpq / Alg to kverify's real type (``mpq`` or ``Alg``)."""
    if isinstance(x, (_MPQ, Alg)):
        return x
    if is_rational(x):
        return Q(x)
    raise TypeError(f"not an exact real number: {x!r}")


class Alg:
    """A real algebraic number given by an expression DAG (never a rational-only expression).

    Build values with ``+ - * /`` and :func:`sqrt`; compare with ``< <= == ...``; all exact.
    """

    __slots__ = ("op", "a", "b", "d", "_arb", "_arb_prec", "_qq", "_ca", "_sign", "_hash",
                 "_size", "_fe", "_mp", "_tw")
    # pickling: only (op, a, b, d) travel (see __reduce__); caches are rebuilt

    def __init__(self, op: str, a: Real, b: Real | None = None, d: int = 0) -> None:
        self.op = op
        self.a = a
        self.b = b
        self.d = d  # for op "q2": the value is a + b*sqrt(d), d square-free > 1, b != 0
        self._arb: flint.arb | None = None
        self._arb_prec = 0
        self._qq: FieldElement | None = None
        self._ca: FieldElement | None = None
        self._mp: Poly | None = None    # minimal polynomial (see minimal_polynomial)
        self._sign: int | None = None
        self._tw: tuple[int, object] | None = None   # (generation, element or None) of kverify.numbers.tower
        self._hash: int | None = None
        # a "qq" node is a leaf for every evaluator: it counts as one node
        self._size = 1 if op == "qq" else 1 + _size(a) + (_size(b) if b is not None else 0)
        self._fe: tuple[float, float] | tuple[()] | None = None  # float enclosure cache of kverify.numbers.filter.enclose

    # -- arithmetic ------------------------------------------------------------------------
    def __add__(self, other: object) -> Real:
        return add(self, as_real(other))

    def __radd__(self, other: object) -> Real:
        return add(as_real(other), self)

    def __sub__(self, other: object) -> Real:
        return sub(self, as_real(other))

    def __rsub__(self, other: object) -> Real:
        return sub(as_real(other), self)

    def __mul__(self, other: object) -> Real:
        return mul(self, as_real(other))

    def __rmul__(self, other: object) -> Real:
        return mul(as_real(other), self)

    def __truediv__(self, other: object) -> Real:
        return div(self, as_real(other))

    def __rtruediv__(self, other: object) -> Real:
        return div(as_real(other), self)

    def __neg__(self) -> Real:
        if self.op == "q2":
            return Alg("q2", -self.a, -self.b, self.d)  # type: ignore[operator]
        return Alg("neg", self)

    def __pos__(self) -> Real:
        return self

    def __pow__(self, e: int) -> Real:
        if not isinstance(e, int):
            return NotImplemented
        return power(self, e)

    def __abs__(self) -> Real:
        return -self if sign(self) < 0 else self

    # -- comparisons -----------------------------------------------------------------------
    def __eq__(self, other: object) -> bool:
        try:
            o = as_real(other)
        except TypeError:
            return NotImplemented
        if self.op == "q2" and isinstance(o, Alg) and o.op == "q2":
            return self.d == o.d and self.a == o.a and self.b == o.b
        return sign(sub(self, o)) == 0

    def __ne__(self, other: object) -> bool:
        r = self.__eq__(other)
        return r if r is NotImplemented else not r

    def __lt__(self, other: object) -> bool:
        return sign(sub(self, as_real(other))) < 0

    def __le__(self, other: object) -> bool:
        return sign(sub(self, as_real(other))) <= 0

    def __gt__(self, other: object) -> bool:
        return sign(sub(self, as_real(other))) > 0

    def __ge__(self, other: object) -> bool:
        return sign(sub(self, as_real(other))) >= 0

    def __hash__(self) -> int:
        if self._hash is None:
            if self.op == "q2":
                self._hash = hash(("q2", self.a, self.b, self.d))
            else:
                r = to_rational(self)
                if r is not None:
                    self._hash = hash(r)
                else:
                    parts = quadratic_of(self)
                    self._hash = hash(("q2",) + parts) if parts else hash(_minimal_polynomial(self))
        return self._hash

    def __bool__(self) -> bool:
        return sign(self) != 0

    def __float__(self) -> float:
        """Approximation for drawing pictures only; never used to decide anything."""
        return float(arb_of(self, 64).mid())

    def __repr__(self) -> str:
        """``Alg('<exact expression>')``: :func:`kverify.numbers.format.to_str` once the package
        is imported (the package face installs it, see :data:`REPR`; the kernel does not import
        its formatter), else the node's operation."""
        return REPR(self) if REPR is not None else f"Alg(<{self.op}>)"

    def __reduce__(self) -> tuple[Callable[[str, Real, Real | None, int], Alg],
                                  tuple[str, Real, Real | None, int]]:
        # pickling for process pools and Dask
        return (_rebuild, (self.op, self.a, self.b, self.d))


def _rebuild(op: str, a: Real, b: Real | None, d: int = 0) -> Alg:
    return Alg(op, a, b, d)


def _size(x: Real | None) -> int:
    return x._size if isinstance(x, Alg) else 1


# -- quadratic fast path: a + b*sqrt(d) with rational a, b --------------------------------------
def _quad(x: Real) -> tuple[mpq, mpq, int] | None:
    """``(a, b, d)`` when ``x`` is a rational (d = 0) or a q2 node, else None."""
    if isinstance(x, _MPQ):
        return x, _ZERO, 0
    if x.op == "q2":
        return x.a, x.b, x.d
    return None


def _common_field(a: Real, b: Real) -> tuple[tuple[mpq, mpq, int], tuple[mpq, mpq, int], int] | None:
    qa, qb = _quad(a), _quad(b)
    if qa is None or qb is None:
        return None
    if qa[2] and qb[2] and qa[2] != qb[2]:
        return None
    return qa, qb, qa[2] or qb[2]


def _make_quad(a: mpq, b: mpq, d: int) -> Real:
    return a if b == 0 else Alg("q2", a, b, d)


_ZERO = mpq(0)


# -- constructors with rational folding ------------------------------------------------------
def add(a: Real, b: Real) -> Real:
    """Exact ``a + b``."""
    if isinstance(a, _MPQ) and isinstance(b, _MPQ):
        return a + b
    f = _common_field(a, b)
    if f is not None:
        (a1, b1, _), (a2, b2, _), d = f
        return _make_quad(a1 + a2, b1 + b2, d)
    if isinstance(b, _MPQ) and b == 0:
        return a
    if isinstance(a, _MPQ) and a == 0:
        return b
    return Alg("add", a, b)


def sub(a: Real, b: Real) -> Real:
    """Exact ``a - b``."""
    if isinstance(a, _MPQ) and isinstance(b, _MPQ):
        return a - b
    if isinstance(b, _MPQ) and b == 0:
        return a
    if a is b:
        return mpq(0)
    f = _common_field(a, b)
    if f is not None:
        (a1, b1, _), (a2, b2, _), d = f
        return _make_quad(a1 - a2, b1 - b2, d)
    return Alg("sub", a, b)


def mul(a: Real, b: Real) -> Real:
    """Exact ``a * b``."""
    if isinstance(a, _MPQ):
        if isinstance(b, _MPQ):
            return a * b
        if a == 0:
            return a
        if a == 1:
            return b
    elif isinstance(b, _MPQ):
        if b == 0:
            return b
        if b == 1:
            return a
    f = _common_field(a, b)
    if f is not None:
        (a1, b1, _), (a2, b2, _), d = f
        return _make_quad(a1 * a2 + b1 * b2 * d, a1 * b2 + a2 * b1, d)
    pure = _pure_radical_product(a, b, 1)
    return pure if pure is not None else Alg("mul", a, b)


def div(a: Real, b: Real) -> Real:
    """Exact ``a / b``; ``ZeroDivisionError`` when ``b`` is exactly zero."""
    if sign(b) == 0:
        raise ZeroDivisionError("division by an exact zero")
    if isinstance(a, _MPQ) and isinstance(b, _MPQ):
        return a / b
    if isinstance(b, _MPQ) and b == 1:
        return a
    f = _common_field(a, b)
    if f is not None:
        (a1, b1, _), (a2, b2, _), d = f
        den = a2 * a2 - b2 * b2 * d  # nonzero: b != 0 and sqrt(d) is irrational
        return _make_quad((a1 * a2 - b1 * b2 * d) / den, (b1 * a2 - a1 * b2) / den, d)
    pure = _pure_radical_product(a, b, -1)
    return pure if pure is not None else Alg("div", a, b)


def _pure_radical_product(a: Real, b: Real, power_: int) -> Real | None:
    """``(b1 sqrt(d1)) (b2 sqrt(d2))^(+-1)`` as ``c sqrt(d1 d2)`` (both q2 with zero rational part)."""
    if not (isinstance(a, Alg) and isinstance(b, Alg) and a.op == "q2" and b.op == "q2"
            and a.a == 0 and b.a == 0):
        return None
    if power_ > 0:
        coeff = a.b * b.b  # type: ignore[operator]
    else:
        coeff = a.b / (b.b * b.d)  # type: ignore[operator]
    root = _sqrt_quad(mpq(a.d * b.d))
    if root is None:
        return None
    return coeff * root.b if root.op != "q2" else _make_quad(_ZERO, coeff * root.b, root.d)


def power(a: Real, e: int) -> Real:
    """Exact ``a ** e`` for a Python int ``e`` (negative allowed for nonzero ``a``)."""
    if e < 0:
        return div(mpq(1), power(a, -e))
    result: Real = mpq(1)
    base = a
    while e:
        if e & 1:
            result = mul(result, base)
        e >>= 1
        if e:
            base = mul(base, base)
    return result


def sqrt(x: object) -> Real:
    """Exact square root of a number that is provably >= 0.

    Raises :class:`~kverify.errors.NumberError` for a negative argument.

    Examples
    --------
    >>> sqrt(Q(9, 4))
    mpq(3,2)
    >>> sign(sqrt(Q(2)) * sqrt(Q(2)) - 2)
    0
    """
    v = as_real(x)
    s = sign(v)
    if s < 0:
        raise NumberError("square root of a negative number")
    if s == 0:
        return mpq(0)
    if isinstance(v, _MPQ):
        r = rational_sqrt(v)
        if r is not None:
            return r
        q = _sqrt_quad(v)
        if q is not None:
            return q
    return Alg("sqrt", v)


_FACTOR_BITS = 128


def _sqrt_quad(v: mpq) -> Real | None:
    """``sqrt(p/q)`` as ``(s/q) sqrt(d)`` with d square-free, when ``p q`` is small enough."""
    n = int(v.numerator) * int(v.denominator)
    if n.bit_length() > _FACTOR_BITS:
        return None
    square, free = square_free_split(n)
    if free == 1:  # a perfect square (callers normally catch this first)
        return mpq(square, int(v.denominator))
    return Alg("q2", _ZERO, mpq(square, int(v.denominator)), free)


# -- evaluation ------------------------------------------------------------------------------
def topological_order(root: Alg, done: Callable[[Alg], bool] | None = None) -> list[Alg]:
    """Nodes of the DAG below ``root`` in post-order (children first), without recursion.

    With ``done``, nodes for which ``done(node)`` holds are neither listed nor descended into
    (their cached values are reused), so evaluating a new node costs only its new part.
    """
    order: list[Alg] = []
    seen: set[int] = set()
    stack: list[tuple[Alg, bool]] = [(root, False)]
    while stack:
        node, expanded = stack.pop()
        if expanded:
            order.append(node)
            continue
        if id(node) in seen:
            continue
        seen.add(id(node))
        if done is not None and done(node):
            continue
        stack.append((node, True))
        if node.op == "qq":         # a leaf: its value is cached (see canonical)
            continue
        for child in (node.b, node.a):
            if isinstance(child, Alg) and id(child) not in seen:
                stack.append((child, False))
    return order


def _arb_leaf(x: mpq) -> flint.arb:
    return flint.arb(flint.fmpq(int(x.numerator), int(x.denominator)))


def arb_of(x: Real, prec: int = 64) -> flint.arb:
    """A rigorous ball enclosing ``x``, computed at ``prec`` bits."""
    if isinstance(x, _MPQ):
        old = flint.ctx.prec
        flint.ctx.prec = prec
        try:
            return _arb_leaf(x)
        finally:
            flint.ctx.prec = old
    if x._arb is not None and x._arb_prec >= prec:
        return x._arb
    old = flint.ctx.prec
    flint.ctx.prec = prec
    try:
        if x.op != "qq" and _ready(x.a, prec) and _ready(x.b, prec):
            x._arb = _arb_op(x)         # the common case: a new node over evaluated children
            x._arb_prec = prec
            return x._arb
        for node in topological_order(x, lambda n: n._arb is not None and n._arb_prec >= prec):
            node._arb = _arb_op(node)
            node._arb_prec = prec
    finally:
        flint.ctx.prec = old
    assert x._arb is not None
    return x._arb


def _ready(c: Real | None, prec: int) -> bool:
    """True when ``c`` needs no evaluation at ``prec`` bits (a rational, absent, or cached)."""
    return c is None or isinstance(c, _MPQ) or (c._arb is not None and c._arb_prec >= prec)


def _arb_val(x: Real | None) -> flint.arb:
    if isinstance(x, _MPQ):
        return _arb_leaf(x)
    assert isinstance(x, Alg) and x._arb is not None
    return x._arb


def _arb_op(node: Alg) -> flint.arb:
    op = node.op
    if op == "qq":
        return arb_of(node.a, flint.ctx.prec)
    a = _arb_val(node.a)
    if op == "q2":
        return a + _arb_val(node.b) * flint.arb(node.d).sqrt()
    if op == "neg":
        return -a
    if op == "sqrt":
        return a.sqrt()
    b = _arb_val(node.b)
    if op == "add":
        return a + b
    if op == "sub":
        return a - b
    if op == "mul":
        return a * b
    return a / b


def _ca_of(x: Alg) -> FieldElement:
    """The value of ``x`` in FLINT's Calcium field (exact symbolic reals; cached per node)."""
    if x._ca is not None:
        return x._ca
    from .legacy import legacy

    R = ca_field()

    def store(node: Alg, value: FieldElement) -> None:
        node._ca = value

    def canonical_leaf(node: Alg) -> FieldElement:
        # a "qq" node stands for node.a: its qqbar value when already known, else node.a
        # evaluated in Calcium too (the qqbar value of a number beyond the tower of square
        # roots, computed here only to be converted, cost minutes of resultants in one FLINT
        # call; Calcium works on the expression symbolically)
        if node._qq is not None or legacy("ca-leaf"):
            return R(_qqbar_of(node))
        assert isinstance(node.a, Alg)
        return _ca_of(node.a)

    _evaluate_in(R, x, lambda n: n._ca, store, canonical_leaf)
    assert x._ca is not None
    return x._ca


def _evaluate_in(R: Field, x: Alg, cached: Callable[[Alg], FieldElement | None],
                 store: Callable[[Alg, FieldElement], None],
                 canonical_leaf: Callable[[Alg], FieldElement]) -> None:
    """Evaluate the DAG of ``x`` in the exact field ``R``, children first, caching each node's
    value with ``store`` (nodes whose ``cached`` value exists are reused); a ``qq`` node is a
    leaf whose value is ``canonical_leaf(node)``."""

    def leaf(v: Real | None) -> FieldElement:
        if isinstance(v, _MPQ):
            return exact_leaf(R, v)
        assert isinstance(v, Alg)
        value = cached(v)
        assert value is not None
        return value

    for node in topological_order(x, lambda n: cached(n) is not None):
        op = node.op
        if op == "qq":
            store(node, canonical_leaf(node))
            continue
        a = leaf(node.a)
        if op == "q2":
            store(node, a + leaf(node.b) * R(node.d).sqrt())
        elif op == "neg":
            store(node, -a)
        elif op == "sqrt":
            store(node, a.sqrt())
        else:
            store(node, _field_op(op, a, leaf(node.b)))


def _field_op(op: str, a: FieldElement, b: FieldElement) -> FieldElement:
    """``a op b`` in an exact field, for the binary operations of a node."""
    if op == "add":
        return a + b
    if op == "sub":
        return a - b
    return a * b if op == "mul" else a / b


def _exact_sign(x: Alg) -> int:
    """Sign of a number whose 64-bit ball contains zero.

    Calcium's zero test first (it answers ``True`` only with a proof of zero, and is fast even
    for deep nested radicals); a number it proves nonzero is separated from zero by more bits of
    ``arb``; anything still undecided is decided exactly in ``qqbar``. Before all that,
    :mod:`.polymemo` expands ``x`` in its atoms: an identically zero polynomial is 0, and the
    sign of a polynomial already decided (up to a rational factor) is remembered.
    """
    from .legacy import legacy

    if legacy("engine"):
        return _decide_sign(x)
    from . import polymemo

    s, token = polymemo.memo_sign(x)
    if s is None and _tower_on() and not legacy("tower-first"):
        # the tower's normal form first: a zero is the empty element, found without expanding
        # x in its atoms (the expansion of a point against its hash-consed twin was 90 % of a
        # lem-3.5.3 grid class with a rotated y-axis; benchmarks/bench_tower_first.py)
        from .tower import tower_sign

        s = tower_sign(x)
        if s is not None:
            polymemo.remember(token, s)
            return s
    if s is None:
        # a zero of a quotient of polynomials in the atoms (a stop at exactly delta: the
        # distance squared over the same, rebuilt, squared length) is proven without Calcium
        if not legacy("fraction-zero") and polymemo.rational_zero(x):
            s = 0
        else:
            s = None
            if not legacy("fraction-zero") and _DIFF_DEPTH[0] < MAX_DIFF_DEPTH:
                _DIFF_DEPTH[0] += 1
                try:
                    s = _difference_sign(x)
                finally:
                    _DIFF_DEPTH[0] -= 1
            if s is None:
                s = _decide_sign(x)
        polymemo.remember(token, s)
    return s


_DIFF_DEPTH = [0]    # nested reductions of _difference_sign (at most kverify.limits.MAX_DIFF_DEPTH)


def _difference_sign(x: Alg) -> int | None:
    """The sign of a difference ``a - b`` of two numbers of one shape, from the sign of a
    smaller difference (exact identities; None when no rule applies):
    ``sqrt(p) - sqrt(q)`` has the sign of ``p - q``; ``c/p - c/q`` with ``p, q > 0`` the sign
    of ``c (q - p)``; ``u w - u z`` the sign of ``u (w - z)``; ``(u + w) - (u + z)`` and
    ``(w - u) - (z - u)`` the sign of ``w - z``. (Two stops at exactly delta along paths of
    equal length built from different destinations: the lengths are compared, not the
    roots.)"""
    if x.op != "sub":
        return None
    a, b = x.a, x.b
    if not (isinstance(a, Alg) and isinstance(b, Alg)) or a.op != b.op:
        return None
    op = a.op
    if op == "sqrt":
        return sign(sub(a.a, b.a))
    if op == "div":
        if _same(a.a, b.a) and sign(a.b) > 0 and sign(b.b) > 0:
            return sign(a.a) * sign(sub(b.b, a.b))
        return None
    if op == "mul":
        for u, w, v, z in ((a.a, a.b, b.a, b.b), (a.b, a.a, b.b, b.a),
                           (a.a, a.b, b.b, b.a), (a.b, a.a, b.a, b.b)):
            if _same(u, v):
                return sign(u) * sign(sub(w, z))
        return None
    if op in ("add", "sub"):
        # (u, v, w, z, s): when u and v are the same, a - b = s (w - z)
        pairs = [(a.b, b.b, a.a, b.a, 1), (a.a, b.a, a.b, b.b, 1 if op == "add" else -1)]
        if op == "add":
            pairs += [(a.a, b.b, a.b, b.a, 1), (a.b, b.a, a.a, b.b, 1)]
        for u, v, w, z, sg in pairs:
            if _same(u, v):
                return sg * sign(sub(w, z))
        return None
    return None


def _same(u: object, v: object) -> bool:
    """The same object, or equal rationals (no sign is decided here)."""
    return u is v or (isinstance(u, _MPQ) and isinstance(v, _MPQ) and u == v)


def _tower_on() -> bool:
    """The explicit tower of square roots (:mod:`.tower`) is used unless ``KVERIFY_LEGACY``
    names ``tower`` or ``engine``."""
    from .legacy import legacy

    return not (legacy("engine") or legacy("tower"))


def _decide_sign(x: Alg) -> int:
    """:func:`_exact_sign` without the polynomial memo: by recursive squaring in the tower of
    square roots (:mod:`.tower`) when ``x`` is representable there, else Calcium, more bits,
    and ``qqbar``."""
    if _tower_on():
        from .tower import tower_sign

        s = tower_sign(x)
        if s is not None:
            return s
    try:
        z = _ca_of(x).is_zero()
    except Exception:  # noqa: BLE001 - Calcium could not decide: fall through
        z = None
    if z is True:
        return 0
    for prec in _FILTER_PRECISIONS[1:] + (4096, 16384):
        ball = arb_of(x, prec)
        if ball > 0:
            return 1
        if ball < 0:
            return -1
    STATS["exact"] += 1
    return exact_sign(_qqbar_of(x))


def _qqbar_of(x: Alg) -> FieldElement:
    """The exact value of ``x`` in FLINT's ``qqbar`` (cached on every node)."""
    if x._qq is not None:
        return x._qq

    def store(node: Alg, value: FieldElement) -> None:
        node._qq = value

    def canonical_leaf(node: Alg) -> FieldElement:
        assert isinstance(node.a, Alg)
        return _qqbar_of(node.a)        # once; its parents never walk node.a again

    _evaluate_in(qqbar_field(), x, lambda n: n._qq, store, canonical_leaf)
    assert x._qq is not None
    return x._qq


def sign(x: object) -> int:
    """The exact sign (-1, 0, 1) of an exact real number.

    Decided by a rigorous ``arb`` ball when it excludes zero, else exactly in ``qqbar``.
    """
    if isinstance(x, _MPQ):
        return sign_q(x)
    if not isinstance(x, Alg):
        return sign_q(as_real(x))
    if x._sign is not None:
        return x._sign
    if x.op == "q2":
        x._sign = _quad_sign(x.a, x.b, x.d)
        return x._sign
    ball = arb_of(x, _FILTER_PRECISIONS[0])
    if ball > 0:
        x._sign = 1
    elif ball < 0:
        x._sign = -1
    else:
        STATS["zero_test"] += 1
        x._sign = _exact_sign(x)
        return x._sign
    STATS["filter"] += 1
    return x._sign


def canonical(x: Real) -> Real:
    """``x`` as a ``"qq"`` node: same value, evaluated through its ``qqbar`` value (computed
    here, once). Rationals, ``q2`` and ``qq`` nodes are returned as they are.

    Examples
    --------
    >>> r = sqrt(Q(2)) + sqrt(Q(3))
    >>> c = canonical(r)
    >>> c.op, c._size, sign(c * c - 5 - 2 * sqrt(Q(6)))
    ('qq', 1, 0)
    """
    if not isinstance(x, Alg) or x.op in ("q2", "qq"):
        return x
    from .legacy import legacy

    interned = None if legacy("intern") else _interned(x)
    if interned is not None:
        return interned
    node = Alg("qq", x)
    # with the tower, the qqbar value is computed only if an exact fallback ever asks for it
    node._qq = x._qq if _tower_on() else _qqbar_of(x)
    node._arb, node._arb_prec = x._arb, x._arb_prec
    node._sign = x._sign
    node._mp = x._mp
    node._tw = x._tw                # the tower element, if computed (the same value)
    if not legacy("intern"):
        _intern(node)
    return node


# -- hash-consing of canonical values (issue 14, seventh pass) --------------------------------
_INTERN: dict[int, list["Alg"]] = {}
_INTERN_MAX = 1 << 14
_INTERN_COUNT = [0]
_INTERN_BITS = 24
INTERN_STATS = {"hit": 0, "miss": 0, "undecided": 0}
"""Canonical values met again: ``hit`` (an equal value proven cheaply: the earlier node is
returned), ``miss`` (no earlier node of that value), ``undecided`` (a candidate whose equality
needs more than the cheap proofs: kept apart)."""


def _bucket(x: Alg) -> int | None:
    """A bucket of ``x``'s 64-bit ball: ``floor(mid * 2**24)``, or None for a wide ball. Not a
    proof of anything: equal numbers may land in neighbouring buckets (both are searched), and
    a number missed here is only not shared."""
    ball = arb_of(x, _FILTER_PRECISIONS[0])
    if not ball.is_finite() or ball.rad() > flint.arb(2) ** -(_INTERN_BITS + 2):
        return None
    return int((ball.mid() * (1 << _INTERN_BITS)).floor().unique_fmpz() or 0)


def _interned(x: Alg) -> "Alg | None":
    """The canonical node made earlier for a number equal to ``x``, when equality is proven by
    the cheap exact means only: the 64-bit balls overlap, then the zero test by quotients of
    polynomials in the atoms (:func:`kverify.numbers.polymemo.rational_zero`) or the tower of
    square roots proves ``x - y = 0``. Anything else is not shared (no Calcium, no ``qqbar``
    here: sharing is an optimization, never a decision)."""
    from . import polymemo

    b = _bucket(x)
    if b is None:
        return None
    ball = arb_of(x, _FILTER_PRECISIONS[0])
    for key in (b, b - 1, b + 1):
        for y in _INTERN.get(key, ()):
            if not ball.overlaps(arb_of(y, _FILTER_PRECISIONS[0])):
                continue
            d = Alg("sub", x, y)
            same = _same_root(x, y)
            if same is False:
                continue
            if same or (_tower_on() and _tower_zero(d)) or polymemo.rational_zero(d):
                INTERN_STATS["hit"] += 1
                return y
            INTERN_STATS["undecided"] += 1
    INTERN_STATS["miss"] += 1
    return None


_ROOTS: dict[tuple[int, ...], list[flint.acb]] = {}
_ROOT_PRECISIONS = (64, 256, 1024)


def _same_root(x: Alg, y: Alg) -> bool | None:
    """Whether ``x = y``, decided from minimal polynomials already cached on both (never
    computed here), else None: different minimal polynomials are different numbers; for one
    polynomial ``P`` the rigorously isolated roots of ``P`` (FLINT's
    ``arb_fmpz_poly_complex_roots``: disjoint balls, each holding one root, real roots with an
    exact zero imaginary part) tell which root each number is, once its ball meets only one of
    them (a fixed list of precisions: a bounded loop). Every ball that may hold a real root
    is a candidate, so a number is never matched to a root it is not."""
    px, py = x._mp, y._mp
    if px is None or py is None:
        return None
    if tuple(px) != tuple(py):
        return False
    key = tuple(int(c) for c in px)
    roots = _ROOTS.get(key)
    if roots is None:
        if len(key) > 130:
            return None                 # degree beyond 128: not isolated here
        found: Any = flint.fmpz_poly(list(key)).complex_roots()   # [(ball, multiplicity)]
        roots = [pair[0] for pair in found
                 if pair[0].imag.contains(0)]   # every ball that may hold a real root
        if len(_ROOTS) >= 1 << 12:
            _ROOTS.clear()
        _ROOTS[key] = roots
    for prec in _ROOT_PRECISIONS:
        ix = [i for i, r in enumerate(roots) if r.real.overlaps(arb_of(x, prec))]
        iy = [i for i, r in enumerate(roots) if r.real.overlaps(arb_of(y, prec))]
        if len(ix) == 1 and len(iy) == 1:
            return ix == iy
    return None


def _tower_zero(d: Alg) -> bool:
    """True when the tower of square roots proves ``d = 0`` from elements already cached on
    its children (no new tower element is built here)."""
    from .tower import tower_sign

    for k in (d.a, d.b):
        if isinstance(k, Alg) and (k._tw is None or k._tw[1] is None):
            return False
    return tower_sign(d) == 0


def _intern(node: "Alg") -> None:
    b = _bucket(node)
    if b is None:
        return
    if _INTERN_COUNT[0] >= _INTERN_MAX:
        _INTERN.clear()
        _INTERN_COUNT[0] = 0
    _INTERN.setdefault(b, []).append(node)
    _INTERN_COUNT[0] += 1


def _quad_sign(a: mpq, b: mpq, d: int) -> int:
    """Exact sign of ``a + b sqrt(d)`` by cases (no approximation at all)."""
    sa, sb = sign_q(a), sign_q(b)
    if sa == 0 or sa == sb:
        return sb if sa == 0 else sa
    return sa if a * a > b * b * d else sb


def quadratic_of(x: Alg) -> tuple[mpq, mpq, int] | None:
    """``(c, e, d)`` with ``x = c + e sqrt(d)`` for an irrational ``x`` of degree 2, else None."""
    if x.op == "q2":
        return x.a, x.b, x.d
    poly = minimal_polynomial(x)
    if len(poly) != 3:
        return None
    c0, c1, c2 = poly
    disc = c1 * c1 - 4 * c2 * c0
    square, free = square_free_split(disc)
    centre = mpq(-c1, 2 * c2)
    coeff = mpq(square, 2 * abs(c2))
    if sign(sub(x, centre)) < 0:
        coeff = -coeff
    return centre, coeff, free


def coarse_key(x: Real, bits: int = 16) -> int:
    """``floor(x * 2**bits)``, computed exactly: a hash key that equal numbers share.

    It depends only on the value (so a rational and an :class:`Alg` equal to it get the same key)
    and costs one cached 64-bit ball for almost every algebraic number; only a number within the
    ball's radius of a multiple of ``2**-bits`` needs an exact sign. :class:`kverify.geometry.Point`
    hashes with it, so hashing positions never computes a minimal polynomial.
    """
    if isinstance(x, _MPQ):
        return (int(x.numerator) << bits) // int(x.denominator)
    if x.op == "q2":
        return _quad_floor(x, bits)
    return _arb_floor(x, bits)


COARSE_PRECISIONS = (64, 256, 1024, 4096, 16384)
"""The precisions :func:`coarse_key` tries for a non-quadratic number (a bounded loop)."""


class ValueKey:
    """An exact number as a dictionary key that never computes a minimal polynomial.

    Equal keys are equal numbers (exact :func:`sign` of the difference); the hash is that of
    :func:`coarse_key`, which depends on the value only, so ``ValueKey(Q(1))`` and the key of an
    expression equal to 1 collide and compare equal. :meth:`Alg.__hash__` is value-consistent
    with ``mpq`` too, but for a number beyond the tower of square roots it is the hash of the
    minimal polynomial, which can cost minutes of resultants: code that interns numbers met in
    a run (symmetry words, record tables) keys them with this instead.

    Examples
    --------
    >>> a = (sqrt(Q(2)) + sqrt(Q(3))) * (sqrt(Q(3)) - sqrt(Q(2)))
    >>> ValueKey(a) == ValueKey(Q(1)), hash(ValueKey(a)) == hash(ValueKey(Q(1)))
    (True, True)
    >>> ValueKey(sqrt(Q(2))) == ValueKey(Q(1))
    False
    """

    __slots__ = ("x", "_h")

    def __init__(self, x: Real) -> None:
        self.x = x
        self._h: int | None = None

    def __hash__(self) -> int:
        if self._h is None:
            self._h = hash(coarse_key(self.x))
        return self._h

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, ValueKey):
            return NotImplemented
        a, b = self.x, other.x
        if a is b:
            return True
        if isinstance(a, _MPQ) and isinstance(b, _MPQ):
            return bool(a == b)
        return hash(self) == hash(other) and sign(sub(a, b)) == 0

    def __repr__(self) -> str:
        return f"ValueKey({self.x!r})"


def _arb_floor(x: Alg, bits: int) -> int:
    """``floor(x * 2**bits)`` for a general algebraic number, with a proven exit.

    At each precision of :data:`COARSE_PRECISIONS` the ball ``[lo, hi]`` of ``x * 2**bits``
    either has one integer floor (done), or ``floor(hi) - floor(lo) <= 1`` and one exact sign
    decides between the two candidates (done), or the next precision is tried. A number whose
    ball is still wider than 1 at the last precision (magnitude beyond ~2**16000, refused by the
    input limits long before) raises :class:`NumberError` instead of looping.
    """
    scale = mpq(1 << bits)
    for prec in COARSE_PRECISIONS:
        ball = arb_of(x, prec)
        old = flint.ctx.prec
        flint.ctx.prec = prec
        try:
            ball = ball * (1 << bits)
            f = ball.floor().unique_fmpz()
        finally:
            flint.ctx.prec = old
        if f is not None:
            return int(f)
        lo, hi = _ball_floors(ball)
        if lo is not None and hi - lo <= 1:
            if hi == lo or sign(sub(mul(x, scale), mpq(hi))) >= 0:
                return hi
            return lo
    raise NumberError("number too large to locate exactly (floor at 16384 bits)")


def _ball_floors(ball: flint.arb) -> tuple[int | None, int]:
    """Exact ``floor(mid - rad), floor(mid + rad)`` of an arb ball (None if not finite)."""
    if not ball.is_finite():
        return None, 0
    m, e = ball.mid().man_exp()
    r, re_ = ball.rad().man_exp()
    mid = mpq(int(m)) * (mpq(2) ** int(e)) if int(e) >= 0 else mpq(int(m), 1 << -int(e))
    rad = mpq(int(r)) * (mpq(2) ** int(re_)) if int(re_) >= 0 else mpq(int(r), 1 << -int(re_))
    lo, hi = mid - rad, mid + rad
    return (int(lo.numerator) // int(lo.denominator), int(hi.numerator) // int(hi.denominator))


def _quad_floor(x: Alg, bits: int) -> int:
    """``floor((a + b sqrt(d)) * 2**bits)`` exactly, with integer square roots only.

    With a common denominator ``D > 0``: ``(a + b sqrt(d)) 2**bits = (P + R sqrt(d)) / D``.
    ``R**2 d`` is not a square (d square-free > 1, R != 0), so ``t = isqrt(R**2 d)`` satisfies
    ``t < |R| sqrt(d) < t + 1`` and ``floor(P + R sqrt(d))`` is ``P + t`` (R > 0) or
    ``P - t - 1`` (R < 0); finally ``floor(y / D) = floor(floor(y) / D)``. No loop at all.

    Examples
    --------
    >>> _quad_floor(Alg("q2", mpq(140000000000), mpq(1), 2), 16) == (140000000001 << 16) + 27145
    True
    """
    from gmpy2 import isqrt

    a, b, d = x.a, x.b, x.d
    assert isinstance(a, _MPQ) and isinstance(b, _MPQ)
    A, B = a * (1 << bits), b * (1 << bits)
    den = int(A.denominator) * int(B.denominator) // _gcd(int(A.denominator), int(B.denominator))
    P = int(A * den)
    R = int(B * den)
    t = int(isqrt(R * R * d))
    top = P + t if R > 0 else P - t - 1
    return top // den


def _gcd(a: int, b: int) -> int:
    from math import gcd

    return gcd(a, b)


def known_rational(x: Real) -> mpq | None:
    """The value as an ``mpq`` when that is known cheaply, else None (which proves nothing:
    the number may still be rational).

    Cheaply means: ``x`` is an ``mpq``, or its element in the tower of square roots
    (:mod:`.tower`) is a constant. Never a minimal polynomial: use it where a rational value
    only makes a representation nicer (an axis direction with integer coordinates), and
    :func:`to_rational` where the answer decides something.

    Examples
    --------
    >>> known_rational(Q(3, 4)), known_rational(sqrt(Q(2)))
    (mpq(3,4), None)
    >>> known_rational((sqrt(Q(2)) + sqrt(Q(3))) * (sqrt(Q(3)) - sqrt(Q(2))))
    mpq(1,1)
    """
    if isinstance(x, _MPQ):
        return x
    if x.op == "q2" or not _tower_on():
        return None
    from .tower import element_of

    e = element_of(x)
    if e is None or any(m != () for m in e):
        return None
    return e.get((), _ZERO)


def is_exact_rational(x: Real) -> bool:
    """True when the value is a rational number (decided exactly)."""
    return to_rational(x) is not None


def to_rational(x: Real) -> mpq | None:
    """The value as an ``mpq`` if it is rational, else None (exact: its minimal polynomial)."""
    if isinstance(x, _MPQ):
        return x
    if x.op == "q2":
        return None
    poly = _minimal_polynomial(x)
    return mpq(-poly[0], poly[1]) if len(poly) == 2 else None


def minimal_polynomial(x: Real) -> list[int]:
    """Integer coefficients ``[c0, c1, ..., cd]`` of the minimal polynomial of ``x`` (exact):
    primitive, with a positive leading coefficient.

    Examples
    --------
    >>> minimal_polynomial(sqrt(Q(2)) + sqrt(Q(3)))
    [1, 0, -10, 0, 1]
    >>> minimal_polynomial(Q(-3, 4))
    [3, 4]
    """
    if isinstance(x, _MPQ):
        return list(rational_polynomial(x))
    return list(_minimal_polynomial(x))


def _minimal_polynomial(x: Alg) -> Poly:
    """The minimal polynomial of ``x``, computed bottom-up over its DAG and cached per node.

    Each node's polynomial is the factor that vanishes at it (:func:`.flint_adapter.vanishing_factor`)
    of the polynomial composed from its children's (:func:`.flint_adapter.composed`); a ``qq``
    node is its number's, a rational leaf ``den t - num``.
    """
    if x._mp is not None:
        return x._mp
    if _tower_on():
        from .tower import tower_annihilator

        multiple = tower_annihilator(x)     # a multiple of the minimal polynomial, by linear algebra
        if multiple is not None:
            x._mp = _vanishing(x, multiple)
            return x._mp
    for node in topological_order(x, lambda n: n._mp is not None):
        node._mp = _node_polynomial(node)
    assert x._mp is not None
    return x._mp


def _poly_of(v: Real | None) -> Poly:
    if isinstance(v, _MPQ):
        return rational_polynomial(v)
    assert isinstance(v, Alg) and v._mp is not None
    return v._mp


def _node_polynomial(node: Alg) -> Poly:
    op = node.op
    if op == "qq":
        assert isinstance(node.a, Alg)
        return _minimal_polynomial(node.a)
    if op == "q2":
        assert isinstance(node.a, _MPQ) and isinstance(node.b, _MPQ)
        return quadratic_polynomial(node.a, node.b, node.d)
    a = _poly_of(node.a)
    if op == "neg":
        return negated(a)
    candidate = squared_argument(a) if op == "sqrt" else composed(a, _poly_of(node.b), op)
    return _vanishing(node, candidate)


def _vanishing(node: Alg, candidate: Poly) -> Poly:
    """The irreducible factor of ``candidate`` (a polynomial vanishing at ``node``) that vanishes
    at ``node``: its minimal polynomial."""
    factors = irreducible_factors(candidate)
    return vanishing_factor(factors, lambda prec: arb_of(node, prec),
                            lambda f: sign(_evaluate(f, node)) == 0)


def _evaluate(f: Poly, x: Real) -> Real:
    """``f(x)`` as an exact number (Horner)."""
    out: Real = mpq(0)
    for c in reversed(f):
        out = add(mul(out, x), mpq(c))
    return out
