"""The progress measure of Lemmas 3.5.4-3.5.9, checked on synchronous rounds.

Section 3.5 (seed text l.795-806): for the target ``f_j`` and its candidate ``r_i``,
``V_j(t) = (n_k(t), D_j(t), d_j(t))`` with ``n_k`` the number of unsaturated fixed points,
``D_j`` the deficit of ``f_j`` and ``d_j(t)`` the distance from ``r_i(t)`` to ``s(t)``, the first
point where the straight line along the movement path ``P`` meets ``C(f_j, rho)``. *Significant
progress* from ``t`` to ``t'`` means ``V_j(t') < V_j(t)`` lexicographically, the last component
with the margin ``d_j(t') + delta <= d_j(t)``; Lemma 3.5.5 (one target) and Lemma 3.5.9 (two
targets) claim it whenever a candidate has completed an LCM cycle.

Under FSYNC and SSYNC a round is exactly such an interval: every activated robot Looks at
``C(t)`` and completes its cycle by the end of the round ``t'``. :func:`round_progress` checks,
for every round in which a candidate of AlgorithmOneAxis was activated (its plan came from
MovetoDestination, a null move included: a candidate that stays makes no progress), that at
least one such candidate made significant progress (Lemma 3.5.9's
"for at least one target fixed point"). ``P'`` at ``t'`` is the candidate's own plan there (the
identity frame; the first choice). Under ASYNC (:func:`cycle_progress`) the interval from a
candidate's Look to the end of that cycle spans many states: the checker records ``V_j`` at the
Look in a ghost field of the state and compares when the cycle ends.

Target and candidate are recomputed with the algorithm's own subprocedures
(:func:`kverify.algorithms.algorithm_one_axis.agreement_one_axis`, :func:`target_fp_selection`), in the
robot's identity frame.

Every candidate counts, including one whose plan is to stay (a null move from
MovetoDestination, e.g. "no r_k found": its ``d_j`` is undefined, so ``V_j`` cannot decrease by
its own move and the lemma's claim fails unless ``n_k`` or ``D_j`` drops). A measure that never
met a candidate on the explored graph is reported ``not-applicable``
(:func:`applied`), never as holding.

Layer 6 (check).
"""

from __future__ import annotations

from typing import Any

from ..engine.frames import IDENTITY
from ..geometry import Point, norm
from ..geometry.constructions import ray_circle
from ..numbers import ValueKey, sign
from ..numbers.legacy import legacy
from .memo import cheap_hash

__all__ = ["round_progress", "cycle_progress", "measure", "target_of", "applied"]


def _count(m: Any) -> None:
    m.__dict__["progress_applied"] = m.__dict__.get("progress_applied", 0) + 1


def applied(m: Any) -> bool:
    """Whether the progress measure judged at least one candidate's round or cycle."""
    return m.__dict__.get("progress_applied", 0) > 0


def _memo(system: Any) -> dict:
    """A bounded cache on the system (the values depend only on positions and lights)."""
    memo = system.__dict__.setdefault("_progress_memo", {})
    if len(memo) > 200_000:
        memo.clear()
    return memo


def _seen(state: Any, old3: bool) -> tuple:
    if old3:
        return tuple((r.pos.x, r.pos.y, r.light) for r in state.robots)
    # points (exact equality, a hash computed once per point object, identity first: the
    # checker hash-conses them) instead of tuples of coordinates hashed again on every call
    robots = state.robots
    return (state.positions(), tuple([r.light for r in robots]))


def _LEGACY() -> bool:
    return legacy("check3")


def _flags(system: Any) -> tuple[bool, bool]:
    """``(check3, check4)`` of ``KVERIFY_LEGACY``, read once per system (issue 17, sixth pass;
    before it, and under ``KVERIFY_LEGACY=check6``, on every call)."""
    f = system.__dict__.get("_progress_flags")
    if f is None:
        f = (_LEGACY(), _LEGACY4())
        if not legacy("check6"):
            system.__dict__["_progress_flags"] = f
    return f


_MISSING = object()


def _flags7(system: Any) -> bool:
    """``KVERIFY_LEGACY=check7``, read once per system (the path before the seventh pass)."""
    f = system.__dict__.get("_progress_flag7")
    if f is None:
        f = system.__dict__["_progress_flag7"] = legacy("check7")
    return f


def _LEGACY4() -> bool:
    return legacy("check4")


def target_of(system: Any, state: Any, i: int) -> Point | None:
    """The target fixed point (global) of robot ``i``'s MovetoDestination call, or None
    (memoized on what robot ``i`` sees)."""
    memo = _memo(system)
    old3, old4 = _flags(system)
    key = ("target", _seen(state, old3), i)
    f = memo.get(key, _MISSING)  # one lookup (sixth pass; the value may be None)
    if f is _MISSING:
        f = _target_of(system, state, i)
        if f is not None and not old4:  # one object per fixed point (identity caches)
            f = system.shared_point(f)
        memo[key] = f
    return f


def _target_of(system: Any, state: Any, i: int) -> Point | None:
    from ..algorithms.algorithm_one_axis import agreement_one_axis, make_view, target_fp_selection

    v = make_view(system.snapshot(state, i, IDENTITY))
    if v.rho is None:
        return None
    ag = agreement_one_axis(v)
    if ag.move_up:
        return None
    targets = target_fp_selection(v, ag)
    if not targets:
        return None
    if ag.xdir or len(targets) == 1:
        j = targets[0]
    else:
        h = v.half(v.R[v.me])
        mine = [t for t in targets if v.half(v.F[t]) == h]
        if not mine:
            return None
        j = mine[0]
    me = state.robots[i].pos
    return Point(v.F[j].x + me.x, v.F[j].y + me.y)


def _rho(system: Any) -> Any:
    """The model's rho (:meth:`kverify.models.spec.ModelSpec.rho`: Section 3.2 for one-axis; 1
    when undefined, m = 1, as the algorithm and the engine read it, docs/interpretations.md,
    "3.2 Radius when rho_1 or rho_2 is undefined")."""
    rho = system.__dict__.get("_progress_rho")
    if rho is None:  # a constant of the system: computed once (issue 17, sixth pass)
        rho = system.model.rho(system.fixed, system.k)
        if not legacy("check6"):
            system.__dict__["_progress_rho"] = rho
    return rho


def measure(system: Any, state: Any, i: int, f: Point, dest: Point | None) -> tuple:
    """``(n_k, D_j, d_j)`` for candidate ``i``, target ``f`` and path towards ``dest``.

    ``d_j`` is ``None`` when there is no path (a null move) or the line along it misses
    ``C(f, rho)``. Memoized on the positions, ``i``, ``f`` and ``dest``.
    """
    memo = _memo(system)
    key: tuple
    old3, old4 = _flags(system)
    if old3:
        key = ("measure", tuple((r.pos.x, r.pos.y) for r in state.robots), i, f.x, f.y,
               None if dest is None else (dest.x, dest.y))
    else:  # the same exact equality on points (see _seen)
        key = ("measure", state.positions(), i, f, dest)
    v = memo.get(key)
    if v is None:
        v = _measure(system, state, i, f, dest)
        if not old4 and (v[2] is None or cheap_hash(v[2])):
            # equal values are one object (the ghost entries and the pair memo key on it)
            v = memo.setdefault(("value", v), v)
        elif not old4 and not _flags7(system):
            # seventh pass (issue 17): the same for a d_j beyond the quadratic normal form
            # (n = 4), keyed by its ValueKey (hash floor(2^16 d_j), exact equality), which
            # never computes a minimal polynomial; before it, each memo entry kept its own
            # object, so equal ghost entries were distinct objects and the class key, the
            # record tables and the pair memo of _significant compared them exactly again
            v = memo.setdefault(("value", v[0], v[1], ValueKey(v[2])), v)
        memo[key] = v
    return v


def _measure(system: Any, state: Any, i: int, f: Point, dest: Point | None) -> tuple:
    from ..models.goal import circle_status

    rho = _rho(system)
    pos = state.positions()
    st = circle_status(system.fixed, pos, system.k, rho)
    n_k = sum(1 for s in st if s.status == "unsaturated")
    D = next(s.deficit for s in st if system.fixed[s.index] == f)
    r = pos[i]
    if dest is None or dest == r:
        return n_k, D, None
    hits = ray_circle(r, dest - r, f, rho * rho)
    return n_k, D, (norm(hits[0] - r) if hits else None)


def _significant(before: tuple, after: tuple, delta: Any) -> bool:
    if after[0] != before[0]:
        return after[0] < before[0]
    if after[1] != before[1]:
        return after[1] < before[1]
    if before[2] is None or after[2] is None:
        return False
    return sign(before[2] - delta - after[2]) >= 0


def _candidates(system: Any, s: Any, action: Any) -> list[tuple[int, Point, Point]]:
    out = []
    for i in action.robots:
        plan, dests = system.plan(s, i, IDENTITY)
        # a candidate whose Subprocedure 3.1 step is a null move (line 46: no r_k, stay) is a
        # candidate that completed a cycle without progress: it is checked, not skipped
        if "Subprocedure 3.1" not in plan.reason:
            continue
        f = target_of(system, s, i)
        if f is not None:
            out.append((i, f, dests[0]))
    return out


def round_progress(m: Any, s: Any, action: Any, t: Any) -> Any:
    """Transition property: some moving candidate made significant progress in the round."""
    from .rounds import Round

    if not isinstance(action, Round) or m.is_final(s):
        return True
    system = m.system
    cands = _candidates(system, s, action)
    if not cands:
        return True
    _count(m)
    report = []
    for i, f, dest in cands:
        before = measure(system, s, i, f, dest)
        nxt = None if m.is_final(t) else system.plan(t, i, IDENTITY)[1][0]
        after = measure(system, t, i, f, nxt)
        if m.is_final(t) or _significant(before, after, system.delta):
            return True
        report.append(f"r{i} towards ({', '.join(f.strs())}): V = {_show(before)} then "
                      f"{_show(after)}")
    return "no significant progress (Lemmas 3.5.5/3.5.9): " + "; ".join(report)


def cycle_progress(m: Any, s: Any, action: Any, t: Any) -> Any:
    """Transition property under ASYNC: when a candidate's LCM cycle ends, ``V_j`` has
    decreased significantly since its Look (Lemma 3.5.5; with two targets, Lemma 3.5.8's proof
    argues it for the candidate that completed its cycle, which is what is checked).

    ``V_j(t)`` was recorded at the Look in the state's ghost
    (:class:`~kverify.check.robots.GhostState`); ``V_j(t')`` uses the positions at the end of
    the cycle and the candidate's own plan there (identity frame, first choice), as
    :func:`round_progress` does.
    """
    if getattr(action, "kind", None) != "move" or not action.end:
        return True
    i = action.robot
    ghost = getattr(s, "ghost", ())
    if not ghost or ghost[i] is None or m.is_final(t):
        return True
    before, f = ghost[i]
    _count(m)
    system = m.system
    after = measure(system, t, i, f, system.plan(t, i, IDENTITY)[1][0])
    if _flags(system)[0]:
        ok = _significant(before, after, system.delta)
    else:  # both are memoized tuples (measure): decide each pair once
        memo = _memo(system)
        key = ("significant", id(before), id(after))
        hit = memo.get(key)
        if hit is None or hit[0] is not before or hit[1] is not after:
            hit = memo[key] = (before, after, _significant(before, after, system.delta))
        ok = hit[2]
    if ok:
        return True
    return (f"no significant progress over r{i}'s cycle (Lemma 3.5.5): towards "
            f"({', '.join(f.strs())}), V = {_show(before)} at its Look, {_show(after)} at "
            f"the end of the cycle")


def _show(v: tuple) -> str:
    from ..numbers import to_float

    d = "none" if v[2] is None else f"~{to_float(v[2]):.4g}"
    return f"({v[0]}, {v[1]}, {d})"

