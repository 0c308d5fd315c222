"""``gaitnet regress``: run the co-simulation scenarios and compare them with their goldens."""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

from gaitnet.network import printable, write_atomic
from gaitnet.network.atomic import check_writable
from gaitnet.semantics.errors import SemanticsError

from gaitnet.arguments import JOBS
from gaitnet.exitcodes import CUT_SHORT, FAILS, HOLDS
from gaitnet.loading import network_from_arguments, require_pybullet
from gaitnet.progress import ProgressBar


def add_regress_arguments(p: argparse.ArgumentParser) -> None:
    from gaitnet.verify.cosim.scenarios import SCENARIOS
    p.add_argument("--scenario", action="append", default=[], choices=list(SCENARIOS),
                   help="a scenario to run (repeatable; default all)")
    p.add_argument("--jobs", type=JOBS, default=0, help="parallel processes (default: one per core)")
    p.add_argument("--update-golden", action="store_true",
                   help="store this run's metrics as the goldens; a golden that changes needs --reason")
    p.add_argument("--reason", metavar="TEXT",
                   help="with --update-golden: why the goldens change (which fix), kept in each changed "
                        "golden's record with the metrics that moved")
    p.add_argument("--goldens", metavar="FILE",
                   help="the goldens file to compare with (and, with --update-golden, to write); default: "
                        "Dante II's, kept with gaitnet. Give your own network a file of its own: "
                        "regress mine.yaml --goldens mine-goldens.json --update-golden --reason 'first run'")
    p.add_argument("--json", action="store_true", help="print the comparison as JSON")


def run_regress(args: argparse.Namespace) -> int:
    require_pybullet("regress")
    from gaitnet.verify.cosim.regression import GOLDEN_PATH, VOLATILE, compare, load_goldens, remade, runs
    from gaitnet.verify.cosim.sweep import SweepInterrupted, SweepRun, sweep
    if args.reason is not None and not args.update_golden:
        raise SemanticsError("--reason explains an --update-golden", entry="--reason",
                             fix="add --update-golden, or drop --reason")
    network = network_from_arguments(args)
    where = Path(args.goldens) if args.goldens else GOLDEN_PATH
    if args.update_golden:
        check_writable(str(where))           # before minutes of physics, with the path as given
    elif args.goldens and not where.is_file():
        raise SemanticsError(f"{args.goldens}: no such goldens file", entry="--goldens",
                             fix="give an existing file, or make one with --update-golden")
    try:
        goldens = load_goldens(where)
    except (ValueError, UnicodeDecodeError) as err:
        raise SemanticsError(f"{printable(str(where))}: not a goldens file ({printable(str(err))})", entry="--goldens",
                             fix="give a file gaitnet regress --update-golden wrote") from None
    if not isinstance(goldens, dict) or not all(isinstance(v, dict) for v in goldens.values()):
        raise SemanticsError(f"{printable(str(where))}: not a goldens file (a JSON object of scenarios expected)",
                             entry="--goldens", fix="give a file gaitnet regress --update-golden wrote")
    minutes = runs()
    names = args.scenario or list(minutes)
    plan = [SweepRun(name, 0, minutes[name]) for name in names]
    bar = ProgressBar("regress", len(plan), "scenarios", enabled=None if not args.json else False)
    results, drifts, interrupted = {}, [], False
    started = time.perf_counter()
    try:
        finished = sweep(network, plan, workers=args.jobs or None, progress=lambda done, total: bar.update(done))
    except SweepInterrupted as stop:
        finished, interrupted = stop.results, True
    bar.close()
    wall = time.perf_counter() - started
    timing = {}
    for run, info in zip(plan, finished):
        timing[run.scenario] = {"wall_seconds": info.get("wall_seconds"), "real_time_factor": info.get("real_time_factor")}
        for key in VOLATILE:
            info.pop(key, None)
        results[run.scenario] = info
    simulated = sum(info["simulated_minutes"] for info in results.values()) * 60
    for name, info in results.items():
        if not args.update_golden:
            if name not in goldens:
                drifts.append(f"{name}: no golden stored (run gaitnet regress --update-golden"
                              + (f" --goldens {printable(args.goldens)})" if args.goldens else ")"))
            else:
                drifts += compare(name, info, goldens[name])
    if interrupted and args.update_golden:
        print(f"interrupted: {len(results)} of {len(plan)} scenarios finished; no golden was stored")
        return CUT_SHORT
    if args.update_golden:
        changed = remade(goldens, results, args.reason)
        write_atomic(where, json.dumps(goldens, indent=2, sort_keys=True) + "\n")
        print(f"goldens updated in {printable(str(where))}: {len(changed)} changed"
              + (f" ({', '.join(changed)}), because: {printable(args.reason)}" if changed else ""))
        return HOLDS
    if args.json:
        print(json.dumps({"scenarios": results, "drifts": drifts, "passed": not drifts and not interrupted,
                          "interrupted": interrupted, "timing": timing, "wall_seconds": round(wall, 2),
                          "real_time_factor": round(simulated / max(wall, 1e-9), 1)}, indent=2))
    else:
        print(f"{'scenario':<18} {'m/min':>6} {'steps':>5} {'s/step':>6} {'roll°':>6} {'pitch°':>6} {'bump s':>7} "
              f"{'wall s':>7} {'×real':>6}  result")
        for name, info in results.items():
            bad = [d for d in drifts if d.startswith(name + ":")]
            bump, period = info["bump_reaction_s_max"], info["step_period_s"]
            t = timing[name]
            print(f"{name:<18} {info['speed_m_per_min']:>6} {info['steps']:>5} {period if period else '-':>6} "
                  f"{info['max_abs_roll_deg']:>6} {info['max_abs_pitch_deg']:>6} {bump if bump is not None else '-':>7} "
                  f"{t['wall_seconds']:>7} {t['real_time_factor']:>6}  {'REGRESSED' if bad else 'ok'}")
        print(f"{len(results)} scenarios, {simulated / 60:.1f} simulated minutes in {wall:.1f} s of wall time "
              f"({simulated / max(wall, 1e-9):.1f}× real time over all workers)")
        for d in drifts:
            print(f"  {d}")
    if interrupted:
        print(f"interrupted: the {len(results)} of {len(plan)} scenarios above finished and were compared")
        return CUT_SHORT
    return FAILS if drifts else HOLDS
