"""A network file can declare a behavior type by its machine table and run it."""

from __future__ import annotations

import json

import pytest

from conftest import run_gaitnet
from gaitnet.network import loads
from gaitnet.plant import AbstractFramewalker
from gaitnet.semantics.compile import compile_network

# A "cautious" contact behavior of the user's own: it lowers an unloaded foot like
# contact_foot, but also pauses the body while the foot is anywhere but down.
CAUTIOUS = """
name: cautious
robot: {frames: {inner: [0], outer: [1]}}
types:
  - name: careful_foot
    layer: stand
    per_leg: true
    outputs: [{name: unsure, kinds: [inhibit], mode: level}]
    commands: [leg_servo]
    machine:
      locations: [calm, seeking]
      outputs: [{signal: unsure, in: seeking}]
      actions: [{actuator: leg_servo, command: down, in: seeking}]
      transitions:
        - {from: calm, to: seeking, when: "not loaded", label: lost contact}
        - {from: seeking, to: calm, when: loaded, delay: 0.5, label: settled}
behaviors:
  - {name: "careful[0]", type: careful_foot, leg: 0}
  - {name: "careful[1]", type: careful_foot, leg: 1}
  - {name: go, type: move_frame}
supervisors: [{name: operator}]
actuators:
  - {name: "leg[0]", type: leg_servo, leg: 0}
  - {name: "leg[1]", type: leg_servo, leg: 1}
links:
  - {from: operator, to: "careful[0]", kind: exhibit}
  - {from: operator, to: "careful[1]", kind: exhibit}
  - {from: operator, to: go, kind: exhibit}
  - {from: "careful[0]", to: go, kind: inhibit}
  - {from: "careful[1]", to: go, kind: inhibit}
  - {from: "careful[0]", to: "leg[0]", kind: commands}
  - {from: "careful[1]", to: "leg[1]", kind: commands}
"""


def test_declared_machine_compiles_and_runs():
    net = loads(CAUTIOUS)
    from gaitnet.semantics.compile import CompileOptions
    ts = compile_network(net, AbstractFramewalker(net), CompileOptions(faults=1, fault_kinds=("slip",)))
    assert ts.variables[ts.index["loc.careful[0]"]].labels == ("calm", "seeking")
    slipped = ts.fire(ts.command_index["fault slip[0]"], ts.initial)
    seeking = ts.fire(ts.command_index["careful[0]: lost contact"], slipped)
    assert ts.observe("exhibits.go", seeking) == 0
    assert ts.observe("commands.leg[0].down", seeking) == 1


def test_simulate_runs_a_file_with_its_own_machine(tmp_path):
    path = tmp_path / "cautious.yaml"
    path.write_text(CAUTIOUS)
    result = run_gaitnet("simulate", str(path), "--seconds", "10", "--fault", "slip@1:2", "--json",
                         "-o", str(tmp_path / "c.jsonl"))
    assert result.returncode == 0, result.stderr
    lines = (tmp_path / "c.jsonl").read_text().splitlines()
    transitions = [json.loads(l).get("transition") for l in lines[1:-1]]
    assert transitions[:4] == ["fault slip[1]", "careful[1]: lost contact", "leg[1]: lower",
                               "careful[1]: settled"]


@pytest.mark.parametrize("change,words", [
    (("when: loaded, delay", "when: lodaed, delay"), "unknown name 'lodaed'"),
    (("to: seeking, when", "to: hunting, when"), "unknown location 'hunting'"),
    (("command: down", "command: sideways"), "does not understand 'sideways'"),
    (("signal: unsure, in", "signal: sure, in"), "not a level signal"),
    (("delay: 0.5", "delay: patience"), "not a parameter"),
])
def test_machine_mistakes_exit_2_with_the_entry(tmp_path, change, words):
    path = tmp_path / "bad.yaml"
    path.write_text(CAUTIOUS.replace(*change))
    result = run_gaitnet("simulate", str(path), "--seconds", "1", "-o", str(tmp_path / "b.jsonl"))
    assert result.returncode == 2
    assert words in result.stderr and "careful" in result.stderr
    assert "Traceback" not in result.stderr


def test_the_example_hexapod_walks_on_alternating_tripods(tmp_path):
    from conftest import ROOT
    result = run_gaitnet("simulate", str(ROOT / "examples" / "hexapod.yaml"), "--seconds", "30", "--json",
                         "-o", str(tmp_path / "h.jsonl"))
    assert result.returncode == 0, result.stderr
    lines = [json.loads(l) for l in (tmp_path / "h.jsonl").read_text().splitlines()[1:-1]]
    lifts = [l["transition"] for l in lines if l["transition"].startswith("tripod_walk: lift")]
    assert lifts[:4] == ["tripod_walk: lift tripod_a", "tripod_walk: lift tripod_b"] * 2
