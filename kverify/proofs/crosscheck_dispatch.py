"""Cross-check of AlgorithmFatRobot's dispatch (Section 6.4.4, Algorithm 6.1, seed lines
2630-2680) against a recount written from the text's prose.

What the dispatch decides, and what is recounted from the text alone (the y-axis is the
vertical through ``F_c``, Section 3.2; ``rho^2 = 1/sin^2(pi/k)``, Section 6.2.2; no helper of
:mod:`kverify.algorithms.fat` is called by the recount except the pivot positions, which are
recounted by :func:`kverify.proofs.crosscheck_pivots.recount_pivots`):

* **the class** -- J1 (``F`` not mirrored in the y-axis), J2 (mirrored, ``F_y`` empty), J3
  (mirrored, ``F_y`` not empty), Section 6.2 (2);
* **case 1, J1** -- "the topmost asymmetric fixed point; in case there are multiple such fixed
  points, the one that has the minimum rank" gives the positive x-direction; the target is "the
  unsaturated fixed point that has the maximum rank" (rank of Section 3.2: ``y`` first, then the
  signed ``x``); one CircleFormation with every robot;
* **case 2, J2** -- in each half-plane ``C_1``, ``C_2``, the unsaturated fixed point of maximum
  rank (``y``, then the distance to the y-axis: in a half-plane the positive x-direction points
  away from the axis, line 2467); the robots of each CircleFormation: all of them or those of the
  half-plane (reading ``fat.pool``);
* **case 3(a), J3, k even** -- (i) the topmost unsaturated fixed point of ``F_y`` (one
  CircleFormation on ``C_3``, the axis case), else (ii) one target per half-plane as in case 2;
* **case 3(b), unsafe** (Definition 6.2.1, reading ``fat.unsafe``) -- no pivot position
  occupied: PivotSelection; one occupied: the positive x-direction towards the pivot robot, then
  "similarly to case 1" (reading ``fat.target-order``: the maximum rank, or the pivot's
  half-plane first as Lemma 6.5.2's proof uses it); the pivot positions under
  ``fat.pivot-intersection``.

Cases the text leaves undefined are counted under the reading ``gap`` (they are not
disagreements): a J3 configuration with k odd that is not unsafe (only under ``fat.unsafe=I3``:
Algorithm 6.1 has no branch), a case that needs "the unsaturated fixed point of maximum rank"
where there is none (every fixed point, or every one of a half-plane, saturated while the
configuration is not final), and both pivot positions occupied (which robot is "the pivot
robot"?). On each, kverify's dispatch must report an undefined step or make the choice its
docstring names; the comparison then checks that choice.

Frames: the robots agree on the y-axis only, so the dispatch must commute with the mirror
``x -> -x`` (targets and pools the same indices, the x-direction reversed) and with a translation.
Where both pivot positions are occupied the text names no pivot robot and kverify takes the one
on the local +x position, a frame-dependent choice: those items are counted (how often the
mirror changes the dispatch), not compared.

Algorithm 6.1's pseudo-code is garbled (lines 6 and 14 call CircleFormation with ``f_j`` twice;
line 12 repeats line 9's condition); the prose of cases 1-3 is what is recounted (the claim's
notes, ``proofs/claims.toml``).
"""

from __future__ import annotations

from typing import Any, Callable, Iterator, Sequence

from ..geometry import Point, norm2
from ..numbers import Q, sign
from .crosscheck_pivots import (MIRROR, SHIFT, mirrored, move_point, recount_pivots,
                                recount_unsafe)

__all__ = ["BOUND_DISPATCH", "PROPERTY_DISPATCH", "PROPOSAL_DISPATCH", "GAP_TEXT", "RHO2", "recount_dispatch",
           "dispatch_items", "dispatch_checks"]

BOUND_DISPATCH = ("every congruence class on the 3x3 square patch with 1 <= n <= 4 robots and "
                  "1 <= m <= 3 fixed points, each with k in {1, 2, 3} (non-final ones), and for "
                  "every unsafe one also with a robot moved onto each pivot position and onto "
                  "both; every reading of fat.unsafe, fat.pool, fat.target-order and "
                  "fat.pivot-intersection that the case reads (and all non-default values "
                  "together), each also under the mirror x -> -x and a translation")
PROPERTY_DISPATCH = ("Algorithm 6.1 (Section 6.4.4): the class, the agreed x-direction, the "
                     "CircleFormation calls (target, robots, axis case) or PivotSelection, "
                     "against a recount of cases 1, 2, 3(a) and 3(b) from the prose, and "
                     "frame-independent (mirror x -> -x, translation)")

GAP_TEXT = {
    "def-6.4.4-algo": {
        "passage": "seed lines 2668-2680 (Section 6.4.4): '1. C(t) in J_1 ... Let f_i in C(t) "
                   "be the unsaturated fixed point that has the maximum rank ... 2. C(t) in J_2. "
                   "Let f_a in C_1(t) be the unsaturated fixed point that has the maximum rank "
                   "... 3. (a) k is even and C(t) is not an unsafe configuration ... (b) C(t) is "
                   "an unsafe configuration'",
        "missing": "a J3 configuration with k odd that is not unsafe (fat.unsafe=I3: no case "
                   "applies; kverify reports an undefined step), a non-final configuration with "
                   "no unsaturated fixed point where a case needs one (kverify: undefined step, "
                   "or no CircleFormation in that half-plane), and both pivot positions occupied "
                   "(kverify: the robot on the local +x position is the pivot robot)",
        "phrase": "dispatches the text leaves undefined (J3 with k odd not unsafe, no "
                  "unsaturated fixed point where one is needed, both pivot positions "
                  "occupied)"}}

RHO2 = {1: Q(1), 2: Q(1), 3: Q(4, 3), 4: Q(2), 6: Q(4)}
"""``rho^2 = 1/sin^2(pi/k)`` (Section 6.2.2; 1 for k = 1) for the k of the recount."""

Call = tuple[int, tuple[int, ...], bool]


def _x0(F: Sequence[Point]) -> Any:
    return sum((f.x for f in F), Q(0)) / len(F)


def _argmax(items: Sequence[int], key: Callable[[int], tuple]) -> list[int]:
    """The items whose key is lexicographically largest (exact signs; ties kept)."""
    def cmp(a: tuple, b: tuple) -> int:
        for x, y in zip(a, b):
            s = sign(x - y)
            if s:
                return s
        return 0
    out: list[int] = []
    for i in items:
        c = cmp(key(i), key(out[0])) if out else 1
        if c > 0:
            out = [i]
        elif c == 0:
            out.append(i)
    return out


def recount_dispatch(R: tuple[Point, ...], F: tuple[Point, ...], k: int,
                     readings: dict[str, str]) -> dict:
    """Algorithm 6.1's case for ``(R, F, k)`` from the prose of Section 6.4.4:
    ``{cls, case, xdir, calls, gap}`` with ``calls`` a sorted list of ``(target, pool, axis)`` or
    ``None`` (PivotSelection); ``calls == "undefined"`` where no action is defined (``gap``
    says why)."""
    x0 = _x0(F)
    rr = RHO2[k]
    count = [sum(1 for r in R if sign(norm2(r - f) - rr) == 0) for f in F]
    unsat = [j for j in range(len(F)) if count[j] < k]
    everyone = tuple(range(len(R)))

    def side(p: Point) -> int:
        return sign(p.x - x0)

    def pool(h: int) -> tuple[int, ...]:
        if readings["fat.pool"] == "all":
            return everyone
        return tuple(i for i, r in enumerate(R) if side(r) == h)

    def halves() -> tuple[list[Call], str | None]:
        calls, gap = [], None
        for h in (1, -1):
            cand = [j for j in unsat if side(F[j]) == h]
            if not cand:
                gap = "a half-plane without an unsaturated fixed point"
                continue
            t = _argmax(cand, lambda j: (F[j].y, abs(F[j].x - x0)))
            calls.append((t[0], pool(h), False))
        return sorted(calls), gap

    def as_case1(xdir: int, pivot_side: int | None) -> tuple[list[Call] | str, str | None]:
        cand = list(unsat)
        if pivot_side is not None and readings["fat.target-order"] == "pivot-half-first":
            cand = [j for j in cand if side(F[j]) == pivot_side] or cand
        if not cand:
            return "undefined", "no unsaturated fixed point"
        t = _argmax(cand, lambda j: (F[j].y, (F[j].x - x0) * xdir))
        return [(t[0], everyone, False)], None

    if not mirrored(F, x0):
        asym = [j for j, f in enumerate(F) if Point(2 * x0 - f.x, f.y) not in set(F)]
        top = _argmax(asym, lambda j: (F[j].y,))
        low = _argmax(top, lambda j: (-abs(F[j].x - x0),))
        xdir = side(F[low[0]])
        calls, gap = as_case1(xdir, None)
        return {"cls": "J1", "case": "1", "xdir": xdir, "calls": calls, "gap": gap}
    if not any(side(f) == 0 for f in F):
        calls, gap = halves()
        return {"cls": "J2", "case": "2", "xdir": 0, "calls": calls, "gap": gap}
    if recount_unsafe(R, F, k, readings["fat.unsafe"]):
        pos = recount_pivots(F, k, readings["fat.pivot-intersection"])
        assert pos is not None
        on = [(h, p) for h, p in ((1, pos[0]), (-1, pos[1])) if p in set(R)]
        if not on:
            return {"cls": "J3", "case": "3(b) PivotSelection", "xdir": 0, "calls": None,
                    "gap": None}
        gap = "both pivot positions occupied" if len(on) == 2 else None
        xdir = on[0][0]
        calls, gap2 = as_case1(xdir, xdir)
        return {"cls": "J3", "case": "3(b) pivot placed", "xdir": xdir, "calls": calls,
                "gap": gap or gap2}
    if k % 2 == 1:
        return {"cls": "J3", "case": "none (J3, k odd, not unsafe)", "xdir": 0,
                "calls": "undefined", "gap": "J3, k odd, not unsafe: no case"}
    fy = [j for j in unsat if side(F[j]) == 0]
    if fy:
        t = _argmax(fy, lambda j: (F[j].y,))
        return {"cls": "J3", "case": "3(a)(i)", "xdir": 0, "calls": [(t[0], everyone, True)],
                "gap": None}
    calls, gap = halves()
    return {"cls": "J3", "case": "3(a)(ii)", "xdir": 0, "calls": calls, "gap": gap}


PROPOSAL_DISPATCH = ("every congruence class on the 4x4 square patch with 1 <= n <= 2 robots "
                     "and 2 <= m <= 4 fixed points, each with k in {1, 2, 3} (non-final ones), "
                     "and for every unsafe one also with a robot moved onto each pivot "
                     "position and onto both; the readings and frames of the claim's check")


def dispatch_items(side: int = 3, max_n: int = 4, max_m: int = 3, min_m: int = 1,
                   ks: tuple[int, ...] = (1, 2, 3)
                   ) -> Iterator[tuple[tuple[Point, ...], tuple[Point, ...], int]]:
    """``(R, F, k)`` for every item of :data:`BOUND_DISPATCH` (final configurations left out:
    Algorithm 6.1 runs on non-final ones); the arguments choose another patch (the
    correction's check: :data:`PROPOSAL_DISPATCH`, ``dispatch_items(4, 2, 4, 2)``)."""
    from ..classify.final_witness import is_fat_final
    from ..configuration import Configuration
    from .exhaustive import grid_configurations

    for c in grid_configurations(side, max_n, max_m, 1):
        R, F = tuple(c.robots), tuple(c.fixed)
        if len(F) < min_m:
            continue
        for k in ks:
            if is_fat_final(Configuration(R, F, k))[0]:
                continue
            yield R, F, k
            if not recount_unsafe(R, F, k, "J3"):
                continue
            pos = recount_pivots(F, k)
            assert pos is not None
            for placed in ((pos[0],), (pos[1],), (pos[0], pos[1])):
                if len(placed) > len(R) or any(p in set(R) for p in placed):
                    continue
                moved = tuple(placed) + R[len(placed):]
                if len(set(moved)) == len(moved) and \
                        not is_fat_final(Configuration(moved, F, k))[0]:
                    yield moved, F, k


_DEFAULTS = {"fat.unsafe": "J3", "fat.pool": "all", "fat.target-order": "rank",
             "fat.pivot-intersection": "upper"}
_OTHERS = {"fat.unsafe": "I3", "fat.pool": "own-half", "fat.target-order": "pivot-half-first",
           "fat.pivot-intersection": "lower"}


def _reading_sets(R: tuple[Point, ...], F: tuple[Point, ...], k: int) -> list[dict[str, str]]:
    """The reading combinations the item's case reads, and all non-default values together."""
    x0 = _x0(F)
    names: list[str] = []
    if mirrored(F, x0):
        names.append("fat.pool")
        if k % 2 == 1 and any(sign(f.x - x0) == 0 for f in F):
            names = ["fat.unsafe", "fat.target-order", "fat.pivot-intersection"]
    sets = [dict(_DEFAULTS)]
    for name in names:
        sets += [{**s, name: _OTHERS[name]} for s in sets]
    if dict(_OTHERS) not in sets:
        sets.append(dict(_OTHERS))
    return sets


def _got(R: tuple[Point, ...], F: tuple[Point, ...], k: int, readings: dict[str, str]) -> dict:
    """The implementation's dispatch (:func:`kverify.algorithms.fat.algorithm_fat_robot.
    formation_calls`) in the recount's terms."""
    from ..algorithms.fat.algorithm_fat_robot import formation_calls
    from ..algorithms.fat.circle_formation import Undefined
    from ..algorithms.fat.view import FatView
    from ..readings import Readings

    v = FatView.of(R, 0, F, k, Readings(tuple(sorted(readings.items()))))
    try:
        w, calls, _ = formation_calls(v)
    except Undefined:
        return {"cls": v.cls, "xdir": None, "calls": "undefined"}
    return {"cls": w.cls, "xdir": w.xdir,
            "calls": None if calls is None else sorted((t, tuple(p), a) for t, p, a in calls)}


def dispatch_checks(item: tuple[tuple[Point, ...], tuple[Point, ...], int],
                    rec: Callable[..., None]) -> None:
    """Algorithm 6.1 on one ``(R, F, k)`` under each reading set (module docstring)."""
    from ..configuration import Configuration
    from ..fileformat import dumps

    claim = "def-6.4.4-algo"
    R, F, k = item
    what = dumps(Configuration(R, F, k))
    for rd in _reading_sets(R, F, k):
        tag = ", ".join(f"{n.split('.')[1]}={v}" for n, v in sorted(rd.items())
                        if v != _DEFAULTS[n]) or "defaults"
        want = recount_dispatch(R, F, k, rd)
        got = _got(R, F, k, rd)
        if want["gap"]:
            rec(claim, "gap", True, f"{what} ({tag}): {want['gap']}", positive=True)
        # where the text is silent, kverify must not act where the recount does not; where it
        # names its own choice (no call in a saturated half-plane, the +x pivot robot), the
        # recount made the same choice
        ok = got["cls"] == want["cls"] and got["calls"] == want["calls"] and (
            want["calls"] == "undefined" or got["xdir"] == want["xdir"])
        rec(claim, f"dispatch case {want['case']}", ok,
            f"{what} ({tag}): dispatch {got}, recount {want}",
            positive=want["calls"] != "undefined" and want["calls"] != [])
        if want["calls"] == "undefined":
            continue
        both = want["gap"] == "both pivot positions occupied"
        for name, g, flip in (("mirror x -> -x + translation", MIRROR, True),
                              ("translation", SHIFT, False)):
            mR = tuple(move_point(g, r) for r in R)
            mF = tuple(move_point(g, f) for f in F)
            moved = _got(mR, mF, k, rd)
            xdir = None if got["xdir"] is None else (-got["xdir"] if flip else got["xdir"])
            ok = moved["calls"] == got["calls"] and moved["xdir"] == xdir
            if both:
                # the text names no pivot robot; kverify's (the local +x one) is counted, not
                # compared: robots in mirrored frames may pick different pivots
                rec(claim, "both pivots occupied: kverify's choice frame-dependent", True,
                    f"{what} ({tag}) under {name}: {moved}, image of {got}", positive=not ok)
                continue
            rec(claim, "frames", ok, f"{what} ({tag}) under {name}: {moved}, image of {got}",
                positive=bool(got["calls"]))
