"""Exhaustive classification keyed by what the verdicts read (issue 17, second pass).

The per-class records of an exhaustive run keep, for every model, the class, the verdict, the
theorems and ``agree`` (:func:`kverify.classify.core.model_summary`). Those are functions of a
few combinatorial facts, not of coordinates:

* the models without an agreed axis (Chapters 4-6) read the no-axis facts
  (:class:`kverify.models.no_axis.NoAxisFacts`: the class of ``F`` and ``|Aut(F)|``, its
  rotation order, and for every line of symmetry of ``F`` through a fixed point and every line
  of symmetry of ``R u F`` which fixed points and robots lie on it), the failed Chapter 6
  preconditions, and the obstruction decided on ``Aut(C)`` as a set of permutations;
* the y-axis models (Chapters 3 and 6) read the one-axis facts (I1-I5, ``F_y``, ``R_y``), the
  Chapter 6 preconditions and the obstruction on ``{id, phi}`` as permutations (with
  ``--as-placed`` they are classified once, with the others, on the placement as enumerated:
  their facts join that key).

On the square lattice all of these follow from integer arithmetic on the cells: ``Aut(C)`` and
``Aut(F)`` are the lattice maps of :func:`kverify.enumerate.orderly.automorphisms` (exact,
integer; computed once per class, ``Aut(F)`` once per fixed-point set), whose permutations and
fixed cells give the lines; the y-axis placements are the integer turns of
:func:`kverify.enumerate.orient.axis_classes`; the preconditions read squared distances, which
are lattice norms. :func:`classify_keyed` computes that *key* for each class and placement and
memoizes the summaries on it: the first class with a key is classified by the exact engine
(:func:`kverify.classify.core.classify_summaries` on the exact configuration, and
:func:`kverify.enumerate.orient.axis_facts` with ``Context.oriented`` for a placement), every
other class with the same key reuses the summaries. On 4 x 4, n = 2, m = 2, k = 1 the 771
classes have 39 keys for the six models without an axis.

The key holds every input the verdict functions read for these fields (their witnesses, which
also read coordinates, are not part of a summary); a class where some model disagrees with the
obstruction check is redone on the old path by the caller (full result, exact copy), as the
first pass did. ``tests/test_enumerate_fast.py`` compares the records with the old path and
checks the integer facts against the exact symmetry engine class by class.

Examples
--------
>>> from kverify.enumerate.lattice import SQUARE
>>> from kverify.enumerate.orderly import Spec, automorphisms
>>> sp = Spec(SQUARE, 3, 2, 1)
>>> x = ((0, 2), (1,))             # robots (0,0), (0,2); fixed point (0,1); n != km
>>> out = classify_keyed(sp, x, 1, ["no-axis"], ["one-axis"], automorphisms(x, sp))
>>> out["models"]["no-axis"][0]["verdict"], [r["orientation"] for r in out["models"]["one-axis"]]
('open', ['axis(0,1)', 'axis(1,0)', 'generic'])
"""

from __future__ import annotations

from math import gcd, lcm
from typing import Any, Callable, cast

from gmpy2 import mpq

from .lattice import Cell, LatticeMap
from .orderly import Placement, Spec, automorphisms

__all__ = ["classify_keyed", "class_key", "plain_key", "clear_memos", "applicable"]

_Aut = list[tuple[LatticeMap, Cell, Cell]]
_MAX = 1 << 16
_F_MEMO: dict[tuple, Any] = {}
_DIR_MEMO: dict[tuple, list[tuple[str, tuple[int, int]]]] = {}
_PRE_MEMO: dict[tuple, tuple[str, ...]] = {}
_PLAIN_MEMO: dict[tuple, dict[str, dict[str, Any]]] = {}
_AXIS_MEMO: dict[tuple, dict[str, dict[str, Any]]] = {}
_SUMMARY_MEMO: dict[tuple[int, str], tuple[dict[str, Any], dict[str, Any]]] = {}
_MEMOS = (_F_MEMO, _DIR_MEMO, _PRE_MEMO, _PLAIN_MEMO, _AXIS_MEMO, _SUMMARY_MEMO)


def clear_memos() -> None:
    """Forget every memoized key (tests use it to make each run start cold)."""
    for memo in _MEMOS:
        memo.clear()


def _put(memo: dict, key: tuple, value: Any) -> Any:
    if len(memo) >= _MAX:
        memo.clear()
    memo[key] = value
    return value


def _summary(r: dict[str, Any], orientation: str) -> dict[str, Any]:
    """``summarize_model_result(r, orientation)`` of a memoized model result ``r``, one object
    per ``(r, orientation)``: the classes with the same key share their summaries, and the
    worker encodes a shared summary to JSON once (:func:`kverify.enumerate.chunklog.
    encode_record`). The memo holds ``r`` itself, so its ``id`` is not reused while the entry
    lives. Summaries are read, never modified, by the runner."""
    key = (id(r), orientation)
    hit = _SUMMARY_MEMO.get(key)
    if hit is not None and hit[0] is r:
        return hit[1]
    from .convert import summarize_model_result

    out = summarize_model_result(r, orientation)
    _put(_SUMMARY_MEMO, key, (r, out))
    return out


def applicable(sp: Spec, auts: _Aut | None) -> bool:
    """True when :func:`classify_keyed` handles the class: the square lattice (integer
    Cartesian coordinates) and a finite ``Aut(C)`` (at least two distinct positions)."""
    return sp.lattice.t == 0 and auts is not None


class _Cells:
    """The cells of a placement as lattice coordinates, with index tables per colour."""

    __slots__ = ("r", "f", "n", "m", "ri", "fi")

    def __init__(self, x: Placement, s: int) -> None:
        self.r = [divmod(i, s) for i in x[0]]
        self.f = [divmod(i, s) for i in x[1]]
        self.n, self.m = len(self.r), len(self.f)
        self.ri = {c: i for i, c in enumerate(self.r)}
        self.fi = {c: j for j, c in enumerate(self.f)}


def _image(sp: Spec, g: LatticeMap, p: Cell, p2: Cell, c: Cell) -> Cell | None:
    y = g.apply(sp.lattice, (c[0] - p[0], c[1] - p[1]))
    return None if y is None else (y[0] + p2[0], y[1] + p2[1])


def _perm(sp: Spec, cells: _Cells, g: LatticeMap, p: Cell, p2: Cell) -> tuple[int, ...]:
    """The permutation of the indices (robots ``i``, fixed ``n + j``) of ``z -> p2 + g(z - p)``
    (an automorphism of the placement: every image is a cell of the same colour)."""
    n = cells.n
    out = [cells.ri[cast(Cell, _image(sp, g, p, p2, c))] for c in cells.r]
    out += [n + cells.fi[cast(Cell, _image(sp, g, p, p2, c))] for c in cells.f]
    return tuple(out)


def _fixed_facts(sp: Spec, x: Placement, cells: _Cells) -> Any:
    """Per fixed-point set (memoized): ``(cls, |Aut(F)|, rotation order, F-lines, F auts)``
    from the lattice maps of ``Aut(F)`` (:func:`kverify.enumerate.orderly.automorphisms` of
    ``F`` alone; None = infinite, ``m = 1``: FMULT with orders 0, as
    :class:`kverify.symmetry.group.SymmetryGroup` says), where the F-lines are
    ``(g, p, p2, fixed_on)`` for the lines of symmetry of ``F`` through a fixed point (None for
    the infinite group). ``tests/test_enumerate_fast.py`` checks the resulting keys against
    :func:`kverify.symmetry.fixed_group` and ``no_axis_facts`` class by class."""
    key = (sp.lattice.name, sp.s, x[1])
    if key in _F_MEMO:
        return _F_MEMO[key]
    from ..models.no_axis import fixed_class

    f_auts = automorphisms(((), x[1]), sp)
    value: tuple
    if f_auts is None:
        value = (str(fixed_class(0, 0, 0, True)), 0, 0, None, None)
    else:
        refl = []
        for g, p, p2 in f_auts:
            if g.reflect:
                on = tuple(j for j, c in enumerate(cells.f) if _image(sp, g, p, p2, c) == c)
                refl.append((g, p, p2, on))
        rot = len(f_auts) - len(refl)
        cls = fixed_class(len(f_auts), rot, len(refl), False)
        value = (str(cls), len(f_auts), rot, tuple(r for r in refl if r[3]), f_auts)
    return _put(_F_MEMO, key, value)


def _preconditions(sp: Spec, cells: _Cells, k: int, config: Any) -> tuple[str, ...]:
    """:func:`kverify.models.fat.preconditions`, memoized on what it reads: k and the squared
    distances of the pairs of fixed points and of robots (lattice norms: exact integers)."""
    lat = sp.lattice

    def d2(u: Cell, v: Cell) -> int:
        return lat.norm((v[0] - u[0], v[1] - u[1]))

    f, r = cells.f, cells.r
    key = (k, tuple(d2(f[i], f[j]) for i in range(len(f)) for j in range(i + 1, len(f))),
           tuple(d2(r[i], r[j]) for i in range(len(r)) for j in range(i + 1, len(r))))
    hit = _PRE_MEMO.get(key)
    if hit is None:
        from ..models import fat

        hit = _put(_PRE_MEMO, key, tuple(fat.preconditions(config())))
    return hit


def plain_key(sp: Spec, x: Placement, k: int, auts: _Aut, cells: _Cells,
              pre: tuple[str, ...]) -> tuple:
    """What the verdicts of the models without an agreed axis read, from the lattice maps:
    ``(n, m, k, class of F, |Aut(F)|, rotation order, L' lines, lines of R u F, Aut(C) as
    permutations, failed preconditions)``; a line is ``(fixed_on, robots_on)`` and the lines
    are sorted (a summary does not depend on their order)."""
    ff = _fixed_facts(sp, x, cells)
    cls, f_order, f_rot, f_lines, _ = ff
    n = cells.n
    if f_lines is None:
        l_prime = None
    else:
        l_prime = tuple(sorted(
            (on, tuple(i for i, c in enumerate(cells.r) if _image(sp, g, p, p2, c) == c))
            for g, p, p2, on in f_lines))
    elements = []
    lines = []
    for g, p, p2 in auts:
        perm = _perm(sp, cells, g, p, p2)
        elements.append((perm, g.reflect))
        if g.reflect:
            lines.append((tuple(j for j in range(cells.m) if perm[n + j] == n + j),
                          tuple(i for i in range(n) if perm[i] == i)))
    return (n, cells.m, k, cls, f_order, f_rot, l_prime, tuple(sorted(lines)),
            frozenset(elements), pre)


def _linear(g: LatticeMap) -> tuple[int, int, int, bool]:
    """The linear part ``u / den`` (and ``reflect``) of a lattice map in lowest terms: one
    tuple per orthogonal map (``automorphisms`` scales ``u`` and ``den`` by the norm of the
    pair it started from, which differs from class to class)."""
    (u0, u1), den = g.u, g.den
    d = gcd(u0, u1, den)
    return (u0 // d, u1 // d, den // d, g.reflect)


def _directions(sp: Spec, x: Placement, auts: _Aut, ff: Any) -> list[tuple[str, tuple[int, int]]]:
    """The y-axis placements of :func:`kverify.enumerate.orient.lattice_axis_directions` as
    ``(name, integer direction)``, memoized on ``F`` and the linear parts of ``Aut(C)`` (all
    that function reads)."""
    key = (sp.lattice.name, sp.s, x[1], frozenset(_linear(g) for g, _, _ in auts))
    hit = _DIR_MEMO.get(key)
    if hit is None:
        from .orient import directions_from_automorphisms

        out = []
        for name, d in directions_from_automorphisms(sp.lattice, ff[4], auts):
            dx, dy = cast(mpq, d.x), cast(mpq, d.y)        # rational on the square lattice
            den = lcm(int(dx.denominator), int(dy.denominator))
            out.append((name, (int(dx * den), int(dy * den))))
        hit = _put(_DIR_MEMO, key, out)
    return hit


def _lazy_configuration(sp: Spec, x: Placement, k: int) -> Callable[[], Any]:
    """The exact configuration of ``x``, built on the first call only (most classes never
    need it)."""
    from functools import lru_cache

    from .convert import to_configuration

    return lru_cache(maxsize=1)(lambda: to_configuration(x, sp, k))


def class_key(sp: Spec, x: Placement, k: int, auts: _Aut) -> tuple:
    """The key of the models without an axis for one class (:func:`plain_key`; for tests)."""
    cells = _Cells(x, sp.s)
    config = _lazy_configuration(sp, x, k)

    return plain_key(sp, x, k, auts, cells, _preconditions(sp, cells, k, config))


def classify_keyed(sp: Spec, x: Placement, k: int, plain: list[str], oriented: list[str],
                   auts: _Aut) -> dict[str, Any] | None:
    """The per-model summary lists of one class (as ``work._classify_old`` returns them, without
    disagreements): ``{"models": {key: [summary, ...]}}``, the models without an axis once
    (orientation ``any``), the y-axis models once per placement. None when some model
    disagrees with the obstruction check (the caller then redoes the class on the old path).
    Requires :func:`applicable`.
    """
    from ..classify.core import Context, classify_summaries, model_summary
    from ..models.keys import MODELS
    from .orient import axis_classes, axis_facts

    cells = _Cells(x, sp.s)
    config = _lazy_configuration(sp, x, k)

    fat = any(key.startswith("fat") for key in plain + oriented)
    pre = _preconditions(sp, cells, k, config) if fat else None
    models: dict[str, list] = {}
    n, m = cells.n, cells.m
    sa, sb = sum(c[0] for c in cells.f), sum(c[1] for c in cells.f)
    vs = [(m * a - sa, m * b - sb) for a, b in cells.r + cells.f]
    if plain:
        pk = plain_key(sp, x, k, auts, cells, pre or ())
        # --as-placed: the y-axis models are among these, on the placement as enumerated
        as_placed = (axis_classes(vs, n, 0, 1) if any(MODELS[key].group == "y-reflection"
                                                       for key in plain) else None)
        key = (tuple(plain), fat, pk, as_placed)
        hit = _PLAIN_MEMO.get(key)
        if hit is None:
            hit = _put(_PLAIN_MEMO, key, classify_summaries(
                config(), plain, None if pre is None else list(pre)))
        for name, r in hit.items():
            if r["agree"] is False:
                return None
            models[name] = [_summary(r, "any")]
    if not oriented:
        return {"models": models}
    ff = _fixed_facts(sp, x, cells)
    for name, (dx, dy) in _directions(sp, x, auts, ff):
        got = axis_classes(vs, n, dx, dy)
        akey = (tuple(oriented), fat, n, m, k, got, pre)
        hit = _AXIS_MEMO.get(akey)
        if hit is None:
            from ..geometry import Point
            from ..numbers import Q

            c = config()
            facts = axis_facts(c, Point(Q(dx), Q(dy)))
            assert facts is not None                     # integer coordinates
            ctx = Context.oriented(c, facts[0], facts[1], None if pre is None else list(pre))
            hit = _put(_AXIS_MEMO, akey, {mk: model_summary(ctx, mk) for mk in oriented})
        for mk, r in hit.items():
            if r["agree"] is False:
                return None
            models.setdefault(mk, []).append(_summary(r, name))
    return {"models": models}

