"""The property language decided: always/never as invariants, responses untimed (eventually, weak
fairness) and timed (a deadline, the longest wait), bounds; their counterexamples replay and confirm."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from gaitnet.network import dante2
from gaitnet.network.property_specs import parse_option
from gaitnet.plant import AbstractFramewalker, FramewalkerParameters
from gaitnet.semantics.compile import CompileOptions, compile_network
from gaitnet.verify.front_door import CheckOptions, Checker, check
from gaitnet.verify.properties.invariants import invariant
from gaitnet.verify.properties.language import from_spec
from gaitnet.verify.timed import ccore

needs_cc = pytest.mark.skipif(not ccore.available(), reason="no C compiler for the compiled timed core")
TIMED = dict(links="delayed", latency=5 / 600, latency_min=1 / 600, jitter=0.1)


def _system(faults=0, kinds=("slip", "bump", "crumble"), net=None, **timing):
    net = net or dante2()
    ts = compile_network(net, AbstractFramewalker(net, FramewalkerParameters()),
                         CompileOptions(faults=faults, fault_kinds=kinds, **timing))
    return net, ts


def _gaitnet(*words: str, cwd=None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "gaitnet", *words], capture_output=True, text=True, cwd=cwd)


def test_always_and_never_are_the_invariants_they_say():
    net, ts = _system(1)
    never = from_spec(parse_option("never", "leg.h[0] > 0 and leg.h[4] > 0", 1), net, ts)
    same = invariant("not (leg.h[0] > 0 and leg.h[4] > 0)", net, ts)
    each = from_spec(parse_option("always", "leg.h[*] <= 1", 1), net, ts)
    report = check(net, ts, [never, same, each])
    assert [r.holds for r in report.results[:2]] == [True, True]
    spelled = invariant(" and ".join(f"leg.h[{k}] <= 1" for k in net.robot.legs), net, ts)
    assert report.results[2].holds == check(net, ts, [spelled]).results[0].holds


def test_an_untimed_response_holds_or_fails_with_a_fair_lasso_the_replay_confirms(tmp_path):
    net, ts = _system(1)
    answered = from_spec(parse_option("response", "leg.bump[*] == 1 --> leg.bump[*] == 0", 1), net, ts)
    never = from_spec(parse_option("response", "leg.h[*] > 0 --> leg.h[*] == 7", 2), net, ts)
    report = check(net, ts, [answered, never])
    assert report.results[0].holds is True and "weak fairness" in report.results[0].note
    failed = report.results[1]
    assert failed.holds is False and failed.loop_start is not None
    out = tmp_path / "cx.jsonl"
    got = _gaitnet("check", "--faults", "1", "--response", "leg.h[*] > 0 --> leg.h[*] == 7", "--counterexample",
                   str(out))
    assert got.returncode == 1, got.stderr
    replayed = _gaitnet("replay", str(out))
    assert replayed.returncode == 0 and "is never answered" in replayed.stdout, replayed.stdout + replayed.stderr


def test_a_bound_needs_clocks_and_the_untimed_checkers_say_so():
    net, ts = _system(1)
    b = from_spec(parse_option("bound", "frame.stroke > 0", 1), net, ts)
    for options in (CheckOptions(), CheckOptions(checker=Checker.DFS)):
        r = check(net, ts, [b], options=options).results[0]
        assert r.holds is None and r.not_decided_by


@needs_cc
def test_a_timed_response_reports_its_longest_wait_and_its_counterexample_replays(tmp_path):
    out = tmp_path / "cx.jsonl"
    got = _gaitnet("check", "--timed", "--links", "delayed", "--faults", "0", "--json", "--counterexample", str(out),
                   "--response", "leg.h[*] > 0 --> leg.h[*] == 0 within 20s",
                   "--response", "leg.h[*] > 0 --> leg.h[*] == 0 within 80s")
    assert got.returncode == 1, got.stderr
    props = {p["name"]: p for p in json.loads(got.stdout)["properties"]}
    short, long = props["response-1"], props["response-2"]
    assert short["verdict"] == "fails" and long["verdict"] == "holds"
    assert short["wait_ticks"] == long["wait_ticks"] and 12000 < long["wait_ticks"] <= 48000
    replayed = _gaitnet("replay", str(out))
    assert replayed.returncode == 0 and "more than the 12000" in replayed.stdout, replayed.stdout
    # a claim edited to a longer deadline no longer confirms
    from gaitnet.semantics.trace import claim_note, content_sha256
    lines = out.read_text().splitlines()
    head = json.loads(lines[0])
    head["claim"]["property"]["response"]["within"] = "80s"
    head["note"] = claim_note(head["claim"])
    lines[0] = json.dumps(head, sort_keys=True, separators=(",", ":"))
    end = json.loads(lines[-1])
    end["end"]["trace_sha256"] = content_sha256(lines[:-1])
    lines[-1] = json.dumps(end, sort_keys=True, separators=(",", ":"))
    out.write_text("".join(line + "\n" for line in lines))
    forged = _gaitnet("replay", str(out))
    assert forged.returncode == 1 and "within the deadline" in forged.stdout + forged.stderr, forged.stdout


@needs_cc
@pytest.mark.slow
@pytest.mark.parametrize("network", ["dante2", "retyped"])
def test_a_users_bump_response_gives_the_built_in_bump_clear_number(network):
    """The user's text and the built-in bound are one meaning: the same sup, on Dante II and on a copy
    whose behaviors are renamed and retyped (the roles kept)."""
    from gaitnet.verify.explicit.symmetry import leg_symmetry
    from gaitnet.verify.timed.checker import check_timed
    net = dante2() if network == "dante2" else _retyped()
    net, ts = _system(1, ("bump",), net, **TIMED)
    user = from_spec(parse_option("response", "leg.bump[*] == 1 --> leg.bump[*] == 0 within 0.5s", 1), net, ts)
    report = check_timed(net, ts, [user], __import__("gaitnet.verify.results", fromlist=["Limits"]).Limits(),
                         leg_symmetry(net, ts, [user]), ts.facts.steps, bounds=["bump-clear"])
    response = next(r for r in report.results if r.name == "response-1")
    built_in = next(r for r in report.results if r.name == "bump-clear")
    assert built_in.value_ticks == response.value_ticks == 1000
    assert response.holds is False and response.run is not None


def _retyped():
    """Dante II with its foot behaviors of user-declared types (the built-in machines, roles declared)."""
    sys.path.insert(0, str(__import__("pathlib").Path(__file__).parent))
    from test_library import retyped
    return retyped(roles=True)
