"""verify.properties.value_sets: what values a variable can take, which decides vacuity before any search."""

from __future__ import annotations

from gaitnet.network import dante2
from gaitnet.plant import AbstractFramewalker
from gaitnet.semantics.compile import CompileOptions, compile_network
from gaitnet.verify.properties.library import library_property


def test_value_sets_see_that_without_faults_no_leg_is_ever_bumped():
    from gaitnet.verify.properties.value_sets import can_hold, possible_values
    for faults, bumped in ((0, False), (1, True)):
        network = dante2()
        ts = compile_network(network, AbstractFramewalker(network), CompileOptions(faults=faults))
        sets = possible_values(ts)
        assert all(value in range(v.domain) for v, values in zip(ts.variables, sets) for value in values)
        assert sets[ts.index["leg.bump[0]"]] == (frozenset({0, 1}) if bumped else frozenset({0}))
        prop = library_property("bump-response", network, ts)
        assert can_hold(prop.antecedent, sets) is bumped
        assert can_hold(library_property("physical-frame-safety", network, ts).antecedent, sets)
