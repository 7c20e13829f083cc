"""Cross-check of Subprocedure 3.1 (MovetoDestination, Section 3.4.4) on the branches whose
destination the text fixes without a choice: a recount of each destination from the words of
the text, against :func:`kverify.algorithms.movetodest.move_to_destination`.

The text (seed lines ~560-612): a candidate ``r_i`` with ``d(r_i, f_j) < rho`` "moves radially
outward along ``l_ji``" to ``q`` on ``C(f_j, rho)`` (line 5); with ``d > rho`` and a segment
``r_i f_j`` that cuts no saturated circle it moves to ``p(t) = C(f_j, rho) n r_i f_j`` (line 25);
when the segment cuts a saturated circle ``C(f_u, rho)`` it moves to the nearest intersection
``q`` (line 43). Each recount is by the defining property, not by the implementation's formula:

* line 5: the point ``D`` with ``|D - f|^2 = rho^2`` on the line through ``f`` and ``r_i`` on the
  far side of ``r_i`` from ``f`` (``D x f = 0``, ``D . f < 0``);
* line 25: the point ``D`` with ``|D - f|^2 = rho^2`` on the open segment ``r_i f`` (``D x f = 0``,
  ``0 < D . f < |f|^2``);
* line 43: ``D = t f`` for the least root ``t`` in ``(0, 1]`` of ``|t f - g|^2 = rho^2`` over the
  saturated fixed points ``g`` (the quadratic solved here; a tangency, a double root, counts as a
  cut, as kverify reads "cuts": docs/interpretations.md 3.4.4);
* on ``C(f_j, rho)``: no case applies and the candidate stays.

**Not covered** (the evidence is partial): the branches for an occupied destination (lines 9, 15,
28, 34, 46-47: turns by pi/4, bisectors towards the nearest robot, tangents), where the text
leaves sides and tie-breaks to kverify's readings, and a candidate standing on ``f_j`` itself
(``l_ji`` undefined). The candidate is at the origin of its frame (as in the implementation).
"""

from __future__ import annotations

from typing import Any, Callable, Iterator

from ..geometry import Point, cross, dot, norm2
from ..numbers import Q, sign, sqrt

__all__ = ["BOUND_MOVE", "PROPERTY_MOVE", "move_items", "move_checks", "recount_cut"]

_RHOS = (Q(1), Q(3, 2))
_SPAN = range(-3, 4)

BOUND_MOVE = ("the candidate at the origin, f_j every point of the grid [-3, 3]^2 but the origin, "
              "rho in {1, 3/2}, no other robot; no saturated fixed point, or one or two of them "
              "among (2, 0), (0, 2), (-1, 1), (1, -2), (2, 2) (not f_j); no half-plane "
              "restriction")
PROPERTY_MOVE = ("Subprocedure 3.1 (Section 3.4.4) where the text fixes the destination: lines 5 "
                 "(inside), 25 (outside, no saturated circle cut) and 43 (the nearest crossing "
                 "of a saturated circle) and the stay on C(f_j, rho), against recounts from the "
                 "text's definitions (partial: the occupied-destination branches, lines 9-47, "
                 "are not recounted)")

_SATURATED = (Point(Q(2), Q(0)), Point(Q(0), Q(2)), Point(Q(-1), Q(1)), Point(Q(1), Q(-2)),
              Point(Q(2), Q(2)))


def move_items() -> Iterator[tuple[Point, Any, tuple[Point, ...]]]:
    """``(f_j, rho, saturated fixed points)`` items of :data:`BOUND_MOVE`."""
    for rho in _RHOS:
        for x in _SPAN:
            for y in _SPAN:
                f = Point(Q(x), Q(y))
                if x == 0 and y == 0:
                    continue
                sats = [g for g in _SATURATED if g != f]
                yield f, rho, ()
                for i, g in enumerate(sats):
                    yield f, rho, (g,)
                    for h in sats[i + 1:]:
                        yield f, rho, (g, h)


def recount_cut(f: Point, rho: Any, sats: tuple[Point, ...]) -> Point | None:
    """The nearest point ``t f`` (``0 < t <= 1``) of the segment from the origin to ``f`` on a
    circle ``C(g, rho)``, ``g`` in ``sats``: the least root of ``a t^2 - 2 b t + c = 0`` with
    ``a = |f|^2``, ``b = f . g``, ``c = |g|^2 - rho^2`` (a double root counts)."""
    a = norm2(f)
    best = None
    for g in sats:
        b, c = dot(f, g), norm2(g) - rho * rho
        disc = b * b - a * c
        if sign(disc) < 0:
            continue
        s = sqrt(disc)
        for t in sorted(((b - s) / a, (b + s) / a), key=_key):
            if sign(t) > 0 and sign(t - 1) <= 0:
                if best is None or sign(t - best) < 0:
                    best = t
                break
    return None if best is None else Point(f.x * best, f.y * best)


def _key(x: Any) -> Any:
    from ..numbers.order import ExactKey

    return ExactKey(x)


def move_checks(item: tuple[Point, Any, tuple[Point, ...]], rec: Callable[..., None]) -> None:
    """Subprocedure 3.1 on one item (module docstring): the implementation's destinations
    against the recount of the branch the text's conditions select."""
    from ..algorithms.movetodest import Target, move_to_destination

    claim = "def-3.4.4-move"
    f, rho, sats = item
    got, why = move_to_destination(Target(f, rho, (), sats))
    what = (f"f_j = ({', '.join(f.strs())}), rho = {rho}, saturated "
            f"{[g.strs() for g in sats]}: {got} ({why})")
    d = sign(norm2(f) - rho * rho)
    if d == 0:
        rec(claim, "on C(f_j, rho): stay", got == [Point(Q(0), Q(0))], what, positive=True)
        return
    if len(got) != 1:
        rec(claim, f"line {'5' if d < 0 else '25/43'}: one destination", False, what)
        return
    D = got[0]
    on = sign(norm2(D - f) - rho * rho) == 0 and sign(cross(D, f)) == 0
    if d < 0:
        rec(claim, "line 5: q on l_ji beyond r_i", on and sign(dot(D, f)) < 0, what,
            positive=True)
        return
    cut = recount_cut(f, rho, sats)
    if cut is None:
        ok = on and sign(dot(D, f)) > 0 and sign(dot(D, f) - norm2(f)) < 0
        rec(claim, "line 25: p(t) on the segment r_i f_j", ok, what, positive=True)
    else:
        rec(claim, "line 43: the nearest crossing of a saturated circle", D == cut,
            f"{what}; recount {cut}", positive=True)
