"""Ctrl-C on the long commands: each stops, keeps what it has, says so, and exits 3."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time

import pytest

from conftest import ROOT, need_pybullet, processes_with, scaled


def _interrupt(*args: str, after: float) -> subprocess.CompletedProcess:
    process = subprocess.Popen([sys.executable, "-m", "gaitnet", *args], cwd=ROOT, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True)
    time.sleep(after)
    process.send_signal(signal.SIGINT)
    out, err = process.communicate(timeout=scaled(120))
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
                            cwd=ROOT, capture_output=True, text=True, timeout=scaled(120))
    assert "\r" not in result.stderr and "[#" not in result.stderr


@pytest.mark.pybullet
def test_regress_interrupted_reports_the_scenarios_that_finished():
    need_pybullet()
    result = _interrupt("regress", "--scenario", "flat", "--scenario", "slag-heap", "--jobs", "1", after=12)
    assert result.returncode == 3, result.stdout + result.stderr
    assert "interrupted: the" in result.stdout and "Traceback" not in result.stderr
    time.sleep(0.5)
    assert not _running_with("gaitnet regress --scenario flat --scenario slag-heap")   # its workers went too


def _running_with(words: str) -> list[int]:
    return [pid for pid, _ in processes_with(words)]


def test_simulate_interrupted_writes_the_trace_and_json_of_what_ran(tmp_path):
    trace = tmp_path / "long.jsonl"
    result = _interrupt("simulate", "--seconds", "1e6", "--links", "delayed", "--latency", "1t:0.008333",
                        "--jitter", "0.1", "--json", "-o", str(trace), after=5)
    assert result.returncode == 3, result.stderr
    info = json.loads(result.stdout)
    assert info["stopped"] == "interrupted (Ctrl-C)" and 0 < info["simulated_seconds"] < 1e6
    again = subprocess.run([sys.executable, "-m", "gaitnet", "replay", str(trace)], cwd=ROOT,
                           capture_output=True, text=True, timeout=scaled(300))
    assert again.returncode == 0, again.stderr          # what ran is a whole, replayable run


def test_fuzz_interrupted_exits_3(tmp_path):
    result = _interrupt("fuzz", "--property", "frame-safety", "--seconds", "120", "--save", str(tmp_path), after=8)
    assert result.returncode == 3, result.stdout + result.stderr
    assert "interrupted" in result.stdout


def _search_seconds(*args: str) -> float:
    """How long the same check's state search takes here and now (frame-safety, no liveness graph):
    limits below are set from it, so the phase they land in does not depend on the machine's load."""
    start = time.perf_counter()
    subprocess.run([sys.executable, "-m", "gaitnet", "check", *args, "--property", "frame-safety", "--json"],
                   cwd=ROOT, capture_output=True, timeout=scaled(600))
    return time.perf_counter() - start


@pytest.mark.parametrize("core,faults", [("python", "5"), ("auto", "7")])   # auto: the liveness graph in C
def test_every_limit_bounds_the_liveness_phase_too(core, faults):
    start = time.perf_counter()             # a baseline in the same run: start-up and a trivial answer
    subprocess.run([sys.executable, "-m", "gaitnet", "validate"], cwd=ROOT, capture_output=True, timeout=scaled(300))
    baseline = time.perf_counter() - start
    limit = max(6.0, round(2 * _search_seconds("--faults", faults, "--core", core) + 1, 1))
    start = time.perf_counter()
    result = subprocess.run([sys.executable, "-m", "gaitnet", "check", "--faults", faults, "--timeout", f"{limit:g}",
                             "--core", core, "--property", "walk-liveness", "--json"], cwd=ROOT,
                            capture_output=True, text=True, timeout=scaled(600))
    elapsed = time.perf_counter() - start
    assert result.returncode == 3, result.stderr
    info = json.loads(result.stdout)
    assert not info["complete"] and f"time limit ({limit:g} s) reached in the liveness phase" in info["stopped"]
    assert info["properties"][0]["verdict"] == "undecided"
    assert elapsed < limit + 3 * baseline + 3   # the limit (compiling included) plus start-up and stopping


@pytest.mark.slow
@pytest.mark.parametrize("phase,args", [
    ("compiling", ["check", "--core", "compiled", "--faults", "3", "--timeout", "0.05"]),
    ("search", ["check", "--core", "python", "--faults", "4", "--timeout", "0.5"]),
    ("liveness", ["check", "--core", "python", "--faults", "4", "--property", "walk-liveness"]),
    ("timed", ["check", "--timed", "--links", "delayed", "--faults", "1", "--timeout", "4"]),
    ("spin", ["check", "--backend", "spin", "--faults", "3", "--timeout", "0.2"]),
])
def test_a_limit_in_every_phase_still_answers_in_json(phase, args, tmp_path):
    """Each phase a limit can land in (compiling a core, the search, the liveness graph, the timed
    searches and bounds, SPIN's build) ends with exit 3 or 1 and one JSON document saying where."""
    env = dict(os.environ, GAITNET_CACHE=str(tmp_path / "cache"))       # cold: compiling is a phase
    if phase == "liveness":                 # past the search, whatever the machine's load
        args = args + ["--timeout", f"{max(3.0, round(2 * _search_seconds('--faults', '4', '--core', 'python') + 1, 1)):g}"]
    result = subprocess.run([sys.executable, "-m", "gaitnet", *args, "--json"], cwd=ROOT, env=env,
                            capture_output=True, text=True, timeout=scaled(600))
    assert result.returncode in (1, 3) and "Traceback" not in result.stderr, result.stderr
    info = json.loads(result.stdout)
    assert info["complete"] is False and info["stopped"]
    assert all(p["verdict"] in ("undecided", "fails", "holds", "vacuous") for p in info["properties"])
    if phase == "compiling":
        assert "while compiling the model" in info["stopped"]
    if phase == "liveness":
        assert "liveness phase" in info["stopped"]



AFTER_THE_ANSWER = """
import sys, threading, time
sys.argv = ["gaitnet", "validate", "--json"]
import gaitnet.entry as entry
command = entry.main

def answered() -> int:
    code = command()
    threading.Thread(target=time.sleep, args=(1000,), daemon=True).start()  # a thread a press can land in
    sys.stderr.write("answered\\n")
    sys.stderr.flush()
    time.sleep(0.05)
    return code

entry.main = answered
entry.run()
"""


def test_ctrl_c_after_the_answer_does_not_change_the_exit_status():
    """Presses sent to the process after it answered, through the interpreter's shutdown and
    whichever thread the kernel hands them to, leave the exit status as answered: no -2, no
    traceback."""
    for _ in range(5):
        process = subprocess.Popen([sys.executable, "-c", AFTER_THE_ANSWER], cwd=ROOT, stdout=subprocess.PIPE,
                                   stderr=subprocess.PIPE, text=True)
        assert process.stderr.readline() == "answered\n"
        while process.poll() is None:
            try:
                os.kill(process.pid, signal.SIGINT)
            except ProcessLookupError:
                break
            time.sleep(0.0002)
        out, err = process.communicate(timeout=scaled(120))
        assert process.returncode == 0, (process.returncode, err[-400:])
        assert "Traceback" not in err and "KeyboardInterrupt" not in err
        assert json.loads(out)["valid"] is True
