"""The explorer's CPU-time budget (Options.clock = 'cpu'): what a timeout counts.

Bounded by counts: a budget of a microsecond stops at the first poll (64 states) or the first tick, whatever the load."""

import time

import pytest

from kverify.check import Options, check
from kverify.check.decide import check_instance
from kverify.check.explore import clock_of
from kverify.check.instances import REFERENCE


def test_the_clocks() -> None:
    assert clock_of("wall") is time.monotonic and clock_of("cpu") is time.process_time
    with pytest.raises(ValueError):
        clock_of("sundial")


@pytest.mark.parametrize("clock", ["wall", "cpu"])
def test_a_spent_budget_stops_the_exploration_on_either_clock(clock: str) -> None:
    r = check_instance(REFERENCE["i4-k1"], "one-axis", "fsync", timeout=1e-6, clock=clock,
                       compare=False)
    assert r.outcome == "incomplete" and "timeout" in r.reason
    assert r.bound.get("clock", "wall") == clock


def test_a_cpu_budget_decides_what_an_unbounded_run_decides() -> None:
    free = check_instance(REFERENCE["i4-k1"], "one-axis", "fsync")
    cpu = check_instance(REFERENCE["i4-k1"], "one-axis", "fsync", timeout=3600.0, clock="cpu")
    assert (cpu.outcome, cpu.states, cpu.states_without_reduction) == \
        (free.outcome, free.states, free.states_without_reduction) == ("verified", 169, 315)
    assert cpu.bound["clock"] == "cpu" and "clock" not in free.bound


class _Endless:
    """0 -> 1 -> 2 -> ... (infinite): only a budget stops it."""

    def init_states(self):  # type: ignore[no-untyped-def]
        return [0]

    def actions(self, s):  # type: ignore[no-untyped-def]
        return [0]

    def next_state(self, s, a):  # type: ignore[no-untyped-def]
        return s + 1

    def properties(self):  # type: ignore[no-untyped-def]
        from kverify.check.protocol import Property

        return [Property.always("any", lambda m, s: True)]


@pytest.mark.parametrize("clock", ["wall", "cpu"])
def test_an_endless_exploration_stops_on_its_clock(clock: str) -> None:
    # the deadline is polled every 64 states (from the first) and the alarm (SIGALRM / SIGPROF) ticks after it:
    # an endless graph stops as incomplete ('timeout') at the first of them, never verified
    from kverify.check.outcome import Incomplete

    r = check(_Endless(), Options(timeout=1e-6, clock=clock, max_states=10**7))
    assert isinstance(r.outcome, Incomplete) and r.outcome.reason == "timeout"
    assert r.states < 10**7 and r.statuses["any"] == "unknown"
