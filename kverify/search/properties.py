"""Properties attached to claims, for ``kverify search --claim ID`` and the claims runner.

A :class:`Property` is a hypothesis strategy of configurations plus a predicate that returns a
:class:`Verdict` (holds or not, with the reason). Predicates implement the thesis's criterion
literally and compare it with an independent computation; they never read the answer from the
thesis's text.

Examples
--------
>>> from kverify.geometry import pt
>>> from kverify.configuration import Configuration
>>> c = Configuration(robots=(pt(-1, 5), pt(1, 5), pt(-2, 6), pt(2, 6)),
...                   fixed=(pt(0, 0), pt(-4, 0), pt(4, 0)), k=3)    # I5, k = 3, n = 4 < 9
>>> PROPERTIES["thm-3.7.4"][0].check(c).holds
True
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable, Sequence

from hypothesis import strategies as st

from .. import strategies as S
from ..algorithms import readings_ch3  # noqa: F401  (registers the readings the checks consult)
from ..algorithms.readings_ch3 import EPOCH_START
from ..configuration import Configuration
from ..geometry import Point, norm2
from ..geometry.radii import rho_no_axis, rho_one_axis
from ..numbers import sign
from ..symmetry.one_axis_frame import ONE_AXIS_CLASSES

__all__ = ["Verdict", "Property", "PROPERTIES", "get_property", "mirror_parameters",
           "literal_one_axis"]


@dataclass(frozen=True)
class Verdict:
    """Whether the property holds on one configuration, and why (always a sentence)."""

    holds: bool
    reason: str
    data: dict = field(default_factory=dict)
    applies: bool = True
    """False when the example did not exercise the claim (a vacuous pass)."""


@dataclass(frozen=True)
class Property:
    """A property of configurations attached to the claim ``claim``."""

    claim: str
    name: str
    description: str
    strategy: Callable[[], st.SearchStrategy[Configuration]]
    check: Callable[[Configuration], Verdict]
    cap: int | None = None
    """At most this many examples per run (expensive properties such as simulations)."""
    partial: bool = False
    """True when passing only confirms a necessary condition of the claim (for an algorithm
    theorem: no symmetric-adversary obstruction), so it can never make the claim verified."""
    reading_names: tuple[str, ...] = ()
    """The readings (:mod:`kverify.readings`) the check depends on (empty: reading-independent)."""
    variant: Callable[[Any], "Property"] | None = None
    """``variant(readings)``: the same property checked under other readings."""
    readings: tuple[tuple[str, str], ...] = ()
    """The readings this instance of the property runs under (resolved, for the evidence)."""

    def for_readings(self, readings: Any) -> "Property":
        """This property under ``readings`` (itself when it depends on no reading)."""
        if self.variant is None:
            return self
        return self.variant(readings)


def mirror_parameters(c: Configuration) -> tuple[int, int, int, int] | None:
    """``(n, k, m_1, |F_y|)`` for a configuration in I4 or I5, else None (Section 3.7.1).

    Uses the independent mirror test of :mod:`kverify.strategies`, not :mod:`kverify.symmetry`.
    """
    ax = c.centroid().x
    if not (S.is_mirror_symmetric_y(c.fixed, ax) and S.is_mirror_symmetric_y(c.robots, ax)):
        return None
    if any(sign(r.x - ax) == 0 for r in c.robots):
        return None
    fy = sum(1 for f in c.fixed if sign(f.x - ax) == 0)
    return c.n, c.k, (c.m - fy) // 2, fy


def _orbit_agreement(claim: str) -> Callable[[Configuration], Verdict]:
    from ..models.orbitcount import Params, symmetric_final_exists, thesis_unsolvable, witness_split

    def check(c: Configuration) -> Verdict:
        p = mirror_parameters(c)
        if p is None:
            return Verdict(True, "not in I4/I5 with R_y empty: the mirror argument does not apply", applies=False)
        n, k, m1, fy = p
        cid, unsolvable = thesis_unsolvable(n, k, m1, fy)
        exists = symmetric_final_exists(n, k, m1, fy)
        data = {"n": n, "k": k, "m1": m1, "fy": fy, "class": Params(*p).cls,
                "decided_by": cid, "thesis_unsolvable": unsolvable,
                "symmetric_final_exists": exists, "split": witness_split(n, k, m1, fy)}
        if cid != claim:
            return Verdict(True, f"decided by {cid}, not {claim}", data, applies=False)
        ok = unsolvable != exists
        why = (f"{cid}: thesis says {'unsolvable' if unsolvable else 'solvable'}; a mirror-"
               f"symmetric final configuration without robots on the y-axis "
               f"{'exists' if exists else 'does not exist'} (orbit count)")
        return Verdict(ok, why, data)

    return check


def _radius_one_axis(c: Configuration) -> Verdict:
    """Section 3.2: circles C(f, rho) pairwise >= rho apart; off-axis circles off the y-axis."""
    rho = rho_one_axis(c.fixed)
    if rho is None:
        return Verdict(True, "rho undefined (m = 1 or F = F_y)", applies=False)
    ax = c.centroid().x
    r2 = rho * rho
    for i, f in enumerate(c.fixed):
        for j in range(i):
            if sign(norm2(f - c.fixed[j]) - 9 * r2) < 0:
                return Verdict(False, f"d(f{i}, f{j}) < 3 rho", {"pair": [j, i]})
        dx = f.x - ax
        if sign(dx) != 0 and sign(dx * dx - 9 * r2) < 0:
            return Verdict(False, f"f{i} is off the y-axis but closer than 3 rho to it", {"f": i})
    return Verdict(True, "all circles >= rho apart and off-axis circles >= 2 rho off the axis")


def _radius_no_axis(c: Configuration) -> Verdict:
    """Section 4.2: circles C(f, rho_1/3) pairwise >= rho apart (translated and rotated F)."""
    rho = rho_no_axis(c.fixed)
    if rho is None:
        return Verdict(True, "rho undefined (m = 1)", applies=False)
    for i, f in enumerate(c.fixed):
        for j in range(i):
            if sign(norm2(f - c.fixed[j]) - 9 * rho * rho) < 0:
                return Verdict(False, f"d(f{i}, f{j}) < 3 rho", {"pair": [j, i]})
    return Verdict(True, "all circles >= rho apart")


def _one_axis_mix(regime: str) -> st.SearchStrategy[Configuration]:
    return st.one_of(*[S.one_axis_configurations(cls, regime, max_k=4)
                       for cls in reversed(ONE_AXIS_CLASSES)])


def _orbit_property(claim: str, cls: str) -> Property:
    return Property(claim, "mirror-orbit-count",
                    f"on {cls} configurations with n < km, {claim}'s criterion says unsolvable "
                    "exactly when no mirror-symmetric final-with-slack configuration without "
                    "robots on the y-axis exists (the argument of Theorem 3.3.1)",
                    lambda: S.one_axis_configurations(cls, "n<km", max_k=4, ks=_KS.get(claim),
                                                      max_fixed_orbits=4),
                    _orbit_agreement(claim))


def literal_one_axis(c: Configuration) -> tuple[str, bool]:
    """kverify's own literal reading of Chapter 3's criteria: (deciding claim, unsolvable)."""
    from ..models.orbitcount import thesis_unsolvable

    p = mirror_parameters(c)
    if p is None:
        km = c.k * c.m
        return ("thm-3.5.10" if c.n == km else "thm-3.6.2" if c.n > km else "thm-3.7.5"), False
    return thesis_unsolvable(*p)


def _classifier_literal(claim: str) -> Callable[[Configuration], Verdict]:
    """The classifier's one-axis verdict against kverify's independent literal reading."""

    def check(c: Configuration) -> Verdict:
        from ..classify import classify_all

        r = classify_all(c, ["one-axis"])["models"]["one-axis"]
        cid, unsolvable = literal_one_axis(c)
        mine = "unsolvable" if unsolvable else "solvable"
        data = {"classifier_verdict": r["verdict"], "classifier_theorems": r["theorems"],
                "literal_verdict": mine, "literal_claim": cid, "class": r["class"]}
        if cid != claim and claim[4:] not in r["theorems"]:
            return Verdict(True, f"decided by {cid} (classifier: {r['theorems']}), "
                                 f"not {claim}", data, applies=False)
        ok = r["verdict"] == mine and cid[4:] in r["theorems"]
        return Verdict(ok, f"classifier: {r['verdict']} by {', '.join(r['theorems']) or '-'}; "
                           f"literal reading: {mine} by {cid}", data)

    return check


def _classifier_agree(claim: str, model: str) -> Callable[[Configuration], Verdict]:
    """The thesis's verdict (classifier) against the symmetric-adversary obstruction."""
    number = claim.split("-", 1)[1]

    def check(c: Configuration) -> Verdict:
        from ..classify import classify_all

        r = classify_all(c, [model])["models"][model]
        data = {"model": model, "verdict": r["verdict"], "theorems": r["theorems"],
                "class": r["class"], "agree": r["agree"],
                "obstruction_found": r["obstruction"].get("found"),
                "thesis_unsolvable": r["verdict"] == "unsolvable"}
        if number not in r["theorems"]:
            return Verdict(True, f"verdict rests on {r['theorems']}, not {number}", data, applies=False)
        ok = r["agree"] is not False
        return Verdict(ok, f"{model}: thesis says {r['verdict']} ({', '.join(r['theorems'])}); "
                           f"symmetric-adversary obstruction "
                           f"{'found' if r['obstruction'].get('found') else 'not found'}", data)

    return check


def _no_axis_symmetric() -> st.SearchStrategy[Configuration]:
    kw: dict[str, Any] = dict(fixed_on_axis=None, robot_on_axis=None, robot_at_centre=None)
    return st.one_of(
        S.symmetric_configurations("mirror", transform=True, ks=[1, 3], fixed_on_axis=True,
                                   robot_on_axis=False, robot_at_centre=False),
        S.symmetric_configurations("mirror", transform=True, **kw),
        S.symmetric_configurations("rot2", fixed_at_centre=None, ks=[1, 2, 3]),
        S.symmetric_configurations("dih2", **kw), S.symmetric_configurations("rot3"),
        S.near_symmetric(S.symmetric_configurations("mirror", transform=True)))


def _fat_symmetric() -> st.SearchStrategy[Configuration]:
    return st.one_of(S.one_axis_configurations("I5", "n=km", ks=[1, 3]),
                     _one_axis_mix("n=km"))


FAT_SPACING = 5
"""The scale of the U4-like configurations: integer points 5 apart satisfy Chapter 6's model
assumptions for k = 1 and 3 (unit disks apart, fixed points at least 2(rho + 1) = 4.31 apart for
k = 3); the unscaled small-integer configurations of :func:`_fat_symmetric` mostly fail them, so
their verdict is ``open`` and they exercise nothing (4 of 100 examples did)."""


def _scaled(c: Configuration, s: int = FAT_SPACING) -> Configuration:
    return Configuration(tuple(r * s for r in c.robots), tuple(f * s for f in c.fixed), c.k,
                         name=f"{c.name} (x{s})")


def _fat_u4_like() -> st.SearchStrategy[Configuration]:
    """Where Theorem 6.3.1's criterion applies (U4: k odd, J3 = a fixed point on the y-axis, R
    symmetric about it with no robot on it), scaled by :data:`FAT_SPACING`. Only such
    configurations can exercise the claim (a verdict resting on 6.3.1); a configuration outside
    U4 that the obstruction finds unsolvable is a disagreement of thm-6.5.7's property, which
    samples :func:`_fat_symmetric`."""
    # robot_on_axis=False cannot hold with one robot (n = km = 1 puts it on the axis): such
    # draws are filtered out (U4 needs n even: R symmetric with R_y empty)
    return S.symmetric_configurations("mirror", "n=km", robot_on_axis=False,
                                      fixed_on_axis=True, ks=[1, 3]).filter(
        lambda c: all(sign(r.x) != 0 for r in c.robots)).map(_scaled)


_ALGORITHM_THEOREMS = frozenset({"thm-3.5.10", "thm-3.6.2", "thm-3.7.5", "thm-4.5.4",
                                 "thm-5.3.14", "thm-6.5.7"})
"""Theorems claiming that an algorithm solves the problem: the obstruction check only confirms
that no symmetric adversary defeats every algorithm (a necessary condition)."""


def _agree_property(claim: str, model: str, strategy, what: str) -> Property:
    partial = claim in _ALGORITHM_THEOREMS
    return Property(claim, f"obstruction-{model}",
                    f"{model}: on {what}, a verdict resting on {claim} agrees with the "
                    "independent symmetric-adversary obstruction (orbit counting over free "
                    "subgroups, kverify.classify.obstruction)"
                    + (" -- a necessary condition only" if partial else ""), strategy,
                    _classifier_agree(claim, model), partial=partial)


def _literal_property(claim: str, regime: str) -> Property:
    return Property(claim, "classifier-literal",
                    f"the classifier's one-axis verdict equals kverify's independent literal "
                    f"reading of the Chapter 3 criteria ({regime})",
                    lambda: _targeted(claim, regime), _classifier_literal(claim))


SIM_SEEDS = (0, 1)
SIM_MAX_EVENTS = 3000


def simulation_check(algorithm: str, seeds: tuple[int, ...] = SIM_SEEDS,
                     max_events: int = SIM_MAX_EVENTS,
                     readings: Any = None) -> Callable[[Configuration], Verdict]:
    """Run ``algorithm`` (ASYNC, seeded random adversary) where the classifier says solvable.

    Fails on a collision, a run that gets stuck or leaves a final configuration, i.e. when the
    algorithm theorem's conclusion visibly fails on that schedule; a run that only exhausts the
    event budget is inconclusive and passes (recorded in the data). The algorithm is built for
    ``readings`` (:mod:`kverify.algorithms.readings_ch3`); ``frames.scale`` decides whether the
    adversary draws a random scale per Look; under ``rho.m1=undefined`` an ``m = 1``
    configuration is a gap of the text (not exercised, counted in the data).
    """
    from ..readings import Readings

    chosen = readings if readings is not None else Readings()

    def check(c: Configuration) -> Verdict:
        from ..algorithms.registry import algorithm_goal, build_algorithm
        from ..classify import classify
        from ..engine.adversary import RandomAdversary
        from ..engine.schedulers import DEFAULT_MODEL
        from ..engine.simulation import goal_key, run_system
        from ..engine.semantics import System
        from ..numbers import Q

        v = classify(c, "one-axis")
        if v["verdict"] != "solvable":
            return Verdict(True, f"classifier says {v['verdict']}: nothing to simulate", applies=False)
        if c.m == 1 and chosen.get("rho.m1") == "undefined":
            return Verdict(True, "gap: rho is undefined for m = 1 (reading rho.m1=undefined): "
                                 "the algorithm has no radius", {"gap": "rho.m1"}, applies=False)
        fn = build_algorithm(algorithm, chosen)
        random_frames = chosen.get("frames.scale") == "random"
        all_stable = [True]
        for s in seeds:
            system = System(c.fixed, c.k, fn, DEFAULT_MODEL, Q(1, 10), "async")
            adv = RandomAdversary(s, p_reach=0.5, random_frames=random_frames)
            meta = {"algorithm": algorithm, "seed": s, "random_frames": random_frames,
                    "p_reach": 0.5, "p_min": 0.0, "readings": chosen.to_dict()}
            r = run_system(system, c, adv, max_events,
                           goal_key(system, c, algorithm_goal(algorithm)), meta)
            all_stable[0] = all_stable[0] and r.stable
            data = {"algorithm": algorithm, "seed": s, "m": c.m, "stopped": r.stopped,
                    "events": r.events, "readings": chosen.to_dict(),
                    "collisions": r.collisions[:3], "final": r.final, "stable": r.stable,
                    "theorems": v["theorems"]}
            if r.collisions or r.stopped in ("stuck", "final-left", "multiplicity"):
                data["trace"] = r.trace
                return Verdict(False, f"{algorithm} (async, seed {s}): stopped '{r.stopped}' "
                                      f"after {r.events} events with {len(r.collisions)} "
                                      "collision finding(s) on a configuration classified "
                                      "solvable", data)
        stable = all_stable[0]
        return Verdict(True, f"{algorithm}: stable final on seeds {list(seeds)}" if stable else
                       f"{algorithm}: event budget exhausted on some seed (inconclusive)",
                       applies=stable)

    return check


EPOCH_SEEDS = (0, 1, 2)
EPOCH_MAX_EVENTS = 4000




def _crossed(start: Point, f: Point, others: Sequence[Point], rr: Any) -> int:
    """How many of the circles ``C(f_u, rho)`` (centres ``others``) the segment ``start f``
    meets: the squared distance from ``f_u`` to the segment at most ``rho^2`` (exact)."""
    from ..geometry import dot

    d = f - start
    dd = norm2(d)
    n = 0
    for u in others:
        w = u - start
        t = dot(w, d)
        if sign(t) <= 0:
            dist2 = norm2(w)
        elif sign(t - dd) >= 0:
            dist2 = norm2(u - f)
        else:
            dist2 = norm2(w) - t * t / dd
        n += sign(dist2 - rr) <= 0
    return n


class _Epochs:
    """Epochs counted from an event: each ends when every one of the ``n`` robots has
    completed a cycle since it began (``count``: the epochs completed so far)."""

    def __init__(self, n: int) -> None:
        self.n, self.count = n, 0
        self.seen: set[int] = set()

    def cycle(self, robot: int) -> None:
        """Robot ``robot`` completed a cycle."""
        self.seen.add(robot)
        if len(self.seen) == self.n:
            self.count, self.seen = self.count + 1, set()


def epoch_check(start: str = "candidate", seeds: tuple[int, ...] = EPOCH_SEEDS,
                max_events: int = EPOCH_MAX_EVENTS) -> Callable[[Configuration], Verdict]:
    """The epoch counts of the Observations of Section 3.5 (seed line 911), under rigid motion.

    AlgorithmOneAxis runs on a configuration the classifier calls solvable, ASYNC, every move
    reaching its destination (``p_reach = 1``: rigid motion), one run per seed. An *epoch* is
    the shortest stretch in which every robot completes a cycle (Section 3.5, "the time interval
    in which all the robots ... have performed their LCM cycles at least once"). "Within j
    epochs" of an event is counted in epochs that start at that event (:class:`_Epochs`): the
    bounded event comes no later than the end of the j-th (the global epochs from time 0
    (:attr:`kverify.engine.state.State.epochs`) for the whole run). Checked on each run that
    becomes final within the budget:

    * **each candidate** -- a robot is *the candidate* while the algorithm, run on the current
      configuration in its frame, moves it; its journey starts when it becomes the candidate
      (``start="candidate"``, reading ``epochs.start``) or at its first Look as the candidate
      that moves it (``"look"``), and ends at the first configuration in which it is no longer
      the candidate and stands on a circle ``C(f, rho)`` (its target ``f``). Observation 1: a
      journey whose straight segment to ``f`` meets no circle saturated at the start takes at
      most one epoch; Observation 2 and the sentence after them: one that meets ``c`` saturated
      circles at most ``1 + 2c`` (three for one), and at most ``2m - 1``;
    * **each target** -- from one event at which the number of saturated circles grows to the
      next, at most ``k (2m - 1)`` epochs;
    * **the whole run** -- at most ``m k (2m - 1)`` epochs complete before the configuration is
      final (the ``O(m^2 k)`` with the observations' constants).

    Journeys that end with the robot off every circle (it stopped being the candidate) are
    counted in the data, not bounded.
    """
    def check(c: Configuration) -> Verdict:
        from ..algorithms.registry import algorithm_goal, build_algorithm
        from ..classify import classify
        from ..engine.adversary import RandomAdversary
        from ..engine.frames import IDENTITY
        from ..engine.schedulers import DEFAULT_MODEL
        from ..engine.semantics import System
        from ..engine.simulation import goal_key
        from ..engine.snapshot import take_snapshot
        from ..numbers import Q
        from ..readings import Readings

        if c.n != c.k * c.m:
            return Verdict(True, "n != km: the observations count targets of n = km",
                           applies=False)
        if c.m == 1:
            # rho is undefined for m = 1 (reading rho.m1); kverify's fallback, rho = 1 in the
            # observing robot's unit, changes with every random frame, so the candidate creeps
            return Verdict(True, "m = 1: rho undefined in the text (rho.m1), not exercised",
                           applies=False)
        v = classify(c, "one-axis")
        if v["verdict"] != "solvable":
            return Verdict(True, f"classifier says {v['verdict']}: nothing to run",
                           applies=False)
        fn = build_algorithm("one-axis", Readings())
        per_target, total = c.k * (2 * c.m - 1), c.m * c.k * (2 * c.m - 1)
        spans: list[int] = []
        journeys: list[tuple[int, int]] = []          # (saturated circles crossed, epochs)
        abandoned = 0
        finals = 0
        moving: dict[tuple, frozenset[int]] = {}

        def candidates(pos: tuple[Point, ...]) -> frozenset[int]:
            hit = moving.get(pos)
            if hit is None:
                hit = moving[pos] = frozenset(
                    i for i in range(len(pos)) if not fn(take_snapshot(
                        pos, None, i, c.fixed, c.k, DEFAULT_MODEL, IDENTITY)).is_stay())
            return hit

        for s in seeds:
            system = System(c.fixed, c.k, fn, DEFAULT_MODEL, Q(1, 10), "async")
            rho = system.model.rho(c.fixed, c.k)
            if rho is None:
                return Verdict(True, "rho undefined for this F", applies=False)
            rr = rho * rho
            is_final = system.model.goal_test(
                goal_key(system, c, algorithm_goal("one-axis")), system.fixed, system.k)
            adv = RandomAdversary(s, p_reach=1.0, random_frames=True)
            state = system.initial_state(c)

            def on(p: Point) -> list[int]:
                return [j for j, f in enumerate(c.fixed) if sign(norm2(p - f) - rr) == 0]

            def saturated(pos: tuple[Point, ...]) -> list[int]:
                return [j for j, f in enumerate(c.fixed)
                        if sum(1 for r in pos if sign(norm2(r - f) - rr) == 0) >= c.k]

            mark, sat = _Epochs(c.n), len(saturated(state.positions()))
            # robot -> (epochs since its start, position at the start, saturated circles then);
            # under "look" a candidate waits in `pending` for its moving Look
            journey: dict[int, tuple[_Epochs, Point, list[int]]] = {}
            pending: set[int] = set()
            cand = candidates(state.positions())
            if start == "candidate":
                for i in cand:
                    journey[i] = (_Epochs(c.n), state.positions()[i],
                                  saturated(state.positions()))
            else:
                pending |= cand
            done = is_final(state.positions())
            while not done and state.events < max_events:
                ev = adv.next_event(system, state)
                step = system.apply(state, ev)
                before = state.positions()
                state = step.state
                if step.issues:
                    break
                pos = state.positions()
                if ev.kind == "look" and ev.robot in pending and \
                        not state.robots[ev.robot].is_standing():
                    pending.discard(ev.robot)
                    journey[ev.robot] = (_Epochs(c.n), pos[ev.robot], saturated(pos))
                if ev.kind == "move" and ev.end:
                    mark.cycle(ev.robot)
                    for e0, _, _ in journey.values():
                        e0.cycle(ev.robot)
                if ev.kind != "move" or pos == before:
                    continue
                now_cand = candidates(pos)
                for i in list(journey):
                    if i in now_cand:
                        continue
                    e0, p0, sat0 = journey.pop(i)
                    at = on(pos[i])
                    if not at:
                        abandoned += 1
                        continue
                    f = at[0]
                    crossed = _crossed(p0, c.fixed[f], [c.fixed[u] for u in sat0 if u != f],
                                       rr)
                    took = e0.count
                    journeys.append((crossed, took))
                    bound = min(1 + 2 * crossed, 2 * c.m - 1)
                    if took > bound:
                        return Verdict(False, f"seed {s}: a candidate whose path meets "
                                              f"{crossed} saturated circle(s) took {took} "
                                              f"epochs (> {bound}) under rigid motion "
                                              f"(epochs.start={start})",
                                       {"seed": s, "journeys": journeys, "spans": spans,
                                        "events": state.events, "robot": i})
                pending &= now_cand
                for i in now_cand - cand:
                    if start == "candidate":
                        journey[i] = (_Epochs(c.n), pos[i], saturated(pos))
                    else:
                        pending.add(i)
                cand = now_cand
                now = len(saturated(pos))
                if now > sat:
                    spans.append(mark.count)
                    if spans[-1] > per_target:
                        return Verdict(False, f"seed {s}: a target took {spans[-1]} epochs "
                                              f"(> k(2m-1) = {per_target}) under rigid motion",
                                       {"seed": s, "spans": spans, "events": state.events})
                    mark, sat = _Epochs(c.n), now
                done = is_final(pos)
            if not done:
                continue
            finals += 1
            if state.epochs > total:
                return Verdict(False, f"seed {s}: final after {state.epochs} epochs (> m k "
                                      f"(2m-1) = {total}) under rigid motion",
                               {"seed": s, "spans": spans, "epochs": state.epochs})
        if not finals:
            return Verdict(True, f"no seed became final within {max_events} events "
                                 "(inconclusive)", applies=False)
        return Verdict(True, f"{finals} rigid run(s) final; journeys (crossed, epochs) "
                             f"{journeys}, {abandoned} abandoned; targets took {spans} epochs "
                             f"(bound {per_target}), runs within {total}",
                       {"spans": spans, "journeys": journeys, "abandoned": abandoned})

    return check


_START_TEXT = {"candidate": "when it becomes the candidate",
               "look": "its first moving Look as the candidate"}

SIM_READINGS = ("rho.m1", "frames.scale", "subproc-3.1.line46")
"""The readings a simulation property depends on (the claims runner varies the first two)."""


def _simulation_property(claim: str, algorithm: str, regime: str,
                         readings: Any = None) -> Property:
    from ..readings import Readings

    chosen = readings if readings is not None else Readings()
    return Property(claim, f"simulate-{algorithm}",
                    f"{algorithm} under a fair seeded ASYNC adversary (seeds {list(SIM_SEEDS)}, "
                    f"<= {SIM_MAX_EVENTS} events) reaches a stable final configuration without "
                    f"collisions from one-axis configurations with {regime} that the classifier "
                    "calls solvable -- a necessary condition only",
                    lambda: _small_one_axis(regime),
                    simulation_check(algorithm, readings=chosen), cap=20, partial=True,
                    reading_names=SIM_READINGS,
                    variant=lambda r: _simulation_property(claim, algorithm, regime, r),
                    readings=tuple(chosen.resolved(SIM_READINGS).items()))


def _small_one_axis(regime: str) -> st.SearchStrategy[Configuration]:
    return st.one_of(*[S.one_axis_configurations(cls, regime, max_k=2, bound=5)
                       for cls in ONE_AXIS_CLASSES])


def _coloured(c: Configuration) -> dict:
    pts: dict = {}
    for p in c.robots:
        pts[p] = pts.get(p, "") + "r"
    for f in c.fixed:
        pts[f] = pts.get(f, "") + "f"
    return pts


def _maps_onto(pts: dict, g) -> bool:
    return all(pts.get(g.apply(p)) == col for p, col in pts.items())


def brute_symmetries(c: Configuration) -> tuple[bool, bool]:
    """(has a line of symmetry, has a nontrivial rotation) of ``C``, by brute force.

    Independent of :mod:`kverify.symmetry`: every automorphism fixes the centroid ``z`` of
    ``R`` (and of ``F``) and maps a reference point ``a != z`` (a fixed point, else a robot) to
    a point ``b`` of the same colour at the same distance from ``z``; the reflection in the
    perpendicular bisector of ``ab`` (or in the line ``za`` when ``b = a``) and the rotation
    about ``z`` taking ``a`` to ``b`` are the only candidates for each ``b``. Exact throughout.
    """
    from ..geometry import Point, centroid, cross, dot, reflection, rotation

    pts = _coloured(c)
    z = centroid(list(c.fixed))
    refs = [p for p in c.fixed if p != z] or [p for p in c.robots if p != z]
    if not refs:
        return True, True                      # everything at one point: O(2)
    a = refs[0]
    u = a - z
    line = rot = False
    for b, col in pts.items():
        w = b - z
        if col != pts[a] or sign(norm2(w) - norm2(u)) != 0:
            continue
        axis = u if b == a else (u + w if sign(norm2(u + w)) != 0 else Point(-u.y, u.x))
        line = line or _maps_onto(pts, reflection(z, axis))
        if b != a:
            n2 = norm2(u)
            g = rotation(z, dot(u, w) / n2, cross(u, w) / n2)
            rot = rot or _maps_onto(pts, g)
    return line, rot


def _lemma_views(which: str) -> Callable[[Configuration], Verdict]:
    def check(c: Configuration) -> Verdict:
        from ..symmetry.views import lemma_421_line_of_symmetry, lemma_422_rotational

        z = c.centroid()
        if all(p == z for p in c.robots + c.fixed):
            return Verdict(True, "every point at F_c: views undefined (Section 4.2.1)",
                           applies=False)
        line, rot = brute_symmetries(c)
        want = line if which == "line" else rot
        got = (lemma_421_line_of_symmetry(c) if which == "line" else lemma_422_rotational(c))
        what = "a line of symmetry" if which == "line" else "rotational symmetry"
        return Verdict(got == want, f"views say {what}: {got}; brute force: {want}",
                       {"views": got, "brute_force": want})

    return check


def _any_symmetry() -> st.SearchStrategy[Configuration]:
    return st.one_of(S.asymmetric_configurations(max_m=3),
                     st.sampled_from(S.SYMMETRIES[1:]).flatmap(
                         lambda s: S.symmetric_configurations(s, transform=True)),
                     S.near_symmetric(S.symmetric_configurations("dih2", transform=True)))


def _observation(claim: str, pred: Callable[[Configuration], bool],
                 what: str) -> Callable[[Configuration], Verdict]:
    """Observation of Section 4.4.1.4: ``pred(c)`` implies solvable; a symmetric-adversary
    obstruction would refute it (the thesis's own verdict is also reported)."""

    def check(c: Configuration) -> Verdict:
        from ..classify import classify

        if not pred(c) or c.n != c.k * c.m:
            return Verdict(True, f"not {what} (or n != km)", applies=False)
        r = classify(c, "no-axis")
        found = r["obstruction"].get("found")
        data = {"verdict": r["verdict"], "obstruction_found": found, "theorems": r["theorems"]}
        ok = r["verdict"] == "solvable" and not found
        return Verdict(ok, f"{what}: thesis verdict {r['verdict']}, symmetric-adversary "
                           f"obstruction {'found' if found else 'not found'}", data)

    return check


_SLACK = ("thm-3.7.1", "thm-3.7.2", "thm-3.7.3", "thm-3.7.4")
_CLASSES = {"thm-3.7.1": "I4", "thm-3.7.2": "I5", "thm-3.7.3": "I5", "thm-3.7.4": "I5"}
_KS = {"thm-3.7.1": None, "thm-3.7.2": [2, 4], "thm-3.7.3": [1], "thm-3.7.4": [3],
       "thm-3.3.1": [1, 3], "thm-3.6.1": [1, 3]}


def _targeted(claim: str, regime: str) -> st.SearchStrategy[Configuration]:
    """Configurations where ``claim``'s criterion can apply, mixed with all classes."""
    cls = _CLASSES.get(claim, "I5")
    return st.one_of(S.one_axis_configurations(cls, regime, max_k=4, ks=_KS.get(claim),
                                               max_fixed_orbits=4),
                     _one_axis_mix(regime))


def _build() -> dict[str, list[Property]]:
    props: dict[str, list[Property]] = {}

    def add(p: Property) -> None:
        props.setdefault(p.claim, []).append(p)

    for claim in _SLACK:
        add(_orbit_property(claim, _CLASSES[claim]))
        add(_literal_property(claim, "n<km"))
        add(_agree_property(claim, "one-axis", lambda c=claim: _targeted(c, "n<km"),
                            "one-axis configurations with n < km"))
    add(_agree_property("thm-3.7.5", "one-axis", lambda: _one_axis_mix("n<km"),
                        "one-axis configurations with n < km"))
    for claim, regime, alg in (("thm-3.3.1", "n=km", "thm-3.5.10"),
                               ("thm-3.6.1", "n>km", "thm-3.6.2")):
        add(_literal_property(claim, regime))
        for cid in (claim, alg):
            add(_agree_property(cid, "one-axis", lambda c=claim, r=regime: _targeted(c, r),
                                f"one-axis configurations with {regime}"))
    for cid, alg, regime in (("thm-3.5.10", "one-axis", "n=km"),
                             ("thm-3.6.2", "surplus", "n>km"), ("thm-3.7.5", "slack", "n<km"),
                             ("thm-3.8.3", "kepf", "n=km"), ("thm-3.8.1", "kepf", "n=km")):
        add(_simulation_property(cid, alg, regime))
    for start in ("candidate", "look"):
        add(Property("obs-3.5-epochs", f"rigid-epochs[{EPOCH_START}={start}]",
                     f"AlgorithmOneAxis under a fair seeded ASYNC adversary with rigid moves "
                     f"(seeds {list(EPOCH_SEEDS)}, <= {EPOCH_MAX_EVENTS} events) on one-axis "
                     "configurations with n = km and m >= 2 that the classifier calls "
                     "solvable: each candidate within 1 + 2c epochs (c saturated circles on "
                     "its straight path) and 2m - 1, each target within k(2m-1), the run within "
                     f"m k(2m-1); a candidate's epochs counted from {_START_TEXT[start]}",
                     lambda: _small_one_axis("n=km"), epoch_check(start), cap=60,
                     reading_names=(EPOCH_START,), readings=((EPOCH_START, start),)))
    for cid in ("thm-4.3.1", "thm-4.5.4"):
        add(_agree_property(cid, "no-axis", _no_axis_symmetric,
                            "symmetric and near-symmetric configurations"))
    for cid in ("thm-5.3.1", "thm-5.3.14"):
        add(_agree_property(cid, "opaque-complete", _no_axis_symmetric,
                            "symmetric and near-symmetric configurations"))
    add(_agree_property("thm-6.3.1", "fat-one-axis", _fat_u4_like,
                        "mirror-symmetric configurations with k odd, a fixed point and no robot "
                        f"on the y-axis (U4), scaled by {FAT_SPACING}"))
    add(_agree_property("thm-6.5.7", "fat-one-axis", _fat_symmetric,
                        "one-axis configurations with n = km"))
    add(Property("lem-4.2.1", "views-vs-brute-force",
                 "Lemma 4.2.1 (kverify.symmetry.views): a line of symmetry exists iff "
                 "V+(p) = V-(q) for some p, q -- against an independent brute-force search",
                 _any_symmetry, _lemma_views("line")))
    add(Property("lem-4.2.2", "views-vs-brute-force",
                 "Lemma 4.2.2 (kverify.symmetry.views): rotational symmetry iff V+(p) = V+(q) "
                 "for distinct p, q -- against an independent brute-force search",
                 _any_symmetry, _lemma_views("rotation")))
    even = st.one_of(*[S.symmetric_configurations(s, transform=True, ks=[2, 4])
                       for s in ("mirror", "rot2", "rot3", "dih2", "dih3")])
    add(Property("obs-4.4.1.4-1", "obstruction-even-k",
                 "Observation 1: with k even, no symmetric-adversary obstruction exists and the "
                 "no-axis verdict is solvable -- a necessary condition only",
                 lambda: even, _observation("obs-4.4.1.4-1", lambda c: c.k % 2 == 0, "k even"),
                 partial=True))
    add(Property("obs-4.4.1.4-2", "obstruction-odd-m",
                 "Observation 2: with |F| odd, no symmetric-adversary obstruction exists and "
                 "the no-axis verdict is solvable -- a necessary condition only",
                 _no_axis_symmetric,
                 _observation("obs-4.4.1.4-2", lambda c: c.m % 2 == 1, "|F| odd"), partial=True))
    add(Property(
        "def-3.2-radius", "radius-gaps", "rho = min(rho_1, rho_2)/3 keeps circles >= rho apart "
        "and off-axis circles >= 2 rho off the y-axis (exact)",
        lambda: st.one_of(S.asymmetric_configurations(),
                          S.symmetric_configurations("mirror", fixed_on_axis=None)),
        _radius_one_axis))
    add(Property(
        "def-4.2-radius", "radius-gaps", "rho = rho_1/3 keeps circles >= rho apart (exact, "
        "configurations moved by exact isometries)",
        lambda: S.symmetric_configurations("rot3", transform=True), _radius_no_axis))
    return props


PROPERTIES: dict[str, list[Property]] = _build()
"""The registered properties: claim id -> list of properties (searched in this order)."""


def get_property(claim: str, name: str | None = None) -> list[Property]:
    """The properties of ``claim`` (only the one called ``name`` when given)."""
    from ..errors import InputError

    props = PROPERTIES.get(claim)
    if not props:
        raise InputError(None, "--claim", f"no search property for {claim!r} (known: "
                         f"{', '.join(sorted(PROPERTIES))})")
    if name is None:
        return props
    chosen = [p for p in props if p.name == name]
    if not chosen:
        raise InputError(None, "--property", f"{claim} has no property {name!r} (known: "
                         f"{', '.join(p.name for p in props)})")
    return chosen
