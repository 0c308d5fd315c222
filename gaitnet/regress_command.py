"""``gaitnet regress``: run the co-simulation scenarios and compare them with their goldens."""

from __future__ import annotations

import argparse
import json
import sys

from network import write_atomic

from .exitcodes import FAILS, HOLDS
from .loading import network_from_arguments, require_pybullet


def add_regress_arguments(p: argparse.ArgumentParser) -> None:
    from verify.regression import RUNS
    p.add_argument("--scenario", action="append", default=[], choices=list(RUNS),
                   help="a scenario to run (repeatable; default all)")
    p.add_argument("--update-golden", action="store_true", help="store this run's metrics as the goldens")
    p.add_argument("--json", action="store_true", help="print the comparison as JSON")


def run_regress(args: argparse.Namespace) -> int:
    require_pybullet("regress")
    from verify.cosim import SCENARIOS, CoSimulation
    from verify.regression import GOLDEN_PATH, RUNS, compare, load_goldens
    network = network_from_arguments(args)
    goldens = load_goldens()
    names = args.scenario or list(RUNS)
    results, drifts = {}, []
    for name in names:
        if sys.stderr.isatty() and not args.json:
            sys.stderr.write(f"  {name}: {RUNS[name]:g} simulated minutes\n")
        info = CoSimulation(network, SCENARIOS[name]).run(RUNS[name] * 60).as_dict()
        info.pop("real_time_factor")
        results[name] = info
        if not args.update_golden:
            if name not in goldens:
                drifts.append(f"{name}: no golden stored (run gaitnet regress --update-golden)")
            else:
                drifts += compare(name, info, goldens[name])
    if args.update_golden:
        goldens.update(results)
        write_atomic(GOLDEN_PATH, json.dumps(goldens, indent=2, sort_keys=True) + "\n")
        print(f"goldens updated in {GOLDEN_PATH}")
        return HOLDS
    if args.json:
        print(json.dumps({"scenarios": results, "drifts": drifts, "passed": not drifts}, indent=2))
    else:
        print(f"{'scenario':<10} {'m/min':>7} {'steps':>5} {'roll°':>6} {'pitch°':>6} {'bump s':>7}  result")
        for name, info in results.items():
            bad = [d for d in drifts if d.startswith(name + ":")]
            bump = info["bump_reaction_s_max"]
            print(f"{name:<10} {info['speed_m_per_min']:>7} {info['steps']:>5} {info['max_abs_roll_deg']:>6} "
                  f"{info['max_abs_pitch_deg']:>6} {bump if bump is not None else '-':>7}  "
                  f"{'REGRESSED' if bad else 'ok'}")
        for d in drifts:
            print(f"  {d}")
    return FAILS if drifts else HOLDS
