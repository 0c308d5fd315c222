"""verify.cosim.faults: injected faults (the tether cut) and what the monitors see of them."""

from __future__ import annotations

import json

import pytest

from conftest import need_pybullet, run_gaitnet


pytestmark = pytest.mark.pybullet


@pytest.fixture(autouse=True)
def _pybullet():
    need_pybullet()


def test_the_tether_cut_is_a_fault_whose_slide_and_tip_are_monitored():
    result = run_gaitnet("cosim", "--scenario", "descent-40", "--minutes", "1", "--fault", "tether@20", "--json")
    assert result.returncode == 1, result.stderr
    info = json.loads(result.stdout)
    assert info["truth"]["faults"] == ["tether@20"]
    assert [f["kind"] for f in info["findings"]][:1] == ["fault-slide"] and info["findings"][0]["t"] == 20.0
    bad = run_gaitnet("cosim", "--scenario", "flat", "--fault", "winch@3")
    assert bad.returncode == 2 and "--fault" in bad.stderr and "Traceback" not in bad.stderr
