"""Ctrl-C on the long commands: each stops, keeps what it has, says so, and exits 3."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time

import pytest

from conftest import ROOT, need_pybullet


def _interrupt(*args: str, after: float) -> subprocess.CompletedProcess:
    process = subprocess.Popen([sys.executable, "-m", "gaitnet", *args], cwd=ROOT, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True)
    time.sleep(after)
    process.send_signal(signal.SIGINT)
    out, err = process.communicate(timeout=120)
    return subprocess.CompletedProcess(process.args, process.returncode, out, err)


@pytest.mark.pybullet
def test_cosim_interrupted_keeps_its_metrics_plot_and_trace(tmp_path):
    need_pybullet()
    trace, plot = tmp_path / "run.jsonl", tmp_path / "run.png"
    result = _interrupt("cosim", "--scenario", "flat", "--minutes", "30", "--json", "--trace", str(trace),
                        "--plot", str(plot), after=6)
    assert result.returncode == 3, result.stderr
    info = json.loads(result.stdout[:result.stdout.rindex("}") + 1])
    assert info["interrupted"] and 0 < info["simulated_minutes"] < 30
    assert "interrupted after" in result.stdout
    assert json.loads(trace.read_text().splitlines()[-1])["metrics"]["interrupted"]
    assert plot.read_bytes()[:4] == b"\x89PNG"


@pytest.mark.slow
def test_report_interrupted_writes_the_stages_it_finished(tmp_path):
    out = tmp_path / "report"
    result = _interrupt("report", "-o", str(out), after=8)
    assert result.returncode == 3, result.stdout + result.stderr
    page = (out / "index.html").read_text()
    assert "id='interrupted'" in page and "id='diagram'" in page
    assert "interrupted while" in result.stdout
    assert json.loads((out / "summary.json").read_text())["interrupted"]


def test_progress_bars_stay_out_of_pipes(tmp_path):
    result = subprocess.run([sys.executable, "-m", "gaitnet", "fuzz", "--seconds", "2", "--save", str(tmp_path)],
                            cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert "\r" not in result.stderr and "[#" not in result.stderr


@pytest.mark.pybullet
def test_regress_interrupted_reports_the_scenarios_that_finished():
    need_pybullet()
    result = _interrupt("regress", "--scenario", "flat", "--scenario", "slag-heap", "--jobs", "1", after=12)
    assert result.returncode == 3, result.stdout + result.stderr
    assert "interrupted: the" in result.stdout and "Traceback" not in result.stderr


def test_simulate_interrupted_writes_the_trace_and_json_of_what_ran(tmp_path):
    trace = tmp_path / "long.jsonl"
    result = _interrupt("simulate", "--seconds", "1e6", "--links", "delayed", "--latency", "1t:0.008333",
                        "--jitter", "0.1", "--json", "-o", str(trace), after=5)
    assert result.returncode == 3, result.stderr
    info = json.loads(result.stdout)
    assert info["stopped"] == "interrupted (Ctrl-C)" and 0 < info["simulated_seconds"] < 1e6
    again = subprocess.run([sys.executable, "-m", "gaitnet", "replay", str(trace)], cwd=ROOT,
                           capture_output=True, text=True, timeout=300)
    assert again.returncode == 0, again.stderr          # what ran is a whole, replayable run


def test_fuzz_interrupted_exits_3(tmp_path):
    result = _interrupt("fuzz", "--property", "frame-safety", "--seconds", "120", "--save", str(tmp_path), after=8)
    assert result.returncode == 3, result.stdout + result.stderr
    assert "interrupted" in result.stdout


@pytest.mark.parametrize("core,faults", [("python", "5"), ("auto", "7")])   # auto: the liveness graph in C
def test_every_limit_bounds_the_liveness_phase_too(core, faults):
    start = time.perf_counter()             # a baseline in the same run: start-up and a trivial answer
    subprocess.run([sys.executable, "-m", "gaitnet", "validate"], cwd=ROOT, capture_output=True, timeout=300)
    baseline = time.perf_counter() - start
    start = time.perf_counter()
    result = subprocess.run([sys.executable, "-m", "gaitnet", "check", "--faults", faults, "--timeout", "6",
                             "--core", core, "--property", "walk-liveness", "--json"], cwd=ROOT,
                            capture_output=True, text=True, timeout=300)
    elapsed = time.perf_counter() - start
    assert result.returncode == 3, result.stderr
    info = json.loads(result.stdout)
    assert not info["complete"] and "time limit (6 s) reached in the liveness phase" in info["stopped"]
    assert info["properties"][0]["verdict"] == "undecided"
    assert elapsed < 6 + 3 * baseline + 3   # the limit (compiling included) plus start-up and stopping
