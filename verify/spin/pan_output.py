"""What pan prints at the end of a search, read in one place.

Both uses of SPIN (the back end, ``backend.py``, and the cross-check, ``runner.py``) run pan and
need the same numbers from its statistics block; each reads them here, so a change in how a
SPIN version words its report is fixed once. A field pan did not print is None (``stored`` and
``errors`` too: a pan that printed no statistics was cut before its report).
"""

from __future__ import annotations

import re
from dataclasses import dataclass


@dataclass(frozen=True)
class PanStats:
    stored: int | None                   # states stored
    transitions: int                     # transitions taken (0 where pan did not say)
    errors: int | None
    depth: int                           # depth reached (0 where pan did not say)
    hash_factor: float | None            # bitstate: pan's hash factor
    state_mb: float | None               # "equivalent memory usage for states", MB
    total_mb: float | None               # "total actual memory usage", MB
    elapsed: float | None                # pan's own search time, s
    assertion_violated: bool
    invalid_end_state: bool              # a deadlock
    depth_too_small: bool                # the search was cut by -m
    not_completed: bool                  # "Search not completed" (also said when stopped at an error)
    out_of_memory: bool                  # -DMEMLIM reached or malloc failed


def _number(pattern: str, out: str, kind=int):
    m = re.search(pattern, out)
    return kind(m.group(1)) if m else None


def read_pan(out: str) -> PanStats:
    return PanStats(
        stored=_number(r"(\d+) states, stored", out),
        transitions=_number(r"(\d+) transitions", out) or 0,
        errors=_number(r"errors: (\d+)", out),
        depth=_number(r"depth reached (\d+)", out) or 0,
        hash_factor=_number(r"hash factor: ([\d.e+]+)", out, float),
        state_mb=_number(r"([\d.]+)\s+equivalent memory usage for states", out, float),
        total_mb=_number(r"([\d.]+)\s+total actual memory usage", out, float),
        elapsed=_number(r"pan: elapsed time ([\d.e+-]+) seconds", out, float),
        assertion_violated="assertion violated" in out,
        invalid_end_state=re.search(r"pan:\d+: invalid end state", out) is not None,   # not the "invalid end states +" of its summary
        depth_too_small="max search depth too small" in out,
        not_completed="Search not completed" in out,
        out_of_memory="reached -DMEMLIM bound" in out or "out of memory" in out)
