"""Pinned class counts of the enumerator, checked against Burnside's lemma and brute force.

Like stateright's pinned state counts: a changed number means a regression in the enumerator.
``box``/``grid`` modes are checked against :mod:`kverify.enumerate.burnside` (cycle-index counts,
no enumeration); ``congruence`` mode against brute force (every placement, deduplicated with an
independent canonical form -- allowed in tests only).
"""

from __future__ import annotations

import itertools

import pytest

from kverify.enumerate.burnside import burnside_count, cycle_colourings
from kverify.enumerate.lattice import SQUARE, TRIANGULAR, get_lattice
from kverify.enumerate.orderly import Spec, leaves

CASES = [(3, 2, 1, False), (4, 2, 1, False), (4, 2, 2, False), (5, 2, 1, False),
         (4, 3, 1, False), (3, 2, 2, True), (4, 1, 2, True), (4, 0, 3, False), (6, 2, 1, False),
         (1, 0, 1, False), (2, 1, 1, True)]

# (lattice, s, n, m, on_fixed): (box, grid, congruence)
PINNED = {
    ("square", 3, 2, 1, False): (38, 23, 23),
    ("square", 4, 2, 1, False): (219, 87, 86),
    ("square", 4, 2, 2, False): (1413, 771, 771),
    ("square", 5, 2, 1, False): (904, 239, 237),
    ("square", 6, 2, 1, False): (2715, 527, 515),
    ("square", 3, 2, 2, True): (182, 131, 131),
    ("square", 4, 0, 3, False): (77, 33, 33),
    ("triangular", 3, 2, 1, False): (70, 42, 28),
    ("triangular", 4, 2, 1, False): (438, 166, 107),
    ("triangular", 6, 2, 1, False): (5430, 1028, 639),
    ("triangular", 3, 2, 2, True): (346, 246, 176),
}


def _count(lat, s, n, m, mode, on=False):
    return sum(1 for _ in leaves(Spec(lat, s, n, m, mode, on)))


@pytest.mark.parametrize("key", sorted(PINNED))
def test_pinned_counts(key):
    lat = get_lattice(key[0])
    got = tuple(_count(lat, *key[1:4], mode, key[4]) for mode in ("box", "grid", "congruence"))
    assert got == PINNED[key]


def test_notes_figures_527_vs_515():
    """/work/shared/NOTES.md: 6x6, 2 robots, 1 fixed point: 527 grid classes, 515 congruent."""
    assert _count(SQUARE, 6, 2, 1, "grid") == 527
    assert _count(SQUARE, 6, 2, 1, "congruence") == 515


@pytest.mark.parametrize("lat", [SQUARE, TRIANGULAR], ids=lambda x: x.name)
@pytest.mark.parametrize("case", CASES)
@pytest.mark.parametrize("mode", ["box", "grid"])
def test_enumerator_matches_burnside(lat, case, mode):
    s, n, m, on = case
    assert _count(lat, s, n, m, mode, on) == burnside_count(lat, s, n, m, mode, on)


def test_burnside_known_values():
    # two-colourings of a 2x2 square with 1 robot, 1 fixed point: orbits under D4 = 2
    # (adjacent or diagonal); 3x3 grid, 1 robot + 1 fixed: C(9,1)*C(8,1)=72 placements
    assert burnside_count(SQUARE, 2, 1, 1, "box") == 2
    assert cycle_colourings([1] * 9, 1, 1, False) == 72
    assert cycle_colourings([2, 2], 2, 2, False) == 2
    assert cycle_colourings([2, 2], 2, 2, True) == 4


# --------------------------------------------------------------------------- brute force

def _frame_canon(lat, robots, fixed):
    """Independent canonical form: minimum over ordered pairs (p, q) and both orientations of
    the sorted list of (colour, 2 <q-p, x-p>, +-det(q-p, x-p)) -- isometry invariants, exact."""
    col = {}
    for c in robots:
        col[c] = col.get(c, 0) | 1
    for c in fixed:
        col[c] = col.get(c, 0) | 2
    pts = list(col)
    if len(pts) == 1:
        return (col[pts[0]],)

    def bil(x, y):
        return 2 * x[0] * y[0] + lat.t * (x[0] * y[1] + x[1] * y[0]) + 2 * lat.q * x[1] * y[1]

    best = None
    for p in pts:
        for q in pts:
            if p == q:
                continue
            u = (q[0] - p[0], q[1] - p[1])
            for sg in (1, -1):
                rel = [(x, (x[0] - p[0], x[1] - p[1])) for x in pts]
                key = (bil(u, u), tuple(sorted(
                    (col[x], bil(u, v), sg * (u[0] * v[1] - u[1] * v[0])) for x, v in rel)))
                best = key if best is None or key < best else best
    return best


def _brute(lat, s, n, m, on):
    cells = [(a, b) for a in range(s) for b in range(s)]
    seen = set()
    for r in itertools.combinations(cells, n):
        rest = cells if on else [c for c in cells if c not in r]
        for f in itertools.combinations(rest, m):
            seen.add(_frame_canon(lat, r, f))
    return len(seen)


@pytest.mark.parametrize("lat", [SQUARE, TRIANGULAR], ids=lambda x: x.name)
@pytest.mark.parametrize("case", [c for c in CASES if c[0] <= 5 and c != (4, 2, 2, False)])
def test_congruence_matches_brute_force(lat, case):
    s, n, m, on = case
    assert _count(lat, s, n, m, "congruence", on) == _brute(lat, s, n, m, on)


def test_congruence_matches_brute_force_6x6():
    assert _count(SQUARE, 6, 2, 1, "congruence") == _brute(SQUARE, 6, 2, 1, False)
