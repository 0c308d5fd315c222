"""The Dante II gait controller of section 3.3 of the paper, built in.

24 behavior processes (eight contact_foot, eight free_foot, raise_legs,
move_frame, turn_frame, lower_legs, sit_still, roll, pitch, clearance), the
operator as supervisor, the sensors and actuators of section 2, and every link
the paper states. docs/dante2.md quotes the sentence behind each link and each
reading where the paper is silent.

Variants are the readings a user may want to check side by side. Each is a
function that adds to (or leaves out of) the base wiring, so a variant is a
different network with its own fingerprint, never a flag inside the semantics.
"""

from __future__ import annotations

from typing import Callable

from .builder import NetworkBuilder
from .errors import ValidationError
from .graph import Network

INNER, OUTER = (0, 1, 2, 3), (4, 5, 6, 7)
LEGS = INNER + OUTER
FRAMES = {"inner": INNER, "outer": OUTER}
DEFAULT_VARIANT = "posture-in-translation"


def leg_name(kind: str, leg: int) -> str:
    return f"{kind}[{leg}]"


def _base(builder: NetworkBuilder, frames: dict[str, tuple[int, ...]] = FRAMES) -> None:
    b = builder
    legs = tuple(leg for members in frames.values() for leg in members)
    b.supervisor("operator")
    for leg in legs:
        b.sensor(leg_name("load", leg), "load_cell", leg)
        b.sensor(leg_name("strain", leg), "strain_gauge", leg)
        b.sensor(leg_name("extension", leg), "leg_encoder", leg)
        b.actuator(leg_name("leg", leg), "leg_servo", leg)
    b.sensor("stroke", "stroke_encoder").sensor("turn_angle", "turn_encoder")
    b.sensor("inclinometer", "inclinometer").sensor("tension", "tether_tension")
    b.actuator("drive", "drive").actuator("turn_drive", "turn_drive").actuator("winch", "winch")

    for leg in legs:
        b.behavior(leg_name("contact_foot", leg), "contact_foot", leg)
    for leg in legs:
        b.behavior(leg_name("free_foot", leg), "free_foot", leg)
    for name in ("raise_legs", "move_frame", "turn_frame", "lower_legs", "sit_still", "clearance"):
        b.behavior(name, name)
    # the paper reports roll and pitch held within ±2° (§4.1); a correction must start before
    # that bound: the supervisor's sensitivity is 1.5° for roll and 1.0° for pitch, whose estimate
    # (supporting feet only) lags the terrain while a frame recovers (docs/dante2.md)
    b.behavior("roll", "roll", tolerance=1.5).behavior("pitch", "pitch", tolerance=1.0)

    # stand: innate, so the operator holds every contact_foot enabled
    for leg in legs:
        cf, ff = leg_name("contact_foot", leg), leg_name("free_foot", leg)
        b.exhibit("operator", cf, "enable")
        b.inhibit(cf, "move_frame", "lowering").inhibit(cf, "turn_frame", "lowering")
        b.inhibit(ff, "move_frame", "freeing").inhibit(ff, "turn_frame", "freeing")
        b.inhibit(ff, cf, "free")
        b.exhibit("raise_legs", ff, "free")
        b.inhibit("lower_legs", ff, "release")
    # walk: the cycle raise -> move/turn -> lower -> sit still -> raise
    b.exhibit("raise_legs", "move_frame", "go").exhibit("raise_legs", "turn_frame", "go")
    b.exhibit("move_frame", "lower_legs", "done").exhibit("turn_frame", "lower_legs", "done")
    b.exhibit("lower_legs", "sit_still", "done")
    b.exhibit("sit_still", "raise_legs", "done")
    # posture: continuously functioning under the operator; clearance overrides roll and pitch
    for name in ("roll", "pitch", "clearance"):
        b.exhibit("operator", name, "enable")
    b.inhibit("clearance", "roll", "out_of_bounds").inhibit("clearance", "pitch", "out_of_bounds")

    for leg in legs:
        load, strain, ext, servo = (leg_name(k, leg) for k in ("load", "strain", "extension", "leg"))
        cf, ff = leg_name("contact_foot", leg), leg_name("free_foot", leg)
        b.senses(load, cf).senses(ext, cf).commands(cf, servo)
        b.senses(load, ff).senses(strain, ff).senses(ext, ff).commands(ff, servo)
        b.senses(load, "raise_legs").senses(ext, "raise_legs")
        b.senses(load, "lower_legs").senses(ext, "lower_legs")
        b.senses(load, "pitch").senses(ext, "pitch").senses(load, "clearance").senses(ext, "clearance")
        for posture in ("roll", "pitch", "clearance"):
            b.commands(posture, servo)
    b.senses("stroke", "move_frame").senses("tension", "move_frame")
    b.commands("move_frame", "drive").commands("move_frame", "winch")
    b.senses("turn_angle", "turn_frame").commands("turn_frame", "turn_drive")
    b.senses("stroke", "lower_legs").senses("turn_angle", "lower_legs")
    b.senses("inclinometer", "roll").senses("inclinometer", "pitch")


def _posture_at_rest(builder: NetworkBuilder) -> None:
    """The original design: posture acts only while all eight legs support.

    A free foot is exhibited for the whole of its leg's recovery, so its 'free'
    signal, inhibiting the three posture behaviors, holds them exactly while
    some leg is not supporting.
    """
    for leg in LEGS:
        for posture in ("roll", "pitch", "clearance"):
            builder.inhibit(leg_name("free_foot", leg), posture, "free")


VARIANTS: dict[str, tuple[str, Callable[[NetworkBuilder], None]]] = {
    "posture-in-translation": ("the final design: roll, pitch and clearance act at all times, "
                               "also while the body translates", lambda b: None),
    "posture-at-rest": ("the original design: roll, pitch and clearance act only while all "
                        "eight legs support", _posture_at_rest),
    "turning": ("the final design turning 5° a step, so that the turn drive runs and every link into "
                "turn_frame matters (the checker's turning case)", lambda b: b.set_params("turn_frame", turn=5.0)),
}


def dante2(variant: str = DEFAULT_VARIANT) -> Network:
    """The built-in Dante II network in one of its ``VARIANTS``."""
    if variant not in VARIANTS:
        raise ValidationError(f"unknown variant '{variant}'", entry="variant",
                              fix=f"use one of: {', '.join(VARIANTS)}")
    doc, extend = VARIANTS[variant]
    builder = NetworkBuilder("dante2", FRAMES, variant=variant,
                             description=f"Dante II gait controller (Wettergreen, Pangels, Bares); {doc}")
    _base(builder)
    extend(builder)
    return builder.build()


def framewalker(legs: int) -> Network:
    """Dante II's wiring for a framewalker of ``legs`` legs, two frames of ``legs / 2`` each (the
    family the scaling benchmark measures the checkers on: 8 legs is the built-in network's wiring)."""
    if legs < 2 or legs % 2:
        raise ValidationError(f"a framewalker has an even number of legs, at least 2, not {legs}", entry="legs",
                              fix="give 4, 6, 8, ... legs")
    half = legs // 2
    frames = {"inner": tuple(range(half)), "outer": tuple(range(half, legs))}
    builder = NetworkBuilder(f"framewalker{legs}", frames,
                             description=f"Dante II's gait wiring on {legs} legs (two frames of {half})")
    _base(builder, frames)
    return builder.build()
