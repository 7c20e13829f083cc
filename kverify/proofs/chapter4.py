"""Claims of Chapter 4 (AlgorithmNoAxis) checked by the bounded model checker.

The same shape as :data:`kverify.proofs.modelcheck.CLAIM_PROPERTIES`: each claim reads some
properties of :func:`kverify.check.no_axis_properties.check_no_axis` over a family of the Chapter 4
instances (:data:`kverify.check.instances.NO_AXIS`), each explored once per run (cached):

* Lemma 4.4.2 -- ``termination`` and ``Table 4.1`` on the SymmetryBreaking instances
  (*partial*: termination of the whole algorithm, stronger than the lemma's phase exit);
* Lemmas 4.4.3, 4.4.4 (SymmetryBreaking), 4.4.9 (MovetoLine), 4.5.1 (FASYM u FREFL), 4.5.2
  (FCHIR), 4.5.3 (FMULT) -- ``solvability preserved`` (``C(t)`` never meets Theorem 4.3.1's
  criterion) on the instances whose runs go through the lemma's phases;
* Lemmas 4.4.11-4.4.13 -- ``termination`` on the MovetoLine instances (*partial*: the measure
  ``g_i`` of Definition 4.4.10 is not checked separately);
* Theorem 4.5.4 -- the merged outcome (termination and every safety property) on every
  solvable instance;
* the phase tables (``def-4.4.3.1-phases``) -- ``Table 4.3`` and ``a phase of Algorithm 4.1
  holds``;
* Theorem 4.3.1 -- the negative control: under the mirror-symmetric SSYNC adversary of the proof
  the configuration stays symmetric and never becomes final.

A property on a graph cut by the state budget is ``incomplete``, never ``pass``.
"""

from __future__ import annotations

import time
from typing import Any, Callable

__all__ = ["CH4_INSTANCES", "CLAIM_PROPERTIES", "chapter4_evidence", "register_checks",
           "MAX_STATES"]

MAX_STATES = 1500
"""State budget per exploration (the runs are bounded by counts, not only by time)."""

_SB = (("na-sb-p1-k1", "fsync"), ("na-sb-p1-k1", "ssync"), ("na-sb-p2-k1", "fsync"),
       ("na-sb-p2-k1", "ssync"))
_P6 = (("na-fasym-p6-k1", "fsync"), ("na-frefl-p6-k1", "fsync"), ("na-fasym-p6-k1", "ssync"),
       ("na-frefl-p6-k1", "ssync"))
_CHIR = (("na-fchir-p8-k1", "fsync"), ("na-fchir-p8-k1", "ssync"))
_MULT = (("na-fmult-p11-k1", "fsync"), ("na-fmult-p11-k1", "ssync"),
         ("na-p9-centre-k1", "fsync"), ("na-p9-centre-k1", "ssync"))
_MTL = (("na-fchir-p8-k1", "fsync"), ("na-p9-centre-k1", "fsync"),
        ("na-p9-centre-k1", "ssync"))

CH4_INSTANCES: dict[str, tuple[tuple[str, str], ...]] = {
    "sb": _SB, "p6": _P6, "chir": _CHIR, "mult": _MULT + _SB, "mtl": _MTL,
    "all": _P6 + _CHIR + _MULT + _SB, "negative": (("na-thm431-k1", "mirror"),),
}
"""Instance families: (NO_AXIS key, scheduler); ``mirror`` is the symmetric adversary."""

_SOLV = "solvability preserved (Theorem 4.3.1 never holds)"
_TERM = "termination (every fair run reaches a final configuration)"

CLAIM_PROPERTIES: dict[str, tuple[str, tuple[str, ...], bool]] = {
    "lem-4.4.2": ("sb", (_TERM, "Table 4.1 (SymmetryBreaking transitions)"), True),
    "lem-4.4.3": ("sb", (_SOLV,), False),
    "lem-4.4.4": ("sb", (_SOLV,), False),
    "lem-4.4.9": ("mtl", (_SOLV,), False),
    "lem-4.4.11": ("mtl", (_TERM,), True),
    "lem-4.4.12": ("mtl", (_TERM,), True),
    "lem-4.4.13": ("mtl", (_TERM,), True),
    "lem-4.5.1": ("p6", (_SOLV,), False),
    "lem-4.5.2": ("chir", (_SOLV,), False),
    "lem-4.5.3": ("mult", (_SOLV,), False),
    "thm-4.5.4": ("all", (), False),
    "def-4.4.3.1-phases": ("all", ("Table 4.3 (AlgorithmNoAxis transitions)",
                                   "a phase of Algorithm 4.1 holds"), False),
    "thm-4.3.1": ("negative", ("configuration stays symmetric about the axis",
                               "no final configuration is reached"), False),
}
"""claim -> (instance family, properties read (empty: the merged outcome), partial)."""

_CACHE: dict[tuple, Any] = {}


def _result(key: str, sched: str, timeout: float) -> Any:
    from ..check.instances import NO_AXIS
    from ..check.no_axis_properties import check_no_axis

    k = (key, sched, timeout)
    if k not in _CACHE:
        if sched == "mirror":
            _CACHE[k] = check_no_axis(NO_AXIS[key], symmetric_adversary=True,
                                      max_states=MAX_STATES, timeout=timeout)
        else:
            _CACHE[k] = check_no_axis(NO_AXIS[key], sched, max_states=MAX_STATES,
                                      timeout=timeout)
    return _CACHE[k]


def _outcome(res: Any, names: tuple[str, ...]) -> tuple[str, str]:
    from ..check.outcome import HOLDS, VIOLATED

    exhaustive = bool(res.outcome.name == "verified" or (
        getattr(res.outcome, "bound", {}) or {}).get("exhaustive"))
    if not names:
        o = {"verified": "pass", "counterexample": "fail"}.get(res.outcome.name, "incomplete")
        why = res.counterexamples[0].reason if res.counterexamples else res.outcome.name
        return o, why
    sts = {n: res.statuses.get(n, "absent") for n in names}
    if any(s == VIOLATED for s in sts.values()):
        return "fail", "; ".join(f"{n}: {s}" for n, s in sts.items())
    if all(s == HOLDS for s in sts.values()) and exhaustive:
        return "pass", "holds on the whole reachable graph"
    return "incomplete", "; ".join(f"{n}: {s}" for n, s in sts.items())


def chapter4_evidence(claim: str, timeout: float = 600.0) -> dict:
    """The model-checking evidence of a Chapter 4 ``claim`` over its instance family."""
    family, names, partial = CLAIM_PROPERTIES[claim]
    t0 = time.perf_counter()
    rows, outcomes, cex = [], [], None
    for key, sched in CH4_INSTANCES[family]:
        res = _result(key, sched, timeout)
        o, why = _outcome(res, names)
        outcomes.append(o)
        rows.append(f"{key}/no-axis/{sched}: {o} ({res.states} states; {why})")
        if o == "fail" and cex is None:
            cex = (f"python -c \"from kverify.check.instances import NO_AXIS; from "
                   f"kverify.check.no_axis_properties import check_no_axis; print(check_no_axis("
                   f"NO_AXIS['{key}'], '{sched}', max_states={MAX_STATES}).outcome)\"")
    overall = "fail" if "fail" in outcomes else ("pass" if all(o == "pass" for o in outcomes)
                                                 else "incomplete")
    ev: dict[str, Any] = {
        "outcome": overall, "partial": partial or None,
        "bound": (f"{len(rows)} instances, delta = 1/10, stops {{destination, half way, "
                  f"delta}}, identity frame with frame invariance checked at every state, "
                  f"every scheduling choice, at most {MAX_STATES} states and {timeout:g} s "
                  f"per exploration; readings: defaults"),
        "property": ", ".join(names) if names else "the merged outcome (termination and "
                                                   "every safety property)",
        "applicable": len(rows),
        "detail": "bounded model checking (kverify.check.no_axis_properties): " + " | ".join(rows),
        "model_seconds": round(time.perf_counter() - t0, 1)}
    if overall == "fail":
        ev["refutes"] = "statement under the default readings"
        ev["reproduce"] = cex
    return ev


def register_checks(add: Callable[..., None]) -> None:
    """Register one ``bounded-model-check`` per claim with the claims registry's ``add``."""
    for claim in CLAIM_PROPERTIES:
        add(claim, "bounded-model-check", "modelcheck", _runner(claim))


def _runner(claim: str) -> Callable[[Any], dict]:
    def run(b: Any) -> dict:
        return chapter4_evidence(claim, max(float(b.model_timeout), 60.0))

    return run
