"""The fast classification paths of exhaustive runs (issue 17) give exactly the old records.

``KVERIFY_LEGACY=classify`` selects the old path (one ``classify_all`` per y-axis placement on
an exactly turned copy), ``KVERIFY_LEGACY=keyed`` the first pass (``work._classify_fast``); the
default is the keyed path (``kverify.enumerate.keyed``: summaries memoized on integer keys).
Every record, the disagreement records included, must be identical.
"""

from __future__ import annotations

import json
import os

import pytest

from kverify.configuration import Configuration
from kverify.classify.obstruction import y_axis_group
from kverify.enumerate.orderly import Spec, leaves
from kverify.enumerate.lattice import SQUARE
from kverify.enumerate.convert import to_configuration
from kverify.enumerate.orient import _rotate_up, similar_up, axis_facts, lattice_axis_directions
from kverify.enumerate.execution import run
from kverify.enumerate.work import make_spec, plan, run_chunk
from kverify.enumerate import keyed
from kverify.enumerate.keyed import class_key, clear_memos
from kverify.enumerate.orderly import automorphisms
from kverify.models.one_axis import one_axis_facts


def _records(spec: dict, legacy: bool | str, monkeypatch, cold: bool = False) -> list[dict]:
    if legacy:
        monkeypatch.setenv("KVERIFY_LEGACY", "classify" if legacy is True else legacy)
    else:
        monkeypatch.delenv("KVERIFY_LEGACY", raising=False)
    if cold:
        clear_memos()
    pl = plan(spec, 16)
    return [r for i, c in enumerate(pl["chunks"]) for r in run_chunk(spec, i, c)["records"]]


@pytest.mark.parametrize("args", [
    ("square", 4, 2, 2, 1, {}),                        # the benchmark instance of issue 17
    ("square", 3, 2, 1, 3, {}),                        # 12 disagreements: the fallback
    ("square", 3, 3, 1, 2, {}),
    ("square", 3, 2, 2, 2, {"allow_on_fixed": True}),
    ("square", 3, 2, 2, 1, {"models": ["one-axis", "no-axis"]}),
    ("square", 4, 2, 2, 1, {"orientations": False}),      # --as-placed: y-axis models as placed
    ("square", 3, 2, 2, 2, {"models": ["fat-one-axis", "opaque-zero-lights"]}),
    ("square", 3, 2, 2, 1, {"mode": "grid", "symmetric_only": True}),
    ("square", 3, 0, 2, 1, {}),                        # no robots
    ("triangular", 3, 2, 1, 1, {}),                    # Q(sqrt 3): the similar-copy branch
])
def test_fast_records_equal_old(args, monkeypatch):
    lat, s, n, m, k, extra = args
    spec = make_spec(lat, s, n, m, k, **extra)
    new = _records(spec, False, monkeypatch, cold=True)     # every key computed once
    warm = _records(spec, False, monkeypatch)               # every key a memo hit
    first = _records(spec, "keyed", monkeypatch)            # the first pass of issue 17
    old = _records(spec, True, monkeypatch)
    assert len(new) == len(old) > 0
    text = json.dumps(old, sort_keys=True)
    for got in (new, warm, first):
        if json.dumps(got, sort_keys=True) != text:   # the first differing record, not a
            bad = next(i for i, (a, b) in enumerate(zip(got, old)) if a != b)   # 1 MB diff
            assert (bad, got[bad]) == (bad, old[bad])


def test_fallback_keeps_disagreement_records(monkeypatch):
    spec = make_spec("square", 3, 2, 1, 3)
    new = _records(spec, False, monkeypatch)
    bad = [r for r in new if r.get("disagree")]
    assert sum(len(r["disagree"]) for r in bad) == 12
    assert all("config" in d and "result" in d for r in bad for d in r["disagree"])


def test_runner_output_files_identical(tmp_path, monkeypatch):
    out = {}
    for name, legacy in (("new", False), ("old", True)):
        if legacy:
            monkeypatch.setenv("KVERIFY_LEGACY", "classify")
        else:
            monkeypatch.delenv("KVERIFY_LEGACY", raising=False)
        d = tmp_path / name
        s = run(make_spec("square", 3, 2, 1, 3), str(d), progress=False)
        files = sorted(os.listdir(d / "counterexamples"))
        out[name] = ((d / "classes.jsonl").read_text(), s["classes"], s["disagreements"],
                     [(f, (d / "counterexamples" / f).read_text().replace(str(d), "OUT")
                       .replace(os.path.relpath(d), "OUT")) for f in files])
    assert out["new"] == out["old"]


def test_axis_facts_match_the_turned_copies():
    """The integer facts equal one_axis_facts / y_axis_group on the exact and similar copies."""
    sp = Spec(SQUARE, 4, 2, 2)
    checked = 0
    for x in list(leaves(sp))[::5]:
        c, dirs = lattice_axis_directions(x, sp, 1)
        assert c == to_configuration(x, sp, 1)
        for name, d in dirs:
            fa, g = axis_facts(c, d)
            copies = [similar_up(c, d)]
            if name != "generic":
                copies.append(_rotate_up(c, d))
            for cc in copies:
                ref = one_axis_facts(cc)
                assert (fa.cls, fa.fy, fa.ry) == (ref.cls, ref.fy, ref.ry)
                yg = y_axis_group(cc)
                assert [(e.perm, e.reflection) for e in g.elements] == \
                    [(e.perm, e.reflection) for e in yg.elements]
            checked += 1
    assert checked > 100


def test_axis_facts_declines_irrational_points():
    from kverify.geometry import Point
    from kverify.numbers import Q, sqrt

    c = Configuration(robots=(Point(sqrt(Q(2)), Q(0)),), fixed=(Point(Q(0), Q(0)),), k=1)
    assert axis_facts(c, Point(Q(0), Q(1))) is None


def _engine_key(c: Configuration, k: int) -> tuple:
    """:func:`kverify.enumerate.keyed.plain_key` computed by the exact symmetry engine."""
    from kverify.classify.core import Context, _found_key
    from kverify.models import fat

    ctx = Context(c)
    na = ctx.no_axis()
    lp = None if na.l_prime is None else tuple(sorted((li.fixed_on, li.robots_on)
                                                      for li in na.l_prime))
    lines = tuple(sorted((li.fixed_on, li.robots_on) for li in na.config_lines))
    return (c.n, c.m, k, na.cls, na.f_order, na.f_rotation_order, lp, lines,
            _found_key(c, ctx.group("aut"))[3], tuple(fat.preconditions(c)))


@pytest.mark.parametrize("args", [
    ("square", 4, 2, 2, 1, {}),
    ("square", 3, 3, 1, 2, {}),
    ("square", 3, 2, 2, 2, {"allow_on_fixed": True}),
    ("square", 3, 2, 3, 1, {}),
    ("square", 4, 1, 3, 1, {}),
])
def test_integer_keys_equal_the_exact_engine(args):
    """The key of every class, from lattice maps with integers, is the one the exact engine
    (configuration_group, fixed_group, no_axis_facts, aut_group) gives: the keyed memo can
    only reuse summaries of classes whose verdict inputs are equal."""
    lat, s, n, m, k, extra = args
    clear_memos()
    sp = Spec(SQUARE, s, n, m, allow_on_fixed=extra.get("allow_on_fixed", False))
    seen = 0
    for x in leaves(sp):
        auts = automorphisms(x, sp)
        if auts is None:
            continue
        c = to_configuration(x, sp, k)
        assert class_key(sp, x, k, auts) == _engine_key(c, k), x
        seen += 1
    assert seen > 20


def test_directions_memo_equals_lattice_axis_directions():
    sp = Spec(SQUARE, 4, 2, 2)
    clear_memos()
    for x in leaves(sp):
        auts = automorphisms(x, sp)
        cells = keyed._Cells(x, sp.s)
        ff = keyed._fixed_facts(sp, x, cells)
        got = keyed._directions(sp, x, auts, ff)
        _, ref = lattice_axis_directions(x, sp, 1)
        assert [name for name, _ in got] == [name for name, _ in ref]
        for (_, (dx, dy)), (_, d) in zip(got, ref):
            assert dx * d.y == dy * d.x and dx * d.x + dy * d.y > 0      # same direction


def test_keyed_memo_is_used_and_keyed_by_model_set(monkeypatch):
    """771 classes share 39 keys of the six models without an axis; another model set is
    another key (never a summary of other models)."""
    spec = make_spec("square", 4, 2, 2, 1)
    _records(spec, False, monkeypatch, cold=True)
    plain = [key for key in keyed._PLAIN_MEMO]
    assert len(plain) == 39
    assert len(keyed._AXIS_MEMO) < 100
    sub = make_spec("square", 4, 2, 2, 1, models=["no-axis", "one-axis"])
    recs = _records(sub, False, monkeypatch)
    assert all(set(r["models"]) == {"no-axis", "one-axis"} for r in recs)
    assert len(keyed._PLAIN_MEMO) > len(plain)


def test_aggregator_counts_equal_nested_counting(monkeypatch):
    """The flat counts of ``summary.Aggregator`` give the nested tables that counting result by
    result (the code before issue 17's third pass) gives, disagreements included."""
    from kverify.enumerate.summary import Aggregator

    recs = _records(make_spec("square", 3, 2, 1, 3), False, monkeypatch)
    recs.append({"aut": None, "models": {"x": [{"class": None, "verdict": "open",
                                                "agree": None}]}})
    by_model: dict = {}
    agreement: dict = {}
    bad = 0
    agg = Aggregator()
    for rec in recs:
        agg.add(rec)
        for model, entries in rec["models"].items():
            for res in entries:
                cell = by_model.setdefault(model, {}).setdefault(str(res.get("class")), {})
                cell[str(res["verdict"])] = cell.get(str(res["verdict"]), 0) + 1
                tag = {True: "agree", False: "disagree"}.get(res.get("agree"), "unknown")
                agreement.setdefault(model, {"agree": 0, "disagree": 0, "unknown": 0})[tag] += 1
                bad += res.get("agree") is False
    assert agg.by_model == by_model and agg.agreement == agreement
    assert agg.disagreements == bad == 12
    out = agg.result(make_spec("square", 3, 2, 1, 3), len(recs))
    assert out["by_aut"]["infinite"] == 1 and out["agreement"]["x"]["unknown"] == 1
