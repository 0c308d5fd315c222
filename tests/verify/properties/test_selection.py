"""One property, one name, one text: the library, the file and the command line never share a name,
and a trace's claim carries exactly the text of the property it names."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from conftest import ROOT, run_gaitnet, forge_claim
from gaitnet.network.property_specs import RESERVED_NAMES
from gaitnet.verify.properties.library import DEFAULT, LIBRARY
from gaitnet.verify.properties.selection import Asked, command_line_specs, planned_names
from gaitnet.verify.timed.observers import BOUND_NAMES

GUIDE = ROOT / "examples" / "guide" / "shuffler.yaml"


def _network(tmp: Path, properties: str) -> Path:
    path = tmp / "robot.yaml"
    path.write_text(GUIDE.read_text() + "properties:\n" + properties)
    return path


def test_every_name_the_library_and_the_timed_checker_use_is_reserved():
    assert set(LIBRARY) | set(BOUND_NAMES) | {"timed-frame-safety"} <= set(RESERVED_NAMES)


def test_the_command_lines_names_skip_the_files_and_each_other():
    asked = Asked(given=(("always", "a"), ("always", "b"), ("never", "c")))
    assert [s.name for s in command_line_specs(asked, ("always-1", "always-3"))] == ["always-2", "always-4", "never-1"]
    assert planned_names(Asked()) == list(DEFAULT)
    assert planned_names(Asked(names=("mine",), given=(("always", "x"),)), own=("mine",)) == ["mine", "always-1"]


@pytest.mark.parametrize("name", ["frame-safety", "bump-clear", "timed-frame-safety"])
def test_a_file_property_named_like_the_librarys_is_refused_by_validate_and_check(tmp_path, name):
    path = _network(tmp_path, f'  - {{name: {name}, always: "leg.h[0] >= 0"}}\n')
    for command in (("validate",), ("check", "--faults", "0")):
        result = run_gaitnet(*command, str(path))
        assert result.returncode == 2 and name in result.stderr and "built-in" in result.stderr, result.stderr


def test_two_properties_of_one_name_cannot_run_and_the_written_trace_replays(tmp_path):
    path = _network(tmp_path, '  - {name: always-1, always: "leg.h[0] <= 0"}\n')
    trace = tmp_path / "cx.jsonl"
    result = run_gaitnet("check", str(path), "--faults", "0", "--always", "leg.h[0] >= 0",
                         "--counterexample", str(trace), "--json")
    assert result.returncode == 1, result.stderr
    names = [p["name"] for p in json.loads(result.stdout)["properties"]]
    assert sorted(names) == ["always-1", "always-2"] and len(set(names)) == len(names)
    again = run_gaitnet("replay", str(trace))
    assert again.returncode == 0 and "claim confirmed" in again.stdout and "always-1" in again.stdout


@pytest.fixture(scope="module")
def user_trace(tmp_path_factory) -> Path:
    tmp = tmp_path_factory.mktemp("names")
    path = _network(tmp, '  - {name: low-leg, always: "leg.h[0] <= 0"}\n')
    trace = tmp / "cx.jsonl"
    assert run_gaitnet("check", str(path), "--faults", "0", "--counterexample", str(trace)).returncode == 1
    return trace


@pytest.mark.parametrize("claim", [
    {"violates": "static-stability", "found_by": "check", "property": {"name": "static-stability",
                                                                       "always": "leg.h[0] == 0"}},
    {"violates": "low-leg", "found_by": "check", "property": {"name": "low-leg", "always": "leg.h[1] <= 0"}},
    {"violates": "low-leg", "found_by": "check", "property": {"name": "low-leg", "never": "leg.h[0] > 0"}},
    {"violates": "mine", "found_by": "check", "property": {"name": "mine", "always": "leg.h[0] <= 0"}},
    {"violates": "never-1", "found_by": "check", "property": {"name": "never-1", "always": "leg.h[0] <= 0"}},
    {"violates": "frame-safety", "found_by": "check", "invariant": "frame-safety"},
], ids=["library-name-user-text", "file-name-other-text", "file-name-other-kind", "unknown-name",
        "command-line-name-other-kind", "library-name-as-invariant"])
def test_a_claim_whose_text_is_not_its_names_is_refused(user_trace, tmp_path, claim):
    forged = forge_claim(user_trace, claim, tmp_path / "forged.jsonl")
    result = run_gaitnet("replay", str(forged))
    assert result.returncode == 1 and "claim" in result.stderr + result.stdout, result.stdout + result.stderr


def test_the_genuine_claim_of_a_file_property_is_confirmed(user_trace):
    result = run_gaitnet("replay", str(user_trace))
    assert result.returncode == 0 and "claim confirmed" in result.stdout and "low-leg" in result.stdout
