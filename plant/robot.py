"""The Dante II framewalker as a URDF generated from parameters.

Structure: the outer frame is the base link; a prismatic joint ``stroke`` (the
single drive, along Y) carries a small carriage, and a revolute joint ``turn``
(about Z, limited to ±7.5°, paper §2.1) carries the inner frame. Each frame
holds four vertical prismatic legs (``leg_0``..``leg_3`` on the inner frame,
``leg_4``..``leg_7`` on the outer, as in the network), each ending in a spherical
foot whose contact is compliant (rigid feet share load
arbitrarily; about 3e5 N/m with damping near critical makes loads determinate).

The frames and the carriage between them collide with the terrain and rocks as
the boxes they are drawn as (the paper's robot stops for its body's clearance,
§3); the links of one robot never collide with each other.

The paper gives none of the dimensions or masses used here; they are
assumptions, all parameters, listed in docs/cosim.md: a total mass near 770 kg,
an outer frame 3.0 m by 2.2 m and an inner frame 2.2 m by 1.4 m, legs that
reach 1.6 m below their frame, and a drive travel of ±0.7 m (the 1.22 m stroke
of a 0.61 m step fits inside it with margin).
"""

from __future__ import annotations

import zlib
from dataclasses import dataclass

INNER_LEGS, OUTER_LEGS = (0, 1, 2, 3), (4, 5, 6, 7)


@dataclass(frozen=True)
class RobotParameters:
    outer_size: tuple[float, float, float] = (2.2, 3.0, 0.3)   # x (width), y (length), z (m)
    inner_size: tuple[float, float, float] = (1.4, 2.2, 0.3)
    outer_mass: float = 300.0
    inner_mass: float = 300.0
    leg_mass: float = 20.0
    leg_travel: float = 1.6          # from a leg's hip to its foot's centre at joint position 0 (m)
    leg_limits: tuple[float, float] = (-0.675, 0.925)   # joint travel (m, + raises the foot): 1.6 m in all
    foot_radius: float = 0.12
    stroke_limit: float = 0.7        # the drive's travel either side of centre (m)
    turn_limit_deg: float = 7.5
    frame_gap: float = 0.35          # inner frame sits this much above the outer (m)
    contact_stiffness: float = 3e5
    contact_damping: float = 1.2e4
    friction: float = 0.9
    leg_acceleration: float = 0.5    # m/s², the leg servos' trapezoidal profile (the paper gives none)


def _box(size, mass, rgba, xyz="0 0 0", collides: bool = True):
    x, y, z = size
    ixx, iyy, izz = mass * (y * y + z * z) / 12, mass * (x * x + z * z) / 12, mass * (x * x + y * y) / 12
    return f"""
    <inertial><origin xyz="{xyz}"/><mass value="{mass}"/>
      <inertia ixx="{ixx:.4f}" iyy="{iyy:.4f}" izz="{izz:.4f}" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="{xyz}"/><geometry><box size="{x} {y} {z}"/></geometry>
      <material name="m{zlib.crc32(rgba.encode()) % 997}"><color rgba="{rgba}"/></material></visual>""" + (
        f"""
    <collision><origin xyz="{xyz}"/><geometry><box size="{x} {y} {z}"/></geometry></collision>"""
        if collides else "")


def extension(p: RobotParameters, joint: float) -> float:
    """A leg's extension as its encoder reports it: how far it is out from fully retracted (m).

    This is the quantity the clearance behavior averages (paper §3.3); with the
    default geometry a robot standing level on eight feet reads about 0.85 m.
    """
    return p.leg_limits[1] - joint


def within_travel(p: RobotParameters, joint: float) -> float:
    """A leg joint position brought inside the leg's travel: the one statement of the limits that
    the servo (``plant.physical``) and the co-simulation master both apply, so a target a leg can
    never reach is never stored (a raise stored past the limit never reads as done)."""
    low, high = p.leg_limits
    return min(high, max(low, joint))


def body_clearance(p: RobotParameters, joint: float) -> float:
    """How far the underside of a frame is above the bottom of its foot, at joint position ``joint``
    (m): what a rock between the feet must stay under. The frame's box is centred on its hips."""
    return p.leg_travel + p.foot_radius - joint - p.outer_size[2] / 2


def leg_positions(size) -> list[tuple[float, float]]:
    """Four corner positions (x, y) on a frame, in the order front-left, front-right, back-left, back-right."""
    x, y = size[0] / 2 - 0.1, size[1] / 2 - 0.1
    return [(-x, y), (x, y), (-x, -y), (x, -y)]


def urdf(p: RobotParameters = RobotParameters()) -> str:
    links, joints = [], []
    links.append(f'<link name="outer_frame">{_box(p.outer_size, p.outer_mass, "0.55 0.55 0.6 1")}</link>')
    links.append(f'<link name="carriage">{_box((0.2, 0.2, 0.1), 5.0, "0.3 0.3 0.3 1")}</link>')
    links.append(f'<link name="inner_frame">{_box(p.inner_size, p.inner_mass, "0.85 0.55 0.2 1")}</link>')
    joints.append(f"""<joint name="stroke" type="prismatic"><parent link="outer_frame"/><child link="carriage"/>
      <origin xyz="0 0 {p.frame_gap / 2}"/><axis xyz="0 1 0"/>
      <limit lower="{-p.stroke_limit}" upper="{p.stroke_limit}" effort="40000" velocity="0.2"/></joint>""")
    turn = p.turn_limit_deg * 3.141592653589793 / 180
    joints.append(f"""<joint name="turn" type="revolute"><parent link="carriage"/><child link="inner_frame"/>
      <origin xyz="0 0 {p.frame_gap / 2}"/><axis xyz="0 0 1"/>
      <limit lower="{-turn}" upper="{turn}" effort="40000" velocity="0.1"/></joint>""")
    for legs, frame, size, z0 in ((INNER_LEGS, "inner_frame", p.inner_size, 0.0),
                                   (OUTER_LEGS, "outer_frame", p.outer_size, 0.0)):
        for leg, (x, y) in zip(legs, leg_positions(size)):
            r = p.foot_radius
            links.append(f"""<link name="leg_{leg}">
      <inertial><origin xyz="0 0 {-p.leg_travel / 2}"/><mass value="{p.leg_mass}"/>
        <inertia ixx="4" iyy="4" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial>
      <visual><origin xyz="0 0 {-p.leg_travel / 2}"/><geometry><cylinder radius="0.05" length="{p.leg_travel}"/></geometry></visual>
      <collision><origin xyz="0 0 {-p.leg_travel}"/><geometry><sphere radius="{r}"/></geometry></collision>
      <contact><lateral_friction value="{p.friction}"/><stiffness value="{p.contact_stiffness}"/>
        <damping value="{p.contact_damping}"/></contact></link>""")
            joints.append(f"""<joint name="leg_joint_{leg}" type="prismatic"><parent link="{frame}"/><child link="leg_{leg}"/>
      <origin xyz="{x} {y} {z0}"/><axis xyz="0 0 1"/>
      <limit lower="{p.leg_limits[0]}" upper="{p.leg_limits[1]}" effort="30000" velocity="0.2"/></joint>""")
    return '<?xml version="1.0"?>\n<robot name="dante2">\n' + "\n".join(links + joints) + "\n</robot>\n"
