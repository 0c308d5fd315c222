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

Practices from DESIGN.md §6: DIRECT mode, a fixed time step, 50 solver
iterations, ``deterministicOverlappingPairs``, a fresh connection per run,
compliant feet, friction set on both bodies, joints looked up by name, the
tether force re-applied after every step, a heightfield offset by its centre.
"""

from __future__ import annotations

import math
import os
import tempfile
from dataclasses import dataclass, field

from .robot import INNER_LEGS, OUTER_LEGS, RobotParameters, urdf
from .servo import TrapezoidalProfile
from .terrain import Rock, Terrain

__all__ = ["PHYSICS_HZ", "PhysicalFramewalker", "Readings", "Rock", "Terrain"]

PHYSICS_HZ = 120      # one physics step per sensing tick; 240 Hz gives the same metrics (docs/cosim.md)
ROCK_DENSITY = 2000.0    # kg/m³, for loose rocks
TETHER_SHARE = 0.9       # of the downslope component of the robot's weight the tether carries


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
    body_x: float = 0.0
    body_y: float = 0.0
    body_z: float = 0.0


class PhysicalFramewalker:
    def __init__(self, terrain: Terrain = Terrain(), robot: RobotParameters = RobotParameters(),
                 tether: bool = True, gui: bool = False, physics_hz: int = PHYSICS_HZ) -> None:
        import pybullet as pb
        self.hz = physics_hz
        self.pb, self.terrain, self.robot, self.tether = pb, terrain, robot, tether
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
        with tempfile.NamedTemporaryFile("w", suffix=".urdf", delete=False) as handle:
            handle.write(urdf(robot))
            path = handle.name
        # the body starts parallel to the terrain at the origin, its feet just touching
        tilt = self._tilt(0.0, 0.0)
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
        self.inner_link = self.joints["turn"]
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
        self.targets = {leg: pb.getJointState(self.body, j, physicsClientId=c)[0] for leg, j in self.leg_joint.items()}
        self.holds: dict[str, float | None] = {}   # per drive joint: where it was stopped and is held
        self.mass = sum(pb.getDynamicsInfo(self.body, i, physicsClientId=c)[0]
                        for i in [-1] + list(self.joints.values()))
        self.steps = 0
        self._pull = [0.0, 0.0, 0.0]

    # --- building the world ----------------------------------------------------------
    def _tilt(self, x: float, y: float):
        """The orientation of a body lying on the terrain at (x, y), unturned."""
        t = self.terrain
        return self.pb.getQuaternionFromEuler([-math.radians(t.slope_at(y)), -math.radians(t.cross_at(y)), 0])

    def _ground(self) -> int:
        pb, c, t = self.pb, self.client, self.terrain
        if t.planar:
            tilt = self._tilt(0.0, 0.0)
            normal = self._normal(tilt)
            plane = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=[50, 50, 0.5], physicsClientId=c)
            ground = pb.createMultiBody(0, plane, basePosition=[-0.5 * n for n in normal], baseOrientation=tilt,
                                        physicsClientId=c)
        else:
            field_ = t.heightfield()
            shape = pb.createCollisionShape(pb.GEOM_HEIGHTFIELD, meshScale=[field_.resolution, field_.resolution, 1],
                                            heightfieldData=field_.data, numHeightfieldRows=field_.columns,
                                            numHeightfieldColumns=field_.rows, physicsClientId=c)
            ground = pb.createMultiBody(0, shape, basePosition=field_.centre, physicsClientId=c)
        pb.changeDynamics(ground, -1, lateralFriction=t.friction, physicsClientId=c)
        return ground

    def _place(self, rock: Rock) -> None:
        pb, c, t = self.pb, self.client, self.terrain
        shape = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=[rock.size / 2] * 3, physicsClientId=c)
        tilt = self._tilt(rock.x, rock.y)
        normal = self._normal(tilt)
        base = [rock.x + normal[0] * rock.size / 2, rock.y + normal[1] * rock.size / 2,
                t.height(rock.x, rock.y) + normal[2] * rock.size / 2 + 0.002]
        mass = ROCK_DENSITY * rock.size ** 3 if rock.loose else 0.0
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
        key = (mode, tuple(sorted(kw.items())))
        if self._sent.get(joint) == key:
            return
        self._sent[joint] = key
        self.pb.setJointMotorControl2(self.body, joint, mode, physicsClientId=self.client, **kw)

    def hold_leg(self, leg: int) -> None:
        """Hold the leg on its target (a profile under way finishes first)."""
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

    def set_leg_target(self, leg: int, position: float, speed: float) -> None:
        low, high = self.robot.leg_limits
        self.targets[leg] = position = min(high, max(low, position))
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
            self.holds[joint] = None
            self._command(j, pb.VELOCITY_CONTROL, targetVelocity=velocity, force=40000)
        elif self.holds.get(joint) is None:
            self.holds[joint] = position
            self._command(j, pb.POSITION_CONTROL, targetPosition=position, maxVelocity=0.05, force=40000)

    def set_turn(self, angle: float) -> None:
        """Place the turn joint before the run starts (the frames' relative heading, radians)."""
        self.pb.resetJointState(self.body, self.joints["turn"], angle, physicsClientId=self.client)
        self.holds["turn"] = None

    def heading_deg(self) -> float:
        """The outer frame's heading about the vertical (0: downhill along +Y)."""
        orientation = self.pb.getBasePositionAndOrientation(self.body, physicsClientId=self.client)[1]
        m = self.pb.getMatrixFromQuaternion(orientation)
        return math.degrees(math.atan2(-m[1], m[4]))

    # --- the world ----------------------------------------------------------------------
    def update_tether(self, pitch_deg: float) -> None:
        """Set the tether's pull for the robot's inclination: most of its downslope weight.

        The winch pays out under a tension that follows the robot's own pitch (the
        tether runs up the slope behind it), so over a change of slope the pull
        changes as the body does, not before.
        """
        downhill = max(0.0, -pitch_deg) if self.tether else 0.0
        pull = TETHER_SHARE * self.mass * 9.81 * math.sin(math.radians(downhill))
        self._pull = [0.0, -pull, 0.0]

    def step(self) -> None:
        pb = self.pb
        if self._pull[1]:
            # re-applied every step because pybullet clears external forces after each one; in
            # the body's frame -Y is uphill along the surface
            pb.applyExternalForce(self.body, self.inner_link, self._pull, [0, 0, 0], pb.LINK_FRAME,
                                  physicsClientId=self.client)
        dt, accel = 1.0 / self.hz, self.robot.leg_acceleration
        for leg, profile in self.profiles.items():
            goal, speed = self.goals[leg]
            if not profile.at_rest_on(goal):
                setpoint = profile.advance(goal, speed, accel, dt)
                self._command(self.leg_joint[leg], pb.POSITION_CONTROL, targetPosition=setpoint, force=20000)
        pb.stepSimulation(physicsClientId=self.client)
        self.steps += 1

    def body_midpoint(self) -> tuple[float, float, float]:
        """Where the body is: midway between the two frames' centres (world frame)."""
        pb, c = self.pb, self.client
        outer = pb.getBasePositionAndOrientation(self.body, physicsClientId=c)[0]
        inner = pb.getLinkState(self.body, self.inner_link, physicsClientId=c)[4]
        return tuple((a + b) / 2 for a, b in zip(outer, inner))

    def loose_rock_positions(self) -> list[tuple[float, float, float]]:
        return [self.pb.getBasePositionAndOrientation(b, physicsClientId=self.client)[0] for b in self.loose]

    def sense(self, truth: bool = True) -> Readings:
        """The sensors' readings; with ``truth`` also the ground-truth posture relative to the terrain."""
        pb, c, t = self.pb, self.client, self.terrain
        r = Readings()
        position, orientation = pb.getBasePositionAndOrientation(self.body, physicsClientId=c)
        m = pb.getMatrixFromQuaternion(orientation)
        forces = {leg: [0.0, 0.0, 0.0] for leg in self.leg_order}
        for point in pb.getContactPoints(bodyA=self.body, physicsClientId=c):
            leg = self.leg_of_link.get(point[3])
            if leg is None or point[2] == self.body:
                continue
            # the force on the foot: normal force along the contact normal plus both frictions
            f = forces[leg]
            for magnitude, direction in ((point[9], point[7]), (point[10], point[11]), (point[12], point[13])):
                f[0] += magnitude * direction[0]
                f[1] += magnitude * direction[1]
                f[2] += magnitude * direction[2]
        joints = self.leg_order
        states = pb.getJointStates(self.body, [self.leg_joint[l] for l in joints] +
                                   [self.joints["stroke"], self.joints["turn"]], physicsClientId=c)
        links = pb.getLinkStates(self.body, [self.leg_joint[l] for l in joints], computeForwardKinematics=True,
                                 physicsClientId=c)
        reach = self.robot.leg_travel
        feet_world = []
        for i, leg in enumerate(joints):
            link_pos, link_orn = links[i][4], links[i][5]
            lm = pb.getMatrixFromQuaternion(link_orn)
            centre = (link_pos[0] - lm[2] * reach, link_pos[1] - lm[5] * reach, link_pos[2] - lm[8] * reach)
            feet_world.append(centre)
            n = t.normal(centre[0], centre[1])
            f = forces[leg]
            vertical = f[0] * n[0] + f[1] * n[1] + f[2] * n[2]
            r.load[leg] = vertical
            r.lateral[leg] = math.sqrt(max(0.0, f[0] * f[0] + f[1] * f[1] + f[2] * f[2] - vertical * vertical))
            # the foot is the sphere at the bottom of the leg; its height is measured along the
            # terrain's normal, from the surface to the bottom of the sphere
            r.foot_height[leg] = (centre[2] - t.height(centre[0], centre[1])) * n[2] - self.robot.foot_radius
            r.extension[leg] = states[i][0]
            d = (centre[0] - position[0], centre[1] - position[1], centre[2] - position[2])
            r.foot_in_body[leg] = (m[0] * d[0] + m[3] * d[1] + m[6] * d[2], m[1] * d[0] + m[4] * d[1] + m[7] * d[2],
                                   m[2] * d[0] + m[5] * d[1] + m[8] * d[2])
        r.stroke, r.turn = states[-2][0], states[-1][0]
        # the inclinometer: gravity-relative; the body's X axis is (m0, m3, m6), its Y axis (m1, m4, m7)
        r.roll_deg = math.degrees(math.asin(max(-1.0, min(1.0, m[6]))))
        r.pitch_deg = math.degrees(math.asin(max(-1.0, min(1.0, m[7]))))
        # ground truth: the plane of what the eight feet stand on (a loaded foot's own contact, so a
        # boulder under it counts; the terrain beneath a raised one), against the body's axes
        radius = self.robot.foot_radius
        ground = _plane_slopes([(p[0], p[1], p[2] - radius if r.load[leg] > 50.0 else t.height(p[0], p[1]))
                                for leg, p in zip(joints, feet_world)]) if truth else None
        if ground is not None:
            r.terrain_roll_deg = r.roll_deg - math.degrees(math.atan(ground[0]))
            r.terrain_pitch_deg = r.pitch_deg - math.degrees(math.atan(ground[1]))
        r.body_x, r.body_y, r.body_z = position
        return r


def _plane_slopes(points: list[tuple[float, float, float]]) -> tuple[float, float] | None:
    """dz/dx and dz/dy of the least-squares plane through ``points`` (world frame)."""
    n = len(points)
    mx, my, mz = (sum(p[i] for p in points) / n for i in range(3))
    sxx = sum((p[0] - mx) ** 2 for p in points)
    syy = sum((p[1] - my) ** 2 for p in points)
    sxy = sum((p[0] - mx) * (p[1] - my) for p in points)
    sxz = sum((p[0] - mx) * (p[2] - mz) for p in points)
    syz = sum((p[1] - my) * (p[2] - mz) for p in points)
    det = sxx * syy - sxy * sxy
    if abs(det) < 1e-9:
        return None
    return (sxz * syy - syz * sxy) / det, (syz * sxx - sxz * sxy) / det
