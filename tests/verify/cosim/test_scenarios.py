"""verify.cosim.scenarios: terrains are where their height functions say, and seeds change what they draw."""

from __future__ import annotations

import pytest

from conftest import need_pybullet


pytestmark = pytest.mark.pybullet


@pytest.fixture(autouse=True)
def _pybullet():
    need_pybullet()


def test_a_heightfield_terrain_is_where_its_height_function_says():
    from gaitnet.plant.physical import PhysicalFramewalker
    from gaitnet.verify.cosim.scenarios import SCENARIOS
    terrain = SCENARIOS["gravel-pit"].terrain
    world = PhysicalFramewalker(terrain)
    world.pb.removeBody(world.body, physicsClientId=world.client)   # its frames collide too
    try:
        for x, y in ((0.0, 0.0), (2.0, 1.0), (-3.0, 5.0), (1.5, 12.0)):
            hit = world.pb.rayTest([x, y, 50], [x, y, -80], physicsClientId=world.client)[0]
            assert hit[0] == world.ground
            assert abs(hit[3][2] - terrain.height(x, y)) < 0.02
    finally:
        world.close()


def test_a_compound_plane_is_exactly_the_surface_its_height_function_describes():
    """Slope and cross-slope together: the simulated plane and the ground truth are one surface."""
    from gaitnet.plant.physical import PhysicalFramewalker
    from gaitnet.plant.terrain import Terrain
    terrain = Terrain("compound", slope_deg=20.0, cross_slope_deg=7.5)
    world = PhysicalFramewalker(terrain)
    world.pb.removeBody(world.body, physicsClientId=world.client)   # its frames collide too
    try:
        for x, y in ((0.0, 0.0), (2.0, 1.0), (-3.0, 5.0), (1.5, -4.0)):
            hit = world.pb.rayTest([x, y, 50], [x, y, -80], physicsClientId=world.client)[0]
            assert hit[0] == world.ground and abs(hit[3][2] - terrain.height(x, y)) < 1e-3
    finally:
        world.close()


def test_seeds_0_and_5_give_different_traces_on_every_scenario():
    """Each scenario says what its seed changes (terrain, rock placement, sensor noise), and it does; with
    exact sensors a seed still moves a scenario's rocks."""
    from gaitnet.network import dante2
    from gaitnet.verify.cosim import SCENARIOS, CoSimulation
    for name, scenario in SCENARIOS.items():
        assert scenario.seeded, name
        hashes = {CoSimulation(dante2(), scenario, seed=seed).run(10).trace_hash for seed in (0, 5)}
        assert len(hashes) == 2, name
    leg_bump = SCENARIOS["leg-bump"]
    assert leg_bump.terrain_for(0).rocks != leg_bump.terrain_for(5).rocks and leg_bump.terrain_for(0) == \
        leg_bump.terrain
