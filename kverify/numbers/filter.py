"""Float enclosures of exact numbers, for static floating-point filters (layer 0).

:func:`enclose` turns an exact real (``mpq`` or :class:`~kverify.numbers.Alg`) into a pair
``(f, e)`` of floats with the guarantee ``|x - f| <= e``. The geometric predicates
(:mod:`kverify.geometry.predicates`) evaluate a determinant on the ``f`` values, bound its error
from the ``e`` values and the rounding of every float operation, and decide the sign only when
the float result exceeds that bound; otherwise they call the exact code. This is the static
filter of Fortune and Van Wyk (1993) and Shewchuk (1997): floats only filter, the exact path
decides everything the filter cannot prove. No sign is ever decided by a float alone.

Error analysis of one enclosure
-------------------------------
Let ``u = 2**-53`` (unit roundoff, round to nearest) and ``U = 2**-52 > u / (1 - u)``: for a
float operation with normal (or exactly representable) result ``r = fl(a op b)`` we have
``|a op b - r| <= U |r|``.

* ``mpq`` ``x``: ``f = float(x)``. gmpy2 may truncate rather than round, so we assume an error of
  up to 2 ulps and use ``e = |f| 2**-50`` (ulp(f) <= |f| 2**-52 for normal f: 4 ulps), even
  for integers that convert exactly (a zero error would only matter for proving a zero, which
  the filter never does). Exact zero: ``(0.0, 0.0)``. Enclosures of top-level rationals are
  kept in a bounded dict (a hit costs about 0.08 us, a conversion 0.3 us, but the first hash
  of an ``mpq`` about 0.7 us).
* ``Alg`` q2 ``x = a + b sqrt(d)``: ``fa, ea`` and ``fb, eb`` as above; ``d < 2**53`` so
  ``float(d)`` is exact (otherwise None) and ``s = sqrt(float(d))`` is correctly rounded
  (IEEE 754): ``|sqrt(d) - s| <= es = U s``. The product ``p = fl(fb s)`` has
  ``|b sqrt(d) - p| <= eb (s + es) + |fb| es + U |p| = ep`` and the sum ``f = fl(fa + p)`` has
  ``|x - f| <= ea + ep + U |f|``.
* Other ``Alg`` nodes: the cached 64-bit ``arb`` ball ``[m +- r]`` (if any) gives ``f = float(m)``
  (``|m - f| <= 2**-50 |f|``, even if the conversion truncates) and
  ``e = float(r) (1 + 2**-50) + 2**-50 |f| + 2**-1022`` (the last term in case ``r`` underflows).

Every bound is then multiplied by ``1 + 2**-40`` (the few roundings *in computing the bound*
each lose at most a factor ``1 - u``). Magnitudes outside ``[1e-150, 1e150]`` (and anything not
finite) give None, so no input to a predicate underflows or overflows.

Examples
--------
>>> from kverify.numbers.rational import Q
>>> enclose(Q(0))
(0.0, 0.0)
>>> f, e = enclose(Q(1, 3)); abs(f - 1/3) <= e and e < 1e-15
True
>>> enclose(Q(10) ** 200) is None
True
"""

from __future__ import annotations

import math
import os
import sys

import flint
from gmpy2 import mpq

from .algebraic import Alg

__all__ = ["enclose", "FILTER_STATS", "ENABLED", "LO", "HI", "U", "SAFETY", "reset_stats"]

_MPQ = type(mpq(0))

U = 2.0 ** -52
"""Relative rounding bound of one float operation: ``u / (1 - u) < 2**-52`` with ``u = 2**-53``."""
SAFETY = 1.0 + 2.0 ** -40
"""Inflation of every computed bound (covers the rounding of the bound arithmetic itself)."""
LO, HI = 1e-150, 1e150
"""Accepted magnitudes of nonzero enclosed values; outside them :func:`enclose` gives None."""
_Q_REL = 2.0 ** -50
_MIN_NORMAL = sys.float_info.min
_EXACT_INT = 2 ** 53  # float(d) is exact below this

ENABLED = not os.environ.get("KVERIFY_NO_FILTER")
"""False when the environment variable ``KVERIFY_NO_FILTER`` is set (read once at import):
the predicates then go straight to the exact code (for benchmarks)."""

FILTER_STATS: dict[str, int] = {}
"""Counters ``<predicate>_filter`` (sign decided by the float filter) and ``<predicate>_exact``
(fell back to the exact code), ``orient_zero`` (orientations proved zero from equal
coordinates, without the exact code) and ``orient_rational`` / ``dot_rational`` (all inputs
rational: inline exact ``mpq`` arithmetic, no float); see :func:`reset_stats`."""

_QCACHE: dict[mpq, tuple[float, float] | None] = {}
_QCACHE_MAX = 1 << 16
_NONE = ()  # cached "no enclosure" marker for q2 nodes (an Alg's _fe slot)


def reset_stats() -> None:
    """Zero the counters of :data:`FILTER_STATS` (keys of every filtered predicate)."""
    for name in ("orient", "dot", "compare_dist", "side_of_circle"):
        FILTER_STATS[name + "_filter"] = 0
        FILTER_STATS[name + "_exact"] = 0
    FILTER_STATS["orient_zero"] = 0
    FILTER_STATS["orient_rational"] = 0
    FILTER_STATS["dot_rational"] = 0


reset_stats()


def _enclose_q(x: mpq) -> tuple[float, float] | None:
    """``(f, e)`` for a rational: ``e = |f| 2**-50`` (4 ulps, see the module docstring)."""
    if not x:
        return 0.0, 0.0
    try:
        f = float(x)
    except OverflowError:
        return None
    a = abs(f)
    if not LO <= a <= HI:
        return None
    return f, a * _Q_REL


def enclose_q(x: mpq) -> tuple[float, float] | None:
    """Cached :func:`_enclose_q` (a bounded dict: cleared when it reaches 65536 entries)."""
    r = _QCACHE.get(x, _NONE)
    if r is _NONE:
        if len(_QCACHE) >= _QCACHE_MAX:
            _QCACHE.clear()
        r = _QCACHE[x] = _enclose_q(x)
    return r  # type: ignore[return-value]


def _enclose_q2(a: mpq, b: mpq, d: int) -> tuple[float, float] | None:
    """``(f, e)`` for ``a + b sqrt(d)`` (see the module docstring for the bound)."""
    if d >= _EXACT_INT:
        return None
    qa, qb = _enclose_q(a), _enclose_q(b)  # not via the dict: the result is cached in _fe
    if qa is None or qb is None:
        return None
    fa, ea = qa
    fb, eb = qb
    s = math.sqrt(float(d))
    es = U * s
    p = fb * s
    ep = eb * (s + es) + abs(fb) * es + U * abs(p)
    f = fa + p
    e = (ea + ep + U * abs(f)) * SAFETY
    if not abs(f) <= HI or (f and abs(f) < LO):
        return None
    return f, e


def _enclose_arb(ball: flint.arb) -> tuple[float, float] | None:
    """``(f, e)`` from a rigorous ``arb`` ball ``[m +- r]``."""
    if not ball.is_finite():
        return None
    f = float(ball.mid())
    r = float(ball.rad())
    a = abs(f)
    if not (math.isfinite(f) and math.isfinite(r)) or a > HI or r > HI or (f and a < LO):
        return None
    return f, (r * (1.0 + 2.0 ** -50) + _Q_REL * a + _MIN_NORMAL) * SAFETY


def enclose(x: object) -> tuple[float, float] | None:
    """Floats ``(f, e)`` with ``|x - f| <= e`` guaranteed, or None when no safe pair exists.

    Parameters
    ----------
    x : mpq or Alg
        An exact real number.

    Returns
    -------
    tuple of float or None
        ``(f, e)``; None for magnitudes outside ``[1e-150, 1e150]``, ``q2`` numbers with
        ``d >= 2**53`` and general :class:`Alg` nodes without a cached ``arb`` ball.

    Notes
    -----
    The enclosure of a ``q2`` node is cached in its ``_fe`` slot; a general node's only once
    found (its ball may be computed later).

    Examples
    --------
    >>> from kverify.numbers.algebraic import sqrt
    >>> from kverify.numbers.rational import Q
    >>> f, e = enclose(1 + sqrt(Q(2))); abs(f - 2.414213562373095) < 1e-15 and 0 < e < 1e-14
    True
    """
    if isinstance(x, _MPQ):
        return enclose_q(x)
    if not isinstance(x, Alg):
        return None
    fe = x._fe
    if fe is not None:
        return fe if len(fe) == 2 else None     # () is the cached "no enclosure"
    if x.op == "q2":
        fe = _enclose_q2(x.a, x.b, x.d)
        x._fe = _NONE if fe is None else fe
        return fe
    if x._arb is None:
        return None
    fe = _enclose_arb(x._arb)
    if fe is not None:
        x._fe = fe
    return fe
