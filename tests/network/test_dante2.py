"""The built-in Dante II network has the paper's 24 processes and links."""

from __future__ import annotations

from collections import Counter

import pytest

from gaitnet.network import LinkKind, NetworkError, NodeKind, VARIANTS, dante2, fingerprint

EX, IN = LinkKind.EXHIBIT, LinkKind.INHIBIT


@pytest.fixture(scope="module")
def net():
    return dante2()


def signals(net, kind):
    return {(l.source, l.target) for l in net.links(kind)}


def test_twenty_four_processes_of_ten_types(net):
    types = Counter(n.type for n in net.behaviors())
    assert sum(types.values()) == 24
    assert types == {"contact_foot": 8, "free_foot": 8, "raise_legs": 1, "move_frame": 1,
                     "turn_frame": 1, "lower_legs": 1, "sit_still": 1, "roll": 1, "pitch": 1,
                     "clearance": 1}


def test_frames_hold_four_legs_each(net):
    assert dict(net.robot.frames) == {"inner": (0, 1, 2, 3), "outer": (4, 5, 6, 7)}
    assert [net.frame_of(f"free_foot[{i}]") for i in (0, 4)] == ["inner", "outer"]


def test_reflexes_pause_the_body(net):
    inhibits = signals(net, IN)
    for leg in range(8):
        for body in ("move_frame", "turn_frame"):
            assert (f"contact_foot[{leg}]", body) in inhibits
            assert (f"free_foot[{leg}]", body) in inhibits
        assert (f"free_foot[{leg}]", f"contact_foot[{leg}]") in inhibits
        # a free foot never inhibits another leg's contact foot
        assert not any((f"free_foot[{leg}]", f"contact_foot[{o}]") in inhibits
                       for o in range(8) if o != leg)


def test_walk_cycle_links(net):
    exhibits = signals(net, EX)
    for link in [("raise_legs", "move_frame"), ("raise_legs", "turn_frame"),
                 ("move_frame", "lower_legs"), ("turn_frame", "lower_legs"),
                 ("lower_legs", "sit_still"), ("sit_still", "raise_legs")]:
        assert link in exhibits
    assert all(("raise_legs", f"free_foot[{i}]") in exhibits for i in range(8))


def test_clearance_overrides_roll_and_pitch(net):
    assert {("clearance", "roll"), ("clearance", "pitch")} <= signals(net, IN)


def test_every_signal_link_names_its_port(net):
    assert all(l.port for l in net.links() if l.kind.is_signal)
    ports = {(l.source.split("[")[0], l.port) for l in net.links(IN)}
    assert ("free_foot", "freeing") in ports and ("contact_foot", "lowering") in ports


def test_posture_at_rest_holds_posture_while_any_leg_is_free():
    at_rest, final = dante2("posture-at-rest"), dante2()
    extra = signals(at_rest, IN) - signals(final, IN)
    assert extra == {(f"free_foot[{i}]", p) for i in range(8) for p in ("roll", "pitch", "clearance")}
    assert at_rest != final and fingerprint(at_rest) != fingerprint(final)


def test_variants_all_build():
    for name in VARIANTS:
        assert len(dante2(name).behaviors()) == 24


def test_unknown_variant_names_the_choices():
    with pytest.raises(NetworkError, match="posture-at-rest"):
        dante2("posture-sometimes")


def test_sensors_and_actuators_of_section_2(net):
    kinds = Counter(n.kind for n in net.nodes())
    assert kinds[NodeKind.ACTUATOR] == 11  # eight legs, stroke, turn and tether
    assert kinds[NodeKind.SUPERVISOR] == 1
    assert net.params_of("move_frame")["stroke"] == pytest.approx(1.22)   # the body advances 0.61 m a step
