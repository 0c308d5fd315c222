"""Symmetry reduction: derived from the graph, verified on the system, verdict-preserving."""

from __future__ import annotations

import json

import pytest

from conftest import run_gaitnet
from gaitnet.network import dante2
from gaitnet.plant import AbstractFramewalker
from gaitnet.semantics.compile import CompileOptions, compile_network
from gaitnet.verify.results import Limits
from gaitnet.verify.explicit.bfs import check_bfs
from gaitnet.verify.properties.library import DEFAULT, library_property
from gaitnet.verify.properties.invariants import invariant
from gaitnet.verify.explicit.symmetry import leg_symmetry

from conftest import without


def system(network, faults=1, kinds=("slip", "bump", "crumble"), links="atomic"):
    return compile_network(network, AbstractFramewalker(network),
                           CompileOptions(links=links, faults=faults, fault_kinds=kinds))


@pytest.mark.parametrize("faults", [0, 1, 2])
def test_reduced_and_full_searches_agree(faults):
    net = dante2()
    ts = system(net, faults)
    props = [library_property(n, net, ts) for n in DEFAULT if n != "walk-liveness"]
    sym = leg_symmetry(net, ts, props)
    assert sym is not None and set(sym.frames) == {"inner", "outer"}
    full, reduced = check_bfs(ts, props), check_bfs(ts, props, symmetry=sym)
    assert [r.holds for r in full.results] == [r.holds for r in reduced.results]
    assert reduced.states < full.states
    assert reduced.reductions and not full.reductions


def test_every_state_maps_to_a_reachable_canonical_state():
    net = dante2()
    ts = system(net, 1)
    props = [library_property(n, net, ts) for n in DEFAULT]
    sym = leg_symmetry(net, ts, props)
    from collections import deque
    seen, queue = {ts.initial}, deque([ts.initial])
    while queue:
        s = queue.popleft()
        for _, t in ts.successors(s):
            if t not in seen:
                seen.add(t)
                queue.append(t)
    orbits = {sym.canonical(s) for s in seen}
    assert orbits <= seen and len(orbits) == check_bfs(ts, props, symmetry=sym).states


def test_a_leg_specific_invariant_switches_the_reduction_off():
    net = dante2()
    ts = system(net, 1)
    assert leg_symmetry(net, ts, [invariant("leg.h[0] == 0 or leg.h[4] == 0", net, ts)]) is None


def test_an_asymmetric_wiring_keeps_only_the_symmetric_frame():
    broken = without(dante2(), "contact_foot[5]", "move_frame")
    ts = system(broken, 1, ("slip",))
    props = [library_property("frame-safety", broken, ts)]
    sym = leg_symmetry(broken, ts, props)
    assert sym is not None and set(sym.frames) == {"inner"}
    report = check_bfs(ts, props, symmetry=sym)
    path = report.results[0].path
    assert report.results[0].holds is False
    # the reduced search's counterexample is a real run of the system
    for (_, before), (command, after) in zip(path, path[1:]):
        assert (command, after) in ts.successors(before)


def test_delayed_links_reduce_and_still_find_the_race():
    net = dante2()
    ts = system(net, 0, links="delayed")
    props = [library_property("leg-exclusion", net, ts)]
    sym = leg_symmetry(net, ts, props)
    assert sym is not None
    report = check_bfs(ts, props, Limits(max_states=20_000), symmetry=sym)
    assert report.results[0].holds is False and report.results[0].depth == 4


def test_command_line_reports_the_reduction():
    reduced = json.loads(run_gaitnet("check", "--json", "--faults", "2").stdout)
    full = json.loads(run_gaitnet("check", "--json", "--faults", "2", "--no-reduce").stdout)
    assert reduced["reductions"] and not full["reductions"]
    assert full["states"] == 24860 and reduced["states"] < full["states"]
    assert [p["holds"] for p in reduced["properties"]] == [p["holds"] for p in full["properties"]]
