"""Cross-check of Definition 6.2.1 (unsafe configurations, pivot positions) under the readings
of what it leaves undefined.

Definition 6.2.1 (seed line 2492): "If k is some odd integer and C(t) in I_3, then C(t) is said
to be an unsafe configuration ... Suppose f in F_y be the topmost fixed point. Let rho_1 in H_1 be
the point such that rho_1 in C(f, eta) and x(rho_1) - x(f) = 1/2 unit distance. Similarly, let
rho_2 be such a point in H_2." Three things are not defined: ``eta`` (never defined), which of the
two points of ``C(f, eta)`` on the vertical ``x = x(f) + 1/2`` is meant, and whether ``I_3`` (a
Chapter 3 class: R symmetric with a robot on the axis) or ``J_3`` is meant (reading
``fat.unsafe``; PivotSelection case 2 handles unsafe configurations with ``R_y = {}``, which
``I_3`` excludes). kverify reads ``eta = rho = 1/sin(pi/k)`` and the upper point
(``docs/interpretations.md`` "6.2 Pivot position").

What is checked, on every congruence class of the 3x3 patch (``1 <= n <= 4`` robots,
``1 <= m <= 3`` fixed points) with ``k in {1, 2, 3}``:

* **unsafe** -- :func:`kverify.algorithms.fat.algorithm_fat_robot.is_unsafe` under both readings
  of ``fat.unsafe`` against a recount (k odd; F mirrored about the vertical through ``F_c``;
  a fixed point on it; for ``I3`` also R mirrored and a robot on it);
* **pivot positions** -- the algorithm's
  (:func:`kverify.algorithms.fat.pivot_selection.pivot_positions`) and the classifier's
  (:func:`kverify.models.fat.pivot_positions`) points against the recount: on ``C(f, rho)``
  exactly, ``x - x(f) = +-1/2``, above ``f``, the local ``+x`` side first;
* **frames** -- the robots agree on the y-axis only: under the mirror ``x -> -x`` (and a
  translation) the two positions are exchanged, and they follow a translation.

Every unsafe configuration (under either reading) counts as a gap case (``eta`` undefined, two
candidate points), and the configurations on which the two readings of ``unsafe`` differ are
counted.
"""

from __future__ import annotations

from typing import Any, Callable, Iterator

from ..geometry import Point, norm2
from ..numbers import Q, sign

__all__ = ["GAP_TEXT", "pivot_items", "pivot_checks", "recount_unsafe", "recount_pivots",
           "MIRROR", "BOUND_PIVOTS"]

BOUND_PIVOTS = ("every congruence class on the 3x3 square patch with 1 <= n <= 4 robots and "
                "1 <= m <= 3 fixed points, each with k in {1, 2, 3}, and its mirror image "
                "x -> -x and a translation (the fat robots agree on the y-axis only)")

GAP_TEXT = {
    "def-6.2.1": {
        "passage": "seed line 2492 (Definition 6.2.1): 'If k is some odd integer and C(t) in "
                   "I_3, then C(t) is said to be an unsafe configuration ... Let rho_1 in H_1 be "
                   "the point such that rho_1 in C(f, eta) and x(rho_1) - x(f) = 1/2 unit "
                   "distance'",
        "missing": "eta (never defined; kverify: eta = rho = 1/sin(pi/k)), which of the two "
                   "points of C(f, eta) on x = x(f) + 1/2 (kverify: the upper one), and I_3 "
                   "versus J_3 (reading fat.unsafe)",
        "phrase": "unsafe configurations (under either reading of fat.unsafe), on each of "
                  "which the pivot positions need the undefined eta and a choice of "
                  "intersection"},
}

MIRROR = ((Q(-1), Q(0), Q(0), Q(1)), Q(1), Point(Q(3), Q(-2)))
"""The mirror x -> -x followed by a translation (orthogonal matrix, scale, translation)."""
SHIFT = ((Q(1), Q(0), Q(0), Q(1)), Q(1), Point(Q(5, 2), Q(7)))


def _move(g: tuple, p: Point) -> Point:
    m, s, t = g
    return Point(m[0] * p.x + m[1] * p.y, m[2] * p.x + m[3] * p.y) * s + t


def pivot_items() -> Iterator[tuple[Any, int]]:
    """(configuration, k) for every class of the definitions' 3x3 grid and k in {1, 2, 3}."""
    from .exhaustive import grid_configurations

    for c in grid_configurations(3, 4, 3, 1):
        for k in (1, 2, 3):
            yield c, k


def _mirrored(pts: tuple[Point, ...], x0: Any) -> bool:
    s = set(pts)
    return all(Point(2 * x0 - p.x, p.y) in s for p in pts)


def recount_unsafe(R: tuple[Point, ...], F: tuple[Point, ...], k: int, reading: str) -> bool:
    """Definition 6.2.1's ``unsafe`` from the text, under ``fat.unsafe=reading``."""
    if k % 2 == 0:
        return False
    x0 = sum((f.x for f in F), Q(0)) / len(F)
    if not _mirrored(F, x0) or not any(sign(f.x - x0) == 0 for f in F):
        return False                                           # not J3
    if reading == "J3":
        return True
    return _mirrored(R, x0) and any(sign(r.x - x0) == 0 for r in R)


def recount_pivots(F: tuple[Point, ...], k: int) -> tuple[Point, Point] | None:
    """The two pivot positions (local ``+x`` first) with ``eta = rho``, the upper points."""
    from ..geometry.radii import rho_fat
    from ..numbers import sqrt

    x0 = sum((f.x for f in F), Q(0)) / len(F)
    fy = [f for f in F if sign(f.x - x0) == 0]
    if not fy:
        return None
    top = fy[0]
    for f in fy[1:]:
        if sign(f.y - top.y) > 0:
            top = f
    rho = rho_fat(k)
    # the two points of C(top, rho) on x = x(top) + 1/2: y = y(top) +- sqrt(rho^2 - 1/4)
    dy = sqrt(rho * rho - Q(1, 4))
    return Point(top.x + Q(1, 2), top.y + dy), Point(top.x - Q(1, 2), top.y + dy)


def _classifier_points(R: tuple[Point, ...], F: tuple[Point, ...], k: int) -> list[Point] | None:
    from ..configuration import Configuration
    from ..models.fat import pivot_positions as model_pivots
    from ..models.one_axis import one_axis_facts
    from ..numbers.parse import parse_number

    c = Configuration(R, F, k)
    out = model_pivots(c, one_axis_facts(c))
    if out is None:
        return None
    return [Point(parse_number(p["point"][0]), parse_number(p["point"][1])) for p in out]


def _dumps(R: tuple, F: tuple, k: int) -> str:
    from ..configuration import Configuration
    from ..fileformat import dumps

    return dumps(Configuration(R, F, k))


def pivot_checks(item: tuple[Any, int], rec: Callable[..., None]) -> None:
    """Definition 6.2.1 on one (configuration, k) (module docstring)."""
    from ..algorithms.fat.algorithm_fat_robot import is_unsafe
    from ..algorithms.fat.pivot_selection import pivot_positions
    from ..algorithms.fat.view import FatView
    from ..geometry.radii import rho_fat
    from ..readings import Readings

    claim = "def-6.2.1"
    c, k = item
    R, F = tuple(c.robots), tuple(c.fixed)
    if not R:
        return
    what = _dumps(R, F, k)
    unsafe = {}
    for reading in ("J3", "I3"):
        v = FatView.of(R, 0, F, k, Readings((("fat.unsafe", reading),)))
        got, want = is_unsafe(v), recount_unsafe(R, F, k, reading)
        unsafe[reading] = want
        rec(claim, f"unsafe ({reading})", got == want,
            f"{what}: unsafe under fat.unsafe={reading}: {got}, recount {want}", positive=want)
    if unsafe["J3"] or unsafe["I3"]:
        rec(claim, "gap", True, f"{what}: unsafe: the pivot positions need eta", positive=True)
    rec(claim, "readings differ", True, "", positive=unsafe["J3"] != unsafe["I3"])
    want_p = recount_pivots(F, k)
    v = FatView.of(R, 0, F, k)
    got_p = pivot_positions(v)
    rec(claim, "pivot positions (algorithm)", got_p == want_p,
        f"{what}: pivot positions {got_p}, recount {want_p}", positive=want_p is not None)
    if want_p is None:
        return
    rho = rho_fat(k)
    from ..numbers.order import ExactKey

    top = max((f for f in F if sign(f.x - want_p[0].x + Q(1, 2)) == 0),
              key=lambda f: ExactKey(f.y))
    ok = all(sign(norm2(p - top) - rho * rho) == 0 and sign(p.y - top.y) > 0 for p in want_p) \
        and sign(want_p[0].x - top.x - Q(1, 2)) == 0 and sign(want_p[1].x - top.x + Q(1, 2)) == 0
    rec(claim, "on C(f, rho), x = x(f) +- 1/2, above f", ok, f"{what}: recount {want_p}")
    cls_p = _classifier_points(R, F, k)
    rec(claim, "pivot positions (classifier)", cls_p == list(want_p),
        f"{what}: classifier {cls_p}, recount {want_p}", positive=True)
    for name, g, swap in (("mirror x -> -x + translation", MIRROR, True),
                          ("translation", SHIFT, False)):
        mR = tuple(_move(g, r) for r in R)
        mF = tuple(_move(g, f) for f in F)
        moved = pivot_positions(FatView.of(mR, 0, mF, k))
        image = (_move(g, want_p[1]), _move(g, want_p[0])) if swap else \
            (_move(g, want_p[0]), _move(g, want_p[1]))
        rec(claim, "frames", moved == image,
            f"{what} under {name}: pivot positions {moved}, image {image}", positive=True)
