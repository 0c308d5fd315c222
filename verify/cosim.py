"""Co-simulation: the compiled network drives the pybullet framewalker.

The transition system is the one the checker checks (the network compiled with
the abstract framewalker); here its plant commands never fire. Instead, at
every 120 Hz sensing tick the master reads the physical sensors, writes the
abstract plant variables they amount to (a foot's level, whether it is loaded
or bumped, the stroke position), lets the engine run the behaviors up to that
instant, and turns the behaviors' actuator commands into servo set-points:

* ``up`` on a leg starts a raise by the lift height (the servo finishes it);
* ``down`` lowers the leg at the contact-seeking speed while it is commanded;
* otherwise the leg holds its position;
* ``advance_F`` on the drive translates frame F forward at the drive speed.

The safety properties are monitored on the same state at every tick.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

from network import Network
from plant.framewalker import AbstractFramewalker
from plant.physical import PHYSICS_HZ, PhysicalFramewalker, Terrain
from plant.robot import RobotParameters
from semantics.compile import CompileOptions, compile_network
from semantics.engine import Engine, step_commands
from semantics.expr import guard_function

from .properties import library_property

SENSING_HZ = 120
HALF_STEP = 0.61    # the 1.22 m stroke runs between -0.61 and +0.61 m; the body advances 0.61 m a step
MONITORED = ("frame-safety", "leg-exclusion", "static-stability")


@dataclass(frozen=True)
class Scenario:
    name: str
    terrain: Terrain
    doc: str


SCENARIOS = {
    "flat": Scenario("flat", Terrain("flat"), "level ground"),
    "slope": Scenario("slope", Terrain("slope", slope_deg=20.0), "a 20° descent with the tether paid out"),
    # a 0.2 m rock in the path of inner leg 0, which skims 0.15 m above the ground (Figure 4)
    "leg-bump": Scenario("leg-bump", Terrain("flat", rocks=((-0.6, 1.05, 0.2),)),
                         "a raised leg hits a rock while the body advances"),
}


@dataclass
class CosimResult:
    scenario: str
    simulated_seconds: float
    distance_m: float
    steps: int
    max_abs_roll_deg: float
    max_abs_pitch_deg: float
    tipped: str | None
    violations: list[str]
    real_time_factor: float
    samples: list[tuple[float, dict[int, float]]] = field(default_factory=list)
    bumps: list[tuple[float, int, float]] = field(default_factory=list)  # (time, leg, reaction s)

    @property
    def speed_m_per_min(self) -> float:
        return self.distance_m / (self.simulated_seconds / 60) if self.simulated_seconds else 0.0

    def as_dict(self) -> dict:
        return {"scenario": self.scenario, "simulated_minutes": round(self.simulated_seconds / 60, 3),
                "distance_m": round(self.distance_m, 3), "speed_m_per_min": round(self.speed_m_per_min, 3),
                "steps": self.steps, "max_abs_roll_deg": round(self.max_abs_roll_deg, 2),
                "max_abs_pitch_deg": round(self.max_abs_pitch_deg, 2), "tipped": self.tipped,
                "violations": self.violations, "real_time_factor": round(self.real_time_factor, 1),
                "bumps": [{"t": round(t, 3), "leg": leg, "reaction_s": round(dt, 4)} for t, leg, dt in self.bumps],
                "bump_reaction_s_max": round(max((dt for _, _, dt in self.bumps), default=0.0), 4) if self.bumps else None}


class CoSimulation:
    def __init__(self, network: Network, scenario: Scenario, robot: RobotParameters = RobotParameters()) -> None:
        self.network, self.scenario = network, scenario
        self.model = AbstractFramewalker(network)
        self.ts = compile_network(network, self.model, CompileOptions())
        self.engine = Engine(self.ts, None, (), None, step_commands(self.ts, network), controller_only=True)
        self.world = PhysicalFramewalker(scenario.terrain, robot)
        timings = self.model.timings()
        self.lift = timings["lift_height"]
        params = lambda kind, key, default: self.model._param(kind, key, default=default)  # noqa: E731
        self.contact_force = params("contact_foot", "contact_force", 500.0)
        self.bump_force = params("free_foot", "bump_force", 4.4)
        self.raise_speed = params("free_foot", "raise_speed", 0.1)
        self.lower_speed = params("contact_foot", "lower_speed", 0.1)
        self.drive_speed = params("move_frame", "speed", 0.019)
        self.legs = list(network.robot.legs)
        self.frames = list(network.robot.frames)
        ix = self.ts.index
        self.var = {name: ix[name] for name in ix}
        self.S = self.ts.variables[ix["frame.stroke"]].domain - 1
        self.raising: dict[int, float] = {}
        obs = self.ts.observables
        self.up = {leg: guard_function(obs.get(f"commands.leg[{leg}].up", _false()), f"up{leg}") for leg in self.legs}
        self.down = {leg: guard_function(obs.get(f"commands.leg[{leg}].down", _false()), f"down{leg}")
                     for leg in self.legs}
        self.advance = {f: guard_function(obs.get(f"commands.drive.advance_{f}", _false()), f"adv{f}")
                        for f in self.frames}
        self.monitors = [(n, guard_function(library_property(n, network, self.ts).expr, n)) for n in MONITORED]

    # sensed readings -> the abstract plant's variables
    def quantize(self, r) -> dict[int, int]:
        values = {}
        for leg in self.legs:
            if r.load[leg] > self.contact_force:
                h, gap = 0, 0
            elif r.foot_height[leg] < 0.04:
                h, gap = 0, 1
            elif r.foot_height[leg] < 1.5 * self.lift:
                h, gap = 1, 0
            else:
                h, gap = 2, 0
            bump = int(h >= 1 and r.lateral[leg] > self.bump_force)
            values[self.var[f"leg.h[{leg}]"]] = h
            values[self.var[f"leg.gap[{leg}]"]] = gap
            values[self.var[f"leg.bump[{leg}]"]] = bump
        if r.stroke >= HALF_STEP - 0.002:
            p = self.S
        elif r.stroke <= -HALF_STEP + 0.002:
            p = 0
        else:
            p = min(self.S - 1, max(1, 1 + int((r.stroke + HALF_STEP) / (2 * HALF_STEP) * (self.S - 1))))
        values[self.var["frame.stroke"]] = p
        return values

    def actuate(self, state, r) -> None:
        w = self.world
        for leg in self.legs:
            target = self.raising.get(leg)
            if target is not None and abs(r.extension[leg] - target) < 0.004:
                del self.raising[leg]
                target = None
            if self.up[leg](state) and target is None:
                self.raising[leg] = r.extension[leg] + self.lift
                w.set_leg_target(leg, self.raising[leg], self.raise_speed)
            elif target is None:
                if self.down[leg](state):
                    w.move_leg(leg, -self.lower_speed)
                else:
                    w.hold_leg(leg)
        inner, outer = self.frames[0], self.frames[1]
        if self.advance[inner](state) and r.stroke < HALF_STEP:
            w.drive(self.drive_speed)
        elif self.advance[outer](state) and r.stroke > -HALF_STEP:
            w.drive(-self.drive_speed)
        else:
            w.drive(0.0)
        w.turn(0.0)

    def run(self, seconds: float, progress=None) -> CosimResult:
        w, ts, engine = self.world, self.ts, self.engine
        per_sense = PHYSICS_HZ // SENSING_HZ
        ticks_per_sense = ts.ticks_per_second // SENSING_HZ
        for leg in self.legs:
            w.hold_leg(leg)
        w.drive(0.0)
        for _ in range(PHYSICS_HZ):       # settle on eight feet before the controller starts
            w.step()
        start_y = w.body_midpoint_y()
        wall = time.perf_counter()
        max_roll = max_pitch = 0.0
        tipped, violations = None, []
        samples = []
        bumps: list[tuple[float, int, float]] = []
        touching: dict[int, float] = {}     # leg -> time its lateral load first passed the threshold
        senses = int(seconds * SENSING_HZ)
        for k in range(senses):
            r = w.sense()
            max_roll, max_pitch = max(max_roll, abs(r.roll_deg)), max(max_pitch, abs(r.pitch_deg))
            if abs(r.roll_deg) > 30 or abs(r.pitch_deg) > 30:
                tipped = f"tipped over at {k / SENSING_HZ:.1f} s (roll {r.roll_deg:.1f}°, pitch {r.pitch_deg:.1f}°)"
                break
            now = k / SENSING_HZ
            for leg in self.legs:
                if r.lateral[leg] > self.bump_force and r.foot_height[leg] > 0.04:
                    touching.setdefault(leg, now)
                elif leg in touching and r.lateral[leg] <= self.bump_force:
                    del touching[leg]
            engine.write(self.quantize(r))
            engine.run(until=(k + 1) * ticks_per_sense)
            state = engine.state
            # the reflex has reacted once the leg is commanded up and the drive is off
            for leg, since in list(touching.items()):
                moving = any(adv(state) for adv in self.advance.values())
                if self.up[leg](state) and not moving and not any(b[1] == leg and b[0] == since for b in bumps):
                    bumps.append((since, leg, now + 1 / SENSING_HZ - since))
            for name, holds in self.monitors:
                if not holds(state):
                    text = f"{name} at {k / SENSING_HZ:.2f} s"
                    if not any(v.startswith(name) for v in violations):
                        violations.append(text)
            if k % 12 == 0:                       # 10 Hz samples for plots
                samples.append((k / SENSING_HZ, dict(r.foot_height)))
            if k % SENSING_HZ == 0 and progress is not None:
                progress(k / SENSING_HZ, seconds)
            self.actuate(state, r)
            for _ in range(per_sense):
                w.step()
        elapsed = time.perf_counter() - wall
        simulated = (k + 1) / SENSING_HZ if senses else 0.0
        result = CosimResult(self.scenario.name, simulated, w.body_midpoint_y() - start_y, engine.steps, max_roll,
                             max_pitch, tipped, violations, simulated / max(elapsed, 1e-9), samples, bumps)
        w.close()
        return result


def _false():
    from semantics.expr import FALSE
    return FALSE
