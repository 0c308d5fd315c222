"""``gaitnet cosim``: the compiled network drives the pybullet framewalker."""

from __future__ import annotations

import argparse
import json
import sys

from semantics.errors import SemanticsError

from .exitcodes import FAILS, HOLDS
from .loading import network_from_arguments, require_pybullet


def add_cosim_arguments(p: argparse.ArgumentParser) -> None:
    from verify.cosim import SCENARIOS
    p.add_argument("--scenario", choices=list(SCENARIOS), default="flat",
                   help="; ".join(f"{k}: {v.doc}" for k, v in SCENARIOS.items()))
    p.add_argument("--minutes", type=float, default=5.0, help="simulated minutes (default 5)")
    p.add_argument("--plot", metavar="OUT.png", help="draw foot heights over time (inner frame dotted)")
    p.add_argument("--json", action="store_true", help="print the metrics as JSON")


def run_cosim(args: argparse.Namespace) -> int:
    require_pybullet("cosim")
    from verify.cosim import SCENARIOS, CoSimulation
    if not 0 < args.minutes <= 600:
        raise SemanticsError("--minutes must be between 0 and 600", entry="--minutes", fix="e.g. --minutes 5")
    network = network_from_arguments(args)
    tty = sys.stderr.isatty() and not args.json

    def progress(done: float, total: float) -> None:
        if tty:
            sys.stderr.write(f"\r  {done / 60:5.1f} of {total / 60:.1f} simulated minutes   ")
            sys.stderr.flush()

    result = CoSimulation(network, SCENARIOS[args.scenario]).run(args.minutes * 60, progress)
    if tty:
        sys.stderr.write("\n")
    info = result.as_dict()
    if args.plot:
        from .plots import save_figure
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(11, 4))
        times = [t / 60 for t, _ in result.samples]
        for leg in network.robot.legs:
            inner = leg in list(network.robot.frames.values())[0]
            ax.plot(times, [h[leg] for _, h in result.samples], linestyle=":" if inner else "-", label=f"leg {leg}")
        for t, leg, reaction in result.bumps:
            ax.axvline(t / 60, color="#b71c1c", linewidth=0.8)
            ax.annotate(f"leg {leg} bumps; reflex in {reaction * 1000:.0f} ms", (t / 60, 0.25), fontsize=8,
                        color="#b71c1c", rotation=90, va="top", ha="right")
        ax.set_xlabel("time (min)")
        ax.set_ylabel("foot height above terrain (m)")
        ax.set_title(f"{network.name} on {args.scenario}: feet (inner frame dotted), events marked")
        ax.legend(ncol=8, fontsize=7)
        save_figure(fig, args.plot)
        info["plot"] = args.plot
    if args.json:
        print(json.dumps(info, indent=2))
    else:
        print(f"{network.name} on {args.scenario}: {info['distance_m']} m in {info['simulated_minutes']} min "
              f"({info['speed_m_per_min']} m/min), {info['steps']} steps; roll within ±{info['max_abs_roll_deg']}°, "
              f"pitch within ±{info['max_abs_pitch_deg']}° of the terrain; {info['real_time_factor']}× real time")
        if result.tipped:
            print(f"  {result.tipped}")
        for t, leg, reaction in result.bumps:
            print(f"  leg {leg} bumped at {t:.2f} s: lifted and body paused within {reaction * 1000:.0f} ms")
        for v in result.violations:
            print(f"  violation: {v}")
    return FAILS if result.tipped or result.violations else HOLDS
