"""The robot model of a run: agreement, visibility, lights, fat robots (Sections 1.2, 5.2, 6.2).

Examples
--------
>>> m = Model.from_dict({"agreement": "no-axis", "visibility": "obstructed"})
>>> m.to_dict()["visibility"], m.lights
('obstructed', False)
>>> Model(agreement="full")
Traceback (most recent call last):
...
kverify.errors.InputError: model: agreement: must be one of one-axis, no-axis, got 'full'
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

from ..errors import InputError

__all__ = ["Model", "SCHEDULERS"]

SCHEDULERS = ("fsync", "ssync", "async")
"""Section 1.2.6."""

_CHOICES = {"agreement": ("one-axis", "no-axis"), "visibility": ("unlimited", "obstructed"),
            "knowledge": ("full", "zero")}


@dataclass(frozen=True)
class Model:
    """What robots share and see.

    Attributes
    ----------
    agreement : str
        ``"one-axis"`` (Chapter 3: y-axis direction and orientation shared) or ``"no-axis"``.
    visibility : str
        ``"unlimited"`` or ``"obstructed"`` (opaque robots, Section 1.2.4 and 5.2).
    knowledge : str
        With obstructed visibility, ``"zero"`` also lets robots hide fixed points (Section 5.2).
    lights : bool
        Robots carry visible colours that persist (Chapter 5).
    fat : bool
        Robots are unit disks (Section 6.2).
    """

    agreement: str = "one-axis"
    visibility: str = "unlimited"
    knowledge: str = "full"
    lights: bool = False
    fat: bool = False

    def __post_init__(self) -> None:
        for name, allowed in _CHOICES.items():
            value = getattr(self, name)
            if value not in allowed:
                raise InputError(None, f"model: {name}",
                                 f"must be one of {', '.join(allowed)}, got {value!r}")
        for name in ("lights", "fat"):
            if not isinstance(getattr(self, name), bool):
                raise InputError(None, f"model: {name}", "must be true or false")

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dictionary (trace files)."""
        return asdict(self)

    @staticmethod
    def from_dict(d: Any, file: str | None = None) -> "Model":
        """Read a model dictionary; unknown keys are an :class:`InputError`."""
        if not isinstance(d, dict):
            raise InputError(file, "model", "must be an object")
        extra = set(d) - {"agreement", "visibility", "knowledge", "lights", "fat"}
        if extra:
            raise InputError(file, "model", f"unknown key {sorted(extra)[0]!r}")
        try:
            return Model(**d)
        except InputError as e:
            raise InputError(file, e.field, e.problem) from None
