"""Timing windows: every command's delay as a closed interval ``[lo, hi]`` of ticks.

The robot's processes do not act at exact instants: a signal between gait
processes takes between one tick and one sensing period, a leg servo's motion
takes its nominal time give or take a tolerance. A command therefore fires once
its guard has held for some time in its window (docs/semantics.md, section 4).
A point window ``[d, d]`` is an exact delay, so a network compiled without
intervals runs exactly as it always did. Windows of links come from the network
file and the command line (``network.timing``); motions get theirs here, from
the nominal time and the jitter.
"""

from __future__ import annotations

import math
import random
from typing import Sequence

from fractions import Fraction

from ..network.numbers import exact
from ..network.timing import Window, parse_window

__all__ = ["Window", "parse_window", "jittered", "DelaySource", "Nominal", "Drawn"]


def jittered(nominal_ticks: int, seconds: float | Fraction, jitter: float | Fraction,
             ticks_per_second: int) -> tuple[int, int]:
    """The window of a motion whose nominal time is ``seconds`` within a relative tolerance.

    The nominal (servo-rounded) time always lies inside; bounds are whole ticks, rounded
    outwards, and a motion never takes less than one tick. The arithmetic is on the decimals
    the file and the command line wrote (``exact``): 1.5 s at 10 % at 600 ticks a second is
    [810, 990], never 991 from a binary product a hair above 990.
    """
    seconds, jitter = exact(seconds), exact(jitter)
    if jitter <= 0:
        return nominal_ticks, nominal_ticks
    lo = max(1, math.floor(seconds * (1 - jitter) * ticks_per_second))
    hi = math.ceil(seconds * (1 + jitter) * ticks_per_second)
    return min(lo, nominal_ticks), max(hi, nominal_ticks)


class DelaySource:
    """Where the engine takes a command's delay each time it schedules it.

    Every delay it gives lies inside the command's window, so every engine run is a run
    of the timed model. ``delay(command, now)`` is called once per scheduling, in the
    engine's deterministic order, so a seeded source gives the same run every time.
    """

    name = "nominal"

    def bind(self, windows: Sequence[tuple[int, int]]) -> None:
        self.windows = list(windows)

    def delay(self, command: int, now: int) -> int:
        return self.windows[command][0]

    def fired(self, command: int, now: int) -> None:
        """The engine fired ``command`` at ``now`` (scripted sources consume their entry)."""

    def describe(self) -> dict:
        return {"name": self.name}


class Nominal(DelaySource):
    """Each command's window's lo: for point windows, the exact delay of the compiled system."""


class Drawn(DelaySource):
    """A delay drawn uniformly, in whole ticks, inside the window, from ``random.Random(seed)``;
    point windows draw nothing, so a system without intervals runs exactly as with ``Nominal``."""

    name = "drawn"

    def __init__(self, seed: int = 0) -> None:
        self.seed = seed
        self._rng = random.Random(seed)

    def delay(self, command: int, now: int) -> int:
        lo, hi = self.windows[command]
        return lo if lo == hi else self._rng.randint(lo, hi)

    def describe(self) -> dict:
        return {"name": self.name, "seed": self.seed}
