"""Claims of Chapter 3 checked by the bounded model checker (:mod:`kverify.check`).

Each instance (configuration, algorithm, scheduler) is explored once per run by
:func:`kverify.check.run.check_instance` (with and without symmetry reduction; cached here, so
several claims share one exploration) and every claim reads the status of *its* property:

* Lemma 3.5.2 -- ``no possible collision`` and ``no multiplicity point`` (every collision, a
  stronger property than the lemma's; evidence *partial*, because the checker does not confirm
  that the lemma's premise, a stale candidate at the first agreement, occurs in the bound);
* Lemma 3.5.3 -- ``solvability preserved`` (C(t) never meets the criterion of its regime);
* Lemma 3.5.5 -- ``progress measure V_j decreases`` (synchronous rounds only, see
  docs/modelcheck.md); Lemmas 3.5.4 and 3.5.6-3.5.9 read the same combined measure, so their
  evidence is *partial* (the lemma's own statement is not checked separately);
* Theorems 3.5.10, 3.6.2, 3.7.5, 3.8.3 -- ``termination`` plus every safety property, i.e. the
  instance's merged outcome: ``verified`` only when every run was exhaustive.

A property that holds only on a graph cut by a budget or by a counterexample search gives
``incomplete`` (never ``pass``); a ``violated`` property gives ``fail`` with the
command that reproduces it (``kverify check``, which writes the trace).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

__all__ = ["Instance", "INSTANCES", "CLAIM_PROPERTIES", "instance_result", "modelcheck_evidence"]


@dataclass(frozen=True)
class Instance:
    """One model-checking instance: a reference configuration, an algorithm, a scheduler."""

    key: str
    algorithm: str
    scheduler: str

    @property
    def label(self) -> str:
        return f"{self.key}/{self.algorithm}/{self.scheduler}"


def _configuration(key: str) -> Any:
    """The configuration of an instance key (``kverify.check.instances.REFERENCE`` or extra)."""
    from ..check.instances import REFERENCE

    if key in REFERENCE:
        return REFERENCE[key]
    return _extra()[key]


def _extra() -> dict:
    """Small instances for AlgoSurplus (n > km), AlgoSlack (n < km), AlgokEPF (Section 3.8)."""
    from ..configuration import Configuration
    from ..geometry import pt

    f2 = (pt(3, 0), pt(-3, 0))
    return {
        "surplus-i4-k1": Configuration((pt(-5, 0), pt(5, 0), pt(-5, 3), pt(5, 3)), f2, 1,
                                       name="I4, n = 4 > km = 2 (AlgoSurplus)"),
        "surplus-i3-k1": Configuration((pt(-5, 0), pt(5, 0), pt(0, 4)), f2, 1,
                                       name="I3, n = 3 > km = 2 (AlgoSurplus)"),
        "slack-i2-k2": Configuration((pt(-5, 0), pt(5, 2), pt(0, 4)), f2, 2,
                                     name="I2, n = 3 < km = 4 (AlgoSlack)"),
        "kepf-i4-k1": Configuration((pt(-5, 0), pt(5, 0)), f2, 1,
                                    name="I4, k = 1 (AlgokEPF)"),
    }


_ONE_AXIS = (Instance("i4-k1", "one-axis", "fsync"), Instance("i4-k1", "one-axis", "ssync"),
             Instance("i4-k1", "one-axis", "async"), Instance("i3-k1", "one-axis", "fsync"),
             Instance("i4b-k1", "one-axis", "fsync"))
_SYNC = tuple(i for i in _ONE_AXIS if i.scheduler != "async")

INSTANCES: dict[str, tuple[Instance, ...]] = {
    "one-axis": _ONE_AXIS,
    "one-axis-sync": _SYNC,
    "surplus": (Instance("surplus-i4-k1", "surplus", "fsync"),
                Instance("surplus-i3-k1", "surplus", "fsync")),
    "slack": (Instance("slack-i2-k2", "slack", "fsync"),),
    "kepf": (Instance("kepf-i4-k1", "kepf", "fsync"),),
}
"""Instance families (all explored exhaustively in seconds on this machine, see the evidence)."""

_SAFETY = ("no multiplicity point", "no possible collision")
_PROGRESS = "progress measure V_j decreases (Lemmas 3.5.4-3.5.9)"

CLAIM_PROPERTIES: dict[str, tuple[str, tuple[str, ...], bool]] = {
    "lem-3.5.2": ("one-axis", _SAFETY, True),
    "lem-3.5.3": ("one-axis", ("solvability preserved",), False),
    "lem-3.5.4": ("one-axis-sync", (_PROGRESS,), True),
    "lem-3.5.5": ("one-axis-sync", (_PROGRESS,), False),
    "lem-3.5.6": ("one-axis-sync", (_PROGRESS,), True),
    "lem-3.5.7": ("one-axis-sync", (_PROGRESS,), True),
    "lem-3.5.8": ("one-axis-sync", (_PROGRESS,), True),
    "lem-3.5.9": ("one-axis-sync", (_PROGRESS,), True),
    "thm-3.5.10": ("one-axis", (), False),
    "thm-3.6.2": ("surplus", (), False),
    "thm-3.7.5": ("slack", (), False),
    "thm-3.8.3": ("kepf", (), False),
}
"""claim -> (instance family, properties read (empty: the merged outcome), partial)."""

_CACHE: dict[tuple, Any] = {}


def instance_result(inst: Instance, timeout: float) -> Any:
    """The (cached) :class:`~kverify.check.run.InstanceResult` of one instance."""
    key = (inst, timeout)
    if key not in _CACHE:
        from ..check.run import check_instance

        _CACHE[key] = check_instance(_configuration(inst.key), inst.algorithm, inst.scheduler,
                                     timeout=timeout)
    return _CACHE[key]


def _property_outcome(res: Any, names: tuple[str, ...]) -> tuple[str, str]:
    """``pass`` / ``fail`` / ``incomplete`` for ``names`` on one instance, with a reason."""
    from ..check.outcome import HOLDS, VIOLATED

    if not names:
        return ({"verified": "pass", "counterexample": "fail"}.get(res.outcome, "incomplete"),
                res.reason or "every property holds, every run exhaustive")
    sts = {n: res.statuses.get(n, "absent") for n in names}
    if any(s == VIOLATED for s in sts.values()):
        return "fail", "; ".join(f"{n}: {s}" for n, s in sts.items())
    if all(s == HOLDS for s in sts.values()) and res.bound.get("exhaustive"):
        return "pass", "holds on the whole reachable graph"
    return "incomplete", ("; ".join(f"{n}: {s}" for n, s in sts.items())
                          + ("" if res.bound.get("exhaustive") else "; graph not exhaustive"))


def modelcheck_evidence(claim: str, timeout: float = 60.0) -> dict:
    """The model-checking evidence of ``claim`` over its instance family.

    Parameters
    ----------
    claim : str
        A key of :data:`CLAIM_PROPERTIES`.
    timeout : float
        Seconds per exploration (each instance has two: reduced and full).
    """
    family, names, partial = CLAIM_PROPERTIES[claim]
    t0 = time.perf_counter()
    rows, outcomes, cex = [], [], None
    for inst in INSTANCES[family]:
        res = instance_result(inst, timeout)
        outcome, why = _property_outcome(res, names)
        outcomes.append(outcome)
        rows.append(f"{inst.label}: {outcome} ({res.states} reduced / "
                    f"{res.states_without_reduction} full states; {why})")
        if outcome == "fail" and cex is None:
            cex = (f"kverify check <{inst.key}> --algorithm {inst.algorithm} "
                   f"--scheduler {inst.scheduler}: {res.reason}")
    overall = "fail" if "fail" in outcomes else ("pass" if all(o == "pass" for o in outcomes)
                                                 else "incomplete")
    what = ", ".join(names) if names else "the merged outcome (termination and every safety " \
                                          "property)"
    ev: dict[str, Any] = {
        "outcome": overall, "partial": partial or None,
        "bound": (f"{len(rows)} instances ({', '.join(i.label for i in INSTANCES[family])}), "
                  f"delta = 1/10, stops {{destination, half way, delta}}, local frames "
                  f"{{identity, x-flip}}, every scheduling choice, exhaustive state graphs, "
                  f"timeout {timeout:g} s per exploration"),
        "property": what, "applicable": len(rows),
        "detail": "bounded model checking (kverify.check): " + " | ".join(rows),
        "model_seconds": round(time.perf_counter() - t0, 1)}
    if overall == "fail":
        ev["refutes"] = "statement"
        ev["reproduce"] = cex
    return ev

