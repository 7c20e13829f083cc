"""Corrected statements and missing rules (``proofs/corrections.toml``), checked like claims.

For every refuted claim and every gap kverify proposes a corrected statement or the missing
rule, and checks it by the same means as the original: a ``check`` of
:data:`CORRECTION_CHECKS` (exhaustive over a stated parameter range), or ``evidence`` naming
checks of the claim's own evidence (model checking or simulation under the reading that is the
proposed rule). The report renders each next to the original (``docs/claims.md``).

Examples
--------
>>> ev = CORRECTION_CHECKS["orbit-count-374-corrected"](Budget(max_n=20, max_k=5, max_m1=3,
...                                                           max_fy=2))
>>> ev["outcome"], ev["disagreements"]
('pass', 0)
>>> corrected_374(n=8, k=3, m1=1, fy=1)    # floor(8/3) = 2 = 2 m_1: not shown unsolvable
False
"""

from __future__ import annotations

import contextlib
import time
import tomllib
from typing import Any, Callable, Iterator

from ..errors import InputError
from ..numbers import Q
from .checks import Budget

__all__ = ["load_corrections", "corrected_374", "corrected_slack_unsolvable",
           "CORRECTION_CHECKS", "evaluate_corrections", "no_axis_x_at_r", "X_AT_R",
           "TABLE_43_A2_CORRECTED", "table_43_a2", "balanced", "fat_pool_own_half",
           "fat_final_settled", "radius_frames", "definition_readings"]


def load_corrections(path: str) -> list[dict]:
    """The ``[[correction]]`` tables of ``path`` (empty when the file does not exist)."""
    import os

    if not os.path.exists(path):
        return []
    try:
        with open(path, "rb") as fh:
            data = tomllib.load(fh)
    except (OSError, tomllib.TOMLDecodeError) as e:
        raise InputError(path, None, f"cannot read: {e}") from None
    rows = data.get("correction", [])
    for i, r in enumerate(rows):
        for key in ("claim", "kind", "statement"):
            if not isinstance(r.get(key), str) or not r[key]:
                raise InputError(path, f"correction[{i}].{key}", "missing or not a string")
    return rows


def corrected_374(n: int, k: int, m1: int, fy: int) -> bool:
    """Corrected Theorem 3.7.4: I5, odd ``k > 1``, ``n < km`` and (1') ``floor(n/k) > 2 m_1``
    or (2) as printed (the p-window)."""
    from ..models.orbitcount import Params, p_window

    q = Params(n, k, m1, fy)
    if not (q.cls == "I5" and k > 1 and k % 2 == 1 and n < k * q.m):
        return False
    return n // k > 2 * m1 or (n < 2 * k * m1 and p_window(n, k, m1))


def corrected_slack_unsolvable(n: int, k: int, m1: int, fy: int) -> bool:
    """The corrected n < km criterion set: Theorems 3.7.1, 3.7.3 and corrected 3.7.4."""
    from ..models.orbitcount import Params, criterion_371, criterion_373

    q = Params(n, k, m1, fy)
    return criterion_371(q) or criterion_373(q) or corrected_374(n, k, m1, fy)


def _tuples(b: Budget) -> Any:
    from ..models.orbitcount import parameter_tuples

    return (q for q in parameter_tuples(b.max_k, b.max_m1, b.max_fy, b.max_n) if q.n < q.k * q.m)


def _against_orbit(scope: Callable[[Any], bool], unsolvable: Callable[[Any], bool],
                   what: str) -> Callable[[Budget], dict]:
    def run(b: Budget) -> dict:
        from ..models.orbitcount import symmetric_final_exists

        total, inscope, bad = 0, 0, []
        for q in _tuples(b):
            total += 1
            if not scope(q):
                continue
            inscope += 1
            if unsolvable(q) == symmetric_final_exists(q.n, q.k, q.m1, q.fy):
                bad.append(q)
        ev: dict[str, Any] = {
            "outcome": "fail" if bad else ("pass" if inscope else "incomplete"),
            "bound": (f"every (n even, k, m_1, |F_y|) with n < km, n <= {b.max_n}, k <= "
                      f"{b.max_k}, m_1 <= {b.max_m1}, |F_y| <= {b.max_fy}: {total} tuples"),
            "instances": total, "exercised": inscope, "disagreements": len(bad),
            "exhaustive": f"every parameter tuple of the bound ({total})",
            "detail": (f"{what}: agrees with the mirror orbit count on all {inscope} tuples in "
                       "its scope" if not bad else
                       f"{what}: {len(bad)} disagreements, first n={bad[0].n}, k={bad[0].k}, "
                       f"m_1={bad[0].m1}, |F_y|={bad[0].fy}")}
        return ev

    return run


def _i5_odd(q: Any) -> bool:
    return q.cls == "I5" and q.k > 1 and q.k % 2 == 1


def _i5_even(q: Any) -> bool:
    return q.cls == "I5" and q.k % 2 == 0


def _decided(res: Any) -> str:
    """``pass`` / ``fail`` / ``incomplete`` of one model-checking result (verified only on an
    exhaustive graph; a counterexample is a failure of the proposal)."""
    name = res.outcome.name if hasattr(res.outcome, "name") else str(res.outcome)
    return {"verified": "pass", "counterexample": "fail"}.get(name, "incomplete")


X_AT_R = ("no-axis.x-at-r=along-line",)
"""The reading that is the missing rule of Section 4.4.2.4 proposed by kverify."""


def no_axis_x_at_r(b: Budget, schedulers: tuple[str, ...] = ("fsync", "ssync", "async"),
                   grid: bool = False) -> dict:
    """The proposed MovetoLine rule for ``x = r_i`` (reading ``no-axis.x-at-r=along-line``)
    checked as the gap was found: the model check of ``na-p5-k1`` with delta = 1 under each
    scheduler (every property of the run, termination included), with the text's reading as
    the control (it must fail there: the check discriminates); with ``grid``, also every class
    of the grid-2 enumeration (2 robots, 2 fixed points, k = 1, FSYNC, delta = 1) that the
    thesis declares solvable (Theorem 4.3.1's are out of scope). The grid is off by default:
    with delta = 1 its classes are verified under both readings (every move completes: it does
    not discriminate), and with delta = 1/10 the graphs under the rule exceed the budget
    (no counterexample within 500 states). Cached per budget (two corrections use it)."""
    key = (b, schedulers, grid)
    if key not in _X_CACHE:
        _X_CACHE[key] = _no_axis_x_at_r(b, schedulers, grid)
    return dict(_X_CACHE[key])


_X_CACHE: dict = {}


def _no_axis_x_at_r(b: Budget, schedulers: tuple[str, ...], grid: bool) -> dict:
    from ..check.instances import NO_AXIS
    from ..check.no_axis_properties import check_no_axis
    from ..numbers import Q
    from ..readings import Readings

    rd = Readings.parse(list(X_AT_R))
    t = max(float(b.model_timeout), 120.0)
    rows, outcomes, states = [], [], 0
    for sched in schedulers:
        res = check_no_axis(NO_AXIS["na-p5-k1"], sched, readings=rd, delta=Q(1),
                            max_states=1500, timeout=t)
        o = _decided(res)
        outcomes.append(o)
        states += res.states
        bad = [n for n, st in res.statuses.items() if st == "violated"]
        rows.append(f"na-p5-k1/{sched}(delta=1): {o} ({res.states} states"
                    + (f"; violated: {', '.join(bad)}" if bad else "") + ")")
    inst, inscope = len(rows), len(rows)
    ctl = check_no_axis(NO_AXIS["na-p5-k1"], "fsync", readings=Readings(), delta=Q(1),
                        max_states=1500, timeout=t)
    control = _decided(ctl)
    rows.append(f"control, the text (no-axis.x-at-r=undefined): na-p5-k1/fsync(delta=1): "
                f"{'fail, as found' if control == 'fail' else control} ({ctl.states} states)")
    if control != "fail":
        outcomes.append("incomplete")       # the check would not tell the readings apart
    if grid:
        from ..check.batch import check_many
        from ..enumerate.instances import enumerated_instances
        from ..models.spec import model_spec

        spec = model_spec("no-axis")
        items = list(enumerated_instances("square", 2, 2, 2, 1))
        # only the classes the thesis declares solvable (Theorem 4.5.4): the others never
        # become final (Theorem 4.3.1) and their graphs are cut by the budget
        solv = [(name, c) for name, c in items if spec.thesis_verdict(c).verdict == "solvable"]
        recs = check_many(solv, {"model": spec, "readings": rd, "algorithm": "no-axis",
                                 "scheduler": "fsync", "delta": Q(1), "max_states": 1500,
                                 "timeout": t, "out": None})
        inst += len(items)
        inscope += len(recs)
        for r in recs:
            outcomes.append({"verified": "pass", "counterexample": "fail"}.get(r["outcome"],
                                                                              "incomplete"))
        from collections import Counter

        cnt = Counter(r["outcome"] for r in recs)
        rows.append("kverify check --enumerate --model no-axis --algorithm no-axis --grid 2 "
                    "--robots 2 --fixed 2 --k 1 --scheduler fsync --delta 1 --max-states 1500 "
                    f"--reading {X_AT_R[0]}: {len(items)} classes, {len(recs)} declared "
                    "solvable: " + ", ".join(f"{n} {o}" for o, n in sorted(cnt.items())))
    overall = ("fail" if "fail" in outcomes else
               "pass" if outcomes and all(o == "pass" for o in outcomes) else "incomplete")
    return {"outcome": overall, "readings": dict(rd.to_dict()),
            "bound": ("na-p5-k1 with delta = 1 under " + ", ".join(schedulers)
                      + " (at most 1500 states each)"
                      + ("; every class of the square 2-patch with 2 robots, 2 fixed points, "
                         "k = 1 that the thesis declares solvable, FSYNC, delta = 1, at most "
                         "1500 states each" if grid else "")),
            "instances": inst, "exercised": inscope,
            "detail": "model checking under " + X_AT_R[0] + ": " + " | ".join(rows)}


# -- def-4.4.3.1-phases: Table 4.3's A_2 row -----------------------------------------------------
TABLE_43_A2_CORRECTED = ("A2", "A2:P3", "P9", "P5", "P10", "P11", "none")
"""The proposed A_2 row of Table 4.3 (kverify's labels, :data:`kverify.algorithms.no_axis.
algorithm_no_axis.TABLE_4_3`): after A_2 (SymmetryBreaking) the configuration is in
``P_1 ∨ P_2 ∨ P_3`` (any of Table 4.1's phases: ``A2`` is ``P_1`` or ``¬P_1 ∧ P_2``, ``A2:P3``
is ``¬(P_1 ∨ P_2) ∧ P_3``) or in ``¬(P_1 ∨ P_2 ∨ P_3)`` (then P_9, P_5, P_10, P_11 or none)."""

SB_RUNS = (("na-sb-p1-k1", "fsync"), ("na-sb-p1-k1", "ssync"), ("na-sb-p2-k1", "fsync"),
           ("na-sb-p2-k1", "ssync"))
"""The SymmetryBreaking instances of def-4.4.3.1-phases' evidence (delta = 1), the runs whose
outcome under the printed row was a failure or incomplete in A_2. The other instances of that
evidence passed under the printed row (or were cut by the budget elsewhere, na-p5-k1); the
corrected table only adds successors to the A_2 row, so a pass stays a pass (the property is
monotone in the table)."""


@contextlib.contextmanager
def _table_43(row: tuple[str, ...]) -> Iterator[None]:
    """Table 4.3 with its A_2 row replaced by ``row`` for the duration of one check (the
    property :func:`kverify.algorithms.no_axis.algorithm_no_axis.table_4_3_allows` reads the
    module's table; restored afterwards)."""
    import kverify.algorithms.no_axis.algorithm_no_axis as alg

    old = alg.TABLE_4_3
    alg.TABLE_4_3 = dict(old, A2=row)
    try:
        yield
    finally:
        alg.TABLE_4_3 = old


def table_43_a2(b: Budget, runs: tuple[tuple[str, str], ...] = SB_RUNS,
                max_states: int = 1500) -> dict:
    """The corrected A_2 row of Table 4.3 checked as the printed one was (bounded model checking
    of ``Table 4.3 (AlgorithmNoAxis transitions)`` and ``a phase of Algorithm 4.1 holds``, the
    default readings, delta = 1, at most ``max_states`` states each), with the printed row as
    the control (it must fail on na-sb-p1-k1/fsync, as found: else the check does not tell
    the rows apart)."""
    from ..algorithms.no_axis.algorithm_no_axis import TABLE_4_3
    from .chapter4 import CLAIM_PROPERTIES

    props = CLAIM_PROPERTIES["def-4.4.3.1-phases"][1]      # Table 4.3, a phase holds
    t = max(float(b.model_timeout), 60.0)
    rows, outcomes, states = [], [], 0
    for key, sched in runs:
        with _table_43(TABLE_43_A2_CORRECTED):
            res = _check_na(key, sched, max_states, t)
        o, why = _props_outcome(res, props)
        outcomes.append(o)
        states += res.states
        rows.append(f"{key}/{sched}(delta=1): {o} ({res.states} states; {why})")
    with _table_43(TABLE_4_3["A2"]):
        # the printed row fails at the first step (BFS): a few states decide the control
        ctl = _check_na("na-sb-p1-k1", "fsync", min(max_states, 40), t)
    c, cwhy = _props_outcome(ctl, props)
    rows.append(f"control, the printed row: na-sb-p1-k1/fsync(delta=1): "
                f"{'fail, as found' if c == 'fail' else c} ({ctl.states} states; {cwhy})")
    if c != "fail":
        outcomes.append("incomplete")
    from .outcomes import combine

    overall = str(combine(o if o != "gap" else "incomplete" for o in outcomes))
    return {"outcome": overall, "readings": _na_defaults(),
            "bound": (", ".join(f"{k}/{s}" for k, s in runs) + f" with delta = 1, at most "
                      f"{max_states} states and {t:g} s each, default readings; the other "
                      "instances of the claim's evidence passed under the printed row, and "
                      "the corrected row only adds successors (a pass stays a pass)"),
            "instances": len(runs), "exercised": len(runs),
            "control": c, "states": states,
            "detail": "bounded model checking with Table 4.3's A_2 row -> P1 ∨ P2 ∨ P3 or "
                      "¬(P1 ∨ P2 ∨ P3): " + " | ".join(rows)}


# -- def-5.3.3.1-phases: Table 5.2 with Phase1's second clause notP7 and P10-P13 inside 𝒞 ------
TABLE52_CORRECTED = ("opaque.phase1-clause2=notP7", "opaque.m21-mover=unplaced",
                     "opaque.p7-vacuous=nonempty", "opaque.transit-radius=C")
"""The readings of the proposal (the reading set ``repair`` of kverify.proofs.chapter5 and
``opaque.transit-radius=C``): Phase1's second clause with notP7 (no overlap with Phase3) and
"in transit" strictly inside 𝒞 = C(F_c, p xi) (a Phase2 mover stopped on its chord stays in
transit)."""

TABLE52_DEPTH = 4
"""Rounds of the correction's explorations: within 3 rounds (``DEPTH5``) the printed radius
does not fail on o1-fasym-outside, within 4 it does (the control; 51 states)."""

TABLE52_RUNS = tuple((k, s) for k in ("o1-fasym-outside", "o1-fasym-hidden", "o1-fasym-inside",
                                      "o1-fmult-k1", "o1-fmult-k2", "o1-fchir-k1")
                     for s in ("fsync", "ssync"))


def table_52_corrected(b: Budget, runs: tuple[tuple[str, str], ...] = TABLE52_RUNS,
                       max_states: int = 1500) -> dict:
    """Table 5.2 (both readings of ``opaque.table52-phase``) under :data:`TABLE52_CORRECTED` on
    the opaque-1 instances, delta = 1/10, within :data:`TABLE52_DEPTH` rounds (every stop,
    every subset of movers); the control is the same check under the repair
    readings with the printed radius (``opaque.transit-radius=xi``) on o1-fasym-outside FSYNC,
    which must fail (Phase2 -> Phase1 after an M21(a) stop on its chord)."""
    from ..check.opaque_properties import TABLE52_READINGS, table52_property_name
    from .chapter5 import depth_outcome, readings_depth_result
    from .outcomes import combine

    props = tuple(table52_property_name(r) for r in TABLE52_READINGS)
    t = max(float(b.model_timeout), 10.0)
    rows, outcomes, states = [], [], 0
    for key, sched in runs:
        res = readings_depth_result(key, sched, TABLE52_CORRECTED, t, TABLE52_DEPTH, max_states)
        o, why = depth_outcome(res, props, "def-5.3.3.1-phases", TABLE52_DEPTH)
        outcomes.append(o)
        states += res.states
        rows.append(f"{key}/{sched}: {o} ({res.states} states; {why})")
    ctl = readings_depth_result("o1-fasym-outside", "fsync", TABLE52_CORRECTED[:3], t,
                                TABLE52_DEPTH, max_states)
    c, cwhy = depth_outcome(ctl, props, "def-5.3.3.1-phases", TABLE52_DEPTH)
    rows.append(f"control, opaque.transit-radius=xi: o1-fasym-outside/fsync: "
                f"{'fail, as found' if c == 'fail' else c} ({ctl.states} states; {cwhy})")
    if c != "fail":
        outcomes.append("incomplete")
    overall = str(combine(outcomes))
    return {"outcome": overall,
            "readings": dict(p.split("=", 1) for p in TABLE52_CORRECTED),
            "bound": (f"{len(runs)} runs (the opaque-1 instances, FSYNC and SSYNC) with delta = "
                      f"1/10 within {TABLE52_DEPTH} rounds (depth bound: verified within it, never "
                      f"exhaustive), at most {max_states} states and {t:g} s each"),
            "instances": len(runs), "exercised": len(runs), "control": c, "states": states,
            "detail": "bounded model checking of Table 5.2 under " + ", ".join(TABLE52_CORRECTED)
                      + ": " + " | ".join(rows)}


def _props_outcome(res: Any, props: tuple[str, ...]) -> tuple[str, str]:
    """``fail`` when a property of ``props`` is violated, ``pass`` when every one holds on an
    exhaustive graph, else ``incomplete`` (as :mod:`kverify.proofs.chapter4` reads a run)."""
    sts = {n: res.statuses.get(n, "absent") for n in props}
    why = "; ".join(f"{n}: {v}" for n, v in sts.items())
    exhaustive = res.outcome.name == "verified" or bool(
        (getattr(res.outcome, "bound", {}) or {}).get("exhaustive"))
    if "violated" in sts.values():
        return "fail", why
    if all(v == "holds" for v in sts.values()) and exhaustive:
        return "pass", why
    return "incomplete", why + ("" if exhaustive else "; graph not exhaustive")


def _check_na(key: str, sched: str, max_states: int, timeout: float) -> Any:
    from ..check.instances import NO_AXIS
    from ..check.no_axis_properties import check_no_axis
    from ..readings import Readings

    return check_no_axis(NO_AXIS[key], sched, readings=Readings(), delta=Q(1),
                         max_states=max_states, timeout=timeout)


def _na_defaults() -> dict[str, str]:
    from ..algorithms.registry import ALGORITHM_SPECS
    from ..readings import Readings

    return Readings().resolved(ALGORITHM_SPECS["no-axis"].readings)


# -- def-6.2-halfplanes: which robots C_i(t) recruits --------------------------------------------
def _fat_extra() -> dict[str, Any]:
    """J2 configurations outside the proposal's scope, kept as controls (k = 1, F as in
    fat-j2-k1): both robots in one open half-plane, and a robot on the y-axis."""
    from ..configuration import Configuration
    from ..geometry import pt

    F = (pt(-5, 0), pt(5, 0))
    return {"j2-one-side": Configuration((pt(-6, 5), pt(-7, 1)), F, 1,
                                         name="J2, k = 1, both robots in one open half-plane"),
            "j2-axis-robot": Configuration((pt(0, 5), pt(7, 3)), F, 1,
                                           name="J2, k = 1, a robot on the y-axis")}


def _fat_outcome(res: Any) -> str:
    name = res.outcome.name if hasattr(res.outcome, "name") else str(res.outcome)
    return {"verified": "pass", "counterexample": "fail"}.get(name, "incomplete")


def _fat_run(config: Any, sched: str, readings: tuple[str, ...], max_states: int,
             timeout: float) -> Any:
    from ..check.fat_properties import check_fat
    from ..readings import Readings

    return check_fat(config, sched, Readings.parse(list(readings)), delta=Q(1),
                     max_states=max_states, timeout=timeout, compare=False)


def _fat_row(label: str, res: Any) -> str:
    bad = [n for n, st in res.statuses.items() if st == "violated"]
    return (f"{label}: {_fat_outcome(res)} ({res.states} states"
            + (f"; violated: {', '.join(bad)}" if bad else "") + ")")


def balanced(config: Any) -> bool:
    """Each open half-plane H_i of the y-axis (the vertical line through F_c, Section 3.2)
    holds exactly k |F_i| robots and no robot lies on the y-axis: the scope of the proposed
    C_i(t) of Section 6.2 (3).

    >>> from kverify.check.instances import FAT
    >>> balanced(FAT["fat-j2-pool-k1"]), balanced(_fat_extra()["j2-one-side"])
    (True, False)
    """
    from ..symmetry.one_axis_frame import half_plane, y_axis_x

    x0 = y_axis_x(config.fixed)
    rob = [half_plane(r, x0) for r in config.robots]
    fix = [half_plane(f, x0) for f in config.fixed]
    return 0 not in rob and all(rob.count(side) == config.k * fix.count(side)
                                for side in (1, -1))


OWN_HALF = ("fat.pool=own-half",)


def fat_pool_own_half(b: Budget, max_states: int = 3000) -> dict:
    """The proposed C_i(t) = (R_i(t), F_i), R_i(t) the robots of the open half-plane H_i
    (reading ``fat.pool=own-half``), checked as the finding was made: bounded model checking
    of AlgorithmFatRobot (every property of kverify.check.fat_properties, termination
    included; FSYNC and SSYNC, delta = 1) on every J2 instance of kverify.check.instances.FAT in
    the scope (balanced, no robot on the y-axis). Controls: the definition as printed
    (``fat.pool=all``) must fail on fat-j2-pool-k1 (the finding), and the two out-of-scope J2
    configurations of :func:`_fat_extra` are run under own-half and under the printed pool and
    reported (a failure there shows the scope restriction is needed; it does not count against
    the proposal)."""
    from ..check.instances import FAT
    from ..models.spec import model_spec

    spec = model_spec("fat-one-axis")
    t = max(float(b.model_timeout), 60.0)
    j2 = [(key, c) for key, c in FAT.items()
          if spec.thesis_verdict(c, witness=False).cls == "J2"]
    scope = [(key, c) for key, c in j2 if balanced(c)]
    rows, outcomes = [], []
    for key, c in scope:
        for sched in ("fsync", "ssync"):
            res = _fat_run(c, sched, OWN_HALF, max_states, t)
            outcomes.append(_fat_outcome(res))
            rows.append(_fat_row(f"{key}/{sched}[own-half]", res))
    ctl = _fat_run(FAT["fat-j2-pool-k1"], "fsync", ("fat.pool=all",), max_states, t)
    printed_outcome = _fat_outcome(ctl)
    rows.append("control, the printed definition: " + _fat_row("fat-j2-pool-k1/fsync[all]",
                                                               ctl))
    if printed_outcome != "fail":
        outcomes.append("incomplete")
    out_of_scope, printed = {}, {}
    for key, cfg in _fat_extra().items():
        res = _fat_run(cfg, "fsync", OWN_HALF, max_states, t)
        out_of_scope[key] = _fat_outcome(res)
        rows.append("out of scope (" + ("balanced" if balanced(cfg) else "not balanced")
                    + "): " + _fat_row(f"{key} {[list(p.strs()) for p in cfg.robots]}/fsync"
                                       "[own-half]", res))
        res = _fat_run(cfg, "fsync", ("fat.pool=all",), max_states, t)
        printed[key] = _fat_outcome(res)
        rows.append("out of scope, the printed pool: " + _fat_row(f"{key}/fsync[all]", res))
    from .outcomes import combine

    return {"outcome": str(combine(outcomes)), "readings": {"fat.pool": "own-half"},
            "bound": (f"every J2 instance of kverify.check.instances.FAT with each open "
                      f"half-plane holding k|F_i| robots and none on the y-axis "
                      f"({', '.join(k for k, _ in scope)}; {len(j2)} J2 instances), FSYNC and "
                      f"SSYNC, delta = 1, at most {max_states} states and {t:g} s each"),
            "instances": len(j2) * 2 + 2 * len(out_of_scope), "exercised": len(scope) * 2,
            "control": printed_outcome, "out_of_scope": out_of_scope, "out_of_scope_printed": printed,
            "detail": "bounded model checking of AlgorithmFatRobot: " + " | ".join(rows)}


# -- def-6.2.1-final: reach and remain under ASYNC ------------------------------------------------
FINAL_RUNS = (("fat-j2-pool-k1", OWN_HALF), ("fat-j2-k1", OWN_HALF), ("fat-unsafe-axis-k1", ()),
              ("fat-unsafe-k1", ()), ("fat-j1-chain-k1", ()))
"""ASYNC instances of the settled-final check whose graphs are exhaustive within the budget
(the J2 ones under fat.pool=own-half: under the printed pool fat-j2-pool-k1 livelocks and the
ASYNC graph of fat-j2-k1 exceeds 3000 states)."""

_STAY = "final configurations stay final"


@contextlib.contextmanager
def _positions_only_final() -> Iterator[None]:
    """The checker's final test read literally (Section 6.2.1 (i)-(iii) on the positions, a
    robot in mid-move included) for the duration of one check."""
    from ..check.fat_properties import FatRobotSystem
    from ..check.robots import RobotSystem

    old = FatRobotSystem.is_final
    FatRobotSystem.is_final = lambda self, st: RobotSystem.is_final(self, st)  # type: ignore
    try:
        yield
    finally:
        FatRobotSystem.is_final = old  # type: ignore


def fat_final_settled(b: Budget, runs: tuple = FINAL_RUNS, max_states: int = 20000) -> dict:
    """The proposed Section 6.2.1: C(t) is final iff (i)-(iii) hold *and no robot has a
    pending move* (each idle, or its computed destination is its position), checked as the
    finding was made: ASYNC bounded model checking (delta = 1) of 'final configurations stay
    final' and termination with that test, on :data:`FINAL_RUNS`. Control: with (i)-(iii) on
    the positions alone, 'final configurations stay final' must be violated on one of them (a
    robot passing through its circle), as in the finding on fat-j2-k1."""
    t = max(float(b.model_timeout), 60.0)
    from ..check.instances import FAT

    rows, outcomes, controls = [], [], []
    for key, rd in runs:
        res = _fat_run(FAT[key], "async", rd, max_states, t)
        st = {p: res.statuses.get(p, "absent") for p in (_STAY, "termination (Theorem 6.5.7)")}
        o = ("fail" if "violated" in st.values() else
             "pass" if all(v == "holds" for v in st.values()) else "incomplete")
        outcomes.append(o)
        rows.append(f"{key}/async{list(rd) or ''}: {o} ({res.states} states; "
                    + "; ".join(f"{p}: {v}" for p, v in st.items()) + ")")
        with _positions_only_final():
            ctl = _fat_run(FAT[key], "async", rd, max_states, t)
        cst = ctl.statuses.get(_STAY, "absent")
        controls.append(cst)
        rows.append(f"control, positions only: {key}/async: {_STAY}: {cst}")
    if "violated" not in controls:
        outcomes.append("incomplete")       # the check would not tell the definitions apart
    from .outcomes import combine

    return {"outcome": str(combine(outcomes)),
            "bound": (", ".join(k for k, _ in runs) + f" under ASYNC, delta = 1, at most "
                      f"{max_states} states and {t:g} s each"),
            "instances": len(runs), "exercised": len(runs),
            "control": "fail" if "violated" in controls else "pass",
            "detail": "ASYNC bounded model checking, final = (i)-(iii) and settled: "
                      + " | ".join(rows)}


# -- def-4.2-radius: a radius the disoriented robots agree on ------------------------------------
def _similarities() -> list[tuple[Any, Any]]:
    """A family of local frames (similarities): ``(map, scale)`` for rotations by 0, 90, 180
    degrees, a reflection, scales 1, 2 and 1/3 and origins at three points."""
    from ..geometry import pt

    mats = (((1, 0), (0, 1)), ((0, -1), (1, 0)), ((-1, 0), (0, -1)), ((1, 0), (0, -1)))
    out = []
    for (a, b_), (c, d) in mats:
        for s in (Q(1), Q(2), Q(1, 3)):
            for o in (pt(0, 0), pt(1, 2), pt(-3, 1)):
                def g(p: Any, a: Any = a, b_: Any = b_, c: Any = c, d: Any = d, s: Any = s,
                      o: Any = o) -> Any:
                    q = p - o
                    return pt((a * q.x + b_ * q.y) * s, (c * q.x + d * q.y) * s)
                out.append((g, s))
    return out


def _fixed_sets(max_m: int = 3, side: int = 3) -> list[tuple[Any, ...]]:
    from itertools import combinations

    from ..geometry import pt

    grid = [pt(x, y) for x in range(side) for y in range(side)]
    return [F for m in range(1, max_m + 1) for F in combinations(grid, m)]


def _agree(rule: Callable[[Any], Any], F: tuple, frames: list) -> str:
    """``agree`` when every frame's local radius, mapped back to global lengths, is the same;
    ``undefined`` when the rule gives none; else ``disagree``."""
    vals = []
    for g, s in frames:
        r = rule(tuple(g(f) for f in F))
        if r is None:
            return "undefined"
        vals.append(r / s)
    return "agree" if all(v == vals[0] for v in vals) else "disagree"


def radius_frames(b: Budget, max_m: int = 3, side: int = 3) -> dict:
    """Section 4.2's radius checked for what the disoriented robots need: every robot computes
    rho in its own frame (origin, orientation, handedness and unit of its own; a family of 36
    similarities) and the radii must be the same length. Exhaustive over every set of 1 to
    ``max_m`` fixed points of the ``side`` x ``side`` grid. The proposal holds when rho =
    rho_1/3 agrees on every F with m >= 2 and a constant agrees once the frames share the unit
    (scale 1), for m = 1. Controls: the text for m = 1 (rho_1 over an empty set: undefined on
    every F), 'any value' taken as the constant 1 in each robot's own unit (must disagree), and
    a planted non-equivariant rule rho_1^2/3 (must disagree)."""
    from ..geometry.radii import rho_no_axis

    frames = _similarities()
    shared = [(g, s) for g, s in frames if s == 1]
    sets = _fixed_sets(max_m, side)
    tally: dict[str, dict[str, int]] = {}

    def count(what: str, res: str) -> None:
        tally.setdefault(what, {}).setdefault(res, 0)
        tally[what][res] += 1

    for F in sets:
        m = len(F)
        if m >= 2:
            count("rho_1/3, m >= 2", _agree(rho_no_axis, F, frames))
            count("control: constant 1 in the robot's own unit, m >= 2",
                  _agree(lambda G: Q(1), F, frames))
            count("control (planted): rho_1^2/3, m >= 2",
                  _agree(lambda G: (lambda r: None if r is None else r * r * 3)(
                      rho_no_axis(G)), F, frames))
        else:
            count("text, m = 1", _agree(rho_no_axis, F, frames))
            count("proposal: constant 1 of a common unit, m = 1", _agree(lambda G: Q(1), F,
                                                                          shared))
            count("control: constant 1 without a common unit, m = 1",
                  _agree(lambda G: Q(1), F, frames))
    n2 = sum(1 for F in sets if len(F) >= 2)
    n1 = len(sets) - n2
    ok = (tally["rho_1/3, m >= 2"].get("agree", 0) == n2
          and tally["proposal: constant 1 of a common unit, m = 1"].get("agree", 0) == n1)
    controls = (tally["text, m = 1"].get("undefined", 0) == n1
                and tally["control: constant 1 in the robot's own unit, m >= 2"]
                .get("disagree", 0) == n2
                and tally["control: constant 1 without a common unit, m = 1"]
                .get("disagree", 0) == n1
                and tally["control (planted): rho_1^2/3, m >= 2"].get("disagree", 0) > 0)
    outcome = "fail" if not ok else ("pass" if controls else "incomplete")
    return {"outcome": outcome,
            "bound": (f"every set of 1 to {max_m} fixed points of the {side} x {side} grid "
                      f"({len(sets)} sets: {n1} with m = 1), each in {len(frames)} local "
                      f"frames (rotations, a reflection, scales 1, 2, 1/3, three origins; "
                      f"{len(shared)} with the common unit)"),
            "instances": len(sets), "exercised": len(sets),
            "exhaustive": f"every fixed-point set of the bound ({len(sets)})",
            "tally": tally,
            "detail": "; ".join(f"{w}: " + ", ".join(f"{n} {r}" for r, n in sorted(d.items()))
                                for w, d in tally.items())}


# -- thm-3.7.5 and lem-4.4.11: the found counterexamples lie in the proposal's exception -----------
def _findings_of(claim: str, id_part: str = "") -> list[tuple[str, dict, dict]]:
    """``(path, meta, trace)`` of the findings of ``claim`` at the top of counterexamples/trace
    (JSON data only; nothing named in them is run)."""
    import glob
    import json
    import os

    from ..search import repo_root

    out = []
    folder = os.path.join(repo_root(), "counterexamples", "trace")
    for path in sorted(glob.glob(os.path.join(folder, "*.json"))):
        if path.endswith((".trace.json", ".config.json")):
            continue
        with open(path, encoding="utf-8") as fh:
            meta = json.load(fh)
        if meta.get("claim") != claim or id_part not in meta.get("id", ""):
            continue
        root = os.path.realpath(repo_root())
        tpath = os.path.realpath(os.path.join(root, str(meta["replay"][1])))
        if not tpath.startswith(root + os.sep):
            continue                    # a replay path outside the checkout is not read
        with open(tpath, encoding="utf-8") as fh:
            out.append((path, meta, json.load(fh)))
    return out


def in_slack_2dii_exception(config: Any) -> bool:
    """The exception proposed for Theorem 3.7.5: C(0) in I2, balanced, R_y(0) empty, k even
    (AgreementOneAxis case 2(d)(ii): the robots follow the symmetric strategy) and the criterion
    of Theorem 3.7.1 holds with n/2 the number of robots of each half-plane."""
    from ..models.one_axis import exists_p, one_axis_facts
    from ..numbers import sign
    from ..symmetry.one_axis_frame import balanced

    fa = one_axis_facts(config)
    if str(fa.cls) != "I2" or fa.ry or fa.k % 2 or not balanced(config.robots, config.fixed):
        return False
    x0 = fa.x0
    half = sum(1 for r in config.robots if sign(r.x - x0) > 0)
    p = exists_p(Q(half), fa.k, fa.m1)
    return p is not None and half - fa.k * (p - 1) >= (fa.k + 1) // 2


def slack_2dii_exception(b: Budget) -> dict:
    """Every counterexample kverify holds against Theorem 3.7.5 lies in the proposed exception
    (:func:`in_slack_2dii_exception`), and how much of the 3x3 grid family the exception takes.
    This does not show that AlgoSlack solves the configurations outside it."""
    from ..fileformat import from_dict
    from .chapter3 import GRID_FAMILIES_3, grid_classes_3

    found = _findings_of("thm-3.7.5")
    inside = [m["id"] for _, m, t in found if in_slack_2dii_exception(from_dict(t["config"]))]
    classes, _ = grid_classes_3(GRID_FAMILIES_3["thm-3.7.5"][0])
    excluded = sum(1 for _, c in classes if in_slack_2dii_exception(c))
    ok = bool(found) and len(inside) == len(found)
    return {"outcome": "pass" if ok else ("fail" if found else "incomplete"),
            "bound": (f"the {len(found)} findings of thm-3.7.5 in counterexamples/trace; the "
                      f"{len(classes)} placed classes of the 3x3 slack family (n = m = k = 2)"),
            "instances": len(found), "exercised": len(found),
            "detail": (f"{len(inside)} of {len(found)} findings lie in the exception "
                       f"({', '.join(sorted(inside))}); the exception takes {excluded} of the "
                       f"{len(classes)} placed classes of the family. A necessary test of the "
                       "proposal only: AlgoSlack outside the exception is not shown correct")}


def slack_2dii_family(b: Budget, limit: int | None = None) -> dict:
    """The proposal on the Chapter 3 AlgoSlack grid family (n = m = k = 2, every y-axis
    placement, FSYNC and SSYNC): ``pass`` when every placed class **outside** the exception
    (:func:`in_slack_2dii_exception`) is verified on its whole reachable graph (Theorem 3.7.5 as
    corrected holds on the family), ``fail`` when one of them has a counterexample (the
    exception misses it), ``incomplete`` otherwise; the classes inside are counted (those that
    fail show the exception is needed). ``limit``: only the first classes of each family (tests;
    never a pass). The explorations are the claim's own (shared within one run)."""
    from .chapter3 import GRID_FAMILIES_3, merged_outcomes

    t0 = time.perf_counter()
    tally: dict[str, dict[str, int]] = {"outside": {}, "inside": {}}
    missed: list[str] = []
    total = 0
    for fam in GRID_FAMILIES_3["thm-3.7.5"]:
        for name, c, outcome, why, _ in merged_outcomes(fam, float(b.model_timeout), limit=limit,
                                                        jobs=b.jobs, dask=b.dask,
                                                        log_dir=b.log_dir):
            side = "inside" if in_slack_2dii_exception(c) else "outside"
            tally[side][outcome] = tally[side].get(outcome, 0) + 1
            total += 1
            if side == "outside" and outcome == "fail" and len(missed) < 6:
                missed.append(f"{name} ({fam.scheduler}): {why}")
    out_ = tally["outside"]
    n_out = sum(out_.values())
    outcome = ("fail" if out_.get("fail") else
               "pass" if limit is None and n_out and out_.get("pass", 0) == n_out else
               "incomplete")
    text = "; ".join(f"{side}: " + ", ".join(f"{v} {k}" for k, v in sorted(t.items()))
                     for side, t in tally.items() if t)
    return {"outcome": outcome,
            "bound": ("the placed classes of the Chapter 3 AlgoSlack grid family (3x3, n = m = k "
                      "= 2, every y-axis placement), FSYNC and SSYNC"
                      + (f", the first {limit} of each" if limit is not None else "")
                      + f", at most {b.model_timeout:g} CPU s per exploration"),
            "instances": total, "exercised": n_out,
            "detail": (f"{total} class runs ({text}) outside / inside the proposed exception"
                       + (" | exception misses: " + " | ".join(missed) if missed else "")),
            "model_seconds": round(time.perf_counter() - t0, 1)}


def mtl_destination_reached(b: Budget) -> dict:
    """Every g_i counterexample kverify holds against Lemma 4.4.11 ends with the candidate's move
    completed at its computed destination (a move shorter than delta), the case the proposal
    adds; read from the traces (the last Move of each robot whose Look chose MovetoLine)."""
    found = _findings_of("lem-4.4.11", "movetoline-g-i")
    good = []
    for _, meta, trace in found:
        looks: dict[int, dict] = {}
        moves: dict[int, dict] = {}
        for e in trace["events"]:
            if e["kind"] == "look":
                looks[e["robot"]] = e
            elif e["kind"] == "move":
                moves[e["robot"]] = e
        mtl = [r for r, e in looks.items() if "A3" in e.get("reason", "")
               and e.get("dest") != e.get("start")]
        if mtl and all(moves.get(r, {}).get("frac") == "1" and moves[r].get("end")
                       and moves[r].get("pos") == looks[r]["dest"] for r in mtl):
            good.append(meta["id"])
    ok = bool(found) and len(good) == len(found)
    # a finding that carries readings is a counterexample under those readings only (e.g. the
    # c1.5 finding under no-axis.g-miss=distance-to-x): named with them, not hidden
    outside = [f"{meta['id']} (readings {meta['readings']})" if meta.get("readings")
               else meta["id"] for _, meta, _t in found if meta["id"] not in good]
    return {"outcome": "pass" if ok else ("fail" if found else "incomplete"),
            "bound": f"the {len(found)} g_i findings of lem-4.4.11 in counterexamples/trace",
            "instances": len(found), "exercised": len(found),
            "detail": (f"{len(good)} of {len(found)} end with the MovetoLine candidate at its "
                       f"computed destination ({', '.join(sorted(good))})"
                       + (f"; outside the proposal's exception: {', '.join(sorted(outside))}"
                          if outside else "")
                       + ". A necessary test of the proposal only: the corrected measure is "
                         "not model-checked here")}


def frefl_axis_on_line(b: Budget, side: int = 5, max_m: int = 4) -> dict:
    """The missing rule of Section 4.2.4 item 2 for FREFL sets with every fixed point on the
    line of symmetry L (no symmetric pair off F_c): the positive y-direction points from F_c
    towards the farthest fixed point, checked on every such set of 2 to ``max_m`` fixed points
    of the ``side`` x ``side`` grid: the farthest fixed point is unique (two at one distance on
    both sides would make F symmetric about the perpendicular line too: FMULT), kverify's
    axis (:func:`kverify.symmetry.notions.global_y_axis`, ``extrapolated``) points at it, and
    it is frame-independent (the axis of every moved set is the image of the axis, under the
    similarities of :data:`kverify.proofs.crosscheck_defs.SIMILARITIES`). Control: the text's
    rule (the farthest symmetric pair off F_c) has no pair on every such set, and a rule that
    is not frame-independent (the frame's own +y) is caught on every such set."""
    from ..configuration import Configuration
    from ..geometry import Point, cross, dot, norm2
    from ..numbers import sign
    from ..symmetry.notions import NoAxisClass, f_partition, global_y_axis
    from .crosscheck_defs import SIMILARITIES, linear, same_direction, transformed

    cases = unique = pointed = moved_ok = no_pair = control_caught = 0
    bad: list[str] = []
    for F in _fixed_sets(max_m, side):
        if len(F) < 2:
            continue
        c = Configuration((), F, 1)
        if f_partition(c) != NoAxisClass.FREFL:
            continue
        fc = c.centroid()
        ax = global_y_axis(c)
        on_line = ax is not None and all(
            sign(cross(ax.direction, f - fc)) == 0 for f in F)
        if not on_line or ax is None:
            continue
        cases += 1
        no_pair += ax.extrapolated                    # the text's pair rule found nothing
        far = max(norm2(f - fc) for f in F)
        tops = [f for f in F if sign(norm2(f - fc) - far) == 0]
        unique += len(tops) == 1
        if len(tops) == 1 and same_direction(ax.direction, tops[0] - fc) \
                and sign(dot(ax.direction, tops[0] - fc)) > 0:
            pointed += 1
        elif len(bad) < 3:
            bad.append(f"{[(str(f.x), str(f.y)) for f in F]}: axis {ax.direction}")
        ok, control = True, True
        for g in SIMILARITIES:
            mv = global_y_axis(transformed(c, g))
            ok = ok and mv is not None and same_direction(mv.direction, linear(g[1], ax.direction))
            # control: the frame's own +y (a rule that is not frame-independent) must fail
            control = control and same_direction(Point(Q(0), Q(1)), linear(g[1], Point(Q(0), Q(1))))
        moved_ok += ok
        control_caught += not control
    passed = cases > 0 and unique == cases == pointed == moved_ok == no_pair == control_caught
    out: dict[str, Any] = {"outcome": "pass" if passed else "fail", "applicable": cases,
                           "exercised": cases}
    if passed:
        out["exhaustive"] = (f"every FREFL set of 2 to {max_m} fixed points of the "
                             f"{side}x{side} grid with every fixed point on L ({cases} sets)")
    return {
        **out,
        "bound": (f"every set of 2 to {max_m} points of the {side}x{side} grid that is FREFL with "
                  f"every fixed point on its line of symmetry; {len(SIMILARITIES)} similarities"),
        "detail": (f"{cases} FREFL sets with every fixed point on L: the text's pair rule finds "
                   f"no pair on {no_pair}; the farthest fixed point is unique on {unique}; "
                   f"kverify's axis points at it on {pointed} and is frame-independent on "
                   f"{moved_ok}; control: the frame's own +y direction is caught as "
                   f"frame-dependent on {control_caught}"
                   + (f"; not: {'; '.join(bad)}" if bad else ""))}


def fat_657_j1(b: Budget) -> dict:
    """Theorem 6.5.7 restricted to J1 (the proposal): AlgorithmFatRobot, default readings, on
    every J1 class of Chapter 6's grid family (the doubled 3x3 patch as placed, n = m = 2,
    k = 1), FSYNC and SSYNC, each on its whole reachable graph (the merged outcome: every
    property of the theorem, termination included). ``pass`` only when both families pass."""
    from .chapter6 import FatGrid, grid_evidence_6

    evs = [grid_evidence_6("thm-6.5.7", FatGrid("J1", sched), float(b.model_timeout))
           for sched in ("fsync", "ssync")]
    outcome = ("fail" if any(e["outcome"] == "fail" for e in evs) else
               "pass" if all(e["outcome"] == "pass" for e in evs) else "incomplete")
    out: dict[str, Any] = {"outcome": outcome,
                           "applicable": sum(int(e.get("applicable") or 0) for e in evs),
                           "exercised": sum(int(e.get("exercised") or 0) for e in evs),
                           "bound": " | ".join(str(e.get("bound")) for e in evs),
                           "detail": " | ".join(str(e.get("detail")) for e in evs)}
    if outcome == "pass":
        out["exhaustive"] = "; ".join(str(e.get("exhaustive")) for e in evs)
    return out


def definition_readings(claim: str) -> Callable[[Budget], dict]:
    """The proposal for a definition whose symbols the text leaves undefined (Definitions 4.4.1
    and 4.4.5's ``alpha``; Section 4.4.1.1's ``D_j2`` and unit of ``2``; Definition 6.2.1's
    ``eta`` and ``I_3``): under every reading kverify
    proposes the definition is well defined, agrees with a recount and is frame-independent,
    on the 4x4 patch (:func:`kverify.proofs.crosscheck_regions.proposal_evidence`)."""
    def run(b: Budget) -> dict:
        from .crosscheck_regions import proposal_evidence

        return proposal_evidence(claim, time_limit=b.crosscheck_seconds)
    return run


CORRECTION_CHECKS: dict[str, Callable[[Budget], dict]] = {
    "def-4.4.1-alpha-readings": definition_readings("def-4.4.1"),
    "def-4.4.1.1-phase-readings": definition_readings("def-4.4.1.1-phases"),
    "def-4.4.5-alpha-readings": definition_readings("def-4.4.5"),
    "def-6.2.1-pivot-readings": definition_readings("def-6.2.1"),
    "def-6.4.3-notation-readings": definition_readings("def-6.4.3-circleformation"),
    "def-6.4.1-downward-readings": definition_readings("def-6.4.1-downward"),
    "def-6.4.2-pivotsel-readings": definition_readings("def-6.4.2-pivotsel"),
    "def-6.2-model-disjoint-disks": definition_readings("def-6.2-model"),
    "def-5.3.2-suitable-readings": definition_readings("def-5.3.2-suitable-notation"),
    "def-6.4.4-dispatch-readings": definition_readings("def-6.4.4-algo"),
    "fat-657-j1": fat_657_j1,
    "frefl-axis-on-line": frefl_axis_on_line,
    "no-axis-x-at-r-along-line": no_axis_x_at_r,
    "no-axis-table-4.3-a2-row": table_43_a2,
    "opaque1-table-5.2-corrected": table_52_corrected,
    "fat-pool-own-half-balanced": fat_pool_own_half,
    "fat-final-settled": fat_final_settled,
    "no-axis-radius-frames": radius_frames,
    "slack-2dii-exception": slack_2dii_exception,
    "slack-2dii-family": slack_2dii_family,
    "mtl-destination-reached": mtl_destination_reached,
    "orbit-count-374-corrected": _against_orbit(
        _i5_odd, lambda q: corrected_374(q.n, q.k, q.m1, q.fy),
        "corrected Theorem 3.7.4 (floor(n/k) > 2 m_1, or the p-window)"),
    "orbit-count-372-withdrawn": _against_orbit(
        _i5_even, lambda q: False,
        "Theorem 3.7.2 withdrawn (no I5 configuration with k even and n < km is unsolvable by "
        "the mirror argument)"),
    "orbit-count-slack-corrected": _against_orbit(
        lambda q: True, lambda q: corrected_slack_unsolvable(q.n, q.k, q.m1, q.fy),
        "Theorems 3.7.1, 3.7.3 and corrected 3.7.4 (3.7.2 withdrawn)"),
}
"""name -> ``fn(budget) -> evidence`` (the same evidence shape as the claims' checks)."""

FINDING_CHECKS = frozenset({"slack-2dii-exception", "mtl-destination-reached"})
"""Checks that read the committed findings of a claim (each must lie in the proposal's exception):
a necessary test of the proposal, not a model check of it."""


def check_names(row: dict) -> list[str]:
    """The correction's own checks: ``check = "name"`` or ``check = ["name", ...]``."""
    got = row.get("check")
    return [got] if isinstance(got, str) and got else \
        [c for c in got if isinstance(c, str) and c] if isinstance(got, list) else []


def evaluate_corrections(rows: list[dict], claims: list[dict], budget: Budget,
                         run: bool = True, previous: list[dict] | None = None) -> list[dict]:
    """Each correction with its evidence: its own ``check`` (run, or reused from
    ``previous``) and the outcomes of the named ``evidence`` of the claim's results."""
    by_id = {c["id"]: c for c in claims}
    old = {(p["claim"], p["statement"]): p for p in previous or []}
    out = []
    for r in rows:
        item = {k: r[k] for k in ("claim", "kind", "statement", "why") if k in r}
        src = by_id.get(r.get("evidence_claim", r["claim"]), {})
        orig = by_id.get(r["claim"], {})
        item["original_status"] = orig.get("status")
        evidence = []
        for name in check_names(r):
            fn = CORRECTION_CHECKS.get(name)
            if fn is None:
                ev = {"outcome": "error", "detail": f"unknown correction check {name!r}"}
            elif run:
                ev = fn(budget)
            else:
                ev = next((e for e in old.get((r["claim"], r["statement"]), {})
                           .get("evidence", []) if e.get("check") == name),
                          {"outcome": "unchecked", "detail": "not run (use --run)"})
            evidence.append({"check": name, "method": "exhaustive", **ev})
        for role, cname in ([("evidence", c) for c in r.get("evidence", [])]
                            + [("problem", c) for c in r.get("problem", [])]):
            e = next((x for x in src.get("evidence", []) if x.get("check") == cname), None)
            evidence.append({"check": cname, "role": role,
                             "method": (e or {}).get("method", "?"),
                             "outcome": (e or {}).get("outcome", "not run"),
                             "detail": (e or {}).get("detail", "no such evidence in the "
                                                                "results (run the claim)"),
                             **({"readings": e["readings"]} if e and e.get("readings") else {})})
        item["evidence"] = evidence
        item["status"] = _status(r, evidence)
        out.append(item)
    return out


def _status(r: dict, evidence: list[dict]) -> str:
    """``checked`` (its own exhaustive check passed), ``supported`` (the named evidence under
    the proposed rule passed), ``undecided`` (some evidence incomplete), ``contradicted`` (a
    check of the proposal failed), ``unchecked`` (no evidence)."""
    if not evidence:
        return "unchecked"
    own = [e for e in evidence if e["check"] in check_names(r)]
    if any(e["outcome"] == "fail" for e in own):
        return "contradicted"
    if own and all(e["outcome"] == "pass" for e in own):
        return "checked"
    rest = [e for e in evidence if e not in own and e.get("role") != "problem"]
    if any(e["outcome"] == "fail" for e in rest):
        return "contradicted"
    if rest and all(e["outcome"] == "pass" for e in rest):
        return "supported"
    return "undecided" if rest or own else "unchecked"


# -- lem-4.4.11: the corrected progress, model-checked under each reading of g_i ------------------
def mtl_g_corrected(reading: str) -> Callable[[Budget], dict]:
    """The correction of Lemma 4.4.11 under ``no-axis.g-miss=reading``: the property
    :data:`kverify.check.no_axis_properties.G_CORRECTED` on every grid family of
    ``GRID_FAMILIES["lem-4.4.11"]`` run under that reading (the claim's own explorations,
    shared within one run: the property is evaluated on the same graphs). ``pass`` when it
    holds on every class of every family, each explored exhaustively, and was judged on some
    step; ``fail`` when a class violates it; else ``incomplete``."""

    def run(b: Budget) -> dict:
        import dataclasses

        from ..check.no_axis_properties import G_CORRECTED
        from ..readings import Readings
        from .chapter4 import GRID_FAMILIES, grid_evidence

        t0 = time.perf_counter()
        fams = [f for f in GRID_FAMILIES["lem-4.4.11"]
                if Readings.parse(f.readings).get("no-axis.g-miss") == reading]
        outs, rows, n, ex, fails = [], [], 0, 0, []
        for fam in fams:
            ev = grid_evidence("lem-4.4.11", dataclasses.replace(fam, properties=(G_CORRECTED,)),
                               max(float(b.model_timeout), 60.0))
            outs.append(ev["outcome"])
            n += int(ev.get("applicable") or 0)
            ex += int(ev.get("exercised") or 0)
            c = ev.get("counts", {})
            rows.append(f"{fam.label}: {ev['outcome']} ({c.get('pass', 0)} pass, "
                        f"{c.get('fail', 0)} fail, {c.get('gap', 0)} gap, "
                        f"{c.get('incomplete', 0)} incomplete; judged in "
                        f"{ev.get('exercised')} classes)")
            if ev["outcome"] == "fail":
                fails.append(ev["detail"].split("violations: ", 1)[-1][:400])
        outcome = ("fail" if "fail" in outs else
                   "pass" if outs and all(o == "pass" for o in outs) and ex > 0 else
                   "incomplete")
        return {"outcome": outcome, "readings": {"no-axis.g-miss": reading},
                "bound": (f"the {len(fams)} grid families of lem-4.4.11 under no-axis.g-miss="
                          f"{reading} (every class of each, exhaustive graphs, FSYNC and SSYNC "
                          f"steps)"),
                "instances": n, "exercised": ex,
                "detail": (f"'{G_CORRECTED}' under no-axis.g-miss={reading}: "
                           + " | ".join(rows)
                           + (" | violations: " + " | ".join(fails[:2]) if fails else "")),
                "model_seconds": round(time.perf_counter() - t0, 1)}

    return run


CORRECTION_CHECKS["mtl-g-corrected[distance-to-x]"] = mtl_g_corrected("distance-to-x")
CORRECTION_CHECKS["mtl-g-corrected[not-judged]"] = mtl_g_corrected("not-judged")
CORRECTION_CHECKS["def-4.4.7-readings"] = definition_readings("def-4.4.7")
CORRECTION_CHECKS["def-4.4.14-readings"] = definition_readings("def-4.4.14")


def _def_4_4_10_readings(b: Budget) -> dict:
    """Definition 4.4.10's proposal (issue 13, eleventh session): ``g_i`` and ``N_1`` under both
    readings agree with a recount beyond the claim's family
    (:func:`kverify.proofs.crosscheck_progress.proposal_evidence`)."""
    from .crosscheck_progress import proposal_evidence

    return proposal_evidence(time_limit=b.crosscheck_seconds)


CORRECTION_CHECKS["def-4.4.10-readings"] = _def_4_4_10_readings
