"""Digital clocks: the timed model explored with integer clock values, one tick at a time.

The independent second algorithm of the timed cross-check. A state is the
discrete state with the integer age of every enabled command's clock; a step is
either one tick of time (allowed when no urgent command is enabled and no clock
is at its window's hi) or the firing of an enabled command (a clocked one only
when its age is at least its lo). For closed windows with integer bounds this
reaches exactly the discrete states of the dense-time model (Henzinger, Manna,
Pnueli, "What good are digital clocks?", 1992), so its verdicts must equal the
zone checker's; it shares with it only the compiled system's guards and effects.
Its states grow with the windows' lengths in ticks: it is for small timing
configurations, which is what the tests use.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass
from typing import Callable, Sequence

from ...semantics.system import FAULT, TransitionSystem


@dataclass
class DigitalResult:
    states: int
    discrete: set
    complete: bool
    found: dict[int, tuple]
    deadlock: tuple | None


def explore(ts: TransitionSystem, invariants: Sequence[Callable[[tuple], bool]] = (),
            max_states: int = 5_000_000) -> DigitalResult:
    n = len(ts.commands)
    lo = [c.window[0] for c in ts.commands]
    hi = [c.window[1] for c in ts.commands]
    urgent = ts.urgent
    clocked = [not urgent[i] and ts.commands[i].klass != FAULT for i in range(n)]
    guards, effects = ts.guards, ts.effects

    def enabled(s):
        return [i for i in range(n) if guards[i](s)]

    s0 = ts.initial
    ages0 = tuple((c, 0) for c in enabled(s0) if clocked[c])
    start = (s0, ages0)
    seen = {start}
    queue = deque([start])
    discrete = {s0}
    found: dict[int, tuple] = {}
    deadlock = None
    for k, inv in enumerate(invariants):
        if not inv(s0):
            found[k] = s0
    while queue:
        if len(seen) > max_states:
            return DigitalResult(len(seen), discrete, False, found, deadlock)
        s, ages = queue.popleft()
        en = enabled(s)
        if not en and deadlock is None:
            deadlock = s
        age = dict(ages)
        urgent_now = [c for c in en if urgent[c]]
        succ = []
        for c in (urgent_now or en):
            if clocked[c] and age[c] < lo[c]:
                continue
            t = effects[c](s)
            ten = [d for d in enabled(t) if clocked[d]]
            tages = tuple((d, age[d] if (d in age and d != c) else 0) for d in ten)
            succ.append((t, tages))
        if not urgent_now and all(age[c] < hi[c] for c in age):
            succ.append((s, tuple((c, a + 1) for c, a in ages)))
        for nxt in succ:
            if nxt not in seen:
                seen.add(nxt)
                queue.append(nxt)
                t = nxt[0]
                if t not in discrete:
                    discrete.add(t)
                    for k, inv in enumerate(invariants):
                        if k not in found and not inv(t):
                            found[k] = t
    return DigitalResult(len(seen), discrete, True, found, deadlock)
