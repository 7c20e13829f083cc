"""Thesis vocabulary as types: the base of kverify's word lists (issue 19).

Each layer owns the words it defines, as an enumeration derived from :class:`Term`:

* :class:`kverify.symmetry.one_axis_frame.OneAxisClass` -- ``I1`` .. ``I5`` (Section 3.2);
* :class:`kverify.symmetry.notions.NoAxisClass` -- ``FASYM FREFL FCHIR FMULT`` (Section 4.2.2);
* :class:`kverify.models.fat.FatClass` -- ``J1`` .. ``J3`` (Section 6.2);
* :class:`kverify.models.keys.Verdict` -- ``solvable unsolvable open``;
* :class:`kverify.check.outcome.OutcomeName` and :class:`kverify.check.outcome.Status` -- a
  model-checking run's outcome and a property's status;
* :class:`kverify.proofs.outcomes.ProofOutcome` -- a claim check's ``pass fail incomplete``.

A :class:`Term` is a :class:`enum.StrEnum`: its members are ``str``, so they compare and hash
equal to their strings, format and serialise to JSON as them (output is byte-identical to the
bare strings they replace), and their ``repr`` is the string's too, so messages and listings
read as before.

Layer 0: imports nothing from kverify.

Examples
--------
>>> class Colour(Term):
...     RED = "red"
>>> Colour.RED == "red", repr(Colour.RED), f"{Colour.RED}", Colour("red") is Colour.RED
(True, "'red'", 'red', True)
>>> import json; json.dumps({Colour.RED: [Colour.RED]})
'{"red": ["red"]}'
"""

from __future__ import annotations

from enum import StrEnum

__all__ = ["Term"]


class Term(StrEnum):
    """A word of the vocabulary: a ``str`` enumeration whose ``repr`` is its string's."""

    def __repr__(self) -> str:
        return repr(self.value)
