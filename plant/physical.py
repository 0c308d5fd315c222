"""The pybullet framewalker: the robot of ``plant.robot`` on a terrain, with its sensors
and servos.

This module is only physics: it knows nothing of behaviors. ``sense`` returns
the raw readings (per-leg vertical and lateral foot load from the contact
points, foot height above the terrain, leg extension, stroke and turn
positions, the inclinometer's roll and pitch, the feet's positions in the body
frame as the encoders give them); the actuator methods take leg, drive and
turn commands; ``step`` advances the world by one physics step. The
co-simulation master (``verify.cosim``) turns readings into the compiled
network's sensed variables and the network's actuator commands into calls here.

Practices for a reproducible pybullet world: DIRECT mode, a fixed time step, 50 solver
iterations, ``deterministicOverlappingPairs``, a fresh connection per run,
compliant feet, friction set on both bodies, joints looked up by name, the
tether force re-applied after every step, a heightfield offset by its centre.
"""

from __future__ import annotations

import math
import os
import tempfile
import time
from dataclasses import dataclass, field

from .posture import plane_slopes
from .robot import INNER_LEGS, OUTER_LEGS, RobotParameters, urdf, within_travel
from .servo import TrapezoidalProfile
from .terrain import Rock, Terrain
from .tether import Tether, TetherParameters

__all__ = ["PHYSICS_HZ", "ActuatorCommand", "PhysicalFramewalker", "Readings", "Rock", "Terrain", "Truth", "replay_open_loop"]

MOTOR, FORCE, RESET = "motor", "force", "reset"   # what a tape holds: motor commands, the tether, joint resets
PHYSICS_HZ = 120      # one physics step per sensing tick; 240 Hz gives the same metrics (docs/cosim.md)
ROCK_DENSITY = 2000.0    # kg/m³, for loose rocks
SUPPORT_N = 200.0        # N, a foot carrying more supports the body (contact_foot's default threshold)
TETHER_HEIGHT = 1.0      # m above the terrain at which the tether's anchor holds the line


POSITION, VELOCITY, HOLD = "position", "velocity", "hold"


@dataclass(frozen=True)
class ActuatorCommand:
    """What an actuator was last told, as the caller asked it (a position is kept as requested, even
    past the joint's travel, so that a monitor can compare the request with what the joint did).

    ``kind`` is ``position`` (go to ``value`` at ``speed``), ``velocity`` (run at ``value``, with at
    most ``force``) or ``hold`` (stay at ``value``)."""

    kind: str
    value: float
    speed: float = 0.0
    force: float = 0.0


@dataclass
class Readings:
    load: dict[int, float] = field(default_factory=dict)        # N, normal force at the foot
    lateral: dict[int, float] = field(default_factory=dict)     # N, tangential force at the foot
    foot_height: dict[int, float] = field(default_factory=dict)  # m above the terrain
    extension: dict[int, float] = field(default_factory=dict)   # leg joint position (m, + is up)
    foot_in_body: dict[int, tuple[float, float, float]] = field(default_factory=dict)  # from the encoders
    stroke: float = 0.0
    turn: float = 0.0
    roll_deg: float = 0.0        # inclinometer: about the body's Y axis, + when the +X side is up
    pitch_deg: float = 0.0       # inclinometer: about the body's X axis, + when the front (+Y) is up
    terrain_roll_deg: float = 0.0    # ground truth: the body's roll relative to the terrain beneath it
    terrain_pitch_deg: float = 0.0   # ground truth: the body's pitch relative to the terrain beneath it
    support_pitch_deg: float = 0.0   # ground truth: the body's pitch relative to its supporting feet's plane
    body_x: float = 0.0
    body_y: float = 0.0
    body_z: float = 0.0
    stroke_velocity: float = 0.0     # m/s, the drive joint's speed (+: the inner frame goes forward)
    turn_velocity: float = 0.0       # rad/s, the turn joint's


@dataclass
class Truth:
    """What the physics says, independent of any sensor model or the controller: exact forces,
    feet against the terrain, where the weight is and where it is held."""

    load: dict[int, float]                      # N, normal force at each foot (no sensor noise)
    lateral: dict[int, float]                   # N, tangential force at each foot
    foot_height: dict[int, float]               # m, the foot's bottom above the terrain
    contacts: dict[int, tuple[float, float, float]]   # force-weighted contact point of each touching foot
    feet: dict[int, tuple[float, float, float]]       # each foot sphere's centre (world)
    com: tuple[float, float, float]             # the whole robot's centre of mass (world)
    pull: tuple[float, float, float]            # the tether's force on the robot (world, N)
    tension: float                              # N
    stroke_velocity: float
    turn_velocity: float
    roll_deg: float                             # exact, gravity-relative
    pitch_deg: float
    terrain_roll_deg: float
    terrain_pitch_deg: float
    body: tuple[float, float, float]            # midway between the frames' centres
    support_pitch_deg: float = 0.0              # against the plane of the feet carrying load
    # per actuator ("leg_0".."leg_7", "stroke", "turn"): the last command, the joint's position and speed
    commands: dict[str, ActuatorCommand] = field(default_factory=dict)
    joints: dict[str, tuple[float, float]] = field(default_factory=dict)
    # per robot link other than a foot ("outer_frame", "carriage", "inner_frame") touching terrain or a
    # rock: the normal force (N) and where (world)
    body_contacts: dict[str, tuple[float, tuple[float, float, float]]] = field(default_factory=dict)


class PhysicalFramewalker:
    def __init__(self, terrain: Terrain = Terrain(), robot: RobotParameters = RobotParameters(),
                 tether: bool = True, gui: bool = False, physics_hz: int = PHYSICS_HZ,
                 start_roll_deg: float | None = None) -> None:
        """``start_roll_deg``: None puts the body down parallel to the terrain; a number puts it
        down at that gravity-relative roll (levelled, as the roll behavior holds it), its pitch
        along the path and each leg extended to reach the ground, as far as the legs' travel allows."""
        import pybullet as pb
        self.hz = physics_hz
        self.pb, self.terrain, self.robot, self.tether = pb, terrain, robot, tether
        self.surface = terrain.surface
        # GUI only to watch: the run is the same, stepped by the same fixed time step
        self.client = pb.connect(pb.GUI if gui else pb.DIRECT)
        if self.client < 0:
            raise RuntimeError("pybullet could not open its window (is there a display?)")
        c = self.client
        pb.resetSimulation(physicsClientId=c)
        pb.setPhysicsEngineParameter(fixedTimeStep=1.0 / physics_hz, numSolverIterations=50,
                                     deterministicOverlappingPairs=1, physicsClientId=c)
        pb.setGravity(0, 0, -9.81, physicsClientId=c)
        self.ground = self._ground()
        self.obstacles = [self.ground]
        self.loose: list[int] = []
        for rock in terrain.all_rocks():
            self._place(rock)
        self._load_robot(robot, start_roll_deg)
        self.targets = {leg: pb.getJointState(self.body, j, physicsClientId=c)[0] for leg, j in self.leg_joint.items()}
        self.holds: dict[str, float | None] = {}   # per drive joint: where it was stopped and is held
        self.commands: dict[str, ActuatorCommand] = {}     # per actuator, what it was last told (``ActuatorCommand``)
        # the base's and every link's mass, in the order of ``[-1] + joints`` (the centre of mass needs them)
        self.masses = [pb.getDynamicsInfo(self.body, i, physicsClientId=c)[0] for i in [-1] + list(self.joints.values())]
        self.mass = sum(self.masses)
        self.steps = 0
        self._pull = (0.0, 0.0, 0.0)
        self.tether_line = self._tether(TetherParameters()) if tether else None
        # with a list here, everything sent to the world is kept per step (``replay_open_loop``)
        self.tape: list[list[tuple]] | None = None
        self._pending: list[tuple] = []

    def _load_robot(self, robot: RobotParameters, start_roll_deg: float | None) -> None:
        """The robot from its URDF, set down on the terrain with its legs at their start positions
        and every joint's motor released (the servos drive them from here)."""
        pb, c, terrain = self.pb, self.client, self.terrain
        with tempfile.NamedTemporaryFile("w", suffix=".urdf", delete=False) as handle:
            handle.write(urdf(robot))
            path = handle.name
        # the body starts parallel to the terrain at the origin, its feet just touching
        tilt = self._tilt(0.0, 0.0) if start_roll_deg is None else self._levelled(start_roll_deg)
        normal = self._normal(tilt)
        lift = robot.leg_travel + robot.foot_radius - 0.25
        origin = [0.0, 0.0, terrain.height(0.0, 0.0)]
        self.body = pb.loadURDF(path, [o + lift * n for o, n in zip(origin, normal)], baseOrientation=tilt,
                                physicsClientId=c)
        os.unlink(path)
        self.joints = {pb.getJointInfo(self.body, i, physicsClientId=c)[1].decode(): i
                       for i in range(pb.getNumJoints(self.body, physicsClientId=c))}
        self.leg_joint = {leg: self.joints[f"leg_joint_{leg}"] for leg in INNER_LEGS + OUTER_LEGS}
        self.leg_order = list(self.leg_joint)
        self.leg_of_link = {j: leg for leg, j in self.leg_joint.items()}
        self._leg_links = [self.leg_joint[leg] for leg in self.leg_order]
        self._sensed_joints = self._leg_links + [self.joints["stroke"], self.joints["turn"]]
        self.inner_link = self.joints["turn"]
        self.link_names = {-1: "outer_frame", self.joints["stroke"]: "carriage", self.inner_link: "inner_frame"}
        self._touched: dict[str, tuple[float, tuple[float, float, float]]] = {}
        self._pressed: dict[int, int] = {}
        for leg, j in self.leg_joint.items():
            pb.changeDynamics(self.body, j, lateralFriction=robot.friction, contactStiffness=robot.contact_stiffness,
                              contactDamping=robot.contact_damping, physicsClientId=c)
        self._sent: dict[int, tuple] = {}
        self.profiles: dict[int, TrapezoidalProfile] = {}      # legs moving to a position target
        self.goals: dict[int, tuple[float, float]] = {}        # their target and speed
        for name, j in self.joints.items():
            pb.setJointMotorControl2(self.body, j, pb.VELOCITY_CONTROL, targetVelocity=0, force=0, physicsClientId=c)
        # legs start extended by what the frames' heights need; the inner frame is higher
        for leg in INNER_LEGS:
            pb.resetJointState(self.body, self.leg_joint[leg], 0.25 - robot.frame_gap, physicsClientId=c)
        for leg in OUTER_LEGS:
            pb.resetJointState(self.body, self.leg_joint[leg], 0.25, physicsClientId=c)
        pb.resetJointState(self.body, self.joints["stroke"], -robot.stroke_limit + 0.09, physicsClientId=c)
        if start_roll_deg is not None:
            self._reach_ground()

    # --- building the world ----------------------------------------------------------
    def _tilt(self, x: float, y: float):
        """The orientation of a body lying on the terrain at (x, y), unturned.

        Built from the height function's own normal (its Z axis) and the path's
        tangent (its Y axis), so a plane simulated as a plane is exactly the surface
        ``Terrain.height`` describes, whatever the slope and cross-slope.
        """
        n = self.terrain.normal(x, y)
        # Y: the path direction (+Y) projected into the tangent plane
        yx, yy, yz = -n[0] * n[1], 1.0 - n[1] * n[1], -n[2] * n[1]
        norm = math.sqrt(yx * yx + yy * yy + yz * yz)
        yx, yy, yz = yx / norm, yy / norm, yz / norm
        xx, xy, xz = yy * n[2] - yz * n[1], yz * n[0] - yx * n[2], yx * n[1] - yy * n[0]   # Y × Z
        return _quaternion(((xx, yx, n[0]), (xy, yy, n[1]), (xz, yz, n[2])))

    def _levelled(self, roll_deg: float):
        """The orientation at the start with the given roll to gravity, the Y axis along the path's slope."""
        dz = self.terrain.height(0.0, 0.05) - self.terrain.height(0.0, -0.05)
        ty = (0.0, 0.1 / math.hypot(0.1, dz), dz / math.hypot(0.1, dz))
        x0 = (1.0, 0.0, 0.0)
        z0 = (0.0, -ty[2], ty[1])                   # X0 × Y
        r = math.radians(roll_deg)
        x = tuple(math.cos(r) * a + math.sin(r) * b for a, b in zip(x0, z0))
        z = tuple(math.cos(r) * b - math.sin(r) * a for a, b in zip(x0, z0))
        return _quaternion(((x[0], ty[0], z[0]), (x[1], ty[1], z[1]), (x[2], ty[2], z[2])))

    def _reach_ground(self) -> None:
        """Extend or retract each leg until its foot touches the terrain below it, within its travel;
        then lift the whole body if a foot would still be in the ground."""
        pb, c = self.pb, self.client
        low, high = self.robot.leg_limits
        for _ in range(3):
            r = self.sense(truth=False)
            for leg, j in self.leg_joint.items():
                q = pb.getJointState(self.body, j, physicsClientId=c)[0]
                pb.resetJointState(self.body, j, min(high, max(low, q - r.foot_height[leg] + 0.002)),
                                   physicsClientId=c)
        r = self.sense(truth=False)
        sunk = -min(r.foot_height.values())
        if sunk > 0:
            position, orientation = pb.getBasePositionAndOrientation(self.body, physicsClientId=c)
            pb.resetBasePositionAndOrientation(self.body, (position[0], position[1], position[2] + sunk + 0.002),
                                               orientation, physicsClientId=c)

    def _ground(self) -> int:
        pb, c, t = self.pb, self.client, self.terrain
        if t.planar:
            tilt = self._tilt(0.0, 0.0)
            normal = self._normal(tilt)
            plane = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=[50, 50, 0.5], physicsClientId=c)
            ground = pb.createMultiBody(0, plane, basePosition=[-0.5 * n for n in normal], baseOrientation=tilt,
                                        physicsClientId=c)
        else:
            field_ = self.surface.samples
            shape = pb.createCollisionShape(pb.GEOM_HEIGHTFIELD, meshScale=[field_.resolution, field_.resolution, 1],
                                            heightfieldData=field_.data, numHeightfieldRows=field_.columns,
                                            numHeightfieldColumns=field_.rows, physicsClientId=c)
            ground = pb.createMultiBody(0, shape, basePosition=field_.centre, physicsClientId=c)
        pb.changeDynamics(ground, -1, lateralFriction=t.friction, physicsClientId=c)
        return ground

    def _place(self, rock: Rock) -> None:
        pb, c, t = self.pb, self.client, self.terrain
        half = rock.tall / 2
        shape = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=[rock.size / 2, rock.size / 2, half],
                                        physicsClientId=c)
        tilt = self._tilt(rock.x, rock.y)
        normal = self._normal(tilt)
        base = [rock.x + normal[0] * half, rock.y + normal[1] * half, t.height(rock.x, rock.y) + normal[2] * half + 0.002]
        mass = ROCK_DENSITY * rock.size ** 2 * rock.tall if rock.loose else 0.0
        body = pb.createMultiBody(mass, shape, basePosition=base, baseOrientation=tilt, physicsClientId=c)
        pb.changeDynamics(body, -1, lateralFriction=1.0, physicsClientId=c)   # rock, whatever it lies on
        self.obstacles.append(body)
        if rock.loose:
            self.loose.append(body)

    def _normal(self, quaternion) -> list[float]:
        m = self.pb.getMatrixFromQuaternion(quaternion)
        return [m[2], m[5], m[8]]

    def close(self) -> None:
        try:
            self.pb.disconnect(self.client)
        except Exception:  # noqa: BLE001 - already closed
            pass

    # --- actuators ----------------------------------------------------------------------
    def _command(self, joint: int, mode: int, **kw: float) -> None:
        """Send a motor command unless the joint already has exactly this one (they persist)."""
        key = (mode, tuple(kw.items()))      # callers pass their keywords in one order
        if self._sent.get(joint) == key:
            return
        self._sent[joint] = key
        self.pb.setJointMotorControl2(self.body, joint, mode, physicsClientId=self.client, **kw)
        if self.tape is not None:
            self._pending.append((MOTOR, joint, mode, kw))

    def hold_leg(self, leg: int) -> None:
        """Hold the leg on its target (a profile under way finishes first)."""
        previous = self.commands.get(f"leg_{leg}")
        if previous is None or previous.kind != POSITION or leg not in self.profiles:
            self.commands[f"leg_{leg}"] = ActuatorCommand(HOLD, self.targets[leg])
        if leg in self.profiles:
            self.goals[leg] = (self.targets[leg], self.goals.get(leg, (0.0, 0.2))[1])
        else:
            self._command(self.leg_joint[leg], self.pb.POSITION_CONTROL, targetPosition=self.targets[leg],
                          maxVelocity=0.2, force=20000)

    def move_leg(self, leg: int, velocity: float, position: float | None = None, force: float = 20000.0) -> None:
        """Velocity servo (+ raises the foot) with at most ``force``; the hold target follows the leg."""
        pb = self.pb
        self.profiles.pop(leg, None)
        self.goals.pop(leg, None)
        self._command(self.leg_joint[leg], pb.VELOCITY_CONTROL, targetVelocity=velocity, force=force)
        if position is None:
            position = pb.getJointState(self.body, self.leg_joint[leg], physicsClientId=self.client)[0]
        self.targets[leg] = position
        self.commands[f"leg_{leg}"] = ActuatorCommand(VELOCITY, velocity, abs(velocity), force)

    def set_leg_target(self, leg: int, position: float, speed: float) -> None:
        """Move the leg to ``position`` along a trapezoidal profile; a position past the leg's travel
        is brought inside it (``robot.within_travel``) and recorded as asked."""
        self.commands[f"leg_{leg}"] = ActuatorCommand(POSITION, position, speed)
        self.targets[leg] = position = within_travel(self.robot, position)
        if leg not in self.profiles:
            now = self.pb.getJointState(self.body, self.leg_joint[leg], physicsClientId=self.client)[0]
            self.profiles[leg] = TrapezoidalProfile(now)
        self.goals[leg] = (position, speed)

    def drive(self, velocity: float, position: float) -> None:
        """Run the drive at ``velocity``; at zero it holds where it stopped (the drive's brake)."""
        self._run_or_hold("stroke", velocity, position)

    def turn(self, velocity: float, position: float) -> None:
        """Turn the inner frame at ``velocity`` (rad/s); at zero it holds where it stopped."""
        self._run_or_hold("turn", velocity, position)

    def _run_or_hold(self, joint: str, velocity: float, position: float) -> None:
        pb, j = self.pb, self.joints[joint]
        if velocity:
            self.commands[joint] = ActuatorCommand(VELOCITY, velocity, abs(velocity), 40000.0)
            self.holds[joint] = None
            self._command(j, pb.VELOCITY_CONTROL, targetVelocity=velocity, force=40000)
        elif self.holds.get(joint) is None:
            self.commands[joint] = ActuatorCommand(HOLD, position)
            self.holds[joint] = position
            self._command(j, pb.POSITION_CONTROL, targetPosition=position, maxVelocity=0.05, force=40000)

    def set_turn(self, angle: float) -> None:
        """Place the turn joint before the run starts (the frames' relative heading, radians)."""
        self.pb.resetJointState(self.body, self.joints["turn"], angle, physicsClientId=self.client)
        self.holds["turn"] = None
        if self.tape is not None:
            self._pending.append((RESET, self.joints["turn"], angle, None))

    def heading_deg(self) -> float:
        """The outer frame's heading about the vertical (0: downhill along +Y)."""
        orientation = self.pb.getBasePositionAndOrientation(self.body, physicsClientId=self.client)[1]
        m = self.pb.getMatrixFromQuaternion(orientation)
        return math.degrees(math.atan2(-m[1], m[4]))

    # --- the world ----------------------------------------------------------------------
    def _tether(self, parameters: TetherParameters) -> Tether:
        """A line to an anchor at the higher end of the path: behind on a descent, ahead on an ascent."""
        t, d = self.terrain, parameters.anchor_distance
        ahead = t.height(0.0, d) > t.height(0.0, -d) + 1e-9
        y = d if ahead else -d
        anchor = (0.0, y, t.height(0.0, y) + TETHER_HEIGHT)
        return Tether(anchor, self._attach(), self.mass * 9.81, ahead, parameters)

    def _attach(self) -> tuple[float, float, float]:
        return tuple(self.pb.getLinkState(self.body, self.inner_link, physicsClientId=self.client)[0])

    def update_tether(self, pitch_deg: float, pretension: bool = False) -> None:
        """The winch's tension set-point for the robot's sensed pitch (plant.tether); with
        ``pretension`` the line is also paid out to hold it exactly (before a run starts)."""
        if self.tether_line is not None:
            self.tether_line.set_inclination(pitch_deg)
            if pretension:
                self.tether_line.pretension(self._attach())

    def cut_tether(self) -> None:
        """The tether parts (a fault): from the next step on nothing holds the robot but its feet."""
        self.tether_line = None
        self._pull = (0.0, 0.0, 0.0)

    @property
    def tension(self) -> float:
        return self.tether_line.tension if self.tether_line is not None else 0.0

    def step(self) -> None:
        pb = self.pb
        if self.tether_line is not None:
            # re-applied every step because pybullet clears external forces after each one
            attach = self._attach()
            self._pull = self.tether_line.force(attach, 1.0 / self.hz)
            if self._pull != (0.0, 0.0, 0.0):
                pb.applyExternalForce(self.body, self.inner_link, self._pull, attach, pb.WORLD_FRAME,
                                      physicsClientId=self.client)
                if self.tape is not None:
                    self._pending.append((FORCE, self._pull, attach, None))
        dt, accel = 1.0 / self.hz, self.robot.leg_acceleration
        for leg, profile in self.profiles.items():
            goal, speed = self.goals[leg]
            if not profile.at_rest_on(goal):
                setpoint = profile.advance(goal, speed, accel, dt)
                self._command(self.leg_joint[leg], pb.POSITION_CONTROL, targetPosition=setpoint, force=20000)
        pb.stepSimulation(physicsClientId=self.client)
        self.steps += 1
        if self.tape is not None:
            self.tape.append(self._pending)
            self._pending = []

    def body_midpoint(self) -> tuple[float, float, float]:
        """Where the body is: midway between the two frames' centres (world frame)."""
        pb, c = self.pb, self.client
        outer = pb.getBasePositionAndOrientation(self.body, physicsClientId=c)[0]
        inner = pb.getLinkState(self.body, self.inner_link, physicsClientId=c)[4]
        return tuple((a + b) / 2 for a, b in zip(outer, inner))

    def loose_rock_positions(self) -> list[tuple[float, float, float]]:
        return [self.pb.getBasePositionAndOrientation(b, physicsClientId=self.client)[0] for b in self.loose]

    def sense(self, truth: bool = True) -> Readings:
        """The sensors' readings; with ``truth`` also the ground-truth posture relative to the terrain.

        This runs every sensing tick, so it is written for speed: one pass over the
        contact points accumulating each foot's force and contact point, the feet
        placed from the link states' quaternions without a call per leg, and the
        terrain looked up in its ``Surface`` (the triangles the simulator collides with).
        """
        pb, c, surface = self.pb, self.client, self.surface
        body = self.body
        r = Readings()
        position, orientation = pb.getBasePositionAndOrientation(body, physicsClientId=c)
        m = pb.getMatrixFromQuaternion(orientation)
        acc = self._foot_forces()
        joints = self.leg_order
        states = pb.getJointStates(body, self._sensed_joints, physicsClientId=c)
        links = pb.getLinkStates(body, self._leg_links, computeForwardKinematics=True, physicsClientId=c)
        reach, radius = self.robot.leg_travel, self.robot.foot_radius
        load, lateral, foot_height, ext, in_body = r.load, r.lateral, r.foot_height, r.extension, r.foot_in_body
        px, py, pz = position
        feet_world = {}
        none = (0.0, 0.0, 0.0)
        for i, leg in enumerate(joints):
            (lx, ly, lz), (qx, qy, qz, qw) = links[i][4], links[i][5]
            # the foot sphere's centre: down the link's Z axis (its quaternion's third column) by the travel
            cx = lx - 2.0 * (qx * qz + qw * qy) * reach
            cy = ly - 2.0 * (qy * qz - qw * qx) * reach
            cz = lz - (1.0 - 2.0 * (qx * qx + qy * qy)) * reach
            feet_world[leg] = (cx, cy, cz)
            nx, ny, nz = surface.normal(cy)
            f = acc.get(leg, none)
            vertical = f[0] * nx + f[1] * ny + f[2] * nz
            load[leg] = vertical
            total = f[0] * f[0] + f[1] * f[1] + f[2] * f[2] - vertical * vertical
            lateral[leg] = math.sqrt(total) if total > 0.0 else 0.0
            # the foot's height is measured along the terrain's normal, from the surface to the
            # bottom of the sphere
            foot_height[leg] = (cz - surface.height(cx, cy)) * nz - radius
            ext[leg] = states[i][0]
            dx, dy, dz = cx - px, cy - py, cz - pz
            in_body[leg] = (m[0] * dx + m[3] * dy + m[6] * dz, m[1] * dx + m[4] * dy + m[7] * dz,
                            m[2] * dx + m[5] * dy + m[8] * dz)
        self._states = states     # the ground truth's joint motion is this tick's
        r.stroke, r.stroke_velocity = states[-2][0], states[-2][1]
        r.turn, r.turn_velocity = states[-1][0], states[-1][1]
        self._feet_world = feet_world
        self._contacts = {leg: (a[3] / a[6], a[4] / a[6], a[5] / a[6]) for leg, a in sorted(acc.items())}
        # the inclinometer: gravity-relative; the body's X axis is (m0, m3, m6), its Y axis (m1, m4, m7)
        r.roll_deg = math.degrees(math.asin(max(-1.0, min(1.0, m[6]))))
        r.pitch_deg = math.degrees(math.asin(max(-1.0, min(1.0, m[7]))))
        # ground truth: the plane of what the eight feet stand on (a loaded foot's own contact, so a
        # boulder under it counts; the terrain beneath a raised one), against the body's axes
        if truth:
            self._truth_planes(r, feet_world, radius)
        r.body_x, r.body_y, r.body_z = position
        return r

    def _foot_forces(self) -> dict[int, list[float]]:
        """Per touching foot, one pass over the contact points: the force on it (the normal force along
        the contact normal plus both frictions) and the normal-force-weighted contact point, as
        [fx, fy, fz, wx, wy, wz, w]."""
        pb, c, body, leg_of_link = self.pb, self.client, self.body, self.leg_of_link
        # per touching foot: the force on it (normal force along the contact normal plus both
        # frictions) and the normal-force-weighted contact point
        acc: dict[int, list[float]] = {}
        touched: dict[int, list[float]] = {}
        for point in pb.getContactPoints(bodyA=body, physicsClientId=c):
            if point[2] == body:
                continue
            leg = leg_of_link.get(point[3])
            if leg is None:
                # a frame or the carriage against terrain or a rock: its force and where
                t = touched.setdefault(point[3], [0.0, 0.0, 0.0, 0.0])
                t[0] += point[9]
                t[1], t[2], t[3] = point[6]
                continue
            a = acc.get(leg)
            if a is None:
                a = acc[leg] = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, point[2], 0.0]
            if point[9] > a[8]:          # the body the foot presses hardest
                a[7], a[8] = point[2], point[9]
            fn, n, f1, d1, f2, d2, at = point[9], point[7], point[10], point[11], point[12], point[13], point[6]
            a[0] += fn * n[0] + f1 * d1[0] + f2 * d2[0]
            a[1] += fn * n[1] + f1 * d1[1] + f2 * d2[1]
            a[2] += fn * n[2] + f1 * d1[2] + f2 * d2[2]
            w = fn if fn > 1e-6 else 1e-6
            a[3] += w * at[0]
            a[4] += w * at[1]
            a[5] += w * at[2]
            a[6] += w
        self._pressed = {leg: int(a[7]) for leg, a in sorted(acc.items())}
        self._touched = {self.link_names[link]: (f[0], (f[1], f[2], f[3])) for link, f in sorted(touched.items())}
        return acc

    def _truth_planes(self, r: Readings, feet_world: dict, radius: float) -> None:
        """The ground truth: the body's roll and pitch against the plane of what the feet stand on (a
        loaded foot's own contact, so a boulder under it counts; the terrain beneath a raised one),
        and its pitch against the plane of the supporting feet alone (the paper's definition)."""
        load, surface = r.load, self.surface
        ground = plane_slopes([(p[0], p[1], p[2] - radius if load[leg] > 50.0 else surface.height(p[0], p[1]))
                                for leg, p in feet_world.items()])
        if ground is not None:
            r.terrain_roll_deg = r.roll_deg - math.degrees(math.atan(ground[0]))
            r.terrain_pitch_deg = r.pitch_deg - math.degrees(math.atan(ground[1]))
        # and against the plane of the supporting feet alone (where they really touch): the
        # paper's definition of pitch, which the controller estimates from its encoders
        support = plane_slopes([self._contacts[leg] for leg in self._contacts if load[leg] > SUPPORT_N])
        if support is not None:
            r.support_pitch_deg = r.pitch_deg - math.degrees(math.atan(support[1]))

    def ground_truth(self, r: Readings) -> Truth:
        """The physics of the moment ``r`` was sensed (call before any noise is added to ``r``)."""
        pb, c = self.pb, self.client
        links = list(self.joints.values())
        states = pb.getLinkStates(self.body, links, physicsClientId=c)
        base = pb.getBasePositionAndOrientation(self.body, physicsClientId=c)[0]
        masses = self.masses
        total = masses[0]
        com = [masses[0] * v for v in base]
        for m, state in zip(masses[1:], states):
            total += m
            for i in range(3):
                com[i] += m * state[0][i]
        return Truth(dict(r.load), dict(r.lateral), dict(r.foot_height), dict(self._contacts), dict(self._feet_world),
                     (com[0] / total, com[1] / total, com[2] / total), tuple(self._pull), self.tension,
                     r.stroke_velocity, r.turn_velocity, r.roll_deg, r.pitch_deg, r.terrain_roll_deg,
                     r.terrain_pitch_deg, self.body_midpoint(), r.support_pitch_deg, dict(self.commands),
                     self._joint_motion(), dict(self._touched))

    def obstacle_top(self, leg: int) -> float | None:
        """The height (world z) of the top of what the foot of ``leg`` touches now: a rock's highest
        point, or the highest terrain in the foot's way (0.3 m ahead of the contact along the path, a
        foot's width across); None when it touches nothing.
        A foot whose bottom is above it has cleared the obstacle."""
        body = self._pressed.get(leg)
        if body is None:
            return None
        if body != self.ground:
            return self.pb.getAABB(body, physicsClientId=self.client)[1][2]
        x, y, _ = self._contacts[leg]
        across = [i * 0.06 for i in range(-2, 3)]
        ahead = [i * 0.05 for i in range(0, 7)]      # the path ahead of the contact (+Y, the walk's way)
        return max(self.surface.height(x + dx, y + dy) for dx in across for dy in ahead)

    def _joint_motion(self) -> dict[str, tuple[float, float]]:
        """Every actuated joint's position and speed as ``sense`` read them, by the actuator names
        ``commands`` uses."""
        names = [f"leg_{leg}" for leg in self.leg_order] + ["stroke", "turn"]
        return {name: (state[0], state[1]) for name, state in zip(names, self._states)}


def replay_open_loop(world: PhysicalFramewalker, tape: list[list[tuple]], timed_from: int = 0) -> float:
    """Step a freshly built ``world`` through a recorded ``tape``: the same motor commands, tether
    forces and joint resets at the same steps, with nothing sensed and nothing decided. The world
    must be built exactly as the recorded one was (terrain, robot, rate, start); pybullet being
    deterministic, it then walks the same walk. Returns the wall seconds spent from step
    ``timed_from`` on: the cost of the physics of that walk alone (the co-simulation's anchor)."""
    pb, c, body, link = world.pb, world.client, world.body, world.inner_link
    set_motor, force, reset, step = pb.setJointMotorControl2, pb.applyExternalForce, pb.resetJointState, pb.stepSimulation
    frame = pb.WORLD_FRAME
    start = None
    for k, actions in enumerate(tape):
        if k == timed_from:
            start = time.perf_counter()
        for kind, a, b, kw in actions:
            if kind == MOTOR:
                set_motor(body, a, b, physicsClientId=c, **kw)
            elif kind == FORCE:
                force(body, link, a, b, frame, physicsClientId=c)
            else:
                reset(body, a, b, physicsClientId=c)
        step(physicsClientId=c)
    world.steps += len(tape)
    return time.perf_counter() - start if start is not None else 0.0


def _quaternion(m: tuple[tuple[float, float, float], ...]) -> tuple[float, float, float, float]:
    """(x, y, z, w) of the rotation matrix ``m`` (rows), by Shepperd's method."""
    trace = m[0][0] + m[1][1] + m[2][2]
    if trace > 0:
        s = 2 * math.sqrt(trace + 1)
        return ((m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s, s / 4)
    if m[0][0] > m[1][1] and m[0][0] > m[2][2]:
        s = 2 * math.sqrt(1 + m[0][0] - m[1][1] - m[2][2])
        return (s / 4, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s, (m[2][1] - m[1][2]) / s)
    if m[1][1] > m[2][2]:
        s = 2 * math.sqrt(1 + m[1][1] - m[0][0] - m[2][2])
        return ((m[0][1] + m[1][0]) / s, s / 4, (m[1][2] + m[2][1]) / s, (m[0][2] - m[2][0]) / s)
    s = 2 * math.sqrt(1 + m[2][2] - m[0][0] - m[1][1])
    return ((m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, s / 4, (m[1][0] - m[0][1]) / s)
