"""Every limit is stated in the README (the Standards: "Every limit is stated in the README and
enforced in one place", kverify/limits.py)."""

import re
from pathlib import Path

import kverify.limits as limits

ROOT = Path(__file__).resolve().parent.parent


def test_every_limit_is_in_the_readme() -> None:
    names = [n for n in vars(limits) if re.fullmatch(r"MAX_[A-Z_]+", n)]
    assert len(names) >= 10
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    missing = [n for n in names if f"`{n}`" not in readme]
    assert not missing, f"limits not stated in README.md: {missing}"
