"""--backend spin: SPIN decides, gaitnet re-executes what it reports.

The verdicts must equal gaitnet's own on the same model, the final search must store
exactly gaitnet's states, every counterexample must be a run of the compiled system
that shows the violation, and a bitstate search must never claim *holds*.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from conftest import need_binary, run_gaitnet
from gaitnet.network import dante2
from gaitnet.plant import AbstractFramewalker
from gaitnet.semantics.compile import CompileOptions, compile_network
from gaitnet.semantics.functions import guard_function
from gaitnet.verify.results import Limits
from gaitnet.verify.explicit.bfs import check_bfs
from gaitnet.verify.properties.library import library_property
from gaitnet.verify.spin.backend import SpinOptions, check_spin, coverage_estimate

pytestmark = pytest.mark.slow
NAMES = ("frame-safety", "static-stability", "no-deadlock")      # the same model as the CLI test below


def _model(faults: int, links: str = "atomic"):
    need_binary("spin", "spin")
    net = dante2()
    ts = compile_network(net, AbstractFramewalker(net), CompileOptions(faults=faults, links=links))
    return net, ts, [library_property(n, net, ts) for n in NAMES]


def test_verdicts_states_and_runs_agree_with_gaitnet():
    _, ts, props = _model(4)
    ours = check_bfs(ts, props)
    spin = check_spin(ts, props)
    assert spin.core == "spin" and spin.complete
    assert [r.verdict for r in spin.results] == [r.verdict for r in ours.results] == ["holds", "fails", "fails"]
    assert spin.states == ours.states          # the last pan run searched everything
    for prop, result in zip(props, spin.results):
        if result.holds is False:
            for (_, before), (command, after) in zip(result.path, result.path[1:]):
                assert (command, after) in ts.successors(before)
            last = result.path[-1][1]
            if prop.expr is not None:
                assert not guard_function(prop.expr)(last)
            else:
                assert not ts.successors(last)


def test_the_verifier_is_built_once_per_model(monkeypatch):
    import gaitnet.verify.spin.backend as backend
    _, ts, props = _model(4)
    check_spin(ts, props)
    calls: list[list[str]] = []
    real = backend.processes.run

    def spy(args, *rest, **kw):
        calls.append([str(a) for a in args])
        return real(args, *rest, **kw)

    monkeypatch.setattr(backend.processes, "run", spy)
    again = check_spin(ts, props)
    assert [r.verdict for r in again.results] == ["holds", "fails", "fails"]
    assert not any(c[1:2] == ["-a"] for c in calls)                    # spin -a not run again
    assert not any(Path(c[0]).name in ("cc", "gcc", "clang") for c in calls)   # nor the compiler


def test_bitstate_never_claims_holds():
    _, ts, props = _model(2)
    report = check_spin(ts, props, options=SpinOptions(bitstate=16))
    assert not report.complete and "partial" in report.reason and "hash factor" in report.reason
    assert all(r.holds is None for r in report.results)       # budget 2 has no violation; none is proven


def test_coverage_estimate_is_a_fraction_that_grows_with_the_hash_factor():
    assert 0 < coverage_estimate(1.0) < coverage_estimate(10.0) < coverage_estimate(1000.0) <= 1.0


def test_a_time_limit_cuts_the_search_and_decides_nothing():
    _, ts, props = _model(2, "delayed")
    report = check_spin(ts, props, Limits(timeout=3))
    assert not report.complete
    assert all(r.holds in (None, False) for r in report.results)


def test_cli_counterexample_from_spin_replays(tmp_path):
    need_binary("spin", "spin")
    trace, plot = tmp_path / "spin.jsonl", tmp_path / "spin.png"
    args = ["check", "--faults", "4", "--backend", "spin", "--counterexample", str(trace), "--plot", str(plot),
            "--json"] + [x for n in NAMES for x in ("--property", n)]
    result = run_gaitnet(*args)
    assert result.returncode == 1, result.stderr
    info = json.loads(result.stdout)
    assert info["core"] == "spin" and [p["verdict"] for p in info["properties"]] == ["holds", "fails", "fails"]
    assert plot.stat().st_size > 0
    replay = run_gaitnet("replay", str(trace))
    assert replay.returncode == 0 and "claim confirmed" in replay.stdout, replay.stdout + replay.stderr
    refused = run_gaitnet("check", "--backend", "spin", "--search", "dfs")
    assert refused.returncode == 2 and "Traceback" not in refused.stderr


def _families():
    from pathlib import Path
    from gaitnet.network import load_network
    from gaitnet.network.dante2 import VARIANTS
    from gaitnet.verify.explicit.mutation import without_link
    examples = Path(__file__).resolve().parents[3] / "examples"
    out = [(f"dante-atomic-{f}", dante2(), CompileOptions(faults=f)) for f in (0, 1, 2, 3)]
    out += [(f"variant-{v}", dante2(v), CompileOptions(faults=1)) for v in sorted(VARIANTS)]
    for path in sorted(examples.rglob("*.yaml")):
        out.append((f"{path.stem}-atomic", load_network(path), CompileOptions(faults=1)))
        if path.stem.startswith("shuffler"):             # small enough to decide with delayed links
            out.append((f"{path.stem}-delayed", load_network(path), CompileOptions(links="delayed", faults=1)))
    links = list(dante2().links())
    out += [(f"mutant-{k}", without_link(dante2(), links[k]), CompileOptions(faults=1)) for k in (0, 7, 15, 23)]
    return out


@pytest.mark.parametrize("name,net,options", _families(), ids=[f[0] for f in _families()])
def test_same_verdicts_as_the_native_checker(name, net, options):
    """--backend spin against gaitnet's own search, on every model family of the suite."""
    need_binary("spin", "spin")
    from gaitnet.verify.properties.library import DEFAULT
    ts = compile_network(net, AbstractFramewalker(net), options)
    props = [library_property(n, net, ts) for n in DEFAULT if n != "walk-liveness"]
    ours = check_bfs(ts, props)
    spin = check_spin(ts, props, options=SpinOptions(optimize="-O0"))
    assert ours.complete and spin.complete
    assert [(r.name, r.holds) for r in spin.results] == [(r.name, r.holds) for r in ours.results]


def test_pan_out_of_memory_is_undecided_never_holds():
    """pan stops at its -DMEMLIM bound, prints "Search not completed" and 0 states: no verdict."""
    net, ts, _ = _model(1, "delayed")
    props = [library_property("frame-safety", net, ts)]
    report = check_spin(ts, props, Limits(max_memory_mb=30))
    assert not report.complete and "memory limit" in report.reason
    assert report.results[0].holds is None and report.results[0].verdict == "undecided"


def test_vacuity_is_decided_as_the_built_in_search_decides_it():
    """At fault budget 0 no leg is ever bumped: bump-response is vacuous whichever back end searched."""
    net, ts, _ = _model(0)
    props = [library_property(n, net, ts) for n in ("bump-response", "gait-order", "frame-safety")]
    ours, spin = check_bfs(ts, props), check_spin(ts, props)
    assert [r.verdict for r in spin.results] == [r.verdict for r in ours.results]
    assert spin.results[0].verdict == "vacuous"
    # with a fault the antecedent is reached, and SPIN's run to it is what says so
    net, ts, _ = _model(1)
    props = [library_property("bump-response", net, ts)]
    assert check_spin(ts, props).results[0].verdict == check_bfs(ts, props).results[0].verdict == "holds"
