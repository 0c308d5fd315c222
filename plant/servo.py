"""Trapezoidal velocity profiles: how a leg servo moves to a new position.

The paper's servo loops "generate trapezoidal velocity profiles from leg
encoder values ... to produce smooth motion" (§2.2). A profile accelerates at a
fixed rate to the commanded speed, cruises, and decelerates so it arrives at
rest; a short move is a triangle. The pybullet framewalker advances one profile
per leg every physics step and hands its set-point to the joint's position
controller, so the joint follows the profile rather than jumping at its limit.
"""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass
class TrapezoidalProfile:
    position: float
    velocity: float = 0.0

    def at_rest_on(self, goal: float) -> bool:
        return self.velocity == 0.0 and self.position == goal

    def advance(self, goal: float, speed: float, accel: float, dt: float) -> float:
        """Move the set-point one step towards ``goal``; returns the new set-point."""
        error = goal - self.position
        if abs(error) < 1e-9 and abs(self.velocity) < accel * dt:
            self.position, self.velocity = goal, 0.0
            return goal
        direction = 1.0 if error > 0 else -1.0
        # the speed from which decelerating at ``accel`` stops exactly on the goal
        stopping = math.sqrt(2 * accel * abs(error))
        wanted = direction * min(speed, stopping)
        change = max(-accel * dt, min(accel * dt, wanted - self.velocity))
        self.velocity += change
        step = self.velocity * dt
        if (goal - (self.position + step)) * direction < 0:   # would pass the goal: arrive instead
            self.position, self.velocity = goal, 0.0
        else:
            self.position += step
        return self.position
