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

__all__ = ["REFERENCE", "SCALE", "FAT", "FINDINGS", "write_inputs", "write_fat_inputs", "make_findings", "input_path"]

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
    "fat-j3-k2": Configuration((pt(-3, 2), pt(3, 2)), (pt(0, 5),), 2,
                               name="J3, k = 2 even, m = 1: CircleFormation case 2 (one vertex "
                                    "per half-plane)"),
}
"""Small instances of AlgorithmFatRobot (Chapter 6, model ``fat-one-axis``) for
:func:`kverify.check.fat.check_fat`: one per path of Algorithm 6.1, and the U4 negative
control."""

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
    from .report import write_counterexample
    from .run import check_instance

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
