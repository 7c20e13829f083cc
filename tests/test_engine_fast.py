"""Canonical-value nodes and the polynomial sign memo (issue 17) change no result.

``KVERIFY_LEGACY=engine`` selects the old path (no canonical nodes, no memo); every trace and
every sign must be the same.
"""

from __future__ import annotations

import json
import pickle
import random

from kverify.cli._common import load_config
from kverify.engine import simulate
from kverify.engine.exact import compact, dag_size, encode, expr_size
from kverify.numbers import Q, sign, sqrt, to_str
from kverify.numbers import polymemo
from kverify.numbers.algebraic import Alg, _decide_sign, canonical

FIG = "examples/thesis/fig3.18A.json"


def _run(monkeypatch, legacy: bool | str, events: int, seed: int = 1):
    if legacy:
        monkeypatch.setenv("KVERIFY_LEGACY", "engine" if legacy is True else legacy)
    else:
        monkeypatch.delenv("KVERIFY_LEGACY", raising=False)
    return simulate(load_config(FIG), "one-axis", scheduler="async", seed=seed,
                    max_events=events)


def _positions(trace: dict) -> list:
    from kverify.engine.exact import decode

    return [tuple(decode(c) for c in ev["pos"]) for ev in trace["events"] if "pos" in ev]


def test_fig318_trace_identical_to_the_old_path(monkeypatch):
    """Beyond event 140 the old path has coordinates of thousands of (tree) nodes. Canonical
    nodes and the sign memo change no byte of the trace; hash-consing equal canonical values
    (issue 14, seventh pass; ``KVERIFY_LEGACY=intern`` turns it off) may print an equal
    coordinate as the earlier node's expression, so that run is compared by exact value."""
    new = _run(monkeypatch, "intern", 160)
    old = _run(monkeypatch, True, 160)
    assert json.dumps(new.trace, sort_keys=True) == json.dumps(old.trace, sort_keys=True)
    assert max(old.sizes) > 1000 and max(new.sizes) < 50
    shared = _run(monkeypatch, False, 160)
    a, b = _positions(shared.trace), _positions(old.trace)
    assert len(a) == len(b) > 0
    assert all(sign(x - y) == 0 for pa, pb in zip(a, b) for x, y in zip(pa, pb))
    assert [e["kind"] for e in shared.trace["events"]] == [e["kind"] for e in old.trace["events"]]


def test_summary_reports_size_and_degree(monkeypatch):
    r = _run(monkeypatch, False, 100)
    s = r.summary()
    assert s["max_dag_size"] > 1                     # was always 1 without --measure
    big = s["largest_coordinate"]
    assert big["degree"] >= 4 and big["expression_size"] >= big["dag_size"] >= 1


def test_canonical_node_keeps_value_print_pickle_and_encoding():
    x = sqrt(sqrt(Q(2)) + sqrt(Q(3)) + 1) * sqrt(Q(5)) - Q(1, 3)
    c = canonical(x)
    assert c.op == "qq" and dag_size(c) == 1 and expr_size(c) == expr_size(x)
    assert sign(c - x) == 0 and c == x and hash(c) == hash(x)
    assert to_str(c) == to_str(x) and encode(c) == encode(x)
    back = pickle.loads(pickle.dumps(c))
    assert back.op == "qq" and sign(back - x) == 0
    y = c * c - 2 * c + sqrt(Q(7))
    assert sign(y - (x * x - 2 * x + sqrt(Q(7)))) == 0
    assert encode(y) == encode(x * x - 2 * x + sqrt(Q(7)))


def test_compact_wraps_high_degree_and_keeps_quadratics(monkeypatch):
    monkeypatch.delenv("KVERIFY_LEGACY", raising=False)
    quad = sqrt(3 + 2 * sqrt(Q(2))) * (sqrt(Q(3)) + 1) - sqrt(Q(3)) * sqrt(3 + 2 * sqrt(Q(2)))
    assert compact(quad).op == "q2"
    deep = sqrt(sqrt(Q(2)) + 3) + sqrt(Q(3)) + sqrt(sqrt(Q(5)) + 1)
    got = compact(deep)
    assert got.op == "qq" and sign(got - deep) == 0
    monkeypatch.setenv("KVERIFY_LEGACY", "engine")
    assert compact(deep) is deep


def test_polymemo_identity_is_a_proof_and_memo_keeps_signs():
    p = canonical(sqrt(sqrt(Q(2)) + 2))
    q = canonical(sqrt(sqrt(Q(3)) + 5))
    me = canonical(sqrt(Q(11)) + sqrt(sqrt(Q(7)) + 1))
    zero = (3 * (p - me)) * (3 * (p - me)) - 9 * (p * p - 2 * p * me + me * me)
    assert polymemo.memo_sign(zero)[0] == 0
    rng = random.Random(5)
    for _ in range(60):
        s = Q(rng.randint(1, 9), rng.randint(1, 9)) * rng.choice([1, -1])
        t = Q(rng.randint(-9, 9), rng.randint(1, 9))
        e = s * ((p - t) * (p - t) + q * me - Q(rng.randint(-30, 30), 7))
        expect = _decide_sign(e)
        got, token = polymemo.memo_sign(e)
        if got is None:
            polymemo.remember(token, expect)
            got = polymemo.memo_sign(e)[0]
        assert got == expect == sign(e)


def test_polymemo_scaled_copies_share_one_entry():
    p = canonical(sqrt(sqrt(Q(2)) + 2))
    base = p * p - p - 1
    s0, token = polymemo.memo_sign(base)
    if s0 is None:
        polymemo.remember(token, _decide_sign(base))
    for k in (Q(2), Q(-3, 5), Q(7, 2)):
        got, _ = polymemo.memo_sign(k * base)
        assert got == sign(k) * _decide_sign(base)


def test_polymemo_refuses_large_expansions():
    e: object = Q(1)
    for i in range(10):            # 2^10 monomials in 20 distinct atoms
        e = e * (canonical(sqrt(sqrt(Q(i + 2)) + 1)) + canonical(sqrt(sqrt(Q(i + 2)) + 3)))
    assert isinstance(e, Alg) and polymemo.expand(e) is None


def test_bounds_see_through_canonical_nodes():
    from kverify.numbers.bounds import height, radical_keys

    x = sqrt(sqrt(Q(2)) + 3) + sqrt(Q(5))
    c = canonical(x)
    assert height(c) == height(x) and radical_keys(c) == radical_keys(x)
    assert radical_keys(c * c + sqrt(Q(7))) == radical_keys(x * x + sqrt(Q(7)))
