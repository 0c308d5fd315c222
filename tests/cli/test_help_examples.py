"""Every example a command's --help shows is a command that works, run as written: the quick ones
by default, the longer ones under the slow marker, and the physics ones under the pybullet marker
with their simulated time cut (as fuzz's --seconds is): --minutes 0.5, two seeds for a sweep, and a
regress of every scenario narrowed to the shortest one. The physics examples' "my.yaml" is a
network with Dante II's body (a slower drive), since the co-simulation needs that body; regress
writes its goldens into a copy, never the packaged file."""

from __future__ import annotations

import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import REPORT_LIMIT_S, ROOT, broken_dante, need_pybullet, run_gaitnet, scaled

COMMANDS = ("validate", "render", "export", "simulate", "replay", "check", "fuzz", "cosim", "regress", "sweep",
            "margins", "report")
PHYSICS = ("cosim", "regress", "sweep", "report")       # minutes of pybullet a run: run with less time
SLOW = re.compile(r"--faults [4-9]|fuzz|margins|--search dfs")
FILES = {"my.yaml": ROOT / "examples" / "hexapod.yaml", "mine.yaml": ROOT / "examples" / "hexapod.yaml"}


def _examples() -> list[tuple[str, str]]:
    found = []
    for command in COMMANDS:
        text = run_gaitnet(command, "--help").stdout
        for line in text.splitlines():
            m = re.match(r"^\s+(gaitnet \w+.*?)(?:\s+#.*)?$", line)
            if m and m.group(1).split()[1] in COMMANDS:
                found.append((command, m.group(1)))
    return found


EXAMPLES = _examples()


def test_every_command_shows_examples():
    assert {c for c, _ in EXAMPLES} == set(COMMANDS)


def _words(example: str, tmp_path) -> list[list[str]]:
    runs = []
    for part in example.split("&&"):
        words = shlex.split(part.strip())[1:]
        words = words[:words.index(">")] if ">" in words else words     # a shell redirection
        words = [broken_dante(tmp_path) if w == "broken.yaml" else
                 str(FILES.get(w, ROOT / w if w.startswith("examples/") else w)) for w in words]
        for i, w in enumerate(words):
            if i and words[i - 1] in ("-o", "--output", "--counterexample", "--plot", "--promela", "--save",
                                      "--traces", "--diagram", "--trace", "--goldens") or (words[0] == "replay" and i == 1):
                words[i] = str(tmp_path / w)
        if words[0] == "fuzz" and "--seconds" in words:
            words[words.index("--seconds") + 1] = "5"
        runs.append(words)
    return runs


@pytest.mark.parametrize("command,example", [e for e in EXAMPLES if e[0] not in PHYSICS and not SLOW.search(e[1])],
                         ids=lambda v: v if isinstance(v, str) else "")
def test_quick_examples_run(command, example, tmp_path):
    for words in _words(example, tmp_path):
        done = subprocess.run([sys.executable, "-m", "gaitnet", *words], capture_output=True, text=True, cwd=tmp_path,
                              timeout=scaled(REPORT_LIMIT_S))
        assert done.returncode in (0, 1), (example, done.stderr)     # 1: a property fails, as some examples show


@pytest.mark.slow
@pytest.mark.parametrize("command,example", [e for e in EXAMPLES if e[0] not in PHYSICS and SLOW.search(e[1])],
                         ids=lambda v: v if isinstance(v, str) else "")
def test_longer_examples_run(command, example, tmp_path):
    for words in _words(example, tmp_path):
        done = subprocess.run([sys.executable, "-m", "gaitnet", *words], capture_output=True, text=True, cwd=tmp_path,
                              timeout=scaled(REPORT_LIMIT_S))
        assert done.returncode in (0, 1), (example, done.stderr)


def _with(words: list[str], option: str, value: str) -> list[str]:
    """``words`` with ``option`` set to ``value`` (replaced where given, added where not)."""
    if option in words:
        words = list(words)
        words[words.index(option) + 1] = value
        return words
    return words + [option, value]


def _physics_words(words: list[str], tmp_path) -> list[str]:
    """A physics example with its simulated time cut, its "my.yaml" a network with Dante II's body and
    its goldens a copy."""
    import shutil
    from gaitnet.network import dante2, dumps
    from gaitnet.network.edits import with_params
    from gaitnet.verify.cosim.regression import GOLDEN_PATH
    if words[0] != "report" and str(FILES["my.yaml"]) in words:
        mine = tmp_path / "my.yaml"
        mine.write_text(dumps(with_params(dante2(), "move_frame", speed=0.015)))
        words = [str(mine) if w == str(FILES["my.yaml"]) else w for w in words]
    if words[0] in ("cosim", "sweep"):
        words = _with(words, "--minutes", "0.5")
    if words[0] == "sweep":
        words = _with(words, "--seeds", "2")
    if words[0] == "regress":
        if "--goldens" not in words:
            copy = tmp_path / "goldens.json"
            shutil.copy(GOLDEN_PATH, copy)
            words = words + ["--goldens", str(copy)]
        if "--scenario" not in words:
            words = words + ["--scenario", "leg-bump"]
    return words


@pytest.mark.slow
@pytest.mark.pybullet
@pytest.mark.parametrize("command,example", [e for e in EXAMPLES if e[0] in PHYSICS],
                         ids=lambda v: v if isinstance(v, str) else "")
def test_physics_examples_run(command, example, tmp_path):
    need_pybullet()
    from gaitnet.verify.cosim.regression import GOLDEN_PATH
    packaged = GOLDEN_PATH.read_bytes()
    for words in _words(example, tmp_path):
        words = _physics_words(words, tmp_path)
        done = subprocess.run([sys.executable, "-m", "gaitnet", *words], capture_output=True, text=True, cwd=tmp_path,
                              timeout=scaled(REPORT_LIMIT_S))
        assert done.returncode in (0, 1), (words, done.stdout[-2000:], done.stderr[-2000:])   # 1: a run tipped, a metric drifted
        assert "Traceback" not in done.stderr
        if words[0] == "report":
            folder = Path(words[words.index("-o") + 1]) if "-o" in words else tmp_path / "report"
            assert (folder / "index.html").stat().st_size > 1000, done.stdout[-2000:]
    assert GOLDEN_PATH.read_bytes() == packaged
