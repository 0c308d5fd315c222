"""Commanded against actual: every actuator's last command compared with what its joint did.

A leg told to rise that sits at its joint limit, a leg told to seek the ground
that cannot extend any further, a drive told to run whose frame is held by a
rock: in each the controller believes a motion is under way that the physics
does not make. This monitor reads only the plant's record of what each
actuator was told (``plant.physical.ActuatorCommand``: a position, a velocity, or a
hold) and the joints' positions, and reports an actuator that is commanded to
move and does not:

* a **position** command wants the joint towards its target until it is within
  ``reach`` of it (the target as it was asked, even past the joint's travel);
* a **velocity** command wants the joint to move in its sign, except a leg
  seeking the ground whose foot already carries ``carrying_n`` (the ground
  stopped it, which is what seeking is for);
* a **hold** wants nothing.

An actuator that has wanted to move in one direction for ``window_s`` and has
moved less than its ``progress`` towards it over that window is *stuck* from
the window's start: ``leg-stuck``, ``drive-stuck`` or ``turn-stuck``, with the
command, the joint's position, whether it is at a limit of its travel and, for
a leg, the foot's height over the terrain. Each stuck episode is one finding;
docs/cosim.md states the numbers.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

from ...plant.physical import ActuatorCommand, Truth
from .findings import Finding

__all__ = ["ActuatorMonitor", "StuckRule"]


@dataclass(frozen=True)
class StuckRule:
    window_s: float = 3.0          # wanting to move this long ...
    leg_progress_m: float = 0.01   # ... with less progress than this towards the target: stuck
    stroke_progress_m: float = 0.01
    turn_progress_rad: float = 0.005
    reach_m: float = 0.004         # a position command within this of its target has arrived
    reach_rad: float = 0.002
    carrying_n: float = 200.0      # a seeking leg whose foot carries this has found the ground


class _Track:
    """One actuator's wish (a direction) since it began, and the joint's positions over the window."""

    def __init__(self) -> None:
        self.direction = 0
        self.since = 0.0
        self.history: deque[tuple[float, float]] = deque()
        self.stuck: Finding | None = None


class ActuatorMonitor:
    def __init__(self, limits: dict[str, tuple[float, float]], rule: StuckRule = StuckRule()) -> None:
        """``limits``: each actuator's joint travel (low, high), by the names ``Truth.commands`` uses."""
        self.rule, self.limits = rule, limits
        self.tracks = {name: _Track() for name in limits}
        self.findings: list[Finding] = []

    def update(self, now: float, s: Truth) -> None:
        rule = self.rule
        for name, track in self.tracks.items():
            command = s.commands.get(name)
            position = s.joints[name][0]
            direction = self._wanted(name, command, position, s) if command is not None else 0
            if direction != track.direction:
                track.direction, track.since = direction, now
                track.history.clear()
                self._unstick(now, track)
            if not direction:
                continue
            history = track.history
            history.append((now, position))
            while len(history) > 1 and history[1][0] <= now - rule.window_s:
                history.popleft()
            then, before = history[0]
            if now - then < rule.window_s - 1e-9:
                continue
            progress = direction * (position - before)
            if progress >= self._progress(name):
                self._unstick(now, track)
            elif track.stuck is None:
                track.stuck = self._finding(name, then, command, position, s)
                self.findings.append(track.stuck)

    def _wanted(self, name: str, command: ActuatorCommand, position: float, s: Truth) -> int:
        if command.kind == "position":
            error = command.value - position
            reach = self.rule.reach_rad if name == "turn" else self.rule.reach_m
            return 0 if abs(error) <= reach else (1 if error > 0 else -1)
        if command.kind == "velocity" and command.value:
            if name.startswith("leg_") and command.value < 0 and s.load[int(name[4:])] >= self.rule.carrying_n:
                return 0
            return 1 if command.value > 0 else -1
        return 0

    def _progress(self, name: str) -> float:
        r = self.rule
        return r.turn_progress_rad if name == "turn" else r.stroke_progress_m if name == "stroke" else r.leg_progress_m

    @staticmethod
    def _unstick(now: float, track: _Track) -> None:
        if track.stuck is not None:
            track.stuck.details["lasted_s"] = round(now - track.stuck.t, 3)
            track.stuck = None

    def _finding(self, name: str, since: float, command: ActuatorCommand, position: float, s: Truth) -> Finding:
        low, high = self.limits[name]
        unit = "rad" if name == "turn" else "m"
        at_limit = ("at its lower limit" if position <= low + 0.005 else
                    "at its upper limit" if position >= high - 0.005 else "inside its travel")
        asked = (f"commanded to {command.value:+.3f} {unit}" if command.kind == "position" else
                 f"commanded at {command.value:+.3f} {unit}/s")
        details = {"actuator": name, "command": command.kind, "value": round(command.value, 4),
                   "position": round(position, 4), "at_limit": at_limit != "inside its travel", "lasted_s": None}
        if name.startswith("leg_"):
            leg = int(name[4:])
            kind = "leg-stuck"
            details["leg"] = leg
            details["foot_height_m"] = round(s.foot_height[leg], 3)
            subject = f"leg {leg}"
            where = f"; its foot {s.foot_height[leg]:.2f} m over the terrain, carrying {s.load[leg]:.0f} N"
        else:
            kind = "drive-stuck" if name == "stroke" else "turn-stuck"
            subject = "the drive" if name == "stroke" else "the turn drive"
            where = ""
        words = (f"{subject} {asked} made less than {self._progress(name):g} {unit} of progress in "
                 f"{self.rule.window_s:g} s from {since:.2f} s: at {position:+.3f} {unit}, {at_limit}{where}")
        return Finding(kind, since, words, details)

    def finish(self, now: float) -> None:
        for track in self.tracks.values():
            self._unstick(now, track)


def actuator_limits(leg_limits: tuple[float, float], legs, stroke_limit: float,
                    turn_limit_deg: float) -> dict[str, tuple[float, float]]:
    """Every actuator's travel, by name: the legs', the drive's and the turn joint's."""
    out = {f"leg_{leg}": leg_limits for leg in legs}
    out["stroke"] = (-stroke_limit, stroke_limit)
    turn = math.radians(turn_limit_deg)
    out["turn"] = (-turn, turn)
    return out
