"""Claims of Chapter 4 (AlgorithmNoAxis) checked by the bounded model checker.

The same shape as :data:`kverify.proofs.modelcheck.CLAIM_PROPERTIES`: each claim reads some
properties of :func:`kverify.check.no_axis_properties.check_no_axis` over a family of the Chapter 4
instances (:data:`kverify.check.instances.NO_AXIS`), each explored once per run (cached per
instance, scheduler and readings):

* Lemma 4.4.2 -- ``termination`` and ``Table 4.1`` on the SymmetryBreaking instances
  (*partial*: termination of the whole algorithm, stronger than the lemma's phase exit), under
  the default readings and under each other value of ``no-axis.D_j2`` (the FSYNC delta = 1/10
  runs, and the delta = rho_1 runs under FSYNC and SSYNC);
* Lemmas 4.4.3, 4.4.4 (SymmetryBreaking), 4.4.9 (MovetoLine), 4.5.1 (FASYM u FREFL), 4.5.2
  (FCHIR), 4.5.3 (FMULT) -- ``solvability preserved`` (``C(t)`` never meets Theorem 4.3.1's
  criterion) on the instances whose runs go through the lemma's phases;
* Lemmas 4.4.11-4.4.13 -- the progress measures of Definition 4.4.10 (``g_i`` and ``V_k``,
  transition properties of :mod:`kverify.check.no_axis_properties`) and ``termination`` on the
  MovetoLine instances;
* Theorem 4.5.4 -- termination and every safety property on every solvable instance (the phase
  tables are the claim ``def-4.4.3.1-phases`` and the MovetoLine measures Lemmas 4.4.11/4.4.12,
  not this theorem's);
* the phase tables (``def-4.4.3.1-phases``) -- ``Table 4.3`` and ``a phase of Algorithm 4.1
  holds``;
* Theorem 4.3.1 -- the negative control: under the mirror-symmetric SSYNC adversary of the proof
  the configuration stays symmetric and never becomes final.

Every evidence records the readings it ran under in the registry's shape (``{reading name:
value}``, every AlgorithmNoAxis reading, defaults included). A violated liveness property whose
counterexample ends where a robot's plan is an undefined step of the text (e.g. MovetoLine with
``x = r_i``: Section 4.4.2.4 gives no movement) is not a counterexample to the claim: the row's
outcome is ``gap`` and the evidence quotes the passage (:data:`UNDEFINED_STEPS`). A property on a
graph cut by the state budget is ``incomplete``, never ``pass``.

Examples
--------
>>> CLAIM_PROPERTIES["lem-4.4.2"][0]
'sb'
>>> sorted(default_readings())[:2]
['no-axis.A1-axis', 'no-axis.A1-members']
>>> undefined_step_of("MovetoLine: undefined: r_i lies on its destination line (x = r_i) and "
...                   "is still a surplus robot")["line"]
1397
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any, Callable

from .outcomes import Evidence, ProofOutcome, combine

__all__ = ["CH4_INSTANCES", "CLAIM_PROPERTIES", "READING_VARIANTS", "UNDEFINED_STEPS",
           "NoAxisRun", "chapter4_evidence", "register_checks", "default_readings",
           "undefined_step_of", "undefined_steps_at", "MAX_STATES", "RHO1_DELTA",
           "GridFamily", "GRID_FAMILIES", "GRID_WHERE", "grid_classes", "grid_evidence",
           "EXTRA_FAMILIES", "FAMILY_PROPERTIES", "check_properties", "MIN_SECONDS",
           "budget_note", "mirror_induction", "mirror_induction_evidence", "fchir_rho_classes",
           "FCHIR_SHAPES_3X3", "POINT_SETS"]

MAX_STATES = 1500
"""State budget per exploration (the runs are bounded by counts, not only by time)."""


@dataclass(frozen=True)
class NoAxisRun:
    """One exploration: a key of ``NO_AXIS``, a scheduler (``mirror``: the symmetric adversary
    of Theorem 4.3.1), readings (``NAME=VALUE``; empty: the defaults) and the adversary's
    minimum move ``delta`` (any positive constant in the thesis; 1/10 or 1 here)."""

    key: str
    scheduler: str
    readings: tuple[str, ...] = ()
    delta: str = "1/10"

    @property
    def label(self) -> str:
        r = "" if not self.readings else "[" + ",".join(self.readings) + "]"
        d = "" if self.delta == "1/10" else f"(delta={self.delta})"
        return f"{self.key}/no-axis/{self.scheduler}{d}{r}"


def _fam(*pairs: tuple[str, str]) -> tuple[NoAxisRun, ...]:
    """The runs with delta = 1/10 and, after them, the same runs with delta = 1 (their graphs
    are small enough to be exhaustive within the registry's budget: docs/modelcheck.md)."""
    return (tuple(NoAxisRun(k, s) for k, s in pairs)
            + tuple(NoAxisRun(k, s, delta="1") for k, s in pairs))


_SB_PAIRS = (("na-sb-p1-k1", "fsync"), ("na-sb-p1-k1", "ssync"), ("na-sb-p2-k1", "fsync"),
             ("na-sb-p2-k1", "ssync"))
RHO1_DELTA = "8"
"""delta = rho_1 of the SymmetryBreaking instances and of na-thm431-k1 (F = {(-4, 0), (4, 0)}): the
SymmetryBreaking delta = 1/10 and
delta = 1 graphs are not exhaustive within any budget tried (more than 884 / 527 states at depth
8, FSYNC: the stops {destination, half way, delta} of both robots multiply at every step), with
delta = rho_1 they are (about 40 states): the same P1 -> P2 -> P3 paths, with non-rigid stops
only on moves longer than rho_1 (docs/modelcheck.md, issue 13, fourth session)."""
_SB_ASYNC = tuple(NoAxisRun(k, "async", delta=RHO1_DELTA) for k in ("na-sb-p1-k1", "na-sb-p2-k1"))
"""The ASYNC runs of the SymmetryBreaking instances, delta = rho_1 (exhaustive: 260 and 248
states, fifth session; with delta = 1/10 or 1 not even the FSYNC graphs fit the budget)."""
_SB = (_fam(*_SB_PAIRS) + tuple(NoAxisRun(k, s, delta=RHO1_DELTA) for k, s in _SB_PAIRS)
       + _SB_ASYNC)


def _async1(*keys: str) -> tuple[NoAxisRun, ...]:
    """The ASYNC runs with delta = 1 (exhaustive in 40-700 states: docs/modelcheck.md; with
    delta = 1/10 only na-fmult-p11-k1's ASYNC graph fits the budget)."""
    return tuple(NoAxisRun(k, "async", delta="1") for k in keys)


_P6 = _fam(("na-fasym-p6-k1", "fsync"), ("na-frefl-p6-k1", "fsync"),
           ("na-fasym-p6-k1", "ssync"), ("na-frefl-p6-k1", "ssync")) + _async1(
    "na-fasym-p6-k1", "na-frefl-p6-k1")
_CHIR = _fam(("na-fchir-p8-k1", "fsync"), ("na-fchir-p8-k1", "ssync")) + _async1(
    "na-fchir-p8-k1")
_P5 = _fam(("na-p5-k1", "fsync"), ("na-p5-k1", "ssync")) + tuple(
    NoAxisRun("na-p5-mtl-k1", s, delta="1") for s in ("fsync", "ssync"))
"""na-p5-mtl-k1 with delta = 1 only (15 states; its delta = 1/10 graph was not tried)."""
_MULT = _fam(("na-fmult-p11-k1", "fsync"), ("na-fmult-p11-k1", "ssync"),
             ("na-p9-centre-k1", "fsync"), ("na-p9-centre-k1", "ssync")) + _P5 + _async1(
    "na-fmult-p11-k1", "na-p9-centre-k1", "na-p5-k1", "na-p5-mtl-k1")
_MTL = _fam(("na-fchir-p8-k1", "fsync"), ("na-p9-centre-k1", "fsync"),
            ("na-p9-centre-k1", "ssync")) + _P5
_MTL_ASYNC = _async1("na-fchir-p8-k1", "na-p9-centre-k1", "na-p5-k1", "na-p5-mtl-k1")
"""Lemmas 4.4.11/4.4.12's measures are judged on FSYNC/SSYNC steps only (not-applicable under
ASYNC), so the ASYNC MovetoLine runs belong to Lemma 4.4.9's family only."""

CH4_INSTANCES: dict[str, tuple[NoAxisRun, ...]] = {
    "sb": _SB, "p6": _P6, "chir": _CHIR, "mult": _MULT + _SB, "mtl": _MTL,
    "mtl-solv": _MTL + _MTL_ASYNC,
    "all": tuple(r for r in _P6 + _CHIR + _MULT + _SB if r.delta in ("1", RHO1_DELTA)),
    "negative": (NoAxisRun("na-thm431-k1", "mirror"),
                 NoAxisRun("na-thm431-k1", "mirror", delta="1"),
                 NoAxisRun("na-thm431-k1", "mirror", delta=RHO1_DELTA)),
}
"""Instance families (default readings); ``mirror`` is the symmetric adversary. ``all``
(Theorem 4.5.4, the phase tables) holds the delta = 1 and delta = rho_1 runs only: the delta =
1/10 graphs are not
exhaustive within the registry's budget (docs/modelcheck.md), and the delta = 1/10 runs that
end in MovetoLine's undefined step are trace findings of Theorem 4.5.4 already."""

CH4_INSTANCES["negative-rational"] = tuple(
    NoAxisRun(k, "mirror", delta=d) for k in ("na-thm431-k1", "na-thm431-sb-k1",
                                              "na-thm431-far-k1") for d in ("2", "5"))
"""Theorem 4.3.1's negative control with minimum moves delta = 2 and 5 (sixth session): the
mirror graphs of na-thm431-k1 with delta = 1/10 and 1 stop at the budget (exact zero tests on
nested radicals); these are decided (5-122 states), na-thm431-sb-k1 through SymmetryBreaking
(m1 along the bisector) and na-thm431-far-k1 with non-rigid stops on a rational line."""

CH4_INSTANCES["p45-start"] = tuple(
    NoAxisRun(k, s, delta=d) for k in ("na-p5-k1", "na-p5-mtl-k1", "na-p4-m4-k1",
                                       "na-p4-near-k1")
    for d in (RHO1_DELTA, "1") for s in ("fsync", "ssync"))
"""The instances whose ``C(0)`` is in P4 (FCHIR: na-p4-m4-k1, na-p4-near-k1) or P5 (FMULT:
na-p5-k1, na-p5-mtl-k1), FSYNC and SSYNC with delta = 8 and 1 (3-35 states each): Lemma 4.4.13
read as an ``eventually`` property from ``C(0)`` (no grid class starts in P4; the P5 grid
family is :data:`GRID_FAMILIES` ``["lem-4.4.13"]``)."""

CH4_INSTANCES["mtl-t42"] = tuple(dict.fromkeys(
    tuple(r for r in _MTL if r.delta != "1/10") + CH4_INSTANCES["p45-start"]
    + tuple(r for r in _SB if r.delta == RHO1_DELTA and r.scheduler != "async")))
"""Table 4.2 (``def-4.4.2.1-phases``, eleventh session): the decided runs that go through
MovetoLine -- the MovetoLine instances with delta = 1, the P4 / P5 starts with delta = 8 and 1,
and the SymmetryBreaking instances with delta = rho_1 (P1 -> P2 -> P3 -> P11 -> P5), FSYNC and
SSYNC (the property is not judged under ASYNC). The delta = 1/10 MovetoLine graphs are not
exhaustive within the registry's budget (docs/modelcheck.md); they are left out rather than
reported incomplete, and the claim's weight is in its grid families."""

EXTRA_FAMILIES: dict[str, tuple[tuple[str, str], ...]] = {
    "thm-4.3.1": (("negative-rational", "mirror delta=2,5"),),
    "lem-4.4.13": (("p45-start", "C(0) in P4 v P5 delta=1,8"),),
}
"""claim -> (family of :data:`CH4_INSTANCES`, label): checks of their own beside the claim's
``bounded-model-check`` (which keeps its undecided runs)."""

_X = "MovetoLine ends: every fair run from C(0) in P4 v P5 leaves P4 v P5 (Lemma 4.4.13)"
"""Lemma 4.4.13's statement as a property (``kverify.check.no_axis_properties.X_PROPERTY``,
present on the runs whose ``C(0)`` is in P4 v P5)."""

FAMILY_PROPERTIES: dict[str, tuple[str, ...]] = {"p45-start": (_X,)}
"""Families of :data:`EXTRA_FAMILIES` that read other properties than their claim's
``bounded-model-check`` (``lem-4.4.13``'s reads ``V_k`` and termination, partial; these read the
lemma's own statement)."""

_SOLV = "solvability preserved (Theorem 4.3.1 never holds)"
_TERM = "termination (every fair run reaches a final configuration)"
_G = "MovetoLine: g_i(t') + delta <= g_i(t) for the candidate (Lemma 4.4.11)"
_V = "MovetoLine: V_k = (N_1, g_i) decreases (Definition 4.4.10, Lemma 4.4.12)"
_GC = ("MovetoLine: g_i(t') + delta <= g_i(t), or r_i(t') is its destination at t, or "
       "p_1(t) does not exist (Lemma 4.4.11 as corrected)")
"""``kverify.check.no_axis_properties.G_CORRECTED``: the correction of Lemma 4.4.11 (read by
the correction checks of :mod:`kverify.proofs.corrections`, never by a claim's own check)."""
_MEASURES = (_G, _V, _X, _GC)
_T41 = "Table 4.1 (SymmetryBreaking transitions)"
_T43 = "Table 4.3 (AlgorithmNoAxis transitions)"
_T42 = "Table 4.2 (MovetoLine transitions)"
"""``kverify.check.no_axis_properties.T42_PROPERTY`` (Definition 4.4.2.1's claim; eleventh
session)."""
_PHASE = "a phase of Algorithm 4.1 holds"
_TABLES = (_T41, _T42, _T43, _PHASE)
_ALL_BUT_TABLES = ("*",)

CLAIM_PROPERTIES: dict[str, tuple[str, tuple[str, ...], bool]] = {
    "lem-4.4.2": ("sb", (_TERM, _T41), True),
    "lem-4.4.3": ("sb", (_SOLV,), False),
    "lem-4.4.4": ("sb", (_SOLV,), False),
    "lem-4.4.9": ("mtl-solv", (_SOLV,), False),
    "lem-4.4.11": ("mtl", (_G,), False),
    "lem-4.4.12": ("mtl", (_V,), False),
    "lem-4.4.13": ("mtl", (_V, _TERM), True),
    "lem-4.5.1": ("p6", (_SOLV,), False),
    "lem-4.5.2": ("chir", (_SOLV,), False),
    "lem-4.5.3": ("mult", (_SOLV,), False),
    "thm-4.5.4": ("all", _ALL_BUT_TABLES, False),
    "def-4.4.3.1-phases": ("all", (_T43, _PHASE), False),
    "def-4.4.2.1-phases": ("mtl-t42", (_T42,), True),
    "thm-4.3.1": ("negative", ("configuration stays symmetric about the axis",
                               "no final configuration is reached"), False),
}
"""claim -> (instance family, properties read, partial). ``("*",)``: every property of the
run except the phase tables (:data:`_TABLES`) and the MovetoLine measures."""

READING_VARIANTS: dict[str, tuple[str, ...]] = {
    "lem-4.4.2": ("no-axis.D_j2=D", "no-axis.D_j2=second-farthest-zero"),
    "lem-4.4.3": ("no-axis.D_j2=D", "no-axis.D_j2=second-farthest-zero"),
    "lem-4.4.4": ("no-axis.D_j2=D", "no-axis.D_j2=second-farthest-zero"),
}
"""claim -> the other reading values it is also checked under, one at a time, each a check of
its own (``bounded-model-check[NAME=VALUE]``) on the FSYNC delta = 1/10 runs of its family and
on its delta = rho_1 runs (FSYNC and SSYNC; exhaustive in seconds); the other graphs do not fit
the registry's budget twice over."""


@dataclass(frozen=True)
class UndefinedStep:
    """A plan reason of AlgorithmNoAxis that marks a step the text leaves undefined."""

    marker: str
    line: int
    passage: str
    what: str


UNDEFINED_STEPS: tuple[UndefinedStep, ...] = (
    UndefinedStep(
        "(x = r_i)", 1397,
        "Let x ∈ L be the point such that r_i x is perpendicular to L. ... m_6: ... If x is not "
        "a robot position, then r_i moves along r_i x towards x. Otherwise, the actions are "
        "similar to the case 2 [m_5] (line 1429)",
        "a surplus robot that already lies at x (on its destination half-line, or at F_c when "
        "the perpendicular foot lies behind F_c) is still a surplus robot of its wedge: c_1-c_3 "
        "and m_4-m_6 (Section 4.4.2.4) give it no movement (x = r_i, so r_i x is a point and "
        "m_5's angle x r_i y is undefined); the robots stay and C(t) never becomes final"),
    UndefinedStep(
        "m4(ii): undefined", 1424,
        "let y be the closest robot position or the virtual robot position from q (such that q, "
        "y and x are not collinear), which lies on C(f_j, rho)",
        "no robot or virtual robot position lies on the saturated circle off the line q x"),
    UndefinedStep(
        "m5: undefined", 1428,
        "Let y be the closest robot position or the virtual robot position from x, which lies "
        "on L. In case there are no such robots, take y = F_c",
        "y = x: the angle x r_i y is zero, no point z"),
    UndefinedStep(
        "m2: undefined", 1256,
        "Let T be the tangent to the circle C(F_c, d(F_c, r_i)) at r_i(t). Suppose it "
        "intersects h_j^+ and h_j^- at the points p_1 and p_2",
        "the tangent does not meet h_j^+ / h_j^-, or the points are not constructible"),
    UndefinedStep(
        "m3(b): undefined", 1259,
        "Let B be the ray starting from F_c such that angle r_i F_c B = 1/2 min(angle r_i F_c "
        "r_v, angle r_i F_c h_j)",
        "no r_v and no r_i on h_j"),
    UndefinedStep(
        "MovetoLine: undefined (", 1384,
        "The wedge boundary T_{i+1} that lies in the clock-wise direction from V_i is selected "
        "as the destination line",
        "the destination line (Definitions 4.4.5-4.4.8) cannot be formed"),
)
"""The undefined steps AlgorithmNoAxis reports (its ``Plan.stay`` reasons), with the passage
(seed-file line) that leaves them undefined. Not here: the reading ``no-axis.P7-frame=stay``
(its stay is a reading's choice, recorded by the run's readings)."""


def undefined_step_of(reason: str) -> dict | None:
    """The undefined step a plan ``reason`` names (``line``, ``passage``, ``what``), or None."""
    for u in UNDEFINED_STEPS:
        if u.marker in reason:
            return {"line": u.line, "passage": u.passage, "what": u.what}
    return None


def default_readings(variant: tuple[str, ...] = ()) -> dict[str, str]:
    """``{name: value}`` of every reading AlgorithmNoAxis consults (defaults, then ``variant``)
    -- the shape the claims registry reads evidence readings in."""
    from ..algorithms.no_axis.registration import READINGS
    from ..readings import Readings

    return Readings.parse(variant).resolved(READINGS)


def undefined_steps_at(positions: tuple, fixed: tuple, k: int, readings: Any) -> list[dict]:
    """The robots whose plan at the configuration ``positions`` is an undefined step of the
    text (each ``{robot, reason, line, passage, what}``). Plans are computed in the frame
    translated to the robot (the algorithm is equivariant: ``plans are frame-invariant``)."""
    from ..algorithms.base import Snapshot
    from ..algorithms.no_axis.algorithm_no_axis import algorithm_no_axis

    out: list[dict[str, Any]] = []
    if len(set(positions)) < len(positions):
        return out
    for i, me in enumerate(positions):
        snap = Snapshot(tuple(p - me for p in positions), i, tuple(f - me for f in fixed), k,
                        agreement="no-axis")
        plan = algorithm_no_axis(snap, readings)
        if any(not c.is_stay() for c in plan.choices):
            continue
        hit = undefined_step_of(plan.reason)
        if hit is not None:
            out.append({"robot": i, "reason": plan.reason, **hit})
    return out


_CACHE: dict[tuple, Any] = {}

MIN_SECONDS: dict[tuple[str, str], float] = {("na-p5-k1", "1/10"): 400.0,
                                             ("na-p4-near-k1", "1"): 300.0}
"""(instance, delta) -> the least wall budget per exploration of a run whose graph is known to
be finite and small: na-p5-k1 with delta = 1/10 is exhaustive in 617 states (depth 92, 31 CPU s
FSYNC, seventh session: one robot moves along one straight segment towards F_c, its stops
{half way, delta, destination} give 616 positions) but a 60 s wall budget under load cut it at
609 / 440 states. na-p4-near-k1 with delta = 1 under SSYNC is exhaustive in 26 states but took 62 CPU
s (91 s wall at load 4.7, eleventh session; a 60 s budget cut it at 23). A budget, not a result: the
run is still bounded by :data:`MAX_STATES`."""


def _result(run: NoAxisRun, timeout: float) -> Any:
    from ..check.instances import NO_AXIS
    from ..check.no_axis_properties import check_no_axis
    from ..numbers import parse_number
    from ..readings import Readings

    timeout = max(timeout, MIN_SECONDS.get((run.key, run.delta), 0.0))
    k = (run, timeout)
    if k not in _CACHE:
        rd = Readings.parse(run.readings)
        delta = parse_number(run.delta)
        if run.scheduler == "mirror":
            _CACHE[k] = check_no_axis(NO_AXIS[run.key], symmetric_adversary=True, readings=rd,
                                      max_states=MAX_STATES, timeout=timeout, delta=delta)
        else:
            _CACHE[k] = check_no_axis(NO_AXIS[run.key], run.scheduler, readings=rd,
                                      max_states=MAX_STATES, timeout=timeout, delta=delta)
    return _CACHE[k]


def _names(res: Any, names: tuple[str, ...]) -> tuple[str, ...]:
    """The properties read: ``names``, or for ``("*",)`` every invariant, transition and
    liveness property of the run except the phase tables and the MovetoLine measures (devices
    of the proofs, claims of their own; ``sometimes`` properties and those
    with nothing to judge on this instance, e.g. the MovetoLine measures of a P6 run, are not
    read)."""
    from ..check.outcome import NOT_APPLICABLE, NOT_WITNESSED, WITNESSED

    if names == _ALL_BUT_TABLES:
        return tuple(n for n, st in res.statuses.items() if n not in _TABLES + _MEASURES
                     and n.split(" [", 1)[0] not in _MEASURES
                     and st not in (WITNESSED, NOT_WITNESSED, NOT_APPLICABLE))
    return names


def _gap_of(res: Any, run: NoAxisRun, prop: str) -> dict | None:
    """The undefined step that explains the counterexample of ``prop`` (a liveness property
    whose run ends in states where some robot's plan is an undefined step), or None."""
    from ..check.instances import NO_AXIS

    return gap_in(res, NO_AXIS[run.key], run.readings, prop, run.label)


def gap_in(res: Any, config: Any, readings: tuple[str, ...], prop: str,
           label: str) -> dict | None:
    """:func:`_gap_of` for any configuration ``config`` (``readings``: ``NAME=VALUE``)."""
    from ..readings import Readings

    cexs = [c for c in res.counterexamples if c.property == prop]
    if not cexs or cexs[0].kind not in ("deadlock", "livelock"):
        return None
    c = cexs[0]
    start = c.cycle_start if c.cycle_start is not None else len(c.path) - 1
    for step in c.path[start:]:
        pos = tuple(r.pos for r in step.state.robots)
        hits = undefined_steps_at(pos, config.fixed, config.k, Readings.parse(readings))
        if hits:
            h = hits[0]
            return {"line": h["line"], "passage": h["passage"], "what": h["what"],
                    "witness": {"robots": [list(p.strs()) for p in pos],
                                "fixed": [list(f.strs()) for f in config.fixed],
                                "k": config.k, "robot": h["robot"], "plan": h["reason"]},
                    "property": prop, "instance": label}
    return None


def _outcome(res: Any, run: NoAxisRun, names: tuple[str, ...]) -> tuple[str, str, dict | None]:
    from ..check.outcome import HOLDS, VIOLATED

    names = _names(res, names)
    sts = {n: res.statuses.get(n, "absent") for n in names}
    # The checker reports ``holds`` (not ``holds within bound`` / ``unknown``) only when the
    # property was decided on the whole reachable graph (explore._statuses), so a run whose
    # outcome is a counterexample of *another* property still decides these ones: e.g. the
    # safety properties of na-p5-k1 (delta = 1), whose termination fails by a gap.
    exhaustive = bool(res.outcome.name == "verified" or (
        getattr(res.outcome, "bound", {}) or {}).get("exhaustive")) or (
        getattr(res, "frontier", 1) == 0 and bool(sts)
        and all(s == HOLDS for s in sts.values()))
    why = "; ".join(f"{n}: {s}" for n, s in sts.items())
    bad = [n for n, s in sts.items() if s == VIOLATED]
    gaps = {n: _gap_of(res, run, n) for n in bad}
    if any(g is None for g in gaps.values()):
        c = next((c for c in res.counterexamples if c.property in bad and gaps[c.property]
                  is None), None)
        return "fail", why + (f" ({c.reason})" if c is not None and c.reason else ""), None
    if gaps:
        g = next(g for g in gaps.values() if g is not None)
        return "gap", why + f" (undefined step, line {g['line']}: {g['witness']['plan']})", g
    if all(s == HOLDS for s in sts.values()) and exhaustive:
        return "pass", "holds on the whole reachable graph", None
    return "incomplete", why + ("" if exhaustive else "; graph not exhaustive"
                                + budget_note(res)), None


def budget_note(res: Any) -> str:
    """What stopped an exploration (issue 13, eighth session: the incomplete rows of Lemmas
    4.4.9 and 4.5.3 are budgets, not undefined steps): the budget that ran out and the
    states left unexplored, e.g. ``" (timeout after 76 states, 41 unexplored)"``; "" when the
    result names no budget."""
    front = getattr(res, "frontier", None)
    left = f", {front} unexplored" if isinstance(front, int) and front else ""
    reason = getattr(res.outcome, "reason", None)
    if res.outcome.name == "incomplete" and reason:
        return f" ({reason} after {res.states} states{left})"
    if left:        # a counterexample of another property, on a graph cut by the budget
        return f" (a budget ran out after {res.states} states{left})"
    return ""


def _runs(claim: str, variant: tuple[str, ...], family: str | None = None
          ) -> tuple[NoAxisRun, ...]:
    runs = CH4_INSTANCES[family or CLAIM_PROPERTIES[claim][0]]
    if not variant:
        return runs
    return tuple(NoAxisRun(r.key, r.scheduler, variant, r.delta) for r in runs
                 if (r.scheduler == "fsync" and r.delta == "1/10") or r.delta == RHO1_DELTA)


def chapter4_evidence(claim: str, timeout: float = 600.0, variant: tuple[str, ...] = (),
                      family: str | None = None) -> dict:
    """The model-checking evidence of a Chapter 4 ``claim`` over its instance family (or the
    family ``family`` of :data:`CH4_INSTANCES`: :data:`EXTRA_FAMILIES`), under the default
    readings with the ``NAME=VALUE`` readings of ``variant`` (see the module docstring)."""
    _family, names, partial = CLAIM_PROPERTIES[claim]
    if family in FAMILY_PROPERTIES:
        names, partial = FAMILY_PROPERTIES[family], False
    t0 = time.perf_counter()
    rows, outcomes, cex, gap = [], [], None, None
    runs = _runs(claim, variant, family)
    for run in runs:
        res = _result(run, timeout)
        o, why, g = _outcome(res, run, names)
        outcomes.append(o)
        rows.append(f"{run.label}: {o} ({res.states} states; {why})")
        if o == "fail" and cex is None:
            cex = (f"python -c \"from kverify.check.instances import NO_AXIS; from "
                   f"kverify.check.no_axis_properties import check_no_axis; from kverify.readings "
                   f"import Readings; from kverify.numbers import parse_number; "
                   f"print(check_no_axis(NO_AXIS['{run.key}'], "
                   f"'{run.scheduler}', readings=Readings.parse({list(run.readings)!r}), "
                   f"delta=parse_number('{run.delta}'), max_states={MAX_STATES}).outcome)\"")
        if g is not None and gap is None:
            gap = g
    overall = combine(outcomes)
    what = ("termination and every safety property (not the phase tables)"
            if names == _ALL_BUT_TABLES else ", ".join(names))
    rd = default_readings(variant)
    reproduce, extra = None, {}
    if overall == ProofOutcome.FAIL:
        reproduce = cex
    elif overall == ProofOutcome.GAP and gap is not None:
        extra = {"gap": gap}
        w = gap["witness"]
        reproduce = (
            "python -c \"from kverify.proofs.chapter4 import undefined_steps_at; from "
            "kverify.geometry import pt; from kverify.numbers import parse_number as q; "
            "from kverify.readings import Readings; print(undefined_steps_at(tuple(pt(q(a), "
            f"q(b)) for a, b in {w['robots']!r}), tuple(pt(q(a), q(b)) for a, b in "
            f"{w['fixed']!r}), {w['k']}, Readings.parse({list(variant)!r})))\"")
    return Evidence(
        overall, "bounded model checking (kverify.check.no_axis_properties): " + " | ".join(rows),
        bound=(f"{len(rows)} instances ({', '.join(r.label for r in runs)}), delta = 1/10 "
               f"unless the label says otherwise (delta = 1, or delta = {RHO1_DELTA} = rho_1 "
               f"of the SymmetryBreaking instances), "
               f"stops {{destination, half way, delta}}, identity frame with frame "
               f"invariance checked at every state, every scheduling choice, at most "
               f"{MAX_STATES} states and {timeout:g} s per exploration"
               + "".join(f" ({k} with delta = {d}: at least {v:g} s)"
                         for (k, d), v in MIN_SECONDS.items()
                         if any(r.key == k and r.delta == d for r in runs))),
        property=what, applicable=len(rows), readings=rd,
        readings_note=("default readings of docs/interpretations.md 4.x" if not variant else
                       "default readings of docs/interpretations.md 4.x except "
                       + ", ".join(variant) + " (the FSYNC delta = 1/10 and the delta = "
                       "rho_1 runs)"),
        partial=partial or None,
        refutes="statement" if overall == ProofOutcome.FAIL else None, reproduce=reproduce,
        model_seconds=round(time.perf_counter() - t0, 1), extra=extra).to_json()


def register_checks(add: Callable[..., None]) -> None:
    """Register one ``bounded-model-check`` per claim with the claims registry's ``add``, and
    one ``bounded-model-check[NAME=VALUE]`` per reading variant of :data:`READING_VARIANTS`."""
    for claim in CLAIM_PROPERTIES:
        add(claim, "bounded-model-check", "modelcheck", _runner(claim, ()))
        for v in READING_VARIANTS.get(claim, ()):
            add(claim, f"bounded-model-check[{v}]", "modelcheck", _runner(claim, (v,)))
    for claim, extra in EXTRA_FAMILIES.items():
        for key, label in extra:
            add(claim, f"bounded-model-check[{label}]", "modelcheck", _family_runner(claim, key))
    for claim, fams in GRID_FAMILIES.items():
        for fam in fams:
            add(claim, f"bounded-model-check[{fam.label}]", "modelcheck",
                _grid_runner(claim, fam))
    add("thm-4.3.1", "mirror-induction", "symbolic",
        lambda b: mirror_induction_evidence(max(float(b.model_timeout), 60.0)))


def check_properties(claim: str, check: str) -> tuple[str, ...]:
    """The properties the registered check ``check`` of ``claim`` reads: its grid family's or
    extra family's own (:attr:`GridFamily.properties`, :data:`FAMILY_PROPERTIES`), else the
    claim's (:data:`CLAIM_PROPERTIES`); for the vacuity audit.

    >>> check_properties("lem-4.4.13", "bounded-model-check[C(0) in P4 v P5 delta=1,8]")[0][:16]
    'MovetoLine ends:'
    >>> check_properties("lem-4.4.13", "bounded-model-check") == CLAIM_PROPERTIES["lem-4.4.13"][1]
    True
    """
    label = check[check.index("[") + 1:-1] if "[" in check else None
    for fam in GRID_FAMILIES.get(claim, ()):
        if fam.label == label and fam.properties:
            return fam.properties
    for key, lab in EXTRA_FAMILIES.get(claim, ()):
        if lab == label and key in FAMILY_PROPERTIES:
            return FAMILY_PROPERTIES[key]
    return CLAIM_PROPERTIES[claim][1]


def _grid_runner(claim: str, fam: "GridFamily") -> Callable[[Any], dict]:
    def run(b: Any) -> dict:
        return grid_evidence(claim, fam, max(float(b.model_timeout), 60.0))

    return run


def _family_runner(claim: str, family: str) -> Callable[[Any], dict]:
    def run(b: Any) -> dict:
        return chapter4_evidence(claim, max(float(b.model_timeout), 60.0), (), family)

    return run


def _runner(claim: str, variant: tuple[str, ...]) -> Callable[[Any], dict]:
    def run(b: Any) -> dict:
        return chapter4_evidence(claim, max(float(b.model_timeout), 60.0), variant)

    return run


# ---------------------------------------------------------------------------------------------
# Exhaustive families: every congruence class of a small grid (issue 13, fifth session)


@dataclass(frozen=True)
class GridFamily:
    """Every congruence class of the ``side x side`` square patch with ``n`` robots, ``m`` fixed
    points and ``k`` (:func:`kverify.enumerate.instances.enumerated_instances`, orderly
    generation, one placement per class, as placed: coordinates rational), restricted to the
    classes whose ``C(0)`` is solvable (Theorem 4.3.1's criterion fails: the hypothesis of the
    lemmas) and meets ``where`` (:data:`GRID_WHERE`), each explored by
    :func:`~kverify.check.no_axis_properties.check_no_axis` under ``scheduler`` with the
    adversary's minimum move ``delta`` and at most ``max_states`` states."""

    side: int
    n: int
    m: int
    k: int
    where: str
    scheduler: str = "fsync"
    delta: str = "1"
    max_states: int = 400
    readings: tuple[str, ...] = ()
    """``NAME=VALUE`` readings of the runs (empty: the defaults)."""
    properties: tuple[str, ...] = ()
    """The properties read (empty: the claim's own, :data:`CLAIM_PROPERTIES`)."""
    points: str = ""
    """Empty: the classes of the ``side x side`` square patch; else a key of
    :data:`POINT_SETS` (a placement space of its own, e.g. ``fchir3x3-rho``)."""

    @property
    def label(self) -> str:
        r = "" if not self.readings else " [" + ",".join(self.readings) + "]"
        g = f"grid-{self.side}x{self.side}" if not self.points else self.points
        return (f"{g} n={self.n} m={self.m} k={self.k} {self.where} "
                f"{self.scheduler} delta={self.delta}{r}")

    @property
    def command(self) -> str:
        r = "".join(f" --reading {x}" for x in self.readings)
        if self.points:
            return (f"python -c \"from kverify.proofs.chapter4 import GridFamily, "
                    f"grid_classes; print([n for n, c, v, i in grid_classes({self!r}) if i "
                    f"== 'yes'])\" (the family's classes; each run by check_no_axis)")
        return (f"kverify check --enumerate --model no-axis --algorithm no-axis --grid "
                f"{self.side} --robots {self.n} --fixed {self.m} --k {self.k} --as-placed "
                f"--scheduler {self.scheduler} --delta {self.delta} --max-states "
                f"{self.max_states}{r}")


def _sb_of(sc: Any) -> str:
    from ..algorithms.no_axis.symmetry_breaking import sb_phase

    return sb_phase(sc) if sc.cls == "FMULT" else "-"


GRID_WHERE: dict[str, tuple[str, Callable[[Any], bool]]] = {
    "FMULT": ("C(0) in FMULT", lambda sc: sc.cls == "FMULT"),
    "FMULT-P1vP2": ("C(0) in FMULT and in P1 v P2 (Table 4.1)",
                    lambda sc: sc.cls == "FMULT" and _sb_of(sc) in ("P1", "¬P1∧P2")),
    "FMULT-P3": ("C(0) in FMULT and in ¬(P1 v P2) ∧ P3",
                 lambda sc: sc.cls == "FMULT" and _sb_of(sc) == "¬P1∧¬P2∧P3"),
    "FMULT-P4vP5": ("C(0) in FMULT and in P4 v P5 (P4 is defined for FCHIR only: P5)",
                    lambda sc: sc.cls == "FMULT" and _phase0(sc) == "P5"),
    "FASYM-FREFL": ("C(0) in FASYM u FREFL", lambda sc: sc.cls in ("FASYM", "FREFL")),
    "FCHIR": ("C(0) in FCHIR", lambda sc: sc.cls == "FCHIR"),
    "FMULT-notSB": ("C(0) in FMULT and in none of P1-P3 (SymmetryBreaking does not run at t = 0)",
                    lambda sc: sc.cls == "FMULT" and _sb_of(sc) not in (
                        "P1", "¬P1∧P2", "¬P1∧¬P2∧P3")),
    "FCHIR-P4": ("C(0) in FCHIR (the only class in which P4 can hold at any t: F does not "
                 "change)", lambda sc: sc.cls == "FCHIR"),
    "FCHIR-P4-start": ("C(0) in FCHIR and in ¬P7 ∧ P4 (MovetoLine runs at t = 0, Table 4.3)",
                       lambda sc: sc.cls == "FCHIR" and _phase0(sc) == "P4"),
}
"""Family key -> (what it says, predicate on the scene of ``C(0)``)."""


def _phase0(sc: Any) -> str:
    from ..algorithms.no_axis.algorithm_no_axis import phase

    return phase(sc)


GRID_DELTA = "8"
"""The adversary's minimum move on the grid families: with delta = 1 a SymmetryBreaking class
of the 3x3 grid (F = {(0, 2), (2, 0)}, R = {(0, 0), (1, 1)}) had 33 states after 104 CPU s and
was still open (its coordinates become nested radicals); with delta = 8 (every move shorter
than 8 rigid, longer ones stopped at {destination, half way, 8}) it is exhaustive in 13 states,
0.8 CPU s. A result holds for that adversary only (fifth session, docs/modelcheck.md)."""
_G3_22: dict[str, Any] = dict(side=3, n=2, m=2, k=1, delta=GRID_DELTA)
_G4_22: dict[str, Any] = dict(side=4, n=2, m=2, k=1, delta=GRID_DELTA)
GRID_FAMILIES: dict[str, tuple[GridFamily, ...]] = {
    "lem-4.4.3": (GridFamily(**_G3_22, where="FMULT-P1vP2"),
                  GridFamily(**_G4_22, where="FMULT-P1vP2")),
    "lem-4.4.4": (GridFamily(**_G4_22, where="FMULT-P3"),),
    "lem-4.4.9": (GridFamily(**_G4_22, where="FMULT-P4vP5"),),
    "lem-4.5.1": (GridFamily(side=3, n=3, m=3, k=1, delta=GRID_DELTA, where="FASYM-FREFL"),
                  GridFamily(side=3, n=3, m=3, k=1, delta="1", where="FASYM-FREFL")),
    "lem-4.5.2": (GridFamily(side=3, n=4, m=4, k=1, delta=GRID_DELTA, where="FCHIR"),
                  GridFamily(side=3, n=4, m=4, k=1, delta="1", where="FCHIR")),
    "lem-4.5.3": (GridFamily(**_G3_22, where="FMULT"),),
    "thm-4.5.4": (GridFamily(side=3, n=3, m=3, k=1, delta=GRID_DELTA, where="FASYM-FREFL"),
                  GridFamily(side=3, n=4, m=4, k=1, delta=GRID_DELTA, where="FCHIR"),
                  GridFamily(side=3, n=4, m=4, k=1, delta="1", where="FCHIR"),
                  GridFamily(**_G3_22, where="FMULT")),
}
"""claim -> the grid families of its ``bounded-model-check[grid ...]`` checks (the property read
is the claim's own: ``solvability preserved (Theorem 4.3.1 never holds)``). On the 3x3 grid with
n = m = 2 no class starts in P3 or P5 (6 start in P1 v P2), on the 4x4 grid 8 start in P3, 32 in
P5 and 24 in P1 v P2; FCHIR needs m = 4 (8 classes of the 3x3 grid with n = m = 4). The
FASYM u FREFL and FCHIR families are also run with delta = 1 (199 classes in about 470 s wall at
load 8, 8 classes in 8 s); the FMULT ones are not (a SymmetryBreaking class alone did not finish,
see :data:`GRID_DELTA`)."""

def _mtl_families(readings: tuple[str, ...] = ()) -> tuple[GridFamily, ...]:
    """The MovetoLine grid families (issue 13, sixth session): P4 on every FCHIR class of the
    3x3 grid with n = m = 4, k = 1 (F is FCHIR only with m = 4 there; P4 arises during the runs
    of 4 of the 8 classes, none starts in it), FSYNC and SSYNC with delta = 8, 1 and 1/2 (with
    delta = 8 or 1 every MovetoLine move is rigid, so Lemma 4.4.11's g_i is judged on no step:
    those families carry no weight for it; with delta = 1/2 it is judged; with delta = 1/10 four
    classes that never reach P4 have more than 2000 states); and the W_2 form (P5, line 1498)
    on every class of the 4x4 grid with n = m = 2, k = 1 whose C(0) is in P5 (32 classes),
    FSYNC and SSYNC with delta = 8 and 1."""
    p4 = tuple(GridFamily(side=3, n=4, m=4, k=1, where="FCHIR-P4", scheduler=s, delta=d,
                          max_states=2000, readings=readings)
               for d in (GRID_DELTA, "1", "1/2") for s in ("fsync", "ssync"))
    p5 = tuple(GridFamily(**{**_G4_22, "delta": d}, where="FMULT-P4vP5", scheduler=s,
                          max_states=2000, readings=readings)
               for d in (GRID_DELTA, "1") for s in ("fsync", "ssync"))
    return p4 + p5 + _w2_3x3(readings)


def _w2_3x3(readings: tuple[str, ...] = (), schedulers: tuple[str, ...] = ("fsync", "ssync")
            ) -> tuple[GridFamily, ...]:
    """The W_2 form on the 3x3 grid with n = m = 2, k = 1, where P5 arises during the runs:
    every FMULT class with delta = 8, and with delta = 1 every FMULT class that does not start
    in SymmetryBreaking (72 of 78: a SymmetryBreaking class with delta = 1 did not finish a
    single exploration, :data:`GRID_DELTA`)."""
    return (tuple(GridFamily(**_G3_22, where="FMULT", scheduler=s, readings=readings)
                  for s in schedulers)
            + tuple(GridFamily(side=3, n=2, m=2, k=1, delta="1", where="FMULT-notSB",
                               scheduler=s, max_states=2000, readings=readings)
                    for s in schedulers))


GRID_FAMILIES["lem-4.4.11"] = _mtl_families() + _mtl_families(("no-axis.g-miss=not-judged",))
"""Lemma 4.4.11 also under the other reading of an undefined ``g_i`` (``no-axis.g-miss``,
Section 4.4.2.6): under the default (``distance-to-x``) classes c1.5 and c9.2 of the 3x3 grid
fail with delta = 1 where m_4(ii)'s ray misses the destination half-line; under ``not-judged``
those steps are not judged (class c1.2, a destination nearer than delta, fails under both)."""
GRID_FAMILIES["lem-4.4.12"] = (_mtl_families() + _mtl_families(("no-axis.N1-count=excess",))[:-4]
                               + _w2_3x3(("no-axis.N1-count=excess",), ("fsync",)))
GRID_FAMILIES["lem-4.4.9"] = GRID_FAMILIES["lem-4.4.9"] + tuple(
    GridFamily(**{**_G4_22, "delta": "1"}, where="FMULT-P4vP5", scheduler=s, max_states=2000)
    for s in ("fsync", "ssync"))
GRID_FAMILIES["lem-4.5.3"] = GRID_FAMILIES["lem-4.5.3"] + tuple(
    GridFamily(side=3, n=2, m=2, k=1, delta="1", where="FMULT-notSB", scheduler=s,
               max_states=2000) for s in ("fsync", "ssync"))
"""The delta = 1 FMULT families (sixth session): the P5 classes of the 4x4 grid (Lemma 4.4.9)
and the FMULT classes of the 3x3 grid that do not start in SymmetryBreaking (Lemma 4.5.3); the
SymmetryBreaking families (Lemmas 4.4.3, 4.4.4) have none (:data:`GRID_DELTA`). Their runs are
shared with the MovetoLine families (the same grid, delta, scheduler and budget)."""
"""Lemma 4.4.12 also under the other reading of N_1 (``no-axis.N1-count``, Definition 4.4.10):
under the default a candidate that m_4(i) lands on a saturated circle oversaturates it and
N_1 grows (class c8.32 of the 4x4 grid, a W_2 finding)."""

GRID_FAMILIES["lem-4.4.13"] = tuple(
    GridFamily(**{**_G4_22, "delta": d}, where="FMULT-P4vP5", scheduler=s, max_states=2000,
               properties=(_X,))
    for d in (GRID_DELTA, "1") for s in ("fsync", "ssync"))
"""Lemma 4.4.13 on every class of the 4x4 grid with n = m = 2, k = 1 whose C(0) is in P5 (32
classes; the runs of the lem-4.4.11 W_2 families): each C(0) is the lemma's C(t), and every fair
run from it must leave P4 u P5 (:data:`_X`). No class of the grids used starts in P4 (FCHIR
needs m = 4: none of the 8 classes of the 3x3 grid does); the P4 witnesses are the instances of
``CH4_INSTANCES["p45-start"]``."""

def _p4_start(readings: tuple[str, ...] = (), properties: tuple[str, ...] = (),
              deltas: tuple[str, ...] = (GRID_DELTA, "1")) -> tuple[GridFamily, ...]:
    """The P4-start families (issue 13, eighth session): every class of the placement space
    ``fchir3x3-rho`` (:func:`fchir_rho_classes`, n = m = 4, k = 1) whose C(0) is in
    ``¬P7 ∧ P4`` (294 classes), FSYNC and SSYNC with delta = 8 and 1 -- the lemma's own
    phase (P4, the wedges V_k of W_1), where the P5 families are its W_2 form. The four
    families cost about 1200 s wall at load 9 (650 s SSYNC with delta = 1)."""
    return tuple(GridFamily(side=3, n=4, m=4, k=1, where="FCHIR-P4-start", scheduler=s,
                            delta=d, max_states=2000, readings=readings,
                            properties=properties, points="fchir3x3-rho")
                 for d in deltas for s in ("fsync", "ssync"))


_NJ = ("no-axis.g-miss=not-judged",)
_D8 = (GRID_DELTA,)
GRID_FAMILIES["lem-4.4.11"] += _p4_start(deltas=_D8) + _p4_start(_NJ, deltas=_D8)
GRID_FAMILIES["lem-4.4.12"] += (_mtl_families(_NJ) + _p4_start(deltas=_D8)
                                + _p4_start(_NJ, deltas=_D8))
GRID_FAMILIES["lem-4.4.13"] += _p4_start(properties=(_X,))
"""The P4-start families of Lemmas 4.4.11-4.4.13 under each value of the reading their
measures read in common (``no-axis.g-miss``; ``no-axis.N1-count=excess`` keeps its earlier
families only); Lemma 4.4.12 also with the other MovetoLine families under
``no-axis.g-miss=not-judged``. Lemmas 4.4.11 and 4.4.12 have the delta = 8 P4-start families
only (eighth session: with delta = 1 the two claims' runs did not fit the registry's 2400 s
under load 9; Lemma 4.4.13 has both). Lemma 4.4.13's property (MovetoLine
ends) reads neither reading (they are the checker's, not the algorithm's): one family per
scheduler and delta."""

_D1 = ("1",)
_EX = ("no-axis.N1-count=excess",)
GRID_FAMILIES["lem-4.4.11"] += _p4_start(deltas=_D1) + _p4_start(_NJ, deltas=_D1)
GRID_FAMILIES["lem-4.4.12"] += (_p4_start(_EX, deltas=_D8) + _p4_start(deltas=_D1)
                                + _p4_start(_NJ, deltas=_D1) + _p4_start(_EX, deltas=_D1))
"""Ninth session (issue 13): the delta = 1 P4-start families of Lemmas 4.4.11 and 4.4.12 under
each value of ``no-axis.g-miss``, and Lemma 4.4.12's P4-start families under
``no-axis.N1-count=excess`` (delta = 8 and 1), so that the reading split of Lemma 4.4.12 is
decided on its own phase under both values of ``N1-count``. The variants cost no exploration of
their own (:data:`SHADOWS`): one default-readings exploration per class, scheduler and delta."""

_RC = ("no-axis.reached-circle=wedge",)
GRID_FAMILIES["thm-4.5.4"] += _p4_start(deltas=_D8) + _p4_start(_RC, deltas=_D8)
"""Theorem 4.5.4 on the P4-start families (issue 13, ninth session), under each value of the
reading ``no-axis.reached-circle`` (Definition 4.4.6 (ii)): under the default (``any``) 10 of
the 294 classes deadlock in P8 with no undefined step (m_4(i) lands the candidate on the
saturated circle of the fixed point on its destination line T_{i+1}, still inside V_i; P4 ends,
and A1 in V_{i+1} u T_{i+1} lacks that robot: ``counterexamples/trace/no-axis-p8-deadlock-*``);
under ``wedge`` 8 of them terminate and 2 (shape b) still deadlock, with 2 more shape-b classes that
end in the x = r_i gap under the text (b-c40, b-c286: 4 violated in all; the candidate stops on the
fixed point of T_{i+1}, inside its saturated circle, where Subprocedure 3.1 gives it no move)."""

_A1C = ("no-axis.A1-members=circle",)
_A1C_XR = _A1C + ("no-axis.x-at-r=along-line",)
GRID_FAMILIES["thm-4.5.4"] += (_p4_start(_A1C, deltas=_D8) + _p4_start(_A1C_XR, deltas=_D8)
                               + _p4_start(("no-axis.x-at-r=along-line",), deltas=_D8)
                               + (GridFamily(**{**_G3_22, "readings": _A1C}, where="FMULT"),)
                               + tuple(GridFamily(side=3, n=4, m=4, k=1, delta=d, where="FCHIR",
                                                  readings=_A1C) for d in (GRID_DELTA, "1")))
"""Theorem 4.5.4 on the P4-start families under ``no-axis.A1-members=circle`` (issue 13, twelfth
session; Algorithm 4.1 line 12's 'robots in V_i u T_i' read as the robots of its fixed points'
circles, wherever they lie): the P8 deadlock's candidate, stopped by m_4 (i) on the circle of the
fixed point on T_{i+1} but inside V_i, is then a robot of A1's configuration in V_{i+1} u T_{i+1}.
Also with the proposed rule for x = r_i (``no-axis.x-at-r=along-line``, the other correction of
Theorem 4.5.4), the evidence of the correction that proposes the reading, and with that rule
alone (which of the two a violation comes from); and the square-grid FCHIR (P8) and FMULT (P11)
families of the claim under ``A1-members=circle`` (lines 12 and 28 read by circle)."""

T42_FAMILIES = (_p4_start(properties=(_T42,), deltas=_D8)
                 + tuple(GridFamily(**{**_G4_22, "delta": d}, where="FMULT-P4vP5", scheduler=sch,
                                    max_states=2000, properties=(_T42,))
                         for d in (GRID_DELTA, "1") for sch in ("fsync", "ssync")))
GRID_FAMILIES["def-4.4.2.1-phases"] = T42_FAMILIES
"""Table 4.2 (eleventh session) on the P4-start classes of ``fchir3x3-rho`` (294, delta = 8)
and the P5 classes of the 4x4 grid (32, delta = 8 and 1), FSYNC and SSYNC: every step of every
reachable graph that moves a robot from P4 / P5."""

PARTIAL_GRID = frozenset({"def-4.4.2.1-phases"})
"""Claims whose grid evidence is partial: Table 4.2's property checks the movement of each row
and the candidate rule (recounted), while ``P4`` / ``P5`` themselves and the destination lines are
read from the implementation of Definitions 4.4.6-4.4.8 (cross-checked under their own claims;
Definition 4.4.7 is a gap of the text)."""

GRID_TIME_LIMIT = 1500.0
"""Seconds (wall) one family may take in all; the classes not reached are counted incomplete."""

_GRID_CACHE: dict[tuple, Any] = {}


FCHIR_SHAPES_3X3: tuple[tuple[str, tuple[tuple[int, int], ...]], ...] = (
    ("a", ((1, 1), (1, 2), (2, 0), (2, 1))),
    ("b", ((0, 2), (1, 0), (1, 2), (2, 0))),
)
"""The FCHIR fixed-point sets of the 3x3 grid up to congruence (of its 126 sets of 4 points
exactly these two classes are FCHIR, ``tests/test_proofs_chapter4.py``): ``a`` a parallelogram
with sides 1 and sqrt(2), ``b`` one with sides 1 and sqrt(5); each has the half-turn about
``F_c`` and no line of symmetry."""


def fchir_rho_classes(n: int, k: int) -> list[tuple[str, Any]]:
    """The placement space ``fchir3x3-rho`` (issue 13, eighth session): for each shape of
    :data:`FCHIR_SHAPES_3X3` scaled by 3 (so ``rho_1 = 3`` and ``rho = rho_1/3 = 1``: points of
    the integer lattice lie on the circles), every set of ``n`` robots on the 13 points made of
    the 5 points of the scaled 3x3 grid that are not fixed points and the 8 points ``f +- (rho,
    0)`` of the circles ``C(f, rho)``, one per congruence class (the classes of ``R u F``
    under the half-turn of ``F``, the group of ``F``; the first of the two placements in
    lexicographic order is kept, as placed). On the square patches of the other families no
    robot lies on a circle at ``t = 0`` (``rho <= 1/3`` there), so no class starts in P4
    (FCHIR with a wedge whose fixed points are all saturated); here P4 holds at ``t = 0``
    (:data:`GRID_WHERE` ``FCHIR-P4-start``) on 173 classes of shape a and 121 of shape b.

    >>> len(fchir_rho_classes(4, 1))
    980
    """
    import itertools

    from ..configuration import Configuration
    from ..geometry import pt
    from ..numbers import Q

    out: list[tuple[str, Any]] = []
    for tag, shape in FCHIR_SHAPES_3X3:
        fixed = tuple(pt(3 * a, 3 * b) for a, b in shape)
        sx, sy = sum(3 * a for a, _ in shape), sum(3 * b for _, b in shape)
        free = [(3 * a, 3 * b) for a in range(3) for b in range(3) if (a, b) not in shape]
        circ = [(3 * a + e, 3 * b) for a, b in shape for e in (1, -1)]
        seen: set = set()
        for idx, rs in enumerate(itertools.combinations(sorted(free + circ), n)):
            # the half-turn about F_c = (sx/4, sy/4): (x, y) -> (sx/2 - x, sy/2 - y)
            key = min(tuple(sorted(rs)),
                      tuple(sorted((Q(sx, 2) - x, Q(sy, 2) - y) for x, y in rs)))
            if key in seen:
                continue
            seen.add(key)
            out.append((f"fchir3x3-rho-{tag}-n{n}k{k}-c{idx}",
                        Configuration(tuple(pt(x, y) for x, y in rs), fixed, k)))
    return out


POINT_SETS: dict[str, tuple[Callable[[int, int], list[tuple[str, Any]]], str]] = {
    "fchir3x3-rho": (fchir_rho_classes, "fchir_rho_classes"),
}
"""``GridFamily.points`` -> (generator of ``(name, configuration)`` for ``(n, k)``, its name)."""


def grid_classes(fam: GridFamily) -> list[tuple[str, Any, str, str]]:
    """``(name, configuration, verdict, in_family)`` for every class of the family's grid
    (``in_family``: ``yes``, or why not: ``unsolvable`` / ``open`` / the ``where`` fails)."""
    from ..algorithms.no_axis.common import Scene
    from ..enumerate.instances import enumerated_instances
    from ..models.no_axis import thesis_verdict

    out = []
    test = GRID_WHERE[fam.where][1]
    space = (POINT_SETS[fam.points][0](fam.n, fam.k) if fam.points else
             enumerated_instances("square", fam.side, fam.n, fam.m, fam.k, orient=False))
    for name, c in space:
        v = thesis_verdict(c).verdict
        inside = "yes" if v == "solvable" and test(Scene(c, 0)) else (
            v if v != "solvable" else "outside")
        out.append((name, c, v, inside))
    return out


SHADOWS: tuple[tuple[str, ...], ...] = (("no-axis.g-miss=not-judged",),
                                         ("no-axis.N1-count=excess",))
"""The checker-only reading variants of the grid families (issue 13, eighth session): a family
run under one of them reads the MovetoLine measures evaluated under it on the default-readings
exploration of the same class (``check_no_axis(..., shadows=SHADOWS)``: AlgorithmNoAxis does not
read them, so the graph is the same; one exploration instead of three)."""


@dataclass
class _ShadowView:
    """A default-readings result seen under a checker-only variant: the MovetoLine measures'
    statuses, counterexamples and exercise counts are those evaluated under the variant."""

    res: Any
    suffix: str

    def __getattr__(self, name: str) -> Any:
        return getattr(self.res, name)

    @property
    def statuses(self) -> dict:
        out = {k: v for k, v in self.res.statuses.items() if not k.endswith("]")
               or k.split(" [", 1)[0] not in _MEASURES}
        for m in (_G, _V, _GC):
            if m + self.suffix in self.res.statuses:
                out[m] = self.res.statuses[m + self.suffix]
        return out

    @property
    def counterexamples(self) -> list:
        import dataclasses

        mine = {m + self.suffix: m for m in (_G, _V, _GC)}
        return ([c for c in self.res.counterexamples if c.property not in (_G, _V, _GC)
                 and not c.property.endswith("]")]
                + [dataclasses.replace(c, property=mine[c.property])
                   for c in self.res.counterexamples if c.property in mine])

    @property
    def model(self) -> Any:
        judged = getattr(self.res.model, "mtl_judged", {}) or {}
        view = {m: judged.get(m + self.suffix, 0) for m in (_G, _V, _GC)}

        class _M:
            mtl_judged = view

        return _M()


def _grid_run(fam: GridFamily, name: str, c: Any, timeout: float) -> Any:
    from ..check.no_axis_properties import check_no_axis, shadow_suffix
    from ..numbers import parse_number

    from ..readings import Readings

    shadow = fam.readings in SHADOWS
    rd = () if shadow else fam.readings
    key = (name, fam.scheduler, fam.delta, fam.max_states, timeout, rd)
    if key not in _GRID_CACHE:
        _GRID_CACHE[key] = check_no_axis(c, fam.scheduler, delta=parse_number(fam.delta),
                                         max_states=fam.max_states, timeout=timeout,
                                         readings=Readings.parse(rd),
                                         shadows=SHADOWS if not rd else ())
    res = _GRID_CACHE[key]
    return _ShadowView(res, shadow_suffix(fam.readings)) if shadow else res


def _termination_of(res: Any, c: Any, name: str, readings: tuple[str, ...] = ()) -> str:
    """``holds``, ``gap (line N)`` (a fair run ends in an undefined step of the text, under
    ``readings``), ``violated`` (a counterexample with no undefined step: a finding) or
    ``undecided``."""
    from ..check.outcome import HOLDS, VIOLATED

    st = res.statuses.get(_TERM)
    if st == HOLDS:
        return "holds"
    if st != VIOLATED:
        return "undecided"
    g = gap_in(res, c, readings, _TERM, name)
    return f"gap (line {g['line']})" if g is not None else "violated"


def grid_evidence(claim: str, fam: GridFamily, timeout: float = 120.0,
                  time_limit: float = GRID_TIME_LIMIT) -> dict:
    """The evidence of ``claim``'s property on every class of ``fam``: ``pass`` only when the
    property holds on the whole reachable graph of every class of the family (then
    ``exhaustive`` names the family), ``fail`` when some class violates it, else
    ``incomplete`` (a class's graph was cut, or ``time_limit`` stopped the family: the classes
    not run are counted incomplete)."""
    from ..check.outcome import HOLDS, VIOLATED

    names = fam.properties or CLAIM_PROPERTIES[claim][1]
    measures = [p for p in names if p in (_G, _V, _GC, _T42)]
    t0 = time.perf_counter()
    classes = grid_classes(fam)
    n_ex = 0
    members = [(nm, c) for nm, c, _v, inside in classes if inside == "yes"]
    counts = {"pass": 0, "fail": 0, "gap": 0, "incomplete": 0, "not run": 0}
    rows, fails, states = [], [], 0
    tally: dict[str, int] = {}
    gap: dict | None = None
    for nm, c in members:
        if time.perf_counter() - t0 > time_limit:
            counts["not run"] += 1
            continue
        res = _grid_run(fam, nm, c, timeout)
        states += res.states
        judged = getattr(res.model, "mtl_judged", {}) or {}
        steps = [judged.get(p, 0) for p in measures]
        if measures and all(x > 0 for x in steps):
            n_ex += 1
        read = _names(res, names)
        sts = {p: res.statuses.get(p, "absent") for p in read}
        decided = res.outcome.name == "verified" or getattr(res, "frontier", 1) == 0
        bad = [p for p, st in sts.items() if st == VIOLATED]
        gaps = {p: gap_in(res, c, fam.readings, p, nm) for p in bad}
        if any(g is None for g in gaps.values()):
            o = "fail"
            why = next((x.reason for x in res.counterexamples
                        if x.property in bad and gaps[x.property] is None), "")
            fails.append(f"{nm}: {why} (robots {[list(p.strs()) for p in c.robots]}, fixed "
                         f"{[list(f.strs()) for f in c.fixed]})")
        elif gaps:
            o = "gap"
            if gap is None:
                gap = next(g for g in gaps.values() if g is not None)
        elif decided and read and all(st == HOLDS for st in sts.values()):
            o = "pass"
        else:
            o = "incomplete"
        counts[o] += 1
        term = _termination_of(res, c, nm, fam.readings)
        tally[term] = tally.get(term, 0) + 1
        jt = (f"; measure judged on {'/'.join(str(x) for x in steps)} steps"
              if measures else "")
        rows.append(f"{nm}: {o} ({res.states} states, {res.outcome.name}; termination "
                    f"{term}{jt})")
    n_out = {w: sum(1 for *_x, inside in classes if inside == w)
             for w in ("unsolvable", "open", "outside")}
    overall = combine([o for o, v in counts.items() for _ in range(v)] if members else [])
    if counts["not run"] and overall == ProofOutcome.PASS:
        overall = ProofOutcome.INCOMPLETE
    what = GRID_WHERE[fam.where][0]
    space = (f"the {fam.side}x{fam.side} square patch with n = {fam.n}, m = {fam.m}, k = "
             f"{fam.k} ({len(classes)} classes; orderly generation, one placement per class, "
             f"as placed)" if not fam.points else
             f"the placement space {fam.points} with n = {fam.n}, m = {fam.m}, k = {fam.k} "
             f"({len(classes)} classes: the two FCHIR fixed-point sets of the 3x3 grid up to "
             f"congruence, scaled by 3 so that rho = 1, robots on the 5 free points of the "
             f"scaled grid and the 8 circle points f +- (rho, 0); one placement per class "
             f"under the half-turn of F, as placed; kverify.proofs.chapter4."
             f"fchir_rho_classes)")
    bound = (f"every congruence class of {space} whose C(0) is solvable and {what}: "
             f"{len(members)} classes ({n_out['unsolvable']} unsolvable by Theorem 4.3.1, "
             f"{n_out['outside']} solvable outside the family, {n_out['open']} open); each "
             f"explored under {fam.scheduler.upper()} with delta = {fam.delta}, stops "
             f"{{destination, half way, delta}}, identity frame with frame invariance checked "
             f"at every state, every scheduling choice, at most {fam.max_states} states and "
             f"{timeout:g} s per class")
    ext = ""
    if measures and fam.where.startswith("FMULT") and claim.startswith("lem-"):
        ext = ("W_2 (P5) form of the lemma: 'Progress in a wedge W_k in W_2 can be defined "
               "similarly to the Definition 4.4.10 ... progress in W_k is ensured by (Lemma "
               "4.4.12)' (seed line 1498; the lemma itself is stated for P4); ")
    if measures:
        ext += (f"the measure was judged (a candidate moved and its value was compared) in "
                f"{n_ex} of {len(members)} classes; ")
    detail = (ext + f"grid family ({fam.command}; check_no_axis per class): "
              f"{counts['pass']} pass, {counts['fail']} fail, {counts['incomplete']} incomplete, "
              f"{counts['not run']} not run (time limit {time_limit:g} s) of {len(members)} "
              f"classes, {states} states in all"
              + ("; violations: " + "; ".join(fails[:3]) if fails else "")
              + " | " + " | ".join(rows))
    rd = default_readings(fam.readings)
    if _V in names or _G in names or _GC in names:
        from ..readings import Readings

        got = Readings.parse(fam.readings)
        if _V in names:
            rd["no-axis.N1-count"] = got.get("no-axis.N1-count")
        rd["no-axis.g-miss"] = got.get("no-axis.g-miss")
    exhaustive = overall == ProofOutcome.PASS and (not measures or n_ex > 0)
    return Evidence(
        overall, detail, bound=bound, applicable=len(members),
        exercised=n_ex if measures else None, partial=True if claim in PARTIAL_GRID else None,
        property=("termination and every safety property (not the phase tables)"
                  if names == _ALL_BUT_TABLES else ", ".join(names)),
        readings=rd, readings_note=("default readings of docs/interpretations.md 4.x"
                                    + ("" if not fam.readings else " except "
                                       + ", ".join(fam.readings))),
        refutes=(("argument" if ext.startswith("W_2") else "statement")
                 if overall == ProofOutcome.FAIL else None),
        model_seconds=round(time.perf_counter() - t0, 1),
        extra={"instances": len(members), "counts": counts, "family": fam.label,
               "termination": tally, **({"gap": gap} if gap is not None else {}),
               **({"exhaustive": f"every class of the family ({len(members)} of "
                                 f"{len(classes)} classes of the grid)"}
                  if exhaustive else {}),
               **({"vacuous": "the measure was judged on no step of any class (every "
                              "candidate reached its line in one move): no weight"}
                  if measures and overall == ProofOutcome.PASS and n_ex == 0 else {})}).to_json()


# ---------------------------------------------------------------------------------------------
# Theorem 4.3.1's negative control as an induction (issue 13, eighth session)

MIRROR_INDUCTION_RUNS: tuple[tuple[str, str], ...] = (
    ("na-thm431-k1", "1"), ("na-thm431-k1", "1/10"), ("na-thm431-sb-k1", "1"),
    ("na-thm431-far-k1", "1"))
"""(instance, delta) of :func:`mirror_induction_evidence`: the negative controls whose mirror
graphs are not finite with these minimum moves (na-thm431-k1 with delta = 1: the pair alternates
P11 and P5 and converges to F's line)."""

MIRROR_INDUCTION_STATES = 60
"""The states of each mirror graph on which the step identity is also checked exactly."""


def _paired(sigma: Any, pos: tuple, pairs: list) -> bool:
    return all(sigma.apply(pos[i]) == pos[j] for i, j in pairs)


def mirror_induction(key: str, delta: str, max_states: int = MIRROR_INDUCTION_STATES,
                     timeout: float = 120.0) -> dict:
    """Theorem 4.3.1's negative control on ``NO_AXIS[key]`` as an induction over every run of
    the mirror-symmetric adversary (:class:`kverify.check.mirror.MirrorAdversary`: pairs
    ``{i, pi(i)}`` activated together, frames ``M`` and ``M A`` (``A`` the linear part of the
    reflection ``sigma`` in ``L``), the same plan choice, the same stop fraction).

    The invariant ``I(C)``: ``sigma(r_i) = r_pi(i)`` for every pair (``pi`` has no fixed
    index). Returns ``{outcome, parts, states, ...}`` where ``parts`` are the exact checks:

    * ``hypothesis``: ``C(0)`` satisfies ``I``, has no multiplicity point, ``k`` is odd, some
      fixed point lies on ``L`` and ``sigma`` fixes every fixed point (``pointwise``);
    * ``step``: the identity behind the induction step, for *every* configuration with ``I``
      and no multiplicity point and every deterministic algorithm on kverify's ``Snapshot``
      when ``sigma`` fixes ``F`` pointwise: ``take_snapshot`` sorts the visible robots by a
      total order of their (distinct) local positions and lists the fixed points in ``F``'s
      order, and robot ``pi(i)`` in frame ``M A`` sees every point ``sigma(q)`` at the local
      position where ``i`` in frame ``M`` sees ``q``; so both get one snapshot, one plan, and
      global destinations ``d`` and ``sigma(d)``; equal fractions keep ``I``. Also checked
      exactly (snapshots equal, destinations mirrored, choice by choice) on the first
      ``max_states`` states of the mirror graph;
    * ``goal``: no configuration with ``I`` is final: ``sigma`` maps ``C(f, rho)`` onto itself
      for ``f`` on ``L`` and ``pi`` pairs the robots on it, so their number is even and not
      ``k``; checked on :func:`kverify.models.goal.is_final` itself (``k = 1``): twins at the
      point of ``C(f, rho)`` on ``L`` with one robot on every other circle are not final (it
      counts robots and needs distinct positions), while one of the twins alone, or one robot
      per circle off ``L``, is final (the controls).

    What it proves: for every ``delta > 0`` and every run length, every configuration of a run
    of the mirror adversary up to (and including) its first multiplicity point satisfies ``I``
    and is not final. Not proved in general: what follows a multiplicity point (a twin pair
    meeting on ``L``: the snapshots may then differ in ``me``); on the explored states the
    destinations are compared there too, and the explored states with a multiplicity point are
    counted (``multiplicity``)."""
    from ..check.instances import NO_AXIS
    from ..check.mirror import mirror_pairs
    from ..check.no_axis_properties import mirror_class, theorem_431_axis
    from ..check.decide import build_system
    from ..engine.frames import IDENTITY
    from ..geometry import Point, norm2
    from ..geometry.radii import rho_no_axis
    from ..models.goal import is_final
    from ..numbers import parse_number, sqrt

    c = NO_AXIS[key]
    sigma = theorem_431_axis(c)
    parts: dict[str, Any] = {}
    if sigma is None:
        return {"outcome": "fail", "parts": {"hypothesis": "no line L of Theorem 4.3.1"}}
    pairs = mirror_pairs(c, sigma)
    on_l = [f for f in c.fixed if sigma.apply(f) == f]
    pointwise = len(on_l) == len(c.fixed)
    hyp = (c.k % 2 == 1 and bool(on_l) and _paired(sigma, c.robots, pairs)
           and len(set(c.robots)) == len(c.robots) and 2 * len(pairs) == c.n)
    parts["hypothesis"] = (f"{'holds' if hyp else 'fails'}: k = {c.k}, {len(pairs)} mirror "
                           f"pairs, {len(on_l)} of {len(c.fixed)} fixed points on L"
                           + (" (sigma fixes F pointwise)" if pointwise else ""))
    # goal: the counting lemma, and is_final's semantics on planted configurations
    rho = rho_no_axis(c.fixed)
    f0 = on_l[0]
    d = sigma.apply(f0 + Point(1, 0)) - f0
    u = (Point(1, 0) + d) if not (Point(1, 0) + d) == Point(0, 0) else Point(0, 1)
    lu = u * (rho / sqrt(norm2(u)))                  # along L, length rho
    twin = f0 + lu
    normal = Point(-lu.y, lu.x)
    rest = tuple(f + normal for f in c.fixed if not f == f0)   # one robot on each other circle
    if c.k == 1:
        # twins on C(f0, rho) at its point on L, one robot on every other circle: not final
        # only because of the twins; the same with one of them (final: a robot on L counts)
        # and with one robot per circle off L (final): the lemma is about the pairing
        goal_ok = (not is_final(c.fixed, (twin, twin) + rest, c.k, rho)
                   and is_final(c.fixed, (twin,) + rest, c.k, rho)
                   and is_final(c.fixed, (f0 + normal,) + rest, c.k, rho))
    else:
        goal_ok = True          # the counting argument alone (no planted configurations)
    parts["goal"] = ((f"holds: k = {c.k} odd and f = ({', '.join(f0.strs())}) on L"
                      + ("; is_final is False with twins at the point of C(f, rho) on L and one "
                         "robot on every other circle, True with one of the twins only and "
                         "with one robot per circle off L" if c.k == 1 else ""))
                     if goal_ok and c.k % 2 == 1 else "fails: is_final's semantics differ")
    # step: the identity on the explored states
    system = build_system(c, "no-axis", "ssync", model="no-axis", delta=parse_number(delta))
    model = mirror_class()(system, c, sigma)
    partner = model._partner_frame(IDENTITY)
    t0 = time.perf_counter()
    frontier = list(model.init_states())
    seen = {model.key(s) for s in frontier}
    n_states = n_checked = n_mult = n_final = 0
    step_bad: list[str] = []
    complete = True
    while frontier:
        if n_states >= max_states or time.perf_counter() - t0 > timeout:
            complete = False
            break
        s = frontier.pop(0)
        n_states += 1
        pos = model.positions(s)
        if not _paired(sigma, pos, pairs):
            step_bad.append(f"state {n_states}: not paired")
        if model.is_final(s):
            n_final += 1
        mult = len(set(pos)) < len(pos)
        n_mult += mult
        for i, j in pairs:
            # at a multiplicity point the snapshots may differ in ``me`` (which of the
            # coincident entries is the robot): only the destinations are compared there
            if not mult and system.snapshot(s, i, IDENTITY) != system.snapshot(s, j, partner):
                step_bad.append(f"state {n_states}: snapshots of r{i}, r{j} differ")
            _pi, di = system.plan(s, i, IDENTITY)
            _pj, dj = system.plan(s, j, partner)
            if len(di) != len(dj) or any(not sigma.apply(a) == b for a, b in zip(di, dj)):
                step_bad.append(f"state {n_states}: destinations of r{i}, r{j} not mirrored")
            n_checked += 1
        for a in model.actions(s):
            t = model.next_state(s, a)
            kk = model.key(t)
            if kk not in seen:
                seen.add(kk)
                frontier.append(t)
    step_ok = pointwise and not step_bad
    parts["step"] = ((f"holds for every configuration with I and no multiplicity point (sigma "
                      f"fixes F pointwise); checked exactly on {n_states} states "
                      f"({n_checked} pairs)") if step_ok else
                     ("fails: " + "; ".join(step_bad[:3])) if step_bad else
                     "not shown: sigma swaps fixed points (the snapshots differ in the order "
                     "of F)")
    ok = hyp and goal_ok and step_ok and n_final == 0
    return {"outcome": "pass" if ok else ("fail" if step_bad or not goal_ok or n_final
                                          else "incomplete"),
            "parts": parts, "states": n_states, "pairs_checked": n_checked,
            "multiplicity": n_mult, "final": n_final, "graph_complete": complete,
            "seconds": round(time.perf_counter() - t0, 1)}


def mirror_induction_evidence(timeout: float = 120.0,
                              runs: tuple[tuple[str, str], ...] = MIRROR_INDUCTION_RUNS,
                              max_states: int = MIRROR_INDUCTION_STATES) -> dict:
    """Theorem 4.3.1's negative controls by :func:`mirror_induction`, for every delta at once
    (the argument does not depend on delta; each run's explored states use its own)."""
    t0 = time.perf_counter()
    rows, outs, mult = [], [], 0
    for key, delta in runs:
        r = mirror_induction(key, delta, max_states, timeout)
        outs.append(r["outcome"])
        mult += int(r.get("multiplicity", 0))
        rows.append(f"{key} (delta = {delta}): {r['outcome']}; "
                    + "; ".join(f"{k}: {v}" for k, v in r["parts"].items())
                    + f"; explored {r.get('states')} states"
                    + ("" if r.get("graph_complete") else " (graph not exhausted: a bound)")
                    + f", {r.get('multiplicity')} with a multiplicity point, {r.get('final')} "
                      "final")
    overall = combine(outs)
    proves = ("proves, for every delta > 0 and every run length (not a bounded search): on "
              "every run of the mirror-symmetric adversary of the proof of Theorem 4.3.1 from "
              "these C(0), every configuration up to and including the first multiplicity point "
              "is symmetric about L with the robots paired, and none is final; by induction "
              "(hypothesis, step, goal below), for every deterministic algorithm on kverify's "
              "Snapshot, AlgorithmNoAxis included. Not proved in general: the runs after a "
              "multiplicity point (a twin pair meeting on L, where kverify's snapshots may "
              "differ in which coincident entry is the robot); "
              + ("none among the runs' explored states" if mult == 0 else
                 f"{mult} explored states have one, and on them and their explored successors "
                 "the destinations were compared exactly (bounded)"))
    return Evidence(
        overall, proves + " | " + " | ".join(rows),
        bound=(f"{len(runs)} negative controls ({', '.join(f'{k} delta={d}' for k, d in runs)}): "
               f"the hypothesis and the goal lemma exact; the step an identity of the engine's "
               f"snapshot, also checked exactly on the first {max_states} states of each mirror "
               f"graph (at most {timeout:g} s each)"),
        property="configuration stays symmetric about the axis; no final configuration is "
                 "reached (every run, up to the first multiplicity point)",
        applicable=len(runs), partial=True,
        readings=default_readings(),
        model_seconds=round(time.perf_counter() - t0, 1),
        extra={"unbounded": "every delta > 0, every run length, up to the first multiplicity "
                            "point"}).to_json()
