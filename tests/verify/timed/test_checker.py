"""verify.timed.checker: the timed check's verdicts and bounds, its searches side by side, Ctrl-C, the command line."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from conftest import scaled

from gaitnet.network import dante2
from gaitnet.network.document import network_from_document, network_to_document
from gaitnet.plant import AbstractFramewalker, FramewalkerParameters
from gaitnet.semantics.compile import CompileOptions, compile_network
from gaitnet.verify.results import Limits
from gaitnet.verify.properties.library import library_property
from gaitnet.verify.explicit.symmetry import leg_symmetry
from gaitnet.verify.timed import ccore
from gaitnet.verify.timed.modes import Mode
from gaitnet.verify.timed.checker import check_timed

from timed_models import SAFETY, compiled, dante, gaitnet, hexapod, needs_cc, quick


@needs_cc
def test_built_in_network_timed_verdicts_and_bounds_at_fault_budget_one():
    net = dante2()
    options = CompileOptions(links="delayed", latency_min=1 / 600, jitter=0.1, faults=1)
    ts = compile_network(net, AbstractFramewalker(net, FramewalkerParameters()), options)
    names = SAFETY + ("no-deadlock", "walk-liveness")
    props = [library_property(n, net, ts) for n in names]
    report = check_timed(net, ts, props, Limits(), leg_symmetry(net, ts, props), list(ts.facts.steps),
                         bounds=["unsafe-motion", "slip-stop"])
    verdicts = {r.name: r.holds for r in report.results}
    # with latency the frame moves for up to one latency after a slip: the invariant fails,
    # the timed frame-safety (never longer than one latency bound) holds
    assert verdicts["frame-safety"] is False and verdicts["timed-frame-safety"] is True
    assert verdicts["no-deadlock"] is True and verdicts["walk-liveness"] is True
    assert verdicts["static-stability"] is True and verdicts["gait-order"] is True
    bounds = {r.name: r.value_ticks for r in report.results if r.kind == "bound"}
    assert bounds["unsafe-motion"] == 5 and bounds["slip-stop"] == 5
    assert report.complete


@needs_cc
@pytest.mark.slow
def test_a_bound_the_hull_overestimates_is_made_exact_by_the_episode_exact_search():
    """Two slips: the convex hull lets the second slip's delivery ages mix with the first's and
    bounds the hazard above one latency; exact zones while the hazard lasts give 5 ticks, attained.
    The episode-exact search hardly splits a zone here, so the checker runs it first and alone."""
    from gaitnet.verify.timed.observers import episodes
    from gaitnet.verify.timed.symmetry import ZoneSymmetry
    net = dante2()
    options = CompileOptions(links="delayed", latency_min=1 / 600, jitter=0.1, faults=2, fault_kinds=("slip",))
    ts = compile_network(net, AbstractFramewalker(net, FramewalkerParameters()), options)
    props = [library_property("frame-safety", net, ts)]
    symmetry = leg_symmetry(net, ts, props)
    report = check_timed(net, ts, props, Limits(), symmetry, list(ts.facts.steps), bounds=["unsafe-motion"])
    unsafe = next(r for r in report.results if r.name == "unsafe-motion")
    [hybrid] = [s for s in report.searches if s["for"] == "unsafe-motion"]
    assert hybrid["search"].startswith("zone graph exact during the episode") and hybrid["sup_ticks"] == 5
    assert unsafe.value_ticks == 5 and unsafe.lower_ticks is None and unsafe.how.startswith("exact")
    held = unsafe.run.end - unsafe.run.times[unsafe.run.start - 1]
    assert held == 5                                  # the witness run keeps the hazard for the bound
    assert next(r for r in report.results if r.name == "timed-frame-safety").holds is True
    episode = episodes(net, ts)["unsafe-motion"]      # the hull alone overestimates it
    source = ccore.model_source(ts, [], episode, 3_600 * ts.ticks_per_second, ZoneSymmetry(ts, symmetry),
                                list(ts.facts.steps))
    hull = ccore.run(ccore.build(source), Mode.HULL, None, None, None, True)
    assert hull.complete and hull.sup > 5


@needs_cc
def test_a_budget_floor_leaves_the_sub_model_of_fewer_faults():
    """With a floor of 1 in a budget-1 model no fault fires: the zone graph is the budget-0 model's."""
    net = quick(hexapod())
    _, _, none = compiled(net, links="delayed", faults=0)
    _, _, one = compiled(net, links="delayed", faults=1)
    sizes = []
    for ts, floor in ((none, None), (one, 1), (one, None)):
        binary = ccore.build(ccore.model_source(ts, [], None, 0, None, list(ts.facts.steps)))
        sizes.append(ccore.run(binary, Mode.HULL, None, None, None, False, budget_floor=floor).nodes)
    assert sizes[0] == sizes[1] < sizes[2]


@needs_cc
@pytest.mark.slow
def test_planted_violations_fail_the_timed_check():
    base = network_to_document(dante2())
    # a removed inhibit into move_frame: the body moves while a foot is lowering
    doc = dict(base)
    doc["links"] = [l for l in base["links"] if not (l["from"] == "contact_foot[5]" and l["to"] == "move_frame")]
    net = network_from_document(doc)
    options = CompileOptions(links="delayed", latency_min=1 / 600, jitter=0.1, faults=1, fault_kinds=("slip",))
    ts = compile_network(net, AbstractFramewalker(net, FramewalkerParameters()), options)
    props = [library_property("frame-safety", net, ts)]
    report = check_timed(net, ts, props, Limits(), None, list(ts.facts.steps), bounds=["unsafe-motion"])
    timed_fs = next(r for r in report.results if r.name == "timed-frame-safety")
    assert timed_fs.holds is False
    assert next(r for r in report.results if r.name == "unsafe-motion").value_ticks > 5


@needs_cc
def test_cli_timed_json_is_complete_with_bounds(tmp_path):
    out = tmp_path / "cx.jsonl"
    done = gaitnet("check", "--timed", "--links", "delayed", "--faults", "0", "--json",
                    "--counterexample", str(out))
    assert done.returncode == 1, done.stderr     # leg-exclusion fails for one latency
    info = json.loads(done.stdout)
    assert info["complete"] is True and info["timed"] is True
    verdicts = {p["name"]: p["verdict"] for p in info["properties"]}
    assert verdicts.pop("bump-response") == "vacuous"          # with no fault budget no leg is bumped
    assert all(v in ("holds", "fails") for v in verdicts.values())
    assert {s["name"] for s in info["sup"]} >= {"unsafe-motion"}
    assert gaitnet("replay", str(out)).returncode == 0


LIBRARY_CTRL_C = """
import signal, threading, time
# Python's own Ctrl-C, whatever the test runner left: a parent that ignores SIGINT (pytest-xdist's
# workers) passes that on, and Python then installs no KeyboardInterrupt handler
signal.signal(signal.SIGINT, signal.default_int_handler)
from gaitnet.network import dante2
from gaitnet.plant import AbstractFramewalker
from gaitnet.semantics.compile import CompileOptions, compile_network
from gaitnet.verify.properties.library import library_property
from gaitnet.verify.results import Limits
from gaitnet.verify.timed.checker import check_timed
net = dante2()
ts = compile_network(net, AbstractFramewalker(net), CompileOptions(links="delayed", faults=2))
props = [library_property(n, net, ts) for n in ("frame-safety", "walk-liveness")]


class Told:     # says when a second lane's core reports progress: both lanes are inside a search then
    def __init__(self):
        self.lanes, self.lock = set(), threading.Lock()

    def update(self, states, depth):
        with self.lock:
            if threading.get_ident() not in self.lanes:
                self.lanes.add(threading.get_ident())
                if len(self.lanes) == 2:
                    print("both lanes searching", flush=True)


print("searching", flush=True)
try:
    check_timed(net, ts, props, Limits(), None, list(ts.facts.steps), progress=Told())
except KeyboardInterrupt:
    print("interrupted", flush=True)
"""


@needs_cc
@pytest.mark.slow
def test_a_library_callers_ctrl_c_stops_every_side_by_side_search_at_once():
    """With no memory limit the properties and each bound search side by side; a KeyboardInterrupt in
    the caller's thread stops the other lanes' searches as a limit would, instead of waiting minutes
    for them (budget 2: each search takes about 40 s)."""
    import signal
    import time
    proc = subprocess.Popen([sys.executable, "-c", LIBRARY_CTRL_C], stdout=subprocess.PIPE, text=True)
    assert proc.stdout.readline().strip() == "searching"
    assert proc.stdout.readline().strip() == "both lanes searching"     # each lane's core has reported
    pressed = time.monotonic()
    proc.send_signal(signal.SIGINT)
    try:
        out, _ = proc.communicate(timeout=scaled(120))
    finally:
        if proc.poll() is None:            # cut short: its lanes' cores are in groups of their own
            proc.kill()
    waited = time.monotonic() - pressed
    assert "interrupted" in out and proc.returncode == 0
    assert waited < 20, f"the lanes took {waited:.0f} s to stop"


@needs_cc
@pytest.mark.slow
def test_one_search_measures_several_episodes_as_each_alone():
    """bump-clear (a leg's, branching on which leg it watches), unsafe-motion and slip-stop in one
    search: on the exact zone graph each episode's sup equals its own search's, with the leg symmetry
    on (the watched legs are part of the canonical form) and off; and the joint episode-exact search,
    exact wherever any of them runs, bounds each at most as loosely as its own."""
    from gaitnet.verify.timed.modes import Mode
    from gaitnet.verify.timed.observers import episodes
    from gaitnet.verify.timed.symmetry import ZoneSymmetry
    net = quick(dante())
    _, _, ts = compiled(net, links="delayed", faults=1, fault_kinds=("bump", "slip"), latency=(1, 1), jitter=0.0)
    found = episodes(net, ts)
    names = ["bump-clear", "unsafe-motion", "slip-stop"]
    assert found["bump-clear"].branch and not found["unsafe-motion"].branch
    cap = 3_600 * ts.ticks_per_second
    for zsym in (ZoneSymmetry(ts, leg_symmetry(net, ts, [])), None):
        def measure(observed, mode):
            source = ccore.model_source(ts, [], observed, cap, zsym, list(ts.facts.steps))
            result = ccore.run(ccore.build(source), mode, None, None, None, zsym is not None)
            assert result.complete
            return result
        joint = measure([found[n] for n in names], Mode.EXACT_INCLUSION)
        for k, name in enumerate(names):
            alone = measure(found[name], Mode.EXACT_INCLUSION)
            assert joint.sups[k][0] == alone.sup is not None, name
        hybrid = measure([found[n] for n in names], Mode.EXACT_IN_EPISODE)
        for k, name in enumerate(names):
            alone = measure(found[name], Mode.EXACT_IN_EPISODE)
            assert joint.sups[k][0] <= hybrid.sups[k][0] <= alone.sup, name


@needs_cc
def test_the_checker_measures_the_whole_robot_bounds_in_one_search():
    """unsafe-motion and slip-stop (whole-robot episodes) share one search and give the bounds each
    gives alone; bump-clear, a leg's, is searched on its own."""
    net = quick(dante())
    _, _, ts = compiled(net, links="delayed", faults=1, fault_kinds=("bump", "slip"), latency=(1, 1), jitter=0.0)
    props = [library_property("frame-safety", net, ts)]
    symmetry = leg_symmetry(net, ts, props)
    together = check_timed(net, ts, props, Limits(), symmetry, list(ts.facts.steps))
    joint = [s for s in together.searches if s["for"] == "unsafe-motion, slip-stop"]
    assert len(joint) == 1 and set(joint[0]["each_sup_ticks"]) == {"unsafe-motion", "slip-stop"}
    assert not [s for s in together.searches if s["for"] in ("unsafe-motion", "slip-stop")]
    for name in ("unsafe-motion", "slip-stop", "bump-clear"):
        alone = check_timed(net, ts, props, Limits(), symmetry, list(ts.facts.steps), bounds=[name])
        mine = next(r for r in together.results if r.name == name)
        theirs = next(r for r in alone.results if r.name == name)
        assert (mine.value_ticks, mine.lower_ticks, mine.how) == (theirs.value_ticks, theirs.lower_ticks, theirs.how)
