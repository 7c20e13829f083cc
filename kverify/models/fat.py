"""Fat-robot models: ``fat-one-axis`` (Chapter 6) and the unsolved ``fat-no-axis``,
``fat-opaque`` (Table 7.1).

* Classes (Section 6.2): J1 (F asymmetric about the y-axis), J2 (F symmetric, ``F_y = {}``),
  J3 (F symmetric, ``F_y != {}``).
* U4 (Theorem 6.3.1): k odd, ``C(0) in J3``, R symmetric about the y-axis, ``R_y(0) = {}``.
  Otherwise Theorem 6.5.7 (AlgorithmFatRobot) claims solvable.
* Radius (Section 6.2.2): ``rho = 1/sin(pi/k)``, 1 for k = 1. Model assumptions: the minimum
  distance between two fixed points is at least ``2(rho + 1)`` (line 2490) and the unit disks
  of the robots do not overlap (centres at least 2 apart). A failed assumption gives ``open``
  with the failed precondition as witness.
* Unsafe configuration and pivot positions (Definition 6.2.1): literally "k odd and
  ``C(t) in I3``"; the pivot positions are the points of ``C(f, eta)`` with
  ``x - x(f) = +-1/2`` for the topmost ``f in F_y``. ``eta`` is undefined in the thesis;
  kverify takes ``eta = rho`` and the upper intersection (docs/interpretations.md, 6.2; the
  classifier's witness gives the default reading of ``fat.pivot-intersection``).
* Chapter 6 is stated for n = km; for n != km the verdict is ``open``.

Layer 3 (models).

Examples
--------
>>> from kverify.configuration import Configuration
>>> from kverify.geometry import pt
>>> c = Configuration(robots=(pt(-3, 0), pt(3, 0)), fixed=(pt(0, 10), pt(0, -10)), k=1)
>>> v = thesis_verdict(c, "fat-one-axis")
>>> v.cls, v.verdict, v.theorems
('J3', 'unsolvable', ('6.3.1',))
"""

from __future__ import annotations

from functools import lru_cache
from typing import Any

from ..configuration import Configuration
from ..geometry import Point, norm2
from ..numbers import Q, Real, sign, sqrt, to_str
from ..numbers.order import ExactKey
from .one_axis import OneAxisFacts, one_axis_facts
from ..vocabulary import Term
from .keys import ThesisVerdict

__all__ = ["FatClass", "FAT_CLASSES", "fat_class", "in_u4", "preconditions", "unsafe", "pivot_positions", "thesis_verdict",
           "fat_rho"]


class FatClass(Term):
    """The classes of Section 6.2 (fat robots, one-axis agreement), by the y-axis through F_c."""

    J1 = "J1"
    """F is not symmetric about the y-axis."""
    J2 = "J2"
    """F is symmetric about it and no fixed point lies on it."""
    J3 = "J3"
    """F is symmetric about it and ``F_y`` is non-empty."""


FAT_CLASSES: tuple[FatClass, ...] = tuple(FatClass)
"""``('J1', 'J2', 'J3')``."""


def fat_class(fa: OneAxisFacts) -> FatClass:
    """J1 / J2 / J3 (Section 6.2) from the one-axis facts."""
    if fa.cls == "I1":
        return FatClass.J1
    return FatClass.J3 if fa.fy else FatClass.J2


def in_u4(fa: OneAxisFacts) -> dict[str, Any] | None:
    """U4 (Theorem 6.3.1): k odd, J3, R symmetric about the y-axis, ``R_y = {}``."""
    if fa.k % 2 == 1 and fat_class(fa) == "J3" and fa.cls in ("I3", "I4", "I5") and not fa.ry:
        return {"class": "J3", "k": fa.k, **fa.axis_witness()}
    return None


def fat_rho(k: int) -> Real | None:
    """``rho = 1/sin(pi/k)`` exactly when kverify can build it with square roots, else None."""
    from ..geometry.radii import constructible_k, rho_fat

    return rho_fat(k) if constructible_k(k) else None


def _min_rho_bound_ok(d2: Real, k: int) -> bool:
    """``d >= 2(rho + 1)`` for non-constructible k, decided by rigorous balls.

    For such k, ``rho`` has degree at least 3 while ``d = sqrt(d2)`` has degree at most 2, so
    equality is impossible and a ball that excludes zero decides the strict sign exactly.
    """
    import flint

    from ..numbers import arb_of

    saved, prec = flint.ctx.prec, 64
    try:
        while True:
            flint.ctx.prec = prec
            rho = 1 / flint.arb.sin_pi(flint.arb(1) / k)
            diff = arb_of(d2, prec).sqrt() - 2 * (rho + 1)
            if diff > 0:
                return True
            if diff < 0:
                return False
            prec *= 2
    finally:
        flint.ctx.prec = saved


@lru_cache(maxsize=64)
def _spacing2(k: int) -> Real | None:
    """``(2(rho + 1))^2`` for constructible k, else None."""
    rho = fat_rho(k)
    return None if rho is None else 4 * (rho + 1) * (rho + 1)


def preconditions(c: Configuration) -> list[str]:
    """The failed model assumptions of Chapter 6 (empty when all hold)."""
    failed = []
    bound = _spacing2(c.k)
    for i, f in enumerate(c.fixed):
        for j in range(i + 1, c.m):
            d2 = norm2(c.fixed[j] - f)
            ok = (sign(d2 - bound) >= 0 if bound is not None
                  else _min_rho_bound_ok(d2, c.k))
            if not ok:
                failed.append(f"fixed points f{i} and f{j} are closer than 2(rho + 1)")
    for i, r in enumerate(c.robots):
        for j in range(i + 1, c.n):
            if sign(norm2(c.robots[j] - r) - 4) < 0:
                failed.append(f"unit disks of r{i} and r{j} overlap")
    return failed


def unsafe(fa: OneAxisFacts) -> dict[str, Any]:
    """Definition 6.2.1 literally (k odd and I3), and the J3 reading, both reported."""
    return {"literal_I3": fa.k % 2 == 1 and fa.cls == "I3",
            "J3_reading": fa.k % 2 == 1 and fat_class(fa) == "J3"}


def pivot_positions(c: Configuration, fa: OneAxisFacts,
                    side: str = "upper") -> list[dict[str, Any]] | None:
    """The pivot positions of Definition 6.2.1 with ``eta = rho``, the intersection above
    (``side="upper"``, the default reading of ``fat.pivot-intersection``) or below
    (``"lower"``) the topmost ``F_y`` point.

    None when ``F_y`` is empty (the definition needs a topmost fixed point on the y-axis) or
    when rho cannot be built exactly (non-constructible k).
    """
    if side not in ("upper", "lower"):
        raise ValueError(f"side={side!r}: not 'upper' or 'lower'")
    rho = fat_rho(c.k)
    if not fa.fy or rho is None:
        return None
    top = max(fa.fy, key=lambda j: ExactKey(c.fixed[j].y))
    f = c.fixed[top]
    half = Q(1, 2)
    dy = sqrt(rho * rho - half * half)
    if side == "lower":
        dy = -dy
    out = []
    for name, dx in (("rho_1", half), ("rho_2", -half)):
        p = Point(f.x + dx, f.y + dy)
        out.append({"name": name, "point": [to_str(p.x), to_str(p.y)], "fixed": f"f{top}",
                    "half_plane": 1 if dx > 0 else -1})
    return out


def thesis_verdict(c: Configuration, model: str, facts: OneAxisFacts | None = None,
                   failed: list[str] | None = None, disoriented_class: str | None = None,
                   witness: bool = True) -> ThesisVerdict:
    """The verdict for a fat-robot model (see the module docstring); ``failed`` is a
    precomputed :func:`preconditions` list. For the disoriented fat models the class is the
    Chapter 4 class of F (``disoriented_class``, e.g. FMULT): J1-J3 need an agreed y-axis.
    ``witness=False`` leaves out the pivot positions (exhaustive runs keep only the verdict)."""
    failed = preconditions(c) if failed is None else failed
    if model in ("fat-no-axis", "fat-opaque"):
        return ThesisVerdict(model, disoriented_class, "open", (),
                             "Table 7.1: the thesis leaves this model unsolved",
                             {"class": disoriented_class, "failed_preconditions": failed},
                             symmetric=False)
    fa = facts if facts is not None else one_axis_facts(c)
    cls = fat_class(fa)
    u4 = in_u4(fa)
    base: dict[str, Any] = {"class": cls, "U4": u4 is not None, "unsafe": unsafe(fa),
                            "failed_preconditions": failed}
    if model != "fat-one-axis":
        raise ValueError(f"not a fat model: {model!r}")
    base["pivot_positions"] = (pivot_positions(c, fa) if witness and any(base["unsafe"].values())
                               else None)
    if fa.n != fa.k * fa.m:
        return ThesisVerdict(model, cls, "open", (),
                             f"Chapter 6 is stated for n = km (here n = {fa.n}, km = "
                             f"{fa.k * fa.m})", base, symmetric=False)
    if failed:
        return ThesisVerdict(model, cls, "open", (),
                             "a model assumption of Chapter 6 fails: " + "; ".join(failed[:3]),
                             base, symmetric=False)
    if u4 is not None:
        return ThesisVerdict(model, cls, "unsolvable", ("6.3.1",),
                             f"C(0) in U4: J3, R symmetric about the y-axis, R_y = {{}}, k = "
                             f"{fa.k} odd (Theorem 6.3.1)", {**base, **u4})
    return ThesisVerdict(model, cls, "solvable", ("6.5.7",),
                         "C(0) not in U4, so AlgorithmFatRobot applies (Theorem 6.5.7)", base)
