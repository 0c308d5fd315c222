"""Faults injected into a co-simulation: what the physical robot suffers that no sensor reading causes.

The checker's faults (slip, bump, crumble, tilt, pitch, sink) are things the
abstract plant can do to a leg; in co-simulation the terrain does those. What
remains is the equipment: ``tether@T`` cuts the tether ``T`` seconds into the
walk (the line parts or the winch fails free). A frame standing alone on a
steep slope or cross-slope then has only friction against the downslope pull,
so the run is monitored for the slide that follows (a ``fault-slide`` finding
when the supporting feet slide more than ``SLIDE_M``) and for the tip (the tip
monitor as always).
"""

from __future__ import annotations

from dataclasses import dataclass

from ...network.numbers import read
from ...network.safe_text import printable
from ...semantics.errors import SemanticsError

__all__ = ["COSIM_FAULT_KINDS", "SLIDE_M", "TetherCut", "parse_fault"]

COSIM_FAULT_KINDS = ("tether",)
SLIDE_M = 0.05      # the supporting feet sliding more than this after a fault is a finding


@dataclass(frozen=True)
class TetherCut:
    at_s: float

    def __str__(self) -> str:
        return f"tether@{self.at_s:g}"


def parse_fault(text: str) -> TetherCut:
    """``tether@30``: the tether cut 30 s into the walk."""
    kind, at, when = text.partition("@")
    fix = "write KIND@SECONDS, e.g. --fault tether@30 (the tether cut 30 s into the walk)"
    if kind.strip() not in COSIM_FAULT_KINDS:
        raise SemanticsError(f"unknown co-simulation fault {text!r}; the kinds are {', '.join(COSIM_FAULT_KINDS)}",
                             entry="--fault", fix=fix)
    if not at:
        raise SemanticsError(f"the fault {text!r} needs the time it strikes", entry="--fault", fix=fix)
    try:
        seconds = float(read(when, 0, 36000, what="a time in seconds", entry="--fault", fix=fix,
                             error=SemanticsError))
    except SemanticsError as err:
        if "cannot read" in str(err):
            raise SemanticsError(f"the time in {printable(text)[:60]!r} is not a number of seconds", entry="--fault",
                                 fix=fix) from None
        seconds = 36000
    if seconds >= 36000:
        raise SemanticsError(f"the time in {printable(text)[:60]!r} must be between 0 and 36000 s",
                             entry="--fault", fix=fix)
    return TetherCut(seconds)
