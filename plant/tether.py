"""The tether: an elastic line from an anchor at the top of the slope, paid out by a winch.

The paper's tether is mounted on the inner frame and "spools in relation to
tension and inclination to counteract the downslope component of gravity"
(§2.1). A constant force equal to that component would make every descent the
same whatever its slope, and would leave an ascent with nothing holding the
robot. So the line is modelled as what it is:

* it runs straight from the inner frame to an **anchor** up the slope, behind
  the robot on a descent and ahead of it on an ascent, and pulls along that
  line;
* it is **elastic**: the tension is the line's stiffness times how far the
  distance to the anchor exceeds the paid-out length (a slack line pulls
  nothing);
* the **winch** pays out or reels in at a limited speed to bring the tension to
  its set-point, ``share`` of the downslope component of the robot's weight at
  the inclination the robot itself senses (its pitch towards the anchor),
  updated ten times a second.

So the tension lags the robot's motion, rises while the body advances away
from the anchor faster than the winch pays out, and grows with the slope; the
share the feet carry is what remains. The numbers are assumptions (the paper
gives none) and are listed in docs/cosim.md.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

__all__ = ["Tether", "TetherParameters"]


@dataclass(frozen=True)
class TetherParameters:
    share: float = 0.9              # of the downslope weight the tension set-point carries
    stiffness: float = 2.0e4        # N/m: the line's elasticity over its paid-out length
    winch_speed: float = 0.05       # m/s: the fastest the winch pays out or reels in
    gain: float = 2.0e-4            # m/s of winch speed per newton of tension error
    anchor_distance: float = 25.0   # m from the start to the anchor, along the path


class Tether:
    """The line's state (paid-out length and set-point) and the force it exerts now."""

    def __init__(self, anchor: tuple[float, float, float], attach: tuple[float, float, float], weight_n: float,
                 ahead: bool, parameters: TetherParameters = TetherParameters()) -> None:
        self.p, self.anchor, self.weight, self.ahead = parameters, anchor, weight_n, ahead
        self.setpoint = 0.0
        self.tension = 0.0
        self.length = _distance(anchor, attach)
        self.max_tension = 0.0

    def set_inclination(self, pitch_deg: float) -> None:
        """The winch's set-point from the robot's sensed pitch: positive pitch is nose up, so the
        slope rises towards an anchor ahead by +pitch and towards one behind by -pitch."""
        rise = pitch_deg if self.ahead else -pitch_deg
        self.setpoint = self.p.share * self.weight * math.sin(math.radians(max(0.0, rise)))

    def pretension(self, attach: tuple[float, float, float]) -> None:
        """Pay out exactly so the line holds its set-point (the robot is put down on a taut line)."""
        self.length = _distance(self.anchor, attach) - self.setpoint / self.p.stiffness

    def force(self, attach: tuple[float, float, float], dt: float) -> tuple[float, float, float]:
        """The pull on the attachment point now, and the winch's move over ``dt``."""
        d = _distance(self.anchor, attach)
        self.tension = self.p.stiffness * max(0.0, d - self.length)
        self.max_tension = max(self.max_tension, self.tension)
        rate = max(-self.p.winch_speed, min(self.p.winch_speed, self.p.gain * (self.tension - self.setpoint)))
        self.length += rate * dt
        if d < 1e-9 or not self.tension:
            return (0.0, 0.0, 0.0)
        return tuple(self.tension * (a - b) / d for a, b in zip(self.anchor, attach))


def _distance(a, b) -> float:
    return math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)))
