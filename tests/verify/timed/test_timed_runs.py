"""The engine under the timed model's windows: point windows run as the untimed engine, drawn delays stay in their windows and replay byte for byte."""

from __future__ import annotations

import json

from gaitnet.network import dante2
from gaitnet.plant import AbstractFramewalker, FramewalkerParameters
from gaitnet.semantics.compile import CompileOptions, compile_network
from gaitnet.semantics.policy import FIFO
from gaitnet.semantics.timing import Drawn
from gaitnet.semantics.trace import read_trace, replay, run_traced
from gaitnet.verify.timed.concrete import concretize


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
