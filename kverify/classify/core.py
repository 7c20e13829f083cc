"""``classify(config, model)`` and ``classify_all(config, models)``: the thesis's verdict per
model next to the independent obstruction check, in the JSON contract of the issue.

Everything expensive (the one-axis facts, ``Aut(C)``, ``Aut(F)``, the obstruction for each
group) is computed once per configuration by a :class:`Context` and shared by the models.
``classify_all`` takes only picklable arguments and has no side effects, so it can run in a
process pool.

``agree`` is False exactly when the verdict rests on a symmetry-based result of the thesis
(an impossibility theorem, or its complement through the matching algorithm theorem) and the
obstruction check says the opposite: ``unsolvable`` without an obstruction, or ``solvable``
with one. It is None when the verdict is ``open`` or rests on a result that is not a symmetry
argument (Theorem 5.4.1).

Layer 3 (classify).

Examples
--------
>>> from kverify.configuration import Configuration
>>> from kverify.geometry import pt
>>> c = Configuration(robots=(pt(-1, 1), pt(1, 1)), fixed=(pt(0, 2), pt(0, -2)), k=1)
>>> r = classify_all(c, ["one-axis", "no-axis"])
>>> r["models"]["one-axis"]["verdict"], r["models"]["one-axis"]["agree"]
('unsolvable', True)
>>> r["models"]["no-axis"]["obstruction"]["found"]
True
"""

from __future__ import annotations

from typing import Any, Iterable

from ..configuration import Configuration
from ..geometry import identity
from ..models import fat, no_axis, one_axis, opaque
from ..models.keys import MODEL_KEYS, MODELS, ThesisVerdict, check_model_key
from .obstruction import (Element, ObstructionResult, PermGroup, aut_group, obstruction,
                          y_axis_group)

__all__ = ["Context", "classify", "classify_all", "classify_summaries", "agreement",
           "model_report", "model_summary"]


class Context:
    """Per-configuration cache of the facts and groups the models share."""

    def __init__(self, config: Configuration, known: dict[str, Any] | None = None) -> None:
        self.c = config
        self._cache: dict[str, Any] = dict(known) if known else {}

    @classmethod
    def oriented(cls, config: Configuration, facts: one_axis.OneAxisFacts, y_group: PermGroup,
                 fat_preconditions: list[str] | None = None) -> "Context":
        """A context whose one-axis facts and y-axis group are given (those of a turned copy
        of ``config``, computed by the caller); the fat preconditions, if given, are those of
        ``config`` (invariant under isometries). Only the y-axis models may be asked."""
        known: dict[str, Any] = {"one_axis": facts, "yg": y_group}
        if fat_preconditions is not None:
            known["fat_pre"] = list(fat_preconditions)
        return cls(config, known)

    def _get(self, key: str, make: Any) -> Any:
        if key not in self._cache:
            self._cache[key] = make()
        return self._cache[key]

    def one_axis(self) -> one_axis.OneAxisFacts:
        return self._get("one_axis", lambda: one_axis.one_axis_facts(self.c))

    def config_group(self, lights: bool) -> Any:
        from ..symmetry import configuration_group  # layer 2; imported here to keep start-up light

        if lights and not self._colours_matter():
            lights = False
        return self._get(f"cg{lights}", lambda: configuration_group(self.c, lights=lights))

    def _colours_matter(self) -> bool:
        return self.c.lights is not None and len(set(self.c.lights)) > 1

    def fixed_group(self) -> Any:
        return self._get("fg", lambda: _fixed_group(self.c))

    def no_axis(self) -> no_axis.NoAxisFacts:
        return self._get("no_axis", lambda: no_axis.no_axis_facts(
            self.c, self.config_group(False), self.fixed_group()))

    def group(self, source: str) -> PermGroup:
        """The group the adversary may preserve: ``y-reflection``, ``aut`` or ``aut-lights``."""
        if source == "y-reflection":
            fa = self.one_axis()
            if not fa.symmetric:
                ident = Element(tuple(range(self.c.n + self.c.m)), False, identity())
                return PermGroup(self.c.n, self.c.m, (ident,), "y-reflection")
            return self._get("yg", lambda: y_axis_group(self.c))
        lights = source == "aut-lights" and self._colours_matter()
        key = f"ag{lights}"
        return self._get(key, lambda: aut_group(self.c, lights, self.config_group(lights)))

    def fat_preconditions(self) -> list[str]:
        return self._get("fat_pre", lambda: fat.preconditions(self.c))

    def obstruction_dict(self, source: str) -> dict[str, Any]:
        """The JSON form of :meth:`obstruction` (shared by the models; copy before editing)."""
        return self._get(f"obd:{source}", lambda: self.obstruction(source).to_dict())

    def obstruction_found(self, source: str) -> bool:
        """``obstruction(source).found``, memoized across configurations by what it depends
        on: n, m, k and the group as permutations (see :func:`_found_key`)."""
        if source == "aut-lights" and not self._colours_matter():
            source = "aut"
        key = _found_key(self.c, self.group(source))
        hit = _FOUND.get(key)
        if hit is None:
            hit = self.obstruction(source).found
            if len(_FOUND) >= _FOUND_MAX:
                _FOUND.clear()
            _FOUND[key] = hit
        return hit

    def obstruction(self, source: str) -> ObstructionResult:
        if source == "aut-lights" and not self._colours_matter():
            source = "aut"
        return self._get(f"ob:{source}", lambda: obstruction(self.c, self.group(source)))


def _fixed_group(c: Configuration) -> Any:
    """``fixed_group(c)``, memoized on the exact rational coordinates of ``F`` (an exhaustive
    run meets the same ``F`` with many robot sets: 120 sets of two cells on a 4 x 4 patch for
    771 classes). The group depends on ``F`` alone and is immutable."""
    from ..symmetry import fixed_group

    if not all(f.is_rational() for f in c.fixed):
        return fixed_group(c)
    key = tuple((f.x, f.y) for f in c.fixed)
    hit = _FIXED_GROUPS.get(key)
    if hit is None:
        hit = fixed_group(c)
        if len(_FIXED_GROUPS) >= _FOUND_MAX:
            _FIXED_GROUPS.clear()
        _FIXED_GROUPS[key] = hit
    return hit


_FIXED_GROUPS: dict[tuple, Any] = {}
_FOUND: dict[tuple, bool] = {}
_FOUND_MAX = 1 << 16


def _found_key(c: Configuration, G: PermGroup) -> tuple:
    """What :func:`~.obstruction.obstruction` reads to decide ``found``: the regime (n, m, k)
    and the group's elements as (permutation, reflection) (the isometries are only evidence).
    The key is a set of elements: the decision does not depend on their order."""
    return (c.n, c.m, c.k, frozenset((e.perm, e.reflection) for e in G.elements))


def _source(model: str) -> str:
    if MODELS[model].group == "y-reflection":
        return "y-reflection"
    return "aut-lights" if model == "opaque-zero-lights" else "aut"


def thesis(ctx: Context, model: str, witness: bool = True) -> ThesisVerdict:
    """The thesis's verdict for ``model``: the model's own criterion
    (:meth:`kverify.models.spec.ModelSpec.thesis_verdict`, the one dispatch), with the facts
    this context has cached (``witness=False``: the fat models skip the pivot positions of
    their witness, which cost a square root and change no verdict)."""
    from ..models.spec import model_spec

    spec = model_spec(model)
    grp = MODELS[model].group
    return spec.thesis_verdict(
        ctx.c, one_axis=ctx.one_axis() if grp == "y-reflection" else None,
        no_axis=ctx.no_axis() if grp != "y-reflection" else None,
        fat_failed=ctx.fat_preconditions() if spec.fat else None, witness=witness)


def agreement(v: ThesisVerdict, ob: ObstructionResult) -> bool | None:
    """``agree`` of the JSON contract (see the module docstring)."""
    if not v.symmetric or v.verdict == "open":
        return None
    return ob.found if v.verdict == "unsolvable" else not ob.found


def model_report(ctx: Context, model: str, construct: bool = False) -> dict[str, Any]:
    """The JSON object for one model: class, verdict, theorems, reason, witness, obstruction,
    agree. With ``construct`` and no obstruction, a symmetric final configuration is built."""
    v = thesis(ctx, model)
    ob = ctx.obstruction(_source(model))
    obd = dict(ctx.obstruction_dict(_source(model)))
    if construct and not ob.found:
        from .final_witness import final_witness

        obd["final"] = final_witness(ctx.c, model, ob)
    return {"class": v.cls, "verdict": v.verdict, "theorems": list(v.theorems),
            "reason": v.reason, "witness": v.witness, "obstruction": obd,
            "agree": agreement(v, ob)}


def classify(config: Configuration, model: str, construct: bool = False) -> dict[str, Any]:
    """Classify ``config`` in one model (the per-model object of :func:`classify_all`)."""
    check_model_key(model)
    return model_report(Context(config), model, construct)


def classify_all(config: Configuration, models: Iterable[str] | None = None,
                 construct: bool = False) -> dict[str, Any]:
    """The JSON contract: n, m, k, the sets U1, U2, U4, and one object per model.

    Parameters
    ----------
    config : Configuration
        The initial configuration.
    models : iterable of str, optional
        Model keys (default: all eight of Tables 1.1 and 7.1).
    construct : bool
        Build the symmetric final configuration when there is no obstruction (slower).
    """
    keys = list(models) if models is not None else list(MODEL_KEYS)
    for key in keys:
        check_model_key(key)
    ctx = Context(config)
    na = ctx.no_axis()
    sets = {"U1": opaque.in_u1(na) is not None, "U2": opaque.in_u2(na) is not None,
            "U4": fat.in_u4(ctx.one_axis()) is not None}
    return {"n": config.n, "m": config.m, "k": config.k, "regime": config.regime, "sets": sets,
            "models": {key: model_report(ctx, key, construct) for key in keys}}



def model_summary(ctx: Context, model: str) -> dict[str, Any]:
    """The part of :func:`model_report` an exhaustive run keeps (class, verdict, theorems,
    agree), without the witness's JSON form and the obstruction's dictionary.

    Examples
    --------
    >>> from kverify.configuration import Configuration
    >>> from kverify.geometry import pt
    >>> c = Configuration(robots=(pt(-1, 1), pt(1, 1)), fixed=(pt(0, 2), pt(0, -2)), k=1)
    >>> full = model_report(Context(c), "one-axis")
    >>> short = model_summary(Context(c), "one-axis")
    >>> all(short[key] == full[key] for key in short)
    True
    """
    v = thesis(ctx, model, witness=False)
    agree = None
    if v.symmetric and v.verdict != "open":     # as agreement(v, ob)
        found = ctx.obstruction_found(_source(model))
        agree = found if v.verdict == "unsolvable" else not found
    return {"class": v.cls, "verdict": v.verdict, "theorems": list(v.theorems),
            "agree": agree}


def classify_summaries(config: Configuration, models: Iterable[str],
                       fat_preconditions: list[str] | None = None
                       ) -> dict[str, dict[str, Any]]:
    """:func:`model_summary` for each model: no ``sets``, so nothing a model does not need.

    ``fat_preconditions`` seeds the cached :func:`kverify.models.fat.preconditions` (for a
    turned or scaled copy of a configuration whose preconditions are known).

    Examples
    --------
    >>> from kverify.configuration import Configuration
    >>> from kverify.geometry import pt
    >>> c = Configuration(robots=(pt(-1, 1), pt(1, 1)), fixed=(pt(0, 2), pt(0, -2)), k=1)
    >>> classify_summaries(c, ["one-axis"])["one-axis"]["verdict"]
    'unsolvable'
    """
    keys = list(models)
    for key in keys:
        check_model_key(key)
    ctx = Context(config, None if fat_preconditions is None
                  else {"fat_pre": list(fat_preconditions)})
    return {key: model_summary(ctx, key) for key in keys}
