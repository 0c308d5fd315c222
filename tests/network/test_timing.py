"""network.timing: timing entries in a file and on the command line, read or refused with the entry and the fix."""

from __future__ import annotations

import json

import pytest

from gaitnet.network import dante2
from gaitnet.network.document import network_from_document, network_to_document
from gaitnet.network.errors import NetworkError
from gaitnet.plant import AbstractFramewalker, FramewalkerParameters
from gaitnet.semantics.compile import CompileOptions, compile_network

from conftest import run_gaitnet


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


@pytest.mark.parametrize("args", [["--latency", "5t:1t"], ["--latency", "-1"], ["--jitter", "2"],
                                  ["--latency", "x"]])
def test_bad_timing_arguments_exit_2_with_one_line(args):
    done = run_gaitnet("check", "--timed", *args)
    assert done.returncode == 2
    assert len(done.stderr.strip().splitlines()) == 1 and "fix:" in done.stderr and "Traceback" not in done.stderr


def test_bad_timing_file_exits_2(tmp_path):
    doc = network_to_document(dante2())
    doc["timing"] = {"links": [{"from": "raise_legs", "to": "sit_still", "latency": "1t"}]}
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(doc))
    done = run_gaitnet("check", "--timed", str(path))
    assert done.returncode == 2 and str(path) in done.stderr and "timing.links[0]" in done.stderr
