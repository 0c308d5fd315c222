"""The command line as a user meets it: help that teaches, JSON, exit codes."""

from __future__ import annotations

import json

import pytest

from conftest import ROOT, run_gaitnet


@pytest.mark.parametrize("command", ["validate", "render", "export"])
def test_help_has_examples(command):
    result = run_gaitnet(command, "--help")
    assert result.returncode == 0
    assert "examples:" in result.stdout and f"gaitnet {command}" in result.stdout


def test_top_level_help_and_no_command():
    assert "exit status" in run_gaitnet("--help").stdout
    result = run_gaitnet()
    assert result.returncode == 2


def test_validate_prints_a_summary():
    result = run_gaitnet("validate")
    assert result.returncode == 0
    assert "24 behaviors of 10 types" in result.stdout


def test_validate_json():
    result = run_gaitnet("validate", "--json", "--variant", "posture-at-rest")
    info = json.loads(result.stdout)
    assert info["valid"] and info["nodes"]["behavior"] == 24
    assert info["variant"] == "posture-at-rest"
    assert info["links"]["inhibit"] == 50 + 24


def test_export_json_and_node_link(tmp_path):
    out = tmp_path / "d.json"
    assert run_gaitnet("export", "--format", "json", "-o", str(out)).returncode == 0
    assert run_gaitnet("validate", str(out)).returncode == 0
    data = json.loads(run_gaitnet("export", "--format", "node-link").stdout)
    assert "links" in data and "nodes" in data


def test_usage_errors_exit_2():
    assert run_gaitnet("render", "--format", "gif").returncode == 2
    assert run_gaitnet("frobnicate").returncode == 2


def test_example_network_validates():
    result = run_gaitnet("validate", str(ROOT / "examples" / "hexapod.yaml"))
    assert result.returncode == 0 and "hexapod: valid" in result.stdout


def test_a_counterexample_that_cannot_be_written_is_refused_before_the_search(tmp_path):
    blocker = tmp_path / "a-file"
    blocker.write_text("")
    target = blocker / "cex.jsonl"                     # its folder is a file: the write must fail, even as root
    guide = ROOT / "examples" / "guide" / "shuffler.yaml"
    for timed in ((), ("--timed",)):
        result = run_gaitnet("check", str(guide), "--faults", "0", "--property", "static-stability",
                             "--counterexample", str(target), *timed)
        assert result.returncode == 2 and "FAILS" not in result.stdout, result.stdout + result.stderr
        assert str(target) in result.stderr and "Traceback" not in result.stderr
    data = json.loads(run_gaitnet("check", str(guide), "--faults", "0", "--property", "static-stability",
                                  "--counterexample", str(target), "--json").stdout)
    assert data["exit"] == 2 and str(target) in json.dumps(data)


def test_exporting_uppaal_into_a_folder_writes_nothing(tmp_path):
    result = run_gaitnet("export", "--format", "uppaal", "-o", str(tmp_path))
    assert result.returncode == 2 and "is a folder" in result.stderr
    assert "wrote" not in result.stderr and list(tmp_path.iterdir()) == []


def test_regress_help_lists_every_scenario_it_runs():
    """regress runs every scenario by default, and its help says which, with their minutes."""
    from gaitnet.verify.cosim.scenarios import SCENARIOS
    result = run_gaitnet("regress", "--help")
    assert result.returncode == 0
    epilog = result.stdout.split("the scenarios (")[1]
    for name, scenario in SCENARIOS.items():
        assert f"  {name} " in epilog and f"{scenario.regress_minutes:g} min" in epilog, name
