"""The one model spec: what a model key means to the engine, the checker, replay and plots.

A model key of Tables 1.1/7.1 (``one-axis``, ``no-axis``, ``opaque-complete``, ``opaque-zero``,
``opaque-zero-lights``, ``fat-one-axis``, ``fat-no-axis``, ``fat-opaque``) fixes the robots'
capabilities (agreement, visibility, knowledge of fixed points, lights and their colours, fat or
point, a shared unit of length), the frame family the adversary draws local frames from, the
radius rho of the target circles, **the** goal test and the model's impossibility criterion.
Everything above this layer asks a :class:`ModelSpec`; nothing else defines these facts.

Layer 3 (models/classify).

Examples
--------
>>> s = model_spec("opaque-zero-lights")
>>> s.agreement, s.visibility, s.knowledge, s.lights, s.colours[0]
('no-axis', 'obstructed', 'zero', True, 'Blue')
>>> model_spec("fat-one-axis").shared_unit, model_spec("one-axis").shared_unit
(True, False)
>>> model_spec("nope")
Traceback (most recent call last):
...
kverify.errors.InputError: --model: unknown model 'nope'; choose from one-axis, no-axis, opaque-complete, opaque-zero, opaque-zero-lights, fat-one-axis, fat-no-axis, fat-opaque
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from ..errors import InputError
from .registry import MODELS

__all__ = ["ModelSpec", "MODEL_SPECS", "model_spec", "Agreement", "Visibility", "Knowledge",
           "FrameFamily"]

Agreement = Literal["one-axis", "no-axis"]
"""Section 1.2.3: one-axis (direction and orientation of the y-axis shared) or none."""
Visibility = Literal["unlimited", "obstructed"]
"""Section 1.2.4: transparent robots, or opaque robots that hide what lies behind them."""
Knowledge = Literal["full", "zero"]
"""Section 5.2: fixed points always visible (full) or hidden by robots like robots (zero)."""
FrameFamily = Literal["y-flip", "square", "rotations"]
"""The local frames the adversary may choose (Section 1.2.3): ``y-flip`` keeps the y-axis and
may flip x (one-axis); ``square`` adds the eight symmetries of the square; ``rotations`` also
rotates by rational Pythagorean angles (complete disorientation)."""


@dataclass(frozen=True)
class ModelSpec:
    """The robots' capabilities in one model of the thesis.

    Attributes
    ----------
    key : str
        The model key (:data:`kverify.models.registry.MODEL_KEYS`).
    agreement, visibility, knowledge
        See :data:`Agreement`, :data:`Visibility`, :data:`Knowledge`.
    lights : bool
        Robots carry a persistent visible colour (Section 5.4).
    colours : tuple of str
        The colours of the text, the initial one first (``("Blue", "Red")`` for 5.4.2);
        empty without lights.
    fat : bool
        Robots are unit disks (Section 6.2).
    shared_unit : bool
        Robots share the unit of length (Section 6.2: fat robots know their radius); frames then
        never scale.
    frames : str
        The frame family (:data:`FrameFamily`) of the model checker and of random adversaries.
    """

    key: str
    agreement: Agreement
    visibility: Visibility = "unlimited"
    knowledge: Knowledge = "full"
    lights: bool = False
    colours: tuple[str, ...] = ()
    fat: bool = False
    shared_unit: bool = False
    frames: FrameFamily = "y-flip"

    @property
    def chapter(self) -> str:
        """The chapter or table the model comes from."""
        return MODELS[self.key].chapter

    @property
    def title(self) -> str:
        """One line describing the model."""
        return MODELS[self.key].title


MODEL_SPECS: dict[str, ModelSpec] = {s.key: s for s in (
    ModelSpec("one-axis", "one-axis"),
    ModelSpec("no-axis", "no-axis", frames="rotations"),
    ModelSpec("opaque-complete", "no-axis", "obstructed", "full", frames="rotations"),
    ModelSpec("opaque-zero", "no-axis", "obstructed", "zero", frames="rotations"),
    ModelSpec("opaque-zero-lights", "no-axis", "obstructed", "zero", lights=True,
              colours=("Blue", "Red"), frames="rotations"),
    ModelSpec("fat-one-axis", "one-axis", fat=True, shared_unit=True),
    ModelSpec("fat-no-axis", "no-axis", fat=True, shared_unit=True, frames="rotations"),
    ModelSpec("fat-opaque", "no-axis", "obstructed", "zero", fat=True, shared_unit=True,
              frames="rotations"),
)}
assert tuple(MODEL_SPECS) == tuple(MODELS), "one spec per model key, in the registry's order"


def model_spec(key: str) -> ModelSpec:
    """The spec of model ``key``; an unknown key is an :class:`InputError` naming the choices."""
    spec = MODEL_SPECS.get(key)
    if spec is None:
        raise InputError(None, "--model", f"unknown model {key!r}; choose from "
                         + ", ".join(MODEL_SPECS))
    return spec
