"""Chapter 4 model checking (kverify.check.no_axis_properties): a verified instance, the negative control
of Theorem 4.3.1, and the fast Theorem 4.3.1 criterion cross-checked against the classifier's."""

from __future__ import annotations

import random

import pytest

from kverify.check.instances import NO_AXIS
from kverify.check.no_axis_properties import check_no_axis, criterion_431, theorem_431_axis
from kverify.configuration import Configuration
from kverify.geometry import pt
from kverify.models.no_axis import crit_4_3_1, no_axis_facts


def test_fmult_p11_verified_under_fsync():
    r = check_no_axis(NO_AXIS["na-fmult-p11-k1"], "fsync", max_states=200)
    assert r.outcome.name == "verified"
    assert r.statuses["termination (every fair run reaches a final configuration)"] == "holds"
    assert r.statuses["solvability preserved (Theorem 4.3.1 never holds)"] == "holds"
    assert r.statuses["plans are frame-invariant (rotation, reflection, scale)"] == "holds"
    assert r.statuses["Table 4.3 (AlgorithmNoAxis transitions)"] == "holds"


def test_negative_control_theorem_431_never_final():
    c = NO_AXIS["na-thm431-k1"]
    assert theorem_431_axis(c) is not None
    r = check_no_axis(c, symmetric_adversary=True, max_states=30)   # bounded: counts
    assert r.statuses["no final configuration is reached"] != "violated"
    assert r.statuses["configuration stays symmetric about the axis"] != "violated"
    assert r.statuses["a multiplicity point is created"] == "witnessed"
    assert r.outcome.name == "incomplete"                            # never "verified"


def test_budget_gives_incomplete_not_verified():
    r = check_no_axis(NO_AXIS["na-fmult-p11-k1"], "ssync", max_states=5)
    assert r.outcome.name == "incomplete"


def test_fast_criterion_agrees_with_the_classifier():
    rng = random.Random(7)
    Fs = [(pt(-4, 0), pt(4, 0)), (pt(-4, 0), pt(4, 0), pt(0, 0)),
          (pt(-4, 0), pt(4, 0), pt(0, 6)), (pt(2, 0), pt(-2, 0), pt(0, 2), pt(0, -2))]
    agree = hits = 0
    for F in Fs:
        for _ in range(25):
            pts = set()
            while len(pts) < 2:
                x, y = rng.randint(-3, 3), rng.randint(-3, 3)
                if pt(x, y) not in F:
                    pts.add(pt(x, y))
            R = list(pts)
            if rng.random() < 0.5:          # make it mirror-symmetric about the x-axis
                R = [R[0], pt(R[0].x, -R[0].y)] if R[0].y != 0 else R
            for k in (1, 2):
                c = Configuration(tuple(R), F, k)
                slow = crit_4_3_1(no_axis_facts(c)) is not None
                fast = criterion_431(c) is not None
                assert slow == fast, c
                agree += 1
                hits += slow
    assert agree == 200 and hits > 0


def test_solvability_prefilter_is_sound_and_not_vacuous():
    """not_unsolvable_431 True => the full verdict is not unsolvable (rational and algebraic
    robots, finite and infinite groups of F, k odd and even, n = km and n != km)."""
    from kverify.check.no_axis_properties import not_unsolvable_431
    from kverify.geometry import Point
    from kverify.models.no_axis import thesis_verdict
    from kverify.numbers import Q, sqrt

    rng = random.Random(11)
    s2 = sqrt(Q(2))
    Fs = [(pt(-4, 0), pt(4, 0)), (pt(-4, 0), pt(4, 0), pt(0, 0)), (pt(0, 0),),
          (pt(-4, 0), pt(5, 0), pt(0, 6)), (pt(2, 0), pt(-2, 0), pt(0, 2), pt(0, -2))]
    skipped = unsolvable = fallbacks = 0
    for F in Fs:
        for _ in range(20):
            n = len(F) * rng.choice((1, 1, 2))
            R: list = []
            while len(R) < n:
                x = rng.randint(-3, 3) + (s2 if rng.random() < 0.3 else 0)
                p = Point(Q(x) if isinstance(x, int) else x, Q(rng.randint(-3, 3)))
                if p not in F and p not in R:
                    R.append(p)
            if rng.random() < 0.5 and R[0].y != 0 and n >= 2:   # mirror about the x-axis
                mirror = Point(R[0].x, -R[0].y)
                if mirror not in R and mirror not in F:
                    R[1] = mirror
            for k in {n // len(F), 1}:
                c = Configuration(tuple(R), F, k)
                v = thesis_verdict(c).verdict
                if not_unsolvable_431(c):
                    skipped += 1
                    assert v != "unsolvable", c
                else:
                    fallbacks += 1
                unsolvable += v == "unsolvable"
    assert skipped > 50 and fallbacks > 5 and unsolvable > 0


def _summary(r):
    return (r.outcome.name, r.states, r.max_depth, dict(r.statuses),
            sorted(c.property for c in r.counterexamples))


def test_fast_and_old_solvability_paths_give_the_same_results():
    """The prefilter changes no decision: the same outcome, state count, depth, statuses and
    counterexamples with and without it (delta = 1; na-sb-p1-k1 starts symmetric, so the
    full verdict is computed there; bounded by state counts)."""
    from kverify.numbers import Q

    for key, sched, ms in (("na-fmult-p11-k1", "fsync", 200), ("na-fasym-p6-k1", "async", 200),
                           ("na-sb-p1-k1", "fsync", 12)):
        new = check_no_axis(NO_AXIS[key], sched, delta=Q(1), max_states=ms)
        old = check_no_axis(NO_AXIS[key], sched, delta=Q(1), max_states=ms,
                            fast=False)
        assert _summary(new) == _summary(old), key
        assert new.statuses["solvability preserved"] in ("holds", "unknown")


def test_cmp_sqrt_without_radicals_agrees_with_the_radical_form():
    from kverify.check.no_axis_properties import _cmp_sqrt, _cmp_sqrt_radicals
    from kverify.numbers import Q, sqrt

    rng = random.Random(3)
    seen = set()
    for _ in range(300):
        d = Q(rng.choice((1, 1, 2)), rng.choice((1, 10)))
        y2 = Q(rng.randint(0, 30), rng.choice((1, 4)))
        if rng.random() < 0.3:
            y2 = y2 + sqrt(Q(rng.randint(2, 7)))
        x2 = rng.choice((y2 + Q(rng.randint(-5, 40), 4),
                         (sqrt(y2) + d) * (sqrt(y2) + d)))      # the equality case
        if rng.random() < 0.2:
            x2 = x2 + sqrt(Q(3))
        if x2 < 0:
            continue
        a, b = _cmp_sqrt(x2, y2, d), _cmp_sqrt_radicals(x2, y2, d)
        assert a == b, (x2, y2, d)
        seen.add(a)
    assert seen == {-1, 0, 1}


@pytest.mark.parametrize("key,sched,delta,n", [("na-sb-p1-k1", "fsync", "1/10", 25),
                                               ("na-sb-p2-k1", "ssync", "8", 60),
                                               ("na-fchir-p8-k1", "fsync", "1", 50),
                                               ("na-fchir-p8-k1", "ssync", "1/10", 20),
                                               ("na-fasym-p6-k1", "fsync", "1", 20),
                                               ("na-frefl-p6-k1", "async", "1", 60),
                                               ("na-p9-centre-k1", "fsync", "1", 30),
                                               ("na-p5-k1", "fsync", "1", 40),
                                               ("na-fmult-p11-k1", "async", "1", 60)])
def test_legacy_no_axis_path_gives_the_same_results(monkeypatch, key, sched, delta, n):
    """KVERIFY_LEGACY=no-axis (the group of F computed on local coordinates) and the new path
    (the translated group of F): the same outcome, states, depth, statuses and
    counterexamples, on every phase path (A1 global, A1 per wedge, P9, MovetoLine P4/P5,
    SymmetryBreaking) and every scheduler."""
    from kverify.numbers import parse_number

    def run():
        r = check_no_axis(NO_AXIS[key], sched, delta=parse_number(delta), max_states=n)
        return (r.outcome.name, r.states, r.max_depth, dict(r.statuses),
                sorted((c.property, c.length) for c in r.counterexamples))

    new = run()
    monkeypatch.setenv("KVERIFY_LEGACY", "no-axis")
    old = run()
    assert old == new
