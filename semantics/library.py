"""The machines of the ten Dante II behavior types, written as machine tables.

Each is the discrete skeleton of a behavior of section 3.3 of the paper;
docs/semantics.md traces every line to its sentence. They are tables, not
code, so they read exactly like a machine a user declares in a network file.
``raise_legs``, ``move_frame`` and ``turn_frame`` depend on the robot's frames
(which frame is recovered, which way the drive runs), so their tables are made
from the network's frame list; frames are taken in the order the robot lists
them, so Dante II recovers the inner frame first, then the outer, and so on.

Sensed predicates used here are those of the plant (docs/semantics.md lists
them): ``loaded``, ``contact``, ``all_raised(F)``, ``all_loaded``,
``stroke_done(F)``, ``turn_done(F)``, ``step_done``, ``roll_error``,
``pitch_error``, ``clearance_error``.
"""

from __future__ import annotations

from typing import Callable

from ..network import Network

from .machine import Machine, parse_machine


def contact_foot(network: Network) -> dict:
    # "acts to lower the foot to the ground whenever a vertical force is not sensed";
    # "When exhibited and lowering a foot, the contact foot process inhibits ... move frame and turn frame"
    return {
        "locations": ["standing"],
        "outputs": [{"signal": "lowering", "when": "not loaded"}],
        "actions": [{"actuator": "leg_servo", "command": "down", "when": "not loaded"}],
    }


def free_foot(network: Network) -> dict:
    # "When exhibited and detecting either vertical or horizontal terrain contact, free foot raises
    # the leg. While freeing the foot, [it] sends inhibition signals to move frame and turn frame.
    # Free foot also inhibits the contact foot behavior of the same foot"
    return {
        "locations": ["free"],
        "outputs": [{"signal": "free"}, {"signal": "freeing", "when": "contact"}],
        "actions": [{"actuator": "leg_servo", "command": "up", "when": "contact"}],
    }


def raise_legs(network: Network) -> dict:
    # "It sends an exhibit signal to a set of four free foot processes that it maintains until all
    # four have raised. It then sends simultaneous exhibition signals to the move frame and turn frame"
    frames = list(network.robot.frames)
    locations, transitions = [], []
    for i, frame in enumerate(frames):
        following = frames[(i + 1) % len(frames)]
        locations += [f"idle_{frame}", f"raising_{frame}"]
        transitions += [
            {"from": f"idle_{frame}", "to": f"raising_{frame}", "emit": [f"free@{frame}"],
             "label": f"raise the {frame} frame"},
            {"from": f"raising_{frame}", "to": f"idle_{following}", "when": f"all_raised({frame})",
             "emit": ["go"], "consume": True, "label": f"{frame} frame raised"},
        ]
    return {"locations": locations, "transitions": transitions}


def _body_motion(network: Network, actuator: str, prefix: str, done: str) -> dict:
    frames = list(network.robot.frames)
    locations = ["ready"] + [f"{prefix}_{f}" for f in frames]
    actions, transitions = [], []
    for frame in frames:
        actions.append({"actuator": actuator, "command": f"advance_{frame}", "in": f"{prefix}_{frame}"})
        transitions += [
            {"from": "ready", "to": f"{prefix}_{frame}", "when": f"all_raised({frame})"},
            {"from": f"{prefix}_{frame}", "to": "ready", "when": f"{done}({frame})",
             "emit": ["done"], "consume": True},
        ]
    return {"locations": locations, "actions": actions, "transitions": transitions}


def move_frame(network: Network) -> dict:
    return _body_motion(network, "drive", "moving", "stroke_done")


def turn_frame(network: Network) -> dict:
    return _body_motion(network, "turn_drive", "turning", "turn_done")


def lower_legs(network: Network) -> dict:
    # move frame and turn frame "then signal lower legs, which signals sit still": lower legs waits
    # until translation and turn are both complete, releases the free feet (so contact_foot places
    # them) and signals sit still once all eight feet support.
    return {
        "locations": ["waiting", "lowering"],
        "transitions": [
            {"from": "waiting", "to": "lowering", "when": "step_done", "emit": ["release"]},
            {"from": "lowering", "to": "waiting", "when": "all_loaded", "emit": ["done"], "consume": True,
             "step": True},
        ],
    }


def sit_still(network: Network) -> dict:
    # "which signals sit still (for image and data capture), and completing the cycle, raise legs again";
    # the robot starts standing on eight feet, sitting still.
    return {
        "locations": ["sitting"],
        "initially_engaged": True,
        "transitions": [{"from": "sitting", "to": "sitting", "delay": "duration", "emit": ["done"],
                         "consume": True, "label": "pause over"}],
    }


def _posture(command: str, predicate: str, output: str | None = None) -> Callable[[Network], dict]:
    def table(network: Network) -> dict:
        machine: dict = {"locations": ["watching"],
                         "actions": [{"actuator": "leg_servo", "command": command, "when": predicate}]}
        if output:
            machine["outputs"] = [{"signal": output, "when": predicate}]
        return machine
    return table


LIBRARY: dict[str, Callable[[Network], dict]] = {
    "contact_foot": contact_foot,
    "free_foot": free_foot,
    "raise_legs": raise_legs,
    "move_frame": move_frame,
    "turn_frame": turn_frame,
    "lower_legs": lower_legs,
    "sit_still": sit_still,
    # "the roll behavior adjusts robot posture about the longitudinal (Y) axis"
    "roll": _posture("roll", "roll_error"),
    # "By fitting a plane to the position of all the supporting legs ... terrain-relative pitch"
    "pitch": _posture("pitch", "pitch_error"),
    # "Whenever the value exceeds acceptable bounds, clearance inhibits the roll and pitch behaviors
    # and commands all legs"
    "clearance": _posture("clearance", "clearance_error", "out_of_bounds"),
}


def builtin_machine(type_name: str, network: Network) -> Machine | None:
    make = LIBRARY.get(type_name)
    return None if make is None else parse_machine(make(network), f"built-in machine {type_name}")
