"""Limits that bound a whole command: deadlines the work polls, never an exception from elsewhere.

A check runs in phases (compiling, the state search, the liveness graph, sup
bounds, counterexample rebuilding), each of which could outlive a ``--timeout``
or ``--max-memory`` that only the first one looked at. A ``Deadline`` is opened
around the whole command; every long loop calls ``poll()`` (or reads
``limit_passed()``), which raises ``LimitReached`` *in the loop that called it*
once a deadline has passed, and the phase that owns the loop keeps its partial
work. Child processes (the compiled cores, SPIN's ``pan``, the C compiler,
TChecker) are given what is left as their own limit and are stopped by their
process id when it runs out (``verify.runtime.processes``).

Why polling and not a timer that interrupts: an exception raised into the main
thread from a signal handler or a helper thread lands wherever the interpreter
happens to be, including code that has just stopped on its own limit, a
``finally`` block, or the test runner. A limit that decides "undecided" against
"holds" must fire only where it is looked for.

Ctrl-C is the one asynchronous event. ``install_ctrl_c`` makes the first press
only set a mark, which the same polls read (so it stops the work at the next
poll, as a limit does, and the command reports what it finished); a second
press raises ``KeyboardInterrupt`` to let a user leave a phase that does not
poll. ``LimitReached`` is an ordinary ``Exception``: should one ever escape, it
fails one call, never a test runner or an interpreter.
"""

from __future__ import annotations

import os
import resource
import signal
import threading
import time
from typing import Callable

from ..results import INTERRUPTED, Limits, Stop, StopReason, memory_limit, state_limit, time_limit

MEMORY_EVERY = 0.05        # seconds between looks at the resident memory (reading it costs ~10 µs)


class LimitReached(Exception):
    """A time or memory limit of the command was reached, or Ctrl-C pressed; ``reason`` says which."""

    def __init__(self, reason: str) -> None:
        super().__init__(reason)
        self.reason = reason if isinstance(reason, Stop) else Stop(reason, StopReason.OTHER)


# What a phase catches to keep its partial work: a polled limit, or a second Ctrl-C.
STOPPED = (LimitReached, KeyboardInterrupt)


def interrupt_reason(err: BaseException) -> Stop:
    """How a cut-short phase describes why it stopped."""
    return err.reason if isinstance(err, LimitReached) else INTERRUPTED


def resident_mb() -> float:
    """The process's current resident memory, in MB (its peak where /proc is missing)."""
    try:
        with open("/proc/self/statm", "rb") as handle:
            pages = int(handle.read().split()[1])
        return pages * os.sysconf("SC_PAGE_SIZE") / 1e6
    except (OSError, ValueError, IndexError):
        return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def available_mb() -> float | None:
    """Memory the machine can still give (MemAvailable, MB), or None where /proc/meminfo is missing."""
    try:
        with open("/proc/meminfo", encoding="ascii", errors="replace") as handle:
            for line in handle:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) / 1024.0
    except (OSError, ValueError, IndexError):
        pass
    return None


class Deadline:
    """A command's time and memory limits, counted from when it is opened.

    Use as a context manager around the work: while open, ``poll()`` and
    ``limit_passed()`` anywhere in the process see it. Nested deadlines (a command's
    and a library call's) all hold. A limit of None is not watched.
    """

    def __init__(self, timeout: float | None = None, max_memory_mb: float | None = None,
                 start: float | None = None) -> None:
        """``start``: the ``time.monotonic()`` the limit counts from (now if None; the command line
        passes the moment the process began running gaitnet, so start-up counts too)."""
        self.timeout, self.max_memory_mb = timeout, max_memory_mb
        self.start = time.monotonic() if start is None else start
        self.reason: Stop | None = None
        self._memory_at = 0.0

    def remaining(self) -> float | None:
        """Seconds left of the time limit (None: no time limit)."""
        if self.timeout is None:
            return None
        return max(0.0, self.timeout - (time.monotonic() - self.start))

    def passed(self) -> Stop | None:
        """Which limit has passed, in words, or None; once passed it stays passed."""
        if self.reason is None:
            now = time.monotonic()
            if self.timeout is not None and now - self.start >= self.timeout:
                self.reason = time_limit(self.timeout)
            elif self.max_memory_mb is not None and now - self._memory_at >= MEMORY_EVERY:
                self._memory_at = now
                if resident_mb() > self.max_memory_mb:
                    self.reason = memory_limit(self.max_memory_mb)
        return self.reason

    def __enter__(self) -> "Deadline":
        _ACTIVE.append(self)
        return self

    def __exit__(self, *exc) -> None:
        if self in _ACTIVE:
            _ACTIVE.remove(self)


_ACTIVE: list[Deadline] = []


def remaining() -> float | None:
    """Seconds left before the nearest open deadline (None: no time limit is open)."""
    left = [d.remaining() for d in _ACTIVE if d.timeout is not None]
    return min(left) if left else None


def memory_budget_mb() -> float | None:
    """The tightest memory limit of the open deadlines, in MB (None: no memory limit is open)."""
    given = [d.max_memory_mb for d in _ACTIVE if d.max_memory_mb is not None]
    return min(given) if given else None


def limit_passed() -> Stop | None:
    """Ctrl-C's mark or the reason of the first open deadline that has passed, or None."""
    if _CTRL_C[0]:
        return INTERRUPTED
    for deadline in _ACTIVE:
        reason = deadline.passed()
        if reason is not None:
            return reason
    return None


def poll() -> None:
    """Raise ``LimitReached`` here if Ctrl-C was pressed or a deadline has passed (call it in long loops)."""
    reason = limit_passed()
    if reason is not None:
        raise LimitReached(reason)


_CTRL_C = [False]


def _mark(signum, frame) -> None:
    if _CTRL_C[0]:
        raise KeyboardInterrupt         # the second press: the user means it, even inside a phase that does not poll
    _CTRL_C[0] = True


class CtrlCMarks:
    """While open, Ctrl-C sets a mark that every poll reads instead of raising wherever the
    interpreter is; on close the previous handler is back and the mark is cleared.

    Opened by the command line (main thread only). Library callers keep Python's own
    KeyboardInterrupt, which every phase treats as it treats a limit.
    """

    def __init__(self, pressed_already: bool = False) -> None:
        self.pressed_already = pressed_already
        self._previous = None

    def __enter__(self) -> "CtrlCMarks":
        if threading.current_thread() is threading.main_thread():
            self._previous = signal.signal(signal.SIGINT, _mark)
        if self.pressed_already:
            _CTRL_C[0] = True
        return self

    def __exit__(self, *exc) -> None:
        if self._previous is not None:
            signal.signal(signal.SIGINT, self._previous)
        _CTRL_C[0] = False


def ctrl_c_pending() -> bool:
    """Has Ctrl-C been pressed since ``install_ctrl_c``?"""
    return _CTRL_C[0]


def stop_check() -> Callable[[], bool]:
    """A callable for layers below verify (the engine's run loop): True once the work should stop."""
    return lambda: limit_passed() is not None


def passed(limits: Limits, states: int, start: float) -> Stop | None:
    """Which limit a search that began at ``start`` (perf_counter) and holds ``states`` has
    passed, or None: Ctrl-C's mark or an open deadline (the whole command's) first, then the
    search's own ``limits``."""
    stopped = limit_passed()
    if stopped is not None:
        return stopped
    if limits.max_states is not None and states >= limits.max_states:
        return state_limit(limits.max_states)
    if limits.timeout is not None and time.perf_counter() - start > limits.timeout:
        return time_limit(limits.timeout)
    if limits.max_memory_mb is not None and resident_mb() > limits.max_memory_mb:
        return memory_limit(limits.max_memory_mb, exact=True)
    return None
