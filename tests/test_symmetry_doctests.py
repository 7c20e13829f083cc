"""The Examples sections of the symmetry modules run as doctests."""

from __future__ import annotations

import doctest
import importlib

import pytest

MODULES = ["group", "brute", "engine", "config_groups", "views", "canonical", "mec", "notions",
           "report"]


@pytest.mark.parametrize("name", MODULES)
def test_doctests(name):
    mod = importlib.import_module(f"kverify.symmetry.{name}")
    result = doctest.testmod(mod)
    assert result.failed == 0 and result.attempted > 0


def test_interpretation_entries_point_at_existing_symmetry_tests():
    """Every ``Test: tests/<symmetry file>::<name>`` in docs/interpretations.md exists."""
    import os
    import re

    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    text = open(os.path.join(root, "docs", "interpretations.md"), encoding="utf-8").read()
    refs = re.findall(r"tests/(test_(?:symmetry|views|canonical)\w*\.py)::(\w+)", text)
    assert refs
    for path, name in refs:
        source = open(os.path.join(root, "tests", path), encoding="utf-8").read()
        assert f"def {name}(" in source, f"{path}::{name}"
