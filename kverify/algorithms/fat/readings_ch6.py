"""The readings of Chapter 6 (AlgorithmFatRobot): passages undefined, garbled or contradictory.

Each is written up in docs/interpretations.md (sections 6.2-6.5) with the quoted passage; the
default is the most faithful reading. Registered at import time (:mod:`kverify.readings`).

Examples
--------
>>> from kverify.readings import Readings
>>> Readings().get("fat.strip"), Readings().get("fat.unsafe")
('plus-one', 'J3')
>>> Readings().get("fat.pivot-intersection")
'upper'
"""

from __future__ import annotations

from ...readings import Reading, register

__all__ = ["FAT_READINGS", "PROGRESS_POINTS"]

_SCOPE = ("fat-robot",)

FAT_READINGS: tuple[Reading, ...] = (
    register(Reading(
        "fat.unsafe", "6.2",
        "Definition 6.2.1 (l.2492): 'If k is some odd integer and C(t) in I_3, then C(t) is said "
        "to be an unsafe configuration'",
        values=("J3", "I3"), default="J3",
        meaning={"J3": "unsafe = k odd and C(t) in J3 (F symmetric, F_y non-empty)",
                 "I3": "unsafe = k odd and C(t) in I_3 of Section 3.2 (F and R symmetric, "
                       "R_y non-empty), literally"},
        scope=_SCOPE)),
    register(Reading(
        "fat.pivot-intersection", "6.2",
        "Definition 6.2.1 (l.2492): 'Let rho_1 in H_1 be the point such that rho_1 in C(f, eta) "
        "and x(rho_1) - x(f) = 1/2 unit distance' (the circle meets that vertical twice)",
        values=("upper", "lower"), default="upper",
        meaning={"upper": "rho_1, rho_2: the points above f, y > y(f), along the y-axis "
                          "direction the robots agree on (l.2450; the same point in every "
                          "robot's frame)",
                 "lower": "rho_1, rho_2: the points below f, y < y(f)"},
        scope=_SCOPE)),
    register(Reading(
        "fat.strip", "6.4",
        "Definition 6.4.1 (l.2521): 'Let q be the point such that p in R_j(t)q and d(p,q) = 1. "
        "The rectangular strip ... between R_j(t) and q ... is denoted by R(R_j(t)q)'; later "
        "R(R_j(t)beta_c) is written with the destination itself",
        values=("plus-one", "destination", "swept"), default="plus-one",
        meaning={"plus-one": "R(R_j X) for a destination X runs from R_j to the point 1 beyond X "
                             "(Definition 6.4.1)",
                 "destination": "R(R_j X) runs from R_j to X (the notation read literally)",
                 "swept": "the region swept by the unit disk from R_j to X (strip to X plus "
                          "the disk at X): what a collision-free move needs, no more"},
        scope=_SCOPE)),
    register(Reading(
        "fat.intersects", "6.4",
        "Definition 6.4.1: 'If there is no R_i such that U_i(t) intersects R(R_j(t)q)'",
        values=("interior", "closed"), default="interior",
        meaning={"interior": "a disk touching the strip does not intersect it",
                 "closed": "touching counts as intersecting"},
        scope=_SCOPE)),
    register(Reading(
        "fat.step", "6.4.1",
        "l.2535: 'R_j would move one unit vertically downwards' versus l.2537 "
        "'p_j(t) in VL_j(t) ... d(R_j(t), p_j(t)) = 2' (and q_j likewise)",
        values=("2", "1"), default="2",
        meaning={"2": "p_j, q_j are 2 units away (the formal definitions)",
                 "1": "p_j, q_j are 1 unit away (the prose)"},
        scope=_SCOPE)),
    register(Reading(
        "fat.escape", "6.4.2",
        "PivotSelection 3(ii) (l.2575): 'move horizontally half a unit away from the y-axis' "
        "versus Lemma 6.5.2 Case 1 (l.2707): 'moves horizontally one unit away'",
        values=("1/2", "1"), default="1/2",
        meaning={"1/2": "the axis robot steps 1/2 aside (the procedure)",
                 "1": "it steps 1 aside (the lemma)"},
        scope=_SCOPE)),
    register(Reading(
        "fat.pool", "6.2",
        "l.2466: 'C_i(t) = (R(t), F_i) represents the part of the configuration consisting of "
        "R(t) u F_i' versus Lemma 6.5.6 (l.2794): the two moving robots 'would lie in different "
        "half-planes'",
        values=("all", "own-half"), default="all",
        meaning={"all": "CircleFormation(C_i(t), f) recruits from every robot (C_i contains "
                        "R(t)); a robot chosen by both procedures takes the closer target",
                 "own-half": "CircleFormation(C_i(t), f) recruits only robots in the open "
                             "half-plane H_i"},
        scope=_SCOPE)),
    register(Reading(
        "fat.A_i", "6.4.3",
        "l.2584: 'A_i(t) = {R_j | R_j(t) in C(f_a, rho) where f_a in F be such that "
        "gamma(f_a) >= gamma(f_i)}' while Algorithm 6.1 line 9 forms the F_y circles first",
        values=("rank", "saturated"), default="rank",
        meaning={"rank": "A_i: robots on the circles of fixed points of rank >= gamma(f_i)",
                 "saturated": "A_i: robots on C(f_i, rho) or on a saturated circle"},
        scope=_SCOPE)),
    register(Reading(
        "fat.target-order", "6.5.1",
        "Lemma 6.5.2 (l.2703): 'First, all the fixed points belonging to the half-plane "
        "containing the pivot robot would be selected ... because an unsaturated fixed point "
        "that has the highest rank is selected'",
        values=("rank", "pivot-half-first"), default="rank",
        meaning={"rank": "after the pivot is placed: the unsaturated fixed point of highest rank "
                         "(6.4.4 case 3(b) -> case 1)",
                 "pivot-half-first": "the unsaturated fixed points of the pivot's open "
                                     "half-plane first (by rank), then the others"},
        scope=_SCOPE)),
    register(Reading(
        "fat.polygon", "6.2.2",
        "l.2490: 'P_i ... the regular k-gon centered at f_i with {beta_1..beta_k} ... "
        "d(beta_i, beta_j) = 2' (the rotation of P_i is not given)",
        values=("top-edge-if-even", "top-vertex"), default="top-edge-if-even",
        meaning={"top-edge-if-even": "a vertex straight above f_i for odd k; for even k the "
                                     "k-gon turned by pi/k (an edge on top, no vertex on the "
                                     "vertical through f_i); the pivot circle has the pivot "
                                     "position as a vertex",
                 "top-vertex": "a vertex straight above f_i for every k (the pivot circle "
                               "still has the pivot as a vertex)"},
        scope=_SCOPE)),
    register(Reading(
        "fat.a_j", "6.4.3",
        "l.2590: 'let a_j in HL_j(t) denote the point that lies at the closest distance from "
        "R_j such that R(R_j(t) = a_j, beta_a) is empty' (exact a_j is a root of a degree-6 "
        "polynomial, not built by kverify.numbers)",
        values=("grid-1/4", "grid-1"), default="grid-1/4",
        meaning={"grid-1/4": "a_j: the closest point of HL_j on the grid x0 + Z/4 (x0 the "
                             "y-axis) whose strip to beta is empty (checked exactly)",
                 "grid-1": "the same on the grid x0 + Z"},
        scope=_SCOPE)),
    register(Reading(
        "fat.flowchart", "6.4.3",
        "Figures 6.6 and 6.7 (l.2604, l.2617: 'A flow chart showing the transformations among "
        "the various cases during an execution of CircleFormation') are lost; the proof of "
        "Lemma 6.5.5 (l.2776-2790) states the transformations, but never where a robot moved "
        "by DownwardMovement lands",
        values=("text", "landing"), default="text",
        meaning={"text": "the flowcharts have the transformations the text of Sections 6.4.3 "
                         "and 6.5.2.3 states (kverify.algorithms.fat.flowcharts)",
                 "landing": "also: a DownwardMovement step may end on C(f_i, rho), giving case "
                            "(c) or, when it is the k-th robot there, a saturated circle"},
        scope=_SCOPE)),
    register(Reading(
        "fat.free-path-guard", "6.4",
        "l.2531: 'a robot can start to move towards its destination point only if it has a "
        "free path for movement'; several cases move a robot without testing it",
        values=("as-stated", "always"), default="as-stated",
        meaning={"as-stated": "the free path is tested only where a case tests it",
                 "always": "every move waits (stays) while its path is not free"},
        scope=_SCOPE)),
)

PROGRESS_POINTS = register(Reading(
    "fat.progress-points", "6.5.2",
    "Progress of first kind (l.2730): 'Define k_1(t) = d(R_j(t), p_j(t)) ... d_1(t) = "
    "d(R_a(t), p_a(t))' with p_j(t) defined from R_j(t) (l.2537), while the proof of Lemma "
    "6.5.3 (l.2736) compares 'k_1(t') + delta <= k_1(t)' against the point of time t; "
    "E_j(t) = d(R_j(t), a_j) of progress of second kind (l.2768) likewise",
    values=("recomputed", "fixed"), default="recomputed",
    meaning={"recomputed": "every quantity of Z_7, Z_8, V_j at t' is defined from C(t') "
                           "(p_j(t'), q_j(t'), p_a(t'), q_b(t'), a_j(t')): the definitions",
             "fixed": "the destination points are those of time t (p_j(t), q_j(t), p_a(t), "
                      "q_b(t), a_j(t); beta_k is a vertex, the same at both times): the "
                      "proofs' reading; the sets M_j, N_j, the robots R_a, R_b and the "
                      "emptiness of the strip are of t'"},
    scope=("lem-6.5.3", "lem-6.5.5")))
"""Which points the progress measures of Section 6.5.2 use at t' (docs/interpretations.md
"6.5.2 Progress of first and second kind as properties"). Read by
:mod:`kverify.check.fat_properties`, not by the algorithm (not in :data:`FAT_READINGS`)."""
