"""Model ``no-axis`` (Chapter 4): completely disoriented point robots.

* Classes (Section 4.2.2), decided on F alone: FASYM (F asymmetric), FREFL (exactly one line of
  symmetry), FCHIR (rotations, no line of symmetry), FMULT (several lines). ``m = 1`` has
  infinitely many lines of symmetry and is FMULT (docs/interpretations.md, 4.2.2).
* Theorem 4.3.1: ``C(0) in FREFL u FMULT``, a line of symmetry L of ``R(0) u F`` (robots to
  robots, fixed points to fixed points) with ``L n F != {}`` and ``L n R(0) = {}``, and k odd:
  unsolvable. Otherwise (n = km) Theorem 4.5.4 (AlgorithmNoAxis) claims solvable.
* Observations 1-3 (Section 4.4.1.4): k even, |F| odd, or ``L' = {}`` give solvable; they are
  recorded in the witness so that a disagreement can be traced to the observation it refutes.
* Chapter 4 is stated for n = km; for n != km the verdict is ``open``.

Layer 3 (models).

Examples
--------
>>> from kverify.configuration import Configuration
>>> from kverify.geometry import pt
>>> c = Configuration(robots=(pt(-1, 1), pt(1, 1)), fixed=(pt(0, 2), pt(0, -2)), k=1)
>>> v = thesis_verdict(c)
>>> v.cls, v.verdict, v.theorems
('FMULT', 'unsolvable', ('4.3.1',))
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from ..configuration import Configuration
from ..geometry import Isometry, Point
from ..numbers import to_str
from ..symmetry.notions import NoAxisClass
from .keys import ThesisVerdict

__all__ = ["NoAxisFacts", "no_axis_facts", "symmetry_lines", "fixed_class", "thesis_verdict", "crit_4_3_1",
           "LineInfo", "observations", "permuter"]


@dataclass(frozen=True)
class LineInfo:
    """A line of symmetry of the whole configuration with what lies on it."""

    point: Point
    direction: Point
    fixed_on: tuple[int, ...]
    robots_on: tuple[int, ...]

    def to_dict(self) -> dict[str, Any]:
        return {"point": [to_str(self.point.x), to_str(self.point.y)],
                "direction": [to_str(self.direction.x), to_str(self.direction.y)],
                "fixed_on_L": [f"f{j}" for j in self.fixed_on],
                "robots_on_L": [f"r{i}" for i in self.robots_on]}


@dataclass(frozen=True)
class NoAxisFacts:
    """What Chapter 4 reads off a configuration (computed once per configuration)."""

    cls: str
    f_order: int                  # |Aut(F)| (0 for the infinite group, m = 1)
    f_rotation_order: int
    l_prime: tuple[LineInfo, ...] | None   # lines of symmetry of F meeting F (None: infinitely many)
    config_lines: tuple[LineInfo, ...]     # lines of symmetry of R u F
    n: int
    m: int
    k: int


def fixed_class(order: int, rotation_order: int, n_reflections: int, infinite: bool
                ) -> NoAxisClass:
    """FASYM / FREFL / FCHIR / FMULT from the group of F (Section 4.2.2).

    Examples
    --------
    >>> fixed_class(1, 1, 0, False), fixed_class(2, 1, 1, False), fixed_class(3, 3, 0, False)
    ('FASYM', 'FREFL', 'FCHIR')
    >>> fixed_class(8, 4, 4, False), fixed_class(0, 0, 0, True)
    ('FMULT', 'FMULT')
    """
    if infinite or n_reflections >= 2:
        return NoAxisClass.FMULT
    if n_reflections == 1:
        return NoAxisClass.FREFL
    return NoAxisClass.FCHIR if rotation_order > 1 else NoAxisClass.FASYM


def permuter(g: Any) -> Any:
    """``e -> permutation of g.points`` with one lookup table per group (rational input);
    falls back to ``g.permutation`` for algebraic coordinates."""
    pts, cols = g.points, g.colours
    if not all(p.is_rational() for p in pts):
        return g.permutation
    table = {(p.x, p.y, col): i for i, (p, col) in enumerate(zip(pts, cols))}

    def perm(e: Isometry) -> tuple[int, ...]:
        out = []
        for p, col in zip(pts, cols):
            q = e.apply(p)
            out.append(table[(q.x, q.y, col)])
        return tuple(out)

    return perm


def _lines(g, c: Configuration, with_robots: bool) -> tuple[LineInfo, ...]:
    out = []
    perm_of = permuter(g)
    for refl, axis in zip(g.reflections, g.axes):
        perm = perm_of(refl)
        if with_robots:
            fixed_on = tuple(j for j in range(c.m) if perm[c.n + j] == c.n + j)
            robots_on = tuple(i for i in range(c.n) if perm[i] == i)
        else:
            fixed_on = tuple(j for j in range(c.m) if perm[j] == j)
            robots_on = tuple(i for i, r in enumerate(c.robots) if refl.apply(r) == r)
        out.append(LineInfo(axis.point, axis.direction, fixed_on, robots_on))
    return tuple(out)


def symmetry_lines(g, c: Configuration, with_robots: bool) -> tuple[LineInfo, ...]:
    """The lines of symmetry of the group ``g`` (of ``R u F`` with ``with_robots``, else of
    ``F``) with the fixed points and robots on each (as in :func:`no_axis_facts`)."""
    return _lines(g, c, with_robots)


def no_axis_facts(c: Configuration, config_group=None, f_group=None) -> NoAxisFacts:
    """Compute :class:`NoAxisFacts`; pass precomputed groups to avoid recomputing them."""
    from ..symmetry import configuration_group, fixed_group

    fg = f_group if f_group is not None else fixed_group(c)
    cg = config_group if config_group is not None else configuration_group(c, lights=False)
    infinite_f = fg.is_infinite()
    cls = fixed_class(fg.order, fg.rotation_order, len(fg.reflections), infinite_f)
    l_prime = None if infinite_f else tuple(li for li in _lines(fg, c, False) if li.fixed_on)
    if cg.is_infinite():
        cfg_lines: tuple[LineInfo, ...] = ()
    else:
        cfg_lines = _lines(cg, c, True)
    return NoAxisFacts(cls, fg.order, fg.rotation_order, l_prime, cfg_lines, c.n, c.m, c.k)


def crit_4_3_1(fa: NoAxisFacts) -> dict[str, Any] | None:
    """Theorem 4.3.1 literally: FREFL u FMULT, a line L of symmetry of R u F with
    ``L n F != {}``, ``L n R = {}``, and k odd. Returns the witness line(s) or None."""
    if fa.cls not in ("FREFL", "FMULT") or fa.k % 2 == 0:
        return None
    lines = [li for li in fa.config_lines if li.fixed_on and not li.robots_on]
    if not lines:
        return None
    return {"class": fa.cls, "k": fa.k, "L": lines[0].to_dict(),
            "all_L": [li.to_dict() for li in lines]}


def observations(fa: NoAxisFacts) -> list[str]:
    """Which of Observations 1-3 (Section 4.4.1.4) claim solvability for this configuration."""
    out = []
    if fa.k % 2 == 0:
        out.append("Observation 1 (k even)")
    if fa.m % 2 == 1:
        out.append("Observation 2 (|F| odd)")
    if fa.l_prime is not None and not fa.l_prime:
        out.append("Observation 3 (L' empty)")
    return out


def thesis_verdict(c: Configuration, facts: NoAxisFacts | None = None,
                   model: str = "no-axis") -> ThesisVerdict:
    """The verdict of Chapter 4 (Theorem 4.3.1 / Theorem 4.5.4; ``open`` when n != km)."""
    fa = facts if facts is not None else no_axis_facts(c)
    hit = crit_4_3_1(fa)
    base = {"class": fa.cls, "observations": observations(fa), "criterion_4.3.1": hit is not None}
    if fa.n != fa.k * fa.m:
        return ThesisVerdict(model, fa.cls, "open", (),
                             f"Chapter 4 is stated for n = km (here n = {fa.n}, km = "
                             f"{fa.k * fa.m}); no result of the thesis covers this instance",
                             {**base, **({"L": hit["L"]} if hit else {})}, symmetric=False)
    if hit is not None:
        return ThesisVerdict(model, fa.cls, "unsolvable", ("4.3.1",),
                             f"C(0) in {fa.cls}, L is a line of symmetry of R u F through a "
                             f"fixed point and no robot, and k = {fa.k} is odd (Theorem 4.3.1)",
                             {**base, **hit})
    return ThesisVerdict(model, fa.cls, "solvable", ("4.5.4",),
                         "the criterion of Theorem 4.3.1 fails, so AlgorithmNoAxis applies "
                         "(Theorem 4.5.4, Definition 4.3.2)", base)
