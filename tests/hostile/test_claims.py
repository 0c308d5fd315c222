"""A trace's claim is evidence only for what it names: every edited claim is refused.

Genuine counterexamples are recorded once (a check, a user invariant, a timed
check, a fuzzing campaign); hypothesis then edits their claims as a forger
would (another property, an invariant beside the name, a field gaitnet never
writes, another finder, a cycle start, a constant), rewrites the derived note
and recomputes the trace's hash so the file is self-consistent, and
``gaitnet replay`` must exit 1 for every edit whose claim is false. An edit to
another property that the last state really violates is a true claim and is
confirmed: the property is always recomputed, never copied.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from conftest import ROOT, run_gaitnet, forge_claim
from gaitnet.network.document import network_from_document
from gaitnet.semantics.expr import evaluate
from gaitnet.semantics.trace import FOUND_BY, replay
from gaitnet.plant import make_plant
from gaitnet.verify.properties.library import LIBRARY, library_property

GUIDE = ROOT / "examples" / "guide" / "shuffler.yaml"


@pytest.fixture(scope="module")
def traces(tmp_path_factory) -> dict[str, Path]:
    out = tmp_path_factory.mktemp("claims")
    made = {
        "check": ("check", "--faults", "2", "--property", "gait-order", "--counterexample", str(out / "check.jsonl")),
        "invariant": ("check", "--faults", "1", "--invariant", "not (exhibits.move_frame and not loaded[5])",
                      "--counterexample", str(out / "invariant.jsonl")),
        "timed": ("check", str(GUIDE), "--timed", "--counterexample", str(out / "timed.jsonl")),
        "fuzz": ("fuzz", str(GUIDE), "--seconds", "20", "--profile", "ci", "--save", str(out / "fuzz")),
    }
    paths = {}
    for name, args in made.items():
        result = run_gaitnet(*args)
        assert result.returncode == 1, result.stdout + result.stderr
        paths[name] = out / f"{name}.jsonl" if name != "fuzz" else next((out / "fuzz").glob("*.jsonl"))
        again = run_gaitnet("replay", str(paths[name]))
        assert again.returncode == 0 and "claim confirmed" in again.stdout, again.stdout + again.stderr
    return paths


def _violated_at_end(path: Path) -> set[str]:
    """The library invariants the trace's last state violates, computed here from the network."""
    lines = [json.loads(line) for line in path.read_text().splitlines()]
    run = replay(lines, make_plant, lines[0]["gaitnet"], path.read_text())
    network = network_from_document(lines[0]["network"]["document"])
    out = set()
    for name in LIBRARY:
        prop = library_property(name, network, run.system)
        if prop.expr is not None and not evaluate(prop.expr, run.result.state):
            out.add(name)
    return out


EDITS = st.one_of(
    st.tuples(st.just("violates"), st.sampled_from(sorted(LIBRARY) + ["nonsense", "false", "true", ""])),
    st.tuples(st.just("invariant"), st.sampled_from(["false", "true", "loaded[0]", "x", 3, None])),
    st.tuples(st.sampled_from(["verified_by", "exact", "note", "found_by_note", "holds"]),
              st.one_of(st.text(max_size=8), st.booleans(), st.integers())),
    st.tuples(st.just("found_by"), st.sampled_from(sorted(FOUND_BY) + ["spin", "", "check --por"])),
    st.tuples(st.just("loop_starts_after_step"), st.one_of(st.integers(-2, 40), st.just("3"), st.booleans())),
    st.tuples(st.just("both"), st.sampled_from(["false", "true", "loaded[0] or not loaded[0]"])),
)


@pytest.mark.slow
@settings(max_examples=30, deadline=None, database=None, derandomize=True,
          suppress_health_check=list(HealthCheck))
@given(which=st.sampled_from(["check", "invariant", "timed", "fuzz"]), edit=EDITS)
def test_every_false_edit_of_a_claim_is_refused(traces, tmp_path_factory, which, edit):
    path = traces[which]
    claim = dict(json.loads(path.read_text().splitlines()[0])["claim"])
    field, value = edit
    if field == "both":                         # a forger's consistent pair: the text under both names
        claim["violates"] = claim["invariant"] = value
    elif value is None:
        claim.pop(field, None)
    else:
        claim[field] = value
    original = json.loads(path.read_text().splitlines()[0])["claim"]
    if claim == original:
        return
    forged = forge_claim(path, claim, tmp_path_factory.mktemp("forged") / "t.jsonl")
    result = run_gaitnet("replay", str(forged))
    assert "Traceback" not in result.stderr
    true_relabel = (set(claim) == set(original) and field == "violates" and "invariant" not in claim
                    and value in _violated_at_end(path))
    if true_relabel:                            # another property the last state really violates
        assert result.returncode == 0 and f"violates {value}" in result.stdout
    else:
        assert result.returncode == 1, (which, claim, result.stdout, result.stderr)


def test_a_forged_claim_on_a_simulation_is_refused(tmp_path):
    """The forgery that used to replay as confirmed: a genuine simulation of a correct network with a
    claim that static-stability fails, its invariant "false"."""
    trace = tmp_path / "sim.jsonl"
    fixed = ROOT / "examples" / "guide" / "shuffler-fixed.yaml"
    assert run_gaitnet("simulate", str(fixed), "--seconds", "60", "-o", str(trace)).returncode == 0
    for claim in ({"violates": "static-stability", "invariant": "false"},
                  {"violates": "static-stability", "found_by": "check"},
                  {"violates": "false", "invariant": "false", "found_by": "check"}):
        forged = forge_claim(trace, claim, tmp_path / "forged.jsonl")
        result = run_gaitnet("replay", str(forged))
        assert result.returncode == 1 and "claim confirmed" not in result.stdout, result.stdout + result.stderr
