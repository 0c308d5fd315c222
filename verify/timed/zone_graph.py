"""The zone graph of a compiled system: its timed semantics, symbolically.

Semantics (docs/semantics.md, section 11). Every command ``c`` has a window
``[lo_c, hi_c]`` and an enabling-time clock ``x_c``: the clock starts at 0 when
``c`` becomes enabled (and again after ``c`` fires if it stays enabled), keeps
running while ``c`` stays enabled through other commands' firings, and ``c`` may
fire when ``lo_c <= x_c``; time may not pass ``x_c = hi_c`` while ``c`` is
enabled. Urgent commands (window [0, 0]) take no clock: while one is enabled no
time passes and only urgent commands fire, as in the untimed view and the
engine. Faults take no clock either: the environment may strike at any moment
(within its budget), but not while an urgent command is enabled.

A symbolic state is a discrete state with a zone over the clocks of its enabled
timed commands (``active``), sorted by command index; clocks of disabled
commands do not exist, so two states with the same discrete part always have
the same clocks and zone inclusion is a plain entry-wise test. Zones are
closed under time elapse ("elapsed" semantics, as TChecker's default): a
stored zone holds every valuation reachable by letting time pass in its state.
Every clock is bounded by its window's hi while it exists, so the zone graph is
finite without extrapolation.

The successor relation calls the compiled system's own guard and effect
functions: there is no second copy of the semantics here.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Sequence

from ...semantics.context import TICKS_PER_SECOND
from ...semantics.system import FAULT, TransitionSystem

from . import dbm


@dataclass(frozen=True)
class Observer:
    """An extra clock that measures episodes, for sup bounds (as UPPAAL's ``sup``).

    ``start(before, command, after)`` gives the tags of episodes that begin with this firing
    (a tag is -1 for an episode of the whole robot, or a leg + 1; 0 means none); ``ends(tag, after)`` says
    whether the watched episode is over in ``after``; ``initial(state)`` the tags of episodes
    already under way in the initial state (they run from time 0). When several episodes may overlap
    (``branch``), the search branches on whether to watch a new one, so every episode is
    measured; otherwise the episode running keeps its clock. ``cap`` ticks bound the clock:
    an episode that lasts longer is reported as lasting at least ``cap``.
    """

    name: str
    start: Callable[[tuple, int, tuple], Sequence[int]]
    ends: Callable[[int, tuple], bool]
    branch: bool = False
    cap: int = 3_600 * TICKS_PER_SECOND
    initial: Callable[[tuple], Sequence[int]] = lambda state: ()     # tags of episodes under way at the start


class TimedView:
    """The timed semantics of ``ts`` as a successor function over (state, tag, zone)."""

    def __init__(self, ts: TransitionSystem, observer: Observer | None = None) -> None:
        self.ts = ts
        self.observer = observer
        n = len(ts.commands)
        self.lo = [c.window[0] for c in ts.commands]
        self.hi = [c.window[1] for c in ts.commands]
        self.urgent = list(ts.urgent)
        self.fault = [c.klass == FAULT for c in ts.commands]
        self.clocked = [not self.urgent[i] and not self.fault[i] for i in range(n)]
        self.guards = ts.guards
        self.effects = ts.effects

    def enabled(self, s: tuple) -> list[int]:
        return [i for i, g in enumerate(self.guards) if g(s)]

    def active(self, enabled: Sequence[int]) -> tuple[int, ...]:
        clocked = self.clocked
        return tuple(i for i in enabled if clocked[i])

    def settle(self, s: tuple, enabled: Sequence[int], zone: dbm.Zone, n: int, tag: int,
               active: Sequence[int]) -> dbm.Zone:
        """Let time pass in ``s`` (unless an urgent command is enabled) within the deadlines."""
        urgent = self.urgent
        if any(urgent[i] for i in enabled):
            return zone
        zone = dbm.up(zone, n)
        bounds = [self.hi[c] for c in active]
        if tag:
            bounds.append(self.observer.cap)
        return dbm.upper_bounds(zone, n, bounds)

    def initial(self) -> list[tuple[tuple, int, tuple[int, ...], dbm.Zone]]:
        """The initial symbolic states: one, or one per way to watch the episodes under way at the
        start (an episode whose start holds in the initial state runs from time 0)."""
        s = self.ts.initial
        enabled = self.enabled(s)
        active = self.active(enabled)
        n = len(active)
        obs = self.observer
        started = [g for g in obs.initial(s) if g] if obs is not None else []
        tags = ([0] if obs.branch else []) + started[: (len(started) if obs.branch else 1)] if started else [0]
        out = []
        for tag in tags:
            m = n + (1 if tag else 0)
            out.append((s, tag, active, self.settle(s, enabled, dbm.zero(m), m, tag, active)))
        return out

    def successors(self, s: tuple, tag: int, active: tuple[int, ...], zone: dbm.Zone,
                   enabled: Sequence[int] | None = None):
        """Every (command, next state, next tag, next active clocks, next zone) from a symbolic state."""
        if enabled is None:
            enabled = self.enabled(s)
        urgent = self.urgent
        chosen = [i for i in enabled if urgent[i]] or enabled
        n = len(active) + (1 if tag else 0)
        position = {c: k + 1 for k, c in enumerate(active)}
        out = []
        for c in chosen:
            z = zone
            if c in position and self.lo[c]:
                z = dbm.lower_bound(z, n, position[c], self.lo[c])
                if z[0] < 0:
                    continue
            t = self.effects[c](s)
            t_enabled = self.enabled(t)
            t_active = self.active(t_enabled)
            sources: list[int | None] = [position.get(d) if d != c else None for d in t_active]
            tags = [tag]
            obs = self.observer
            if obs is not None:
                if tag and obs.ends(tag, t):
                    tags = [0]
                started = [g for g in obs.start(s, c, t) if g]
                if started and tags[0] == 0:
                    tags = ([0] if obs.branch else []) + started[: (len(started) if obs.branch else 1)]
                elif started and obs.branch and tags[0]:
                    tags = [tags[0]]
            for new_tag in tags:
                srcs = list(sources)
                if new_tag:
                    srcs.append(n if (tag and new_tag == tag) else None)
                z2 = dbm.rebuild(z, n, srcs)
                m = len(srcs)
                z2 = self.settle(t, t_enabled, z2, m, new_tag, t_active)
                if z2[0] < 0:
                    continue
                out.append((c, t, new_tag, t_active, z2, t_enabled))
        return out
