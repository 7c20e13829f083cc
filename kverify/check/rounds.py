"""The checker's synchronous action: one SSYNC/FSYNC round of engine events.

Under ASYNC an action of the robot model is one engine event; under SSYNC and FSYNC it is a
:class:`Round`: the Looks of the activated robots, the ``go`` event and their moves (Section
1.2.6). Shared by the robot model (:mod:`kverify.check.robots`), the mirror adversary, the
progress measure and the counterexample report.

Layer 6 (check).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

__all__ = ["Round"]


@dataclass(frozen=True)
class Round:
    """An SSYNC/FSYNC round: the engine events of one activation (looks, go, moves)."""

    events: tuple[Any, ...]
    robots: tuple[int, ...]

    def describe(self) -> str:
        """A one-line description for reports."""
        return f"round of robots {list(self.robots)}"
