"""The pybullet framewalker: the robot of ``plant.robot`` on a terrain, with its sensors
and servos.

This module is only physics: it knows nothing of behaviors. ``sense`` returns
the raw readings (per-leg vertical and lateral foot load from the contact
points, foot height above the terrain, leg extension, stroke and turn
positions, roll and pitch); ``actuate`` takes leg, drive and turn commands;
``step`` advances the world by one physics step. The co-simulation master
(``verify.cosim``) turns readings into the compiled network's sensed variables
and the network's actuator commands into calls here.

Practices from DESIGN.md §6: DIRECT mode, a fixed time step, 50 solver
iterations, ``deterministicOverlappingPairs``, a fresh connection per run,
compliant feet, friction set on both bodies, joints looked up by name, the
tether force re-applied after every step.
"""

from __future__ import annotations

import math
import os
import tempfile
from dataclasses import dataclass, field

from .robot import INNER_LEGS, OUTER_LEGS, RobotParameters, urdf

PHYSICS_HZ = 240


@dataclass(frozen=True)
class Terrain:
    """A plane inclined by ``slope_deg`` (downhill towards +Y) and ``cross_slope_deg`` (about Y)."""

    name: str = "flat"
    slope_deg: float = 0.0
    cross_slope_deg: float = 0.0
    friction: float = 0.9
    rocks: tuple[tuple[float, float, float], ...] = ()   # (x, y, height) cubes resting on the surface

    def height(self, x: float, y: float) -> float:
        return -math.tan(math.radians(self.slope_deg)) * y + math.tan(math.radians(self.cross_slope_deg)) * x


@dataclass
class Readings:
    load: dict[int, float] = field(default_factory=dict)        # N, normal force at the foot
    lateral: dict[int, float] = field(default_factory=dict)     # N, tangential force at the foot
    foot_height: dict[int, float] = field(default_factory=dict)  # m above the terrain
    extension: dict[int, float] = field(default_factory=dict)   # leg joint position (m, + is up)
    stroke: float = 0.0
    turn: float = 0.0
    roll_deg: float = 0.0
    pitch_deg: float = 0.0
    body_y: float = 0.0
    body_z: float = 0.0


class PhysicalFramewalker:
    def __init__(self, terrain: Terrain = Terrain(), robot: RobotParameters = RobotParameters(),
                 tether: bool = True) -> None:
        import pybullet as pb
        self.pb, self.terrain, self.robot, self.tether = pb, terrain, robot, tether
        self.client = pb.connect(pb.DIRECT)
        c = self.client
        pb.resetSimulation(physicsClientId=c)
        pb.setPhysicsEngineParameter(fixedTimeStep=1.0 / PHYSICS_HZ, numSolverIterations=50,
                                     deterministicOverlappingPairs=1, physicsClientId=c)
        pb.setGravity(0, 0, -9.81, physicsClientId=c)
        # downhill towards +Y: the surface turns about X by minus the slope, about Y by the cross-slope
        tilt = pb.getQuaternionFromEuler([-math.radians(terrain.slope_deg), -math.radians(terrain.cross_slope_deg), 0])
        plane = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=[50, 50, 0.5], physicsClientId=c)
        normal = pb.rotateVector(tilt, [0, 0, 1]) if hasattr(pb, "rotateVector") else self._normal(tilt)
        self.ground = pb.createMultiBody(0, plane, basePosition=[-0.5 * n for n in normal], baseOrientation=tilt,
                                         physicsClientId=c)
        pb.changeDynamics(self.ground, -1, lateralFriction=terrain.friction, physicsClientId=c)
        self.obstacles = [self.ground]
        for x, y, size in terrain.rocks:
            shape = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=[size / 2] * 3, physicsClientId=c)
            base = [x, y, terrain.height(x, y) + size / 2]
            rock = pb.createMultiBody(0, shape, basePosition=base, baseOrientation=tilt, physicsClientId=c)
            pb.changeDynamics(rock, -1, lateralFriction=terrain.friction, physicsClientId=c)
            self.obstacles.append(rock)
        with tempfile.NamedTemporaryFile("w", suffix=".urdf", delete=False) as handle:
            handle.write(urdf(robot))
            path = handle.name
        # the body starts parallel to the terrain, its feet just touching
        lift = robot.leg_travel + robot.foot_radius - 0.25
        self.body = pb.loadURDF(path, [lift * n for n in normal], baseOrientation=tilt, physicsClientId=c)
        os.unlink(path)
        self.joints = {pb.getJointInfo(self.body, i, physicsClientId=c)[1].decode(): i
                       for i in range(pb.getNumJoints(self.body, physicsClientId=c))}
        self.leg_joint = {leg: self.joints[f"leg_joint_{leg}"] for leg in INNER_LEGS + OUTER_LEGS}
        self.inner_link = self.joints["turn"]
        for leg, j in self.leg_joint.items():
            pb.changeDynamics(self.body, j, lateralFriction=robot.friction, contactStiffness=robot.contact_stiffness,
                              contactDamping=robot.contact_damping, physicsClientId=c)
        for name, j in self.joints.items():
            pb.setJointMotorControl2(self.body, j, pb.VELOCITY_CONTROL, targetVelocity=0, force=0, physicsClientId=c)
        # legs start extended by what the frames' heights need; the inner frame is higher
        for leg in INNER_LEGS:
            pb.resetJointState(self.body, self.leg_joint[leg], 0.25 - robot.frame_gap, physicsClientId=c)
        for leg in OUTER_LEGS:
            pb.resetJointState(self.body, self.leg_joint[leg], 0.25, physicsClientId=c)
        pb.resetJointState(self.body, self.joints["stroke"], -robot.stroke_limit + 0.09, physicsClientId=c)
        self.targets = {leg: pb.getJointState(self.body, j, physicsClientId=c)[0] for leg, j in self.leg_joint.items()}
        self.ground_normal = normal
        self.mass = sum(pb.getDynamicsInfo(self.body, i, physicsClientId=c)[0]
                        for i in [-1] + list(self.joints.values()))
        self.steps = 0

    def _normal(self, quaternion) -> list[float]:
        m = self.pb.getMatrixFromQuaternion(quaternion)
        return [m[2], m[5], m[8]]

    def close(self) -> None:
        try:
            self.pb.disconnect(self.client)
        except Exception:  # noqa: BLE001 - already closed
            pass

    # --- actuators ----------------------------------------------------------------------
    def hold_leg(self, leg: int) -> None:
        pb = self.pb
        pb.setJointMotorControl2(self.body, self.leg_joint[leg], pb.POSITION_CONTROL, targetPosition=self.targets[leg],
                                 maxVelocity=0.2, force=20000, physicsClientId=self.client)

    def move_leg(self, leg: int, velocity: float) -> None:
        """Velocity servo (+ raises the foot); the hold target follows the leg."""
        pb = self.pb
        pb.setJointMotorControl2(self.body, self.leg_joint[leg], pb.VELOCITY_CONTROL, targetVelocity=velocity,
                                 force=20000, physicsClientId=self.client)
        self.targets[leg] = pb.getJointState(self.body, self.leg_joint[leg], physicsClientId=self.client)[0]

    def set_leg_target(self, leg: int, position: float, speed: float) -> None:
        self.targets[leg] = position
        pb = self.pb
        pb.setJointMotorControl2(self.body, self.leg_joint[leg], pb.POSITION_CONTROL, targetPosition=position,
                                 maxVelocity=speed, force=20000, physicsClientId=self.client)

    def drive(self, velocity: float) -> None:
        pb = self.pb
        pb.setJointMotorControl2(self.body, self.joints["stroke"], pb.VELOCITY_CONTROL, targetVelocity=velocity,
                                 force=40000, physicsClientId=self.client)

    def turn(self, velocity: float) -> None:
        pb = self.pb
        pb.setJointMotorControl2(self.body, self.joints["turn"], pb.VELOCITY_CONTROL, targetVelocity=velocity,
                                 force=40000, physicsClientId=self.client)

    # --- the world ----------------------------------------------------------------------
    def step(self) -> None:
        pb = self.pb
        if self.tether and self.terrain.slope_deg:
            # the tether takes most of the downslope component of gravity; re-applied every
            # step because pybullet clears external forces after each one
            pull = 0.9 * self.mass * 9.81 * math.sin(math.radians(self.terrain.slope_deg))
            pb.applyExternalForce(self.body, self.inner_link, [0, -pull, 0], [0, 0, 0], pb.LINK_FRAME,
                                  physicsClientId=self.client)
        pb.stepSimulation(physicsClientId=self.client)
        self.steps += 1

    def _above_ground(self, point) -> float:
        n = self.ground_normal
        return sum(a * b for a, b in zip(point, n))

    def body_midpoint_y(self) -> float:
        """Where the body is along Y: midway between the two frames."""
        pb, c = self.pb, self.client
        outer = pb.getBasePositionAndOrientation(self.body, physicsClientId=c)[0][1]
        inner = pb.getLinkState(self.body, self.inner_link, physicsClientId=c)[4][1]
        return (outer + inner) / 2

    def sense(self) -> Readings:
        pb, c = self.pb, self.client
        r = Readings()
        for leg, j in self.leg_joint.items():
            force = [0.0, 0.0, 0.0]
            for obstacle in self.obstacles:
                for point in pb.getContactPoints(self.body, obstacle, linkIndexA=j, physicsClientId=c):
                    # the force on the foot: normal force along the contact normal plus both frictions
                    for magnitude, direction in ((point[9], point[7]), (point[10], point[11]), (point[12], point[13])):
                        for axis in range(3):
                            force[axis] += magnitude * direction[axis]
            n = self.ground_normal
            vertical = sum(f * k for f, k in zip(force, n))
            r.load[leg] = vertical
            r.lateral[leg] = math.sqrt(max(0.0, sum(f * f for f in force) - vertical * vertical))
            state = pb.getLinkState(self.body, j, computeForwardKinematics=True, physicsClientId=c)
            # the foot is the sphere at the bottom of the leg link; its height is measured along
            # the terrain's normal, from the terrain surface to the bottom of the sphere
            centre = pb.multiplyTransforms(state[4], state[5], [0, 0, -self.robot.leg_travel], [0, 0, 0, 1])[0]
            r.foot_height[leg] = self._above_ground(centre) - self.robot.foot_radius
            r.extension[leg] = pb.getJointState(self.body, j, physicsClientId=c)[0]
        r.stroke = pb.getJointState(self.body, self.joints["stroke"], physicsClientId=c)[0]
        r.turn = pb.getJointState(self.body, self.joints["turn"], physicsClientId=c)[0]
        position, orientation = pb.getBasePositionAndOrientation(self.body, physicsClientId=c)
        about_x, about_y, _ = pb.getEulerFromQuaternion(orientation)
        # the paper's convention: roll is about the longitudinal (Y) axis, pitch about the lateral (X)
        # axis; both are reported relative to the terrain (a body parallel to the slope reads 0)
        r.roll_deg = math.degrees(about_y) + self.terrain.cross_slope_deg
        r.pitch_deg = math.degrees(about_x) + self.terrain.slope_deg
        r.body_y, r.body_z = position[1], position[2]
        return r
