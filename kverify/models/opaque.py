"""Models of Chapter 5 (opaque, disoriented point robots): ``opaque-complete``, ``opaque-zero``,
``opaque-zero-lights``.

* U1 (Theorem 5.3.1): ``C(0) in FREFL u FMULT``, some ``L in L'`` (a line of symmetry of F
  through a fixed point) about which C(0) is symmetric, ``L n R(0) = {}``, and k odd.
* ``opaque-complete`` (Section 5.3): U1 is unsolvable (Theorem 5.3.1); otherwise
  OpaqueAlgorithm1 solves it (Theorem 5.3.14).
* ``opaque-zero`` (Section 5.4): oblivious silent robots; Theorem 5.4.1 says the problem is
  unsolvable. Its proof is not a symmetry argument (the robots cannot recognise a final
  configuration), and it is problem-level (docs/interpretations.md, 5.4.1).
* ``opaque-zero-lights`` (Section 5.4): U1 is unsolvable (Theorem 5.4.2); OpaqueAlgorithm2
  solves ``C(0) not in U1 u U2`` (Theorem 5.4.16); U2 minus U1 is ``open``. U2 (line 2120):
  k odd and FREFL u FMULT; ``L' != {}`` and an even number of fixed points on each
  ``L in L'``; C(0) asymmetric about each ``L in L'`` or symmetric about one with
  ``R(0) n L != {}``. Section 5.4 starts with every light Blue (line 2133); other initial
  colourings are outside the model's assumption and give ``open`` (checked before U1).
* Chapter 5 is stated for n = km; for n != km the verdict is ``open``.

Layer 3 (models).

Examples
--------
>>> from kverify.configuration import Configuration
>>> from kverify.geometry import pt
>>> c = Configuration(robots=(pt(-1, 1), pt(1, 1)), fixed=(pt(0, 2), pt(0, -2)), k=1)
>>> [thesis_verdict(c, key).verdict for key in MODELS_HERE]
['unsolvable', 'unsolvable', 'unsolvable']
"""

from __future__ import annotations

from contextlib import contextmanager
from typing import Any, Iterator

from ..configuration import Configuration
from .no_axis import NoAxisFacts, fixed_class, no_axis_facts, symmetry_lines
from .keys import ThesisVerdict

__all__ = ["MODELS_HERE", "in_u1", "in_u2", "opaque_facts", "slow_facts", "thesis_verdict"]

_FAST = [True]


@contextmanager
def slow_facts() -> Iterator[None]:
    """Within the block, :func:`opaque_facts` takes the old path (:func:`no_axis_facts` on
    every configuration); for ``benchmarks/bench_opaque.py`` and the equivalence test."""
    _FAST[0] = False
    try:
        yield
    finally:
        _FAST[0] = True


def _maps_robots_into_robots(refl: Any, robots: tuple) -> bool:
    """Whether the image of every robot under ``refl`` is the position of some robot (exact
    point equality: an arb filter in front of an exact zero test, no hashing)."""
    return all(any(refl.apply(r) == s for s in robots) for r in robots)


def opaque_facts(c: Configuration) -> NoAxisFacts:
    """:func:`~kverify.models.no_axis.no_axis_facts` of ``c``, computed without the symmetry
    group of ``R u F`` when that group can have no reflection.

    Every isometry of ``R u F`` maps robots to robots and fixed points to fixed points
    (Section 4.2, seed line 1133: colours ``'r'`` and ``'f'``), so it restricts to an isometry
    of ``F``; with ``m >= 2`` distinct fixed points, a plane isometry is determined by its
    action on ``F`` up to the reflection in the line of a collinear ``F``, which is itself an
    isometry of ``F``. Hence each line of symmetry of ``R u F`` is a reflection of ``Aut(F)``
    (memoised on ``F``, rational) that maps ``R`` into ``R``. When no reflection of ``Aut(F)``
    does, ``config_lines`` is empty, exactly as the old path computes it; otherwise (and when
    ``Aut(F)`` is infinite, ``m = 1``) the old path runs. The old path hashes the algebraic
    coordinates reached after a few rounds (each hash builds a FLINT ``qqbar``: 0.1-0.3 s), and
    it was 99% of the checker's time on the Chapter 5 instances (cProfile, 2026-12-17).

    Examples
    --------
    >>> from kverify.geometry import pt
    >>> c = Configuration(robots=(pt(1, 3), pt(-4, -2)), fixed=(pt(-6, 0), pt(6, 0)), k=1)
    >>> opaque_facts(c) == no_axis_facts(c)
    True
    >>> c = Configuration(robots=(pt(1, 3), pt(1, -3)), fixed=(pt(-6, 0), pt(6, 0)), k=1)
    >>> opaque_facts(c) == no_axis_facts(c), len(opaque_facts(c).config_lines)
    (True, 1)
    """
    from ..symmetry import fixed_group

    fg = fixed_group(c)
    if (not _FAST[0] or fg.is_infinite()
            or any(_maps_robots_into_robots(refl, c.robots) for refl in fg.reflections)):
        return no_axis_facts(c, f_group=fg)
    cls = fixed_class(fg.order, fg.rotation_order, len(fg.reflections), False)
    l_prime = tuple(li for li in symmetry_lines(fg, c, False) if li.fixed_on)
    return NoAxisFacts(cls, fg.order, fg.rotation_order, l_prime, (), c.n, c.m, c.k)

MODELS_HERE = ("opaque-complete", "opaque-zero", "opaque-zero-lights")


def in_u1(fa: NoAxisFacts) -> dict[str, Any] | None:
    """U1 (Theorem 5.3.1) with its witness line L, or None.

    ``L in L'`` and C symmetric about L means: L is a line of symmetry of ``R u F`` that
    contains a fixed point (every line of symmetry of ``R u F`` is one of F).
    """
    if fa.cls not in ("FREFL", "FMULT") or fa.k % 2 == 0:
        return None
    lines = [li for li in fa.config_lines if li.fixed_on and not li.robots_on]
    if not lines:
        return None
    return {"class": fa.cls, "k": fa.k, "L": lines[0].to_dict()}


def in_u2(fa: NoAxisFacts) -> dict[str, Any] | None:
    """The three conditions of U2 (Section 5.4.1, line 2120), literally, with evidence.

    ``m = 1`` (infinitely many lines through the one fixed point, each holding one fixed point,
    an odd number) fails condition 2.
    """
    if fa.k % 2 == 0 or fa.cls not in ("FREFL", "FMULT"):
        return None
    if fa.l_prime is None or not fa.l_prime:
        return None
    if any(len(li.fixed_on) % 2 == 1 for li in fa.l_prime):
        return None
    sym = [li for li in fa.config_lines if li.fixed_on]      # C symmetric about L in L'
    cond3_asym = not sym
    with_robot = [li for li in sym if li.robots_on]
    if not (cond3_asym or with_robot):
        return None
    return {"class": fa.cls, "k": fa.k, "L_prime": [li.to_dict() for li in fa.l_prime],
            "condition3": "asymmetric about each L in L'" if cond3_asym else
            "symmetric about an L in L' that contains a robot",
            **({"L": with_robot[0].to_dict()} if with_robot and not cond3_asym else {})}


def _lights_all_equal(c: Configuration) -> bool:
    return c.lights is None or len(set(c.lights)) <= 1


def thesis_verdict(c: Configuration, model: str, facts: NoAxisFacts | None = None
                   ) -> ThesisVerdict:
    """The verdict of Chapter 5 for ``model`` in :data:`MODELS_HERE`."""
    fa = facts if facts is not None else opaque_facts(c)
    u1 = in_u1(fa)
    base: dict[str, Any] = {"class": fa.cls, "U1": u1 is not None}
    if fa.n != fa.k * fa.m:
        return ThesisVerdict(model, fa.cls, "open", (),
                             f"Chapter 5 is stated for n = km (here n = {fa.n}, km = "
                             f"{fa.k * fa.m})", base, symmetric=False)
    if model == "opaque-zero":
        return ThesisVerdict(model, fa.cls, "unsolvable", ("5.4.1",),
                             "with zero knowledge of the fixed points, oblivious silent robots "
                             "cannot recognise a final configuration (Theorem 5.4.1; "
                             "problem-level, not a symmetry argument)",
                             {**base, "scope": "problem-level"}, symmetric=False)
    if model == "opaque-complete":
        if u1 is not None:
            return ThesisVerdict(model, fa.cls, "unsolvable", ("5.3.1",),
                                 f"C(0) in U1: symmetric about L in L', no robot on L, k = "
                                 f"{fa.k} odd (Theorem 5.3.1)", {**base, **u1})
        return ThesisVerdict(model, fa.cls, "solvable", ("5.3.14",),
                             "C(0) not in U1, so OpaqueAlgorithm1 applies (Theorem 5.3.14)", base)
    if model != "opaque-zero-lights":
        raise ValueError(f"not a Chapter 5 model: {model!r}")
    u2 = in_u2(fa)
    base["U2"] = u2 is not None
    if not _lights_all_equal(c):
        return ThesisVerdict(model, fa.cls, "open", (),
                             "Section 5.4 assumes every light is Blue at t = 0 (line 2133); "
                             "this configuration starts with several colours",
                             {**base, "failed_precondition": "initial lights not all equal"},
                             symmetric=False)
    if u1 is not None:
        return ThesisVerdict(model, fa.cls, "unsolvable", ("5.4.2",),
                             "C(0) in U1 (Theorem 5.4.2: lights do not break the symmetry)",
                             {**base, **u1})
    if u2 is not None:
        return ThesisVerdict(model, fa.cls, "open", (),
                             "C(0) in U2 \\ U1: not covered by OpaqueAlgorithm2 and no "
                             "impossibility result (Section 5.4.2, line 2429: under "
                             "investigation)", {**base, "U2_witness": u2}, symmetric=False)
    return ThesisVerdict(model, fa.cls, "solvable", ("5.4.16",),
                         "C(0) not in U1 u U2, so OpaqueAlgorithm2 applies (Theorem 5.4.16)", base)
