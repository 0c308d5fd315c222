"""verify.timed.zone_graph: timing orders what the untimed view leaves free, so the timed model reaches a subset."""

from __future__ import annotations

from gaitnet.verify.timed.digital import explore

from timed_models import compiled, dante, quick


def test_timing_rules_out_interleavings_the_untimed_view_allows():
    """Motion times order events the untimed view lets happen in any order: the timed model
    reaches a strict subset of the untimed view's states (every timed run is an untimed run)."""
    net = quick(dante())
    _, _, ts = compiled(net, links="atomic", faults=1)
    digital = explore(ts)
    untimed, frontier = {ts.initial}, [ts.initial]
    while frontier:
        s = frontier.pop()
        for _, t in ts.successors(s):
            if t not in untimed:
                untimed.add(t)
                frontier.append(t)
    assert digital.discrete < untimed
