"""SPIN, on the Promela export of the same compiled system, agrees with the checker.

This is the project's strongest evidence that the checker is right: with
reductions off, SPIN's stored-state count equals ours, and every verdict agrees.
"""

from __future__ import annotations

import pytest

from conftest import need_binary
from gaitnet.network import dante2
from gaitnet.plant import AbstractFramewalker
from gaitnet.semantics.compile import CompileOptions, compile_network
from gaitnet.verify.explicit.bfs import check_bfs
from gaitnet.verify.spin.promela import to_promela
from gaitnet.verify.properties.library import library_property
from gaitnet.verify.spin.runner import run_spin

from conftest import HOLD, without

pytestmark = pytest.mark.slow


SAFETY = tuple(n for n in HOLD if n != "walk-liveness")   # SPIN checks the safety properties


def both(network, faults, kinds=("slip", "bump", "crumble"), names=SAFETY):
    need_binary("spin", "spin")
    ts = compile_network(network, AbstractFramewalker(network), CompileOptions(faults=faults, fault_kinds=kinds))
    props = [library_property(n, network, ts) for n in names]
    return check_bfs(ts, props), run_spin(to_promela(ts, props))


@pytest.mark.parametrize("faults", [0, 1, 2])
def test_same_states_and_verdicts_on_dante2(faults):
    ours, spin = both(dante2(), faults)
    assert ours.complete and ours.all_hold
    assert spin.stored == ours.states
    assert spin.errors == 0


def test_spin_finds_the_gait_order_race_too():
    ours, spin = both(dante2(), 0, names=("gait-order",))
    assert ours.results[0].holds is False
    assert spin.assertion_violated


def test_spin_finds_the_planted_frame_safety_violation():
    broken = without(dante2(), "contact_foot[5]", "move_frame")
    ours, spin = both(broken, 1, ("slip",), ("frame-safety",))
    assert ours.results[0].holds is False
    assert spin.assertion_violated


def test_spin_finds_a_deadlock_when_the_cycle_is_cut():
    broken = without(dante2(), "lower_legs", "sit_still", kind=__import__("network").LinkKind.EXHIBIT)
    ours, spin = both(broken, 0, names=("no-deadlock",))
    assert ours.results[0].holds is False
    assert spin.deadlock


def test_same_states_on_the_example_network():
    from conftest import ROOT
    from gaitnet.network import load_network
    hexapod = load_network(ROOT / "examples" / "hexapod.yaml")
    ours, spin = both(hexapod, 0, names=("static-stability",))
    assert ours.complete and ours.all_hold
    assert spin.stored == ours.states and spin.errors == 0


@pytest.mark.parametrize("mutant", ["added-exhibit", "turn-inhibit-removed"])
def test_spin_agrees_on_the_physical_frame_safety_of_mutants(mutant):
    """The physical property's verdicts on the wiring mistakes it exists for: SPIN finds each too."""
    import json as _json
    from gaitnet.network import dumps, loads
    if mutant == "added-exhibit":
        doc = _json.loads(dumps(dante2(), "json"))
        doc["links"].append({"from": "sit_still", "to": "free_foot[4]", "kind": "exhibit", "signal": "done"})
        network, faults = loads(_json.dumps(doc)), 0
    else:
        network, faults = without(dante2("turning"), "free_foot[2]", "turn_frame"), 1
    ours, spin = both(network, faults, names=("physical-frame-safety",))
    assert ours.results[0].verdict == "fails"
    assert spin.assertion_violated


def test_spin_agrees_the_physical_properties_hold_when_turning():
    ours, spin = both(dante2("turning"), 1, names=("physical-frame-safety", "physical-leg-exclusion",
                                                     "static-stability"))
    assert ours.complete and ours.all_hold
    assert spin.stored == ours.states and spin.errors == 0
