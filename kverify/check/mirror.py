"""The mirror-symmetric adversary of the impossibility proofs (Theorems 3.3.1 and 4.3.1).

The proof of Theorem 3.3.1 (seed text line ~441) fixes the scheduler: SSYNC, and "whenever a
robot r is activated, phi(r) is also activated"; r and phi(r) have "opposite notions of positive
x-axis direction", so their views are identical, their destinations and paths are mirror images,
and with non-rigid motion "if they travel the same distance, their final positions would be
mirror images". Theorem 4.3.1 (line ~1212) uses the same setting with any line of symmetry L of
``R(0) u F`` that meets F and no robot.

:class:`MirrorAdversary` explores exactly these schedules: each action activates a nonempty set
of mirror pairs ``{r, phi(r)}``; robot ``r`` takes a frame ``M`` of the engine's family and
``phi(r)`` the mirrored frame ``M A^-1`` (``A`` the linear part of the reflection), both take the
same plan choice and stop at the same fraction of their (equally long) paths. The checked
invariant is the proof's claim "no algorithm can break the symmetry under this setup": the
configuration stays symmetric about the axis, and no final configuration is reached.

Layer 6 (check).
"""

from __future__ import annotations

from itertools import combinations, product
from typing import Any, Iterator

from ..configuration import Configuration
from ..errors import InputError
from ..geometry import Isometry
from ..numbers import Q
from .protocol import Property
from .robots import RobotSystem, Round

__all__ = ["MirrorAdversary", "one_axis_mirror", "mirror_pairs"]


def one_axis_mirror(config: Configuration) -> Isometry:
    """The reflection in the y-axis of Section 3.2 (the vertical line through ``F_c``).

    Examples
    --------
    >>> from kverify.geometry import pt
    >>> c = Configuration((pt(1, 1), pt(3, 1)), (pt(2, 0), pt(2, 5)), 1)
    >>> one_axis_mirror(c).apply(pt(1, 1)), mirror_pairs(c, one_axis_mirror(c))
    (Point(3, 1), [(0, 1)])
    """
    from ..symmetry.one_axis_frame import y_axis_x

    x0 = y_axis_x(config.fixed)
    return Isometry(Q(-1), Q(0), Q(0), Q(1), 2 * x0, Q(0))


def mirror_pairs(config: Configuration, sigma: Isometry) -> list[tuple[int, int]]:
    """The pairs ``(i, phi(i))``, ``i < phi(i)``; :class:`InputError` when the setting of the
    proof does not apply (``R u F`` not symmetric under ``sigma``, or a robot on the axis)."""
    where = {p: i for i, p in enumerate(config.robots)}
    if any(sigma.apply(f) not in set(config.fixed) for f in config.fixed):
        raise InputError(None, "--symmetric-adversary", "the fixed points are not symmetric "
                                                         "about the axis")
    if not any(sigma.apply(f) == f for f in config.fixed):
        raise InputError(None, "--symmetric-adversary", "no fixed point on the axis (the "
                                                         "theorems need L n F nonempty)")
    pairs = []
    for i, p in enumerate(config.robots):
        j = where.get(sigma.apply(p))
        if j is None:
            raise InputError(None, "--symmetric-adversary",
                             f"r{i} has no mirror image: R is not symmetric about the axis")
        if j == i:
            raise InputError(None, "--symmetric-adversary",
                             f"r{i} lies on the axis (the theorems need L n R(0) empty)")
        if i < j:
            pairs.append((i, j))
    return pairs


class MirrorAdversary(RobotSystem):
    """SSYNC schedules activating mirror pairs together with mirrored frames and equal travel.

    Parameters
    ----------
    system : kverify.engine.System
        Built with ``scheduler="ssync"``.
    config : Configuration
    algorithm_name : str
    sigma : Isometry, optional
        The reflection (default: the one-axis y-axis of Section 3.2).
    """

    def __init__(self, system: Any, config: Configuration, algorithm_name: str,
                 sigma: Isometry | None = None) -> None:
        super().__init__(system, config, algorithm_name, liveness=False)
        self.sigma = sigma if sigma is not None else one_axis_mirror(config)
        self.pairs = mirror_pairs(config, self.sigma)

    def _partner_frame(self, frame: Any) -> Any:
        from ..engine.frames import Frame

        a, b, c, d = frame.m
        s = self.sigma  # M' = M A^-1 = M A (A is an involution)
        m = (a * s.a + b * s.c, a * s.b + b * s.d, c * s.a + d * s.c, c * s.b + d * s.d)
        return Frame(frame.scale, m)

    def _pair_looks(self, state: Any, i: int, j: int) -> list[tuple]:
        from ..engine.semantics import Event

        out, seen = [], set()
        for frame in self.frames:
            plan, dests = self.system.plan(state, i, frame)
            for c, choice in enumerate(plan.choices):
                if (dests[c], choice.light) in seen:
                    continue
                seen.add((dests[c], choice.light))
                out.append((Event("look", i, frame, c),
                            Event("look", j, self._partner_frame(frame), c)))
        return out

    def _pair_moves(self, mid: Any, i: int, j: int) -> list[tuple]:
        from ..engine.semantics import Event

        from ..numbers import ValueKey

        # fractions as ValueKeys: exact equality, hashed by value without a minimal polynomial
        # (a stop at exactly delta along a path beyond the tower of square roots)
        mi = {ValueKey(e.frac) for e in self._move_options(mid, i, allow_open=False)}
        mj = {ValueKey(e.frac) for e in self._move_options(mid, j, allow_open=False)}
        return [(Event("move", i, frac=f, end=True), Event("move", j, frac=f, end=True))
                for f in sorted((v.x for v in mi & mj))]

    def actions(self, state: Any) -> list:
        self._cache_state, self._cache = state, {}
        return list(self._pair_rounds(state))

    def _pair_rounds(self, state: Any) -> Iterator[Round]:
        for size in range(1, len(self.pairs) + 1):
            for chosen in combinations(self.pairs, size):
                looks = [self._pair_looks(state, i, j) for i, j in chosen]
                for combo in product(*looks):
                    evs = sorted((e for pair in combo for e in pair), key=lambda e: e.robot)
                    mid, events = self._apply_events(state, evs)
                    mid, events = self._go(mid, events)
                    moves = [self._pair_moves(mid[0], i, j) for i, j in chosen]
                    robots = tuple(sorted(x for pair in chosen for x in pair))
                    for mv in product(*moves):
                        ms = sorted((e for pair in mv for e in pair), key=lambda e: e.robot)
                        yield Round(tuple(events) + tuple(ms), robots)

    def symmetric(self, state: Any) -> Any:
        """The proof's invariant: the robot positions are symmetric about the axis, pairwise."""
        pos = self.positions(state)
        for i, j in self.pairs:
            if not self.sigma.apply(pos[i]) == pos[j]:
                return (f"symmetry broken: r{j} at ({', '.join(pos[j].strs())}) is not the "
                        f"mirror image of r{i} at ({', '.join(pos[i].strs())})")
        return True

    def properties(self) -> list[Property]:
        return [
            Property.always("configuration stays symmetric about the axis",
                            lambda m, s: m.symmetric(s), "thm-3.3.1"),
            Property.always("no final configuration is reached",
                            lambda m, s: not m.is_final(s) or "a final configuration was "
                            "reached under the symmetric adversary", "thm-3.3.1"),
            Property.sometimes("a multiplicity point is created",
                               lambda m, s: len(set(m.positions(s))) < len(s.robots)),
            Property.sometimes("a robot reaches the axis",
                               lambda m, s: any(m.sigma.apply(p) == p
                                                for p in m.positions(s))),
        ]

