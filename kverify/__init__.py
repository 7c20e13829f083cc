"""kverify: exact-geometry verification of k-circle formation by autonomous mobile robots.

The public Python API (:mod:`kverify.api`), imported on first use so that ``import kverify``
stays cheap::

    import kverify
    c = kverify.load("examples/thesis/fig3.15A.json")
    kverify.classify(c)            # every model: class, verdict, theorem, obstruction check
    kverify.symmetry(c)            # the exact automorphism group of R u F
    kverify.simulate(c, "one-axis", scheduler="fsync", seed=0)
    kverify.check(c, "one-axis", scheduler="fsync", depth=4)
    kverify.plot(c, symmetry=True, model="one-axis").save("fig.pdf")

Layers import downward only (a test enforces it)::

    numbers -> geometry (+ configuration, fileformat) -> symmetry -> models/classify
      -> algorithms -> engine -> check -> enumerate/search/strategies/proofs/plot -> cli, api

The rational path never imports SymPy.
"""

import sys
import types
from typing import Any

from ._version import __version__

__all__ = ["__version__", "load", "config", "classify", "symmetry", "simulate", "check",
           "plot"]

_API = ("load", "config", "classify", "symmetry", "simulate", "check", "plot")
_SUBPACKAGES = ("classify", "symmetry", "check", "plot")
"""API names that are also subpackages: ``kverify.classify`` *is* the subpackage (so
``import kverify.classify as kc`` and ``kverify.classify.classify_all`` keep working), and
calling it calls :func:`kverify.api.classify`."""


def _api(name: str) -> Any:
    import importlib

    return getattr(importlib.import_module("kverify.api"), name)


class _CallableModule(types.ModuleType):
    """A subpackage that can be called: ``kverify.classify(config)``."""

    def __call__(self, *args: Any, **kwargs: Any) -> Any:
        return _api(self.__name__.rsplit(".", 1)[1])(*args, **kwargs)


class _Package(types.ModuleType):
    """The ``kverify`` package: makes the API subpackages callable as they are imported."""

    def __setattr__(self, name: str, value: Any) -> None:
        if name in _SUBPACKAGES and type(value) is types.ModuleType:
            value.__class__ = _CallableModule
        super().__setattr__(name, value)


sys.modules[__name__].__class__ = _Package


def __getattr__(name: str) -> Any:
    """Lazy access to :mod:`kverify.api` and the callable subpackages (PEP 562)."""
    if name in _SUBPACKAGES:
        import importlib

        return importlib.import_module(f"kverify.{name}")
    if name in _API:
        return _api(name)
    raise AttributeError(f"module 'kverify' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(list(globals()) + list(_API))
