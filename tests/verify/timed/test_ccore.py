"""verify.timed.ccore: the compiled timed core against the Python zone search and against digital clocks."""

from __future__ import annotations

import pytest

from gaitnet.semantics.functions import guard_function
from gaitnet.verify.timed import ccore
from gaitnet.verify.timed.modes import Mode
from gaitnet.verify.timed.digital import explore
from gaitnet.verify.timed.search import search
from gaitnet.verify.timed.zone_graph import TimedView

from timed_models import compiled, dante, hexapod, needs_cc, props_of, quick


@needs_cc
def test_compiled_core_equals_the_python_search():
    net = quick(dante())
    for net, links, faults in ((net, "atomic", 1), (quick(hexapod()), "atomic", 1)):
        _, _, ts = compiled(net, links=links, faults=faults)
        props = props_of(net, ts)
        ref = search(TimedView(ts), [guard_function(p.expr) for p in props], deadlock=True)
        source = ccore.model_source(ts, [p.expr for p in props], None, 0, None, list(ts.facts.steps))
        got = ccore.run(ccore.build(source), Mode.EXACT_INCLUSION, None, None, None, False)
        assert (got.nodes, got.discrete) == (len(ref.nodes), ref.discrete)
        assert sorted(got.found) == sorted(ref.found)
        assert (got.deadlock is None) == (ref.deadlock is None)


@needs_cc
@pytest.mark.slow
def test_digital_clocks_and_the_compiled_core_agree_with_delayed_links():
    net = quick(dante())
    _, _, ts = compiled(net, links="delayed", faults=0)
    props = props_of(net, ts)
    digital = explore(ts, [guard_function(p.expr) for p in props])
    source = ccore.model_source(ts, [p.expr for p in props], None, 0, None, list(ts.facts.steps))
    for mode in (Mode.EXACT_INCLUSION, Mode.HULL):
        got = ccore.run(ccore.build(source), mode, None, None, None, False)
        assert got.discrete == len(digital.discrete)
        assert sorted(got.found) == sorted(digital.found)
        assert (got.deadlock is None) == (digital.deadlock is None)
