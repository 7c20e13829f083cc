"""Keeping exact positions small: compaction of degree-2 numbers, and size/degree measures.

Every destination on a circle takes a square root of an expression in earlier positions, and a
snapshot in a local frame rebuilds every coordinate, so expression DAGs grow along a run even
when the value stays in a quadratic field. :func:`compact` rewrites a number of degree <= 2 as
``c + e*sqrt(d)`` (canonical, a handful of nodes), which keeps both the DAG and the printed trace
small; higher degrees are left as they are. (Arithmetic inside one quadratic field is already
kept in normal form by :mod:`kverify.numbers`; compaction catches values that only turn out to be
quadratic, such as ``sqrt(3 + 2 sqrt(2)) = 1 + sqrt(2)`` or a mapped-back destination.) :func:`dag_size` and :func:`degree` measure.

Examples
--------
>>> from kverify.numbers import Q, sqrt
>>> x = sqrt(3 + 2 * sqrt(Q(2))) * (sqrt(Q(3)) + 1) - sqrt(Q(3)) * sqrt(3 + 2 * sqrt(Q(2)))
>>> dag_size(x) > dag_size(compact(x)), compact(x) == 1 + sqrt(Q(2))
(True, True)
"""

from __future__ import annotations

from ..geometry import Point
from ..numbers import Alg, Q, Real, is_rational, minimal_polynomial, quadratic_parts, sqrt
from ..numbers.algebraic import canonical

__all__ = ["compact", "compact_point", "dag_size", "expr_size", "degree", "encode", "decode", "same_value",
           "COMPACT_MIN_SIZE", "COMPACT_MAX_SIZE"]

COMPACT_MIN_SIZE = 6
"""DAGs smaller than this are left alone (already small)."""

COMPACT_MAX_SIZE = 400
"""DAGs larger than this are not tried (deciding their degree costs more than it saves)."""


def dag_size(x: Real) -> int:
    """Number of nodes of the expression tree of ``x`` (1 for a rational)."""
    return x._size if isinstance(x, Alg) else 1


def expr_size(x: Real) -> int:
    """Number of distinct nodes of the whole expression of ``x``, through canonical-value
    nodes (what a trace writes; :func:`dag_size` counts what evaluation still walks).

    Examples
    --------
    >>> from kverify.numbers import Q, sqrt
    >>> from kverify.numbers.algebraic import canonical
    >>> x = canonical(sqrt(sqrt(Q(2)) + 1))
    >>> dag_size(x), expr_size(x), expr_size(x * x)
    (1, 2, 3)
    """
    if not isinstance(x, Alg):
        return 1
    hit = _SIZES.get(id(x))
    if hit is not None and hit[0] is x:
        return hit[1]
    count = _expr_size(x)
    _remember(_SIZES, x, count)
    return count


_CACHE_MAX = 1 << 12
_SIZES: dict[int, tuple[Alg, int]] = {}
_ENCODED: dict[int, tuple[Alg, object]] = {}


def _remember(cache: dict, x: Alg, value: object) -> None:
    """Cache ``value`` for the node ``x`` (keyed by identity; the entry keeps ``x`` alive, so
    the key is never reused while it lives; bounded)."""
    if len(cache) >= _CACHE_MAX:
        cache.clear()
    cache[id(x)] = (x, value)


def _expr_size(x: Alg) -> int:
    seen: set[int] = set()
    count = 0
    stack = [x]
    while stack:
        node = stack.pop()
        if id(node) in seen:
            continue
        seen.add(id(node))
        if node.op != "qq":         # a wrapper is not a node of the written expression
            count += 1
        stack.extend(c for c in (node.a, node.b) if isinstance(c, Alg) and id(c) not in seen)
    return count


def degree(x: Real) -> int:
    """Algebraic degree of ``x`` (exact, via the minimal polynomial; costly for high degrees)."""
    if is_rational(x):
        return 1
    return len(minimal_polynomial(x)) - 1


def compact(x: Real) -> Real:
    """An equal number that is cheap to build on: ``x``'s rational value, or the canonical
    ``c + e*sqrt(d)`` when ``x`` has degree 2, or else a canonical-value node
    (:func:`kverify.numbers.algebraic.canonical`: later predicates on it never walk ``x``'s
    DAG again). ``x`` itself when it is small or already canonical.

    ``KVERIFY_LEGACY=engine`` restores the old rule (degree <= 2 only, DAGs of at most
    :data:`COMPACT_MAX_SIZE` nodes).
    """
    if not isinstance(x, Alg) or x.op in ("q2", "qq") or x._size < COMPACT_MIN_SIZE:
        return x
    from ..numbers import to_rational
    from ..numbers.legacy import legacy

    old = legacy("engine")
    if old and x._size > COMPACT_MAX_SIZE:
        return x
    if not old and x._mp is None and not legacy("compact"):
        short = _beyond_tower(x)
        if short is not None:
            return short
        if not legacy("compact-degree"):
            quick = _by_relation(x)
            if quick is not None:
                return quick
    r = to_rational(x)          # computes (and caches) the qqbar value of x
    if r is not None:
        return r
    parts = quadratic_parts(x)
    if parts is None:
        return x if old else canonical(x)
    c, e, d = parts
    return c + e * sqrt(Q(d))


def _beyond_tower(x: Alg) -> Real | None:
    """``x``'s rational value or a canonical-value node when deciding its degree would need a
    minimal polynomial beyond the exact tower (:mod:`kverify.numbers.tower`: more than
    ``MAX_MINPOLY_GENS`` generators, or not representable), else None (compact as before).

    The degree of such a number is not computed: FLINT's composed resultants of degree
    ``2^7`` and more took minutes per coordinate (issue 14: o1-fasym-outside after four
    rounds). A tower element without generators is rational. Values, hence every predicate,
    are unchanged; ``KVERIFY_LEGACY=compact`` restores the old rule.
    """
    from ..numbers.legacy import legacy
    from ..numbers.tower import MAX_MINPOLY_GENS, element_of, support_size

    if legacy("tower"):             # (legacy("engine") never gets here)
        return None
    e = element_of(x)
    if e is not None:
        if not e:
            return Q(0)
        if len(e) == 1 and () in e:
            return e[()]
        if support_size(e) <= MAX_MINPOLY_GENS:
            return None
    return canonical(x)


def _by_relation(x: Alg) -> Real | None:
    """``x`` compacted from a quadratic identity of its tower element, without a minimal
    polynomial (issue 14, o2-fixed-outside: the degree-64 norms of 6-generator coordinates
    took 1-6 s each, 40 % of a run, only to learn that the degree was more than 2).

    With ``x^2 = a x + b`` in the ring (:func:`kverify.numbers.tower.quadratic_relation`; the
    identity holds for the values) ``x`` is the root of ``T^2 - a T - b`` on the side of
    ``a/2`` that an exact sign says: a rational when the discriminant is a rational square,
    else ``a/2 +- sqrt(a^2 + 4 b)/2`` in normal form. Without such an identity the result is
    the canonical-value node of ``x`` (an equal number; its degree is not computed): a
    quadratic ``x`` over generators whose values lie in one field (the ring is not a field)
    is then not rewritten as ``c + e sqrt(d)``, as a number beyond the tower is not. None
    when ``x`` is not a tower element within :data:`~kverify.numbers.tower.MAX_MINPOLY_GENS`
    generators (the caller's older rule decides). Values, hence every predicate, are
    unchanged; ``KVERIFY_LEGACY=compact-degree`` restores the minimal polynomial.
    """
    from ..numbers import sign
    from ..numbers.rational import rational_sqrt
    from ..numbers.tower import element_of, quadratic_relation

    e = element_of(x)
    if e is None:
        return None
    rel = quadratic_relation(e)
    if rel is None:
        return canonical(x)
    a, b = rel
    half = a / 2
    disc = a * a + 4 * b
    s = sign(x - half)
    if s == 0 or disc == 0:
        return half
    root = rational_sqrt(disc)
    if root is not None:
        return half + s * root / 2
    if disc < 0:                    # not for a real root; kept for safety
        return canonical(x)
    return half + Q(s, 2) * sqrt(Q(disc))


def compact_point(p: Point) -> Point:
    """Both coordinates compacted."""
    return Point(compact(p.x), compact(p.y))


# -- exact text form for traces --------------------------------------------------------------
_OPS = ("add", "sub", "mul", "div", "neg", "sqrt")


def encode(x: Real):
    """A JSON value denoting ``x`` exactly, linear in the size of its DAG.

    Rationals and quadratic normal forms are strings (:func:`kverify.numbers.to_str`, parsed
    back by :func:`kverify.numbers.parse_number`); any other number is ``{"dag": [...]}``: a
    list of nodes ``[op, a, b]`` in post-order, where an operand is a rational string or the
    integer index of an earlier node (printing the expression tree instead would repeat shared
    subexpressions exponentially often). The last node is the value.
    """
    from ..numbers import to_str

    while isinstance(x, Alg) and x.op == "qq":
        x = x.a
    if not isinstance(x, Alg) or x.op == "q2":
        return to_str(x)
    hit = _ENCODED.get(id(x))
    if hit is not None and hit[0] is x:
        cached: dict = hit[1]  # type: ignore[assignment]
        return {"dag": [list(n) for n in cached["dag"]]}      # a copy: callers own their value
    out = _encode_dag(x)
    _remember(_ENCODED, x, out)
    return {"dag": [list(n) for n in out["dag"]]}


def _encode_dag(x: Alg) -> dict:
    nodes: list[list] = []
    index: dict[int, int] = {}
    stack: list[tuple[Alg, bool]] = [(x, False)]
    while stack:
        node, done = stack.pop()
        if id(node) in index:
            continue
        kids = [k for k in (_plain(c) for c in (node.a, node.b))
                if isinstance(k, Alg) and k.op != "q2"]
        if not done:
            stack.append((node, True))
            stack.extend((c, False) for c in reversed(kids) if id(c) not in index)
            continue
        index[id(node)] = len(nodes)
        nodes.append([node.op] + [_operand(_plain(c), index) for c in (node.a, node.b)
                                  if c is not None])
    return {"dag": nodes}


def _plain(c: Real | None) -> Real | None:
    """A canonical-value node is written as the expression it stands for."""
    while isinstance(c, Alg) and c.op == "qq":
        c = c.a
    return c


def _operand(c: Real, index: dict[int, int]):
    from ..numbers import to_str

    if isinstance(c, Alg) and c.op != "q2":
        return index[id(c)]
    return to_str(c)


def decode(obj, checked: bool = True) -> Real:
    """Inverse of :func:`encode` (raises ValueError on malformed input; never evaluates text).

    A DAG read from a file obeys the limits of :mod:`kverify.limits` as a number string does:
    at most :data:`~kverify.limits.MAX_DAG_NODES` nodes, every intermediate value within
    :data:`~kverify.limits.MAX_BITS` bits (the proven bound
    :func:`kverify.numbers.bounds.height`, checked *before* the node is computed, so 40
    self-squarings are refused at once), at most :data:`~kverify.limits.MAX_TRACE_RADICALS`
    independent square roots, and no division by an exact zero. ``checked=False`` (only for
    kverify's own encodings, never for file contents) skips the size limits.

    Examples
    --------
    >>> decode({"dag": [["sqrt", "2"], ["mul", 0, 0]]})
    mpq(2,1)
    >>> decode({"dag": [["div", "1", "0"]]})
    Traceback (most recent call last):
    ...
    ValueError: division by zero in a dag node
    """
    from .. import limits
    from ..numbers import parse_number, sign
    from ..numbers.bounds import count_radicals, height, radical_keys

    if isinstance(obj, str):
        return parse_number(obj)
    if not isinstance(obj, dict) or set(obj) != {"dag"} or not isinstance(obj["dag"], list) \
            or not obj["dag"]:
        raise ValueError("expected a number string or {'dag': [...]}")
    if checked and len(obj["dag"]) > limits.MAX_DAG_NODES:
        raise ValueError(f"dag with more than {limits.MAX_DAG_NODES} nodes")
    vals: list[Real] = []
    hmemo: dict = {}
    rmemo: dict = {}
    for node in obj["dag"]:
        if not isinstance(node, list) or not node or node[0] not in _OPS:
            raise ValueError(f"bad dag node {str(node)[:60]}")
        args = []
        for a in node[1:]:
            if isinstance(a, bool):
                raise ValueError("a dag operand is a number string or an earlier node's index")
            if isinstance(a, int):
                if not 0 <= a < len(vals):
                    raise ValueError(f"dag operand {a} is not an earlier node")
                args.append(vals[a])
            else:
                args.append(parse_number(a))
        hs = [height(v, hmemo) for v in args] if checked else [0]
        op = node[0]
        bound = (sum(hs) if op in ("mul", "div") else max(hs, default=0) + 1)
        if checked and bound > limits.MAX_BITS:
            raise ValueError(f"dag number too large (more than {limits.MAX_BITS} bits)")
        if op == "div" and len(args) == 2 and sign(args[1]) == 0:
            raise ValueError("division by zero in a dag node")
        if op == "sqrt" and len(args) == 1 and sign(args[0]) < 0:
            raise ValueError("square root of a negative number in a dag node")
        v = _apply(op, args)
        n = count_radicals(radical_keys(v, rmemo)) if checked else 0
        if n > limits.MAX_TRACE_RADICALS:
            raise ValueError(f"dag number of too high a degree ({n} independent square roots, "
                             f"at most {limits.MAX_TRACE_RADICALS})")
        vals.append(v)
    return vals[-1]


def _apply(op: str, args: list[Real]) -> Real:
    if op == "neg" and len(args) == 1:
        return -args[0]
    if op == "sqrt" and len(args) == 1:
        return sqrt(args[0])
    if len(args) != 2 or op in ("neg", "sqrt"):
        raise ValueError(f"{op} needs {'one operand' if op in ('neg', 'sqrt') else 'two operands'}")
    a, b = args
    return a + b if op == "add" else a - b if op == "sub" else a * b if op == "mul" else a / b


def same_value(recorded, actual) -> bool:
    """True when two encoded numbers denote the same value (text first, then exactly)."""
    if recorded == actual:
        return True
    from ..numbers import sign

    return sign(decode(recorded) - decode(actual, checked=False)) == 0
