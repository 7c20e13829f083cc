"""docs/interpretations.md points at symmetry tests that exist (the symmetry modules' Examples
run as doctests with the rest of the package: ``--doctest-modules`` in pyproject.toml)."""

from __future__ import annotations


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
