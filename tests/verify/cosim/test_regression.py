"""verify.cosim.regression: the goldens pass on the built-in network and catch a changed parameter."""

from __future__ import annotations

import json

import pytest

from conftest import need_pybullet, run_gaitnet


pytestmark = pytest.mark.pybullet


@pytest.fixture(autouse=True)
def _pybullet():
    need_pybullet()


def test_regress_passes_on_the_built_in_network_and_fails_when_a_parameter_changes(tmp_path):
    result = run_gaitnet("regress", "--scenario", "flat", "--scenario", "leg-bump", "--json")
    assert result.returncode == 0, result.stdout + result.stderr
    assert json.loads(result.stdout)["passed"]
    from gaitnet.network import dante2, dumps
    from gaitnet.network.edits import with_params
    slower = tmp_path / "slower.yaml"
    slower.write_text(dumps(with_params(dante2(), "move_frame", speed=0.015)))   # a 20 % slower drive
    result = run_gaitnet("regress", str(slower), "--scenario", "flat")
    assert result.returncode == 1
    assert "REGRESSED" in result.stdout and "speed_m_per_min" in result.stdout
