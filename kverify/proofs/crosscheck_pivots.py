"""Cross-check of Definition 6.2.1 (unsafe configurations, pivot positions) under the readings
of what it leaves undefined.

Definition 6.2.1 (seed line 2492): "If k is some odd integer and C(t) in I_3, then C(t) is said
to be an unsafe configuration ... Suppose f in F_y be the topmost fixed point. Let rho_1 in H_1 be
the point such that rho_1 in C(f, eta) and x(rho_1) - x(f) = 1/2 unit distance. Similarly, let
rho_2 be such a point in H_2." Three things are not defined: ``eta`` (never defined), which of the
two points of ``C(f, eta)`` on the vertical ``x = x(f) + 1/2`` is meant, and whether ``I_3`` (a
Chapter 3 class: R symmetric with a robot on the axis) or ``J_3`` is meant (reading
``fat.unsafe``; PivotSelection case 2 handles unsafe configurations with ``R_y = {}``, which
``I_3`` excludes). kverify reads ``eta = rho = 1/sin(pi/k)`` and the upper point
(``docs/interpretations.md`` "6.2 Pivot position").

What is checked, on every congruence class of the 3x3 patch (``1 <= n <= 4`` robots,
``1 <= m <= 3`` fixed points) with ``k in {1, 2, 3}``:

* **unsafe** -- :func:`kverify.algorithms.fat.algorithm_fat_robot.is_unsafe` under both readings
  of ``fat.unsafe`` against a recount (k odd; F mirrored about the vertical through ``F_c``;
  a fixed point on it; for ``I3`` also R mirrored and a robot on it);
* **pivot positions** -- the algorithm's
  (:func:`kverify.algorithms.fat.pivot_selection.pivot_positions`) and the classifier's
  (:func:`kverify.models.fat.pivot_positions`) points against the recount: on ``C(f, rho)``
  exactly, ``x - x(f) = +-1/2``, above ``f`` (or below it: reading
  ``fat.pivot-intersection=lower``), the local ``+x`` side first;
* **frames** -- the robots agree on the y-axis only: under the mirror ``x -> -x`` (and a
  translation) the two positions are exchanged, and they follow a translation.

Every unsafe configuration (under either reading) counts as a gap case (``eta`` undefined, two
candidate points), and the configurations on which the two readings of ``unsafe`` differ are
counted. The pivot positions are checked under both readings of ``fat.pivot-intersection``
(the point above ``f``, kverify's default, and the point below it).
"""

from __future__ import annotations

from typing import Any, Callable, Iterator, Sequence

from ..geometry import Point, norm2
from ..numbers import Q, sign

__all__ = ["GAP_TEXT", "pivot_items", "pivot_checks", "recount_unsafe", "recount_pivots",
           "MIRROR", "BOUND_PIVOTS", "BOUND_CF", "notation_items", "notation_checks",
           "recount_a", "recount_perfect", "perfect_checks", "BOUND_DOWN", "downward_items",
           "downward_checks", "BOUND_PIVOTSEL", "pivotsel_items", "pivotsel_checks",
           "BOUND_MODEL", "model_items", "model_checks", "move_point", "mirrored"]

BOUND_PIVOTS = ("every congruence class on the 3x3 square patch with 1 <= n <= 4 robots and "
                "1 <= m <= 3 fixed points, each with k in {1, 2, 3}, and its mirror image "
                "x -> -x and a translation (the fat robots agree on the y-axis only)")

GAP_TEXT = {
    "def-6.2.1": {
        "passage": "seed line 2492 (Definition 6.2.1): 'If k is some odd integer and C(t) in "
                   "I_3, then C(t) is said to be an unsafe configuration ... Let rho_1 in H_1 be "
                   "the point such that rho_1 in C(f, eta) and x(rho_1) - x(f) = 1/2 unit "
                   "distance'",
        "missing": "eta (never defined; kverify: eta = rho = 1/sin(pi/k)), which of the two "
                   "points of C(f, eta) on x = x(f) + 1/2 (reading fat.pivot-intersection; "
                   "kverify: the upper one), and I_3 versus J_3 (reading fat.unsafe)",
        "phrase": "unsafe configurations (under either reading of fat.unsafe), on each of "
                  "which the pivot positions need the undefined eta and a choice of "
                  "intersection"},
}

MIRROR = ((Q(-1), Q(0), Q(0), Q(1)), Q(1), Point(Q(3), Q(-2)))
"""The mirror x -> -x followed by a translation (orthogonal matrix, scale, translation)."""
SHIFT = ((Q(1), Q(0), Q(0), Q(1)), Q(1), Point(Q(5, 2), Q(7)))


def move_point(g: tuple, p: Point) -> Point:
    """``p`` moved by ``g = (orthogonal matrix, scale, translation)`` (:data:`MIRROR`, ...)."""
    m, s, t = g
    return Point(m[0] * p.x + m[1] * p.y, m[2] * p.x + m[3] * p.y) * s + t


def pivot_items() -> Iterator[tuple[Any, int]]:
    """(configuration, k) for every class of the definitions' 3x3 grid and k in {1, 2, 3}."""
    from .exhaustive import grid_configurations

    for c in grid_configurations(3, 4, 3, 1):
        for k in (1, 2, 3):
            yield c, k


def mirrored(pts: Sequence[Point], x0: Any) -> bool:
    """``pts`` is mirrored in the vertical ``x = x0`` (exact)."""
    s = set(pts)
    return all(Point(2 * x0 - p.x, p.y) in s for p in pts)


def recount_unsafe(R: tuple[Point, ...], F: tuple[Point, ...], k: int, reading: str) -> bool:
    """Definition 6.2.1's ``unsafe`` from the text, under ``fat.unsafe=reading``."""
    if k % 2 == 0:
        return False
    x0 = sum((f.x for f in F), Q(0)) / len(F)
    if not mirrored(F, x0) or not any(sign(f.x - x0) == 0 for f in F):
        return False                                           # not J3
    if reading == "J3":
        return True
    return mirrored(R, x0) and any(sign(r.x - x0) == 0 for r in R)


def recount_pivots(F: tuple[Point, ...], k: int,
                   side: str = "upper") -> tuple[Point, Point] | None:
    """The two pivot positions (local ``+x`` first) with ``eta = rho``, the upper points (the
    lower ones with ``side="lower"``: reading ``fat.pivot-intersection``)."""
    from ..geometry.radii import rho_fat
    from ..numbers import sqrt

    x0 = sum((f.x for f in F), Q(0)) / len(F)
    fy = [f for f in F if sign(f.x - x0) == 0]
    if not fy:
        return None
    top = fy[0]
    for f in fy[1:]:
        if sign(f.y - top.y) > 0:
            top = f
    rho = rho_fat(k)
    # the two points of C(top, rho) on x = x(top) + 1/2: y = y(top) +- sqrt(rho^2 - 1/4)
    dy = sqrt(rho * rho - Q(1, 4))
    if side == "lower":
        dy = -dy
    return Point(top.x + Q(1, 2), top.y + dy), Point(top.x - Q(1, 2), top.y + dy)


def _classifier_points(R: tuple[Point, ...], F: tuple[Point, ...], k: int,
                       side: str = "upper") -> list[Point] | None:
    from ..configuration import Configuration
    from ..models.fat import pivot_positions as model_pivots
    from ..models.one_axis import one_axis_facts
    from ..numbers.parse import parse_number

    c = Configuration(R, F, k)
    out = model_pivots(c, one_axis_facts(c), side)
    if out is None:
        return None
    return [Point(parse_number(p["point"][0]), parse_number(p["point"][1])) for p in out]


def _dumps(R: tuple, F: tuple, k: int) -> str:
    from ..configuration import Configuration
    from ..fileformat import dumps

    return dumps(Configuration(R, F, k))


def pivot_checks(item: tuple[Any, int], rec: Callable[..., None]) -> None:
    """Definition 6.2.1 on one (configuration, k) (module docstring)."""
    from ..algorithms.fat.algorithm_fat_robot import is_unsafe
    from ..algorithms.fat.view import FatView
    from ..readings import Readings

    claim = "def-6.2.1"
    c, k = item
    R, F = tuple(c.robots), tuple(c.fixed)
    if not R:
        return
    what = _dumps(R, F, k)
    unsafe = {}
    for reading in ("J3", "I3"):
        v = FatView.of(R, 0, F, k, Readings((("fat.unsafe", reading),)))
        got, want = is_unsafe(v), recount_unsafe(R, F, k, reading)
        unsafe[reading] = want
        rec(claim, f"unsafe ({reading})", got == want,
            f"{what}: unsafe under fat.unsafe={reading}: {got}, recount {want}", positive=want)
    if unsafe["J3"] or unsafe["I3"]:
        rec(claim, "gap", True, f"{what}: unsafe: the pivot positions need eta", positive=True)
    rec(claim, "readings differ", True, "", positive=unsafe["J3"] != unsafe["I3"])
    for side in ("upper", "lower"):
        _pivot_side_checks(R, F, k, side, what, rec)


def _pivot_side_checks(R: tuple[Point, ...], F: tuple[Point, ...], k: int, side: str,
                       what: str, rec: Callable[..., None]) -> None:
    """The pivot positions under ``fat.pivot-intersection=side``: the algorithm's and the
    classifier's against the recount, on ``C(f, rho)`` on that side of ``f``, and under the
    mirror ``x -> -x`` and a translation."""
    from ..algorithms.fat.pivot_selection import pivot_positions
    from ..algorithms.fat.view import FatView
    from ..geometry.radii import rho_fat
    from ..numbers.order import ExactKey
    from ..readings import Readings

    claim = "def-6.2.1"
    rd = Readings((("fat.pivot-intersection", side),))
    want_p = recount_pivots(F, k, side)
    got_p = pivot_positions(FatView.of(R, 0, F, k, rd))
    rec(claim, "pivot positions (algorithm)", got_p == want_p,
        f"{what}: pivot positions ({side}) {got_p}, recount {want_p}",
        positive=want_p is not None)
    if want_p is None:
        return
    rho = rho_fat(k)
    top = max((f for f in F if sign(f.x - want_p[0].x + Q(1, 2)) == 0),
              key=lambda f: ExactKey(f.y))
    above = 1 if side == "upper" else -1
    ok = all(sign(norm2(p - top) - rho * rho) == 0 and sign(p.y - top.y) == above
             for p in want_p) \
        and sign(want_p[0].x - top.x - Q(1, 2)) == 0 and sign(want_p[1].x - top.x + Q(1, 2)) == 0
    rec(claim, f"on C(f, rho), x = x(f) +- 1/2, {'above' if above > 0 else 'below'} f", ok,
        f"{what}: recount ({side}) {want_p}")
    cls_p = _classifier_points(R, F, k, side)
    rec(claim, "pivot positions (classifier)", cls_p == list(want_p),
        f"{what}: classifier ({side}) {cls_p}, recount {want_p}", positive=True)
    for name, g, swap in (("mirror x -> -x + translation", MIRROR, True),
                          ("translation", SHIFT, False)):
        mR = tuple(move_point(g, r) for r in R)
        mF = tuple(move_point(g, f) for f in F)
        moved = pivot_positions(FatView.of(mR, 0, mF, k, rd))
        image = (move_point(g, want_p[1]), move_point(g, want_p[0])) if swap else \
            (move_point(g, want_p[0]), move_point(g, want_p[1]))
        rec(claim, "frames", moved == image,
            f"{what} under {name} ({side}): pivot positions {moved}, image {image}",
            positive=True)


# ------------------------------------------------------------------ Section 6.4.3's notation
GAP_TEXT["def-6.4.3-circleformation"] = {
    "passage": "seed lines 2584-2590 (Section 6.4.3): 'A_i(t) = {R_j | R_j(t) in C(f_a, rho) "
               "where f_a in F be such that gamma(f_a) >= gamma(f_i)} ... beta_a be the vertex "
               "of P_i in A_max ... let a_j in HL_j(t) denote the point that lies at the closest "
               "distance from R_j such that script-R(R_j(t) = a_j, beta_a) is empty'",
    "missing": "A_max (never defined; kverify: beta_a is the empty vertex of P_i of highest "
               "rank), the garbled strip script-R(R_j(t) = a_j, beta_a) (kverify: R(a_j "
               "beta_a) without R_j's own disk), and the exact a_j, a root of a degree-6 "
               "polynomial kverify's numbers do not build (reading fat.a_j: the closest point "
               "of a grid x0 + gZ, g = 1/4 or 1)",
    "phrase": "views in which a robot outside A_i needs a_j towards beta_a (A_max undefined, "
              "a_j read on a grid)"}

BOUND_CF = ("every fixed set of the 3x3 square patch scaled by 4 with 1 <= m <= 3 fixed points "
            "(congruence classes), k in {1, 2} (k = 3 with m <= 2), each fixed point's circle C(f, rho) holding "
            "0, 1 or k robots on the first vertices of P_i, plus one free robot 1/2 to the side "
            "of F_c, at y(f_l) - (rho + 1) or just below it; every reading of fat.A_i and "
            "fat.a_j")


def notation_items(side: int = 3, max_m: int = 3,
                   ks: tuple[int, ...] = (1, 2, 3)) -> Iterator[tuple[Any, int]]:
    """(configuration, k) items of :data:`BOUND_CF` (robots on the first vertices of the
    polygons of a view without pivot; duplicates dropped); ``side``, ``max_m`` and ``ks``
    choose another family (the proposal's check: the 4x4 patch with m <= 2)."""
    from itertools import product

    from ..algorithms.fat.circle_formation import polygon
    from ..algorithms.fat.view import FatView
    from ..configuration import Configuration
    from ..geometry.radii import rho_fat
    from .exhaustive import grid_configurations

    seen: set = set()
    for base in grid_configurations(side, 1, max_m, 1):
        F = tuple(Point(f.x * 4, f.y * 4) for f in base.fixed)
        if F in seen:
            continue
        seen.add(F)
        for k in ks:
            if k == 3 and len(F) == 3:
                continue                      # bounded: k = 3 (irrational rho) on m <= 2
            v0 = FatView.of((), 0, F, k)
            polys = [polygon(v0, j) for j in range(len(F))]
            rho = rho_fat(k)
            low = min((f.y for f in F), key=_exact)
            fc_x = sum((f.x for f in F), Q(0)) / len(F)
            for fill in product(*[sorted({0, 1, k}) for _ in F]):
                on = [p for j, s in enumerate(fill) for p in polys[j][:s]]
                for free_y in (low - rho - 1, low - rho - 1 - Q(1, 3)):
                    R = tuple(on) + (Point(fc_x + Q(1, 2), free_y),)
                    if len(set(R)) == len(R):
                        yield Configuration(R, F, 1), k


def _exact(x: Any) -> Any:
    from ..numbers.order import ExactKey

    return ExactKey(x)


def recount_a(v: Any, j: int, beta: Point, g: Any) -> tuple[Point, ...]:
    """``a_j`` by brute force: every point of ``HL_j`` on the grid ``x0 + g Z`` within the
    search span of :func:`kverify.algorithms.fat.circle_formation.a_point`, the strip to
    ``beta`` tested for each, the closest kept (two on a tie)."""
    import math

    from ..algorithms.fat.free_path import strip_empty
    from ..numbers import to_rational

    r = v.R[j]
    span = max((abs(p.x - r.x) for p in v.R + v.F), key=_exact)
    limit = span + 2 * (v.k + 1) + 4
    x0, rx = to_rational(v.x0), to_rational(r.x)
    lim = to_rational(limit)
    if x0 is None or rx is None or lim is None:
        return ()
    lo = math.floor((rx - lim - x0) / g) - 1
    hi = math.ceil((rx + lim - x0) / g) + 1
    pts = [Point(x0 + g * z, r.y) for z in range(lo, hi + 1)]
    pts = [p for p in pts if sign(abs(p.x - r.x) - limit) <= 0
           and strip_empty(v.R, p, beta, v.readings, (j,))]
    if not pts:
        return ()
    d = min((abs(p.x - r.x) for p in pts), key=_exact)
    return tuple(sorted((p for p in pts if sign(abs(p.x - r.x) - d) == 0),
                        key=lambda p: _exact(p.x)))


def notation_checks(item: tuple[Any, int], rec: Callable[..., None]) -> None:
    """Section 6.4.3's notation on one (configuration, k): ``A_i`` under both readings of
    ``fat.A_i`` (recounted from the circles: ``|R_j - f_a|^2 = rho^2``), ``f_l``, C1, C2 and
    ``B_i`` (recounted from their formulas), and ``a_j`` under both grids of ``fat.a_j`` for the
    free robot towards the highest-rank empty vertex of each unsaturated ``P_i`` (recounted by
    brute force over the grid)."""
    from ..algorithms.fat.circle_formation import (A_set, B_set, a_point, c2, f_low, polygon,
                                                   top_empty_vertex)
    from ..algorithms.fat.view import FatView, cmp_rank
    from ..readings import Readings

    claim = "def-6.4.3-circleformation"
    c, k = item
    R, F = tuple(c.robots), tuple(c.fixed)
    what = _dumps(R, F, k)
    for a_i in ("rank", "saturated"):
        v = FatView.of(R, 0, F, k, Readings((("fat.A_i", a_i),)))
        rho2 = v.rho * v.rho
        circ = [[i for i, r in enumerate(R) if sign(norm2(r - f) - rho2) == 0] for f in F]
        low = [b for b in range(len(F))
               if all(cmp_rank(v, F[b], F[a]) <= 0 for a in range(len(F)))]
        rec(claim, "f_l", f_low(v) in low, f"{what}: f_l {f_low(v)}, minimum rank {low}")
        lim = F[low[0]].y - v.rho - 1
        for i in range(len(F)):
            if a_i == "rank":
                fs = [a for a in range(len(F)) if cmp_rank(v, F[a], F[i]) >= 0]
            else:
                fs = [a for a in range(len(F)) if a == i or len(circ[a]) >= k]
            want_a = frozenset(r for a in fs for r in circ[a])
            got_a = A_set(v, i)
            rec(claim, f"A_i ({a_i})", got_a == want_a,
                f"{what}, k = {k}: A_{i} {sorted(got_a)}, recount {sorted(want_a)}",
                positive=0 < len(want_a) < len(R))
            want_b = frozenset(j for j in range(len(R)) if j not in want_a
                               and sign(R[j].y - lim) >= 0)          # C1: no pivot here
            got_b = B_set(v, i, range(len(R)))
            rec(claim, f"B_i ({a_i})", got_b == want_b,
                f"{what}, k = {k}: B_{i} {sorted(got_b)}, recount {sorted(want_b)}",
                positive=bool(want_b) and len(want_b) < len(R) - len(want_a))
        rec(claim, "C2", c2(v, len(R) - 1) == (sign(R[-1].y - lim) >= 0),
            f"{what}: C2 of the free robot", positive=sign(R[-1].y - lim) == 0)
    free = len(R) - 1
    needed = False
    for grid, g in (("grid-1/4", Q(1, 4)), ("grid-1", Q(1))):
        v = FatView.of(R, 0, F, k, Readings((("fat.a_j", grid),)))
        for i in v.unsaturated:
            top = top_empty_vertex(v, polygon(v, i))
            if not top:
                continue
            beta = polygon(v, i)[top[0]]
            needed = True
            got = a_point(v, free, beta)
            want = recount_a(v, free, beta, g)
            rec(claim, f"a_j ({grid})", tuple(sorted(got, key=lambda p: _exact(p.x))) == want,
                f"{what}, k = {k}: a_j towards {beta}: {got}, brute force {want}",
                positive=bool(want) and want[0] != R[free])
    if needed:
        rec(claim, "gap", True, f"{what}, k = {k}: a_j needs A_max and the exact root",
            positive=True)


# ------------------------------------------------------------------ Definition 6.4.2
def _rank_above(p: Point, q: Point, x0: Any) -> bool:
    """``gamma(p) > gamma(q)`` without an x-axis agreement (Section 3.2: the higher point; on
    one horizontal line the point farther from the y-axis)."""
    s = sign(p.y - q.y)
    if s != 0:
        return s > 0
    return sign(abs(p.x - x0) - abs(q.x - x0)) > 0


def recount_perfect(R: tuple[Point, ...], f: Point, P: tuple[Point, ...], rho: Any,
                    x0: Any) -> bool:
    """Definition 6.4.2 from the text: every robot on ``C(f, rho)`` is at a vertex of ``P``,
    and no empty vertex ranks above an occupied one."""
    on = [r for r in R if sign(norm2(r - f) - rho * rho) == 0]
    if any(r not in P for r in on):
        return False
    empty = [p for p in P if p not in set(R)]
    return not any(_rank_above(e, r, x0) for e in empty for r in on)


def perfect_checks(item: tuple[Any, int], rec: Callable[..., None]) -> None:
    """Definition 6.4.2 on one (configuration, k) of :func:`notation_items` and two variants
    (the same circles filled from their last vertices, so that an empty vertex may rank above
    an occupied one; and one more robot on ``C(f_0, rho)`` off the vertices, at
    ``f_0 + rho (3/5, 4/5)``), under both readings of ``fat.polygon``: the polygon ``P_i`` (k
    vertices on ``C(f_i, rho)``, neighbours 2 apart, the top vertex or top edge per reading)
    and :func:`kverify.algorithms.fat.circle_formation.is_perfect` against
    :func:`recount_perfect` for every fixed point."""
    from ..algorithms.fat.circle_formation import is_perfect, polygon
    from ..algorithms.fat.view import FatView
    from ..readings import Readings

    claim = "def-6.4.2"
    c, k = item
    R0, F = tuple(c.robots), tuple(c.fixed)
    for reading in ("top-edge-if-even", "top-vertex"):
        rd = Readings((("fat.polygon", reading),))
        v0 = FatView.of((), 0, F, k, rd)
        polys = [polygon(v0, j) for j in range(len(F))]
        rho = v0.rho
        for j, P in enumerate(polys):
            f = F[j]
            ok = len(P) == k and all(sign(norm2(p - f) - rho * rho) == 0 for p in P) and (
                k == 1 or all(sign(min(norm2(p - q) for q in P if q != p) - 4) == 0
                              for p in P))
            top = Point(f.x, f.y + rho)
            if reading == "top-vertex" or k % 2 == 1:
                ok = ok and top in P
            else:
                ok = ok and top not in P and all(
                    Point(2 * f.x - p.x, p.y) in P for p in P)       # symmetric, an edge on top
            rec(claim, f"polygon ({reading})", ok, f"{_dumps(R0, F, k)}: P_{j} {P}",
                positive=k > 1)
        on_any = {r for r in R0 for f in F if sign(norm2(r - f) - rho * rho) == 0}
        free = tuple(r for r in R0 if r not in on_any)
        fills = [[p for p in P if p in set(R0)] for P in polys]
        reversed_fill = tuple(p for P, fl in zip(polys, fills) for p in P[len(P) - len(fl):])
        extra = Point(F[0].x + rho * Q(3, 5), F[0].y + rho * Q(4, 5))
        variants = [R0, reversed_fill + free]
        if extra not in R0:
            variants.append(R0 + (extra,))
        for R in variants:
            if len(set(R)) != len(R) or not R:
                continue
            v = FatView.of(R, 0, F, k, rd)
            for j in range(len(F)):
                got = is_perfect(v, j)
                want = recount_perfect(R, F[j], polys[j], rho, v.x0)
                occupied = any(sign(norm2(r - F[j]) - rho * rho) == 0 for r in R)
                rec(claim, f"perfect ({reading})", got == want,
                    f"{_dumps(R, F, k)}: C(f_{j}) perfect {got}, recount {want}",
                    positive=occupied and not want)


# ------------------------------------------------------------------ DownwardMovement (6.4.1)
GAP_TEXT["def-6.4.1-downward"] = {
    "passage": "seed line 2553 (Section 6.4.1): 'q_j(t) ... on HL_j(t) such that gamma(R_j(t)) "
               "< gamma(q_j(t)) and d(R_j(t), q_j(t)) = 2'",
    "missing": "which point q_j is for a robot on the y-axis without an x-axis agreement (both "
               "sides raise the rank alike; kverify offers both), and the step: 2 as defined "
               "or 'one unit' as the prose of line 2535 says (reading fat.step)",
    "phrase": "robots on the y-axis whose q_j the text leaves open (both sides offered)"}

BOUND_DOWN = ("every set of 1 to 4 robots on the 3x3 grid of step 2 (disks of radius 1, "
              "neighbours touching) with F = {(2, 30)} (the y-axis x = 2 through the middle "
              "column), k = 1: every robot as R_j, no pivot or each other robot as the pivot, "
              "every reading of fat.step and fat.intersects")


def downward_items(cols: int = 3, rows: int = 3) -> Iterator[tuple[Point, ...]]:
    """The robot sets of :data:`BOUND_DOWN` (``cols`` x ``rows`` cells of step 2; odd ``cols``
    put the middle column on the y-axis of :func:`downward_checks`' fixed point)."""
    from itertools import combinations

    cells = [Point(Q(2 * x), Q(2 * y)) for x in range(cols) for y in range(rows)]
    for n in range(1, 5):
        yield from combinations(cells, n)


def _recount_chain(v: Any, j: int, ends: Callable[[int], tuple[Point, ...]]) -> frozenset[int]:
    """The least set closed under the base and constructor cases of line 2541-2557, by
    iterating the whole set to a fixed point (not a work list)."""
    from ..algorithms.fat.free_path import strip_robots

    members: set[int] = set()
    while True:
        sources = [j] + sorted(members)
        new = {b for i in sources for e in ends(i)
               for b in strip_robots(v.R, v.R[i], e, v.readings, exclude=(i,))} - {j}
        if new <= members:
            return frozenset(members)
        members |= new


def downward_checks(R: tuple[Point, ...], rec: Callable[..., None],
                    axis: Any = None) -> None:
    """Section 6.4.1's p_j, q_j, M_j, N_j and the moves of DownwardMovement on the robot set
    ``R`` (module :data:`BOUND_DOWN`), against a recount from the text."""
    from ..algorithms.fat.downward_movement import chain, downward_movement, p_point, q_points
    from ..algorithms.fat.view import FatView
    from ..readings import Readings

    claim = "def-6.4.1-downward"
    x0 = Q(2) if axis is None else axis
    F = (Point(x0, Q(30)),)
    what = _dumps(R, F, 1)
    for stp in ("2", "1"):
        s = Q(int(stp))
        for touch in ("interior", "closed"):
            rd = Readings((("fat.intersects", touch), ("fat.step", stp)))
            base = FatView.of(R, 0, F, 1, rd)
            for j, r in enumerate(R):
                p = Point(r.x, r.y - s)
                side = sign(r.x - x0)
                q = ((Point(r.x + s, r.y), Point(r.x - s, r.y)) if side == 0
                     else (Point(r.x + side * s, r.y),))
                rec(claim, f"p_j, q_j (step {stp})",
                    p_point(base, j) == p and q_points(base, j) == q,
                    f"{what}: R_{j}: p {p_point(base, j)}, q {q_points(base, j)}; recount {p}, {q}")
                if side == 0 and stp == "2" and touch == "interior":
                    rec(claim, "gap", True, f"{what}: R_{j} on the y-axis: two q_j",
                        positive=True)
                for pivot in [None] + [a for a in range(len(R)) if a != j]:
                    v = base if pivot is None else base.with_(pivot=pivot)
                    tag = f"step {stp}, {touch}"

                    def qs(i: int) -> tuple[Point, ...]:
                        return q_points(v, i)
                    M = _recount_chain(v, j, lambda i: (p_point(v, i),))
                    N = _recount_chain(v, j, qs)
                    ok = chain(v, j, "p") == M and chain(v, j, "q") == N
                    rec(claim, f"M_j, N_j ({tag})", ok,
                        f"{what}: R_{j}, pivot {pivot}: M {sorted(chain(v, j, 'p'))}, N "
                        f"{sorted(chain(v, j, 'q'))}; recount {sorted(M)}, {sorted(N)}",
                        positive=len(M) > 1)
                    want: list[tuple[int, tuple[Point, ...]]]
                    if not M:
                        want = [(j, (p_point(v, j),))]
                    elif pivot is not None and pivot in M:
                        if not N:
                            want = [(j, q_points(v, j))]
                        else:
                            far = max(norm2(R[a] - r) for a in N)
                            want = [(a, q_points(v, a)) for a in sorted(N)
                                    if sign(norm2(R[a] - r) - far) == 0]
                    else:
                        low_y = min(R[a].y for a in M)
                        at = [a for a in M if sign(R[a].y - low_y) == 0]
                        near = min(abs(R[a].x - x0) for a in at)
                        want = [(a, (p_point(v, a),)) for a in sorted(at)
                                if sign(abs(R[a].x - x0) - near) == 0]
                    got = sorted((m.robot, tuple(m.dests)) for m in downward_movement(v, j))
                    rec(claim, f"moves ({tag})", got == sorted(want),
                        f"{what}: R_{j}, pivot {pivot}: moves {got}, recount {sorted(want)}",
                        positive=bool(M))


# ------------------------------------------------------------------ PivotSelection (6.4.2)
GAP_TEXT["def-6.4.2-pivotsel"] = {
    "passage": "seed lines 2567-2581 (Section 6.4.2): '... Since C(t) not in U4, it must be "
               "asymmetric ... the topmost robot in R_y(t) that can be moved horizontally half "
               "a unit distance away from the y-axis'",
    "missing": "what 'can be moved' means (kverify: a free path, Definition 6.4.1) and to which "
               "side (kverify: either, the adversary picks), and any move when the "
               "configuration is in U4 (case 2 presumes it is not; kverify: no move, reported)",
    "phrase": "configurations on which PivotSelection needs an undefined step (an axis robot "
              "stepping aside to an unnamed side, or case 2 in U4)"}

BOUND_PIVOTSEL = ("every set of 1 to 4 robots on the 3x3 grid of step 2 (disks of radius 1) with "
                  "F = {(2, 9)} on the y-axis x = 2 (J3), k in {1, 3}: PivotSelection before "
                  "the pivot is placed, every reading of fat.escape and fat.intersects")


def pivotsel_items() -> Iterator[tuple[tuple[Point, ...], int]]:
    """(robots, k) items of :data:`BOUND_PIVOTSEL`."""
    for R in downward_items():
        for k in (1, 3):
            yield R, k


def pivotsel_checks(item: tuple[tuple[Point, ...], int], rec: Callable[..., None],
                    axis_x: Any = None) -> None:
    """PivotSelection (Section 6.4.2) on one (robots, k), against the cases recounted from the
    text: ``R_a``, ``R_b`` (closest to the pivot positions; ties topmost, then closest to the
    y-axis), case 1 (the closer moves), cases 2 / 3(i) (the side of the topmost asymmetric
    robot), case 3(ii) (the topmost axis robot with a free path half a unit (or one unit:
    fat.escape) aside, else DownwardMovement of the minimum-rank axis robot)."""
    from ..algorithms.fat.circle_formation import Undefined
    from ..algorithms.fat.downward_movement import downward_movement
    from ..algorithms.fat.free_path import free_path
    from ..algorithms.fat.pivot_selection import pivot_selection
    from ..algorithms.fat.view import FatView
    from ..readings import Readings

    claim = "def-6.4.2-pivotsel"
    R, k = item
    x0 = Q(2) if axis_x is None else axis_x
    F = (Point(x0, Q(9)),)
    what = _dumps(R, F, k)
    pos = recount_pivots(F, k)
    assert pos is not None
    if any(r in pos for r in R):
        return                                          # the pivot is placed already

    def nearest(p: Point) -> list[int]:
        d = min(norm2(r - p) for r in R)
        at = [i for i, r in enumerate(R) if sign(norm2(r - p) - d) == 0]
        top = max((R[i].y for i in at), key=_exact)
        at = [i for i in at if sign(R[i].y - top) == 0]
        near = min((abs(R[i].x - x0) for i in at), key=_exact)
        return [i for i in at if sign(abs(R[i].x - x0) - near) == 0]

    mirror = {Point(2 * x0 - r.x, r.y) for r in R}
    symmetric = mirror == set(R)
    axis = [i for i, r in enumerate(R) if sign(r.x - x0) == 0]
    gap = False
    for esc in ("1/2", "1"):
        e = Q(1, 2) if esc == "1/2" else Q(1)
        for touch in ("interior", "closed"):
            rd = Readings((("fat.escape", esc), ("fat.intersects", touch)))
            v = FatView.of(R, 0, F, k, rd)
            tag = f"escape {esc}, {touch}"
            ra, rb = nearest(pos[0]), nearest(pos[1])
            c = sign(norm2(R[ra[0]] - pos[0]) - norm2(R[rb[0]] - pos[1]))
            want: list[tuple[int, tuple[Point, ...]]] | None
            if c != 0:
                who, p = (ra, pos[0]) if c < 0 else (rb, pos[1])
                want = [(i, (p,)) for i in who]
            elif not axis or not symmetric:
                asym = [i for i, r in enumerate(R) if r not in mirror]
                if not asym:
                    want = None                              # U4: case 2 has no move
                else:
                    top = max((R[i].y for i in asym), key=_exact)
                    at = [i for i in asym if sign(R[i].y - top) == 0]
                    near = min((abs(R[i].x - x0) for i in at), key=_exact)
                    rl = [i for i in at if sign(abs(R[i].x - x0) - near) == 0][0]
                    who, p = (ra, pos[0]) if sign(R[rl].x - x0) > 0 else (rb, pos[1])
                    want = [(i, (p,)) for i in who]
            else:
                movable = [(i, tuple(d for d in (Point(R[i].x + e, R[i].y),
                                                 Point(R[i].x - e, R[i].y))
                                     if free_path(R, i, d, rd))) for i in axis]
                movable = [(i, ds) for i, ds in movable if ds]
                if movable:
                    gap = gap or any(len(ds) == 2 for _, ds in movable)
                    top = max((R[i].y for i, _ in movable), key=_exact)
                    want = [(i, ds) for i, ds in movable if sign(R[i].y - top) == 0]
                else:
                    low = min((R[i].y for i in axis), key=_exact)
                    want = [(m.robot, tuple(m.dests)) for i in axis if sign(R[i].y - low) == 0
                            for m in downward_movement(v, i)]
            try:
                got: list | None = sorted((m.robot, tuple(m.dests)) for m in pivot_selection(v))
            except Undefined:
                got = None
            if want is None:
                gap = True
            rec(claim, f"moves ({tag})", got == (None if want is None else sorted(want)),
                f"{what}: PivotSelection {got}, recount {want}", positive=c == 0)
    if gap:
        rec(claim, "gap", True, f"{what}: an undefined step", positive=True)


# ------------------------------------------------------------------ the model of Section 6.2
GAP_TEXT["def-6.2-model"] = {
    "passage": "seed lines 2440-2462 (Section 6.2): 'Each robot is a unit disk ... R_i(t) "
               "denotes the centre ... C(t) is said to be symmetric if R(t) u F is symmetric "
               "about the y-axis'",
    "missing": "whether the initial disks may overlap (not stated; kverify requires centres at "
               "least 2 apart, touching allowed, kverify.models.fat.preconditions) and whether "
               "the y-axis passes through F_c (taken from Section 3.2)",
    "phrase": "configurations whose initial disks overlap (a case the text neither allows nor "
              "excludes; kverify reports them as outside the model)"}

BOUND_MODEL = ("every congruence class on the 3x3 square patch with 1 <= n <= 4 robots and "
               "1 <= m <= 3 fixed points, as placed (disks of radius 1 on a grid of step 1: "
               "overlapping) and scaled by 2 (touching) and by 3, k in {1, 2}; each under the "
               "mirror x -> -x with a translation and a translation (the robots agree on the "
               "y-axis direction only)")


def model_items() -> Iterator[tuple[Any, int]]:
    """(configuration, k) items of :data:`BOUND_MODEL`."""
    from ..configuration import Configuration
    from .exhaustive import grid_configurations

    # the most robots first: a prefix of the scan (a planted violation's) meets overlaps
    for c in sorted(grid_configurations(3, 4, 3, 1), key=lambda c: -len(c.robots)):
        for s in (1, 2, 3):
            R = tuple(Point(r.x * s, r.y * s) for r in c.robots)
            F = tuple(Point(f.x * s, f.y * s) for f in c.fixed)
            for k in (1, 2):
                yield Configuration(R, F, 1), k


def model_checks(item: tuple[Any, int], rec: Callable[..., None]) -> None:
    """Section 6.2's model on one (configuration, k): "C(t) symmetric" (the classifier's
    :attr:`kverify.models.one_axis.OneAxisFacts.symmetric` and the algorithm's view) against
    the mirror image of ``R u F`` about the vertical through ``F_c``; two robots of equal rank
    are exactly mirror images; a robot lies on ``C(f, rho)`` iff its centre does; overlapping
    disks are reported by :func:`kverify.models.fat.preconditions` exactly when two centres are
    closer than 2; all of it unchanged under the mirror and a translation."""
    from ..algorithms.fat.view import FatView, rank_key
    from ..configuration import Configuration
    from ..models.fat import preconditions
    from ..models.one_axis import one_axis_facts

    claim = "def-6.2-model"
    c, k = item
    R, F = tuple(c.robots), tuple(c.fixed)
    if not R:
        return
    what = _dumps(R, F, k)
    conf = Configuration(R, F, k)
    x0 = sum((f.x for f in F), Q(0)) / len(F)

    def mirrored(pts: tuple[Point, ...]) -> bool:
        return {Point(2 * x0 - p.x, p.y) for p in pts} == set(pts)

    want_sym = mirrored(F) and mirrored(R)
    got_sym = one_axis_facts(conf).symmetric
    v = FatView.of(R, 0, F, k)
    rec(claim, "symmetric", got_sym == want_sym and (
        (v.cls != "J1" and v.r_symmetric) == want_sym),
        f"{what}: symmetric (classifier {got_sym}, view {v.cls}, {v.r_symmetric}), recount "
        f"{want_sym}", positive=want_sym)
    for a in range(len(R)):
        for b in range(a + 1, len(R)):
            ka, kb = rank_key(v, R[a]), rank_key(v, R[b])
            same = sign(ka[0] - kb[0]) == 0 and sign(ka[1] - kb[1]) == 0
            mirror = R[b] == Point(2 * x0 - R[a].x, R[a].y)
            rec(claim, "equal rank iff mirror images", same == mirror,
                f"{what}: r{a}, r{b}: equal rank {same}, mirror images {mirror}",
                positive=mirror)
    rho2 = v.rho * v.rho
    for j, f in enumerate(F):
        want_on = tuple(i for i, r in enumerate(R) if sign(norm2(r - f) - rho2) == 0)
        rec(claim, "on a circle iff the centre is", v.on_circle_of(j) == want_on,
            f"{what}: C(f{j}) robots {v.on_circle_of(j)}, recount {want_on}",
            positive=bool(want_on))
    overlap = any(sign(norm2(R[a] - R[b]) - 4) < 0 for a in range(len(R))
                  for b in range(a + 1, len(R)))
    flagged = any("overlap" in s for s in preconditions(conf))
    rec(claim, "overlap reported", flagged == overlap, f"{what}: overlap {overlap}, "
        f"reported {flagged}", positive=overlap)
    if overlap and k == 1:
        rec(claim, "gap", True, f"{what}: overlapping initial disks", positive=True)
    for name, g in (("mirror x -> -x + translation", MIRROR), ("translation", SHIFT)):
        mc = Configuration(tuple(move_point(g, r) for r in R), tuple(move_point(g, f) for f in F), k)
        rec(claim, "frames", one_axis_facts(mc).symmetric == got_sym and (
            FatView.of(mc.robots, 0, mc.fixed, k).cls == v.cls),
            f"{what} under {name}: symmetric {one_axis_facts(mc).symmetric}, unmoved {got_sym}")
