"""Every counterexample any back end writes replays with its claim confirmed: each property kind
(library, always, never, response, recurs, walk-liveness; a bound is a sup, with no counterexample) on every back end that produces one, on
networks of three shapes (Dante II with a link removed, the guide's two-legged shuffler, the
hexapod with a prowl that never lets it walk)."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from conftest import ROOT, broken_dante

BACKENDS = {"bfs": (), "compiled": ("--core", "compiled"), "dfs": ("--search", "dfs"),
            "spin": ("--backend", "spin"), "timed": ("--timed",)}


def _stuck_hexapod(tmp_path) -> str:
    text = (ROOT / "examples" / "hexapod.yaml").read_text()
    text = text.replace("{from: waiting, to: hunting, delay: 2.0, label: something warm ahead}",
                        "{from: waiting, to: waiting, delay: 2.0, label: nothing warm ahead}")
    path = tmp_path / "stuck.yaml"
    path.write_text(text)
    return str(path)


CASES = {
    "dante-library": (broken_dante, ("--faults", "1", "--property", "frame-safety")),
    "dante-never": (broken_dante, ("--faults", "1", "--never", "exhibits.move_frame and not loaded[5]")),
    "shuffler-always": (lambda t: str(ROOT / "examples/guide/shuffler.yaml"), ("--faults", "0", "--always", "leg.h[0] == 0")),
    "shuffler-response": (lambda t: str(ROOT / "examples/guide/shuffler.yaml"),
                          ("--faults", "0", "--response", "leg.h[0] > 0 --> leg.h[0] == 0 within 0.1s")),
    "shuffler-library": (lambda t: str(ROOT / "examples/guide/shuffler.yaml"), ("--faults", "0", "--property", "static-stability")),
    "hexapod-liveness": (_stuck_hexapod, ("--faults", "0", "--property", "walk-liveness")),
    "hexapod-recurs": (_stuck_hexapod, ("--faults", "0", "--recurs", "leg.h[0] > 0")),
    "shuffler-recurs": (lambda t: str(ROOT / "examples/guide/shuffler.yaml"), ("--faults", "1", "--recurs", "leg.gap[0] > 0")),
    "hexapod-never": (_stuck_hexapod, ("--faults", "1", "--never", "leg.gap[0] > 0")),
}


@pytest.mark.slow
@pytest.mark.parametrize("backend", list(BACKENDS))
@pytest.mark.parametrize("case", list(CASES))
def test_the_counterexample_replays_with_its_claim_confirmed(case, backend, tmp_path):
    make, args = CASES[case]
    trace = tmp_path / "cex.jsonl"
    done = subprocess.run([sys.executable, "-m", "gaitnet", "check", make(tmp_path), *args, *BACKENDS[backend],
                           "--counterexample", str(trace), "--json"], capture_output=True, text=True, cwd=tmp_path)
    info = json.loads(done.stdout)
    assert done.returncode in (1, 3), done.stderr            # fails, or this back end does not decide it
    if done.returncode == 3:
        assert not trace.exists()
        undecided = [p for p in info["properties"] if p["verdict"] == "undecided"]
        assert undecided and all(p.get("note") or p.get("how") for p in undecided), info
        pytest.skip(f"{backend} does not decide it: {undecided[0].get('note') or undecided[0].get('how')}")
    assert trace.exists(), info
    replay = subprocess.run([sys.executable, "-m", "gaitnet", "replay", str(trace)], capture_output=True, text=True)
    assert replay.returncode == 0 and "claim confirmed" in replay.stdout, replay.stdout + replay.stderr
