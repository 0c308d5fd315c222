"""verify.cosim.bumps: rocks that bump a leg, and the reflexes that answer them."""

from __future__ import annotations

import json

import pytest

from conftest import need_pybullet, run_gaitnet


pytestmark = pytest.mark.pybullet


@pytest.fixture(autouse=True)
def _pybullet():
    need_pybullet()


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


def test_a_rock_bumps_a_raised_leg_and_the_reflex_answers_within_half_a_second(tmp_path):
    result = run_gaitnet("cosim", "--scenario", "leg-bump", "--minutes", "0.9", "--json",
                         "--plot", str(tmp_path / "bump.png"))
    assert result.returncode == 0, result.stdout + result.stderr
    info = json.loads(result.stdout)
    assert [b["leg"] for b in info["bumps"]] == [0]
    assert info["bump_reaction_s_max"] < 0.5             # the paper: under 0.5 s (Figure 4)
    assert not info["tipped"] and not info["violations"]
    assert (tmp_path / "bump.png").read_bytes()[:4] == b"\x89PNG"


def test_a_wall_higher_than_a_leg_can_lift_is_a_stall_and_an_unanswered_bump():
    """The inner legs rise to their limit against a 1.3 m wall and stay pressed on it: the body makes
    no progress (a stall by distance, not by the drive's restarts) and the bump is unanswered."""
    result = run_gaitnet("cosim", "--scenario", "wall", "--minutes", "3", "--json")
    assert result.returncode == 1, result.stderr
    info = json.loads(result.stdout)
    assert info["stalled"] and "retracted" in info["stalled"] and "bump-unanswered" in info["stalled"]
    unanswered = [f for f in info["findings"] if f["kind"] == "bump-unanswered"]
    assert {f["leg"] for f in unanswered} == {0, 1} and all(f["fails"] and f["lasted_s"] > 30 for f in unanswered)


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
