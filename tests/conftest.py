"""Shared test helpers: where the repository is, and how to skip on a missing binary.

Outside CI a test that needs Graphviz or SPIN skips with the reason; in CI
(``CI`` set) the same test fails instead, because CI must run it.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import HealthCheck, settings

ROOT = Path(__file__).resolve().parents[1]

settings.register_profile("default", deadline=None, suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("ci", deadline=None, derandomize=True,
                          suppress_health_check=[HealthCheck.too_slow])
settings.load_profile("ci" if os.environ.get("CI") else "default")


IDLE_STARTUP_S = 0.6     # `python -m gaitnet --version` on an idle machine of this kind (2 cores)
_BASELINE: list[float] = []


def baseline() -> float:
    """The interpreter's start-up with gaitnet, measured once in this run (the least of three), in
    seconds: the yardstick every subprocess limit of the suite is a multiple of, so a busy machine
    gets proportionally longer limits and no test depends on an absolute wall time."""
    if not _BASELINE:
        import time
        runs = []
        for _ in range(3):
            start = time.perf_counter()
            subprocess.run([sys.executable, "-m", "gaitnet", "--version"], capture_output=True)
            runs.append(time.perf_counter() - start)
        _BASELINE.append(min(runs))
    return _BASELINE[0]


def scaled(seconds: float) -> float:
    """A subprocess limit of ``seconds`` on an idle machine, stretched by how much slower this run's
    start-up is than an idle one's (never shorter than ``seconds``)."""
    return seconds * max(1.0, baseline() / IDLE_STARTUP_S)


def need_binary(name: str, package: str) -> str:
    path = shutil.which(name)
    if path is None:
        if os.environ.get("CI"):
            pytest.fail(f"'{name}' is required in CI; .ci/system-deps should install {package}")
        pytest.skip(f"'{name}' not installed (apt-get install {package})")
    return path


def need_pybullet() -> None:
    """Skip without pybullet, except in CI, where its absence is a failure."""
    try:
        import pybullet  # noqa: F401
    except ImportError:
        if os.environ.get("CI"):
            pytest.fail("pybullet is required in CI; make test installs the cosim extra")
        pytest.skip("pybullet not installed (pip install pybullet)")


# a command's limit in the suite: long enough for the slowest command on an idle machine many times
# over (a report is about a minute), scaled by this run's start-up; it catches a hang, not slowness
COMMAND_LIMIT_S = 120
REPORT_LIMIT_S = 900


def run_gaitnet(*args: str, env: dict | None = None, cwd: Path | None = None) -> subprocess.CompletedProcess:
    """The real command line in a separate process, as a user runs it."""
    limit = REPORT_LIMIT_S if args and args[0] in ("report", "regress", "sweep") else COMMAND_LIMIT_S
    return subprocess.run([sys.executable, "-m", "gaitnet", *args], capture_output=True, text=True,
                          env=env, cwd=cwd or ROOT, timeout=scaled(limit))


def processes_with(words: str) -> list[tuple[int, str]]:
    """(pid, command line) of every live process (not a zombie) but this one whose command line holds
    ``words``: what tests use to show that no child outlived the command that started it."""
    found = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit() or int(entry) == os.getpid():
            continue
        try:
            with open(f"/proc/{entry}/cmdline", "rb") as handle:
                cmdline = handle.read().replace(b"\0", b" ").decode(errors="replace")
            with open(f"/proc/{entry}/stat") as handle:
                state = handle.read().rsplit(")", 1)[1].split()[0]
        except (OSError, IndexError):
            continue
        if words in cmdline and state not in ("Z", "X"):
            found.append((int(entry), cmdline))
    return found


# --- networks shared by the verification tests ------------------------------------------------

HOLD = ("physical-frame-safety", "physical-leg-exclusion", "frame-safety", "leg-exclusion", "static-stability",
        "no-deadlock", "walk-liveness", "bump-response")


def without(network, source, target, kind=None):
    """The network with one link removed, through the file format (as a user would edit it)."""
    import json

    from gaitnet.network import LinkKind, dumps, loads
    kind = LinkKind.INHIBIT if kind is None else kind
    doc = json.loads(dumps(network, "json"))
    before = len(doc["links"])
    doc["links"] = [l for l in doc["links"] if not (l["from"] == source and l["to"] == target
                                                    and l["kind"] == kind.value)]
    assert len(doc["links"]) == before - 1
    return loads(json.dumps(doc))


def broken_dante(folder: Path) -> str:
    """Dante II without the inhibit that pauses the drive while free_foot[5] frees its leg, saved in
    ``folder``: the broken network of the help's examples (frame-safety fails on it)."""
    from gaitnet.network import LinkKind
    from gaitnet.network.dante2 import dante2
    from gaitnet.network.edits import without_link
    from gaitnet.network.fileformat import save_network
    net = dante2()
    link = next(l for l in net.links() if l.source == "free_foot[5]" and l.target == "move_frame"
                and l.kind == LinkKind.INHIBIT)
    path = folder / "broken.yaml"
    save_network(without_link(net, link), path)
    return str(path)


def forge_claim(path: Path, claim: dict, into: Path) -> Path:
    """The trace at ``path`` with its header's claim replaced by ``claim`` and re-hashed, written to
    ``into``: what a forger would do, so that replay must find the edit by re-checking, not by hash."""
    import json
    from gaitnet.semantics.trace import claim_note, content_sha256
    lines = path.read_text().splitlines()
    head = json.loads(lines[0])
    head["claim"], head["note"] = claim, claim_note(claim)
    lines[0] = json.dumps(head, sort_keys=True, separators=(",", ":"))
    end = json.loads(lines[-1])
    end["end"]["trace_sha256"] = content_sha256(lines[:-1])
    lines[-1] = json.dumps(end, sort_keys=True, separators=(",", ":"))
    into.write_text("".join(line + "\n" for line in lines))
    return into
