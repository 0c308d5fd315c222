"""``gaitnet sweep``: many co-simulation runs (scenarios × seeds) in parallel processes."""

from __future__ import annotations

import argparse
import json
import time

from gaitnet.semantics.errors import SemanticsError

from gaitnet.arguments import JOBS, MINUTES, SEEDS
from gaitnet.exitcodes import CUT_SHORT, FAILS, HOLDS
from gaitnet.loading import network_from_arguments, require_pybullet
from gaitnet.progress import ProgressBar


def add_sweep_arguments(p: argparse.ArgumentParser) -> None:
    from gaitnet.verify.cosim.scenarios import SCENARIOS
    p.add_argument("--scenario", action="append", default=[], choices=list(SCENARIOS),
                   help="a scenario to sweep (repeatable; default slag-heap)")
    p.add_argument("--seeds", type=SEEDS, default=4, help="seeds 0..N-1 per scenario (default 4)")
    p.add_argument("--minutes", type=MINUTES, default=3.0, help="simulated minutes per run (default 3)")
    p.add_argument("--jobs", type=JOBS, default=0, help="parallel processes (default: one per core)")
    p.add_argument("--scheduler", metavar="ADDRESS",
                   help="submit the runs to a running Dask scheduler (e.g. tcp://10.0.0.5:8786) instead of "
                        "local processes; the workers need gaitnet and pybullet installed")
    p.add_argument("--json", action="store_true", help="print every run's metrics as JSON")


def run_sweep(args: argparse.Namespace) -> int:
    require_pybullet("sweep")
    from gaitnet.verify.cosim.sweep import SweepInterrupted, plan, sweep
    if not 1 <= args.seeds <= 1000 or not 0 < args.minutes <= 600:
        raise SemanticsError("--seeds must be 1..1000 and --minutes 0..600", entry="--seeds/--minutes",
                             fix="e.g. --seeds 8 --minutes 3")
    network = network_from_arguments(args)
    runs = plan(args.scenario or ["slag-heap"], range(args.seeds), args.minutes)
    client = _dask_client(args.scheduler) if args.scheduler else None
    bar = ProgressBar("sweep", len(runs), "runs", enabled=None if not args.json else False)
    interrupted = False
    started = time.perf_counter()
    try:
        results = sweep(network, runs, workers=args.jobs or None, progress=lambda done, total: bar.update(done),
                        executor=client.get_executor() if client is not None else None)
    except SweepInterrupted as stop:
        results, interrupted = stop.results, True
    finally:
        if client is not None:
            client.close()
    bar.close()
    wall = time.perf_counter() - started
    simulated = sum(r["simulated_minutes"] for r in results) * 60
    failed = [r for r in results if r["tipped"] or r.get("stalled") or r["violations"] or r.get("truth_violations")
              or any(f["fails"] for f in r.get("findings", []))]
    if args.json:
        print(json.dumps({"runs": results, "failed": len(failed), "interrupted": interrupted,
                          "wall_seconds": round(wall, 2), "real_time_factor": round(simulated / max(wall, 1e-9), 1)},
                         indent=2))
    else:
        print(f"{'scenario':<18} {'seed':>4} {'m/min':>6} {'steps':>5} {'roll°':>6} {'pitch°':>6} {'wall s':>7} "
              f"{'×real':>6}  result")
        for r in results:
            problems = (r["violations"] + r.get("truth_violations", [])
                        + [f"{f['kind']} at {f['t']} s" for f in r.get("findings", []) if f["fails"]])
            verdict = r["tipped"] or r.get("stalled") or ("; ".join(problems) if problems else "ok")
            print(f"{r['scenario']:<18} {r['seed']:>4} {r['speed_m_per_min']:>6} {r['steps']:>5} "
                  f"{r['max_abs_roll_deg']:>6} {r['max_abs_pitch_deg']:>6} {r['wall_seconds']:>7} "
                  f"{r['real_time_factor']:>6}  {verdict}")
        speeds = [r["speed_m_per_min"] for r in results]
        if speeds:
            print(f"{len(results)} runs: speed {min(speeds)}–{max(speeds)} m/min, {len(failed)} tipped or violated; "
                  f"{simulated / 60:.1f} simulated minutes in {wall:.1f} s of wall time "
                  f"({simulated / max(wall, 1e-9):.1f}× real time over all workers)")
    if interrupted:
        print(f"interrupted: the {len(results)} of {len(runs)} runs above finished")
        return CUT_SHORT
    return FAILS if failed else HOLDS


def _dask_client(address: str):
    """A client of the Dask scheduler at ``address``; bad input (exit 2) when it is not there."""
    try:
        from distributed import Client
    except ImportError:
        raise SemanticsError("--scheduler needs Dask's distributed package, which is not installed",
                             entry="--scheduler", fix="pip install 'gaitnet[cluster]' (or: pip install distributed)")
    try:
        return Client(address, timeout=10)
    except (OSError, TimeoutError, ValueError) as error:
        raise SemanticsError(f"no Dask scheduler answered at {address}: {error}", entry="--scheduler",
                             fix="start one (dask scheduler; dask worker ADDRESS) or drop --scheduler to use "
                                 "local processes")
