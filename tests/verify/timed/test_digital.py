"""verify.timed.digital: digital clocks, an independent semantics of the same windows, reach the zone graph's discrete states."""

from __future__ import annotations

import pytest

from gaitnet.semantics.functions import guard_function
from gaitnet.verify.timed.digital import explore
from gaitnet.verify.timed.search import search
from gaitnet.verify.timed.zone_graph import TimedView

from timed_models import compiled, dante, props_of, quick


@pytest.mark.slow
def test_digital_clocks_reach_exactly_the_discrete_states_of_the_zone_graph():
    """Two independent algorithms over the same system: integer clocks and zones."""
    cases = [(quick(dante()), "atomic", 0), (quick(dante()), "atomic", 1)]
    for net, links, faults in cases:
        _, _, ts = compiled(net, links=links, faults=faults)
        props = props_of(net, ts)
        guards = [guard_function(p.expr) for p in props]
        digital = explore(ts, guards)
        zones = search(TimedView(ts), guards, deadlock=True)
        assert digital.complete and zones.complete
        assert digital.discrete == {n.state for n in zones.nodes}, (net.name, links, faults)
        assert sorted(digital.found) == sorted(zones.found)
        assert (digital.deadlock is None) == (zones.deadlock is None)
