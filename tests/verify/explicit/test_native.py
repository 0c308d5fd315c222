"""The compiled core against the Python search: same states, same order, same verdicts and runs.

Every model family the suite uses is searched by both cores (with and without the leg
symmetry, atomic and delayed links, the Dante II variants, the example networks and
link-removal mutants); a difference in any count, verdict, counterexample, antecedent
depth or response witness fails. Delayed-link models are cut at a state limit, which
both cores must reach at the same state.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from gaitnet.network import dante2, load_network
from gaitnet.network.dante2 import VARIANTS
from gaitnet.plant import AbstractFramewalker
from gaitnet.semantics.compile import CompileOptions, compile_network
from gaitnet.verify.explicit import native
from gaitnet.verify.results import Limits
from gaitnet.verify.explicit.bfs import check_bfs
from gaitnet.verify.explicit.mutation import without_link
from gaitnet.verify.explicit.runs import rerun
from gaitnet.verify.properties.library import DEFAULT, library_property
from gaitnet.verify.explicit.symmetry import leg_symmetry

from conftest import need_binary, run_gaitnet

@pytest.fixture(autouse=True)
def _compiler():
    """Skip without a C compiler, except in CI, where its absence is a failure."""
    if not native.available():
        need_binary("cc", "gcc")
EXAMPLES = Path(__file__).resolve().parents[3] / "examples"


def _signature(report) -> tuple:
    return (report.states, report.transitions, report.depth, report.complete, report.reason,
            [(r.name, r.verdict, r.note, r.antecedent_depth, r.worst_seconds,
              None if r.path is None else [c for c, _ in r.path], None if r.path is None else r.path[-1][1],
              None if r.witness is None else [c for c, _ in r.witness]) for r in report.results])


def _both(net, options: CompileOptions, reduce: bool, max_states: int | None = None,
          names=tuple(n for n in DEFAULT if n != "walk-liveness")):
    ts = compile_network(net, AbstractFramewalker(net), options)
    props = [library_property(n, net, ts) for n in names]
    symmetry = leg_symmetry(net, ts, props) if reduce else None
    python = check_bfs(ts, props, Limits(max_states=max_states), None, symmetry, set(ts.facts.steps), core="python")
    compiled = check_bfs(ts, props, Limits(max_states=max_states), None, symmetry, set(ts.facts.steps),
                     core="compiled")
    assert compiled.core == "compiled" and python.core == "python"
    assert _signature(compiled) == _signature(python)
    return python, compiled


@pytest.mark.parametrize("faults", [0, 1, 2, 3])
@pytest.mark.parametrize("reduce", [False, True], ids=["full", "symmetry"])
def test_dante_atomic(faults, reduce):
    python, _ = _both(dante2(), CompileOptions(faults=faults), reduce)
    assert python.complete


@pytest.mark.parametrize("faults", [0, 1])
@pytest.mark.parametrize("reduce", [False, True], ids=["full", "symmetry"])
def test_dante_delayed_up_to_a_state_limit(faults, reduce):
    python, _ = _both(dante2(), CompileOptions(links="delayed", faults=faults), reduce, max_states=20_000)
    assert not python.complete and "state limit" in python.reason


@pytest.mark.parametrize("variant", sorted(VARIANTS))
def test_dante_variants(variant):
    _both(dante2(variant), CompileOptions(faults=1, fault_kinds=("slip", "bump", "crumble", "tilt")), True)


@pytest.mark.parametrize("path", sorted(EXAMPLES.rglob("*.yaml")), ids=lambda p: p.stem)
@pytest.mark.parametrize("links", ["atomic", "delayed"])
def test_example_networks(path, links):
    _both(load_network(path), CompileOptions(links=links, faults=1), True, max_states=20_000)


@pytest.mark.parametrize("k", [0, 7, 15, 23])
def test_link_removal_mutants(k):
    net = dante2()
    links = list(net.links())
    _both(without_link(net, links[k % len(links)]), CompileOptions(faults=1), False)


def test_large_model_verdicts_and_store():
    """Fault budget 5: the deadlock and static-stability failures, in a store of a few dozen bytes a state."""
    net = dante2()
    ts = compile_network(net, AbstractFramewalker(net), CompileOptions(faults=5))
    props = [library_property(n, net, ts) for n in ("frame-safety", "static-stability", "no-deadlock")]
    report = check_bfs(ts, props, core="compiled")
    assert report.complete and report.states > 1_000_000
    assert [r.verdict for r in report.results] == ["holds", "fails", "fails"]
    assert report.store_bytes / report.states < 100
    for r in report.results[1:]:              # the runs are real: every step a successor in ts
        for (_, before), (command, after) in zip(r.path, r.path[1:]):
            assert (command, after) in ts.successors(before)


def test_auto_hands_a_large_model_to_the_compiled_core():
    net = dante2()
    ts = compile_network(net, AbstractFramewalker(net), CompileOptions(faults=3))
    props = [library_property("frame-safety", net, ts)]
    assert check_bfs(ts, props, core="auto").core == "compiled"          # 118,000 states
    small = compile_network(net, AbstractFramewalker(net), CompileOptions(faults=0))
    assert check_bfs(small, [library_property("frame-safety", net, small)], core="auto").core == "python"


def test_a_time_limit_stops_the_compiled_core():
    net = dante2()
    ts = compile_network(net, AbstractFramewalker(net), CompileOptions(links="delayed", faults=2))
    props = [library_property("no-deadlock", net, ts)]
    check_bfs(ts, props, Limits(max_states=10), core="compiled")         # the same binary, built outside the limit
    report = check_bfs(ts, props, Limits(timeout=1.0), core="compiled")
    assert not report.complete and report.reason == "time limit (1 s) reached"
    assert report.results[0].holds is None and report.seconds < 3 * 1.0     # stopped near its limit


def test_a_path_that_is_not_a_run_is_refused():
    net = dante2()
    ts = compile_network(net, AbstractFramewalker(net), CompileOptions(faults=0))
    enabled = {c for c, _ in ts.successors(ts.initial)}
    bogus = next(c for c in range(len(ts.commands)) if c not in enabled)
    with pytest.raises(RuntimeError, match="not a successor"):
        rerun(ts, [bogus])


def test_cli_reports_the_core_and_its_store(tmp_path):
    trace = tmp_path / "cx.jsonl"
    result = run_gaitnet("check", "--faults", "4", "--property", "no-deadlock", "--core", "compiled",
                         "--counterexample", str(trace), "--json")
    assert result.returncode == 1, result.stderr
    info = json.loads(result.stdout)
    assert info["core"] == "compiled" and 0 < info["store_bytes_per_state"] < 400
    assert info["properties"][0]["verdict"] == "fails"
    replay = run_gaitnet("replay", str(trace))
    assert replay.returncode == 0, replay.stdout + replay.stderr


@pytest.mark.parametrize("faults", [0, 1, 2])
@pytest.mark.parametrize("broken", [False, True], ids=["dante", "livelock"])
def test_walk_liveness_same_verdict_and_lasso(faults, broken):
    from gaitnet.verify.explicit.liveness import check_walk_liveness
    from conftest import without
    net = without(dante2(), "free_foot[2]", "contact_foot[2]") if broken else dante2()
    ts = compile_network(net, AbstractFramewalker(net), CompileOptions(faults=faults))
    steps = set(ts.facts.steps)
    ours, reference = native.walk_liveness(ts, sorted(steps)), check_walk_liveness(ts, steps)
    assert (ours.holds, ours.states) == (reference.holds, reference.states) == (not broken, reference.states)
    if broken:
        assert ours.stem == [c for c, _ in reference.stem[1:]] and ours.cycle == [c for c, _ in reference.cycle]
        run = rerun(ts, ours.stem + ours.cycle)               # a lasso: it closes on itself
        assert run[len(ours.stem)][1] == run[-1][1]


def test_check_hands_a_large_liveness_graph_to_the_compiled_core():
    net = dante2()
    ts = compile_network(net, AbstractFramewalker(net), CompileOptions(faults=3))
    props = [library_property("walk-liveness", net, ts)]
    steps = set(ts.facts.steps)
    auto = check_bfs(ts, props, step_commands=steps, symmetry=leg_symmetry(net, ts, props))
    python = check_bfs(ts, props, step_commands=steps, core="python")
    assert auto.results[0].verdict == python.results[0].verdict == "holds"
