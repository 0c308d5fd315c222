"""verify.cosim.record: the same scenario and seed give the same trace, byte for byte, in two processes."""

from __future__ import annotations

import json

import pytest

from conftest import need_pybullet, run_gaitnet


pytestmark = pytest.mark.pybullet


@pytest.fixture(autouse=True)
def _pybullet():
    need_pybullet()


def test_same_scenario_and_seed_give_the_same_trace_hash_in_two_processes(tmp_path):
    runs = []
    for i in range(2):
        result = run_gaitnet("cosim", "--scenario", "slag-heap", "--seed", "4", "--minutes", "0.5", "--json",
                             "--trace", str(tmp_path / f"run{i}.jsonl"))
        assert result.returncode == 0, result.stderr
        info = json.loads(result.stdout)
        for key in ("real_time_factor", "wall_seconds", "controller_share", "monitor_share", "trace"):
            info.pop(key)
        runs.append(info)
    assert runs[0] == runs[1] and len(runs[0]["trace_sha256"]) == 64
    lines = [(tmp_path / f"run{i}.jsonl").read_text().splitlines() for i in range(2)]
    assert lines[0][:-1] == lines[1][:-1] and json.loads(lines[0][0])["schema"] == "gaitnet.cosim-trace"
    other = run_gaitnet("cosim", "--scenario", "slag-heap", "--seed", "5", "--minutes", "0.5", "--json")
    assert json.loads(other.stdout)["trace_sha256"] != runs[0]["trace_sha256"]   # the seed moves the boulders
