"""Fuzzing: planted faults are found and shrunk, safe wiring stays clean, and every run the
fuzzer makes is a run of the checker's state space."""

from __future__ import annotations

import json

import pytest
from hypothesis import settings, strategies as st
from hypothesis.stateful import RuleBasedStateMachine, initialize, invariant, rule

from conftest import run_gaitnet
from gaitnet.network import LinkKind, dante2, dumps
from gaitnet.plant import AbstractFramewalker
from gaitnet.semantics.compile import CompileOptions, compile_network
from gaitnet.semantics.engine import Engine
from gaitnet.semantics.functions import guard_function
from gaitnet.semantics.policy import External
from gaitnet.semantics.schedule import ScheduledFault
from gaitnet.verify.explicit.bfs import check_bfs
from gaitnet.verify.fuzz.campaign import FuzzTarget, campaign
from gaitnet.verify.explicit.mutation import without_link
from gaitnet.verify.properties.library import library_property


SAFE = ["frame-safety", "leg-exclusion", "static-stability", "bump-response", "no-deadlock"]


OPTIONS = CompileOptions(faults=2, fault_kinds=("slip", "bump", "crumble"))


def target(network, names, horizon=150.0):
    ts = compile_network(network, AbstractFramewalker(network), OPTIONS)
    return FuzzTarget(network, AbstractFramewalker(network), OPTIONS,
                      [library_property(n, network, ts) for n in names], horizon)


def mutant(source, target_name):
    net = dante2()
    [link] = [l for l in net.links(LinkKind.INHIBIT) if l.source == source and l.target == target_name]
    return without_link(net, link)


@pytest.mark.parametrize("source", ["contact_foot[5]", "free_foot[6]"])
def test_planted_missing_inhibit_is_found_and_shrunk(source):
    t = target(mutant(source, "move_frame"), ["frame-safety"])
    report = campaign(t, seconds=None, examples=3000, seed=3)
    assert report.violated == "frame-safety"          # found within 3000 schedules
    assert len(report.outcome.deviations) <= 2         # and shrunk to at most two deviations
    kind = "slip" if source.startswith("contact") else "bump"
    assert any(d.startswith(("slip", "crumble") if kind == "slip" else "bump") for d in report.outcome.deviations)


def test_the_gait_order_race_is_found_by_reordering_ties_alone():
    report = campaign(target(dante2(), ["gait-order"]), seconds=None, examples=3000, seed=1)
    assert report.violated == "gait-order"
    assert report.schedule.faults == () and report.schedule.delays == ()
    assert any("'lower_legs: waiting -> lowering' fired before" in d for d in report.outcome.deviations)


def test_safe_wiring_stays_clean_and_every_fuzzed_state_is_reachable():
    t = target(dante2(), SAFE)
    report = campaign(t, seconds=None, examples=1500, seed=5, profile="ci")
    assert report.violated is None and report.runs >= 1000
    reachable = set()
    from collections import deque
    queue = deque([t.ts.initial])
    reachable.add(t.ts.initial)
    while queue:
        s = queue.popleft()
        for _, n in t.ts.successors(s):
            if n not in reachable:
                reachable.add(n)
                queue.append(n)
    assert report.visited <= reachable                # the checker's state space contains every run
    assert len(reachable) == check_bfs(t.ts, []).states


def test_saved_trace_replays_to_the_violation(tmp_path):
    broken = tmp_path / "broken.yaml"
    broken.write_text(dumps(mutant("contact_foot[2]", "move_frame")))
    result = run_gaitnet("fuzz", str(broken), "--property", "frame-safety", "--examples", "3000",
                         "--save", str(tmp_path / "found"), "--json", "--no-coverage")
    assert result.returncode == 1, result.stdout + result.stderr
    info = json.loads(result.stdout)
    assert info["violated"] == "frame-safety" and info["deviations"]
    replay = run_gaitnet("replay", info["trace"])
    assert replay.returncode == 0, replay.stderr
    # the trace ends in the violating state
    lines = [json.loads(l) for l in open(info["trace"]).read().splitlines()]
    from gaitnet.semantics.trace import replay as replay_trace
    from gaitnet.plant import make_plant
    run = replay_trace(lines, make_plant)
    net = mutant("contact_foot[2]", "move_frame")
    prop = library_property("frame-safety", net, run.system)
    assert not guard_function(prop.expr)(run.result.state)


@pytest.mark.parametrize("args,words", [
    (["--property", "walk-liveness"], "decided by gaitnet check"),
    (["--property", "frame-safty"], "did you mean"),
    (["--fault-kinds", "quake"], "unknown fault kind"),
    (["--seconds", "-1"], "out of range"),
])
def test_bad_fuzz_input_exits_2(args, words):
    result = run_gaitnet("fuzz", *args)
    assert result.returncode == 2 and words in result.stderr and "Traceback" not in result.stderr


# --- the strategies as a library for users' own hypothesis tests -----------------------------
NET = dante2()


TS = compile_network(NET, AbstractFramewalker(NET), OPTIONS)


FRAME_SAFETY = guard_function(library_property("frame-safety", NET, TS).expr)


class EngineUnderFire(RuleBasedStateMachine):
    """Rules inject faults and step the engine one event at a time, the tie-break drawn from
    hypothesis; the invariants are checked after every single engine step."""

    @initialize()
    def start(self):
        self.picks: list[int] = []

        def every_step(event, state):
            assert FRAME_SAFETY(state), f"frame-safety fails after {TS.commands[event.command].name}"

        self.engine = Engine(TS, External(lambda names: self.picks.pop() % len(names) if self.picks else 0),
                             (), every_step, list(TS.facts.steps))

    @rule(pick=st.integers(0, 7))
    def step(self, pick):
        self.picks = [pick]
        self.engine.run(max_events=self.engine.events + 1)

    @rule(kind=st.sampled_from(["slip", "bump", "crumble"]), leg=st.integers(0, 7))
    def fault(self, kind, leg):
        self.engine.inject(ScheduledFault(self.engine.now / TS.ticks_per_second, kind, leg))

    @rule(events=st.integers(1, 30))
    def run_on(self, events):
        self.engine.run(max_events=self.engine.events + events)

    @invariant()
    def frame_safety(self):
        assert FRAME_SAFETY(self.engine.state)


EngineUnderFire.TestCase.settings = settings(max_examples=40, stateful_step_count=40, deadline=None)


test_engine_under_fire = EngineUnderFire.TestCase
