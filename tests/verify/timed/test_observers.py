"""verify.timed.observers: the built-in bounds' episodes, and the Python search's observer of them."""

from __future__ import annotations

import pytest

from gaitnet.semantics.expr import evaluate
from gaitnet.verify.timed.observers import BOUND_NAMES, episodes, observer

from timed_models import compiled, dante, hexapod, quick


def _edges(ts, limit=4000):
    """The untimed view's transitions (before, command, after) breadth-first, at most ``limit``."""
    seen, frontier, out = {ts.initial}, [ts.initial], []
    while frontier and len(out) < limit:
        s = frontier.pop(0)
        for c, t in ts.successors(s):
            out.append((s, c, t))
            if t not in seen:
                seen.add(t)
                frontier.append(t)
    return seen, out


@pytest.mark.parametrize("faults", [0, 1])
def test_a_bound_is_defined_where_the_model_has_what_it_measures(faults):
    net = dante()
    _, _, ts = compiled(quick(net), links="atomic", faults=faults, fault_kinds=("slip", "bump"))
    got = episodes(net, ts)
    assert set(got) <= set(BOUND_NAMES) and "unsafe-motion" in got
    assert ("bump-clear" in got) == (faults > 0)      # no bump fault can fire without a budget
    assert ("slip-stop" in got) == (faults > 0)
    if faults:
        assert set(got["bump-clear"].during) == {leg + 1 for leg in net.robot.legs}      # one tag per leg
        slips = {i for i, c in enumerate(ts.commands) if c.fault and c.fault[0] in ("slip", "crumble")}
        assert set(got["slip-stop"].after) == slips


@pytest.mark.parametrize("network", [dante, hexapod])
def test_the_observer_starts_and_ends_each_episode_as_its_expressions_say(network):
    """The observer runs compiled guards; here the episode's expressions are evaluated by the
    interpreter on every transition of the model: an episode begins when its predicate rises (or
    when an ``after`` command fires with it true) and ends when its end expression holds."""
    net = network()
    _, _, ts = compiled(quick(net), links="delayed", faults=1)
    states, edges = _edges(ts)
    for name, episode in episodes(net, ts).items():
        watch = observer(episode, ts, cap=10_000)
        for s, c, t in edges:
            rising = [tag for tag, e in episode.during.items() if evaluate(episode.starts(tag), t)
                      and (c in episode.after if episode.after else not evaluate(episode.starts(tag), s))]
            assert watch.start(s, c, t) == rising, (name, ts.commands[c].name)
        for s in states:
            for tag in episode.during:
                assert watch.ends(tag, s) == bool(evaluate(episode.ends(tag), s)), name
        initial = [] if episode.after else [tag for tag in episode.during
                                             if evaluate(episode.starts(tag), ts.initial)]
        assert watch.initial(ts.initial) == initial
