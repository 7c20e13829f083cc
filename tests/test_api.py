"""The top-level API (kverify.load / config / classify / symmetry / simulate / check / plot)
and the results a notebook displays."""

from __future__ import annotations

import os

import kverify

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FIG = os.path.join(ROOT, "examples", "thesis", "fig3.15A.json")
SAT = os.path.join(ROOT, "counterexamples", "trace", "check-input-saturated-collinear.config.json")


def test_load_classify_symmetry():
    c = kverify.load(FIG)
    r = kverify.classify(c)
    from kverify.classify import classify_all

    assert dict(r) == classify_all(c)                     # the same contract, nothing added
    assert r["models"]["one-axis"]["verdict"] == "unsolvable"
    html = r._repr_html_()
    assert "<table" in html and "one-axis" in html and "3.6.1" in html
    assert r._repr_png_()[:4] == b"\x89PNG"
    g = kverify.symmetry(c)
    assert g.order == 2 and len(g.axes) == 1


def test_subpackages_stay_modules_and_are_callable():
    import kverify.classify as kc
    import kverify.symmetry as ks

    assert kc.classify_all is not None and ks.configuration_group is not None
    assert callable(kverify.classify) and callable(kverify.check) and callable(kverify.plot)
    one = kverify.classify(kverify.load(FIG), "one-axis")
    assert list(one["models"]) == ["one-axis"]


def test_config_from_coordinates_parses_safely():
    c = kverify.config([(0, 0), ("1/2", "sqrt(3)/2")], [(1, 0)], k=1)
    assert c.n == 2 and c.m == 1
    import pytest

    from kverify.errors import InputError

    with pytest.raises(InputError):
        kverify.config([("__import__('os')", 0)], [(1, 0)], k=1)


def test_simulate_and_check_display():
    c = kverify.load(SAT)
    run = kverify.simulate(c, "one-axis", scheduler="fsync", seed=0, max_events=200)
    assert run.events == run.result.events and "<table" in run._repr_html_()
    assert run._repr_png_()[:4] == b"\x89PNG"
    assert run.steps() and all("marks" in s for s in run.steps())
    chk = kverify.check(c, "one-axis-no-collision-avoidance", "async", depth=2)
    assert chk.outcome == "counterexample"
    assert "counterexample" in chk._repr_html_()
    t = chk.trace()
    assert t["check"]["kind"] == "transition" and chk._repr_png_()[:4] == b"\x89PNG"


def test_plot_picture_saves_pdf(tmp_path):
    pic = kverify.plot(kverify.load(FIG), symmetry=True, labels="thesis")
    out = pic.save(str(tmp_path / "f.pdf"))
    assert open(out, "rb").read(4) == b"%PDF" and pic._repr_png_()[:4] == b"\x89PNG"
