"""Vacuity checks: for every kind of check, a planted violation the check must catch.

A check that passes on the thesis is worth something only if it *could* have failed. Each
:class:`Planted` below plants one violation -- a mutated criterion, a broken algorithm variant,
a wrong constant -- runs the check (with a small budget) and reports whether the check caught
it. ``tests/test_proofs_vacuity.py`` runs every one; the claims runner
(:mod:`kverify.proofs.run_claims`) lets only checks with a registered planted violation give the
weight a ``verified`` status needs (:func:`planted_for`).

The plants change kverify's own code for the duration of one call (a context manager restores
it); they never touch the thesis's statements in ``proofs/claims.toml``.

Examples
--------
>>> sorted(PLANTED)[:3]
['bounded-model-check', 'classifier-literal', 'fat-flowchart-moves']
>>> [p.name for p in planted_for("sympy-radius-gaps")]
['radius-divisor-2-one-axis', 'radius-divisor-2-no-axis']
"""

from __future__ import annotations

import contextlib
from dataclasses import dataclass
from typing import Any, Callable, Iterator

from ..numbers import Q

__all__ = ["Planted", "PLANTED", "planted_for", "run_planted", "chapter5_run", "MERGED",
           "UNPLANTABLE", "NOT_YET_PLANTED", "PLANT5_CONFIGS", "CH5_REPAIR", "CONTROLS", "audit",
           "NOT_YET_PLANTED_346", "uncovered"]


@dataclass(frozen=True)
class Planted:
    """One planted violation of one check.

    ``run()`` returns ``(caught, detail)``: whether the check failed on the planted violation.
    ``property``: the property of the check it plants a violation of, for checks whose evidence
    names the properties it reads (the Chapter 5 model checks, :func:`planted_for`).
    """

    check: str
    name: str
    description: str
    run: Callable[[], tuple[bool, str]]
    property: str | None = None
    target: str | None = None
    """What the plant is aimed at, for the audit (:func:`audit`): ``"<chapter>: <property>"``
    for the model checks of Chapters 3, 4 and 6, the claim id for an implementation
    cross-check (the Chapter 5 plants name their ``property``)."""


@contextlib.contextmanager
def _patched(obj: Any, attr: str, value: Any) -> Iterator[None]:
    old = getattr(obj, attr)
    setattr(obj, attr, value)
    try:
        yield
    finally:
        setattr(obj, attr, old)


# -- symbolic ---------------------------------------------------------------------------------
def _radius(which: str) -> tuple[bool, str]:
    from . import symbolic

    proof = getattr(symbolic, which)(divisor=2)
    return (not proof.holds, f"rho = min/2 instead of /3: SymPy "
                             f"{'did not prove it (caught)' if not proof.holds else 'proved it'}")


def _fat_chord_wrong() -> tuple[bool, str]:
    """Section 6.2.2's chord with a wrong radius: rho_fat(k) doubled (the exact steps must
    fail)."""
    import kverify.geometry.radii as radii

    from . import symbolic

    real = radii.rho_fat
    with _patched(radii, "rho_fat", lambda k: real(k) * 2):
        proof = symbolic.fat_chord()
    return (not proof.holds, "rho = 2/sin(pi/k): SymPy "
                             f"{'did not prove it (caught)' if not proof.holds else 'proved it'}")


def _fat_separation_wrong() -> tuple[bool, str]:
    from . import symbolic

    proof = symbolic.fat_separation(margin=1)
    return (not proof.holds, "fixed points only rho + 1 apart: SymPy "
                             f"{'did not prove it (caught)' if not proof.holds else 'proved it'}")


# -- mirror orbit count -------------------------------------------------------------------
def _flipped_373(q: Any) -> bool:
    return q.cls == "I5" and q.k == 1 and q.n >= 2 * q.m1          # planted: >= for >


def _orbit() -> tuple[bool, str]:
    from ..models import orbitcount as oc

    slack = tuple((c, _flipped_373 if c == "thm-3.7.3" else f) for c, f in oc._SLACK)
    with _patched(oc, "_SLACK", slack):
        _, bad = oc.compare_all(max_k=3, max_m1=3, max_fy=2, max_n=12)
    mine = [d for d in bad if d.claim == "thm-3.7.3"]
    return bool(mine), (f"Theorem 3.7.3 with n >= 2 m_1: {len(mine)} disagreements"
                        + (f", e.g. {mine[0].explain()}" if mine else ""))


# -- hypothesis properties ----------------------------------------------------------------
def _run_prop(prop: Any, n: int = 60) -> dict:
    from ..search import run_property

    return run_property(prop, max_examples=n, seed_value=0, save=False, use_database=False)


def _prop(claim: str, name: str) -> Any:
    from ..search.properties import PROPERTIES

    return next(p for p in PROPERTIES[claim] if p.name == name)


def _classifier_literal() -> tuple[bool, str]:
    import kverify.models.one_axis as one_axis

    real = one_axis.crit_3_7_3

    def flipped(fa: Any) -> Any:
        r = real(fa)
        if fa.cls == "I5" and not fa.ry and fa.k == 1 and fa.n == 2 * fa.m1:
            return True
        return r

    slack = tuple((num, flipped if num == "3.7.3" else crit) for num, crit in one_axis._SLACK)
    with _patched(one_axis, "crit_3_7_3", flipped), _patched(one_axis, "_SLACK", slack):
        r = _run_prop(_prop("thm-3.7.3", "classifier-literal"), 200)
    return r["outcome"] == "fail", f"classifier with Theorem 3.7.3 at n >= 2 m_1: " \
                                   f"{r['outcome']} ({r.get('reason', '')})"


def _grid() -> tuple[bool, str]:
    """The grid scan with the classifier's Theorem 3.7.3 flipped (n >= 2 m_1), on a small
    bound (n = 2, m <= 3, k = 1): the classifier must disagree with the literal reading."""
    import kverify.models.one_axis as one_axis

    from .exhaustive import grid_scan, scan_evidence

    real = one_axis.crit_3_7_3

    def flipped(fa: Any) -> Any:
        return True if (fa.cls == "I5" and not fa.ry and fa.k == 1
                        and fa.n == 2 * fa.m1) else real(fa)

    slack = tuple((num, flipped if num == "3.7.3" else crit) for num, crit in one_axis._SLACK)
    with _patched(one_axis, "crit_3_7_3", flipped), _patched(one_axis, "_SLACK", slack):
        scan = grid_scan(s=3, max_n=2, max_m=3, max_k=1, time_limit=-1.0 + 1e9)
    from . import exhaustive

    exhaustive._CACHE.pop((3, 2, 3, 1, -1.0 + 1e9), None)
    ev = scan_evidence("thm-3.7.3", scan)
    return ev["outcome"] == "fail", f"classifier with Theorem 3.7.3 at n >= 2 m_1: " \
                                    f"{ev['outcome']} ({ev['detail'][:100]})"


def _obstruction() -> tuple[bool, str]:
    """The classifier's obstruction says 'none' everywhere: a verdict of Theorem 3.3.1 then
    disagrees with it, and the property must notice."""
    import dataclasses

    import kverify.classify.core as core

    real = core.obstruction

    def never(*a: Any, **k: Any) -> Any:
        return dataclasses.replace(real(*a, **k), found=False)

    with _patched(core, "obstruction", never):
        r = _run_prop(_prop("thm-3.3.1", "obstruction-one-axis"), 100)
    return r["outcome"] == "fail", f"obstruction never found: {r['outcome']} " \
                                   f"({r.get('reason', '')})"


def _radius_gaps(claim: str, fn: str) -> Callable[[], tuple[bool, str]]:
    def run() -> tuple[bool, str]:
        import kverify.geometry.radii as radii
        import kverify.search.properties as props

        real = getattr(radii, fn)

        def wrong(F: Any) -> Any:
            r = real(F)
            return None if r is None else r * 3 / 2                # planted: rho_1/2
        with _patched(props, fn, wrong):
            r = _run_prop(_prop(claim, "radius-gaps"), 20)
        return r["outcome"] == "fail", f"{fn} * 3/2: {r['outcome']} ({r.get('reason', '')})"

    return run


def _simulate() -> tuple[bool, str]:
    """A broken algorithm variant (no collision avoidance) under the simulation check, on the
    line-46 instance (the thesis's algorithm livelocks there under ``line46=stay``; the broken
    variant must be caught by a collision, not by that)."""
    from ..readings import Readings
    from ..search.properties import simulation_check
    from .modelcheck import instance_configuration

    fixed = Readings.parse(["frames.scale=fixed"])
    v = simulation_check("one-axis-no-collision-avoidance", readings=fixed)(
        instance_configuration("saturated-collinear"))
    caught = not v.holds and bool(v.data.get("collisions"))
    return caught, f"one-axis-no-collision-avoidance on saturated-collinear: {v.reason}"


EPOCH_PLANT_CONFIG = {"k": 1, "fixed": [["0", "0"], ["3", "1"]], "robots": [["6", "7"], ["-4", "5"]]}
"""A solvable one-axis configuration with n = km = 2 (the rigid-epochs plant's)."""


def _halving(real: Any) -> Callable[..., Any]:
    """A broken AlgorithmOneAxis: a move longer than rho/2 goes half way (the candidate takes
    about log2(d / rho) cycles instead of one)."""
    from ..algorithms.base import Plan
    from ..geometry import norm2
    from ..geometry.radii import rho_one_axis
    from ..numbers import sign

    def alg(s: Any) -> Any:
        plan = real(s)
        if plan.is_stay():
            return plan
        rho = rho_one_axis(s.fixed)
        if rho is None:
            return plan
        dests = [c.dest * Q(1, 2) if sign(norm2(c.dest) * 4 - rho * rho) > 0 else c.dest
                 for c in plan.choices]
        return Plan.move(dests, "halving plant: " + plan.reason)
    return alg


def _rigid_epochs() -> tuple[bool, str]:
    """The rigid-epochs check (``epochs.start=look``) on :data:`EPOCH_PLANT_CONFIG` with
    AlgorithmOneAxis's moves cut in half while longer than rho/2: a candidate then takes more
    than one epoch."""
    import kverify.algorithms.registry as reg
    from ..fileformat import from_dict
    from ..search.properties import epoch_check

    real = reg.build_algorithm
    c = from_dict(EPOCH_PLANT_CONFIG)
    with _patched(reg, "build_algorithm", lambda *a, **k: _halving(real(*a, **k))):
        v = epoch_check("look")(c)      # the reading under which the real algorithm passes
    return not v.holds, f"halving AlgorithmOneAxis on {EPOCH_PLANT_CONFIG}: {v.reason}"


def _views() -> tuple[bool, str]:
    import kverify.symmetry.views as views

    with _patched(views, "lemma_421_line_of_symmetry", lambda c: False):
        r = _run_prop(_prop("lem-4.2.1", "views-vs-brute-force"), 60)
    return r["outcome"] == "fail", f"Lemma 4.2.1 always False: {r['outcome']}"


# -- worked examples ----------------------------------------------------------------------
def _examples() -> tuple[bool, str]:
    from . import examples as ex

    real = ex.load_examples

    def wrong(path: Any = None) -> list[dict]:
        rows = [dict(e) for e in real(path)]
        for e in rows:
            if e.get("expected") in ("solvable", "unsolvable"):
                e["expected"] = "solvable" if e["expected"] == "unsolvable" else "unsolvable"
        return rows

    with _patched(ex, "load_examples", wrong):
        ev = ex.replay_examples("thm-3.7.3")
    return ev["outcome"] == "fail", f"worked example with its verdict flipped: {ev['outcome']}"


# -- implementation cross-check -------------------------------------------------------------
def _crosscheck() -> tuple[bool, str]:
    import kverify.symmetry.notions as notions

    from . import crosscheck as cc

    saved = dict(cc._CACHE)
    cc._CACHE.clear()
    try:
        with _patched(notions, "f_partition", lambda c: "FASYM"):
            ev = cc.crosscheck_evidence("def-4.2.2-classes", time_limit=30)
    finally:
        cc._CACHE.clear()
        cc._CACHE.update(saved)
    return ev["outcome"] == "fail", f"f_partition always FASYM: {ev['outcome']}"


def _crosscheck_claim(claim: str, module: str, attr: str, fake: Callable[[Any], Any],
                      max_items: int = 400, scans: str = "crosscheck",
                      evidence: str = "crosscheck_evidence") -> Callable[[], tuple[bool, str]]:
    """A broken implementation for one claim's cross-check: ``module.attr`` replaced by
    ``fake(real)`` while the claim's scan (``kverify.proofs.<scans>.<evidence>``) runs on its
    first ``max_items`` items (bounded by a count); caught when the claim's cross-check fails.
    The scans' cache is set aside."""
    def run() -> tuple[bool, str]:
        import importlib

        cc = importlib.import_module(f"{__package__}.{scans}")
        mod = importlib.import_module(module)
        saved = dict(cc._CACHE)
        cc._CACHE.clear()
        try:
            with _patched(mod, attr, fake(getattr(mod, attr))):
                ev = getattr(cc, evidence)(claim, time_limit=1e9, max_items=max_items)
        finally:
            cc._CACHE.clear()
            cc._CACHE.update(saved)
        return ev["outcome"] == "fail", f"{module}.{attr} broken: {claim}: {ev['outcome']} " \
                                        f"({ev['detail'][-80:]})"
    return run


def _const(value: Any) -> Callable[[Any], Callable[..., Any]]:
    return lambda real: (lambda *a, **k: value)


def _rank_by_x(real: Any) -> Callable[..., Any]:
    from ..numbers import sign

    return lambda p, q, F, agreed=False: sign(p.x - q.x)       # ignores y


def _drop_first_robot(real: Any) -> Callable[..., Any]:
    return lambda F, R, k, rho, *a, **kw: real(F, list(R)[1:], k, rho, *a, **kw)


def _any_reflection(real: Any) -> Callable[[Any], bool]:
    """A mutated Theorem 4.3.1 criterion: any reflection of R u F (whatever k, whatever it
    fixes)."""
    def crit(c: Any) -> bool:
        from ..symmetry import brute_force_group

        g = brute_force_group(list(c.robots) + list(c.fixed), ["r"] * c.n + ["f"] * c.m)
        return not g.is_infinite() and bool(g.reflections)
    return crit


def _parity_only(real: Any) -> Callable[[Any], bool]:
    """A mutated Theorem 4.3.1 criterion: its parity condition alone (k odd)."""
    return lambda c: c.k % 2 == 1


def _unbalanced_reversed(real: Any) -> Callable[..., Any]:
    """AgreementOneAxis whose case 2(a) points towards the half-plane with fewer robots."""
    import dataclasses

    def agree(v: Any) -> Any:
        a = real(v)
        return dataclasses.replace(a, xdir=-a.xdir) if "2(a)" in a.case else a
    return agree


def _m1_counts_axis(real: Any) -> Any:
    """OneAxisFacts whose ``m_1`` counts F_y too (``m / 2``)."""
    from fractions import Fraction

    return type("BrokenFacts", (real,), {"m1": property(lambda s: Fraction(s.m, 2))})


def _never_final(real: Any) -> Callable[..., Any]:
    """The goal test of a model with unlimited visibility never final (Definition 4.2.5)."""
    def goal(goal: str, fixed: Any, robots: Any, k: int, rho: Any, visibility: str = "unlimited",
             knowledge: str = "full", fat: bool = False) -> Any:
        if visibility == "unlimited":
            return False, "broken"
        return real(goal, fixed, robots, k, rho, visibility, knowledge, fat)
    return goal


def _vertex_is_boundary(real: Any) -> Callable[..., Any]:
    """A vertex test that calls every boundary robot a vertex (the angle-pi case dropped)."""
    from ..algorithms.opaque_notions import on_hull_boundary

    return on_hull_boundary


def _property_1_strict(real: Any) -> Callable[..., Any]:
    """Property 1 with "within rho" read as ``d < rho`` (robots on the circles left out)."""
    from ..geometry import norm2
    from ..numbers import sign

    def p1(v: Any) -> bool:
        r2 = v.rho * v.rho
        near = [[i for i, r in enumerate(v.R) if sign(norm2(r - f) - r2) < 0] for f in v.F]
        return all(len(x) <= v.k for x in near) and \
            len({i for x in near for i in x}) == len(v.R)
    return p1


def _first_target_only(real: Any) -> Callable[..., Any]:
    """TargetFPSelection that drops the second target (no agreement, both half-planes)."""
    return lambda v, ag: real(v, ag)[:1]


def _no_case_1(real: Any) -> Callable[..., Any]:
    """CandidateRSelection without its case 1: robots inside ``C(f_j, rho)`` are never chosen."""
    from ..geometry import norm2
    from ..numbers import sign

    def select(v: Any, j: int, pool: list[int], xdir: int) -> Any:
        f, r2 = v.F[j], v.rho * v.rho
        return real(v, j, [i for i in pool if sign(norm2(v.R[i] - f) - r2) >= 0], xdir)
    return select


_FINAL_SCAN = frozenset({"def-3.2-saturation", "def-3.2.1-final", "def-3.6.2-surplus",
                         "def-3.7.2-slack", "def-4.2.5-final", "def-5.2.2-final"})
"""Claims of the ``final`` scan, whose items (fixed-point sets) each carry 261 robot sets."""

_S1 = "kverify.symmetry.one_axis_frame"
_A3 = "kverify.algorithms.algorithm_one_axis"
_CROSS_PLANTS: tuple[tuple[str, str, str, Callable[[Any], Any], str], ...] = (
    ("def-3.2-classes", _S1, "one_axis_class", _const("I1"), "one_axis_class always I1"),
    ("def-3.2-symmetry", _S1, "is_symmetric_about_y", _const(False),
     "is_symmetric_about_y always False"),
    ("def-3.2-config", _S1, "balanced", _const(True), "balanced always True"),
    ("def-3.2-rank", _S1, "compare_rank", _rank_by_x, "compare_rank by x only"),
    ("def-3.4.1", _A3, "more_progress", lambda real: (lambda v: -real(v)),
     "more_progress with the half-planes swapped"),
    ("def-4.2.5-final", "kverify.models.goal", "explain_goal", _never_final,
     "the no-axis model's goal test never final"),
    ("def-5.2.2-final", "kverify.models.goal", "mutually_visible", _const(True),
     "mutual visibility always holds (hidden robots ignored)"),
    ("def-5.2.1", "kverify.algorithms.opaque_notions", "hull_vertex", _vertex_is_boundary,
     "hull_vertex = on_hull_boundary (robots at angle pi counted as vertices)"),
    ("prop-3.8.1-1", "kverify.algorithms.kepf", "property_1", _property_1_strict,
     "property_1 with d < rho"),
    ("def-3.7.1-m1", "kverify.models.one_axis", "OneAxisFacts", _m1_counts_axis,
     "m_1 = m / 2 (F_y counted)"),
    ("def-3.4.1-agreement", _A3, "agreement_one_axis", _unbalanced_reversed,
     "agreement_one_axis case 2(a) towards the half-plane with fewer robots"),
    ("def-3.4.2-target", _A3, "target_fp_selection", _first_target_only,
     "target_fp_selection drops the second target"),
    ("def-3.4.3-candidate", _A3, "candidate_r_selection", _no_case_1,
     "candidate_r_selection without case 1 (robots inside the disc)"),
    ("def-6.2-classes", "kverify.models.fat", "fat_class", _const("J1"), "fat_class always J1"),
    ("def-6.3-U4", "kverify.models.fat", "in_u4", _const(None), "in_u4 never"),
    ("def-3.2-saturation", "kverify.models.goal", "circle_status", _drop_first_robot,
     "circle_status without the first robot"),
    ("def-3.2.1-final", "kverify.models.goal", "is_final", _const(False), "is_final always False"),
    ("def-3.6.2-surplus", "kverify.models.goal", "is_final_surplus", _const(False),
     "is_final_surplus always False"),
    ("def-3.7.2-slack", "kverify.models.goal", "is_final_slack", _const(False),
     "is_final_slack always False"),
    ("def-4.2.3-L", "kverify.symmetry.notions", "lines_of_symmetry_F", _const([]),
     "lines_of_symmetry_F always empty"),
    ("def-4.2.3", "kverify.symmetry.notions", "virtual_robot_positions", _const([]),
     "virtual_robot_positions always empty"),
    ("def-4.3.2", "kverify.models.no_axis", "crit_4_3_1", _const(None), "crit_4_3_1 never"),
    ("def-5.3-U1", "kverify.models.opaque", "in_u1", _const(None), "in_u1 never"),
    ("def-5.4-U2", "kverify.models.opaque", "in_u2", _const(None), "in_u2 never"),
    ("obs-4.4.1.4-1", "kverify.proofs.crosscheck", "criterion_4_3_1_brute", _any_reflection,
     "Theorem 4.3.1's criterion as any reflection of R u F"),
    ("obs-4.4.1.4-2", "kverify.proofs.crosscheck", "criterion_4_3_1_brute", _any_reflection,
     "Theorem 4.3.1's criterion as any reflection of R u F"),
    ("obs-4.4.1.4-3", "kverify.proofs.crosscheck", "criterion_4_3_1_brute", _parity_only,
     "Theorem 4.3.1's criterion reduced to 'k odd' (with L' empty no reflection of R u F "
     "exists on the scan's configurations, so a mutated reflection test is not caught there)"),
)
"""claim -> the implementation its cross-check compares, broken (issue 16 audit: one plant per
claim of :data:`kverify.proofs.crosscheck.CROSSCHECKS`; def-4.2.2-classes has its own)."""


def overshoot_one_axis(s: Any) -> Any:
    """AlgorithmOneAxis, broken for Lemma 3.8.2's plant: a destination on a circle
    ``C(f, rho)`` is replaced by ``f`` itself (a plug-in: ``kverify.proofs.vacuity:
    overshoot_one_axis``; the checker's frames have scale 1, so local distances are global)."""
    from ..algorithms.algorithm_one_axis import algorithm_one_axis
    from ..algorithms.base import Choice, Plan
    from ..geometry import norm2
    from ..models.spec import model_spec
    from ..numbers import sign

    plan = algorithm_one_axis(s)
    rho = model_spec("one-axis").rho(s.fixed, s.k)
    if rho is None:
        return plan
    out = []
    for ch in plan.choices:
        hit = next((f for f in s.fixed if sign(norm2(ch.dest - f) - rho * rho) == 0), None)
        out.append(Choice(hit, ch.reason + " (overshoot)", ch.light) if hit is not None
                   and not ch.is_stay() else ch)
    return Plan(tuple(out), plan.reason)


overshoot_one_axis.models = ("one-axis",)  # type: ignore[attr-defined]
overshoot_one_axis.goal = "final"  # type: ignore[attr-defined]


def _mirror_induction_unmirrored() -> tuple[bool, str]:
    from ..check.mirror import MirrorAdversary
    from . import chapter4

    with _patched(MirrorAdversary, "_partner_frame", lambda self, frame: frame):
        r = chapter4.mirror_induction("na-thm431-k1", "1", max_states=2, timeout=600)
    return r["outcome"] == "fail", f"Theorem 4.3.1's induction with unmirrored frames: " \
                                   f"{r['outcome']} ({str(r['parts'].get('step', ''))[:120]})"


def _overshoot_354() -> tuple[bool, str]:
    from .modelcheck import Instance, lemma_354_evidence

    ev = lemma_354_evidence(600.0, "kverify.proofs.vacuity:overshoot_one_axis",
                            (Instance("i4-k1", "one-axis", "ssync"),))
    return ev["outcome"] == "fail", f"Lemma 3.5.4 with overshooting robots: {ev['outcome']} " \
                                    f"({ev['detail'][-200:]})"


def _farthest_356() -> tuple[bool, str]:
    from . import modelcheck
    from ..algorithms import algorithm_one_axis as a3
    from ..geometry import norm2
    from ..numbers import sign

    real = a3.candidate_r_selection

    def select(v: Any, j: int, pool: list[int], xdir: int) -> Any:
        f, r2 = v.F[j], v.rho * v.rho
        if any(sign(norm2(v.R[i] - f) - r2) < 0 for i in pool):
            return real(v, j, pool, xdir)
        sat = v.saturated_points()
        elig = [i for i in pool if sign(norm2(v.R[i] - f) - r2) != 0
                and not any(sign(norm2(v.R[i] - g) - r2) == 0 for g in sat)]
        if not elig:
            return real(v, j, pool, xdir)
        far = max((norm2(v.R[i] - f) for i in elig), key=lambda d: d)
        return [i for i in elig if sign(norm2(v.R[i] - f) - far) == 0]

    from ..check import Options, check
    from ..configuration import Configuration
    from ..geometry import pt

    # two robots in the half-plane of f = (3, 0): the farther one, (7, 4), is sent first; on
    # its way it becomes the nearer one
    config = Configuration((pt(5, 2), pt(7, 4)), (pt(3, 0), pt(-3, 0)), 1)
    counter = {"judged": 0}
    with _patched(a3, "candidate_r_selection", select):
        model = modelcheck.candidate_model(config, "one-axis", "ssync", counter)
        r = check(model, Options(timeout=600.0, clock="cpu"))
        st = str(next(iter(r.statuses.values()), "unknown"))
        real_cex = bool(r.counterexamples) and modelcheck._unique_at_look(
            model, r.counterexamples[0].path, r.counterexamples[0].reason)
    return st == "violated" and real_cex, (f"Lemma 3.5.6 with the farthest candidate: {st} "
                                           f"({counter['judged']} steps judged; "
                                           f"{r.counterexamples[0].reason if r.counterexamples else ''})")


def _overshoot_382() -> tuple[bool, str]:
    from .modelcheck import Instance, lemma_382_evidence

    ev = lemma_382_evidence(600.0, "kverify.proofs.vacuity:overshoot_one_axis",
                            (Instance("i4-k1", "one-axis", "async"),))
    return ev["outcome"] == "fail", f"Lemma 3.8.2 with overshooting robots: {ev['outcome']} " \
                                    f"({ev['detail'][-120:]})"


def _view_by_distance(real: Any) -> Callable[..., Any]:
    return lambda c, i, clockwise, start="self": tuple(
        sorted(real(c, i, clockwise, start), key=lambda e: (e[2], e[0], e[1], e[3])))


def _y_axis_global_up(real: Any) -> Callable[..., Any]:
    import dataclasses

    from ..geometry import Point
    from ..numbers import Q

    def fake(c: Any) -> Any:
        ax = real(c)
        return None if ax is None else dataclasses.replace(ax, direction=Point(Q(0), Q(1)))
    return fake


def _on_end_boundary(w: Any, p: Any) -> bool:
    from ..geometry import cross, dot, norm2
    from ..numbers import sign

    v = p - w.apex
    return sign(norm2(v)) != 0 and sign(cross(w.end, v)) == 0 and sign(dot(w.end, v)) > 0


def _p_one_more(real: Any) -> Callable[..., Any]:
    def fake(fixed: Any, robots: Any) -> Any:
        fc, r2, p = real(fixed, robots)
        return fc, r2 * (p + 1) ** 2 / (p * p), p + 1
    return fake


def _narrower(reg: Any) -> Any:
    """A ``Region(h_j)`` of the ``half-line-gap`` reading half as wide (``alpha / 2p``)."""
    import dataclasses

    return reg if reg.m is None else dataclasses.replace(reg, m=2 * reg.m)


def _base_case_only(v: Any, j: int, kind: str) -> frozenset:
    from ..algorithms.fat.downward_movement import p_point, q_points
    from ..algorithms.fat.free_path import strip_robots

    ends = (p_point(v, j),) if kind == "p" else q_points(v, j)
    return frozenset(b for e in ends for b in strip_robots(v.R, v.R[j], e, v.readings,
                                                          exclude=(j,)))


def _vertices_only(v: Any, i: int, P: Any = None) -> bool:
    """Definition 6.4.2 with condition (2) dropped: every robot on ``C(f_i, rho)`` is at a
    vertex of ``P_i`` (the ranks of empty vertices are not compared)."""
    from ..algorithms.fat.circle_formation import polygon

    P = polygon(v, i) if P is None else P
    return all(v.R[r] in P for r in v.on_circle_of(i))


def _farthest_as_second(sc: Any, reg: Any) -> Any:
    from ..algorithms.no_axis.symmetry_breaking import d_j1

    return d_j1(sc, reg)


_DEF_PLANTS = (
    ("def-4.2.1-view", "kverify.symmetry.views", "_view", _view_by_distance,
     "the view sorted by distance before the angle"),
    ("def-4.2.4-agreements", "kverify.symmetry.notions", "global_y_axis", _y_axis_global_up,
     "the global y-axis always the frame's own y direction (not frame-independent)"),
    ("def-5.3.2", "kverify.symmetry.notions", "master_rays",
     lambda real: (lambda c, highest=False: real(c, highest)[:1]),
     "master_rays keeps only the first of several master rays"),
    ("def-5.2.1-notation", "kverify.algorithms.opaque_notions", "big_circle", _p_one_more,
     "the circle C(F_c, p xi) with p one larger than the smallest"),
    ("def-3.5-progress", "kverify.check.progress", "ray_circle",
     lambda real: (lambda p, d, c, r2: list(reversed(real(p, d, c, r2)))),
     "d_j measured to the far intersection of the path with C(f_j, rho)"),
    ("def-4.4.6", "kverify.algorithms.no_axis.move_to_line", "in_v",
     lambda real: (lambda w, p: real(w, p) or _on_end_boundary(w, p)),
     "V_i u T_i with the next wedge's boundary T_{i+1} counted in"),
    ("def-5.2-model", "kverify.models.visibility", "_blocks",
     lambda real: (lambda c, a, b, fat: False),
     "no robot ever hides another (opaque robots read as transparent)"),
    ("def-6.4.1", "kverify.algorithms.fat.free_path", "strip_end",
     lambda real: (lambda a, x, readings: x),
     "the strip R(R_j q) always ends at the destination (fat.strip=plus-one ignored)"),
    ("def-4.4.1", "kverify.algorithms.no_axis.symmetry_breaking", "_region",
     lambda real: (lambda sc, h: _narrower(real(sc, h))),
     "Region(h_j) half as wide (alpha/2p instead of alpha/p)"),
    ("def-4.4.5", "kverify.algorithms.no_axis.move_to_line", "_nearest_fixed",
     lambda real: (lambda sc: False),
     "Area(W_i) ignores no-axis.alpha (always alpha = pi/N, the code before this check)"),
    ("def-6.2.1", "kverify.algorithms.fat.pivot_selection", "pivot_positions",
     lambda real: (lambda v: (lambda p: None if p is None else (p[1], p[0]))(real(v))),
     "the two pivot positions exchanged (rho_2 on the local +x side)"),
    ("def-6.4.3-circleformation", "kverify.algorithms.fat.circle_formation", "_A_set",
     lambda real: (lambda v, i: frozenset(v.on_circle_of(i))),
     "A_i holds only the robots of C(f_i, rho) (the higher-ranked circles left out)"),
    ("def-6.4.2", "kverify.algorithms.fat.circle_formation", "is_perfect",
     lambda real: _vertices_only,
     "a perfect circle needs its robots on vertices only (condition (2), the ranks, dropped)"),
    ("def-6.4.1-downward", "kverify.algorithms.fat.downward_movement", "chain",
     lambda real: (lambda v, j, kind: _base_case_only(v, j, kind)),
     "M_j and N_j without the constructor case (only the robots meeting R_j's own strip)"),
    ("def-6.4.2-pivotsel", "kverify.algorithms.fat.pivot_selection", "_topmost_asymmetric_side",
     lambda real: (lambda v: -real(v)),
     "cases 2 and 3(i) serve the side opposite the topmost asymmetric robot"),
    ("def-6.2-model", "kverify.models.fat", "preconditions",
     lambda real: (lambda c: [s for s in real(c) if "overlap" not in s]),
     "overlapping initial disks no longer reported (the model's precondition dropped)"),
    ("def-4.4.1.1-phases", "kverify.algorithms.no_axis.symmetry_breaking", "d_j2",
     lambda real: (lambda sc, reg: _farthest_as_second(sc, reg)),
     "D_j2 read as D_j1 (the farthest robot again: P3 never holds)"),
    ("def-5.3.2-suitable-notation", "kverify.algorithms.opaque_notions", "position_chain",
     lambda real: (lambda *a, **kw: real(*a, **{**kw, "omega_end": "near" if kw.get(
         "omega_end", "far") == "far" else "far"})),
     "omega_i(beta k) at the other intersection of F_c z_i(beta k) with C(f_beta, rho) "
     "(opaque.omega-end ignored)"),
    ("def-5.3.3", "kverify.algorithms.opaque_algorithm_1", "suitability",
     lambda real: (lambda robots, slots, circle: True),
     "c1 / c2 always satisfied (the robots on C never compared with the positions)"),
    ("def-6.4.4-algo", "kverify.algorithms.fat.algorithm_fat_robot", "j1_direction",
     lambda real: (lambda v: -real(v)),
     "case 1's positive x-direction away from the topmost asymmetric fixed point"),
)
"""Definitions 3.5 (V_j), 4.2.1, 4.2.4, 4.4.6, 5.2, 5.2.1, 5.3.2 and 6.4.1: the implementation
their cross-checks compare, broken."""


# -- model checking -------------------------------------------------------------------------
def _modelcheck_collision() -> tuple[bool, str]:
    from ..check.decide import check_instance
    from .modelcheck import instance_configuration

    r = check_instance(instance_configuration("saturated-collinear"), "one-axis-no-collision-avoidance", "async",
                       timeout=60)
    bad = r.statuses.get("no possible collision")
    return bad == "violated", f"one-axis-no-collision-avoidance on saturated-collinear (async): " \
                              f"no possible collision {bad}"


def _modelcheck_progress() -> tuple[bool, str]:
    """The line-46 instance under the literal reading: the candidate stays, so the progress
    measure must be reported violated (it was skipped before the vacuity check)."""
    from ..check.decide import check_instance
    from .modelcheck import instance_configuration

    r = check_instance(instance_configuration("saturated-collinear"), "one-axis", "fsync", timeout=60)
    st = {k: v for k, v in r.statuses.items() if "progress" in k}
    return set(st.values()) == {"violated"}, f"a candidate that stays: {st}"


# -- Chapter 4: progress of MovetoLine and the phase tables --------------------------------------
def _no_axis_mutant(instance: str, module: Any, patches: dict[str, Any], prop: str,
                    max_states: int = 12, readings: tuple[str, ...] = ()) -> tuple[bool, str]:
    """Run ``check_no_axis`` (FSYNC, a few states) on ``instance`` with ``module``'s attributes
    replaced by ``patches``; caught when ``prop`` is reported violated. Each instance is one on
    which the unmutated run does not violate ``prop`` (``tests/test_check_no_axis.py``)."""
    from ..check.instances import NO_AXIS
    from ..check.no_axis_properties import check_no_axis
    from ..readings import Readings

    with contextlib.ExitStack() as stack:
        for attr, value in patches.items():
            stack.enter_context(_patched(module, attr, value))
        r = check_no_axis(NO_AXIS[instance], "fsync", max_states=max_states, timeout=600,
                          liveness=False, readings=Readings.parse(readings))
    st = r.statuses.get(prop)
    return st == "violated", f"{instance}: {prop}: {st}"


def _creep(frac: Any) -> Callable[..., list]:
    """A MovetoLine movement that goes ``frac`` of the way from ``r_i`` towards ``x`` (negative:
    away from it) instead of m4-m6."""
    def move(sc: Any, x: Any, *_: Any) -> list:
        me = sc.c.robots[sc.me]
        return [me + (x - me) * frac]
    return move


def _mtl_creeps() -> tuple[bool, str]:
    import kverify.algorithms.no_axis.move_to_line as mtl
    from ..check.no_axis_properties import G_PROPERTY
    from ..numbers import Q

    f = _creep(Q(1, 1000))
    return _no_axis_mutant("na-p5-k1", mtl, {"m4": f, "m5": f, "m6": f}, G_PROPERTY)


def _mtl_retreats() -> tuple[bool, str]:
    import kverify.algorithms.no_axis.move_to_line as mtl
    from ..check.no_axis_properties import V_PROPERTY
    from ..numbers import Q

    f = _creep(Q(-1, 2))
    return _no_axis_mutant("na-p5-k1", mtl, {"m4": f, "m5": f, "m6": f}, V_PROPERTY)


def _mtl_exit(stay: bool) -> tuple[bool, str]:
    """Lemma 4.4.13's property on na-p5-mtl-k1 (FSYNC, delta = 1: MovetoLine brings the surplus
    robot to its line and the run ends final, 15 states); with ``stay`` MovetoLine is broken
    (m4-m6 give the candidate its own position), so the run stays in P5: caught when the
    property is violated. ``stay=False`` is the control (the unmutated run must not violate
    it)."""
    import kverify.algorithms.no_axis.move_to_line as mtl
    from ..check.instances import NO_AXIS
    from ..check.no_axis_properties import X_PROPERTY, check_no_axis
    from ..numbers import Q

    f = _creep(Q(0))
    with contextlib.ExitStack() as stack:
        if stay:
            for attr in ("m4", "m5", "m6"):
                stack.enter_context(_patched(mtl, attr, f))
        r = check_no_axis(NO_AXIS["na-p5-mtl-k1"], "fsync", delta=Q(1), max_states=100,
                          timeout=600)
    st = r.statuses.get(X_PROPERTY)
    # the plant is caught when violated; the control counts as violating unless it holds on
    # the whole graph (an absent property would show nothing)
    return (st == "violated") if stay else (st != "holds"), \
        f"na-p5-mtl-k1 (delta = 1): {X_PROPERTY}: {st}"


def _table_41_self_only() -> tuple[bool, str]:
    import kverify.algorithms.no_axis.symmetry_breaking as sb

    table = {k: (k,) for k in sb.TABLE_4_1}
    return _no_axis_mutant("na-sb-p1-k1", sb, {"TABLE_4_1": table},
                           "Table 4.1 (SymmetryBreaking transitions)", max_states=6,
                           readings=("no-axis.D_j2=D",))


def _table_43_self_only() -> tuple[bool, str]:
    import kverify.algorithms.no_axis.algorithm_no_axis as alg

    table = dict(alg.TABLE_4_3, P5=("P10", "P11"))
    return _no_axis_mutant("na-p5-k1", alg, {"TABLE_4_3": table},
                           "Table 4.3 (AlgorithmNoAxis transitions)")


# -- Chapter 6 flowcharts (Figures 6.6, 6.7) and saturated circles ----------------------------
def _fat_status(key: str, prop: str, scheduler: str = "fsync") -> str:
    from ..check.fat_properties import check_fat
    from ..check.instances import FAT
    from ..numbers import Q

    r = check_fat(FAT[key], scheduler, delta=Q(1), max_states=5000, compare=False)
    return r.statuses.get(prop, "absent")


def _fat_moves_min_rank() -> tuple[bool, str]:
    """A broken CircleFormation: case (a) runs DownwardMovement for the robot of *minimum* rank
    of B_i (on fat-j1-chain-k1, whose first move is of case 1(a))."""
    import kverify.algorithms.fat.circle_formation as cf

    from ..check.fat_properties import FLOWCHART_MOVES

    real = cf._down_top

    def low(v: Any, B: Any, case: str) -> Any:
        bottom = cf.best(sorted(B), lambda a, b: -cf.cmp_rank(v, v.R[a], v.R[b]))
        return real(v, frozenset(bottom[:1]), case)
    with _patched(cf, "_down_top", low):
        st = _fat_status("fat-j1-chain-k1", FLOWCHART_MOVES)
    return st == "violated", f"case (a) with the minimum rank: {FLOWCHART_MOVES}: {st}"


def _fat_steps_table() -> tuple[bool, str]:
    """A mutated Figure 6.6: the moves of case 1(b) never saturate the circle (the transition
    fat-j1-chain-k1 takes when its robot reaches the vertex)."""
    import dataclasses

    import kverify.algorithms.fat.flowcharts as fc

    from ..check.fat_properties import FLOWCHART_STEPS

    rows = tuple(dataclasses.replace(r, successors=tuple(x for x in r.successors
                                                         if x != fc.SATURATED))
                 if r.case == "1(b)" else r for r in fc.FIGURE_6_6)
    with _patched(fc, "TABLES", {"6.6": rows, "6.7": fc.FIGURE_6_7}):
        st = _fat_status("fat-j1-chain-k1", FLOWCHART_STEPS)
    return st == "violated", f"Figure 6.6 without 1(b) -> saturated: {FLOWCHART_STEPS}: {st}"


def _fat_saturated_robots() -> tuple[bool, str]:
    """A broken CircleFormation: A_i is empty, so a robot of a saturated circle is recruited."""
    import kverify.algorithms.fat.circle_formation as cf

    from ..check.fat_properties import SATURATED_KEEP

    with _patched(cf, "A_set", lambda v, i: frozenset()):
        st = _fat_status("fat-j1-chain-k1", SATURATED_KEEP)
    return st == "violated", f"A_i empty: {SATURATED_KEEP}: {st}"


# -- Chapter 5 (OpaqueAlgorithm1 / OpaqueAlgorithm2): one planted violation per property ------
# Each runs kverify.check on a Chapter 5 model with the instance's algorithm replaced by a broken
# variant (same model and registry name, so the Chapter 5 properties apply), FSYNC, identity
# frames, stopping at the first violation, at most a few dozen states. The unmutated algorithm
# does not violate the property on the same instance and budget (tests/test_proofs_vacuity.py).
MERGED = "the merged outcome"
"""The property name of a Chapter 5 check that reads the merged outcome (Theorems 5.3.14,
5.4.16: termination and every safety property)."""

_F2W = ((-6, 0), (6, 0))

PLANT5_CONFIGS: dict[str, tuple[tuple[tuple[str, str], ...], tuple[tuple[int, int], ...], int,
                                str]] = {
    "o2-one-inside": ((("-3", "12"), ("3", "12"), ("0", "5")), ((-6, 0), (5, 0), (0, 10)), 1,
                      "opaque-2"),
}
"""Configurations of the plants that no instance of :data:`kverify.check.instances.CHAPTER5`
starts in: ``o2-one-inside`` has the fixed point (0, 10) inside H(t) and the two others
outside: PHASE2 (script M2) at t = 0, with a fixed point a shrinking hull can lose
(o2-fixed-outside has none inside)."""


def _plant5_config(key: str) -> Any:
    from ..check.instances import CHAPTER5
    from ..configuration import Configuration
    from ..geometry import pt
    from ..numbers import parse_number

    if key in CHAPTER5:
        return CHAPTER5[key]
    robots, fixed, k, _ = PLANT5_CONFIGS[key]
    return Configuration(tuple(pt(parse_number(a), parse_number(b)) for a, b in robots),
                         tuple(pt(a, b) for a, b in fixed), k, name=key)


def _plant5_alg(key: str) -> tuple[str, str]:
    from ..check.instances import CHAPTER5_MODEL

    if key in CHAPTER5_MODEL:
        return CHAPTER5_MODEL[key]
    alg = PLANT5_CONFIGS[key][3]
    return ("opaque-complete" if alg == "opaque-1" else "opaque-zero-lights"), alg


def chapter5_run(key: str, broken: Callable[[Any], Callable[[Any], Any]] | None,
                 readings: tuple[str, ...] = (), max_states: int = 40,
                 solvability: bool = False, liveness: bool = False,
                 stop_on_first: bool = True, phase_tables: bool = False,
                 delta: Any = None) -> Any:
    """Check instance ``key`` (FSYNC, identity frames, delta = 1/10; by default the first
    violation stops the search) with the algorithm ``broken(real)`` (``None``: the real
    algorithm); ``phase_tables`` adds Table 5.2's properties (opaque-1); ``delta`` replaces
    1/10 (e.g. 1000: rigid moves)."""
    from ..algorithms.opaque_algorithm_1 import build_opaque_1
    from ..algorithms.opaque_algorithm_2 import build_opaque_2
    from ..check.explore import Options, check
    from ..check.memo import MemoSystem
    from ..check.robots import RobotSystem
    from ..engine.schedulers import model_spec
    from ..numbers import Q
    from ..readings import Readings

    cfg = _plant5_config(key)
    model, alg = _plant5_alg(key)
    rd = Readings.parse(list(readings))
    real = (build_opaque_1 if alg == "opaque-1" else build_opaque_2)(rd)
    fn = real if broken is None else broken(real)
    system = MemoSystem(cfg.fixed, cfg.k, fn, model=model_spec(model),
                        delta=Q(1, 10) if delta is None else Q(delta), scheduler="fsync")
    setattr(system, "readings", rd)
    m = RobotSystem(system, cfg, alg, frames="identity", liveness=liveness,
                    solvability=solvability)
    setattr(m, "phase_tables", phase_tables)
    return check(m, Options(max_states=max_states, symmetry=True, stop_on_first=stop_on_first))


def _reversed_in(alg: str, phase: str) -> Callable[[Any], Callable[[Any], Any]]:
    """A broken variant: every non-null move of ``phase`` goes to the point opposite its
    destination (away from it, as far as it was): the phase's measure must grow."""
    def broken(real: Callable[[Any], Any]) -> Callable[[Any], Any]:
        from ..algorithms.base import Plan

        def fn(s: Any) -> Any:
            p = real(s)
            # the algorithms' plan reasons start with the phase ("Phase2: M21(a): ...")
            if p.reason.split(":", 1)[0].strip() == phase and not p.is_stay():
                return Plan.move([c.dest * -1 for c in p.choices],
                                 f"{phase}: planted, away from its destination")
            return p
        return fn
    return broken


def _jump(frm: tuple[int, int], to: tuple[int, int], light: str | None = None
          ) -> Callable[[Any], Callable[[Any], Any]]:
    """A broken variant: the robot at ``frm`` (global coordinates; the snapshot's origin is the
    robot, ``fixed[0]`` the first fixed point) jumps to ``to``, every other robot stays."""
    def broken(real: Callable[[Any], Any]) -> Callable[[Any], Any]:
        from ..algorithms.base import Plan
        from ..geometry import pt

        def fn(s: Any) -> Any:
            # every instance the jumps run on has (-6, 0) as its first fixed point
            me = pt(-6, 0) - s.fixed[0] if s.fixed else None
            if me is not None and me == pt(*frm):
                return Plan.move([pt(*to) - me], "planted: jump")
            return Plan.stay("planted: stay", light=light)
        return fn
    return broken


def _to_final(s: Any) -> Any:
    """A broken variant (cheating): from o1-u1-k1, robot (1, 3) goes to (-6, 4) on C(f_0, rho)
    and robot (1, -3) to (6, -4) on C(f_1, rho) (rho = 4): a final configuration."""
    from ..algorithms.base import Plan
    from ..geometry import pt

    me = pt(-6, 0) - s.fixed[0]
    dest = {pt(1, 3): pt(-6, 4), pt(1, -3): pt(6, -4)}.get(me)
    return Plan.move([dest - me], "planted: to a final position") if dest is not None else \
        Plan.stay("planted: stay")


def _status5(key: str, broken: Any, prop: str, **kw: Any) -> tuple[bool, str]:
    r = chapter5_run(key, broken, **kw)
    st = r.statuses.get(prop, "absent")
    return st == "violated", f"{key}: {prop}: {st}"


def _planted5_u1(prop: str) -> Callable[[], tuple[bool, str]]:
    def run() -> tuple[bool, str]:
        # the model's own "solvability preserved" only where it is the property planted (the
        # first violation stops the search)
        return _status5("o1-fmult-k1", _jump((-4, -2), (1, -3)), prop,
                        readings=CH5_REPAIR, solvability=prop == "solvability preserved")
    return run


def _planted5_measure(key: str, alg: str, phase: str, readings: tuple[str, ...] = (),
                      max_states: int = 40) -> Callable[[], tuple[bool, str]]:
    from ..check.opaque_properties import measure_property_name

    prop = measure_property_name(alg, phase)

    def run() -> tuple[bool, str]:
        if phase == "PHASE2":
            # Z_4 counts the fixed points of OutH(t): the step that raises it also breaks "fixed
            # points once inside H(t) stay inside", checked first; explore past it (2 states)
            return _status5(key, _reversed_in(alg, phase), prop, readings=readings,
                            max_states=2, stop_on_first=False)
        return _status5(key, _reversed_in(alg, phase), prop, readings=readings,
                        max_states=max_states)
    return run


def _planted5_hull() -> tuple[bool, str]:
    return _status5("o2-interior", _jump((0, 30), (0, -10)),
                    "fixed points once inside H(t) stay inside")


def _planted5_colour() -> tuple[bool, str]:
    from ..algorithms.opaque_algorithm_2 import RED

    def red(real: Any) -> Any:
        from ..algorithms.base import Plan
        return lambda s: Plan.stay("planted: Red without the switch", light=RED)
    return _status5("o2-interior", red, "colour changes only Blue -> Red at the colour switch")


def _planted5_final() -> tuple[bool, str]:
    """Theorem 5.3.1's check fails when a final configuration is reached from U1."""
    r = chapter5_run("o1-u1-k1", lambda real: _to_final, max_states=20)
    st = r.statuses.get("final configuration reached", "absent")
    return st in ("witnessed", "holds"), f"o1-u1-k1: final configuration reached: {st}"


def _planted5_merged() -> tuple[bool, str]:
    """Theorem 5.3.14's merged outcome: every robot stays, so no fair run becomes final."""
    from ..algorithms.base import Plan

    r = chapter5_run("o1-fasym-outside", lambda real: (lambda s: Plan.stay("planted: stay")),
                     liveness=True, max_states=20)
    name = r.outcome.name if hasattr(r.outcome, "name") else str(r.outcome)
    return name == "counterexample", f"o1-fasym-outside, every robot stays: {name}"


CH5_REPAIR = ("opaque.phase1-clause2=notP7", "opaque.m21-mover=unplaced",
              "opaque.p7-vacuous=nonempty")
"""The reading set ``repair`` of :data:`kverify.proofs.chapter5.READING_SETS` (under it the
real OpaqueAlgorithm1 never enters U1 on o1-fmult-k1: the control of the U1 plants)."""


PLANTED: dict[str, list[Planted]] = {}
"""check name (without its ``[readings]`` tag) -> the planted violations it must catch."""


def _add(check: str, name: str, description: str, run: Callable[[], tuple[bool, str]],
         prop: str | None = None, target: str | None = None) -> None:
    PLANTED.setdefault(check, []).append(Planted(check, name, description, run, prop, target))


_add("sympy-radius-gaps", "radius-divisor-2-one-axis", "wrong constant: rho = min(rho_1, "
     "rho_2)/2", lambda: _radius("radius_one_axis"))
_add("sympy-radius-gaps", "radius-divisor-2-no-axis", "wrong constant: rho = rho_1/2",
     lambda: _radius("radius_no_axis"))
_add("sympy-chord-2", "rho-fat-doubled", "wrong constant: rho = 2/sin(pi/k) (Section 6.2.2)",
     _fat_chord_wrong)
_add("sympy-separation", "separation-rho-plus-1", "wrong constant: fixed points rho + 1 apart "
     "instead of 2(rho + 1) (Section 6.2.2)", _fat_separation_wrong)
_add("mirror-orbit-count", "thm-3.7.3-flipped", "mutated criterion: Theorem 3.7.3 with "
     "n >= 2 m_1", _orbit)
_add("classifier-literal", "classifier-3.7.3-flipped", "mutated classifier: Theorem 3.7.3 "
     "also at n = 2 m_1", _classifier_literal)
_add("grid-scan", "classifier-3.7.3-flipped", "mutated classifier: Theorem 3.7.3 also at "
     "n = 2 m_1 (grid n = 2, m <= 3, k = 1)", _grid)
_add("obstruction-one-axis", "obstruction-never", "mutated obstruction check: never found",
     _obstruction)
_add("radius-gaps", "radius-3/2", "wrong constant: rho * 3/2 (one axis)",
     _radius_gaps("def-3.2-radius", "rho_one_axis"))
_add("radius-gaps", "radius-3/2-no-axis", "wrong constant: rho * 3/2 (no axis)",
     _radius_gaps("def-4.2-radius", "rho_no_axis"))
_add("simulate-one-axis", "no-collision-avoidance", "broken algorithm variant "
     "(one-axis-no-collision-avoidance)", _simulate)
_add("rigid-epochs", "halving-moves", "broken algorithm variant: a move longer than rho/2 "
     "goes half way (rigid runs then need more than k(2m-1) epochs a target)", _rigid_epochs)
_add("views-vs-brute-force", "lemma-4.2.1-false", "mutated lemma: no line of symmetry ever",
     _views)
_add("worked-examples", "verdict-flipped", "wrong worked number: each example's verdict "
     "flipped", _examples)
_add("implementation-cross-check", "f-partition-fasym", "broken implementation: f_partition "
     "always FASYM", _crosscheck, target="def-4.2.2-classes")
for _claim, _mod, _attr, _fake, _what in _CROSS_PLANTS:
    _add("implementation-cross-check", f"{_claim}-broken", f"broken implementation: {_what}",
         _crosscheck_claim(_claim, _mod, _attr, _fake,
                           1300 if _claim.startswith("obs-") else     # the whole no-axis scan
                           20 if _claim in _FINAL_SCAN else 400),      # (1214 items); 20 fixed
         target=_claim)                                                # sets x 261 robot sets
for _claim, _mod, _attr, _fake, _what in _DEF_PLANTS:
    _add("implementation-cross-check", f"{_claim}-broken", f"broken implementation: {_what}",
         _crosscheck_claim(_claim, _mod, _attr, _fake, scans="crosscheck_defs",
                           evidence="evidence_defs"), target=_claim)
_add("mirror-induction", "unmirrored-partner-frame", "mutated adversary: the partner robot takes "
     "the same frame instead of the mirrored one (the induction step must fail)",
     _mirror_induction_unmirrored)
_add("bounded-model-check", "overshoot-354", "broken MovetoDestination: a destination on "
     "C(f, rho) replaced by f (a candidate stopped inside the circle is farther from s)",
     _overshoot_354,
     target="3: " + "d_j(t') + delta <= d_j(t) over every cycle of a candidate that ends short "
     "of its destination while it is still the candidate of f_j (Lemma 3.5.4)")
_add("bounded-model-check", "farthest-candidate", "broken CandidateRSelection: case 2 picks the "
     "robot farthest from the target (a moving candidate stops being the farthest)",
     _farthest_356, target="3: the unique candidate stays the candidate of its target until it "
                           "reaches its destination (Lemma 3.5.6)")
_add("bounded-model-check", "overshoot-into-fixed-point", "broken algorithm variant: a robot "
     "sent to C(f, rho) goes on to f (it is still moving when Property 1 first holds)",
     _overshoot_382, target="3: no robot in motion when Property 1 first holds (Lemma 3.8.2)")
_add("bounded-model-check", "no-collision-avoidance", "broken algorithm variant: collisions "
     "must be found", _modelcheck_collision, target="3: no possible collision")
_add("bounded-model-check", "candidate-stays", "a candidate that stays must violate the "
     "progress measure", _modelcheck_progress,
     target="3: progress measure V_j decreases (Lemmas 3.5.4-3.5.9)")
_add("bounded-model-check", "no-axis-movetoline-creeps", "broken MovetoLine: the candidate "
     "moves 1/1000 of the way to x (Lemma 4.4.11's g_i must drop by delta)", _mtl_creeps,
     target="4: MovetoLine: g_i(t') + delta <= g_i(t) for the candidate (Lemma 4.4.11)")
_add("bounded-model-check", "no-axis-movetoline-retreats", "broken MovetoLine: the candidate "
     "moves away from x (Lemma 4.4.12's V_k must decrease)", _mtl_retreats,
     target="4: MovetoLine: V_k = (N_1, g_i) decreases (Definition 4.4.10, Lemma 4.4.12)")
_add("bounded-model-check", "no-axis-movetoline-stays", "broken MovetoLine: the candidate "
     "stays (m4-m6 give its own position; Lemma 4.4.13's run must leave P4 v P5)",
     lambda: _mtl_exit(True),
     target="4: MovetoLine ends: every fair run from C(0) in P4 v P5 leaves P4 v P5 "
            "(Lemma 4.4.13)")
_add("bounded-model-check", "no-axis-table-4.1-self-only", "mutated Table 4.1: every phase "
     "may only stay (P1 -> P2 must be caught; under no-axis.D_j2=D)", _table_41_self_only,
     target="4: Table 4.1 (SymmetryBreaking transitions)")
_add("bounded-model-check", "no-axis-table-4.3-p5-must-leave", "mutated Table 4.3: P5 may "
     "not stay P5 (a MovetoLine step P5 -> P5 must be caught)", _table_43_self_only,
     target="4: Table 4.3 (AlgorithmNoAxis transitions)")

_add("fat-flowchart-moves", "case-a-minimum-rank", "broken algorithm variant: CircleFormation "
     "(a) moves the robot of minimum rank of B_i", _fat_moves_min_rank,
     target="6: CircleFormation moves follow the decision tables (Figures 6.6, 6.7)")
_add("fat-flowchart-steps", "figure-6.6-without-saturation", "mutated criterion: Figure 6.6 "
     "without the transition 1(b) -> saturated", _fat_steps_table,
     target="6: CircleFormation cases change along the flowcharts (Figures 6.6, 6.7)")
_add("fat-saturated-keep", "A_i-empty", "broken algorithm variant: A_i empty (robots of "
     "saturated circles recruited)", _fat_saturated_robots,
     target="6: saturated circles keep their robots")

# -- Chapters 3, 4, 6: one plant per property their model checks read (issue 16 audit) ----------
# Each replaces the algorithm of a real checker run (kverify.check.decide.check_instance,
# check_no_axis, check_fat: the same properties, models and frames as the claims' checks) by a
# broken variant for the duration of one call, on a small instance, and is caught when the
# property is reported violated. A jump is decided on the robot's global position, found from
# the snapshot's fixed points (unit-scale frames; in a reflected frame no candidate fits and the
# robot keeps its real plan).
@contextlib.contextmanager
def _broken_algorithm(broken: Callable[[Any], Callable[[Any], Any]]) -> Iterator[None]:
    """Every algorithm resolved while the context is open (the checkers' ``build_system``) is
    replaced by ``broken(real)``."""
    import dataclasses

    import kverify.algorithms.registry as reg

    real = reg.resolve_algorithm

    def resolve(*a: Any, **k: Any) -> Any:
        r = real(*a, **k)
        return dataclasses.replace(r, fn=broken(r.fn))

    with _patched(reg, "resolve_algorithm", resolve):
        yield


def _me(s: Any, fixed: tuple) -> Any:
    """The robot's global position under a unit-scale translation frame, else None."""
    want = set(fixed)
    for f in s.fixed:
        me = fixed[0] - f
        if {me + g for g in s.fixed} == want:
            return me
    return None


def _jumps(fixed: tuple, moves: dict, others: str = "real") -> Callable[[Any], Callable[[Any],
                                                                                       Any]]:
    """A broken variant: the robot at a global position of ``moves`` jumps to its image
    (``others``: every other robot runs the ``real`` algorithm, or ``stay``s)."""
    def broken(real: Callable[[Any], Any]) -> Callable[[Any], Any]:
        from ..algorithms.base import Plan

        def fn(s: Any) -> Any:
            me = _me(s, fixed)
            if me is not None and me in moves:
                return Plan.move([moves[me] - me], "planted: jump")
            return real(s) if others == "real" else Plan.stay("planted: stay")
        return fn
    return broken


def _all_stay(real: Callable[[Any], Any]) -> Callable[[Any], Any]:
    from ..algorithms.base import Plan

    return lambda s: Plan.stay("planted: every robot stays")


def _status_of(run: Callable[[], Any], prop: str, broken: Any) -> tuple[bool, str]:
    with _broken_algorithm(broken):
        r = run()
    st = r.statuses.get(prop, "absent")
    return st == "violated", f"{prop}: {st} ({r.states} states)"


def _pts(*xy: tuple) -> tuple:
    from ..geometry import pt

    return tuple(pt(*p) for p in xy)


# Chapter 3 (kverify.check.decide.check_instance, algorithm one-axis, FSYNC, identity frames)
_C3_F = _pts((0, 2), (0, -2))
_C3 = ((-1, 1), (2, 1))
"""A one-axis configuration declared solvable (k = 1, F on the y-axis, R asymmetric); moving
(2, 1) to (1, 1) makes it I5 (Theorem 3.3.1: unsolvable)."""


def _plant3(prop: str, broken: Any, config: Any = None) -> Callable[[], tuple[bool, str]]:
    """The one-axis checker (kverify.check.robots.RobotSystem, every property, one verdict per
    property: a collision found first does not hide a multiplicity point) on :data:`_C3`."""
    def run() -> tuple[bool, str]:
        from ..check.decide import build_system
        from ..check.explore import Options, check
        from ..check.robots import RobotSystem
        from ..configuration import Configuration

        cfg = config if config is not None else Configuration(_pts(*_C3), _C3_F, 1,
                                                              name="plant-3")

        def go() -> Any:
            system = build_system(cfg, "one-axis", "fsync", model="one-axis", delta=Q(1, 10))
            m = RobotSystem(system, cfg, "one-axis", frames="identity", liveness=True,
                            solvability=True)
            return check(m, Options(max_states=40, symmetry=True, stop_on_first=False))
        return _status_of(go, prop, broken)
    return run


# Chapter 4 (kverify.check.no_axis_properties.check_no_axis, AlgorithmNoAxis, FSYNC)
_C4_F = _pts((-4, 0), (4, 0))      # na-sb-p1-k1: R = (0, 1), (0, -3)


def _plant4(prop: str, broken: Any, key: str = "na-sb-p1-k1", max_states: int = 30,
            config: Any = None) -> Callable[[], tuple[bool, str]]:
    def run() -> tuple[bool, str]:
        from ..check.instances import NO_AXIS
        from ..check.no_axis_properties import check_no_axis
        from ..readings import Readings

        cfg = config if config is not None else NO_AXIS[key]
        return _status_of(lambda: check_no_axis(cfg, "fsync", readings=Readings(),
                                                max_states=max_states, timeout=300), prop,
                          broken)
    return run


def _phase_none() -> tuple[bool, str]:
    """A mutated criterion: Algorithm 4.1's phase function answers 'none' (no phase holds) for
    every non-final configuration."""
    import kverify.algorithms.no_axis.algorithm_no_axis as alg

    from ..check.instances import NO_AXIS
    from ..check.no_axis_properties import check_no_axis

    prop = "a phase of Algorithm 4.1 holds"
    real = alg.phase
    with _patched(alg, "phase", lambda sc: "none" if real(sc) != "final" else "final"):
        r = check_no_axis(NO_AXIS["na-fmult-p11-k1"], "fsync", max_states=10, timeout=300,
                          liveness=False)
    st = r.statuses.get(prop, "absent")
    return st == "violated", f"{prop}: {st}"


# Chapter 6 (kverify.check.fat_properties.check_fat, AlgorithmFatRobot, FSYNC, delta = 1)
def _plant6(key: str, prop: str, broken: Any, max_states: int = 200, config: Any = None
            ) -> Callable[[], tuple[bool, str]]:
    def run() -> tuple[bool, str]:
        from ..check.fat_properties import check_fat
        from ..check.instances import FAT

        cfg = config if config is not None else FAT[key]
        return _status_of(lambda: check_fat(cfg, "fsync", delta=Q(1),
                                            max_states=max_states, timeout=300,
                                            compare=False), prop, broken)
    return run


def _local_step(real: Callable[[Any], Any]) -> Callable[[Any], Any]:
    """A broken variant: every robot steps (1, 0) in its own local frame (a plan that depends
    on the frame's rotation, handedness and unit)."""
    from ..algorithms.base import Plan
    from ..geometry import pt

    return lambda s: Plan.move([pt(1, 0)], "planted: one step along the local x-axis")


def _pivot_leaves(real: Callable[[Any], Any]) -> Callable[[Any], Any]:
    """A broken variant on fat-unsafe-k1: a robot on a pivot position steps 1 down."""
    from ..algorithms.base import Plan
    from ..algorithms.fat.pivot_selection import pivot_positions
    from ..algorithms.fat.view import FatView
    from ..check.instances import FAT
    from ..geometry import pt

    cfg = FAT["fat-unsafe-k1"]
    piv = set(pivot_positions(FatView.of(cfg.robots, 0, cfg.fixed, cfg.k)) or ())

    def fn(s: Any) -> Any:
        me = _me(s, cfg.fixed)
        if me is not None and me in piv:
            return Plan.move([pt(0, -1)], "planted: the pivot leaves")
        return real(s)
    return fn


CONTROLS: dict[str, Callable[[], tuple[bool, str]]] = {}
"""plant name -> the same run with the real algorithm (or the real criterion): it must *not*
report the property violated, else the plant shows nothing (tests/test_proofs_vacuity.py)."""
CONTROLS["no-axis-movetoline-stays"] = lambda: _mtl_exit(False)


def _identity(real: Callable[[Any], Any]) -> Callable[[Any], Any]:
    return real


def _phase_real() -> tuple[bool, str]:
    from ..check.instances import NO_AXIS
    from ..check.no_axis_properties import check_no_axis

    prop = "a phase of Algorithm 4.1 holds"
    r = check_no_axis(NO_AXIS["na-fmult-p11-k1"], "fsync", max_states=10, timeout=300,
                      liveness=False)
    st = r.statuses.get(prop, "absent")
    return st == "violated", f"{prop}: {st}"


def _mirror_run(chapter: int, prop: str, patch: str | None) -> tuple[bool, str]:
    """The mirror-adversary checks of Theorems 4.3.1 (na-thm431-k1, delta = 2) and 6.3.1
    (fat-u4-k1), with ``patch``: ``"unmirrored-stops"`` (a mutated adversary: the two robots of
    a mirror pair may stop at different fractions of their paths, which the proof's setting
    forbids) or ``"always-final"`` (a mutated criterion: every configuration is final); None is
    the unmutated control."""
    from ..check import mirror as mm
    from ..engine.semantics import Event

    def unmirrored(self: Any, mid: Any, i: int, j: int) -> list[tuple]:
        fi = sorted({e.frac for e in self._move_options(mid, i, allow_open=False)})
        fj = sorted({e.frac for e in self._move_options(mid, j, allow_open=False)})
        return [(Event("move", i, frac=a, end=True), Event("move", j, frac=b, end=True))
                for a in fi for b in fj]

    def run() -> Any:
        if chapter == 4:
            from ..check.instances import NO_AXIS
            from ..check.no_axis_properties import check_no_axis

            return check_no_axis(NO_AXIS["na-thm431-k1"], symmetric_adversary=True,
                                 max_states=20, timeout=300, delta=Q(2), liveness=False)
        from ..check.fat_properties import check_fat
        from ..check.instances import FAT

        return check_fat(FAT["fat-u4-k1"], symmetric_adversary=True, max_states=20,
                         timeout=300)

    if patch == "unmirrored-stops":
        with _patched(mm.MirrorAdversary, "_pair_moves", unmirrored):
            r = run()
    elif patch == "always-final":
        with _patched(mm.MirrorAdversary, "is_final", lambda self, s: True):
            r = run()
    else:
        r = run()
    st = r.statuses.get(prop, "absent")
    return st == "violated", f"{prop}: {st} ({r.states} states)"


def _register_chapters_346() -> None:
    from ..geometry import pt

    mc = "bounded-model-check"
    real_add = _add

    def _add_c(check: str, name: str, description: str, run: Callable[[], tuple[bool, str]],
               target: str, control: Callable[[], tuple[bool, str]]) -> None:
        real_add(check, name, description, run, target=target)
        CONTROLS[name] = control
    f3 = _C3_F
    t3 = "termination (every fair run reaches a final configuration)"
    for name, desc, prop, broken in (
            ("one-axis-jump-onto-robot", "the robot at (-1, 1) jumps onto the robot at (2, 1)",
             "no multiplicity point", _jumps(f3, {pt(-1, 1): pt(2, 1)}, "stay")),
            ("one-axis-jump-through-robot", "the robot at (-1, 1) jumps to (5, 1), through the "
             "robot at (2, 1)", "no possible collision", _jumps(f3, {pt(-1, 1): pt(5, 1)},
                                                                "stay")),
            ("one-axis-into-I5", "the robot at (2, 1) jumps to (1, 1), the mirror image of "
             "(-1, 1) (I5, Theorem 3.3.1)", "solvability preserved",
             _jumps(f3, {pt(2, 1): pt(1, 1)}, "stay")),
            ("one-axis-every-robot-stays", "every robot stays (termination, and so the merged "
             "outcome, must fail)", t3, _all_stay)):
        _add_c(mc, name, f"broken AlgorithmOneAxis on {list(_C3)}: {desc}", _plant3(prop, broken),
               f"3: {'termination' if prop == t3 else prop}", _plant3(prop, _identity))
    f4 = _C4_F
    s4 = "solvability preserved (Theorem 4.3.1 never holds)"
    for name, desc, prop, broken in (
            ("no-axis-into-thm-4.3.1", "the robot at (0, -3) jumps to (0, -1), the mirror of "
             "(0, 1) about the line of F (Theorem 4.3.1)", s4,
             _jumps(f4, {pt(0, -3): pt(0, -1)}, "stay")),
            ("no-axis-every-robot-stays", "every robot stays (termination, and so the merged "
             "outcome, must fail)", t3, _all_stay)):
        _add_c(mc, name, f"broken AlgorithmNoAxis on na-sb-p1-k1: {desc}", _plant4(prop, broken),
               f"4: {'termination' if prop == t3 else prop}", _plant4(prop, _identity))
    _add_c(mc, "no-axis-phase-none", "mutated criterion: Algorithm 4.1's phase function answers "
           "'none' everywhere (on na-fmult-p11-k1)", _phase_none,
           "4: a phase of Algorithm 4.1 holds", _phase_real)
    f6 = (pt(-5, 0), pt(5, 0))       # fat-j2-k1: R = (-6, 5), (7, 3)
    fu = (pt(0, 5), pt(0, -5))       # fat-unsafe-k1: R = (-3, 2), (4, 2)
    t6 = "termination (Theorem 6.5.7)"
    for name, key, desc, prop, broken, ms in (
            ("fat-jump-onto-robot", "fat-j2-k1", "the robot at (-6, 5) jumps onto the robot at "
             "(7, 3)", "no multiplicity point", _jumps(f6, {pt(-6, 5): pt(7, 3)}, "stay"), 200),
            ("fat-jump-into-disk", "fat-j2-k1", "the robot at (-6, 5) jumps to (7, 4), one unit "
             "from the disk centred at (7, 3)",
             "no two disks overlap along any swept path (Lemma 6.5.6)",
             _jumps(f6, {pt(-6, 5): pt(7, 4)}, "stay"), 200),
            ("fat-into-U4", "fat-unsafe-k1", "the robot at (4, 2) jumps to (3, 2), the mirror "
             "image of (-3, 2) (U4, Theorem 6.3.1)", "C(t) never in U4 (Lemmas 6.5.1, 6.5.2)",
             _jumps(fu, {pt(4, 2): pt(3, 2)}, "stay"), 200),
            ("fat-every-robot-stays", "fat-j2-k1", "every robot stays (termination, and so the "
             "merged outcome, must fail)", t6, _all_stay, 200),
            ("fat-pivot-never-placed", "fat-unsafe-k1", "every robot stays (the pivot is never "
             "placed)", "pivot placed (Lemma 6.5.4)", _all_stay, 200),
            ("fat-pivot-leaves", "fat-unsafe-k1", "a robot on a pivot position steps one unit "
             "down", "the pivot never moves once placed (Lemma 6.5.4)", _pivot_leaves, 400)):
        _add_c(mc, name, f"broken AlgorithmFatRobot on {key}: {desc}",
               _plant6(key, prop, broken, ms), f"6: {'termination' if prop == t6 else prop}",
               _plant6(key, prop, _identity, ms))
    # the remaining properties of the merged outcomes (Theorems 3.5.10-3.8.3, 4.5.4, 6.5.7)
    from ..configuration import Configuration

    stay = "final configurations stay final"
    fin3 = Configuration(_pts((Q(4, 3), 2), (Q(4, 3), -2)), f3, 1, name="final, rho = 4/3")
    _add_c(mc, "one-axis-leaves-final", "broken AlgorithmOneAxis on the final configuration "
           "(4/3, 2), (4/3, -2) of F = (0, 2), (0, -2): the first robot steps off its circle",
           _plant3(stay, _jumps(f3, {pt(Q(4, 3), 2): pt(Q(8, 3), 2)}, "stay"), fin3),
           f"3: {stay}", _plant3(stay, _identity, fin3))
    fin4 = Configuration(_pts((-4, Q(8, 3)), (4, Q(8, 3))), f4, 1, name="final, rho = 8/3")
    _add_c(mc, "no-axis-leaves-final", "broken AlgorithmNoAxis on the final configuration "
           "(-4, 8/3), (4, 8/3) of F = (-4, 0), (4, 0): the first robot steps off its circle",
           _plant4(stay, _jumps(f4, {pt(-4, Q(8, 3)): pt(-4, 6)}, "stay"), config=fin4),
           f"4: {stay}", _plant4(stay, _identity, config=fin4))
    fin6 = Configuration(_pts((-5, 1), (5, 1)), f6, 1, name="final, rho = 1")
    _add_c(mc, "fat-leaves-final", "broken AlgorithmFatRobot on the final configuration "
           "(-5, 1), (5, 1) of F = (-5, 0), (5, 0): the first robot steps off its circle",
           _plant6("", stay, _jumps(f6, {pt(-5, 1): pt(-5, 3)}, "stay"), config=fin6),
           f"6: {stay}", _plant6("", stay, _identity, config=fin6))
    for name, desc, prop, broken in (
            ("no-axis-jump-onto-robot", "the robot at (0, 1) jumps onto the robot at (0, -3)",
             "no multiplicity point", _jumps(f4, {pt(0, 1): pt(0, -3)}, "stay")),
            ("no-axis-jump-through-robot", "the robot at (0, 1) jumps to (0, -5), through the "
             "robot at (0, -3)", "no possible collision", _jumps(f4, {pt(0, 1): pt(0, -5)},
                                                                 "stay")),
            ("no-axis-into-symmetric", "the robot at (0, -3) jumps to (0, -1), the mirror of "
             "(0, 1) about the line of F (the model's own criterion)", "solvability preserved",
             _jumps(f4, {pt(0, -3): pt(0, -1)}, "stay")),
            ("no-axis-frame-dependent", "every robot steps (1, 0) in its own frame (not "
             "invariant under rotation, reflection, scale)",
             "plans are frame-invariant (rotation, reflection, scale)", _local_step)):
        _add_c(mc, name, f"broken AlgorithmNoAxis on na-sb-p1-k1: {desc}", _plant4(prop, broken),
               f"4: {prop}", _plant4(prop, _identity))

    # the mirror adversaries of Theorems 4.3.1 and 6.3.1 (their negative controls)
    sym, nofin = "configuration stays symmetric about the axis", "no final configuration is reached"
    _add_c(mc, "mirror-unmirrored-stops", "mutated adversary of Theorem 4.3.1 on na-thm431-k1 "
           "(delta = 2): the robots of a mirror pair may stop at different fractions of their "
           "paths", lambda: _mirror_run(4, sym, "unmirrored-stops"), f"4: {sym}",
           lambda: _mirror_run(4, sym, None))
    _add_c(mc, "mirror-always-final-4", "mutated criterion on na-thm431-k1 under the mirror "
           "adversary (delta = 2): every configuration is final", lambda: _mirror_run(
               4, nofin, "always-final"), f"4: {nofin}", lambda: _mirror_run(4, nofin, None))
    _add_c(mc, "mirror-always-final-6", "mutated criterion on fat-u4-k1 under the mirror "
           "adversary of Theorem 6.3.1: every configuration is final", lambda: _mirror_run(
               6, nofin, "always-final"), f"6: {nofin}", lambda: _mirror_run(6, nofin, None))


_register_chapters_346()


def _register_chapter5() -> None:
    from ..check.opaque_properties import measure_property_name as mp

    mc = "bounded-model-check"
    for prop in ("C(t) never in U1", "solvability preserved"):
        _add(mc, f"opaque-1-into-U1[{prop}]", "broken OpaqueAlgorithm1 on o1-fmult-k1: the robot "
             "at (-4, -2) jumps to (1, -3), the mirror of (1, 3) about the line of F (U1)",
             _planted5_u1(prop), prop)
    for key, alg, phase, rd in (("o1-fasym-outside", "opaque-1", "Phase1", ()),
                                # Phase2 (issue 14): under the repair readings the real
                                # algorithm reaches M21(a) rounds on o1-fasym-outside with no
                                # Z_2 violation (101 states); the default readings violate Z_2
                                # unplanted (a finding), so the plant runs under repair
                                ("o1-fasym-outside", "opaque-1", "Phase2", CH5_REPAIR),
                                ("o1-fmult-k1", "opaque-1", "Phase3", ()),
                                ("o2-interior", "opaque-2", "PHASE1", ()),
                                ("o2-one-inside", "opaque-2", "PHASE2", ()),
                                ("o2-k2", "opaque-2", "PHASE3",
                                 CH5_REPAIR + ("opaque2.counts=assume-seen",)),
                                # PHASE4 / PHASE5 (issue 14): every robot Red on C with p = 1;
                                # the unmutated run meets script M41 at t = 0 and script M5
                                # later (208 states, no violation of Z_6 or V_i); the PHASE5
                                # plant is caught at state 96 (FSYNC, BFS: deterministic)
                                ("o2-phase4-red", "opaque-2", "PHASE4",
                                 CH5_REPAIR + ("opaque2.counts=assume-seen",)),
                                ("o2-phase4-red", "opaque-2", "PHASE5",
                                 CH5_REPAIR + ("opaque2.counts=assume-seen",))):
        _add(mc, f"{alg}-{phase}-reversed", f"broken {alg} on {key}: every move of {phase} goes "
             "away from its destination (its measure must not decrease)",
             _planted5_measure(key, alg, phase, rd, 150 if phase == "PHASE5" else 40),
             mp(alg, phase))
    _add(mc, "opaque-2-hull-shrinks", "broken OpaqueAlgorithm2 on o2-interior: the vertex "
         "(0, 30) drops to (0, -10), leaving the fixed point (0, 10) outside H(t)", _planted5_hull,
         "fixed points once inside H(t) stay inside")
    _add(mc, "opaque-2-red-without-switch", "broken OpaqueAlgorithm2 on o2-interior: every robot "
         "turns Red without the colour switch", _planted5_colour,
         "colour changes only Blue -> Red at the colour switch")
    _add(mc, "opaque-1-final-from-U1", "broken (cheating) algorithm on o1-u1-k1: the robots go "
         "straight to a final configuration (Theorem 5.3.1's check must fail)", _planted5_final,
         "final configuration reached")
    _add(mc, "opaque-1-every-robot-stays", "broken OpaqueAlgorithm1 on o1-fasym-outside: every "
         "robot stays (termination, the merged outcome, must fail)", _planted5_merged, MERGED)


_register_chapter5()


# -- Lemma 5.4.7's whole Z_4 under each reading of g (opaque2.z4-g; issue 14, branch opaque) --

def _planted5_z4(key: str, g: str) -> Callable[[], tuple[bool, str]]:
    """Script M2 reversed on ``key`` (2 states, past the first violation): the whole measure
    ``Z_4 = (N_5, g)`` under ``opaque2.z4-g=g`` must not decrease."""
    from ..check.opaque_properties import z4_property_name

    def run() -> tuple[bool, str]:
        return _status5(key, _reversed_in("opaque-2", "PHASE2"), z4_property_name(g),
                        max_states=2, stop_on_first=False)
    return run


def _control5_z4(key: str, g: str) -> Callable[[], tuple[bool, str]]:
    """The unmutated OpaqueAlgorithm2 on the plant's instance and budget."""
    from ..check.opaque_properties import z4_property_name

    def run() -> tuple[bool, str]:
        return _status5(key, None, z4_property_name(g), max_states=2, stop_on_first=False)
    return run


def _register_chapter5_z4() -> None:
    from ..check.opaque_properties import z4_property_name

    # g = d(f_j, p) (the proof): on o2-m2-foot the reversed top vertices move down and in, N_5
    # stays 1 and the distance of (0, 224) to the top side grows; the real script M2 lowers it
    # (200 -> 40, rigid; CONTROLS below). g = d(r_i, p) (the definition): the real algorithm
    # already violates it on every script M2 instance run (o2-m2-foot, o2-one-inside: a
    # finding, docs/interpretations.md 5.4.3), so it has no control; its plant is caught by
    # N_5 growing (o2-one-inside: the reversed move loses the fixed point (0, 10))
    _add("bounded-model-check", "opaque-2-PHASE2-reversed[g: proof]",
         "broken OpaqueAlgorithm2 on o2-m2-foot: every script M2 move goes away from its "
         "destination (Z_4 with g = d(f_j, p) must not decrease)", _planted5_z4("o2-m2-foot",
                                                                               "proof"),
         z4_property_name("proof"))
    _add("bounded-model-check", "opaque-2-PHASE2-reversed[g: definition]",
         "broken OpaqueAlgorithm2 on o2-one-inside: every script M2 move goes away from its "
         "destination (N_5 grows: Z_4 with g = d(r_i, p) must not decrease)",
         _planted5_z4("o2-one-inside", "definition"), z4_property_name("definition"))
    CONTROLS["opaque-2-PHASE2-reversed[g: proof]"] = _control5_z4("o2-m2-foot", "proof")


_register_chapter5_z4()


# -- Table 5.2 under each reading of opaque.table52-phase (def-5.3.3.1-phases; branch opaque) ----

def _table52_run(prop: str, mutated: bool) -> Callable[[], tuple[bool, str]]:
    """OpaqueAlgorithm1 on o1-fasym-outside under the repair readings, rigid moves (delta =
    1000: 10 states, Phase1 -> Phase2 -> Phase3 -> final, every round inside Table 5.2), with
    Table 5.2 mutated (``Phase2`` may only turn into ``Phase3``: the M21 rounds that stay in
    Phase2 must be caught) or as printed (the control)."""
    def run() -> tuple[bool, str]:
        import kverify.algorithms.opaque_algorithm_1 as alg

        table = dict(alg.TABLE_5_2, Phase2=("Phase3",)) if mutated else alg.TABLE_5_2
        with _patched(alg, "TABLE_5_2", table):
            return _status5("o1-fasym-outside", None, prop, readings=CH5_REPAIR,
                            max_states=40, stop_on_first=False, phase_tables=True,
                            delta=1000)
    return run


def _register_chapter5_table52() -> None:
    from ..check.opaque_properties import TABLE52_READINGS, table52_property_name

    for rd in TABLE52_READINGS:
        prop = table52_property_name(rd)
        name = f"opaque-1-table-5.2-phase2-must-leave[{rd}]"
        _add("bounded-model-check", name, "mutated Table 5.2: Phase2 may only turn into "
             "Phase3 (an M21 round that stays in Phase2 must be caught; o1-fasym-outside, "
             f"repair readings, rigid; opaque.table52-phase={rd})", _table52_run(prop, True),
             prop)
        CONTROLS[name] = _table52_run(prop, False)


_register_chapter5_table52()


# -- Section 5.3.3.1's phases cover every configuration (def-5.3.3.1-phases; branch opaque) ----

def _some_phase_run(mutated: bool) -> Callable[[], tuple[bool, str]]:
    """OpaqueAlgorithm1 on o1-fasym-outside under the repair readings, rigid moves (10 states,
    Phase1 -> Phase2 -> Phase3 -> final), with the global observer's phases mutated so that
    Phase2's condition never holds (the configurations in Phase2 alone are then in no phase and
    must be caught; the robots' own decisions are unchanged), or as printed (the control)."""
    def run() -> tuple[bool, str]:
        import kverify.algorithms.opaque_algorithm_1 as alg
        from ..check.opaque_properties import SOME_PHASE

        real = alg.phases_holding
        fake = (lambda v: tuple(p for p in real(v) if p != "Phase2")) if mutated else real
        with _patched(alg, "phases_holding", fake):
            return _status5("o1-fasym-outside", None, SOME_PHASE, readings=CH5_REPAIR,
                            max_states=40, stop_on_first=False, phase_tables=True,
                            delta=1000)
    return run


def _register_chapter5_some_phase() -> None:
    from ..check.opaque_properties import SOME_PHASE

    name = "opaque-1-phase2-condition-dropped[some phase]"
    _add("bounded-model-check", name, "mutated Section 5.3.3.1: Phase2's condition never holds "
         "for the global observer (a configuration in Phase2 alone is in no phase and must be "
         "caught; o1-fasym-outside, repair readings, rigid)", _some_phase_run(True), SOME_PHASE)
    CONTROLS[name] = _some_phase_run(False)


_register_chapter5_some_phase()

UNPLANTABLE: dict[str, str] = {
    "C(t) never in U1 u U2": (
        "no planted violation can exist: the property is checked only when C(0) is outside "
        "U1 u U2, and for n = km this needs k even, or k and m odd (Lemma 5.4.4's parity: k odd, "
        "|F| even and L' nonempty put C(0) in U1 u U2); then U1 needs an even n with no robot on "
        "L, or k odd (impossible), and U2 an even |F n L| on every L of L', which |F n L| = |F| "
        "(mod 2) forbids: the check cannot fail, so it cannot verify"),
}
"""Chapter 5 properties for which no planted violation exists, and why (a check that cannot
fail carries no weight)."""

NOT_YET_PLANTED: dict[str, str] = {}
"""Chapter 5 properties without a planted violation yet, and why: the claims that read them get
no weight (:func:`planted_for`) until one is added."""

# checks that share a planted violation with another of the same machinery
_SAME = {"simulate-surplus": "simulate-one-axis", "simulate-slack": "simulate-one-axis",
         "simulate-kepf": "simulate-one-axis",
         "obstruction-no-axis": "obstruction-one-axis",
         "obstruction-opaque-complete": "obstruction-one-axis",
         "obstruction-fat-one-axis": "obstruction-one-axis",
         "obstruction-even-k": "obstruction-one-axis", "obstruction-odd-m": "obstruction-one-axis"}


_MERGED_346 = {
    3: ("no multiplicity point", "no possible collision", "solvability preserved",
        "final configurations stay final", "termination"),
    4: ("no multiplicity point", "no possible collision", "solvability preserved",
        "solvability preserved (Theorem 4.3.1 never holds)",
        "plans are frame-invariant (rotation, reflection, scale)",
        "final configurations stay final", "termination"),
    6: ("no multiplicity point", "no two disks overlap along any swept path (Lemma 6.5.6)",
        "C(t) never in U4 (Lemmas 6.5.1, 6.5.2)", "the pivot never moves once placed (Lemma 6.5.4)",
        "pivot placed (Lemma 6.5.4)",
        "CircleFormation moves follow the decision tables (Figures 6.6, 6.7)",
        "CircleFormation cases change along the flowcharts (Figures 6.6, 6.7)",
        "saturated circles keep their robots", "final configurations stay final", "termination"),
}
"""The properties a merged outcome reads (termination and every safety property of the
chapter's checker; kverify.check.robots, no_axis_properties, fat_properties)."""

NOT_YET_PLANTED_346: dict[str, str] = {}
"""Targets of the Chapter 3, 4, 6 model checks without a planted violation, and why."""


def _chapter(claim: str) -> int | None:
    import re

    hit = re.match(r"[a-z]+-(\d)", claim)
    return int(hit.group(1)) if hit else None


def _model_targets(claim: str, check: str = "bounded-model-check") -> list[str] | None:
    """The audit targets of a Chapter 3, 4 or 6 claim's model check ``check``
    (``"<chapter>: <property>"``), None for another chapter. A Chapter 4 check whose family
    reads properties of its own (:func:`kverify.proofs.chapter4.check_properties`) is audited
    on those."""
    ch = _chapter(claim)
    table: dict = {}
    if ch == 3:
        from .modelcheck import CLAIM_PROPERTIES as table
    elif ch == 4:
        from .chapter4 import CLAIM_PROPERTIES as table
    elif ch == 6:
        from .chapter6 import CLAIM_PROPERTIES_6 as table
    else:
        return None
    names = table.get(claim, (None, ()))[1]
    if ch == 4 and claim in table:
        from .chapter4 import check_properties

        names = check_properties(claim, check)
    if ch == 6 and "[" in check:
        # a progress lemma's extra check reads its own property (chapter6.PROGRESS_CHECKS_6)
        from .chapter6 import PROGRESS_CHECKS_6

        tag = check.split("[", 1)[1].rstrip("]").split(": ", 1)[-1]
        own = [prop for t, _, prop, _ in PROGRESS_CHECKS_6.get(claim, ()) if t == tag]
        if own:
            names = tuple(own)
    if claim == "lem-3.5.1":
        names = ()           # the agreement family: the merged outcome of its runs
    if not names or tuple(names) == ("*",):
        names = _MERGED_346[ch]
    return [f"{ch}: {'termination' if n.startswith('termination') else n}" for n in names]


def uncovered(claim: str, check: str) -> list[str]:
    """What the check ``check`` of ``claim`` reads without a planted violation: for an
    implementation cross-check the claim itself, for a model check of Chapter 3, 4 or 6 each
    property (``"<chapter>: <property>"``, see :func:`audit`); empty otherwise (Chapter 5's
    model checks name their properties in their evidence, :func:`planted_for`).

    >>> uncovered("def-3.2-rank", "implementation-cross-check"), uncovered("x", "grid-scan")
    ([], [])
    >>> uncovered("thm-4.3.1", "bounded-model-check")   # its mirror plants (mutated adversary)
    []
    """
    base = check.split("[", 1)[0]
    plants = [p for ps in PLANTED.values() for p in ps]
    if base == "implementation-cross-check":
        return [] if any(p.target == claim for p in PLANTED.get(base, [])) else [claim]
    if base == "bounded-model-check" and _chapter(claim) in (3, 4, 6):
        return [t for t in _model_targets(claim, check) or [] if not any(p.target == t
                                                                   for p in plants)]
    return []


def audit() -> list[dict]:
    """Every registered check (:func:`kverify.proofs.checks.registry`) with the planted
    violations that cover it and what lacks one.

    A row per (claim, check): ``targets`` -- what a plant must hit: the check itself (symbolic,
    exhaustive, hypothesis, example checks share their machinery per check name), the claim
    (implementation cross-checks: one plant per claim's implementation), each property read
    (model checks: ``"<chapter>: <property>"`` for Chapters 3, 4 and 6; Chapter 5's properties
    by name, its plants and reasons are :func:`_register_chapter5`'s, :data:`UNPLANTABLE`,
    :data:`NOT_YET_PLANTED`); ``covered`` -- the plants; ``missing`` -- targets without one;
    ``reasons`` -- why, where recorded.
    """
    from .checks import registry

    plants = [p for ps in PLANTED.values() for p in ps]
    rows = []
    for claim, checks in sorted(registry().items()):
        for c in checks:
            base = c.name.split("[", 1)[0]
            if base == "implementation-cross-check":
                targets = [claim]
                cov = {claim: [p.name for p in PLANTED.get(base, []) if p.target == claim]}
            elif base == "bounded-model-check" and _chapter(claim) == 5:
                from .chapter5 import CHAPTER5_CLAIMS

                targets = list(CHAPTER5_CLAIMS.get(claim, (None, (), None))[1] or (MERGED,))
                cov = {t: [p.name for p in plants if p.property == t] for t in targets}
            elif base == "bounded-model-check":
                targets = _model_targets(claim, c.name) or []
                cov = {t: [p.name for p in plants if p.target == t] for t in targets}
            else:
                targets = [base]
                cov = {base: [p.name for p in planted_for(base)]}
            missing = [t for t in targets if not cov[t]]
            reasons = {t: (NOT_YET_PLANTED_346.get(t) or UNPLANTABLE.get(t)
                           or NOT_YET_PLANTED.get(t)) for t in missing}
            rows.append({"claim": claim, "check": c.name, "method": c.method,
                         "targets": targets, "covered": cov, "missing": missing,
                         "reasons": {t: r for t, r in reasons.items() if r}})
    return rows


def planted_for(check: str, properties: list[str] | None = None) -> list[Planted]:
    """The planted violations registered for the check ``check`` (its ``[...]`` tag ignored;
    ``bounded-model-check[...]`` runs share the model checker's).

    With ``properties`` (the properties a piece of evidence reads, e.g. a Chapter 5 model
    check's ``properties``), only plants of those properties count, and every one of them must
    have one: else the result is empty (the check gets no weight).

    Examples
    --------
    >>> [p.name for p in planted_for("bounded-model-check", ["C(t) never in U1"])]
    ['opaque-1-into-U1[C(t) never in U1]']
    >>> planted_for("bounded-model-check", ["C(t) never in U1", "C(t) never in U1 u U2"])
    []
    """
    base = check.split("[", 1)[0]
    plants = PLANTED.get(base) or PLANTED.get(_SAME.get(base, ""), [])
    if properties is None:
        return plants
    mine = [p for p in plants if p.property in properties]
    if not properties or any(not any(p.property == q for p in mine) for q in properties):
        return []
    return mine


def run_planted(names: list[str] | None = None) -> list[dict]:
    """Run the planted violations (all, or those named) and report which were caught."""
    out = []
    for plist in PLANTED.values():
        for p in plist:
            if names and p.name not in names:
                continue
            try:
                caught, detail = p.run()
            except Exception as e:  # noqa: BLE001 - a crash is not a catch
                caught, detail = False, f"{type(e).__name__}: {e}"
            out.append({"check": p.check, "planted": p.name, "description": p.description,
                        "caught": caught, "detail": detail})
    return out


# -- Chapter 4, tenth session: Definition 4.4.7 ------------------------------------------------
def _wedge_only(real: Any) -> Callable[..., Any]:
    """``Area(W_i)`` read as the closed wedge ``W_i`` (the slices up to ``M_1``, ``M_2`` and
    the fixed point at ``F_c`` left out)."""
    def fake(sc: Any, ws: Any, i: int) -> Any:
        from ..algorithms.no_axis.move_to_line import fixed_in_w2, in_w2
        from ..numbers import sign
        from ..geometry import cross, dot, norm2

        w = ws[i]
        on_b = [j for j, f in enumerate(sc.c.fixed) if sign(norm2(f - sc.fc)) != 0 and any(
            sign(cross(b, f - sc.fc)) == 0 and sign(dot(b, f - sc.fc)) > 0
            for b in (w.start, w.end))]
        return (sorted(set(fixed_in_w2(sc, w)) | set(on_b)),
                [r for r, p in enumerate(sc.c.robots) if in_w2(w, p)])
    return fake


def _centre_never(real: Any) -> Callable[..., Any]:
    """The fixed point at ``F_c`` left out of every ``Area(W_i)`` whatever ``no-axis.area-Fc``
    says (kverify's code before the reading)."""
    def fake(sc: Any, ws: Any, i: int) -> Any:
        from ..numbers import sign
        from ..geometry import norm2

        fixed, robots = real(sc, ws, i)
        return [j for j in fixed if sign(norm2(sc.c.fixed[j] - sc.fc)) != 0], robots
    return fake


_DEF_PLANTS_447 = (
    ("def-4.4.7", "kverify.algorithms.no_axis.move_to_line", "_area_members", _wedge_only,
     "Definition 4.4.7 read on the closed wedge W_i instead of Area(W_i)", "area-is-wedge"),
    ("def-4.4.7", "kverify.algorithms.no_axis.move_to_line", "_area_members", _centre_never,
     "the fixed point at F_c in no Area(W_i), whatever no-axis.area-Fc says", "centre-never"),
)
"""Definition 4.4.7: the implementation its cross-check compares, broken (two ways)."""
for _claim, _mod, _attr, _fake, _what, _tag in _DEF_PLANTS_447:
    _add("implementation-cross-check", f"{_claim}-broken-{_tag}", f"broken implementation: {_what}",
         _crosscheck_claim(_claim, _mod, _attr, _fake, 40, scans="crosscheck_defs",
                           evidence="evidence_defs"), target=_claim)   # 40 items: the centred


_add("implementation-cross-check", "def-4.4.8-broken", "broken implementation: MovetoLine keeps "
     "only the first destination line when Definition 4.4.8 ties (M_2 never chosen with M_1)",
     _crosscheck_claim("def-4.4.8", "kverify.algorithms.no_axis.move_to_line",
                       "destination_lines",
                       lambda real: (lambda sc, ws, i, chirality: real(sc, ws, i, chirality)[:1]),
                       scans="crosscheck_defs", evidence="evidence_defs"), target="def-4.4.8")


def _n1_all_area(real: Any) -> Callable[..., Any]:
    """Definition 4.4.14's ``N_1`` counting every robot of ``Area(W_i)`` (surplus or not)."""
    def fake(sc: Any, ws: Any, i: int) -> Any:
        from ..algorithms.no_axis.move_to_line import area_members

        return len(area_members(sc, ws, i)[1]), real(sc, ws, i)[1]
    return fake


_add("implementation-cross-check", "def-4.4.14-broken", "broken implementation: N_1 of V_i "
     "counts every robot of Area(W_i), not its surplus robots",
     _crosscheck_claim("def-4.4.14", "kverify.algorithms.no_axis.algorithm_no_axis",
                       "movetoline_progress_key", _n1_all_area, 120, scans="crosscheck_defs",
                       evidence="evidence_defs"), target="def-4.4.14")


# -- house: Definition 6.2.1's reading fat.pivot-intersection (docs/interpretations.md 6.2) ------
def _pivot_side_ignored(real: Callable[[Any], Any]) -> Callable[[Any], Any]:
    """``pivot_positions`` on a view stripped of its readings: always the upper points."""
    from ..algorithms.fat.view import FatView

    return lambda v: real(FatView.of(v.R, v.me, v.F, v.k))


_add("implementation-cross-check", "def-6.2.1-side-ignored", "broken implementation: the pivot "
     "positions ignore fat.pivot-intersection (always the upper points)",
     _crosscheck_claim("def-6.2.1", "kverify.algorithms.fat.pivot_selection", "pivot_positions",
                       _pivot_side_ignored, scans="crosscheck_defs", evidence="evidence_defs"),
     target="def-6.2.1")


# -- house: Subprocedure 3.1's cross-check (kverify.proofs.crosscheck_move) ------------------------
_add("implementation-cross-check", "def-3.4.4-move-no-cut", "broken implementation: "
     "MovetoDestination never sees a saturated circle cut (line 43 replaced by line 25)",
     _crosscheck_claim("def-3.4.4-move", "kverify.algorithms.movetodest", "first_saturated_cut",
                       lambda real: (lambda t: None), scans="crosscheck_defs",
                       evidence="evidence_defs"), target="def-3.4.4-move")


_add("implementation-cross-check", "def-6.4.4-algo-broken-min-rank", "broken implementation: "
     "Algorithm 6.1's target is the unsaturated fixed point of minimum rank",
     _crosscheck_claim("def-6.4.4-algo", "kverify.algorithms.fat.algorithm_fat_robot",
                       "select_target",
                       lambda real: (lambda v, among=None: _min_rank_target(v, among)),
                       scans="crosscheck_defs", evidence="evidence_defs"),
     target="def-6.4.4-algo")


def _min_rank_target(v: Any, among: Any = None) -> list[int]:
    """``select_target`` with the order reversed (the minimum rank)."""
    from ..algorithms.fat.view import best, cmp_rank

    cands = [j for j in v.unsaturated if among is None or j in among]
    return best(cands, lambda a, b: -cmp_rank(v, v.F[a], v.F[b]))


# -- Chapter 4, eleventh session: Table 4.2 (def-4.4.2.1-phases) -------------------------------
def _table_42_c3_m5() -> tuple[bool, str]:
    """A mutated Table 4.2: row c_3 gives m_5 instead of m_6 (na-p5-mtl-k1's candidate, in
    c_3, moves by m_6 towards x: caught when the property is violated)."""
    import kverify.algorithms.no_axis.move_to_line as mtl

    table = dict(mtl.TABLE_4_2)
    table[("P4", "c3")] = ("m5", table[("P4", "c3")][1])
    table[("P5", "c3")] = ("m5", table[("P5", "c3")][1])
    return _no_axis_mutant("na-p5-mtl-k1", mtl, {"TABLE_4_2": table},
                           "Table 4.2 (MovetoLine transitions)")


def _mtl_farthest_candidate() -> tuple[bool, str]:
    """A broken MovetoLine: the candidate is the surplus robot *farthest* from the destination
    line (Section 4.4.2.2 says closest), on na-p4-m4-k1 (FSYNC, delta = 1, 12 states)."""
    import kverify.algorithms.no_axis.move_to_line as mtl
    from ..check.instances import NO_AXIS
    from ..check.no_axis_properties import T42_PROPERTY, check_no_axis
    from ..geometry import norm2
    from ..numbers import Q, sign

    def far(sc: Any, pool: Any, d: Any) -> list:
        dist = {i: norm2(sc.c.robots[i] - mtl.foot(sc, sc.c.robots[i], d)) for i in pool}
        return [i for i in pool if all(sign(dist[i] - dist[j]) >= 0 for j in pool)]
    with _patched(mtl, "candidates", far):
        r = check_no_axis(NO_AXIS["na-p4-m4-k1"], "fsync", delta=Q(1), max_states=12,
                          timeout=600, liveness=False)
    st = r.statuses.get(T42_PROPERTY)
    return st == "violated", f"na-p4-m4-k1 (delta = 1): {T42_PROPERTY}: {st}"


_add("bounded-model-check", "no-axis-table-4.2-c3-m5", "mutated Table 4.2: row c_3 gives m_5 "
     "(the c_3 move of na-p5-mtl-k1 by m_6 must be caught)", _table_42_c3_m5,
     target="4: Table 4.2 (MovetoLine transitions)")
_add("bounded-model-check", "no-axis-movetoline-farthest-candidate", "broken MovetoLine: the "
     "candidate is the surplus robot farthest from its destination line (Section 4.4.2.2: "
     "closest)", _mtl_farthest_candidate, target="4: Table 4.2 (MovetoLine transitions)")


# -- Chapter 4, eleventh session: Definition 4.4.10 ---------------------------------------------
def _g_to_destination(real: Any) -> Callable[..., Any]:
    """``g_i`` measured to the destination ``q_i`` instead of ``p_1 = Ray(r_i, q_i) ∩ L``."""
    def fake(sc: Any, r: Any, dest: Any, d: Any, miss: Any = None) -> Any:
        from ..geometry import norm2

        return norm2(dest - r)
    return fake


def _n1_every_member(real: Any) -> Callable[..., Any]:
    """``N_1`` counting every robot of the wedge (surplus or not)."""
    return lambda sc, members, reading="surplus-robots": len(members)


for _mod, _attr, _fake, _what, _tag in (
        ("kverify.check.no_axis_properties", "g_of", _g_to_destination,
         "g_i measured to the destination q_i, not to p_1 on L", "g-to-destination"),
        ("kverify.algorithms.no_axis.move_to_line", "n1_count", _n1_every_member,
         "N_1 counts every robot of the wedge", "n1-every-member")):
    _add("implementation-cross-check", f"def-4.4.10-broken-{_tag}",
         f"broken implementation: {_what}",
         _crosscheck_claim("def-4.4.10", _mod, _attr, _fake, 800, scans="crosscheck_defs",
                           evidence="evidence_defs"), target="def-4.4.10")


# -- Chapter 4, eleventh session: Definition 4.4.15 ---------------------------------------------
def _wedge_key_no_deficit(real: Any) -> Callable[..., Any]:
    """Definition 4.4.15's key with the deficit D_f left out (always 0)."""
    def fake(sc: Any, fixed_idx: Any, robot_idx: Any, w: Any) -> Any:
        fv, _deficit, d = real(sc, fixed_idx, robot_idx, w)
        return fv, 0, d
    return fake


_add("implementation-cross-check", "def-4.4.15-broken-no-deficit", "broken implementation: the "
     "wedge key of Definition 4.4.15 without D_f (condition (ii) dropped)",
     _crosscheck_claim("def-4.4.15", "kverify.algorithms.no_axis.algorithm_no_axis",
                       "wedge_progress_key", _wedge_key_no_deficit, 400,
                       scans="crosscheck_defs", evidence="evidence_defs"), target="def-4.4.15")


# -- Chapter 4, eleventh session: Sections 4.4.2.1-4.4.2.2 ---------------------------------------
_add("implementation-cross-check", "def-4.4.2.1-phases-broken-p4", "broken implementation: P4 "
     "never holds (FCHIR configurations with a surplus wedge must be caught)",
     _crosscheck_claim("def-4.4.2.1-phases", "kverify.algorithms.no_axis.move_to_line", "p4",
                       lambda real: (lambda sc: False), 2209, scans="crosscheck_defs",
                       evidence="evidence_defs"), target="def-4.4.2.1-phases")


# -- Chapter 4, twelfth session: Definition 4.4.15 on P10's wedges ------------------------------
def _boundary_start_only(real: Any) -> Callable[..., Any]:
    """``B_{i-1} u B_i`` of a wedge of W_2 without ``B_i`` (the fixed points on the wedge's end
    half-line dropped)."""
    from ..geometry import cross, dot
    from ..numbers import sign

    def on_end(sc: Any, w: Any, j: int) -> bool:
        v = sc.c.fixed[j] - w.apex
        return sign(cross(w.end, v)) == 0 and sign(dot(w.end, v)) > 0

    return lambda sc, w: [j for j in real(sc, w) if not on_end(sc, w, j)]


_add("implementation-cross-check", "def-4.4.15-broken-p10-one-boundary", "broken "
     "implementation: P10's B_{i-1} u B_i without B_i (Algorithm 4.1 lines 24-25 see one "
     "boundary of the wedge)",
     _crosscheck_claim("def-4.4.15", "kverify.algorithms.no_axis.algorithm_no_axis",
                       "boundary_fixed", _boundary_start_only, 300,
                       scans="crosscheck_defs", evidence="evidence_defs"), target="def-4.4.15")
_add("implementation-cross-check", "def-4.4.15-broken-two-targets-no-progress", "broken "
     "implementation: Definition 4.4.15 with two targets takes the smaller key whatever "
     "Definition 3.4.1's progress of the half-planes (the eleventh session's version)",
     _crosscheck_claim("def-4.4.15", "kverify.algorithms.no_axis.algorithm_no_axis",
                       "more_progress", _const(0), 1600,
                       scans="crosscheck_defs", evidence="evidence_defs"), target="def-4.4.15")


# -- Chapter 4, twelfth session: no-axis.A1-members=circle (Theorem 4.5.4) ----------------------
def _a1_members_run(broken: bool) -> tuple[bool, str]:
    """``no-axis.A1-members=circle`` on the P8-deadlock class fchir3x3-rho-a-n4k1-c527 (FSYNC,
    delta = 8, 3 states when it holds), with the reading ignored (``broken``: A1's wedge
    sub-configuration by position again) or not: (termination violated, detail)."""
    import kverify.algorithms.no_axis.algorithm_no_axis as alg
    from ..check.no_axis_properties import check_no_axis
    from ..numbers import Q
    from ..readings import Readings
    from .chapter4 import fchir_rho_classes

    c = dict(fchir_rho_classes(4, 1))["fchir3x3-rho-a-n4k1-c527"]
    t = "termination (every fair run reaches a final configuration)"
    real = alg.a1_robots
    with _patched(alg, "a1_robots", (lambda sc, fx, rb, every: list(rb)) if broken else real):
        r = check_no_axis(c, "fsync", delta=Q(8), max_states=50, timeout=600,
                          readings=Readings((("no-axis.A1-members", "circle"),)))
    st = r.statuses.get(t)
    return st == "violated", (f"fchir3x3-rho-a-n4k1-c527 (A1-members=circle"
                              f"{' ignored' if broken else ''}): {t}: {st}")


CONTROLS["no-axis-a1-members-circle-ignored"] = lambda: _a1_members_run(False)


_add("bounded-model-check", "no-axis-a1-members-circle-ignored", "broken reading: "
     "no-axis.A1-members=circle counts A1's robots by position (the P8 deadlock of "
     "fchir3x3-rho-a-n4k1-c527 must be caught by termination)", lambda: _a1_members_run(True),
     target="4: termination")


# -- Chapter 6, Lemmas 6.5.3 and 6.5.5: progress of first and second kind (branch fat) ---------
def _reversed_moves(marker: str) -> Callable[[Callable[[Any], Any]], Callable[[Any], Any]]:
    """A broken AlgorithmFatRobot: every plan whose reason contains ``marker`` moves by the
    opposite vectors (away from its destination; the frames are isometries of the shared unit,
    so the reversal is the same move in every frame)."""
    def broken(real: Callable[[Any], Any]) -> Callable[[Any], Any]:
        from ..algorithms.base import Plan

        def fn(s: Any) -> Any:
            plan = real(s)
            if marker not in plan.reason or plan.is_stay():
                return plan
            return Plan.move([-c.dest for c in plan.choices], "planted: reversed " + plan.reason)
        return fn
    return broken


def _stays_in(marker: str) -> Callable[[Callable[[Any], Any]], Callable[[Any], Any]]:
    """A broken AlgorithmFatRobot: every plan whose reason contains ``marker`` stays."""
    def broken(real: Callable[[Any], Any]) -> Callable[[Any], Any]:
        from ..algorithms.base import Plan

        def fn(s: Any) -> Any:
            plan = real(s)
            return Plan.stay("planted: stays instead of " + plan.reason) \
                if marker in plan.reason else plan
        return fn
    return broken


def _plant6p(key: str, prop: str, broken: Any, max_states: int = 400
             ) -> Callable[[], tuple[bool, str]]:
    """:func:`_plant6` with the progress properties of Lemmas 6.5.3, 6.5.5 on."""
    def run() -> tuple[bool, str]:
        from ..check.fat_properties import check_fat
        from ..check.instances import FAT

        return _status_of(lambda: check_fat(FAT[key], "fsync", delta=Q(1),
                                            max_states=max_states, timeout=300,
                                            compare=False, progress=True), prop, broken)
    return run


def _register_fat_progress() -> None:
    from ..check.fat_properties import (PROPOSAL_655, first_kind_name, second_kind_name)

    _add("bounded-model-check", "fat-downward-stays[fixed]", "broken AlgorithmFatRobot on "
         "fat-j1-chain-k1: every DownwardMovement move stays (a reversed one would land on "
         "another robot)", _plant6p("fat-j1-chain-k1", first_kind_name("fixed"),
                                   _stays_in("DownwardMovement"), 400),
         target=f"6: {first_kind_name('fixed')}")
    CONTROLS["fat-downward-stays[fixed]"] = _plant6p("fat-j1-chain-k1", first_kind_name("fixed"),
                                                    _identity, 400)
    for name, key, marker, prop in (
            ("fat-circleformation-reversed[recomputed]", "fat-unsafe-k1", "CircleFormation",
             second_kind_name("recomputed")),
            ("fat-circleformation-reversed[fixed]", "fat-unsafe-k1", "CircleFormation",
             second_kind_name("fixed")),
            ("fat-circleformation-reversed[proposal]", "fat-unsafe-k1", "CircleFormation",
             PROPOSAL_655)):
        _add("bounded-model-check", name, f"broken AlgorithmFatRobot on {key}: every "
             f"{marker} move is reversed (away from its destination)",
             _plant6p(key, prop, _reversed_moves(marker), 400), target=f"6: {prop}")
        CONTROLS[name] = _plant6p(key, prop, _identity, 400)
    NOT_YET_PLANTED_346[f"6: {first_kind_name('recomputed')}"] = (
        "unplantable as a difference: the real AlgorithmFatRobot violates it on every instance "
        "that exercises it (k_1 = d(R_j, p_j(t')) = 2 and d_1 are constant when recomputed, "
        "docs/interpretations.md 6.5.2), so a broken variant's violation would show nothing; "
        "the same property under fat.progress-points=fixed has the plant "
        "fat-downward-stays[fixed]")


_register_fat_progress()
