"""Co-simulation on real pybullet: the robot stands, walks on level ground and down a slope,
and the same run gives the same result in two processes."""

from __future__ import annotations

import json
import os

import pytest

from conftest import run_gaitnet

pytestmark = pytest.mark.pybullet


@pytest.fixture(autouse=True)
def _pybullet():
    try:
        import pybullet  # noqa: F401
    except ImportError:
        if os.environ.get("CI"):
            pytest.fail("pybullet is required in CI; make test installs the cosim extra")
        pytest.skip("pybullet not installed (pip install pybullet)")


def test_the_robot_stands_on_eight_determinate_loads():
    from plant.physical import PhysicalFramewalker
    world = PhysicalFramewalker()
    try:
        assert {f"leg_joint_{i}" for i in range(8)} | {"stroke", "turn"} == set(world.joints)
        for leg in range(8):
            world.hold_leg(leg)
        world.drive(0.0)
        for _ in range(480):
            world.step()
        r = world.sense()
        share = world.mass * 9.81 / 8
        assert all(abs(r.load[leg] - share) < 0.05 * share for leg in range(8))
        assert abs(r.roll_deg) < 0.5 and abs(r.pitch_deg) < 0.5
    finally:
        world.close()


def test_walks_on_level_ground_at_the_papers_pace():
    from network import dante2
    from verify.cosim import SCENARIOS, CoSimulation
    result = CoSimulation(dante2(), SCENARIOS["flat"]).run(180)
    assert result.tipped is None and result.violations == []
    assert result.steps >= 2
    assert 0.4 <= result.speed_m_per_min <= 0.7          # the paper: 0.51 m/min on average


def test_walks_down_a_slope_on_the_tether():
    from network import dante2
    from verify.cosim import SCENARIOS, CoSimulation
    result = CoSimulation(dante2(), SCENARIOS["slope"]).run(150)
    assert result.tipped is None and result.violations == []
    assert result.steps >= 1 and result.distance_m > 0.5
    assert result.max_abs_roll_deg < 2 and result.max_abs_pitch_deg < 2


def test_a_rock_bumps_a_raised_leg_and_the_reflex_answers_within_half_a_second(tmp_path):
    result = run_gaitnet("cosim", "--scenario", "leg-bump", "--minutes", "0.9", "--json",
                         "--plot", str(tmp_path / "bump.png"))
    assert result.returncode == 0, result.stdout + result.stderr
    info = json.loads(result.stdout)
    assert [b["leg"] for b in info["bumps"]] == [0]
    assert info["bump_reaction_s_max"] < 0.5             # the paper: under 0.5 s (Figure 4)
    assert not info["tipped"] and not info["violations"]
    assert (tmp_path / "bump.png").read_bytes()[:4] == b"\x89PNG"


def test_same_run_same_result_in_two_processes():
    runs = []
    for _ in range(2):
        result = run_gaitnet("cosim", "--scenario", "flat", "--minutes", "1.5", "--json")
        assert result.returncode == 0, result.stderr
        info = json.loads(result.stdout)
        info.pop("real_time_factor")
        runs.append(info)
    assert runs[0] == runs[1]


def test_bad_cosim_input_exits_2():
    result = run_gaitnet("cosim", "--minutes", "-3")
    assert result.returncode == 2 and "--minutes" in result.stderr and "Traceback" not in result.stderr


def test_regress_passes_on_the_built_in_network_and_fails_when_a_parameter_changes(tmp_path):
    result = run_gaitnet("regress", "--scenario", "flat", "--scenario", "leg-bump", "--json")
    assert result.returncode == 0, result.stdout + result.stderr
    assert json.loads(result.stdout)["passed"]
    from network import dante2, dumps
    from verify.mutation import with_params
    slower = tmp_path / "slower.yaml"
    slower.write_text(dumps(with_params(dante2(), "move_frame", speed=0.015)))   # a 20 % slower drive
    result = run_gaitnet("regress", str(slower), "--scenario", "flat")
    assert result.returncode == 1
    assert "REGRESSED" in result.stdout and "speed_m_per_min" in result.stdout
