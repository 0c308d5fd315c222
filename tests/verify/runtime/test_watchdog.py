"""No child outlives gaitnet, however gaitnet ends: killed with SIGKILL while the C compiler, a
compiled core, SPIN's pan or TChecker's tck-reach runs, it leaves no process of its tree behind.

A SIGKILL runs no ``finally`` and no ``atexit``: only the watchdog each child runs under
(``verify/runtime/watchdog.py``) can stop the child and its own children (``cc1``, ``as``).
Each case waits until the child it is about is running, kills gaitnet, and then looks for
what is left, for a time that is a multiple of how long this machine takes to start Python.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

from conftest import ROOT, need_binary, processes_with
from gaitnet.verify.runtime import processes
from gaitnet.verify.runtime.watchdog import LOOK_EVERY

pytestmark = pytest.mark.slow
GAITNET = [sys.executable, "-m", "gaitnet"]


def _python_start_seconds() -> float:
    start = time.monotonic()
    subprocess.run([sys.executable, "-S", "-c", "pass"], check=True)
    return time.monotonic() - start


def _wide_network(tmp: Path, locations: int = 300) -> Path:
    """A valid network with one long machine: its generated C takes the compiler a few seconds."""
    doc = yaml.safe_load((ROOT / "examples" / "guide" / "shuffler-fixed.yaml").read_text())
    machine = doc["types"][2]["machine"]
    names = [f"l{i}" for i in range(locations)]
    machine["locations"] = names
    machine["transitions"] = [
        {"from": names[i], "to": names[(i + 1) % locations],
         "when": "all_loaded" if i % 2 == 0 else f"all_raised({'left' if i // 2 % 2 == 0 else 'right'})",
         "emit": [f"{'go' if i % 2 == 0 else 'settle'}@{'left' if i // 2 % 2 == 0 else 'right'}"]}
        for i in range(locations)]
    path = tmp / "wide.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path


def _kill_while(command: list[str], marker: str, env: dict, cwd: Path) -> list[str]:
    """Start ``command``, wait until a process whose command line holds ``marker`` runs, SIGKILL the
    command, and return what is left holding ``marker`` once the watchdogs have had their time."""
    proc = subprocess.Popen(command, env=env, cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    try:
        while not processes_with(marker):
            if proc.poll() is not None:
                pytest.fail(f"the command ended (exit {proc.returncode}) before {marker!r} ran: "
                            f"{proc.stderr.read().decode()[-500:]}")
            time.sleep(0.005)
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait()
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    patience = max(4 * LOOK_EVERY, 100 * _python_start_seconds())
    waited = time.monotonic()
    while processes_with(marker) and time.monotonic() - waited < patience:
        time.sleep(0.02)
    left = [f"{pid}: {line[:160]}" for pid, line in processes_with(marker)]
    for pid, _ in processes_with(marker):      # leave the machine clean whatever the verdict
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    return left


def _env(cache: Path) -> dict:
    return {**os.environ, "GAITNET_CACHE": str(cache)}


def test_a_compile_dies_with_gaitnet(tmp_path):
    cache = tmp_path / "cache"
    wide = _wide_network(tmp_path)
    left = _kill_while([*GAITNET, "check", str(wide), "--timed", "--faults", "1"], str(cache), _env(cache), tmp_path)
    assert left == []


def test_a_compiled_core_run_dies_with_gaitnet(tmp_path):
    cache = tmp_path / "cache"
    command = [*GAITNET, "check", "--faults", "2", "--core", "compiled", "--property", "frame-safety"]
    subprocess.run(command, env=_env(cache), cwd=tmp_path, capture_output=True)     # compiles and caches the core
    left = _kill_while(command, f"{cache}/native/core-", _env(cache), tmp_path)
    assert left == []


def test_a_pan_run_dies_with_gaitnet(tmp_path):
    need_binary("spin", "spin")
    cache = tmp_path / "cache"
    left = _kill_while([*GAITNET, "check", "--faults", "2", "--backend", "spin"], f"{cache}/spin/pan-",
                       _env(cache), tmp_path)
    assert left == []


def test_a_tck_reach_run_dies_with_gaitnet(tmp_path):
    need_binary("tck-reach", "TChecker (make test builds it)")
    model = tmp_path / "dante2.tck"
    subprocess.run([*GAITNET, "export", "--format", "tchecker", "--links", "delayed", "--faults", "2",
                    "-o", str(model)], check=True, cwd=tmp_path, capture_output=True)
    script = ("import sys; from gaitnet.verify.timed.tchecker import reach; "
              "reach(open(sys.argv[1]).read(), ['bad_0'], timeout=3600)")
    left = _kill_while([sys.executable, "-c", script, str(model)], "tck-reach", dict(os.environ), tmp_path)
    assert left == []


def test_a_command_that_cannot_be_found_is_an_oserror_as_before():
    with pytest.raises(FileNotFoundError):
        processes.run(["gaitnet-no-such-program"])


def test_the_watchdog_ends_as_its_command_ended():
    assert processes.run(["sh", "-c", "exit 7"]).returncode == 7
    assert processes.run(["sh", "-c", "kill -TERM $$"]).returncode == -signal.SIGTERM
    done = processes.run(["sh", "-c", "echo out; echo err >&2"])
    assert (done.stdout, done.stderr) == ("out\n", "err\n")
