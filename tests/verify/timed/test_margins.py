"""Timing margins on planted properties whose margins are known by construction, and on the CLI."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from gaitnet.network import dante2, dumps, loads
from gaitnet.plant import AbstractFramewalker, FramewalkerParameters
from gaitnet.semantics.compile import CompileOptions
from gaitnet.verify.timed import ccore
from gaitnet.verify.timed.margins import counterexample_run, run_margins

needs_cc = pytest.mark.skipif(not ccore.available(), reason="no C compiler for the compiled timed core")

# the delivery of raise_legs' 'free' to free_foot[0] takes [1 tick, L]: this response's wait is L, so its latency
# margin is its deadline, 7 ticks; a raise takes its nominal 900 ticks +-J rounded outwards, so a deadline of
# 1035 ticks is met up to J = 15 % (ceil(900 * 1.15) = 1035) and missed at 16 % (1044)
PLANTED = """
properties:
- name: free-within-7t
  response: {when: "at(raise_legs, raising_inner)", then: "exhibits.free_foot[0]", within: 7t}
- name: raise-within-1035t
  response: {when: "commands.leg[*].up and leg.h[*] == 0", then: "leg.h[*] > 0", within: 1035t}
"""


def _plant(net):
    return AbstractFramewalker(net, FramewalkerParameters())


def _planted():
    return loads(dumps(dante2()) + PLANTED)


@needs_cc
@pytest.mark.slow
def test_planted_margins_are_found_exactly_with_a_proof_and_a_replayable_counterexample(tmp_path):
    net = _planted()
    options = CompileOptions(links="delayed", latency=5 / 600, latency_min=1 / 600, jitter=0.1, faults=0)
    result = run_margins(net, options, _plant, ["frame-safety"], max_latency=12, max_jitter=30)
    by = {(m.property, m.parameter.name): m for m in result.margins}
    free = by[("free-within-7t", "latency")]
    assert (free.holds_up_to, free.fails_from, free.monotone) == (7, 8, True)
    assert free.proof.verdict("free-within-7t") == "holds" and free.counterexample.verdict("free-within-7t") == "fails"
    raise_ = by[("raise-within-1035t", "jitter")]
    assert (raise_.holds_up_to, raise_.fails_from) == (15, 16)
    assert by[("raise-within-1035t", "latency")].fails_from is None        # no link in a raise's wait
    assert by[("frame-safety", "latency")].holds_up_to == 12 and by[("frame-safety", "latency")].fails_from is None
    # the counterexample one step past the margin is a run of that model, and replays with its claim confirmed
    run = counterexample_run(free, _plant, "0.1.0")
    trace = tmp_path / "free.jsonl"
    trace.write_text(run.text)
    got = subprocess.run([sys.executable, "-m", "gaitnet", "replay", str(trace)], capture_output=True, text=True)
    assert got.returncode == 0 and "claim confirmed" in got.stdout and "more than the 7" in got.stdout, got.stdout


@needs_cc
@pytest.mark.slow
def test_per_link_margins_single_out_the_one_link_in_the_planted_wait(tmp_path):
    net = _planted()
    options = CompileOptions(links="delayed", latency=5 / 600, latency_min=1 / 600, jitter=0.1, faults=0)
    result = run_margins(net, options, _plant, ["frame-safety"], max_latency=9, max_jitter=10, per_link=True)
    broken = [m for m in result.links if m.fails_from is not None]
    assert [(m.parameter.name, m.property, m.holds_up_to) for m in broken] == [
        ("link:raise_legs.free->free_foot[0]", "free-within-7t", 7)]


@needs_cc
def test_the_margins_command_prints_json_and_draws_the_diagram(tmp_path):
    src = tmp_path / "planted.yaml"
    src.write_text(dumps(dante2()) + PLANTED.replace("raise-within-1035t", "r").replace(
        "within: 1035t", "within: 1035t"))
    svg = tmp_path / "margins.svg"
    got = subprocess.run([sys.executable, "-m", "gaitnet", "margins", str(src), "--faults", "0", "--property",
                          "frame-safety", "--max-latency", "8t", "--max-jitter", "0.2", "--json"],
                         capture_output=True, text=True)
    assert got.returncode == 0, got.stderr
    out = json.loads(got.stdout)
    free = next(m for m in out["margins"] if m["property"] == "free-within-7t" and m["parameter"] == "latency")
    assert (free["holds_up_to"], free["fails_from"]) == (7, 8)
    bad = subprocess.run([sys.executable, "-m", "gaitnet", "margins", "--diagram", str(svg)],
                         capture_output=True, text=True)
    assert bad.returncode == 2 and "--per-link" in bad.stderr


@needs_cc
@pytest.mark.slow
def test_timed_frame_safety_survives_exactly_one_latency_and_its_counterexample_replays(tmp_path):
    """At fault budget 1 the unsafe motion lasts as long as the slowest link: held to the default's 5 ticks,
    timed-frame-safety holds up to a 5-tick latency and fails at 6, with a run of 6 ticks of unsafe motion."""
    options = CompileOptions(links="delayed", latency=5 / 600, latency_min=1 / 600, jitter=0.1, faults=1)
    result = run_margins(dante2(), options, _plant, ["frame-safety"], max_latency=8, max_jitter=10)
    tfs = next(m for m in result.margins if m.property == "timed-frame-safety" and m.parameter.name == "latency")
    assert (tfs.holds_up_to, tfs.fails_from, result.frame_bound) == (5, 6, 5)
    trace = tmp_path / "tfs.jsonl"
    trace.write_text(counterexample_run(tfs, _plant, "0.1.0").text)
    got = subprocess.run([sys.executable, "-m", "gaitnet", "replay", str(trace)], capture_output=True, text=True)
    assert got.returncode == 0 and "6 ticks, more than the frame bound of 5" in got.stdout, got.stdout + got.stderr


@pytest.mark.parametrize("fails_from,cut,want", [(38, 60, (37, 38)), (None, 60, (59, None)), (None, 91, (90, None))])
def test_a_top_check_cut_short_still_searches_down(fails_from, cut, want):
    """A check cut short at the top of the range (undecided) does not end the search: the margin is the
    largest value decided below the cut, and a failure found on the way is bisected as usual. The
    checker here is the search's injected dependency, answering by the jitter it is asked at."""
    from gaitnet.verify.results import PropertyResult, Report
    from gaitnet.verify.timed.margins import MarginSearch, Parameter

    def checker(network, options, asked):
        percent = round(options.jitter * 100)
        holds = None if percent >= cut else (False if fails_from is not None and percent >= fails_from else True)
        return Report([PropertyResult("p", "", holds)], 1, 1, 0.0, 0, holds is not None, "x"), None

    search = MarginSearch(dante2(), CompileOptions(links="delayed", jitter=0.1), checker)
    parameter = Parameter("jitter", 0, 90, 10, "percent")
    margin = search.margins(parameter, ["p"])[0]
    assert (margin.holds_up_to, margin.fails_from) == want
    if want[1] is None and cut <= 90:
        assert "undecided" in margin.note and "largest value decided below it" in margin.note
