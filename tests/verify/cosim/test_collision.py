"""verify.cosim.collision: a body collision with the terrain is a finding."""

from __future__ import annotations

import json

import pytest

from conftest import need_pybullet, run_gaitnet


pytestmark = pytest.mark.pybullet


@pytest.fixture(autouse=True)
def _pybullet():
    need_pybullet()


def test_a_pillar_between_the_feet_is_a_body_collision():
    """Only the feet collided before: a rock taller than the body's clearance passed through the frame.
    Now the frame meets it, with time, link and force, and the run fails."""
    result = run_gaitnet("cosim", "--scenario", "pillar", "--minutes", "2", "--json")
    assert result.returncode == 1, result.stderr
    hits = [f for f in json.loads(result.stdout)["findings"] if f["kind"] == "body-collision"]
    assert hits and hits[0]["link"] in ("inner_frame", "outer_frame", "carriage") and hits[0]["max_force_n"] > 100
