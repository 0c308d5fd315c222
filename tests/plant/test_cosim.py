"""Co-simulation on real pybullet: the robot stands, walks on level ground and down a slope,
and the same run gives the same result in two processes."""

from __future__ import annotations

import json

import pytest

from conftest import need_pybullet, run_gaitnet

pytestmark = pytest.mark.pybullet


@pytest.fixture(autouse=True)
def _pybullet():
    need_pybullet()


def test_the_robot_stands_on_eight_determinate_loads():
    from plant.physical import PhysicalFramewalker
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


def test_a_heightfield_terrain_is_where_its_height_function_says():
    from plant.physical import PhysicalFramewalker
    from verify.cosim.scenarios import SCENARIOS
    terrain = SCENARIOS["gravel-pit"].terrain
    world = PhysicalFramewalker(terrain)
    try:
        for x, y in ((0.0, 0.0), (2.0, 1.0), (-3.0, 5.0), (1.5, 12.0)):
            hit = world.pb.rayTest([x, y, 50], [x, y, -80], physicsClientId=world.client)[0]
            assert hit[0] == world.ground
            assert abs(hit[3][2] - terrain.height(x, y)) < 0.02
    finally:
        world.close()


def test_cross_slope_the_roll_behavior_levels_the_body():
    """On a 20° slope with 5° of cross-slope, roll starts at 5° and is held within ±2° while walking."""
    from network import dante2
    from plant.terrain import Terrain
    from verify.cosim import CoSimulation
    from verify.cosim.scenarios import Scenario
    scenario = Scenario("cross", Terrain("cross", slope_deg=20.0, cross_slope_deg=5.0), "cross-slope")
    result = CoSimulation(dante2(), scenario).run(150)
    assert result.tipped is None and result.violations == []
    assert result.steps >= 2
    assert any(kind == "roll" for _, kind, _ in result.events)
    assert result.max_abs_roll_deg < 2 and result.max_abs_pitch_deg < 2


def test_pitch_raise_pitches_then_raises_as_in_figure_6():
    from network import dante2
    from verify.cosim import SCENARIOS, CoSimulation
    result = CoSimulation(dante2(), SCENARIOS["pitch-raise"]).run(160)
    assert result.tipped is None and result.violations == []
    kinds = [kind for _, kind, _ in result.events]
    assert "pitch" in kinds and "clearance" in kinds
    assert kinds.index("pitch") < kinds.index("clearance")


def test_a_loose_rock_on_the_snow_chute_is_cleared_when_bumped():
    """Leg 1 meets the loose rock in its path, the reflex lifts it over, and the walk goes on; the rock
    is a free body (it shifts when touched) yet stays on the 25° chute instead of sliding away."""
    from network import dante2
    from verify.cosim import SCENARIOS, CoSimulation
    cosim = CoSimulation(dante2(), SCENARIOS["snow-chute"])
    before = cosim.world.loose_rock_positions()[0]
    world = cosim.world
    positions = {}
    original = world.close
    world.close = lambda: (positions.setdefault("after", world.loose_rock_positions()[0]), original())
    result = cosim.run(80)
    assert [b[1] for b in result.bumps][:1] == [1]
    assert result.steps >= 1
    moved = sum((a - b) ** 2 for a, b in zip(positions["after"], before)) ** 0.5
    assert 0.0 < moved < 0.1
    assert result.tipped is None and result.violations == []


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


def test_same_scenario_and_seed_give_the_same_trace_hash_in_two_processes(tmp_path):
    runs = []
    for i in range(2):
        result = run_gaitnet("cosim", "--scenario", "slag-heap", "--seed", "4", "--minutes", "0.5", "--json",
                             "--trace", str(tmp_path / f"run{i}.jsonl"))
        assert result.returncode == 0, result.stderr
        info = json.loads(result.stdout)
        for key in ("real_time_factor", "controller_share", "trace"):
            info.pop(key)
        runs.append(info)
    assert runs[0] == runs[1] and len(runs[0]["trace_sha256"]) == 64
    lines = [(tmp_path / f"run{i}.jsonl").read_text().splitlines() for i in range(2)]
    assert lines[0][:-1] == lines[1][:-1] and json.loads(lines[0][0])["schema"] == "gaitnet.cosim-trace"
    other = run_gaitnet("cosim", "--scenario", "slag-heap", "--seed", "5", "--minutes", "0.5", "--json")
    assert json.loads(other.stdout)["trace_sha256"] != runs[0]["trace_sha256"]   # the seed moves the boulders


def test_a_sweep_runs_seeds_in_parallel_processes_in_order():
    from network import dante2
    from verify.cosim.sweep import plan, sweep
    runs = plan(["flat", "leg-bump"], [0, 1], 0.2)
    results = sweep(dante2(), runs, workers=2)
    assert [(r["scenario"], r["seed"]) for r in results] == [("flat", 0), ("flat", 1), ("leg-bump", 0), ("leg-bump", 1)]
    assert all(r["tipped"] is None for r in results)


def test_bad_cosim_input_exits_2():
    result = run_gaitnet("cosim", "--minutes", "-3")
    assert result.returncode == 2 and "--minutes" in result.stderr and "Traceback" not in result.stderr
    result = run_gaitnet("cosim", "examples/hexapod.yaml", "--minutes", "0.2")   # not Dante II's body
    assert result.returncode == 2 and "robot.frames" in result.stderr and "Traceback" not in result.stderr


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


def test_sensor_noise_is_optional_and_seeded():
    def sha(*extra):
        result = run_gaitnet("cosim", "--scenario", "flat", "--minutes", "0.3", "--json", *extra)
        assert result.returncode == 0, result.stderr
        return json.loads(result.stdout)["trace_sha256"]
    exact = sha()
    assert sha("--no-noise") == exact                      # level ground has exact sensors by default
    noisy = sha("--noise")
    assert noisy != exact and sha("--noise") == noisy      # noise changes the run, the seed fixes it
    assert sha("--noise", "--seed", "1") != noisy


def test_a_network_that_turns_changes_heading_by_its_turn_each_step():
    from network import dante2
    from verify.cosim import SCENARIOS, CoSimulation
    from verify.mutation import with_params
    result = CoSimulation(with_params(dante2(), "turn_frame", turn=5.0), SCENARIOS["flat"]).run(150)
    assert result.tipped is None and result.violations == [] and result.steps >= 2
    assert abs(result.heading_change_deg - 5.0 * result.steps) < 1.5


def test_a_sweep_takes_any_executor_with_submit_as_a_cluster_client_would():
    """The shape Dask's client and the Ray adapter in docs/cosim.md have: submit(fn, *args) -> future."""
    from concurrent.futures import Future

    from network import dante2
    from verify.cosim.sweep import plan, sweep

    class Inline:
        submitted = 0

        def submit(self, fn, *args):
            Inline.submitted += 1
            future: Future = Future()
            future.set_result(fn(*args))
            return future

    results = sweep(dante2(), plan(["leg-bump"], [0, 3], 0.1), executor=Inline())
    assert Inline.submitted == 2 and [r["seed"] for r in results] == [0, 3]
