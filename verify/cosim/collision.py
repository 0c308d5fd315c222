"""The body against the terrain: any contact of a frame or the carriage with the ground or a rock.

The frames and the carriage collide as the boxes ``plant.robot`` draws (the
legs' feet are the only parts meant to touch). A rock taller than the body's
clearance standing between the feet, a frame lowered onto a ridge, a body
that sags onto the slope when the legs give: each is one ``body-collision``
finding per link and episode, with when it began, how long it lasted, the
largest normal force and where the contact was. There is no grace: a walking
robot's frame never rests on the ground.
"""

from __future__ import annotations

from ...plant.physical import Truth
from .findings import Finding

__all__ = ["BodyCollisionMonitor"]


class BodyCollisionMonitor:
    def __init__(self) -> None:
        self.open: dict[str, Finding] = {}
        self.findings: list[Finding] = []

    def update(self, now: float, s: Truth) -> None:
        for link, (force, at) in s.body_contacts.items():
            finding = self.open.get(link)
            if finding is None:
                finding = Finding("body-collision", now, f"the {link.replace('_', ' ')} touched the terrain or a "
                                                         f"rock at ({at[0]:.2f}, {at[1]:.2f}, {at[2]:.2f}) m",
                                  {"link": link, "max_force_n": 0.0, "at": [round(v, 3) for v in at],
                                   "lasted_s": None})
                self.open[link] = finding
                self.findings.append(finding)
            finding.details["max_force_n"] = round(max(finding.details["max_force_n"], force), 1)
            finding.details["lasted_s"] = round(now - finding.t, 3)
        for link in [link for link in self.open if link not in s.body_contacts]:
            del self.open[link]

    def finish(self, now: float) -> None:
        for finding in self.open.values():
            finding.details["lasted_s"] = round(now - finding.t, 3)
        self.open.clear()
