"""verify.properties.invariants: a user's invariant over the names the compiled system has."""

from __future__ import annotations

import pytest

from gaitnet.network import dante2
from gaitnet.plant import AbstractFramewalker
from gaitnet.semantics.compile import CompileOptions, compile_network
from gaitnet.semantics.errors import SemanticsError
from gaitnet.semantics.expr import evaluate
from gaitnet.verify.properties.invariants import invariant, names_for_invariants

NET = dante2()
TS = compile_network(NET, AbstractFramewalker(NET), CompileOptions(faults=1))


def test_an_invariant_reads_variables_observables_and_locations():
    location = next(v for v in TS.variables if v.name.startswith("loc."))
    text = f"at({location.name[4:]}, {location.labels[0]}) or not at({location.name[4:]}, {location.labels[0]})"
    prop = invariant(text, NET, TS)
    assert prop.name == text and not prop.symmetric
    assert evaluate(prop.expr, TS.initial) == 1


def test_a_misspelt_name_is_refused_with_the_closest_one():
    name = next(n for n in names_for_invariants(TS) if "[" not in n and len(n) > 6)
    with pytest.raises(SemanticsError, match=f"did you mean '{name}'") as err:
        invariant(name[:-1] + "q", NET, TS)
    assert err.value.entry == "--invariant"


def test_at_needs_a_behavior_with_locations_and_one_of_them():
    with pytest.raises(SemanticsError, match="at\\(B, L\\)"):
        invariant("at(nobody, nowhere)", NET, TS)
