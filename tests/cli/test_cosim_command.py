"""gaitnet cosim: bad input is refused with exit 2 and one line."""

from __future__ import annotations

import pytest

from conftest import need_pybullet, run_gaitnet


pytestmark = pytest.mark.pybullet


@pytest.fixture(autouse=True)
def _pybullet():
    need_pybullet()


def test_bad_cosim_input_exits_2():
    result = run_gaitnet("cosim", "--minutes", "-3")
    assert result.returncode == 2 and "--minutes" in result.stderr and "Traceback" not in result.stderr
    result = run_gaitnet("cosim", "examples/hexapod.yaml", "--minutes", "0.2")   # not Dante II's body
    assert result.returncode == 2 and "robot.frames" in result.stderr and "Traceback" not in result.stderr
