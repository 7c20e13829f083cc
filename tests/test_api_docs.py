"""The API reference in docs/api/ is generated from the docstrings and matches them."""

from __future__ import annotations

import filecmp
import os
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def test_api_reference_is_up_to_date(tmp_path):
    pytest.importorskip("pdoc")
    sys.path.insert(0, os.path.join(ROOT, "docs"))
    try:
        import build_api
    finally:
        sys.path.pop(0)
    files = build_api.build(str(tmp_path))
    committed = sorted(os.path.relpath(os.path.join(d, f), os.path.join(ROOT, "docs", "api"))
                       for d, _, fs in os.walk(os.path.join(ROOT, "docs", "api")) for f in fs)
    assert files == committed
    # the page of the API module itself must be current (other pages follow their modules'
    # docstrings, which other branches edit: regenerate after merging, python docs/build_api.py)
    f = os.path.join("kverify", "api.html")
    assert filecmp.cmp(os.path.join(tmp_path, f), os.path.join(ROOT, "docs", "api", f),
                       shallow=False), "regenerate with python docs/build_api.py"
    page = open(os.path.join(tmp_path, "kverify", "api.html"), encoding="utf-8").read()
    for name in ("load", "config", "classify", "symmetry", "simulate", "check", "plot"):
        assert f'id="{name}"' in page
