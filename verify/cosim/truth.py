"""Ground-truth monitors: the co-simulation's properties judged from the physics alone.

The controller-side monitors (``record.RunRecord.monitors``) evaluate the
property library on the compiled system's state, which the sensing map wrote
from quantized sensors: they say what the controller *believed*. These say
what *happened*, from exact contact forces, feet against the terrain, the
joints' velocities and where the weight is, and never read a behavior's state
or an abstract variable. docs/cosim.md defines each and states every
threshold; a disagreement between the two sides is a finding either way.

* **frame-safety (physical)**: while the drive or the turn joint moves, a foot
  of the supporting frame carries less than ``support_n``, or a foot of the
  moving frame touches terrain (any force above ``touch_n``). The moving frame
  is the one off the ground (its feet carry under ``off_share`` of the weight);
  when neither is, the drive is dragging feet on the ground and that counts as
  touching.
* **static-stability (physical)**: no frame has all its feet carrying
  ``support_n``.
* **posture bands**: after the warm-up, roll (gravity-relative, minus the
  roll behavior's target) or pitch beyond a band, four times over: the
  behaviors' own tolerances and the paper's ±2°, each with pitch against the
  terrain under all eight feet and against the plane of the supporting feet
  alone (the paper's definition, what the controller estimates). The two
  pitches part while the moving frame passes a change of slope the
  supporting feet do not stand on.
* **tip-over** (``tipping``): the margin of the centre of mass inside the
  polygon of the feet carrying load, now and after the next raise; the
  warning and the tip, with its lead time.
* **stall**: over the last ``stall_s`` the body advanced less than ``stall_m``
  along the path (slides excluded), with legs at their limits, feet in the air
  and the window's findings named as the cause.
* **findings**: commanded against actual (``actuators``), the body against the
  terrain (``collision``), bumps unanswered or resumed from before the foot
  cleared (``bumps``); each is a typed ``findings.Finding``.

The first three are kept as episodes (start, duration, distance the frame
moved during it); an episode longer than ``grace_s`` is a violation.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

from ...plant.physical import Truth
from .actuators import ActuatorMonitor
from .bumps import BumpMonitor
from .collision import BodyCollisionMonitor
from .faults import SLIDE_M
from .findings import Finding
from .tipping import TipMonitor, TipRule, tip_margin

__all__ = ["Episodes", "TruthMonitors", "TruthThresholds", "tip_margin"]


@dataclass(frozen=True)
class TruthThresholds:
    support_n: float = 200.0      # N a supporting foot carries at least (contact_foot's threshold)
    touch_n: float = 4.4          # N on a recovering foot that is contact (the paper's "less than a pound")
    off_share: float = 0.1        # a frame whose feet carry less than this share of the weight is off the ground
    moving_m_s: float = 0.002     # drive speed above which the frame moves (the drive runs at 0.019)
    turning_rad_s: float = 0.002  # turn speed above which the frame turns
    grace_s: float = 0.1          # an episode longer than this is a violation
    clearance_m: float = 0.05     # a recovering foot lower than this over the terrain skims it
    settle_s: float = 2.0         # after the stand: before this the robot is still settling
    warmup_s: float = 10.0        # posture is judged after the robot has had time to level
    stall_s: float = 60.0         # the window over which the body must advance ...
    stall_m: float = 0.05         # ... at least this far along the path, or the run is stalled
    fallen_deg: float = 60.0      # roll or pitch to gravity beyond this after settling: over, whatever the margin


@dataclass
class Episodes:
    """Intervals in which a condition held: counted, summed, the longest kept, violations named."""

    name: str
    grace_s: float
    count: int = 0
    total_s: float = 0.0
    longest_s: float = 0.0
    distance_m: float = 0.0
    first_violation: float | None = None
    violations: int = 0
    start: float | None = None
    worst: tuple[float, float] | None = None      # (start, duration) of the longest
    counted: float | None = None                 # the start of the last episode counted as a violation

    def update(self, now: float, holds: bool, dt: float, moved: float = 0.0) -> None:
        if holds:
            if self.start is None:
                self.start = now
                self.count += 1
            self.total_s += dt
            self.distance_m += moved
            duration = now + dt - self.start
            if duration > self.longest_s:
                self.longest_s, self.worst = duration, (self.start, duration)
            if duration > self.grace_s + 1e-9 and self.counted != self.start:
                self.counted = self.start        # this episode is a violation; count it once
                self.violations += 1
                if self.first_violation is None:
                    self.first_violation = self.start
        else:
            self.start = None

    @property
    def violated(self) -> bool:
        return self.violations > 0

    def as_dict(self) -> dict:
        return {"episodes": self.count, "total_s": round(self.total_s, 3), "longest_s": round(self.longest_s, 3),
                "violations": self.violations, "distance_m": round(self.distance_m, 4),
                "first_violation_s": round(self.first_violation, 3) if self.first_violation is not None else None,
                "worst_at_s": round(self.worst[0], 3) if self.worst else None}


def held_slide(before: Truth, s: Truth, carry_n: float) -> tuple[float, float]:
    """How far (x, y) the feet carrying ``carry_n`` at both ticks moved between them, on average: the
    robot's slide (a foot that carries load and moves has slid). (0, 0) when no foot carried load."""
    held = [leg for leg in s.feet if s.load[leg] >= carry_n and before.load[leg] >= carry_n]
    if not held:
        return 0.0, 0.0
    return (sum(s.feet[leg][0] - before.feet[leg][0] for leg in held) / len(held),
            sum(s.feet[leg][1] - before.feet[leg][1] for leg in held) / len(held))


TERRAIN, SUPPORT = "terrain", "supporting feet"
PAPER_BAND_DEG = 2.0     # §4.1: the slag heap's roll and pitch stayed within ±2°
TRANSIENT_S = 2.0        # an excursion out of a band this short is a transient (a frame landing, a bump)


class PostureBand:
    """Time out of one band: roll beyond ``roll_deg`` (gravity-relative, minus the roll target) or
    pitch beyond ``pitch_deg`` against ``against`` (the plane under all eight feet, or the plane of
    the supporting feet, the paper's definition). Each band names its thresholds wherever it is
    printed, so "out of ±1°" is never read as "out of ±2°"."""

    def __init__(self, name: str, roll_deg: float, pitch_deg: float, against: str, grace_s: float) -> None:
        self.name, self.roll_deg, self.pitch_deg, self.against = name, roll_deg, pitch_deg, against
        self.episodes = Episodes(self.label, grace_s)
        self.sustained_s = 0.0     # time out of the band in episodes longer than TRANSIENT_S

    @property
    def label(self) -> str:
        return (f"roll beyond ±{self.roll_deg:g}° or pitch to the {self.against} beyond ±{self.pitch_deg:g}° "
                f"({self.name})")

    def update(self, now: float, roll: float, pitch: float, dt: float) -> None:
        out = roll > self.roll_deg or pitch > self.pitch_deg
        self.episodes.update(now, out, dt)
        start = self.episodes.start
        if out and start is not None and now + dt - start > TRANSIENT_S:
            # the whole episode counts once it outlasts a transient
            self.sustained_s += dt if now - start > TRANSIENT_S else now + dt - start

    def as_dict(self) -> dict:
        return {"band": self.label, "source": self.name, "roll_limit_deg": self.roll_deg,
                "pitch_limit_deg": self.pitch_deg, "pitch_against": self.against, **self.episodes.as_dict(),
                "sustained_s": round(self.sustained_s, 3), "transient_s": TRANSIENT_S}


def posture_bands(roll_tolerance_deg: float, pitch_tolerance_deg: float, grace_s: float) -> list[PostureBand]:
    """The behaviors' own tolerances and the paper's ±2°, each with both definitions of pitch."""
    return [PostureBand(name, roll, pitch, against, grace_s)
            for name, roll, pitch in (("the roll and pitch behaviors' tolerances", roll_tolerance_deg,
                                       pitch_tolerance_deg),
                                      ("the paper's ±2°", PAPER_BAND_DEG, PAPER_BAND_DEG))
            for against in (TERRAIN, SUPPORT)]


class TruthMonitors:
    """Every ground-truth monitor of one run, updated once a sensing tick."""

    def __init__(self, frames: dict[str, list[int]], weight_n: float, dt: float, roll_target_deg: float,
                 roll_tolerance_deg: float, pitch_tolerance_deg: float, leg_limits: tuple[float, float],
                 slope_at=lambda y: 0.0, thresholds: TruthThresholds = TruthThresholds(),
                 actuators: ActuatorMonitor | None = None, bumps: BumpMonitor | None = None,
                 tip_rule: TipRule = TipRule()) -> None:
        """``actuators`` and ``bumps``: the commanded-against-actual and bump monitors, built by the
        caller that knows the robot's travel and the reflex's parameters (without them, neither runs)."""
        self.t, self.frames, self.weight, self.dt = thresholds, frames, weight_n, dt
        self.roll_target = roll_target_deg
        self.leg_limits = leg_limits
        g = thresholds.grace_s
        self.unloaded_support = Episodes("frame moved with a supporting foot unloaded", g)
        self.recovering_contact = Episodes("frame moved with a recovering foot on terrain", g)
        self.frame_safety = Episodes("frame-safety", g)
        self.static = Episodes("static-stability", g)
        self.bands = posture_bands(roll_tolerance_deg, pitch_tolerance_deg, g)
        self.low_clearance = Episodes("frame moved with a recovering foot skimming under the clearance", math.inf)
        self.actuators, self.bump_monitor = actuators, bumps
        self.collisions = BodyCollisionMonitor()
        self.tip = TipMonitor(frames, tip_rule, dt)
        self.progress: deque[tuple[float, float]] = deque()    # (time, walked) over the stall window
        self.fault: tuple[str, float] | None = None           # the fault injected and when
        self.now = 0.0
        self.fault_slide = [0.0, 0.0]
        self.fault_findings: list[Finding] = []
        self.tipped: str | None = None
        self.stalled: str | None = None
        self.max_roll = self.max_pitch = self.max_support_pitch = 0.0
        self.max_tension = 0.0
        self.events: list[tuple[float, str, str]] = []
        self.slope_at = slope_at
        self.walked_m = 0.0     # along the path, what the gait moved the body (slides excluded)
        self.slide_m = 0.0      # along the path, what the supporting feet slid (+: forward)
        self._previous: Truth | None = None

    def update(self, now: float, s: Truth, joints: dict[int, float]) -> None:
        t = self.t
        self.now = now
        moving = abs(s.stroke_velocity) > t.moving_m_s or abs(s.turn_velocity) > t.turning_rad_s
        moved = abs(s.stroke_velocity) * self.dt if moving else 0.0
        loads = {f: [s.load[leg] for leg in legs] for f, legs in self.frames.items()}
        off = [f for f, values in loads.items() if sum(max(0.0, v) for v in values) < t.off_share * self.weight]
        touching = {leg: max(s.load[leg], s.lateral[leg]) > t.touch_n for legs in self.frames.values() for leg in legs}
        unloaded = contact = low = False
        if moving:
            if len(off) == 1:
                support = [f for f in self.frames if f not in off][0]
                unloaded = any(v < t.support_n for v in loads[support])
                recovering = self.frames[off[0]]
                contact = any(touching[leg] for leg in recovering)
                low = any(s.foot_height[leg] < t.clearance_m and not touching[leg] for leg in recovering)
            else:
                contact = True           # both frames on the ground (or neither): feet are dragged
        self.unloaded_support.update(now, unloaded, self.dt, moved)
        self.recovering_contact.update(now, contact, self.dt, moved)
        self.frame_safety.update(now, unloaded or contact, self.dt, moved)
        self.low_clearance.update(now, low, self.dt, moved)
        planted = any(all(v >= t.support_n for v in values) for values in loads.values())
        self.static.update(now, now >= t.settle_s and not planted, self.dt)
        recovering = [leg for f in off for leg in self.frames[f]] if len(off) == 1 else []
        if self.bump_monitor is not None:
            self.bump_monitor.update(now, s, moving, recovering, touching)
        if self.actuators is not None:
            self.actuators.update(now, s)
        self.collisions.update(now, s)
        self._posture(now, s)
        self._margin(now, s)
        self._progress(s)
        self._stall(now, s, joints)
        self.max_tension = max(self.max_tension, s.tension)

    def _progress(self, s: Truth) -> None:
        """Walked and slid distance along the path (+Y in plan, measured on the slope's surface):
        a foot carrying load that moves has slid, and the body moved with it."""
        before, self._previous = self._previous, s
        if before is None:
            return
        across, slid = held_slide(before, s, self.t.support_n)
        if self.fault is not None and (across or slid):
            self.fault_slide[0] += across
            self.fault_slide[1] += slid
            moved = math.hypot(*self.fault_slide)
            if moved > SLIDE_M and not self.fault_findings:
                what, when = self.fault
                self.fault_findings.append(Finding(
                    "fault-slide", when, f"after {what} the feet carrying load slid more than {SLIDE_M:g} m "
                                         f"(by {self.now:.1f} s)", {"fault": what}))
            if self.fault_findings:
                self.fault_findings[0].details["slide_m"] = round(moved, 3)
        along = 1.0 / math.cos(math.radians(self.slope_at(s.body[1])))
        self.slide_m += slid * along
        self.walked_m += (s.body[1] - before.body[1] - slid) * along

    def _posture(self, now: float, s: Truth) -> None:
        if now < self.t.warmup_s:
            return
        roll, pitch = abs(s.roll_deg - self.roll_target), abs(s.terrain_pitch_deg)
        self.max_roll, self.max_pitch = max(self.max_roll, roll), max(self.max_pitch, pitch)
        self.max_support_pitch = max(self.max_support_pitch, abs(s.support_pitch_deg))
        support = abs(s.support_pitch_deg)
        for band in self.bands:
            band.update(now, roll, pitch if band.against == TERRAIN else support, self.dt)

    def _margin(self, now: float, s: Truth) -> None:
        if now < self.t.settle_s:
            return
        if self.tipped is None and max(abs(s.roll_deg), abs(s.pitch_deg)) > self.t.fallen_deg:
            self.tipped = (f"tipped over at {now:.1f} s: roll {s.roll_deg:.0f}°, pitch {s.pitch_deg:.0f}° to gravity"
                           + self.tip.lead_words(now))
            self.events.append((round(now, 3), "tip-over", self.tipped))
        self.tip.update(now, s, self.weight)
        if self.tipped is None and self.tip.tipped_at is not None:
            self.tipped = self.tip.tipped
            self.events.append((round(self.tip.tipped_at, 3), "tip-over", self.tipped))

    def _stall(self, now: float, s: Truth, joints: dict[int, float]) -> None:
        """Stalled: within the last ``stall_s`` the body never got ``stall_m`` further along the path
        (slides excluded) than where the window began, whatever the drive did in between."""
        t = self.t
        if now < t.settle_s:
            return
        window = self.progress
        if window and now - window[-1][0] < 1.0 - 1e-9:
            return                               # the window is sampled once a second
        window.append((now, self.walked_m))
        while len(window) > 1 and window[1][0] <= now - t.stall_s + 1e-9:
            window.popleft()
        since, walked = window[0]
        # the furthest the body got within the window: a body that pitches onto a stone moves its midpoint
        # back without the gait losing ground
        advanced = max(w for _, w in window) - walked
        if self.stalled is not None or now - since < t.stall_s - 1e-9 or advanced >= t.stall_m:
            return
        self.stalled = (f"stalled: the body advanced at most {advanced:.3f} m in {t.stall_s:.0f} s from "
                        f"{since:.1f} s (under {t.stall_m:g} m); " + ("; ".join(self._stall_causes(s, joints, since))
                                                                       or "no leg at a limit"))
        self.events.append((round(now, 3), "stall", self.stalled))

    def _stall_causes(self, s: Truth, joints: dict[int, float], since: float) -> list[str]:
        """What holds the robot: legs at their limits, feet in the air, and the findings of the window."""
        low, high = self.leg_limits
        causes = []
        extended = [leg for leg, q in sorted(joints.items()) if q <= low + 0.01]
        retracted = [leg for leg, q in sorted(joints.items()) if q >= high - 0.01]
        hanging = [leg for leg in sorted(joints) if s.load[leg] <= self.t.touch_n and s.foot_height[leg] > 0.05]
        if extended:
            causes.append(f"legs {extended} at full extension")
        if retracted:
            causes.append(f"legs {retracted} fully retracted")
        if hanging:
            causes.append("feet in the air: " + ", ".join(f"leg {leg} {s.foot_height[leg]:.2f} m" for leg in hanging))
        recent = sorted({f.kind for f in self.findings()
                         if f.details.get("lasted_s") is None or f.t + f.details["lasted_s"] >= since})
        if recent:
            causes.append("findings in the window: " + ", ".join(recent))
        return causes

    # --- the account -----------------------------------------------------------------------
    def violations(self) -> list[str]:
        out = []
        for name, ep in (("frame-safety", self.frame_safety), ("static-stability", self.static)):
            if ep.violated:
                out.append(f"{name} (physical) at {ep.first_violation:.2f} s: {ep.longest_s:.2f} s at worst")
        return out

    def faulted(self, now: float, what: str) -> None:
        """A fault struck now (``faults``): from here the supporting feet's slide is watched."""
        self.fault = (what, now)
        self.fault_slide = [0.0, 0.0]
        self.events.append((round(now, 3), "fault", what))

    def findings(self) -> list[Finding]:
        """Every finding of the physics' monitors, in time order."""
        out = list(self.collisions.findings) + self.fault_findings
        for monitor in (self.actuators, self.bump_monitor):
            if monitor is not None:
                out += monitor.findings
        return sorted(out, key=lambda f: (f.t, f.kind))

    @property
    def contacts(self):
        return self.bump_monitor.contacts if self.bump_monitor is not None else []

    def finish(self, now: float) -> None:
        for monitor in (self.actuators, self.bump_monitor, self.collisions):
            if monitor is not None:
                monitor.finish(now)

    def as_dict(self) -> dict:
        answered = [c.stopped_after for c in self.contacts if c.stopped_after is not None]
        return {
            "frame_safety": self.frame_safety.as_dict(),
            "unloaded_support": self.unloaded_support.as_dict(),
            "recovering_contact": self.recovering_contact.as_dict(),
            "static_stability": self.static.as_dict(),
            "low_clearance": self.low_clearance.as_dict(),
            "posture_bands": [band.as_dict() for band in self.bands],
            "max_abs_roll_deg": round(self.max_roll, 2), "max_abs_pitch_deg": round(self.max_pitch, 2),
            "max_abs_support_pitch_deg": round(self.max_support_pitch, 2),
            **self.tip.as_dict(),
            "contacts": self.bump_monitor.bumps() if self.bump_monitor is not None else [],
            "taps": len(self.contacts),
            "unanswered_contacts": sum(1 for c in self.contacts if c.stopped_after is None),
            "bump_reaction_s_max": round(max(answered), 4) if answered else None,
            "max_tether_tension_n": round(self.max_tension, 1),
            "slide_m": round(self.slide_m, 3),
        }
