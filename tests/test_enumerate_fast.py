"""The fast classification path of exhaustive runs (issue 17) gives exactly the old records.

``KVERIFY_LEGACY=classify`` selects the old path (one ``classify_all`` per y-axis placement on
an exactly turned copy). Every record, the disagreement records included, must be identical.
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
from kverify.models.one_axis import one_axis_facts


def _records(spec: dict, legacy: bool, monkeypatch) -> list[dict]:
    if legacy:
        monkeypatch.setenv("KVERIFY_LEGACY", "classify")
    else:
        monkeypatch.delenv("KVERIFY_LEGACY", raising=False)
    pl = plan(spec, 16)
    return [r for i, c in enumerate(pl["chunks"]) for r in run_chunk(spec, i, c)["records"]]


@pytest.mark.parametrize("args", [
    ("square", 4, 2, 2, 1, {}),                        # the benchmark instance of issue 17
    ("square", 3, 2, 1, 3, {}),                        # 12 disagreements: the fallback
    ("square", 3, 3, 1, 2, {}),
    ("square", 3, 2, 2, 2, {"allow_on_fixed": True}),
    ("square", 3, 2, 2, 1, {"models": ["one-axis", "no-axis"]}),
    ("triangular", 3, 2, 1, 1, {}),                    # Q(sqrt 3): the similar-copy branch
])
def test_fast_records_equal_old(args, monkeypatch):
    lat, s, n, m, k, extra = args
    spec = make_spec(lat, s, n, m, k, **extra)
    new = _records(spec, False, monkeypatch)
    old = _records(spec, True, monkeypatch)
    assert len(new) == len(old) > 0
    assert json.dumps(new, sort_keys=True) == json.dumps(old, sort_keys=True)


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
