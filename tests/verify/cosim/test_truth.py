"""verify.cosim.truth: the physics monitors catch what the controller's sensors miss."""

from __future__ import annotations

import pytest

from conftest import need_pybullet


pytestmark = pytest.mark.pybullet


@pytest.fixture(autouse=True)
def _pybullet():
    need_pybullet()


def test_a_bump_sensor_that_reads_nothing_is_caught_by_the_physics_monitors():
    """With the strain gauges' threshold out of reach and vertical touches ignored, the controller
    never senses the rock; the physics sees the frame driven while the recovering foot pushes on it."""
    from dataclasses import replace
    from gaitnet.network import dante2
    from gaitnet.verify.cosim import SCENARIOS, CoSimulation
    cosim = CoSimulation(dante2(), SCENARIOS["leg-bump"])
    cosim.sensing.t = replace(cosim.sensing.t, bump_force=1e9, touch_force=1e9)
    info = cosim.run(40).as_dict()
    assert info["truth_violations"] and info["truth_violations"][0].startswith("frame-safety (physical)")
    assert any("frame-safety" in d for d in info["disagreements"])
    healthy = CoSimulation(dante2(), SCENARIOS["leg-bump"]).run(40).as_dict()
    assert healthy["truth_violations"] == [] and healthy["disagreements"] == []
    assert healthy["bumps"][0]["leg"] == 0 and healthy["bumps"][0]["reaction_s"] < 0.5
