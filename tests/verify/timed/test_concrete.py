"""verify.timed.concrete: a zone path made a timed run the engine re-executes, showing the violation."""

from __future__ import annotations

import pytest

from gaitnet.network import dante2
from gaitnet.plant import AbstractFramewalker, FramewalkerParameters
from gaitnet.semantics.compile import CompileOptions, compile_network
from gaitnet.semantics.functions import guard_function
from gaitnet.semantics.trace import read_trace, replay, timed_trace
from gaitnet.verify.results import Limits
from gaitnet.verify.timed.checker import check_timed

from timed_models import needs_cc, props_of


@needs_cc
def test_timed_counterexample_replays_in_the_engine_and_shows_the_violation(tmp_path):
    net = dante2()
    plant = AbstractFramewalker(net, FramewalkerParameters())
    options = CompileOptions(links="delayed", latency_min=1 / 600, jitter=0.1, faults=0)
    ts = compile_network(net, plant, options)
    props = props_of(net, ts, ("leg-exclusion",))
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
