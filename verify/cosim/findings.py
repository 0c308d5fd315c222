"""A finding: something the physics did that the controller's design does not allow.

Every ground-truth monitor that can fail a run (an actuator that does not do
what it was told, the body touching rock, a foot held against an obstacle the
reflex does not answer, a drive resuming before the foot is clear, a slide
while the robot settles, a fault's consequence) reports one typed record, so
the run's JSON, its text, the regression record and the exit code all read the
same list.
"""

from __future__ import annotations

from dataclasses import dataclass, field

__all__ = ["Finding", "KINDS"]

# every kind a monitor reports: what it means, and whether it fails the run (docs/cosim.md has the
# rules and numbers). A drive resuming before the foot is over the obstacle is reported but does not
# fail a run by itself: the paper's reflex lets skimming feet bump again ("feet could skim the ground
# ... raising up if they bumped", §4.1); when the repeats do not raise the foot it is bump-unanswered.
KINDS: dict[str, tuple[str, bool]] = {
    "leg-stuck": ("a leg commanded to move that does not", True),
    "drive-stuck": ("the drive commanded to run that does not", True),
    "turn-stuck": ("the turn drive commanded to turn that does not", True),
    "body-collision": ("a frame or the carriage touched terrain or a rock", True),
    "bump-unanswered": ("a foot held against an obstacle longer than the bump reflex's bound without rising", True),
    "resumed-before-clear": ("the drive restarted after a bump while the foot was still below the obstacle's top",
                             False),
    "settling-slide": ("the robot slid while it was put down, before the walk began", True),
    "fault-slide": ("after a fault the supporting feet slid", True),
}


@dataclass
class Finding:
    kind: str
    t: float                      # s from the walk's start (negative: while settling)
    words: str
    details: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ValueError(f"unknown finding kind {self.kind!r}; known: {', '.join(KINDS)}")

    @property
    def fails(self) -> bool:
        """Whether this finding fails the run (exit 1) or is reported beside a passing one."""
        return KINDS[self.kind][1]

    def as_dict(self) -> dict:
        return {"kind": self.kind, "t": round(self.t, 3), "fails": self.fails, "words": self.words, **self.details}

    def __str__(self) -> str:
        lasted = self.details.get("lasted_s")
        return f"{self.kind} at {self.t:.2f} s: {self.words}" + (f" (lasted {lasted:g} s)" if lasted else "")
