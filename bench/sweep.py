"""Sweep throughput on a Dask cluster: the same runs on one worker and on two, side by side.

A ``distributed.LocalCluster`` of worker processes (one thread each, as
pybullet connections are per process) is started with one worker, then with
two; each is warmed up (gaitnet and pybullet imported in every worker) and
then given the same plan of runs through ``verify.cosim.sweep.sweep``. The
throughput is simulated seconds per wall second over the whole plan; the ratio
of two workers to one is the anchor-relative figure (goal: at least 1.8 on a
machine with two free cores). Every run's trace hash must agree between the
two clusters, or the ratio means nothing.

Usage: python bench/sweep.py [--runs 8] [--minutes 1] [--scenario flat]
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from gaitnet.network import dante2  # noqa: E402
from gaitnet.verify.cosim.sweep import plan, sweep  # noqa: E402

GOAL = 1.8


def _warm() -> bool:
    import pybullet  # noqa: F401 - imported once per worker, before the clock starts
    from gaitnet.verify.cosim import master  # noqa: F401
    return True


def throughput(workers: int, runs, network) -> tuple[float, float, list[str]]:
    from distributed import Client, LocalCluster
    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        client.run(_warm)
        started = time.perf_counter()
        results = sweep(network, runs, executor=client.get_executor())
        wall = time.perf_counter() - started
    simulated = sum(r["simulated_minutes"] for r in results) * 60
    return simulated / wall, wall, [r["trace_sha256"] for r in results]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--runs", type=int, default=8)
    parser.add_argument("--minutes", type=float, default=1.0)
    parser.add_argument("--scenario", default="flat")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    try:
        import distributed  # noqa: F401
    except ImportError:
        print("bench/sweep.py needs Dask's distributed (pip install 'gaitnet[cluster]')")
        return 2
    network = dante2()
    runs = plan([args.scenario], range(args.runs), args.minutes)
    one, wall_one, hashes_one = throughput(1, runs, network)
    two, wall_two, hashes_two = throughput(2, runs, network)
    same = hashes_one == hashes_two
    ratio = two / one
    if args.json:
        print(json.dumps({"runs": args.runs, "scenario": args.scenario, "minutes": args.minutes,
                          "one_worker_wall_s": round(wall_one, 2), "two_workers_wall_s": round(wall_two, 2),
                          "ratio": round(ratio, 3), "identical": same, "goal": f">= {GOAL}"}))
        return 0 if same else 1
    print(f"{args.runs} runs of {args.scenario}, {args.minutes:g} simulated min each, Dask LocalCluster:")
    print(f"  1 worker : {wall_one:7.1f} s wall, {one:6.1f} simulated s per wall s (anchor)")
    print(f"  2 workers: {wall_two:7.1f} s wall, {two:6.1f} simulated s per wall s")
    print(f"  ratio {ratio:.2f} (goal >= {GOAL}: {'met' if ratio >= GOAL else 'NOT met'}); "
          f"traces {'identical' if same else 'DIFFER'} between the two")
    return 0 if same else 1


if __name__ == "__main__":
    raise SystemExit(main())
