"""Co-simulation: the compiled network drives the pybullet framewalker.

The transition system is the one the checker checks (the network compiled with
the abstract framewalker); here its plant commands never fire. Instead, at
every 120 Hz sensing tick the master reads the physical sensors, writes the
abstract plant variables they amount to (a foot's level, whether it is loaded
or bumped, the stroke position, the three posture error bits), lets the engine
run the behaviors up to that instant, and turns the behaviors' actuator
commands into servo set-points:

* ``up`` on a leg starts a raise by the lift height (the servo finishes it);
* ``down`` lowers the leg at the contact-seeking speed while it is commanded;
* ``roll``, ``pitch``, ``clearance`` move the commanded legs continuously
  (``verify.posture``);
* otherwise the leg holds its position;
* ``advance_F`` on the drive translates frame F forward at the drive speed.

What the sensors amount to in the abstract variables is the sensing map
(``plant.sensing``, a table in docs/cosim.md). The safety properties are
monitored twice at every tick: on the controller's state (what it believed)
and on the physics alone (``truth``: what happened), and a disagreement is
reported as a finding.
"""

from __future__ import annotations

import hashlib
import json
import math
import time
from dataclasses import dataclass, field

import numpy as np

from ...network import Network, fingerprint
from ...plant.framewalker import STROKE, TURN, AbstractFramewalker, leg_variables
from ...plant.physical import PHYSICS_HZ, PhysicalFramewalker, Readings
from ...plant.posture import PostureSensing, PostureSettings
from ...plant.robot import INNER_LEGS, OUTER_LEGS, RobotParameters, extension, within_travel
from ...plant.sensing import SensingMap, SensingThresholds, stroke_position
from ...semantics.compile import CompileOptions, compile_network
from ...semantics.engine import Engine
from ...semantics.errors import SemanticsError
from ...semantics.expr import FALSE
from ...semantics.functions import bits_function, guard_function

from ..runtime.budget import ctrl_c_pending
from ...network.edits import with_params
from ..properties.library import library_property
from .record import POSTURE, RunRecord
from .scenarios import NOISY, SCENARIOS, Scenario
from .actuators import ActuatorMonitor, actuator_limits
from .bumps import BumpMonitor
from .faults import TetherCut
from .settling import SettlingMonitor
from .truth import TruthMonitors
from ...network.property_specs import SpecKind

__all__ = ["SCENARIOS", "CoSimulation", "CosimResult", "Scenario", "SENSING_HZ"]

SENSING_HZ = 120
SAMPLE_EVERY = 12   # sensing ticks between the 10 Hz samples kept for plots and traces
HALF_STEP = 0.61    # the 1.22 m stroke runs between -0.61 and +0.61 m; the body advances 0.61 m a step
RAISE_DONE_M = 0.004   # a raise is done once the leg is this close to its target
MONITORED = ("frame-safety", "leg-exclusion", "static-stability")


@dataclass
class CosimResult:
    scenario: str
    seed: int
    simulated_seconds: float
    distance_m: float       # walked along the path, on the surface, slides excluded
    steps: int
    max_abs_roll_deg: float
    max_abs_pitch_deg: float
    tipped: str | None
    violations: list[str]
    real_time_factor: float
    samples: list[dict] = field(default_factory=list)
    events: list[tuple[float, str, str]] = field(default_factory=list)   # (time, kind, words)
    step_times: list[float] = field(default_factory=list)
    step_places: list[tuple[float, float, float]] = field(default_factory=list)   # body at each step's end
    max_pitch_correction_deg: float = 0.0
    interrupted: bool = False
    controller_seconds: float = 0.0
    physics_seconds: float = 0.0
    physics_hz: int = PHYSICS_HZ
    heading_change_deg: float = 0.0
    truth: dict = field(default_factory=dict)               # the ground-truth monitors' account
    truth_violations: list[str] = field(default_factory=list)
    disagreements: list[str] = field(default_factory=list)  # controller and physics monitors differ
    stalled: str | None = None
    displacement_m: float = 0.0                             # straight-line, start to end, slides included
    controller_bumps: list[tuple[float, int, float]] = field(default_factory=list)   # sensed bump -> answer
    monitor_seconds: float = 0.0    # wall time of the ground-truth monitors (controller_seconds excludes it)
    findings: list = field(default_factory=list)   # the physics' monitors' findings (verify.cosim.findings)

    @property
    def failed(self) -> bool:
        """Whether anything the run's monitors judge failed it (the command's exit 1)."""
        return bool(self.tipped or self.stalled or self.violations or self.truth_violations
                    or any(f.fails for f in self.findings))

    @property
    def wall_shares(self) -> dict[str, float]:
        """Where the walk's wall time went: the physics, the controller with its sensing and
        actuation, the ground-truth monitors."""
        total = max(1e-9, self.physics_seconds + self.controller_seconds + self.monitor_seconds)
        return {"physics": self.physics_seconds / total, "controller": self.controller_seconds / total,
                "monitors": self.monitor_seconds / total}

    @property
    def speed_m_per_min(self) -> float:
        return self.distance_m / (self.simulated_seconds / 60) if self.simulated_seconds else 0.0

    @property
    def step_period_s(self) -> float | None:
        t = self.step_times
        return (t[-1] - t[0]) / (len(t) - 1) if len(t) >= 2 else None

    @property
    def step_length_m(self) -> float | None:
        """Distance between the first and last completed steps over the steps between them."""
        p = self.step_places
        return math.dist(p[-1], p[0]) / (len(p) - 1) if len(p) >= 2 else None

    @property
    def trace_hash(self) -> str:
        """SHA-256 of the run's samples and events: equal runs give equal hashes."""
        digest = hashlib.sha256()
        for row in self.samples:
            digest.update(json.dumps(row, sort_keys=True).encode())
        for event in self.events:
            digest.update(json.dumps(event).encode())
        return digest.hexdigest()

    def as_dict(self) -> dict:
        period = self.step_period_s
        return {"scenario": self.scenario, "seed": self.seed,
                "simulated_minutes": round(self.simulated_seconds / 60, 3),
                "distance_m": round(self.distance_m, 3), "speed_m_per_min": round(self.speed_m_per_min, 3),
                "steps": self.steps,
                "step_length_m": round(self.step_length_m, 3) if self.step_length_m else None,
                "step_period_s": round(period, 1) if period else None,
                "max_abs_roll_deg": round(self.max_abs_roll_deg, 2),
                "max_abs_pitch_deg": round(self.max_abs_pitch_deg, 2),
                "max_pitch_correction_deg": round(self.max_pitch_correction_deg, 2),
                "heading_change_deg": round(self.heading_change_deg, 2),
                "tipped": self.tipped, "violations": self.violations,
                "real_time_factor": round(self.real_time_factor, 1),
                "wall_seconds": round(self.simulated_seconds / max(self.real_time_factor, 1e-9), 2),
                "controller_share": round(self.wall_shares["controller"], 3),
                "monitor_share": round(self.wall_shares["monitors"], 3),
                "displacement_m": round(self.displacement_m, 3),
                "slide_m": self.truth.get("slide_m"),
                "stalled": self.stalled, "truth_violations": self.truth_violations,
                "disagreements": self.disagreements,
                "findings": [f.as_dict() for f in self.findings],
                "tip_warning_s": self.truth.get("tip_warning_s"),
                "tip_lead_s": self.truth.get("tip_lead_s"),
                "tip_margin_min_deg": self.truth.get("tip_margin_min_deg"),
                # bumps are timed from the first physical contact to the frame stopping
                "bumps": self.truth.get("contacts", []),
                "bump_reaction_s_max": self.truth.get("bump_reaction_s_max"),
                "controller_bumps": [{"t": round(t, 3), "leg": leg, "reaction_s": round(dt, 4)}
                                     for t, leg, dt in self.controller_bumps],
                "truth": {k: v for k, v in self.truth.items() if k != "contacts"},
                "events": len(self.events), "interrupted": self.interrupted, "trace_sha256": self.trace_hash}


def cosim_refusal(network: Network) -> str | None:
    """Why the pybullet framewalker cannot be this network's body, or None: its body is Dante II's, two
    frames of four legs each, legs 0-3 inner and 4-7 outer."""
    frames = [list(legs) for legs in network.robot.frames.values()]
    if frames != [list(INNER_LEGS), list(OUTER_LEGS)]:
        return (f"the pybullet framewalker is Dante II's body: an inner frame of legs {list(INNER_LEGS)} and an "
                f"outer frame of legs {list(OUTER_LEGS)}; this network's robot has frames {frames}")
    return None


class CoSimulation:
    def __init__(self, network: Network, scenario: Scenario, seed: int = 0,
                 robot: RobotParameters = RobotParameters(), gui: bool = False,
                 physics_hz: int = PHYSICS_HZ, noise: bool | None = None,
                 faults: tuple[TetherCut, ...] = ()) -> None:
        """``faults``: equipment faults to inject (``verify.cosim.faults``, e.g. ``parse_fault("tether@30")``)."""
        for behavior, key, value in scenario.params:
            if behavior in network:
                network = with_params(network, behavior, **{key: value})
        self.network, self.scenario, self.seed = network, scenario, seed
        self.faults = tuple(sorted(faults, key=lambda f: f.at_s))
        refusal = cosim_refusal(network)
        if refusal is not None:
            raise SemanticsError(refusal, entry="robot.frames",
                                 fix="co-simulate a network of Dante II's shape, or check and fuzz this one against "
                                     "the abstract framewalker (gaitnet check / fuzz), which takes any two frames")
        self.model = AbstractFramewalker(network)
        self.ts = compile_network(network, self.model, CompileOptions())
        self.engine = Engine(self.ts, None, (), None, list(self.ts.facts.steps), controller_only=True)
        terrain = scenario.terrain_for(seed)
        self.robot = robot
        roll_target = float(self.model.stated["roll_target"].value)
        self.world_start_roll = roll_target if scenario.start == "level" else None
        self.world = PhysicalFramewalker(terrain, robot, gui=gui, physics_hz=physics_hz,
                                         start_roll_deg=self.world_start_roll)
        # sensor noise as the scenario says, unless asked for (the default noise model) or not
        self.noise_model = (scenario.noise or NOISY) if noise else None if noise is False else scenario.noise
        # seeded standard normals drawn a second's worth at a time (one numpy call, not 18 a tick)
        self.noise = np.random.default_rng(seed) if self.noise_model else None
        self._normals: list[float] = []
        self._read_parameters()
        self._index_the_system(network)
        self.pitch_at_step_start = 0.0
        self.pitch_capped = False

    def _read_parameters(self) -> None:
        """The plant quantities the sensing map and the servos need, as the network states them
        (network/plant_facts.py): never looked up by a behavior type's name."""
        q = {name: float(s.single(f"the co-simulation's {name}")) for name, s in self.model.stated.items()}
        self.lift = q["lift_height"]
        self.contact_force = q["support_force"]
        self.bump_force = q["bump_force"]
        self.touch_force = q["touch_force"]     # vertical force that is terrain contact
        self.raise_speed = q["raise_speed"]
        self.lower_speed = q["lower_speed"]
        self.drive_speed = q["drive_speed"]
        self.seek_force = 2 * self.contact_force    # N, the servo's limit while a leg seeks contact
        self.posture = PostureSensing(PostureSettings(
            q["roll_target"], q["roll_tolerance"], q["pitch_tolerance"], q["pitch_max_correction"],
            q["clearance_min"], q["clearance_max"]))

    def _index_the_system(self, network: Network) -> None:
        """The compiled system's variables and command bits the master reads and writes each tick,
        looked up once, and the property monitors."""
        self.legs = list(network.robot.legs)
        self.frames = list(network.robot.frames)
        ix = self.ts.index
        self.var = {name: ix[name] for name in ix}
        self.stroke_top = self.ts.variables[ix[STROKE]].domain - 1    # the stroke's last level
        # the variables the sensing map writes, looked up once
        self.leg_vars = [(leg, *(ix[name] for name in leg_variables(leg))) for leg in network.robot.legs]
        self.stroke_var = ix[STROKE]
        self.raising: dict[int, float] = {}
        self.planted: set[int] = set()     # legs commanded down that found their load and now hold
        self.sensing = SensingMap(self.legs, SensingThresholds(self.contact_force, self.bump_force, self.lift,
                                                                      touch_force=self.touch_force),
                                  [list(legs) for legs in network.robot.frames.values()])
        obs = self.ts.observables

        # every actuator command the master reads, evaluated in one call per tick
        names = ([f"commands.leg[{leg}].{word}" for word in ("up", "down") + POSTURE for leg in self.legs] +
                 [f"commands.{drive}.advance_{f}" for drive in ("drive", "turn_drive") for f in self.frames])
        self.slot = {name: i for i, name in enumerate(names)}
        self.command_bits = bits_function([obs.get(name, FALSE) for name in names], "cosim commands")
        self.up_slot = {leg: self.slot[f"commands.leg[{leg}].up"] for leg in self.legs}
        self.down_slot = {leg: self.slot[f"commands.leg[{leg}].down"] for leg in self.legs}
        # turning: the joint runs between -turn (the outer end) and +turn (the inner end) at
        # turn_frame's rate, so the body's heading changes by ``turn`` every step and the joint's
        # ±7.5° is the parameter's limit, as the catalog says
        self.turn_top = self.ts.variables[ix[TURN]].domain - 1
        self.turn_inner = math.radians(float(self.model.stated["turn"].value))   # the joint at the inner end
        self.turn_rate = math.radians(float(self.model.stated["turn_rate"].value))
        self.turn_level = 0          # the abstract plant's turn position: 0 outer end, turn_top inner end
        self.monitors = [(n, guard_function(library_property(n, network, self.ts).expr, n)) for n in MONITORED]
        # the file's own state properties (always, never) are monitored beside the library's
        from ..properties.language import from_spec
        for spec in network.properties:
            if spec.kind in (SpecKind.ALWAYS, SpecKind.NEVER):
                own = from_spec(spec, network, self.ts)
                if own.expr is not None and own.constant_reason() is None:
                    self.monitors.append((own.name, guard_function(own.expr, own.name)))
        self.posture_vars = {bit: ix.get(f"posture.{bit}") for bit in ("roll_error", "pitch_error", "clearance_error")}

    # sensed readings -> the abstract plant's variables (plant.sensing)
    def quantize(self, r: Readings) -> dict[int, int]:
        values = {}
        loaded = []
        self.bumped, self.in_contact = {}, {}
        read, recovering, contact_force = self.sensing.read, self.sensing.recovering, self.contact_force
        load, lateral, height = r.load, r.lateral, r.foot_height
        for leg, h, gap, bump in self.leg_vars:
            reading = read(leg, load[leg], lateral[leg], height[leg])
            if load[leg] > contact_force:
                loaded.append(leg)
            values[h] = reading.h
            values[gap] = reading.gap
            values[bump] = reading.bump
            self.bumped[leg] = bool(reading.bump)
            self.in_contact[leg] = reading.contact and recovering(leg)
        values[self.stroke_var] = stroke_position(r.stroke, HALF_STEP, self.stroke_top)
        if self.turn_top:
            # the turn position moves in the abstract plant only when a turn completes
            if abs(r.turn - self.turn_inner) < 0.002:
                self.turn_level = self.turn_top
            elif abs(r.turn + self.turn_inner) < 0.002:
                self.turn_level = 0
            values[self.var[TURN]] = self.turn_level
        extensions = {leg: extension(self.robot, r.extension[leg]) for leg in self.legs}
        bits = self.posture.update(r.roll_deg, r.foot_in_body, extensions, loaded)
        if self.pitch_capped:
            bits["pitch_error"] = 0
        for bit, value in bits.items():
            if self.posture_vars[bit] is not None:
                values[self.posture_vars[bit]] = value
        return values

    def commanded(self, bits: tuple[bool, ...], actuator: str, word: str) -> bool:
        return bits[self.slot[f"commands.{actuator}.{word}"]]

    def commanded_posture(self, bits: tuple[bool, ...]) -> dict[str, list[int]]:
        """Per posture command, the legs it is commanded on."""
        return {kind: [leg for leg in self.legs if bits[self.slot[f"commands.leg[{leg}].{kind}"]]] for kind in POSTURE}

    def actuate(self, state, r, posture: dict[str, list[int]] | None = None,
                bits: tuple[bool, ...] | None = None) -> None:
        w = self.world
        dt = 1.0 / SENSING_HZ
        shift = {leg: 0.0 for leg in self.legs}
        bits = self.command_bits(state) if bits is None else bits
        posture = self.commanded_posture(bits) if posture is None else posture
        for kind in POSTURE:
            commanded = posture[kind]
            if commanded and not (kind == "pitch" and self.pitch_capped):
                for leg, rate in self.posture.rates(kind, {leg: r.foot_in_body[leg] for leg in commanded}).items():
                    shift[leg] += rate * dt
        travel = lambda q: within_travel(self.robot, q)  # noqa: E731 - targets live inside the legs' travel
        for leg in self.legs:
            target = self.raising.get(leg)
            finished = target is not None and abs(r.extension[leg] - target) < RAISE_DONE_M
            if finished:
                # the raise is done (at the limit, if the lift did not fit): as the abstract plant's
                # raise completing, it clears the bump the raise answered
                del self.raising[leg]
                self.sensing.raise_done(leg)
                target = None
            up, down = bits[self.up_slot[leg]], bits[self.down_slot[leg]]
            if up and down:      # the abstract plant moves a leg only on one of the two (its guards)
                up = down = False
            self.sensing.commanded(leg, up, down)
            if up and target is None and not finished:
                self.planted.discard(leg)
                self.raising[leg] = travel(r.extension[leg] + self.lift)
                w.set_leg_target(leg, self.raising[leg], self.raise_speed)
            elif target is not None:
                if shift[leg]:
                    self.raising[leg] = travel(target + shift[leg])
                    w.set_leg_target(leg, self.raising[leg], self.raise_speed)
            elif down and r.load[leg] <= self.contact_force:
                # lowering stops once the foot is loaded, as the abstract plant's lower does; a leg
                # seeking contact pushes with a limited force, so it finds the ground but cannot
                # jack the body up (at full force, legs of a rocking frame lift it in turn). A leg
                # seeking is no longer planted: the next time it is loaded it stops and holds there
                # (kept planted from an earlier landing, it went on pushing with the seeking force).
                self.planted.discard(leg)
                w.move_leg(leg, -self.lower_speed, r.extension[leg], self.seek_force)
            elif down and leg not in self.planted:
                self.planted.add(leg)
                w.set_leg_target(leg, r.extension[leg], 0.2)
            elif shift[leg]:
                self.planted.discard(leg)
                w.set_leg_target(leg, travel(w.targets[leg] + shift[leg]), 0.2)
            elif not down:
                self.planted.discard(leg)
                w.hold_leg(leg)
        inner, outer = self.frames[0], self.frames[1]
        if self.commanded(bits, "drive", f"advance_{inner}") and r.stroke < HALF_STEP:
            w.drive(self.drive_speed, r.stroke)
        elif self.commanded(bits, "drive", f"advance_{outer}") and r.stroke > -HALF_STEP:
            w.drive(-self.drive_speed, r.stroke)
        else:
            w.drive(0.0, r.stroke)
        if self.turn_top:
            goal = (self.turn_inner if self.commanded(bits, "turn_drive", f"advance_{inner}") else
                    -self.turn_inner if self.commanded(bits, "turn_drive", f"advance_{outer}") else None)
            if goal is not None and abs(goal - r.turn) >= 0.002:
                w.turn(math.copysign(min(self.turn_rate, 10 * abs(goal - r.turn)), goal - r.turn), r.turn)
            else:
                w.turn(0.0, r.turn)
        else:
            w.turn(0.0, r.turn)

    def run(self, seconds: float, progress=None) -> CosimResult:
        """Walk for ``seconds`` of simulated time; Ctrl-C ends the run early with what it has."""
        w, ts = self.world, self.ts
        per_sense = max(1, w.hz // SENSING_HZ)
        ticks_per_sense = ts.ticks_per_second // SENSING_HZ
        tick = 1 / SENSING_HZ
        heading, start = self._start_walk(w)
        self.pending_faults = list(self.faults)
        wall = time.perf_counter()
        controller = physics = monitoring = 0.0
        log = RunRecord(roll_target_deg=self.posture.s.roll_target_deg)
        truth = self._truth_monitors(w, tick)
        interrupted = False
        senses = int(seconds * SENSING_HZ)
        k = -1
        try:
            for k in range(senses):
                t0 = time.perf_counter()
                now = k / SENSING_HZ
                r = w.sense()
                tm = time.perf_counter()
                truth.update(now, w.ground_truth(r), r.extension)
                monitoring += time.perf_counter() - tm
                if truth.tipped or truth.stalled:
                    break
                self._inject(now, truth)
                self._control(k, now, r, log, tick, ticks_per_sense, progress, seconds)
                if k % (SENSING_HZ // 10) == 0:
                    w.update_tether(r.pitch_deg)
                t1 = time.perf_counter()
                for _ in range(per_sense):
                    w.step()
                controller += t1 - t0
                physics += time.perf_counter() - t1
        except KeyboardInterrupt:
            interrupted = True
        controller -= monitoring
        elapsed = time.perf_counter() - wall
        simulated = (k + 1) / SENSING_HZ if k >= 0 else 0.0
        limit = self.posture.s.max_pitch_correction_deg
        if log.max_correction > limit + 0.5:
            log.violations.append(f"pitch corrected by {log.max_correction:.1f}° in one step "
                                  f"(more than {limit:.0f}° is harmful)")
        truth.finish(simulated)
        result = self._result(log, truth, simulated, elapsed, interrupted, (controller, physics, monitoring),
                              heading, start)
        self.end_body = w.body_midpoint()
        w.close()
        return result

    def _inject(self, now: float, truth: TruthMonitors) -> None:
        """Each fault at its time: the tether cut (the world's), told to the monitors."""
        while self.pending_faults and self.pending_faults[0].at_s <= now + 1e-9:
            fault = self.pending_faults.pop(0)
            if self.world.tether_line is not None:
                self.world.cut_tether()
                truth.faulted(now, f"the tether cut ({fault})")

    def reflex_bound_s(self) -> float:
        """How long the bump reflex takes to answer a bump by rising a lift height: the raise at the
        free foot's speed, the servo reaching that speed, and a second's grace."""
        return self.lift / self.raise_speed + self.raise_speed / self.robot.leg_acceleration + 1.0

    def _truth_monitors(self, w: PhysicalFramewalker, tick: float) -> TruthMonitors:
        """Every ground-truth monitor of a run, with the robot's travel and the reflex's numbers."""
        s, robot = self.posture.s, self.robot
        actuators = ActuatorMonitor(actuator_limits(robot.leg_limits, self.legs, robot.stroke_limit,
                                                    robot.turn_limit_deg))
        bumps = BumpMonitor(robot.foot_radius, self.lift, self.reflex_bound_s(), top_of=w.obstacle_top)
        return TruthMonitors(dict(self.network.robot.frames), w.mass * 9.81, tick, s.roll_target_deg,
                             s.roll_tolerance_deg, s.pitch_tolerance_deg, robot.leg_limits, w.terrain.slope_at,
                             actuators=actuators, bumps=bumps)

    def _control(self, k: int, now: float, r, log: RunRecord, tick: float, ticks_per_sense: int, progress,
                 seconds: float) -> None:
        """One sensing period of the controller: the readings into the compiled network, the network
        run to the period's end, its decisions recorded and sent to the actuators."""
        engine, w = self.engine, self.world
        if self.noise is not None:
            self._add_noise(r)
        log.posture_bounds(now, r)
        engine.write(self.quantize(r))
        log.sensed_bumps(now, self.bumped)
        log.sensed_contacts(now, self.in_contact)
        engine.run(until=(k + 1) * ticks_per_sense)
        state = engine.state
        if engine.steps != log.steps_seen:
            log.step(now, engine.steps, w.body_midpoint())
            self.pitch_at_step_start, self.pitch_capped = r.pitch_deg, False
        self._cap_pitch(now, r, log)
        bits = self.command_bits(state)
        log.reactions(now, tick, lambda leg: bits[self.up_slot[leg]],
                      any(self.commanded(bits, "drive", f"advance_{f}") for f in self.frames))
        posture = self.commanded_posture(bits)
        log.corrections(now, posture, self.posture)
        log.monitors(now, state, self.monitors)
        if k % SAMPLE_EVERY == 0:
            log.samples.append(self._sample(now, r))
        if k % SENSING_HZ == 0:
            if ctrl_c_pending():        # a Ctrl-C whose exception a callback swallowed
                raise KeyboardInterrupt
            if progress is not None:
                progress(now, seconds)
        self.actuate(state, r, posture, bits)

    def _start_walk(self, w: PhysicalFramewalker) -> tuple[float, tuple]:
        """Put the drives at their start, pretension the tether, stand the robot up; its heading and
        place when the walk begins."""
        w.drive(0.0, w.sense().stroke)
        if self.turn_top:
            w.set_turn(-self.turn_inner)     # the abstract plant starts at the outer end of the turn
        w.update_tether(w.sense().pitch_deg, pretension=True)
        self.stand(w)
        heading = w.heading_deg()
        start = w.body_midpoint()
        self.pitch_at_step_start = w.sense().pitch_deg
        self.first_run_step = w.steps     # the walk's first physics step (the stand comes before it)
        return heading, start

    def _result(self, log: RunRecord, truth: TruthMonitors, simulated: float, elapsed: float, interrupted: bool,
                times: tuple[float, float, float], heading: float, start: tuple) -> CosimResult:
        """The run's metrics, from both sides: the controller's record and the physics' monitors."""
        w, (controller, physics, monitoring) = self.world, times
        events = sorted(log.events + truth.events, key=lambda e: e[0])
        account = truth.as_dict()
        account["settling"] = self.settling.as_dict()
        account["faults"] = [str(f) for f in self.faults]
        return CosimResult(self.scenario.name, self.seed, simulated, truth.walked_m,
                           self.engine.steps, log.max_roll, log.max_pitch, truth.tipped, log.violations,
                           simulated / max(elapsed, 1e-9), log.samples, events, log.step_times,
                           log.step_places, log.max_correction, interrupted, controller, physics, w.hz,
                           w.heading_deg() - heading, account, truth.violations(),
                           self._disagreements(log, truth), truth.stalled,
                           math.dist(w.body_midpoint(), start), log.bumps, monitoring,
                           self.settling.findings() + truth.findings())

    @staticmethod
    def _disagreements(log: RunRecord, truth: TruthMonitors) -> list[str]:
        """Where the controller's monitors and the physics' say different things: findings, either way."""
        out = []
        for name, physical in (("frame-safety", truth.frame_safety), ("static-stability", truth.static)):
            believed = any(v.startswith(name) for v in log.violations)
            if physical.violated and not believed:
                out.append(f"{name}: violated in the physics at {physical.first_violation:.2f} s "
                           f"({physical.longest_s:.2f} s at worst) while the controller's monitor held")
            elif believed and not physical.violated:
                out.append(f"{name}: the controller's monitor failed but the physics shows no episode over "
                           f"{physical.grace_s:g} s")
        for contact in truth.contacts:
            # sensed within two sensing periods of the physical contact (or already being sensed)
            near = [1 for leg, on, off in log.sensed if leg == contact.leg and on <= contact.t + 0.017
                    and (off is None or off > contact.t)]
            if not near:
                out.append(f"leg {contact.leg} touched terrain at {contact.t:.2f} s while its frame moved; "
                           f"the controller sensed no contact within two sensing periods")
        return out

    def _cap_pitch(self, now: float, r, log: RunRecord) -> None:
        """Hold pitch corrections for the rest of a step once its pitch has changed by max_correction."""
        correction = abs(r.pitch_deg - self.pitch_at_step_start)
        log.max_correction = max(log.max_correction, correction)
        if correction >= self.posture.s.max_pitch_correction_deg and not self.pitch_capped:
            self.pitch_capped = True
            log.event(now, "pitch-capped", f"pitch corrections held until the next step after {correction:.1f}°")

    def stand(self, w: PhysicalFramewalker) -> None:
        """Put the robot down on eight loaded feet before the controller starts.

        It is placed parallel to the terrain with its feet at the surface's mean
        height; on rough ground some feet hang, so each unloaded leg is lowered until
        it carries load, then everything settles for a second.
        """
        settling = self.settling = SettlingMonitor(1.0 / SENSING_HZ)
        for _ in range(3 * SENSING_HZ):
            r = w.sense()
            settling.update(w.ground_truth(r))
            hanging = [leg for leg in self.legs if r.load[leg] <= self.contact_force]
            for leg in self.legs:
                if leg in hanging:
                    w.move_leg(leg, -self.lower_speed, r.extension[leg], self.seek_force)
                else:
                    w.hold_leg(leg)
            for _ in range(max(1, w.hz // SENSING_HZ)):
                w.step()
            if not hanging:
                break
        r = w.sense()
        for leg in self.legs:
            w.set_leg_target(leg, r.extension[leg], 0.2)
        per_sense = max(1, w.hz // SENSING_HZ)
        for k in range(w.hz):
            w.step()
            if k % per_sense == per_sense - 1:
                settling.update(w.ground_truth(w.sense()))

    def _add_noise(self, r) -> None:
        s = self.noise_model
        if len(self._normals) < 2 * len(self.legs) + 2:
            self._normals = self.noise.standard_normal((2 * len(self.legs) + 2) * SENSING_HZ).tolist()[::-1]
        take = self._normals.pop
        for leg in self.legs:
            r.load[leg] += take() * s.load_n
            r.lateral[leg] = abs(r.lateral[leg] + take() * s.lateral_n)
        r.roll_deg += take() * s.inclinometer_deg
        r.pitch_deg += take() * s.inclinometer_deg

    def _sample(self, now: float, r) -> dict:
        return {"t": round(now, 3), "stroke": round(r.stroke, 4), "roll": round(r.roll_deg, 3),
                "pitch": round(r.terrain_pitch_deg, 3), "y": round(r.body_y, 4),
                "pitch_estimate": (round(self.posture.estimate.pitch_error_deg, 3)
                                   if self.posture.estimate.pitch_error_deg is not None else None),
                "extension": [round(extension(self.robot, r.extension[leg]), 4) for leg in self.legs],
                "foot": [round(r.foot_height[leg], 4) for leg in self.legs],
                "load": [round(r.load[leg], 1) for leg in self.legs]}


TRACE_SCHEMA = "gaitnet.cosim-trace"


def trace_text(network: Network, result: CosimResult) -> str:
    """A co-simulation run as JSON lines: a header, the 10 Hz samples, the events, the metrics.

    Two runs of the same scenario and seed give the same lines except the wall-clock
    fields of the metrics (``real_time_factor``, ``wall_seconds``, ``controller_share``, ``monitor_share``).
    """
    lines = [json.dumps({"schema": TRACE_SCHEMA, "version": 1, "scenario": result.scenario, "seed": result.seed,
                         "network": network.name, "fingerprint": fingerprint(network),
                         "sensing_hz": SENSING_HZ, "physics_hz": result.physics_hz}, sort_keys=True)]
    lines += [json.dumps({"sample": row}, sort_keys=True) for row in result.samples]
    lines += [json.dumps({"event": {"t": t, "kind": kind, "words": words}}, sort_keys=True)
              for t, kind, words in result.events]
    lines.append(json.dumps({"metrics": result.as_dict()}, sort_keys=True))
    return "\n".join(lines) + "\n"
