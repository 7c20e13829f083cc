"""Overlay providers for ``kverify plot``: each fills part of an :class:`~kverify.plot.Overlay`.

A provider is ``provider(config, args, overlay) -> None``; it is applied when its option is set.
Providers import their layer lazily.
"""

from __future__ import annotations

import argparse
from typing import Any, Callable

__all__ = ["PROVIDERS", "apply"]

PROVIDERS: dict[str, Callable] = {}

from ._symmetry_overlay import symmetry_overlay  # noqa: E402  (symmetry engineer)

PROVIDERS["symmetry"] = symmetry_overlay

from ._model_overlay import model_overlay  # noqa: E402  (classifier engineer)

PROVIDERS["model"] = model_overlay


def apply(config, args: "argparse.Namespace | Any", overlay) -> None:
    for option, provider in PROVIDERS.items():
        if getattr(args, option, None):
            provider(config, args, overlay)
