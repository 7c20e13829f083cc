"""Model ``one-axis`` (Chapter 3): point robots that agree on the direction of the y-axis.

Classes I1-I5 (Section 3.2, :func:`kverify.symmetry.one_axis_frame.one_axis_class`) and the
impossibility results, each implemented literally as printed:

* n = km, Theorem 3.3.1: ``C(0) in I5`` and k odd. Otherwise Theorem 3.5.10 (AlgorithmOneAxis).
* n > km, Theorem 3.6.1: ``C(0) in I5``, ``R_y(0) = {}``, k odd. Otherwise Theorem 3.6.2.
* n < km, Theorems 3.7.1-3.7.4 (with ``m_1 = (m - |F_y|)/2``). Otherwise Theorem 3.7.5, whose
  list "3.7.1, 3.7.3, 3.7.4 and 3.7.4" is read as 3.7.1-3.7.4 (docs/interpretations.md).

Layer 3 (models).

Examples
--------
>>> from kverify.configuration import Configuration
>>> from kverify.geometry import pt
>>> c = Configuration(robots=(pt(-1, 1), pt(1, 1)), fixed=(pt(0, 2), pt(0, -2)), k=1)
>>> v = thesis_verdict(c)
>>> v.cls, v.verdict, v.theorems
('I5', 'unsolvable', ('3.3.1',))
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Any

from ..configuration import Configuration
from ..numbers import Real, sign, to_str
from ..symmetry.one_axis_frame import OneAxisClass, one_axis_class, y_axis_x
from .keys import ThesisVerdict

__all__ = ["OneAxisFacts", "one_axis_facts", "thesis_verdict", "crit_3_3_1", "crit_3_6_1",
           "crit_3_7_1", "crit_3_7_2", "crit_3_7_3", "crit_3_7_4", "exists_p"]


@dataclass(frozen=True)
class OneAxisFacts:
    """What Chapter 3 reads off a configuration: the axis, the class, F_y, R_y, mirror pairs."""

    x0: Real
    cls: str
    fy: tuple[int, ...]          # indices j of fixed points on the y-axis
    ry: tuple[int, ...]          # indices i of robots on the y-axis
    n: int
    m: int
    k: int

    @property
    def symmetric(self) -> bool:
        """True when F and R are both symmetric about the y-axis (I3, I4, I5)."""
        return self.cls in (OneAxisClass.I3, OneAxisClass.I4, OneAxisClass.I5)

    @property
    def m1(self) -> Fraction:
        """``m_1 = (m - |F_y|) / 2`` (Section 3.7.1)."""
        return Fraction(self.m - len(self.fy), 2)

    def axis_witness(self) -> dict[str, Any]:
        """The y-axis as a line (point, direction) with the labels on it."""
        return {"axis": {"point": [to_str(self.x0), "0"], "direction": ["0", "1"]},
                "F_y": [f"f{j}" for j in self.fy], "R_y": [f"r{i}" for i in self.ry]}


def one_axis_facts(c: Configuration) -> OneAxisFacts:
    """Compute :class:`OneAxisFacts` once (the classifier caches it per configuration)."""
    x0 = y_axis_x(c.fixed)
    fy = tuple(j for j, f in enumerate(c.fixed) if sign(f.x - x0) == 0)
    ry = tuple(i for i, r in enumerate(c.robots) if sign(r.x - x0) == 0)
    return OneAxisFacts(x0=x0, cls=one_axis_class(c), fy=fy, ry=ry, n=c.n, m=c.m, k=c.k)


def exists_p(x: Fraction, k: int, m1: Fraction) -> int | None:
    """The p of Theorems 3.7.1/3.7.2/3.7.4(2): ``1 <= p <= m_1``, ``k(p-1) < x < kp`` and
    ``x - k(p-1) >= ceil(k/2)``, found by trying every integer p literally (None if none).

    Examples
    --------
    >>> exists_p(Fraction(3), 2, Fraction(2))      # Figure 3.16(A): n/2 = 3, k = 2
    2
    >>> exists_p(Fraction(4), 3, Fraction(2)) is None   # n/2 = 4, k = 3: 4 - 3 = 1 < 2
    True
    """
    half_k = -(-k // 2)
    p = 1
    while p <= m1:
        if k * (p - 1) < x < k * p and x - k * (p - 1) >= half_k:
            return p
        p += 1
    return None


def _base(fa: OneAxisFacts) -> dict[str, Any]:
    return {"class": fa.cls, "k": fa.k, "n": fa.n, "m": fa.m, **fa.axis_witness()}


def crit_3_3_1(fa: OneAxisFacts) -> dict[str, Any] | None:
    """Theorem 3.3.1: ``C(0) in I5`` and k odd (witness: the axis, F_y, R_y = {})."""
    if fa.cls == OneAxisClass.I5 and fa.k % 2 == 1:
        return _base(fa)
    return None


def crit_3_6_1(fa: OneAxisFacts) -> dict[str, Any] | None:
    """Theorem 3.6.1: ``C(0) in I5``, ``R_y(0) = {}`` and k odd."""
    if fa.cls == OneAxisClass.I5 and not fa.ry and fa.k % 2 == 1:
        return _base(fa)
    return None


def crit_3_7_1(fa: OneAxisFacts) -> dict[str, Any] | None:
    """Theorem 3.7.1: ``C(0) in I4``, ``R_y(0) = {}``, and p as in :func:`exists_p` for n/2."""
    if fa.cls != OneAxisClass.I4 or fa.ry:
        return None
    p = exists_p(Fraction(fa.n, 2), fa.k, fa.m1)
    return None if p is None else {**_base(fa), "p": p, "m1": str(fa.m1), "n/2": str(Fraction(fa.n, 2))}


def crit_3_7_2(fa: OneAxisFacts) -> dict[str, Any] | None:
    """Theorem 3.7.2: I5, ``R_y(0) = {}``, k even, ``n > k|F_y|`` and p for ``(n - k|F_y|)/2``."""
    if fa.cls != OneAxisClass.I5 or fa.ry or fa.k % 2 == 1:
        return None
    kfy = fa.k * len(fa.fy)
    if not fa.n > kfy:
        return None
    x = Fraction(fa.n - kfy, 2)
    p = exists_p(x, fa.k, fa.m1)
    return None if p is None else {**_base(fa), "p": p, "m1": str(fa.m1),
                                   "(n-k|F_y|)/2": str(x)}


def crit_3_7_3(fa: OneAxisFacts) -> dict[str, Any] | None:
    """Theorem 3.7.3: I5, ``R_y(0) = {}``, k = 1 and ``n > 2 m_1``."""
    if fa.cls == OneAxisClass.I5 and not fa.ry and fa.k == 1 and fa.n > 2 * fa.m1:
        return {**_base(fa), "m1": str(fa.m1), "2m1": str(2 * fa.m1)}
    return None


def crit_3_7_4(fa: OneAxisFacts) -> dict[str, Any] | None:
    """Theorem 3.7.4: I5, ``R_y(0) = {}``, k > 1 odd, and (1) ``n > 2 k m_1`` or (2) ``n < 2 k m_1``
    with p as in :func:`exists_p` for n/2."""
    if fa.cls != OneAxisClass.I5 or fa.ry or fa.k == 1 or fa.k % 2 == 0:
        return None
    bound = 2 * fa.k * fa.m1
    if fa.n > bound:
        return {**_base(fa), "condition": 1, "m1": str(fa.m1), "2km1": str(bound)}
    if fa.n < bound:
        p = exists_p(Fraction(fa.n, 2), fa.k, fa.m1)
        if p is not None:
            return {**_base(fa), "condition": 2, "p": p, "m1": str(fa.m1), "2km1": str(bound),
                    "n/2": str(Fraction(fa.n, 2))}
    return None


_SLACK = (("3.7.1", crit_3_7_1), ("3.7.2", crit_3_7_2), ("3.7.3", crit_3_7_3),
          ("3.7.4", crit_3_7_4))


def thesis_verdict(c: Configuration, facts: OneAxisFacts | None = None,
                   model: str = "one-axis") -> ThesisVerdict:
    """The verdict of Chapter 3 for ``c`` (see the module docstring for the rules)."""
    fa = facts if facts is not None else one_axis_facts(c)
    km = fa.k * fa.m
    if fa.n == km:
        return _single(model, fa, crit_3_3_1(fa), "3.3.1", "3.5.10", "n = km")
    if fa.n > km:
        return _single(model, fa, crit_3_6_1(fa), "3.6.1", "3.6.2", "n > km")
    hits = [(num, w) for num, crit in _SLACK if (w := crit(fa)) is not None]
    if hits:
        nums = tuple(num for num, _ in hits)
        return ThesisVerdict(model, fa.cls, "unsolvable", nums,
                             f"n < km and the criterion of Theorem {', '.join(nums)} holds",
                             {"criteria": {num: w for num, w in hits}, **fa.axis_witness()})
    return ThesisVerdict(model, fa.cls, "solvable", ("3.7.5",),
                         "n < km and none of the criteria of Theorems 3.7.1-3.7.4 holds, so "
                         "AlgoSlack applies (Theorem 3.7.5)", {"class": fa.cls, **fa.axis_witness()})


def _single(model: str, fa: OneAxisFacts, hit: dict[str, Any] | None, imp: str, alg: str,
            regime: str) -> ThesisVerdict:
    if hit is not None:
        return ThesisVerdict(model, fa.cls, "unsolvable", (imp,),
                             f"{regime}, C(0) in I5 (F and R symmetric about the y-axis, a fixed "
                             f"point on it, no robot on it) and k = {fa.k} is odd "
                             f"(Theorem {imp})", hit)
    why = ("k is even" if fa.cls == OneAxisClass.I5 else f"C(0) is in {fa.cls}, not I5")
    return ThesisVerdict(model, fa.cls, "solvable", (alg,),
                         f"{regime} and the criterion of Theorem {imp} fails ({why}), so the "
                         f"algorithm of Theorem {alg} applies", {"class": fa.cls,
                                                                **fa.axis_witness()})
