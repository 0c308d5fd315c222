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


def band(info: dict, source: str, against: str) -> dict:
    """One posture band of a run's account, by where its thresholds come from and what pitch it uses."""
    [found] = [b for b in info["truth"]["posture_bands"] if b["source"] == source and b["pitch_against"] == against]
    return found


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


def test_cross_slope_the_roll_behavior_levels_the_body():
    """On a 20° slope with 5° of cross-slope, roll starts at 5° and is held within ±2° while walking."""
    from gaitnet.network import dante2
    from gaitnet.plant.terrain import Terrain
    from gaitnet.verify.cosim import CoSimulation
    from gaitnet.verify.cosim.scenarios import Scenario
    scenario = Scenario("cross", Terrain("cross", slope_deg=20.0, cross_slope_deg=5.0), "cross-slope",
                        start="parallel")
    result = CoSimulation(dante2(), scenario).run(150)
    assert result.tipped is None and result.violations == [] and result.truth_violations == []
    assert result.steps >= 2
    assert any(kind == "roll" for _, kind, _ in result.events)
    assert result.max_abs_roll_deg < 2 and result.max_abs_pitch_deg < 2


def test_pitch_raise_known_limit_the_feet_bump_over_the_transition_and_posture_leaves_the_band():
    """A known limit, stated: where the 35° slope levels out, the recovering outer frame's front feet
    meet the rising ground every 0.2 m of the stroke, and each bump is answered at once (the reflex
    the paper relies on). The proprioceptive pitch estimate sees only the supporting feet, which are
    still on the slope, so no pitch correction starts in 160 s, and the physics shows the body more
    than 2° off the terrain. (Figure 6's pitch-then-raise came, before the sensing map was made
    faithful, from feet dragged through the ground unnoticed.)"""
    from gaitnet.network import dante2
    from gaitnet.verify.cosim import SCENARIOS, CoSimulation
    result = CoSimulation(dante2(), SCENARIOS["pitch-raise"]).run(160)
    info = result.as_dict()
    assert result.tipped is None and result.violations == [] and result.truth_violations == []
    front = [b for b in info["bumps"] if b["leg"] in (4, 5)]
    assert len(front) >= 4 and all(b["reaction_s"] is not None and b["reaction_s"] < 0.05 for b in front[:-1])
    terrain_band = band(info, "the roll and pitch behaviors' tolerances", "terrain")
    assert terrain_band["total_s"] > 30 and info["truth"]["max_abs_pitch_deg"] > 5


def test_a_loose_rock_on_the_snow_chute_is_cleared_when_bumped():
    """Leg 1 meets the loose rock in its path, the reflex lifts it over, and the walk goes on; the rock
    is a free body (it shifts when touched) yet stays on the 25° chute instead of sliding away."""
    from gaitnet.network import dante2
    from gaitnet.verify.cosim import SCENARIOS, CoSimulation
    cosim = CoSimulation(dante2(), SCENARIOS["snow-chute"])
    before = cosim.world.loose_rock_positions()[0]
    world = cosim.world
    positions = {}
    original = world.close
    world.close = lambda: (positions.setdefault("after", world.loose_rock_positions()[0]), original())
    result = cosim.run(80)
    assert [b["leg"] for b in result.as_dict()["bumps"]][:1] == [1]
    assert result.steps >= 1
    moved = sum((a - b) ** 2 for a, b in zip(positions["after"], before)) ** 0.5
    assert 0.0 < moved < 0.1
    assert result.tipped is None and result.violations == []


def test_walks_on_level_ground_at_the_papers_pace():
    from gaitnet.network import dante2
    from gaitnet.verify.cosim import SCENARIOS, CoSimulation
    result = CoSimulation(dante2(), SCENARIOS["flat"]).run(180)
    assert result.tipped is None and result.violations == []
    assert result.steps >= 2
    assert 0.4 <= result.speed_m_per_min <= 0.7          # the paper: 0.51 m/min on average


def test_walks_down_a_slope_on_the_tether():
    from gaitnet.network import dante2
    from gaitnet.verify.cosim import SCENARIOS, CoSimulation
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
        for key in ("real_time_factor", "wall_seconds", "controller_share", "monitor_share", "trace"):
            info.pop(key)
        runs.append(info)
    assert runs[0] == runs[1] and len(runs[0]["trace_sha256"]) == 64
    lines = [(tmp_path / f"run{i}.jsonl").read_text().splitlines() for i in range(2)]
    assert lines[0][:-1] == lines[1][:-1] and json.loads(lines[0][0])["schema"] == "gaitnet.cosim-trace"
    other = run_gaitnet("cosim", "--scenario", "slag-heap", "--seed", "5", "--minutes", "0.5", "--json")
    assert json.loads(other.stdout)["trace_sha256"] != runs[0]["trace_sha256"]   # the seed moves the boulders


def test_a_sweep_runs_seeds_in_parallel_processes_in_order():
    from gaitnet.network import dante2
    from gaitnet.verify.cosim.sweep import plan, sweep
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
    from gaitnet.network import dante2, dumps
    from gaitnet.network.edits import with_params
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
    noisy = sha()
    assert sha("--noise") == noisy                         # level ground has noisy sensors by default
    exact = sha("--no-noise")
    assert exact != noisy and sha("--no-noise") == exact   # noise changes the run, the seed fixes it
    assert sha("--seed", "1") != noisy and sha("--no-noise", "--seed", "1") == exact   # the seed is the noise's


def test_a_network_that_turns_changes_heading_by_its_turn_each_step():
    from gaitnet.network import dante2
    from gaitnet.verify.cosim import SCENARIOS, CoSimulation
    from gaitnet.network.edits import with_params
    result = CoSimulation(with_params(dante2(), "turn_frame", turn=5.0), SCENARIOS["flat"]).run(150)
    assert result.tipped is None and result.violations == [] and result.steps >= 2
    assert abs(result.heading_change_deg - 5.0 * result.steps) < 1.5


def test_a_sweep_takes_any_executor_with_submit_as_a_cluster_client_would():
    """The shape Dask's client and the Ray adapter in docs/cosim.md have: submit(fn, *args) -> future."""
    from concurrent.futures import Future

    from gaitnet.network import dante2
    from gaitnet.verify.cosim.sweep import plan, sweep

    class Inline:
        submitted = 0

        def submit(self, fn, *args):
            Inline.submitted += 1
            future: Future = Future()
            future.set_result(fn(*args))
            return future

    results = sweep(dante2(), plan(["leg-bump"], [0, 3], 0.1), executor=Inline())
    assert Inline.submitted == 2 and [r["seed"] for r in results] == [0, 3]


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


def test_the_gravel_pit_is_climbed_with_the_tether_anchored_above():
    from gaitnet.network import dante2
    from gaitnet.verify.cosim import SCENARIOS, CoSimulation
    info = CoSimulation(dante2(), SCENARIOS["gravel-pit-ascent"]).run(150).as_dict()
    assert info["tipped"] is None and info["stalled"] is None
    assert 0.4 < info["speed_m_per_min"] < 0.8 and abs(info["slide_m"]) < 0.1   # walked uphill, not slid
    assert info["truth"]["max_tether_tension_n"] > 2000


def test_steeper_descents_load_the_tether_more():
    from gaitnet.network import dante2
    from gaitnet.verify.cosim import SCENARIOS, CoSimulation
    tension = [CoSimulation(dante2(), SCENARIOS[f"descent-{s}"]).run(20).as_dict()["truth"]["max_tether_tension_n"]
               for s in (30, 40)]
    assert tension[0] < tension[1]


def test_a_wall_higher_than_a_leg_can_lift_is_a_stall_and_an_unanswered_bump():
    """The inner legs rise to their limit against a 1.3 m wall and stay pressed on it: the body makes
    no progress (a stall by distance, not by the drive's restarts) and the bump is unanswered."""
    result = run_gaitnet("cosim", "--scenario", "wall", "--minutes", "3", "--json")
    assert result.returncode == 1, result.stderr
    info = json.loads(result.stdout)
    assert info["stalled"] and "retracted" in info["stalled"] and "bump-unanswered" in info["stalled"]
    unanswered = [f for f in info["findings"] if f["kind"] == "bump-unanswered"]
    assert {f["leg"] for f in unanswered} == {0, 1} and all(f["fails"] and f["lasted_s"] > 30 for f in unanswered)


def test_cross_30_walks_level_with_its_raise_targets_inside_the_legs_travel():
    """A raise stored past the joint limit never read as done, and every later down for that leg
    was swallowed: cross-30 stalled after one step. With targets inside the travel it walks."""
    result = run_gaitnet("cosim", "--scenario", "cross-30", "--minutes", "4", "--json")
    assert result.returncode == 0, result.stderr
    info = json.loads(result.stdout)
    assert info["stalled"] is None and info["steps"] >= 3 and info["max_abs_roll_deg"] < 1.0
    assert not [f for f in info["findings"] if f["kind"] == "leg-stuck"]


def test_a_leg_that_climbs_a_stone_is_lowered_again():
    """A 0.9 m stone: the inner front leg climbs it bump by bump (each raise at most to its limit),
    then is lowered; no actuator is ever stuck and the walk goes on."""
    from gaitnet.network import dante2
    from gaitnet.verify.cosim import SCENARIOS, CoSimulation
    sim = CoSimulation(dante2(), SCENARIOS["stone-step"])
    result = sim.run(300)
    assert result.stalled is None and result.tipped is None and result.steps >= 2
    assert not [f for f in result.findings if f.kind.endswith("-stuck")]
    bumps = [b for b in result.as_dict()["bumps"] if b["leg"] == 0]
    assert bumps and bumps[-1]["clear_s"] is not None             # its foot got over the stone's top
    after = [row["extension"][0] for row in result.samples if row["t"] > bumps[-1]["t"]]
    climbing = min(after[:100])
    assert max(after) > climbing + 0.3                             # and the leg was lowered again


def test_a_pillar_between_the_feet_is_a_body_collision():
    """Only the feet collided before: a rock taller than the body's clearance passed through the frame.
    Now the frame meets it, with time, link and force, and the run fails."""
    result = run_gaitnet("cosim", "--scenario", "pillar", "--minutes", "2", "--json")
    assert result.returncode == 1, result.stderr
    hits = [f for f in json.loads(result.stdout)["findings"] if f["kind"] == "body-collision"]
    assert hits and hits[0]["link"] in ("inner_frame", "outer_frame", "carriage") and hits[0]["max_force_n"] > 100


def test_a_leg_commanded_past_its_travel_is_reported_stuck():
    """The monitor compares what each actuator was asked with what its joint did: a raise asked past
    the leg's limit arrives at the limit and stays short of the request."""
    from gaitnet.plant.physical import Command, Truth
    from gaitnet.verify.cosim.actuators import ActuatorMonitor, actuator_limits
    monitor = ActuatorMonitor(actuator_limits((-0.675, 0.925), [0], 0.7, 7.5))
    for k in range(1200):
        truth = Truth({0: 0.0}, {0: 0.0}, {0: 0.5}, {}, {}, (0, 0, 0), (0, 0, 0), 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
                      (0, 0, 0), commands={"leg_0": Command("position", 1.2, 0.1)},
                      joints={"leg_0": (min(0.925, 0.5 + k / 1200), 0.0), "stroke": (0.0, 0.0), "turn": (0.0, 0.0)})
        monitor.update(k / 120, truth)
    monitor.finish(10.0)
    [stuck] = monitor.findings
    assert stuck.kind == "leg-stuck" and stuck.details["at_limit"] and "upper limit" in stuck.words


def test_the_tether_cut_is_a_fault_whose_slide_and_tip_are_monitored():
    result = run_gaitnet("cosim", "--scenario", "descent-40", "--minutes", "1", "--fault", "tether@20", "--json")
    assert result.returncode == 1, result.stderr
    info = json.loads(result.stdout)
    assert info["truth"]["faults"] == ["tether@20"]
    assert [f["kind"] for f in info["findings"]][:1] == ["fault-slide"] and info["findings"][0]["t"] == 20.0
    bad = run_gaitnet("cosim", "--scenario", "flat", "--fault", "winch@3")
    assert bad.returncode == 2 and "--fault" in bad.stderr and "Traceback" not in bad.stderr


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


def test_every_posture_band_names_its_thresholds():
    from gaitnet.network import dante2
    from gaitnet.verify.cosim import SCENARIOS, CoSimulation
    bands = CoSimulation(dante2(), SCENARIOS["flat"]).run(15).as_dict()["truth"]["posture_bands"]
    assert {(b["roll_limit_deg"], b["pitch_limit_deg"]) for b in bands} == {(1.5, 1.0), (2.0, 2.0)}
    assert {b["pitch_against"] for b in bands} == {"terrain", "supporting feet"}
    assert all(f"±{b['roll_limit_deg']:g}°" in b["band"] and f"±{b['pitch_limit_deg']:g}°" in b["band"] for b in bands)


def test_a_dask_cluster_gives_the_same_runs_as_the_process_pool():
    pytest.importorskip("distributed", reason="Dask's distributed is not installed (pip install 'gaitnet[cluster]')")
    from distributed import Client, LocalCluster
    from gaitnet.network import dante2
    from gaitnet.verify.cosim.sweep import plan, sweep
    runs = plan(["flat", "leg-bump"], [0, 1], 0.15)
    local = sweep(dante2(), runs, workers=2)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with Client(cluster) as client:
            remote = sweep(dante2(), runs, executor=client.get_executor())
            cli = run_gaitnet("sweep", "--scenario", "flat", "--seeds", "1", "--minutes", "0.15", "--json",
                              "--scheduler", cluster.scheduler_address)
    volatile = ("real_time_factor", "wall_seconds", "controller_share", "monitor_share")
    strip = lambda r: {k: v for k, v in r.items() if k not in volatile}   # noqa: E731
    assert [strip(r) for r in remote] == [strip(r) for r in local]
    assert [r["trace_sha256"] for r in remote] == [r["trace_sha256"] for r in local]
    assert cli.returncode == 0, cli.stderr
    assert json.loads(cli.stdout)["runs"][0]["trace_sha256"] == local[0]["trace_sha256"]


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


def test_posture_known_limit_pitch_holds_against_the_supporting_feet_but_not_the_ground_ahead():
    """A known limit, stated: on the gravel pit the pitch against the plane of the supporting feet
    (the paper's definition, what the controller estimates) leaves ±2° only in short transients
    when a frame lands across a change of slope and the correction runs, while the pitch against
    the plane under all eight feet leaves it for tens of seconds as the recovering frame passes
    over the rut edges and the bench, which no supporting foot stands on yet."""
    from gaitnet.network import dante2
    from gaitnet.verify.cosim import SCENARIOS, CoSimulation
    info = CoSimulation(dante2(), SCENARIOS["gravel-pit"]).run(300).as_dict()
    truth = info["truth"]
    assert info["tipped"] is None and info["truth_violations"] == [] and info["disagreements"] == []
    support = band(info, "the paper's ±2°", "supporting feet")
    assert support["sustained_s"] == 0.0 and support["longest_s"] < support["transient_s"]
    assert truth["max_abs_pitch_deg"] > 4.0 and band(info, "the paper's ±2°", "terrain")["longest_s"] > 20.0


def test_posture_at_rest_costs_posture_not_step_time_because_nothing_waits_for_a_correction():
    """The paper moved posture into translation to shorten the step cycle; in this network no
    behavior waits for a posture correction (raise_legs starts whatever posture is doing), so
    holding posture at rest only cuts corrections short: the same steps in the same time, and no
    better posture than correcting in translation."""
    from gaitnet.network import dante2
    from gaitnet.verify.cosim import SCENARIOS, CoSimulation
    runs = {v: CoSimulation(dante2(v), SCENARIOS["slag-heap"]).run(300)
            for v in ("posture-in-translation", "posture-at-rest")}
    moving, resting = runs["posture-in-translation"], runs["posture-at-rest"]
    assert moving.steps == resting.steps >= 3
    assert abs(moving.step_period_s - resting.step_period_s) < 0.01 * moving.step_period_s
    assert resting.truth["max_abs_support_pitch_deg"] >= moving.truth["max_abs_support_pitch_deg"] - 0.1
