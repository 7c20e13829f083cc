"""The symmetric-adversary obstruction, decided by counting over orbits (independent of wording).

The impossibility proofs of Theorems 3.3.1, 4.3.1, 5.3.1, 5.4.2 and 6.3.1 all use one adversary:
an SSYNC scheduler that activates a whole orbit at once, moves its robots the same distance, and
gives symmetric robots mirrored (or rotated) local frames, so that every group element the model
cannot break stays an automorphism forever. This module does not read the theorems; it decides
directly, for a group ``H`` the adversary can preserve, whether a final configuration invariant
under ``H`` exists.

* The adversary may preserve any subgroup ``H`` of ``G``, where ``G`` is ``{id, phi}`` (the
  reflection in the agreed y-axis, when F and R are both symmetric about it) for the one-axis
  models and ``Aut(C)`` (colour-preserving when robots carry lights) for disoriented robots.
* If some robot has a nontrivial stabilizer in ``H``, that robot can break ``H`` and this
  argument says nothing about ``H``. So only subgroups acting *freely* on the robots count.
  Under such ``H`` robots stay in free orbits: two images meeting would be a collision.
* A final configuration invariant under ``H`` with robots in free orbits puts on each circle
  ``C(f, rho)`` a union of free ``H_f``-orbits, so ``|H_f|`` divides the number of robots
  there; conversely such a configuration can be built (:func:`construct_final`).
* n = km and n > km: every circle holds exactly k robots, so ``H`` obstructs iff some fixed
  point has ``|H_f|`` not dividing k. n < km: exactly ``p_1 = floor(n/k)`` saturated circles,
  so ``H`` obstructs iff no union of fixed-point orbits with ``|H_f| | k`` has exactly ``p_1``
  points (a subset sum over orbit sizes); the other ``n - k p_1`` robots form free orbits placed
  off every circle.

If ``H' <= H`` then every ``H``-invariant final configuration is ``H'``-invariant, so an
obstruction for ``H'`` is one for ``H``: it suffices to look at maximal free subgroups, but all
free subgroups are tried and the smallest obstructing one is reported (the simplest argument).

Layer 3 (classify).

Examples
--------
>>> from kverify.configuration import Configuration
>>> from kverify.geometry import pt
>>> c = Configuration(robots=(pt(-1, 1), pt(1, 1)), fixed=(pt(0, 2), pt(0, -2)), k=1)
>>> r = obstruction(c, y_axis_group(c))
>>> r.found, r.offending
(True, (('f0', 2), ('f1', 2)))
"""

from __future__ import annotations

from dataclasses import dataclass, field
from itertools import combinations
from typing import Any, Sequence

from ..configuration import Configuration
from ..geometry import Isometry, Point, identity, reflection
from ..numbers import Q, sign, to_str
from ..symmetry.one_axis_frame import is_symmetric_about_y, y_axis_x

__all__ = ["Element", "PermGroup", "ObstructionResult", "y_axis_group", "aut_group",
           "subgroups", "is_free_on_robots", "fixed_orbits", "obstruction", "subset_sum"]


@dataclass(frozen=True)
class Element:
    """A group element as a permutation of the indices (robots ``i < n``, fixed ``n + j``).

    ``(perm, reflection)`` is faithful when the points take at least two distinct positions
    (an isometry is fixed by the images of two points and its orientation), which holds for
    every group built here; ``iso`` is the exact isometry, kept for constructions.
    """

    perm: tuple[int, ...]
    reflection: bool
    iso: Isometry | None = field(default=None, compare=False, hash=False)

    def is_identity(self) -> bool:
        """True for the identity element."""
        return not self.reflection and all(i == j for i, j in enumerate(self.perm))

    def compose(self, o: "Element") -> "Element":
        """``self o o`` (apply ``o`` first); the isometry is not composed (see ``subgroups``)."""
        return Element(tuple(self.perm[j] for j in o.perm), self.reflection != o.reflection)


@dataclass(frozen=True)
class PermGroup:
    """A finite group of isometries of ``R u F`` given by its elements (identity included)."""

    n: int
    m: int
    elements: tuple[Element, ...]
    source: str                     # 'y-reflection' or 'automorphisms'

    @property
    def order(self) -> int:
        return len(self.elements)


def _identity_element(size: int) -> Element:
    return Element(tuple(range(size)), False, identity())


def _index_of(points: Sequence[Point]) -> Any:
    if all(p.is_rational() for p in points):
        table = {(p.x, p.y): i for i, p in enumerate(points)}
        return lambda q: table.get((q.x, q.y))
    return lambda q: next((i for i, p in enumerate(points) if p == q), None)


def y_axis_group(c: Configuration) -> PermGroup:
    """``{id, phi}`` when F and R are both symmetric about the y-axis (Section 3.2), else ``{id}``.

    The only isometries that keep the agreed direction and orientation of the y-axis and map a
    finite set onto itself are the identity and reflections in vertical lines; the centroid of F
    is fixed, so the line is the y-axis through ``F_c``.
    """
    size = c.n + c.m
    ident = _identity_element(size)
    x0 = y_axis_x(c.fixed)
    if not (is_symmetric_about_y(c.fixed, x0) and is_symmetric_about_y(c.robots, x0)):
        return PermGroup(c.n, c.m, (ident,), "y-reflection")
    phi = reflection(Point(x0, Q(0)), Point(Q(0), Q(1)))
    rob, fix = _index_of(c.robots), _index_of(c.fixed)
    perm = [rob(phi.apply(r)) for r in c.robots] + [c.n + fix(phi.apply(f)) for f in c.fixed]
    return PermGroup(c.n, c.m, (ident, Element(tuple(perm), True, phi)), "y-reflection")


def aut_group(c: Configuration, lights: bool, group: Any = None) -> PermGroup:
    """``Aut(C)`` (Section 4.2) from the symmetry engine, as permutations.

    With ``lights`` the robots' colours must be preserved. The infinite group O(2) arises only
    when all points share one position (every robot on the single fixed point); every element
    then fixes every robot, so no nontrivial subgroup acts freely and ``{id}`` is returned.
    ``group`` is a precomputed ``configuration_group(c, lights)``.
    """
    from ..symmetry import configuration_group

    g = group if group is not None else configuration_group(c, lights=lights)
    size = c.n + c.m
    if g.is_infinite() or g.order <= 1:
        return PermGroup(c.n, c.m, (_identity_element(size),), "automorphisms")
    from ..models.no_axis import permuter

    perm_of = permuter(g)
    elems = [Element(perm_of(e), e.is_reflection(), e) for e in g.elements()]
    elems.sort(key=lambda e: not e.is_identity())
    return PermGroup(c.n, c.m, tuple(elems), "automorphisms")


def _closure(gens: Sequence[Element], size: int) -> frozenset[Element]:
    out = {_identity_element(size)}
    frontier = list(out)
    while frontier:
        new = []
        for a in frontier:
            for g in gens:
                b = g.compose(a)
                if b not in out:
                    out.add(b)
                    new.append(b)
        frontier = new
    return frozenset(out)


def subgroups(G: PermGroup) -> list[tuple[Element, ...]]:
    """All subgroups of ``G`` (finite plane groups are cyclic or dihedral: two generators
    suffice), identity first in each, ordered by increasing order."""
    size = G.n + G.m
    elems = G.elements
    if G.order in (1, 2, 3, 5, 7, 11, 13):      # prime order: only {id} and G
        ident = tuple(e for e in elems if e.is_identity())
        return [ident] if G.order == 1 else [ident, elems]
    found: set[frozenset[Element]] = set()
    for a, b in combinations(range(len(elems)), 2):
        found.add(_closure((elems[a], elems[b]), size))
    for e in elems:
        found.add(_closure((e,), size))
    ordered = sorted(found, key=lambda s: (len(s), sorted((e.perm, e.reflection) for e in s)))
    original = {e: e for e in elems}        # put the exact isometries back
    return [tuple(sorted((original[e] for e in s), key=lambda e: not e.is_identity()))
            for s in ordered]


def is_free_on_robots(H: Sequence[Element], n: int) -> bool:
    """True when no element but the identity fixes a robot (every robot orbit has size |H|)."""
    return all(e.is_identity() or all(e.perm[i] != i for i in range(n)) for e in H)


def fixed_orbits(H: Sequence[Element], n: int, m: int) -> list[tuple[tuple[int, ...], int]]:
    """The ``H``-orbits of the fixed points (indices j) with the stabilizer order ``|H_f|``."""
    seen: set[int] = set()
    out = []
    for j in range(m):
        if j in seen:
            continue
        orb = sorted({e.perm[n + j] - n for e in H})
        seen.update(orb)
        out.append((tuple(orb), len(H) // len(orb)))
    return out


def subset_sum(sizes: Sequence[int], target: int) -> tuple[int, ...] | None:
    """Indices of ``sizes`` summing exactly to ``target`` (None when impossible), by DP.

    Examples
    --------
    >>> subset_sum([2, 2, 1], 3)
    (0, 2)
    >>> subset_sum([2, 2], 3) is None
    True
    """
    reach: dict[int, tuple[int, ...]] = {0: ()}
    for idx, s in enumerate(sizes):
        for total, picked in list(reach.items()):
            t = total + s
            if t <= target and t not in reach:
                reach[t] = picked + (idx,)
    return reach.get(target)


@dataclass(frozen=True)
class ObstructionResult:
    """The verdict of the obstruction check and its evidence.

    ``found`` means: some subgroup ``adversary`` acting freely on the robots admits no invariant
    final configuration, so the symmetric adversary defeats every algorithm (unsolvable).
    ``found = False`` means this argument gives nothing; it is not a proof of solvability.
    """

    found: bool
    regime: str
    group_order: int
    group_source: str
    adversary: tuple[Element, ...]
    orbits: tuple[tuple[tuple[int, ...], int], ...]   # fixed orbits of the adversary, |H_f|
    offending: tuple[tuple[str, int], ...]            # fixed points with |H_f| not dividing k
    p1: int | None
    plan: tuple[tuple[int, ...], ...] | None          # fixed orbits to saturate (no obstruction)
    maximal_free: tuple[tuple[Element, ...], ...]
    unfree_robots: tuple[str, ...]                    # robots with a nontrivial stabilizer in G
    argument: str

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready form (labels ``r<i>``/``f<j>``, element kinds)."""
        return {"found": self.found, "regime": self.regime,
                "group": {"order": self.group_order, "source": self.group_source},
                "adversary": _group_dict(self.adversary),
                "fixed_orbits": [{"orbit": [f"f{j}" for j in orb], "stabilizer": s}
                                 for orb, s in self.orbits],
                "offending": [{"fixed": lab, "stabilizer": s} for lab, s in self.offending],
                "p1": self.p1,
                "plan": None if self.plan is None else [[f"f{j}" for j in o] for o in self.plan],
                "maximal_free_subgroups": [_group_dict(h) for h in self.maximal_free],
                "robots_with_nontrivial_stabilizer": list(self.unfree_robots),
                "argument": self.argument}


def _group_dict(H: Sequence[Element]) -> dict[str, Any]:
    refl = [e for e in H if e.reflection]
    kind = "trivial" if len(H) == 1 else ("dihedral" if refl and len(H) > 2 else
                                          ("reflection" if refl else "cyclic"))
    out: dict[str, Any] = {"order": len(H), "kind": kind}
    axes = [_axis_strs(e.iso) for e in refl if e.iso is not None]
    if axes:
        out["axes"] = axes
    return out


def _axis_strs(g: Isometry) -> dict[str, list[str]]:
    # a point on the axis: the midpoint of p and g(p) for p = origin
    o = Point(Q(0), Q(0))
    img = g.apply(o)
    mid = Point((o.x + img.x) / 2, (o.y + img.y) / 2)
    # direction: (1 + a, c) unless zero, else (b, 1 - a)
    d = Point(1 + g.a, g.c)
    if sign(d.x) == 0 and sign(d.y) == 0:
        d = Point(g.b, 1 - g.a)
    return {"point": [to_str(mid.x), to_str(mid.y)], "direction": [to_str(d.x), to_str(d.y)]}


def _check_free(H: Sequence[Element], c: Configuration) -> tuple[bool, Any]:
    """For a free ``H``: (obstructed, evidence) in the regime of ``c``."""
    orbits = fixed_orbits(H, c.n, c.m)
    if c.n >= c.k * c.m:
        bad = tuple((f"f{j}", s) for orb, s in orbits if c.k % s != 0 for j in orb)
        return bool(bad), (orbits, bad, None, None if bad else tuple(o for o, _ in orbits))
    p1 = c.n // c.k
    good = [(orb, s) for orb, s in orbits if c.k % s == 0]
    pick = subset_sum([len(orb) for orb, _ in good], p1)
    bad_all = tuple((f"f{j}", s) for orb, s in orbits if c.k % s != 0 for j in orb)
    plan = None if pick is None else tuple(good[i][0] for i in pick)
    return pick is None, (orbits, bad_all, p1, plan)


def obstruction(c: Configuration, G: PermGroup) -> ObstructionResult:
    """Decide the symmetric-adversary obstruction for ``c`` under the group ``G`` (see module)."""
    regime = c.regime
    unfree = tuple(f"r{i}" for i in range(c.n)
                   if any(not e.is_identity() and e.perm[i] == i for e in G.elements))
    subs = subgroups(G) if G.order > 1 else [G.elements]
    free = [H for H in subs if is_free_on_robots(H, c.n)]
    maximal = tuple(H for H in free if not any(len(K) > len(H) and set(H) <= set(K)
                                               for K in free))
    for H in free:                      # increasing order: the simplest adversary first
        hit, (orbits, bad, p1, plan) = _check_free(H, c)
        if hit:
            return ObstructionResult(True, regime, G.order, G.source, H, tuple(orbits), bad, p1,
                                     None, maximal, unfree, _argument(c, H, bad, p1, True))
    H = max(maximal, key=len)
    _, (orbits, bad, p1, plan) = _check_free(H, c)
    return ObstructionResult(False, regime, G.order, G.source, H, tuple(orbits), bad, p1, plan,
                             maximal, unfree, _argument(c, H, bad, p1, False))


def _argument(c: Configuration, H: Sequence[Element], bad: Sequence[tuple[str, int]],
              p1: int | None, found: bool) -> str:
    kind = _group_dict(H)["kind"]
    if not found:
        if len(H) == 1:
            return ("no nontrivial symmetry acts freely on the robots, so the symmetric "
                    "adversary has nothing to preserve")
        tail = (f"each circle can carry k = {c.k} robots as free H_f-orbits" if p1 is None
                else f"p1 = {p1} circles can be saturated by whole orbits of fixed points "
                     f"whose stabilizers divide k = {c.k}")
        return (f"the largest subgroup acting freely on the robots ({kind}, order {len(H)}) "
                f"admits an invariant final configuration: {tail}")
    head = (f"the adversary keeps a {kind} symmetry of order {len(H)} that fixes no robot, so "
            f"robots stay in free orbits of size {len(H)} (two images meeting is a collision)")
    if p1 is None:
        offenders = ", ".join(f"{lab} (|H_f| = {s})" for lab, s in bad[:4])
        return (f"{head}; a final configuration needs exactly k = {c.k} robots on C(f, rho) as "
                f"a union of free H_f-orbits, impossible at {offenders} since |H_f| does not "
                f"divide k")
    return (f"{head}; exactly p1 = floor(n/k) = {p1} saturated circles would have to be a union "
            f"of whole orbits of fixed points whose stabilizer order divides k = {c.k}, and no "
            f"such union has exactly {p1} fixed points")
