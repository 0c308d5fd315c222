"""Co-simulation speed: the absolute real-time factor, and what the controller costs over the
physics of the very same walk.

For each scenario and physics rate, in one process:

1. the co-simulation walks (sensing, the compiled network, actuation and the
   ground-truth monitors at 120 Hz), recording everything it sends to the world;
2. the anchor: a fresh world, built the same way, is stepped open-loop through
   that recording (the same motor commands and tether forces at the same
   steps, nothing sensed, nothing decided). pybullet is deterministic, so it
   walks the same walk, which is checked: both end with the body in the same place.

Prints both real-time factors, their ratio, and the wall-time shares of the
physics, the controller (sensing, deciding, actuating) and the monitors.
Targets (the project's): at least 100× real time;
controller and sensing at most 10 % of the wall time.
Usage: python bench/cosim.py [--scenario NAME ...] [--minutes M] [--hz 120 240]
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from gaitnet.network import dante2  # noqa: E402
from gaitnet.plant.physical import PhysicalFramewalker, replay_open_loop  # noqa: E402
from gaitnet.verify.cosim import SCENARIOS, CoSimulation  # noqa: E402


def measure(scenario: str, seconds: float, hz: int) -> dict:
    """One scenario at one physics rate: the co-simulation and the open-loop replay of its walk."""
    cosim = CoSimulation(dante2(), SCENARIOS[scenario], physics_hz=hz)
    cosim.world.tape = []
    world_args = dict(terrain=cosim.world.terrain, robot=cosim.robot, physics_hz=hz,
                      start_roll_deg=cosim.world_start_roll)
    result = cosim.run(seconds)
    tape, first, end = cosim.world.tape, cosim.first_run_step, cosim.end_body
    walk_steps = len(tape) - first
    anchor_world = PhysicalFramewalker(**world_args)
    anchor_wall = replay_open_loop(anchor_world, tape, timed_from=first)
    same = math.dist(anchor_world.body_midpoint(), end)
    anchor_world.close()
    anchor = walk_steps / hz / max(anchor_wall, 1e-9)
    shares = result.wall_shares
    return {"scenario": scenario, "hz": hz, "open_loop_rtf": round(anchor, 1),
            "cosim_rtf": round(result.real_time_factor, 1), "ratio": round(result.real_time_factor / anchor, 3),
            "physics_share": round(shares["physics"], 3), "controller_share": round(shares["controller"], 3),
            "monitor_share": round(shares["monitors"], 3), "speed_m_per_min": round(result.speed_m_per_min, 3),
            "replay_end_mm": round(1000 * same, 2), "goal": ">= 0.9 of the open-loop replay"}


def words(row: dict) -> str:
    return (f"  {row['scenario']}, physics {row['hz']} Hz: open-loop replay of the same walk {row['open_loop_rtf']:6.1f}x "
            f"real time (anchor); co-simulation {row['cosim_rtf']:6.1f}x (target >= 100x); ratio "
            f"{row['ratio']:.2f} (goal >= 0.9)\n"
            f"    wall time: physics {100 * row['physics_share']:.0f}%, controller and sensing "
            f"{100 * row['controller_share']:.0f}%, ground-truth monitors {100 * row['monitor_share']:.0f}% (the two "
            f"together: target <= 10%); {row['speed_m_per_min']:.3f} m/min; the replay ends "
            f"{row['replay_end_mm']:.2f} mm from the walk's end")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--scenario", choices=list(SCENARIOS), nargs="+", default=["flat", "slag-heap"])
    parser.add_argument("--minutes", type=float, default=2.0)
    parser.add_argument("--hz", type=int, nargs="+", default=[120], help="physics rates to measure")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    if not args.json:
        print(f"{args.minutes:g} simulated minutes a run, sensing and control at 120 Hz")
    rows = []
    for scenario in args.scenario:
        for hz in args.hz:
            rows.append(measure(scenario, args.minutes * 60, hz))
            if not args.json:
                print(words(rows[-1]), flush=True)
    if args.json:
        print(json.dumps(rows, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
