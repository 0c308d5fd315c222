"""The watchdog interrupts only where a phase can catch it, and a spent signal is never lost."""

import time

import pytest

from verify.budget import LimitReached, Watchdog, interruptible, limit_passed, poll


def _spin(seconds: float) -> None:
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        pass


def test_a_signal_outside_every_region_is_dropped_and_the_limit_still_seen():
    # the race that escaped into the test runner: the search stopped on its own limit check,
    # then the watchdog fired while the command was building its report
    with Watchdog(timeout=0.05) as dog:
        _spin(0.5)                                  # the one signal lands here, unguarded
        assert dog.reason is not None and limit_passed() == dog.reason
        with pytest.raises(LimitReached):
            poll()
        with pytest.raises(LimitReached):
            with interruptible():                   # a later phase stops as it starts
                pytest.fail("a phase began after its limit had passed")


def test_the_signal_interrupts_a_busy_region():
    start = time.monotonic()
    with Watchdog(timeout=0.1):
        with pytest.raises(LimitReached, match="time limit"):
            with interruptible():
                _spin(30)
    assert time.monotonic() - start < 5


def test_a_disarmed_watchdog_never_interrupts():
    with Watchdog(timeout=0.05) as dog:
        dog.disarm()
        with interruptible():
            _spin(0.3)
        poll()
    assert limit_passed() is None
