"""Partial-order reduction keeps every verdict: with and without it, on every model family the suite uses.

Atomic links (where the urgency of the behaviours leaves little to reduce), delayed links cut
at a state limit (a property that fails must fail with the reduction too), the example
networks exhaustively, planted deadlocks and invariants that fail, and the reduction's
own conditions: no ample set ever holds a visible command or one that changes urgency.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from conftest import run_gaitnet
from gaitnet.network import LinkKind, dante2, load_network
from gaitnet.plant import AbstractFramewalker
from gaitnet.semantics.compile import CompileOptions, compile_network
from gaitnet.semantics.expr import reads
from gaitnet.verify.results import Limits
from gaitnet.verify.explicit.bfs import check_bfs
from gaitnet.verify.explicit.por import StubbornSets, visible_variables
from gaitnet.verify.properties.library import DEFAULT, library_property
from gaitnet.verify.properties.invariants import invariant

from conftest import without

EXAMPLES = Path(__file__).resolve().parents[3] / "examples"
SAFETY = tuple(n for n in DEFAULT if n != "walk-liveness")


def _compare(net, options, names=SAFETY, max_states=None, extra=()):
    ts = compile_network(net, AbstractFramewalker(net), options)
    props = [library_property(n, net, ts) for n in names] + [invariant(e, net, ts) for e in extra]
    full = check_bfs(ts, props, Limits(max_states=max_states), core="python")
    reduced = check_bfs(ts, props, Limits(max_states=max_states), core="python", por=True)
    assert reduced.states <= full.states or not full.complete
    for f, r in zip(full.results, reduced.results):
        if full.complete and reduced.complete:
            assert (f.name, f.verdict) == (r.name, r.verdict)
        elif f.holds is False and full.complete:
            assert r.holds is False, f.name
        if r.holds is False:                      # a reduced counterexample is a real run that shows it
            for (_, before), (command, after) in zip(r.path, r.path[1:]):
                assert (command, after) in ts.successors(before)
    return full, reduced


@pytest.mark.parametrize("faults", [0, 1, 2])
def test_dante_atomic(faults):
    _compare(dante2(), CompileOptions(faults=faults))


@pytest.mark.parametrize("path", sorted(EXAMPLES.rglob("*.yaml")), ids=lambda p: p.stem)
@pytest.mark.parametrize("faults", [0, 1])
def test_example_networks_delayed(path, faults):
    full, reduced = _compare(load_network(path), CompileOptions(links="delayed", faults=faults), max_states=60_000)
    if path.stem == "shuffler" and faults == 0:        # the guide's deadlocking network
        assert full.results[SAFETY.index("no-deadlock")].holds is False
        assert reduced.results[SAFETY.index("no-deadlock")].holds is False


def test_planted_invariant_failure_is_kept():
    net = without(dante2(), "contact_foot[5]", "move_frame")
    full, reduced = _compare(net, CompileOptions(faults=1, fault_kinds=("slip",)), names=("frame-safety",))
    assert full.results[0].holds is False and reduced.results[0].holds is False


def test_dante_delayed_keeps_the_failures_it_finds():
    net = dante2()
    full, reduced = _compare(net, CompileOptions(links="delayed", faults=1), max_states=30_000)
    assert {r.name for r in full.results if r.holds is False} <= {r.name for r in reduced.results if r.holds is False} \
        or not reduced.complete


def test_planted_deadlock_is_kept():
    net = without(dante2(), "lower_legs", "sit_still", kind=LinkKind.EXHIBIT)
    full, reduced = _compare(net, CompileOptions(faults=0), names=("no-deadlock",))
    assert full.results[0].holds is False and reduced.results[0].holds is False


def test_no_ample_set_holds_a_visible_or_urgency_changing_command():
    net = dante2()
    ts = compile_network(net, AbstractFramewalker(net), CompileOptions(links="delayed", faults=1))
    prop = library_property("frame-safety", net, ts)
    visible = visible_variables(ts, [prop.expr])
    stub = StubbornSets(ts, visible)
    urgent_reads = set().union(*(reads(c.guard) for k, c in enumerate(ts.commands) if ts.urgent[k]))
    seen, frontier, reduced = {ts.initial}, [ts.initial], 0
    while frontier and len(seen) < 5_000:
        state = frontier.pop(0)
        succ = ts.successors(state)
        chosen = stub.ample(state, [c for c, _ in succ])
        if chosen is not None:
            reduced += 1
            assert set(chosen) < {c for c, _ in succ}
            for c in chosen:
                written = {v for v, _ in ts.commands[c].assign}
                assert not written & visible and not written & urgent_reads
        for _, t in succ:
            if t not in seen:
                seen.add(t)
                frontier.append(t)
    assert reduced > 0                 # delayed links leave something to reduce


def test_cli_por():
    result = run_gaitnet("check", "--links", "delayed", "--faults", "0", "--property", "leg-exclusion", "--por",
                         "--max-states", "20000")
    assert result.returncode == 1, result.stdout + result.stderr
    assert "partial-order reduction" in result.stdout
    refused = run_gaitnet("check", "--por", "--search", "dfs")
    assert refused.returncode == 2 and "Traceback" not in refused.stderr
