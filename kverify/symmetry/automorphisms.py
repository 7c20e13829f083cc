"""The automorphism group in ``O(N log N)`` exact work (Atallah 1985; Highnam 1986).

Algorithm (every step exact; the fast path for rational input uses Python integers only):

1. Every isometry of a finite set fixes its centroid ``c``; the site at ``c`` (if any) is fixed
   by every automorphism and set aside.
2. The other sites are sorted by an exact, order-preserving angle key around ``c`` (quadrant,
   then the rational ``y/x`` or ``-x/y``) and by squared distance.
3. Sites on one ray form a *ray symbol* (the sorted ``(|v|^2, colour)`` list); between
   consecutive rays (counter-clockwise) a *gap symbol* encodes the angle exactly: on the integer
   path the primitive integer vector of ``(u . w, u x w)`` (``w`` seen in the frame of ``u``),
   on the algebraic path the signs of ``u x w`` and ``u . w`` and ``(u . w)^2 / (|u|^2 |w|^2)``.
4. The cyclic word ``W = R0 G0 R1 G1 ...`` (symbols interned as integers). The occurrences of
   ``W`` in ``WW`` are the rotations: shift ``2j`` sends ray ``i`` to ray ``i + j``. They form
   a cyclic group, so only the first nonzero occurrence is searched (``bytes.find`` on an
   aligned byte encoding; :func:`kmp_occurrences` is kept as a reference).
5. The occurrences of ``W`` in the doubled reversed word are the reflections: ``W[t] =
   W[2j - t]`` for all ``t`` means the reflection sending ray ``i`` to ray ``j - i``.
6. Orbits come from the generating rotation and one reflection (ray classes modulo the
   generating shift), in linear time.

Each group element is then built exactly from a pair of sites: for ``u -> v`` with
``|u| = |v|``, ``cos = u.v/|u|^2``, ``sin = (u x v)/|u|^2``; a reflection is taken in the
bisector of ``u`` and ``v``.

Examples
--------
>>> from kverify.geometry import pt
>>> g = automorphism_group([pt(2, 1), pt(-1, 2), pt(-2, -1), pt(1, -2),
...                         pt(2, 0), pt(0, 2), pt(-2, 0), pt(0, -2)])
>>> g.kind, g.rotation_order, len(g.orbits)
('cyclic', 4, 2)
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cmp_to_key
from math import gcd, lcm
from typing import Callable, Hashable, Sequence, cast

from gmpy2 import mpq

from ..geometry import (Isometry, Point, angle_cmp, centroid, cross, dot, norm2, reflection,
                        rotation)
from ..numbers.legacy import legacy
from ..numbers import Q, ValueKey, is_rational, sign
from .group import SymmetryGroup, Sites, assemble, infinite_group, make_sites

__all__ = ["automorphism_group", "CyclicWord", "cyclic_word", "kmp_occurrences",
           "angle_key_int"]


@dataclass(frozen=True)
class CyclicWord:
    """The rays around the centroid and the interned word ``R0 G0 R1 G1 ...``."""

    centre: Point
    centre_site: int | None
    rays: tuple[tuple[int, ...], ...]      # site indices on each ray, nearest first
    word: tuple[int, ...]
    vec: Callable[[int], Point]           # exact vector (up to a positive scale) of a site


def kmp_occurrences(pattern: Sequence[int], text: Sequence[int]) -> list[int]:
    """Start positions of ``pattern`` in ``text`` (Knuth-Morris-Pratt, linear time)."""
    fail = [0] * len(pattern)
    k = 0
    for i in range(1, len(pattern)):
        while k and pattern[i] != pattern[k]:
            k = fail[k - 1]
        if pattern[i] == pattern[k]:
            k += 1
        fail[i] = k
    out, k = [], 0
    for i, ch in enumerate(text):
        while k and ch != pattern[k]:
            k = fail[k - 1]
        if ch == pattern[k]:
            k += 1
        if k == len(pattern):
            out.append(i - k + 1)
            k = fail[k - 1]
    return out


def angle_key_int(x: int, y: int) -> tuple[int, mpq]:
    """Exact order-preserving key of the polar angle of a nonzero integer vector.

    Quadrant ``q`` of ``[q pi/2, (q+1) pi/2)`` and a rational increasing in the angle within it.
    """
    if x > 0 and y >= 0:
        return 0, mpq(y, x)
    if x <= 0 and y > 0:
        return 1, mpq(-x, y)
    if x < 0 and y <= 0:
        return 2, mpq(y, x)
    return 3, mpq(x, -y)


def _intern(table: dict[Hashable, int], key: Hashable) -> int:
    return table.setdefault(key, len(table))


def _word(rays: Sequence[Sequence[int]], ray_sym: Callable[[Sequence[int]], Hashable],
          gap_sym: Callable[[int, int], Hashable]) -> tuple[int, ...]:
    """Intern ``R0 G0 R1 G1 ...``. Ray symbols are tuples of pairs and gap symbols tuples of
    numbers (or ``'full'``), so one table cannot confuse them."""
    table: dict[Hashable, int] = {}
    k = len(rays)
    firsts = [ray[0] for ray in rays]
    gaps = ([gap_sym(a, b) for a, b in zip(firsts, firsts[1:] + firsts[:1])] if k > 1
            else ["full"])
    word = []
    for ray, gap in zip(rays, gaps):
        sym = ray_sym(ray)
        word.append(table.setdefault(sym, len(table)))
        word.append(table.setdefault(gap, len(table)))
    return tuple(word)


def _int_word(sites: Sites, points: Sequence[Point], colour_id: list[int]) -> CyclicWord:
    xs = [cast(mpq, p.x) for p in sites.points]
    ys = [cast(mpq, p.y) for p in sites.points]
    den = lcm(*(int(v.denominator) for v in xs + ys))
    n = len(points)
    sx: int = sum(int(cast(mpq, p.x) * den) for p in points)
    sy: int = sum(int(cast(mpq, p.y) * den) for p in points)
    vx = [n * int(x * den) - sx for x in xs]
    vy = [n * int(y * den) - sy for y in ys]
    n2 = [a * a + b * b for a, b in zip(vx, vy)]
    centre = Point(mpq(sx, n * den), mpq(sy, n * den))
    order = sorted((angle_key_int(vx[s], vy[s]), n2[s], s) for s in range(len(vx)) if n2[s])
    rays: list[list[int]] = []
    last = None
    for key, _, s in order:
        if key != last:
            rays.append([])
            last = key
        rays[-1].append(s)
    csite = next((s for s in range(len(vx)) if n2[s] == 0), None)

    def ray_sym(ray: Sequence[int]) -> Hashable:
        return tuple([(n2[s], colour_id[s]) for s in ray])

    def gap_sym(a: int, b: int) -> Hashable:
        # w rotated into the frame of u is (u.w, u x w): its direction is the gap angle, and
        # the primitive integer vector of that direction is an exact key of it
        dt = vx[a] * vx[b] + vy[a] * vy[b]
        cr = vx[a] * vy[b] - vy[a] * vx[b]
        g = gcd(dt, cr)
        return (dt // g, cr // g)

    word = _word(rays, ray_sym, gap_sym)
    return CyclicWord(centre, csite, tuple(map(tuple, rays)), word,
                      lambda s: Point(Q(vx[s]), Q(vy[s])))


def _same_ray(u: Point, v: Point) -> bool:
    return sign(cross(u, v)) == 0 and sign(dot(u, v)) > 0


def _exact_word(sites: Sites, points: Sequence[Point], colour_id: list[int]) -> CyclicWord:
    centre = centroid(list(points))
    vs = [p - centre for p in sites.points]
    n2 = [norm2(v) for v in vs]
    nz = [s for s in range(len(vs)) if sign(n2[s]) != 0]

    def cmp(a: int, b: int) -> int:
        return angle_cmp(vs[a], vs[b]) or sign(n2[a] - n2[b])

    nz.sort(key=cmp_to_key(cmp))
    rays: list[list[int]] = []
    for s in nz:
        if rays and _same_ray(vs[rays[-1][0]], vs[s]):
            rays[-1].append(s)
        else:
            rays.append([s])
    csite = next((s for s in range(len(vs)) if sign(n2[s]) == 0), None)

    # the numbers of the word's symbols are interned as ValueKeys (exact equality, a hash by
    # value that never computes a minimal polynomial: a coordinate beyond the tower of square
    # roots, as in a long delta = 1 run of AlgorithmNoAxis, hashed by its minimal polynomial)
    def ray_sym(ray: Sequence[int]) -> Hashable:
        return tuple((ValueKey(n2[s]), colour_id[s]) for s in ray)

    def gap_sym(a: int, b: int) -> Hashable:
        dt = dot(vs[a], vs[b])
        return (sign(cross(vs[a], vs[b])), sign(dt), ValueKey(dt * dt / (n2[a] * n2[b])))

    word = _word(rays, ray_sym, gap_sym)
    return CyclicWord(centre, csite, tuple(map(tuple, rays)), word, lambda s: vs[s])


def cyclic_word(sites: Sites, points: Sequence[Point]) -> CyclicWord:
    """The cyclic word of the sites (integer fast path when every coordinate is rational)."""
    table: dict[Hashable, int] = {}
    colour_id = [_intern(table, col) for col in sites.colours]
    if all(is_rational(p.x) and is_rational(p.y) for p in sites.points):
        return _int_word(sites, points, colour_id)
    return _exact_word(sites, points, colour_id)


_SHORT_WORD = 512
"""Words up to this many symbols are encoded in plain Python (numpy's call overhead dominates
short words: 8 symbols take about 13 us in Python and 86 us through numpy, issue 17)."""


def _encode(word: Sequence[int]) -> bytes:
    """Four bytes per symbol; only the first has its high bit set, so matches are aligned.

    Examples
    --------
    >>> _encode([1, 300]) == _encode_numpy([1, 300])
    True
    """
    if len(word) <= _SHORT_WORD and not legacy("classify"):
        try:
            return b"".join([_SYMBOL[v] for v in word])
        except IndexError:          # a symbol beyond the table
            pass
        out = bytearray()
        for v in word:
            out += bytes((0x80 | ((v >> 21) & 0x7F), (v >> 14) & 0x7F, (v >> 7) & 0x7F,
                          v & 0x7F))
        return bytes(out)
    return _encode_numpy(word)


_SYMBOL = [bytes((0x80, 0, (v >> 7) & 0x7F, v & 0x7F)) for v in range(1 << 12)]
"""The four bytes of each small symbol (interned symbols are numbered from 0)."""


def _encode_numpy(word: Sequence[int]) -> bytes:
    """:func:`_encode` for long words (vectorised)."""
    import numpy as np

    v = np.asarray(word, dtype=np.uint32)
    out = np.empty((len(v), 4), dtype=np.uint8)
    out[:, 0] = 0x80 | ((v >> 21) & 0x7F)
    out[:, 1] = (v >> 14) & 0x7F
    out[:, 2] = (v >> 7) & 0x7F
    out[:, 3] = v & 0x7F
    return out.tobytes()


def _first_occurrence(pattern: bytes, text: bytes, start: int) -> int | None:
    """Symbol index of the first occurrence of ``pattern`` at symbol ``>= start`` (C-speed find)."""
    pos = text.find(pattern, 4 * start)
    return None if pos < 0 else pos // 4


def _shifts(w: CyclicWord) -> tuple[list[int], list[int]]:
    """Rotation shifts ``j`` (ray i -> i + j) and reflection indices ``j`` (ray i -> j - i).

    The rotation shifts of the word form the subgroup generated by the smallest positive one,
    ``p``; the reflection matches form one coset ``s0 + p Z``. So one search for each suffices
    (``bytes.find``, linear, in C), however symmetric the set is.
    """
    word = list(w.word)
    size = len(word)
    pat = _encode(word)
    if len(w.rays) > (1 << 26):
        raise ValueError("too many rays for the symbol encoding")
    p = _first_occurrence(pat, _encode(word + word[:-1]), 1) or size
    rots = [t // 2 for t in range(0, size, p)]
    rev = word[::-1]
    s0 = _first_occurrence(pat, _encode(rev + rev[:-1]), 0)
    refs = [] if s0 is None else sorted(((size - 1 - s) % size) // 2
                                        for s in range(s0, size, p))
    return rots, refs


def _rotation_of(w: CyclicWord, j: int) -> Isometry:
    u, v = w.vec(w.rays[0][0]), w.vec(w.rays[j][0])
    n2 = norm2(u)
    return rotation(w.centre, dot(u, v) / n2, cross(u, v) / n2)


def _reflection_of(w: CyclicWord, j: int) -> Isometry:
    u, v = w.vec(w.rays[0][0]), w.vec(w.rays[j][0])
    s = u + v
    d = s if (sign(s.x) != 0 or sign(s.y) != 0) else Point(-u.y, u.x)
    return reflection(w.centre, d)


def _orbits(w: CyclicWord, sites: Sites, rot_js: Sequence[int], ref_js: Sequence[int]
            ) -> tuple[tuple[int, ...], ...]:
    """Orbits per input index, in linear time: ray ``i`` lies in the class of ``i mod j1``
    (``j1`` the generating rotation shift), merged with ``(j - i) mod j1`` by a reflection."""
    k = len(w.rays)
    if len(rot_js) == 1 and not ref_js:                     # trivial group
        return tuple((i,) for i in range(len(sites.site_of)))
    j1 = rot_js[1] if len(rot_js) > 1 else k
    groups: dict[Hashable, list[int]] = {}
    for i, ray in enumerate(w.rays):
        cls = i % j1
        if ref_js:
            cls = min(cls, (ref_js[0] - i) % j1)
        for t, s in enumerate(ray):
            for col, idx in sites.members[s]:
                groups.setdefault((cls, t, col), []).append(idx)
    if w.centre_site is not None:
        for col, idx in sites.members[w.centre_site]:
            groups[("centre", col)] = [idx]
    return tuple(sorted(tuple(sorted(g)) for g in groups.values()))


def automorphism_group(points: Sequence[Point], colours: Sequence[Hashable] | None = None
                       ) -> SymmetryGroup:
    """Every isometry of the plane mapping each point to a point of the same colour.

    Section 4.2 ("Symmetry of a Configuration", seed line 1133): an automorphism maps ``R`` to
    ``R`` and ``F`` to ``F``; colours generalise this to lights (Chapter 5).

    Parameters
    ----------
    points
        Exact points. Points may coincide only when their colours differ.
    colours
        One hashable colour per point (None: all alike).

    Returns
    -------
    SymmetryGroup
        Exact elements (each a witness), axes, orbits per input index.
    """
    sites = make_sites(points, colours)
    if len(sites.points) <= 1:
        return infinite_group(points, colours, sites)
    w = cyclic_word(sites, points)
    rot_js, ref_js = _shifts(w)
    rots = [_rotation_of(w, j) for j in rot_js]
    refs = [_reflection_of(w, j) for j in ref_js]
    return assemble(points, colours, w.centre, rots, refs, (),
                    _orbits(w, sites, rot_js, ref_js))
