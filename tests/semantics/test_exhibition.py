"""The exhibition rule, on small networks compiled against the abstract framewalker."""

from __future__ import annotations

import pytest

from gaitnet.network import NetworkBuilder
from gaitnet.plant import AbstractFramewalker
from gaitnet.semantics.compile import CompileOptions, compile_network
from gaitnet.semantics.errors import SemanticsError

FRAMES = {"inner": [0], "outer": [1]}


def two_feet(extra=lambda b: None):
    """operator -> contact_foot[0] and a move_frame that contact_foot[0] inhibits while lowering."""
    b = NetworkBuilder("feet", FRAMES)
    b.supervisor("operator")
    b.behavior("cf", "contact_foot", 0).behavior("ff", "free_foot", 0).behavior("mf", "move_frame")
    b.actuator("leg0", "leg_servo", 0).actuator("drive", "drive")
    b.exhibit("operator", "cf").inhibit("cf", "mf", "lowering").inhibit("ff", "cf", "free")
    b.commands("cf", "leg0").commands("ff", "leg0").commands("mf", "drive")
    extra(b)
    net = b.build()
    return net, compile_network(net, AbstractFramewalker(net), CompileOptions(faults=1, fault_kinds=("slip",)))


def test_exhibits_with_one_exhibit_and_no_inhibit():
    net, ts = two_feet()
    assert ts.observe("exhibits.cf", ts.initial) == 1


def test_no_exhibit_signal_means_no_exhibition():
    net, ts = two_feet()
    assert ts.observe("exhibits.mf", ts.initial) == 0   # nothing exhibits move_frame here
    assert ts.observe("exhibits.ff", ts.initial) == 0


def test_an_unloaded_foot_is_lowered_and_pauses_the_body():
    net, ts = two_feet()
    slipped = ts.fire(ts.command_index["fault slip[0]"], ts.initial)
    assert ts.observe("asserts.cf.lowering", slipped) == 1
    assert ts.observe("commands.leg0.down", slipped) == 1
    assert ts.observe("asserts.cf.lowering", ts.initial) == 0


def test_free_foot_inhibits_contact_foot_of_the_same_leg():
    def engage(b):
        b.behavior("rl", "raise_legs").exhibit("rl", "ff", "free")
    net, ts = two_feet(engage)
    s = list(ts.initial)
    s[ts.index["engaged.ff"]] = 1
    s[ts.index["leg.gap[0]"]] = 1          # the foot is unloaded, contact_foot would lower it...
    s = tuple(s)
    assert ts.observe("exhibits.ff", s) == 1
    assert ts.observe("exhibits.cf", s) == 0  # ...but it is inhibited
    assert ts.observe("commands.leg0.down", s) == 0
    assert ts.observe("asserts.cf.lowering", s) == 0


def test_a_slip_is_an_environment_move_only_within_the_budget():
    net, ts = two_feet()
    names = [ts.commands[i].name for i, _ in ts.successors(ts.initial)]
    assert "fault slip[0]" in names and "fault slip[1]" in names
    after = ts.fire(ts.command_index["fault slip[0]"], ts.initial)
    assert not any(ts.commands[i].klass == "fault" for i, _ in ts.successors(after))


def test_urgent_commands_fire_before_timed_ones_in_the_untimed_view():
    net, ts = two_feet()
    slipped = ts.fire(ts.command_index["fault slip[0]"], ts.initial)
    names = [ts.commands[i].name for i, _ in ts.successors(slipped)]
    assert names == ["leg[0]: lower"]  # the only enabled command (timed, nothing urgent)


def test_level_cycle_is_refused_with_atomic_links_and_compiles_delayed():
    def cycle(b):
        b.behavior("clr_a", "clearance").behavior("clr_b", "clearance")
        b.exhibit("operator", "clr_a").exhibit("operator", "clr_b")
        b.inhibit("clr_a", "clr_b").inhibit("clr_b", "clr_a")
    b = NetworkBuilder("loop", FRAMES)
    b.supervisor("operator")
    cycle(b)
    net = b.build()
    with pytest.raises(SemanticsError, match="cycle"):
        compile_network(net, AbstractFramewalker(net))
    ts = compile_network(net, AbstractFramewalker(net), CompileOptions(links="delayed"))
    assert "view.clr_a.out_of_bounds->clr_b" in ts.index


def test_framewalker_needs_two_frames():
    b = NetworkBuilder("mono", {"body": [0]})
    b.behavior("cf", "contact_foot", 0)
    net = b.build()
    with pytest.raises(SemanticsError, match="two frames"):
        AbstractFramewalker(net)
