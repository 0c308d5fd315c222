"""Mutation tests: the checker catches the wiring faults that matter."""

from __future__ import annotations

import pytest

from gaitnet.network import LinkKind, dante2
from gaitnet.plant import AbstractFramewalker
from gaitnet.semantics.compile import CompileOptions, compile_network
from gaitnet.network.edits import with_params
from gaitnet.verify.explicit.mutation import mutants

# with a turn of 5 degrees a step, turn_frame drives the turn and its inhibitions matter
TURNING = with_params(dante2(), "turn_frame", turn=5.0)


def compile_with_faults(network):
    return compile_network(network, AbstractFramewalker(network),
                           CompileOptions(faults=1, fault_kinds=("slip", "bump", "crumble")))


def test_the_turning_network_is_frame_safe():
    from gaitnet.verify.explicit.bfs import check_bfs
    from gaitnet.verify.properties.library import library_property
    ts = compile_with_faults(TURNING)
    assert "turn_drive: advance inner" in ts.command_index
    assert check_bfs(ts, [library_property("frame-safety", TURNING, ts)]).results[0].holds is True


@pytest.mark.slow
@pytest.mark.parametrize("target", ["move_frame", "turn_frame"])
def test_every_inhibit_into_the_body_motion_is_caught_by_frame_safety(target):
    links = [l for l in TURNING.links(LinkKind.INHIBIT) if l.target == target]
    assert len(links) == 16
    results = mutants(TURNING, compile_with_faults, ["frame-safety"], links=links)
    missed = [r.link.describe() for r in results if "frame-safety" not in r.broken]
    assert missed == []


def test_removing_free_foot_inhibition_of_contact_foot_is_caught():
    links = [l for l in TURNING.links(LinkKind.INHIBIT) if l.source == "free_foot[1]" and l.target == "contact_foot[1]"]
    [result] = mutants(TURNING, compile_with_faults, ["leg-exclusion", "walk-liveness"], links=links)
    assert set(result.broken) == {"leg-exclusion", "walk-liveness"}
