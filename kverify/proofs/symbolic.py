"""Symbolic proofs (SymPy) of the algebraic facts behind the radii of Chapters 3, 4 and 6.

Each proof returns a :class:`Proof`: the claim, the statement proved, and the steps, each a
SymPy fact that SymPy itself decided (``is_positive`` / ``is_nonnegative`` on expressions in
positive symbols, ``simplify(...) == 0``, equality of minimal polynomials). A step SymPy cannot
decide makes the proof fail; nothing is assumed. SymPy is imported lazily and is never used on
kverify's rational path; the exact-number cross-checks use :mod:`kverify.numbers`.

* :func:`radius_one_axis` -- Section 3.2: ``rho = min(rho_1, rho_2)/3`` keeps the circles
  ``C(f, rho)`` at least ``rho`` apart and the circles of ``F \\ F_y`` at least ``2 rho`` off the
  y-axis.
* :func:`radius_no_axis` -- Section 4.2: ``rho = rho_1/3`` keeps the circles disjoint.
* :func:`fat_chord` -- Section 6.2.2: adjacent vertices of the regular k-gon on the circle of
  radius ``1/sin(pi/k)`` are exactly 2 apart (symbolically in ``k``; exactly for each
  constructible ``k``; and kverify's ``rho_fat(k)`` has SymPy's minimal polynomial).
* :func:`fat_separation` -- Section 6.2.2: with fixed points ``>= 2(rho+1)`` apart, unit disks
  centred on different circles cannot overlap, whatever the rotation of each k-gon.

Examples
--------
>>> radius_no_axis().holds
True
"""

from __future__ import annotations

from dataclasses import dataclass, field

__all__ = ["Proof", "radius_one_axis", "radius_no_axis", "fat_chord", "fat_separation",
           "FAT_KS"]

FAT_KS = (2, 3, 4, 5, 6, 8, 10, 12)
"""The k for which :func:`fat_chord` checks exact values and minimal polynomials."""


@dataclass
class Proof:
    """A symbolic proof: named steps, each decided by SymPy (True) or not (False/None)."""

    claim: str
    statement: str
    steps: list[tuple[str, bool]] = field(default_factory=list)

    @property
    def holds(self) -> bool:
        return bool(self.steps) and all(ok for _, ok in self.steps)

    def step(self, text: str, decided: object) -> None:
        # ``decided`` is SymPy's assumption-based inference on symbols declared positive or
        # nonnegative (``Expr.is_positive`` / ``is_nonnegative``): True only when it follows from
        # the assumptions; None (undecided) counts as not proved. No AlgebraicField sign is used.
        self.steps.append((text, decided is True))

    def to_dict(self) -> dict:
        return {"claim": self.claim, "statement": self.statement, "holds": self.holds,
                "steps": [{"fact": t, "proved": ok} for t, ok in self.steps]}


def radius_one_axis(divisor: int = 3) -> Proof:
    """Section 3.2: circles pairwise ``>= rho`` apart, off-axis circles ``>= 2 rho`` off the axis.

    Two cases of ``min``; distances are written ``rho_1 + e`` (pairs of fixed points) and
    ``rho_2 + e`` (off-axis fixed points to the y-axis) with ``e >= 0``, by the definitions.
    """
    import sympy as sp

    r1, r2 = sp.symbols("rho_1 rho_2", positive=True)
    e, s = sp.symbols("e s", nonnegative=True)
    pr = Proof("def-3.2-radius", "d(f,g) - 3 rho >= 0 and |x_f| - 3 rho >= 0 for f not in F_y, "
               "with rho = min(rho_1, rho_2)/3")
    for case, (a, b) in (("rho_1 <= rho_2", (r1, r1 + s)), ("rho_2 < rho_1", (r2 + s, r2))):
        rho = sp.Min(a, b) / divisor          # Section 3.2: divisor 3 (a planted constant
        pr.step(f"[{case}] min(rho_1, rho_2) = {sp.simplify(3 * rho)}",   # otherwise)
                sp.simplify(divisor * rho - (a if case.startswith("rho_1") else b)) == 0)
        pr.step(f"[{case}] (rho_1 + e) - 3 rho >= 0 (gap between circles >= rho)",
                sp.simplify(a + e - 3 * rho).is_nonnegative)
        pr.step(f"[{case}] (rho_2 + e) - 3 rho >= 0 (circle >= 2 rho off the y-axis)",
                sp.simplify(b + e - 3 * rho).is_nonnegative)
        pr.step(f"[{case}] rho > 0", rho.is_positive)
    return pr


def radius_no_axis(divisor: int = 3) -> Proof:
    """Section 4.2: with ``rho = rho_1/3`` the circles are pairwise ``>= rho`` apart.

    ``divisor`` is the constant of the definition (3); another value is a planted wrong
    constant for the vacuity test (:mod:`kverify.proofs.vacuity`). The statement follows from
    the definition in one line: the check confirms that the constant delivers the separation
    the text relies on, nothing more.
    """
    import sympy as sp

    r1 = sp.symbols("rho_1", positive=True)
    e = sp.symbols("e", nonnegative=True)
    rho = r1 / divisor
    pr = Proof("def-4.2-radius", "d(f,g) - 3 rho >= 0 with rho = rho_1/3")
    pr.step("(rho_1 + e) - 2 rho > 0 (disjoint circles)", (r1 + e - 2 * rho).is_positive)
    pr.step("(rho_1 + e) - 3 rho >= 0 (gap >= rho)", (r1 + e - 3 * rho).is_nonnegative)
    return pr


def fat_chord(ks: tuple[int, ...] = FAT_KS) -> Proof:
    """Section 6.2.2: the chord between adjacent k-gon vertices at radius ``1/sin(pi/k)`` is 2."""
    import sympy as sp

    from ..geometry.radii import cos_two_pi_over, rho_fat
    from ..numbers import minimal_polynomial, sign

    k = sp.symbols("k", integer=True, positive=True)
    rho = 1 / sp.sin(sp.pi / k)
    pr = Proof("def-6.2.2-radius", "|beta_i - beta_{i+1}|^2 = 2 rho^2 (1 - cos(2 pi/k)) = 4")
    chord2 = 2 * rho ** 2 * (1 - sp.cos(2 * sp.pi / k))
    pr.step("symbolic in k: 2 rho^2 (1 - cos(2pi/k)) - 4 == 0", sp.simplify(
        sp.expand_trig(chord2.rewrite(sp.cos).subs(sp.cos(2 * sp.pi / k),
                                                   1 - 2 * sp.sin(sp.pi / k) ** 2))) - 4 == 0
             or sp.simplify(chord2 - 4) == 0)
    x = sp.symbols("x")
    for kk in ks:
        exact = 2 * rho_fat(kk) ** 2 * (1 - cos_two_pi_over(kk)) - 4
        pr.step(f"k={kk}: exact chord^2 - 4 has sign 0 (kverify numbers)", sign(exact) == 0)
        mine = sp.Poly(list(reversed(minimal_polynomial(rho_fat(kk)))), x)
        theirs = sp.Poly(sp.minimal_polynomial(1 / sp.sin(sp.pi / kk), x), x)
        pr.step(f"k={kk}: minpoly(rho_fat) = SymPy minpoly(1/sin(pi/{kk}))",
                sp.Poly(mine.monic() - theirs.monic(), x).is_zero)
    return pr


def fat_separation(margin: int = 2) -> Proof:
    """Section 6.2.2: fixed points ``D >= 2(rho + 1)`` apart keep unit disks on their circles apart.

    ``margin`` is the constant of the assumption (2); another value is a planted wrong constant
    for the vacuity test (:mod:`kverify.proofs.vacuity`).

    Put ``f = 0``, ``g = D e`` (``e = (1, 0)``), robot centres ``p = rho u``, ``q = D e + rho w``
    with unit vectors ``u = (cos a, sin a)``, ``w = (cos b, sin b)`` (any rotation of each
    k-gon) and ``t = D - 2 rho``. SymPy checks the identity
    ``|p - q|^2 - t^2 = rho^2 |u - w - 2e|^2 + 2 rho t ((1 - cos a) + (1 + cos b))``, whose right
    side is a sum of nonnegative terms, so ``|p - q| >= t = D - 2 rho >= 2``: the unit disks do
    not overlap (they touch only for ``D = 2(rho + 1)``, ``u = e``, ``w = -e``).
    """
    import sympy as sp

    rho, eps = sp.symbols("rho epsilon", positive=True)
    a, b = sp.symbols("a b", real=True)
    D = margin * (rho + 1) + eps
    t = D - 2 * rho
    pr = Proof("def-6.2.2-radius", "unit disks centred on C(f, rho) and C(g, rho) with "
               "d(f, g) >= 2(rho + 1) have centres >= 2 apart, for every rotation")
    pr.step("t - 2 = D - 2 rho - 2 >= 0", sp.simplify(t - 2).is_nonnegative)
    u = sp.Matrix([sp.cos(a), sp.sin(a)])
    w = sp.Matrix([sp.cos(b), sp.sin(b)])
    e = sp.Matrix([1, 0])
    d = rho * u - (D * e + rho * w)
    v = u - w - 2 * e
    rhs = rho ** 2 * v.dot(v) + 2 * rho * t * ((1 - sp.cos(a)) + (1 + sp.cos(b)))
    pr.step("identity |p - q|^2 - t^2 = rho^2 |u - w - 2e|^2 + 2 rho t (2 - cos a + cos b)",
            sp.simplify(sp.expand(d.dot(d) - t ** 2 - rhs)) == 0)
    pr.step("rho^2 |u - w - 2e|^2 >= 0", (rho ** 2 * v.dot(v)).is_nonnegative)
    half_a, half_b = 2 * sp.sin(a / 2) ** 2, 2 * sp.cos(b / 2) ** 2
    pr.step("1 - cos a = 2 sin(a/2)^2 and 1 + cos b = 2 cos(b/2)^2 (both >= 0)",
            sp.simplify(sp.expand_trig(1 - sp.cos(a) - half_a)) == 0
            and sp.simplify(sp.expand_trig(1 + sp.cos(b) - half_b)) == 0
            and half_a.is_nonnegative and half_b.is_nonnegative)
    pr.step("2 rho t > 0", (2 * rho * t).is_positive)
    return pr
