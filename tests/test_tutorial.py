"""docs/tutorial.md: every command in it runs, in an empty folder outside the repository, and
prints what the tutorial shows (run times aside)."""

from __future__ import annotations

import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "docs"))
import build_tutorial  # noqa: E402

sys.path.pop(0)


def test_normalise_masks_only_times():
    assert build_tutorial.normalise("time: 0.191 s\nr0=3.276") == "time: <T>\nr0=3.276"


def test_tutorial_commands_print_what_it_shows(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    text = open(build_tutorial.TUTORIAL, encoding="utf-8").read()
    for cmd in ("kverify show", "kverify symmetry", "kverify classify", "kverify plot",
                "kverify simulate", "kverify replay", "kverify check", "kverify search",
                "python notebook.py"):
        assert f"$ {cmd}" in text, cmd
    diffs = build_tutorial.check()
    assert not diffs, "\n\n".join(f"$ {c}\n--- tutorial\n{r}\n--- now\n{a}"
                                  for c, r, a in diffs[:3])
