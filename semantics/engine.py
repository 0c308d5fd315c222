"""The discrete-event engine: one timed run of a transition system.

Like SimPy's core, it is a heap of events and nothing more. An entry is
``(time, priority, tie-break, sequence, command, version)``, all integers, so
the order of a run never depends on hashing or on floats. A command is
scheduled ``delay`` ticks after its guard becomes true; if the guard falls
first, the entry is cancelled (its version no longer matches); after a command
fires, every command that reads a variable it changed is re-examined, and the
command itself is re-scheduled if its guard still holds.

Faults never fire by themselves here (the checker explores them; the engine
runs a schedule): each scheduled fault falls due at its time and strikes at
the first instant from then on at which its guard holds.
"""

from __future__ import annotations

import enum
import heapq
from dataclasses import dataclass, field
from typing import Callable, Iterable

from .errors import ScheduleError, SemanticsError
from .policy import FIFO, TieBreak
from .schedule import ScheduledFault
from .system import PRIORITY, TransitionSystem
from .timing import DelaySource, Drawn

ZENO_LIMIT = 100_000  # events at one instant before the engine calls the run Zeno


@dataclass(frozen=True)
class Event:
    """One fired command: when, what, and the variables it changed."""

    number: int
    time: int
    command: int
    changes: tuple[tuple[int, int], ...]
    pick: int = 0
    among: int = 1


class RunEnd(enum.StrEnum):
    """Why a run ended; each member is the sentence a trace's last line records."""

    QUIESCENT = "quiescent: no event is scheduled"
    EVENT_LIMIT = "event limit"
    STEP_LIMIT = "step limit"
    MONITOR = "stopped by a monitor"
    INTERRUPTED = "interrupted (Ctrl-C)"
    TIME_LIMIT = "time limit"


INTERRUPTED = RunEnd.INTERRUPTED


@dataclass
class RunResult:
    state: tuple[int, ...]
    time: int
    events: int
    steps: int
    reason: RunEnd
    faults_struck: list[ScheduledFault] = field(default_factory=list)
    faults_pending: list[ScheduledFault] = field(default_factory=list)
    step_times: list[int] = field(default_factory=list)

    def step_period(self) -> float | None:
        """Mean ticks between completed steps (None with fewer than two)."""
        if len(self.step_times) < 2:
            return None
        return (self.step_times[-1] - self.step_times[0]) / (len(self.step_times) - 1)


class Engine:
    """Runs ``system`` under a tie-break ``policy`` with a fault ``schedule``."""

    def __init__(self, system: TransitionSystem, policy: TieBreak | None = None,
                 schedule: Iterable[ScheduledFault] = (),
                 on_event: Callable[[Event, tuple[int, ...]], bool | None] | None = None,
                 step_commands: Iterable[int] = (),
                 extra_delay: Callable[[int], int] | None = None, controller_only: bool = False,
                 delays: DelaySource | None = None) -> None:
        """``on_event`` may return True to stop the run after that event (a monitor saw a violation);
        ``extra_delay(command)`` adds ticks to a command's delay each time it is scheduled (the
        fuzzer's signal delays; it must be deterministic given its own inputs). With
        ``controller_only`` the plant's commands never fire: a physical simulation writes the
        plant's variables instead (``write``), as the co-simulation does. ``delays`` gives each
        scheduled command its delay inside its window (default: drawn from seed 0 where a
        window is an interval, the exact delay where it is a point)."""
        self.ts = system
        self.policy = policy or FIFO()
        self._key = self.policy.key
        self._extra = extra_delay
        self.stopped = False
        self.interrupted = False    # set by a Ctrl-C handler: the run ends cleanly between two events
        self.on_event = on_event
        self.step_commands = frozenset(step_commands)
        self.state = system.initial
        self.now = 0
        self.events = 0
        self.steps = 0
        self.step_times: list[int] = []
        self._heap: list[tuple[int, int, int, int, int, int]] = []
        self._seq = 0
        n = len(system.commands)
        self._version = [0] * n
        self._scheduled = [False] * n
        self._faults_by_key = {c.fault: i for i, c in enumerate(system.commands) if c.fault is not None}
        self.schedule = sorted(schedule)
        self._due: list[tuple[ScheduledFault, int]] = []
        self._struck: list[ScheduledFault] = []
        for fault in self.schedule:
            if (fault.kind, fault.leg) not in self._faults_by_key:
                raise ScheduleError(f"fault {fault.describe()} cannot strike this system",
                                    entry="fault schedule",
                                    fix="compile with a fault budget covering the schedule and its kinds")
        self._tables(system, delays, controller_only)
        for ci in range(n):
            if not self._passive[ci] and system.guards[ci](self.state):
                self._push(ci)

    def _tables(self, system: TransitionSystem, delays: DelaySource | None, controller_only: bool) -> None:
        """Per command: its delay and priority, and every non-fault command whose guard reads a
        variable it may write (a static superset of what one firing can change), in index order."""
        n = len(system.commands)
        self.delays = delays if delays is not None else Drawn(0)
        self.delays.bind([c.window for c in system.commands])
        self.delays.fault = [c.klass == "fault" for c in system.commands]
        # a scripted run schedules faults like any command, at the times its script gives
        scripted = self._scripted = getattr(self.delays, "group_by_time", False)
        self._draw = self.delays.delay
        self._delay = [c.delay for c in system.commands]
        # urgent commands (no delay) sort before everything else due at the same instant, so a
        # timed run is always a run of the untimed view (where urgent commands go first)
        self._priority = [PRIORITY[c.klass] + (0 if system.urgent[i] else 10)
                          for i, c in enumerate(system.commands)]
        self._dependents = []
        for ci in range(n):
            deps = {ci}
            for vi in system.writes[ci]:
                deps.update(system.readers[vi])
            self._dependents.append(tuple(d for d in sorted(deps) if (scripted or not system.spontaneous[d])
                                          and not (controller_only and system.commands[d].klass == "plant")))
        self._future = [(round(f.time * system.ticks_per_second), f) for f in self.schedule]
        self._future.reverse()
        self._passive = [(system.spontaneous[ci] and not scripted)
                         or (controller_only and system.commands[ci].klass == "plant") for ci in range(n)]

    def write(self, values: dict[int, int]) -> None:
        """Set plant variables from outside (sensed values) at the current time, and re-examine
        every command that reads them, exactly as after a firing."""
        old = self.state
        new = list(old)
        for index, value in values.items():
            new[index] = value
        new_state = tuple(new)
        if new_state == old:
            return
        self.state = new_state
        affected = set()
        for index in values:
            if old[index] != new_state[index]:
                affected.update(self.ts.readers[index])
        self._reexamine([d for d in sorted(affected) if not self._passive[d]], new_state)

    def _reexamine(self, commands, state: tuple[int, ...]) -> None:
        """After ``state`` changed: schedule each of ``commands`` that became enabled, cancel
        each that is no longer (a command that stays enabled keeps its original due time)."""
        guards, scheduled, version, push = self.ts.guards, self._scheduled, self._version, self._push
        for d in commands:
            if guards[d](state):
                if not scheduled[d]:
                    push(d)
            elif scheduled[d]:
                version[d] += 1
                scheduled[d] = False

    def inject(self, fault: ScheduledFault) -> None:
        """Add a fault to the schedule while running (the fuzzer's stateful test does)."""
        key = (fault.kind, fault.leg)
        if key not in self._faults_by_key:
            raise ScheduleError(f"fault {fault.describe()} cannot strike this system", entry="fault",
                                fix="compile with a fault budget covering its kind")
        due = max(self.now, round(fault.time * self.ts.ticks_per_second))
        self._future.append((due, fault))
        self._future.sort(key=lambda item: (item[0], item[1]), reverse=True)

    def _push(self, ci: int) -> None:
        self._seq += 1
        self._scheduled[ci] = True
        delay = self._draw(ci, self.now) + (self._extra(ci) if self._extra is not None else 0)
        heapq.heappush(self._heap, (self.now + delay, self._priority[ci],
                                    self._key(), self._seq, ci, self._version[ci]))

    def _cancel(self, ci: int) -> None:
        self._version[ci] += 1
        self._scheduled[ci] = False

    def _fire(self, ci: int, pick: int = 0, among: int = 1) -> None:
        ts, old = self.ts, self.state
        new = ts.effects[ci](old)
        self.state = new
        self.events += 1
        self.delays.fired(ci, self.now)
        if self._scripted:
            self.delays.check_deadlines(self.now, self._scheduled)
        scheduled = self._scheduled
        scheduled[ci] = False
        if ci in self.step_commands:
            self.steps += 1
            self.step_times.append(self.now)
        if self.on_event is not None:
            changed = tuple((i, new[i]) for i in ts.writes[ci] if new[i] != old[i])
            if self.on_event(Event(self.events, self.now, ci, changed, pick, among), new):
                self.stopped = True
        self._reexamine(self._dependents[ci], new)

    def _urgent_pending(self) -> bool:
        """Is an urgent command due now? Faults wait for it, as in the untimed view."""
        heap, version = self._heap, self._version
        while heap and version[heap[0][4]] != heap[0][5]:
            heapq.heappop(heap)
        return bool(heap) and heap[0][0] == self.now and heap[0][1] < 10

    def _strike_due(self) -> None:
        """Fire every due fault whose guard holds now, in schedule order, unless an urgent
        command is due first."""
        if self._urgent_pending():
            return
        waiting = []
        for fault, ci in self._due:
            if self.ts.guards[ci](self.state):
                self._fire(ci)
                self._struck.append(fault)
            else:
                waiting.append((fault, ci))
        self._due = waiting

    def run(self, until: int | None = None, max_events: int | None = None,
            max_steps: int | None = None) -> RunResult:
        """Run until a time (ticks), a number of events or of steps, or until nothing is scheduled."""
        heap, version = self._heap, self._version
        at_instant, instant = 0, -1
        reason = RunEnd.QUIESCENT
        while True:
            if max_events is not None and self.events >= max_events:
                reason = RunEnd.EVENT_LIMIT
                break
            if max_steps is not None and self.steps >= max_steps:
                reason = RunEnd.STEP_LIMIT
                break
            if self.stopped:
                reason = RunEnd.MONITOR
                break
            if self.interrupted:
                reason = INTERRUPTED
                break
            while heap and version[heap[0][4]] != heap[0][5]:
                heapq.heappop(heap)
            next_event = heap[0][0] if heap else None
            next_fault = self._future[-1][0] if self._future else None
            urgent_first = next_event is not None and next_event <= (next_fault or 0) and heap[0][1] < 10
            if next_fault is not None and (next_event is None or next_fault <= next_event) and not urgent_first:
                if until is not None and next_fault > until:
                    reason = RunEnd.TIME_LIMIT
                    break
                self.now = max(self.now, next_fault)
                fault = self._future.pop()[1]
                self._due.append((fault, self._faults_by_key[(fault.kind, fault.leg)]))
                self._strike_due()
                continue
            if next_event is None:
                if until is not None:
                    self.now = max(self.now, until)
                break
            if until is not None and next_event > until:
                self.now = until
                reason = RunEnd.TIME_LIMIT
                break
            entry = heapq.heappop(heap)
            pick, among = 0, 1
            if self.policy.external:
                entry, pick, among = self._choose(entry)
            self.now = entry[0]
            if self.now == instant:
                at_instant += 1
                if at_instant > ZENO_LIMIT:
                    raise SemanticsError(f"more than {ZENO_LIMIT} events at tick {self.now}: a zero-delay "
                                         "loop (Zeno behaviour)", entry=self.ts.commands[entry[4]].name,
                                         fix="give the looping transition a delay or a guard that it falsifies")
            else:
                instant, at_instant = self.now, 0
            self._fire(entry[4], pick, among)
            if self._due:
                self._strike_due()
        if self._scripted:
            self.delays.check_end(self.now, self._scheduled, [c.name for c in self.ts.commands])
        return RunResult(self.state, self.now, self.events, self.steps, reason, list(self._struck),
                         [f for f, _ in self._due] + [f for _, f in reversed(self._future)],
                         list(self.step_times))

    def _choose(self, first: tuple) -> tuple[tuple, int, int]:
        """Gather every valid entry due with ``first`` (same time and priority) and let the policy pick."""
        heap, version = self._heap, self._version
        group = [first]
        by_time = getattr(self.policy, "group_by_time", False)
        while heap and heap[0][0] == first[0] and (heap[0][1] == first[1] or
                                                   (by_time and (heap[0][1] < 10) == (first[1] < 10))):
            entry = heapq.heappop(heap)
            if version[entry[4]] == entry[5]:
                group.append(entry)
        if len(group) == 1:
            return first, 0, 1
        if hasattr(self.policy, "event"):
            self.policy.event = self.events + 1
        if by_time:
            self.policy.candidate_indices = [e[4] for e in group]
        pick = self.policy.choose([self.ts.commands[e[4]].name for e in group])
        chosen = group.pop(pick)
        for entry in group:
            heapq.heappush(heap, entry)
        return chosen, pick, len(group) + 1
