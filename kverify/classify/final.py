"""Symmetric final configurations (the "no obstruction" witness) and an independent final check.

When the obstruction check finds no obstruction, :func:`construct_final` builds, exactly, a
final configuration invariant under the adversary's group ``H`` with every robot in a free
orbit: for each orbit of fixed points to saturate it picks ``k / |H_f|`` seed points on
``C(f, rho)`` (rational unit vectors ``((1 - t^2)/(1 + t^2), 2t/(1 + t^2))``, so no trigonometry)
and maps them by every element of ``H``; the remaining robots (surplus or slack) are free
orbits far outside every circle. :func:`is_final` checks the result against the definitions
(Sections 3.2.1, 3.6.2, 3.7.2, 4.2.5, 5.2.2) without using the group.

Fat robots (Chapter 6) need regular k-gons; that construction is not implemented here, and the
witness then reports the counting plan only.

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
(True, 'final: 1 saturated circle(s), p1 = 1')
"""

from __future__ import annotations

from typing import Any, Sequence

from ..configuration import Configuration
from ..geometry import Point, cross, dot, norm2
from ..numbers import Q, Real, sign, to_str
from .obstruction import Element, ObstructionResult

__all__ = ["model_rho", "construct_final", "is_final", "final_witness", "unit_point"]


def model_rho(c: Configuration, model: str) -> Real:
    """The circle radius of the model (1 when the thesis's formula is undefined, m = 1)."""
    from ..geometry.radii import rho_no_axis, rho_one_axis

    if model in ("one-axis",):
        r = rho_one_axis(list(c.fixed))
    else:
        r = rho_no_axis(list(c.fixed))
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
            pts = _seed_orbit(H, lambda t: f + unit_point(t) * rho, placed, gen)
            if pts is None:
                return None
            placed.extend(pts)
    extra = c.n - len(placed)
    if extra % len(H) != 0 or extra < 0:
        return None
    far = _l1_radius(c)
    fc = c.centroid()
    for _ in range(extra // len(H)):
        pts = _seed_orbit(H, lambda t: fc + unit_point(t) * far, placed, gen)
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


def _between(p: Point, a: Point, b: Point) -> bool:
    """True when ``p`` lies strictly inside the segment ``ab``."""
    return sign(cross(b - a, p - a)) == 0 and sign(dot(p - a, p - b)) < 0


def _visible(c: Configuration) -> bool:
    R = c.robots
    for i, a in enumerate(R):
        for j in range(i + 1, len(R)):
            if any(_between(R[x], a, R[j]) for x in range(len(R)) if x not in (i, j)):
                return False
        for f in c.fixed:
            if any(_between(R[x], a, f) for x in range(len(R)) if x != i):
                return False
    return True


def is_final(c: Configuration, rho: Real, n_expected: int | None = None,
             visibility: bool = False) -> tuple[bool, str]:
    """Check the final-configuration definitions directly (no group is used).

    n = km: every robot on a circle, circles disjoint, exactly k distinct robots on each.
    n > km: exactly k on each circle (surplus anywhere else). n < km: exactly
    ``p_1 = floor(n/k)`` saturated circles. With ``visibility``: all robots see each other and
    every fixed point.
    """
    if n_expected is not None and c.n != n_expected:
        return False, f"{c.n} robots, expected {n_expected}"
    r2 = rho * rho
    for i, f in enumerate(c.fixed):
        for g in c.fixed[i + 1:]:
            if sign(norm2(g - f) - 4 * r2) <= 0:
                return False, "two circles C(f, rho) meet"
    counts = [sum(1 for r in c.robots if sign(norm2(r - f) - r2) == 0) for f in c.fixed]
    on_any = sum(counts)
    km = c.k * c.m
    if visibility and not _visible(c):
        return False, "some robot is hidden (mutual visibility fails)"
    if c.n == km:
        ok = on_any == c.n and all(x == c.k for x in counts)
        return ok, ("final: every circle holds exactly k robots" if ok
                    else f"circle counts {counts}, k = {c.k}")
    if c.n > km:
        ok = all(x == c.k for x in counts)
        return ok, (f"final with surplus: every circle holds exactly k robots" if ok
                    else f"circle counts {counts}, k = {c.k}")
    p1 = c.n // c.k
    sat = sum(1 for x in counts if x == c.k)
    return sat == p1, f"final: {sat} saturated circle(s), p1 = {p1}"


def final_witness(c: Configuration, model: str, ob: ObstructionResult) -> dict[str, Any]:
    """The JSON witness for "no obstruction": the symmetric final configuration and its checks."""
    from ..fileformat import to_dict
    from ..models import MODELS

    info = MODELS[model]
    if info.fat:
        return {"built": False, "reason": "regular k-gon construction for fat robots is not "
                "implemented; the counting plan is the witness"}
    rho = model_rho(c, model)
    vis = info.opaque
    try:
        d = construct_final(c, ob, rho, visibility=vis)
    except (RuntimeError, ValueError) as e:
        return {"built": False, "reason": str(e)}
    ok, why = is_final(d, rho, c.n, visibility=vis)
    return {"built": True, "rho": to_str(rho), "configuration": to_dict(d),
            "is_final": ok, "check": why, "group_order": len(ob.adversary)}
