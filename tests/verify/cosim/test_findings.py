"""verify.cosim.findings: every posture band names the thresholds it is measured against."""

from __future__ import annotations

import pytest

from conftest import need_pybullet


pytestmark = pytest.mark.pybullet


@pytest.fixture(autouse=True)
def _pybullet():
    need_pybullet()


def test_every_posture_band_names_its_thresholds():
    from gaitnet.network import dante2
    from gaitnet.verify.cosim import SCENARIOS, CoSimulation
    bands = CoSimulation(dante2(), SCENARIOS["flat"]).run(15).as_dict()["truth"]["posture_bands"]
    assert {(b["roll_limit_deg"], b["pitch_limit_deg"]) for b in bands} == {(1.5, 1.0), (2.0, 2.0)}
    assert {b["pitch_against"] for b in bands} == {"terrain", "supporting feet"}
    assert all(f"±{b['roll_limit_deg']:g}°" in b["band"] and f"±{b['pitch_limit_deg']:g}°" in b["band"] for b in bands)
