"""The measurement of issue 17's eleventh pass (benchmarks/bench_check_por_potential.py): the
probe explores the checker's own ASYNC graph, and the sound form of C1 leaves (almost) no ample
set on i4-k1 (docs/modelcheck.md, "Issue 17, eleventh pass"). Work is bounded by the instance
(3,270 stored states), not by time."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def probe_mod():
    sys.path.insert(0, str(ROOT / "benchmarks"))
    try:
        import bench_check_por_potential as mod
    finally:
        sys.path.pop(0)
    return mod


def _probe(mod, c1: str):
    p = mod.Probe(mod._make("i4-k1"), symmetry=True, strict_progress=False)
    p.c1 = c1
    return p


def test_probe_explores_the_checkers_graph(probe_mod):
    """The probe's full exploration stores what the checker's reduced run stores (i4-k1 ASYNC:
    3,270 states, 14,248 transitions; tests/test_check_core.py pins the checker's counts)."""
    r = _probe(probe_mod, "local").dfs(1000, reduce=False)
    assert (r["states"], r["transitions"]) == (3270, 14248)


def test_sound_c1_leaves_no_reduction_on_i4(probe_mod):
    """With C1 over every path of the other robots (the sound form), 267 of the 3,270 states have
    a robot whose events could be an ample set, and the reduced exploration with the stack
    proviso stores all 3,270 states again (344 transitions fewer); the first failed test is a
    Look whose plan (its reason, hence the ghost's V_j) changes with another robot's Move, or a
    Move that changes a state property (the final test)."""
    p = _probe(probe_mod, "frozen")
    r = p.dfs(1000, reduce=True)
    assert r["states"] == 3270
    assert r["transitions"] == 13904
    assert r["with_candidate"] == 267
    assert set(p.why) == {"move/look: different state (reason, ghost V_j)",
                          "look/move: different state (reason, ghost V_j)",
                          "visible (a state property changes)"}
