"""Limits and Ctrl-C on a busy machine: every run ends as documented, answers in JSON, leaves nothing.

CPU-bound load (one busy process per core, started and stopped here by pid) runs
beside the suite while each long command is stopped again and again by a time
limit between 0.05 s and 6 s or by a Ctrl-C at a random moment, every phase
included (imports, compiling a core or SPIN's verifier, the search, the liveness
graph, the bounds). Each run must exit with a documented status, print one JSON
document on stdout, print no traceback, and leave no child process running: the
compiled cores, pan and the compiler all run from a cache folder made for this
module, so any process whose command line names it is a leftover.
"""

from __future__ import annotations

import json
import os
import random
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from conftest import ROOT, processes_with

ROUNDS = 20
DOCUMENTED = {0, 1, 3}       # holds, fails, cut short: what a limit or Ctrl-C may end in


def _commands(spin: bool, out: Path) -> list[tuple[str, list[str], bool]]:
    """(label, arguments, has --timeout) for each long command and core; files go to ``out``."""
    commands = [
        ("liveness, auto core", ["check", "--faults", "7", "--core", "auto", "--property", "walk-liveness"], True),
        ("compiled core", ["check", "--faults", "4", "--core", "compiled", "--no-reduce"], True),
        ("python core", ["check", "--faults", "3", "--core", "python"], True),
        ("depth-first", ["check", "--links", "delayed", "--faults", "2", "--search", "dfs",
                         "--property", "frame-safety"], True),
        ("timed", ["check", "--timed", "--links", "delayed", "--faults", "1"], True),
        ("fuzz", ["fuzz", "--examples", "100000", "--property", "leg-exclusion", "--save", str(out)], False),
        ("simulate", ["simulate", "--seconds", "100000", "--links", "delayed", "-o", str(out / "sim.jsonl")],
         False),
    ]
    if spin:
        commands.append(("spin", ["check", "--backend", "spin", "--links", "delayed", "--faults", "1",
                             "--property", "frame-safety"], True))
    return commands


@pytest.fixture(scope="module")
def load():
    """As many busy processes as cores, for the whole module; killed by pid at the end."""
    busy = [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(os.cpu_count() or 2)]
    yield [p.pid for p in busy]
    for p in busy:
        p.kill()
        p.wait()


def _leftovers(marker: str) -> list[str]:
    return [f"{pid}: {cmdline[:120]}" for pid, cmdline in processes_with(marker)]


def _run(args: list[str], env: dict, ctrl_c_at: float | None, timeout: float) -> tuple[subprocess.CompletedProcess, float]:
    start = time.monotonic()
    process = subprocess.Popen([sys.executable, "-m", "gaitnet", *args, "--json"], cwd=ROOT, env=env,
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if ctrl_c_at is not None:
        try:
            process.wait(timeout=ctrl_c_at)
        except subprocess.TimeoutExpired:
            process.send_signal(signal.SIGINT)
    out, err = process.communicate(timeout=timeout)
    return subprocess.CompletedProcess(process.args, process.returncode, out, err), time.monotonic() - start


def _first_moment(env: dict) -> float:
    """How long, under this load, the interpreter takes to start and run gaitnet's first statement
    (``gaitnet.entry``, which makes Ctrl-C a mark), longest of three. A Ctrl-C before it lands in
    Python's own start-up, where no program's handler is installed yet; the tests press it after,
    at multiples of this, not at seconds a loaded machine may not have reached."""
    took = []
    for _ in range(3):
        start = time.monotonic()
        subprocess.run([sys.executable, "-c", "import gaitnet.entry"], cwd=ROOT, env=env, check=True)
        took.append(time.monotonic() - start)
    return max(took)


@pytest.mark.slow
def test_limits_and_ctrl_c_under_load_end_as_documented(load, tmp_path_factory):
    cache = tmp_path_factory.mktemp("stress-cache")
    env = dict(os.environ, GAITNET_CACHE=str(cache), CI=os.environ.get("CI", ""))
    commands = _commands(shutil.which("spin") is not None, tmp_path_factory.mktemp("stress-out"))
    rng = random.Random(20261217)
    # a baseline under the same load: how long gaitnet takes just to start and answer
    baseline = _run(["validate"], env, None, 120)[1]
    first = 2 * _first_moment(env)
    failures = []
    for round_ in range(ROUNDS):
        label, args, has_timeout = commands[round_ % len(commands)]
        if has_timeout and rng.random() < 0.6:
            limit = round(10 ** rng.uniform(-1.3, 0.78), 3)          # 0.05 s .. 6 s, log-uniform
            run_args, ctrl_c_at, how = args + ["--timeout", str(limit)], None, f"--timeout {limit}"
            allowed = limit + 30 * baseline + 30
        else:
            ctrl_c_at = round(rng.uniform(max(0.15, first), max(4.0, first + 1.0)), 3)
            run_args, limit, how = (args + (["--seconds", "600"] if label == "fuzz" else [])), None, \
                f"Ctrl-C at {ctrl_c_at} s"
            allowed = ctrl_c_at + 30 * baseline + 30
        result, took = _run(run_args, env, ctrl_c_at, allowed + 120)
        where = f"round {round_} ({label}, {how}): exit {result.returncode}"
        if result.returncode not in DOCUMENTED:
            failures.append(f"{where}; stderr {result.stderr[-300:]!r}")
        if "Traceback" in result.stderr:
            failures.append(f"{where}: a traceback: {result.stderr[-300:]!r}")
        try:
            document = json.loads(result.stdout)
        except json.JSONDecodeError:
            failures.append(f"{where}: stdout is not one JSON document: {result.stdout[:200]!r}")
            document = {}
        if result.returncode == 3 and label not in ("simulate", "fuzz") and document.get("complete") is not False:
            failures.append(f"{where}: cut short but the JSON says complete")
        if took > allowed:
            failures.append(f"{where}: took {took:.1f} s, more than {allowed:.1f} s (baseline start-up "
                            f"{baseline:.2f} s under this load)")
        time.sleep(0.3)                     # a killed group's members are reaped by now
        left = _leftovers(str(cache))
        if left:
            failures.append(f"{where}: processes left running: {left}")
            for line in left:
                try:
                    os.kill(int(line.split(":")[0]), signal.SIGKILL)
                except OSError:
                    pass
    assert not failures, "\n".join(failures)


@pytest.mark.slow
def test_ctrl_c_during_the_imports_exits_3_with_no_traceback(load):
    first = _first_moment(dict(os.environ))
    for at in (max(0.15, 1.5 * first), max(0.25, 2 * first), max(0.35, 3 * first), max(0.5, 4 * first)):
        result, _ = _run(["check", "--faults", "2"], dict(os.environ), at, 120)
        assert result.returncode == 3, (at, result.returncode, result.stderr[-300:])
        assert "Traceback" not in result.stderr
        document = json.loads(result.stdout)
        assert document["complete"] is False and document["stopped"]
