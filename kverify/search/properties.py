"""Properties attached to claims, for ``kverify search --claim ID`` and the claims runner.

A :class:`Property` is a hypothesis strategy of configurations plus a predicate that returns a
:class:`Verdict` (holds or not, with the reason). Predicates implement the thesis's criterion
literally and compare it with an independent computation; they never read the answer from the
thesis's text.

Examples
--------
>>> from kverify.geometry import pt
>>> from kverify.configuration import Configuration
>>> c = Configuration(robots=(pt(-1, 5), pt(1, 5), pt(-2, 6), pt(2, 6)),
...                   fixed=(pt(0, 0), pt(-4, 0), pt(4, 0)), k=3)    # I5, k = 3, n = 4 < 9
>>> PROPERTIES["thm-3.7.4"].check(c).holds
True
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

from hypothesis import strategies as st

from .. import strategies as S
from ..configuration import Configuration
from ..geometry import norm2
from ..geometry.radii import rho_no_axis, rho_one_axis
from ..numbers import sign

__all__ = ["Verdict", "Property", "PROPERTIES", "mirror_parameters"]


@dataclass(frozen=True)
class Verdict:
    """Whether the property holds on one configuration, and why (always a sentence)."""

    holds: bool
    reason: str
    data: dict = field(default_factory=dict)


@dataclass(frozen=True)
class Property:
    """A property of configurations attached to the claim ``claim``."""

    claim: str
    name: str
    description: str
    strategy: Callable[[], st.SearchStrategy[Configuration]]
    check: Callable[[Configuration], Verdict]


def mirror_parameters(c: Configuration) -> tuple[int, int, int, int] | None:
    """``(n, k, m_1, |F_y|)`` for a configuration in I4 or I5, else None (Section 3.7.1).

    Uses the independent mirror test of :mod:`kverify.strategies`, not :mod:`kverify.symmetry`.
    """
    ax = c.centroid().x
    if not (S.is_mirror_symmetric_y(c.fixed, ax) and S.is_mirror_symmetric_y(c.robots, ax)):
        return None
    if any(sign(r.x - ax) == 0 for r in c.robots):
        return None
    fy = sum(1 for f in c.fixed if sign(f.x - ax) == 0)
    return c.n, c.k, (c.m - fy) // 2, fy


def _orbit_agreement(claim: str) -> Callable[[Configuration], Verdict]:
    from ..proofs.orbitcount import Params, symmetric_final_exists, thesis_unsolvable, witness_split

    def check(c: Configuration) -> Verdict:
        p = mirror_parameters(c)
        if p is None:
            return Verdict(True, "not in I4/I5 with R_y empty: the mirror argument does not apply")
        n, k, m1, fy = p
        cid, unsolvable = thesis_unsolvable(n, k, m1, fy)
        exists = symmetric_final_exists(n, k, m1, fy)
        data = {"n": n, "k": k, "m1": m1, "fy": fy, "class": Params(*p).cls,
                "decided_by": cid, "thesis_unsolvable": unsolvable,
                "symmetric_final_exists": exists, "split": witness_split(n, k, m1, fy)}
        if cid != claim:
            return Verdict(True, f"decided by {cid}, not {claim}", data)
        ok = unsolvable != exists
        why = (f"{cid}: thesis says {'unsolvable' if unsolvable else 'solvable'}; a mirror-"
               f"symmetric final configuration without robots on the y-axis "
               f"{'exists' if exists else 'does not exist'} (orbit count)")
        return Verdict(ok, why, data)

    return check


def _radius_one_axis(c: Configuration) -> Verdict:
    """Section 3.2: circles C(f, rho) pairwise >= rho apart; off-axis circles off the y-axis."""
    rho = rho_one_axis(c.fixed)
    if rho is None:
        return Verdict(True, "rho undefined (m = 1 or F = F_y)")
    ax = c.centroid().x
    r2 = rho * rho
    for i, f in enumerate(c.fixed):
        for j in range(i):
            if sign(norm2(f - c.fixed[j]) - 9 * r2) < 0:
                return Verdict(False, f"d(f{i}, f{j}) < 3 rho", {"pair": [j, i]})
        dx = f.x - ax
        if sign(dx) != 0 and sign(dx * dx - 9 * r2) < 0:
            return Verdict(False, f"f{i} is off the y-axis but closer than 3 rho to it", {"f": i})
    return Verdict(True, "all circles >= rho apart and off-axis circles >= 2 rho off the axis")


def _radius_no_axis(c: Configuration) -> Verdict:
    """Section 4.2: circles C(f, rho_1/3) pairwise >= rho apart (translated and rotated F)."""
    rho = rho_no_axis(c.fixed)
    if rho is None:
        return Verdict(True, "rho undefined (m = 1)")
    for i, f in enumerate(c.fixed):
        for j in range(i):
            if sign(norm2(f - c.fixed[j]) - 9 * rho * rho) < 0:
                return Verdict(False, f"d(f{i}, f{j}) < 3 rho", {"pair": [j, i]})
    return Verdict(True, "all circles >= rho apart")


def _one_axis_mix() -> st.SearchStrategy[Configuration]:
    return st.one_of(S.one_axis_configurations("I5", "n<km"), S.one_axis_configurations("I4", "n<km"))


def _orbit_property(claim: str, cls: str) -> Property:
    return Property(claim, "mirror-orbit-count",
                    f"on {cls} configurations with n < km, {claim}'s criterion says unsolvable "
                    "exactly when no mirror-symmetric final-with-slack configuration without "
                    "robots on the y-axis exists (the argument of Theorem 3.3.1)",
                    (lambda: S.one_axis_configurations(cls, "n<km", max_k=4))
                    if cls != "I4/I5" else _one_axis_mix, _orbit_agreement(claim))


PROPERTIES: dict[str, Property] = {
    "thm-3.7.1": _orbit_property("thm-3.7.1", "I4"),
    "thm-3.7.2": _orbit_property("thm-3.7.2", "I5"),
    "thm-3.7.3": _orbit_property("thm-3.7.3", "I5"),
    "thm-3.7.4": _orbit_property("thm-3.7.4", "I5"),
    "def-3.2-radius": Property(
        "def-3.2-radius", "radius-gaps", "rho = min(rho_1, rho_2)/3 keeps circles >= rho apart "
        "and off-axis circles >= 2 rho off the y-axis (exact)",
        lambda: st.one_of(S.asymmetric_configurations(),
                          S.symmetric_configurations("mirror", fixed_on_axis=None)),
        _radius_one_axis),
    "def-4.2-radius": Property(
        "def-4.2-radius", "radius-gaps", "rho = rho_1/3 keeps circles >= rho apart (exact, "
        "configurations moved by exact isometries)",
        lambda: S.symmetric_configurations("rot3", transform=True), _radius_no_axis),
}
"""The registered properties, by claim id."""
