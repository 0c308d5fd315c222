"""Traces: byte-identical across processes, replayed exactly, tampering detected."""

from __future__ import annotations

import hashlib
import json

import pytest

from conftest import run_gaitnet


def simulate(tmp_path, name, *args):
    out = tmp_path / name
    result = run_gaitnet("simulate", "--json", "-o", str(out), *args)
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout), out


def test_same_seed_same_bytes_in_separate_processes(tmp_path):
    args = ("--seconds", "300", "--seed", "7", "--fault", "slip@5:30", "--fault", "bump@1:100")
    first, a = simulate(tmp_path, "a.jsonl", *args)
    second, b = simulate(tmp_path, "b.jsonl", *args)
    assert first["trace_sha256"] == second["trace_sha256"]
    assert a.read_bytes() == b.read_bytes()


def test_simulate_json_reports_the_run(tmp_path):
    info, path = simulate(tmp_path, "w.jsonl", "--seconds", "600")
    assert info["steps_completed"] >= 8
    assert info["simulated_seconds"] == 600
    assert info["events"] > 100 and info["trace"] == str(path)
    lines = path.read_text().splitlines()
    head, end = json.loads(lines[0]), json.loads(lines[-1])
    assert head["schema"] == "gaitnet.trace" and head["version"] == 2
    assert head["network"]["sha256"] and head["policy"] == {"name": "fifo"}
    assert end["end"]["events"] == len(lines) - 2 == info["events"]


@pytest.mark.parametrize("links", ["atomic", "delayed"])
def test_replay_reproduces_the_trace(tmp_path, links):
    _, path = simulate(tmp_path, "r.jsonl", "--seconds", "200", "--links", links, "--seed", "3",
                       "--fault", "crumble@6:20", "--fault", "tilt:50")
    result = run_gaitnet("replay", str(path))
    assert result.returncode == 0, result.stderr
    assert "re-executed identically" in result.stdout


def test_replay_detects_an_edited_trace(tmp_path):
    _, path = simulate(tmp_path, "t.jsonl", "--seconds", "100")
    lines = path.read_text().splitlines()
    event = json.loads(lines[5])
    event["t"] += 1
    lines[5] = json.dumps(event, sort_keys=True, separators=(",", ":"))
    path.write_text("\n".join(lines) + "\n")
    result = run_gaitnet("replay", str(path))
    assert result.returncode == 1 and "tampered" in result.stderr   # the content hash no longer matches
    end = json.loads(lines[-1])
    end["end"]["trace_sha256"] = hashlib.sha256("".join(l + "\n" for l in lines[:-1]).encode()).hexdigest()
    lines[-1] = json.dumps(end, sort_keys=True, separators=(",", ":"))
    path.write_text("\n".join(lines) + "\n")                       # a forger who also fixes the hash
    result = run_gaitnet("replay", str(path))
    assert result.returncode == 1
    assert "line 6" in result.stderr and "field 't'" in result.stderr and "Traceback" not in result.stderr


def test_replay_of_garbage_is_bad_input(tmp_path):
    path = tmp_path / "g.jsonl"
    path.write_text('{"schema": "something else"}\n')
    assert run_gaitnet("replay", str(path)).returncode == 2
    assert run_gaitnet("replay", str(tmp_path / "missing.jsonl")).returncode == 2


@pytest.mark.parametrize("args,words", [
    (["--fault", "wobble@1:10"], "unknown fault kind 'wobble'"),
    (["--fault", "slip@12:10"], "leg 12 is not a leg"),
    (["--fault", "slip@1:-4"], "negative"),
    (["--fault", "slip:10"], "strikes one leg"),
    (["--fault", "tilt@2:10"], "whole body"),
    (["--fault", "slip"], "cannot read fault"),
    (["--seconds", "-1"], "--seconds"),
    (["--links", "sometimes"], "invalid choice"),
])
def test_bad_simulate_input_exits_2(tmp_path, args, words):
    result = run_gaitnet("simulate", "-o", str(tmp_path / "x.jsonl"), *args)
    assert result.returncode == 2
    assert words in result.stderr and "Traceback" not in result.stderr


def test_fault_schedule_file(tmp_path):
    schedule = tmp_path / "faults.yaml"
    schedule.write_text("- {kind: slip, leg: 4, time: 30}\n- {kind: bump, leg: 0, time: 90}\n")
    info, _ = simulate(tmp_path, "f.jsonl", "--seconds", "200", "--faults-file", str(schedule))
    assert info["faults_struck"] == ["slip@4:30", "bump@0:90"]
    schedule.write_text("- {kind: slip, leg: 40, time: 30}\n")
    result = run_gaitnet("simulate", "--faults-file", str(schedule), "-o", str(tmp_path / "y.jsonl"))
    assert result.returncode == 2 and "leg 40" in result.stderr


def test_plot_is_written(tmp_path):
    info, _ = simulate(tmp_path, "p.jsonl", "--seconds", "160", "--fault", "slip@5:30",
                       "--plot", str(tmp_path / "walk.png"))
    assert (tmp_path / "walk.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
