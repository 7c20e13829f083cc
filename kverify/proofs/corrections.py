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

import tomllib
from typing import Any, Callable

from ..errors import InputError
from .checks import Budget

__all__ = ["load_corrections", "corrected_374", "corrected_slack_unsolvable",
           "CORRECTION_CHECKS", "evaluate_corrections", "no_axis_x_at_r", "X_AT_R"]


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


CORRECTION_CHECKS: dict[str, Callable[[Budget], dict]] = {
    "no-axis-x-at-r-along-line": no_axis_x_at_r,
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
        name = r.get("check")
        if name:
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
    own = [e for e in evidence if e["check"] == r.get("check")]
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
