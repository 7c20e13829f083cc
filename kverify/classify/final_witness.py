"""Symmetric final configurations (the "no obstruction" witness) and an independent final check.

When the obstruction check finds no obstruction, :func:`construct_final` builds, exactly, a
final configuration invariant under the adversary's group ``H`` with every robot in a free
orbit: for each orbit of fixed points to saturate it picks ``k / |H_f|`` seed points on
``C(f, rho)`` (rational unit vectors ``((1 - t^2)/(1 + t^2), 2t/(1 + t^2))``, so no trigonometry)
and maps them by every element of ``H``; the remaining robots (surplus or slack) are free
orbits far outside every circle. :func:`is_final` checks the result against the definitions
(Sections 3.2.1, 3.6.2, 3.7.2, 4.2.5, 5.2.2) without using the group.

Fat robots (Chapter 6) need regular k-gons of side 2 on circles of radius ``1/sin(pi/k)``:
:func:`construct_fat_final` puts, around each fixed point to saturate, the k-gon whose first
vertex lies at angle ``pi/k`` from an axis of ``H_f`` (so every axis bisects an edge and no
vertex is fixed) and maps it by ``H``; :func:`is_fat_final` checks Section 6.2.1 directly (k
centres per circle, pairwise at least 2 apart, hence a regular k-gon). Only k whose
``sin(pi/k)`` kverify builds with square roots are constructed.

Layer 3 (classify).

Examples
--------
>>> from kverify.configuration import Configuration
>>> from kverify.geometry import pt
>>> from kverify.classify.obstruction import obstruction, y_axis_group
>>> c = Configuration(robots=(pt(-1, 1), pt(1, 1)), fixed=(pt(0, 2), pt(0, -2)), k=2)
>>> ob = obstruction(c, y_axis_group(c))
>>> ob.found, ob.p1
(False, 1)
>>> d = construct_final(c, ob, model_rho(c, "one-axis"))
>>> is_final(d, model_rho(c, "one-axis"), n_expected=2)
(True, 'final with slack: 1 saturated circle(s), p1 = 1')
"""

from __future__ import annotations

from typing import Any, Sequence

from ..configuration import Configuration
from ..geometry import Point
from ..numbers import Q, Real, sign, to_str
from .obstruction import Element, ObstructionResult

__all__ = ["model_rho", "construct_final", "is_final", "final_witness", "unit_point",
           "construct_fat_final", "is_fat_final"]


def model_rho(c: Configuration, model: str) -> Real:
    """The circle radius of the model (:meth:`kverify.models.spec.ModelSpec.rho`; 1 when the
    thesis's formula is undefined, m = 1)."""
    from ..models.spec import model_spec

    r = model_spec(model).rho(list(c.fixed), c.k)
    return r if r is not None else Q(1)


def unit_point(t: Real) -> Point:
    """The rational point ``((1 - t^2)/(1 + t^2), 2t/(1 + t^2))`` of the unit circle."""
    d = 1 + t * t
    return Point((1 - t * t) / d, 2 * t / d)


_SPREAD = (Q(1, 5), Q(5, 3), Q(-3, 4), Q(-4), Q(3, 7), Q(7, 2), Q(-2, 9), Q(-9, 5),
           Q(2, 3), Q(6), Q(-1, 2), Q(-7, 3))


def _params() -> Any:
    """Rational half-angle tangents spread around the circle, never repeating."""
    i = 0
    while True:
        yield _SPREAD[i % len(_SPREAD)] + Q(i // len(_SPREAD), 97)
        i += 1


def _orbit_points(H: Sequence[Element], p: Point) -> list[Point] | None:
    """The ``H``-images of ``p``, or None when some non-identity element fixes ``p``."""
    pts = [e.iso.apply(p) for e in H]  # type: ignore[union-attr]
    for a in range(len(pts)):
        for b in range(a + 1, len(pts)):
            if pts[a] == pts[b]:
                return None
    return pts


def _fresh(points: list[Point], placed: list[Point]) -> bool:
    return all(p != q for p in points for q in placed)


def _l1_radius(c: Configuration) -> Real:
    fc = c.centroid()
    total: Real = Q(1)
    for f in c.fixed:
        total = total + abs(f.x - fc.x) + abs(f.y - fc.y)
    return 10 * total


def construct_final(c: Configuration, ob: ObstructionResult, rho: Real,
                    visibility: bool = False, tries: int = 40) -> Configuration:
    """An ``H``-invariant final configuration with free robot orbits (``ob.found`` is False).

    With ``visibility`` (opaque models) the seeds are re-drawn until no robot lies between two
    others and no robot hides a fixed point (Section 5.2.2's ``VR = n``, ``VF = m``).
    """
    if ob.found or ob.plan is None:
        raise ValueError("there is an obstruction: no invariant final configuration exists")
    H = ob.adversary
    gen = _params()
    for _ in range(tries):
        robots = _attempt(c, ob, H, rho, gen)
        if robots is None:
            continue
        d = c.with_robots(robots)
        if not visibility or _visible(d):
            return Configuration(robots=tuple(robots), fixed=c.fixed, k=c.k,
                                 name=(c.name or "config") + "-symmetric-final")
    raise RuntimeError("no symmetric final configuration found within the tries")


def _attempt(c: Configuration, ob: ObstructionResult, H: Sequence[Element], rho: Real,
             gen: Any) -> list[Point] | None:
    placed: list[Point] = []
    for orb in ob.plan or ():
        j = orb[0]
        f = c.fixed[j]
        stab = sum(1 for e in H if e.perm[c.n + j] == c.n + j)
        for _ in range(c.k // stab):
            pts = _seed_orbit(H, lambda t, f=f: f + unit_point(t) * rho, placed, gen)
            if pts is None:
                return None
            placed.extend(pts)
    extra = c.n - len(placed)
    if extra % len(H) != 0 or extra < 0:
        return None
    far = _l1_radius(c)
    fc = c.centroid()
    for _ in range(extra // len(H)):
        pts = _seed_orbit(H, lambda t, r=far: fc + unit_point(t) * r, placed, gen)
        if pts is None:
            return None
        placed.extend(pts)
        far = far + 1
    return placed


def _seed_orbit(H: Sequence[Element], at: Any, placed: list[Point], gen: Any
                ) -> list[Point] | None:
    for _ in range(20):
        pts = _orbit_points(H, at(next(gen)))
        if pts is not None and _fresh(pts, placed):
            return pts
    return None


def _visible(c: Configuration) -> bool:
    """Mutual visibility with zero knowledge (:func:`kverify.models.visibility.mutually_visible`):
    no robot between two others, none hiding a fixed point."""
    from ..models.visibility import mutually_visible

    return mutually_visible(c.robots, c.fixed, "obstructed", "zero", False)


def is_final(c: Configuration, rho: Real, n_expected: int | None = None,
             visibility: bool = False) -> tuple[bool, str]:
    """Check the final-configuration definitions directly (no group is used): THE goal test
    (:func:`kverify.models.goal.explain_goal`) for the regime's goal.

    n = km: every robot on a circle, circles disjoint, exactly k distinct robots on each.
    n > km: exactly k on each circle (surplus anywhere else). n < km: exactly
    ``p_1 = floor(n/k)`` saturated circles. With ``visibility``: all robots see each other and
    every fixed point (zero knowledge, the strictest reading of Section 5.2.2).
    """
    from ..models.goal import default_goal, explain_goal

    if n_expected is not None and c.n != n_expected:
        return False, f"{c.n} robots, expected {n_expected}"
    return explain_goal(default_goal(c.n, c.k, c.m), c.fixed, c.robots, c.k, rho,
                        "obstructed" if visibility else "unlimited", "zero")


def final_witness(c: Configuration, model: str, ob: ObstructionResult) -> dict[str, Any]:
    """The JSON witness for "no obstruction": the symmetric final configuration and its checks."""
    from ..fileformat import to_dict
    from ..models import MODELS

    info = MODELS[model]
    if info.fat:
        return _fat_witness(c, ob)
    rho = model_rho(c, model)
    vis = info.opaque
    try:
        d = construct_final(c, ob, rho, visibility=vis)
    except (RuntimeError, ValueError) as e:
        return {"built": False, "reason": str(e)}
    ok, why = is_final(d, rho, c.n, visibility=vis)
    return {"built": True, "rho": to_str(rho), "configuration": to_dict(d),
            "is_final": ok, "check": why, "group_order": len(ob.adversary)}


def _axis_dir(e: Element) -> Point:
    """A direction of the axis of the reflection ``e`` (linear part ``[[a, b], [b, -a]]``)."""
    g = e.iso
    d = Point(1 + g.a, g.c)  # type: ignore[union-attr]
    if sign(d.x) == 0 and sign(d.y) == 0:
        d = Point(g.b, 1 - g.a)  # type: ignore[union-attr]
    return d


def _kgon(f: Point, rho: Real, k: int, stab: Sequence[Element]) -> list[Point]:
    """The regular k-gon of side 2 around ``f``, invariant and free under ``stab``."""
    from ..geometry import rotate_vector, unit
    from ..geometry.radii import cos_two_pi_over, sin_pi_over
    from ..numbers import sqrt

    refl = [e for e in stab if e.reflection]
    if k == 1:
        return [f + Point(Q(0), rho)]
    sp = sin_pi_over(k)
    cp = sqrt(1 - sp * sp)
    u = unit(_axis_dir(refl[0])) if refl else Point(Q(1), Q(0))
    u = rotate_vector(u, cp, sp)                    # pi/k off the axis
    c2, s2 = cos_two_pi_over(k), 2 * sp * cp        # rotation by 2 pi / k
    out = []
    for _ in range(k):
        out.append(f + u * rho)
        u = rotate_vector(u, c2, s2)
    return out


def construct_fat_final(c: Configuration, ob: ObstructionResult) -> Configuration:
    """An ``H``-invariant uniform final configuration (regular k-gons) with free robot orbits.

    Surplus or slack robots (outside Chapter 6, n != km) are free orbits far away.
    """
    from ..geometry.radii import constructible_k, rho_fat

    if ob.found or ob.plan is None:
        raise ValueError("there is an obstruction: no invariant final configuration exists")
    if not constructible_k(c.k):
        raise ValueError(f"sin(pi/{c.k}) is not built with square roots by kverify")
    rho = rho_fat(c.k)
    H = ob.adversary
    placed: list[Point] = []
    for orb in ob.plan:
        j = orb[0]
        stab = [e for e in H if e.perm[c.n + j] == c.n + j]
        poly = _kgon(c.fixed[j], rho, c.k, stab)
        for q in orb:
            g = next(e for e in H if e.perm[c.n + j] == c.n + q)
            placed.extend(g.iso.apply(p) for p in poly)  # type: ignore[union-attr]
    extra = c.n - len(placed)
    if extra < 0 or extra % len(H) != 0:
        raise ValueError("robot count does not fit the plan")
    gen, far, fc = _params(), _l1_radius(c) * 10, c.centroid()
    for _ in range(extra // len(H)):
        pts = _seed_orbit(H, lambda t, r=far: fc + unit_point(t) * r, placed, gen)
        if pts is None:
            raise RuntimeError("could not place the surplus robots")
        placed.extend(pts)
        far = far + 10
    return Configuration(robots=tuple(placed), fixed=c.fixed, k=c.k,
                         name=(c.name or "config") + "-symmetric-uniform-final")


def is_fat_final(c: Configuration, n_expected: int | None = None) -> tuple[bool, str]:
    """Section 6.2.1 checked directly by THE goal test (``uniform``,
    :func:`kverify.models.goal.explain_goal`): disks disjoint (centres >= 2 apart), exactly k
    centres on every ``C(f, rho)`` (n >= km) or exactly ``floor(n/k)`` such circles (n < km),
    and on every saturated circle the k centres pairwise >= 2 apart, which on a circle of
    radius ``1/sin(pi/k)`` means a regular k-gon of side 2."""
    from ..models.spec import model_spec

    if n_expected is not None and c.n != n_expected:
        return False, f"{c.n} robots, expected {n_expected}"
    return model_spec("fat-one-axis").explain_goal("uniform", c.fixed, c.robots, c.k)


def _fat_witness(c: Configuration, ob: ObstructionResult) -> dict[str, Any]:
    from ..fileformat import to_dict
    from ..geometry.radii import rho_fat

    try:
        d = construct_fat_final(c, ob)
    except (RuntimeError, ValueError) as e:
        return {"built": False, "reason": str(e)}
    ok, why = is_fat_final(d, c.n)
    return {"built": True, "rho": to_str(rho_fat(c.k)), "configuration": to_dict(d),
            "is_final": ok, "check": why, "group_order": len(ob.adversary)}
