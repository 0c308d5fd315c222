"""Numbers on the command line, bounded: every option that sizes work has a finite range.

An unbounded option is a limit that does not limit (``--timeout nan`` used to be
accepted and ignored, ``--seconds inf`` ended in an OverflowError), so each one
is parsed by a ``bounded`` type that refuses NaN, infinities, values outside its
range and absurdly long digit strings with one line and exit 2. The ranges are
listed in docs/file-format.md ("Bounds").
"""

from __future__ import annotations

import argparse
import sys
from typing import Callable

from gaitnet.plant.framewalker import MAX_RESOLUTION

MAX_DIGITS = 40          # no option needs more digits than this; longer text is refused unparsed


def bounded(kind: type, lo: float, hi: float, what: str, exclusive_lo: bool = False) -> Callable[[str], float]:
    """An argparse type: ``kind`` (int or float) in ``[lo, hi]`` (``(lo, hi]`` with ``exclusive_lo``),
    read by the one number reader every surface shares (``gaitnet.network.numbers``)."""
    def parse(text: str):
        from gaitnet.network import numbers
        if len(text) > MAX_DIGITS:
            raise argparse.ArgumentTypeError(f"'{text[:20]}...' is too long to be {what}")
        number = numbers.read(text, lo, hi, what=what, entry="", exclusive_lo=exclusive_lo,
                              whole=kind is int, error=_UsageError)
        return int(number) if kind is int else float(number)
    parse.__name__ = what
    return parse


class _UsageError(argparse.ArgumentTypeError):
    """The number reader's refusal, in argparse's form (one line; argparse adds the option)."""

    def __init__(self, message: str, entry: str = "", fix: str = "") -> None:
        super().__init__(message)


DEPTH = bounded(int, 1, 10**8, "a depth bound (whole steps)")
SEED = bounded(int, 0, 2**63 - 1, "a whole-number seed")
FAULT_BUDGET = bounded(int, 0, 16, "a fault budget (a whole number)")
STROKE_STEPS = bounded(int, 1, MAX_RESOLUTION, "a whole number of drive motions per step")
MAX_STATES = bounded(int, 1, 10**12, "a whole number of states")
SPIN_BITS = bounded(int, 10, 40, "a bit-array size exponent (2^N bits; 10 to 40)")
SPIN_CORES = bounded(int, 1, 64, "a number of cores")
MAX_MEMORY = bounded(int, 1, 10**7, "a memory limit in MB")
TIMEOUT = bounded(float, 0, 10**6, "a time limit in seconds", exclusive_lo=True)
SIM_SECONDS = bounded(float, 0, 10**6, "a simulated time in seconds")
EVENTS = bounded(int, 0, 10**9, "a whole number of events")
STEPS = bounded(int, 0, 10**7, "a whole number of steps")
JITTER = bounded(float, 0, 0.99, "a fraction of the nominal time")
MAX_MINUTES = 600        # ten hours of simulated walking: one run or one sweep run, at most
MINUTES = bounded(float, 0, MAX_MINUTES, "simulated minutes", exclusive_lo=True)
COUNT = bounded(int, 1, 10**9, "a positive whole number")
JOBS = bounded(int, 0, 1024, "a number of processes (0: one per core)")
HORIZON = bounded(float, 0, 10**5, "a horizon in seconds", exclusive_lo=True)
SEEDS = bounded(int, 1, 10**4, "a number of seeds")


class OneLineParser(argparse.ArgumentParser):
    """Usage errors in the same one-line form as every other error: what, where, the fix."""

    def error(self, message: str):
        from gaitnet.network import printable
        self.exit(2, printable(f"{self.prog}: {message} (fix: see {self.prog} --help)") + "\n")

    def exit(self, status: int = 0, message: str | None = None):
        if message:
            sys.stderr.write(message)
        raise SystemExit(status)
