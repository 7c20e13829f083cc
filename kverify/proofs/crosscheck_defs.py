"""Implementation cross-checks of Section 3.5 (V_j) and Definitions 4.2.1 (views), 4.2.4, 5.2.1,
5.3.2 (master rays) and 6.4.1 (free paths).

A definition cannot be true or false; what can be checked is that kverify's implementation of
it agrees with independent readings of the same text and has the properties the text relies
on. Every comparison is exact (signs by :func:`kverify.numbers.sign`), on every congruence class
of the 3x3 square patch with ``1 <= n <= 4`` robots and ``1 <= m <= 3`` fixed points
(:func:`kverify.proofs.exhaustive.grid_configurations`, k = 1) and of the 4x4 patch with one robot
and 3 or 4 fixed points (FCHIR and the FREFL gap occur there), each also moved by four
similarities (:data:`SIMILARITIES`: rational rotations, a reflection, a scaling, translations).

``def-4.2.1-view`` (:mod:`kverify.symmetry.views`), three readings:

* **sweep** -- the order of ``S = R u F`` in ``V+(s_i)`` and ``V-(s_i)`` against a sort by a
  comparator written from the text (half-planes and cross products: "the order met when the ray
  ``Ray(F_c, s_i)`` rotates by 2 pi", "simultaneous points ... closest first", "a robot on a fixed
  point precedes the fixed point"): the (distance, r/f) sequence and the groups of equal angle;
* **symmetry** -- two points with a ray have equal views iff an isometry of the coloured set
  ``R u F`` maps one onto the other (:func:`kverify.symmetry.brute_force_group`, the reference
  implementation that tries every candidate isometry): the property Lemmas 4.2.1 and 4.2.2 and
  every "minimum view" tie-break rely on;
* **frames** -- the order of the points by view is the same after each similarity (the robots
  are disoriented and share no unit: every robot must rank the points alike).

``def-4.2.4-agreements`` (:mod:`kverify.symmetry.notions`):

* **frames** -- the global y-axis (FASYM, FREFL) and the wedges W_1 (FCHIR) and W_2 (FMULT)
  computed on a moved configuration are the images of those computed on the configuration
  (origin, direction of the y-axis, wedge boundaries and local y-axes; W_1's agreed chirality
  is reversed exactly by the reflection);
* **uniqueness** -- the tie-breaks leave one choice (FASYM: one farthest fixed point of minimum
  view; FREFL: the chosen pair's two views);
* **gap** -- FREFL configurations whose fixed points all lie on ``L`` (no symmetric pair off
  ``F_c``): the text leaves the positive direction undefined (seed line 1170); they are counted
  and the evidence is ``gap``, with kverify's extrapolation named (``docs/interpretations.md``).

``def-5.3.2`` (:func:`kverify.symmetry.notions.master_rays`), under both readings of the master
ray (the literal "highest configuration view", seed line 1811, and the "minimum configuration
view" of line 1924, kverify's default; ``docs/interpretations.md`` 5.3.2): the chosen fixed points
are one orbit of the brute-force group of ``F``, each ray lists the fixed points on it, and the
choice is frame-independent.

``def-5.2.1-notation`` (:mod:`kverify.algorithms.opaque_notions`): the rays ``F``, ``xi``, the
circle ``C(F_c, p xi)`` and the opaque models' ``rho`` against recounts (brute-force minimum
enclosing circle, integer steps for ``p``); the rays frame-independent. ``VR`` / ``VF`` are
plain counts of what the snapshot holds and are not compared.

``def-6.4.1`` (:mod:`kverify.algorithms.fat.free_path`, :mod:`kverify.geometry.strips`): which
unit disks meet ``R(R_j q)``, under each reading of ``fat.strip`` and ``fat.intersects``, against
an explicit rectangle (corners built with the unit normal, inside by half-planes, else the
nearest edge) and, for the swept reading, the distance to the segment; on paths from the origin
and a half-unit grid of disk centres (touching cases included); ``q`` of the plus-one strip
recounted.

``def-3.5-progress`` (:func:`kverify.check.progress.measure`, the model checker's progress
property): ``V_j = (n_k, D_j, d_j)`` for every candidate of AlgorithmOneAxis in ``C(0)`` and one
FSYNC round later, against the circles' counts and the least root of the path's quadratic.

``def-4.4.6`` (:func:`kverify.algorithms.no_axis.move_to_line.surplus_w1`): "V_i contains a
surplus robot" on FCHIR configurations built with robots on and off the circles, against an
angular recount of ``V_i u T_i`` and the circles' counts.

``def-5.2-model`` (:func:`kverify.engine.snapshot.take_snapshot`): what each robot's Look sees
in the three opaque models, against a recount (open segments; fixed points never obstruct;
complete or zero knowledge of the fixed points).
Definitions whose symbols the text leaves undefined are checked under every reading kverify
offers, in :mod:`kverify.proofs.crosscheck_regions` (``def-4.4.1``, ``def-4.4.1.1-phases``,
``def-4.4.5``: alpha, D_j2, the unit of 2) and :mod:`kverify.proofs.crosscheck_pivots`
(``def-6.2.1``, ``def-6.2-model``, ``def-6.4.1-downward``, ``def-6.4.2-pivotsel``,
``def-6.4.2``, ``def-6.4.3-circleformation``); their gap cases are counted under the reading
``gap`` like Definition 4.2.4's, with the passage each module's ``GAP_TEXT`` quotes.
"""

from __future__ import annotations

from functools import cmp_to_key
from typing import Any, Callable, Iterator, Sequence

from ..geometry import Point, cross, dot, norm2
from ..numbers import Q, sign
from ..numbers.order import ExactKey

__all__ = ["SIMILARITIES", "linear", "transformed", "same_direction", "sweep_order", "view_checks", "agreement_checks", "master_checks",
           "notation_checks",
           "scan_defs",
           "evidence_defs", "register", "BOUND_DEFS"]

BOUND_DEFS = ("every congruence class on the 3x3 square patch with 1 <= n <= 4 robots and "
             "1 <= m <= 3 fixed points and on the 4x4 patch with n = 1 and m in {3, 4} "
             "(k = 1), each also under 4 similarities (rotations by "
             "the rational angles (3/5, 4/5) and (5/13, -12/13), the reflection x -> -x, the "
             "scaling 7/3; with translations)")

from . import crosscheck_dispatch as dispatch
from . import crosscheck_move as move
from . import crosscheck_pivots as pivots
from . import crosscheck_suitable as suitable
from .crosscheck_regions import GAP_TEXT as REGION_GAPS
from .crosscheck_regions import (area_checks, destination_checks, phase_checks,
                                 region_checks, surplus_area_checks, surplus_area_items)
from .crosscheck_regions import progress_checks as wedge_progress_checks
from .scanloop import run_scan
from .similarities import SIMILARITIES, linear, same_direction, transformed

_M = tuple[Any, Any, Any, Any]


# ------------------------------------------------------------------ Definition 4.2.1, sweep
def sweep_order(pts: Sequence[Point], kinds: Sequence[int], fc: Point, i: int,
                clockwise: bool) -> list[int]:
    """Indices of ``pts`` in the order of ``V+(s_i)`` (``clockwise``) or ``V-(s_i)``, written
    from the text: points at ``F_c`` first (they have no ray; docs/interpretations.md), then
    ``s_i``, then the rest by the angle swept from ``Ray(F_c, s_i)``, closest first on a ray, a
    robot (kind 0) before a fixed point (kind 1). Comparator on half-planes and cross products
    (no angle is computed).

    >>> from kverify.geometry import pt
    >>> sweep_order([pt(1, 0), pt(0, 1), pt(0, -1), pt(2, 0)], [0, 0, 0, 1], pt(0, 0), 0, True)
    [0, 3, 2, 1]
    """
    u = pts[i] - fc
    turn = -1 if clockwise else 1          # the sense of the sweep, as a sign of cross(u, w)

    def half(w: Point) -> int:              # 0: swept angle in [0, pi); 1: in [pi, 2 pi)
        cr = turn * sign(cross(u, w))
        return 0 if cr > 0 or (cr == 0 and sign(dot(u, w)) > 0) else 1

    def cmp(a: int, b: int) -> int:
        wa, wb = pts[a] - fc, pts[b] - fc
        ha, hb = half(wa), half(wb)
        if ha != hb:
            return ha - hb
        later = turn * sign(cross(wa, wb))  # > 0: b is met after a
        if later != 0:
            return -later
        d = sign(norm2(wa) - norm2(wb))
        return d if d != 0 else kinds[a] - kinds[b]

    centre = sorted((j for j in range(len(pts)) if sign(norm2(pts[j] - fc)) == 0),
                    key=lambda j: kinds[j])
    rest = [j for j in range(len(pts)) if j != i and j not in centre]
    return centre + [i] + sorted(rest, key=cmp_to_key(cmp))


def _shape(pts: Sequence[Point], kinds: Sequence[int], fc: Point, order: list[int], i: int,
           clockwise: bool) -> list[tuple[int, Any, int]]:
    """``(angle group, squared distance, kind)`` along ``order``; a new group starts where the
    swept angle changes (the first point of the order opens group 0; points at ``F_c`` have
    angle 0, as in kverify.symmetry.views)."""
    u = pts[i] - fc
    out: list[tuple[int, Any, int]] = []
    group, prev = 0, None
    key: str | Point
    for j in order:
        w = pts[j] - fc
        if sign(norm2(w)) == 0:
            key = "ray"     # at F_c: angle 0 by the interpretation (distance 0 sets it apart)
        else:
            key = "ray" if sign(cross(u, w)) == 0 and sign(dot(u, w)) > 0 else w
        if prev is not None:
            same = (key == prev if isinstance(key, str) or isinstance(prev, str)
                    else same_direction(key, prev))
            group += not same
        prev = key
        out.append((group, norm2(w), kinds[j]))
    return out


def _impl_shape(v: Sequence[tuple]) -> list[tuple[int, Any, int]]:
    out, group = [], 0
    for n, (q, t, d2, x) in enumerate(v):
        if n and (q, t) != (v[n - 1][0], v[n - 1][1]):
            group += 1
        out.append((group, d2, x))
    return out


def view_checks(c: Any, rec: Callable[..., None]) -> None:
    """The three readings of Definition 4.2.1 on ``c`` (see the module docstring)."""
    from ..symmetry import brute_force_group
    from ..symmetry.views import at_centre, points_of, view, view_minus, view_plus

    pts, kinds = points_of(c)
    fc = c.centroid()
    rays = [i for i in range(len(pts)) if not at_centre(c, i)]
    for i in rays:
        for clockwise, fn in ((True, view_plus), (False, view_minus)):
            want = _shape(pts, kinds, fc, sweep_order(pts, kinds, fc, i, clockwise), i,
                          clockwise)
            got = _impl_shape(fn(c, i))
            rec("def-4.2.1-view", "sweep", got == want,
                f"{_dumps(c)}: point {i} {'V+' if clockwise else 'V-'}: view groups {got}, "
                f"sweep {want}", positive=len({g for g, _, _ in want}) < len(want))
    views = {i: view(c, i) for i in rays}
    if len(set(pts)) > 1:
        grp = brute_force_group(pts, ["r" if k == 0 else "f" for k in kinds])
        images = {(i, j) for g in grp.elements() for i in rays for j in rays
                  if kinds[i] == kinds[j] and g.apply(pts[i]) == pts[j]}
        for a in rays:
            for b in rays:
                if a < b:
                    eq = views[a] == views[b]
                    rec("def-4.2.1-view", "symmetry", eq == ((a, b) in images),
                        f"{_dumps(c)}: points {a}, {b}: equal views {eq}, an isometry of "
                        f"R u F maps one to the other {(a, b) in images}", positive=eq)
    rank = _ranking(views)
    for g in SIMILARITIES:
        moved = transformed(c, g)
        order = _ranking({i: view(moved, i) for i in rays})
        rec("def-4.2.1-view", "frames", order == rank,
            f"{_dumps(c)} under {g[0]}: order by view {order}, unmoved {rank}",
            positive=len(set(views.values())) < len(views))


def _ranking(views: dict[int, Any]) -> list[list[int]]:
    """The points grouped by equal view, by increasing view."""
    out: dict[Any, list[int]] = {}
    for i, v in sorted(views.items(), key=lambda kv: kv[1]):
        out.setdefault(v, []).append(i)
    return list(out.values())


# ------------------------------------------------------------------ Definition 4.2.4
def agreement_checks(c: Any, rec: Callable[..., None]) -> None:
    """The readings of Definition 4.2.4 on ``c`` (see the module docstring)."""
    from ..symmetry.notions import (NoAxisClass, f_partition, fixed_view, global_y_axis,
                                    wedges_w1, wedges_w2)

    cls = f_partition(c)
    claim = "def-4.2.4-agreements"
    fc = c.centroid()
    if cls in (NoAxisClass.FASYM, NoAxisClass.FREFL):
        ax = global_y_axis(c)
        if ax is None:
            rec(claim, "uniqueness", False, f"{_dumps(c)}: {cls} without a global y-axis")
            return
        if ax.extrapolated:
            rec(claim, "gap", True, f"{_dumps(c)}: FREFL with every fixed point on L",
                positive=True)
        if cls == NoAxisClass.FASYM:
            far = max(norm2(f - fc) for f in c.fixed)
            tied = [j for j, f in enumerate(c.fixed) if sign(norm2(f - fc) - far) == 0]
            vs = [fixed_view(c, j) for j in tied]
            rec(claim, "uniqueness", vs.count(min(vs)) == 1 and ax.witnesses[0] in tied
                and fixed_view(c, ax.witnesses[0]) == min(vs),
                f"{_dumps(c)}: FASYM farthest fixed points {tied}, chosen {ax.witnesses}",
                positive=len(tied) > 1)
        elif not ax.extrapolated:
            i, j = ax.witnesses
            rec(claim, "uniqueness", sign(norm2(c.fixed[i] - fc) - norm2(c.fixed[j] - fc)) == 0
                and same_direction(ax.direction, (c.fixed[i] + c.fixed[j]) / 2 - fc),
                f"{_dumps(c)}: FREFL pair {ax.witnesses}, direction {ax.direction}")
        for g in SIMILARITIES:
            moved = global_y_axis(transformed(c, g))
            ok = (moved is not None and moved.extrapolated == ax.extrapolated
                  and moved.origin == linear(g[1], ax.origin) * g[2] + g[3]
                  and same_direction(moved.direction, linear(g[1], ax.direction)))
            rec(claim, "frames", ok, f"{_dumps(c)} under {g[0]}: y-axis {moved}, image of {ax}")
    elif cls == NoAxisClass.FCHIR:
        w = wedges_w1(c)
        for g in SIMILARITIES:
            mw = wedges_w1(transformed(c, g))
            ok = w is not None and mw is not None and _wedges_map(w[0], mw[0], g[1])
            if ok and w is not None and mw is not None:
                flips = sign(g[1][0] * g[1][3] - g[1][1] * g[1][2]) < 0
                ok = (mw[1] == (not w[1])) if flips else (mw[1] == w[1])
            rec(claim, "frames", ok, f"{_dumps(c)} under {g[0]}: W_1 is not the image",
                positive=True)
    elif cls == NoAxisClass.FMULT:
        w2 = wedges_w2(c)
        if w2 is None:
            return                      # one fixed position: infinitely many lines
        for g in SIMILARITIES:
            m2 = wedges_w2(transformed(c, g))
            rec(claim, "frames", m2 is not None and _wedges_map(w2, m2, g[1]),
                f"{_dumps(c)} under {g[0]}: W_2 is not the image")


# ------------------------------------------------------------------ Definition 5.3.2
def master_checks(c: Any, rec: Callable[..., None]) -> None:
    """Definition 5.3.2 on ``c``, under both readings of the master ray (the literal highest
    view, line 1811, and the minimum view of line 1924, kverify's default): the chosen fixed
    points are one orbit of the brute-force group of ``F`` (an orbit of extreme view), each ray
    lists exactly the fixed points on it (recounted with cross and dot products), and the
    choice is frame-independent (the same fixed points after each similarity)."""
    from ..configuration import Configuration
    from ..symmetry import brute_force_group
    from ..symmetry.notions import master_rays
    from ..symmetry.views import view

    fc = c.centroid()
    valid = [j for j, f in enumerate(c.fixed) if sign(norm2(f - fc)) != 0]
    if not valid:
        return
    f_only = Configuration((), c.fixed, c.k)
    views = {j: view(f_only, j) for j in valid}
    grp = brute_force_group(list(c.fixed)) if len(set(c.fixed)) > 1 else None
    for highest in (False, True):
        tag = "highest" if highest else "minimum"
        rays = master_rays(c, highest=highest)
        chosen = {r.chosen for r in rays}
        best = (max if highest else min)(views.values())
        seed = min(j for j in valid if views[j] == best)
        orbit = ({j for g in grp.elements() for j in valid if g.apply(c.fixed[seed]) == c.fixed[j]}
                 if grp is not None else {seed})
        rec("def-5.3.2", f"orbit ({tag})", chosen == orbit,
            f"{_dumps(c)}: {tag} view: master rays through {sorted(chosen)}, the orbit of the "
            f"extreme fixed point {sorted(orbit)}", positive=len(orbit) > 1)
        for r in rays:
            on = tuple(i for i in valid if sign(cross(r.direction, c.fixed[i] - fc)) == 0
                       and sign(dot(r.direction, c.fixed[i] - fc)) > 0)
            rec("def-5.3.2", f"ray ({tag})", on == r.fixed and same_direction(
                r.direction, c.fixed[r.chosen] - fc),
                f"{_dumps(c)}: {tag} ray through f{r.chosen} lists {r.fixed}, on it {on}",
                positive=len(on) > 1)
        for g in SIMILARITIES:
            moved = {r.chosen for r in master_rays(transformed(c, g), highest=highest)}
            rec("def-5.3.2", f"frames ({tag})", moved == chosen,
                f"{_dumps(c)} under {g[0]}: {tag} master rays through {sorted(moved)}, "
                f"unmoved {sorted(chosen)}")


# ------------------------------------------------------------------ Definition 5.2.1
def notation_checks(c: Any, rec: Callable[..., None]) -> None:
    """Section 5.2.1's notation on ``c`` (:mod:`kverify.algorithms.opaque_notions`): the rays
    ``F`` (fixed points grouped by direction from ``F_c``, farthest first) against a pairwise
    recount, and as a set the same after each similarity; ``xi^2`` against the brute-force
    minimum enclosing circle (pairs and triples); the big circle's ``p`` as the smallest integer
    with ``(p xi)^2 >=`` the largest squared distance from ``F_c`` (recounted by integer steps
    from the exact ratio); ``rho = (1/3) min d(f_i, f_j)`` of the opaque models."""
    from ..algorithms.opaque_notions import Undefined, big_circle, fixed_rays, xi_squared
    from ..models.spec import model_spec
    from .crosscheck import brute_mec_r2

    claim = "def-5.2.1-notation"
    fc = c.centroid()
    on = [j for j, f in enumerate(c.fixed) if sign(norm2(f - fc)) != 0]
    groups: list[list[int]] = []
    for j in on:
        for g in groups:
            d0 = c.fixed[g[0]] - fc
            if sign(cross(d0, c.fixed[j] - fc)) == 0 and sign(dot(d0, c.fixed[j] - fc)) > 0:
                g.append(j)
                break
        else:
            groups.append([j])
    want = {tuple(sorted(g, key=lambda j: -norm2(c.fixed[j] - fc))) for g in groups}

    def as_sets(conf: Any) -> set[tuple[int, ...]]:
        index = _index(conf)
        return {tuple(index[f] for f in r.fixed) for r in fixed_rays(conf.fixed)}

    got = as_sets(c)
    rec(claim, "rays", got == want, f"{_dumps(c)}: rays {sorted(got)}, recount {sorted(want)}",
        positive=any(len(g) > 1 for g in want))
    for sim in SIMILARITIES:
        moved = as_sets(transformed(c, sim))
        rec(claim, "rays under similarities", moved == want,
            f"{_dumps(c)} under {sim[0]}: rays {sorted(moved)}, unmoved {sorted(want)}")
    x2 = xi_squared(c.fixed)
    rec(claim, "xi", sign(x2 - brute_mec_r2(list(c.fixed))) == 0,
        f"{_dumps(c)}: xi^2 {x2}, brute-force {brute_mec_r2(list(c.fixed))}")
    if sign(x2) != 0:
        far = max(norm2(q - fc) for q in list(c.fixed) + list(c.robots))
        ratio = far / x2
        p = 1
        while sign(Q(p * p) - ratio) < 0:        # bounded: the grid's ratio is a small rational
            p += 1
        got_p: int | str
        try:
            _, r2, got_p = big_circle(c.fixed, c.robots)
            ok = got_p == p and sign(r2 - p * p * x2) == 0
        except Undefined as e:
            ok, got_p = False, str(e)
        rec(claim, "big circle p", ok, f"{_dumps(c)}: p {got_p}, recount {p}", positive=p > 1)
    if len(set(c.fixed)) > 1:
        low = min(norm2(a - b) for i, a in enumerate(c.fixed) for b in c.fixed[i + 1:])
        for key in ("opaque-complete", "opaque-zero-lights"):
            r = model_spec(key).rho(c.fixed, c.k)
            rec(claim, "rho", r is not None and sign(9 * r * r - low) == 0 and sign(r) > 0,
                f"{_dumps(c)}: {key} rho {r}, (1/3) min distance squared {low / 9}")


def _index(conf: Any) -> dict[Point, int]:
    return {f: j for j, f in enumerate(conf.fixed)}


# ------------------------------------------------------------------ Definition 6.4.1
_STRIP_PATHS = ((0, 2), (2, 0), (0, -3), (2, 2), (-2, 1), (3, 4), (1, -3), (0, 0))
"""Path vectors ``x - a`` from ``a = (0, 0)`` (axis-parallel, diagonal, a rational length
(3, 4), irrational lengths, and the null path)."""


def _strip_items() -> Iterator[tuple[Point, Point, Point]]:
    """``(a, x, c)``: every path of :data:`_STRIP_PATHS` and every disk centre ``c`` on the grid
    of step 1/2 in ``[-4, 6] x [-5, 6]`` (touching cases included)."""
    a = Point(Q(0), Q(0))
    for dx, dy in _STRIP_PATHS:
        x = Point(Q(dx), Q(dy))
        for i in range(-8, 13):
            for j in range(-10, 13):
                yield a, x, Point(Q(i, 2), Q(j, 2))


def _segment_dist2(c: Point, p: Point, q: Point) -> Any:
    """Squared distance from ``c`` to the closed segment ``pq`` (projection, clamped)."""
    d = q - p
    dd = norm2(d)
    if sign(dd) == 0:
        return norm2(c - p)
    t = dot(c - p, d)
    if sign(t) <= 0:
        return norm2(c - p)
    if sign(t - dd) >= 0:
        return norm2(c - q)
    return norm2(c - p) - t * t / dd


def _rect_dist_sign(c: Point, a: Point, q: Point) -> int:
    """``sign(dist(c, rectangle) - 1)`` for the rectangle of width 2 around ``aq``, built
    explicitly: corners ``a +- n``, ``q +- n`` with ``n`` the unit normal (a square root), inside
    by four half-planes, else the nearest of the four edges."""
    from ..numbers import sqrt

    d = q - a
    dd = norm2(d)
    if sign(dd) == 0:
        return sign(norm2(c - a) - 1)
    n = Point(-d.y, d.x) / sqrt(dd)
    corners = (a + n, q + n, q - n, a - n)
    sides = [sign(cross(corners[(k + 1) % 4] - corners[k], c - corners[k])) for k in range(4)]
    if all(x <= 0 for x in sides) or all(x >= 0 for x in sides):
        return -1                                 # inside the closed rectangle: distance 0
    best = min((_segment_dist2(c, corners[k], corners[(k + 1) % 4]) for k in range(4)),
               key=ExactKey)
    return sign(best - 1)


def strip_checks(item: tuple[Point, Point, Point], rec: Callable[..., None]) -> None:
    """Definition 6.4.1 on one path and disk: under each reading of ``fat.strip`` (plus-one:
    ``R(R_j q)`` with ``d(x, q) = 1``; destination: ``R(R_j x)``; swept: the disk swept along the
    path) and of ``fat.intersects`` (interior, closed), whether the unit disk at ``c`` meets
    the region (:func:`kverify.algorithms.fat.free_path.strip_robots`) against the explicit
    rectangle (:func:`_rect_dist_sign`) or the distance to the segment (swept: ``< 2`` or
    ``<= 2``); ``q`` of plus-one recounted (``x`` on ``aq``, ``|q - x| = 1``); the mover's own
    disk is excluded."""
    from ..algorithms.fat.free_path import strip_end, strip_robots
    from ..readings import Readings

    a, x, c = item
    claim = "def-6.4.1"
    for strip in ("plus-one", "destination", "swept"):
        for meet in ("interior", "closed"):
            rd = Readings.parse([f"fat.strip={strip}", f"fat.intersects={meet}"])
            got = strip_robots((a, c), a, x, rd, (0,)) == (1,)
            if strip == "swept":
                s = sign(_segment_dist2(c, a, x) - 4)
            else:
                q = strip_end(a, x, rd)
                if strip == "plus-one" and sign(norm2(x - a)) != 0:
                    rec(claim, "q of plus-one", sign(norm2(q - x) - 1) == 0
                        and same_direction(q - x, x - a), f"a {a}, x {x}: q {q}")
                s = _rect_dist_sign(c, a, q)
            want = s <= 0 if meet == "closed" else s < 0
            rec(claim, f"{strip}, {meet}", got == want,
                f"a {a}, x {x}, disk at {c}: strip_robots says {got}, recount {want}",
                positive=s == 0)


# ------------------------------------------------------------------ Section 3.5, V_j
def _progress_items() -> Iterator[Any]:
    """One-axis configurations of the 3x3 patch with ``n <= 3`` robots, ``m = 2`` fixed points
    and ``k <= 2`` (the measure needs ``rho``, defined for ``m >= 2``)."""
    from .exhaustive import grid_configurations

    for c in grid_configurations(3, 3, 2, 2):
        if c.m == 2:
            yield c


def progress_checks(c: Any, rec: Callable[..., None]) -> None:
    """Section 3.5's ``V_j = (n_k, D_j, d_j)`` (:func:`kverify.check.progress.measure`, as the
    model checker's progress property computes it) against a recount, for every candidate of
    AlgorithmOneAxis (a robot whose plan is a MovetoDestination step, every destination of its
    plan) in ``C(0)`` and in every configuration one FSYNC round later: ``n_k`` and ``D_j`` from
    the circles' counts (:func:`kverify.proofs.crosscheck.recount_final`), ``d_j`` by solving
    ``|r + t u - f|^2 = rho^2`` for the least ``t >= 0`` along the path ``u`` (exact square
    root), or undefined when the ray misses the circle."""
    from ..check.decide import build_system
    from ..check.progress import measure, target_of
    from ..check.robots import RobotSystem
    from ..engine.frames import IDENTITY
    from ..numbers import sqrt
    from .crosscheck import recount_final

    system = build_system(c, "one-axis", "fsync")
    m = RobotSystem(system, c, "one-axis", liveness=False)
    rho = system.model.rho(system.fixed, system.k)
    states = list(m.init_states())
    for s in list(states):
        states.extend(m.next_state(s, a) for a in m.actions(s))
    for s in states:
        pos = s.positions()
        want = recount_final(system.fixed, pos, system.k, rho)
        n_k = want["status"].count("unsaturated")
        for i in range(len(pos)):
            plan, dests = system.plan(s, i, IDENTITY)
            if "Subprocedure 3.1" not in plan.reason:
                continue
            f = target_of(system, s, i)
            if f is None:
                continue
            D = want["deficit"][list(system.fixed).index(f)]
            for dest in dests:
                got = measure(system, s, i, f, dest)
                r, u = pos[i], dest - pos[i]
                d: Any = None
                if sign(norm2(u)) != 0:
                    a, b = norm2(u), 2 * dot(u, r - f)
                    disc = b * b - 4 * a * (norm2(r - f) - rho * rho)
                    if sign(disc) >= 0:
                        roots = [(-b - sqrt(disc)) / (2 * a), (-b + sqrt(disc)) / (2 * a)]
                        ahead = [t for t in roots if sign(t) >= 0]
                        if ahead:
                            d = ahead[0] * sqrt(a)
                same_d = (got[2] is None) == (d is None) and (
                    d is None or sign(got[2] - d) == 0)
                rec("def-3.5-progress", "V_j", (got[0], got[1]) == (n_k, D) and same_d,
                    f"{_dumps(c)}: robot {i}, target {f}, destination {dest}: measure {got}, "
                    f"recount ({n_k}, {D}, {d})", positive=d is not None)


# ------------------------------------------------------------------ Definition 4.4.6
_ON_CIRCLE = ((Q(1), Q(0)), (Q(0), Q(1)), (Q(-3, 5), Q(-4, 5)))
"""Rational unit vectors: robots placed at ``f + rho u`` lie exactly on ``C(f, rho)``."""


def _surplus_items() -> Iterator[Any]:
    """FCHIR configurations built on every FCHIR class of 4 fixed points of the 4x4 patch
    (parallelograms with a rotation of order 2 and no line): per fixed point 0, 1 or 2 robots on
    its circle ``C(f, rho)`` (``rho = rho_1 / 3``, k = 1), with or without one robot on no
    circle; one FCHIR set in three, by the enumeration's order (the rest repeat the shapes)."""
    from itertools import product

    from ..configuration import Configuration
    from ..enumerate import SQUARE, Spec, leaves
    from ..enumerate.convert import to_configuration
    from ..models.spec import model_spec
    from ..symmetry.notions import NoAxisClass, f_partition

    sp = Spec(SQUARE, 4, 1, 4, "congruence")
    seen, sets = set(), []
    for x in leaves(sp):
        F = to_configuration(x, sp, 1).fixed
        key = tuple(sorted((f.x, f.y) for f in F))
        if key in seen:
            continue
        seen.add(key)
        if f_partition(Configuration((), F, 1)) == NoAxisClass.FCHIR:
            sets.append(F)
    for F in sets[::3]:
        rho = model_spec("no-axis").rho(F, 1)
        fc = Configuration((), F, 1).centroid()
        far = Point(fc.x + 7, fc.y + Q(1, 3))
        for counts in product((0, 1, 2), repeat=len(F)):
            on = tuple(f + Point(ux, uy) * rho for f, c in zip(F, counts)
                       for ux, uy in _ON_CIRCLE[:c])
            for extra in ((), (far,)):
                robots = on + extra
                if robots:
                    yield Configuration(robots, F, 1)


def _in_sector(w: Any, p: Point) -> bool:
    """``p`` in ``V_i u T_i``, recounted: ``p != F_c`` and the angle swept from ``T_i`` (the
    wedge's start) to ``p``, in the wedge's sense, is in ``[0, angle to its end)``."""
    u, e, v = w.start, w.end, p - w.apex
    if sign(norm2(v)) == 0:
        return False
    turn = -1 if w.clockwise else 1

    def swept(a: Point) -> tuple[int, Any]:      # (half-turn index, order key within it)
        cr = turn * sign(cross(u, a))
        if cr == 0:
            return (0, 0) if sign(dot(u, a)) > 0 else (1, 0)
        return (0, 1) if cr > 0 else (1, 1)

    hv, he = swept(v), swept(e)
    if hv == (0, 0):
        return True                               # on T_i
    if hv[0] != he[0]:
        return hv[0] < he[0]
    if hv[1] != he[1]:
        return hv[1] < he[1]
    later = turn * sign(cross(v, e))              # > 0: the end is met after p
    return later > 0


def surplus_checks(c: Any, rec: Callable[..., None]) -> None:
    """Definition 4.4.6 on ``c`` (:func:`kverify.algorithms.no_axis.move_to_line.surplus_w1`):
    for each wedge ``V_i`` of ``W_1``, "contains a surplus robot" iff (i) no unsaturated fixed
    point lies in ``V_i u T_i`` and (ii) an oversaturated fixed point or a robot on no circle
    lies there, recounted with an angular sweep (:func:`_in_sector`) and the circles' counts
    (:func:`kverify.proofs.crosscheck.recount_final`, ``rho = rho_1 / 3``)."""
    from ..algorithms.no_axis.common import Scene
    from ..algorithms.no_axis.move_to_line import surplus_w1, w1
    from ..models.spec import model_spec
    from .crosscheck import on_circle, recount_final

    sc = Scene(c, 0)
    rho = model_spec("no-axis").rho(c.fixed, c.k)
    if rho is None:
        return
    counts = recount_final(c.fixed, c.robots, c.k, rho)
    for w in w1(sc):
        fs = [j for j, f in enumerate(c.fixed) if _in_sector(w, f)]
        rs = [r for r in c.robots if _in_sector(w, r)]
        st = [counts["status"][j] for j in fs]
        want = "unsaturated" not in st and ("oversaturated" in st or any(
            not any(on_circle(f, r, rho * rho) for f in c.fixed) for r in rs))
        got = surplus_w1(sc, w)
        rec("def-4.4.6", "surplus in V_i", got == want,
            f"{_dumps(c)}: wedge from {w.start}: surplus_w1 {got}, recount {want} (fixed {fs})",
            positive=want)


# ------------------------------------------------------------------ Section 5.2, the model
def _between(c: Point, a: Point, b: Point) -> bool:
    """``c`` on the open segment ``ab``: collinear, with ``0 < (c - a).(b - a) < |b - a|^2``."""
    d = b - a
    t = dot(c - a, d)
    return sign(cross(d, c - a)) == 0 and sign(t) > 0 and sign(t - norm2(d)) < 0


def opaque_model_checks(c: Any, rec: Callable[..., None]) -> None:
    """Section 5.2's visibility, as the engine's Look builds it
    (:func:`kverify.engine.snapshot.take_snapshot`, identity frame), against a recount from the
    text: robot ``r_j`` is seen by ``r_i`` iff no robot lies on the open segment between them
    (fixed points never obstruct); a fixed point is always seen with complete knowledge
    (``opaque-complete``) and hidden by a robot on the open segment with zero knowledge
    (``opaque-zero``, ``opaque-zero-lights``)."""
    from ..engine.frames import IDENTITY
    from ..engine.snapshot import take_snapshot
    from ..models.spec import model_spec

    R, F = list(c.robots), list(c.fixed)
    for key in ("opaque-complete", "opaque-zero", "opaque-zero-lights"):
        spec = model_spec(key)
        zero = spec.knowledge != "full"
        for i, me in enumerate(R):
            snap = take_snapshot(R, None, i, F, c.k, spec, IDENTITY)
            got_r = sorted((p.x, p.y) for p in (q + me for q in snap.robots))
            got_f = sorted((p.x, p.y) for p in (q + me for q in snap.fixed))
            want_r = sorted((r.x, r.y) for j, r in enumerate(R)
                            if j == i or not any(_between(o, me, r) for o in R))
            want_f = sorted((f.x, f.y) for f in F
                            if not zero or not any(_between(o, me, f) for o in R))
            hidden = len(want_r) < len(R) or len(want_f) < len(F)
            rec("def-5.2-model", f"visibility ({key})", got_r == want_r and got_f == want_f,
                f"{_dumps(c)}: robot {i} under {key}: sees robots {got_r} and fixed points "
                f"{got_f}, recount {want_r} and {want_f}", positive=hidden)


def _wedges_map(ws: Sequence[Any], moved: Sequence[Any], m: _M) -> bool:
    """Are the ``moved`` wedges the images of ``ws`` under the linear part ``m`` (as a set:
    boundary half-lines and local y-axes; the sweep sense may be reversed by a reflection)?"""
    if len(ws) != len(moved):
        return False
    left = [moved_w for moved_w in moved]
    for w in ws:
        s, e, y = linear(m, w.start), linear(m, w.end), linear(m, w.y_axis)
        hit = next((k for k, v in enumerate(left) if same_direction(v.y_axis, y) and (
            (same_direction(v.start, s) and same_direction(v.end, e))
            or (same_direction(v.start, e) and same_direction(v.end, s)))), None)
        if hit is None:
            return False
        left.pop(hit)
    return True


def _dumps(c: Any) -> str:
    from ..fileformat import dumps

    return dumps(c)


# ------------------------------------------------------------------ scan and evidence
_CLAIMS: dict[str, Callable[[Any, Callable[..., None]], None]] = {
           "def-4.2.1-view": view_checks, "def-4.2.4-agreements": agreement_checks,
           "def-5.3.2": master_checks, "def-5.2.1-notation": notation_checks,
           "def-6.4.1": strip_checks, "def-3.5-progress": progress_checks,
           "def-4.4.6": surplus_checks, "def-5.2-model": opaque_model_checks}


_CLAIMS.update({"def-4.4.1": region_checks, "def-4.4.1.1-phases": phase_checks,
                "def-4.4.5": area_checks, "def-6.2.1": pivots.pivot_checks,
                "def-6.2-model": pivots.model_checks, "def-6.4.2": pivots.perfect_checks,
                "def-6.4.1-downward": pivots.downward_checks,
                "def-6.4.2-pivotsel": pivots.pivotsel_checks,
                "def-6.4.3-circleformation": pivots.notation_checks,
                "def-5.3.2-suitable-notation": suitable.chain_checks,
                "def-5.3.3": suitable.suitable_checks})
_ITEMS: dict[str, Callable[[], Iterator[Any]]] = {"def-6.4.1": _strip_items,
                                                  "def-3.5-progress": _progress_items,
                                                  "def-4.4.6": _surplus_items,
                                                  "def-6.2.1": pivots.pivot_items,
                                                  "def-6.4.3-circleformation":
                                                      pivots.notation_items,
                                                  "def-6.4.2": pivots.notation_items,
                                                  "def-6.4.1-downward": pivots.downward_items,
                                                  "def-6.4.2-pivotsel": pivots.pivotsel_items,
                                                  "def-6.2-model": pivots.model_items,
                                                  "def-5.3.2-suitable-notation":
                                                      suitable.chain_items,
                                                  "def-5.3.3": suitable.suitable_items}
"""claim -> its items when not the configurations of :func:`_configs`."""
_BOUND = {"def-6.4.1": ("8 paths from (0, 0) (to (0, 2), (2, 0), (0, -3), (2, 2), (-2, 1), (3, 4), "
                        "(1, -3) and the null path) x every disk centre on the grid of step 1/2 in "
                        "[-4, 6] x [-5, 6] (483 centres), every reading of fat.strip and "
                        "fat.intersects"),
          "def-3.5-progress": ("every congruence class on the 3x3 square patch with 1 <= n <= 3 "
                               "robots, m = 2 fixed points and k in {1, 2}: C(0) and every "
                               "configuration one FSYNC round later (AlgorithmOneAxis, delta = "
                               "1/10, frames {identity, x-flip}), every candidate and every "
                               "destination of its plan"),
          "def-5.2-model": ("every congruence class on the 3x3 square patch with 1 <= n <= 4 "
                            "robots and 1 <= m <= 3 fixed points and on the 4x4 patch with n = 1 "
                            "and m in {3, 4} (k = 1): every robot's Look (identity frame) in the "
                            "models opaque-complete, opaque-zero and opaque-zero-lights"),
          "def-4.4.6": ("one FCHIR class of 4 fixed points of the 4x4 patch in three (a "
                        "parallelogram, rotation of order 2, no line), k = 1: per fixed point "
                        "0, 1 or 2 robots on its circle, with or without one robot on no circle; "
                        "every wedge of W_1")}
_BOUND["def-6.2.1"] = pivots.BOUND_PIVOTS
_BOUND["def-6.4.3-circleformation"] = pivots.BOUND_CF
_BOUND["def-6.4.1-downward"] = pivots.BOUND_DOWN
_BOUND["def-6.4.2-pivotsel"] = pivots.BOUND_PIVOTSEL
_BOUND["def-6.2-model"] = pivots.BOUND_MODEL
_BOUND["def-5.3.2-suitable-notation"] = suitable.BOUND_CHAIN
_BOUND["def-5.3.3"] = suitable.BOUND_SUITABLE
_BOUND["def-6.4.2"] = (pivots.BOUND_CF.replace("; every reading of fat.A_i and fat.a_j", "")
                       + "; each also with the circles filled from their last vertices and with "
                         "one more robot on C(f_0, rho) off the vertices; both readings of "
                         "fat.polygon")
_CACHE: dict[tuple, dict] = {}
_PROPERTY = {"def-4.2.1-view": "Definition 4.2.1: the sweep order, equal views iff symmetric, "
                               "the view order frame-independent",
             "def-4.2.4-agreements": "Definition 4.2.4: the agreements are frame-independent and "
                                     "their tie-breaks unique",
             "def-5.3.2": "Definition 5.3.2 under both readings (highest, minimum view): the "
                          "master rays are one orbit of extreme view, list the fixed points on "
                          "them, and are frame-independent",
             "def-5.2.1-notation": "Section 5.2.1's rays F, xi, the circle C(F_c, p xi) and "
                                   "rho against recounts; the rays frame-independent",
             "def-6.4.1": "Definition 6.4.1: which unit disks meet R(R_j q) (or the swept "
                          "disk) under each reading of fat.strip and fat.intersects, against an "
                          "explicit rectangle and segment distances",
             "def-3.5-progress": "Section 3.5: V_j = (n_k, D_j, d_j) as the progress property "
                                 "computes it, against a recount (circle counts, the least "
                                 "root of the path's quadratic)",
             "def-4.4.6": "Definition 4.4.6: V_i contains a surplus robot, against an angular "
                          "recount of V_i u T_i and the circles' counts",
             "def-5.2-model": "Section 5.2: what each robot's Look sees (robots hidden by a "
                              "robot on the open segment, fixed points per knowledge), against "
                              "a recount, in the three opaque models",
             "def-4.4.1": "Definition 4.4.1 under both readings of the undefined alpha: p, "
                          "the robots of Region(h_j) and D_j1 against a recount, and "
                          "frame-independent",
             "def-6.4.3-circleformation": "Section 6.4.3: A_i (both readings of fat.A_i), "
                                          "f_l, C1, C2, B_i and a_j (both grids of fat.a_j) "
                                          "against recounts from the formulas and a brute-force "
                                          "search of the grid",
             "def-6.4.1-downward": "Section 6.4.1: p_j, q_j, the chains M_j and N_j and the "
                                   "moves of DownwardMovement under every reading of fat.step "
                                   "and fat.intersects, with and without a pivot, against a "
                                   "recount from the text",
             "def-6.4.2-pivotsel": "Section 6.4.2: the moves of PivotSelection (cases 1, "
                                   "2, 3(i), 3(ii)) under every reading of fat.escape and "
                                   "fat.intersects, against the cases recounted from the text",
             "def-6.2-model": "Section 6.2: C(t) symmetric, equal ranks, robots on circles "
                              "and overlapping disks against recounts, under the mirror and "
                              "translations",
             "def-6.4.2": "Definition 6.4.2: the polygons P_i (both readings of fat.polygon) "
                          "and perfect circles against a recount from the text (vertices, "
                          "ranks of Section 3.2)",
             "def-6.2.1": "Definition 6.2.1: unsafe under both readings of fat.unsafe, and the "
                          "pivot positions (eta = rho, the upper and the lower points: both "
                          "readings of fat.pivot-intersection) of the algorithm and the "
                          "classifier against a recount, exchanged by the mirror x -> -x",
             "def-4.4.5": "Definition 4.4.5 under both readings of the undefined alpha: the "
                          "fixed points and robots of Area(W_i) for every wedge of W2 against "
                          "a recount, and frame-independent",
             "def-5.3.2-suitable-notation": "Section 5.3.2: z_ij and omega_ij of every ray on "
                                            "both sides against a recount from the text "
                                            "(quadratics, chords, p by integer steps) under "
                                            "every reading of opaque.omega-p and "
                                            "opaque.omega-end (angle-fraction=chord; exact "
                                            "undefined), alpha_m the extreme pairwise angle, "
                                            "the chains frame-independent",
             "def-5.3.3": "Definition 5.3.3: P6 and P7 of OpaqueAlgorithm1 against the text "
                          "on configurations built from the recounted positions of c1 / c2 "
                          "(suitable, partially suitable, neither)",
             "def-4.4.1.1-phases": "Section 4.4.1.1: P1-P3 under every combination of the "
                                   "readings of D_j2, the unit of 2 and alpha, against a "
                                   "recount, and frame-independent (the units rho1, rho)"}


def _configs() -> Iterator[Any]:
    """The 3x3 patch (n <= 4, m <= 3), then the 4x4 patch with one robot and 3 or 4 fixed
    points: it has FCHIR fixed sets (a parallelogram that is neither a rectangle nor a rhombus,
    rotation of order 2 and no line) and FREFL sets with every fixed point on the line (three
    unequally spaced collinear points), which the 3x3 patch lacks."""
    from ..enumerate import SQUARE, Spec, leaves
    from ..enumerate.convert import to_configuration
    from .exhaustive import grid_configurations

    yield from grid_configurations(3, 4, 3, 1)
    for m in (3, 4):
        sp = Spec(SQUARE, 4, 1, m, "congruence")
        for x in leaves(sp):
            yield to_configuration(x, sp, 1)


# Subprocedure 3.1 (kverify.proofs.crosscheck_move): the branches with a fixed destination only
_CLAIMS["def-3.4.4-move"] = move.move_checks
_ITEMS["def-3.4.4-move"] = move.move_items
_BOUND["def-3.4.4-move"] = move.BOUND_MOVE
_PROPERTY["def-3.4.4-move"] = move.PROPERTY_MOVE
_PARTIAL = {"def-3.4.4-move"}
"""Claims whose cross-check covers part of the definition (their evidence is ``partial``)."""


def scan_defs(claim: str, time_limit: float = 600.0, max_items: int | None = None) -> dict:
    """Run the readings of ``claim`` over the grid (cached per arguments): per reading
    ``{checked, bad, positive, examples}``, the items done and whether the scan completed.
    ``max_items`` bounds the work by a count (tests); ``time_limit`` in CPU seconds."""
    key = (claim, time_limit, max_items)
    if key in _CACHE:
        return _CACHE[key]
    out = run_scan(_ITEMS.get(claim, _configs)(), _CLAIMS[claim], time_limit, max_items)
    _CACHE[key] = out
    return out


_GAP_TEXT = {
    "def-4.2.4-agreements": {
        "passage": "seed line 1170 (Section 4.2.4, item 2): 'Consider all the symmetric pairs "
                   "of fixed points, which are not collinear with F_c. Among all such pairs, "
                   "choose the pair (say f_i and f_j), which is farthest from F_c.'",
        "missing": "the positive y-direction when every fixed point lies on L",
        "phrase": "FREFL configurations with every fixed point on L, where the text leaves "
                  "the positive y-direction undefined (kverify extrapolates: the farthest "
                  "fixed point on L, ties by minimum view; docs/interpretations.md 4.2.4)"}}
"""claim -> the passage that leaves a case undefined, what is missing, and how the detail
counts the cases (the other claims' texts: ``GAP_TEXT`` of
:mod:`kverify.proofs.crosscheck_regions` and :mod:`kverify.proofs.crosscheck_pivots`)."""


def evidence_defs(claim: str, time_limit: float = 600.0, max_items: int | None = None) -> dict:
    """The evidence of ``claim``: ``fail`` if a reading disagrees, ``gap`` if the text leaves a
    case undefined (Definition 4.2.4: FREFL with every fixed point on ``L``), ``incomplete`` if
    the scan stopped, else ``pass`` (exhaustive on the bound's grid)."""
    from .outcomes import Evidence, ProofOutcome

    sc = scan_defs(claim, time_limit, max_items)
    st = sc["stats"]
    bad = {r: s for r, s in st.items() if s["bad"]}
    gaps = st.get("gap", {}).get("positive", 0)
    text = (_GAP_TEXT.get(claim) or REGION_GAPS.get(claim) or pivots.GAP_TEXT.get(claim)
            or suitable.GAP_TEXT.get(claim) or dispatch.GAP_TEXT.get(claim))
    counts = "; ".join(f"{r}: {s['checked']} comparisons, {s['bad']} disagree"
                       + (f" ({s['positive']} non-trivial)" if r != "gap" else "")
                       for r, s in sorted(st.items()) if r != "gap")
    if bad:
        outcome = ProofOutcome.FAIL
    elif not sc["complete"] or not st:
        outcome = ProofOutcome.INCOMPLETE
    elif gaps:
        outcome = ProofOutcome.GAP
    else:
        outcome = ProofOutcome.PASS
    detail = (f"implementation cross-check (kverify.proofs.crosscheck_defs, {sc['items']} "
              f"{'items' if claim in _ITEMS else 'configurations'}"
              f"{'' if sc['complete'] else ', scan stopped'}): {counts}"
              + (f"; {gaps} {text['phrase']}" if gaps and text else ""))
    checked = sum(s["checked"] for r, s in st.items() if r != "gap")
    extra: dict[str, Any] = {"readings_checked": {r: {k: v for k, v in s.items()
                                                      if k != "examples"}
                                                  for r, s in st.items()}}
    if sc["complete"] and not bad and not gaps:
        extra["exhaustive"] = f"the bound's grid ({checked} comparisons)"
    if gaps and text:
        extra["gap"] = {"passage": text["passage"], "missing": text["missing"],
                        "cases": gaps, "examples": st["gap"]["examples"]}
    if bad:
        extra["examples_of_disagreement"] = [e for s in bad.values() for e in s["examples"]]
    return Evidence(
        outcome, detail,
        bound=_BOUND.get(claim, BOUND_DEFS) + ("" if sc["complete"] else
                                               f" (stopped after {sc['items']} "
                                                     "configurations)"),
        property=_PROPERTY[claim],
        instances=sc["items"], applicable=checked, exercised=checked,
        partial=True if claim in _PARTIAL else None,
        refutes="implementation" if bad else None, extra=extra).to_json()


def register(add: Callable[[str, str, str, Callable[[Any], dict]], None]) -> None:
    """Register the checks with the claims registry (:mod:`kverify.proofs.checks`)."""
    def check(claim: str) -> Callable[[Any], dict]:
        return lambda b: evidence_defs(claim, b.crosscheck_seconds)

    for claim in _CLAIMS:
        add(claim, "implementation-cross-check", "exhaustive", check(claim))


# ------------------------------------------------------------------ appended definitions
def _define(claim: str, checks: Callable[[Any, Callable[..., None]], None],
            items: Callable[[], Iterator[Any]], bound: str, prop: str) -> None:
    """Add one definition's cross-check to the four tables above (its checks, its items, the
    bound its evidence states and the property it checks)."""
    _CLAIMS[claim], _ITEMS[claim], _BOUND[claim], _PROPERTY[claim] = checks, items, bound, prop


# Chapter 4, tenth session: Definition 4.4.7 (kverify.proofs.crosscheck_regions.
# surplus_area_checks).
_BOUND_447 = (
    "every FMULT fixed set of 2 to 5 points of the 3x3 square patch (37 sets, one per congruence "
    "class; the 8 with a fixed point at F_c first), k = 1: per fixed point 0, 1 or 2 robots on "
    "C(f, rho) (0 or 1 when m > 2), with no further robot or one robot on no circle next to "
    "one of the first two wedge boundaries of W_2; every wedge of W_2, every combination of "
    "no-axis.alpha, no-axis.reached-circle and no-axis.area-Fc, each also under the 4 "
    "similarities")
_define("def-4.4.7", surplus_area_checks, surplus_area_items, _BOUND_447,
        "Definition 4.4.7: W_i contains a surplus robot, under every combination of the readings "
        "of alpha, 'any circle' and the fixed point at F_c, against a recount (Area(W_i) by "
        "angles, the circles' counts), and frame-independent")

# Definition 4.4.8 with the destination-line cases of Section 4.4.2.2
# (kverify.proofs.crosscheck_regions.destination_checks), on the items of Definition 4.4.7.
_define("def-4.4.8", destination_checks, surplus_area_items,
        _BOUND_447.split("; every wedge of W_2")[0]
        + "; every wedge of W_2 that contains a surplus robot (Definition 4.4.7, default "
          "readings), both readings of no-axis.alpha, each also under the 4 similarities "
          "(alpha = half-line-gap)",
        "Definition 4.4.8 with Section 4.4.2.2's cases (a) and (b): the boundaries whose M_1 / "
        "M_2 MovetoLine selects as destination lines, against a recount that walks the wedges "
        "across their shared boundaries, and frame-independent")

# Definition 4.4.14 (kverify.proofs.crosscheck_regions.progress_checks), on the same items.
_define("def-4.4.14", wedge_progress_checks, surplus_area_items,
        _BOUND_447.split("; every wedge of W_2")[0]
        + "; those in P5 (Algorithm 4.1 line 22), every wedge of W_2 that contains a surplus "
          "robot, every combination of no-axis.alpha, no-axis.reached-circle, no-axis.area-Fc "
          "and no-axis.g-key",
        "Definition 4.4.14: V_i = (N_1, g_i) by which the algorithm ranks the wedges in P5, "
        "against a recount (the surplus robots of Area(W_i), the candidate closest to its "
        "destination line, ties by minimum view, g_i from Ray(r_i, q_i) and L)")

# Algorithm 6.1's dispatch (kverify.proofs.crosscheck_dispatch), twelfth session.
_define("def-6.4.4-algo", dispatch.dispatch_checks, dispatch.dispatch_items,
        dispatch.BOUND_DISPATCH, dispatch.PROPERTY_DISPATCH)

# Chapter 4, eleventh session (kverify.proofs.crosscheck_progress): Definition 4.4.10 (g_i and
# N_1 of the MovetoLine measures, on the items of Definition 4.4.7 and fchir3x3-rho), Definition
# 4.4.15 (the key by which Algorithm 4.1 ranks the wedges of W_2 in P11) and Sections
# 4.4.2.1-4.4.2.2 (P4, P5, the candidate and P4's destination line), each against a recount.
from . import crosscheck_progress as _progress  # noqa: E402  (appended section)

_define("def-4.4.10", _progress.mtl_progress_checks, _progress.progress_items,
        _progress.BOUND, _progress.PROPERTY)
_define("def-4.4.15", _progress.wedge_progress_checks, _progress.wedge_items,
        _progress.BOUND_415, _progress.PROPERTY_415)
_define("def-4.4.2.1-phases", _progress.phase_checks_4421, _progress.phase_items_4421,
        _progress.BOUND_4421, _progress.PROPERTY_4421)
_GAP_TEXT.update(_progress.GAP_TEXT)
_GAP_TEXT.update(_progress.GAP_TEXT_4421)
