"""The robot being put down: monitored like the walk, because a slide or a collision before t = 0 is
one the walk's metrics would never show.

``CoSimulation.stand`` lowers every hanging leg until it carries load and then
lets the robot settle for a second. Over those ticks this keeps the body's
contacts (a ``body-collision`` finding, timed before the walk) and the slide
of the feet carrying load (the same measure the walk uses); a slide of more
than ``SETTLE_SLIDE_M`` while the robot is put down is a ``settling-slide``
finding. Times are negative: seconds before the walk begins.
"""

from __future__ import annotations

import math

from ...plant.physical import Truth
from .collision import BodyCollisionMonitor
from .findings import Finding
from .truth import held_slide

__all__ = ["SETTLE_SLIDE_M", "SettlingMonitor"]

SETTLE_SLIDE_M = 0.05
CARRY_N = 200.0     # feet carrying this are the ones whose sliding is the robot's


class SettlingMonitor:
    def __init__(self, dt: float) -> None:
        self.dt = dt
        self.ticks = 0
        self.collisions = BodyCollisionMonitor()
        self.slide = [0.0, 0.0]           # x, y of the feet carrying load, accumulated
        self._previous: Truth | None = None

    def update(self, s: Truth) -> None:
        self.collisions.update(self.ticks * self.dt, s)
        before, self._previous = self._previous, s
        self.ticks += 1
        if before is None:
            return
        across, along = held_slide(before, s, CARRY_N)
        self.slide[0] += across
        self.slide[1] += along

    def findings(self) -> list[Finding]:
        """The settling's findings, their times moved to before the walk (t < 0)."""
        total = self.ticks * self.dt
        self.collisions.finish(total)
        out = []
        for f in self.collisions.findings:
            f.t -= total
            f.details["while"] = "settling"
            out.append(f)
        slid = math.hypot(*self.slide)
        if slid > SETTLE_SLIDE_M:
            out.append(Finding("settling-slide", -total,
                               f"the feet carrying load slid {slid:.3f} m while the robot was put down "
                               f"({self.slide[0]:+.3f} m across, {self.slide[1]:+.3f} m along the path), over "
                               f"{total:.1f} s before the walk", {"slide_m": round(slid, 3)}))
        return out

    def as_dict(self) -> dict:
        return {"seconds": round(self.ticks * self.dt, 3), "slide_m": round(math.hypot(*self.slide), 4)}
