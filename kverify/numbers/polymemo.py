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

from typing import Any, Protocol, cast

from gmpy2 import mpq

__all__ = ["expand", "expand_fraction", "rational_zero", "memo_sign", "remember", "MAX_NODES", "MAX_TERMS", "STATS"]

MAX_NODES = 400
"""Expressions with more nodes (above their atoms) are not expanded."""

MAX_TERMS = 256
"""Expansion stops when a polynomial gets more terms."""

STATS = {"identity": 0, "hit": 0, "miss": 0, "skip": 0, "fraction": 0}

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


# -- zero test by rational functions in the atoms (issue 14, seventh pass) ------------------------
Frac = tuple[Poly, Poly]
"""``(N, D)``: the value is ``N / D`` with ``D``'s value nonzero (an invariant of :func:`expand_fraction`)."""

_ONE_POLY: Poly = {(): mpq(1)}


def _substitute(p: Poly, rel: dict[AtomKey, Poly]) -> Poly | None:
    """``p`` with every power ``r^e`` (``e >= 2``) of a root atom ``r`` of ``rel`` replaced by
    ``r^(e mod 2) rel[r]^(e // 2)`` (``r^2 = rel[r]`` holds for the values). A radicand involves
    only atoms below its root in the DAG, so the rewriting terminates; it is bounded anyway
    (:data:`MAX_TERMS` terms, ``len(rel) + 1`` sweeps over ``p``)."""
    for _ in range(len(rel) + 1):
        out: Poly = {}
        changed = False
        for m, c in p.items():
            term: Poly = {(): c}
            rest = []
            for k, e in m:
                if e >= 2 and k in rel:
                    changed = True
                    for _ in range(e // 2):
                        r = _mul(term, rel[k])
                        if r is None:
                            return None
                        term = r
                    e %= 2
                if e:
                    rest.append((k, e))
            mono = tuple(rest)
            r = _mul(term, {mono: mpq(1)})
            if r is None:
                return None
            out = _add(out, r, 1)
            if len(out) > MAX_TERMS:
                return None
        p = out
        if not changed:
            return p
    return None


def _fmul(p: Poly, q: Poly, rel: dict[AtomKey, Poly]) -> Poly | None:
    r = _mul(p, q)
    return None if r is None else _substitute(r, rel)


def _nonzero(v: object) -> bool:
    """True when ``v`` is proven nonzero already (a nonzero rational, or a node whose exact
    sign is cached and nonzero): :func:`kverify.numbers.algebraic.div` proves it of every
    divisor before it builds a ``div`` node."""
    if isinstance(v, _MPQ):
        return bool(v)
    s = getattr(v, "_sign", None)
    return s is not None and s != 0


def expand_fraction(x: object, through: int = 0) -> Frac | None:
    """``x`` as a quotient ``N / D`` of polynomials in its atoms, or None when too large.

    Unlike :func:`expand`, a division is a quotient (when its divisor is proven nonzero) and
    the square root of a number whose expansion is a polynomial ``P`` is an atom ``r`` with the
    relation ``r^2 = P`` (two roots of equal polynomials are one atom: they are the same
    principal root). A canonical-value node ``qq`` is an atom, except those met within
    ``through`` levels of them from ``x`` (:func:`_opened`): each of those is the expression it
    stands for wherever it occurs (an equal value, so finer atoms; a destination whose two
    coordinates were canonicalized one by one shares its parameter again one level down). Every rewriting is an identity of the values and every
    denominator is a product of proven nonzero divisors, so ``N = 0`` as a polynomial proves
    ``x = 0``. At most :data:`MAX_NODES` nodes are expanded and :data:`MAX_TERMS` terms kept.

    Examples
    --------
    >>> from kverify.numbers.algebraic import canonical, sqrt
    >>> from kverify.numbers.rational import Q
    >>> p = canonical(sqrt(Q(2)) + sqrt(Q(3))); q = canonical(sqrt(Q(5)) + 1)
    >>> f = Q(1, 10) / sqrt(p * p + q)            # a stop at exactly delta = 1/10
    >>> expand_fraction(f * f * (p * p + q) - Q(1, 100))[0]
    {}
    >>> t = Q(1) / sqrt(p + 3); u = canonical(2 * t + 1); v = canonical(5 * t - 4)
    >>> len(expand_fraction(5 * u - 2 * v - 13)[0]), expand_fraction(5 * u - 2 * v - 13, 1)[0]
    (3, {})
    """
    rel: dict[AtomKey, Poly] = {}
    roots: dict[object, int] = {}
    nodes: dict[AtomKey, object] = {}        # atom -> the node it stands for (balls of squares)
    val: dict[int, Frac] = {}
    opened = _opened(x, through) if through > 0 else frozenset()
    stack: list[tuple[object, bool]] = [(x, False)]
    count = 0

    def atom(node: object) -> Frac:
        nodes[("a", id(node))] = node
        return ({((("a", id(node)), 1),): mpq(1)}, _ONE_POLY)

    while stack:
        item, done = stack.pop()
        here = id(item)
        if here in val:
            continue
        if isinstance(item, _MPQ):
            val[here] = ({(): item} if item else {}, _ONE_POLY)
            continue
        node = cast(Node, item)
        op = node.op
        if op == "q2":
            p: Poly = {}
            if node.a:
                p[()] = node.a
            p[((("s", node.d), 1),)] = node.b
            val[here] = (p, _ONE_POLY)
            continue
        if op == "qq" and here in opened:
            below = id(node.a)
            if not done:
                count += 1
                if count > MAX_NODES:
                    return None
                stack.append((node, True))
                if below not in val:
                    stack.append((node.a, False))
            else:
                val[here] = val[below]
            continue
        if op not in ("add", "sub", "mul", "neg", "div", "sqrt"):     # qq (or unknown): an atom
            val[here] = atom(node)
            continue
        if not done:
            count += 1
            if count > MAX_NODES:
                return None
            stack.append((node, True))
            stack.extend((c, False) for c in (node.a, node.b)
                         if c is not None and id(c) not in val)
            continue
        na, da = val[id(node.a)]
        r: Frac | None
        if op == "neg":
            r = ({m: -c for m, c in na.items()}, da)
        elif op == "sqrt":
            if len(da) == 1 and () in da:               # a polynomial radicand P = na / c
                c = da[()]
                poly = {m: v / c for m, v in na.items()}
                square = _square_root(poly, rel, nodes)
                if square is not None:          # sqrt((u + v r)^2) = |u + v r|, sign proven
                    r = (square, _ONE_POLY)
                else:
                    key = _key(poly)[0] if poly else ()
                    root: AtomKey = ("r", roots.setdefault(key, len(roots)))
                    rel[root] = poly
                    nodes[root] = node
                    r = ({((root, 1),): mpq(1)}, _ONE_POLY)
            elif na and (frac := _square_root_of_quotient(na, da, rel, nodes)) is not None:
                r = frac
            elif na:
                # the root of a quotient N / D: an atom shared by every root of the same
                # normalized quotient (equal radicands, the same principal root; no relation)
                lead = _key(da)[1]
                qkey = ("q", tuple(sorted((m, v / lead) for m, v in na.items())),
                        tuple(sorted((m, v / lead) for m, v in da.items())))
                root = ("r", roots.setdefault(qkey, len(roots)))
                r = ({((root, 1),): mpq(1)}, _ONE_POLY)
            else:
                r = ({}, _ONE_POLY)                           # sqrt(0 / D) = 0
        else:
            nb, db = val[id(node.b)]
            if op == "div":
                if not _nonzero(node.b):
                    r = atom(node)
                else:
                    n2, d2 = _fmul(na, db, rel), _fmul(da, nb, rel)
                    r = None if n2 is None or d2 is None else (n2, d2)
            elif op == "mul":
                n2 = _fmul(na, nb, rel)
                d2 = (da if db is _ONE_POLY else db if da is _ONE_POLY else _fmul(da, db, rel))
                r = None if n2 is None or d2 is None else (n2, d2)
            else:
                s = 1 if op == "add" else -1
                if da == db:
                    r = (_add(na, nb, s), da)
                else:
                    t1, t2 = _fmul(na, db, rel), _fmul(nb, da, rel)
                    d2 = _fmul(da, db, rel)
                    r = None if t1 is None or t2 is None or d2 is None else (_add(t1, t2, s), d2)
        if r is None or len(r[0]) > MAX_TERMS or len(r[1]) > MAX_TERMS:
            return None
        if not r[1]:                    # cannot happen (a zero denominator): decide as before
            return None
        val[here] = r
    return val[id(x)]


def _ball(p: Poly, nodes: dict[AtomKey, object]) -> Any:
    """A rigorous 64-bit ball of the value of ``p`` from the balls cached on its atoms' nodes
    (every node below a number whose sign is asked has one: :func:`kverify.numbers.sign` and
    the interning compute the 64-bit ball first), or None when one is missing."""
    import flint

    old = flint.ctx.prec
    flint.ctx.prec = 64
    try:
        total = flint.arb(0)
        for m, c in p.items():
            term = flint.arb(flint.fmpq(int(c.numerator), int(c.denominator)))
            for k, e in m:
                b: Any = (flint.arb(k[1]).sqrt() if k[0] == "s"
                          else getattr(nodes.get(k), "_arb", None))
                if b is None:
                    return None
                term = term * b ** e
            total = total + term
        return total
    finally:
        flint.ctx.prec = old


def _proven_sign(p: Poly, nodes: dict[AtomKey, object]) -> int:
    """The sign of ``p``'s value when its rigorous ball excludes zero, else 0 (unknown)."""
    b = _ball(p, nodes)
    if b is None:
        return 0
    return 1 if b > 0 else -1 if b < 0 else 0


def _square_root(poly: Poly, rel: dict[AtomKey, Poly], nodes: dict[AtomKey, object]) -> Poly | None:
    """``|q|`` as a polynomial when ``poly = q^2`` for ``q = u + v r``: ``r`` a root atom
    (``r^2 = rel[r]``) that occurs in ``poly``, ``v`` rational, ``u`` free of ``r``; the sign
    of ``q`` proven by a rigorous ball (else None: the caller keeps an atom). Issue 14:
    ``sqrt((g - delta)^2) = g - delta`` for the distance ``g`` after a stop at exactly delta
    (``KVERIFY_LEGACY=denest`` turns it off).

    With ``poly = A + B r``: ``u = B / (2 v)`` and ``A = u^2 + v^2 rel[r]``, so ``w = v^2``
    solves ``4 w^2 rel[r][m] - 4 w A[m] + (B^2)[m] = 0`` at each monomial ``m``; the rational
    solutions of one such equation are the candidates, each verified on the whole identity
    ``q^2 = poly`` (with the relations substituted). Every step is exact.
    """
    from .legacy import legacy
    from .rational import rational_sqrt

    if legacy("denest"):
        return None
    cands = [k for m in poly for k, e in m if k[0] == "r" and k in rel]
    if not cands:
        return None
    top = max(cands, key=lambda k: k[1])
    a_part: Poly = {}
    b_part: Poly = {}
    for m, c in poly.items():
        rest = tuple((k, e) for k, e in m if k != top)
        if len(rest) == len(m):
            a_part[m] = c
        else:
            b_part[rest] = c
    if any(k == top for m in b_part for k, _ in m) or any(k == top for m in a_part for k, _ in m):
        return None
    bsq = _fmul(b_part, b_part, rel)
    if bsq is None:
        return None
    radicand = rel[top]
    ws: list[mpq] = []
    for m, rc in radicand.items():
        if not rc:
            continue
        qa, qb, qc = 4 * rc, -4 * a_part.get(m, mpq(0)), bsq.get(m, mpq(0))
        disc = qb * qb - 4 * qa * qc
        root = rational_sqrt(disc) if disc >= 0 else None
        if root is None:
            return None
        ws = [w for w in {(-qb + root) / (2 * qa), (-qb - root) / (2 * qa)} if w > 0]
        break
    for w in sorted(ws):
        v = rational_sqrt(w)
        if v is None:
            continue
        q = {m: c / (2 * v) for m, c in b_part.items()}
        q[((top, 1),)] = v
        sq = _fmul(q, q, rel)
        if sq is None or _add(sq, poly, -1):
            continue
        s = _proven_sign(q, nodes)
        if s == 0:
            return None
        return q if s > 0 else {m: -c for m, c in q.items()}
    return None


def _square_root_of_quotient(na: Poly, da: Poly, rel: dict[AtomKey, Poly],
                             nodes: dict[AtomKey, object]) -> Frac | None:
    """``sqrt(N / D)`` as ``|q|`` when ``D`` divides ``N`` exactly as a polynomial and
    ``N / D = q^2``, or as ``|q| / |D|`` when ``N D = q^2`` (:func:`_square_root`), ``D``'s
    sign proven by a rigorous ball; else None."""
    quotient = _divide(na, da)
    if quotient is not None:
        q = _square_root(quotient, rel, nodes)
        if q is not None:
            return (q, _ONE_POLY)
    nd = _fmul(na, da, rel)
    if nd is None:
        return None
    q = _square_root(nd, rel, nodes)
    if q is None:
        return None
    sd = _proven_sign(da, nodes)
    if sd == 0:
        return None
    return (q, da) if sd > 0 else (q, {m: -c for m, c in da.items()})


def _divide(n: Poly, d: Poly) -> Poly | None:
    """``n / d`` when ``d`` divides ``n`` exactly as a polynomial (an identity in the atoms,
    no relation used; ``sqrt(d)^2 = d`` in products), else None. Division by leading terms in
    graded lex order: for an exact
    divisor the leading term of what remains is always divisible, so the first one that is not
    ends the search. Bounded by :data:`MAX_TERMS` steps."""
    if not d:
        return None
    atoms = sorted({k for m in list(n) + list(d) for k, _ in m})

    def _degree_key(m: Monomial) -> tuple[int, tuple[int, ...]]:     # graded lex: a monomial order
        exps = dict(m)
        return (sum(exps.values()), tuple(exps.get(k, 0) for k in atoms))

    lead_m = max(d, key=_degree_key)
    lead_c = d[lead_m]
    lead = dict(lead_m)
    rest = dict(n)
    out: Poly = {}
    for _ in range(MAX_TERMS + 1):
        if not rest:
            return out
        m = max(rest, key=_degree_key)
        exps = dict(m)
        if any(exps.get(k, 0) < e for k, e in lead.items()):
            return None
        qm = tuple(sorted((k, e - lead.get(k, 0)) for k, e in exps.items() if e > lead.get(k, 0)))
        qc = rest[m] / lead_c
        out[qm] = out.get(qm, mpq(0)) + qc
        prod = _mul({qm: qc}, d)
        if prod is None:
            return None
        rest = _add(rest, prod, -1)
    return None


def _opened(x: object, levels: int) -> frozenset[int]:
    """Ids of the canonical-value nodes reachable from ``x`` through fewer than ``levels``
    others (breadth first over the levels; at most :data:`MAX_NODES` nodes visited per level)."""
    opened: set[int] = set()
    frontier: list[object] = [x]
    for _ in range(levels):
        found: list[object] = []
        seen: set[int] = set()
        stack = list(frontier)
        while stack and len(seen) <= MAX_NODES:
            node = stack.pop()
            if isinstance(node, _MPQ) or node is None or id(node) in seen:
                continue
            seen.add(id(node))
            n = cast(Node, node)
            if n.op == "qq":
                if id(node) not in opened:
                    opened.add(id(node))
                    found.append(n.a)
                continue
            if n.op != "q2":
                stack.extend((n.a, n.b))
        frontier = found
    return frozenset(opened)


def rational_zero(x: object) -> bool:
    """True when :func:`expand_fraction` proves ``x = 0`` (its numerator is the zero
    polynomial) with canonical-value nodes as atoms, or through 1, ...,
    :data:`kverify.limits.MAX_ZERO_LEVELS` levels of them (a bounded loop); False proves
    nothing."""
    from ..limits import MAX_ZERO_LEVELS

    for level in range(MAX_ZERO_LEVELS + 1):
        f = expand_fraction(x, level)
        if f is None:
            return False                # deeper levels expand more: they would not fit either
        if not f[0]:
            STATS["fraction"] += 1
            return True
        if not _has_canonical(x):
            return False                # no canonical-value node: a deeper level is the same
    return False


def _has_canonical(x: object) -> bool:
    """True when ``x``'s expression (above its canonical-value nodes) has one."""
    stack = [x]
    seen: set[int] = set()
    while stack:
        node = stack.pop()
        if isinstance(node, _MPQ) or node is None or id(node) in seen:
            continue
        seen.add(id(node))
        op = cast(Node, node).op
        if op == "qq":
            return True
        if op != "q2":
            stack.extend((cast(Node, node).a, cast(Node, node).b))
    return False
