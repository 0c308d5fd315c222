"""Fault schedules: which environment fault strikes where and when, for one engine run.

Written on the command line as ``KIND@LEG:SECONDS`` (``slip@2:30``) or, for
faults of the whole body, ``KIND:SECONDS`` (``tilt:12.5``); in a file as a
YAML list of ``{kind, leg, time}``. A fault is *due* at its time and strikes
at the first instant from then on at which it can (a slip needs a loaded foot);
docs/semantics.md defines it exactly.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterable

from ..network import numbers
from ..network.safe_text import printable
from .errors import ScheduleError

SPEC = re.compile(r"^(?P<kind>[a-z_]+)(?:@(?P<leg>-?\d{1,6}))?:(?P<time>\S+)$")
MAX_FAULT_SECONDS = 10**6    # as long as the longest run (simulate --seconds)


@dataclass(frozen=True, order=True)
class ScheduledFault:
    time: float        # seconds from the start
    kind: str
    leg: int | None = None

    def describe(self) -> str:
        where = f"@{self.leg}" if self.leg is not None else ""
        return f"{self.kind}{where}:{self.time:g}"

    def as_dict(self) -> dict:
        return {"kind": self.kind, "leg": self.leg, "time": self.time}


def parse_fault(text: str, kinds: Iterable[str], legs: Iterable[int], per_leg: Iterable[str]) -> ScheduledFault:
    kinds, legs, per_leg = tuple(kinds), tuple(legs), tuple(per_leg)
    m = SPEC.match(text.strip())
    if not m:
        raise ScheduleError(f"cannot read fault '{text}'", entry="--fault",
                            fix="write KIND@LEG:SECONDS, e.g. slip@2:30, or KIND:SECONDS for tilt, pitch, sink")
    kind, leg, time = m.group("kind"), m.group("leg"), m.group("time")
    return check_fault(kind, None if leg is None else int(leg), time, kinds, legs, per_leg, f"--fault {text}")


def check_fault(kind: Any, leg: Any, time: Any, kinds: tuple, legs: tuple, per_leg: tuple,
                entry: str) -> ScheduledFault:
    if kind not in kinds:
        raise ScheduleError(f"unknown fault kind '{kind}'", entry=entry, fix=f"use one of: {', '.join(kinds)}")
    try:
        seconds = float(numbers.read(time, 0, MAX_FAULT_SECONDS, what="a fault time in seconds", entry=entry,
                                     fix="give a time of 0 seconds or later, e.g. :30", error=ScheduleError))
    except ScheduleError as err:
        if "finite" in str(err) or "out of range" in str(err):
            raise ScheduleError(f"fault time {printable(str(time))[:40]} is negative or not finite, or past "
                                f"{MAX_FAULT_SECONDS:g} s", entry=entry,
                                fix="give a time of 0 seconds or later") from None
        raise ScheduleError(f"fault time '{printable(str(time))[:40]}' is not a number of seconds", entry=entry,
                            fix="give the time in seconds, e.g. :30") from None
    if kind in per_leg:
        if leg is None:
            raise ScheduleError(f"a {kind} strikes one leg; none given", entry=entry,
                                fix=f"write {kind}@LEG:SECONDS with a leg of {list(legs)}")
        if isinstance(leg, bool) or not isinstance(leg, int) or leg not in legs:
            raise ScheduleError(f"leg {leg} is not a leg of the robot", entry=entry,
                                fix=f"use one of {list(legs)}")
    elif leg is not None:
        raise ScheduleError(f"a {kind} strikes the whole body, not one leg", entry=entry,
                            fix=f"write {kind}:SECONDS")
    return ScheduledFault(seconds, kind, leg)


def load_schedule(path: str | Path, kinds: Iterable[str], legs: Iterable[int],
                  per_leg: Iterable[str]) -> list[ScheduledFault]:
    """A schedule file: a YAML list of {kind, leg, time} (time in seconds)."""
    from ..network.fileformat import parse_text, read_user_file
    from ..network.errors import NetworkError
    try:
        doc = parse_text(read_user_file(path, "fault schedule (YAML)", 1 << 20), str(path))
    except OSError as err:
        raise ScheduleError(f"cannot read the schedule ({err.strerror})", source=str(path),
                            fix="check the path") from None
    except NetworkError as err:
        raise ScheduleError(err.message, source=str(path), fix=err.fix) from None
    if not isinstance(doc, list):
        raise ScheduleError("a fault schedule is a list of {kind, leg, time}", source=str(path),
                            fix="write lines like '- {kind: slip, leg: 2, time: 30}'")
    out = []
    for i, item in enumerate(doc):
        if not isinstance(item, dict) or set(item) - {"kind", "leg", "time"}:
            raise ScheduleError("each entry has the fields kind, leg (for leg faults) and time",
                                source=str(path), entry=f"[{i}]", fix="write {kind: slip, leg: 2, time: 30}")
        out.append(check_fault(item.get("kind"), item.get("leg"), item.get("time"), tuple(kinds),
                               tuple(legs), tuple(per_leg), f"{path}[{i}]"))
    return out
