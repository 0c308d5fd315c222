"""The timed model: windows in the compiled system, the zone checker, its independent cross-checks."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import scaled

from gaitnet.network import dante2, loads
from gaitnet.network.document import network_from_document, network_to_document
from gaitnet.network.errors import NetworkError
from gaitnet.plant import AbstractFramewalker, FramewalkerParameters
from gaitnet.semantics.compile import CompileOptions, compile_network
from gaitnet.semantics.functions import guard_function
from gaitnet.semantics.policy import FIFO
from gaitnet.semantics.timing import Drawn
from gaitnet.semantics.trace import read_trace, replay, run_traced, timed_trace
from gaitnet.verify.results import Limits
from gaitnet.verify.properties.library import library_property
from gaitnet.verify.explicit.symmetry import leg_symmetry
from gaitnet.verify.timed import ccore
from gaitnet.verify.timed.checker import check_timed
from gaitnet.verify.timed.concrete import concretize
from gaitnet.verify.timed.digital import explore
from gaitnet.verify.timed.search import search
from gaitnet.verify.timed.zone_graph import TimedView

sys.path.insert(0, str(Path(__file__).parent))
from timed_models import compiled, dante, hexapod, quick, stalled_hexapod  # noqa: E402

SAFETY = ("frame-safety", "leg-exclusion", "static-stability", "gait-order")
needs_cc = pytest.mark.skipif(not ccore.available(), reason="no C compiler for the compiled timed core")


def _props(net, ts, names=SAFETY):
    return [library_property(n, net, ts) for n in names]


def test_point_windows_run_exactly_as_the_untimed_engine():
    net = dante2()
    plant = AbstractFramewalker(net, FramewalkerParameters())
    plain = CompileOptions(links="delayed", faults=0)
    point = CompileOptions(links="delayed", faults=0, latency_min=plain.latency, jitter=0.0)
    a = run_traced(net, plant, plain, FIFO(), until=200 * 600)
    b = run_traced(net, plant, point, FIFO(), until=200 * 600)
    forms = lambda ts: [(c.name, c.window, repr(c.guard), repr(c.assign)) for c in ts.commands]  # noqa: E731
    assert forms(a.system) == forms(b.system) and not b.system.timed
    without_hash = lambda run: [l.split(',"trace_sha256"')[0] for l in run.lines[1:]]  # noqa: E731 (headers differ)
    assert without_hash(a) == without_hash(b) and len(a.lines) > 100
    assert "timing" not in json.loads(a.lines[0])       # an untimed trace's header is as it always was


def test_drawn_delays_lie_in_their_windows_and_replay_byte_for_byte(tmp_path):
    net = dante2()
    plant = AbstractFramewalker(net, FramewalkerParameters())
    options = CompileOptions(links="delayed", latency_min=1 / 600, jitter=0.1)
    ts = compile_network(net, plant, options)
    assert ts.timed
    run = run_traced(net, plant, options, FIFO(), until=300 * 600, delays=Drawn(11))
    other = run_traced(net, plant, options, FIFO(), until=300 * 600, delays=Drawn(12))
    assert run.lines != other.lines           # the seed chooses the delays
    # every firing is a run of the timed model: its times satisfy the windows
    events = [json.loads(l) for l in run.lines[1:-1]]
    commands = [ts.command_index[e["transition"]] for e in events]
    assert concretize(ts, commands) is not None
    path = tmp_path / "t.jsonl"
    path.write_text(run.text)
    again = replay(read_trace(path), lambda name, n, cfg: AbstractFramewalker(n, FramewalkerParameters(**cfg)))
    assert again.text == run.text


@needs_cc
def test_compiled_core_equals_the_python_search():
    net = quick(dante())
    for net, links, faults in ((net, "atomic", 1), (quick(hexapod()), "atomic", 1)):
        _, _, ts = compiled(net, links=links, faults=faults)
        props = _props(net, ts)
        ref = search(TimedView(ts), [guard_function(p.expr) for p in props], deadlock=True)
        source = ccore.model_source(ts, [p.expr for p in props], None, 0, None, list(ts.facts.steps))
        got = ccore.run(ccore.build(source), 0, None, None, None, False)
        assert (got.nodes, got.discrete) == (len(ref.nodes), ref.discrete)
        assert sorted(got.found) == sorted(ref.found)
        assert (got.deadlock is None) == (ref.deadlock is None)


@pytest.mark.slow
def test_digital_clocks_reach_exactly_the_discrete_states_of_the_zone_graph():
    """Two independent algorithms over the same system: integer clocks and zones."""
    cases = [(quick(dante()), "atomic", 0), (quick(dante()), "atomic", 1)]
    for net, links, faults in cases:
        _, _, ts = compiled(net, links=links, faults=faults)
        props = _props(net, ts)
        guards = [guard_function(p.expr) for p in props]
        digital = explore(ts, guards)
        zones = search(TimedView(ts), guards, deadlock=True)
        assert digital.complete and zones.complete
        assert digital.discrete == {n.state for n in zones.nodes}, (net.name, links, faults)
        assert sorted(digital.found) == sorted(zones.found)
        assert (digital.deadlock is None) == (zones.deadlock is None)


@needs_cc
@pytest.mark.slow
def test_digital_clocks_and_the_compiled_core_agree_with_delayed_links():
    net = quick(dante())
    _, _, ts = compiled(net, links="delayed", faults=0)
    props = _props(net, ts)
    digital = explore(ts, [guard_function(p.expr) for p in props])
    source = ccore.model_source(ts, [p.expr for p in props], None, 0, None, list(ts.facts.steps))
    for mode in (0, 2):                       # exact zones, and the convex hull
        got = ccore.run(ccore.build(source), mode, None, None, None, False)
        assert got.discrete == len(digital.discrete)
        assert sorted(got.found) == sorted(digital.found)
        assert (got.deadlock is None) == (digital.deadlock is None)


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


@needs_cc
def test_timed_counterexample_replays_in_the_engine_and_shows_the_violation(tmp_path):
    net = dante2()
    plant = AbstractFramewalker(net, FramewalkerParameters())
    options = CompileOptions(links="delayed", latency_min=1 / 600, jitter=0.1, faults=0)
    ts = compile_network(net, plant, options)
    props = _props(net, ts, ("leg-exclusion",))
    report = check_timed(net, ts, props, Limits(), None, list(ts.facts.steps), bounds=[])
    result = report.results[0]
    assert result.holds is False and result.run is not None
    run = timed_trace(net, plant, ts, options, list(zip(result.run.commands, result.run.times)), result.run.end)
    assert not guard_function(props[0].expr)(run.result.state)       # the engine sees the violation
    path = tmp_path / "cx.jsonl"
    path.write_text(run.text)
    again = replay(read_trace(path), lambda name, n, cfg: AbstractFramewalker(n, FramewalkerParameters(**cfg)))
    assert again.text == run.text
    edited = run.text.replace('"t":3001', '"t":3000', 1)
    assert edited != run.text
    path.write_text(edited)
    from gaitnet.semantics.errors import ReplayMismatch
    with pytest.raises(ReplayMismatch):
        replay(read_trace(path), lambda name, n, cfg: AbstractFramewalker(n, FramewalkerParameters(**cfg)))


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
    from gaitnet.verify.timed.modes import Mode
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
        sizes.append(ccore.run(binary, 2, None, None, None, False, budget_floor=floor).nodes)
    assert sizes[0] == sizes[1] < sizes[2]


@needs_cc
@pytest.mark.slow
def test_bound_searches_bracket_the_exact_bound():
    """hull >= episode-exact >= exact for every bound (the exact search is the reference)."""
    from gaitnet.verify.timed.observers import episodes
    net = quick(hexapod())
    _, _, ts = compiled(net, links="delayed", faults=1)
    for name, episode in episodes(net, ts).items():
        binary = ccore.build(ccore.model_source(ts, [], episode, 3600 * 600, None, list(ts.facts.steps)))
        hull, hybrid, exact = (ccore.run(binary, mode, None, None, None, False).sup for mode in (2, 4, 0))
        if exact is not None:
            assert hull >= hybrid >= exact, name
        else:
            assert hull is None and hybrid is None, name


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


def test_timing_entries_in_a_network_file():
    doc = network_to_document(dante2())
    doc["timing"] = {"latency": "1t:3t",
                     "links": [{"from": "raise_legs", "to": "move_frame", "signal": "go", "latency": [0.01, 0.02]}]}
    net = network_from_document(doc)
    ts = compile_network(net, AbstractFramewalker(net, FramewalkerParameters()), CompileOptions(links="delayed"))
    windows = {c.name: c.window for c in ts.commands if c.klass == "link"}
    assert windows["deliver raise_legs.go -> move_frame"] == (6, 12)
    assert windows["deliver raise_legs.go -> turn_frame"] == (1, 3)
    assert network_from_document(network_to_document(net)) == net


@pytest.mark.parametrize("timing, words", [
    ({"latency": "5t:1t"}, "lo > hi"),
    ({"latency": -0.1}, "negative"),
    ({"links": [{"from": "raise_legs", "to": "nowhere", "latency": "1t"}]}, "no signal link"),
    ({"links": [{"from": "raise_legs", "to": "move_frame"}]}, "needs its latency"),
])
def test_bad_timing_entries_are_rejected_with_the_entry_and_the_fix(timing, words):
    doc = network_to_document(dante2())
    doc["timing"] = timing
    with pytest.raises(NetworkError) as err:
        network_from_document(doc)
    assert words in str(err.value) and "timing" in str(err.value) and "fix:" in str(err.value)


def _gaitnet(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "gaitnet", *args], capture_output=True, text=True, cwd=cwd,
                          timeout=scaled(900))


@pytest.mark.parametrize("args", [["--latency", "5t:1t"], ["--latency", "-1"], ["--jitter", "2"],
                                  ["--latency", "x"]])
def test_bad_timing_arguments_exit_2_with_one_line(args):
    done = _gaitnet("check", "--timed", *args)
    assert done.returncode == 2
    assert len(done.stderr.strip().splitlines()) == 1 and "fix:" in done.stderr and "Traceback" not in done.stderr


def test_bad_timing_file_exits_2(tmp_path):
    doc = network_to_document(dante2())
    doc["timing"] = {"links": [{"from": "raise_legs", "to": "sit_still", "latency": "1t"}]}
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(doc))
    done = _gaitnet("check", "--timed", str(path))
    assert done.returncode == 2 and str(path) in done.stderr and "timing.links[0]" in done.stderr


@needs_cc
def test_cli_timed_json_is_complete_with_bounds(tmp_path):
    out = tmp_path / "cx.jsonl"
    done = _gaitnet("check", "--timed", "--links", "delayed", "--faults", "0", "--json",
                    "--counterexample", str(out))
    assert done.returncode == 1, done.stderr     # leg-exclusion fails for one latency
    info = json.loads(done.stdout)
    assert info["complete"] is True and info["timed"] is True
    verdicts = {p["name"]: p["verdict"] for p in info["properties"]}
    assert verdicts.pop("bump-response") == "vacuous"          # with no fault budget no leg is bumped
    assert all(v in ("holds", "fails") for v in verdicts.values())
    assert {s["name"] for s in info["sup"]} >= {"unsafe-motion"}
    assert _gaitnet("replay", str(out)).returncode == 0


def test_exports_for_timed_tools(tmp_path):
    from xml.dom import minidom
    tck, model = tmp_path / "m.tck", tmp_path / "m.xml"
    assert _gaitnet("export", "--format", "tchecker", "--links", "delayed", "-o", str(tck)).returncode == 0
    assert _gaitnet("export", "--format", "uppaal", "--links", "delayed", "-o", str(model)).returncode == 0
    doc = minidom.parse(str(model))
    assert len(doc.getElementsByTagName("transition")) > 50
    queries = (tmp_path / "m.xml.q").read_text()
    assert "A[] not P_mon.bad0" in queries and "A[] not P_mon.dead" in queries and "frame-safety fails" in queries
    # the two exports print one network of automata: the same processes, locations and edges
    assert _network_shape_uppaal(doc) == _network_shape_tchecker(tck.read_text())
    live = tmp_path / "live.tck"
    assert _gaitnet("export", "--format", "tchecker", "--property", "walk-liveness", "-o", str(live)).returncode == 0
    assert "labels:nostep" in live.read_text() and "labels:tick" in live.read_text()
    mixed = _gaitnet("export", "--format", "uppaal", "--property", "walk-liveness", "-o", str(tmp_path / "x.xml"))
    assert mixed.returncode == 2 and "walk-liveness" in mixed.stderr and "Traceback" not in mixed.stderr
    if shutil.which("tck-syntax"):
        for path in (tck, live):
            done = subprocess.run(["tck-syntax", "-c", str(path)], capture_output=True, text=True)
            assert "Syntax OK" in done.stdout + done.stderr


def _network_shape_tchecker(text: str) -> dict:
    shape: dict = {}
    for line in text.splitlines():
        kind, _, rest = line.partition(":")
        if kind == "location":
            head, _, attrs = rest.partition("{")
            proc, name = head.split(":")
            shape.setdefault(proc, [set(), 0])[0].add((name, "urgent:" in attrs, "invariant:" in attrs))
        elif kind == "edge":
            shape.setdefault(rest.split(":", 1)[0], [set(), 0])[1] += 1
    return shape


def _network_shape_uppaal(doc) -> dict:
    shape: dict = {}
    for template in doc.getElementsByTagName("template"):
        proc = template.getElementsByTagName("name")[0].firstChild.data.removeprefix("P_")
        locations = set()
        for loc in template.getElementsByTagName("location"):
            labels = [lab.getAttribute("kind") for lab in loc.getElementsByTagName("label")]
            locations.add((loc.getElementsByTagName("name")[0].firstChild.data,
                           bool(loc.getElementsByTagName("urgent")), "invariant" in labels))
        shape[proc] = [locations, len(template.getElementsByTagName("transition"))]
    return shape


def _tck_case(net, links, faults, latency=(1, 2), jitter=0.25, names=SAFETY, fault_kinds=("slip", "bump", "crumble"),
              deadlock=True):
    from gaitnet.verify.timed.tchecker import reach, to_tchecker
    _, _, ts = compiled(net, links=links, faults=faults, latency=latency, jitter=jitter, fault_kinds=fault_kinds)
    props = _props(net, ts, names)
    source = ccore.model_source(ts, [p.expr for p in props], None, 0, None, list(ts.facts.steps))
    ours = ccore.run(ccore.build(source), 0, None, None, None, False)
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
    props = _props(net, ts)
    source = ccore.model_source(ts, [p.expr for p in props], None, 0, None, list(ts.facts.steps))
    ours = ccore.run(ccore.build(source), 0, None, None, None, False)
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
