"""The reference instance i4-k1 through every checker pass: each old path (the legacy switches
check3-check7, kverify.numbers.legacy) and the current one give the same results. The
comparisons particular to a pass stay in tests/test_check_<n>_pass.py."""

import pytest

from kverify.check.instances import REFERENCE

PASSES = [("check3", "length"), ("check4", "cycle"), ("check5", "path"), ("check6", "path"),
          ("check7", "path"), ("check8", "path")]
"""(legacy switch, how much of a counterexample the pass's comparison reads)."""


@pytest.mark.parametrize("switch,detail", PASSES)
def test_i4_async_both_runs_same_as_before(legacy_pair, switch, detail):
    old, new = legacy_pair(switch, REFERENCE["i4-k1"], "one-axis", "async", detail=detail)
    assert old == new
    assert new[:3] == ("verified", 3270, 6461)


@pytest.mark.parametrize("scheduler", ["fsync", "ssync"])
@pytest.mark.parametrize("switch,detail", PASSES)
def test_i4_rounds_same_as_before(legacy_pair, switch, detail, scheduler):
    old, new = legacy_pair(switch, REFERENCE["i4-k1"], "one-axis", scheduler, detail=detail)
    assert old == new
    assert new[1:3] == {"fsync": (169, 315), "ssync": (276, 529)}[scheduler]
