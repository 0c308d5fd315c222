"""verify.timed.tchecker: the TChecker export, and TChecker's verdicts against the timed core's on the same models."""

from __future__ import annotations

import os
import shutil

import pytest

from conftest import scaled

from gaitnet.network import dante2
from gaitnet.network.document import network_from_document, network_to_document
from gaitnet.verify.results import Limits
from gaitnet.verify.properties.library import library_property
from gaitnet.verify.timed import ccore
from gaitnet.verify.timed.modes import Mode
from gaitnet.verify.timed.checker import check_timed

from timed_models import SAFETY, compiled, dante, hexapod, needs_cc, props_of, quick, stalled_hexapod


def _tck_case(net, links, faults, latency=(1, 2), jitter=0.25, names=SAFETY, fault_kinds=("slip", "bump", "crumble"),
              deadlock=True):
    from gaitnet.verify.timed.tchecker import reach, to_tchecker
    _, _, ts = compiled(net, links=links, faults=faults, latency=latency, jitter=jitter, fault_kinds=fault_kinds)
    props = props_of(net, ts, names)
    source = ccore.model_source(ts, [p.expr for p in props], None, 0, None, list(ts.facts.steps))
    ours = ccore.run(ccore.build(source), Mode.EXACT_INCLUSION, None, None, None, False)
    model = to_tchecker(ts, [p.expr for p in props])
    for k, p in enumerate(props):
        theirs, _ = reach(model, [f"bad_{k}"], timeout=scaled(300))
        assert theirs == (k in ours.found), (net.name, links, faults, p.name)
    if deadlock:
        dead, _ = reach(model, ["dead"], timeout=scaled(300))
        assert dead == (ours.deadlock is not None)
    return ours


def _needs(tool: str):
    """Skip without TChecker's ``tool`` outside CI; in CI it must be there (make test builds it)."""
    return pytest.mark.skipif(shutil.which(tool) is None and not os.environ.get("CI"),
                              reason=f"{tool} is not installed (make test builds it from shared/vendor/tchecker)")


tck = _needs("tck-reach")


@tck
@needs_cc
@pytest.mark.slow
def test_tchecker_agrees_on_the_built_in_network_at_a_small_timing():
    ours = _tck_case(quick(dante()), "atomic", 0)
    assert 3 in ours.found                      # gait-order fails: a violation both find


@tck
@needs_cc
@pytest.mark.slow
def test_tchecker_agrees_on_the_hexapod():
    _tck_case(quick(hexapod()), "atomic", 0)


@tck
@needs_cc
@pytest.mark.slow
@pytest.mark.parametrize("label, faults", [("dante", 0), ("dante", 1), ("hexapod", 0)])
def test_tchecker_agrees_at_the_default_timing(label, faults):
    """The robot's own motion times (raise and lower 1.5 s, a stroke 16 s, each +-10 %)."""
    net = dante() if label == "dante" else hexapod()
    _tck_case(net, "atomic", faults, jitter=0.1)


@tck
@needs_cc
@pytest.mark.slow
def test_tchecker_agrees_on_the_hexapod_with_delayed_links_at_the_default_timing():
    """Latency 1 tick to one sensing period on every link, the robot's motion times +-10 %.
    Every safety property and deadlock freedom hold for both checkers: one tck-reach search
    for the label ``bad``, which every violation location carries, decides them all."""
    from gaitnet.verify.timed.tchecker import reach, to_tchecker
    net = hexapod()
    _, _, ts = compiled(net, links="delayed", faults=0, latency=(1, 5), jitter=0.1)
    props = props_of(net, ts)
    source = ccore.model_source(ts, [p.expr for p in props], None, 0, None, list(ts.facts.steps))
    ours = ccore.run(ccore.build(source), Mode.EXACT_INCLUSION, None, None, None, False)
    assert ours.complete and not ours.found and ours.deadlock is None
    theirs, stats = reach(to_tchecker(ts, [p.expr for p in props]), ["bad"], timeout=scaled(900))
    assert theirs is False and int(stats["VISITED_STATES"]) > ours.nodes


@tck
@needs_cc
@pytest.mark.slow
def test_tchecker_agrees_on_a_latency_longer_than_a_leg_motion():
    """Every free_foot -> move_frame inhibit takes 20 ticks, longer than the 9-15 tick leg motion.

    The other links deliver at once (latency 0), which keeps the zone graph small enough for
    tck-reach; a bump while the frame moves then lets the frame move on while the foot frees.
    """
    doc = network_to_document(quick(dante()))
    doc["timing"] = {"latency": "0", "links": [{"from": f"free_foot[{k}]", "to": "move_frame", "latency": "20t"}
                                               for k in range(8)]}
    ours = _tck_case(network_from_document(doc), "delayed", 1, latency=(0, 0), names=("frame-safety", "leg-exclusion"),
                     fault_kinds=("bump",), deadlock=False)
    assert 0 in ours.found


@tck
@needs_cc
@pytest.mark.slow
def test_tchecker_agrees_on_a_planted_violation():
    base = network_to_document(dante2())
    doc = dict(base)
    doc["links"] = [l for l in base["links"] if not (l["from"] == "contact_foot[5]" and l["to"] == "move_frame")]
    ours = _tck_case(quick(network_from_document(doc)), "atomic", 1, names=("frame-safety",),
                     fault_kinds=("slip",))
    assert 0 in ours.found


def _tck_liveness_case(net, links, faults):
    from gaitnet.verify.timed.tchecker import accepting_cycle, to_tchecker
    _, _, ts = compiled(net, links=links, faults=faults)
    steps = list(ts.facts.steps)
    props = [library_property("walk-liveness", net, ts)]
    ours = check_timed(net, ts, props, Limits(), None, steps).results[0]
    assert ours.holds is not None, ours.how
    cycle, _ = accepting_cycle(to_tchecker(ts, steps=steps), timeout=scaled(600))
    assert cycle == (not ours.holds), (net.name, links, faults)
    return ours.holds


tck_liveness = _needs("tck-liveness")


@tck_liveness
@needs_cc
@pytest.mark.slow
def test_tck_liveness_agrees_on_walk_liveness():
    """The zone-graph liveness criterion against TChecker's accepting-cycle search (non-Zeno by a tick gadget)."""
    assert _tck_liveness_case(quick(dante()), "atomic", 0) is True
    assert _tck_liveness_case(quick(stalled_hexapod()), "atomic", 0) is False     # its stall is a real cycle
