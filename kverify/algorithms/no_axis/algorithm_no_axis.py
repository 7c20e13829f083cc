"""AlgorithmNoAxis (Section 4.4.3, Algorithm 4.1, seed lines ~1560-1640): phases P6-P11, the
actions A1 (AlgorithmOneAxis in a global or wedge-local frame), A2 (SymmetryBreaking), A3
(MovetoLine), Definitions 4.4.14/4.4.15 and Table 4.3.

* :func:`p6` .. :func:`p11` -- Section 4.4.3.1 (P6-P9 seed lines ~1588-1592, P10-P11 ~1625).
* :func:`phase` -- the row of Table 4.3 a configuration is in; :data:`TABLE_4_3`;
  :func:`table_4_3_allows`.
* :func:`wedge_progress_key` -- Definition 4.4.15; :func:`movetoline_progress_key` --
  Definition 4.4.14.
* :func:`algorithm_no_axis` -- Algorithm 4.1 for one snapshot; :func:`build` for the registry.

A1 (``docs/interpretations.md``, "4.4.3 A1 in a wedge"): Chapter 3's AlgorithmOneAxis on the
sub-configuration the line of Algorithm 4.1 names, in the frame whose ``+y`` is the agreed
direction (the global y-axis of Section 4.2.4 for P6, the wedge bisector away from ``F_c``
otherwise) and whose y-axis passes through ``F_c`` (reading ``no-axis.A1-axis``); the radius
is ``rho_1/3`` of the whole ``F``. Chapter 3's reflection freedom (the x-direction) is what
the robots' missing chirality leaves; Chapter 3 handles it.

Examples
--------
>>> from kverify.geometry import pt, ORIGIN
>>> from kverify.algorithms.base import Snapshot
>>> s = Snapshot(robots=(ORIGIN, pt(5, 1)), me=0, fixed=(pt(2, 0), pt(-2, 0)), k=1,
...              agreement="no-axis")
>>> algorithm_no_axis(s).reason.split(';')[0]
'Algorithm 4.1 line 28 (P11): A1 in W_i'
"""

from __future__ import annotations

from typing import Any, Callable, Sequence

from ...geometry import cross, dot, line_intersection, norm2
from ...numbers import sign
from ...numbers.order import ExactKey
from ...readings import Reading, Readings, register
from ...symmetry.notions import Wedge, global_y_axis
from ...symmetry.views import view
from ..base import Plan, Snapshot
from ...models.goal import is_final
from ..algorithm_one_axis import (agreement_one_axis, candidate_r_selection, more_progress,
                                  target_fp_selection)
from .common import Scene, run_a1, scene_of, sub_view
from .move_to_line import (area_members, candidates, destination_lines, fixed_in_w2, foot,
                           in_v, in_w2, move_to_line, p4, p5, surplus_robots, surplus_w1,
                           surplus_w2, v_members, w1, w2)
from .symmetry_breaking import p1, p2, p3, sb_phase, symmetry_breaking

__all__ = ["p6", "p7", "p8", "p9", "p10", "p11", "phase", "TABLE_4_3", "table_4_3_allows",
           "wedge_progress_key", "movetoline_progress_key", "algorithm_no_axis", "build",
           "centre_fixed", "G_KEY", "progress_g", "boundary_fixed", "p10_wedges",
           "A1_MEMBERS", "a1_robots"]

G_KEY = register(Reading(
    "no-axis.g-key", "4.4.3",
    "\"W_i is said to have more progress than W_j during MovetoLine, if V_i(t) is "
    "lexicographically smaller than V_j(t)\" (Definition 4.4.14, line 1508), V = (N_1, g_i), "
    "g_i(t) = d(r_i(t), p_1(t)) with p_1(t) 'the point at which Ray(r_i(t), q_i(t)) intersects "
    "L' (line 1462): undefined when the ray misses the half-line L",
    values=("line", "distance-to-x"), default="line",
    meaning={"line": "kverify's first implementation: p_1 is where the line through r_i and "
                     "q_i meets the line of L (a point behind F_c or behind r_i when the ray "
                     "misses L); d(r_i, x) when they are parallel",
             "distance-to-x": "p_1 = Ray(r_i, q_i) ∩ L where it exists, else g_i = d(r_i, x), "
                              "x the point of L nearest to r_i (as no-axis.g-miss="
                              "distance-to-x reads Lemma 4.4.11)"},
    scope=("no-axis",)))
"""Reading of ``g_i`` in the P5 progress key of Definition 4.4.14 where ``p_1`` does not exist
(docs/interpretations.md, "4.4.3 Definition 4.4.14: g_i where the ray misses L")."""


A1_MEMBERS = register(Reading(
    "no-axis.A1-members", "4.4.3",
    "\"Execute A_1 in the configuration consisting of fixed points and robots in V_i u T_i\" "
    "(Algorithm 4.1 line 12, seed line 1543; line 28 alike for W_i of W_2): which robots the "
    "configuration handed to AlgorithmOneAxis consists of. 'robots in V_i u T_i' may be the "
    "robots whose position lies in V_i u T_i, or the robots that belong to its fixed points: "
    "Chapter 3's notions (saturated, unsaturated, the candidate) are counts of robots on the "
    "circles C(f, rho) of the configuration's fixed points, and a robot that m_4 (i) (line "
    "1423) stopped on the circle of the fixed point on T_{i+1} lies on that circle but still "
    "inside V_i",
    values=("position", "circle"), default="position",
    meaning={"position": "the robots whose position lies in the wedge (V_i u T_i; the closed "
                         "W_i): kverify's first reading",
             "circle": "a robot on the circle C(f, rho) of a fixed point f of the "
                       "sub-configuration belongs to it wherever it lies, a robot on the circle "
                       "of another wedge's fixed point does not, and a robot on no circle (or "
                       "on the circle of a fixed point at F_c) belongs to the wedge it lies in; "
                       "the wedge with the most robots (lines 11 and 27) is counted so too"},
    scope=("no-axis",)))
"""Reading of the robots of A1's wedge sub-configuration (Algorithm 4.1 lines 12 and 28;
docs/interpretations.md, "4.4.3 A1 in a wedge: which robots (no-axis.A1-members)")."""


def a1_robots(sc: Scene, fixed_idx: Sequence[int], robot_idx: Sequence[int],
              wedge_fixed: Sequence[int]) -> list[int]:
    """The robots of A1's sub-configuration of a wedge whose fixed points are ``fixed_idx`` and
    whose robots by position are ``robot_idx``, under ``no-axis.A1-members``
    (:data:`A1_MEMBERS`); ``wedge_fixed`` are the fixed points of every wedge (a robot on the
    circle of a fixed point of none of them, i.e. at ``F_c``, goes by its position)."""
    if sc.readings.get(A1_MEMBERS.name) != "circle":
        return list(robot_idx)
    own, every, pos = set(fixed_idx), set(wedge_fixed), set(robot_idx)
    out = []
    for r, p in enumerate(sc.c.robots):
        on = set(sc.on_circle_of(p)) & every
        if (own & on) if on else r in pos:
            out.append(r)
    return out


def centre_fixed(sc: Scene) -> list[int]:
    """Fixed points lying on ``F_c``."""
    return [j for j, f in enumerate(sc.c.fixed) if sign(norm2(f - sc.fc)) == 0]


def p6(sc: Scene) -> bool:
    """P6: the robots have a y-axis agreement (FASYM u FREFL with the axis of Section 4.2.4)."""
    return sc.cls in ("FASYM", "FREFL") and global_y_axis(sc.c) is not None


def p7(sc: Scene) -> bool:
    """P7: FCHIR and a fixed point on ``F_c`` is unsaturated."""
    return sc.cls == "FCHIR" and any(j in sc.unsaturated() for j in centre_fixed(sc))


def _v_fixed(sc: Scene, w: Wedge) -> list[int]:
    return v_members(sc, w)[0]


def p8(sc: Scene) -> bool:
    """P8: FCHIR and some ``V_i`` of ``W1`` contains an unsaturated fixed point."""
    uns = set(sc.unsaturated())
    return sc.cls == "FCHIR" and any(j in uns for w in w1(sc) for j in _v_fixed(sc, w))


def p9(sc: Scene) -> bool:
    """P9: FMULT and a fixed point on ``F_c`` is unsaturated."""
    return sc.cls == "FMULT" and any(j in sc.unsaturated() for j in centre_fixed(sc))


def boundary_fixed(sc: Scene, w: Wedge) -> list[int]:
    """Fixed points on the boundaries ``B_{i-1} u B_i`` of a wedge of ``W2`` (``F_c``
    excluded): the fixed points of P10 and of its A1 (Algorithm 4.1 line 25)."""
    out = []
    for j, f in enumerate(sc.c.fixed):
        v = f - sc.fc
        if sign(norm2(v)) != 0 and any(sign(cross(b, v)) == 0 and sign(dot(b, v)) > 0
                                       for b in (w.start, w.end)):
            out.append(j)
    return out


def p10_wedges(sc: Scene) -> list[int]:
    """Indices of the wedges of ``W2`` that make P10 hold: no unsaturated fixed point inside,
    an unsaturated one on ``B_{i-1} u B_i``."""
    ws, uns = w2(sc), set(sc.unsaturated())
    return [i for i, w in enumerate(ws) if not any(j in uns for j in fixed_in_w2(sc, w))
            and any(j in uns for j in boundary_fixed(sc, w))]


def p10(sc: Scene) -> bool:
    """P10: FMULT and a wedge of ``W2`` without unsaturated fixed points has an unsaturated
    fixed point on its boundary ``B_{i-1} u B_i``."""
    return sc.cls == "FMULT" and bool(p10_wedges(sc))


def _p11_wedges(sc: Scene) -> list[int]:
    ws, uns = w2(sc), set(sc.unsaturated())
    return [i for i, w in enumerate(ws) if any(j in uns for j in fixed_in_w2(sc, w))]


def p11(sc: Scene) -> bool:
    """P11: FMULT and some wedge of ``W2`` contains an unsaturated fixed point."""
    return sc.cls == "FMULT" and bool(_p11_wedges(sc))


def phase(sc: Scene) -> str:
    """The row of Table 4.3 (short labels): ``P6``; FCHIR ``P7``, ``P4`` (``¬P7∧P4``), ``P8``;
    FMULT ``A2`` (``P1∨P2∨P3``), ``P9``, ``P5``, ``P10``, ``P11``; ``final`` for a final
    configuration (Section 4.2.5) and ``none`` when no phase of Algorithm 4.1 holds."""
    if is_final(sc.c.fixed, sc.c.robots, sc.c.k, sc.rho):
        return "final"
    if sc.cls in ("FASYM", "FREFL"):
        return "P6" if p6(sc) else "none"
    if sc.cls == "FCHIR":
        for name, test in (("P7", p7), ("P4", p4), ("P8", p8)):
            if test(sc):
                return name
        return "none"
    if p1(sc) or p2(sc) or p3(sc):
        return "A2"
    for name, test in (("P9", p9), ("P5", p5), ("P10", p10), ("P11", p11)):
        if test(sc):
            return name
    return "none"


TABLE_4_3 = {
    "A2": ("A2:P3", "P9", "P5", "P10", "P11", "none"),
    "P9": ("P9", "P5", "P10", "P11", "none"),
    "P5": ("P5", "P10", "P11"),
    "P10": ("P10", "P11", "P5"),
    "P11": ("P11", "none", "P10", "P5"),
    "P7": ("P7", "P4", "P8", "none"),
    "P4": ("P4", "P8", "none"),
    "P8": ("P8", "none", "P4"),
    "P6": ("P6",),
}
"""Table 4.3 (seed line ~1650), literally: row -> phases after the movements. ``none`` stands
for the negation of every phase of the row's class (``¬(P1∨P2∨P3)∧¬P9∧¬P5∧¬P10∧¬P11``,
``¬P7∧¬P4∧¬P8``). The A2 row allows only ``¬(P1∨P2)∧P3`` (``A2:P3``) among the A2 phases;
Table 4.1 also allows ``P1 -> P1`` and ``¬P1∧P2 -> ¬P1∧P2`` (checked separately)."""


def table_4_3_allows(before: Scene, after: Scene) -> bool | str:
    """True when the step ``before -> after`` stays inside Table 4.3 (a final configuration
    is always allowed), else the reason."""
    a = before.cached("phase", lambda: phase(before))
    b = after.cached("phase", lambda: phase(after))
    if b == "final" or a in ("final", "none"):
        return True
    allowed = TABLE_4_3[a]
    lab = b
    if b == "A2":
        sp = after.cached("sb-phase", lambda: sb_phase(after))
        lab = "A2:P3" if sp == "¬P1∧¬P2∧P3" else "A2"
    if lab in allowed:
        return True
    return f"Table 4.3: {a} -> {lab if lab != 'A2' else 'A2:' + sb_phase(after)} not allowed"


def _own_wedges(sc: Scene, ws: Sequence[Wedge], member: Callable) -> list[Wedge]:
    me = sc.c.robots[sc.me]
    return [w for w in ws if member(w, me)]


def _union(plans: list[Plan], why: str) -> Plan:
    moves = [c for p in plans for c in p.choices if not c.is_stay()]
    if not moves:
        return plans[0] if plans else Plan.stay(why)
    return Plan(tuple(moves), why)


def _centre_a1(sc: Scene, ws: Sequence[Wedge], member: Callable, line: str) -> Plan:
    why = f"Algorithm 4.1 line {line}: A1 in R(t) u {{f}}"
    if sc.readings.get("no-axis.P7-frame") == "stay":
        return Plan.stay(why + ": undefined frame (reading no-axis.P7-frame=stay)")
    f = [j for j in centre_fixed(sc) if j in sc.unsaturated()][:1]
    plans = [run_a1(sc, f, range(sc.c.n), w.y_axis, why + " (my wedge's y-axis)")
             for w in _own_wedges(sc, ws, member)]
    return _union(plans, why)


def _min_view_key(sc: Scene, robots: Sequence[int]):
    vs = [view(sc.c, i) for i in robots if sign(norm2(sc.c.robots[i] - sc.fc)) != 0]
    return min(vs) if vs else ()


def wedge_progress_key(sc: Scene, fixed_idx: Sequence[int], robot_idx: Sequence[int],
                       w: Wedge) -> tuple:
    """Definition 4.4.15: a key, smaller = more progress: ``(V(f), D_f, d(f, candidate)^2)`` of
    the wedge's target fixed point (TargetFPSelection of Chapter 3 in the wedge frame). With two
    targets (one per half-plane of the wedge bisector) the one of the half-plane with more
    progress by Definition 3.4.1 (:func:`more_progress`); with the same progress the text's
    "arbitrarily", read as the smaller key (docs/interpretations.md, "4.4.3 Definition 4.4.15").
    AgreementOneAxis gives two targets in its case 2(d)(ii) (k even or no fixed point on the
    y-axis: P10's boundary fixed points never are) whatever Definition 3.4.1 says, so the
    half-plane's progress must be asked."""
    v, fmap, rmap = sub_view(sc, fixed_idx, robot_idx, w.y_axis)
    if v is None:
        return ((), 0, 0)
    ag = agreement_one_axis(v)
    targets = target_fp_selection(v, ag)
    if len(targets) == 2:
        h = more_progress(v)
        if h != 0:
            targets = [t for t in targets if v.half(v.F[t]) == h] or targets
    keys = []
    for t in targets:
        j = fmap[t]
        pool = list(range(len(v.R)))
        if not ag.xdir:
            h = v.half(v.F[t])
            pool = [i for i in pool if h == 0 or v.half(v.R[i]) == h]
        cand = candidate_r_selection(v, t, pool, ag.xdir)
        d = norm2(sc.c.robots[rmap[cand[0]]] - sc.c.fixed[j]) if cand else None
        fv = view(sc.c, sc.c.n + j) if sign(norm2(sc.c.fixed[j] - sc.fc)) != 0 else ()
        keys.append((fv, v.status[t].deficit, _K(d)))
    return min(keys) if keys else ((), 0, _K(None))


class _K:
    """Exact order wrapper for a distance (None sorts last)."""

    def __init__(self, x):
        self.x = x

    def _c(self, o) -> int:
        if self.x is None or o.x is None:
            return (self.x is None) - (o.x is None)
        return sign(self.x - o.x)

    def __lt__(self, o):
        return self._c(o) < 0

    def __eq__(self, o):
        return isinstance(o, _K) and self._c(o) == 0

    def __le__(self, o):
        return self._c(o) <= 0

    def __gt__(self, o):
        return self._c(o) > 0

    def __ge__(self, o):
        return self._c(o) >= 0

    __hash__ = None  # type: ignore[assignment]


def movetoline_progress_key(sc: Scene, ws: Sequence[Wedge], i: int) -> tuple:
    """Definition 4.4.14: ``V_i = (N_1, g_i)``, smaller = more progress. ``N_1``: surplus robots
    of ``Area(W_i)``; ``g_i``: for the candidate closest to its destination line (ties: the
    minimum view), the distance from it to where the ray to its destination meets the line."""
    pool = surplus_robots(sc, area_members(sc, ws, i)[1], area_members(sc, ws, i)[0])
    best = None
    for d in destination_lines(sc, ws, i, False):
        for c in candidates(sc, pool, d):
            r = sc.c.robots[c]
            plan = move_to_line(Scene(sc.c, c, sc.readings), ws, i, False)
            gs = [progress_g(sc, r, ch.dest, d) for ch in plan.choices if not ch.is_stay()]
            g = min(gs, key=ExactKey) if gs else norm2(
                foot(sc, r, d) - r)
            key = (_K(norm2(foot(sc, r, d) - r)), view(sc.c, c) if sign(norm2(r - sc.fc)) else (),
                   _K(g))
            if best is None or key < best:
                best = key
    return (len(pool), best[2] if best else _K(None))


def progress_g(sc: Scene, r: Any, move: Any, d: Any) -> Any:
    """``g_i^2`` of Definition 4.4.14 for a candidate at ``r`` moving by ``move`` towards the
    destination half-line ``F_c + s d`` (``s >= 0``), under ``no-axis.g-key``
    (:data:`G_KEY`)."""
    if sc.readings.get(G_KEY.name) == "distance-to-x":
        den = cross(move, d)
        if sign(den) != 0:
            t = cross(sc.fc - r, d) / den              # r + t move on the line of L
            u = cross(sc.fc - r, move) / den           # F_c + u d
            if sign(t) >= 0 and sign(u) >= 0:
                return norm2(move * t)
        return norm2(foot(sc, r, d) - r)
    q = line_intersection(r, move, sc.fc, d)
    return norm2(q - r) if q is not None else norm2(foot(sc, r, d) - r)


def _select(cands: list[int], keys: list[Callable[[int], Any]]) -> list[int]:
    for key in keys:
        if len(cands) <= 1:
            break
        ks = {i: key(i) for i in cands}
        lo = min(cands, key=lambda i: ks[i])
        cands = [i for i in cands if ks[i] == ks[lo]]
    return cands


def _chir(sc: Scene) -> Plan:
    ws = w1(sc)
    if p7(sc):
        return _centre_a1(sc, ws, in_v, "6")
    if p4(sc):
        plans = [move_to_line(sc, ws, i, True) for i, w in enumerate(ws) if surplus_w1(sc, w)]
        return _union(plans, "Algorithm 4.1 line 9 (¬P7∧P4): A3 in V_i u T_i")
    if p8(sc):
        uns = set(sc.unsaturated())
        every = [j for w in ws for j in _v_fixed(sc, w)]

        def members(i: int) -> tuple[list[int], list[int]]:
            fx, rb = v_members(sc, ws[i])
            return fx, a1_robots(sc, fx, rb, every)

        cand = [i for i, w in enumerate(ws) if any(j in uns for j in _v_fixed(sc, w))]
        cand = _select(cand, [lambda i: -len(members(i)[1])])
        why = "Algorithm 4.1 line 12 (¬P7∧¬P4∧P8): A1 in V_i u T_i"
        plans = [run_a1(sc, *members(i), ws[i].y_axis, why) for i in cand]
        return _union(plans, why)
    return Plan.stay("Algorithm 4.1: FCHIR, no phase P4, P7, P8 holds (not final): stay")


def _w2_members(sc: Scene, ws: Sequence[Wedge], i: int) -> tuple[list[int], list[int]]:
    fx = fixed_in_w2(sc, ws[i])
    rb = [r for r, p in enumerate(sc.c.robots) if in_w2(ws[i], p)]
    if sc.readings.get(A1_MEMBERS.name) != "circle":
        return fx, rb
    return fx, a1_robots(sc, fx, rb, [j for w in ws for j in fixed_in_w2(sc, w)])


def _mult(sc: Scene) -> Plan:
    if p1(sc) or p2(sc) or p3(sc):
        plan = symmetry_breaking(sc)
        return Plan(plan.choices, "Algorithm 4.1 line 16 (P1∨P2∨P3): A2; " + plan.reason)
    ws = w2(sc)
    if p9(sc):
        return _centre_a1(sc, ws, in_w2, "19")
    if p5(sc):
        cand = [i for i in range(len(ws)) if surplus_w2(sc, ws, i)]
        cand = _select(cand, [lambda i: movetoline_progress_key(sc, ws, i),
                              lambda i: _min_view_key(sc, area_members(sc, ws, i)[1])])
        plans = [move_to_line(sc, ws, i, False) for i in cand]
        return _union(plans, "Algorithm 4.1 line 22 (P5): A3 in Area(W_i)")
    if p10(sc):
        cand = p10_wedges(sc)
        cand = _select(cand, [
            lambda i: wedge_progress_key(sc, boundary_fixed(sc, ws[i]), range(sc.c.n), ws[i]),
            lambda i: _min_view_key(sc, [r for r, p in enumerate(sc.c.robots)
                                         if in_w2(ws[i], p)])])
        why = "Algorithm 4.1 line 25 (P10): A1 in R(t) and the fixed points of B_{i-1} u B_i"
        plans = [run_a1(sc, boundary_fixed(sc, ws[i]), range(sc.c.n), ws[i].y_axis, why)
                 for i in cand]
        return _union(plans, why)
    if p11(sc):
        cand = _p11_wedges(sc)
        cand = _select(cand, [
            lambda i: -len(_w2_members(sc, ws, i)[1]),
            lambda i: wedge_progress_key(sc, *_w2_members(sc, ws, i), ws[i]),
            lambda i: _min_view_key(sc, _w2_members(sc, ws, i)[1])])
        why = "Algorithm 4.1 line 28 (P11): A1 in W_i"
        plans = [run_a1(sc, *_w2_members(sc, ws, i), ws[i].y_axis, why) for i in cand]
        return _union(plans, why)
    return Plan.stay("Algorithm 4.1: FMULT, no phase of lines 15-28 holds (not final): stay")


def algorithm_no_axis(s: Snapshot, readings: Readings | None = None) -> Plan:
    """Algorithm 4.1 (AlgorithmNoAxis) for one snapshot: stay when final (Section 4.2.5)."""
    sc = scene_of(s, readings if readings is not None else Readings())
    if isinstance(sc, str):
        return Plan.stay(sc)
    if is_final(sc.c.fixed, sc.c.robots, sc.c.k, sc.rho):
        return Plan.stay("final configuration (Section 4.2.5): stay")
    if sc.cls in ("FASYM", "FREFL"):
        y = global_y_axis(sc.c)
        if y is None:
            return Plan.stay("Algorithm 4.1 line 1: no y-axis agreement of Section 4.2.4 "
                             "(FREFL with every fixed point at F_c): stay")
        return run_a1(sc, range(sc.c.m), range(sc.c.n), y.direction,
                      "Algorithm 4.1 line 2 (P6): A1 in C(t)")
    if sc.cls == "FCHIR":
        return _chir(sc)
    return _mult(sc)


def build(readings: Readings) -> Callable[[Snapshot], Plan]:
    """The ``Snapshot -> Plan`` function for the chosen readings (registry build)."""
    def alg(s: Snapshot) -> Plan:
        return algorithm_no_axis(s, readings)

    alg.__name__ = "algorithm_no_axis"
    alg.readings = readings  # type: ignore[attr-defined]
    return alg

