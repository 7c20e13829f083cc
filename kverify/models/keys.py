"""The model keys of Tables 1.1 and 7.1 and the verdict record every model returns.

A model module (``one_axis``, ``no_axis``, ``opaque``, ``fat``) turns a configuration into a
:class:`ThesisVerdict`: what the thesis's results say (``solvable`` when an algorithm of the
thesis applies, ``unsolvable`` when an impossibility theorem applies, ``open`` otherwise), the
class, the theorem numbers, and a witness a reader can check.

Layer 3 (models/classify).

Examples
--------
>>> MODEL_KEYS[:3]
('one-axis', 'no-axis', 'opaque-complete')
>>> MODELS["fat-one-axis"].chapter
'Ch. 6'
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from ..vocabulary import Term

__all__ = ["MODEL_KEYS", "MODELS", "ModelInfo", "ThesisVerdict", "Verdict", "VERDICTS",
           "SYMMETRY_THEOREMS", "check_model_key"]


class Verdict(Term):
    """What the thesis's results say of a configuration in a model (see :class:`ThesisVerdict`)."""

    SOLVABLE = "solvable"
    """An algorithm of the thesis applies."""
    UNSOLVABLE = "unsolvable"
    """An impossibility theorem applies."""
    OPEN = "open"
    """Neither."""


VERDICTS: tuple[Verdict, ...] = tuple(Verdict)
"""``('solvable', 'unsolvable', 'open')``."""

SYMMETRY_THEOREMS = frozenset({"3.3.1", "3.6.1", "3.7.1", "3.7.2", "3.7.3", "3.7.4", "4.3.1",
                               "5.3.1", "5.4.2", "6.3.1"})
"""The symmetry-based impossibility results the obstruction check is compared with."""


@dataclass(frozen=True)
class ModelInfo:
    """One row of Tables 1.1 / 7.1."""

    key: str
    chapter: str
    title: str
    group: str  # 'y-reflection' (agreed y-axis) or 'automorphisms' (disoriented robots)
    fat: bool = False
    opaque: bool = False


MODELS: dict[str, ModelInfo] = {m.key: m for m in (
    ModelInfo("one-axis", "Ch. 3", "point robots, agreement on the y-axis", "y-reflection"),
    ModelInfo("no-axis", "Ch. 4", "point robots, completely disoriented", "automorphisms"),
    ModelInfo("opaque-complete", "Sec. 5.3", "opaque disoriented robots, fixed points always "
              "visible", "automorphisms", opaque=True),
    ModelInfo("opaque-zero", "Sec. 5.4", "opaque disoriented oblivious silent robots, zero "
              "knowledge of fixed points", "automorphisms", opaque=True),
    ModelInfo("opaque-zero-lights", "Sec. 5.4", "opaque disoriented robots with lights, zero "
              "knowledge of fixed points", "automorphisms", opaque=True),
    ModelInfo("fat-one-axis", "Ch. 6", "unit-disk robots, agreement on the y-axis",
              "y-reflection", fat=True),
    ModelInfo("fat-no-axis", "Table 7.1", "unit-disk robots, disoriented (unsolved)",
              "automorphisms", fat=True),
    ModelInfo("fat-opaque", "Table 7.1", "opaque unit-disk robots (unsolved)", "automorphisms",
              fat=True, opaque=True),
)}

MODEL_KEYS: tuple[str, ...] = tuple(MODELS)


def check_model_key(key: str) -> str:
    """Return ``key`` if it names a model, else raise ``InputError`` naming the choices."""
    if key not in MODELS:
        from ..errors import InputError

        raise InputError(None, "--model", f"unknown model {key!r}; choose from "
                         + ", ".join(MODEL_KEYS))
    return key


@dataclass(frozen=True)
class ThesisVerdict:
    """What the thesis's results say about one configuration in one model.

    Attributes
    ----------
    model : str
        The model key.
    cls : str or None
        The class (``I1``..``I5``, ``FASYM``.., ``J1``..``J3``).
    verdict : str
        ``solvable``, ``unsolvable`` or ``open``.
    theorems : tuple of str
        The theorem numbers the verdict rests on (``"3.3.1"``).
    reason : str
        One sentence a referee can follow.
    witness : dict
        JSON-ready evidence (axis, orbits, values of p and m_1, failed precondition, ...).
    symmetric : bool
        True when the verdict rests on a symmetry-based result (an impossibility theorem of
        :data:`SYMMETRY_THEOREMS`, or its complement through the matching algorithm theorem);
        only then is it compared with the obstruction check.
    """

    model: str
    cls: str | None
    verdict: str
    theorems: tuple[str, ...]
    reason: str
    witness: dict[str, Any] = field(default_factory=dict)
    symmetric: bool = True

    def __post_init__(self) -> None:
        if self.verdict not in VERDICTS:
            raise ValueError(f"verdict must be one of {VERDICTS}, got {self.verdict!r}")
        object.__setattr__(self, "verdict", Verdict(self.verdict))
