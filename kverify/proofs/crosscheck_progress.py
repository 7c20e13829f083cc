"""Definition 4.4.10 (progress in a wedge during MovetoLine) against a recount (issue 13,
eleventh session).

Definition 4.4.10 (seed line 1474, Section 4.4.2.6 line 1462): for a wedge ``V_k`` with a surplus
robot, ``g_i(t) = d(r_i(t), p_1(t))`` with ``p_1(t)`` the point where ``Ray(r_i(t), q_i(t))``
meets the destination line ``L`` (``q_i`` the candidate's destination computed at ``t``),
``N_1(t)`` the number of surplus robots in ``V_k`` and ``V_k(t) = (N_1(t), g_i(t))``, compared
lexicographically. kverify computes these in the checker's MovetoLine measures
(:func:`kverify.check.no_axis_properties.g_of`, the algorithm's
:func:`kverify.algorithms.no_axis.move_to_line.n1_count`); this module compares them with a
recount on every configuration of a family in which Algorithm 4.1 runs MovetoLine (``phase``
``P4`` or ``P5``):

* ``g_i^2`` of every destination the candidate computes for each of its destination lines
  (``line_destinations``), under both values of ``no-axis.g-miss``, against ``p_1`` solved from
  ``r + t (q - r) = F_c + u d`` with ``t, u >= 0`` (:func:`kverify.proofs.crosscheck_regions.
  recount_g2`); where the ray misses ``L`` the definition leaves ``g_i`` undefined: a case of the
  gap (``distance-to-x`` must give ``d(r_i, x)^2``, ``not-judged`` nothing);
* ``N_1`` under both values of ``no-axis.N1-count``: the robots of the wedge on no circle or on an
  oversaturated circle (``surplus-robots``), or on no circle plus, per oversaturated circle that
  carries a robot of the wedge, its robots beyond ``k`` (``excess``), recounted from the circles'
  counts (:func:`kverify.proofs.crosscheck.recount_final`);

The lexicographic comparison of ``V_k`` itself is the measure ``V_k decreases`` of Lemma 4.4.12
(its planted violation: ``no-axis-movetoline-retreats``), not compared here.

Layer: proofs (imports check and algorithms).
"""

from __future__ import annotations

from typing import Any, Callable, Iterator

from ..numbers import sign

__all__ = ["progress_items", "mtl_progress_checks", "BOUND", "PROPERTY", "GAP_TEXT",
           "proposal_items", "proposal_evidence", "PROPOSAL_BOUND"]

G_MISS_VALUES = ("distance-to-x", "not-judged")
N1_VALUES = ("surplus-robots", "excess")

BOUND = (
    "every FMULT fixed set of 2 to 5 points of the 3x3 square patch (37 sets, one per congruence "
    "class), k = 1, per fixed point 0, 1 or 2 robots on C(f, rho) (0 or 1 when m > 2), with no "
    "further robot or one robot on no circle next to one of the first two wedge boundaries of "
    "W_2 (the items of Definition 4.4.7), and the 980 classes of the placement space "
    "fchir3x3-rho (n = m = 4, k = 1; kverify.proofs.chapter4.fchir_rho_classes); those in P4 or "
    "P5 (Algorithm 4.1 runs MovetoLine), every wedge with a surplus robot, each candidate and "
    "destination line, both values of no-axis.g-miss and of no-axis.N1-count")
PROPERTY = (
    "Definition 4.4.10: g_i = d(r_i, p_1) (p_1 = Ray(r_i, q_i) ∩ L) of every destination the "
    "candidate computes and N_1 (the surplus robots of the wedge) of V_k = (N_1, g_i), against "
    "a recount")
GAP_TEXT = {
    "def-4.4.10": {
        "passage": "seed line 1462 (Section 4.4.2.6): 'Suppose p_1(t) denotes the point at which "
                   "Ray(r_i(t), q_i(t)) intersects L. Define g_i(t) = d(r_i(t), p_1(t))', used by "
                   "Definition 4.4.10 (line 1474)",
        "missing": "g_i where the ray of the candidate's move misses the destination half-line L "
                   "(reading no-axis.g-miss: distance-to-x, kverify's default, or not-judged)",
        "phrase": "configurations in P4 / P5 with a candidate move whose ray misses the "
                  "destination half-line L, where p_1 and g_i are undefined (reading "
                  "no-axis.g-miss)"}}


def progress_items() -> Iterator[Any]:
    """The family of :data:`BOUND`: the items of Definition 4.4.7's cross-check, then the
    classes of ``fchir3x3-rho`` (n = 4, k = 1)."""
    from .chapter4 import fchir_rho_classes
    from .crosscheck_regions import surplus_area_items

    yield from surplus_area_items()
    for _name, c in fchir_rho_classes(4, 1):
        yield c


def _recount_n1(c: Any, members: list[int], value: str, rho: Any) -> int:
    from .crosscheck import on_circle, recount_final

    status = recount_final(c.fixed, c.robots, c.k, rho)["status"]
    on = {i: [j for j, f in enumerate(c.fixed) if on_circle(f, c.robots[i], rho * rho)]
          for i in members}
    if value == "surplus-robots":
        return sum(1 for i in members if not on[i]
                   or any(status[j] == "oversaturated" for j in on[i]))
    free = sum(1 for i in members if not on[i])
    over = sorted({j for i in members for j in on[i] if status[j] == "oversaturated"})
    extra = 0
    for j in over:
        n = sum(1 for r in c.robots if on_circle(c.fixed[j], r, rho * rho))
        extra += max(0, n - c.k)
    return free + extra


def mtl_progress_checks(c: Any, rec: Callable[..., None]) -> None:
    """Definition 4.4.10 on ``c`` (see the module docstring); ``rec(claim, reading, ok, what,
    positive)`` as :func:`kverify.proofs.scanloop.run_scan` gives it."""
    import kverify.algorithms.no_axis.move_to_line as mtl
    import kverify.check.no_axis_properties as nap
    from ..algorithms.no_axis.algorithm_no_axis import phase
    from ..algorithms.no_axis.common import Scene
    from ..models.spec import model_spec
    from ..readings import Readings
    from .crosscheck_regions import recount_g2

    claim = "def-4.4.10"
    if len(set(c.robots)) < len(c.robots) or len(set(c.fixed)) < 2:
        return
    sc = Scene(c, 0, Readings())
    ph = phase(sc)
    if ph not in ("P4", "P5"):
        return
    rho = model_spec("no-axis").rho(c.fixed, c.k)
    if rho is None:
        return
    chir = ph == "P4"
    ws = mtl.w1(sc) if chir else mtl.w2(sc)
    fc = sc.fc
    tag = f"{[list(p.strs()) for p in c.robots]} F {[list(f.strs()) for f in c.fixed]} ({ph})"
    missed = False
    for i, w in enumerate(ws):
        if not (mtl.surplus_w1(sc, w) if chir else mtl.surplus_w2(sc, ws, i)):
            continue
        own, members = mtl.v_members(sc, w) if chir else mtl.area_members(sc, ws, i)
        n1 = {}
        for value in N1_VALUES:
            got = mtl.n1_count(sc, members, value)
            want = _recount_n1(c, list(members), value, rho)
            n1[value] = got
            rec(claim, f"N_1 ({value})", got == want,
                f"{tag}: wedge {i}: N_1 {got}, recount {want}", positive=want > 1)
        pool = mtl.surplus_robots(sc, members, own)
        try:
            lines = mtl.destination_lines(sc, ws, i, chir)
        except ValueError:
            continue
        for d in lines:
            for k in mtl.candidates(sc, pool, d):
                r = c.robots[k]
                for z in nap.line_destinations(sc, k, d):
                    g2, hit = recount_g2(fc, r, z - r, d, "distance-to-x")
                    missed = missed or not hit
                    for miss in G_MISS_VALUES:
                        g_got = nap.g_of(sc, r, z, d, miss)
                        g_want = g2 if hit or miss == "distance-to-x" else None
                        ok = (g_got is None) == (g_want is None) and (
                            g_got is None or sign(g_got - g_want) == 0)
                        rec(claim, f"g_i ({miss})", ok,
                            f"{tag}: wedge {i}: r{k} towards {list(z.strs())}: g_i^2 {g_got}, "
                            f"recount {g_want}", positive=bool(g_want is not None and sign(g_want)))
    rec(claim, "gap", True, f"{tag}: a candidate move whose ray misses L (p_1 undefined)",
        positive=missed)


PROPOSAL_BOUND = (
    "every FMULT fixed set of 3 points of the 4x4 square patch (one per congruence class), k = 1, "
    "0 or 1 robot on each circle C(f, rho), with or without one robot next to the first wedge "
    "boundary (the proposal family of Definition 4.4.7), and the classes of fchir3x3-rho with "
    "n = 3 and n = 5 robots; those in P4 or P5, both values of no-axis.g-miss and of no-axis.N1-count")


def proposal_items() -> Iterator[Any]:
    """The family of :data:`PROPOSAL_BOUND` (beyond the claim's own, :func:`progress_items`)."""
    from .chapter4 import fchir_rho_classes
    from .crosscheck_regions import surplus_area_items

    yield from surplus_area_items(4, (3,), full_m=0, slices=1)
    for n in (3, 5):
        for _name, c in fchir_rho_classes(n, 1):
            yield c


def proposal_evidence(time_limit: float = 900.0, max_items: int | None = None) -> dict:
    """The check of the correction proposed for Definition 4.4.10 (``proofs/corrections.toml``,
    check ``def-4.4.10-readings``): under both readings of the undefined ``g_i``
    (``no-axis.g-miss``) and of ``N_1`` (``no-axis.N1-count``) the measure is well defined and
    agrees with the recount on :data:`PROPOSAL_BOUND`: ``pass`` when no comparison disagrees on
    the whole family, ``fail`` on a disagreement, ``incomplete`` when the CPU-time limit or
    ``max_items`` stops the scan first."""
    from .scanloop import run_scan

    sc = run_scan(proposal_items(), mtl_progress_checks, time_limit, max_items)
    stats, done, complete = sc["stats"], sc["items"], sc["complete"]
    bad = sum(st["bad"] for st in stats.values())
    compared = sum(st["checked"] for r, st in stats.items() if r != "gap")
    outcome = "fail" if bad else ("pass" if complete and compared else "incomplete")
    parts = "; ".join(f"{r}: {st['checked']} comparisons, {st['bad']} disagree "
                      f"({st['positive']} non-trivial)"
                      for r, st in sorted(stats.items()) if r != "gap")
    gaps = stats.get("gap", {}).get("positive", 0)
    out = {"outcome": outcome,
           "detail": f"{done} items{'' if complete else ' (scan stopped)'} of {PROPOSAL_BOUND}: "
                     f"{parts}; {gaps} configurations with a move whose ray misses L (each "
                     f"reading defines g_i there: the proposal's case)",
           "bound": PROPOSAL_BOUND, "disagreements": bad, "instances": done,
           "exercised": compared, "seconds": sc["seconds"]}
    examples = [e for r, st in stats.items() if r != "gap" for e in st["examples"]][:3]
    if examples:
        out["examples"] = examples
    return out
