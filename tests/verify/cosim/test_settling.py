"""verify.cosim.settling: the robot settles onto its feet with determinate loads before it walks."""

from __future__ import annotations

import pytest

from conftest import need_pybullet


pytestmark = pytest.mark.pybullet


@pytest.fixture(autouse=True)
def _pybullet():
    need_pybullet()


def test_the_robot_stands_on_eight_determinate_loads():
    from gaitnet.plant.physical import PhysicalFramewalker
    world = PhysicalFramewalker()
    try:
        assert {f"leg_joint_{i}" for i in range(8)} | {"stroke", "turn"} == set(world.joints)
        for leg in range(8):
            world.hold_leg(leg)
        world.drive(0.0, world.sense().stroke)
        for _ in range(480):
            world.step()
        r = world.sense()
        share = world.mass * 9.81 / 8
        assert all(abs(r.load[leg] - share) < 0.05 * share for leg in range(8))
        assert abs(r.roll_deg) < 0.5 and abs(r.pitch_deg) < 0.5
    finally:
        world.close()
