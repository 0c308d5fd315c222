"""verify.timed.automata: the network of timed automata both timed exports print."""

from __future__ import annotations

import re

from hypothesis import given, settings, strategies as st

from gaitnet.semantics.expr import evaluate
from gaitnet.semantics.system import FAULT
from gaitnet.verify.timed.automata import automata, ident, identifiers, update_chains

from timed_models import compiled, dante, hexapod, props_of, quick

IDENTIFIER = re.compile(r"[A-Za-z][A-Za-z0-9_]*")


@given(st.lists(st.text(min_size=1, max_size=12), min_size=1, max_size=20))
@settings(max_examples=200, deadline=None)
def test_any_variable_names_become_distinct_identifiers(names):
    """Whatever a file names its variables (dots, brackets, digits first, unicode), every name that
    reaches a timed tool's format is an identifier, and no two variables share one."""
    class Var:
        def __init__(self, name):
            self.name = name

    class System:
        variables = [Var(n) for n in names]

    out = identifiers(System())
    assert all(IDENTIFIER.fullmatch(name) for name in out)
    assert len(set(out)) == len(out)
    assert all(IDENTIFIER.fullmatch(ident(n)) for n in names)


def test_a_firing_updates_every_clocked_command_whose_guard_it_may_change():
    """The update chain of a command holds exactly the clocked commands whose guards read a variable it
    writes (plus ``sys``, and itself last when it is clocked): a clock is reset only when its
    command's enabling may have changed, as the zone graph's semantics says."""
    _, _, ts = compiled(quick(dante()), links="delayed", faults=1)
    clocked, chains = update_chains(ts)
    assert clocked and all(not ts.urgent[c] and ts.commands[c].klass != FAULT for c in clocked)
    from gaitnet.semantics.expr import reads
    for i in range(len(ts.commands)):
        written = set(ts.writes[i])
        expected = {d for d in clocked if d != i and written & reads(ts.commands[d].guard)}
        chain = chains[i]
        assert -1 in chain and set(chain) - {-1, i} == expected
        assert (chain[-1] == i) == (i in clocked)


def test_the_monitor_has_a_location_per_invariant_and_the_liveness_network_none():
    net = quick(hexapod())
    _, _, ts = compiled(net, links="delayed", faults=0)
    props = props_of(net, ts)
    safety = automata(ts, [p.expr for p in props], deadlock=True, titles=[p.name for p in props])
    monitor = next(p for p in safety.processes if p.name == "mon")
    labels = {label for loc in monitor.locations for label in loc.labels}
    assert labels == {f"bad_{k}" for k in range(len(props))} | {"dead", "bad"}
    assert all(safety.labels[f"bad_{k}"] == f"{p.name} fails" for k, p in enumerate(props))
    live = automata(ts, steps=list(ts.facts.steps))
    names = {p.name for p in live.processes}
    assert {"live", "clockwork"} <= names and "mon" not in names
    assert set(live.labels) == {"nostep", "tick"}
    # the step commands may fire only while the guess "no step follows" has not been made
    quiet = live.var("quiet")
    closed = [e for p in live.processes for e in p.edges if e.event in {f"e{s}" for s in ts.facts.steps}]
    assert closed and all(any(quiet.index in _reads(g) for g in e.guard) for e in closed)


def test_every_integer_starts_inside_its_declared_range():
    _, _, ts = compiled(quick(dante()), links="atomic", faults=1)
    net = automata(ts, [], deadlock=True)
    assert all(v.lo <= v.initial <= v.hi for v in net.ints)
    state = tuple(v.initial for v in net.ints)
    for process in net.processes:        # an initial location, and guards that read declared integers only
        process.initial()
        for edge in process.edges:
            for guard in edge.guard:
                evaluate(guard, state)


def _reads(expr) -> set[int]:
    from gaitnet.semantics.expr import reads
    return set(reads(expr))
