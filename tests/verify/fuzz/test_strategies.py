"""verify.fuzz.strategies: the schedule strategies drive the engine from a user's own hypothesis test."""

from __future__ import annotations

from hypothesis import given, settings

from gaitnet.network import dante2
from gaitnet.plant import AbstractFramewalker
from gaitnet.semantics.compile import CompileOptions, compile_network
from gaitnet.verify.fuzz.campaign import FuzzTarget
from gaitnet.verify.properties.library import library_property
from gaitnet.verify.fuzz.strategies import schedules


OPTIONS = CompileOptions(faults=2, fault_kinds=("slip", "bump", "crumble"))
NET = dante2()
TS = compile_network(NET, AbstractFramewalker(NET), OPTIONS)


@settings(max_examples=60)
@given(schedules(NET, TS, max_faults=2, horizon=100.0))
def test_users_can_drive_the_engine_with_the_strategies(schedule):
    t = FuzzTarget(NET, AbstractFramewalker(NET), OPTIONS, [library_property("frame-safety", NET, TS)], 100.0)
    assert t.run(schedule).violated is None
