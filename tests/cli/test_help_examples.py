"""Every example a command's --help shows is a command that works: run (the quick ones by
default, the longer ones under the slow marker), or, for the commands whose examples run for
minutes of physics, read by the same parser and checked as far as the work begins."""

from __future__ import annotations

import re
import shlex
import subprocess
import sys

import pytest

from conftest import ROOT, broken_dante, run_gaitnet

COMMANDS = ("validate", "render", "export", "simulate", "replay", "check", "fuzz", "cosim", "regress", "sweep",
            "margins", "report")
PHYSICS = ("cosim", "regress", "sweep", "report")       # minutes of pybullet a run: parsed, not run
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
                                      "--traces", "--diagram", "--trace") or (words[0] == "replay" and i == 1):
                words[i] = str(tmp_path / w)
        if words[0] == "fuzz" and "--seconds" in words:
            words[words.index("--seconds") + 1] = "5"
        runs.append(words)
    return runs


@pytest.mark.parametrize("command,example", [e for e in EXAMPLES if e[0] not in PHYSICS and not SLOW.search(e[1])],
                         ids=lambda v: v if isinstance(v, str) else "")
def test_quick_examples_run(command, example, tmp_path):
    for words in _words(example, tmp_path):
        done = subprocess.run([sys.executable, "-m", "gaitnet", *words], capture_output=True, text=True, cwd=tmp_path)
        assert done.returncode in (0, 1), (example, done.stderr)     # 1: a property fails, as some examples show


@pytest.mark.slow
@pytest.mark.parametrize("command,example", [e for e in EXAMPLES if e[0] not in PHYSICS and SLOW.search(e[1])],
                         ids=lambda v: v if isinstance(v, str) else "")
def test_longer_examples_run(command, example, tmp_path):
    for words in _words(example, tmp_path):
        done = subprocess.run([sys.executable, "-m", "gaitnet", *words], capture_output=True, text=True, cwd=tmp_path)
        assert done.returncode in (0, 1), (example, done.stderr)


@pytest.mark.parametrize("command,example", [e for e in EXAMPLES if e[0] in PHYSICS],
                         ids=lambda v: v if isinstance(v, str) else "")
def test_physics_examples_parse(command, example, tmp_path):
    from gaitnet.cli import build_parser
    for words in _words(example, tmp_path):
        args = build_parser().parse_args(words)
        assert args.run is not None
