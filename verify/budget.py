"""Limits that bound a whole command, not only its first phase.

A check runs in phases (the state search, the liveness graph, sup bounds,
counterexample rebuilding), and each could outlive a ``--timeout`` or
``--max-memory`` that only the first one polled. ``Watchdog`` watches the
wall clock and the process's resident memory from a helper thread and, once a
limit is passed, interrupts the main thread with ``LimitReached`` once; the
phases after the interrupted one call ``poll()`` in their loops, which raises
the same exception while the limit stays passed, until the command disarms the
watchdog to print what it decided. (A repeated signal could land while the
command leaves the guarded region; one signal and polling cannot.)

The signal raises only inside an ``interruptible()`` region, which each phase
opens *inside* its ``try ... except KeyboardInterrupt``: a signal that lands
after a phase has left its region (say, the search stopped on its own limit
check a moment before the watchdog fired) is dropped, and the limit is seen by
the next ``poll()`` or the next region's entry instead of escaping as an
exception nobody catches.

``LimitReached`` is a ``KeyboardInterrupt`` on purpose: every phase that keeps
its partial work on Ctrl-C keeps it the same way on a limit, and says which
one it was through ``interrupt_reason``.
"""

from __future__ import annotations

import os
import resource
from contextlib import contextmanager
from typing import Iterator
import signal
import threading
import time

POLL = 0.05            # seconds between the watchdog's looks at the clock and the memory


class LimitReached(KeyboardInterrupt):
    """A time or memory limit of the command was reached; ``reason`` says which."""

    def __init__(self, reason: str) -> None:
        super().__init__(reason)
        self.reason = reason


def interrupt_reason(err: BaseException) -> str:
    """How a cut-short phase describes why it stopped."""
    return err.reason if isinstance(err, LimitReached) else "interrupted (Ctrl-C)"


def resident_mb() -> float:
    """The process's current resident memory, in MB (its peak where /proc is missing)."""
    try:
        with open("/proc/self/statm", "rb") as handle:
            pages = int(handle.read().split()[1])
        return pages * os.sysconf("SC_PAGE_SIZE") / 1e6
    except (OSError, ValueError, IndexError):
        return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


class Watchdog:
    """Interrupt the main thread when ``timeout`` seconds pass or memory exceeds ``max_memory_mb``.

    Use as a context manager around the work; ``disarm()`` before printing results.
    A limit of None is not watched; with neither limit, no thread is started.
    """

    def __init__(self, timeout: float | None = None, max_memory_mb: float | None = None) -> None:
        self.timeout, self.max_memory_mb = timeout, max_memory_mb
        self.start = time.monotonic()
        self.reason: str | None = None
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None

    def remaining(self) -> float | None:
        """Seconds left of the time limit (None: no time limit)."""
        if self.timeout is None:
            return None
        return max(0.0, self.timeout - (time.monotonic() - self.start))

    def __enter__(self) -> "Watchdog":
        if (self.timeout is None and self.max_memory_mb is None) or \
                threading.current_thread() is not threading.main_thread():
            return self
        if signal.getsignal(signal.SIGUSR1) is not _interrupt:
            signal.signal(signal.SIGUSR1, _interrupt)   # installed once, for good: a late signal is harmless
        _ACTIVE.append(self)
        self._thread = threading.Thread(target=self._watch, name="gaitnet-watchdog", daemon=True)
        self._thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self.disarm()

    def disarm(self) -> None:
        if self._thread is None:
            return
        self._stop.set()
        self._thread.join()
        self._thread = None
        _ACTIVE.remove(self)

    def _watch(self) -> None:
        main = threading.main_thread().ident
        while not self._stop.wait(POLL):
            if self.timeout is not None and time.monotonic() - self.start > self.timeout:
                self.reason = f"time limit ({self.timeout:g} s) reached"
            elif self.max_memory_mb is not None and resident_mb() > self.max_memory_mb:
                self.reason = f"memory limit ({self.max_memory_mb:g} MB) reached"
            if self.reason is not None:
                if not self._stop.is_set():
                    signal.pthread_kill(main, signal.SIGUSR1)
                return


_ACTIVE: list[Watchdog] = []        # nested watchdogs (a command's and a library call's) all hold


def limit_passed() -> str | None:
    """The reason of the first armed watchdog whose limit has passed, or None."""
    for dog in _ACTIVE:
        if dog.reason is not None and not dog._stop.is_set():
            return dog.reason
    return None


def poll() -> None:
    """Raise ``LimitReached`` if an armed watchdog's limit has passed (call it in long loops)."""
    reason = limit_passed()
    if reason is not None:
        raise LimitReached(reason)


_GUARDED = [0]          # how many interruptible() regions the main thread is inside


@contextmanager
def interruptible() -> Iterator[None]:
    """A region the watchdog's signal may interrupt; open it inside the phase's ``try``.

    Entering raises at once if a limit has already passed, so a phase that starts
    after the one signal was spent (or dropped) stops too.
    """
    _GUARDED[0] += 1
    try:
        poll()
        yield
    finally:
        _GUARDED[0] -= 1


def _interrupt(signum, frame) -> None:
    if _GUARDED[0] <= 0:
        return                  # outside every region: the next poll() sees the limit
    for dog in _ACTIVE:
        if dog.reason is not None and not dog._stop.is_set():
            raise LimitReached(dog.reason)


_CTRL_C = [False]


def record_ctrl_c() -> None:
    """Make Ctrl-C leave a mark as well as raise (main thread; the command line installs it).

    Python raises KeyboardInterrupt wherever the interpreter is when SIGINT arrives, and
    inside a garbage-collector or weak-reference callback it prints the exception and drops
    it. A long command that checks ``ctrl_c_pending()`` between its phases therefore stops
    at the next phase at the latest, even when the exception itself was lost.
    """
    if threading.current_thread() is not threading.main_thread():
        return

    def handler(signum, frame) -> None:
        _CTRL_C[0] = True
        raise KeyboardInterrupt

    signal.signal(signal.SIGINT, handler)


def ctrl_c_pending() -> bool:
    """Has Ctrl-C been pressed since ``record_ctrl_c`` (whether or not its exception survived)?"""
    return _CTRL_C[0]
