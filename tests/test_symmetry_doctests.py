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
