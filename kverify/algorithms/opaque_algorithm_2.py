"""OpaqueAlgorithm2 (Algorithm 5.2, Section 5.4.2, seed lines 2126-2300): opaque, disoriented
robots with zero knowledge of the fixed points and a light (Blue at start, Red) -- model
``opaque-zero-lights``.

* :func:`p14` ... :func:`p19` -- Table 5.3 (line 2150); P1-P13 come from
  :mod:`.opaque_algorithm_1`, evaluated on the fixed points the robot sees.
* :func:`phase_1` ... :func:`phase_5`, :func:`final_2`, :func:`colour_switch_condition` --
  Section 5.4.2.2 (lines 2160-2196) and lines 7 and 11 of Algorithm 5.2.
* :func:`mm1` (script M1, hull boundary), :func:`mm2` (script M2, expand the hull),
  :func:`mm3` (script M3, onto C), :func:`mm41`, :func:`mm42`, :func:`mm43` (PHASE4),
  :func:`mm5` (PHASE5) -- Section 5.4.2.3 (lines 2198-2262); :data:`TABLE_5_4` (line 2264).
* :func:`build_opaque_2` -- Algorithm 5.2 (line 2275) including the colour switch.

The robots know k but neither n nor m (line 2107: "The robots do not have the knowledge of the
total number of fixed points or the total number of robots"), so P1 ('VR = n') and P16
('VF = m') cannot be decided from a snapshot; reading ``opaque2.counts`` says what the robot
does (docs/interpretations.md, "5.4.2 P1 and P16 without n and m"). A light of ``None`` (a
configuration file without lights) is Blue (line 2133).

Examples
--------
>>> from kverify.geometry import pt, ORIGIN
>>> from kverify.algorithms.base import Snapshot
>>> s = Snapshot(robots=(ORIGIN, pt(4, 0), pt(0, 4), pt(1, 1)), me=3, fixed=(pt(9, 9),), k=1,
...              agreement="no-axis", visibility="obstructed", lights=("Blue",) * 4)
>>> p14(s), p18(s), p19(s)
(True, True, True)
"""

from __future__ import annotations

from typing import Callable, Sequence

from ..geometry import Point, cross, dot, norm2, orient
from ..numbers import Real, sign, sqrt
from ..numbers.order import ExactKey
from ..readings import Reading, Readings, register
from .base import Choice, Plan, Snapshot
from ..models.goal import is_final
from .opaque_algorithm_1 import (O1View, few_in_transit, fill_targets, m1 as _m1_like, m3 as _m3,
                                 p1, p6, p7, p8, p9, p10, p11, p12, p13)
from .opaque_notions import (Undefined, fraction_rotate, in_int_h, in_out_h, on_hull_boundary)

__all__ = ["BLUE", "RED", "p14", "p15", "p16", "p17", "p18", "p19", "phase_1", "phase_2",
           "phase_3", "phase_4", "phase_5", "final_2", "colour_switch_condition", "mm1", "mm2",
           "mm3", "mm41", "mm42", "mm43", "mm5", "TABLE_5_4", "build_opaque_2", "READINGS_2",
           "COLOUR_CHANGES", "Z4_G", "z4_sides", "z4_g2"]

BLUE, RED = "Blue", "Red"

COUNTS = register(Reading(
    "opaque2.counts", "5.4.2",
    "P1 'VR_r(t) = n' and P16 'VF_r(t) = m' in PHASE3-FINAL (lines 2166-2196), while 'the "
    "robots do not have the knowledge of the total number of fixed points or the total number "
    "of robots' (line 2107)",
    values=("undecidable", "assume-seen"), default="undecidable",
    meaning={"undecidable": "the robot cannot decide P1 or P16: once no robot is inside the "
                            "hull and no fixed point outside it, the step is undefined (null "
                            "move, a finding)",
             "assume-seen": "the robot takes the fixed points it sees for F (m := VF_r) and "
                            "n := k m; P16 then always holds for it"},
    scope=("opaque-2",)))

M2_DEGENERATE = register(Reading(
    "opaque2.m2-degenerate", "5.4.2.3",
    "script M2: 'Assume that r_1, r_2 and r_3 are the vertices of H(t) such that the sides "
    "r_1 r_2 and r_2 r_3 are adjacent' (line 2205), when H(t) has only two vertices (n = 2, "
    "or every robot on one line)",
    values=("limit", "undefined"), default="limit",
    meaning={"limit": "r_1 = r_3: both sides are the one segment, the angle is 0 and the "
                      "bisector of its vertically opposite angle points straight away from the "
                      "other end; the end robot moves out along the line (the robots stay "
                      "collinear, so PHASE2 never ends: the graph is infinite)",
             "undefined": "the text needs three vertices: the step is undefined (null move, a "
                          "finding)"},
    scope=("opaque-2", "thm-5.4.2", "lem-5.4.7", "thm-5.4.16")))

Z4_G = register(Reading(
    "opaque2.z4-g", "5.4.3",
    "Lemma 5.4.7's Z_4(t) = (N_5(t), g(t)): 'let g(t) = d(r_i(t), p(t))' (the definition, "
    "line 2335) against 'g(t) = d(f_j, p(t)) > ... > d(f_j, p(t')) = g(t')' (the proof, "
    "line 2344), p(t) the foot of f_j on the side r_j(t) r_i(t)",
    values=("definition", "proof"), default="definition",
    meaning={"definition": "g is the distance of the mover r_i to the foot p of f_j on the "
                           "line of its side r_i r_j (line 2335)",
             "proof": "g is the distance of f_j to that foot, i.e. to the line of the side "
                      "r_i r_j (line 2344)"},
    scope=("lem-5.4.7",)))
"""Lemma 5.4.7's second component (docs/interpretations.md, 5.4.3 "Z_4's second component").
Read by the measure property of :mod:`kverify.check.opaque_properties`, not by the algorithm."""

READINGS_2 = ("opaque2.counts", "opaque2.m2-degenerate", "opaque.angle-fraction", "opaque.omega-p", "opaque.omega-end",
              "opaque.whole-config", "opaque.transit", "opaque.transit-radius",
              "opaque.fill-master", "opaque.m21-mover", "opaque.m3-c2")

COLOUR_CHANGES = {(BLUE, RED)}
"""The only colour change Algorithm 5.2 makes (lines 7-14): Blue to Red, never back."""


def _light(c: str | None) -> str:
    return BLUE if c is None else c


def _lights(s: Snapshot) -> tuple[str, ...]:
    return tuple(_light(c) for c in (s.lights or (None,) * len(s.robots)))


def p14(s: Snapshot) -> bool:
    """P14: every robot (seen) is Blue."""
    return all(c == BLUE for c in _lights(s))


def p15(s: Snapshot) -> bool:
    """P15: every robot (seen) is Red."""
    return all(c == RED for c in _lights(s))


def p18(s: Snapshot) -> bool:
    """P18: some robot (seen) lies in IntH(t), the hull of the robots seen (Definition 5.2.1)."""
    return any(not on_hull_boundary(s.robots, i) for i in range(len(s.robots)))


def p19(s: Snapshot) -> bool:
    """P19: some fixed point (seen) lies in OutH(t)."""
    return any(in_out_h(s.robots, f) for f in s.fixed)


def _view(s: Snapshot, readings: Readings) -> O1View:
    if not s.fixed:
        raise Undefined("no fixed point is visible: F_c, xi and rho are undefined")
    return O1View.of(s, readings)


def p16(s: Snapshot, readings: Readings) -> bool:
    """P16 'for all r, VF_r(t) = m' (reading ``opaque2.counts``)."""
    if readings.get("opaque2.counts") == "undecidable":
        raise Undefined("P16: VF_r(t) = m needs m, which the robots do not know (line 2107)")
    return True


def p17(s: Snapshot, readings: Readings) -> bool:
    """P17 'every robot identifies C': every robot sees every fixed point (P16) and every robot
    (P1) -- the text gives no other test."""
    return p16(s, readings) and p1(_view(s, readings))


def _p1(s: Snapshot, readings: Readings) -> bool:
    if readings.get("opaque2.counts") == "undecidable":
        raise Undefined("P1: VR_r(t) = n needs n, which the robots do not know (line 2107)")
    return p1(_view(s, readings))


def phase_1(s: Snapshot, readings: Readings) -> bool:
    """PHASE1: P14 and P18 (line 2160)."""
    return p14(s) and p18(s)


def phase_2(s: Snapshot, readings: Readings) -> bool:
    """PHASE2: P14 and notP18 and P19 (line 2162)."""
    return p14(s) and not p18(s) and p19(s)


def phase_3(s: Snapshot, readings: Readings) -> bool:
    """PHASE3: P14, notP18, notP19, P1, P16, notP7, notP9 (line 2164)."""
    if not (p14(s) and not p18(s) and not p19(s)):
        return False
    v = _view(s, readings)
    return _p1(s, readings) and p16(s, readings) and not p7(v) and not p9(v)


def colour_switch_condition(s: Snapshot, readings: Readings) -> bool:
    """Algorithm 5.2 lines 7 and 11: (P14 or (notP15 and notP14)) and P1 and P16 and notP6 and
    (...) and P8 and P9 -- then a Blue robot turns Red."""
    if p15(s):
        return False
    v = _view(s, readings)
    return (_p1(s, readings) and p16(s, readings) and not p6(v) and few_in_transit(v) and p8(v)
            and p9(v))


def _b(v: O1View) -> bool:
    return p10(v) or p11(v) or p12(v) or p13(v)


def phase_4(s: Snapshot, readings: Readings) -> bool:
    """PHASE4 (line 2168): P15 with notP6, A, P9, P8 -- or notP7, B, notP9, P8 (whatever P1,
    P16: the last three clauses cover every combination)."""
    if not p15(s):
        return False
    v = _view(s, readings)
    first = _p1(s, readings) and p16(s, readings) and not p6(v) and few_in_transit(v) and p9(v) and p8(v)
    rest = not p7(v) and _b(v) and not p9(v) and p8(v)
    return first or rest


def phase_5(s: Snapshot, readings: Readings) -> bool:
    """PHASE5 (line 2180): P15, P1, P16, P6, A, P8 (P9 or not) -- or P7, B, notP9, P8."""
    if not p15(s):
        return False
    v = _view(s, readings)
    first = _p1(s, readings) and p16(s, readings) and p6(v) and few_in_transit(v) and p8(v)
    rest = p7(v) and _b(v) and not p9(v) and p8(v)
    return first or rest


def final_2(s: Snapshot, readings: Readings) -> bool:
    """FINAL: P15 and P1 and P16 and notP8 (line 2194)."""
    if not p15(s):
        return False
    v = _view(s, readings)
    return _p1(s, readings) and p16(s, readings) and not p8(v)


# -- movements ------------------------------------------------------------------------------
def _hull_sides(R: Sequence[Point]) -> list[tuple[Point, Point]]:
    pts = list(dict.fromkeys(R))
    sides = []
    for a in pts:
        for b in pts:
            if a == b:
                continue
            if all(orient(a, b, q) >= 0 for q in pts):
                # keep maximal sides: no robot beyond a or b on the line
                sides.append((a, b))
    out = []
    for a, b in sides:
        if any(orient(a, b, q) == 0 and (sign(dot(q - a, b - a)) < 0 or
                                         sign(dot(q - b, a - b)) < 0) for q in pts):
            continue
        out.append((a, b))
    return out


def _dist2_line(p: Point, a: Point, b: Point) -> Real:
    c = cross(b - a, p - a)
    return c * c / norm2(b - a)


def z4_sides(R: Sequence[Point], i: int, fixed: Sequence[Point]) -> list[tuple[int, Point]]:
    """Lemma 5.4.7's ``(r_j, f_j)`` for the candidate ``r_i = R[i]`` (indices into ``R``):
    the sides ``r_i r_j`` of H(R) at ``r_i`` and the fixed points ``f_j`` of OutH(R) beyond
    them that are farthest from their side's line, as script M2 chooses ``f_j`` and ``d_2``
    (line 2205: ``d_2 >= d_1``); every pair at the largest distance (ties: each). Empty when
    ``r_i`` is no vertex or no fixed point of OutH(R) lies beyond its sides.

    >>> from kverify.geometry import pt
    >>> R = (pt(0, 0), pt(4, 0), pt(2, 3))
    >>> z4_sides(R, 1, (pt(2, -5), pt(3, -1)))   # (2, -5) is farther beyond the side (0,0)-(4,0)
    [(0, Point(2, -5))]
    >>> z4_sides(R, 1, (pt(2, -5), pt(9, 9)))    # (9, 9) is farther beyond the side (4,0)-(2,3)
    [(2, Point(9, 9))]
    """
    me = R[i]
    adj = [(a, b) for a, b in _hull_sides(R) if a == me or b == me]
    if len(adj) != 2:
        return []
    out = [f for f in fixed if in_out_h(R, f)]
    best: list[tuple[int, Point]] = []
    dmax = None
    for a, b in adj:
        other = b if a == me else a
        j = next(x for x, r in enumerate(R) if r == other)
        for f in out:
            if orient(a, b, f) >= 0:
                continue
            d = _dist2_line(f, a, b)
            c = 1 if dmax is None else sign(d - dmax)
            if c > 0:
                dmax, best = d, [(j, f)]
            elif c == 0:
                best.append((j, f))
    return best


def z4_g2(ri: Point, rj: Point, f: Point, reading: str) -> Real:
    """``g^2`` of Lemma 5.4.7 for the side ``ri rj`` and the fixed point ``f`` (p = the foot of
    ``f`` on the line ``ri rj``): ``d(ri, p)^2`` under ``opaque2.z4-g=definition``, ``d(f, p)^2``
    under ``proof``. Rational in the coordinates (no square root).

    >>> from kverify.geometry import pt
    >>> [int(z4_g2(pt(0, 0), pt(4, 0), pt(1, -3), g)) for g in ("definition", "proof")]
    [1, 9]
    """
    e = rj - ri
    if sign(norm2(e)) == 0:
        raise Undefined("Z_4: r_i and r_j coincide (no side, no foot p)")
    if reading == "proof":
        return _dist2_line(f, ri, rj)
    t = dot(f - ri, e)
    return t * t / norm2(e)


def mm1(s: Snapshot) -> Plan:
    """script M1 (line 2198): the interior robot nearest to a side r1 r2 of H(t) moves to
    ``p2`` on the side, at 1/3 of the angle from the foot ``p1`` towards the side's robot r4
    nearest ``p1``."""
    R = s.robots
    me = R[s.me]
    inner = [r for i, r in enumerate(R) if not on_hull_boundary(R, i)]
    if not any(r == me for r in inner):
        return Plan.stay("script M1: on the boundary of H(t)")
    sides = _hull_sides(R)
    best = None
    for a, b in sides:
        for r in inner:
            d = _dist2_line(r, a, b)
            if best is None or sign(d - best[0]) < 0:
                best = (d, [(r, a, b)])
            elif sign(d - best[0]) == 0:
                best[1].append((r, a, b))
    assert best is not None
    mine = [(a, b) for r, a, b in best[1] if r == me]
    if not mine:
        return Plan.stay("script M1: not the robot nearest to a side")
    dests = []
    for a, b in mine:
        e = b - a
        p1 = a + e * (dot(me - a, e) / norm2(e))
        on_side = [q for q in R if orient(a, b, q) == 0]
        r4 = min(on_side, key=lambda q: ExactKey(norm2(q - p1)))
        u, w = p1 - me, r4 - me
        if sign(cross(u, w)) == 0:
            raise Undefined("script M1: r4 lies at the foot p1 (the angle r4 r_i p1 is 0)")
        cos_t = dot(u, w) / sqrt(norm2(u) * norm2(w))
        d = fraction_rotate(u, cos_t, 3, sign(cross(u, w)), "chord")
        den = cross(d, e)
        t = cross(a - me, e) / den
        dests.append(me + d * t)
    return Plan.move(dests, "script M1: towards p2 on a side of H(t) (line 2198)")


def mm2(s: Snapshot, readings: Readings | None = None) -> Plan:
    """script M2 (line 2213): a vertex r2 with a fixed point of OutH(t) beyond an adjacent side
    moves along the bisector of the vertically opposite angle by ``max(d1, d2)``. A hull of
    two vertices (collinear robots) follows ``opaque2.m2-degenerate``."""
    R = s.robots
    me = R[s.me]
    sides = _hull_sides(R)
    adj = [(a, b) for a, b in sides if a == me or b == me]
    if len(adj) != 2:
        return Plan.stay("script M2: not a vertex of H(t)")
    if (len({p for side in sides for p in side}) < 3 and readings is not None
            and readings.get("opaque2.m2-degenerate") == "undefined"):
        raise Undefined("script M2: H(t) has two vertices (collinear robots): no r_1, r_2, r_3 "
                        "with adjacent sides (line 2205)")
    out = [f for f in s.fixed if in_out_h(R, f)]
    dmax = None
    for a, b in adj:
        beyond = [f for f in out if orient(a, b, f) < 0]
        for f in beyond:
            d = _dist2_line(f, a, b)
            if dmax is None or sign(d - dmax) > 0:
                dmax = d
    if dmax is None:
        return Plan.stay("script M2: no fixed point of OutH(t) beyond my sides")
    r1 = adj[0][0] if adj[0][1] == me else adj[0][1]
    r3 = adj[1][0] if adj[1][1] == me else adj[1][1]
    u, w = r1 - me, r3 - me
    bis = u * sqrt(norm2(w)) + w * sqrt(norm2(u))
    if sign(norm2(bis)) == 0:
        raise Undefined("script M2: the angle r1 r2 r3 is pi (not a vertex)")
    out_dir = -bis
    return Plan.move([me + out_dir * sqrt(dmax / norm2(out_dir))],
                     "script M2: outwards along the opposite bisector (line 2213)")


def mm3(v: O1View) -> Plan:
    """script M3 (line 2219): as M1 of OpaqueAlgorithm1 without the mirror-image cases
    ('similar to the movement M1')."""
    w = O1View(v.R, v.me, v.F, v.k, v.readings.set("opaque.m1-mirror", "ignore"))
    return _m1_like(w)


def _mm4(v: O1View, name: str, signed: bool) -> Plan:
    """PHASE4 movements (lines 2232-2247): case (a) of M21/M22 with ``d(F_c, r_k) <= xi``."""
    from .opaque_algorithm_1 import movers_a
    me = v.R[v.me]
    targets = fill_targets(v)
    if not targets:
        raise Undefined(f"{name}: no empty z_iq to fill")
    dests = []
    for z in targets:
        movers = [r for r in movers_a(v, z, signed)]
        movers = [r for r in movers if sign(norm2(r - v.fc) - v.xi2) <= 0]
        if any(r == me for r in movers):
            dests.append(z)
    if not dests:
        return Plan.stay(f"{name}: not the robot that moves")
    return Plan.move(dests, f"{name}: to z_iq (line 2232)")


def mm41(v: O1View) -> Plan:
    """script M41: FASYM."""
    return _mm4(v, "script M41", True)


def mm42(v: O1View) -> Plan:
    """script M42: k even and FREFL u FMULT."""
    return _mm4(v, "script M42", False)


def mm43(v: O1View) -> Plan:
    """script M43: FCHIR, 'M41 in multiple wedges'."""
    return _mm4(v, "script M43", True)


def mm5(v: O1View) -> Plan:
    """script M5 (line 2250): as M3 of OpaqueAlgorithm1 (cases (a)-(c))."""
    return _m3(v)


TABLE_5_4: dict[str, tuple[str, ...]] = {
    "PHASE1": ("PHASE1", "PHASE2", "PHASE3"),
    "PHASE2": ("PHASE1", "PHASE2", "PHASE3"),
    "PHASE3": ("PHASE1", "PHASE3", "SWITCH"),
    "SWITCH": ("SWITCH", "PHASE4", "PHASE5"),
    "PHASE4": ("PHASE4", "PHASE5"),
    "PHASE5": ("PHASE5", "FINAL"),
    "FINAL": ("FINAL",),
}
"""Table 5.4 (line 2264); ``SWITCH`` names PHASE3's third outcome, the condition of Algorithm
5.2 line 7 (the colour switch). SWITCH -> PHASE4/PHASE5 is implied by Algorithm 5.2, not listed
in the table."""


def phase_name_2(s: Snapshot, readings: Readings) -> str | None:
    """The phase the observer decides, in the order of Algorithm 5.2 (FINAL first)."""
    for name, fn in (("FINAL", final_2), ("PHASE1", phase_1), ("PHASE2", phase_2),
                     ("PHASE3", phase_3), ("SWITCH", colour_switch_condition),
                     ("PHASE4", phase_4), ("PHASE5", phase_5)):
        if fn(s, readings):
            return name
    return None


def build_opaque_2(readings: Readings) -> Callable[[Snapshot], Plan]:
    """OpaqueAlgorithm2 (Algorithm 5.2) for the chosen readings."""
    def opaque_algorithm_2(s: Snapshot) -> Plan:
        try:
            ph = phase_name_2(s, readings)
            if ph is None:
                return Plan.stay("undefined: no phase of Section 5.4.2.2 applies")
            if ph == "FINAL":
                return Plan.stay("FINAL (line 2194)")
            if ph == "PHASE1":
                plan = mm1(s)
            elif ph == "PHASE2":
                plan = mm2(s, readings)
            elif ph == "SWITCH":
                if _light(s.my_light) == BLUE:
                    return Plan.stay("Algorithm 5.2 line 9: Blue -> Red", light=RED)
                return Plan.stay("Algorithm 5.2 line 7: already Red")
            else:
                v = _view(s, readings)
                if ph == "PHASE3":
                    plan = mm3(v)
                elif ph == "PHASE4":
                    if v.cls == "FASYM":
                        plan = mm41(v)
                    elif v.cls in ("FREFL", "FMULT") and v.k % 2 == 0:
                        plan = mm42(v)
                    elif v.cls == "FCHIR":
                        plan = mm43(v)
                    else:
                        raise Undefined("PHASE4 with k odd and FREFL u FMULT: Algorithm 5.2 "
                                        "has no movement (line 2282)")
                else:
                    plan = mm5(v)
            return Plan(plan.choices, f"{ph}: {plan.reason}")
        except Undefined as e:
            return Plan.stay(f"undefined: {e}")
    opaque_algorithm_2.__doc__ = "OpaqueAlgorithm2 (Algorithm 5.2)."
    return opaque_algorithm_2
