"""Depth-first search: the same verdicts as breadth-first search wherever both decide, and the
deep delayed-link deadlock that breadth-first search cannot reach, found and replayed."""

from __future__ import annotations

import json

import pytest

from conftest import run_gaitnet
from gaitnet.network import dante2, load_network
from gaitnet.plant import AbstractFramewalker, FramewalkerParameters
from gaitnet.semantics.compile import CompileOptions, compile_network
from gaitnet.verify.results import Limits
from gaitnet.verify.explicit.bfs import check_bfs
from gaitnet.verify.explicit.dfs import check_dfs
from gaitnet.verify.properties.library import DEFAULT, library_property
from gaitnet.verify.explicit.symmetry import leg_symmetry

from conftest import without

SAFETY = tuple(n for n in DEFAULT if n != "walk-liveness")


def _models():
    hexapod = load_network("examples/hexapod.yaml")
    broken = without(dante2(), "contact_foot[5]", "move_frame")
    return [("dante2", dante2(), 0), ("dante2", dante2(), 1), ("posture-at-rest", dante2("posture-at-rest"), 1),
            ("hexapod", hexapod, 0), ("mutant", broken, 1)]


@pytest.mark.parametrize("name,network,faults", _models(), ids=[f"{m[0]}-{m[2]}" for m in _models()])
@pytest.mark.parametrize("reduce", [False, True], ids=["full", "symmetry"])
def test_dfs_and_bfs_agree(name, network, faults, reduce):
    ts = compile_network(network, AbstractFramewalker(network, FramewalkerParameters()),
                         CompileOptions(faults=faults))
    props = [library_property(n, network, ts) for n in SAFETY]
    symmetry = leg_symmetry(network, ts, props) if reduce else None
    bfs = check_bfs(ts, props, Limits(), None, symmetry)
    for shorten in (False, True):
        dfs = check_dfs(ts, props, Limits(), None, symmetry, shorten=shorten)
        for a, b in zip(bfs.results, dfs.results):
            assert (a.name, a.holds) == (b.name, b.holds), (name, shorten)
            if b.holds is False:
                assert len(b.path) >= len(a.path)                 # bfs is shortest
                state = b.path[-1][1]
                prop = next(p for p in props if p.name == b.name)
                assert (not ts.successors(state)) if prop.kind == "deadlock" else True
                for (c, s), (_, before) in zip(b.path[1:], b.path):   # a real run, step by step
                    assert (c, s) in ts.successors(before)
        if not any(r.holds is False for r in bfs.results):
            assert dfs.complete and dfs.states == bfs.states          # the same reachable set, when exhaustive


def test_a_depth_bound_that_cuts_decides_no_holds():
    net = dante2()
    ts = compile_network(net, AbstractFramewalker(net), CompileOptions(faults=0))
    props = [library_property("frame-safety", net, ts)]
    report = check_dfs(ts, props, depth_bound=20)
    assert not report.complete and "depth bound" in report.reason and report.results[0].holds is None


def test_shortening_never_lengthens():
    net = dante2()
    ts = compile_network(net, AbstractFramewalker(net), CompileOptions(links="delayed", faults=1))
    props = [library_property("no-deadlock", net, ts)]
    symmetry = leg_symmetry(net, ts, props)
    first = check_dfs(ts, props, Limits(timeout=60), None, symmetry)
    shorter = check_dfs(ts, props, Limits(timeout=4), None, symmetry, shorten=True)   # runs until a limit
    assert first.results[0].holds is False and shorter.results[0].holds is False
    assert len(shorter.results[0].path) <= len(first.results[0].path)


def test_dfs_finds_the_delayed_link_deadlock_and_it_replays(tmp_path):
    trace, plot = tmp_path / "dl.jsonl", tmp_path / "dl.png"
    result = run_gaitnet("check", "--links", "delayed", "--faults", "0", "--property", "no-deadlock",
                         "--search", "dfs", "--counterexample", str(trace), "--plot", str(plot), "--json")
    assert result.returncode == 1, result.stderr
    info = json.loads(result.stdout)
    [verdict] = info["properties"]
    assert verdict["verdict"] == "fails" and verdict["depth"] > 100       # far beyond breadth-first reach
    assert "depth-first" in " ".join(info["reductions"])
    assert plot.read_bytes()[:4] == b"\x89PNG"
    again = run_gaitnet("replay", str(trace))
    assert again.returncode == 0 and "no-deadlock fails" in again.stdout


def test_dfs_leaves_walk_liveness_undecided_and_shorten_needs_dfs():
    result = run_gaitnet("check", "--search", "dfs", "--faults", "0", "--property", "walk-liveness", "--json")
    assert result.returncode == 3
    assert json.loads(result.stdout)["properties"][0]["verdict"] == "undecided"
    assert run_gaitnet("check", "--shorten").returncode == 2
