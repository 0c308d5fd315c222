"""verify.cosim.tipping: the tip-over is predicted before the robot goes over."""

from __future__ import annotations

import json

import pytest

from conftest import need_pybullet, run_gaitnet


pytestmark = pytest.mark.pybullet


@pytest.fixture(autouse=True)
def _pybullet():
    need_pybullet()


def test_the_spurr_tipover_is_predicted_before_the_robot_goes_over():
    result = run_gaitnet("cosim", "--scenario", "spurr-tipover", "--minutes", "1.5", "--json")
    assert result.returncode == 1, result.stderr            # a tip is a failure
    info = json.loads(result.stdout)
    assert info["tipped"] and "centre of mass" in info["tipped"]
    warned, lead = info["tip_warning_s"], info["tip_lead_s"]
    tipped_at = float(info["tipped"].split(" at ")[1].split(" s")[0])
    assert warned is not None and warned > 2.5              # not on the first tick the monitor runs
    assert lead is not None and lead >= 2.0 and abs(warned + lead - tipped_at) < 0.2
    assert info["truth"]["tip_margin_next_raise_min_m"] < 0 and "warning in force" in info["tipped"]
