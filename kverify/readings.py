"""Readings: the named variants of a passage the thesis leaves ambiguous, undefined or garbled.

Where the text admits more than one faithful reading, kverify implements each one as a named
value of a :class:`Reading` and never silently picks one: the default is the most faithful
reading, the others can be selected with ``--reading NAME=VALUE`` on ``simulate``, ``check``,
``search`` and ``proofs``, and the claims registry runs a claim under every combination that
matters. Each reading is written up in ``docs/interpretations.md`` under its ``section``.

A module that implements a variant registers its reading at import time with :func:`register`
and reads the value chosen for a run from the :class:`Readings` it is given (an algorithm is
built for a ``Readings`` value, so plans of different readings are never mixed in one memo).

Layer 0 (numbers): imports only :mod:`kverify.errors`.

Examples
--------
>>> r = register(Reading("example.step", "3.4.4", "the undefined step",
...                      values=("stay", "skip"), default="stay"))
>>> chosen = Readings.parse(["example.step=skip"])
>>> chosen.get("example.step"), Readings().get("example.step")
('skip', 'stay')
>>> Readings.parse(["example.step=jump"])
Traceback (most recent call last):
...
kverify.errors.InputError: --reading: example.step: must be one of stay, skip, got 'jump'
>>> unregister("example.step")
"""

from __future__ import annotations

from dataclasses import dataclass, field
from itertools import product
from typing import Iterable, Iterator, Mapping

from .errors import InputError

__all__ = ["Reading", "Readings", "READINGS", "register", "unregister", "get_reading",
           "readings_for"]

_NAME_MAX = 80


@dataclass(frozen=True)
class Reading:
    """One ambiguous passage and its plausible readings.

    Attributes
    ----------
    name : str
        Dotted identifier, ``<procedure>.<symbol>`` (``"subproc-3.1.line46"``, ``"rho.m1"``).
    section : str
        Thesis section of the passage (``"3.4.4"``).
    passage : str
        The quoted text (short), or a one-line summary of what is undefined.
    values : tuple of str
        The readings, the most faithful first unless ``default`` says otherwise.
    default : str
        The reading used when none is chosen.
    meaning : dict
        One sentence per value: what the code does under that reading.
    scope : tuple of str
        Algorithm or criterion keys the reading changes (``("one-axis",)``); claims use it to
        decide which combinations matter.
    """

    name: str
    section: str
    passage: str
    values: tuple[str, ...]
    default: str
    meaning: Mapping[str, str] = field(default_factory=dict)
    scope: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if not self.values or self.default not in self.values:
            raise ValueError(f"reading {self.name}: default {self.default!r} not among "
                             f"{self.values!r}")
        if len(set(self.values)) != len(self.values):
            raise ValueError(f"reading {self.name}: repeated value")


READINGS: dict[str, Reading] = {}
"""Every registered reading, by name (filled by the modules that implement them)."""


def register(reading: Reading) -> Reading:
    """Add ``reading`` to :data:`READINGS` (idempotent for an identical definition)."""
    old = READINGS.get(reading.name)
    if old is not None and old != reading:
        raise ValueError(f"reading {reading.name!r} registered twice with different values")
    READINGS[reading.name] = reading
    return reading


def unregister(name: str) -> None:
    """Remove a reading (tests only)."""
    READINGS.pop(name, None)


def get_reading(name: str) -> Reading:
    """The registered reading ``name``, or an :class:`InputError` naming the known ones."""
    r = READINGS.get(name)
    if r is None:
        known = ", ".join(sorted(READINGS)) or "none"
        raise InputError(None, "--reading", f"unknown reading {name[:_NAME_MAX]!r} "
                                            f"(known: {known})")
    return r


@dataclass(frozen=True)
class Readings:
    """The readings chosen for one run: a frozen map name -> value; unset names use defaults.

    Hashable, so it can key caches and travel to worker processes.
    """

    chosen: tuple[tuple[str, str], ...] = ()

    def __post_init__(self) -> None:
        for name, value in self.chosen:
            r = get_reading(name)
            if value not in r.values:
                raise InputError(None, "--reading", f"{name}: must be one of "
                                                    f"{', '.join(r.values)}, got {value[:_NAME_MAX]!r}")
        object.__setattr__(self, "chosen", tuple(sorted(dict(self.chosen).items())))

    def get(self, name: str) -> str:
        """The value of reading ``name`` in this run (its default when not chosen)."""
        for n, v in self.chosen:
            if n == name:
                return v
        return get_reading(name).default

    def with_(self, **values: str) -> "Readings":
        """A copy with some readings set (names with ``_`` for ``-`` are not translated)."""
        d = dict(self.chosen)
        d.update(values)
        return Readings(tuple(d.items()))

    def set(self, name: str, value: str) -> "Readings":
        """A copy with reading ``name`` set to ``value``."""
        d = dict(self.chosen)
        d[name] = value
        return Readings(tuple(d.items()))

    def to_dict(self) -> dict[str, str]:
        """Only the readings chosen explicitly (JSON, traces)."""
        return dict(self.chosen)

    def resolved(self, names: Iterable[str]) -> dict[str, str]:
        """The value of each of ``names``, defaults included (reports)."""
        return {n: self.get(n) for n in names}

    @staticmethod
    def from_dict(d: object, file: str | None = None) -> "Readings":
        """Read ``{"name": "value"}`` (a trace's ``readings``); errors name the file."""
        if not isinstance(d, dict) or not all(isinstance(k, str) and isinstance(v, str)
                                              for k, v in d.items()):
            raise InputError(file, "readings", "must be an object of strings")
        try:
            return Readings(tuple(d.items()))
        except InputError as e:
            raise InputError(file, "readings", e.problem) from None

    @staticmethod
    def parse(args: Iterable[str] | None) -> "Readings":
        """Parse ``--reading NAME=VALUE`` arguments."""
        pairs = []
        for a in args or ():
            name, sep, value = a.partition("=")
            if not sep or not name or not value:
                raise InputError(None, "--reading", f"expected NAME=VALUE, got {a[:_NAME_MAX]!r}")
            pairs.append((name.strip(), value.strip()))
        return Readings(tuple(pairs))


def readings_for(scope: str) -> list[Reading]:
    """The registered readings that change ``scope`` (an algorithm or criterion key)."""
    return [r for r in READINGS.values() if scope in r.scope]


def combinations(names: Iterable[str]) -> Iterator[Readings]:
    """Every combination of the values of the named readings (the claims' variant runs)."""
    rs = [get_reading(n) for n in names]
    for values in product(*(r.values for r in rs)):
        yield Readings(tuple((r.name, v) for r, v in zip(rs, values)))


__all__.append("combinations")
