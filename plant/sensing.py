"""The sensing map: what the physical sensors amount to in the abstract plant's variables.

The checker proves the wiring against the abstract framewalker
(``plant.framewalker``), whose legs have a level ``h`` (0 at the terrain, 1
clear, 2 high), a ``gap`` (the ground gone from under a foot at level 0) and a
``bump`` bit. In co-simulation the same variables are written from the physics,
so the map must say *the same thing the abstract plant would*: if it reads a
foot as raised while it still rests on the ground, the controller drives the
frame with a foot dragging and the proof says nothing about that run.

Six rules make the map faithful (docs/cosim.md has the whole table):

* **A leg's phase comes from its commands, not from its load.** A leg is
  *supporting* until it is commanded up; then *rising* until its foot is
  ``raised_clearance`` above the terrain, *raised* from then on, *lowering*
  once it is commanded down, and supporting again only when it carries load
  while lowering. A compliant foot that still carries load just after a raise
  starts is a rising foot, never a slipped supporting one.
* **A frame being raised sheds its load by itself.** While some legs of a
  frame rise, its legs still down hand their load to the other frame; such a
  foot still on the ground (under ``raised_clearance``) reads as the abstract
  plant's leg down and waiting for its own raise, not as a slip (read as a
  slip, the controller would believe it already off the ground, never raise
  it, and drag it along with the frame).
* **Raised means clear of the terrain.** A rising foot reads as the abstract
  plant's leg whose raise has not finished (level 0, no gap: still in
  contact) until it is ``raised_clearance`` above the ground, so raise_legs
  cannot start the frame while a foot hangs a centimetre over the ground.
* **Contact is a bump once the foot is off the ground.** A raised or
  lowering foot (or a rising one already ``raised_clearance`` up) whose
  lateral force exceeds the bump threshold while it carries less than the
  contact load, or a raised foot whose vertical load exceeds ``touch_force``
  (the paper's free foot reacts to "either vertical or horizontal terrain
  contact"), reads as a skimming leg that met terrain (level 1, bumped) at
  the tick it is sensed. A lowering foot's vertical load is its landing. A
  rising foot still leaving the ground drags on it sideways; that is the
  raise under way, not a bump.
* **Loaded means the network's loaded.** A supporting foot is loaded while
  it carries more than ``contact_force`` (contact foot's own parameter, the
  threshold the frame-safety property is stated against) and has lost its
  load below it. A foot shedding load to its neighbours on a cross-slope
  therefore reads as slipped and is lowered, as the paper's contact foot
  lowers a foot that has lost its support; docs/cosim.md's cross-slope table
  shows where that reflex, not the map, tips the robot.
* **A bump lasts until the raise that answers it is done.** As the abstract
  plant's raise clears ``bump`` only when it completes, a bumped foot reads
  bumped until the master reports its raise done (``raise_done``), so the
  frame stays stopped while the foot rises instead of resuming the moment
  the pressure on it eases.

A supporting foot that has lost its load slipped (``gap`` 1) or, hanging more
than 1.5 lift heights, had the ground crumble under it (``gap`` 2), as the
abstract plant's slip and crumble faults say.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["LegPhase", "LegReading", "SensingMap", "SensingThresholds", "stroke_position"]

SUPPORTING, RISING, RAISED, LOWERING = "supporting", "rising", "raised", "lowering"
LegPhase = str


@dataclass(frozen=True)
class SensingThresholds:
    """The numbers the map compares readings with (N and m); the behaviors' parameters give most."""

    contact_force: float = 200.0    # contact_foot's contact_force: a foot above this load is loaded
    bump_force: float = 4.4         # free_foot's bump_force: lateral load that is a bump
    lift: float = 0.15              # free_foot's lift_height
    raised_clearance: float = 0.05  # a rising foot is raised once this far above the terrain
    touch_force: float = 50.0       # vertical load that is terrain contact (free_foot's contact_force; 5 σ of the load cell)
    high_factor: float = 1.5        # above this many lift heights a raised foot is high (level 2)


@dataclass(frozen=True)
class LegReading:
    """One leg's abstract variables: level, gap and bump, as the compiled system names them."""

    h: int
    gap: int
    bump: int

    @property
    def loaded(self) -> bool:
        return self.h == 0 and self.gap == 0

    @property
    def contact(self) -> bool:
        return self.loaded or self.bump == 1


class SensingMap:
    """Per leg, the phase its commands put it in, and the abstract reading of its sensors.

    ``frames`` (lists of legs) tells which legs share a frame: while some of a
    frame's legs rise, the ones still supporting shed their load to the other
    frame (the raise itself moves the weight), which is not a slip.
    """

    def __init__(self, legs: list[int], thresholds: SensingThresholds,
                 frames: list[list[int]] | None = None) -> None:
        self.t = thresholds
        self.phase: dict[int, LegPhase] = {leg: SUPPORTING for leg in legs}
        self.latched: set[int] = set()     # legs read bumped until the raise that answers it is done
        groups = frames if frames is not None else [[leg] for leg in legs]
        self.mates: dict[int, list[int]] = {leg: [m for m in group if m != leg] for group in groups for leg in group}

    def commanded(self, leg: int, up: bool, down: bool) -> None:
        """The servo command the leg got this tick (after the abstract plant's rule that up and
        down at once move nothing)."""
        phase = self.phase[leg]
        if up and not down and phase in (SUPPORTING, LOWERING):
            self.phase[leg] = RISING
        elif down and not up and phase in (RISING, RAISED):
            self.phase[leg] = LOWERING
            self.latched.discard(leg)      # the abstract plant's lower clears the bump as well

    def raise_done(self, leg: int) -> None:
        """The leg's raise reached its target: a bump it answered is over (the abstract plant's raise
        clears ``bump`` as it completes; until then the leg reads bumped, so the frame stays stopped
        while the foot rises instead of resuming the moment the pressure on it eases)."""
        self.latched.discard(leg)

    def recovering(self, leg: int) -> bool:
        return self.phase[leg] != SUPPORTING

    def read(self, leg: int, load: float, lateral: float, foot_height: float) -> LegReading:
        t, phase = self.t, self.phase[leg]
        loaded = load > t.contact_force
        if phase == SUPPORTING:
            if loaded:
                return LegReading(0, 0, 0)
            if foot_height < t.raised_clearance and any(self.phase[m] in (RISING, RAISED)
                                                        for m in self.mates.get(leg, ())):
                # its frame is being raised and the foot is still on the ground: a leg down
                # waiting for its own raise, as the abstract plant has it, not a slip
                return LegReading(0, 0, 0)
            # the ground went from under a foot that was not raised: slip, or crumble when deep
            return LegReading(0, 1 if foot_height < t.high_factor * t.lift else 2, 0)
        if loaded:
            if phase == LOWERING:
                self.phase[leg] = SUPPORTING
            return LegReading(0, 0, 0)
        if phase == RISING:
            if foot_height < t.raised_clearance:
                return LegReading(0, 0, 0)       # the raise has not cleared the terrain yet
            self.phase[leg] = RAISED
        if lateral > t.bump_force or (phase == RAISED and load > t.touch_force) or leg in self.latched:
            self.latched.add(leg)
            return LegReading(1, 0, 1)
        return LegReading(2 if foot_height >= t.high_factor * t.lift else 1, 0, 0)


def stroke_position(stroke: float, half_step: float, steps: int, tolerance: float = 0.002) -> int:
    """The drive's position in the abstract ``0..S``: the ends exactly at ±half a stroke, the
    interior spread over ``1..S-1`` so that an end is only read when it is reached."""
    if stroke >= half_step - tolerance:
        return steps
    if stroke <= -half_step + tolerance:
        return 0
    return min(steps - 1, max(1, 1 + int((stroke + half_step) / (2 * half_step) * (steps - 1))))
