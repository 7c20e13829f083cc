"""The one module over python-flint's exact fields and integer polynomials.

Everything :mod:`kverify.numbers` asks of FLINT beyond ``arb`` balls and ``fmpz`` factoring goes
through here, with python-flint's API and never its printed output:

* **Exact fields.** FLINT's field of real algebraic numbers (``qqbar``: minimal polynomial plus
  isolating ball) and its Calcium field (``ca``) are reached through python-flint 0.9.0's
  experimental module ``flint.types._gr`` (the version is pinned in ``pyproject.toml``). It ships
  no type stubs, so :class:`Field` and :class:`FieldElement` state the part of it kverify uses.
* **Minimal polynomials.** python-flint 0.9.0 exposes no accessor for the polynomial of a
  ``qqbar`` element (only its printed form ``Root a = ... of ...``), so minimal polynomials are
  computed with the typed polynomial API: composed polynomials by resultants
  (``fmpz_mpoly.resultant``), their irreducible factors (``fmpz_poly.factor``), and the factor
  that vanishes at the number chosen by rigorous ``arb`` balls, with an exact zero test as the
  last word (:func:`vanishing_factor`).

A polynomial is a tuple of integer coefficients ``(c0, c1, ..., cd)``, lowest degree first.

Examples
--------
>>> composed((-2, 0, 1), (-3, 0, 1), "add")      # sqrt(2) + sqrt(3) is a root
(1, 0, -10, 0, 1)
>>> irreducible_factors((-2, 1, 2, -1))          # (t - 2)(1 - t^2) up to sign
[(-2, 1), (-1, 1), (1, 1)]
>>> exact_sign(qqbar_field()(3).sqrt() - qqbar_field()(2))
-1
"""

from __future__ import annotations

import importlib
from math import gcd
from typing import Callable, Protocol, Sequence

import flint
from gmpy2 import mpq

__all__ = ["Field", "FieldElement", "Poly", "qqbar_field", "ca_field", "exact_leaf", "exact_sign",
           "rational_polynomial", "quadratic_polynomial", "negated", "squared_argument",
           "composed", "irreducible_factors", "vanishing_factor", "BALL_PRECISIONS",
           "square_free_split"]

Poly = tuple[int, ...]
"""Integer coefficients ``(c0, ..., cd)`` of a polynomial, lowest degree first."""


class FieldElement(Protocol):
    """An element of one of FLINT's exact real fields (``qqbar`` or ``ca``), as python-flint's
    ``flint.types._gr.gr`` offers it."""

    def __add__(self, other: FieldElement, /) -> FieldElement: ...

    def __sub__(self, other: FieldElement, /) -> FieldElement: ...

    def __mul__(self, other: FieldElement, /) -> FieldElement: ...

    def __truediv__(self, other: FieldElement, /) -> FieldElement: ...

    def __neg__(self) -> FieldElement: ...

    def sqrt(self) -> FieldElement: ...

    def is_zero(self) -> bool | None: ...


class Field(Protocol):
    """A context of ``flint.types._gr`` (``gr_real_qqbar_ctx`` or ``gr_real_ca_ctx``)."""

    def __call__(self, value: int | flint.fmpq | FieldElement, /) -> FieldElement: ...

    def gt(self, a: FieldElement, b: FieldElement, /) -> bool: ...

    def zero(self) -> FieldElement: ...


_FIELDS: dict[str, Field] = {}


def _field(name: str) -> Field:
    field = _FIELDS.get(name)
    if field is None:
        module = importlib.import_module("flint.types._gr")    # experimental, no stubs
        field = getattr(module, name).new()
        _FIELDS[name] = field
    assert field is not None
    return field


def qqbar_field() -> Field:
    """FLINT's field of real algebraic numbers (exact; made once)."""
    return _field("gr_real_qqbar_ctx")


def ca_field() -> Field:
    """FLINT's Calcium field of real numbers (exact zero tests that answer yes with a proof)."""
    return _field("gr_real_ca_ctx")


def exact_leaf(field: Field, x: mpq) -> FieldElement:
    """The rational ``x`` as an element of ``field``."""
    return field(flint.fmpq(int(x.numerator), int(x.denominator)))


def exact_sign(q: FieldElement) -> int:
    """The sign of a ``qqbar`` element (exact)."""
    if q.is_zero():
        return 0
    field = qqbar_field()
    return 1 if field.gt(q, field.zero()) else -1


def square_free_split(n: int) -> tuple[int, int]:
    """``(s, f)`` with ``n = s**2 f`` and ``f`` square-free, for a positive integer ``n``
    (by ``fmpz.factor``).

    Examples
    --------
    >>> square_free_split(72), square_free_split(7), square_free_split(1)
    ((6, 2), (1, 7), (1, 1))
    """
    square, free = 1, 1
    for p, e in flint.fmpz(n).factor():
        square *= int(p) ** (e // 2)
        if e % 2:
            free *= int(p)
    return square, free


# -- integer polynomials ------------------------------------------------------------------------
def _primitive(cs: Sequence[int]) -> Poly:
    """``cs`` without trailing zeros, divided by its content, leading coefficient positive."""
    out = list(cs)
    while len(out) > 1 and out[-1] == 0:
        out.pop()
    g = gcd(*out) or 1
    if out[-1] < 0:
        g = -g
    return tuple(c // g for c in out)


def rational_polynomial(r: mpq) -> Poly:
    """``den * t - num``: the minimal polynomial of the rational ``num / den``.

    Examples
    --------
    >>> rational_polynomial(mpq(-3, 4))
    (3, 4)
    """
    return (-int(r.numerator), int(r.denominator))


def quadratic_polynomial(a: mpq, b: mpq, d: int) -> Poly:
    """``(t - a)^2 - b^2 d`` made primitive: the minimal polynomial of ``a + b sqrt(d)``
    (``b != 0``, ``d`` square-free > 1).

    Examples
    --------
    >>> quadratic_polynomial(mpq(1, 2), mpq(1), 3)   # 1/2 + sqrt(3)
    (-11, -4, 4)
    """
    cs = [a * a - b * b * d, -2 * a, mpq(1)]
    den = 1
    for c in cs:
        den = den * int(c.denominator) // gcd(den, int(c.denominator))
    return _primitive([int(c * den) for c in cs])


def negated(p: Poly) -> Poly:
    """``p(-t)`` (its roots negated), primitive."""
    return _primitive([-c if i % 2 else c for i, c in enumerate(p)])


def squared_argument(p: Poly) -> Poly:
    """``p(t^2)``: its roots are the square roots (both signs) of the roots of ``p``."""
    out = [0] * (2 * len(p) - 1)
    for i, c in enumerate(p):
        out[2 * i] = c
    return tuple(out)


_MPOLY = flint.fmpz_mpoly_ctx.get(("y", "t"))


def _in(p: Poly, v: flint.fmpz_mpoly) -> flint.fmpz_mpoly:
    """``p(v)`` for a bivariate ``v`` (Horner)."""
    out = _MPOLY.constant(0)
    for c in reversed(p):
        out = out * v + c
    return out


def _homogenised(p: Poly, first: flint.fmpz_mpoly, second: flint.fmpz_mpoly) -> flint.fmpz_mpoly:
    """``sum c_i first^i second^(d - i)`` (``d`` the degree of ``p``)."""
    d = len(p) - 1
    out = _MPOLY.constant(0)
    for i, c in enumerate(p):
        if c:
            out = out + c * first ** i * second ** (d - i)
    return out


def composed(p: Poly, q: Poly, op: str) -> Poly:
    """A nonzero polynomial vanishing at ``a op b`` for every root ``a`` of ``p`` and ``b`` of ``q``
    (``op`` one of ``add sub mul div``; for ``div`` no root of ``q`` is zero).

    ``Res_y(p(y), r(y, t))`` with ``r`` the polynomial whose root in ``y`` is ``a`` exactly when
    ``t = a op b``: ``q(t - y)``, ``q(y - t)``, ``sum q_i t^i y^(d-i)``, ``sum q_i y^i t^(d-i)``.
    """
    y, t = _MPOLY.gens()
    if op == "add":
        r = _in(q, t - y)
    elif op == "sub":
        r = _in(q, y - t)
    elif op == "mul":
        r = _homogenised(q, t, y)
    elif op == "div":
        r = _homogenised(q, y, t)
    else:
        raise ValueError(f"no composed polynomial for {op!r}")
    res = _in(p, y).resultant(r, "y")
    terms = {int(e[1]): int(c) for e, c in zip(res.monoms(), res.coeffs())}
    return _primitive([terms.get(i, 0) for i in range(max(terms) + 1)])


def irreducible_factors(p: Poly) -> list[Poly]:
    """The distinct irreducible factors of ``p`` over the integers, each primitive with a
    positive leading coefficient, sorted."""
    _, factors = flint.fmpz_poly(list(p)).factor()
    return sorted(_primitive([int(c) for c in f.coeffs()]) for f, _ in factors)


BALL_PRECISIONS = (64, 256, 1024, 4096, 16384)
"""The precisions :func:`vanishing_factor` tries before it asks for an exact zero test."""


def vanishing_factor(factors: Sequence[Poly], ball: Callable[[int], flint.arb],
                     is_root: Callable[[Poly], bool]) -> Poly:
    """The one factor that vanishes at a number ``x``, among distinct irreducible ``factors``
    of a polynomial that has ``x`` as a root.

    ``ball(prec)`` is a rigorous ball around ``x`` at ``prec`` bits; a factor whose value on the
    ball excludes zero is not the one (a proof). Distinct irreducible polynomials share no root,
    so exactly one factor vanishes at ``x``: once one is left it is the answer. If several are
    still left at the last precision of :data:`BALL_PRECISIONS`, ``is_root`` (an exact zero
    test) decides among them. A bounded loop.

    Examples
    --------
    >>> two = lambda prec: flint.arb(2).sqrt()
    >>> vanishing_factor([(-3, 0, 1), (-2, 0, 1)], two, lambda f: False)
    (-2, 0, 1)
    """
    left = list(factors)
    for prec in BALL_PRECISIONS:
        if len(left) == 1:
            return left[0]
        b = ball(prec)
        old = flint.ctx.prec
        flint.ctx.prec = prec
        try:
            left = [f for f in left if flint.fmpz_poly(list(f))(b).contains(0)]
        finally:
            flint.ctx.prec = old
    if len(left) == 1:
        return left[0]
    roots = [f for f in left if is_root(f)]
    if len(roots) != 1:
        raise ArithmeticError(f"{len(roots)} irreducible factors vanish at one number")
    return roots[0]
