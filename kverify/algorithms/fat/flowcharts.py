"""The flowcharts of CircleFormation (Figures 6.6 and 6.7), rebuilt as decision tables.

The figures did not survive the conversion of the thesis to text (seed lines 2604 and 2617 keep
only their captions: "A flow chart showing the transformations among the various cases during
an execution of CircleFormation ..."). Their content is rebuilt here from the text that
describes the same cases and transformations:

* the cases and their actions: Section 6.4.3, l.2596-2637 (case 1: x-axis agreement or
  ``f_i not in F_y``, Figure 6.6; case 2: no agreement and ``f_i in F_y``, Figure 6.7);
* the transformations between cases: the proof of Lemma 6.5.5, l.2776-2790 ("|B_i(t)| = 1 would
  be satisfied within finite time", "If beta_a = R_j(t') ... |B_i(t)| = 0 and C(f_i, rho) is
  perfect. Else, either R_j(t') in C(f_i, rho) or R_j(t') in B_i(t)", "If M_j(t) != {} then
  |B_i(t)| > 1 would be satisfied. In case M_j(t) = {}, then either R(R_j(t) beta_a) would
  become empty or |B_i(t)| = 0"), and, where the proof is silent, what the definitions of
  ``A_i``, ``B_i`` (C2) and Definition 6.4.2 force (each row says which: ``source``).

A row is one line of a decision table: the case, its conditions (``|B_i|``, perfect, whether
the selected robot's strip ``R(R_j beta)`` is empty), the action the text prescribes and the
cases the configuration may be in after the action (for the same target; ``SATURATED``: the
target circle has its k robots and the dispatch selects the next target). The successors of a
*case* are the union over its rows plus the case itself (a move of at least delta that keeps the
conditions).

* :func:`case_of` -- the case of one CircleFormation call in a configuration (the conditions of
  the table, evaluated exactly).
* :func:`action_kind` -- the action a Move's reason names (``downward``, ``to-beta``,
  ``circle-to-beta``, ``to-a_j``) and :func:`case_in_reason` -- the case it names.
* :func:`row_for` -- the row of the table whose conditions and action match a decided move, or
  the reason none does (the ``TRANSITION`` properties of :mod:`kverify.check.fat_properties`).

Examples
--------
>>> [r.case for r in FIGURE_6_6]
['1(a)', '1(b)', '1(b)', '1(c)', '1(d)', '1(d)']
>>> sorted(successors("1(c)"))
['1(c)', '1(d)']
>>> sorted(successors("1(a)")), sorted(successors("1(a)", flowchart="landing"))
(['1(a)', '1(b)'], ['1(a)', '1(b)', '1(c)', 'saturated'])
>>> action_kind("6.4.3 CircleFormation 1(b): |B_i| = 1: R(R_j beta_c) empty, robot 0 moves to "
...             "beta_c"), case_in_reason("Algorithm 6.1 J1 (target f1): 6.4.3 CircleFormation "
...                                       "1(d): perfect: ...")
('to-beta', '1(d)')
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Iterable, Sequence

from ...geometry import Point
from ...numbers import sign
from .circle_formation import A_set, B_set, is_perfect, polygon, top_empty_vertex
from .downward_movement import downward_movement
from .free_path import strip_empty
from .view import FatView, best, cmp_rank

__all__ = ["SATURATED", "Row", "FIGURE_6_6", "FIGURE_6_7", "TABLES", "successors", "case_of",
           "action_kind", "case_in_reason", "row_for"]

SATURATED = "saturated"
"""The pseudo-case after the target circle has k robots (the dispatch picks the next target)."""


@dataclass(frozen=True)
class Row:
    """One row of a flowchart's decision table.

    ``b`` is the condition on ``|B_i(t)|`` (``'>1'``, ``'=1'``, ``'=0'``; case 2: ``'>2'``,
    ``'1..2'``, ``'=0'``), ``perfect`` the condition on ``C(f_i, rho)`` (Definition 6.4.2;
    ``None``: not tested), ``strip`` whether ``R(R_j beta)`` of the selected robot is empty
    (``None``: not tested), ``action`` what the selected robot does, ``successors`` the cases
    after the action, ``source`` the passage.
    """

    case: str
    b: str
    perfect: bool | None
    strip: bool | None
    action: str
    successors: tuple[str, ...]
    source: str


FIGURE_6_6: tuple[Row, ...] = (
    Row("1(a)", ">1", None, None, "downward", ("1(a)", "1(b)"),
        "l.2597 (DownwardMovement(R_j), R_j of maximum rank in B_i); Lemma 6.5.5 Case 1 "
        "(l.2776): |B_i| may grow (M_j or N_j meets A_i) and becomes 1 within finite time"),
    Row("1(b)", "=1", None, True, "to-beta", ("1(b)", "1(c)", "1(d)", SATURATED),
        "l.2598; Lemma 6.5.5 Case 2 Subcase 1 (l.2780): at beta_a the circle is perfect "
        "(1(d), or saturated when beta_a was its last empty vertex); else R_j is on C(f_i) "
        "(1(c)) or still in B_i (1(b))"),
    Row("1(b)", "=1", None, False, "downward", ("1(a)", "1(b)", "1(c)", "1(d)"),
        "l.2598; Lemma 6.5.5 Case 2 Subcase 2 (l.2784): M_j != {} gives |B_i| > 1; else the "
        "strip becomes empty (1(b)) or |B_i| = 0 (1(c) or 1(d))"),
    Row("1(c)", "=0", False, None, "circle-to-beta", ("1(c)", "1(d)"),
        "l.2599 (a robot of C(f_i) below beta_c moves to it along the chord); Lemma 6.5.5 "
        "Case 3 (l.2786): progress of the second kind; at beta_c the circle is perfect or "
        "still imperfect (another robot of lower rank)"),
    Row("1(d)", "=0", True, True, "to-beta", ("1(b)", "1(c)", "1(d)", SATURATED),
        "l.2606; Lemma 6.5.5 Case 4 (l.2788): progress of the second kind; by the definitions "
        "R_j (not in A_i, so not C2 or the pivot) enters B_i when it crosses the C2 line "
        "(1(b)), reaches C(f_i) (1(c) off a vertex, 1(d) or saturated at beta_c)"),
    Row("1(d)", "=0", True, False, "to-a_j", ("1(d)",),
        "l.2606 (R_j moves to a_j on HL_j); Lemma 6.5.5 Case 4: a horizontal move keeps "
        "y(R_j), so C2 and |B_i| = 0 are unchanged"),
)
"""Figure 6.6: CircleFormation with x-axis agreement or ``f_i not in F_y``."""

FIGURE_6_7: tuple[Row, ...] = (
    Row("2(a)", ">2", None, None, "downward", ("2(a)", "2(b)"),
        "l.2612; Lemma 6.5.5 (l.2790: 'from the above cases' for each of the two robots)"),
    Row("2(b)", "1..2", None, True, "to-beta", ("2(b)", "2(c)", "2(d)", SATURATED),
        "l.2613 (R_j -> beta_a, R_k -> beta_b); as 1(b) Subcase 1 for each robot"),
    Row("2(b)", "1..2", None, False, "downward", ("2(a)", "2(b)", "2(c)", "2(d)"),
        "l.2613; as 1(b) Subcase 2 for each robot"),
    Row("2(c)", "=0", False, None, "circle-to-beta", ("2(c)", "2(d)"),
        "l.2619; as 1(c) for each of the two robots"),
    Row("2(d)", "=0", True, True, "to-beta", ("2(b)", "2(c)", "2(d)", SATURATED),
        "l.2620-2623; as 1(d) for each robot"),
    Row("2(d)", "=0", True, False, "to-a_j", ("2(d)",),
        "l.2622 (R_j -> a_j); a horizontal move keeps C2"),
)
"""Figure 6.7: CircleFormation without x-axis agreement and ``f_i in F_y`` (one vertex per open
half-plane, up to two moving robots; two robots moving in one round may combine the successors
of two rows, so the successors of a case are the union over its rows)."""

TABLES: dict[str, tuple[Row, ...]] = {"6.6": FIGURE_6_6, "6.7": FIGURE_6_7}


def successors(case: str, table: Sequence[Row] | None = None, flowchart: str = "text"
               ) -> frozenset[str]:
    """The cases a configuration in ``case`` may be in after one step (itself included).

    ``flowchart`` is the reading ``fat.flowchart``: under ``landing`` a case with a
    DownwardMovement row may also go to case (c) or to a saturated circle (the moved robot
    ends on ``C(f_i, rho)``)."""
    rows = table if table is not None else (FIGURE_6_6 if case.startswith("1") else FIGURE_6_7)
    out = {case}
    for r in rows:
        if r.case == case:
            out.update(r.successors)
            if flowchart == "landing" and r.action == "downward":
                out.update((f"{case[0]}(c)", SATURATED))
    return frozenset(out)


def case_of(v: FatView, i: int, pool: Iterable[int], axis_case: bool) -> str:
    """The case of ``CircleFormation(C(t), f_i)`` (l.2596-2623): the ``|B_i|`` and perfect
    conditions evaluated exactly; :data:`SATURATED` when ``C(f_i, rho)`` has k robots."""
    if v.saturated(i):
        return SATURATED
    nb = len(B_set(v, i, pool))
    if axis_case:
        if nb > 2:
            return "2(a)"
        if nb > 0:
            return "2(b)"
        return "2(d)" if is_perfect(v, i) else "2(c)"
    if nb > 1:
        return "1(a)"
    if nb == 1:
        return "1(b)"
    return "1(d)" if is_perfect(v, i) else "1(c)"


_CASE = re.compile(r"CircleFormation ([12]\([a-d]\))")


def case_in_reason(reason: str) -> str | None:
    """The CircleFormation case a plan's reason names (``None``: not a CircleFormation move)."""
    m = _CASE.search(reason)
    return m.group(1) if m else None


def action_kind(reason: str) -> str | None:
    """The action a CircleFormation move's reason names."""
    if "DownwardMovement" in reason:
        return "downward"
    if "moves to a_j" in reason:
        return "to-a_j"
    if "on the circle moves to beta_c" in reason:
        return "circle-to-beta"
    if "moves to beta_c" in reason:
        return "to-beta"
    return None


def _b_ok(b: str, nb: int) -> bool:
    return {">1": nb > 1, "=1": nb == 1, "=0": nb == 0, ">2": nb > 2,
            "1..2": 0 < nb <= 2}[b]


def _betas(v: FatView, i: int, axis_case: bool) -> list[Point]:
    P = polygon(v, i)
    if not axis_case:
        return [P[t] for t in top_empty_vertex(v, P)]
    return [P[t] for h in (1, -1) for t in top_empty_vertex(v, P, h)]


def _strip_matches(v: FatView, i: int, pool: Sequence[int], r: Row, mover: int, dest: Point,
                   betas: Sequence[Point]) -> bool:
    """Whether the strip condition of row ``r`` holds: for a move to beta, the mover's strip to
    its destination; for a_j, the mover's strip to a top empty vertex is non-empty; for a
    DownwardMovement of case (b), the strip of the selected robot of ``B_i`` to a top empty
    vertex is non-empty (the mover may be a robot of its chain)."""
    if r.action == "to-beta":
        return strip_empty(v.R, v.R[mover], dest, v.readings, (mover,))
    if r.action == "to-a_j":
        return not all(strip_empty(v.R, v.R[mover], b, v.readings, (mover,)) for b in betas)
    if r.action == "downward":
        B = sorted(B_set(v, i, pool))
        return any(not strip_empty(v.R, v.R[j], b, v.readings, (j,)) for j in B for b in betas)
    return True


def row_for(v: FatView, i: int, pool: Sequence[int], axis_case: bool, mover: int,
            dest: Point, reason: str, table: Sequence[Row] | None = None) -> Row | str:
    """The row of the table that the decided move ``mover -> dest`` (with ``reason``) of
    ``CircleFormation(C(t), f_i)`` follows, or why none does.

    The conditions are evaluated on ``v`` (the configuration the robot looked at): ``|B_i|``,
    perfect, and for the robot's own beta moves the strip to the destination; the action must be
    the row's, a move to ``beta`` must end on a top empty vertex of ``P_i`` (of a half-plane in
    case 2), a move to ``a_j`` stays on ``HL_j``, a circle robot moves from ``C(f_i, rho)`` to a
    vertex of higher rank, a DownwardMovement is one of the robot the case selects in ``B_i``
    (case (a): of maximum rank; case (b): one whose strip is non-empty; the moves
    :func:`~.downward_movement.downward_movement` gives it), and a robot of ``A_i`` (on a
    circle of rank ``>= gamma(f_i)``) moves only in case (c).
    """
    rows = table if table is not None else (FIGURE_6_7 if axis_case else FIGURE_6_6)
    case = case_in_reason(reason)
    kind = action_kind(reason)
    nb = len(B_set(v, i, pool))
    perfect = is_perfect(v, i)
    here = case_of(v, i, pool, axis_case)
    if case != here:
        return f"the move names case {case} but C(t) is in case {here} of f{i}"
    me = v.R[mover]
    betas = _betas(v, i, axis_case)
    if kind in ("to-beta", "circle-to-beta") and dest not in betas:
        return f"case {case}: {kind} to a point that is not a top empty vertex of P_{i}"
    if kind == "to-a_j" and sign(dest.y - me.y) != 0:
        return f"case {case}: a_j is not on HL_j"
    if kind == "circle-to-beta" and not v.on_circle(me, v.F[i]):
        return f"case {case}: the robot is not on C(f_{i}, rho)"
    if kind == "downward":
        B = sorted(B_set(v, i, pool))
        if case[2] == "a":   # l.2597, l.2612: R_j of maximum rank in B_i
            top = best(B, lambda a, b: cmp_rank(v, v.R[a], v.R[b]))
        else:                # l.2598, l.2613: R_j in B_i (closest to its beta) with its strip
            top = [j for j in B if not all(strip_empty(v.R, v.R[j], b, v.readings, (j,))
                                           for b in betas)]
        expected = {(m.robot, d) for j in top for m in downward_movement(v, j) for d in m.dests}
        if (mover, dest) not in expected:
            return (f"case {case}: robot {mover}'s move is not a DownwardMovement of the robot "
                    f"the case selects in B_{i} {top}")
    if kind != "circle-to-beta" and kind != "downward" and mover in A_set(v, i):
        return f"case {case}: robot {mover} of A_{i} (a circle of rank >= f_{i}) recruited"
    for r in rows:
        if r.case != case or r.action != kind or not _b_ok(r.b, nb):
            continue
        if r.perfect is not None and r.perfect != perfect:
            continue
        if r.strip is not None and not _strip_matches(v, i, pool, r, mover, dest, betas):
            continue
        return r
    return f"case {case}: no row of the table has action {kind} under these conditions"
