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

import random
from dataclasses import asdict, dataclass
from typing import Any, Literal, Sequence

from ..errors import InputError
from ..geometry import Point
from ..numbers import Q, Real, mpq
from .keys import MODELS, ThesisVerdict

__all__ = ["ModelSpec", "MODEL_SPECS", "model_spec", "Agreement", "Visibility", "Knowledge",
           "FrameFamily", "PYTHAGOREAN", "SQUARE_SYMMETRIES", "legacy_model"]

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

_0, _1 = Q(0), Q(1)

Matrix = tuple[mpq, mpq, mpq, mpq]
"""A rational orthogonal 2x2 matrix ``[[a, b], [c, d]]`` as ``(a, b, c, d)``."""

PYTHAGOREAN: tuple[tuple[mpq, mpq], ...] = (
    (Q(3, 5), Q(4, 5)), (Q(5, 13), Q(12, 13)), (Q(8, 17), Q(15, 17)), (Q(7, 25), Q(24, 25)),
    (Q(20, 29), Q(21, 29)))
"""Exact rotations ``(cos, sin)`` with rational entries (primitive Pythagorean triples)."""

_ROTS: tuple[Matrix, ...] = ((_1, _0, _0, _1), (_0, -_1, _1, _0), (-_1, _0, _0, -_1),
                             (_0, _1, -_1, _0))
SQUARE_SYMMETRIES: tuple[Matrix, ...] = _ROTS + tuple((-a, b, -c, d) for a, b, c, d in _ROTS)
"""The eight symmetries of the square: four rotations, then each composed with the x-flip
``diag(-1, 1)`` on the right."""

_Y_FLIP: tuple[Matrix, ...] = ((_1, _0, _0, _1), (-_1, _0, _0, _1))


def _mul(p: Matrix, q: Matrix) -> Matrix:
    a, b, c, d = p
    e, f, g, h = q
    return (a * e + b * g, a * f + b * h, c * e + d * g, c * f + d * h)


def _rotation(co: mpq, si: mpq) -> Matrix:
    return (co, -si, si, co)


@dataclass(frozen=True)
class ModelSpec:
    """The robots' capabilities in one model of the thesis.

    Attributes
    ----------
    key : str
        The model key (:data:`kverify.models.keys.MODEL_KEYS`).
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

    # -- the radius and the goal ---------------------------------------------------------------
    def rho(self, fixed: Sequence[Point], k: int) -> Real | None:
        """The radius of the target circles in this model.

        * point robots with one-axis agreement (Chapter 3, Section 3.2):
          ``rho = 1/3 min(rho_1, rho_2)``;
        * disoriented point robots, transparent or opaque (Sections 4.2 and 5.2):
          ``rho = rho_1 / 3``;
        * either, with one fixed point (the formulas are undefined): 1, as the algorithms of
          Chapter 3 read it (docs/interpretations.md);
        * fat robots (Section 6.2.2): ``1/sin(pi/k)`` (1 for ``k = 1``), or None when kverify
          does not build ``sin(pi/k)`` with square roots (``k = 7, 9, ...``).

        Examples
        --------
        >>> from kverify.geometry import pt
        >>> from kverify.numbers import to_str
        >>> F = [pt(-3, 0), pt(3, 0), pt(0, 4)]
        >>> [to_str(model_spec(m).rho(F, 4)) for m in ("one-axis", "opaque-zero", "fat-one-axis")]
        ['1', '5/3', 'sqrt(2)']
        """
        from ..geometry.radii import constructible_k, rho_fat, rho_no_axis, rho_one_axis

        if self.fat:
            return rho_fat(k) if constructible_k(k) else None
        r = rho_one_axis(fixed) if self.agreement == "one-axis" else rho_no_axis(fixed)
        return Q(1) if r is None else r

    def goal_for(self, goal: str | None, n: int, k: int, m: int) -> str:
        """The goal key of a run: the algorithm's declared ``goal``, or for a plug-in that
        declares none :func:`kverify.models.goal.default_goal`."""
        from .goal import GOAL_KEYS, default_goal

        if goal is None:
            return default_goal(n, k, m, self.fat)
        if goal not in GOAL_KEYS:
            raise InputError(None, "goal", f"unknown goal {goal!r}; choose from "
                             + ", ".join(GOAL_KEYS))
        return goal

    def explain_goal(self, goal: str, fixed: Sequence[Point], robots: Sequence[Point], k: int,
                     rho: Real | None = None) -> tuple[bool, str]:
        """``(final?, reason)``: THE goal test (:func:`kverify.models.goal.explain_goal`) with
        this model's radius and visibility.

        Examples
        --------
        >>> from kverify.geometry import pt
        >>> F = (pt(0, 0), pt(10, 0))
        >>> R = (pt(1, 0), pt(-1, 0), pt(11, 0), pt(9, 0))
        >>> model_spec("one-axis").explain_goal("final", F, R, 2, rho=Q(1))
        (True, 'final: every circle holds exactly k = 2 robots')
        >>> model_spec("opaque-complete").explain_goal("final", F, R, 2, rho=Q(1))
        (False, 'some robot is hidden (mutual visibility fails, Section 5.2.2 i)')
        """
        from .goal import explain_goal

        if rho is None and goal != "kepf":
            rho = self.rho(fixed, k)
        return explain_goal(goal, fixed, robots, k, rho, self.visibility, self.knowledge,
                            self.fat)

    def goal_test(self, goal: str, fixed: Sequence[Point], k: int) -> "Any":
        """``positions -> bool``: the goal test bound to ``fixed``, ``k`` and this model's rho
        (computed once)."""
        fixed = tuple(fixed)
        rho = None if goal == "kepf" else self.rho(fixed, k)

        def test(robots: Sequence[Point]) -> bool:
            if goal != "kepf" and rho is None:
                return False
            return self.explain_goal(goal, fixed, robots, k, rho)[0]

        return test

    # -- the impossibility criterion -----------------------------------------------------------
    def thesis_verdict(self, config: Any, one_axis: Any = None, no_axis: Any = None,
                       fat_failed: list[str] | None = None, witness: bool = True
                       ) -> ThesisVerdict:
        """What the thesis says about ``config`` in this model: the impossibility criterion of
        the model (Theorems 3.3.1/3.6.1/3.7.x, 4.3.1, U1/U2 of 5.3.1/5.4.2, U4 of 6.3.1) or the
        algorithm theorem that applies; the model modules decide, this is the one dispatch
        (the classifier passes its cached facts: ``one_axis``, ``no_axis`` facts and the failed
        Chapter 6 preconditions ``fat_failed``; each is computed when not given;
        ``witness=False`` lets the fat models skip the pivot positions of their witness, which
        cost a square root and change no verdict).

        Examples
        --------
        >>> from kverify.configuration import Configuration
        >>> from kverify.geometry import pt
        >>> c = Configuration(robots=(pt(-3, 0), pt(3, 0)), fixed=(pt(0, 10), pt(0, -10)), k=1)
        >>> model_spec("fat-one-axis").thesis_verdict(c).theorems
        ('6.3.1',)
        """
        if self.key == "one-axis":
            from .one_axis import thesis_verdict
            return thesis_verdict(config, one_axis)
        if self.key == "no-axis":
            from .no_axis import thesis_verdict as na
            return na(config, no_axis)
        if self.key.startswith("opaque"):
            from .opaque import thesis_verdict as op
            return op(config, self.key, no_axis)
        from .fat import thesis_verdict as ft
        if self.key == "fat-one-axis":
            return ft(config, self.key, one_axis, fat_failed, witness=witness)
        if no_axis is None:
            from .no_axis import no_axis_facts
            no_axis = no_axis_facts(config)
        return ft(config, self.key, None, fat_failed, no_axis.cls, witness=witness)

    # -- the frame family ------------------------------------------------------------------
    def frame_matrices(self) -> tuple[Matrix, ...]:
        """The linear parts of the model checker's frames (Section 1.2.3).

        ``y-flip`` (one-axis): identity and x-flip. ``square``: the eight symmetries of the
        square. ``rotations`` (disoriented robots): the square's symmetries composed with the
        rotations by ``0`` and ``+-theta`` (``cos theta = 3/5``), so rotations are explored
        and the family is closed under right multiplication by the square's symmetries (the
        checker's symmetry reduction relies on that).
        """
        if self.frames == "y-flip":
            return _Y_FLIP
        if self.frames == "square":
            return SQUARE_SYMMETRIES
        co, si = PYTHAGOREAN[0]
        rots = ((_1, _0, _0, _1), _rotation(co, si), _rotation(co, -si))
        return tuple(_mul(s, r) for s in SQUARE_SYMMETRIES for r in rots)

    def frame_scales(self) -> tuple[mpq, ...]:
        """The scales of the model checker's frames: 1 only with a shared unit (fat robots,
        Section 6.2) or an agreed axis (Chapter 3 plans are similarity invariant and its
        family is fixed); disoriented robots without a unit also get scale 2, so a plan that
        depends on the unit of length is caught."""
        if self.shared_unit or self.frames == "y-flip":
            return (_1,)
        return (_1, Q(2))

    def random_frame_parts(self, rng: random.Random) -> tuple[mpq, Matrix]:
        """``(scale, matrix)`` of a random frame within the model: a random scale in
        ``{1/4, ..., 8}`` unless the unit is shared (then 1); for one-axis a random x-flip; for
        disoriented robots a random symmetry of the square composed with a random Pythagorean
        rotation half of the time."""
        scale = _1 if self.shared_unit else Q(rng.randint(1, 8), rng.randint(1, 4))
        if self.frames == "y-flip":
            return scale, (-_1 if rng.random() < 0.5 else _1, _0, _0, _1)
        m = rng.choice(SQUARE_SYMMETRIES)
        if self.frames == "rotations" and rng.random() < 0.5:
            m = _mul(_rotation(*rng.choice(PYTHAGOREAN)), m)
        return scale, m

    # -- records ---------------------------------------------------------------------------
    def to_dict(self) -> dict[str, Any]:
        """JSON-ready: every attribute (reports; traces record only the key)."""
        d = asdict(self)
        d["colours"] = list(self.colours)
        return d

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


def legacy_model(d: Any, file: str | None = None) -> ModelSpec:
    """The spec of a trace's ``model`` field: a key (current traces), nothing (old traces:
    one-axis), or the attribute dictionary older traces recorded (the registered spec with
    those attributes; an :class:`InputError` when none has them)."""
    if d is None:
        return MODEL_SPECS["one-axis"]
    if isinstance(d, str):
        try:
            return model_spec(d)
        except InputError as e:
            raise InputError(file, "model", e.problem) from None
    if not isinstance(d, dict):
        raise InputError(file, "model", "must be a model key")
    want = {"agreement": "one-axis", "visibility": "unlimited", "knowledge": "full",
            "lights": False, "fat": False}
    extra = set(d) - set(want)
    if extra:
        raise InputError(file, "model", f"unknown key {sorted(extra)[0]!r}")
    want.update(d)
    for s in MODEL_SPECS.values():
        if all(getattr(s, a) == v for a, v in want.items()):
            return s
    raise InputError(file, "model", f"no model of the thesis has {want}")


def model_spec(key: str) -> ModelSpec:
    """The spec of model ``key``; an unknown key is an :class:`InputError` naming the choices."""
    spec = MODEL_SPECS.get(key)
    if spec is None:
        raise InputError(None, "--model", f"unknown model {key!r}; choose from "
                         + ", ".join(MODEL_SPECS))
    return spec
