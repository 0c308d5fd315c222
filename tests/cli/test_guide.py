"""The guide's worked example runs exactly as written."""

from __future__ import annotations

import re

from conftest import ROOT, run_gaitnet, scaled

GUIDE = (ROOT / "docs" / "guide.md").read_text()


def commands(fragment: str) -> list[list[str]]:
    return [line.split()[1:] for line in GUIDE.splitlines()
            if line.startswith("gaitnet ") and fragment in line]


def test_the_buggy_shuffler_fails_as_the_guide_shows(tmp_path):
    [check] = [c for c in commands("shuffler.yaml") if c[0] == "check"]
    result = run_gaitnet(*check, cwd=ROOT)
    assert result.returncode == 1
    printed = re.search(r"```\n(  static-stability   FAILS.*?)```", GUIDE, re.S).group(1)
    for line in printed.strip().splitlines():
        assert line.strip() in result.stdout


def test_every_guide_command_on_the_example_runs(tmp_path):
    for args in commands("examples/guide/"):
        args = [str(tmp_path / a) if a.endswith((".svg", ".png")) else a for a in args]
        result = run_gaitnet(*args, cwd=ROOT)
        expected = 1 if (any(a.endswith("/shuffler.yaml") for a in args) and args[0] == "check") else 0
        assert result.returncode == expected, (args, result.stdout, result.stderr)
        assert "Traceback" not in result.stderr


def test_the_fix_in_the_guide_is_the_fixed_file():
    block = re.search(r"```yaml\n(.*?)```", GUIDE, re.S).group(1)
    fixed = (ROOT / "examples" / "guide" / "shuffler-fixed.yaml").read_text()
    for line in block.strip().splitlines():
        assert line in fixed


def test_the_guides_python_example_runs_as_written():
    """The library example in the guide uses the installed names and runs."""
    import re
    import subprocess
    import sys
    block = re.search(r"## From Python.*?```python\n(.*?)```", GUIDE, re.S).group(1)
    result = subprocess.run([sys.executable, "-c", block], cwd="/", capture_output=True, text=True, timeout=scaled(300))
    assert result.returncode == 0, result.stderr[-800:]
    assert "static-stability" in result.stdout and "StopReason.EXHAUSTED" in result.stdout
