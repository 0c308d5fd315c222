"""Co-simulation speed: real-time factor, and the controller's cost over bare pybullet.

Runs the same scene twice in one process: bare pybullet stepping of the robot
standing on the same terrain (the anchor), and the co-simulation where the
compiled network senses, decides and actuates at 120 Hz. Prints both
real-time factors and the overhead. Targets (DESIGN.md §8): at least 100×
real time; overhead at most 10 %.
Usage: python bench/cosim.py [--scenario flat|slope] [--minutes M]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from network import dante2  # noqa: E402
from plant.physical import PHYSICS_HZ, PhysicalFramewalker  # noqa: E402
from verify.cosim import SCENARIOS, CoSimulation  # noqa: E402


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--scenario", choices=list(SCENARIOS), default="flat")
    parser.add_argument("--minutes", type=float, default=2.0)
    args = parser.parse_args()
    seconds = args.minutes * 60
    world = PhysicalFramewalker(SCENARIOS[args.scenario].terrain)
    for leg in range(8):
        world.hold_leg(leg)
    world.drive(0.0, world.sense().stroke)
    steps = int(seconds * PHYSICS_HZ)
    start = time.perf_counter()
    for _ in range(steps):
        world.step()
    bare = seconds / (time.perf_counter() - start)
    world.close()
    result = CoSimulation(dante2(), SCENARIOS[args.scenario]).run(seconds)
    overhead = bare / result.real_time_factor - 1
    print(f"{args.scenario}, {args.minutes:g} simulated minutes at {PHYSICS_HZ} Hz physics:")
    print(f"  bare pybullet stepping  {bare:7.1f}x real time (anchor)")
    print(f"  co-simulation           {result.real_time_factor:7.1f}x real time (target >= 100x)")
    print(f"  controller and sensing overhead {100 * overhead:.0f}% (target <= 10%)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
