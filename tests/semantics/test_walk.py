"""Dante II walks in the engine: the cycle, the alternation of frames, and the reflexes."""

from __future__ import annotations


from gaitnet.network import dante2
from gaitnet.plant import AbstractFramewalker
from gaitnet.semantics.compile import CompileOptions, compile_network
from gaitnet.semantics.engine import Engine
from gaitnet.semantics.policy import Shuffle
from gaitnet.semantics.schedule import ScheduledFault

TPS = 600


def walk(seconds, faults=(), links="atomic", policy=None, variant="posture-in-translation"):
    net = dante2(variant)
    kinds = tuple(sorted({f.kind for f in faults})) or ("slip",)
    ts = compile_network(net, AbstractFramewalker(net),
                         CompileOptions(links=links, faults=len(faults), fault_kinds=kinds))
    log = []
    engine = Engine(ts, policy, faults, lambda e, s: log.append((e, s)), list(ts.facts.steps))
    result = engine.run(until=round(seconds * TPS))
    return ts, result, log


def names(ts, log):
    return [ts.commands[e.command].name for e, _ in log]


def test_ten_minutes_give_eight_steps_at_the_papers_pace():
    ts, result, log = walk(600)
    assert result.steps >= 8
    period = result.step_period() / TPS
    assert 65 <= period <= 80          # the paper: 219 min / 182 steps = 72 s a step
    raises = [n for n in names(ts, log) if n.startswith("raise_legs: raise the")]
    assert raises[:4] == ["raise_legs: raise the inner frame", "raise_legs: raise the outer frame"] * 2


def test_the_cycle_runs_in_the_papers_order():
    ts, result, log = walk(160)
    walk_events = [n.split(":")[0] for n in names(ts, log)
                   if n.split(":")[0] in ("sit_still", "raise_legs", "move_frame", "lower_legs")]
    order = []
    for name in walk_events:
        if not order or order[-1] != name:
            order.append(name)
    assert order[:9] == ["sit_still", "raise_legs", "move_frame", "lower_legs",
                         "sit_still", "raise_legs", "move_frame", "lower_legs", "sit_still"]


def test_both_frames_support_while_the_other_recovers():
    ts, result, log = walk(300)
    for _, s in log:
        inner = all(ts.observe(f"loaded[{i}]", s) for i in range(4))
        outer = all(ts.observe(f"loaded[{i}]", s) for i in range(4, 8))
        assert inner or outer


def test_a_slip_during_translation_lowers_the_foot_and_pauses_the_body():
    ts, result, log = walk(200, [ScheduledFault(30.0, "slip", 5)])
    i_slip = next(i for i, (e, _) in enumerate(log) if ts.commands[e.command].name == "fault slip[5]")
    _, slipped = log[i_slip]
    assert ts.observe("asserts.contact_foot[5].lowering", slipped) == 1
    assert ts.observe("exhibits.move_frame", slipped) == 0
    i_down = next(i for i in range(i_slip, len(log)) if ts.observe("loaded[5]", log[i][1]))
    assert ts.commands[log[i_down][0].command].name == "leg[5]: lower"
    between = names(ts, log[i_slip + 1:i_down + 1])
    assert not any(n.startswith("drive:") for n in between)      # no translation while unloaded
    assert ts.observe("exhibits.move_frame", log[i_down][1]) == 1  # resumes once loaded
    assert result.steps >= 2                                        # and the cycle goes on


def test_a_bump_raises_the_leg_and_pauses_the_body():
    ts, result, log = walk(200, [ScheduledFault(40.0, "bump", 2)])
    i_bump = next(i for i, (e, _) in enumerate(log) if ts.commands[e.command].name == "fault bump[2]")
    _, bumped = log[i_bump]
    assert ts.observe("asserts.free_foot[2].freeing", bumped) == 1
    assert ts.observe("exhibits.move_frame", bumped) == 0
    e_up, after = log[i_bump + 1]
    assert ts.commands[e_up.command].name == "leg[2]: raise"
    assert (e_up.time - log[i_bump][0].time) / TPS < 0.5 + 1.5  # servo reacts at once; the raise takes 1.5 s
    assert ts.observe("foot_level[2]", after) == 2 and ts.observe("exhibits.move_frame", after) == 1


def test_with_delayed_links_the_body_moves_on_for_the_latency():
    faults = [ScheduledFault(30.0, "slip", 5)]
    ts, result, log = walk(200, faults, links="delayed")
    i_slip = next(i for i, (e, _) in enumerate(log) if ts.commands[e.command].name == "fault slip[5]")
    # the drive is still commanded in the state right after the slip: the inhibition is in flight
    assert ts.observe("commands.drive.advance_inner", log[i_slip][1]) == 1
    assert result.steps >= 2


def test_shuffled_tie_breaks_still_walk():
    ts, result, log = walk(300, policy=Shuffle(11))
    assert result.steps >= 4


def test_posture_at_rest_holds_posture_during_translation():
    net = dante2("posture-at-rest")
    ts = compile_network(net, AbstractFramewalker(net), CompileOptions(faults=1, fault_kinds=("tilt",)))
    log = []
    Engine(ts, None, [ScheduledFault(20.0, "tilt", None)], lambda e, s: log.append((e, s)),
           list(ts.facts.steps)).run(until=200 * TPS)
    fixed = next(e for e, _ in log if ts.commands[e.command].name == "posture: correct roll")
    assert fixed.time / TPS > 70       # only once all eight feet support again
    ts2, _, log2 = walk(200, [ScheduledFault(20.0, "tilt", None)])
    fixed2 = next(e for e, _ in log2 if ts2.commands[e.command].name == "posture: correct roll")
    assert fixed2.time / TPS < 30      # the final design corrects during translation
