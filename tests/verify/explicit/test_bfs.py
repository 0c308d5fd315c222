"""The checker's verdicts on Dante II and on networks with planted wiring faults."""

from __future__ import annotations

import json

import pytest

from conftest import HOLD, without, run_gaitnet
from gaitnet.network import dante2, dumps
from gaitnet.plant import AbstractFramewalker
from gaitnet.semantics.compile import CompileOptions, compile_network
from gaitnet.verify.results import Limits
from gaitnet.verify.explicit.bfs import check_bfs
from gaitnet.verify.properties.library import DEFAULT, library_property
from gaitnet.verify.properties.property import PropertyError
from gaitnet.verify.properties.invariants import invariant

def verdicts(network, faults=1, kinds=("slip", "bump", "crumble"), links="atomic", names=DEFAULT, limits=None):
    ts = compile_network(network, AbstractFramewalker(network), CompileOptions(links=links, faults=faults,
                                                                               fault_kinds=kinds))
    report = check_bfs(ts, [library_property(n, network, ts) for n in names], limits,
                   step_commands=set(ts.facts.steps))
    return ts, report, {r.name: r for r in report.results}


@pytest.mark.parametrize("faults,states", [(0, 168), (1, 3000), (2, 24860)])
def test_dante2_is_safe_with_atomic_links(faults, states):
    ts, report, r = verdicts(dante2(), faults, names=HOLD)
    assert report.complete and report.states == states
    assert all(x.holds for x in r.values())
    assert r["bump-response"].worst_seconds == (1.5 if faults else None)


def test_gait_order_fails_when_lower_legs_acts_before_move_frame_finishes():
    ts, report, r = verdicts(dante2(), 0, names=("gait-order",))
    result = r["gait-order"]
    assert result.holds is False
    steps = [ts.commands[c].name for c, _ in result.path[1:]]
    # lower_legs releases the feet at the sensed end of the stroke before move_frame has signalled;
    # the lowering feet then inhibit move_frame, so sit_still starts while move_frame is still engaged
    assert "lower_legs: waiting -> lowering" in steps
    assert "move_frame: moving_inner -> ready" not in steps
    assert steps[-1] == "lower_legs: lowering -> waiting"


def test_posture_at_rest_variant_is_safe_too():
    ts, report, r = verdicts(dante2("posture-at-rest"), 1, ("slip", "bump", "tilt"), names=HOLD)
    assert report.complete and all(x.holds for x in r.values())


def test_a_livelock_fails_walk_liveness_with_a_fair_cycle():
    broken = without(dante2(), "free_foot[2]", "contact_foot[2]")
    ts, report, r = verdicts(broken, 0, names=("walk-liveness",))
    result = r["walk-liveness"]
    assert result.holds is False and result.loop_start is not None
    cycle = [ts.commands[c].name for c, _ in result.path[result.loop_start + 1:]]
    assert sorted(cycle) == ["leg[2]: lower", "leg[2]: raise"]   # the leg is raised and lowered forever
    assert result.path[result.loop_start][1] == result.path[-1][1]


def test_removing_a_contact_foot_inhibition_breaks_frame_safety():
    broken = without(dante2(), "contact_foot[5]", "move_frame")
    ts, report, r = verdicts(broken, 1, ("slip",), names=("frame-safety",))
    result = r["frame-safety"]
    assert result.holds is False
    steps = [ts.commands[c].name for c, _ in result.path[1:]]
    assert "fault slip[5]" in steps              # leg 5 slips, and nothing stops the drive
    assert not ts.observe("loaded[5]", result.path[-1][1])
    assert ts.observe("commands.drive.advance_outer", result.path[-1][1]) or \
        ts.observe("commands.drive.advance_inner", result.path[-1][1])


def test_removing_a_free_foot_inhibition_breaks_leg_exclusion():
    broken = without(dante2(), "free_foot[2]", "contact_foot[2]")
    ts, report, r = verdicts(broken, 0, names=("leg-exclusion",))
    assert r["leg-exclusion"].holds is False


def test_counterexamples_are_shortest():
    broken = without(dante2(), "contact_foot[5]", "move_frame")
    ts, report, r = verdicts(broken, 1, ("slip",), names=("frame-safety",))
    depth = r["frame-safety"].depth
    # no shorter path exists: every state at a smaller depth satisfies the invariant
    inv = library_property("frame-safety", broken, ts).expr
    from gaitnet.semantics.expr import evaluate
    frontier, seen = [ts.initial], {ts.initial}
    for _ in range(depth - 1):
        nxt = []
        for s in frontier:
            assert evaluate(inv, s)
            for _, t in ts.successors(s):
                if t not in seen:
                    seen.add(t)
                    nxt.append(t)
        frontier = nxt


def test_delayed_links_let_both_foot_behaviors_act_at_once():
    ts, report, r = verdicts(dante2(), 0, links="delayed", names=("leg-exclusion",),
                             limits=Limits(max_states=20_000))
    assert r["leg-exclusion"].holds is False and r["leg-exclusion"].depth == 4


def test_limits_give_a_partial_result():
    ts, report, r = verdicts(dante2(), 2, limits=Limits(max_states=2048))
    assert not report.complete and "state limit" in report.reason
    assert all(x.holds is None for x in r.values())


def test_user_invariants():
    net = dante2()
    ts = compile_network(net, AbstractFramewalker(net), CompileOptions(faults=1, fault_kinds=("slip",)))
    ok = invariant("not (exhibits.move_frame and not loaded[5] and not exhibits.free_foot[5])", net, ts)
    bad = invariant("at(raise_legs, idle_inner)", net, ts)
    report = check_bfs(ts, [ok, bad])
    assert [x.holds for x in report.results] == [True, False]
    with pytest.raises(PropertyError):
        library_property("frame-safty", net, ts)


def test_check_command_line(tmp_path):
    result = run_gaitnet("check", "--json", "--faults", "1")
    info = json.loads(result.stdout)
    assert result.returncode == 1                     # gait-order fails (docs/verification.md)
    assert {p["name"] for p in info["properties"]} == set(DEFAULT)
    assert {p["name"] for p in info["properties"] if p["holds"]} == set(HOLD)
    held = run_gaitnet("check", *[a for n in HOLD for a in ("--property", n)])
    assert held.returncode == 0, held.stdout
    assert info["complete"] and info["reductions"]

    broken = tmp_path / "broken.yaml"
    broken.write_text(dumps(without(dante2(), "contact_foot[5]", "move_frame")))
    cex = tmp_path / "cex.jsonl"
    result = run_gaitnet("check", str(broken), "--property", "frame-safety", "--fault-kinds", "slip",
                         "--counterexample", str(cex))
    assert result.returncode == 1 and "FAILS" in result.stdout
    replayed = run_gaitnet("replay", str(cex))
    assert replayed.returncode == 0, replayed.stderr


@pytest.mark.parametrize("args,words", [
    (["--property", "frame-safty"], "did you mean 'frame-safety'"),
    (["--invariant", "exhibits.move_frame and"], "column"),
    (["--invariant", "loadd[3]"], "unknown name"),
    (["--fault-kinds", "earthquake"], "unknown fault kind"),
    (["--faults", "99"], "--faults"),
])
def test_check_bad_input_exits_2(args, words):
    result = run_gaitnet("check", *args)
    assert result.returncode == 2
    assert words in result.stderr and "Traceback" not in result.stderr


def test_inconclusive_search_exits_3():
    result = run_gaitnet("check", "--faults", "3", "--max-states", "1024", "--property", "frame-safety")
    assert result.returncode == 3 and "incomplete" in result.stdout
