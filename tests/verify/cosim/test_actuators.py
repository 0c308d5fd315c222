"""verify.cosim.actuators: an actuator that does not reach what it was told is reported stuck."""

from __future__ import annotations

import pytest

from conftest import need_pybullet


pytestmark = pytest.mark.pybullet


@pytest.fixture(autouse=True)
def _pybullet():
    need_pybullet()


def test_a_leg_commanded_past_its_travel_is_reported_stuck():
    """The monitor compares what each actuator was asked with what its joint did: a raise asked past
    the leg's limit arrives at the limit and stays short of the request."""
    from gaitnet.plant.physical import ActuatorCommand, Truth
    from gaitnet.verify.cosim.actuators import ActuatorMonitor, actuator_limits
    monitor = ActuatorMonitor(actuator_limits((-0.675, 0.925), [0], 0.7, 7.5))
    for k in range(1200):
        truth = Truth({0: 0.0}, {0: 0.0}, {0: 0.5}, {}, {}, (0, 0, 0), (0, 0, 0), 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
                      (0, 0, 0), commands={"leg_0": ActuatorCommand("position", 1.2, 0.1)},
                      joints={"leg_0": (min(0.925, 0.5 + k / 1200), 0.0), "stroke": (0.0, 0.0), "turn": (0.0, 0.0)})
        monitor.update(k / 120, truth)
    monitor.finish(10.0)
    [stuck] = monitor.findings
    assert stuck.kind == "leg-stuck" and stuck.details["at_limit"] and "upper limit" in stuck.words
