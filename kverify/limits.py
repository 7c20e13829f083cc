"""Every input limit of kverify, in one place (README "Limits"; issue 20).

Each limit is refused at once with a one-line :class:`~kverify.errors.InputError` (exit status
2), before any costly work. The values are chosen so that every legitimate instance passes: the
thesis examples (``examples/thesis/*.json``), the findings (``counterexamples/``), the test
instances and the traces kverify itself writes. ``tests/test_hostile.py`` checks both sides:
the shipped instances pass, the hostile corpus (``tests/data/hostile/``) is refused.

Layer 0 (imports nothing from kverify).

Examples
--------
>>> MAX_DIGITS, MAX_DEGREE, MAX_JOBS, MAX_POINTS
(400, 8, 64, 40)
>>> describe()["MAX_FILE_BYTES"]
20000000
"""

from __future__ import annotations

__all__ = ["MAX_FILE_BYTES", "MAX_JSON_DEPTH", "MAX_NUMBER_LENGTH", "MAX_DEPTH", "MAX_DIGITS",
           "MAX_EXPONENT", "MAX_BITS", "MAX_NODES", "MAX_DEGREE", "MAX_RADICALS",
           "MAX_CONFIG_RADICALS", "MAX_DAG_NODES", "MAX_ZERO_LEVELS", "MAX_DIFF_DEPTH", "MAX_POINTS", "MAX_K", "MAX_EVENTS",
           "MAX_JOBS", "MAX_STRING", "MAX_CHECKPOINT_BYTES", "describe"]

# -- files ------------------------------------------------------------------------------------
MAX_FILE_BYTES = 20_000_000
"""Largest configuration, trace or claims file read (bytes). Only regular files are read, and
at most ``MAX_FILE_BYTES + 1`` bytes are ever requested (``/dev/zero`` and FIFOs are refused)."""

MAX_JSON_DEPTH = 64
"""Deepest nesting of JSON arrays/objects in any input file (a trace needs 5)."""

MAX_STRING = 100_000
"""Longest JSON string value kept in a name, a note or a light colour (characters)."""

# -- numbers (kverify.numbers.parse, kverify.engine.exact) ------------------------------------
MAX_NUMBER_LENGTH = 2000
"""Longest number string (characters)."""

MAX_DEPTH = 40
"""Deepest nesting of parentheses, signs and square roots in one number string."""

MAX_DIGITS = 400
"""Most digits of one literal, and of a JSON integer (``10**400`` is refused)."""

MAX_EXPONENT = 64
"""Largest ``|e|`` of a power ``x**e`` (exponents are integer literals; powers do not chain)."""

MAX_BITS = 40_000
"""Largest size of any intermediate value: for a rational the bits of numerator plus
denominator; for an algebraic number a proven bound on the bits of its magnitude and of its
rational leaves (:func:`kverify.numbers.bounds.height`)."""

MAX_NODES = 2000
"""Most operations in one number string."""

MAX_RADICALS = 3
"""Most distinct square roots (of non-squares) one input number may involve."""

MAX_DEGREE = 2 ** MAX_RADICALS
"""The algebraic degree bound of one input number: ``2**r`` for ``r`` distinct square roots is
a proven upper bound on the degree (a tower of quadratic extensions). 8 admits every thesis
instance (they are of degree <= 2) and refuses ``sqrt(2)+sqrt(3)+sqrt(5)+sqrt(7)`` (16)."""

MAX_CONFIG_RADICALS = 3
"""Most independent square roots over all coordinates of one configuration, and of one number
of a trace (the field the symmetry computations work in has degree at most ``2**3 = 8``).
Measured on the loaded shared machine: the worst configurations found at this limit (nested
radicals of degree 8 in three fixed points) classify in ~15 s; at 4 they took over 40 s."""

MAX_TRACE_RADICALS = 6
"""Most independent square roots of one ``{"dag": [...]}`` number of a trace file. The engine's
own positions can exceed :data:`MAX_CONFIG_RADICALS` (a non-rigid stop at exactly delta along a
path of degree 8 adds a root: the line-46 ``drop-rk-term`` check wrote a trace with 4, which
``replay`` then refused), so a trace admits as many as the exact tower of square roots
(:mod:`kverify.numbers.tower`) represents; the size limits (:data:`MAX_DAG_NODES`,
:data:`MAX_BITS`) still apply."""

MAX_ZERO_LEVELS = 2
"""Deepest level of canonical-value nodes (``qq``) that the exact zero test by quotients of
polynomials (:func:`kverify.numbers.polymemo.rational_zero`) looks through before it hands a
sign to FLINT's Calcium: the test is tried with the nodes as atoms, then through 1 and 2 levels
(each attempt is bounded by ``polymemo.MAX_NODES`` nodes and ``MAX_TERMS`` terms; a zero it
does not find is decided by Calcium and ``qqbar`` as before)."""

MAX_DIFF_DEPTH = 64
"""Most nested reductions of the sign of a difference of two numbers of one shape to a smaller
difference (``sqrt(p) - sqrt(q)`` to ``p - q`` and the like,
:func:`kverify.numbers.algebraic._difference_sign`); deeper ones are decided by the exact
methods as before (the recursion stays far from Python's limit)."""

MAX_DAG_NODES = 20_000
"""Most nodes of one ``{"dag": [...]}`` number of a trace file (kverify.engine.exact)."""

# -- configurations and runs --------------------------------------------------------------------
MAX_POINTS = 40
"""Most robots, and most fixed points, of one configuration file. Every thesis instance has
n <= 10 and m <= 6. ``classify`` is cubic in n (the visibility test of the final-configuration
witness) and ``show`` quadratic in m (rho): measured on the shared 2-core machine, 40 random
robots classify in ~11 s, 100 in ~66 s and 300 in over 100 s; so 10**5 points are refused."""

MAX_K = 10_000
"""Largest k (robots per circle). k > n is legal (then no circle can be formed), but a k of
thousands of digits is refused."""

MAX_EVENTS = 1_000_000
"""Most events of one trace file."""

MAX_SWEEP_GRID = 1_000
"""Most grid points of ``kverify sweep --grid`` (every placement of n robots on them is run)."""

MAX_SECONDS = 86_400
"""Largest time budget of one command (``check --timeout``, ``proofs --model-timeout``): a day.
A budget bounds work and decides nothing; a run that hits it is incomplete."""

MAX_EVIDENCE_TEXT = 20_000
"""Most characters of one text field of a claim's stored evidence (``proofs/results.json``): a
longer one (a violation message quoting a large exact number) is cut, with the number of
characters cut; the counterexample itself is kept whole in its trace file."""

MAX_JOBS = 64
"""Most local worker processes (``--jobs``)."""

MAX_CHECKPOINT_BYTES = 8_000_000_000
"""Largest ``kverify check`` checkpoint read back by ``--resume`` (bytes)."""


def describe() -> dict[str, int]:
    """Every limit by name (for ``--json`` reports and the README table)."""
    return {name: globals()[name] for name in __all__ if name.startswith("MAX_")}
