"""Exact arithmetic in an explicit tower of square roots (issue 17).

A number built from rationals with ``+ - * /`` and square roots lives in a ring
``Q[t_1, ..., t_k] / (t_i^2 - alpha_i)`` in which every ``alpha_i`` is an element over the
generators before ``t_i`` and ``t_i`` stands for the positive square root of the value of
``alpha_i``. An element is a dictionary ``{monomial: rational}`` over square-free monomials
(sorted tuples of generator numbers); the product reduces ``t_i^2`` to ``alpha_i``. The
relations form a Groebner basis (the leading terms ``t_i^2`` are pairwise coprime and
``alpha_i`` involves only earlier generators), so the normal form is well defined, and
evaluation at the square roots is a ring homomorphism: **every identity computed here holds for
the values** (the ring need not be a field: two generators may happen to have values in one
field; nothing below assumes otherwise).

* **Sign by recursive squaring.** With ``g`` the last generator of ``x = a + b t_g`` (``a``,
  ``b`` over earlier generators): ``sign(x)`` is ``sign(a)`` when ``b = 0``, ``sign(b)`` when
  ``a = 0``, their common sign when they agree, and else ``sign(a) * sign(a^2 - b^2 alpha_g)``
  (``|a|`` against ``|b| t_g``). Each sub-sign is first tried on a rigorous ``arb`` ball; the
  recursion ends at rationals. A proof, no tolerance.
* **Division** by ``y = a + b t_g`` multiplies by ``a - b t_g`` and divides by the norm
  ``a^2 - b^2 alpha_g`` (over earlier generators, recursively). If some norm is the zero
  element (possible when the ring is not a field) the element is not representable and the
  caller falls back to its old method.
* **Minimal polynomial.** ``1, x, x^2, ...`` are vectors over the ``2^k`` monomials; the first
  linear dependency is a rational polynomial vanishing at ``x`` (a multiple of its minimal
  polynomial); its vanishing irreducible factor is the minimal polynomial (chosen as
  :mod:`kverify.numbers.algebraic` always does).

Generators are shared through one registry keyed by the radicand's normal form, so the same
square root built twice is one generator, and a square root that is already an element of the
ring (``sqrt(alpha_g - 2 t_g + 1) = t_g - 1``: a distance less exactly 1) is that element
(:func:`_root_in_ring`, verified by squaring), not a new generator. Everything is bounded: at most :data:`MAX_GENS`
generators below one number, :data:`MAX_TERMS` terms per element, :data:`MAX_REGISTRY`
generators in the registry (then it starts afresh; cached elements carry its generation).
``KVERIFY_LEGACY=tower`` (or ``engine``) turns this module off.

Examples
--------
>>> from kverify.numbers.algebraic import sqrt
>>> from kverify.numbers.rational import Q
>>> x = sqrt(3 + 2 * sqrt(Q(2))) - 1 - sqrt(Q(2))       # sqrt(3 + 2 sqrt 2) = 1 + sqrt 2
>>> tower_sign(x), tower_sign(sqrt(Q(2)) + sqrt(Q(3)) - sqrt(10 - sqrt(Q(2))))
(0, 1)
>>> tower_annihilator(sqrt(Q(2)) + sqrt(Q(3)))
(1, 0, -10, 0, 1)
"""

from __future__ import annotations

from math import gcd
from typing import Any, Optional, cast

import flint
from gmpy2 import lcm as _lcm
from gmpy2 import mpq
from gmpy2 import mpz as _mpz

__all__ = ["element_of", "support_size", "tower_sign", "tower_annihilator", "quadratic_relation",
           "MAX_GENS", "MAX_TERMS", "MAX_REGISTRY", "STATS"]

MAX_GENS = 6
"""At most this many generators below one number (elements of at most 2**6 terms)."""

MAX_MINPOLY_GENS = 6
"""The polynomial of :func:`tower_annihilator` is built below at most 6 generators (degree 64)."""

MAX_TERMS = 64
"""Elements with more terms are not represented."""

MAX_REGISTRY = 1 << 12
"""The registry starts afresh after this many generators (memory stays bounded)."""

MAX_NODES = 5000
"""Expressions with more distinct nodes (through canonical-value nodes) are not converted."""

STATS = {"sign": 0, "fail": 0, "minpoly": 0, "ball": 0, "relation": 0, "no-relation-mod-p": 0}

_MPQ = type(mpq(0))
_ZERO = mpq(0)
_ONE = mpq(1)

Monomial = tuple[int, ...]
Elem = dict[Monomial, mpq]

# -- the registry of generators -------------------------------------------------------------------
_GEN_KEY: dict[tuple[tuple[Monomial, mpq], ...], int] = {}          # radicand normal form -> generator number
_RADICAND: list[Elem] = []               # generator number -> alpha
_SUPPORT: list[frozenset[int]] = []      # generator number -> all generators below it (itself too)
_BALL: list[dict[int, flint.arb]] = []   # generator number -> {prec: ball of its value}
_PROD: dict[tuple[Monomial, Monomial], Elem] = {}
_PROD_INT: dict[tuple[Monomial, Monomial], tuple[list[tuple[Monomial, Any]], Any]] = {}
_GENERATION = [0]


class _Fail(Exception):
    """The number is not representable within the bounds (the caller uses its old method)."""


def _reset() -> None:
    _GEN_KEY.clear()
    _RADICAND.clear()
    _SUPPORT.clear()
    _BALL.clear()
    _PROD.clear()
    _PROD_INT.clear()
    _PROD_MOD.clear()               # (defined with the quadratic relations below)
    _RADICAND_MOD.clear()
    _GENERATION[0] += 1


def _support(e: Elem) -> frozenset[int]:
    out: set[int] = set()
    for m in e:
        for g in m:
            out |= _SUPPORT[g]
    return frozenset(out)


def support_size(e: Elem) -> int:
    """The number of generators ``e`` lies over (its degree is at most ``2**support_size``).

    >>> from kverify.numbers.algebraic import sqrt
    >>> from kverify.numbers.rational import Q
    >>> support_size(element_of(sqrt(Q(2)) + sqrt(Q(3)))), support_size(element_of(Q(5)))
    (2, 0)
    """
    return len(_support(e))


def _generator(alpha: Elem) -> int:
    """The generator ``sqrt(alpha)`` (``alpha`` a non-rational element, or a rational
    non-square), registered once per normal form of ``alpha``; ``alpha > 0`` is checked."""
    key = tuple(sorted(alpha.items()))
    g = _GEN_KEY.get(key)
    if g is not None:
        return g
    if _sign(alpha) <= 0:
        raise _Fail("square root of a number that is not positive")
    if len(_RADICAND) >= MAX_REGISTRY:
        raise _Fail("registry full")            # elements of this generation stay valid
    g = len(_RADICAND)
    _RADICAND.append(dict(alpha))
    sup = set(_support(alpha))
    sup.add(g)
    if len(sup) > MAX_GENS:
        _RADICAND.pop()
        raise _Fail("too many generators")
    _SUPPORT.append(frozenset(sup))
    _BALL.append({})
    _GEN_KEY[key] = g
    return g


# -- ring arithmetic ------------------------------------------------------------------------------
def _add(p: Elem, q: Elem, s: int = 1) -> Elem:
    out = dict(p)
    for m, c in q.items():
        v = out.get(m, _ZERO) + c if s > 0 else out.get(m, _ZERO) - c
        if v:
            out[m] = v
        else:
            out.pop(m, None)
    return out


def _scale(p: Elem, c: mpq) -> Elem:
    return {m: v * c for m, v in p.items()} if c else {}


def _mono_product(m1: Monomial, m2: Monomial) -> Elem:
    """``m1 * m2`` in normal form (cached)."""
    key = (m1, m2) if m1 <= m2 else (m2, m1)
    hit = _PROD.get(key)
    if hit is not None:
        return hit
    s1, s2 = set(m1), set(m2)
    common = s1 & s2
    out: Elem = {tuple(sorted(s1 ^ s2)): _ONE}
    for g in sorted(common, reverse=True):
        out = _mul(out, _RADICAND[g])
    _PROD[key] = out
    return out


def _integral(e: Elem) -> tuple[list[tuple[Monomial, Any]], Any]:
    """``e`` as integer numerators over one common denominator ``(terms, den)``."""
    den = _mpz(1)
    for c in e.values():
        den = _lcm(den, c.denominator)
    return [(m, c.numerator * (den // c.denominator)) for m, c in e.items()], den


def _mono_integral(m1: Monomial, m2: Monomial) -> tuple[list[tuple[Monomial, Any]], Any]:
    key = (m1, m2) if m1 <= m2 else (m2, m1)
    hit = _PROD_INT.get(key)
    if hit is None:
        hit = _integral(_mono_product(m1, m2))
        _PROD_INT[key] = hit
    return hit


def _mul(p: Elem, q: Elem) -> Elem:
    """``p * q`` in normal form. The products are summed as integers (numerators over the
    common denominators of ``p``, ``q`` and each reduced monomial product) and divided once per
    output term: rational arithmetic would take a gcd of big numbers at every step."""
    if not p or not q:
        return {}
    pi, dp = _integral(p)
    qi, dq = _integral(q)
    plain: dict[Monomial, Any] = {}
    groups: dict[Any, dict[Monomial, Any]] = {}
    for m1, a1 in pi:
        s1 = set(m1)
        for m2, a2 in qi:
            a = a1 * a2
            if s1.isdisjoint(m2):
                m = tuple(sorted(m1 + m2))
                plain[m] = plain.get(m, 0) + a
                continue
            terms, dc = _mono_integral(m1, m2)
            acc = groups.get(dc)
            if acc is None:
                acc = groups[dc] = {}
            for m, c3 in terms:
                acc[m] = acc.get(m, 0) + a * c3
    den = dp * dq
    out: Elem = {m: mpq(v, den) for m, v in plain.items() if v}
    for dc, acc in groups.items():
        d = den * dc
        for m, v in acc.items():
            if v:
                w = out.get(m, _ZERO) + mpq(v, d)
                if w:
                    out[m] = w
                else:
                    out.pop(m, None)
    if len(out) > MAX_TERMS:
        raise _Fail("too many terms")
    return out


def _split(e: Elem, g: int) -> tuple[Elem, Elem]:
    """``(a, b)`` with ``e = a + b t_g``."""
    a: Elem = {}
    b: Elem = {}
    for m, c in e.items():
        if g in m:
            b[tuple(h for h in m if h != g)] = c
        else:
            a[m] = c
    return a, b


def _top(e: Elem) -> int:
    return max(g for m in e for g in m)


def _inverse(e: Elem) -> Elem:
    if not e:
        raise ZeroDivisionError("division by an exact zero")
    if len(e) == 1 and () in e:
        return {(): 1 / e[()]}
    g = _top(e)
    a, b = _split(e, g)
    norm = _add(_mul(a, a), _mul(_mul(b, b), _RADICAND[g]), -1)
    if not norm:
        raise _Fail("a zero divisor (the ring is not a field here)")
    inv = _inverse(norm)
    conj = _add(a, _mul(b, {(g,): _ONE}), -1)
    return _mul(conj, inv)


# -- balls and signs ------------------------------------------------------------------------------
def _gen_ball(g: int, prec: int) -> flint.arb:
    cache = _BALL[g]
    ball = cache.get(prec)
    if ball is None:
        ball = _ball(_RADICAND[g], prec).sqrt()
        cache[prec] = ball
    return ball


def _ball(e: Elem, prec: int) -> flint.arb:
    old = flint.ctx.prec
    flint.ctx.prec = prec
    try:
        out = flint.arb(0)
        for m, c in e.items():
            term = flint.arb(flint.fmpq(int(c.numerator), int(c.denominator)))
            for g in m:
                term = term * _gen_ball(g, prec)
            out = out + term
        return out
    finally:
        flint.ctx.prec = old


def _sign(e: Elem) -> int:
    """The exact sign of the value of ``e`` (recursive squaring, balls first)."""
    if not e:
        return 0
    if len(e) == 1 and () in e:
        c = e[()]
        return 1 if c > 0 else -1
    ball = _ball(e, 64)
    if ball > 0:
        return 1
    if ball < 0:
        return -1
    STATS["ball"] += 1
    g = _top(e)
    a, b = _split(e, g)
    sb = _sign(b)
    if sb == 0:                 # cannot happen for a normal form with g in it; kept for safety
        return _sign(a)
    sa = _sign(a)
    if sa == 0 or sa == sb:
        return sb if sa == 0 else sa
    return sa * _sign(_add(_mul(a, a), _mul(_mul(b, b), _RADICAND[g]), -1))


# -- from expression DAGs -------------------------------------------------------------------------
def _leaf(v: object) -> Elem:
    assert isinstance(v, _MPQ)
    return {(): v} if v else {}


def _sqrt_rational(v: mpq) -> Elem:
    from .rational import rational_sqrt

    r = rational_sqrt(v)
    if r is not None:
        return {(): r} if r else {}
    # sqrt(p/q) = sqrt(p q) / q; the radicand p q is kept as it is (no factoring needed)
    den = int(v.denominator)
    return {(_generator({(): mpq(int(v.numerator) * den)}),): mpq(1, den)}


def _candidate_roots(e: Elem, depth: int) -> list[Elem]:
    """Elements ``s`` over the generators of ``e`` that may satisfy ``s^2 = e`` (unverified):
    for ``e = a + b t_g`` (``g`` its last generator) ``s = u + v t_g`` with
    ``u^2 = (a +- n) / 2``, ``n^2 = a^2 - b^2 alpha_g`` and ``v = b / (2 u)``, found recursively
    over the earlier generators; a rational needs a rational square root."""
    if not e:
        return [{}]
    if len(e) == 1 and () in e:
        from .rational import rational_sqrt

        r = rational_sqrt(e[()]) if e[()] > 0 else None
        return [] if r is None else [{(): r}]
    if depth > MAX_GENS:
        return []
    g = _top(e)
    a, b = _split(e, g)
    out: list[Elem] = []
    norm = _add(_mul(a, a), _mul(_mul(b, b), _RADICAND[g]), -1)
    for n in _candidate_roots(norm, depth + 1):
        for sn in (1, -1):
            half = _scale(_add(a, n, sn), mpq(1, 2))
            for u in _candidate_roots(half, depth + 1):
                if not u:
                    continue
                try:
                    v = _mul(b, _inverse(_scale(u, mpq(2))))
                except (_Fail, ZeroDivisionError):
                    continue
                out.append(_add(u, _mul(v, {(g,): _ONE})))
            if not n:
                break
        if out:
            break
    return out


def _root_in_ring(alpha: Elem) -> Elem | None:
    """The positive square root of ``alpha`` as an element over its own generators, when there
    is one (denesting: ``sqrt(alpha_13 - 2 t_13 + 1) = t_13 - 1``), else None. Every candidate
    is verified: ``s^2 = alpha`` in the ring and ``s > 0`` (so the value is the square root)."""
    try:
        for s in _candidate_roots(alpha, 0):
            if _add(_mul(s, s), alpha, -1):
                continue
            sg = _sign(s)
            if sg != 0:
                return s if sg > 0 else _scale(s, mpq(-1))
    except (_Fail, ZeroDivisionError):
        return None
    return None


def element_of(x: object) -> Optional[Elem]:
    """The tower element of an exact real (``mpq`` or ``Alg``), or None when it is not
    representable within the bounds. Cached on every node (``_tw``)."""
    if isinstance(x, _MPQ):
        return _leaf(x)
    if len(_RADICAND) >= MAX_REGISTRY:
        _reset()
    if len(_PROD) > 1 << 16:
        _PROD.clear()
        _PROD_INT.clear()
    gen = _GENERATION[0]
    cached = x._tw  # type: ignore[attr-defined]
    if cached is not None and cached[0] == gen:
        return cast(Optional[Elem], cached[1])
    order = _post_order(x, gen)
    if order is None:
        return None
    for node in order:
        try:
            node._tw = (gen, _node_element(node))
        except (_Fail, ZeroDivisionError):
            STATS["fail"] += 1
            node._tw = (gen, None)  # remembered on the node that failed (its parents fail in turn)
            return None
    return cast(Optional[Elem], x._tw[1])  # type: ignore[attr-defined]


def _post_order(x: object, gen: int) -> list[Any] | None:
    order: list[Any] = []
    seen: set[int] = set()
    stack: list[tuple[object, bool]] = [(x, False)]
    while stack:
        node, expanded = stack.pop()
        if expanded:
            order.append(node)
            continue
        if id(node) in seen:
            continue
        seen.add(id(node))
        cached = node._tw  # type: ignore[attr-defined]
        if cached is not None and cached[0] == gen:
            if cached[1] is None:
                return None
            continue
        if len(seen) > MAX_NODES:
            return None
        stack.append((node, True))
        for child in (node.b, node.a):  # type: ignore[attr-defined]
            if child is not None and not isinstance(child, _MPQ) and id(child) not in seen:
                stack.append((child, False))
    return order


def _val(v: object) -> Elem:
    if isinstance(v, _MPQ):
        return _leaf(v)
    e = cast(Optional[Elem], v._tw[1])  # type: ignore[attr-defined]
    if e is None:
        raise _Fail("a child is not representable")
    return e


def _node_element(node: Any) -> Elem:  # an Alg (this module cannot import algebraic)
    op = node.op
    if op == "qq":
        return _val(node.a)
    if op == "q2":
        e = _leaf(node.a)
        return _add(e, {(_generator({(): mpq(node.d)}),): node.b})
    a = _val(node.a)
    if op == "neg":
        return {m: -c for m, c in a.items()}
    if op == "sqrt":
        if not a or (len(a) == 1 and () in a):
            return _sqrt_rational(a.get((), _ZERO))
        root = _root_in_ring(a)
        return root if root is not None else {(_generator(a),): _ONE}
    b = _val(node.b)
    if op == "add":
        return _add(a, b)
    if op == "sub":
        return _add(a, b, -1)
    if op == "mul":
        return _mul(a, b)
    if op == "div":
        return _mul(a, _inverse(b))
    raise _Fail(f"unknown operation {op!r}")


def tower_sign(x: object) -> Optional[int]:
    """The exact sign of ``x`` by recursive squaring in the tower, or None (not representable)."""
    e = element_of(x)
    if e is None:
        return None
    try:
        s = _sign(e)
    except _Fail:
        STATS["fail"] += 1
        return None
    STATS["sign"] += 1
    return s


def _conjugate(e: Elem, g: int) -> Elem:
    """``e`` with ``t_g -> -t_g`` (an automorphism of the ring over the generators up to ``g``
    when ``g`` is the last of them)."""
    return {m: -c if g in m else c for m, c in e.items()}


def _char_poly(e: Elem) -> list[mpq]:
    """Rational coefficients (lowest degree first, monic) of a polynomial vanishing at ``e``:
    ``T - e`` multiplied by its conjugate over the last generator present, until no generator
    is left (the norm down the tower; degree ``2^j`` for ``j`` eliminations)."""
    poly: list[Elem] = [_scale(e, mpq(-1)), {(): _ONE}]
    while True:
        present = [g for c in poly for m in c for g in m]
        if not present:
            return [c.get((), _ZERO) for c in poly]
        g = max(present)
        conj = [_conjugate(c, g) for c in poly]
        out: list[Elem] = [{} for _ in range(2 * len(poly) - 1)]
        for i, c1 in enumerate(poly):
            if not c1:
                continue
            for j, c2 in enumerate(conj):
                if c2:
                    out[i + j] = _add(out[i + j], _mul(c1, c2))
        poly = out


def tower_annihilator(x: object) -> Optional[tuple[int, ...]]:
    """A primitive integer polynomial (lowest degree first, positive leading coefficient) that
    vanishes at ``x``: the norm of ``T - x`` down the tower (:func:`_char_poly`), of degree at
    most ``2^k``; None when ``x`` is not representable (then the
    caller computes the minimal polynomial as before). Its irreducible factor that vanishes at
    ``x`` is the minimal polynomial (:func:`kverify.numbers.algebraic.minimal_polynomial`)."""
    e = element_of(x)
    if e is None:
        return None
    if len(_support(e)) > MAX_MINPOLY_GENS:
        return None
    try:
        dep = _char_poly(e)
    except _Fail:
        return None
    den = 1
    for c in dep:
        den = den * int(c.denominator) // gcd(den, int(c.denominator))
    out = [int(c * den) for c in dep]
    g = gcd(*out) or 1
    if out[-1] < 0:
        g = -g
    STATS["minpoly"] += 1
    return tuple(c // g for c in out)


# -- quadratic relations (issue 14: the degree test of kverify.engine.exact.compact) ----------------
_P = (1 << 61) - 1
"""The prime of the modular filter of :func:`quadratic_relation` (a Mersenne prime)."""

_PROD_MOD: dict[tuple[Monomial, Monomial], list[tuple[Monomial, int]]] = {}


def _residue(c: mpq) -> int:
    """``c`` modulo :data:`_P` (``c``'s denominator prime to it, else :class:`_Fail`)."""
    den = int(c.denominator) % _P
    if not den:
        raise _Fail("a denominator divisible by the filter's prime")
    return int(c.numerator) * pow(den, -1, _P) % _P


_RADICAND_MOD: dict[int, list[tuple[Monomial, int]]] = {}


def _radicand_mod(g: int) -> list[tuple[Monomial, int]]:
    hit = _RADICAND_MOD.get(g)
    if hit is None:
        hit = _RADICAND_MOD[g] = [(m, _residue(c)) for m, c in _RADICAND[g].items()]
    return hit


def _mono_product_mod(m1: Monomial, m2: Monomial) -> list[tuple[Monomial, int]]:
    """``m1 * m2`` in normal form modulo :data:`_P`, reduced with the radicands' residues
    (never the rational product: its coefficients grow with every radicand)."""
    key = (m1, m2) if m1 <= m2 else (m2, m1)
    hit = _PROD_MOD.get(key)
    if hit is None:
        common = set(m1) & set(m2)
        out: dict[Monomial, int] = {tuple(sorted(set(m1) ^ set(m2))): 1}
        for g in sorted(common, reverse=True):
            out = _mul_mod(out, dict(_radicand_mod(g)))
        hit = list(out.items())
        if len(_PROD_MOD) > 1 << 16:
            _PROD_MOD.clear()
        _PROD_MOD[key] = hit
    return hit


def _mul_mod(p: dict[Monomial, int], q: dict[Monomial, int]) -> dict[Monomial, int]:
    """``p * q`` in the ring modulo :data:`_P` (elements given by their residues)."""
    out: dict[Monomial, int] = {}
    for m1, a1 in p.items():
        s1 = set(m1)
        for m2, a2 in q.items():
            a = a1 * a2
            if s1.isdisjoint(m2):
                m = tuple(sorted(m1 + m2))
                out[m] = (out.get(m, 0) + a) % _P
                continue
            for m, c in _mono_product_mod(m1, m2):
                out[m] = (out.get(m, 0) + a * c) % _P
    return {m: c for m, c in out.items() if c}


def _square_mod(e: dict[Monomial, int]) -> dict[Monomial, int]:
    """``e^2`` in the ring reduced modulo :data:`_P` (``e`` given by its residues)."""
    out: dict[Monomial, int] = {}
    items = list(e.items())
    for i, (m1, a1) in enumerate(items):
        for m2, a2 in items[i:]:
            a = a1 * a2 if m1 == m2 else 2 * a1 * a2
            if set(m1).isdisjoint(m2):
                m = tuple(sorted(m1 + m2))
                out[m] = (out.get(m, 0) + a) % _P
                continue
            for m, c in _mono_product_mod(m1, m2):
                out[m] = (out.get(m, 0) + a * c) % _P
    return out


def _no_relation_mod_p(e: Elem) -> bool:
    """True when ``1, e, e^2`` are proven linearly independent over Q in the ring: they are
    independent modulo the prime :data:`_P` (a rational relation, scaled to be primitive at
    ``_P``, would reduce to a nonzero relation modulo ``_P``: with ``e``'s non-constant part
    nonzero modulo ``_P`` its ``e^2`` coefficient is a unit, so ``e^2 = a e + b`` there).
    False proves nothing (the exact test decides)."""
    try:
        r = {m: _residue(c) for m, c in e.items()}
        sq = _square_mod(r)
    except _Fail:
        return False
    pivot = next((m for m, c in r.items() if m != () and c), None)
    if pivot is None:
        return False
    a = sq.get(pivot, 0) * pow(r[pivot], -1, _P) % _P
    for m in set(r) | set(sq):
        if m != () and (sq.get(m, 0) - a * r.get(m, 0)) % _P:
            return True
    return False


def quadratic_relation(e: Elem) -> Optional[tuple[mpq, mpq]]:
    """Rationals ``(a, b)`` with ``e^2 = a e + b`` in the ring (then the value ``x`` of ``e``
    is a root of ``T^2 - a T - b``: evaluation is a ring homomorphism), or None when there is
    no such identity in the ring (``(c, 0)`` for a constant ``c``).

    None does not prove that ``x`` has degree more than 2: when two generators' values lie in
    one field (the ring is not a field) a quadratic ``x`` may have no quadratic identity in the
    ring. First a filter modulo a prime rules the identity out (the common case, one product
    of small integers); else the exact product decides.

    Examples
    --------
    >>> from kverify.numbers.algebraic import sqrt
    >>> from kverify.numbers.rational import Q
    >>> quadratic_relation(element_of(2 * sqrt(3 + 2 * sqrt(Q(2))) - sqrt(Q(2))))   # 2 + sqrt 2
    (mpq(4,1), mpq(-2,1))
    >>> quadratic_relation(element_of(sqrt(Q(2)) + sqrt(Q(3)))) is None
    True
    """
    if not e or (len(e) == 1 and () in e):
        return e.get((), _ZERO), _ZERO
    if _no_relation_mod_p(e):
        STATS["no-relation-mod-p"] += 1
        return None
    try:
        sq = _mul(e, e)
    except _Fail:
        return None
    pivot = next(m for m in e if m != ())
    a = sq.get(pivot, _ZERO) / e[pivot]
    for m in set(e) | set(sq):
        if m != () and sq.get(m, _ZERO) - a * e.get(m, _ZERO):
            return None
    STATS["relation"] += 1
    return a, sq.get((), _ZERO) - a * e.get((), _ZERO)
