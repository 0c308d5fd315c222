"""The posture behaviors' continuous side in co-simulation: what they sense and how legs move.

The compiled network decides *when* roll, pitch and clearance act (its three
posture machines command the leg servos while their error is sensed and they
are exhibited); this module supplies the two continuous halves the discrete
model abstracts to one bit each:

* **sensing** — roll from the inclinometer (gravity-relative, paper §3.3),
  pitch relative to the terrain from a least-squares plane through the
  supporting feet as the leg encoders place them ("by fitting a plane to the
  position of all the supporting legs"), clearance as the mean extension of
  the legs in contact. Each becomes the error bit of the abstract plant with
  the behavior's own tolerance, with hysteresis: an error is raised beyond the
  tolerance and cleared once within a quarter of it, so a correction runs to
  completion instead of chattering at the threshold.
* **action** — a commanded correction moves every commanded leg at a rate
  proportional to its lever arm (roll: across, pitch: along the body) or
  uniformly (clearance), so the whole error would be removed in ``TIME_CONSTANT``
  seconds, limited to ``MAX_RATE``. Pitch corrections in one step are capped
  at the pitch behavior's ``max_correction`` (the paper: more than 20° in a
  step is harmful and was divided over two steps, §4.2).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

TIME_CONSTANT = 1.5   # s in which a correction would remove its whole error
MAX_RATE = 0.05       # m/s, the fastest a posture correction moves a leg


def plane_slopes(points: list[tuple[float, float, float]]) -> tuple[float, float] | None:
    """dz/dx and dz/dy of the least-squares plane z = a + b·x + c·y through ``points``; None when
    they do not span a plane. One pass of sums (it runs twice every sensing tick)."""
    n = len(points)
    if n < 3:
        return None
    sx = sy = sz = sxx = syy = sxy = sxz = syz = 0.0
    for x, y, z in points:
        sx += x
        sy += y
        sz += z
        sxx += x * x
        syy += y * y
        sxy += x * y
        sxz += x * z
        syz += y * z
    # centred sums
    cxx, cyy, cxy = sxx - sx * sx / n, syy - sy * sy / n, sxy - sx * sy / n
    cxz, cyz = sxz - sx * sz / n, syz - sy * sz / n
    det = cxx * cyy - cxy * cxy
    if det <= 1e-9 * max(1e-12, cxx * cyy):
        return None
    return (cxz * cyy - cyz * cxy) / det, (cyz * cxx - cxz * cxy) / det


@dataclass
class PostureSettings:
    roll_target_deg: float = 0.0
    roll_tolerance_deg: float = 2.0
    pitch_tolerance_deg: float = 2.0
    max_pitch_correction_deg: float = 20.0
    clearance_min_m: float = 0.5
    clearance_max_m: float = 1.2


@dataclass
class PostureEstimate:
    roll_error_deg: float = 0.0       # inclinometer roll minus the roll behavior's target
    pitch_error_deg: float | None = None   # body pitch relative to the plane of the supporting feet
    clearance_m: float | None = None  # mean extension of the legs in contact


class PostureSensing:
    """Estimates and hysteretic error bits, one instance per run."""

    def __init__(self, settings: PostureSettings) -> None:
        self.s = settings
        self.bits = {"roll_error": 0, "pitch_error": 0, "clearance_error": 0}
        self.estimate = PostureEstimate()

    def update(self, roll_deg: float, feet: dict[int, tuple[float, float, float]],
               extensions: dict[int, float], loaded: list[int]) -> dict[str, int]:
        s = self.s
        fit = plane_slopes([feet[leg] for leg in loaded])
        # feet further forward sitting lower in the body frame mean the nose is up relative to the ground
        pitch = -math.degrees(math.atan(fit[1])) if fit else None
        clearance = sum(extensions[leg] for leg in loaded) / len(loaded) if loaded else None
        self.estimate = PostureEstimate(roll_deg - s.roll_target_deg, pitch, clearance)
        self.bits["roll_error"] = _hysteresis(self.bits["roll_error"], abs(self.estimate.roll_error_deg),
                                              s.roll_tolerance_deg)
        if pitch is not None:
            self.bits["pitch_error"] = _hysteresis(self.bits["pitch_error"], abs(pitch), s.pitch_tolerance_deg)
        if clearance is not None:
            middle, half = (s.clearance_min_m + s.clearance_max_m) / 2, (s.clearance_max_m - s.clearance_min_m) / 2
            self.bits["clearance_error"] = _hysteresis(self.bits["clearance_error"], abs(clearance - middle), half)
        return dict(self.bits)

    def rates(self, command: str, feet: dict[int, tuple[float, float, float]]) -> dict[int, float]:
        """Joint velocity (m/s, + raises a foot towards the frame) per leg for one active correction."""
        e = self.estimate
        if command == "roll":
            # the +X side is up: retract its legs and extend the others'
            slope = math.tan(math.radians(e.roll_error_deg))
            raw = {leg: p[0] * slope / TIME_CONSTANT for leg, p in feet.items()}
        elif command == "pitch" and e.pitch_error_deg is not None:
            slope = math.tan(math.radians(e.pitch_error_deg))
            raw = {leg: p[1] * slope / TIME_CONSTANT for leg, p in feet.items()}
        elif command == "clearance" and e.clearance_m is not None:
            middle = (self.s.clearance_min_m + self.s.clearance_max_m) / 2
            raw = {leg: (e.clearance_m - middle) / TIME_CONSTANT for leg in feet}
        else:
            return {}
        return {leg: max(-MAX_RATE, min(MAX_RATE, v)) for leg, v in raw.items()}


def _hysteresis(bit: int, magnitude: float, tolerance: float) -> int:
    if magnitude > tolerance:
        return 1
    if magnitude < tolerance / 4:
        return 0
    return bit
