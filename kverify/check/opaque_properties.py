"""Chapter 5 properties of OpaqueAlgorithm1 / OpaqueAlgorithm2 for the model checker.

Added to the robot model's properties (:func:`kverify.check.robots.robot_properties`) when the
model is one of Chapter 5 and the algorithm is ``opaque-1`` or ``opaque-2``:

* ``C(t) never in U1`` (Lemmas 5.3.4/5.3.5, opaque-1; Theorem 5.4.2/Lemma 5.4.4, opaque-2) and
  ``C(t) never in U2`` (Lemma 5.4.4, opaque-2), on the positions alone (the lights do not enter
  U1 or U2; the model's "solvability preserved" is vacuous once the lights differ, because its
  verdict is ``open`` for configurations that are not all Blue). Checked only when C(0) is
  outside U1 (outside U1 u U2 for opaque-2): the lemmas' hypothesis.
* ``fixed points once inside H(t) stay inside`` (opaque-2, PHASE2: "the aim is to include all
  the fixed points inside H(t)", line 2337; Lemma 5.4.7 counts the fixed points of OutH(t)):
  a step never moves a fixed point of ``H(t)`` (closed) into ``OutH(t')``.
* ``colour changes only Blue -> Red at the colour switch`` (opaque-2, Algorithm 5.2 lines 7-14;
  Blue at start, line 2133): a light changes only from Blue to Red, and only for a robot whose
  Look chose the switch (plan reason "Algorithm 5.2 line 9").
* ``Table 5.2 (OpaqueAlgorithm1 phase transitions; ...)`` (opaque-1, FSYNC/SSYNC rounds, only
  on a model with ``phase_tables`` set: :func:`_table52_test`), once per value of reading
  ``opaque.table52-phase`` (:func:`table52_property_name`): a round in which a robot moves
  ends in a transformed phase of the phase it started in (def-5.3.3.1-phases); and, on the
  same models, :data:`SOME_PHASE`: every non-final C(t) satisfies some phase of Section
  5.3.3.1 for a global observer.
* The measures, as transition properties on FSYNC/SSYNC rounds (t = the round's Look, t' = its
  end; every robot of the round that planned a non-null move in the phase is the candidate
  ``r_i`` with ``q_i(t)`` its planned destination): ``Z_1 = (N_2, g_i)`` (Phase1, Lemmas
  5.3.6/5.3.7), ``Z_2 = (N_3, g_i)`` (Phase2, Lemmas 5.3.8-5.3.11), ``V_i = (n_k, D_j, g_i)``
  (Phase3 / PHASE5, Lemmas 5.3.12/5.3.13, 5.4.14/5.4.15), ``Z_3 = (N_4, g_i)`` (PHASE1, Lemmas
  5.4.5/5.4.6), ``Z_4`` (PHASE2, Lemma 5.4.7: only its first component, the number of fixed
  points in OutH(t) as the proof counts them, is checked not to grow: a necessary condition;
  and the whole of ``Z_4 = (N_5, g)`` once per value of reading ``opaque2.z4-g``, as the
  properties :func:`z4_property_name`: see :func:`_z4_test`),
  ``Z_5 = (N_6, g_i)`` (PHASE3, Lemmas 5.4.8/5.4.9), ``Z_6 = (N_7, g_i)`` (PHASE4, Lemmas
  5.4.10-5.4.13). Lexicographic decrease is checked as the proofs argue it: the count
  decreases; or it is equal, ``r_i(t') != q_i(t)`` (Case 1 says reaching ``q_i(t)`` lowers the
  count) and ``g_i(t') + delta <= g_i(t)``. ``g_i(t') = d(r_i(t'), q_i(t'))`` with
  ``q_i(t')`` the destination ``r_i`` computes at ``t'`` when it is still a mover of the same
  phase (every choice of its plan), else ``q_i(t)`` (reading ``opaque.measure-dest=recomputed``,
  the default); ``opaque.measure-dest=fixed`` takes ``q_i(t') = q_i(t)`` as the proofs of M21,
  M22, M3 state it. The counts are read off the whole configuration (a global observer: ``C``, the
  slots ``z_ij`` and the hull from all robots and the true ``F``); where a notion is undefined
  there (:class:`~kverify.algorithms.opaque_notions.Undefined`) the step is not judged. Under
  ASYNC the configuration at a robot's Look is not part of the state, so the measures are not
  checked there (their properties are then not applicable).

Layer 6 (check).

Examples
--------
>>> sorted(MEASURES["opaque-1"])
['Phase1', 'Phase2', 'Phase3']
>>> MEASURES["opaque-2"]["PHASE4"][0]
'Z_6'
"""

from __future__ import annotations

from typing import Any, Callable

from ..geometry import Point, norm2
from ..numbers import sign, sqrt
from ..numbers.legacy import legacy
from .protocol import Property
from .rounds import Round

__all__ = ["MEASURES", "opaque_properties", "measure_components", "measure_property_name",
           "applies_to", "Z4_READINGS", "z4_property_name", "TABLE52_READINGS",
           "table52_property_name", "SOME_PHASE"]

MEASURES: dict[str, dict[str, tuple[str, str, tuple[str, ...]]]] = {
    "opaque-1": {
        "Phase1": ("Z_1", "N_2: robots not on C", ("lem-5.3.6", "lem-5.3.7")),
        "Phase2": ("Z_2", "N_3: robots on no z_ij", ("lem-5.3.8", "lem-5.3.9", "lem-5.3.10",
                                                       "lem-5.3.11")),
        "Phase3": ("V_i", "(n_k, D_j)", ("lem-5.3.12", "lem-5.3.13")),
    },
    "opaque-2": {
        "PHASE1": ("Z_3", "N_4: robots in IntH(t)", ("lem-5.4.5", "lem-5.4.6")),
        "PHASE2": ("Z_4", "N_5: fixed points in OutH(t)", ("lem-5.4.7",)),
        "PHASE3": ("Z_5", "N_6: robots not on C", ("lem-5.4.8", "lem-5.4.9")),
        "PHASE4": ("Z_6", "N_7: robots on no z_ij", ("lem-5.4.10", "lem-5.4.11", "lem-5.4.12",
                                                       "lem-5.4.13")),
        "PHASE5": ("V_i", "(n_k, D_j)", ("lem-5.4.14", "lem-5.4.15")),
    },
}
"""algorithm -> phase (the plan reason's prefix) -> (measure, first components, claims)."""


def applies_to(m: Any) -> str | None:
    """``'opaque-1'`` / ``'opaque-2'`` when ``m`` runs that algorithm under a Chapter 5 model."""
    spec = getattr(m, "spec", None)
    if spec is None or not str(spec.key).startswith("opaque"):
        return None
    alg = getattr(m, "algorithm_name", "")
    return alg if alg in MEASURES else None


def _readings(m: Any) -> Any:
    from ..readings import Readings

    return getattr(m.system, "readings", None) or Readings()


def _view(m: Any, pos: tuple[Point, ...]) -> Any:
    from ..algorithms.opaque_algorithm_1 import O1View

    return O1View(tuple(pos), 0, tuple(m.config.fixed), m.config.k, _readings(m))


def _on_fixed_circles(m: Any, v: Any, pos: tuple[Point, ...]) -> tuple[int, ...]:
    r2 = v.rho * v.rho
    return tuple(sum(1 for r in pos if sign(norm2(r - f) - r2) == 0) for f in v.F)


def measure_components(m: Any, alg: str, phase: str, pos: tuple[Point, ...],
                       dest: Point | None = None) -> tuple[int, ...]:
    """The integer components of the phase's measure on the configuration ``pos`` (global
    observer). For ``V_i``: ``(n_k, D_j)`` with ``f_j`` the fixed point whose ``C(f_j, rho)``
    carries ``dest`` (``D_j = 0`` when none does). May raise ``Undefined``."""
    from ..algorithms.opaque_notions import in_int_h, in_out_h

    name = MEASURES[alg][phase][0]
    if name == "Z_3":
        return (sum(1 for r in pos if in_int_h(pos, r)),)
    if name == "Z_4":
        return (sum(1 for f in m.config.fixed if in_out_h(pos, f)),)
    v = _view(m, pos)
    if name in ("Z_1", "Z_5"):
        return (sum(1 for r in pos if not v.on_C(r)),)
    if name in ("Z_2", "Z_6"):
        zs = [sl.z for sl in v.slots]
        return (sum(1 for r in pos if not any(r == z for z in zs)),)
    counts = _on_fixed_circles(m, v, pos)
    k = m.config.k
    n_k = sum(1 for c in counts if c < k)
    d_j = 0
    if dest is not None:
        r2 = v.rho * v.rho
        for f, c in zip(v.F, counts):
            if sign(norm2(dest - f) - r2) == 0:
                d_j = k - c
                break
    return (n_k, d_j)


_MOVEMENT_PHASE = {
    "opaque-1": (("M1", "Phase1"), ("M21", "Phase2"), ("M22", "Phase2"), ("M23", "Phase2"),
                 ("M3", "Phase3")),
    # Algorithm 5.2: script M3 is M1 of OpaqueAlgorithm1 and script M5 its M3 (their reasons)
    "opaque-2": (("script M1", "PHASE1"), ("script M2", "PHASE2"), ("script M41", "PHASE4"),
                 ("script M42", "PHASE4"), ("script M43", "PHASE4"),
                 ("M1", "PHASE3"), ("M3", "PHASE5")),
}
"""The movement named at the start of a choice's reason -> the phase that runs it (Table 5.2,
Table 5.4)."""


def _phase(reason: str, alg: str = "opaque-1") -> str:
    """The phase of a plan or choice reason ("Phase1: ...", or a movement "M21(a): ...")."""
    head = reason.split(":", 1)[0].strip()
    if head in MEASURES.get(alg, {}):
        return head
    for mv, ph in _MOVEMENT_PHASE.get(alg, ()):
        if head == mv or (head.startswith(mv) and not head[len(mv):len(mv) + 1].isdigit()):
            return ph
    return head


def _looks(m: Any, s: Any, a: Any) -> dict[int, Any]:
    """The planned record of every robot that looked in round ``a`` (the engine's own Look)."""
    state = s
    out = {}
    for ev in a.events:
        if getattr(ev, "kind", None) != "look":
            continue
        state = m.system.apply(state, ev).state
        out[ev.robot] = state.robots[ev.robot]
    return out


def _dist(p: Point, q: Point) -> Any:
    return sqrt(norm2(p - q))


def _later_dests(m: Any, t: Any, i: int, phase: str, alg: str) -> list[Point] | None:
    """``q_i(t')``: the destinations robot ``i`` plans at ``t'`` if it is still a mover of the
    same phase (every frame and choice), else None."""
    from ..engine.frames import IDENTITY

    if t.robots[i].phase != "idle":
        return None
    out = []
    for frame in (m.frames or [IDENTITY]):
        plan, dests = m.system.plan(t, i, frame)
        if _phase(plan.reason, alg) != phase:
            return None
        for d in dests:
            if d == t.robots[i].pos:
                return None
            out.append(d)
    return out or None


def _cget(cache: dict, pos: tuple[Point, ...]) -> Any:
    """The entry of ``cache`` for the positions ``pos`` (None: a miss), keyed by the points'
    identity (``KVERIFY_LEGACY=hull-by-value``: by their values, whose lookup proves equal
    points built along another path equal in qqbar; see ``opaque_notions._hull_edges``)."""
    if legacy("hull-by-value"):
        return cache.get(pos)
    got = cache.get(tuple(map(id, pos)))
    if got is not None and all(a is b for a, b in zip(got[0], pos)):
        return got[1]
    return None


def _cput(cache: dict, pos: tuple[Point, ...], value: Any) -> None:
    if len(cache) > 100_000:
        cache.clear()
    if legacy("hull-by-value"):
        cache[pos] = value
    else:
        cache[tuple(map(id, pos))] = (pos, value)


def _stop_frac(a: Round, i: int) -> Any:
    """The fraction of its path at which robot ``i`` stopped in round ``a`` (None if it did not
    move in it, or the round ended no cycle of it)."""
    for ev in a.events:
        if getattr(ev, "kind", None) == "move" and ev.robot == i and ev.end:
            return ev.frac
    return None


def _same_point(p: Point, q: Point) -> bool:
    """``p == q`` (exact), the identical object first."""
    return p is q or p == q


def _measure_test(alg: str, phase: str) -> Callable[[Any, Any, Any, Any], Any]:
    from ..algorithms.opaque_notions import Undefined

    name, comps, _ = MEASURES[alg][phase]

    def test(m: Any, s: Any, a: Any, t: Any) -> Any:
        if not isinstance(a, Round):
            return True
        looks = _looks(m, s, a)
        pos_s, pos_t = tuple(m.positions(s)), tuple(m.positions(t))
        for i, rec in looks.items():
            if _phase(rec.reason, alg) != phase or rec.dest is None or rec.dest == rec.pos:
                continue
            q = rec.dest
            try:
                before = measure_components(m, alg, phase, pos_s, q)
                after = measure_components(m, alg, phase, pos_t, q)
            except Undefined:
                continue
            applied = m.__dict__.setdefault("opaque_measure_applied", {})
            applied[name + phase] = applied.get(name + phase, 0) + 1
            head = f"{name} of r{i} ({phase}: {rec.reason})"
            if after < before:
                continue
            if after > before:
                return f"{head}: {comps} grew from {before} to {after}"
            if name == "Z_4":
                continue                     # only the count is checked (see the module doc)
            r_new = pos_t[i]
            if r_new == q:
                return (f"{head}: r{i} reached q_i(t) but {comps} stayed {before} "
                        f"(Case 1 of the lemma says it decreases)")
            g0 = _dist(pos_s[i], q)
            later = ((_later_dests(m, t, i, phase, alg) or [q])
                     if _readings(m).get("opaque.measure-dest") == "recomputed" else [q])
            delta = m.system.delta
            f = None if legacy("measure-stop") else _stop_frac(a, i)
            for q1 in later:
                if f is not None and _same_point(q1, q):
                    # r_i(t') = r_i(t) + f (q - r_i(t)) on the straight path to q (the
                    # engine's move), so g_i(t) - g_i(t') = f L exactly and g_i(t) - g_i(t') -
                    # delta has the sign of f^2 L^2 - delta^2: the non-rigid rule
                    # (System.may_end, memoized per path). At the stop at exactly delta this
                    # is the zero that no ball separates (issue 14: Z_6 on o2-phase4-k2)
                    if not m.system.may_end(rec, f):
                        return (f"{head}: {comps} stayed {before} and g_i(t') + delta > g_i(t) "
                                f"(r{i} stopped at fraction {float(f):.4g} of its path to "
                                f"q_i(t) = q_i(t'), less than delta = {delta})")
                    continue
                g1 = _dist(r_new, q1)
                if sign(g0 - g1 - delta) < 0:
                    return (f"{head}: {comps} stayed {before} and g_i(t') + delta > g_i(t) "
                            f"(g_i(t) ~ {float(g0):.4g}, g_i(t') ~ {float(g1):.4g}, "
                            f"delta = {delta})")
        return True

    return test


Z4_READINGS: dict[str, str] = {"definition": "g = d(r_i, p), line 2335",
                               "proof": "g = d(f_j, p), line 2344"}
"""The values of reading ``opaque2.z4-g`` (docs/interpretations.md, 5.4.3 "Z_4's second
component"): each has a property of its own, decided on the same exploration."""


def z4_property_name(g: str) -> str:
    """The checker's name of Lemma 5.4.7's whole measure under ``opaque2.z4-g=g``.

    >>> z4_property_name("proof")
    'measure Z_4 = (N_5, g) decreases in PHASE2 (g = d(f_j, p), line 2344; Lemma 5.4.7)'
    """
    return f"measure Z_4 = (N_5, g) decreases in PHASE2 ({Z4_READINGS[g]}; Lemma 5.4.7)"


def _z4_test(g: str) -> Callable[[Any, Any, Any, Any], Any]:
    """Lemma 5.4.7 as a round property under ``opaque2.z4-g=g``: for every robot ``r_i`` of
    the round whose Look chose script M2 with a non-null move, with ``(r_j, f_j)`` from
    :func:`kverify.algorithms.opaque_algorithm_2.z4_sides` on the configuration at the Look
    (global observer: the true hull and F; ties: every pair), ``Z_4(t') < Z_4(t)``: ``N_5``
    (fixed points in OutH) decreases, or it is equal and ``g(t') < g(t)`` with ``p(t')`` the
    foot of ``f_j`` on the line ``r_i(t') r_j(t')`` (the same two robots; the proof's
    inequality is strict and has no delta). A round where ``r_i`` is no vertex with a fixed
    point of OutH beyond its sides, or ``r_i(t') = r_j(t')``, is not judged."""
    from ..algorithms.opaque_algorithm_2 import z4_g2, z4_sides
    from ..algorithms.opaque_notions import Undefined, in_out_h

    key = "Z_4" + "PHASE2" + g

    def test(m: Any, s: Any, a: Any, t: Any) -> Any:
        if not isinstance(a, Round):
            return True
        looks = _looks(m, s, a)
        pos_s, pos_t = tuple(m.positions(s)), tuple(m.positions(t))
        fixed = tuple(m.config.fixed)
        for i, rec in looks.items():
            if (_phase(rec.reason, "opaque-2") != "PHASE2" or rec.dest is None
                    or rec.dest == rec.pos):
                continue
            pairs = z4_sides(pos_s, i, fixed)
            if not pairs:
                continue
            before = sum(1 for f in fixed if in_out_h(pos_s, f))
            after = sum(1 for f in fixed if in_out_h(pos_t, f))
            applied = m.__dict__.setdefault("opaque_measure_applied", {})
            applied[key] = applied.get(key, 0) + 1
            head = f"Z_4 of r{i} (PHASE2: {rec.reason}; {Z4_READINGS[g]})"
            if after < before:
                continue
            if after > before:
                return f"{head}: N_5 grew from {before} to {after}"
            for j, f in pairs:
                try:
                    g0 = z4_g2(pos_s[i], pos_s[j], f, g)
                    g1 = z4_g2(pos_t[i], pos_t[j], f, g)
                except Undefined:
                    continue
                if sign(g1 - g0) >= 0:
                    return (f"{head}: N_5 stayed {before} and g(t') >= g(t) (side r{i} r{j}, "
                            f"f_j = ({float(f.x):.4g}, {float(f.y):.4g}); g(t)^2 ~ "
                            f"{float(g0):.6g}, g(t')^2 ~ {float(g1):.6g})")
        return True

    return test


TABLE52_READINGS: dict[str, str] = {
    "global": "the phase of C(t), a global observer",
    "observer": "the phase each moving robot decides"}
"""The values of reading ``opaque.table52-phase`` (docs/interpretations.md, 5.3.3.1 "Table 5.2
as a transition property"): each has a property of its own, decided on the same exploration."""


def table52_property_name(reading: str) -> str:
    """The checker's name of Table 5.2 under ``opaque.table52-phase=reading``.

    >>> table52_property_name("global")
    'Table 5.2 (OpaqueAlgorithm1 phase transitions; the phase of C(t), a global observer)'
    """
    return f"Table 5.2 (OpaqueAlgorithm1 phase transitions; {TABLE52_READINGS[reading]})"


def _global_phases(m: Any, s: Any, cache: dict) -> tuple[str | None, tuple[str, ...]]:
    """``(phase_of, phases_holding)`` of the configuration of ``s`` for a global observer:
    Section 5.3.3.1's conditions on every robot, P1 true when every robot's snapshot (the
    engine's visibility) holds n robots. May raise ``Undefined``."""
    from ..algorithms.opaque_algorithm_1 import global_view, phase_of, phases_holding
    from ..engine.frames import IDENTITY

    pos = tuple(m.positions(s))
    hit = _cget(cache, pos)
    if hit is None:
        n = m.config.k * len(m.config.fixed)
        all_see = all(len(m.system.snapshot(s, i, IDENTITY).robots) == n
                      for i in range(len(pos)))
        v = global_view(pos, m.config.fixed, m.config.k, _readings(m), all_see)
        hit = (phase_of(v), phases_holding(v))
        _cput(cache, pos, hit)
    return hit


SOME_PHASE = ("Section 5.3.3.1: every C(t) is in Phase1, Phase2, Phase3 or Final (the phase "
              "of C(t), a global observer)")
"""The name of the coverage property of Section 5.3.3.1 (def-5.3.3.1-phases)."""


def _some_phase_test(m: Any) -> Callable[[Any, Any], Any]:
    """Section 5.3.3.1's phases cover every reachable configuration: C(t) satisfies the
    condition of Phase1, Phase2, Phase3 or Final for a global observer (:func:`_global_phases`:
    every robot, the true F, P1 when every robot's snapshot holds n robots), or C(t) is final.
    Where a notion is undefined (``Undefined``) the configuration is not judged (the step that
    needs it is a deadlock of its own, reported by termination)."""
    from ..algorithms.opaque_notions import Undefined

    cache: dict = {}

    def test(mm: Any, s: Any) -> Any:
        if mm.is_final(s):
            return True
        try:
            held = _global_phases(mm, s, cache)[1]
        except Undefined:
            return True
        return True if held else "C(t) satisfies no phase of Section 5.3.3.1 (nor Final)"

    return test


def _table52_test(reading: str) -> Callable[[Any, Any, Any, Any], Any]:
    """Table 5.2 (line 1944) as a round property (FSYNC/SSYNC; t = the round's Look, t' = its
    end), judged on rounds in which some robot makes a non-null move: the configuration at t'
    satisfies a transformed phase of the phase of t (a final configuration counts as Final).
    ``global``: the phases of C(t) and C(t') (:func:`_global_phases`), a round starting
    outside Phase1-Phase3 or in a final configuration not judged. ``observer``: for every
    robot whose Look chose a non-null move of Phase1-Phase3 (its plan reason), the phases its
    own view satisfies at t'. Where a notion is undefined (``Undefined``) the round is not
    judged."""
    from ..algorithms.opaque_algorithm_1 import O1View, phases_holding, table_5_2_allows
    from ..algorithms.opaque_notions import Undefined
    from ..engine.frames import IDENTITY

    key = "T52" + reading
    rows = ("Phase1", "Phase2", "Phase3")
    cache: dict = {}

    def test(m: Any, s: Any, a: Any, t: Any) -> Any:
        if not isinstance(a, Round):
            return True
        looks = _looks(m, s, a)
        movers = {i: rec for i, rec in looks.items()
                  if rec.dest is not None and rec.dest != rec.pos}
        if not movers:
            return True
        final_t = m.is_final(t)
        applied = m.__dict__.setdefault("opaque_measure_applied", {})
        if reading == "global":
            if m.is_final(s):
                return True
            try:
                before = _global_phases(m, s, cache)[0]
                after = _global_phases(m, t, cache)[1]
            except Undefined:
                return True
            if before not in rows:
                return True
            applied[key] = applied.get(key, 0) + 1
            ok = table_5_2_allows(before, after + (("Final",) if final_t else ()))
            return True if ok is True else f"C(t) -> C(t'): {ok}"
        for i, rec in movers.items():
            before = _phase(rec.reason, "opaque-1")
            if before not in rows:
                continue
            try:
                after = phases_holding(O1View.of(m.system.snapshot(t, i, IDENTITY),
                                                 _readings(m)))
            except Undefined:
                continue
            applied[key] = applied.get(key, 0) + 1
            ok = table_5_2_allows(before, after + (("Final",) if final_t else ()))
            if ok is not True:
                return f"r{i} (its plan: {rec.reason}): {ok} in its view at t'"
        return True

    return test


def measure_property_name(alg: str, phase: str) -> str:
    """The checker's name of the measure property of ``phase`` (reports, claims).

    >>> measure_property_name("opaque-1", "Phase1")
    'measure Z_1 decreases in Phase1 (N_2: robots not on C; Lemmas 5.3.6, 5.3.7)'
    """
    name, comps, claims = MEASURES[alg][phase]
    return (f"measure {name} decreases in {phase} ({comps}; Lemmas "
            f"{', '.join(c[4:] for c in claims)})")


def _measure_applied(key: str) -> Callable[[Any], bool]:
    return lambda m: m.__dict__.get("opaque_measure_applied", {}).get(key, 0) > 0


def _u_test(m: Any, alg: str) -> Callable[[Any, Any], Any]:
    from ..models.opaque import in_u1, in_u2, opaque_facts

    cache: dict = {}

    def test(mm: Any, s: Any) -> Any:
        pos = tuple(mm.positions(s))
        hit = _cget(cache, pos)
        if hit is None:
            fa = opaque_facts(mm.config.with_robots(pos))
            u1 = in_u1(fa)
            u2 = in_u2(fa) if alg == "opaque-2" else None
            hit = (f"C(t) in U1 (L = {u1['L']})" if u1 is not None else
                   f"C(t) in U2 ({u2['condition3']})" if u2 is not None else True)
            _cput(cache, pos, hit)
        return hit

    return test


def _hull_test(m: Any, s: Any, a: Any, t: Any) -> Any:
    from ..algorithms.opaque_notions import in_out_h

    ps, pt_ = tuple(m.positions(s)), tuple(m.positions(t))
    for j, f in enumerate(m.config.fixed):
        if not in_out_h(ps, f) and in_out_h(pt_, f):
            return f"fixed point f{j} left H(t): inside before the step, in OutH(t') after"
    return True


def _colour_test(m: Any, s: Any, a: Any, t: Any) -> Any:
    from ..algorithms.opaque_algorithm_2 import BLUE, COLOUR_CHANGES

    looks = _looks(m, s, a) if isinstance(a, Round) else (
        {a.robot: t.robots[a.robot]} if getattr(a, "kind", None) == "look" else {})
    for i, (r0, r1) in enumerate(zip(s.robots, t.robots)):
        c0, c1 = r0.light or BLUE, r1.light or BLUE
        if c0 == c1:
            continue
        if (c0, c1) not in COLOUR_CHANGES:
            return f"light of r{i}: {c0} -> {c1} (Algorithm 5.2 changes only Blue -> Red)"
        rec = looks.get(i)
        if rec is None or "Algorithm 5.2 line 9" not in rec.reason:
            return (f"light of r{i}: {c0} -> {c1} without the colour switch of Algorithm 5.2 "
                    f"line 9 (plan: {getattr(rec, 'reason', 'no Look in the step')!r})")
    return True


def opaque_properties(m: Any) -> list[Property]:
    """The Chapter 5 properties of ``m`` (empty unless :func:`applies_to` ``m``)."""
    alg = applies_to(m)
    if alg is None:
        return []
    from ..models.opaque import in_u1, in_u2, opaque_facts

    props: list[Property] = []
    fa0 = opaque_facts(m.config)
    start_u = in_u1(fa0) is not None or (alg == "opaque-2" and in_u2(fa0) is not None)
    if not start_u:
        if alg == "opaque-1":
            props.append(Property.always("C(t) never in U1", _u_test(m, alg), "lem-5.3.4"))
        else:
            props.append(Property.always("C(t) never in U1 u U2", _u_test(m, alg), "lem-5.4.4"))
    if alg == "opaque-2":
        props.append(Property.transition("fixed points once inside H(t) stay inside",
                                         _hull_test, "lem-5.4.7"))
        props.append(Property.transition("colour changes only Blue -> Red at the colour switch",
                                         _colour_test, "def-5.4.2-phases"))
    if alg == "opaque-1" and m.scheduler in ("fsync", "ssync") and getattr(m, "phase_tables",
                                                                           False):
        # Table 5.2 (def-5.3.3.1-phases) only where asked (kverify.proofs.chapter5, the
        # plants): every other run keeps its properties, outcomes and cost
        for rd in TABLE52_READINGS:
            props.append(Property.transition(table52_property_name(rd), _table52_test(rd),
                                             "def-5.3.3.1-phases",
                                             _measure_applied("T52" + rd)))
        props.append(Property.always(SOME_PHASE, _some_phase_test(m), "def-5.3.3.1-phases"))
    if getattr(m, "progress_measure", True) and m.scheduler in ("fsync", "ssync"):
        for phase, (name, comps, claims) in MEASURES[alg].items():
            label = measure_property_name(alg, phase)
            props.append(Property.transition(label, _measure_test(alg, phase), claims[-1],
                                             _measure_applied(name + phase)))
        if alg == "opaque-2":
            for g in Z4_READINGS:
                props.append(Property.transition(z4_property_name(g), _z4_test(g), "lem-5.4.7",
                                                 _measure_applied("Z_4PHASE2" + g)))
    return props
