"""Bumps judged from the physics: a moving frame's foot meeting terrain, and how the reflex answered.

A *tap* is a foot of the frame off the ground touching terrain or a rock while
the frame moves. The reflex (the paper's free foot, §3) answers it twice over:
the frame stops, and the leg rises until the foot is over the obstacle. Both
are timed from the first contact:

* ``reaction_s``: until the drive stopped;
* ``clear_s``: until the bottom of the foot was above the top of what it
  touched (a rock's highest point, or the highest terrain in the foot's way,
  0.3 m ahead of the contact; ``plant.physical.obstacle_top``).

Two findings come from them:

* **resumed-before-clear**: the drive started again while the foot was still
  below the obstacle's top (the frame then pushes the foot into it again).
  Reported, one per leg and obstacle with its count of restarts; it does not
  fail a run by itself (``findings.KINDS``);
* **bump-unanswered**: a foot held against one obstacle longer than the
  reflex's bound without rising by half a lift height. Taps of one leg with
  less than ``same_obstacle_m`` of drive travel between them are one obstacle
  (a foot at a wall taps it each time the drive restarts); the reflex answered
  a tap if the foot rose by half a lift before the next one, and a single
  contact that lasts longer than the bound with the foot not rising half a
  lift over the last bound is unanswered too (a leg that rose to its limit
  and stays pressed on the wall). The bound is the time the reflex's raise takes (lift height
  over raise speed, plus reaching that speed) and ``grace_s``.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field

from ...plant.physical import Truth
from .findings import Finding

__all__ = ["BumpMonitor", "Contact"]

WATCH_S = 60.0          # how long after a tap its clearing and the drive's restart are watched
GROUP_GAP_S = 2.0       # taps of one leg closer than this are reported as one bump


@dataclass
class Contact:
    """One tap: when, which leg, the obstacle's top, and how the reflex answered it."""

    t: float
    leg: int
    top: float | None
    stroke: float
    foot_z: float                    # the foot's bottom (world z) at the tap
    stopped_after: float | None = None
    lasted: float | None = None
    cleared_after: float | None = None
    resumed_after: float | None = None
    below_top_m: float | None = None     # how far under the top the foot was when the drive resumed
    heights: deque = field(default_factory=deque)   # (time, foot bottom) over the last bound, while touching


class BumpMonitor:
    def __init__(self, foot_radius: float, lift_m: float, bound_s: float,
                 same_obstacle_m: float = 0.05, top_of=lambda leg: None) -> None:
        self.radius, self.lift, self.bound = foot_radius, lift_m, bound_s
        self.same_obstacle_m = same_obstacle_m
        self.top_of = top_of
        self.contacts: list[Contact] = []
        self.open: dict[int, Contact] = {}       # leg -> its tap still touching
        self.watched: list[Contact] = []         # taps whose clearing or restart is still to come
        self.last: dict[int, Contact] = {}       # leg -> its latest tap
        self.group_start: dict[int, Contact] = {}  # leg -> the first tap of its current obstacle
        self.unanswered: dict[int, Finding] = {}  # leg -> the finding of its current obstacle
        self.early: dict[int, Finding] = {}      # leg -> its resumed-before-clear finding
        self.findings: list[Finding] = []

    def update(self, now: float, s: Truth, moving: bool, recovering: list[int], touching: dict[int, bool]) -> None:
        stroke = s.joints["stroke"][0] if "stroke" in s.joints else 0.0
        for leg, contact in list(self.open.items()):
            if contact.stopped_after is None and not moving:
                contact.stopped_after = now - contact.t
            if not touching[leg] or leg not in recovering:
                contact.lasted = now - contact.t
                del self.open[leg]
                continue
            # the foot's height over the last bound: pressed on the obstacle that long without rising
            # half a lift is unanswered, however far it rose before (a leg that reached its limit)
            heights = contact.heights
            heights.append((now, self._bottom(s, leg)))
            while len(heights) > 1 and heights[1][0] <= now - self.bound:
                heights.popleft()
            if now - contact.t > self.bound and heights[-1][1] - heights[0][1] < self.lift / 2:
                self._unanswered(now, leg, contact, "pressed on it")
        for contact in list(self.watched):
            self._watch(now, s, contact, moving, recovering)
        for leg in recovering:
            if touching[leg] and moving and leg not in self.open:
                self._tap(now, s, leg, stroke)

    def _bottom(self, s: Truth, leg: int) -> float:
        return s.feet[leg][2] - self.radius

    def _tap(self, now: float, s: Truth, leg: int, stroke: float) -> None:
        contact = Contact(now, leg, self.top_of(leg), stroke, self._bottom(s, leg))
        self.contacts.append(contact)
        self.open[leg] = contact
        self.watched.append(contact)
        previous = self.last.get(leg)
        self.last[leg] = contact
        if previous is None or abs(stroke - previous.stroke) >= self.same_obstacle_m:
            self.group_start[leg] = contact          # a new obstacle
            self.unanswered.pop(leg, None)
            return
        first = self.group_start.setdefault(leg, previous)
        if contact.foot_z - previous.foot_z < self.lift / 2 and now - first.t > self.bound:
            self._unanswered(now, leg, first, "met it again")

    def _unanswered(self, now: float, leg: int, first: Contact, how: str) -> None:
        finding = self.unanswered.get(leg)
        if finding is None:
            taps = sum(1 for c in self.contacts if c.leg == leg and c.t >= first.t)
            finding = Finding("bump-unanswered", first.t,
                              f"leg {leg}'s foot {how} without rising by half a lift ({self.lift / 2:.3f} m) "
                              f"for longer than the reflex's bound of {self.bound:.1f} s", {"leg": leg})
            finding.details.update(taps=taps, lasted_s=None)
            self.unanswered[leg] = finding
            self.findings.append(finding)
        finding.details["lasted_s"] = round(now - first.t, 3)
        finding.details["taps"] = sum(1 for c in self.contacts if c.leg == leg and c.t >= first.t)

    def _watch(self, now: float, s: Truth, c: Contact, moving: bool, recovering: list[int]) -> None:
        bottom = self._bottom(s, c.leg)
        if c.cleared_after is None and c.top is not None and bottom > c.top:
            c.cleared_after = now - c.t
        if c.stopped_after is not None and c.resumed_after is None and moving and now - c.t > c.stopped_after:
            c.resumed_after = now - c.t
            if c.cleared_after is None and c.top is not None and c.leg in recovering:
                c.below_top_m = c.top - bottom
                self._resumed_early(now, c)
        done = c.resumed_after is not None and (c.cleared_after is not None or c.below_top_m is not None)
        if done or now - c.t > WATCH_S or c.leg not in recovering:
            self.watched.remove(c)

    def _resumed_early(self, now: float, c: Contact) -> None:
        """One finding per leg and obstacle (taps of one obstacle are one group), counting restarts."""
        first = self.group_start.get(c.leg, c)
        finding = self.early.get(c.leg)
        if finding is None or finding.details["obstacle_s"] != round(first.t, 3):
            finding = Finding("resumed-before-clear", now,
                              f"the drive restarted {c.resumed_after * 1000:.0f} ms after leg {c.leg}'s foot met an "
                              f"obstacle, with the foot {c.below_top_m:.3f} m below its top",
                              {"leg": c.leg, "obstacle_s": round(first.t, 3), "restarts": 0, "below_top_m": 0.0})
            self.early[c.leg] = finding
            self.findings.append(finding)
        finding.details["restarts"] += 1
        finding.details["below_top_m"] = round(max(finding.details["below_top_m"], c.below_top_m), 3)

    def finish(self, now: float) -> None:
        for contact in self.open.values():
            contact.lasted = now - contact.t
        self.open.clear()

    def bumps(self) -> list[dict]:
        """Taps grouped per leg: taps closer than ``GROUP_GAP_S`` are one bump (the leg hitting the same
        obstacle again as the frame resumes); its reaction and clearing are the slowest of its taps."""
        groups: list[dict] = []
        last: dict[int, dict] = {}
        for c in self.contacts:
            g = last.get(c.leg)
            end = c.t + (c.lasted or 0.0)
            if g is None or c.t - g["_end"] >= GROUP_GAP_S:
                g = {"t": c.t, "leg": c.leg, "reaction_s": None, "clear_s": None, "answered": True,
                     "cleared": True, "taps": 0, "_end": end}
                groups.append(g)
                last[c.leg] = g
            g["taps"] += 1
            g["_end"] = max(g["_end"], end)
            if c.stopped_after is None:
                g["answered"] = False
            else:
                g["reaction_s"] = max(g["reaction_s"] or 0.0, c.stopped_after)
            if c.cleared_after is None:
                g["cleared"] = False
            else:
                g["clear_s"] = max(g["clear_s"] or 0.0, c.cleared_after)
        return [{"t": round(g["t"], 3), "leg": g["leg"],
                 "reaction_s": round(g["reaction_s"], 4) if g["reaction_s"] is not None else None,
                 "clear_s": round(g["clear_s"], 4) if g["clear_s"] is not None and g["cleared"] else None,
                 "contact_s": round(g["_end"] - g["t"], 4), "taps": g["taps"], "answered": g["answered"]}
                for g in groups]
