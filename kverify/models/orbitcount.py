"""The mirror argument of Theorem 3.3.1 as a direct orbit count, against Theorems 3.3.1-3.7.4.

Every impossibility result of Chapter 3 (Theorems 3.3.1, 3.6.1, 3.7.1-3.7.4) is proved by the
same argument (proof of Theorem 3.3.1): a semi-synchronous adversary activates every robot ``r``
together with its mirror image ``phi(r)``, so a configuration symmetric about the y-axis with no
robot on it stays so forever. The argument shows unsolvability exactly when *no* final
configuration of the regime is symmetric about the y-axis with no robot on it. That is a pure
count over orbits of the mirror:

* off-axis fixed points come in ``m_1`` mirror pairs; saturating ``f`` saturates ``phi(f)``;
* a circle centred on the y-axis holds a symmetric robot set with none on the axis only in
  mirror pairs, so it can be saturated only when ``k`` is even;
* the robots come in ``n/2`` mirror pairs; robots not needed on circles go anywhere off the axis.

So a symmetric final configuration exists iff the required number ``s`` of saturated circles
can be written ``s = 2a + b`` with ``0 <= a <= m_1``, ``0 <= b <= |F_y|`` and ``b = 0`` for odd
``k`` (with ``s = m`` for ``n >= km`` and ``s = p_1 = floor(n/k)`` for ``n < km``, Section 3.7.2).

This module states that count (:func:`symmetric_final_exists`) and the thesis's criteria,
literally (:func:`thesis_unsolvable`), and compares them on every parameter tuple within a bound
(:func:`compare_all`). The count is derived here, not taken from the thesis.

Examples
--------
>>> symmetric_final_exists(n=8, k=3, m1=1, fy=1)      # 2 saturated circles: the mirror pair
True
>>> thesis_unsolvable(n=8, k=3, m1=1, fy=1)           # Theorem 3.7.4(1): n > 2 k m_1 = 6
('thm-3.7.4', True)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterator

__all__ = ["Params", "required_saturated", "symmetric_final_exists", "witness_split",
           "criterion_371", "criterion_372", "criterion_373", "criterion_374", "criterion_331",
           "thesis_unsolvable", "compare_all", "Disagreement", "decided_by"]


@dataclass(frozen=True)
class Params:
    """``n`` robots (even, none on the axis), ``k``, ``m_1`` mirror pairs and ``|F_y|``."""

    n: int
    k: int
    m1: int
    fy: int

    @property
    def m(self) -> int:
        """``m = 2 m_1 + |F_y|`` (Section 3.7.1)."""
        return 2 * self.m1 + self.fy

    @property
    def cls(self) -> str:
        """``I4`` when ``F_y`` is empty, else ``I5`` (Section 3.2; no robot on the axis)."""
        return "I4" if self.fy == 0 else "I5"


def required_saturated(n: int, k: int, m: int) -> int:
    """The number of saturated circles a final configuration of the regime needs.

    ``m`` for ``n >= km`` (Sections 3.2.1 and 3.6.2), ``p_1 = floor(n/k)`` for ``n < km``
    (Section 3.7.2, read with ``0 <= p_2 < k``; see docs/interpretations.md).
    """
    return m if n >= k * m else n // k


def witness_split(n: int, k: int, m1: int, fy: int) -> tuple[int, int] | None:
    """``(a, b)``: ``a`` mirror pairs and ``b`` axis circles saturated, or None if impossible.

    Prefers few axis circles. ``n`` must be even (robots in mirror pairs).
    """
    s = required_saturated(n, k, 2 * m1 + fy)
    for b in range(0, (fy if k % 2 == 0 else 0) + 1):
        if (s - b) % 2 == 0 and 0 <= (s - b) // 2 <= m1:
            return (s - b) // 2, b
    return None


def symmetric_final_exists(n: int, k: int, m1: int, fy: int) -> bool:
    """True iff a final configuration symmetric about the y-axis, no robot on it, exists."""
    if n % 2:
        raise ValueError(f"n={n!r}: a mirror-symmetric robot set off the axis has even size")
    return witness_split(n, k, m1, fy) is not None


def p_window(x2: int, k: int, m1: int) -> bool:
    """``exists p in [1, m_1]: k(p-1) < X < kp and X - k(p-1) >= ceil(k/2)`` with ``X = x2/2``.

    ``x2`` is ``2X`` so that half-integers stay exact (integers only).
    """
    ceil_half = (k + 1) // 2
    return any(2 * k * (p - 1) < x2 < 2 * k * p and x2 - 2 * k * (p - 1) >= 2 * ceil_half
               for p in range(1, m1 + 1))


def criterion_331(q: Params) -> bool:
    """Theorems 3.3.1 / 3.6.1: I5 (no robot on the axis) and k odd (n >= km)."""
    return q.cls == "I5" and q.k % 2 == 1


def criterion_371(q: Params) -> bool:
    """Theorem 3.7.1: I4 and the p-window on ``n/2``."""
    return q.cls == "I4" and p_window(q.n, q.k, q.m1)


def criterion_372(q: Params) -> bool:
    """Theorem 3.7.2: I5, k even, ``n > k|F_y|`` and the p-window on ``(n - k|F_y|)/2``."""
    return (q.cls == "I5" and q.k % 2 == 0 and q.n > q.k * q.fy
            and p_window(q.n - q.k * q.fy, q.k, q.m1))


def criterion_373(q: Params) -> bool:
    """Theorem 3.7.3: I5, ``k = 1`` and ``n > 2 m_1``."""
    return q.cls == "I5" and q.k == 1 and q.n > 2 * q.m1


def criterion_374(q: Params) -> bool:
    """Theorem 3.7.4: I5, odd ``k > 1`` and (1) ``n > 2km_1`` or (2) ``n < 2km_1`` + p-window."""
    if not (q.cls == "I5" and q.k > 1 and q.k % 2 == 1):
        return False
    return q.n > 2 * q.k * q.m1 or (q.n < 2 * q.k * q.m1 and p_window(q.n, q.k, q.m1))


_SLACK = (("thm-3.7.1", criterion_371), ("thm-3.7.2", criterion_372),
          ("thm-3.7.3", criterion_373), ("thm-3.7.4", criterion_374))


def thesis_unsolvable(n: int, k: int, m1: int, fy: int) -> tuple[str, bool]:
    """The thesis's verdict: (claim id that decides, True if declared unsolvable).

    ``n = km``: Theorem 3.3.1; ``n > km``: Theorem 3.6.1; ``n < km``: the union of Theorems
    3.7.1-3.7.4 (Theorem 3.7.5 says every other configuration is solvable). The claim id is
    the impossibility theorem whose criterion holds, else the regime's algorithm theorem
    (3.5.10, 3.6.2 or 3.7.5) that claims solvability.
    """
    q = Params(n, k, m1, fy)
    if n >= k * q.m:
        exact = n == k * q.m
        if criterion_331(q):
            return ("thm-3.3.1" if exact else "thm-3.6.1"), True
        return ("thm-3.5.10" if exact else "thm-3.6.2"), False
    for cid, crit in _SLACK:
        if crit(q):
            return cid, True
    return "thm-3.7.5", False


@dataclass(frozen=True)
class Disagreement:
    """One parameter tuple where the thesis's criterion and the orbit count differ."""

    params: Params
    claim: str
    thesis_unsolvable: bool
    symmetric_final: bool
    split: tuple[int, int] | None

    def explain(self) -> str:
        q = self.params
        head = f"n={q.n}, k={q.k}, m_1={q.m1}, |F_y|={q.fy} (m={q.m}, {q.cls})"
        if self.thesis_unsolvable:
            a, b = self.split or (0, 0)
            return (f"{head}: {self.claim} declares it unsolvable, but a mirror-symmetric final "
                    f"configuration with no robot on the y-axis exists ({a} mirror pair(s) and "
                    f"{b} axis circle(s) saturated, {required_saturated(q.n, q.k, q.m)} circles)")
        return (f"{head}: no criterion fires ({self.claim}), but no mirror-symmetric final "
                "configuration without robots on the y-axis exists (mirror adversary wins)")


def parameter_tuples(max_k: int, max_m1: int, max_fy: int, max_n: int) -> Iterator[Params]:
    for k in range(1, max_k + 1):
        for m1 in range(0, max_m1 + 1):
            for fy in range(0, max_fy + 1):
                if 2 * m1 + fy == 0:
                    continue
                for n in range(2, max_n + 1, 2):
                    yield Params(n, k, m1, fy)


def compare_all(max_k: int = 7, max_m1: int = 5, max_fy: int = 4,
                max_n: int = 60) -> tuple[int, list[Disagreement]]:
    """Compare the thesis's criteria with the orbit count on every tuple within the bound.

    Returns the number of tuples checked and the disagreements (smallest first).
    """
    count, bad = 0, []
    for q in parameter_tuples(max_k, max_m1, max_fy, max_n):
        count += 1
        cid, unsolvable = thesis_unsolvable(q.n, q.k, q.m1, q.fy)
        exists = symmetric_final_exists(q.n, q.k, q.m1, q.fy)
        if unsolvable == exists:  # unsolvable must mean: no symmetric final exists
            bad.append(Disagreement(q, cid, unsolvable, exists,
                                    witness_split(q.n, q.k, q.m1, q.fy)))
    bad.sort(key=lambda d: (d.params.n + d.params.k * d.params.m, d.params.n, d.params.k))
    return count, bad


def decided_by(claims: tuple[str, ...], max_k: int = 7, max_m1: int = 5, max_fy: int = 4,
               max_n: int = 60) -> int:
    """How many tuples of the bound the criteria assign to one of ``claims`` (exercised)."""
    return sum(1 for q in parameter_tuples(max_k, max_m1, max_fy, max_n)
               if thesis_unsolvable(q.n, q.k, q.m1, q.fy)[0] in claims)
