"""The degree test of ``kverify.engine.exact.compact`` by a quadratic identity in the tower ring
(``kverify.numbers.tower.quadratic_relation``, issue 14) against the minimal polynomial
(``KVERIFY_LEGACY=compact-degree``): equal values always, the same normal form for every
quadratic or rational number the identity finds, no identity claimed that the exact product
does not verify, and on the Chapter 5 instances the same verdicts and state counts."""

from __future__ import annotations

import random

import pytest

from kverify.numbers import Alg, Q, sign, sqrt, to_str
from kverify.numbers import tower
from kverify.numbers.tower import element_of, quadratic_relation


def _compact(x, monkeypatch, old: bool):
    from kverify.engine.exact import compact

    if old:
        monkeypatch.setenv("KVERIFY_LEGACY", "compact-degree")
    else:
        monkeypatch.delenv("KVERIFY_LEGACY", raising=False)
    return compact(x)


def _fresh(x):
    """An equal expression with no cached minimal polynomial or tower element."""
    from kverify.engine.exact import decode, encode

    return decode(encode(x), checked=False)


def _random_number(rng: random.Random):
    """A nested radical over a few square roots, sometimes of degree <= 2 in disguise."""
    r2, r3, r5 = sqrt(Q(2)), sqrt(Q(3)), sqrt(Q(5))
    s = sqrt(3 + 2 * r2)                          # = 1 + sqrt 2
    t = sqrt(7 + 4 * r3)                          # = 2 + sqrt 3
    atoms = [r2, r3, r5, s, t, sqrt(r2 + 2), sqrt(5 + r3)]
    x = Q(rng.randint(-3, 3))
    for _ in range(rng.randint(2, 4)):
        a = rng.choice(atoms)
        c = Q(rng.randint(-4, 4), rng.randint(1, 3))
        x = x * a + c if rng.random() < 0.4 else x + c * a
    if rng.random() < 0.5:                        # cancel to a quadratic: x - (x - q)
        q = rng.choice([r2, r3, 1 + r2, Q(3, 2)])
        x = (x + q) - x + (x - x) * s
    return x


def test_relation_path_matches_minimal_polynomial_on_random_radicals(monkeypatch):
    rng = random.Random(1)
    found = agree = wrapped = 0
    for _ in range(160):
        x = _random_number(rng)
        if not isinstance(x, Alg) or x._size < 6:
            continue
        new = _compact(_fresh(x), monkeypatch, old=False)
        old = _compact(_fresh(x), monkeypatch, old=True)
        assert sign(new - x) == 0 and sign(old - x) == 0
        if not isinstance(new, Alg) or new.op == "q2":
            found += 1
            assert to_str(new) == to_str(old)     # the same normal form as the minimal polynomial's
            agree += 1
        else:
            wrapped += 1
            assert new.op == "qq"
    assert found >= 20 and wrapped >= 20, (found, wrapped)
    assert agree == found


def test_quadratic_relation_is_exact_and_the_filter_never_hides_one():
    r2, r3 = sqrt(Q(2)), sqrt(Q(3))
    s = sqrt(3 + 2 * r2)                          # 1 + sqrt 2, denested in the ring
    cases = [(2 * s - r2, (Q(4), Q(-2))),         # 2 + sqrt 2: x^2 = 4x - 2
             (s * s - 2 * r2, (Q(3), Q(0))),      # the constant 3
             ((r3 + 1) * (r3 + 1) / 2, (Q(4), Q(-1)))]    # 2 + sqrt 3
    for x, want in cases:
        e = element_of(x)
        assert e is not None
        assert quadratic_relation(e) == want
    before = tower.STATS["no-relation-mod-p"]
    for x in (r2 + r3, sqrt(r2 + 2) + r3, sqrt(5 + r3) * r2 - sqrt(r2 + 2)):
        e = element_of(x)
        assert e is not None and quadratic_relation(e) is None
    assert tower.STATS["no-relation-mod-p"] == before + 3     # ruled out by the filter


def test_dependent_generators_stay_canonical_with_equal_value(monkeypatch):
    """sqrt(2 + sqrt 3) = (sqrt 6 + sqrt 2) / 2: the generators sqrt(2 + sqrt 3) and sqrt 6
    have values in one field, the ring is not a field, and sqrt(2 + sqrt 3) - sqrt(6)/2
    (= sqrt(2)/2) has no quadratic identity in it. The relation path keeps an equal canonical
    node; the minimal polynomial finds the normal form."""
    x = (sqrt(2 + sqrt(Q(3))) * 3 - sqrt(Q(6)) * Q(3, 2)) / 3
    x = (x * sqrt(Q(7)) + 1) / sqrt(Q(7)) - 1 / sqrt(Q(7))
    e = element_of(_fresh(x))
    assert e is not None and len(e) == 2 and quadratic_relation(e) is None
    new = _compact(_fresh(x), monkeypatch, old=False)
    old = _compact(_fresh(x), monkeypatch, old=True)
    assert isinstance(new, Alg) and new.op == "qq"
    assert to_str(old) == "sqrt(2)/2"
    assert sign(new - old) == 0


@pytest.mark.parametrize("key,sched,readings,n", [
    ("o2-fixed-outside", "fsync", "repair-seen", 80),
    ("o1-fasym-outside", "fsync", "default", 24),
])
def test_compact_by_relation_keeps_verdicts_and_state_counts(monkeypatch, key, sched, readings, n):
    """Same outcome, state count and property statuses with the minimal-polynomial path, on
    explorations bounded by states that both finish; the relation path was used."""
    from kverify.check import Options, check
    from kverify.proofs.chapter5 import Instance5, chapter5_model

    def once():
        r = check(chapter5_model(Instance5(key, sched, readings)),
                  Options(max_states=n, max_depth=3, symmetry=True, stop_on_first=False))
        return r.outcome.name, r.states, dict(r.statuses)

    before = tower.STATS["no-relation-mod-p"] + tower.STATS["relation"]
    monkeypatch.delenv("KVERIFY_LEGACY", raising=False)
    new = once()
    used = tower.STATS["no-relation-mod-p"] + tower.STATS["relation"] - before
    monkeypatch.setenv("KVERIFY_LEGACY", "compact-degree")
    old = once()
    assert new == old
    if key == "o2-fixed-outside":
        assert used > 0
