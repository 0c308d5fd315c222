"""Co-simulation speed: real-time factor, and the controller's cost over bare pybullet.

Runs the same scene in one process, at each physics rate: bare pybullet stepping
of the robot standing on the scenario's terrain (the anchor), then the
co-simulation where the compiled network senses, decides and actuates at
120 Hz. Prints both real-time factors, their ratio and the overhead, and where
the co-simulation's wall time goes. Targets (DESIGN.md §8): at least 100× real
time; overhead at most 10 %.
Usage: python bench/cosim.py [--scenario NAME] [--minutes M] [--hz 120 240]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from network import dante2  # noqa: E402
from verify.cosim import SCENARIOS, CoSimulation  # noqa: E402


def bare(scenario: str, seconds: float, hz: int) -> float:
    """Real-time factor of stepping the same world with nothing but its tether: the robot put down
    on eight loaded feet exactly as the co-simulation does it, then left standing."""
    cosim = CoSimulation(dante2(), SCENARIOS[scenario], physics_hz=hz)
    world = cosim.world
    world.drive(0.0, world.sense().stroke)
    world.update_tether(world.sense().pitch_deg)
    cosim.stand(world)
    start = time.perf_counter()
    for _ in range(int(seconds * hz)):
        world.step()
    factor = seconds / (time.perf_counter() - start)
    world.close()
    return factor


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--scenario", choices=list(SCENARIOS), default="flat")
    parser.add_argument("--minutes", type=float, default=2.0)
    parser.add_argument("--hz", type=int, nargs="+", default=[120, 240], help="physics rates to measure")
    args = parser.parse_args()
    seconds = args.minutes * 60
    print(f"{args.scenario}, {args.minutes:g} simulated minutes, sensing and control at 120 Hz")
    for hz in args.hz:
        anchor = bare(args.scenario, seconds, hz)
        result = CoSimulation(dante2(), SCENARIOS[args.scenario], physics_hz=hz).run(seconds)
        overhead = anchor / result.real_time_factor - 1
        share = result.controller_seconds / max(1e-9, result.controller_seconds + result.physics_seconds)
        print(f"  physics {hz} Hz: bare pybullet {anchor:6.1f}x real time (anchor); co-simulation "
              f"{result.real_time_factor:6.1f}x (target >= 100x); ratio {result.real_time_factor / anchor:.2f}; "
              f"overhead {100 * overhead:.0f}% (target <= 10%); controller and sensing {100 * share:.0f}% of the "
              f"wall time; {result.speed_m_per_min:.3f} m/min")
    return 0


if __name__ == "__main__":
    sys.exit(main())
