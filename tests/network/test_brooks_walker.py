"""The second robot, Brooks' walker (examples/brooks-walker.yaml): a 45-behavior design that is not
Dante II, through every mode: validated, checked untimed (Python, compiled, depth-first), timed and
with SPIN, fuzzed; every counterexample replays; and the example file is what its generator writes."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from conftest import ROOT, need_binary, run_gaitnet

WALKER = str(ROOT / "examples" / "brooks-walker.yaml")


def _json(*args: str, cwd=None) -> tuple[int, dict]:
    done = subprocess.run([sys.executable, "-m", "gaitnet", *args, "--json"], capture_output=True, text=True,
                          cwd=cwd or ROOT)
    return done.returncode, json.loads(done.stdout)


def test_the_file_is_what_its_generator_writes(tmp_path):
    import shutil
    script = tmp_path / "make_brooks_walker.py"
    shutil.copy(ROOT / "examples" / "make_brooks_walker.py", script)
    subprocess.run([sys.executable, str(script)], check=True, capture_output=True)
    assert (tmp_path / "brooks-walker.yaml").read_text() == (ROOT / "examples" / "brooks-walker.yaml").read_text()


def test_it_validates_with_its_own_plant_and_steps():
    code, info = _json("validate", WALKER)
    assert code == 0 and info["nodes"]["behavior"] == 45
    stated = {name for name, q in info["plant"].items() if q["source"] != "default"}
    assert {"lift_height", "raise_speed", "stroke", "drive_speed", "stroke_steps"} <= stated
    assert info["plant"]["lift_height"]["source"].startswith("the default of up_leg_trigger.height")
    assert info["plant_faults"] == ["slip", "bump", "crumble", "tilt", "pitch"]


def test_untimed_verdicts_at_budget_0():
    code, info = _json("check", WALKER, "--faults", "0")
    verdicts = {p["name"]: p["verdict"] for p in info["properties"]}
    assert code == 0 and info["states"] == 8729
    assert verdicts["walk-liveness"] == "holds" and verdicts["one-tripod-up"] == "holds"
    assert verdicts["gait-order"] == "vacuous"       # no sit, raise or lower role: not about this design
    assert all(v == "holds" for k, v in verdicts.items() if k not in ("gait-order", "bump-response"))


@pytest.mark.slow
@pytest.mark.parametrize("how", [(), ("--core", "compiled")])
def test_every_back_end_agrees_at_budget_1_and_its_counterexample_replays(how, tmp_path):
    cex = tmp_path / "cex.jsonl"
    code, info = _json("check", WALKER, "--faults", "1", *how, "--counterexample", str(cex))
    verdicts = {p["name"]: p["verdict"] for p in info["properties"]}
    for name in ("physical-frame-safety", "physical-leg-exclusion", "static-stability", "frame-safety",
                 "leg-exclusion", "no-deadlock", "one-tripod-up"):
        assert verdicts[name] == "holds", (name, verdicts)
    assert verdicts["bump-response"] == "fails" and code == 1
    replay = run_gaitnet("replay", str(cex))
    assert replay.returncode == 0 and "claim confirmed" in replay.stdout, replay.stdout + replay.stderr


def test_depth_first_search_finds_a_tripod_lifted_and_it_replays(tmp_path):
    cex = tmp_path / "cex.jsonl"
    code, info = _json("check", WALKER, "--faults", "0", "--search", "dfs", "--never", "leg.h[0] > 0 and leg.h[2] > 0",
                       "--counterexample", str(cex))
    assert code == 1 and next(p for p in info["properties"] if p["name"] == "never-1")["verdict"] == "fails"
    replay = run_gaitnet("replay", str(cex))
    assert replay.returncode == 0 and "claim confirmed" in replay.stdout, replay.stdout + replay.stderr


@pytest.mark.slow
def test_spin_agrees_with_the_reference_at_budget_0():
    need_binary("spin", "spin")
    _, reference = _json("check", WALKER, "--faults", "0")
    code, spin = _json("check", WALKER, "--faults", "0", "--backend", "spin")
    ours = {p["name"]: p["verdict"] for p in reference["properties"]}
    theirs = {p["name"]: p["verdict"] for p in spin["properties"]}
    undecided = {n for n, v in theirs.items() if v == "undecided"}
    assert undecided == {"walk-liveness", "struck-leg-lifted"} and code == 3     # SPIN says why, exit 3
    assert {n: v for n, v in theirs.items() if n not in undecided} == {n: v for n, v in ours.items()
                                                                     if n not in undecided}


@pytest.mark.slow
def test_timed_check_decides_its_own_response():
    code, info = _json("check", WALKER, "--timed", "--faults", "1", "--property", "struck-leg-lifted")
    result = next(p for p in info["properties"] if p["name"] == "struck-leg-lifted")
    assert result["verdict"] == "holds" and result["wait_ticks"] <= 600


def test_fuzz_monitors_its_own_properties(tmp_path):
    code, info = _json("fuzz", WALKER, "--seconds", "3", "--faults", "1", "--save", str(tmp_path), cwd=tmp_path)
    assert "one-tripod-up" in info["properties"]
    assert {u["name"] for u in info["unmonitored"]} >= {"walk-liveness", "struck-leg-lifted"}
    assert "gait-order" in {v["name"] for v in info["vacuous"]}
