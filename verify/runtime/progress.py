"""The checker's one-line progress display: states, rate and depth on a terminal only."""

from __future__ import annotations

import sys
import time


class Progress:
    """A one-line progress display on stderr, only on a terminal."""

    def __init__(self, enabled: bool | None = None, every: float = 0.5) -> None:
        self.enabled = sys.stderr.isatty() if enabled is None else enabled
        self.every, self.last, self.start = every, 0.0, time.perf_counter()

    def update(self, states: int, depth: int, force: bool = False) -> None:
        if not self.enabled:
            return
        now = time.perf_counter()
        if force or now - self.last >= self.every:
            rate = states / max(now - self.start, 1e-9)
            sys.stderr.write(f"\r  {states:,} states  {rate:,.0f} states/s  depth {depth}   ")
            sys.stderr.flush()
            self.last = now

    def close(self) -> None:
        if self.enabled:
            sys.stderr.write("\n")
