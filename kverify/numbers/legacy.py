"""Select the code paths kverify had before the speed work of issue 17 (for benchmarks).

``KVERIFY_LEGACY`` is a comma-separated list of parts (``classify``, ``engine``, ``check``, or
``all``). A part listed there runs its previous implementation, so ``benchmarks/`` can measure
old and new side by side in one process on a shared machine, and tests can compare their
outputs. The variable is read on every call (benchmarks switch it between runs).

Examples
--------
>>> import os
>>> os.environ["KVERIFY_LEGACY"] = "engine"
>>> legacy("engine"), legacy("classify")
(True, False)
>>> del os.environ["KVERIFY_LEGACY"]
>>> legacy("engine")
False
"""

from __future__ import annotations

import os

__all__ = ["legacy", "PARTS"]

PARTS = ("classify", "keyed", "engine", "check", "tower", "check3", "compact", "no-axis",
         "check4", "ca-leaf", "check5", "check6", "check7", "fraction-zero", "intern",
         "check8", "compact-degree", "denest", "stops", "opaque-hull",
         "measure-stop", "hull-by-value", "tower-first")
# ca-leaf: a canonical-value (qq) node enters Calcium through its qqbar value, computed if
#   missing (before: minutes of resultants for a number beyond the tower; now node.a in Calcium);
# check: no hash-consed points;
# check3: the checker before its third pass (no move/agreement memos, no shared edges of work);
# check4: the checker before its fourth pass (dict successor rows, unshared plan strings...);
# check5: the checker before its fifth pass (the Look's segment tests not memoized on the
#   hash-consed points; docs/modelcheck.md, "fifth pass")
# check6: the checker before its sixth pass (Look records not memoized, points shared again
#   after every step, rho and the legacy switches read on every progress-measure call...;
#   docs/modelcheck.md, "sixth pass")
# check7: the checker before its seventh pass (computed points compacted before they are
#   hash-consed...; docs/modelcheck.md, "seventh pass")
# check8: the checker before its eighth pass (an ASYNC Move through the engine's copy, then
#   the interning of the changed record and the ghost update; docs/modelcheck.md, "eighth pass")
# keyed: the first-pass classification (no memo on combinatorial keys) (issue 17)
# compact: engine.exact.compact computes the degree of numbers beyond the tower too (issue 14)
# tower-first: numbers.algebraic._exact_sign tries the polynomial memo, the expansion by quotients
#   and Calcium before the tower (before: the tower's normal form right after the memo; lead, 18 Dec)
# fraction-zero: no zero test by quotients of polynomials in the atoms before Calcium
#   (kverify.numbers.polymemo.rational_zero; issue 14, seventh pass)
# intern: canonical-value nodes are not hash-consed by value (kverify.numbers.algebraic.canonical;
#   issue 14, seventh pass)
# compact-degree: engine.exact.compact computes the minimal polynomial of every tower number
#   (before: a quadratic identity in the tower ring, kverify.numbers.tower.quadratic_relation;
#   issue 14, o2-fixed-outside)
# denest: the expansion by quotients in the atoms keeps sqrt((u + v r)^2) as a root atom
#   (before |u + v r|, kverify.numbers.polymemo._square_root; issue 14, o2-interior fixed-q)
# no-axis: AlgorithmNoAxis without the translated group of F (issue 13)
# stops: System.stop_fracs / may_end recompute the stop family of every record (before: the
#   family memoized on the path's value, may_end read from it; issue 14, o2-fixed-outside,
#   branch opaque; benchmarks/bench_opaque_stops.py)
# opaque-hull: kverify.algorithms.opaque_notions recomputes the hull edges on every in_out_h /
#   in_int_h call (before: memoized on the robots tuple; issue 14, branch opaque)
# measure-stop: the Chapter 5 measures decide g_i(t') + delta <= g_i(t) from the distances
#   even when q_i(t') = q_i(t) (before: from the stop fraction and the non-rigid rule, exact by
#   construction; kverify.check.opaque_properties; issue 14, Z_6 on o2-phase4-k2)
# hull-by-value: the opaque hull memo (and the Chapter 5 checker's U1/U2 and phase caches) keyed
#   by the robots' values, so that a hit on equal points built along another path proves their
#   equality exactly, in qqbar (before: keyed by the points' identity; issue 14, branch opaque,
#   py-spy of the opaque-2 claims run of 18 December: 49-100 % of a row's samples there)


def _raw() -> str | None:
    # os.environ.get decodes on every call (about 2.5 us, called in hot loops of the checker):
    # read the undecoded table of os.environ where it exists (POSIX), else the mapping
    data = getattr(os.environ, "_data", None)
    encode = getattr(os.environ, "encodekey", None)
    if isinstance(data, dict) and encode is not None:
        v = data.get(_KEY if _KEY is not None else encode("KVERIFY_LEGACY"))
        return None if v is None else os.environ.decodevalue(v)
    return os.environ.get("KVERIFY_LEGACY")


_KEY: object | None
try:
    _KEY = getattr(os.environ, "encodekey")("KVERIFY_LEGACY")
except AttributeError:  # pragma: no cover - non-POSIX
    _KEY = None

_PARSED: dict[str, frozenset[str]] = {}


def legacy(part: str) -> bool:
    """True when ``KVERIFY_LEGACY`` selects the old implementation of ``part``."""
    raw = _raw()
    if not raw:
        return False
    names = _PARSED.get(raw)
    if names is None:
        names = _PARSED[raw] = frozenset(s.strip() for s in raw.split(","))
    return part in names or "all" in names
