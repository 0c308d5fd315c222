"""The built-in node types: the ten behavior types of the Dante II gait controller
and the sensors and actuators of a rappelling framewalker.

Each declaration follows section 3.3 of the paper (Wettergreen, Pangels, Bares,
*Behavior-based Gait Execution for the Dante II Walking Robot*); the sentence
each port rests on is quoted in docs/dante2.md. Parameters are the
"sensitivities" and action sizes of section 3.2, with ranges wide enough for a
supervisor to tune and narrow enough to catch a unit mistake (millimetres
written as metres, say).
"""

from __future__ import annotations

from .kinds import LinkKind, NodeKind, SignalMode
from .types import SUPERVISOR_TYPE, NodeType, OutputPort, Parameter

EX, IN = LinkKind.EXHIBIT, LinkKind.INHIBIT
LEVEL, PULSE = SignalMode.LEVEL, SignalMode.PULSE
BOTH = (EX, IN)


def _sensor(name: str, doc: str, per_leg: bool = False) -> NodeType:
    return NodeType(name=name, kind=NodeKind.SENSOR, doc=doc, per_leg=per_leg)


def _actuator(name: str, doc: str, per_leg: bool = False) -> NodeType:
    return NodeType(name=name, kind=NodeKind.ACTUATOR, doc=doc, per_leg=per_leg)


SENSOR_TYPES = (
    _sensor("load_cell", "vertical foot force between the actuator and the pantograph", True),
    _sensor("strain_gauge", "lateral load on the leg's vertical member (bumps)", True),
    _sensor("leg_encoder", "vertical extension of the leg (potentiometer)", True),
    _sensor("stroke_encoder", "position of the frames relative to each other along Y"),
    _sensor("turn_encoder", "angle between the frames about Z"),
    _sensor("inclinometer", "gravity-relative roll and pitch of the body"),
    _sensor("tether_tension", "tension in the tether at the winch"),
)

ACTUATOR_TYPES = (
    _actuator("leg_servo", "vertical actuator of one leg, trapezoidal velocity servo", True),
    _actuator("drive", "the single drive-train translating the frames along Y"),
    _actuator("turn_drive", "the turn actuator about Z, limited to 7.5 degrees"),
    _actuator("winch", "the tether winch mounted on the inner frame"),
)

BEHAVIOR_TYPES = (
    NodeType(
        name="contact_foot", kind=NodeKind.BEHAVIOR, role="stance-reflex", layer="stand", per_leg=True,
        doc="Keeps the foot on the terrain: lowers it whenever no vertical force is sensed.",
        outputs=(OutputPort("lowering", (IN,), LEVEL,
                            "asserted while lowering the foot; pauses body motion"),),
        accepts=BOTH, senses=("load_cell", "leg_encoder"), commands=("leg_servo",),
        parameters=(
            Parameter("contact_force", 200.0, "N", 10.0, 5000.0,
                      "vertical force above which the foot counts as loaded", plant="support_force"),
            Parameter("lower_speed", 0.1, "m/s", 0.005, 0.5, "leg speed while seeking contact", plant="lower_speed"),
        ),
    ),
    NodeType(
        name="free_foot", kind=NodeKind.BEHAVIOR, role="step-reflex", layer="step", per_leg=True,
        doc="Keeps the foot out of contact: raises the leg on vertical or lateral contact.",
        outputs=(
            OutputPort("freeing", (IN,), LEVEL,
                       "asserted while raising the leg off a contact; pauses body motion"),
            OutputPort("free", (IN,), LEVEL,
                       "asserted whenever exhibiting: the leg is not to seek contact"),
        ),
        accepts=BOTH, senses=("load_cell", "strain_gauge", "leg_encoder"),
        commands=("leg_servo",),
        parameters=(
            Parameter("contact_force", 50.0, "N", 1.0, 5000.0,
                      "vertical force that still counts as terrain contact", plant="touch_force"),
            Parameter("bump_force", 4.4, "N", 0.5, 500.0,
                      "lateral force that counts as a bump (the strain gauges resolve under a pound)", plant="bump_force"),
            Parameter("lift_height", 0.15, "m", 0.01, 1.0, "clearance to raise the foot to", plant="lift_height"),
            Parameter("raise_speed", 0.1, "m/s", 0.005, 0.5, "leg speed while freeing", plant="raise_speed"),
        ),
    ),
    NodeType(
        name="raise_legs", kind=NodeKind.BEHAVIOR, role="raise", layer="walk",
        doc="Lifts one frame's group of legs, then starts the body motion.",
        outputs=(
            OutputPort("free", (EX,), PULSE, "engages the four free_foot of the recovering frame"),
            OutputPort("go", (EX,), PULSE, "starts move_frame and turn_frame together"),
        ),
        accepts=BOTH, senses=("load_cell", "leg_encoder"),
    ),
    NodeType(
        name="move_frame", kind=NodeKind.BEHAVIOR, role="frame-drive", layer="walk",
        doc="Translates the frames relative to each other along Y by one stroke.",
        outputs=(OutputPort("done", (EX,), PULSE, "the stroke is complete"),),
        accepts=BOTH, senses=("stroke_encoder", "tether_tension"), commands=("drive", "winch"),
        parameters=(
            Parameter("stroke", 1.22, "m", 0.05, 2.0,
                      "travel of the frames relative to each other per step; the body advances half of it",
                      plant="stroke"),
            Parameter("speed", 0.019, "m/s", 0.001, 0.2, "drive speed (frames relative to each other)",
                      plant="drive_speed"),
        ),
    ),
    NodeType(
        name="turn_frame", kind=NodeKind.BEHAVIOR, role="turn-drive", layer="walk",
        doc="Turns the frames relative to each other about Z.",
        outputs=(OutputPort("done", (EX,), PULSE, "the turn is complete"),),
        accepts=BOTH, senses=("turn_encoder",), commands=("turn_drive",),
        parameters=(
            Parameter("turn", 0.0, "deg", -7.5, 7.5, "heading change per step (mechanical limit 7.5)", plant="turn"),
            Parameter("rate", 0.5, "deg/s", 0.01, 5.0, "turn speed", plant="turn_rate"),
        ),
    ),
    NodeType(
        name="lower_legs", kind=NodeKind.BEHAVIOR, role="lower", layer="walk",
        doc="Releases the recovering frame's free feet so they are placed back on the ground.",
        outputs=(
            OutputPort("release", (IN,), PULSE, "disengages the free_foot of the recovered frame"),
            OutputPort("done", (EX,), PULSE, "all eight feet support again"),
        ),
        accepts=BOTH, senses=("load_cell", "leg_encoder", "stroke_encoder", "turn_encoder"),
    ),
    NodeType(
        name="sit_still", kind=NodeKind.BEHAVIOR, role="sit", layer="walk",
        doc="Holds the body still on eight feet for image and data capture.",
        outputs=(OutputPort("done", (EX,), PULSE, "the pause is over: start the next step"),),
        accepts=BOTH,
        parameters=(Parameter("duration", 5.0, "s", 0.0, 600.0, "time to sit still"),),
    ),
    NodeType(
        name="roll", kind=NodeKind.BEHAVIOR, layer="posture",
        doc="Corrects body roll about Y with a coordinated motion of all legs.",
        accepts=BOTH, senses=("inclinometer",), commands=("leg_servo",),
        parameters=(
            Parameter("target", 0.0, "deg", -30.0, 30.0, "desired roll (lean) angle", plant="roll_target"),
            Parameter("tolerance", 2.0, "deg", 0.1, 15.0, "roll error that triggers a correction", plant="roll_tolerance"),
        ),
    ),
    NodeType(
        name="pitch", kind=NodeKind.BEHAVIOR, layer="posture",
        doc="Follows terrain pitch estimated from a plane fit of the supporting feet.",
        accepts=BOTH, senses=("leg_encoder", "load_cell", "inclinometer"), commands=("leg_servo",),
        parameters=(
            Parameter("tolerance", 2.0, "deg", 0.1, 15.0, "pitch error that triggers a correction", plant="pitch_tolerance"),
            Parameter("max_correction", 20.0, "deg", 1.0, 45.0,
                      "largest pitch change per step; more is harmful to the mechanism",
                      plant="pitch_max_correction"),
        ),
    ),
    NodeType(
        name="clearance", kind=NodeKind.BEHAVIOR, layer="posture",
        doc="Keeps the body's height above the terrain within bounds.",
        outputs=(OutputPort("out_of_bounds", (IN,), LEVEL,
                            "asserted while correcting clearance; holds roll and pitch"),),
        accepts=BOTH, senses=("leg_encoder", "load_cell"), commands=("leg_servo",),
        parameters=(
            Parameter("minimum", 0.5, "m", 0.05, 3.0, "lowest acceptable mean extension of loaded legs", plant="clearance_min"),
            Parameter("maximum", 1.2, "m", 0.1, 3.0, "highest acceptable mean extension of loaded legs", plant="clearance_max"),
        ),
    ),
)

BUILTIN_TYPES: dict[str, NodeType] = {
    t.name: t for t in (*BEHAVIOR_TYPES, *SENSOR_TYPES, *ACTUATOR_TYPES, SUPERVISOR_TYPE)
}
