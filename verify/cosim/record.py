"""What a co-simulation run records as it goes: samples, events, bumps, steps, violations, maxima.

The master (``verify.cosim.master``) decides and actuates; this keeps the
controller's side of the account, so that the rules for *what counts* (a
sensed bump and the controller's answer to it, a posture correction "starts"
after a quiet second, each monitor's first violation) sit in one place and the
run loop reads as the exchange it is. What the physics says is kept apart, in
``truth``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ...plant.posture import PostureSensing

POSTURE = ("roll", "pitch", "clearance")
WARMUP_S = 10.0     # the robot starts parallel to the terrain; roll and pitch are judged after it levels
QUIET_S = 1.0       # a correction after this long without one is a new event
BUMP_GAP_S = 2.0    # sensed bumps of one leg closer than this are one bump


@dataclass
class RunRecord:
    roll_target_deg: float = 0.0
    max_roll: float = 0.0
    max_pitch: float = 0.0
    max_correction: float = 0.0
    violations: list[str] = field(default_factory=list)
    samples: list[dict] = field(default_factory=list)
    events: list[tuple[float, str, str]] = field(default_factory=list)
    step_times: list[float] = field(default_factory=list)
    step_places: list[tuple[float, float, float]] = field(default_factory=list)
    bumps: list[tuple[float, int, float]] = field(default_factory=list)   # (time, leg, reaction s)
    touching: dict[int, float] = field(default_factory=dict)   # leg -> when the sensing map first read it bumped
    sensed: list[list] = field(default_factory=list)   # [leg, from, until or None] of each sensed contact
    corrected_at: dict[str, float] = field(default_factory=lambda: {kind: -10.0 for kind in POSTURE})
    steps_seen: int = 0
    _open_sensed: dict[int, list] = field(default_factory=dict)   # leg -> its interval still open

    def event(self, now: float, kind: str, words: str) -> None:
        self.events.append((round(now, 3), kind, words))

    def posture_bounds(self, now: float, r) -> None:
        """The sensed roll (inclinometer, against the roll target) and pitch to the terrain, after the warm-up."""
        if now >= WARMUP_S:
            self.max_roll = max(self.max_roll, abs(r.roll_deg - self.roll_target_deg))
            self.max_pitch = max(self.max_pitch, abs(r.terrain_pitch_deg))

    def sensed_bumps(self, now: float, bumped: dict[int, bool]) -> None:
        """When the sensing map first reads each leg bumped, until the reading clears."""
        for leg, on in bumped.items():
            if on:
                self.touching.setdefault(leg, now)
            elif leg in self.touching:
                del self.touching[leg]

    def sensed_contacts(self, now: float, contact: dict[int, bool]) -> None:
        """The intervals in which the sensing map read a recovering leg in contact (bumped, or
        not yet clear of the ground): what the physics' contacts are compared with."""
        open_ = self._open_sensed
        for leg, on in contact.items():
            interval = open_.get(leg)
            if on and interval is None:
                open_[leg] = interval = [leg, now, None]
                self.sensed.append(interval)
            elif not on and interval is not None:
                interval[2] = now
                del open_[leg]

    def step(self, now: float, steps: int, place: tuple[float, float, float]) -> None:
        self.steps_seen = steps
        self.step_times.append(now)
        self.step_places.append(place)
        self.event(now, "step", f"step {steps} complete")

    def reactions(self, now: float, tick: float, lifted_up, body_moving: bool) -> None:
        """The reflex has reacted once the bumped leg is commanded up and the drive is off."""
        for leg, since in list(self.touching.items()):
            recent = any(b[1] == leg and since - b[0] < BUMP_GAP_S for b in self.bumps)
            if lifted_up(leg) and not body_moving and not recent:
                reaction = now + tick - since
                self.bumps.append((since, leg, reaction))
                self.event(since, "bump", f"leg {leg} sensed bumped; lifted and body paused in "
                                          f"{reaction * 1000:.0f} ms")

    def corrections(self, now: float, commanded: dict[str, list[int]], posture: PostureSensing) -> None:
        """A correction "starts" after a quiet second: the error bit flickers at the edge of its band
        and each flicker is not an event."""
        for kind in POSTURE:
            if not commanded[kind]:
                continue
            if now - self.corrected_at[kind] > QUIET_S:
                words = f"{kind} correction" if kind == "clearance" else f"{kind} correction starts"
                c = posture.estimate.clearance_m
                if kind == "clearance" and c is not None:
                    middle = (posture.s.clearance_min_m + posture.s.clearance_max_m) / 2
                    words = "body raises" if c < middle else "body lowers"
                self.event(now, kind, words)
            self.corrected_at[kind] = now

    def monitors(self, now: float, state, monitors) -> None:
        """The first violation of each monitored property, with its time."""
        for name, holds in monitors:
            if not holds(state) and not any(v.startswith(name) for v in self.violations):
                self.violations.append(f"{name} at {now:.2f} s")
                self.event(now, "violation", name)
