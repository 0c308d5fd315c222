"""The abstract framewalker: Dante II's body as discrete processes, for checking.

Per leg: a vertical level ``h`` (0 foot at terrain level, 1 just clear,
skimming, 2 high), a ``gap`` (how far the terrain has dropped away beneath a
foot at level 0: a slip makes it 1, a crumble 2) and a ``bump`` bit (a raised
leg pressing on terrain sideways). Frames: the stroke position ``p`` in
0..S (0: the inner frame is back, S: forward) and the turn position ``q`` in
0..K. Posture: a roll, a pitch and a clearance error bit.

A foot is *loaded* when ``h == 0`` and ``gap == 0``; it has *contact* when
loaded or bumped. Legs move one level per motion, which takes the leg's lift
height over the commanding behavior's speed; the drive moves ``p`` one unit
per stroke/speed/S; posture corrections clear their error. The inner frame
recovering drives ``p`` up, the outer down, so each step the free frame moves
forward by one stroke.

Every number comes from the network's plant quantities (network/plant_facts.py: the file's
``plant:`` section, or parameters whose types declare them), never from a type's name; their
defaults give the paper's figures (section 4.1: 111 m in 182 steps over 219 minutes, about
0.61 m and 72 s a step): 1.5 s to free the feet, 64 s to run the 1.22 m stroke (the body
advances half of it, 0.61 m), 1.5 s to place the feet. Times are exact fractions of the decimals
the file wrote. The faults (slip, crumble, bump, and the posture disturbances tilt, pitch, sink)
are the environment's moves, bounded by the compile options' fault budget and by the kinds the
plant section allows.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

from ..network import Network, Node
from ..network.numbers import exact
from ..network.plant_facts import fault_kinds, stated
from ..semantics.context import CompileContext
from ..semantics.errors import SemanticsError
from ..semantics.expr import Const, Expr, Var, all_of, and_, any_of, arith, cmp, eq, ite, not_, or_
from ..semantics.plant_interface import FaultSpec
from ..semantics.system import PLANT

LEG_COMMANDS = ("up", "down", "roll", "pitch", "clearance")
POSTURE = (("roll", "roll_error", "tilt"), ("pitch", "pitch_error", "pitch"),
           ("clearance", "clearance_error", "sink"))
FAULT_KINDS = ("slip", "bump", "crumble", "tilt", "pitch", "sink")
MAX_RESOLUTION = 64     # drive motions a step: past it the stroke's states are finer than any sensor reads
# The plant's own variables, named here once: the co-simulation writes them from the physics by these names.
STROKE, TURN = "frame.stroke", "frame.turn"


def leg_variables(leg: int) -> tuple[str, str, str]:
    """The names of a leg's height, gap and bump variables."""
    return f"leg.h[{leg}]", f"leg.gap[{leg}]", f"leg.bump[{leg}]"


@dataclass(frozen=True)
class FramewalkerParameters:
    """What the command line may set over the network's own plant quantities (None: the network's)."""

    stroke_steps: int | None = None     # resolution S of the stroke: drive motions per step
    turn_steps: int | None = None       # resolution K of the turn, when the turn is not 0
    posture_seconds: float | None = None

    def __post_init__(self) -> None:
        for name, value in (("stroke_steps", self.stroke_steps), ("turn_steps", self.turn_steps)):
            if value is not None and not 1 <= value <= MAX_RESOLUTION:
                raise SemanticsError(f"--{name.replace('_', '-')} must be between 1 and {MAX_RESOLUTION}",
                                     entry=f"--{name.replace('_', '-')}", fix="try 4")


class AbstractFramewalker:
    """The plant model of ``semantics.plant_interface.PlantModel`` for a two-frame walker."""

    name = "abstract-framewalker"
    fault_kinds = FAULT_KINDS

    def __init__(self, network: Network, parameters: FramewalkerParameters | None = None) -> None:
        frames = list(network.robot.frames)
        if len(frames) != 2:
            raise SemanticsError(f"the framewalker needs exactly two frames of legs, the network has "
                                 f"{len(frames)}", entry="robot.frames",
                                 fix="list two frames, e.g. inner: [0, 1, 2, 3] and outer: [4, 5, 6, 7]")
        self.network = network
        given = parameters or FramewalkerParameters()
        self.stated = stated(network)
        value = lambda name: self.stated[name].value
        self.p = FramewalkerParameters(
            int(value("stroke_steps")) if given.stroke_steps is None else given.stroke_steps,
            int(value("turn_steps")) if given.turn_steps is None else given.turn_steps,
            value("posture_seconds") if given.posture_seconds is None else exact(given.posture_seconds))
        self.frames = frames
        self.fault_kinds = fault_kinds(network)     # the network's plant section may allow fewer
        self.legs = network.robot.legs
        self.vars: dict[str, Var] = {}

    # --- the plant's numbers, as the network states them ---------------------------------
    def timings(self, leg: int | None = None) -> dict[str, Fraction]:
        """Seconds per motion, exactly, from the network's plant quantities (docs/semantics.md, plant);
        a leg's own raise and lower where its behaviors are tuned apart (``leg``; else the first leg's)."""
        leg = self.legs[0] if leg is None else leg
        q = {name: s.value if s.value is not None else s.at(leg) for name, s in self.stated.items()}
        return {
            "raise": q["lift_height"] / q["raise_speed"],
            "lower": q["lift_height"] / q["lower_speed"],
            "stroke_unit": q["stroke"] / q["drive_speed"] / self.p.stroke_steps,
            "turn_unit": abs(q["turn"]) / q["turn_rate"] / self.p.turn_steps if q["turn"] else Fraction(0),
            "posture": self.p.posture_seconds,
            "lift_height": q["lift_height"],
        }

    def config(self) -> dict[str, object]:
        """The constructor's parameters: what a trace records to rebuild this plant."""
        return {"stroke_steps": self.p.stroke_steps, "turn_steps": self.p.turn_steps,
                "posture_seconds": float(self.p.posture_seconds)}

    def parameters(self) -> dict[str, object]:
        return {"stroke_steps": self.p.stroke_steps, "turn_steps": self.turn_steps,
                "posture_seconds": float(self.p.posture_seconds),
                **{f"seconds_{k}": round(float(v), 6) for k, v in self.timings().items()},
                **{f"seconds_{k}[{leg}]": round(float(v), 6) for leg in self.legs
                   for k, v in self.timings(leg).items() if k in ("raise", "lower") and v != self.timings()[k]}}

    @property
    def turn_steps(self) -> int:
        return self.p.turn_steps if self.stated["turn"].value else 0

    def command_words(self, actuator_type: str) -> tuple[str, ...] | None:
        if actuator_type == "leg_servo":
            return LEG_COMMANDS
        if actuator_type in ("drive", "turn_drive"):
            return tuple(f"advance_{f}" for f in self.frames)
        return None  # the winch and any actuator of a user's own are not modelled here

    # --- state ---------------------------------------------------------------------------
    def declare(self, ctx: CompileContext) -> None:
        for leg in self.legs:
            height, gap, bump = leg_variables(leg)
            self.vars[f"h{leg}"] = ctx.declare(height, 3, 0, f"leg[{leg}]", ("down", "clear", "high"))
            self.vars[f"gap{leg}"] = ctx.declare(gap, 3, 0, f"leg[{leg}]")
            self.vars[f"bump{leg}"] = ctx.declare(bump, 2, 0, f"leg[{leg}]")
        self.vars["p"] = ctx.declare(STROKE, self.p.stroke_steps + 1, 0, "drive")
        self.vars["q"] = ctx.declare(TURN, self.turn_steps + 1, 0, "turn_drive")
        for _, error, _ in POSTURE:
            self.vars[error] = ctx.declare(f"posture.{error}", 2, 0, "posture")

    def loaded(self, leg: int) -> Expr:
        return and_(eq(self.vars[f"h{leg}"], 0), eq(self.vars[f"gap{leg}"], 0))

    def contact(self, leg: int) -> Expr:
        return or_(self.loaded(leg), eq(self.vars[f"bump{leg}"], 1))

    def stroke_done(self, frame: str) -> Expr:
        return eq(self.vars["p"], self.p.stroke_steps if frame == self.frames[0] else 0)

    def turn_done(self, frame: str) -> Expr:
        return eq(self.vars["q"], self.turn_steps if frame == self.frames[0] else 0)

    def all_raised(self, frame: str) -> Expr:
        return all_of(not_(self.contact(l)) for l in self.network.robot.frames[frame])

    # --- what behaviors sense ----------------------------------------------------------
    def predicate(self, ctx: CompileContext, node: Node, name: str, args: tuple[str, ...]) -> Expr:
        per_leg = {"loaded": self.loaded, "contact": self.contact,
                   "bumped": lambda l: eq(self.vars[f"bump{l}"], 1),
                   "raised": lambda l: not_(self.contact(l))}
        per_frame = {"all_raised": self.all_raised, "stroke_done": self.stroke_done,
                     "turn_done": self.turn_done}
        known = (f"per leg: {', '.join(per_leg)}; per frame F: {', '.join(k + '(F)' for k in per_frame)}; "
                 "all_loaded, step_done, roll_error, pitch_error, clearance_error")
        if name in per_leg:
            if args:
                if len(args) != 1 or not args[0].isdigit() or int(args[0]) not in self.legs:
                    raise KeyError(f"give one leg of {list(self.legs)}, e.g. {name}({self.legs[0]})")
                return per_leg[name](int(args[0]))
            if node.leg is None:
                raise KeyError(f"'{name}' means the behavior's own leg; {node.name} has none: "
                               f"write {name}(N)")
            return per_leg[name](node.leg)
        if name in per_frame:
            if len(args) != 1 or args[0] not in self.frames:
                raise KeyError(f"give one frame of {self.frames}, e.g. {name}({self.frames[0]})")
            return per_frame[name](args[0])
        if args:
            raise KeyError(known)
        if name == "all_loaded":
            return all_of(self.loaded(l) for l in self.legs)
        if name == "step_done":
            return any_of(and_(self.all_raised(f), self.stroke_done(f), self.turn_done(f)) for f in self.frames)
        if name in ("roll_error", "pitch_error", "clearance_error"):
            return eq(self.vars[name], 1)
        raise KeyError(known)

    # --- the plant's processes -----------------------------------------------------------
    def _advances(self, ctx: CompileContext) -> list[tuple[str, str, Expr, dict[int, Expr], str]]:
        """Each drive motion: (actuator type, frame, guard, assignment, timing key). The guard is
        when the frame really moves: commanded, and not yet at the end of the travel."""
        out = []
        for actuator, var, steps, unit in (("drive", "p", self.p.stroke_steps, "stroke_unit"),
                                           ("turn_drive", "q", self.turn_steps, "turn_unit")):
            if steps == 0:
                continue
            pos = self.vars[var]
            for i, frame in enumerate(self.frames):
                go = ctx.commanded_any(actuator, f"advance_{frame}")
                if i == 0:
                    guard, value = and_(go, cmp("<", pos, Const(steps))), arith("+", pos, Const(1))
                else:
                    guard, value = and_(go, cmp(">", pos, Const(0))), arith("-", pos, Const(1))
                out.append((actuator, frame, guard, {pos.index: value}, unit))
        return out

    def commands(self, ctx: CompileContext) -> None:
        t = self.timings()
        for leg in self.legs:
            own = self.timings(leg)
            h, gap, bump = self.vars[f"h{leg}"], self.vars[f"gap{leg}"], self.vars[f"bump{leg}"]
            servo = ctx.actuators("leg_servo", leg)
            up = any_of(ctx.commanded(a.name, "up") for a in servo)
            down = any_of(ctx.commanded(a.name, "down") for a in servo)
            raised = ctx.add_command(f"leg[{leg}]: raise", f"leg[{leg}]", PLANT,
                            and_(up, not_(down), cmp("<", h, Const(2))),
                            {h.index: arith("+", h, Const(1)), gap.index: ite(eq(h, 0), Const(0), gap),
                             bump.index: ite(eq(h, 1), Const(0), bump)}, ctx.motion(own["raise"]))
            ctx.note_bump_sensor(leg, bump, raised)
            ctx.add_command(f"leg[{leg}]: lower", f"leg[{leg}]", PLANT,
                            and_(down, not_(up), not_(self.loaded(leg))),
                            {h.index: ite(cmp(">", h, Const(0)), arith("-", h, Const(1)), h),
                             gap.index: ite(eq(h, 0), arith("-", gap, Const(1)), gap),
                             bump.index: ite(eq(h, 1), Const(0), bump)}, ctx.motion(own["lower"]))
        for actuator, frame, guard, value, unit in self._advances(ctx):
            ctx.add_command(f"{actuator}: advance {frame}", actuator, PLANT, guard, value, ctx.motion(t[unit]))
        for command, error, _ in POSTURE:
            var = self.vars[error]
            ctx.add_command(f"posture: correct {command}", "posture", PLANT,
                            and_(eq(var, 1), ctx.commanded_any("leg_servo", command)), {var.index: Const(0)},
                            ctx.motion(t["posture"]))

    def faults(self, ctx: CompileContext, kinds: tuple[str, ...]) -> list[FaultSpec]:
        specs = []
        for leg in self.legs:
            h, gap, bump = self.vars[f"h{leg}"], self.vars[f"gap{leg}"], self.vars[f"bump{leg}"]
            if "slip" in kinds:
                specs.append(FaultSpec("slip", leg, self.loaded(leg), {gap.index: Const(1)},
                                       "a loaded foot slides off its foothold and unloads"))
            if "crumble" in kinds:
                specs.append(FaultSpec("crumble", leg, self.loaded(leg), {gap.index: Const(2)},
                                       "the ground under a loaded foot gives way deeply"))
            if "bump" in kinds:
                specs.append(FaultSpec("bump", leg, and_(eq(h, 1), eq(bump, 0)), {bump.index: Const(1)},
                                       "a recovering leg, skimming the ground, meets terrain"))
        for _, error, kind in POSTURE:
            if kind in kinds:
                var = self.vars[error]
                specs.append(FaultSpec(kind, None, eq(var, 0), {var.index: Const(1)},
                                       f"the terrain changes so that {error.replace('_', ' ')} appears"))
        return specs

    def observables(self, ctx: CompileContext) -> dict[str, Expr]:
        obs: dict[str, Expr] = {}
        for leg in self.legs:
            obs[f"foot_level[{leg}]"] = arith("-", self.vars[f"h{leg}"], self.vars[f"gap{leg}"])
            obs[f"loaded[{leg}]"] = self.loaded(leg)
            obs[f"contact[{leg}]"] = self.contact(leg)
        obs["stroke"] = self.vars["p"]
        obs["turn"] = self.vars["q"]
        # a frame moves when a drive motion of it can fire (a drive held at its end moves nothing)
        for frame in self.frames:
            obs[f"moves[{frame}]"] = any_of(g for _, f, g, _, _ in self._advances(ctx) if f == frame)
        return obs


def make_plant(name: str, network: Network, config: dict | None = None) -> AbstractFramewalker:
    """Rebuild a plant by the name and config a trace header records."""
    if name != AbstractFramewalker.name:
        raise SemanticsError(f"unknown plant '{name}'", entry="plant",
                             fix=f"this gaitnet has: {AbstractFramewalker.name}")
    return AbstractFramewalker(network, FramewalkerParameters(**(config or {})))
