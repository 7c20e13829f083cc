"""Model checking AlgorithmNoAxis (Chapter 4) with the chapter's own goal and properties.

Until the model spec of issue 12 routes ``--model no-axis`` through ``kverify check``, this
module is the checker's Chapter 4 entry point: :func:`check_no_axis` explores one instance with
the engine's LCM semantics (:class:`~kverify.check.robots.RobotSystem`, agreement ``no-axis``:
the frame family of the eight symmetries of the square; the algorithm is equivariant under every
rotation, reflection and scale, ``tests/test_algorithms_no_axis.py``) and with

* the final test of Section 4.2.5 with ``rho = rho_1/3`` (Section 4.2);
* the properties of every robot model (no multiplicity point, no possible collision, final
  configurations stay final, termination);
* ``solvability preserved`` (Lemmas 4.4.3, 4.4.4, 4.4.9, 4.5.1-4.5.3): ``C(t)`` never satisfies
  the criterion of Theorem 4.3.1 (:func:`kverify.models.no_axis.crit_4_3_1`), when ``C(0)``
  does not;
* the progress of MovetoLine (:func:`progress_properties`: ``g_i(t') + delta <= g_i(t)``,
  Lemma 4.4.11, and ``V_k`` decreases, Definition 4.4.10 / Lemma 4.4.12; transition
  properties on FSYNC/SSYNC steps in which a candidate moved, ``not-applicable`` under ASYNC);
* ``Table 4.1`` and ``Table 4.3`` (transition properties, checked on steps that move a robot;
  a step into a final configuration is always allowed);
* ``a phase of Algorithm 4.1 holds`` (every non-final configuration is in a row of Table 4.3).

Negative control (:func:`check_no_axis` with ``symmetric_adversary=True``): the mirror-symmetric
SSYNC adversary of Theorem 4.3.1 about the line ``L`` of its witness; the configuration must
stay symmetric and never become final.

Layer 6 (check).

Examples
--------
>>> from kverify.check.instances import NO_AXIS
>>> r = check_no_axis(NO_AXIS["na-fmult-p11-k1"], "fsync", max_states=2000)
>>> r.outcome.name
'verified'
"""

from __future__ import annotations

import time
from typing import Any

from ..configuration import Configuration
from ..geometry import Isometry, Point, reflection
from ..numbers import Q, mpq, parse_number, to_str
from ..readings import Readings
from .explore import Options, check
from .protocol import Property
from .robots import RobotSystem, robot_properties

__all__ = ["NoAxisRobotSystem", "check_no_axis", "not_unsolvable_431", "no_axis_properties", "theorem_431_axis",
           "criterion_431", "progress_properties", "mtl_candidates", "line_destinations", "g_of",
           "G_PROPERTY", "V_PROPERTY", "X_PROPERTY", "G_CORRECTED", "mtl_exit_property",
           "CHECKER_READINGS", "shadow_suffix", "mirror_class", "T42_PROPERTY",
           "table_4_2_property", "mtl_rows", "recount_candidates"]


def _final_test(config: Configuration):
    from ..models.goal import is_final
    from ..geometry.radii import rho_no_axis

    F, k = config.fixed, config.k
    rho = rho_no_axis(F)
    if rho is None:
        return lambda R: False  # m = 1: no radius (Section 4.2); never final
    return lambda R: is_final(F, R, k, rho)


def _scene(m: Any, s: Any):
    from ..algorithms.no_axis.common import Scene

    pos = m.positions(s)
    key = pos
    hit = m._scene_cache.get(key)
    if hit is None:
        if len(set(pos)) < len(pos):
            return None
        hit = Scene(Configuration(pos, m.config.fixed, m.config.k), 0, m.readings)
        if len(m._scene_cache) > 100_000:
            m._scene_cache.clear()
        m._scene_cache[key] = hit
    return hit


def _phase(m: Any, s: Any) -> str | None:
    from ..algorithms.no_axis.algorithm_no_axis import phase

    sc = _scene(m, s)
    if sc is None:
        return None
    return sc.cached("phase", lambda: phase(sc))


def criterion_431(c: Configuration) -> str | None:
    """Theorem 4.3.1's criterion through the lines of ``F`` (a line of symmetry of ``R u F`` is
    one of ``F``): a line of ``L'`` mapping ``R`` onto ``R`` with no robot on it, ``k`` odd,
    FREFL u FMULT. Returns a description of the line or None. Cross-checked against
    :func:`kverify.models.no_axis.crit_4_3_1` (``tests/test_check_no_axis.py``); ``m = 1`` is
    delegated to it."""
    from ..models.no_axis import crit_4_3_1, no_axis_facts
    from ..numbers import sign
    from ..geometry import cross
    from ..symmetry import fixed_group

    if c.k % 2 == 0:
        return None
    g = fixed_group(c)
    if g.is_infinite():
        hit = crit_4_3_1(no_axis_facts(c))
        return None if hit is None else str(hit["L"])
    if len(g.axes) == 0:
        return None
    rs = set(c.robots)
    for ax in g.axes:
        on = lambda p: sign(cross(ax.direction, p - ax.point)) == 0  # noqa: E731
        if not any(on(f) for f in c.fixed) or any(on(r) for r in c.robots):
            continue
        refl = reflection(ax.point, ax.direction)
        if all(refl.apply(r) in rs for r in c.robots):
            return f"line through ({', '.join(ax.point.strs())}) along " \
                   f"({', '.join(ax.direction.strs())})"
    return None


def not_unsolvable_431(c: Configuration) -> bool:
    """A cheap exact sufficient test that ``C(t)`` does *not* satisfy Theorem 4.3.1 (so that
    :func:`kverify.models.no_axis.thesis_verdict` is not ``unsolvable``); False means "do not
    know", and the caller computes the full verdict.

    The verdict is ``unsolvable`` only when ``n = km``, ``k`` is odd and a line of symmetry of
    ``R u F`` (robots to robots, fixed points to fixed points, Section 4.3) exists. Such a
    reflection maps ``F`` onto ``F``, so it is one of the reflections of the (finite, rational,
    memoized) group of ``F``; if none of those maps ``R`` onto ``R`` there is no such line. This
    avoids the automorphism group of ``R u F`` with algebraic coordinates (about 3 CPU s per
    state on ``na-p9-centre-k1`` with delta = 1, docs/modelcheck.md). An infinite group of ``F``
    (``m = 1``) gives False. Point membership is exact (``Point.__eq__``; the hash is coarse).

    Examples
    --------
    >>> from kverify.geometry import pt
    >>> F = (pt(-4, 0), pt(4, 0))
    >>> not_unsolvable_431(Configuration((pt(1, 3), pt(2, -3)), F, 1))
    True
    >>> not_unsolvable_431(Configuration((pt(1, 3), pt(1, -3)), F, 1))  # symmetric about y = 0
    False
    >>> not_unsolvable_431(Configuration((pt(1, 3), pt(1, -3), pt(0, 1), pt(0, 2)), F, 2))  # k even
    True
    """
    from ..symmetry import fixed_group

    if c.k % 2 == 0 or c.n != c.k * c.m:
        return True
    g = fixed_group(c)
    if g.is_infinite():
        return False
    rs = set(c.robots)
    return not any(all(refl.apply(r) in rs for r in c.robots) for refl in g.reflections)


def no_axis_properties(m: Any) -> list[Property]:
    """The Chapter 4 properties added to :func:`~kverify.check.robots.robot_properties`."""
    from ..algorithms.no_axis.algorithm_no_axis import table_4_3_allows
    from ..algorithms.no_axis.symmetry_breaking import TABLE_4_1, sb_phase
    from ..models.no_axis import thesis_verdict

    props = []
    if thesis_verdict(m.config).verdict != "unsolvable":
        def solvable(mm: Any, s: Any) -> Any:
            pos = mm.positions(s)
            if len(set(pos)) < len(pos):
                return True  # the multiplicity property reports it
            hit = criterion_431(Configuration(pos, mm.config.fixed, mm.config.k))
            return True if hit is None else (
                f"C(t) satisfies the criterion of Theorem 4.3.1 (L: {hit})")
        props.append(Property.always("solvability preserved (Theorem 4.3.1 never holds)",
                                     solvable, "lem-4.5.3"))

    def moved(s: Any, t: Any) -> bool:
        return m.positions(s) != m.positions(t)

    def table41(mm: Any, s: Any, a: Any, t: Any) -> Any:
        if not moved(s, t):
            return True
        sa, sb_ = _scene(mm, s), _scene(mm, t)
        if sa is None or sb_ is None or sa.cls != "FMULT" or mm.is_final(t):
            return True
        pa = sa.cached("sb-phase", lambda: sb_phase(sa))
        if pa not in TABLE_4_1:
            return True
        pb = sb_.cached("sb-phase", lambda: sb_phase(sb_))
        return True if pb in TABLE_4_1[pa] else f"Table 4.1: {pa} -> {pb} not allowed"

    def table43(mm: Any, s: Any, a: Any, t: Any) -> Any:
        if not moved(s, t):
            return True
        sa, sb_ = _scene(mm, s), _scene(mm, t)
        if sa is None or sb_ is None:
            return True
        return table_4_3_allows(sa, sb_)

    def some_phase(mm: Any, s: Any) -> Any:
        ph = _phase(mm, s)
        return True if ph != "none" else "no phase of Algorithm 4.1 holds (not final): " \
                                         "the robots stay"

    props += progress_properties(m)
    props += table_4_2_property(m)
    props += mtl_exit_property(m)
    props += [Property.transition("Table 4.1 (SymmetryBreaking transitions)", table41,
                                  "lem-4.4.2"),
              Property.transition("Table 4.3 (AlgorithmNoAxis transitions)", table43,
                                  "thm-4.5.4"),
              Property.always("a phase of Algorithm 4.1 holds", some_phase, "thm-4.5.4")]
    return props


# -- the progress of MovetoLine (Definitions 4.4.10 and 4.4.14, Lemmas 4.4.11-4.4.12) ------------
def _brief(x: object, limit: int = 120) -> str:
    """``x`` printed exactly when short, else its value to 12 digits (display only: the
    comparison above is exact) and the length of its exact expression."""
    text = str(x)
    if len(text) <= limit:
        return text
    return f"~{float(x):.12g} (exact expression of {len(text)} characters)"  # type: ignore[arg-type]


G_PROPERTY = "MovetoLine: g_i(t') + delta <= g_i(t) for the candidate (Lemma 4.4.11)"
X_PROPERTY = ("MovetoLine ends: every fair run from C(0) in P4 v P5 leaves P4 v P5 "
              "(Lemma 4.4.13)")
V_PROPERTY = "MovetoLine: V_k = (N_1, g_i) decreases (Definition 4.4.10, Lemma 4.4.12)"
G_CORRECTED = ("MovetoLine: g_i(t') + delta <= g_i(t), or r_i(t') is its destination at t, or "
               "p_1(t) does not exist (Lemma 4.4.11 as corrected)")
"""The progress of Lemma 4.4.11 as restated in ``proofs/corrections.toml`` (a proposal of
kverify, not the thesis): the printed inequality, except on the steps where the candidate's
move ended at the destination it computed at ``t`` (shorter than delta) or where ``p_1(t)``
(the ray of the move meeting the destination half-line) does not exist. Under the reading
``no-axis.g-miss=not-judged`` the last exception is the reading's own."""


def mtl_candidates(sc: Any, n1_reading: str | None = None) -> list[tuple[int, int, Point, int]]:
    """``(wedge, candidate robot, destination direction, N_1)`` of every wedge with a surplus
    robot when ``C(t)`` is in ``P4`` (``V_i u T_i`` of ``W1``) or ``P5`` (``Area(W_i)`` of
    ``W2``); ``[]`` in any other phase. ``N_1`` is the number of surplus robots of the wedge
    (Definition 4.4.10) under the reading ``no-axis.N1-count`` of the scene
    (:func:`~kverify.algorithms.no_axis.move_to_line.n1_count`)."""
    from ..algorithms.no_axis.move_to_line import (area_members, candidates,
                                                   destination_lines, n1_count,
                                                   surplus_robots, surplus_w1, surplus_w2,
                                                   v_members, w1, w2)

    ph = sc.cached("phase", lambda: _phase_of(sc))
    out: list[tuple[int, int, Point, int]] = []
    if ph not in ("P4", "P5"):
        return out
    chir = ph == "P4"
    ws = w1(sc) if chir else w2(sc)
    for i, w in enumerate(ws):
        if not (surplus_w1(sc, w) if chir else surplus_w2(sc, ws, i)):
            continue
        own, members = v_members(sc, w) if chir else area_members(sc, ws, i)
        pool = surplus_robots(sc, members, own)
        n1 = n1_count(sc, members, n1_reading or sc.readings.get("no-axis.N1-count"))
        try:
            lines = destination_lines(sc, ws, i, chir)
        except ValueError:
            continue
        for d in lines:
            out.extend((i, c, d, n1) for c in candidates(sc, pool, d))
    return out


def _phase_of(sc: Any) -> str:
    from ..algorithms.no_axis.algorithm_no_axis import phase

    return phase(sc)


def _p1(sc: Any, r: Point, dest: Point, d: Point) -> Point | None:
    """``p_1``: where the ray from ``r`` through ``dest`` meets the destination half-line
    (direction ``d`` from ``F_c``), or None."""
    from ..geometry import dot, line_intersection
    from ..numbers import sign

    q = line_intersection(r, dest - r, sc.fc, d)
    if q is not None and sign(dot(q - r, dest - r)) > 0 and sign(dot(q - sc.fc, d)) >= 0:
        return q
    return None


def g_of(sc: Any, r: Point, dest: Point, d: Point, miss: str | None = None) -> Any:
    """``g_i^2`` (Definition 4.4.10): the squared distance from ``r`` to the point ``p_1`` where
    the ray from ``r`` through ``dest`` meets the destination half-line (direction ``d`` from
    ``F_c``). A ray that misses it (the definition leaves ``p_1`` undefined) gives, under the
    reading ``no-axis.g-miss=distance-to-x`` (the default), the squared distance to ``x``, the
    point of the half-line nearest to ``r`` (as
    :func:`~kverify.algorithms.no_axis.algorithm_no_axis.movetoline_progress_key`), and None
    under ``not-judged``."""
    from ..algorithms.no_axis.move_to_line import foot
    from ..geometry import dot, line_intersection, norm2
    from ..numbers import sign

    q = line_intersection(r, dest - r, sc.fc, d)
    if q is not None and sign(dot(q - r, dest - r)) > 0 and sign(dot(q - sc.fc, d)) >= 0:
        return norm2(q - r)
    if (miss or sc.readings.get("no-axis.g-miss")) == "not-judged":
        return None
    return norm2(foot(sc, r, d) - r)


def line_destinations(sc: Any, c: int, d: Point) -> list[Point]:
    """The destinations (global) MovetoLine gives candidate ``c`` for the destination line of
    direction ``d`` (Section 4.4.2.4: c1-c3, m4-m6; [] when it has none, e.g. ``x = r_i``). A
    candidate of two destination lines has one plan choice per line; the measures pair each
    choice with its own line."""
    import kverify.algorithms.no_axis.move_to_line as mtl
    from ..algorithms.no_axis.common import Scene

    sc_c = Scene(sc.c, c, sc.readings)
    me = sc.c.robots[c]
    x = mtl.foot(sc_c, me, d)
    if x == me:
        return []
    cond = mtl.condition(sc_c, x)
    res = (mtl.m4(sc_c, x) if cond == "c1" else
           mtl.m5(sc_c, x, d) if cond == "c2" else mtl.m6(sc_c, x, d))
    return [] if isinstance(res, str) else [z for z in res if not z == me]


def _planned_g(sc: Any, c: int, d: Point, miss: str | None = None) -> list:
    """``g_i^2`` of every destination candidate ``c`` computes for the line ``d``."""
    r = sc.c.robots[c]
    return [g_of(sc, r, z, d, miss) for z in line_destinations(sc, c, d)]


def _towards(a: Point, b: Point, z: Point) -> bool:
    """``b`` lies on the ray from ``a`` through ``z`` (a move from ``a`` towards ``z``)."""
    from ..geometry import cross, dot
    from ..numbers import sign

    return sign(cross(b - a, z - a)) == 0 and sign(dot(b - a, z - a)) > 0


def _moved_candidates(mm: Any, s: Any, t: Any, n1r: str | None = None
                      ) -> tuple[Any, Any, list]:
    """The scenes of ``s`` and ``t`` and the MovetoLine candidates of ``s`` that moved in the
    step (FSYNC/SSYNC: a robot that moved completed its LCM cycle)."""
    if getattr(mm.system, "scheduler", None) not in ("fsync", "ssync"):
        return None, None, []
    a, b = mm.positions(s), mm.positions(t)
    if a == b:
        return None, None, []
    sa, sb = _scene(mm, s), _scene(mm, t)
    if sa is None or sb is None or mm.is_final(t):
        return None, None, []
    moved = [(i, c, d, n1) for i, c, d, n1 in sa.cached(("mtl", n1r),
                                                         lambda: mtl_candidates(sa, n1r))
             if a[c] != b[c] and any(_towards(a[c], b[c], z)
                                     for z in line_destinations(sa, c, d))]
    return sa, sb, moved


def _cmp_sqrt(x2: Any, y2: Any, delta: Any) -> int:
    """Sign of ``sqrt(x2) - sqrt(y2) - delta`` (exact; ``x2, y2 >= 0``, ``delta > 0``), without
    nested radicals: with ``u = x2 - y2 - delta^2`` the sign is that of
    ``x2 - (sqrt(y2) + delta)^2 = u - 2 delta sqrt(y2)``, i.e. -1 when ``u < 0`` and else the
    sign of ``u^2 - 4 delta^2 y2`` (both sides non-negative). :func:`_cmp_sqrt_radicals` is
    the direct form (tests/test_check_no_axis.py compares them).

    Examples
    --------
    >>> from kverify.numbers import Q
    >>> _cmp_sqrt(Q(16), Q(4), Q(1)), _cmp_sqrt(Q(9), Q(4), Q(1)), _cmp_sqrt(Q(5), Q(4), Q(1))
    (1, 0, -1)
    """
    from ..numbers import sign

    u = x2 - y2 - delta * delta
    if sign(u) < 0:
        return -1
    return sign(u * u - 4 * delta * delta * y2)


def _cmp_sqrt_radicals(x2: Any, y2: Any, delta: Any) -> int:
    """Sign of ``sqrt(x2) - sqrt(y2) - delta`` computed with the radicals (the old path)."""
    from ..numbers import sign, sqrt

    return sign(sqrt(x2) - sqrt(y2) - delta)


def progress_properties(m: Any, variant: Readings | None = None, suffix: str = ""
                        ) -> list[Property]:
    """Lemma 4.4.11 and Lemma 4.4.12 as transition properties (FSYNC and SSYNC steps; under
    ASYNC a move event need not end a cycle, so they are not judged there).

    On a step ``C(t) -> C(t')`` from ``P4`` or ``P5`` in which a candidate robot ``r_i`` of a
    wedge ``V_k`` (``W_k``) moved, with ``g_i(t)`` from the ray of its actual move:

    * ``g``: if at ``t'`` the configuration is still in the same phase, ``r_i`` is still a
      candidate for the same destination line and ``x(t') != r_i(t')``, then every destination
      it computes at ``t'`` gives ``g_i(t') + delta <= g_i(t)``;
    * ``V``: ``V_k(t') < V_k(t)`` lexicographically, ``V_k = (N_1, g)`` with ``g`` at ``t'``
      the smallest over the wedge's (candidate, destination line) pairs of the largest ``g``
      over that pair's destinations (``N_1(t') = 0`` when the wedge has no surplus robot any
      more or ``C(t')`` left ``P4``/``P5``).

    A candidate of two destination lines has one destination per line; each is measured
    against its own line, and the step's move is paired with the line it heads to.

    ``m.mtl_judged`` counts, per property name, the explored steps on which the measure
    compared values (a step with no moved candidate, or whose candidate has no destination at
    ``t'``, judges nothing): 0 after a whole graph means the property held vacuously there.
    """
    delta = m.system.delta
    base = getattr(m, "readings", None) or Readings()
    miss = (variant or base).get("no-axis.g-miss")
    n1r = (variant or base).get("no-axis.N1-count")
    G_NAME, V_NAME, GC_NAME = (G_PROPERTY + suffix, V_PROPERTY + suffix, G_CORRECTED + suffix)
    if not suffix or not isinstance(getattr(m, "mtl_judged", None), dict):
        m.mtl_judged = {}  # steps each measure compared a value on (its exercise count)
    judged = m.mtl_judged
    judged.update({G_NAME: 0, V_NAME: 0, GC_NAME: 0})

    def g_steps(mm: Any, s: Any, t: Any) -> Any:
        """The candidate moves of ``s -> t`` the g_i measures judge: the phase unchanged, the
        robot still the candidate for the same line, not yet at its foot. Yields ``(i, c, d,
        sa, sb, ps, pt_, pa)``."""
        from ..algorithms.no_axis.move_to_line import foot

        sa, sb, moved = _moved_candidates(mm, s, t, n1r)
        if not moved:
            return
        pa = sa.cached("phase", lambda: _phase_of(sa))
        pb = sb.cached("phase", lambda: _phase_of(sb))
        if pb != pa:
            return
        after = sb.cached(("mtl", n1r), lambda: mtl_candidates(sb, n1r))
        ps, pt_ = mm.positions(s), mm.positions(t)
        for i, c, d, _ in moved:
            if not any(j == i and cc == c and dd == d for j, cc, dd, _n in after):
                continue
            if foot(sb, pt_[c], d) == pt_[c]:
                continue
            yield i, c, d, sa, sb, ps, pt_, pa

    def g_test(mm: Any, s: Any, a: Any, t: Any) -> Any:
        for i, c, d, sa, sb, ps, pt_, pa in g_steps(mm, s, t):
            g0 = g_of(sa, ps[c], pt_[c], d, miss)
            g1s = _planned_g(sb, c, d, miss)
            if g0 is None or any(g1 is None for g1 in g1s):
                continue     # p_1 undefined (no-axis.g-miss=not-judged): nothing to judge
            if g1s:
                judged[G_NAME] += 1
            for g1 in g1s:
                if _cmp_sqrt(g0, g1, delta) < 0:
                    return (f"Lemma 4.4.11: r{c} in wedge {i} ({pa}): g_i(t)^2 = "
                            f"{_brief(g0)}, g_i(t')^2 = {_brief(g1)}: g_i(t') + delta > g_i(t)")
        return True

    def g_corrected(mm: Any, s: Any, a: Any, t: Any) -> Any:
        """Lemma 4.4.11 as corrected (proofs/corrections.toml): the step is also excepted
        when ``r_i(t')`` is a destination ``r_i`` computed at ``t`` (a move shorter than
        delta that ended at its destination) or ``p_1(t)`` does not exist (the ray of the
        move misses the destination half-line)."""
        for i, c, d, sa, sb, ps, pt_, pa in g_steps(mm, s, t):
            if any(z == pt_[c] for z in line_destinations(sa, c, d)):
                continue     # the move ended at its destination computed at t
            if _p1(sa, ps[c], pt_[c], d) is None:
                continue     # p_1(t) does not exist
            g0 = g_of(sa, ps[c], pt_[c], d, miss)
            g1s = _planned_g(sb, c, d, miss)
            if g0 is None or any(g1 is None for g1 in g1s):
                continue
            if g1s:
                judged[GC_NAME] += 1
            for g1 in g1s:
                if _cmp_sqrt(g0, g1, delta) < 0:
                    return (f"Lemma 4.4.11 as corrected: r{c} in wedge {i} ({pa}): g_i(t)^2 = "
                            f"{_brief(g0)}, g_i(t')^2 = {_brief(g1)}: g_i(t') + delta > "
                            f"g_i(t), r_i(t') is not its destination at t and p_1(t) exists")
        return True

    def v_test(mm: Any, s: Any, a: Any, t: Any) -> Any:
        from ..numbers import sign

        sa, sb, moved = _moved_candidates(mm, s, t, n1r)
        if not moved:
            return True
        pa = sa.cached("phase", lambda: _phase_of(sa))
        pb = sb.cached("phase", lambda: _phase_of(sb))
        after = sb.cached(("mtl", n1r), lambda: mtl_candidates(sb, n1r)) if pb == pa else []
        ps, pt_ = mm.positions(s), mm.positions(t)
        for i in sorted({i for i, *_ in moved}):
            n0 = next(n for j, _c, _d, n in moved if j == i)
            g0 = [g_of(sa, ps[c], pt_[c], d, miss) for j, c, d, _ in moved if j == i]
            mine = [(c, d, n) for j, c, d, n in after if j == i]
            n1 = mine[0][2] if mine else 0
            if n1 != n0:
                judged[V_NAME] += 1
            if n1 < n0:
                continue
            if n1 > n0:
                return f"Definition 4.4.10: N_1 of wedge {i} grew from {n0} to {n1} ({pa})"
            plans = [gs for gs in (_planned_g(sb, c, d, miss) for c, d, _ in mine) if gs]
            if any(g is None for g in g0) or any(g is None for gs in plans for g in gs):
                continue     # p_1 undefined (no-axis.g-miss=not-judged): g not compared
            per_line = [max(gs, key=_key) for gs in plans]
            if not per_line:
                continue
            judged[V_NAME] += 1
            lo0 = min(g0, key=_key)
            hi1 = min(per_line, key=_key)
            if sign(hi1 - lo0) >= 0:
                return (f"Lemma 4.4.12: V_k of wedge {i} ({pa}) did not decrease: N_1 = {n0} "
                        f"and g^2 from {lo0} to {hi1}")
        return True

    def cycles(mm: Any) -> bool:
        return getattr(mm.system, "scheduler", None) in ("fsync", "ssync")

    return [Property.transition(G_NAME, g_test, "lem-4.4.11", applies=cycles),
            Property.transition(V_NAME, v_test, "lem-4.4.12", applies=cycles),
            Property.transition(GC_NAME, g_corrected, "lem-4.4.11", applies=cycles)]


def mtl_exit_property(m: Any) -> list[Property]:
    """Lemma 4.4.13 ("If C(t) for t >= 0 is in P_4 or P_5, then by the execution of MovetoLine
    within finite time the configuration would eventually be neither in P_4 nor in P_5", seed
    line 1500) as an ``eventually`` property of the run from ``C(0)``, present only when
    ``C(0)`` is in one of the rows of Table 4.3 in which MovetoLine runs (``phase`` ``P4``,
    i.e. ``¬P7 ∧ P4``, or ``P5``, i.e. ``¬(P1 ∨ P2 ∨ P3) ∧ ¬P9 ∧ P5``): every fair run reaches a
    configuration that is final or in another row (a state with a multiplicity point counts as
    left: the multiplicity property reports it). A violation is a deadlock or a fair cycle that
    stays in P4 u P5. ``C(t)`` for ``t > 0`` is covered by taking it as ``C(0)`` (the grid
    families of ``kverify.proofs.chapter4`` start every class whose ``C(0)`` is in P4 v P5);
    a run that enters P4 / P5 later does not carry the property. No property without
    ``m.liveness`` (docs/interpretations.md "4.4.2.6 Lemma 4.4.13").

    Examples
    --------
    >>> from kverify.check.instances import NO_AXIS
    >>> r = check_no_axis(NO_AXIS["na-p5-mtl-k1"], "fsync", delta=Q(1), max_states=100)
    >>> r.statuses[X_PROPERTY]
    'holds'
    >>> X_PROPERTY in check_no_axis(NO_AXIS["na-fmult-p11-k1"], "fsync", delta=Q(1)).statuses
    False
    """
    from ..algorithms.no_axis.common import Scene

    if not getattr(m, "liveness", True):
        return []
    c = m.config
    if len(set(c.robots)) < len(c.robots):
        return []
    if _phase_of(Scene(c, 0, m.readings)) not in ("P4", "P5"):
        return []

    def left(mm: Any, s: Any) -> bool:
        return bool(mm.is_final(s)) or _phase(mm, s) not in ("P4", "P5")

    return [Property.eventually(X_PROPERTY, left, "lem-4.4.13")]


# -- Table 4.2 (Section 4.4.2.4, issue 13, eleventh session) --------------------------------------
T42_PROPERTY = "Table 4.2 (MovetoLine transitions)"
"""Table 4.2 (seed line 1447) as a transition property, with the candidate rule of Section
4.4.2.2 recounted (docs/interpretations.md "4.4.2.4 Table 4.2 as a transition property")."""


def _half_line_d2(fc: Point, r: Point, d: Point) -> Any:
    """``d(r, L)^2`` for the half-line ``L = F_c + s d`` (``s >= 0``), recounted here (not
    ``move_to_line.foot``): the perpendicular distance where the foot lies on ``L``, else the
    distance to ``F_c``."""
    from ..geometry import dot, norm2
    from ..numbers import sign

    s = dot(r - fc, d)
    if sign(s) <= 0:
        return norm2(r - fc)
    return norm2(r - fc) - s * s / norm2(d)


def recount_candidates(sc: Any, pool: list[int], d: Point) -> list[int]:
    """Section 4.4.2.2 recounted: the surplus robots of ``pool`` closest to the destination
    half-line ``d``, ties by the farthest from ``F_c``, remaining ties all of them."""
    from ..geometry import norm2
    from ..numbers import sign

    if not pool:
        return []
    rs = sc.c.robots
    dist = {i: _half_line_d2(sc.fc, rs[i], d) for i in pool}
    near = [i for i in pool if all(sign(dist[i] - dist[j]) <= 0 for j in pool)]
    far = {i: norm2(rs[i] - sc.fc) for i in near}
    return [i for i in near if all(sign(far[i] - far[j]) >= 0 for j in near)]


def mtl_rows(sc: Any) -> list[tuple[int, int, Point]]:
    """``(wedge, candidate, destination direction)`` of every wedge with a surplus robot when
    Algorithm 4.1 runs MovetoLine at ``C(t)`` (``phase`` ``P4`` or ``P5``), the candidates by
    :func:`recount_candidates` ([] in any other phase)."""
    from ..algorithms.no_axis.move_to_line import (area_members, destination_lines,
                                                   surplus_robots, surplus_w1, surplus_w2,
                                                   v_members, w1, w2)

    ph = sc.cached("phase", lambda: _phase_of(sc))
    if ph not in ("P4", "P5"):
        return []
    chir = ph == "P4"
    ws = w1(sc) if chir else w2(sc)
    out: list[tuple[int, int, Point]] = []
    for i, w in enumerate(ws):
        if not (surplus_w1(sc, w) if chir else surplus_w2(sc, ws, i)):
            continue
        own, members = v_members(sc, w) if chir else area_members(sc, ws, i)
        pool = surplus_robots(sc, members, own)
        try:
            lines = destination_lines(sc, ws, i, chir)
        except ValueError:
            continue
        for d in lines:
            out.extend((i, c, d) for c in recount_candidates(sc, list(pool), d))
    return out


def _row_destinations(sc: Any, c: int, d: Point, ph: str) -> tuple[str, str, list[Point]]:
    """``(condition, movement, destinations)``: the condition ``c_1``-``c_3`` of candidate
    ``c`` for the line ``d`` and the destinations of the movement Table 4.2 gives for it
    (``move_to_line.TABLE_4_2``, read at call time); no destination where the movement is
    undefined there (or ``x = r_i``: Section 4.4.2.4 gives no movement)."""
    import kverify.algorithms.no_axis.move_to_line as mtl
    from ..algorithms.no_axis.common import Scene

    sc_c = Scene(sc.c, c, sc.readings)
    me = sc.c.robots[c]
    x = mtl.foot(sc_c, me, d)
    if x == me and sc.readings.get(mtl.X_AT_R.name) == "along-line":
        # kverify's proposed rule (reading no-axis.x-at-r): x moves along L by rho, then the
        # row of Table 4.2 applies to that x as to any other
        from ..geometry import norm2
        from ..numbers import sqrt

        x = me + d * (sc_c.rho / sqrt(norm2(d)))
    if x == me:
        return "-", "-", []
    cond = mtl.condition(sc_c, x)
    mv = mtl.TABLE_4_2[(ph, cond)][0]
    try:
        res = (mtl.m4(sc_c, x) if mv == "m4" else mtl.m5(sc_c, x, d) if mv == "m5"
               else mtl.m6(sc_c, x, d))
    except (IndexError, ValueError):      # the movement does not apply to this condition
        res = "undefined"
    return cond, mv, [] if isinstance(res, str) else [z for z in res if not z == me]


def _heads_to(a: Point, b: Point, z: Point) -> bool:
    """``b`` lies on the ray from ``a`` through ``z`` (a move from ``a`` towards ``z``)."""
    from ..geometry import cross, dot
    from ..numbers import sign

    return sign(cross(b - a, z - a)) == 0 and sign(dot(b - a, z - a)) > 0


def table_4_2_property(m: Any) -> list[Property]:
    """Table 4.2 (seed line 1447) as a transition property on FSYNC and SSYNC steps that move
    a robot from a configuration in which Algorithm 4.1 runs MovetoLine (``phase`` ``P4`` =
    ``¬P7 ∧ P4``, ``P5``; a step into a final configuration is always allowed, as for Tables
    4.1 and 4.3):

    * every robot that moved is a candidate of a wedge with a surplus robot (Section 4.4.2.2,
      :func:`recount_candidates`) and moved towards a destination of the movement the row of its
      condition gives (``c_1 -> m_4``, ``c_2 -> m_5``, ``c_3 -> m_6``);
    * the phase after is one the row allows (``P4 or ¬P4``, ``P5 or ¬P5``: every phase, so this
      column constrains nothing; it is checked as printed).

    Under ASYNC a move event need not follow a Look of the current configuration, so the
    property is not judged there. ``m.mtl_judged[T42_PROPERTY]`` counts the judged steps.
    """
    from ..algorithms.no_axis.move_to_line import TABLE_4_2, p4, p5

    judged = m.mtl_judged if isinstance(getattr(m, "mtl_judged", None), dict) else {}
    m.mtl_judged = judged
    judged[T42_PROPERTY] = 0

    def test(mm: Any, s: Any, a: Any, t: Any) -> Any:
        if not cycles(mm):
            return True
        pa, pb = mm.positions(s), mm.positions(t)
        if pa == pb or mm.is_final(t):
            return True
        sa, sb = _scene(mm, s), _scene(mm, t)
        if sa is None or sb is None:
            return True
        ph = _phase(mm, s)
        if ph not in ("P4", "P5"):
            return True
        judged[T42_PROPERTY] += 1
        rows = sa.cached("t42-rows", lambda: mtl_rows(sa))
        conds = []
        for j in (j for j in range(len(pa)) if pa[j] != pb[j]):
            mine = [(i, d) for i, c, d in rows if c == j]
            if not mine:
                return (f"Table 4.2 ({ph}): r{j} moved but is the candidate of no wedge "
                        f"(Section 4.4.2.2 recounted: the surplus robot closest to the "
                        f"destination line, ties farthest from F_c)")
            seen = []
            for i, d in mine:
                cond, mv, dests = _row_destinations(sa, j, d, ph)
                if any(_heads_to(pa[j], pb[j], z) for z in dests):
                    conds.append(cond)
                    break
                seen.append(f"wedge {i}: {cond} -> {mv} ({len(dests)} destinations)")
            else:
                return (f"Table 4.2 ({ph}): r{j} moved, but not towards a destination of the "
                        f"movement of its row ({'; '.join(seen)})")
        now = p4(sb) if ph == "P4" else p5(sb)
        label = ph if now else "¬" + ph
        for cond in conds:
            if label not in TABLE_4_2[(ph, cond)][1]:
                return f"Table 4.2: {ph} ({cond}) -> {label} not allowed"
        return True

    def cycles(mm: Any) -> bool:
        return getattr(mm.system, "scheduler", None) in ("fsync", "ssync")

    return [Property.transition(T42_PROPERTY, test, "def-4.4.2.1-phases", applies=cycles)]


def _key(x: Any) -> Any:
    from ..numbers.order import ExactKey

    return ExactKey(x)


def _test_frames() -> list:
    """Frames checked against the identity at every reachable state: a Pythagorean rotation
    composed with a reflection and scale 7/3, and a pure rotation with scale 1/5."""
    from ..engine.frames import Frame

    co, si = Q(3, 5), Q(4, 5)
    return [Frame(Q(7, 3), (-co, -si, -si, co)), Frame(Q(1, 5), (Q(5, 13), Q(-12, 13),
                                                                Q(12, 13), Q(5, 13)))]


def _raw_destinations(system: Any, s: Any, i: int, fr: Any) -> tuple | None:
    """Robot ``i``'s destinations in global coordinates for ``fr``, as the engine computes them
    (:meth:`kverify.engine.semantics.System.plan`) but not compacted (these points are only
    compared, exactly, never stored in a state); None when the algorithm returns no Plan."""
    from ..algorithms.base import Plan

    p = system.algorithm(system.snapshot(s, i, fr))
    if not isinstance(p, Plan):
        return None
    me = s.robots[i].pos
    return tuple(fr.to_global(me, c.dest) for c in p.choices)


def equivariance_property(compact: bool = False) -> Property:
    """``plans are frame-invariant``: at every reachable state, every robot's destinations (in
    global coordinates) are the same in the identity frame and in each of :func:`_test_frames`
    (the robots are completely disoriented: Section 4.2). Points are compared exactly; the
    other frames' destinations are not compacted (``compact=True``: through the engine's
    ``plan``, the old path; the same results)."""
    frames = _test_frames()
    seen: dict = {}   # (positions, lights, robot) -> verdict: a robot's plans depend on no more

    def test(m: Any, s: Any) -> Any:
        if len(set(m.positions(s))) < len(s.robots):
            return True
        pos, lights = m.positions(s), tuple(r.light for r in s.robots)
        for i in range(len(s.robots)):
            if s.robots[i].phase != "idle":
                continue
            key = (pos, lights, i)
            hit = seen.get(key)
            if hit is None:
                if len(seen) > 200_000:
                    seen.clear()
                hit = seen[key] = _one(m, s, i)
            if hit is not True:
                return hit
        return True

    def _one(m: Any, s: Any, i: int) -> Any:
        from ..engine.frames import IDENTITY

        _, ref = m.system.plan(s, i, IDENTITY)
        for fr in frames:
            got = m.system.plan(s, i, fr)[1] if compact else \
                _raw_destinations(m.system, s, i, fr)
            if got is None:
                return f"r{i}: the algorithm returned no Plan in frame {fr.to_dict()}"
            if set(got) != set(ref):
                return (f"r{i}: the plan depends on the local frame ({fr.to_dict()}): "
                        f"{len(got)} vs {len(ref)} destinations")
        return True

    return Property.always("plans are frame-invariant (rotation, reflection, scale)", test,
                           "thm-4.5.4")


class NoAxisRobotSystem(RobotSystem):
    """:class:`RobotSystem` with the Chapter 4 goal (``rho_1/3``) and properties.

    ``frames='identity'`` (default): every Look uses the identity frame and the property
    :func:`equivariance_property` checks at every reachable state that other frames
    (rotation, reflection, scale) give the same global plan, so the identity frame loses no
    behaviour of the adversary; ``frames='family'`` branches over the engine's eight frames.
    """

    def __init__(self, system: Any, config: Configuration, readings: Readings,
                 liveness: bool = True, frames: str = "identity",
                 fast: bool = True, shadows: tuple[tuple[str, ...], ...] = ()) -> None:
        super().__init__(system, config, "no-axis", frames=frames, liveness=liveness,
                         progress_measure=False)
        self.readings = readings
        # the generic "solvability preserved" property (robots.py) skips the automorphism
        # group of R u F where not_unsolvable_431 proves the verdict is not unsolvable;
        # and the frame-invariance property does not compact the other frames' destinations;
        # fast=False is the old path (the same results, tests/test_check_no_axis.py)
        self.fast = fast
        self.solvability_prefilter = not_unsolvable_431 if fast else None
        self.is_final_positions = _final_test(config)
        self._scene_cache: dict = {}
        self.shadows = shadows

    def properties(self) -> list[Property]:
        base = robot_properties(self) + no_axis_properties(self)   # resets mtl_judged
        extra = [p for v in self.shadows
                 for p in progress_properties(self, Readings.parse(v), shadow_suffix(v))]
        return base + extra + [
            equivariance_property(compact=not self.fast)]


CHECKER_READINGS = ("no-axis.g-miss", "no-axis.N1-count")
"""The readings only the checker's MovetoLine measures read (never AlgorithmNoAxis): runs that
differ only in them explore the same graph."""


def shadow_suffix(variant: tuple[str, ...]) -> str:
    """The suffix of the MovetoLine measures evaluated under the checker-only readings
    ``variant`` on a run of other readings (:class:`NoAxisRobotSystem` ``shadows``): e.g.
    ``" [no-axis.g-miss=not-judged]"``."""
    return " [" + ",".join(variant) + "]"


def theorem_431_axis(config: Configuration) -> Isometry | None:
    """The reflection in the line ``L`` of the Theorem 4.3.1 witness (None: no witness)."""
    from ..models.no_axis import crit_4_3_1, no_axis_facts

    hit = crit_4_3_1(no_axis_facts(config))
    if hit is None:
        return None
    p = [parse_number(x) for x in hit["L"]["point"]]
    d = [parse_number(x) for x in hit["L"]["direction"]]
    return reflection(Point(p[0], p[1]), Point(d[0], d[1]))


def _mirror_class():
    from .mirror import MirrorAdversary

    class NoAxisMirror(MirrorAdversary):
        """The mirror-symmetric adversary of Theorem 4.3.1 with the Chapter 4 goal."""

        def __init__(self, system: Any, config: Configuration, sigma: Isometry) -> None:
            from ..engine.frames import IDENTITY

            super().__init__(system, config, "no-axis", sigma=sigma)
            self.is_final_positions = _final_test(config)
            self.frames = [IDENTITY]  # the plans are frame-invariant (equivariance_property)

    return NoAxisMirror


def mirror_class() -> type:
    """The mirror-symmetric adversary of Theorem 4.3.1 with the Chapter 4 goal (the class
    :func:`check_no_axis` explores with ``symmetric_adversary=True``)."""
    return _mirror_class()


def check_no_axis(config: Configuration, scheduler: str = "async", *,
                  readings: Readings | None = None, delta: mpq | None = None,
                  depth: int | None = None, max_states: int | None = None,
                  timeout: float | None = None, symmetry: bool = True,
                  symmetric_adversary: bool = False, liveness: bool = True,
                  frames: str = "identity", fast: bool = True,
                  progress: Any = None, shadows: tuple[tuple[str, ...], ...] = ()) -> Any:
    """Check AlgorithmNoAxis on one instance (one exploration, symmetry-reduced by default).

    Returns the :class:`~kverify.check.explore.CheckResult` with ``instance`` and ``seconds``
    attributes added. ``outcome.name`` is ``verified`` (every property decided on the whole
    reachable graph), ``counterexample`` or ``incomplete`` (a budget ran out).
    ``fast=False`` is the old path: the full verdict of Theorem 4.3.1 at every state
    (:func:`not_unsolvable_431` only skips states it proves solvable) and compacted
    destinations in the frame-invariance property (the same results). ``progress``: called
    with the search's counters every 100 new states (``Options.progress``). ``shadows``:
    tuples of checker-only readings (:data:`CHECKER_READINGS`) under which the MovetoLine
    measures are also evaluated on the same graph, as properties named with
    :func:`shadow_suffix` (the algorithm does not read them, so the graph is the same).
    """
    from .decide import build_system

    rd = readings if readings is not None else Readings()
    sched = "ssync" if symmetric_adversary else scheduler
    system = build_system(config, "no-axis", sched, model="no-axis",
                          delta=delta if delta is not None else Q(1, 10), readings=rd)
    t0 = time.monotonic()
    if symmetric_adversary:
        sigma = theorem_431_axis(config)
        if sigma is None:
            raise ValueError("no line L of Theorem 4.3.1 for this configuration")
        model: Any = _mirror_class()(system, config, sigma)
    else:
        model = NoAxisRobotSystem(system, config, rd, liveness=liveness, frames=frames,
                                  fast=fast, shadows=shadows)
    opts = Options(symmetry=symmetry, max_depth=depth, max_states=max_states, timeout=timeout,
                   stop_on_first=False, progress=progress, progress_every=100)
    res = check(model, opts)
    res.seconds = time.monotonic() - t0
    instance = {"name": config.name, "n": config.n, "m": config.m, "k": config.k,
                "algorithm": "no-axis", "scheduler": sched, "readings": rd.to_dict(),
                "adversary": "mirror-symmetric (Theorem 4.3.1)" if symmetric_adversary
                else "all", "delta": to_str(system.delta)}
    res.instance = instance  # type: ignore[attr-defined]
    res.model = model  # type: ignore[attr-defined]  # for write_counterexample
    return res
