"""verify.cosim.sweep: seeds run in parallel processes (or any executor) and come back in order."""

from __future__ import annotations

import json

import pytest

from conftest import need_pybullet, run_gaitnet


pytestmark = pytest.mark.pybullet


@pytest.fixture(autouse=True)
def _pybullet():
    need_pybullet()


def test_a_sweep_runs_seeds_in_parallel_processes_in_order():
    from gaitnet.network import dante2
    from gaitnet.verify.cosim.sweep import plan, sweep
    runs = plan(["flat", "leg-bump"], [0, 1], 0.2)
    results = sweep(dante2(), runs, workers=2)
    assert [(r["scenario"], r["seed"]) for r in results] == [("flat", 0), ("flat", 1), ("leg-bump", 0), ("leg-bump", 1)]
    assert all(r["tipped"] is None for r in results)


def test_a_sweep_takes_any_executor_with_submit_as_a_cluster_client_would():
    """The shape Dask's client and the Ray adapter in docs/cosim.md have: submit(fn, *args) -> future."""
    from concurrent.futures import Future

    from gaitnet.network import dante2
    from gaitnet.verify.cosim.sweep import plan, sweep

    class Inline:
        submitted = 0

        def submit(self, fn, *args):
            Inline.submitted += 1
            future: Future = Future()
            future.set_result(fn(*args))
            return future

    results = sweep(dante2(), plan(["leg-bump"], [0, 3], 0.1), executor=Inline())
    assert Inline.submitted == 2 and [r["seed"] for r in results] == [0, 3]


def test_a_dask_cluster_gives_the_same_runs_as_the_process_pool():
    pytest.importorskip("distributed", reason="Dask's distributed is not installed (pip install 'gaitnet[cluster]')")
    from distributed import Client, LocalCluster
    from gaitnet.network import dante2
    from gaitnet.verify.cosim.sweep import plan, sweep
    runs = plan(["flat", "leg-bump"], [0, 1], 0.15)
    local = sweep(dante2(), runs, workers=2)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with Client(cluster) as client:
            remote = sweep(dante2(), runs, executor=client.get_executor())
            cli = run_gaitnet("sweep", "--scenario", "flat", "--seeds", "1", "--minutes", "0.15", "--json",
                              "--scheduler", cluster.scheduler_address)
    volatile = ("real_time_factor", "wall_seconds", "controller_share", "monitor_share")
    strip = lambda r: {k: v for k, v in r.items() if k not in volatile}   # noqa: E731
    assert [strip(r) for r in remote] == [strip(r) for r in local]
    assert [r["trace_sha256"] for r in remote] == [r["trace_sha256"] for r in local]
    assert cli.returncode == 0, cli.stderr
    assert json.loads(cli.stdout)["runs"][0]["trace_sha256"] == local[0]["trace_sha256"]
