"""A scripted timed run: the engine re-executes firings at the times a trace or the timed checker gives.

The timed checker's counterexamples are runs of the timed model with concrete
times. To show them in the engine (not in a second simulator), the engine runs
with ``Scripted``: each time it schedules a command, the delay is the time to
that command's next scripted firing (checked to lie inside the command's
window), and when several entries are due at once the one the script names
next fires. Faults are scheduled the same way. A script the engine cannot follow
(a firing outside its window, a command not due, a deadline passed) raises
``ReplayMismatch`` naming the event, so a replay that succeeds is evidence that
the run is one of the timed model's.
"""

from __future__ import annotations

from typing import Sequence

from .errors import ReplayMismatch
from .policy import External
from .timing import DelaySource

NEVER = 1 << 62


class Scripted(DelaySource, External):
    name = "scripted"

    def __init__(self, firings: Sequence[tuple[int, int]], names: Sequence[str] | None = None) -> None:
        """``firings``: (command index, time in ticks) in the order they happen."""
        External.__init__(self, self._pick)
        self.firings = list(firings)
        self.names = names
        self.position = 0
        self.by_command: dict[int, list[int]] = {}
        for c, t in self.firings:
            self.by_command.setdefault(c, []).append(t)
        self._next: dict[int, int] = {c: 0 for c in self.by_command}
        self._enabled_at: dict[int, int] = {}

    @classmethod
    def from_lines(cls, lines: list[dict]) -> "Scripted":
        script = cls([])
        script.pending_lines = [(l.get("transition"), l.get("t")) for l in lines[1:] if "transition" in l]
        return script

    def resolve(self, command_index: dict[str, int]) -> None:
        """Turn names from a trace into command indices (after the system is compiled)."""
        firings = []
        for number, (name, t) in enumerate(getattr(self, "pending_lines", []), 2):
            if name not in command_index or isinstance(t, bool) or not isinstance(t, int) or t < 0:
                raise ReplayMismatch(f"line {number} names no command of this system at a valid time",
                                     entry=f"line {number}", fix="the trace was edited; re-record it")
            firings.append((command_index[name], t))
        self.__init__(firings)

    def describe(self) -> dict:
        return {"name": self.name}

    # --- the delay source ---------------------------------------------------------------
    def delay(self, command: int, now: int) -> int:
        self._enabled_at[command] = now
        times = self.by_command.get(command)
        k = self._next.get(command, 0)
        if not times or k >= len(times):
            return NEVER
        due = times[k] - now
        lo, hi = self.windows[command]
        if due < 0:
            raise ReplayMismatch(f"the script fires command {command} at {times[k]}, before it is enabled "
                                 f"again at {now}", entry=f"event {self.position + 1}",
                                 fix="the run is not one of the timed model's")
        if not (lo <= due <= hi) and not self.fault[command]:
            # it will fire later in another enabling period, or the deadline is broken
            if due > hi:
                return NEVER
            raise ReplayMismatch(f"command {command} would fire {due} ticks after it became enabled, "
                                 f"outside its window [{lo}, {hi}]", entry=f"event {self.position + 1}",
                                 fix="the run is not one of the timed model's")
        return due

    def fired(self, command: int, now: int) -> None:
        if self.position >= len(self.firings) or self.firings[self.position] != (command, now):
            want = self.firings[self.position] if self.position < len(self.firings) else None
            raise ReplayMismatch(f"the engine fired command {command} at {now}, the script says {want}",
                                 entry=f"event {self.position + 1}", fix="the run is not one of the timed model's")
        self.position += 1
        self._next[command] = self._next.get(command, 0) + 1
        self._enabled_at.pop(command, None)

    def check_deadlines(self, now: int, scheduled: Sequence[bool]) -> None:
        for c, since in sorted(self._enabled_at.items()):
            if scheduled[c] and not self.fault[c] and now - since > self.windows[c][1]:
                raise ReplayMismatch(f"command {c} has been enabled for {now - since} ticks, past its "
                                     f"window's hi {self.windows[c][1]}", entry=f"event {self.position}",
                                     fix="the run is not one of the timed model's")

    def check_end(self, now: int, scheduled: Sequence[bool], names: Sequence[str]) -> None:
        """The run ends at ``now``: time may pass only while no enabled command is forced to have
        fired, so every command enabled since ``since`` needs ``now - since <= hi`` (idle time past
        a window's end is a run the timed model's invariants do not allow)."""
        for c in sorted(self._enabled_at):
            since = self._enabled_at[c]
            if scheduled[c] and not self.fault[c] and now - since > self.windows[c][1]:
                raise ReplayMismatch(f"the run ends at t={now}, but {names[c]} has been enabled since t={since} "
                                     f"and must fire by t={since + self.windows[c][1]} (its window is "
                                     f"[{self.windows[c][0]}, {self.windows[c][1]}] ticks): time cannot pass "
                                     "that far without it", entry="the last line: end",
                                     fix="the trace was edited (its end moved past a forced firing); re-record it")

    # --- the tie-break: fire what the script names next ---------------------------------------
    def _pick(self, candidates: Sequence[str]) -> int:
        if self.position < len(self.firings):
            want = self.firings[self.position][0]
            for k, index in enumerate(self.candidate_indices):
                if index == want:
                    return k
        return 0

    group_by_time = True
