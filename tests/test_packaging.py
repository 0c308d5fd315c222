"""What ``pip install`` puts into a user's environment: the one name ``gaitnet``, and everything it needs."""

from __future__ import annotations

import os
import subprocess
import sys
import zipfile

import pytest

from conftest import ROOT, scaled


@pytest.mark.slow
def test_the_wheel_holds_only_gaitnet_and_runs_from_an_install(tmp_path):
    built = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(tmp_path / "dist"),
                            str(ROOT)], capture_output=True, text=True, timeout=scaled(900))
    assert built.returncode == 0, built.stderr[-1500:]
    wheel = next((tmp_path / "dist").glob("gaitnet-*.whl"))
    names = zipfile.ZipFile(wheel).namelist()
    assert {n.split("/")[0] for n in names if not n.split("/")[0].endswith(".dist-info")} == {"gaitnet"}
    for needed in ("gaitnet/network/graph.py", "gaitnet/verify/front_door.py", "gaitnet/verify/explicit/native.c",
                   "gaitnet/verify/timed/core.c", "gaitnet/verify/cosim/data/cosim-goldens.json"):
        assert needed in names, needed
    target = tmp_path / "site"
    installed = subprocess.run([sys.executable, "-m", "pip", "install", "--no-deps", "-q", "--target", str(target),
                                str(wheel)], capture_output=True, text=True, timeout=scaled(600))
    assert installed.returncode == 0, installed.stderr[-1500:]
    env = dict(os.environ, PYTHONPATH=str(target))
    away = tmp_path / "elsewhere"
    away.mkdir()
    for bare in ("network", "semantics", "plant", "verify"):
        probe = subprocess.run([sys.executable, "-c", f"import {bare}"], cwd=away, env=env, capture_output=True,
                               text=True, timeout=scaled(120))
        assert probe.returncode != 0 and "ModuleNotFoundError" in probe.stderr, bare
    run = subprocess.run([sys.executable, "-c", "import gaitnet.network, sys; print(gaitnet.network.__file__); "
                          "from gaitnet.entry import main; sys.argv = ['gaitnet', 'validate', '--json']; "
                          "sys.exit(main())"], cwd=away, env=env, capture_output=True, text=True, timeout=scaled(300))
    assert run.returncode == 0, run.stderr[-1500:]
    assert run.stdout.splitlines()[0].startswith(str(target)) and '"valid": true' in run.stdout
