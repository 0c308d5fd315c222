"""Hypothesis strategies for event orderings, for ``gaitnet fuzz`` and for users' own tests.

Every choice the engine can make differently is drawn from hypothesis, so runs
replay from the drawn example and shrink:

* ``tie_breaks``: at the k-th instant where several events are due together,
  fire the ``pick % n``-th instead of the first (0 is FIFO);
* ``fault_schedules``: environment faults (kind, leg, time), bounded in number
  and time;
* ``reaction_delays``: extra ticks on chosen commands each time they are
  scheduled: a slow reflex, a late signal delivery, or (beyond the horizon) a
  stuck process.

All three shrink towards the default run: no tie changed, no fault, no delay.
A drawn ``Schedule`` is "the normal run plus these deviations".

    from hypothesis import given
    from gaitnet.verify.fuzz.strategies import schedules
    @given(schedules(network, system, max_faults=2, horizon=150.0))
    def test_my_network(schedule): ...
"""

from __future__ import annotations

from dataclasses import dataclass

from hypothesis import strategies as st

from ...network import Network
from ...semantics.schedule import ScheduledFault
from ...semantics.system import BEHAVIOR, LINK, TransitionSystem

PER_LEG = ("slip", "bump", "crumble")


@dataclass(frozen=True)
class Schedule:
    faults: tuple[ScheduledFault, ...] = ()
    picks: tuple[int, ...] = ()
    delays: tuple[tuple[str, int], ...] = ()   # (command name, extra ticks)

    @property
    def is_default(self) -> bool:
        return not self.faults and not any(self.picks) and not self.delays


def fault_schedules(network: Network, kinds: tuple[str, ...] = PER_LEG, max_faults: int = 2,
                    horizon: float = 150.0) -> st.SearchStrategy[tuple[ScheduledFault, ...]]:
    """Up to ``max_faults`` faults of ``kinds`` at tenths of a second in [0, horizon]."""
    legs = list(network.robot.legs)
    times = st.integers(0, int(horizon * 10)).map(lambda t: t / 10)

    def one(kind: str):
        if kind in PER_LEG:
            return st.builds(lambda leg, t: ScheduledFault(t, kind, leg), st.sampled_from(legs), times)
        return times.map(lambda t: ScheduledFault(t, kind, None))

    return st.lists(st.one_of(*(one(k) for k in kinds)), max_size=max_faults).map(lambda fs: tuple(sorted(fs)))


def tie_breaks(max_ties: int = 64, widest: int = 8) -> st.SearchStrategy[tuple[int, ...]]:
    return st.lists(st.integers(0, widest - 1), max_size=max_ties).map(tuple)


def reaction_delays(system: TransitionSystem, max_extra_seconds: float = 0.5, max_delayed: int = 3,
                    include_urgent: bool = False) -> st.SearchStrategy[tuple[tuple[str, int], ...]]:
    """Extra delay on behavior transitions and link deliveries.

    By default only commands that already have a delay are slowed: every ordering that gives
    is a run of the compiled system's untimed view, so the checker's state space contains it.
    ``include_urgent`` also slows zero-delay reactions, which explores timing *outside* the
    model (a reaction that is not instantaneous); such a run need not be a run of the system.
    """
    names = [c.name for c in system.commands if c.klass in (BEHAVIOR, LINK)
             and (include_urgent or c.delay > 0)]
    if not names or max_delayed == 0:
        return st.just(())
    ticks = st.integers(1, max(1, round(max_extra_seconds * system.ticks_per_second)))
    return st.lists(st.tuples(st.sampled_from(names), ticks), max_size=max_delayed,
                    unique_by=lambda item: item[0]).map(lambda xs: tuple(sorted(xs)))


def schedules(network: Network, system: TransitionSystem, kinds: tuple[str, ...] = PER_LEG,
              max_faults: int = 2, horizon: float = 150.0, max_ties: int = 64,
              max_extra_seconds: float = 0.5, max_delayed: int = 2,
              include_urgent: bool = False) -> st.SearchStrategy[Schedule]:
    return st.builds(Schedule, fault_schedules(network, kinds, max_faults, horizon), tie_breaks(max_ties),
                     reaction_delays(system, max_extra_seconds, max_delayed, include_urgent))
