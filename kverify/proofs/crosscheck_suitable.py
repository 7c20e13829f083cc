"""Cross-checks of Section 5.3.2's notation (``alpha_m``, ``beta_i``, ``z_ij``, ``omega_ij``) and
of Definition 5.3.3 (suitable and partially suitable configurations), under every reading.

The construction of a suitable configuration (seed lines 1795-1830) is a chain: on each ray
``F_i`` from ``F_c``, ``z_i0 = C n F_i``, ``z_i(beta_i k)`` on ``C`` at ``alpha_m / 3`` from
``z_i0``, ``omega_i(beta_i k)`` where ``F_c z_i(beta_i k)`` meets ``C(f_beta, rho)``, then for
``j = beta_i k - 1, ..., 1`` a point ``omega_ij`` on ``C(f_t, rho)`` at ``1/p`` of the angle from
``f_t z_i(j+1)`` to ``f_t z_i0`` (``p`` the smallest for which no line of ``L_ij`` passes through
it) and ``z_ij = Ray(f_t, omega_ij) n C``. kverify builds it in
:func:`kverify.algorithms.opaque_notions.position_chain` with turns by
:func:`~kverify.algorithms.opaque_notions.fraction_rotate`; OpaqueAlgorithm1 assembles the
positions of ``c1`` / ``c2`` in :attr:`kverify.algorithms.opaque_algorithm_1.O1View.slots`.

What is recounted here, from the text and the readings' meanings only (no call into the
construction):

* **chain** (``def-5.3.2-suitable-notation``) -- every ``z_ij`` and ``omega_ij`` of every ray, on
  both sides, from intersections written out as quadratics: the ``chord`` reading of an angle
  fraction ``theta / q`` is the point of the circle whose chord from the start is ``1/q`` of
  ``theta``'s chord (a circle-circle intersection, the side fixed by a cross product); ``omega``
  of the end of a segment by the roots of ``|a + t (b - a) - f|^2 = rho^2`` with ``0 <= t <= 1``
  (``far``: the larger ``t``, nearer ``C``; ``near``: the smaller); ``z`` by the positive root on
  the ray; ``t = ceil(j / k)`` written as the text's ``j = k k_1 + k_2``; ``p`` by integer steps
  with collinearity by cross products, ``L_ij`` as the lines through two points of ``F``, the
  earlier rays' ``omega`` and this ray's ``omega_ib`` (``b > j``); for every combination of
  ``opaque.omega-p`` and ``opaque.omega-end`` (``opaque.angle-fraction=chord``). Under
  ``opaque.angle-fraction=exact`` the construction must be reported undefined (``alpha_m / 3``
  is a trisection). ``alpha_m`` is checked as the extreme of the pairwise angles: no pair of
  rays closer, one pair at it.
* **frames** -- the chain of a configuration moved by each similarity of
  :data:`kverify.proofs.similarities.SIMILARITIES` is the image of the chain (the side reversed
  by the reflection), so every robot builds the same positions.
* **L_ij, literally** -- the text says "lines that pass through *exactly two* points" of the set;
  kverify takes every line through two of them (a line through three points of the set also
  passes through two). The recount with the literal "exactly two" is compared too, and every
  configuration where the two give different ``p`` is counted as part of the gap (reading
  ``gap``, with the passage), not as a disagreement: the text does not say which it means.
* **c1 / c2** (``def-5.3.3``) -- the positions of ``c1`` (FASYM, FCHIR, and FREFL/FMULT with k
  odd: one side, the rays clockwise from the master ray, FCHIR one wedge per master ray) or
  ``c2`` (FREFL/FMULT with k even: both sides, ``j <= beta_i k / 2``) recounted from the chains
  and the master rays (Definition 5.3.2, checked by ``def-5.3.2``), and Definition 5.3.3 as
  OpaqueAlgorithm1 decides it (``P6``, ``P7``) against the text on configurations built from
  them: every robot on its position (suitable), one robot moved along its path towards its
  circle (partially suitable), one robot on the other side's position or on ``z_i0`` (neither).
"""

from __future__ import annotations

from functools import cmp_to_key
from typing import Any, Callable, Iterator, Sequence

from ..geometry import Point, cross, dot, norm2
from ..numbers import Q, sign, sqrt
from .scanloop import run_scan
from .similarities import SIMILARITIES, linear

__all__ = ["recount_chain", "chain_checks", "chain_items", "suitable_checks",
           "suitable_items", "triangle_items", "chord_point", "recount_slots", "PROPOSAL_TRIANGLES", "GAP_TEXT", "BOUND_CHAIN", "BOUND_SUITABLE", "scan"]

_P_MAX = 64
"""The recount's bound on ``p`` (the implementation's ``p_max``)."""

GAP_TEXT = {
    "def-5.3.2-suitable-notation": {
        "passage": "seed line 1801 (Section 5.3.2, item 4): 'Let omega_i0 and omega_i(beta_i k) "
                   "denote the intersection points between C(f_beta_i, rho) and F_c z_i0 and "
                   "F_c z_i(beta_i k)' (a segment through a circle meets it twice); line 1799: "
                   "z_i(beta_i k) at the angle alpha_m / 3 (a trisection, not constructible by "
                   "square roots); line 1818: 'lines ... through exactly two points'",
        "missing": "which of the two intersections is omega_i(beta_i k) (reading "
                   "opaque.omega-end, both checked); an exact alpha_m / 3 (reading "
                   "opaque.angle-fraction: kverify builds the chord reading, the literal exact "
                   "one is undefined); whether a line through three points of the set is in "
                   "L_ij (kverify: yes; the literal reading is recounted and any difference "
                   "counted here)",
        "phrase": "chains where F_c z_i(beta_i k) meets C(f_beta, rho) twice, so that omega_i(beta_i "
                  "k) needs the reading opaque.omega-end (and every chain the chord reading of "
                  "alpha_m / 3), or where the literal 'exactly two points' changes p"},
}


class _Undef(Exception):
    """The text's construction has no point here (the recount's 'undefined')."""


def _unit(v: Point) -> Point:
    return v * (1 / sqrt(norm2(v)))


def _perp(v: Point) -> Point:
    return Point(-v.y, v.x)


def chord_point(centre: Point, start: Point, chord2: Any, side: int) -> Point:
    """The point ``P`` of the circle through ``start`` about ``centre`` with ``|P - start|^2 =
    chord2`` on ``side`` (+1: counter-clockwise of ``start``): the intersection of the circle
    with the circle of radius ``sqrt(chord2)`` about ``start``, written out (``P - centre = x d +
    y d^perp`` with ``d = start - centre``: ``x = 1 - chord2 / (2 |d|^2)``, ``y^2 = 1 - x^2``)."""
    d = start - centre
    x = 1 - chord2 / (2 * norm2(d))
    y2 = 1 - x * x
    if sign(y2) < 0:
        raise _Undef("chord longer than the diameter")
    return centre + d * x + _perp(d) * (sqrt(y2) * side)


def _segment_roots(a: Point, b: Point, f: Point, r2: Any) -> list[Any]:
    """The parameters ``0 <= t <= 1`` with ``|a + t (b - a) - f|^2 = r2``, increasing."""
    d, w = b - a, a - f
    qa, qb, qc = norm2(d), 2 * dot(w, d), norm2(w) - r2
    disc = qb * qb - 4 * qa * qc
    if sign(disc) < 0:
        return []
    s = sqrt(disc)
    ts = [(-qb - s) / (2 * qa)] if sign(disc) == 0 else [(-qb - s) / (2 * qa), (-qb + s) / (2 * qa)]
    return [t for t in ts if sign(t) >= 0 and sign(t - 1) <= 0]


def _ray_exit(p: Point, d: Point, centre: Point, r2: Any) -> Point:
    """The point where the ray from ``p`` (inside the circle) in direction ``d`` leaves it:
    the positive root of ``|p + s d - centre|^2 = r2``."""
    w = p - centre
    qa, qb, qc = norm2(d), 2 * dot(w, d), norm2(w) - r2
    s = (-qb + sqrt(qb * qb - 4 * qa * qc)) / (2 * qa)
    if sign(s) <= 0:
        raise _Undef("the ray does not leave the circle forwards")
    return p + d * s


def _on_line_literal(pts: Sequence[Point], om: Point, exactly_two: bool) -> bool:
    """Does a line through two points of ``pts`` pass through ``om`` (``exactly_two``: a line
    through exactly two of them, literally)?"""
    uniq: list[Point] = []
    for q in pts:
        if not any(q == u for u in uniq):
            uniq.append(q)
    for x, a in enumerate(uniq):
        for b in uniq[x + 1:]:
            if sign(cross(b - a, om - a)) != 0:
                continue
            if exactly_two and sum(1 for q in uniq if sign(cross(b - a, q - a)) == 0) > 2:
                continue
            return True
    return False


def recount_chain(fc: Point, direction: Point, fixed_on_ray: Sequence[Point], cos_alpha: Any,
                  sense: int, k: int, circle_r2: Any, rho: Any, fixed: Sequence[Point],
                  earlier: Sequence[Point], *, p_start: int = 2, omega_end: str = "far",
                  exactly_two: bool = False) -> tuple[list[tuple[int, Point, Point, Point]],
                                                      list[int]]:
    """``([(j, z_ij, omega_ij, f_t)], [p per j < beta k, from j = beta k - 1 down])`` of one ray
    on one side, recounted from the text under the ``chord`` reading (see the module)."""
    beta = len(fixed_on_ray)
    total = beta * k
    z0 = fc + direction * sqrt(circle_r2 / norm2(direction))
    radius2 = circle_r2
    chord_alpha2 = 2 * radius2 * (1 - cos_alpha)             # |z_i0 - P|^2 at angle alpha_m
    z_top = chord_point(fc, z0, chord_alpha2 / 9, sense)
    f_beta = fixed_on_ray[-1]
    ts = _segment_roots(fc, z_top, f_beta, rho * rho)
    if not ts:
        raise _Undef("F_c z_i(beta k) misses C(f_beta, rho)")
    t = ts[-1] if omega_end == "far" else ts[0]
    om_top = fc + (z_top - fc) * t
    out = {total: (z_top, om_top, f_beta)}
    pts = list(fixed) + list(earlier) + [om_top]
    ps = []
    for j in range(total - 1, 0, -1):
        k1, k2 = divmod(j, k)                                  # j = k k_1 + k_2, 0 <= k_2 < k
        f = fixed_on_ray[k1 - 1] if k2 == 0 else fixed_on_ray[k1]
        u, v = out[j + 1][0] - f, z0 - f
        if sign(norm2(v)) == 0:
            raise _Undef("z_i0 = f: the angle at f is undefined")
        side = sign(cross(u, v))
        uh, vh = _unit(u), _unit(v)
        theta_chord2 = norm2(uh - vh)                          # on the unit circle about f
        if side == 0 and sign(dot(u, v)) < 0:
            raise _Undef("opposite directions: the sense of the turn is undefined")
        found = None
        for p in range(p_start, _P_MAX + 1):
            if p == 1 or side == 0:
                w = vh
            else:
                w = chord_point(Point(Q(0), Q(0)), uh, theta_chord2 / (p * p), side)
            om = f + w * rho
            if not _on_line_literal(pts, om, exactly_two):
                found = (p, om)
                break
        if found is None:
            raise _Undef(f"every p <= {_P_MAX} lies on a line of L_ij")
        p, om = found
        ps.append(p)
        out[j] = (_ray_exit(f, om - f, fc, circle_r2), om, f)
        pts.append(om)
    return [(j, *out[j]) for j in sorted(out)], ps


# ------------------------------------------------------------------ the items
BOUND_CHAIN = ("every congruence class of m = 2 or 3 fixed points on the 3x3 square patch with at "
               "least two rays from F_c (no robots: C = C(F_c, p xi) from F), k in {1, 2}, both "
               "sides of every ray, the rays chained in their order (each ray's L_ij holding the "
               "earlier rays' omega); every combination of opaque.omega-p and opaque.omega-end "
               "under opaque.angle-fraction=chord, and the reading exact; the default readings "
               "also under the 4 similarities")
"""The bound of ``def-5.3.2-suitable-notation``'s evidence. Larger patches are not in it: with
four rays and k = 2 the chain's coordinates carry ten nested square roots, and an exact proof that
the recount equals the construction (a zero of their difference) takes minutes each."""

BOUND_SUITABLE = ("the fixed sets of the chain's bound (k in {1, 2}) and the first 120 "
                  "triangles (0, 0), b, c with b, c in [0, 8]^2 (centred at F_c) on which the "
                  "positions exist, k = 1; n = km robots: all on the positions of c1 (FASYM, "
                  "FCHIR) or c2 (FREFL/FMULT with k even); one robot moved to its omega (off "
                  "C), to z_i0, or (c1) to the other side's position; P6 and P7 of "
                  "OpaqueAlgorithm1 (default readings, a robot that sees every robot) against "
                  "Definition 5.3.3. FREFL/FMULT with k odd (c1 with the side taken from the "
                  "robots) are counted and not recounted")
"""The bound of ``def-5.3.3``'s evidence."""


def chain_items() -> Iterator[tuple[tuple[Point, ...], int]]:
    """``(F, k)``: the fixed sets of :data:`BOUND_CHAIN` with two rays or more, k = 1 and 2."""
    from ..algorithms.opaque_notions import fixed_rays
    from ..enumerate import SQUARE, Spec, leaves
    from ..enumerate.convert import to_configuration

    for m in (2, 3):
        sp = Spec(SQUARE, 3, 0, m, "congruence")
        for x in leaves(sp):
            fixed = to_configuration(x, sp, 1).fixed
            if len(fixed_rays(fixed)) >= 2:
                for k in (1, 2):
                    yield fixed, k


def triangle_items() -> Iterator[tuple[tuple[Point, ...], int]]:
    """``(F, 1)``: the triangles ``(0, 0), b, c`` with ``b, c`` on the 9x9 grid ``[0, 8]^2``
    (lexicographic, non-collinear), translated so that ``F_c`` is the origin, on which the
    positions of c1 / c2 exist (the construction is undefined on most small sets:
    docs/interpretations.md 5.3.2 "Finding"), at most :data:`_SUITABLE_TRIANGLES` of them; k = 1
    only (with k = 2 the positions carry six nested square roots and an exact proof that two
    constructions of one position agree takes minutes)."""
    from itertools import combinations

    from ..algorithms.opaque_algorithm_1 import O1View
    from ..algorithms.opaque_notions import Undefined

    grid = [Point(Q(x), Q(y)) for x in range(9) for y in range(9)]
    done = 0
    for b, c in combinations(grid[1:], 2):
        if sign(cross(b, c)) == 0:
            continue
        fc = Point((b.x + c.x) / 3, (b.y + c.y) / 3)
        fixed = tuple(p - fc for p in (grid[0], b, c))
        v = O1View((), 0, fixed, 1)
        try:
            if v.cls in ("FREFL", "FMULT"):
                continue                        # k = 1 odd: c1 with the side from the robots
            v.slots
        except Undefined:
            continue
        yield fixed, 1
        done += 1
        if done >= _SUITABLE_TRIANGLES:
            return


def suitable_items() -> Iterator[tuple[tuple[Point, ...], int]]:
    """``(F, k)`` for Definition 5.3.3: the chain's items, then :func:`triangle_items`."""
    yield from chain_items()
    yield from triangle_items()


_SUITABLE_TRIANGLES = 120
"""How many triangles with positions ``def-5.3.3`` takes (a count: the scan's bound)."""

PROPOSAL_TRIANGLES = ("the first 120 triangles (0, 0), b, c with b, c in [0, 8]^2 (centred at "
                      "F_c) on which the positions of c1 exist (FASYM), k = 1, both sides of "
                      "every ray, every combination of opaque.omega-p and opaque.omega-end under "
                      "the chord reading, each also under the 4 similarities")
"""The family of ``def-5.3.2-suitable-readings``, the check of the correction proposed for
``def-5.3.2-suitable-notation`` (beyond the claim's own grid)."""


def _show(fixed: Sequence[Point], k: int) -> str:
    return "F = [" + ", ".join(f"({p.x}, {p.y})" for p in fixed) + f"], k = {k}"


def _basics(fixed: Sequence[Point]) -> tuple[Point, Any, Any, Any]:
    """``(F_c, cos alpha_m, r^2 of C with no robot, rho)`` -- ``F_c`` as the mean, ``C`` of
    radius ``p xi`` from the implementation (checked by ``def-5.2.1-notation``)."""
    from ..algorithms.opaque_notions import alpha_m_cos, big_circle, fixed_rays
    from ..geometry.radii import rho_no_axis

    m = len(fixed)
    fc = Point(sum((f.x for f in fixed), Q(0)) / m, sum((f.y for f in fixed), Q(0)) / m)
    _, r2, _ = big_circle(fixed, ())
    return fc, alpha_m_cos(fixed_rays(fixed)), r2, rho_no_axis(fixed)


def _impl_chain(fixed: Sequence[Point], k: int, ray: int, sense: int, earlier: Sequence[Point],
                **kw: Any) -> list[tuple[int, Point, Point, Point]] | str:
    from ..algorithms.opaque_notions import (Undefined, big_circle, fixed_rays,
                                             position_chain)
    from ..geometry.radii import rho_no_axis

    _, r2, _ = big_circle(fixed, ())
    try:
        sl = position_chain(fixed_rays(fixed), ray, sense, k, r2, rho_no_axis(fixed), fixed,
                            earlier, **kw)
    except Undefined as e:
        return f"undefined: {e}"
    return [(s.j, s.z, s.omega, s.target) for s in sl]


def _same_slots(a: Any, b: Any) -> bool:
    if isinstance(a, str) or isinstance(b, str):
        return isinstance(a, str) and isinstance(b, str)
    return len(a) == len(b) and all(x[0] == y[0] and x[1] == y[1] and x[2] == y[2]
                                    and x[3] == y[3] for x, y in zip(a, b))


def chain_checks(item: tuple[tuple[Point, ...], int], rec: Callable[..., None]) -> None:
    """Section 5.3.2's construction on ``item = (F, k)`` against :func:`recount_chain` under
    every reading, ``alpha_m`` as the extreme pairwise angle, the literal ``L_ij``, and the
    chains' images under the similarities (see the module)."""
    from ..algorithms.opaque_notions import fixed_rays

    claim = "def-5.3.2-suitable-notation"
    fixed, k = item
    rays = fixed_rays(fixed)
    fc, cos_a, r2, rho = _basics(fixed)
    cosines = [dot(a.direction, b.direction) / sqrt(norm2(a.direction) * norm2(b.direction))
               for x, a in enumerate(rays) for b in rays[x + 1:]]
    rec(claim, "alpha_m", all(sign(c - cos_a) <= 0 for c in cosines)
        and any(sign(c - cos_a) == 0 for c in cosines),
        f"{_show(fixed, k)}: cos alpha_m {cos_a} is not the largest pairwise cosine")
    for sense in (1, -1):
        for p_start in (2, 1):
            for end in ("far", "near"):
                tag = f"omega-p={'from-2' if p_start == 2 else 'from-1'}, omega-end={end}"
                e_impl: list[Point] = []
                e_rec: list[Point] = []
                for i, ray in enumerate(rays):
                    impl = _impl_chain(fixed, k, i, sense, e_impl, p_start=p_start,
                                       omega_end=end)
                    want: Any
                    try:
                        want, ps = recount_chain(fc, ray.direction, ray.fixed, cos_a, sense, k,
                                                 r2, rho, fixed, e_rec, p_start=p_start,
                                                 omega_end=end)
                        lit = recount_chain(fc, ray.direction, ray.fixed, cos_a, sense, k, r2,
                                            rho, fixed, e_rec, p_start=p_start, omega_end=end,
                                            exactly_two=True)[1]
                    except _Undef as e:
                        want, ps, lit = f"undefined: {e}", [], []
                    rec(claim, f"chain ({tag})", _same_slots(impl, want),
                        f"{_show(fixed, k)}, ray {i}, side {sense}: construction "
                        f"{impl if isinstance(impl, str) else len(impl)} slots, recount "
                        f"{want if isinstance(want, str) else len(want)}",
                        positive=not isinstance(want, str))
                    if (p_start, end) == (2, "far") and not isinstance(want, str) and len(
                            _segment_roots(fc, want[-1][1], ray.fixed[-1], rho * rho)) == 2:
                        rec(claim, "gap", True, f"{_show(fixed, k)}, ray {i}, side {sense}: "
                            "F_c z_i(beta k) meets C(f_beta, rho) twice", positive=True)
                    if lit != ps:
                        rec(claim, "gap", True, f"{_show(fixed, k)}, ray {i}, side {sense} "
                            f"({tag}): p {ps} through two points, {lit} through exactly two",
                            positive=True)
                    if isinstance(impl, str) or isinstance(want, str):
                        break
                    e_impl += [s[2] for s in impl]
                    e_rec += [s[2] for s in want]
        exact = _impl_chain(fixed, k, 0, sense, [], angle_reading="exact")
        rec(claim, "chain (angle-fraction=exact)", isinstance(exact, str),
            f"{_show(fixed, k)}: under exact the trisection alpha_m / 3 was built: {exact}")
        _frame_checks(fixed, k, sense, rec)


def _frame_checks(fixed: Sequence[Point], k: int, sense: int, rec: Callable[..., None]) -> None:
    """The default chain of the moved set is the image of the chain (the rays matched by
    direction, the side reversed by a reflection)."""
    from ..algorithms.opaque_notions import fixed_rays

    claim = "def-5.3.2-suitable-notation"
    rays = fixed_rays(fixed)
    base: list[Any] = []
    earlier: list[Point] = []
    for i in range(len(rays)):
        ch = _impl_chain(fixed, k, i, sense, earlier)
        base.append(ch)
        if isinstance(ch, str):
            break
        earlier += [s[2] for s in ch]
    for name, mat, scale, shift in SIMILARITIES:
        def g(p: Point) -> Point:
            return linear(mat, p) * scale + shift
        det = sign(mat[0] * mat[3] - mat[1] * mat[2])
        moved = tuple(g(f) for f in fixed)
        mrays = fixed_rays(moved)
        order = [next(x for x, r in enumerate(mrays)
                      if sign(cross(r.direction, linear(mat, ray.direction))) == 0
                      and sign(dot(r.direction, linear(mat, ray.direction))) > 0)
                 for ray in rays]
        earlier = []
        ok = True
        for i, ch in enumerate(base):
            got = _impl_chain(moved, k, order[i], sense * det, earlier)
            want = ch if isinstance(ch, str) else [(j, g(z), g(om), g(t)) for j, z, om, t in ch]
            ok = ok and _same_slots(got, want)
            if isinstance(got, str) or not ok:
                break
            earlier += [s[2] for s in got]
        rec(claim, "frames", ok, f"{_show(fixed, k)}, side {sense} under {name}: the chain is "
                                 "not the image", positive=not isinstance(base[0], str))


# ------------------------------------------------------------------ Definition 5.3.3
def _swept_cmp(ref: Point, sense: int) -> Callable[[Point, Point], int]:
    """Directions ordered by the angle swept from ``ref`` in ``sense`` (+1 counter-clockwise),
    in ``[0, 2 pi)``: half-plane first (``0 <= angle < pi``), then the cross product."""
    def half(u: Point) -> int:
        c, d = sign(cross(ref, u)) * sense, sign(dot(ref, u))
        return 0 if c > 0 or (c == 0 and d > 0) else 1

    def cmp(u: Point, v: Point) -> int:
        hu, hv = half(u), half(v)
        if hu != hv:
            return hu - hv
        return -sign(cross(u, v)) * sense
    return cmp


def recount_slots(fixed: Sequence[Point], k: int, cls: str, masters: Sequence[Point],
                  sense: int, chain: Callable[..., Any] | None = None) -> list[Point]:
    """The positions ``z`` of ``c1`` / ``c2`` recounted from the chains: ``c2`` (FREFL/FMULT, k
    even) both sides of every ray, ``j <= beta_i k / 2``, each ray's chain alone; ``c1`` the
    side ``sense``, the rays clockwise from the master ray (``masters``: the directions of the
    master rays; FCHIR: one wedge per master ray up to the next one), the omega of the earlier
    rays of the wedge in ``L_ij``. ``chain(i, ray, side, earlier)`` gives a ray's ``[(j, z, omega,
    f)]`` (default :func:`recount_chain`; ``def-5.3.3`` passes the construction, checked by
    ``def-5.3.2-suitable-notation``, so that only the assembly is recounted). Raises
    :class:`_Undef` where the text has no point."""
    from ..algorithms.opaque_notions import fixed_rays

    rays = fixed_rays(fixed)
    fc, cos_a, r2, rho = _basics(fixed)
    if chain is None:
        def chain(i: int, ray: Any, s: int, earlier: Sequence[Point]) -> list:
            return recount_chain(fc, ray.direction, ray.fixed, cos_a, s, k, r2, rho, fixed,
                                 earlier)[0]
    out: list[Point] = []
    if cls in ("FREFL", "FMULT") and k % 2 == 0:
        for i, ray in enumerate(rays):
            for s in (1, -1):
                ch = chain(i, ray, s, ())
                out += [z for j, z, _, _ in ch if 2 * j <= len(ray.fixed) * k]
        return out
    idx = {id(x): i for i, x in enumerate(rays)}
    starts = [r for r in rays if any(sign(cross(r.direction, d)) == 0 and
                                     sign(dot(r.direction, d)) > 0 for d in masters)]
    if cls != "FCHIR":
        starts = starts[:1]
    for m0 in starts:
        by_angle = _swept_cmp(m0.direction, -sense)
        def ray_cmp(a: Any, b: Any) -> int:
            return by_angle(a.direction, b.direction)
        order = sorted(rays, key=cmp_to_key(ray_cmp))
        earlier: list[Point] = []
        for r in order:
            if r is not m0 and r in starts:
                break
            ch = chain(idx[id(r)], r, sense, earlier)
            out += [z for _, z, _, _ in ch]
            earlier += [om for _, _, om, _ in ch]
    return out


def suitable_checks(item: tuple[tuple[Point, ...], int], rec: Callable[..., None]) -> None:
    """Definition 5.3.3 on ``item = (F, k)``: P6 (suitable) and P7 (partially suitable) of
    OpaqueAlgorithm1, decided by a robot that sees every robot, against the text on the
    recounted positions (see the module). FREFL/FMULT with k odd take the side and the master
    ray from the robots' configuration view (M21, line 1924) and are counted as not recounted."""
    from ..algorithms.opaque_algorithm_1 import O1View, p6, p7
    from ..algorithms.opaque_notions import Undefined

    claim = "def-5.3.3"
    fixed, k = item
    base = O1View((), 0, tuple(fixed), k)
    cls = base.cls
    if cls in ("FREFL", "FMULT") and k % 2 == 1:
        return                  # c1 with the side from the robots: not recounted
    fc, _, r2, _ = _basics(fixed)
    try:
        sense = 0 if cls in ("FREFL", "FMULT") else base.sense
        masters = [base.rays[i].direction for i in base.masters] if sense else []
        def chain(i: int, ray: Any, s: int, earlier: Sequence[Point]) -> list:
            ch = _impl_chain(fixed, k, i, s, earlier)
            if isinstance(ch, str):
                raise _Undef(ch)
            return ch
        want = recount_slots(fixed, k, cls, masters, sense, chain)
    except (_Undef, Undefined):
        return                  # no positions (counted by def-5.3.2-suitable-notation)

    def text(robots: Sequence[Point]) -> tuple[bool, bool]:
        on = [sign(norm2(r - fc) - r2) == 0 for r in robots]
        placed = all(any(r == z for z in want) for r, o in zip(robots, on) if o)
        return all(on) and placed, (not all(on)) and placed

    def impl(robots: Sequence[Point]) -> tuple[bool, bool] | str:
        v = O1View(tuple(robots), 0, tuple(fixed), k)
        try:
            return p6(v), p7(v)
        except Undefined as e:
            return f"undefined: {e}"

    n = k * len(fixed)
    rec(claim, "positions", len(want) == n, f"{_show(fixed, k)}: {len(want)} positions for "
                                            f"n = {n} robots", positive=True)
    cases = [("every robot on its position", list(want))]
    if want:
        ch0 = _impl_chain(fixed, k, 0, sense or 1, ())
        z0 = fc + base.rays[0].direction * sqrt(r2 / norm2(base.rays[0].direction))
        who = next((x for x, z in enumerate(want) if not isinstance(ch0, str)
                    and any(z == s[1] for s in ch0)), None)
        if who is not None and not isinstance(ch0, str):
            om = next(s[2] for s in ch0 if s[1] == want[who])
            cases.append(("one robot at its omega", want[:who] + [om] + want[who + 1:]))
            cases.append(("one robot at z_i0", want[:who] + [z0] + want[who + 1:]))
            other = _impl_chain(fixed, k, 0, -(sense or 1), ())
            if sense and not isinstance(other, str):
                j = next(s[0] for s in ch0 if s[1] == want[who])
                mirror = next(s[1] for s in other if s[0] == j)
                cases.append(("one robot on the other side", want[:who] + [mirror] +
                              want[who + 1:]))
    for what, robots in cases:
        if any(a == b for x, a in enumerate(robots) for b in robots[x + 1:]):
            continue                                    # a multiplicity: not a configuration
        got, expect = impl(robots), text(robots)
        rec(claim, f"P6/P7 ({what})", got == expect,
            f"{_show(fixed, k)}, {what}: P6/P7 {got}, Definition 5.3.3 {expect}",
            positive=expect[0] or expect[1])


_CHECKS = {"def-5.3.2-suitable-notation": (chain_checks, chain_items),
           "def-5.3.3": (suitable_checks, suitable_items)}


def scan(claim: str, time_limit: float, max_items: int | None = None) -> dict:
    """The scan of ``claim`` (:func:`kverify.proofs.scanloop.run_scan`)."""
    fn, items = _CHECKS[claim]
    return run_scan(items(), fn, time_limit, max_items)
