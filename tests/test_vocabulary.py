"""The thesis's word lists are types owned by their layers, and behave as their strings."""

from __future__ import annotations

import json
import pickle

import pytest

from kverify import strategies as S
from kverify.check.outcome import OUTCOME_NAMES, Incomplete, OutcomeName, Status, Verified
from kverify.configuration import REGIMES, Configuration, Regime
from kverify.geometry import pt
from kverify.models.fat import FAT_CLASSES, FatClass
from kverify.models.keys import VERDICTS, ThesisVerdict, Verdict
from kverify.proofs.outcomes import CLAIM_STATUSES, PROOF_OUTCOMES, of_check
from kverify.proofs.run_claims import STATUSES
from kverify.symmetry.notions import NO_AXIS_CLASSES, NoAxisClass, f_partition
from kverify.symmetry.one_axis_frame import ONE_AXIS_CLASSES, OneAxisClass, one_axis_class
from kverify.vocabulary import Term

LISTS = [
    (ONE_AXIS_CLASSES, ("I1", "I2", "I3", "I4", "I5")),
    (NO_AXIS_CLASSES, ("FASYM", "FREFL", "FCHIR", "FMULT")),
    (FAT_CLASSES, ("J1", "J2", "J3")),
    (REGIMES, ("n=km", "n>km", "n<km")),
    (VERDICTS, ("solvable", "unsolvable", "open")),
    (OUTCOME_NAMES, ("verified", "counterexample", "incomplete")),
    (PROOF_OUTCOMES, ("pass", "fail", "incomplete", "gap")),
    (CLAIM_STATUSES, ("verified", "refuted", "reading-dependent", "gap", "unchecked",
                      "not-checkable")),
]


@pytest.mark.parametrize("terms, words", LISTS, ids=[w[0] for _, w in LISTS])
def test_lists_are_their_words(terms, words):
    assert terms == words and all(isinstance(t, Term) for t in terms)
    assert json.dumps(list(terms)) == json.dumps(list(words))
    assert repr(terms) == repr(words) and str(list(terms)) == str(list(words))
    assert {w: i for i, w in enumerate(words)}[terms[0]] == 0 and hash(terms[-1]) == hash(words[-1])
    assert pickle.loads(pickle.dumps(terms)) == terms


def test_each_list_has_one_place():
    assert S.ONE_AXIS_CLASSES is ONE_AXIS_CLASSES and S.REGIMES is REGIMES
    assert STATUSES is CLAIM_STATUSES


def test_the_functions_return_the_types():
    F = (pt(-2, 0), pt(2, 0))
    c = Configuration(robots=(pt(-1, 1), pt(1, 1)), fixed=F, k=1)
    assert one_axis_class(c) is OneAxisClass.I4 and c.regime is Regime.EXACT
    assert f_partition(c) is NoAxisClass.FMULT          # two points: two lines of symmetry
    v = ThesisVerdict("one-axis", "I4", "open", (), "")
    assert v.verdict is Verdict.OPEN and FatClass("J2") is FatClass.J2
    with pytest.raises(ValueError):
        ThesisVerdict("one-axis", "I4", "maybe", (), "")


def test_outcomes():
    assert Verified({}).name is OutcomeName.VERIFIED and Incomplete("timeout", 1).name == "incomplete"
    assert Status.HOLDS == "holds" and of_check("verified") == "pass"
    assert of_check("counterexample") == "fail" and of_check("anything") == "incomplete"
