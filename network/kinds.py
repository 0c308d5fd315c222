"""The closed vocabularies of the typed graph: node kinds, link kinds, signal modes.

They are string enums so that they read the same in Python, in YAML files and
in JSON exports, and so that an unknown word in a file can be reported with the
list of words that are known.
"""

from __future__ import annotations

from enum import Enum


class NodeKind(str, Enum):
    """What a node of the network is."""

    BEHAVIOR = "behavior"      # an asynchronous process obeying the exhibition rule
    SENSOR = "sensor"          # a value written to shared memory by the sensing processor
    ACTUATOR = "actuator"      # a servo loop or motion-control channel
    SUPERVISOR = "supervisor"  # the operator or an external planner: a source of signals


class LinkKind(str, Enum):
    """What a link carries, and so which node kinds it may join."""

    EXHIBIT = "exhibit"    # behavior/supervisor -> behavior, binary control signal
    INHIBIT = "inhibit"    # behavior/supervisor -> behavior, binary control signal
    SENSES = "senses"      # sensor -> behavior, a reading
    COMMANDS = "commands"  # behavior -> actuator, a set-point

    @property
    def is_signal(self) -> bool:
        """Exhibit and inhibit links carry the control signals of the exhibition rule."""
        return self in (LinkKind.EXHIBIT, LinkKind.INHIBIT)


class SignalMode(str, Enum):
    """How an output port's signal lives in time (see docs/semantics.md).

    A *level* is asserted for as long as the sender is in a location that
    asserts it and falls when the sender stops exhibiting. A *pulse* is a
    one-shot hand-over: on an exhibit link it engages the receiver, which stays
    engaged until it finishes its job; on an inhibit link it releases
    (disengages) the receiver.
    """

    LEVEL = "level"
    PULSE = "pulse"


def choices(enum: type[Enum]) -> str:
    """The known words of a vocabulary, for error messages."""
    return ", ".join(member.value for member in enum)
