"""verify.timed.symmetry: the leg symmetry on symbolic states, against the unreduced zone graph."""

from __future__ import annotations

import pytest

from gaitnet.semantics.functions import guard_function
from gaitnet.verify.explicit.symmetry import leg_symmetry
from gaitnet.verify.timed.search import search
from gaitnet.verify.timed.symmetry import ZoneSymmetry
from gaitnet.verify.timed.zone_graph import TimedView

from timed_models import compiled, dante, hexapod, props_of, quick


@pytest.mark.parametrize("network, links, faults", [(dante, "atomic", 1), (hexapod, "delayed", 0)])
def test_the_reduced_zone_graph_reaches_one_state_per_orbit_with_the_same_verdicts(network, links, faults):
    net = quick(network())
    _, _, ts = compiled(net, links=links, faults=faults)
    props = props_of(net, ts)
    symmetry = leg_symmetry(net, ts, props)
    assert symmetry is not None
    zsym = ZoneSymmetry(ts, symmetry)
    guards = [guard_function(p.expr) for p in props]
    full = search(TimedView(ts), guards, deadlock=True)
    reduced = search(TimedView(ts), guards, deadlock=True, symmetry=zsym)
    assert full.complete and reduced.complete
    orbits = {zsym.canonical(n.state, n.tag, n.active, n.zone)[0] for n in full.nodes}
    assert orbits == {n.state for n in reduced.nodes}
    assert len(orbits) < len({n.state for n in full.nodes})          # the symmetry did reduce
    assert sorted(full.found) == sorted(reduced.found)
    assert (full.deadlock is None) == (reduced.deadlock is None)


def test_a_canonical_form_is_its_own_canonical_form():
    net = quick(dante())
    _, _, ts = compiled(net, links="delayed", faults=0)
    zsym = ZoneSymmetry(ts, leg_symmetry(net, ts, props_of(net, ts)))
    for node in search(TimedView(ts), [], symmetry=None, max_states=3000).nodes:
        once = zsym.canonical(node.state, node.tag, node.active, node.zone)
        twice = zsym.canonical(*once)
        assert twice[0] == once[0] and twice[1] == once[1] and twice[2] == once[2]
        assert twice[3] == once[3]
