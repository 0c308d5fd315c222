"""Timing windows in network files and on the command line: closed intervals of time.

A window is written in seconds, or in ticks with a ``t`` suffix (``1t``), one
value for a point or ``LO:HI`` for an interval (``1t:0.008333``), or as a
two-item list ``[LO, HI]`` in a file. The file format owns the type so that a
bad window is reported, like any bad entry, with the file, the entry and the fix;
semantics/timing.py says what a window means for a command.
"""

from __future__ import annotations

from dataclasses import dataclass

from .errors import SchemaError
from .numbers import split, whole_ticks
from .safe_text import printable

TICKS_PER_SECOND = 600   # the default tick rate: the least common multiple of 120 Hz sensing and 150 Hz servo loops
MAX_SECONDS = 86_400.0   # a window longer than a day is a mistake, not a latency


@dataclass(frozen=True)
class Window:
    """A closed interval of seconds, or of ticks where ``lo_ticks``/``hi_ticks`` are given."""

    lo: float
    hi: float
    lo_ticks: int | None = None
    hi_ticks: int | None = None

    def ticks(self, ticks_per_second: int) -> tuple[int, int]:
        lo = self.lo_ticks if self.lo_ticks is not None else whole_ticks(self.lo, ticks_per_second)
        hi = self.hi_ticks if self.hi_ticks is not None else whole_ticks(self.hi, ticks_per_second)
        return lo, max(lo, hi)

    def text(self) -> str:
        def one(seconds: float, ticks: int | None) -> str:
            return f"{ticks}t" if ticks is not None else f"{seconds:g}"
        lo, hi = one(self.lo, self.lo_ticks), one(self.hi, self.hi_ticks)
        return lo if lo == hi else f"{lo}:{hi}"

    @property
    def is_point(self) -> bool:
        return (self.lo, self.lo_ticks) == (self.hi, self.hi_ticks)


def _bound(text: str, entry: str, source: str | None, ticks_per_second: int) -> tuple[float, int | None]:
    fix = "give seconds (0.008), ticks with a t (1t), or LO:HI, e.g. 1t:0.008333"
    value, unit = split(text, what="a time (seconds, or ticks with a t)", entry=entry, source=source,
                        units=("t", "s"), fix=fix)
    top = MAX_SECONDS * (ticks_per_second if unit == "t" else 1)
    if value < 0 or value > top:
        raise SchemaError(f"the time '{printable(text)[:40]}' is out of range", entry=entry, source=source,
                          fix=f"give at most {MAX_SECONDS:g} seconds")
    if unit == "t":
        if value.denominator != 1:
            raise SchemaError(f"'{printable(text)[:40]}' is not a whole number of ticks", entry=entry,
                              source=source, fix="write ticks as whole numbers, e.g. 1t")
        return float(value) / ticks_per_second, int(value)
    return float(value), None


def parse_window(value: object, entry: str, source: str | None = None,
                 ticks_per_second: int = TICKS_PER_SECOND) -> Window:
    """A window from ``"LO:HI"``, ``"S"``, a number, or a two-item list ``[LO, HI]``."""
    if isinstance(value, bool):
        raise SchemaError(f"a latency is a time, not {value!r}", entry=entry, source=source,
                             fix="give seconds, e.g. 0.008, or [LO, HI]")
    if isinstance(value, (int, float)):
        parts = [str(value)] if value >= 0 else ["-"]
    elif isinstance(value, str):
        parts = value.split(":")
    elif isinstance(value, (list, tuple)) and len(value) == 2 and all(
            isinstance(v, (int, float, str)) and not isinstance(v, bool) for v in value):
        parts = [str(v) for v in value]
    else:
        raise SchemaError(f"cannot read the window {value!r}", entry=entry, source=source,
                             fix="give LO:HI in seconds (0.0017:0.0083), ticks (1t:5t), or [LO, HI]")
    if len(parts) not in (1, 2):
        raise SchemaError(f"cannot read the window {value!r}", entry=entry, source=source,
                             fix="give one time or LO:HI")
    if any(p.strip().startswith("-") for p in parts):
        raise SchemaError(f"the window {value!r} is negative", entry=entry, source=source,
                             fix="latencies and delays are 0 or more")
    lo, lo_t = _bound(parts[0], entry, source, ticks_per_second)
    hi, hi_t = _bound(parts[-1], entry, source, ticks_per_second)
    window = Window(lo, hi, lo_t, hi_t)
    a, b = window.ticks(ticks_per_second)
    lo_raw = lo_t if lo_t is not None else lo * ticks_per_second
    hi_raw = hi_t if hi_t is not None else hi * ticks_per_second
    if lo_raw > hi_raw + 1e-9:
        raise SchemaError(f"the window {value!r} has lo > hi", entry=entry, source=source,
                             fix="write the shorter time first: LO:HI")
    return window
