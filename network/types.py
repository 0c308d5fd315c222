"""Declarations of node types: what a behavior, sensor or actuator of a type may do.

A behavior type declares its *ports* (the signals it gives, with the link kinds
and the signal mode each may carry, and whether it can receive exhibit and
inhibit signals), the sensor types it reads, the actuator types it drives and
its parameters with defaults, units and ranges. Validation checks every link of
a network against these declarations, which is what lets a file of a robot we
have never seen be checked as strictly as the built-in Dante II network.

Types are plain frozen data so they can be declared in a network file, compared
for equality after a round trip and hashed into a network's fingerprint.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from .kinds import LinkKind, NodeKind, SignalMode


# The parts a behavior can play that the controller-level properties ask for (verify/properties/library.py).
# A property finds its behaviors by role, never by type name, so a network's own types are checked
# as strictly as the built-in ones once they say what they are; the physical properties need none.
ROLES: dict[str, str] = {
    "stance-reflex": "keeps one leg's foot on the ground and loaded (Dante II: contact_foot)",
    "step-reflex": "keeps one recovering leg's foot off the terrain; its output 'freeing' is asserted while it "
                   "raises the leg off a contact (Dante II: free_foot)",
    "raise": "lifts one frame's legs, then starts the body motion (Dante II: raise_legs)",
    "frame-drive": "translates the frames relative to each other (Dante II: move_frame)",
    "turn-drive": "turns the frames relative to each other (Dante II: turn_frame)",
    "lower": "places the recovering frame back on the ground (Dante II: lower_legs)",
    "sit": "holds the body still on every foot between steps (Dante II: sit_still)",
}
PER_LEG_ROLES = ("stance-reflex", "step-reflex")


@dataclass(frozen=True)
class Parameter:
    """A tunable sensitivity or action size, with the range a supervisor may set."""

    name: str
    default: float
    unit: str = ""
    minimum: float = -math.inf
    maximum: float = math.inf
    doc: str = ""
    plant: str = ""     # the plant quantity this parameter states (network/plant_facts.py), or ""

    def admits(self, value: float) -> bool:
        return self.minimum <= value <= self.maximum

    def range_text(self) -> str:
        return f"[{self.minimum:g}, {self.maximum:g}]" + (f" {self.unit}" if self.unit else "")


@dataclass(frozen=True)
class OutputPort:
    """A signal a behavior gives: which link kinds may carry it and how it lives in time."""

    name: str
    kinds: tuple[LinkKind, ...]
    mode: SignalMode = SignalMode.LEVEL
    doc: str = ""


@dataclass(frozen=True)
class NodeType:
    """A named type of node; behavior types carry ports, sensors and actuators only a name."""

    name: str
    kind: NodeKind
    doc: str = ""
    layer: str = ""
    outputs: tuple[OutputPort, ...] = ()
    accepts: tuple[LinkKind, ...] = ()
    senses: tuple[str, ...] = ()
    commands: tuple[str, ...] = ()
    parameters: tuple[Parameter, ...] = ()
    per_leg: bool = False
    machine: Any = None  # a behavior machine table, interpreted by the semantics layer
    role: str = ""       # the part it plays in the walk, for the properties that need one (ROLES)

    def output(self, name: str) -> OutputPort | None:
        for port in self.outputs:
            if port.name == name:
                return port
        return None

    def ports_for(self, kind: LinkKind) -> tuple[OutputPort, ...]:
        return tuple(port for port in self.outputs if kind in port.kinds)

    def parameter(self, name: str) -> Parameter | None:
        for param in self.parameters:
            if param.name == name:
                return param
        return None

    def defaults(self) -> dict[str, float]:
        return {param.name: param.default for param in self.parameters}


SUPERVISOR_TYPE = NodeType(
    name="supervisor",
    kind=NodeKind.SUPERVISOR,
    doc="The operator or an external planner: exhibits or inhibits whole layers.",
    outputs=(
        OutputPort("enable", (LinkKind.EXHIBIT,), SignalMode.LEVEL,
                   "held high to let a layer act"),
        OutputPort("halt", (LinkKind.INHIBIT,), SignalMode.LEVEL,
                   "raised to stop a layer"),
    ),
)
