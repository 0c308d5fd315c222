"""Tipping over, from the support geometry: the margin now, the margin the next raise leaves, the warning.

Dante II is statically stable: it stands while the centre of mass, seen along
the net of gravity and the tether's pull, lies inside the polygon of the feet
that carry its weight. This module measures that and nothing else (no
sensing map, no behavior state):

* **the margin now** (``margin_m``): how far the centre of mass is inside the
  convex hull of the contact points of the feet carrying more than
  ``carry_n`` on average over the last ``average_s`` (negative: outside), and the smallest rotation about a hull
  edge that would bring it over (degrees);
* **the margin the next raise leaves** (``next_m``): the walk alternates
  frames, so the frame that landed last carries the robot alone at the next
  raise (a frame has landed when all its feet carry load after none did);
  while it stands on all its feet its own polygon's margin is the margin the
  robot will have then. Before any frame has landed there is no
  prediction (the first raise can be either frame's);
* **the warning**: either margin below ``warn_m`` continuously for
  ``warn_hold_s``, from the start of that stretch. It needs no hysteresis: the
  hold is the only filter, and the warning is the first such stretch;
* **the tip**: the margin now below zero for ``tip_hold_s``, from the moment
  it went below. The lead time runs from the start of the warning stretch in
  force at the tip (an earlier warning the robot came out of is reported as
  the first warning, not as this tip's lead).

docs/cosim.md states the numbers and the cross-slope table they give.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

from ...plant.physical import Truth

__all__ = ["TipMonitor", "TipRule", "tip_margin"]


@dataclass(frozen=True)
class TipRule:
    carry_n: float = 50.0       # a foot carrying more than this (averaged over average_s) is part of the support
    average_s: float = 0.1
    warn_m: float = 0.10        # margin (now, or after the next raise) under this ...
    warn_hold_s: float = 0.5    # ... this long: the warning
    tip_hold_s: float = 0.5     # the centre of mass outside the support this long: tipped


class TipMonitor:
    def __init__(self, frames: dict[str, list[int]], rule: TipRule = TipRule(), dt: float = 1.0 / 120.0) -> None:
        self.frames, self.rule, self.dt = frames, rule, dt
        self.window = max(1, round(rule.average_s / dt))
        self.loads: deque[tuple[float, ...]] = deque()     # each tick's loads, in ``legs`` order
        self.legs = sorted(leg for legs in frames.values() for leg in legs)
        self.was_off: dict[str, bool] = {f: False for f in frames}
        self.next_carrier: str | None = None
        self.min_m, self.min_deg, self.min_at = math.inf, 90.0, None
        self.min_next_m: float | None = None
        self.below_since: float | None = None
        self.warned_at: float | None = None
        self.warning: str | None = None
        self.outside_since: float | None = None
        self.tipped_at: float | None = None
        self.tipped: str | None = None
        self.stretch_at_tip: float | None = None
        self.below_s = 0.0

    def _carrying(self, s: Truth) -> list[int]:
        """The feet in contact whose load, averaged over the last ``average_s``, exceeds ``carry_n``:
        compliant feet pushing against each other can trade their load from one physics step to the
        next, and a polygon rebuilt each step from that chatter would never hold still."""
        history, legs = self.loads, self.legs
        load = s.load
        history.append(tuple(load[leg] for leg in legs))
        if len(history) > self.window:
            history.popleft()
        n, carry = len(history), self.rule.carry_n
        # each column summed in time order, as a sum over the window would be: the same floats
        mean = {leg: sum(column) / n for leg, column in zip(legs, zip(*history))}
        return [leg for leg in sorted(s.contacts) if mean[leg] > carry]

    def update(self, now: float, s: Truth, weight: float) -> None:
        r = self.rule
        carrying = self._carrying(s)
        force = (s.pull[0], s.pull[1], s.pull[2] - weight)
        margin_m, margin_deg = tip_margin(s.com, [s.contacts[leg] for leg in carrying], force)
        if margin_m < self.min_m:
            self.min_m, self.min_deg, self.min_at = margin_m, margin_deg, now
        for f, legs in self.frames.items():
            off = not any(leg in carrying for leg in legs)      # raised: none of its feet carries
            if self.was_off[f] and all(leg in carrying for leg in legs):
                self.next_carrier, self.was_off[f] = f, False       # it landed: it carries at the next raise
            elif off:
                self.was_off[f] = True
        next_m = None
        legs = self.frames.get(self.next_carrier, ())
        if legs and all(leg in carrying for leg in legs) and len(legs) < len(carrying):
            next_m = tip_margin(s.com, [s.contacts[leg] for leg in legs], force)[0]
            self.min_next_m = next_m if self.min_next_m is None else min(self.min_next_m, next_m)
        low = min(margin_m, next_m if next_m is not None else math.inf)
        if low < r.warn_m:
            self.below_s += self.dt
            if self.below_since is None:
                self.below_since = now
            if self.warned_at is None and now - self.below_since >= r.warn_hold_s - 1e-9:
                self.warned_at = self.below_since
                which = (f"the {self.next_carrier} frame alone, which carries the robot at the next raise, would "
                         f"hold it {next_m:+.3f} m inside its feet" if next_m is not None and next_m <= margin_m
                         else f"the centre of mass is {margin_m:+.3f} m inside the feet carrying load")
                self.warning = f"tip-over warning from {self.below_since:.2f} s: {which} (under {r.warn_m:g} m)"
        else:
            self.below_since = None
        if margin_m < 0:
            if self.outside_since is None:
                self.outside_since = now
            if self.tipped_at is None and now - self.outside_since >= r.tip_hold_s - 1e-9:
                self.tipped_at = self.outside_since
                self.stretch_at_tip = self.below_since      # the warning stretch in force when it went over
                loaded = ", ".join(str(leg) for leg in carrying)
                self.tipped = (f"tipped over at {self.tipped_at:.1f} s: the centre of mass left the polygon of the "
                               f"feet carrying load (legs {loaded}; {margin_m:+.2f} m, {margin_deg:.1f}°)"
                               + self.lead_words(self.tipped_at))
        else:
            self.outside_since = None

    def lead_words(self, tip_s: float) -> str:
        start = self.below_since if self.stretch_at_tip is None else self.stretch_at_tip
        if self.warned_at is None or start is None:
            return "; no warning before it"
        first = f" (first warning at {self.warned_at:.1f} s)" if self.warned_at < start - 1e-9 else ""
        return f"; the warning in force from {start:.1f} s, {tip_s - start:.1f} s before{first}"

    def lead_s(self) -> float | None:
        """From the start of the warning stretch in force at the tip to the tip: the warning of *this*
        tip, not of an earlier stretch the robot came out of."""
        if self.tipped_at is None or self.stretch_at_tip is None or self.warned_at is None:
            return None
        return self.tipped_at - self.stretch_at_tip

    def as_dict(self) -> dict:
        seen = self.min_at is not None
        return {"tip_margin_min_m": round(self.min_m, 3) if seen else None,
                "tip_margin_min_deg": round(self.min_deg, 2) if seen else None,
                "tip_margin_min_at_s": round(self.min_at, 3) if seen else None,
                "tip_margin_next_raise_min_m": round(self.min_next_m, 3) if self.min_next_m is not None else None,
                "tip_warning_s": round(self.warned_at, 3) if self.warned_at is not None else None,
                "tip_warning": self.warning,
                "tip_lead_s": round(self.lead_s(), 3) if self.lead_s() is not None else None,
                "below_warning_s": round(self.below_s, 3)}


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
