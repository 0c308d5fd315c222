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
* **posture band**: after the warm-up, roll (gravity-relative, minus the roll
  behavior's target) or pitch to the terrain beyond the behaviors' tolerances.
  The pitch against the plane of the supporting feet alone (the paper's
  definition, what the controller estimates) is reported beside it: the two
  part while the moving frame passes a change of slope the supporting feet
  do not stand on.
* **tip-over margin**: the centre of mass projected along the net of gravity
  and the tether's pull onto the support polygon of the touching feet; the
  margin is the distance inside the polygon (m) and the smallest rotation
  about a polygon edge that would bring the centre of mass over it (deg). The
  prediction is the same margin for each frame standing on all its feet, as
  if it alone carried the robot, which is what the next raise makes it do. A
  warning is raised when either falls below ``warn_deg``; the robot has
  *tipped* when the margin has stayed below zero for ``tip_hold_s``.
* **stall**: no drive or turn motion for ``stall_s``, with the legs at their
  joint limits and the feet in the air named as the cause.

Each is kept as episodes (start, duration, distance the frame moved during
it); an episode longer than ``grace_s`` is a violation. Physical contacts of a
moving frame's feet are also the bumps: the reflex's reaction is timed from
the first contact to the moment the frame stops.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ...plant.physical import Truth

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
    warn_deg: float = 5.0         # tip-over margin that raises the warning
    tip_hold_s: float = 0.5       # the centre of mass outside the support this long: tipped
    settle_s: float = 2.0         # after the stand: before this the robot is still settling
    warmup_s: float = 10.0        # posture is judged after the robot has had time to level
    stall_s: float = 60.0         # no drive motion this long: stalled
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


@dataclass
class Contact:
    """A moving frame's foot meeting terrain: when, how long until the frame stopped, how long it lasted."""

    t: float
    leg: int
    stopped_after: float | None = None
    lasted: float | None = None


def tip_margin(com, points, force) -> tuple[float, float]:
    """(metres, degrees) of the centre of mass inside the support polygon of ``points``, seen
    along ``force``; negative outside. With fewer than three points there is no polygon and the
    margin is minus the distance to the points' hull (a line or a point)."""
    fx, fy, fz = force
    norm = math.sqrt(fx * fx + fy * fy + fz * fz)
    if norm < 1e-9 or not points:
        return (-math.inf, -90.0)
    ux, uy, uz = fx / norm, fy / norm, fz / norm
    # a basis (e1, e2) of the plane perpendicular to u: e1 = u × (X or Y), e2 = u × e1
    ax, ay, az = (0.0, uz, -uy) if abs(ux) < 0.9 else (-uz, 0.0, ux)
    an = math.sqrt(ax * ax + ay * ay + az * az)
    ax, ay, az = ax / an, ay / an, az / an
    bx, by, bz = uy * az - uz * ay, uz * ax - ux * az, ux * ay - uy * ax
    mx, my, mz = com
    cx, cy = mx * ax + my * ay + mz * az, mx * bx + my * by + mz * bz
    # each point in the plane, with its depth below the centre of mass along u
    flat = [(px * ax + py * ay + pz * az, px * bx + py * by + pz * bz,
             (px - mx) * ux + (py - my) * uy + (pz - mz) * uz) for px, py, pz in points]
    hull = _hull(flat)
    if len(hull) < 3:
        d = min(_segment_distance((cx, cy), hull[i], hull[(i + 1) % len(hull)]) for i in range(len(hull)))
        h = max(1e-6, max(p[2] for p in flat))
        return (-d, -math.degrees(math.atan2(d, h)))
    margin_m, angle_min = math.inf, math.inf
    for i in range(len(hull)):
        p, q = hull[i - 1], hull[i]
        ex, ey = q[0] - p[0], q[1] - p[1]
        length = math.hypot(ex, ey)
        if length < 1e-9:
            continue
        d = (ex * (cy - p[1]) - ey * (cx - p[0])) / length     # > 0 inside a counter-clockwise hull
        h = max(1e-6, (p[2] + q[2]) / 2)
        if d < margin_m:
            margin_m = d
        angle = math.atan2(d, h)
        if angle < angle_min:
            angle_min = angle
    return (margin_m, math.degrees(angle_min) if angle_min != math.inf else 90.0)


class TruthMonitors:
    """Every ground-truth monitor of one run, updated once a sensing tick."""

    def __init__(self, frames: dict[str, list[int]], weight_n: float, dt: float, roll_target_deg: float,
                 roll_tolerance_deg: float, pitch_tolerance_deg: float, leg_limits: tuple[float, float],
                 slope_at=lambda y: 0.0, thresholds: TruthThresholds = TruthThresholds()) -> None:
        self.t, self.frames, self.weight, self.dt = thresholds, frames, weight_n, dt
        self.roll_target, self.roll_tol, self.pitch_tol = roll_target_deg, roll_tolerance_deg, pitch_tolerance_deg
        self.leg_limits = leg_limits
        g = thresholds.grace_s
        self.unloaded_support = Episodes("frame moved with a supporting foot unloaded", g)
        self.recovering_contact = Episodes("frame moved with a recovering foot on terrain", g)
        self.frame_safety = Episodes("frame-safety", g)
        self.static = Episodes("static-stability", g)
        self.posture = Episodes("posture outside the band", g)
        self.support_posture = Episodes("posture outside the band, pitch against the supporting feet", g)
        self.low_clearance = Episodes("frame moved with a recovering foot skimming under the clearance", math.inf)
        self.below_warning = Episodes("tip-over margin under the warning", math.inf)
        self.contacts: list[Contact] = []
        self.open_contacts: dict[int, Contact] = {}
        self.min_margin_m, self.min_margin_deg = math.inf, 90.0
        self.min_margin_at: float | None = None
        self.min_predicted_deg = 90.0
        self.warned_at: float | None = None
        self.outside_since: float | None = None
        self.tipped: str | None = None
        self.still_since = 0.0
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
        self._contacts(now, s, moving, off, touching)
        self._posture(now, s)
        self._margin(now, s)
        self._stall(now, s, moving, joints)
        self._progress(s)
        self.max_tension = max(self.max_tension, s.tension)

    def _progress(self, s: Truth) -> None:
        """Walked and slid distance along the path (+Y in plan, measured on the slope's surface):
        a foot carrying load that moves has slid, and the body moved with it."""
        before, self._previous = self._previous, s
        if before is None:
            return
        held = [leg for leg in s.feet if s.load[leg] >= self.t.support_n and before.load[leg] >= self.t.support_n]
        slid = sum(s.feet[leg][1] - before.feet[leg][1] for leg in held) / len(held) if held else 0.0
        along = 1.0 / math.cos(math.radians(self.slope_at(s.body[1])))
        self.slide_m += slid * along
        self.walked_m += (s.body[1] - before.body[1] - slid) * along

    def _contacts(self, now: float, s: Truth, moving: bool, off: list[str], touching: dict[int, bool]) -> None:
        """A bump is a foot of the frame off the ground meeting terrain while the frame moves."""
        recovering = [leg for f in off for leg in self.frames[f]] if len(off) == 1 else []
        for leg, contact in list(self.open_contacts.items()):
            if contact.stopped_after is None and not moving:
                contact.stopped_after = now - contact.t
            if not touching[leg] or leg not in recovering:
                contact.lasted = now - contact.t
                del self.open_contacts[leg]
        for leg in recovering:
            if touching[leg] and moving and leg not in self.open_contacts:
                contact = Contact(now, leg)
                self.contacts.append(contact)
                self.open_contacts[leg] = contact

    def _posture(self, now: float, s: Truth) -> None:
        if now < self.t.warmup_s:
            return
        roll, pitch = abs(s.roll_deg - self.roll_target), abs(s.terrain_pitch_deg)
        self.max_roll, self.max_pitch = max(self.max_roll, roll), max(self.max_pitch, pitch)
        self.max_support_pitch = max(self.max_support_pitch, abs(s.support_pitch_deg))
        self.posture.update(now, roll > self.roll_tol or pitch > self.pitch_tol, self.dt)
        self.support_posture.update(now, roll > self.roll_tol or abs(s.support_pitch_deg) > self.pitch_tol, self.dt)

    def _margin(self, now: float, s: Truth) -> None:
        t = self.t
        standing = [leg for leg in sorted(s.contacts) if s.load[leg] > t.touch_n]
        force = (s.pull[0], s.pull[1], s.pull[2] - self.weight)
        margin_m, margin_deg = tip_margin(s.com, [s.contacts[leg] for leg in standing], force)
        # the prediction: the margin each frame would leave if it alone carried the robot (the walk
        # raises the other frame next), for every frame standing on all its feet
        alone = [margin_deg if len(legs) == len(standing) else
                 tip_margin(s.com, [s.contacts[leg] for leg in legs], force)[1]
                 for legs in self.frames.values() if all(leg in standing for leg in legs)]
        predicted = min(alone, default=margin_deg)
        if now < t.settle_s:
            return
        self.min_predicted_deg = min(self.min_predicted_deg, predicted)
        if self.tipped is None and max(abs(s.roll_deg), abs(s.pitch_deg)) > t.fallen_deg:
            self.tipped = (f"tipped over at {now:.1f} s: roll {s.roll_deg:.0f}°, pitch {s.pitch_deg:.0f}° to gravity"
                           + (f"; warned at {self.warned_at:.1f} s" if self.warned_at is not None else ""))
            self.events.append((round(now, 3), "tip-over", self.tipped))
        if margin_deg < self.min_margin_deg:
            self.min_margin_m, self.min_margin_deg, self.min_margin_at = margin_m, margin_deg, now
        warn = min(margin_deg, predicted) < t.warn_deg
        self.below_warning.update(now, warn, self.dt)
        if warn and self.warned_at is None:
            self.warned_at = now
            self.events.append((round(now, 3), "tip-warning",
                                f"tip-over margin {margin_deg:.1f}° ({margin_m:.2f} m), {predicted:.1f}° on one "
                                f"frame alone: under {t.warn_deg:.0f}°"))
        if margin_m < 0:
            self.outside_since = now if self.outside_since is None else self.outside_since
            if self.tipped is None and now - self.outside_since >= t.tip_hold_s:
                self.tipped = (f"tipped over at {self.outside_since:.1f} s: the centre of mass left the support "
                               f"polygon ({margin_m:.2f} m, {margin_deg:.1f}°)"
                               + (f"; warned at {self.warned_at:.1f} s" if self.warned_at is not None else ""))
                self.events.append((round(self.outside_since, 3), "tip-over", self.tipped))
        else:
            self.outside_since = None

    def _stall(self, now: float, s: Truth, moving: bool, joints: dict[int, float]) -> None:
        if moving or now < self.t.settle_s:
            self.still_since = now
            return
        if self.stalled is None and now - self.still_since >= self.t.stall_s:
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
                causes.append("feet in the air: " + ", ".join(f"leg {leg} {s.foot_height[leg]:.2f} m"
                                                              for leg in hanging))
            self.stalled = (f"stalled: no drive or turn motion from {self.still_since:.1f} s for "
                            f"{self.t.stall_s:.0f} s; " + ("; ".join(causes) or "no leg at a limit"))
            self.events.append((round(now, 3), "stall", self.stalled))

    # --- the account -----------------------------------------------------------------------
    def violations(self) -> list[str]:
        out = []
        for name, ep in (("frame-safety", self.frame_safety), ("static-stability", self.static)):
            if ep.violated:
                out.append(f"{name} (physical) at {ep.first_violation:.2f} s: {ep.longest_s:.2f} s at worst")
        return out

    def finish(self, now: float) -> None:
        for contact in self.open_contacts.values():
            contact.lasted = now - contact.t
        self.open_contacts.clear()

    def bumps(self, gap_s: float = 2.0) -> list[dict]:
        """Contacts grouped per leg: taps closer than ``gap_s`` are one bump (the leg hitting the same
        obstacle again as the frame resumes); its reaction is the slowest of its taps."""
        groups: list[dict] = []
        last: dict[int, dict] = {}
        for c in self.contacts:
            g = last.get(c.leg)
            end = c.t + (c.lasted or 0.0)
            if g is not None and c.t - g["_end"] < gap_s:
                g["taps"] += 1
                g["_end"] = max(g["_end"], end)
                if c.stopped_after is None:
                    g["answered"] = False
                elif g["reaction_s"] is not None:
                    g["reaction_s"] = max(g["reaction_s"], c.stopped_after)
                continue
            g = {"t": c.t, "leg": c.leg, "reaction_s": c.stopped_after, "answered": c.stopped_after is not None,
                 "taps": 1, "_end": end}
            groups.append(g)
            last[c.leg] = g
        return [{"t": round(g["t"], 3), "leg": g["leg"],
                 "reaction_s": round(g["reaction_s"], 4) if g["reaction_s"] is not None else None,
                 "contact_s": round(g["_end"] - g["t"], 4), "taps": g["taps"], "answered": g["answered"]}
                for g in groups]

    def as_dict(self) -> dict:
        answered = [c.stopped_after for c in self.contacts if c.stopped_after is not None]
        return {
            "frame_safety": self.frame_safety.as_dict(),
            "unloaded_support": self.unloaded_support.as_dict(),
            "recovering_contact": self.recovering_contact.as_dict(),
            "static_stability": self.static.as_dict(),
            "low_clearance": self.low_clearance.as_dict(),
            "posture_out_of_band": self.posture.as_dict(),
            "support_posture_out_of_band": self.support_posture.as_dict(),
            "max_abs_roll_deg": round(self.max_roll, 2), "max_abs_pitch_deg": round(self.max_pitch, 2),
            "max_abs_support_pitch_deg": round(self.max_support_pitch, 2),
            "tip_margin_min_deg": round(self.min_margin_deg, 2) if self.min_margin_at is not None else None,
            "tip_margin_min_m": round(self.min_margin_m, 3) if self.min_margin_at is not None else None,
            "tip_margin_min_at_s": round(self.min_margin_at, 3) if self.min_margin_at is not None else None,
            "tip_margin_one_frame_min_deg": round(self.min_predicted_deg, 2),
            "tip_warning_s": round(self.warned_at, 3) if self.warned_at is not None else None,
            "below_warning_s": round(self.below_warning.total_s, 3),
            "contacts": self.bumps(),
            "taps": len(self.contacts),
            "unanswered_contacts": sum(1 for c in self.contacts if c.stopped_after is None),
            "bump_reaction_s_max": round(max(answered), 4) if answered else None,
            "max_tether_tension_n": round(self.max_tension, 1),
            "slide_m": round(self.slide_m, 3),
        }


def _hull(points: list[tuple[float, float, float]]) -> list[tuple[float, float, float]]:
    """The convex hull of the points' first two coordinates, counter-clockwise (Andrew's monotone
    chain); collinear and repeated points dropped, the third coordinate carried along."""
    pts = sorted(points)
    if len(pts) <= 2:
        return pts

    def turn(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower: list = []
    for p in pts:
        while len(lower) >= 2 and turn(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    upper: list = []
    for p in reversed(pts):
        while len(upper) >= 2 and turn(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def _segment_distance(c, p, q) -> float:
    ex, ey = q[0] - p[0], q[1] - p[1]
    length2 = ex * ex + ey * ey
    w = 0.0 if length2 < 1e-12 else max(0.0, min(1.0, ((c[0] - p[0]) * ex + (c[1] - p[1]) * ey) / length2))
    return math.hypot(c[0] - p[0] - w * ex, c[1] - p[1] - w * ey)
