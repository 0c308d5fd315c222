"""``gaitnet cosim``: the compiled network drives the pybullet framewalker."""

from __future__ import annotations

import argparse
import json
import os

from gaitnet.network import printable, write_atomic
from gaitnet.semantics.errors import SemanticsError

from gaitnet.arguments import MINUTES, SEED
from gaitnet.exitcodes import FAILS, HOLDS
from gaitnet.loading import network_from_arguments, require_pybullet
from gaitnet.progress import ProgressBar

CUT_SHORT = 3   # as for check: the run was interrupted, the metrics cover what ran


def add_cosim_arguments(p: argparse.ArgumentParser) -> None:
    from gaitnet.verify.cosim import SCENARIOS
    p.add_argument("--scenario", choices=list(SCENARIOS), default="flat",
                   help="; ".join(f"{k}: {v.doc}" for k, v in SCENARIOS.items()))
    p.add_argument("--minutes", type=MINUTES, default=5.0, help="simulated minutes (default 5)")
    p.add_argument("--seed", type=SEED, default=0,
                   help="what each scenario's seed varies (regress --help lists it): the terrain's seeded "
                        "boulders, roughness and ruts, the placement of its named rocks, the sensor noise (default 0)")
    noise = p.add_mutually_exclusive_group()
    noise.add_argument("--noise", dest="noise", action="store_true", default=None,
                       help="noisy load cells, strain gauges and inclinometer (every scenario has it by default)")
    noise.add_argument("--no-noise", dest="noise", action="store_false",
                       help="exact sensors (a plain slope's seed then changes nothing)")
    p.add_argument("--rock", action="append", default=[], metavar="X,Y,SIZE[,HEIGHT]",
                   help="add a fixed rock to the scenario's terrain: its centre X across and Y along the path "
                        "(m, the robot starts at 0,0 facing +Y), its edge SIZE and, for a pillar or a wall, "
                        "its HEIGHT; repeatable (e.g. --rock=-0.3,1.75,0.9 puts a 0.9 m stone in the inner "
                        "front leg's path; write it with = when X is negative)")
    p.add_argument("--fault", action="append", default=[], metavar="KIND@SECONDS",
                   help="inject an equipment fault: tether@30 cuts the tether 30 s into the walk (the slide "
                        "and tip that follow are monitored); repeatable")
    p.add_argument("--gui", action="store_true", help="watch in pybullet's window (needs a display)")
    p.add_argument("--plot", metavar="OUT.png", help="leg extensions over time as in Figures 4 and 6, events marked")
    p.add_argument("--trace", metavar="OUT.jsonl", help="write the run's samples, events and metrics")
    p.set_defaults(output_files=("plot", "trace"))
    p.add_argument("--json", action="store_true", help="print the metrics as JSON")


def run_cosim(args: argparse.Namespace) -> int:
    require_pybullet("cosim")
    if args.gui and not os.environ.get("DISPLAY"):
        raise SemanticsError("--gui needs a display and none is set (DISPLAY is empty)", entry="--gui",
                             fix="run without --gui and use --plot, or run on a desktop session")
    network = network_from_arguments(args)    # bad input is reported before pybullet prints its banner
    from gaitnet.verify.cosim import SCENARIOS, CoSimulation, parse_fault, parse_rock, trace_text, with_rocks
    faults = tuple(parse_fault(text) for text in args.fault)
    scenario = with_rocks(SCENARIOS[args.scenario], tuple(parse_rock(text) for text in args.rock))
    bar = ProgressBar(f"cosim {args.scenario}", args.minutes, "simulated min", enabled=None if not args.json else False)
    result = CoSimulation(network, scenario, seed=args.seed, gui=args.gui, noise=args.noise,
                          faults=faults).run(
        args.minutes * 60, lambda done, total: bar.update(round(done / 60, 1)))
    bar.close()
    info = result.as_dict()
    if args.plot:
        from gaitnet.plots import plot_cosim, save_figure
        save_figure(plot_cosim(network, result, f"{network.name} on {args.scenario} (seed {args.seed}): "
                                                f"leg extensions, inner frame dotted, events marked"), args.plot)
        info["plot"] = args.plot
    if args.trace:
        write_atomic(args.trace, trace_text(network, result))
        info["trace"] = args.trace
    if args.json:
        print(json.dumps(info, indent=2))
    else:
        period = f", {info['step_period_s']} s a step" if info["step_period_s"] else ""
        print(f"{printable(network.name)} on {args.scenario}: {info['distance_m']} m in {info['simulated_minutes']} min "
              f"({info['speed_m_per_min']} m/min), {info['steps']} steps{period}; |roll| ≤ "
              f"{info['max_abs_roll_deg']}°, |pitch to terrain| ≤ {info['max_abs_pitch_deg']}°; "
              f"{info['real_time_factor']}× real time")
        truth = info["truth"]
        if result.tipped:
            print(f"  {result.tipped}")
        elif truth.get("tip_warning") is not None:
            print(f"  {truth['tip_warning']}; the robot did not tip (margin down to {truth['tip_margin_min_m']} m)")
        for band in truth["posture_bands"]:
            if band["total_s"]:
                print(f"  {band['band']}: {band['total_s']} s, the longest {band['longest_s']} s "
                      f"({band['sustained_s']} s in excursions over {band['transient_s']:g} s)")
        if result.stalled:
            print(f"  {result.stalled}")
        for b in info["bumps"]:
            answer = (f"body stopped {b['reaction_s'] * 1000:.0f} ms after the first contact" if b["answered"]
                      else "the body never stopped during the contact")
            answer += (f", foot over the obstacle's top after {b['clear_s']:.2f} s" if b.get("clear_s") is not None
                       else ", the foot never rose over the obstacle's top")
            print(f"  leg {b['leg']} met terrain at {b['t']:.2f} s while its frame moved: {answer} "
                  f"({b['taps']} contact{'s' if b['taps'] > 1 else ''}, {b['contact_s']} s)")
        for v in result.violations:
            print(f"  violation (controller's monitor): {v}")
        for v in result.truth_violations:
            print(f"  violation (physics): {v}")
        for d in result.disagreements:
            print(f"  finding: {d}")
        for f in result.findings:
            print(f"  finding (physics{'' if f.fails else ', reported, does not fail the run'}): {f}")
        for key in ("plot", "trace"):
            if key in info:
                print(f"  {key} written to {info[key]}")
    if result.interrupted:
        print(f"interrupted after {info['simulated_minutes']} simulated minutes; the metrics cover that part"
              + (" and the plot/trace were written" if args.plot or args.trace else ""))
        return CUT_SHORT
    return FAILS if result.failed else HOLDS
