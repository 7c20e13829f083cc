"""OpaqueAlgorithm1 (Algorithm 5.1, Section 5.3.3, seed lines 1838-1955): opaque, disoriented,
oblivious, silent point robots with complete knowledge of the fixed points (model
``opaque-complete``).

* :class:`O1View` -- a snapshot with the derived notions of :mod:`.opaque_notions`.
* :func:`p1` ... :func:`p13` -- the phase conditions of Table 5.1 (line 1858), as the deciding
  robot evaluates them (reading ``opaque.whole-config``).
* :func:`phase1`, :func:`phase2`, :func:`phase3`, :func:`final_phase` -- Section 5.3.3.1
  (lines 1872-1899); :func:`phase_of` resolves overlaps in the order of Algorithm 5.1.
* :func:`m1`, :func:`m21`, :func:`m22`, :func:`m23`, :func:`m3` -- Section 5.3.3.2 (lines
  1901-1942); :data:`TABLE_5_2` -- the phase transitions (line 1944).
* :func:`opaque_algorithm_1` -- Algorithm 5.1 (line 1946).

Steps the text leaves undefined for a configuration raise :class:`.opaque_notions.Undefined`
inside, and the algorithm returns a null move whose reason starts with ``"undefined:"`` (a
finding; the model checker reports the deadlock it causes with its trace). The readings are
registered here and in :mod:`.opaque_notions`; docs/interpretations.md, sections 5.3.x.

Examples
--------
>>> from kverify.geometry import pt, ORIGIN
>>> from kverify.algorithms.base import Snapshot
>>> F = (pt(-4, -4), pt(8, -4), pt(-4, 8))          # F_c = (0, 0), FREFL, k = 1
>>> s = Snapshot(robots=(ORIGIN, pt(3, 3), pt(6, 1)), me=0, fixed=tuple(f - pt(1, 0) for f in F), k=1,
...              agreement="no-axis", visibility="obstructed")
>>> phase_of(O1View.of(s))
'Phase1'
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from typing import Callable, Sequence

from ..configuration import Configuration
from ..geometry import (ORIGIN, Point, centroid, collinear, cross, dot, norm2, on_circle,
                        on_segment, orient, ray_circle, reflection)
from ..geometry.radii import rho_no_axis
from ..numbers import Q, Real, sign, sqrt
from ..numbers.order import ExactKey
from ..readings import Reading, Readings, register
from ..symmetry.config_groups import fixed_group
from ..symmetry.group import Axis
from ..symmetry.notions import f_partition, lines_with_fixed_points, master_rays
from .base import Plan, Snapshot
from ..models.goal import circle_status, is_final, on_which_circle
from .opaque_notions import (FixedRay, Slot, Undefined, agreed_ccw, big_circle, ccw_angle_cmp,
                             fixed_rays, position_chain, rotate_towards, suitability,
                             xi_squared)

__all__ = ["O1View", "p1", "p6", "p7", "p8", "p9", "p10", "p11", "p12", "p13", "transit_robots",
           "phase1", "phase2", "phase3", "final_phase", "phase_of", "m1", "m21", "m22", "m23",
           "m3", "TABLE_5_2", "TABLE_5_2_PHASE", "table_5_2_allows", "global_view", "phases_holding",
           "opaque_algorithm_1", "build_opaque_1", "READINGS_1"]

TRANSIT = register(Reading(
    "opaque.transit", "5.3.3.1",
    "P10-P13 'there are at most two / kappa / 2 kappa' robots not on any C(f_j, rho) with "
    "d(r, F_c) < xi' and the connectives (notP10 v notP11 v notP12 v notP13) / "
    "(P10 v P11 v P12 v P13) of Phase1-Phase3 (lines 1858-1899)",
    values=("intended", "literal"), default="intended",
    meaning={"intended": "B = some robot is in transit (1 <= count, within the bound of "
                         "P10-P13); A = not B: the two groups of clauses split the "
                         "configurations as the prose says ('distinguishes this phase ... by "
                         "checking P10 v P11 v P12 v P13')",
             "literal": "'at most' includes zero; A and B as printed (both hold whenever no "
                        "robot is in transit and F has a line of symmetry)"},
    scope=("opaque-1", "opaque-2")))

TRANSIT_RADIUS = register(Reading(
    "opaque.transit-radius", "5.3.3.1",
    "P10-P13: 'd(r_i, F_c) < xi' (Table 5.1) although robots of Phase2 move on chords of "
    "C = C(F_c, p xi)",
    values=("xi", "C"), default="xi",
    meaning={"xi": "literal: strictly inside C(F_c, xi)",
             "C": "strictly inside C = C(F_c, p xi) (equal to the literal when p = 1)"},
    scope=("opaque-1", "opaque-2")))

PHASE1_CLAUSE2 = register(Reading(
    "opaque.phase1-clause2", "5.3.3.1",
    "Phase1, second clause 'P1 and notP9 and notP6 and (...)' (line 1875); Phase3's second "
    "clause is 'P1 and notP9 and P7 and (...) and P8' (line 1890), so the two overlap",
    values=("literal", "notP7"), default="literal",
    meaning={"literal": "notP6 as printed; Algorithm 5.1 tests Phase1 first, so a partially "
                        "suitable configuration with every robot seeing every robot runs M1",
             "notP7": "notP7 (the first clause's condition): Phase1 excludes partially "
                      "suitable configurations"},
    scope=("opaque-1",)))

MASTER_INCLUDED = register(Reading(
    "opaque.fill-master", "5.3.3.2",
    "M21/M22: 'F_i such that angle F_m F_c F_i = min over F_b != F_m' with an empty z_ip "
    "(lines 1924, 1931); M3(a) then moves 'r on z_i(beta k)' of the master ray (line 1938)",
    values=("include", "exclude"), default="include",
    meaning={"include": "the master ray itself is filled first (angle 0), as M3(a) presumes",
             "exclude": "literal: the master ray is never filled (its slots stay empty)"},
    scope=("opaque-1", "opaque-2")))

MOVER = register(Reading(
    "opaque.m21-mover", "5.3.3.2",
    "M21(a): 'r_k such that the counter-clockwise angle F_c r_k, F_c z_iq is minimum over "
    "r_j != r_k' (line 1926): robots already on a z position are not excluded",
    values=("literal", "unplaced"), default="literal",
    meaning={"literal": "every robot competes (a robot on z_i(q-1) may leave it)",
             "unplaced": "only robots on no z position compete"},
    scope=("opaque-1", "opaque-2")))

M1_ANGLE = register(Reading(
    "opaque.m1-angle", "5.3.3.2",
    "M1: 'angle Ray(F_c, r_i) F_c B = 1/(3d) min(angle ..., pi/4)' with d = d(r_i, p_i) a length "
    "(line 1866): not invariant under the robots' private units",
    values=("third", "literal-d"), default="third",
    meaning={"third": "1/3 of min(angle, pi/4) (d dropped)",
             "literal-d": "1/(3d): undefined for robots without a shared unit"},
    scope=("opaque-1",)))

M1_MIRROR = register(Reading(
    "opaque.m1-mirror", "5.3.3.2",
    "M1: 'let q2 in r_i p_i be the point such that q2 r_i is perpendicular to L' when a mirror "
    "image of r_i p_i is not visible (line 1868): q2 lies on r_i p_i and q2 r_i along it",
    values=("undefined", "ignore"), default="undefined",
    meaning={"undefined": "the destination is undefined: null move (a finding)",
             "ignore": "proceed as when every mirror image is visible"},
    scope=("opaque-1",)))

M3_C2 = register(Reading(
    "opaque.m3-c2", "5.3.3.2",
    "M3(a): 'Suppose r lies on z_i(beta_i k)' (line 1938); in c2 (k even, FREFL u FMULT) robots "
    "occupy only z_ip with p <= beta_i k / 2",
    values=("literal", "first-free"), default="literal",
    meaning={"literal": "the robot on z_i(beta k): none in c2, the step is undefined",
             "first-free": "as M3(b): the robot on z_jp for the smallest p with omega_jp free"},
    scope=("opaque-1", "opaque-2")))

P7_VACUOUS = register(Reading(
    "opaque.p7-vacuous", "5.3.2",
    "Definition 5.3.3: partially suitable = 'there exists a robot that does not lie on C and C(t) "
    "satisfies c1 or c2', c1/c2 being 'each r_i in C is located on some z_ip' (lines 1826-1834)",
    values=("literal", "nonempty"), default="literal",
    meaning={"literal": "vacuously true when no robot lies on C (for instance at t = 0)",
             "nonempty": "at least one robot lies on C"},
    scope=("opaque-1", "opaque-2")))

_SLOT_CACHE: dict = {}
_F_CACHE: dict = {}

READINGS_1 = ("opaque.p7-vacuous", "opaque.angle-fraction", "opaque.omega-p", "opaque.omega-end",
              "opaque.whole-config", "opaque.transit", "opaque.transit-radius",
              "opaque.phase1-clause2", "opaque.fill-master", "opaque.m21-mover",
              "opaque.m1-angle", "opaque.m1-mirror", "opaque.m3-c2")


# -- the view -------------------------------------------------------------------------------
@dataclass(frozen=True)
class O1View:
    """A snapshot with the Chapter 5 notions (local frame, exact)."""

    R: tuple[Point, ...]
    me: int
    F: tuple[Point, ...]
    k: int
    readings: Readings = field(default_factory=Readings)
    all_see: bool | None = None
    """P1 for the whole configuration (a global observer's view, :func:`global_view`): whether
    every robot sees every robot; ``None`` (a robot's own view): the observer's count."""

    @staticmethod
    def of(s: Snapshot, readings: Readings | None = None) -> "O1View":
        """The view of a snapshot."""
        return O1View(tuple(s.robots), s.me, tuple(s.fixed), s.k, readings or Readings())

    def r(self, name: str) -> str:
        """The chosen value of reading ``name``."""
        return self.readings.get(name)

    @property
    def n(self) -> int:
        """``n = km`` (Chapter 5 is stated for n = km; the robots know k and m)."""
        return self.k * len(self.F)

    @cached_property
    def fc(self) -> Point:
        """``F_c``."""
        return centroid(self.F)

    @cached_property
    def rho(self) -> Real:
        """``rho = 1/3 min d(f_i, f_j)`` (line 1731); undefined for m = 1."""
        r = rho_no_axis(self.F)
        if r is None:
            raise Undefined("rho = 1/3 min d(f_i, f_j) needs two fixed points (m = 1)")
        return r

    @cached_property
    def xi2(self) -> Real:
        """``xi^2``."""
        return xi_squared(self.F)

    @cached_property
    def circle(self) -> tuple[Point, Real, int]:
        """``C = C(F_c, p xi)`` from the robots seen."""
        return big_circle(self.F, self.R)

    @cached_property
    def _ffacts(self) -> dict:
        """The F-only notions, memoised on ``F - F_c`` (translation-invariant)."""
        centred = tuple(f - self.fc for f in self.F)
        hit = _F_CACHE.get(centred)
        if hit is None:
            c = Configuration(robots=(), fixed=centred, k=1)
            grp = fixed_group(c)
            hit = {"cls": f_partition(c), "kappa": grp.rotation_order,
                   "kappa_lines": len(grp.axes),
                   "l_prime": (tuple(a.direction for a in lines_with_fixed_points(c))
                               if len(centred) >= 2 else None),
                   "master_dirs": tuple(mr.direction for mr in master_rays(c))}
            if len(_F_CACHE) > 4096:
                _F_CACHE.clear()
            _F_CACHE[centred] = hit
        return hit

    @cached_property
    def cls(self) -> str:
        """FASYM / FREFL / FCHIR / FMULT (Section 5.2.3)."""
        return self._ffacts["cls"]

    @cached_property
    def _fconf(self) -> Configuration:
        return Configuration(robots=(), fixed=self.F, k=self.k)

    @cached_property
    def rays(self) -> tuple[FixedRay, ...]:
        """The rays ``F_i``."""
        return fixed_rays(self.F)

    @cached_property
    def l_prime(self) -> tuple[Axis, ...]:
        """``L'``: lines of symmetry of F through a fixed point (empty for FASYM/FCHIR)."""
        if len(self.F) < 2:
            raise Undefined("m = 1: every line through F_c is a line of symmetry")
        return tuple(Axis(self.fc, d) for d in self._ffacts["l_prime"])

    @cached_property
    def kappa(self) -> int:
        """Degree of rotational symmetry of F (P12)."""
        return self._ffacts["kappa"]

    @cached_property
    def kappa_lines(self) -> int:
        """Number of lines of symmetry of F (P13's kappa')."""
        return self._ffacts["kappa_lines"]

    def on_C(self, p: Point) -> bool:
        """``p in C``."""
        fc, r2, _ = self.circle
        return on_circle(fc, r2, p)

    def on_some_fixed_circle(self, p: Point) -> bool:
        """``p in C(f_j, rho)`` for some ``f_j``."""
        return on_which_circle(self.F, p, self.rho) is not None

    def ray_index_of(self, direction: Point) -> int:
        """Index in :attr:`rays` of the ray with ``direction``."""
        for i, ray in enumerate(self.rays):
            if sign(cross(ray.direction, direction)) == 0 and sign(dot(ray.direction,
                                                                       direction)) > 0:
                return i
        raise Undefined("a master ray is not a ray of F")

    # -- the positions of suitable configurations ---------------------------------------
    @cached_property
    def symmetric_even(self) -> bool:
        """c2 applies: FREFL u FMULT and k even."""
        return self.cls in ("FREFL", "FMULT") and self.k % 2 == 0

    @cached_property
    def sense(self) -> int:
        """The agreed counter-clockwise sense for c1 (+1 local ccw, -1 local cw)."""
        if self.cls in ("FASYM", "FCHIR"):
            s = agreed_ccw(self.F)
        else:
            s = agreed_ccw(self.F, self.R)
        if s is None:
            raise Undefined("c1 with F and the visible configuration symmetric: no agreed "
                            "counter-clockwise direction (M21, line 1922: the robot on L that "
                            "moves away has no destination)")
        return s

    @cached_property
    def masters(self) -> tuple[int, ...]:
        """Indices (in :attr:`rays`) of the master rays (Definition 5.3.2)."""
        return tuple(sorted({self.ray_index_of(d) for d in self._ffacts["master_dirs"]}))

    def _order_from(self, start: int, sense: int) -> list[int]:
        """Ray indices from ``start`` in increasing angle swept in ``sense``."""
        ref = self.rays[start].direction
        from functools import cmp_to_key
        idx = list(range(len(self.rays)))
        def by_angle(a: int, b: int) -> int:
            return ccw_angle_cmp(ref, self.rays[a].direction, self.rays[b].direction, sense)
        idx.sort(key=cmp_to_key(by_angle))
        return idx

    @cached_property
    def wedges(self) -> tuple[tuple[int, tuple[int, ...]], ...]:
        """``(master, rays)`` per wedge for c1: FCHIR has one wedge per master ray (M23, "M21
        in multiple wedges"), every other class one wedge from its first master ray. Rays are
        listed clockwise (agreed) from the master (line 1813)."""
        if self.cls == "FCHIR":
            masters = list(self.masters)
        else:
            masters = [self._unique_master()]
        cw = -self.sense
        out = []
        for mi in masters:
            order = self._order_from(mi, cw)
            rays = []
            for i in order:
                if i != mi and i in masters:
                    break
                rays.append(i)
            out.append((mi, tuple(rays)))
        return tuple(out)

    def _unique_master(self) -> int:
        if len(self.masters) == 1:
            return self.masters[0]
        # several master rays (FREFL/FMULT with k odd): the one of minimum configuration view
        from ..symmetry.views import view
        conf = Configuration(robots=self.R, fixed=self.F, k=self.k)
        best = None
        for mi in self.masters:
            fs = [j for j, f in enumerate(self.F) if f in self.rays[mi].fixed]
            v = min(view(conf, len(self.R) + j) for j in fs)
            if best is None or v < best[0]:
                best = (v, [mi])
            elif v == best[0]:
                best[1].append(mi)
        assert best is not None
        if len(best[1]) != 1:
            raise Undefined("several master rays with equal configuration views (M21 k odd)")
        return best[1][0]

    def _chain(self, ray: int, sense: int, earlier: Sequence[Point]) -> list[Slot]:
        fc, r2, _ = self.circle
        return position_chain(self.rays, ray, sense, self.k, r2, self.rho, self.F, earlier,
                              angle_reading=self.r("opaque.angle-fraction"),
                              p_start=2 if self.r("opaque.omega-p") == "from-2" else 1,
                              omega_end=self.r("opaque.omega-end"))

    @cached_property
    def slots(self) -> tuple[Slot, ...]:
        """The positions of c1 (one side, per wedge) or c2 (both sides, ``j <= beta k / 2``).

        Computed on ``F - F_c`` and memoised (the construction depends on F, k, p, the sense
        and the readings only), then translated back.
        """
        fc = self.fc
        centred = tuple(f - fc for f in self.F)
        sense = 0 if self.symmetric_even else self.sense
        wedges = () if self.symmetric_even else self.wedges
        key = (centred, self.k, self.circle[2], sense, wedges,
               tuple(self.r(n) for n in ("opaque.angle-fraction", "opaque.omega-p",
                                         "opaque.omega-end")))
        hit = _SLOT_CACHE.get(key)
        if hit is None:
            v0 = O1View((), 0, centred, self.k, self.readings)
            v0.__dict__["circle"] = (Point(Q(0), Q(0)), self.circle[1], self.circle[2])
            if not self.symmetric_even:
                v0.__dict__["sense"] = sense
                v0.__dict__["wedges"] = wedges      # the master may depend on the robots
            hit = v0._slots_here()
            if len(_SLOT_CACHE) > 4096:
                _SLOT_CACHE.clear()
            _SLOT_CACHE[key] = hit
        return tuple(Slot(s.ray, s.j, s.sense, s.z + fc, s.omega + fc, s.target + fc)
                     for s in hit)

    def _slots_here(self) -> tuple[Slot, ...]:
        out: list[Slot] = []
        if self.symmetric_even:
            for i, ray in enumerate(self.rays):
                half = ray.beta * self.k // 2
                for s in (1, -1):
                    out.extend(sl for sl in self._chain(i, s, ()) if sl.j <= half)
            return tuple(out)
        for _, rays in self.wedges:
            earlier: list[Point] = []
            for i in rays:
                chain = self._chain(i, self.sense, earlier)
                out.extend(chain)
                earlier.extend(sl.omega for sl in chain)
        return tuple(out)

    def occupied(self, p: Point) -> bool:
        """A robot (seen) is at ``p``."""
        return any(r == p for r in self.R)

    def placed(self, r: Point) -> bool:
        """``r`` is on some slot ``z_ij``."""
        return any(sl.z == r for sl in self.slots)


# -- Table 5.1 ------------------------------------------------------------------------------
def p1(v: O1View) -> bool:
    """P1 'for all r in R, VR_r(t) = n' (Table 5.1), decided by the observer: it sees n robots
    (reading ``opaque.whole-config=visible``); on a :func:`global_view`, the true P1."""
    if v.all_see is not None:
        return v.all_see
    return len(v.R) == v.n


def p2(v: O1View) -> bool:
    """P2: C(t) in FASYM."""
    return v.cls == "FASYM"


def p3(v: O1View) -> bool:
    """P3: C(t) in FREFL."""
    return v.cls == "FREFL"


def p4(v: O1View) -> bool:
    """P4: C(t) in FCHIR."""
    return v.cls == "FCHIR"


def p5(v: O1View) -> bool:
    """P5: C(t) in FMULT."""
    return v.cls == "FMULT"


def p9(v: O1View) -> bool:
    """P9 'every robot lies on C' -- exact from one robot: robots on a circle see each other,
    so seeing fewer than n robots proves not-P9."""
    return len(v.R) == v.n and all(v.on_C(r) for r in v.R)


def _suitable_slots(v: O1View) -> tuple[Slot, ...]:
    return v.slots


def p6(v: O1View) -> bool:
    """P6: C(t) is suitable (Definition 5.3.3): P9 and c1/c2."""
    return p9(v) and suitability(v.R, _suitable_slots(v), v.circle[:2])


def p7(v: O1View) -> bool:
    """P7: partially suitable: a robot (seen, or unseen: VR < n) off C, and c1/c2 for the
    robots seen on C."""
    off = len(v.R) < v.n or any(not v.on_C(r) for r in v.R)
    if v.r("opaque.p7-vacuous") == "nonempty" and not any(v.on_C(r) for r in v.R):
        return False
    return off and suitability(v.R, _suitable_slots(v), v.circle[:2])


def p8(v: O1View) -> bool:
    """P8: some fixed point is unsaturated (fewer than k robots seen on its circle)."""
    return any(s.status == "unsaturated" for s in circle_status(v.F, v.R, v.k, v.rho))


def transit_robots(v: O1View) -> list[int]:
    """The robots of P10-P13: on no ``C(f_j, rho)`` and ``d(r, F_c) < xi`` (reading
    ``opaque.transit-radius``)."""
    lim = v.xi2 if v.r("opaque.transit-radius") == "xi" else v.circle[1]
    return [i for i, r in enumerate(v.R)
            if not v.on_some_fixed_circle(r) and sign(norm2(r - v.fc) - lim) < 0]


def _count_pred(v: O1View, bound: int, exactly: bool = False) -> bool:
    c = len(transit_robots(v))
    if exactly:
        return c == bound
    if v.r("opaque.transit") == "literal":
        return c <= bound
    return 1 <= c <= bound


def p10(v: O1View) -> bool:
    """P10: exactly one robot in transit."""
    return _count_pred(v, 1, exactly=True)


def p11(v: O1View) -> bool:
    """P11: at most two robots in transit (reading ``opaque.transit``)."""
    return _count_pred(v, 2)


def p12(v: O1View) -> bool:
    """P12: at most kappa robots in transit (kappa: rotational order of F)."""
    return _count_pred(v, v.kappa)


def p13(v: O1View) -> bool:
    """P13: at most 2 kappa' robots in transit (kappa': lines of symmetry of F)."""
    return _count_pred(v, 2 * v.kappa_lines)


def few_in_transit(v: O1View) -> bool:
    """``(notP10 v notP11 v notP12 v notP13)``; under ``intended``: no robot in transit."""
    if v.r("opaque.transit") == "intended":
        return not _b(v)
    return not (p10(v) and p11(v) and p12(v) and p13(v))


def _b(v: O1View) -> bool:
    """``(P10 v P11 v P12 v P13)``."""
    return p10(v) or p11(v) or p12(v) or p13(v)


# -- Section 5.3.3.1 ------------------------------------------------------------------------
def phase1(v: O1View) -> bool:
    """Phase1 (line 1874)."""
    x = (not p6(v)) if v.r("opaque.phase1-clause2") == "literal" else (not p7(v))
    return ((not p1(v) and not p9(v) and not p7(v) and few_in_transit(v))
            or (p1(v) and not p9(v) and x and few_in_transit(v)))


def phase2(v: O1View) -> bool:
    """Phase2 (line 1881)."""
    return ((p1(v) and p9(v) and not p6(v) and few_in_transit(v))
            or (p1(v) and not p9(v) and not p7(v) and _b(v)))


def phase3(v: O1View) -> bool:
    """Phase3 (line 1887; the repeated notP11 read as notP12)."""
    return ((p1(v) and p9(v) and p6(v) and few_in_transit(v) and p8(v))
            or (p1(v) and not p9(v) and p7(v) and few_in_transit(v) and p8(v))
            or (not p9(v) and p7(v) and _b(v) and p8(v)))


def final_phase(v: O1View) -> bool:
    """Final (line 1897): P1 and notP9 and (...) and notP8."""
    return p1(v) and not p9(v) and few_in_transit(v) and not p8(v)


def phase_of(v: O1View) -> str | None:
    """The phase the observer decides, in the order of Algorithm 5.1 (Final first: 'an active
    robot executes OpaqueAlgorithm1 unless C(t) is a final configuration')."""
    if final_phase(v):
        return "Final"
    for name, fn in (("Phase1", phase1), ("Phase2", phase2), ("Phase3", phase3)):
        if fn(v):
            return name
    return None


def phases_holding(v: O1View) -> tuple[str, ...]:
    """Every phase whose condition holds (overlaps are findings of Table 5.1)."""
    return tuple(n for n, fn in (("Phase1", phase1), ("Phase2", phase2), ("Phase3", phase3),
                                 ("Final", final_phase)) if fn(v))


# -- movements ------------------------------------------------------------------------------
def _radial_gap(v: O1View, r: Point) -> Real:
    """``d(r, p_r)`` with ``p_r = C n Ray(F_c, r)``."""
    fc, r2, _ = v.circle
    d = sqrt(norm2(r - v.fc))
    return abs(sqrt(r2) - d)


def _p_of(v: O1View, r: Point) -> Point:
    fc, r2, _ = v.circle
    w = r - fc
    if sign(norm2(w)) == 0:
        raise Undefined("M1: a robot at F_c has no Ray(F_c, r)")
    return fc + w * sqrt(r2 / norm2(w))


def _line_angle_key(v: O1View, r: Point) -> Real:
    """Smallest |cos| complement: larger value = smaller angle between Ray(F_c, r) and a line of
    L' (returns max over L of cos^2 of the angle)."""
    w = r - v.fc
    best = Q(-1)
    for ax in v.l_prime:
        d = ax.direction
        c2 = dot(w, d) ** 2 / (norm2(w) * norm2(d))
        if sign(c2 - best) > 0:
            best = c2
    return best


def _mirror_images(v: O1View, p: Point) -> list[Point]:
    return [reflection(ax.point, ax.direction).apply(p) for ax in v.l_prime]


def _hidden_from(v: O1View, q: Point) -> bool:
    """The point ``q`` is hidden from the observer by a robot on the open segment."""
    me = v.R[v.me]
    return any(not (c == me) and not (c == q) and on_segment(c, me, q) for c in v.R)


def _segment_visible(v: O1View, a: Point, b: Point) -> bool:
    """Every point of segment ``ab`` is visible to the observer (no robot ``c`` whose shadow,
    the open ray beyond ``c`` from the observer, meets ``ab``)."""
    me = v.R[v.me]
    for c in v.R:
        if c == me:
            continue
        d = c - me
        # the shadow ray c + t d, t > 0, against the segment ab
        e = b - a
        den = cross(d, e)
        if sign(den) == 0:
            if sign(cross(d, a - c)) != 0:
                continue
            ta, tb = dot(a - c, d), dot(b - c, d)
            if sign(ta) > 0 or sign(tb) > 0:
                return False
            continue
        t = cross(a - c, e) / den
        s = cross(a - c, d) / den
        if sign(t) > 0 and sign(s) >= 0 and sign(s - 1) <= 0:
            return False
    return True


def m1(v: O1View) -> Plan:
    """M1 (line 1862): the robot off C nearest to its radial point ``p_i`` on C moves to C."""
    me = v.R[v.me]
    if v.on_C(me):
        return Plan.stay("M1: on C")
    off = [r for r in v.R if not v.on_C(r)]
    gaps = [_radial_gap(v, r) for r in off]
    low = min(gaps, key=ExactKey)
    cands = [r for r, g in zip(off, gaps) if sign(g - low) == 0]
    if len(cands) > 1 and len(v.F) >= 2 and v.l_prime:
        keys = [_line_angle_key(v, r) for r in cands]
        top = max(keys, key=ExactKey)
        cands = [r for r, kk in zip(cands, keys) if sign(kk - top) == 0]
    if not any(r == me for r in cands):
        return Plan.stay("M1: not the candidate")
    p = _p_of(v, me)
    lp = v.l_prime if len(v.F) >= 2 else ()
    mirrors_ok = all(_segment_visible(v, a, b) for a, b in
                     zip(_mirror_images(v, me), _mirror_images(v, p)))
    if not mirrors_ok and v.r("opaque.m1-mirror") == "undefined":
        raise Undefined("M1: a mirror image of r_i p_i is not visible; q2 'such that q2 r_i is "
                        "perpendicular to L' is not a point of r_i p_i (line 1868)")
    virtual = [q for r in v.R for q in _mirror_images(v, r)]
    on_line = any(collinear(ax.point, ax.point + ax.direction, me) for ax in lp)
    if not v.occupied(p) and not any(q == p for q in virtual) and not on_line:
        return Plan.move([p], "M1: to p_i on C (line 1864)")
    if v.r("opaque.m1-angle") == "literal-d":
        raise Undefined("M1: 1/(3d) needs a unit of length the robots do not share")
    u = me - v.fc
    others = [r for r in v.R if not (r == me) and sign(norm2(r - v.fc)) != 0]
    if not others:
        raise Undefined("M1: no other robot to measure the angle to (r_k undefined)")
    rk = max(others, key=lambda r: ExactKey(dot(u, r - v.fc) / sqrt(norm2(u) * norm2(r - v.fc))))
    w = rk - v.fc
    cos_k = dot(u, w) / sqrt(norm2(u) * norm2(w))
    cap = sqrt(Q(1, 2))                                 # cos(pi/4)
    cos_t = cos_k if sign(cos_k - cap) < 0 else cap
    sense = sign(cross(u, w))
    if sense == 0:
        raise Undefined("M1: r_k on Ray(F_c, r_i) or opposite: the side of B is undefined")
    from .opaque_notions import fraction_rotate
    b = fraction_rotate(u, cos_t, 3, sense, v.r("opaque.angle-fraction"))
    fc, r2, _ = v.circle
    q = ray_circle(fc, b, fc, r2)[-1]
    return Plan.move([q], "M1: p_i occupied, virtual or on L: to q on B (line 1866)")


def fill_targets(v: O1View) -> list[Point]:
    """The empty ``z_iq`` M21/M23 (c1) or M22 (c2) fill next (lines 1924, 1931)."""
    include = v.r("opaque.fill-master") == "include"
    targets: list[Point] = []
    if v.symmetric_even:
        groups = []
        for mi in v.masters:
            md = v.rays[mi].direction
            for i in range(len(v.rays)):
                if i == mi and not include:
                    continue
                groups.append((mi, i, md))
        # smallest unsigned angle to a master ray among rays with an empty slot
        cand = []
        for mi, i, md in groups:
            sl = [s for s in v.slots if s.ray == i and not v.occupied(s.z)]
            if sl:
                d = v.rays[i].direction
                cand.append((dot(md, d) / sqrt(norm2(md) * norm2(d)), i, sl))
        if not cand:
            return []
        top = max((c[0] for c in cand), key=ExactKey)
        for c, i, sl in cand:
            if sign(c - top) == 0:
                q = min(s.j for s in sl)
                targets.extend(s.z for s in sl if s.j == q and s.z not in targets)
        return targets
    for mi, rays in v.wedges:
        md = v.rays[mi].direction
        from functools import cmp_to_key
        def by_angle(a: int, b: int, md: Point = md) -> int:
            return ccw_angle_cmp(md, v.rays[a].direction, v.rays[b].direction, v.sense)
        order = sorted(rays, key=cmp_to_key(by_angle))
        for i in order:
            if i == mi and not include:
                continue
            sl = [s for s in v.slots if s.ray == i and not v.occupied(s.z)]
            if sl:
                q = min(s.j for s in sl)
                targets.extend(s.z for s in sl if s.j == q)
                break
    return targets


def movers_a(v: O1View, target: Point, signed: bool) -> list[Point]:
    """Case (a): the robot with the smallest (counter-clockwise when ``signed``) angle from
    ``F_c r`` to ``F_c z`` (lines 1926, 1933)."""
    zdir = target - v.fc
    pool = [r for r in v.R if not (r == target)]
    if v.r("opaque.m21-mover") == "unplaced":
        pool = [r for r in pool if not v.placed(r)]
    pool = [r for r in pool if sign(norm2(r - v.fc)) != 0]
    if not pool:
        return []
    from functools import cmp_to_key
    if signed:
        # smallest angle swept from r to z in the agreed ccw sense = largest from z to r
        def cmp(a: Point, b: Point) -> int:
            return -ccw_angle_cmp(zdir, a - v.fc, b - v.fc, v.sense)
    else:
        def cmp(a: Point, b: Point) -> int:
            ca = dot(a - v.fc, zdir) / sqrt(norm2(a - v.fc) * norm2(zdir))
            cb = dot(b - v.fc, zdir) / sqrt(norm2(b - v.fc) * norm2(zdir))
            return -sign(ca - cb)
    pool.sort(key=cmp_to_key(cmp))
    return [r for r in pool if cmp(r, pool[0]) == 0]


def _movers_b(v: O1View, target: Point) -> list[Point]:
    """Case (b): the robot with ``d(r, z) < xi`` closest to ``z`` (lines 1928, 1935)."""
    pool = [r for r in v.R if sign(norm2(r - target) - v.xi2) < 0 and not (r == target)]
    if not pool:
        return []
    low = min((norm2(r - target) for r in pool), key=ExactKey)
    return [r for r in pool if sign(norm2(r - target) - low) == 0]


def _fill(v: O1View, name: str, signed: bool) -> Plan:
    me = v.R[v.me]
    targets = fill_targets(v)
    if not targets:
        raise Undefined(f"{name}: no empty z_iq to fill")
    if name == "M22":      # line 1933: (notP11 v notP13) / (P11 v P13)
        t_a, t_b = (not p11(v) or not p13(v)), (p11(v) or p13(v))
    else:                  # line 1926: notP10 / P10
        t_a, t_b = not p10(v), p10(v)
    a_case = p1(v) and p9(v) and not p6(v) and t_a
    b_case = p1(v) and not p9(v) and not p7(v) and t_b
    dests = []
    for z in targets:
        movers = movers_a(v, z, signed) if a_case else (_movers_b(v, z) if b_case else None)
        if movers is None:
            raise Undefined(f"{name}: neither case (a) nor case (b) holds")
        if any(r == me for r in movers):
            dests.append(z)
    if not dests:
        return Plan.stay(f"{name}: not the robot that moves")
    return Plan.move(dests, f"{name}({'a' if a_case else 'b'}): to z_iq (line 1926)")


def m21(v: O1View) -> Plan:
    """M21 (line 1920): FASYM, or k odd and FREFL u FMULT: fill the next z_iq."""
    return _fill(v, "M21", signed=True)


def m22(v: O1View) -> Plan:
    """M22 (line 1931): k even and FREFL u FMULT: fill the next z_iq on either side."""
    return _fill(v, "M22", signed=False)


def m23(v: O1View) -> Plan:
    """M23 (line 1937): FCHIR: 'the execution of movement M21 in multiple wedges'."""
    return _fill(v, "M23", signed=True)


def _unsat(v: O1View) -> set[Point]:
    st = circle_status(v.F, v.R, v.k, v.rho)
    return {v.F[s.index] for s in st if s.status == "unsaturated"}


def _m3_target_rays(v: O1View) -> list[int]:
    """Rays with an unsaturated fixed point at the smallest angle to a master ray (M3(b))."""
    uns = _unsat(v)
    cand = []
    for mi in v.masters:
        md = v.rays[mi].direction
        for i, ray in enumerate(v.rays):
            if any(f in uns for f in ray.fixed):
                d = ray.direction
                cand.append((dot(md, d) / sqrt(norm2(md) * norm2(d)), i))
    if not cand:
        return []
    top = max((c for c, _ in cand), key=ExactKey)
    return sorted({i for c, i in cand if sign(c - top) == 0})


def m3(v: O1View) -> Plan:
    """M3 (line 1937): robots leave their z_ij for omega_ij on C(f, rho)."""
    me = v.R[v.me]
    a_case = p1(v) and p9(v) and p6(v) and few_in_transit(v) and p8(v)
    b_case = p1(v) and not p9(v) and p7(v) and few_in_transit(v) and p8(v)
    c_case = (not p9(v)) and p7(v) and _b(v) and p8(v)
    if a_case and not (v.symmetric_even and v.r("opaque.m3-c2") == "first-free"):
        dests = []
        for mi in v.masters:
            top = max(s.j for s in v.slots if s.ray == mi) if any(
                s.ray == mi for s in v.slots) else None
            full = v.rays[mi].beta * v.k
            for s in v.slots:
                if s.ray == mi and s.j == full and s.z == me:
                    dests.append(s.omega)
            if top is not None and top < full and not dests:
                raise Undefined("M3(a): no robot lies on z_i(beta_i k) (c2 uses only p <= "
                                "beta_i k / 2, line 1938)")
        if not dests:
            return Plan.stay("M3(a): not on z_i(beta_i k) of a master ray")
        return Plan.move(dests, "M3(a): z_i(beta k) -> omega_i(beta k) (line 1938)")
    if a_case or b_case or c_case:
        dests = []
        for j in _m3_target_rays(v):
            free = [s for s in v.slots if s.ray == j and not v.occupied(s.omega)]
            if not free:
                continue
            p = min(s.j for s in free)
            for s in free:
                if s.j != p:
                    continue
                if not c_case:
                    if s.z == me:
                        dests.append(s.omega)
                    continue
                sat = {v.F[x.index] for x in circle_status(v.F, v.R, v.k, v.rho)
                       if x.status != "unsaturated"}
                done = [t.omega for t in v.slots if t.ray == j and t.j < p]
                pool = [r for r in v.R if sign(norm2(r - v.fc) - v.xi2) < 0
                        and not any(on_circle(f, v.rho * v.rho, r) for f in sat)
                        and not any(r == o for o in done) and not (r == s.omega)]
                if pool:
                    low = min((norm2(r - s.omega) for r in pool), key=ExactKey)
                    if any(r == me and sign(norm2(r - s.omega) - low) == 0 for r in pool):
                        dests.append(s.omega)
        if not dests:
            return Plan.stay("M3: not the robot that moves")
        case = "c" if c_case else "b"
        return Plan.move(dests, f"M3({case}): to omega_jp (line 1940)")
    raise Undefined("M3: none of the cases (a)-(c) holds")


TABLE_5_2_PHASE = register(Reading(
    "opaque.table52-phase", "5.3.3.1",
    "Table 5.2 (line 1944): 'Phase1 -- M_1 -- Phase1 or Phase2', ... of C(t), whose phase "
    "conditions (Table 5.1) quantify over every robot ('for all r in R, VR_r(t) = n') while "
    "each robot decides them from what it sees",
    values=("global", "observer"), default="global",
    meaning={"global": "the phase of the configuration: Section 5.3.3.1's conditions on every "
                       "robot and the true P1 (every robot sees n robots), before and after "
                       "the round",
             "observer": "the phase each moving robot decided at its Look (its plan) and the "
                         "phases its own view satisfies after the round"},
    scope=("def-5.3.3.1-phases",)))
"""Which phase Table 5.2's transitions are read of (docs/interpretations.md, 5.3.3.1 "Table
5.2 as a transition property"). Read by :mod:`kverify.check.opaque_properties`, not by the
algorithm."""

TABLE_5_2: dict[str, tuple[str, ...]] = {
    "Phase1": ("Phase1", "Phase2"),
    "Phase2": ("Phase2", "Phase3"),
    "Phase3": ("Phase3", "Final"),
    "Final": ("Final",),
}
"""Table 5.2 (line 1944): the phases a phase may turn into (M21/M22/M23 all from Phase2)."""


def table_5_2_allows(before: str | None, after: Sequence[str]) -> bool | str:
    """Whether a round that starts in phase ``before`` (the phase whose movement ran) and ends
    in a configuration satisfying the phases ``after`` (:func:`phases_holding`, with
    ``"Final"`` for a final configuration) stays inside Table 5.2: some phase of ``after`` is a
    transformed phase of ``before``. ``before`` outside the printed rows (``None``, Final) is
    not judged.

    >>> table_5_2_allows("Phase1", ("Phase2",)), table_5_2_allows("Final", ())
    (True, True)
    >>> table_5_2_allows("Phase2", ("Phase1",))
    'Table 5.2: Phase2 -> Phase1 (allowed: Phase2 or Phase3)'
    >>> table_5_2_allows("Phase3", ())
    'Table 5.2: Phase3 -> no phase (allowed: Phase3 or Final)'
    """
    if before not in ("Phase1", "Phase2", "Phase3"):
        return True
    allowed = TABLE_5_2[before]
    if any(a in allowed for a in after):
        return True
    return (f"Table 5.2: {before} -> {' and '.join(after) if after else 'no phase'} "
            f"(allowed: {' or '.join(allowed)})")


def global_view(R: Sequence[Point], F: Sequence[Point], k: int, readings: Readings,
                all_see: bool) -> O1View:
    """The whole configuration as a global observer sees it (every robot, ``P1`` =
    ``all_see``): the phase of C(t) (reading ``opaque.table52-phase=global``)."""
    return O1View(tuple(R), 0, tuple(F), k, readings, all_see)


def movement_for(v: O1View, phase: str) -> Callable[[O1View], Plan] | None:
    """Algorithm 5.1's choice of movement for ``phase`` (lines 1946-1952)."""
    if phase == "Phase1":
        return m1
    if phase == "Phase2":
        if v.cls == "FASYM" or (v.k % 2 == 1 and v.cls in ("FREFL", "FMULT")):
            return m21
        if v.k % 2 == 0 and v.cls in ("FREFL", "FMULT"):
            return m22
        return m23
    if phase == "Phase3":
        return m3
    return None


def _to_local_plan(plan: Plan, me: Point) -> Plan:
    """Destinations relative to the observer (the snapshot's origin is the observer)."""
    if sign(me.x) == 0 and sign(me.y) == 0:
        return plan
    from .base import Choice
    return Plan(tuple(Choice(c.dest - me, c.reason, c.light) for c in plan.choices),
                plan.reason)


def opaque_algorithm_1_view(v: O1View) -> Plan:
    """Algorithm 5.1 on a view (destinations in the view's coordinates)."""
    try:
        if len(v.R) == v.n and is_final(v.F, v.R, v.k, v.rho):
            return Plan.stay("final configuration (Section 5.2.2)")
        ph = phase_of(v)
        if ph is None:
            return Plan.stay("undefined: no phase of Table 5.1 applies")
        if ph == "Final":
            return Plan.stay("Final phase (line 1897)")
        mv = movement_for(v, ph)
        assert mv is not None
        plan = mv(v)
        return Plan(plan.choices, f"{ph}: {plan.reason}")
    except Undefined as e:
        return Plan.stay(f"undefined: {e}")


def build_opaque_1(readings: Readings) -> Callable[[Snapshot], Plan]:
    """OpaqueAlgorithm1 for the chosen readings (``Snapshot -> Plan``)."""
    def opaque_algorithm_1(s: Snapshot) -> Plan:
        v = O1View.of(s, readings)
        me = v.R[v.me]
        return _to_local_plan(opaque_algorithm_1_view(v), me)
    opaque_algorithm_1.__doc__ = "OpaqueAlgorithm1 (Algorithm 5.1)."
    return opaque_algorithm_1


opaque_algorithm_1 = build_opaque_1(Readings())
"""OpaqueAlgorithm1 under the default readings."""
