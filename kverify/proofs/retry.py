"""The bounded retry of a grid family's explorations (Chapters 3 and 6).

A grid family explores every class with a first state bound ``max_states`` and a CPU-second
budget (the claims run's ``--model-timeout``). A class whose exploration leaves *a claim's own
properties* undecided *at its state bound* (not at its time budget) is explored once more for
that claim, with at most ``retry_states`` states and ``retry_factor`` times the CPU seconds,
whatever the outcomes of the other properties (a livelock found on the explored part of the
graph decides termination, not a lemma's safety property); a retry that runs out too leaves the
class incomplete (never verified). The families keep the retry apart from the first exploration
(Chapter 3: its own records and result log; Chapter 6: its own cache), each claim reads the
first exploration unless that leaves its properties undecided, and both bounds are stated in
the evidence's ``bound``.
README.md (section Limits) states the bounds of each family.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["StateRetry"]


@dataclass(frozen=True)
class StateRetry:
    """The first and the retry budget of one grid family's explorations.

    Examples
    --------
    >>> r = StateRetry(20_000, 400_000, 4.0)
    >>> r.budget(300.0, retry=False), r.budget(300.0, retry=True)
    ((20000, 300.0), (400000, 1200.0))
    >>> r.stopped(undecided=True, states=20_000), r.stopped(undecided=True, states=19_999)
    (True, False)
    >>> StateRetry(20_000, None, 4.0).budget(300.0, retry=True)
    (None, 300.0)
    >>> r.bound_note(300.0)
    '; a class stopped at 20000 states is explored again with at most 400000 states and 1200 CPU s'
    """

    max_states: int
    retry_states: int | None
    """None (or a bound not above ``max_states``): never retried."""
    retry_factor: float

    @property
    def enabled(self) -> bool:
        """Is a class stopped at ``max_states`` explored again?"""
        return self.retry_states is not None and self.retry_states > self.max_states

    def budget(self, timeout: float, retry: bool) -> tuple[int | None, float]:
        """``(max_states, CPU seconds)`` of a first exploration or of a retry (``None`` states:
        no retry)."""
        if not retry:
            return self.max_states, timeout
        if not self.enabled:
            return None, timeout
        return self.retry_states, timeout * self.retry_factor

    def stopped(self, undecided: bool, states: int) -> bool:
        """Did a first exploration end ``undecided`` at its state bound (after ``states``
        states), so that the retry's larger bound may decide it?"""
        return undecided and states >= self.max_states

    def bound_note(self, timeout: float) -> str:
        """The retry's part of an evidence's ``bound`` ('' when there is none)."""
        if not self.enabled:
            return ""
        return (f"; a class stopped at {self.max_states} states is explored again with at most "
                f"{self.retry_states} states and {timeout * self.retry_factor:g} CPU s")

    def row_note(self) -> str:
        """The part of a retried class's row that says so."""
        return f", explored again with at most {self.retry_states}"
