"""verify.cosim.master: the controller and the physics in lockstep walk the terrains as the paper's robot did."""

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


def test_cross_30_walks_level_with_its_raise_targets_inside_the_legs_travel():
    """A raise stored past the joint limit never read as done, and every later down for that leg
    was swallowed: cross-30 stalled after one step. With targets inside the travel it walks."""
    result = run_gaitnet("cosim", "--scenario", "cross-30", "--minutes", "4", "--json")
    assert result.returncode == 0, result.stderr
    info = json.loads(result.stdout)
    assert info["stalled"] is None and info["steps"] >= 3 and info["max_abs_roll_deg"] < 1.0
    assert not [f for f in info["findings"] if f["kind"] == "leg-stuck"]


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
