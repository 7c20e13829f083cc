"""Reference instances of the model checker (pinned counts, quality tests, findings).

Each instance is small enough to explore exhaustively (or to a stated depth) in seconds, and
rational, so every construction stays of low algebraic degree. ``python -m
kverify.check.instances DIR`` writes them as configuration files (``check-input-<key>.config.json``)
and ``python -m kverify.check.instances --findings`` re-creates the committed findings in
``counterexamples/trace/`` (without the plots; the ``kverify check`` command recorded as each
finding's ``found_by`` writes the same files with the plot, see docs/modelcheck.md).

Examples
--------
>>> sorted(REFERENCE)[:3]
['i2-k1', 'i3-k1', 'i4-k1']
>>> REFERENCE["i5-odd-k1"].k
1
"""

from __future__ import annotations

import os
import sys
from typing import Callable

from ..configuration import Configuration
from ..fileformat import to_dict, write_json_atomic
from ..geometry import pt
from ..numbers import Q

__all__ = ["REFERENCE", "SCALE", "NO_AXIS", "FAT", "CHAPTER5", "CHAPTER5_MODEL", "FINDINGS", "write_inputs",
           "write_fat_inputs", "make_findings", "input_path"]

_F2 = (pt(3, 0), pt(-3, 0))

REFERENCE: dict[str, Configuration] = {
    "i4-k1": Configuration((pt(-5, 0), pt(5, 0)), _F2, 1,
                           name="I4: F and R symmetric about the y-axis, nothing on it, k = 1"),
    "i5-odd-k1": Configuration((pt(-1, 1), pt(1, 1)), (pt(0, 2), pt(0, -2)), 1,
                               name="I5 with k = 1 (Theorem 3.3.1: unsolvable)"),
    "i5-odd-k3": Configuration((pt(-1, 1), pt(1, 1), pt(-3, -1), pt(3, -1), pt(-2, 5),
                                pt(2, 5)), (pt(0, 4), pt(0, -2)), 3,
                               name="I5 with k = 3 (Theorem 3.3.1: unsolvable)"),
    "saturated-collinear": Configuration((pt(4, 0), pt(10, 0)), _F2, 1,
                                         name="f0 saturated by r0; r1 behind it on the line "
                                              "r1 f1"),
    "i4b-k1": Configuration((pt(-3, 4), pt(3, 4)), _F2, 1,
                            name="I4: two robots above the fixed points, k = 1"),
    "i2-k1": Configuration((pt(-3, 4), pt(3, 6)), _F2, 1, name="I2, k = 1"),
    "i3-k1": Configuration((pt(0, 4), pt(3, 6)), _F2, 1, name="I3-like: a robot on the axis"),
}

SCALE: dict[str, Configuration] = {
    "n2-m2-k1": REFERENCE["i4-k1"],
    "n3-m3-k1": Configuration((pt(1, 3), pt(-5, 1), pt(6, -1)), (pt(-4, 0), pt(4, 0), pt(0, 6)),
                              1, name="scale ladder: n = 3, m = 3, k = 1 (asymmetric)"),
    "n4-m2-k2": Configuration((pt(1, 3), pt(-4, 1), pt(6, -1), pt(-1, -5)),
                              (pt(-4, 0), pt(4, 0)), 2,
                              name="scale ladder: n = 4, m = 2, k = 2 (asymmetric)"),
    "n6-m3-k2": Configuration((pt(1, 3), pt(-4, 1), pt(6, -1), pt(-1, -5), pt(3, 7), pt(-6, 4)),
                              (pt(-4, 0), pt(4, 0), pt(0, 6)), 2,
                              name="scale ladder: n = 6, m = 3, k = 2 (asymmetric)"),
}
"""The ladder of ``benchmarks/scale_check.py`` (the largest instances checked within an hour):
solvable one-axis instances with n = km, rational coordinates, growing n."""

NO_AXIS: dict[str, Configuration] = {
    "na-fmult-p11-k1": Configuration((pt(-3, 1), pt(5, 2)), (pt(-2, 0), pt(2, 0)), 1,
                                     name="FMULT (m = 2), C(0) asymmetric: P11 (A1 per wedge)"),
    "na-sb-p1-k1": Configuration((pt(0, 1), pt(0, -3)), (pt(-4, 0), pt(4, 0)), 1,
                                 name="FMULT, symmetric about the bisector with both robots on "
                                      "it: P1 -> P2 -> P3 (SymmetryBreaking) -> P11 -> P5"),
    "na-sb-p2-k1": Configuration((pt(0, 1), pt(0, -16)), (pt(-4, 0), pt(4, 0)), 1,
                                 name="FMULT, symmetric, L_R beyond D + 2: P2 -> P3"),
    "na-fasym-p6-k1": Configuration((pt(1, 3), pt(-5, 1), pt(6, -1)),
                                    (pt(-4, 0), pt(5, 0), pt(0, 6)), 1,
                                    name="FASYM: P6 (A1 with the global y-axis)"),
    "na-frefl-p6-k1": Configuration((pt(1, 3), pt(-5, 1), pt(6, -1)),
                                    (pt(-4, 0), pt(4, 0), pt(0, 6)), 1,
                                    name="FREFL: P6 (A1 with the y-axis along L)"),
    "na-p9-centre-k1": Configuration((pt(1, 3), pt(-5, 1), pt(6, -2)),
                                     (pt(-4, 0), pt(4, 0), pt(0, 0)), 1,
                                     name="FMULT with a fixed point at F_c: P9 -> P5 -> P11"),
    "na-fchir-p8-k1": Configuration((pt(0, 1), pt(-1, 0), pt(4, -1), pt(7, 3)),
                                    (pt(0, 0), pt(4, 0), pt(5, 2), pt(1, 2)), 1,
                                    name="FCHIR (parallelogram, W1 of two wedges): "
                                         "P8 -> P4 -> P8"),
    "na-p5-k1": Configuration((pt(4, Q(8, 3)), pt(6, 7)), (pt(-4, 0), pt(4, 0)), 1,
                              name="FMULT (m = 2), f_1 saturated (r_0 on C(f_1, rho_1/3)), "
                                   "r_1 a surplus robot of its wedge: P5 (MovetoLine) at t = 0"),
    "na-p5-mtl-k1": Configuration((pt(0, 0), pt(1, 3)), (pt(2, 0), pt(2, 3)), 1,
                                  name="FMULT (m = 2), C(0) in P5: MovetoLine brings the "
                                       "surplus robot to its line and the run ends final "
                                       "(class c4.65 of the 4x4 grid; verified under FSYNC, "
                                       "SSYNC and ASYNC with delta = 1: 15 / 15 / 78 states)"),
    "na-thm431-k1": Configuration((pt(1, 3), pt(1, -3)), (pt(-4, 0), pt(4, 0)), 1,
                                  name="Theorem 4.3.1: R u F symmetric about the line of F, "
                                       "no robot on it, k = 1 (negative control)"),
}
"""Chapter 4 instances (``kverify.check.no_axis_properties.check_no_axis``), one per phase path of
Algorithm 4.1; ``na-thm431-k1`` is the negative control of Theorem 4.3.1."""

NO_AXIS["na-thm431-sb-k1"] = Configuration(
    (pt(0, 3), pt(0, -3)), (pt(-4, 0), pt(4, 0)), 1,
    name="Theorem 4.3.1: R u F symmetric about the line of F (and about the bisector, with both "
         "robots on it: SymmetryBreaking m1 along h_j), no robot on the line of F, k = 1 "
         "(negative control; mirror-symmetric adversary decided with delta = 2 and 5: 122 / 32 "
         "states)")
NO_AXIS["na-thm431-far-k1"] = Configuration(
    (pt(4, 12), pt(4, -12)), (pt(-4, 0), pt(4, 0)), 1,
    name="Theorem 4.3.1: R u F symmetric about the line of F, no robot on it, k = 1, each robot "
         "28/3 from C(f, rho) along a rational line (the non-rigid stops are rational; negative "
         "control decided with delta = 2 and 5: 22 / 4 states)")
NO_AXIS["na-p4-m4-k1"] = Configuration(
    (pt(1, Q(4, 3)), pt(4, Q(16, 3)), pt(-4, -4), pt(14, 8)),
    (pt(0, 0), pt(6, 0), pt(9, 4), pt(3, 4)), 1,
    name="FCHIR (parallelogram, rho = 5/3), P4 at t = 0: r0, r1 on the circles of their wedge, "
         "r2 a surplus robot whose segment to its line crosses a saturated circle (c_1, m_4(i)); "
         "Lemma 4.4.12's N_1 grows under no-axis.N1-count=surplus-robots")
NO_AXIS["na-p4-near-k1"] = Configuration(
    (pt(1, Q(4, 3)), pt(4, Q(16, 3)), pt(-4, 4), pt(14, 8)),
    (pt(0, 0), pt(6, 0), pt(9, 4), pt(3, 4)), 1,
    name="FCHIR (parallelogram, rho = 5/3), P4 at t = 0: the candidate r2's destination by "
         "MovetoLine is nearer than delta = 8, so it moves less than delta and Lemma 4.4.11's "
         "g_i(t') + delta <= g_i(t) fails")
"""Negative controls of Theorem 4.3.1 whose mirror-adversary graphs are decided with a minimum
move delta = 2 or 5 (with delta = 1 or 1/10 the robots' stops on the way from C(f, rho) to F_c
have irrational coordinates: a robot that reaches C(f, rho) along the rational unit direction
(a, b) from f = (4, 0) has |q - F_c| = (rho/2) sqrt(13 + 12 a), irrational for every such
direction off the axis of height up to 1500 (searched); the graphs of na-thm431-k1 did not
finish, docs/modelcheck.md)."""


FAT: dict[str, Configuration] = {
    "fat-j1-chain-k1": Configuration((pt(4, 6), pt(4, 3)), (pt(0, 0), pt(8, 2)), 1,
                                     name="J1, k = 1: r1 in the strip below the top robot r0 "
                                          "(DownwardMovement 2(b), a chain M_j = {r1})"),
    "fat-j2-k1": Configuration((pt(-6, 5), pt(7, 3)), (pt(-5, 0), pt(5, 0)), 1,
                               name="J2, k = 1: two concurrent CircleFormations"),
    "fat-unsafe-k1": Configuration((pt(-3, 2), pt(4, 2)), (pt(0, 5), pt(0, -5)), 1,
                                   name="unsafe J3, k = 1 odd, not U4: PivotSelection first"),
    "fat-unsafe-axis-k1": Configuration((pt(0, 9), pt(3, 2)), (pt(0, 5), pt(0, -5)), 1,
                                        name="unsafe J3, k = 1, a robot on the y-axis"),
    "fat-u4-k1": Configuration((pt(-3, 2), pt(3, 2)), (pt(0, 5), pt(0, -5)), 1,
                               name="U4 (Theorem 6.3.1): J3, k = 1, R symmetric, R_y empty"),
    "fat-j2-pool-k1": Configuration((pt(0, 0), pt(4, 4)), (pt(0, 2), pt(4, 2)), 1,
                                    name="J2, k = 1: both robots cross the C2 line together "
                                         "(a livelock under fat.pool=all, verified under "
                                         "own-half; counterexamples/fat/*7ebf24f6*)"),
    "fat-touching-k1": Configuration((pt(0, 2), pt(2, 2)), (pt(0, 0), pt(0, 4)), 1,
                                     name="unsafe J3, k = 1, the two disks touching: "
                                          "PivotSelection case 3(i) moves R_a straight into "
                                          "the other disk unless fat.free-path-guard=always "
                                          "(counterexamples/fat/*880e325e*)"),
    "fat-j3-k2": Configuration((pt(-3, 2), pt(3, 2)), (pt(0, 5),), 2,
                               name="J3, k = 2 even, m = 1: CircleFormation case 2 (one vertex "
                                    "per half-plane)"),
    "fat-n3-j1-k1": Configuration((pt(2, 7), pt(-6, 5), pt(7, -3)),
                                  (pt(0, 0), pt(8, 2), pt(-6, 0)), 1,
                                  name="J1, n = 3, m = 3, k = 1: a robot lands on the top vertex "
                                       "of the lower-rank circle C(f2) and is recruited again "
                                       "(saturated circles keep their robots: violated under "
                                       "fat.A_i=rank, verified under saturated)"),
    "fat-n4-j1-k2": Configuration((pt(2, 7), pt(-6, 5), pt(7, -3), pt(-1, -6)),
                                  (pt(0, 0), pt(8, 2)), 2,
                                  name="J1, n = 4, m = 2, k = 2: two circles of two"),
    "fat-n3-unsafe-k1": Configuration((pt(-3, 2), pt(4, 2), pt(5, -9)),
                                      (pt(0, 5), pt(0, -5), pt(0, -15)), 1,
                                      name="unsafe J3, n = 3, m = 3 on the y-axis, k = 1: "
                                           "PivotSelection, then three circles"),
}
"""Small instances of AlgorithmFatRobot (Chapter 6, model ``fat-one-axis``) for
:func:`kverify.check.fat_properties.check_fat`: one per path of Algorithm 6.1, and the U4 negative
control."""


_F3 = (pt(-6, 0), pt(5, 0), pt(0, 10))      # FASYM; the slots of Section 5.3.2 exist (chord)
_F2W = (pt(-6, 0), pt(6, 0))                 # FMULT, two fixed points
_FCHIR = (pt(3, 1), pt(1, 2), pt(-3, -1), pt(-1, -2))   # FCHIR: a parallelogram, no axis
_F5 = (pt(-6, 0), pt(6, 0), pt(1, 3), pt(2, -1), pt(-3, -2))   # FASYM, centroid = MEC centre (0, 0)

CHAPTER5: dict[str, Configuration] = {
    "o1-fasym-outside": Configuration((pt(20, 1), pt(-15, 10), pt(3, -18)), _F3, 1,
                                      name="FASYM, k = 1 (odd), robots outside the hull of F: "
                                           "Phase1 -> Phase2 -> Phase3 (fig5.6)"),
    "o1-fasym-hidden": Configuration((pt(0, 20), pt(0, 21), pt(0, 22)), _F3, 1,
                                     name="FASYM, k = 1, three collinear robots: the middle one "
                                          "hides the ends from each other (not P1)"),
    "o1-fasym-inside": Configuration((pt(1, 3), pt(-5, 1), pt(6, -1)), _F3, 1,
                                     name="FASYM, k = 1, robots inside C(F_c, xi): P7 vacuous"),
    "o1-fmult-k1": Configuration((pt(1, 3), pt(-4, -2)), _F2W, 1,
                                 name="FMULT (m = 2), k = 1 odd, no symmetry of R u F"),
    "o1-fmult-k2": Configuration((pt(1, 9), pt(-11, -4), pt(10, -1), pt(-1, -8)), _F2W, 2,
                                 name="FMULT (m = 2), k = 2 even: M22 and c2"),
    "o1-u1-k1": Configuration((pt(1, 3), pt(1, -3)), _F2W, 1,
                              name="U1 (Theorem 5.3.1): symmetric about the line through F, "
                                   "no robot on it, k = 1 (negative control)"),
    "o2-fixed-outside": Configuration((pt(-6, -2), pt(6, -2), pt(0, 4)), _F3, 1,
                                      name="zero knowledge, k = 1: fixed points outside H(t) "
                                           "(PHASE2, script M2)"),
    "o2-interior": Configuration((pt(-20, -20), pt(20, -20), pt(0, 30), pt(1, 2)),
                                 (pt(-6, 0), pt(5, 0), pt(0, 10), pt(2, -3)), 1,
                                 name="zero knowledge, k = 1: a robot in IntH(t) (PHASE1, "
                                      "script M1)"),
    "o1-fchir-k1": Configuration((pt(14, 3), pt(-2, 15), pt(-13, -4), pt(3, -16)), _FCHIR, 1,
                                 name="FCHIR (a parallelogram: rotation by pi, no reflection), "
                                      "k = 1: M23, the wedges"),
    "o2-fchir-k1": Configuration((pt(-10, -9), pt(11, -10), pt(10, 12), pt(-9, 10)), _FCHIR, 1,
                                 name="zero knowledge, FCHIR, k = 1: F inside H(t) "
                                      "(PHASE3 -> PHASE4 via script M43)"),
    "o2-k2": Configuration((pt(-10, -5), pt(10, -6), pt(9, 7), pt(-11, 6)), _F2W, 2,
                           name="zero knowledge, FMULT (m = 2), k = 2 even: script M42"),
    "o2-hidden": Configuration((pt(0, 20), pt(0, 21), pt(0, 22)), _F3, 1,
                               name="zero knowledge, k = 1, three collinear robots: the middle "
                                    "one hides the ends (and F outside H(t))"),
    "o2-phase4-red": Configuration((pt(Q(18, 5), Q(24, 5)), pt(Q(-18, 5), Q(24, 5)),
                                    pt(Q(24, 5), Q(-18, 5)), pt(Q(-24, 5), Q(-18, 5)),
                                    pt(0, 6)), _F5, 1, lights=("Red",) * 5,
                                   name="zero knowledge, FASYM (m = 5, F_c the centre of the "
                                        "minimum enclosing circle: p = 1), k = 1 odd, every "
                                        "robot Red on C, not suitable: PHASE4 (script M41) -> "
                                        "PHASE5 (issue 14)"),
    "o2-one-inside": Configuration((pt(-3, 12), pt(3, 12), pt(0, 5)), _F3, 1,
                                   name="zero knowledge, k = 1: the fixed point (0, 10) inside "
                                        "H(t), the two others outside (PHASE2, script M2, a "
                                        "fixed point a shrinking hull could lose; the "
                                        "configuration of the PHASE2 plant)"),
    "o2-u1-k1": Configuration((pt(1, 3), pt(1, -3)), _F2W, 1,
                              name="U1 (Theorem 5.4.2) under zero knowledge with lights: "
                                   "symmetric about the line through F, no robot on it, k = 1 "
                                   "(negative control of OpaqueAlgorithm2)"),
    "o2-u2-k1": Configuration((pt(1, 3), pt(-4, -2)), _F2W, 1,
                              name="U2 minus U1 (Section 5.4.1): k odd, FMULT, R u F "
                                   "asymmetric (outside Theorem 5.4.16; negative control)"),
    # issue 14, third round: PHASE2 on a decided graph (rational script M2 moves: the half-angle
    # cosines at the top vertices are 3/5 and the moves are (-120, 160), (120, 160))
    "o2-m2-foot": Configuration((pt(-67, 0), pt(0, 0), pt(67, 0), pt(-60, 24), pt(0, 24),
                                 pt(60, 24)), (pt(0, 224), pt(10, 6), pt(-30, 12)), 2,
                                name="zero knowledge, k = 2, n = 6: a fixed point beyond the top "
                                     "side only (PHASE2, script M2 by its top vertices), after "
                                     "which the middle top robot is in IntH(t) right above the "
                                     "middle bottom robot: script M1's foot p1 is a robot "
                                     "(undefined), a deadlock (Lemma 5.4.7, issue 14)"),
    # issue 14, third round: k even in PHASE4 (script M42). F is an isosceles trapezoid (FREFL),
    # F_c = (0, 1) is not the centre (0, 2) of its minimum enclosing circle, so p = 2 and C has
    # radius 10; seven Red robots on C (rational points, on no z_ij), one in transit.
    "o2-phase4-k2": Configuration((pt(6, 9), pt(-8, 7), pt(Q(-50, 13), Q(133, 13)),
                                   pt(Q(14, 5), Q(53, 5)), pt(0, 11), pt(0, -9), pt(8, 7),
                                   pt(Q(15, 4), Q(-2, 5))),
                                  (pt(2, 0), pt(-2, 0), pt(5, 2), pt(-5, 2)), 2,
                                  lights=("Red",) * 8,
                                  name="zero knowledge, FREFL (m = 4), k = 2 even, n = 8: every "
                                       "robot Red, seven on C and not suitable, one in transit "
                                       "inside C(F_c, xi): PHASE4 (second clause), script M42 "
                                       "moves it to z_iq; then every robot is on C, p = 2 puts "
                                       "them beyond xi and no robot is M42's mover: a deadlock "
                                       "(issue 14)"),
}
"""Chapter 5 instances (n <= 4, and n = 5 for o2-phase4-red): each phase path of OpaqueAlgorithm1/2 and the U1/U2 negative
controls; the model is ``opaque-complete`` for ``o1-*`` and ``opaque-zero-lights`` for
``o2-*`` (:data:`CHAPTER5_MODEL`)."""

CHAPTER5_MODEL = {key: ("opaque-complete", "opaque-1") if key.startswith("o1") else
                  ("opaque-zero-lights", "opaque-2") for key in CHAPTER5}
"""key -> (model key, algorithm key)."""

FINDINGS: list[tuple[str, tuple[str, str]]] = [
    ("saturated-collinear", ("one-axis-no-collision-avoidance", "async")),
    ("saturated-collinear", ("one-axis", "async")),
    ("saturated-collinear", ("one-axis", "fsync")),
]
"""The committed findings: (instance, (algorithm, scheduler))."""


def input_path(key: str, folder: str = "counterexamples/trace") -> str:
    """Where the configuration file of a reference instance is written."""
    return os.path.join(folder, f"check-input-{key}.config.json")


def write_inputs(folder: str) -> list[str]:
    """Write every reference instance as a configuration file; returns the paths."""
    os.makedirs(folder, exist_ok=True)
    out = []
    for key, c in REFERENCE.items():
        path = input_path(key, folder)
        write_json_atomic(path, to_dict(c))
        out.append(path)
    return out


def write_fat_inputs(folder: str = "examples/fat") -> list[str]:
    """Write every instance of :data:`FAT` as ``<key>.json`` (for ``kverify check --model
    fat-one-axis --algorithm fat-robot``); returns the paths."""
    os.makedirs(folder, exist_ok=True)
    out = []
    for key, c in FAT.items():
        path = os.path.join(folder, f"{key}.json")
        write_json_atomic(path, to_dict(c))
        out.append(path)
    return out


def make_findings(folder: str = "counterexamples/trace",
                  plotter: Callable[[dict, str], None] | None = None) -> list[str]:
    """Check every entry of :data:`FINDINGS` as ``kverify check`` does and write its
    counterexample into ``folder``; returns the metadata paths."""
    from .counterexample import write_counterexample
    from .decide import check_instance

    write_inputs(folder)
    out = []
    for key, (alg, sched) in FINDINGS:
        res = check_instance(REFERENCE[key], alg, sched)
        if res.counterexample is not None:
            cmd = (f"kverify check {input_path(key, folder)} --algorithm {alg} "
                   f"--scheduler {sched}")
            out.append(write_counterexample(res, folder, cmd, plotter))
    return out


if __name__ == "__main__":  # pragma: no cover - a maintenance command
    if sys.argv[1:2] == ["--findings"]:  # without plots: `kverify check` (found_by) draws them
        for path in make_findings():
            print(path)
    else:
        write_inputs(sys.argv[1] if len(sys.argv) > 1 else ".")
