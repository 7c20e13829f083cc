"""Reference instances of the model checker (pinned counts, quality tests, findings).

Each instance is small enough to explore exhaustively (or to a stated depth) in seconds, and
rational, so every construction stays of low algebraic degree. ``python -m
kverify.check.instances DIR`` writes them as configuration files (``check-input-<key>.config.json``)
and ``python -m kverify.check.instances --findings`` re-creates the committed findings in
``counterexamples/trace/`` by running ``kverify check`` on them (see docs/modelcheck.md).

Examples
--------
>>> sorted(REFERENCE)[:2]
['i4-k1', 'i5-odd-k1']
>>> REFERENCE["i5-odd-k1"].k
1
"""

from __future__ import annotations

import os
import sys

from ..configuration import Configuration
from ..fileformat import to_dict, write_json_atomic
from ..geometry import pt

__all__ = ["REFERENCE", "FINDINGS", "write_inputs", "make_findings", "input_path"]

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
    "i2-k1": Configuration((pt(-3, 4), pt(3, 6)), _F2, 1, name="I2, k = 1"),
    "i3-k1": Configuration((pt(0, 4), pt(3, 6)), _F2, 1, name="I3-like: a robot on the axis"),
}

FINDINGS: list[tuple[str, list[str]]] = [
    ("saturated-collinear", ["--algorithm", "one-axis-no-collision-avoidance",
                             "--scheduler", "async"]),
    ("saturated-collinear", ["--algorithm", "one-axis", "--scheduler", "async"]),
    ("saturated-collinear", ["--algorithm", "one-axis", "--scheduler", "fsync"]),
]
"""The committed findings: (instance, kverify check arguments)."""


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


def make_findings(folder: str = "counterexamples/trace") -> list[int]:
    """Run ``kverify check`` for every entry of :data:`FINDINGS` (writing into ``folder``)."""
    from ..cli import main

    write_inputs(folder)
    codes = []
    for key, args in FINDINGS:
        argv = ["check", input_path(key, folder)] + args + ["--out", folder]
        codes.append(main(argv))
    return codes


if __name__ == "__main__":  # pragma: no cover - a maintenance command
    if sys.argv[1:2] == ["--findings"]:
        sys.exit(max(make_findings(), default=0))
    write_inputs(sys.argv[1] if len(sys.argv) > 1 else ".")
