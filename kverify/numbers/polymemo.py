"""Memoized exact signs of polynomial expressions in canonical atoms (issue 17).

A sign that the 64-bit ball cannot decide (usually an exact zero: a robot on a circle) costs
a Calcium zero test. In a run the same geometric fact is asked again and again, each time in
another local frame: ``|s(P - me) - s(F - me)|^2 - s^2 rho^2`` for the same global ``P``, ``F``.
Expanded as a polynomial in its *atoms* (canonical-value nodes ``qq`` and other non-polynomial
nodes by identity, ``sqrt(d)`` of a ``q2`` number by ``d`` with ``sqrt(d)^2 = d``) with rational
coefficients, the frame's translation cancels exactly and its scale becomes a rational factor.

* If the expansion is the zero polynomial, the number is 0 (an identity in indeterminates
  holds for every value of them: a proof, no numerics).
* Otherwise the polynomial divided by its leading coefficient ``c`` is a canonical key; the
  number is ``c`` times the key's value, so ``sign(x) = sign(c) * sign(key)``. The key's sign is
  decided once (by the caller's exact method) and remembered.

Atoms are identified by object identity; every memo entry keeps references to its atoms, so an
identity is never reused while the entry lives. Expansions are bounded (:data:`MAX_NODES`,
:data:`MAX_TERMS`); beyond them the caller decides as before.

Examples
--------
>>> from kverify.numbers.algebraic import canonical, sqrt, sign
>>> from kverify.numbers.rational import Q
>>> p = canonical(sqrt(Q(2)) + sqrt(Q(3)))
>>> me = canonical(sqrt(Q(5)) + 1)
>>> x = (3 * (p - me)) * (3 * (p - me)) - 9 * (p * p - 2 * p * me + me * me)
>>> expand(x)
{}
"""

from __future__ import annotations

from typing import Protocol, cast

from gmpy2 import mpq

__all__ = ["expand", "memo_sign", "remember", "MAX_NODES", "MAX_TERMS", "STATS"]

MAX_NODES = 400
"""Expressions with more nodes (above their atoms) are not expanded."""

MAX_TERMS = 256
"""Expansion stops when a polynomial gets more terms."""

STATS = {"identity": 0, "hit": 0, "miss": 0, "skip": 0}

_MPQ = type(mpq(0))
class Node(Protocol):
    """What the expansion reads of an expression node (a :class:`kverify.numbers.algebraic.Alg`;
    this module cannot import it: the kernel imports this one)."""

    @property
    def op(self) -> str: ...

    @property
    def a(self) -> object: ...

    @property
    def b(self) -> object: ...

    @property
    def d(self) -> int: ...


AtomKey = tuple[str, int]
"""An atom of an expansion: ``("s", d)`` for ``sqrt(d)``, ``("a", id(node))`` for a node."""

Monomial = tuple[tuple[AtomKey, int], ...]
"""A product of atoms: sorted ``(atom, exponent)`` pairs."""

Poly = dict[Monomial, mpq]
"""A polynomial in the atoms: monomial -> rational coefficient."""

MemoKey = tuple[tuple[Monomial, mpq], ...]
"""A polynomial normalised by its leading coefficient (see :func:`_key`)."""

Token = tuple[MemoKey, int, tuple[Node, ...]]
"""What :func:`memo_sign` hands to :func:`remember`: key, sign of the leading coefficient, atoms."""

_MEMO: dict[MemoKey, tuple[int, tuple[Node, ...]]] = {}
_MEMO_MAX = 1 << 14


def _mono_mul(a: Monomial, b: Monomial) -> tuple[Monomial, mpq]:
    exps: dict[AtomKey, int] = dict(a)
    for k, e in b:
        exps[k] = exps.get(k, 0) + e
    coeff = mpq(1)
    out = []
    for k, e in sorted(exps.items()):
        if k[0] == "s":             # sqrt(d): reduce with sqrt(d)^2 = d
            coeff *= mpq(k[1]) ** (e // 2)
            e %= 2
        if e:
            out.append((k, e))
    return tuple(out), coeff


def _add(p: Poly, q: Poly, s: int) -> Poly:
    out = dict(p)
    for m, c in q.items():
        v = out.get(m, 0) + s * c
        if v:
            out[m] = v
        else:
            out.pop(m, None)
    return out


def _mul(p: Poly, q: Poly) -> Poly | None:
    out: Poly = {}
    for m1, c1 in p.items():
        for m2, c2 in q.items():
            m, f = _mono_mul(m1, m2)
            v = out.get(m, 0) + c1 * c2 * f
            if v:
                out[m] = v
            else:
                out.pop(m, None)
        if len(out) > MAX_TERMS:
            return None
    return out


def expand(x: object, atoms: dict[int, Node] | None = None) -> Poly | None:
    """The polynomial of ``x`` in its atoms (None when it is too large to expand)."""
    atoms = {} if atoms is None else atoms
    val: dict[int, Poly] = {}
    stack: list[tuple[object, bool]] = [(x, False)]
    count = 0
    while stack:
        item, done = stack.pop()
        if id(item) in val:
            continue
        if isinstance(item, _MPQ):
            val[id(item)] = {(): item} if item else {}
            continue
        node = cast(Node, item)                         # not a rational: an expression node
        op = node.op
        if op == "q2":
            d = ("s", node.d)
            p: Poly = {}
            if node.a:
                p[()] = node.a
            p[((d, 1),)] = node.b
            val[id(node)] = p
            continue
        if op not in ("add", "sub", "mul", "neg"):      # qq, sqrt, div: an atom
            atoms[id(node)] = node
            val[id(node)] = {((("a", id(node)), 1),): mpq(1)}
            continue
        kids = [c for c in (node.a, node.b) if c is not None]
        if not done:
            count += 1
            if count > MAX_NODES:
                return None
            stack.append((node, True))
            stack.extend((c, False) for c in kids if id(c) not in val)
            continue
        a = val[id(node.a)]
        if op == "neg":
            r: Poly | None = {m: -c for m, c in a.items()}
        elif op == "mul":
            r = _mul(a, val[id(node.b)])
        else:
            r = _add(a, val[id(node.b)], 1 if op == "add" else -1)
        if r is None or len(r) > MAX_TERMS:
            return None
        val[id(node)] = r
    return val[id(x)]


def _key(poly: Poly) -> tuple[MemoKey, mpq]:
    items = sorted(poly.items())
    lead = items[-1][1]
    return tuple((m, c / lead) for m, c in items), lead


def memo_sign(x: Node) -> tuple[int | None, Token | None]:
    """``(sign, token)``: the sign when the expansion decides it (zero polynomial) or the memo
    knows it, else ``(None, token)``; pass the token and the decided sign to :func:`remember`."""
    atoms: dict[int, Node] = {}
    poly = expand(x, atoms)
    if poly is None:
        STATS["skip"] += 1
        return None, None
    if not poly:
        STATS["identity"] += 1
        return 0, None
    key, lead = _key(poly)
    hit = _MEMO.get(key)
    s_lead = 1 if lead > 0 else -1
    if hit is not None and all(atoms.get(id(a)) is a for a in hit[1]):
        STATS["hit"] += 1
        return hit[0] * s_lead, None
    STATS["miss"] += 1
    return None, (key, s_lead, tuple(atoms.values()))


def remember(token: Token | None, s: int) -> None:
    """Store the sign ``s`` of the number :func:`memo_sign` could not decide."""
    if token is None:
        return
    key, s_lead, atoms = token
    if len(_MEMO) >= _MEMO_MAX:
        _MEMO.clear()
    _MEMO[key] = (s * s_lead, atoms)
