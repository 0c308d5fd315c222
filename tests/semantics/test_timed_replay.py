"""A timed trace replays only if the timed model allows every delay it takes, its end included.

Genuine timed counterexamples are recorded once; hypothesis then edits them as
a forger would (a firing moved earlier or later, the run's end moved, the
response's deadline changed, or several at once) and re-hashes the file so it
is self-consistent. The test's own reading of the timed semantics (written here,
from docs/semantics.md, not from the engine) decides whether the edited run is
one of the timed model's: a command enabled at ``s`` fires at some ``t`` with
``lo <= t - s <= hi``, and time never passes ``s + hi`` while it stays enabled,
up to the end of the run. Every edit that reading refuses must make
``gaitnet replay`` exit 1.
"""

from __future__ import annotations

import contextlib
import io
import json
from pathlib import Path

import pytest
from hypothesis import HealthCheck, event, given, settings, strategies as st

from conftest import ROOT, run_gaitnet
from gaitnet.network.document import network_from_document
from gaitnet.plant import make_plant
from gaitnet.semantics.compile import compile_network
from gaitnet.semantics.context import CompileOptions
from gaitnet.semantics.trace import claim_note, content_sha256

GUIDE = ROOT / "examples" / "guide"
RECORDED = {
    "response": (str(GUIDE / "shuffler-fixed.yaml"), "--faults", "0", "--timed",
                 "--response", "leg.h[0] > 0 --> leg.h[0] == 0 within 0.5s"),
    "invariant": (str(GUIDE / "shuffler.yaml"), "--timed"),
    "hexapod-response": (str(ROOT / "examples" / "hexapod.yaml"), "--faults", "0", "--timed",
                         "--response", "leg.h[*] > 0 --> leg.h[*] == 0 within 0.3s"),
}


@pytest.fixture(scope="module")
def traces(tmp_path_factory) -> dict[str, Path]:
    out = tmp_path_factory.mktemp("timed")
    paths = {}
    for name, args in RECORDED.items():
        path = out / f"{name}.jsonl"
        result = run_gaitnet("check", *args, "--counterexample", str(path))
        assert result.returncode == 1 and path.exists(), result.stdout + result.stderr
        paths[name] = path
    return paths


def _replay(path: Path) -> int:
    from gaitnet.cli import main
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
        return main(["replay", str(path)])


def _system(head: dict):
    network = network_from_document(head["network"]["document"])
    plant = make_plant(head["plant"]["name"], network, head["plant"]["config"])
    return compile_network(network, plant, CompileOptions.from_dict(head["options"]))


def allowed(ts, firings: list[tuple[str, int]], end: int) -> bool:
    """Is this a run of the timed model? Each command's enabling time is kept while its guard holds;
    an environment fault may strike at any time while it can (it has no window to keep)."""
    state, now = ts.initial, 0
    window = [c.window for c in ts.commands]
    fault = [c.klass == "fault" for c in ts.commands]
    since = {c: 0 for c in range(len(ts.commands)) if ts.guards[c](state)}

    def overdue(t: int) -> bool:
        return any(t - s > window[k][1] for k, s in since.items() if not fault[k])

    for name, t in firings:
        c = ts.command_index.get(name)
        if c is None or t < now or c not in since or overdue(t):
            return False
        if not fault[c] and not window[c][0] <= t - since[c] <= window[c][1]:
            return False
        state, now = ts.effects[c](state), t
        since = {k: (since[k] if k in since and k != c else t)
                 for k in range(len(ts.commands)) if ts.guards[k](state)}
    return end >= now and not overdue(end)


def _edit(path: Path, moves: dict[int, int], end_shift: int, within: str | None, into: Path) -> tuple[Path, bool]:
    """The trace with event k's time shifted by moves[k], the end by end_shift and the deadline set,
    re-hashed; and whether the edited run is one the timed model allows."""
    lines = [json.loads(line) for line in path.read_text().splitlines()]
    head, events, end = lines[0], lines[1:-1], lines[-1]
    for k, shift in moves.items():
        events[k % len(events)]["t"] = max(0, events[k % len(events)]["t"] + shift)
    end["end"]["t"] = max(0, end["end"]["t"] + end_shift)
    head["limits"]["until"] = end["end"]["t"]
    spec = head["claim"].get("property")
    if within is not None and spec is not None and "response" in spec:
        spec["response"]["within"] = within
        head["note"] = claim_note(head["claim"])
    text = [json.dumps(line, sort_keys=True, separators=(",", ":")) for line in [head, *events]]
    end["end"]["trace_sha256"] = content_sha256(text)
    into.write_text("".join(line + "\n" for line in [*text, json.dumps(end, sort_keys=True, separators=(",", ":"))]))
    firings = [(e["transition"], e["t"]) for e in events]
    return into, allowed(_system(head), firings, end["end"]["t"])


def test_the_recorded_traces_are_runs_of_the_timed_model_and_replay(traces):
    for path in traces.values():
        lines = [json.loads(line) for line in path.read_text().splitlines()]
        firings = [(e["transition"], e["t"]) for e in lines[1:-1]]
        assert allowed(_system(lines[0]), firings, lines[-1]["end"]["t"]), path
        assert _replay(path) == 0, path


def test_the_forgery_of_a_moved_end_and_a_longer_deadline_is_refused(traces, tmp_path):
    path, ok = _edit(traces["response"], {}, 301, "2s", tmp_path / "forged.jsonl")
    assert not ok and _replay(path) == 1


SHIFTS = st.integers(-400, 400).filter(lambda d: d != 0)


@settings(max_examples=120, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(name=st.sampled_from(sorted(RECORDED)),
       moves=st.dictionaries(st.integers(0, 40), SHIFTS, max_size=2),
       end_shift=st.one_of(st.just(0), SHIFTS),
       within=st.one_of(st.none(), st.sampled_from(["0.1s", "0.5s", "1s", "2s", "600t", "1e400t"])))
def test_every_edit_the_timed_model_does_not_allow_is_refused(traces, tmp_path_factory, name, moves, end_shift,
                                                               within):
    path, ok = _edit(traces[name], moves, end_shift, within, tmp_path_factory.mktemp("edit") / "edited.jsonl")
    code = _replay(path)
    event(f"allowed by the timed model: {ok}, replay exit {code}")
    assert code in (0, 1), code
    if not ok:
        assert code == 1, (name, moves, end_shift, within)
