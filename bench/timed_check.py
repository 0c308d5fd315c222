"""The whole timed check of the delayed-link model, as a user runs it, timed end to end.

Runs ``gaitnet check --timed --links delayed --faults N --json`` (every default
property and bound) and prints its wall time, each search the checker ran (what,
for which bound, zones, seconds, how it ended) and the verdicts and bounds. The
goal for fault budget 2 is 60 s on a two-core machine. Its anchor, tck-reach,
does not finish this model (docs/timed.md, "Cross-checks"), so the figure is
the time itself; ``bench/timed.py`` gives the ratio to tck-reach where it finishes.
Usage: python bench/timed_check.py [--faults N] [--json]
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from pathlib import Path

GOAL_S = {2: 60.0}      # fault budget -> wall-time goal (s)


def measure(faults: int) -> dict:
    command = [sys.executable, "-m", "gaitnet", "check", "--timed", "--links", "delayed",
               "--faults", str(faults), "--json"]
    start = time.perf_counter()
    done = subprocess.run(command, capture_output=True, text=True, cwd=Path(__file__).resolve().parents[1])
    wall = time.perf_counter() - start
    if done.returncode not in (0, 1):
        raise RuntimeError(f"gaitnet check exited {done.returncode}: {done.stderr.strip()[-300:]}")
    report = json.loads(done.stdout)
    return {"faults": faults, "wall_seconds": round(wall, 1), "goal_seconds": GOAL_S.get(faults),
            "complete": report["complete"],
            "searches": [{k: s.get(k) for k in ("search", "for", "zones", "seconds", "stopped")}
                         for s in report["searches"]],
            "cpu_seconds_in_searches": round(sum(s["seconds"] for s in report["searches"]), 1),
            "verdicts": {r["name"]: r["verdict"] for r in report["properties"]},
            "bounds_ticks": {r["name"]: r.get("value_ticks") for r in report["sup"]}}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--faults", type=int, default=2)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    try:
        row = measure(args.faults)
    except RuntimeError as err:
        print(f"bench/timed_check.py: {err}", file=sys.stderr)
        return 1
    if args.json:
        print(json.dumps(row, indent=2))
        return 0
    goal = row["goal_seconds"]
    print(f"gaitnet check --timed --links delayed --faults {args.faults}: {row['wall_seconds']} s wall"
          + (f" (goal <= {goal:g} s: {'met' if row['wall_seconds'] <= goal else 'NOT met'})" if goal else "")
          + f", {row['cpu_seconds_in_searches']} s in its searches")
    for s in row["searches"]:
        print(f"  {s['for']:<28} {s['search'][:70]:<70} {s['zones']:>10,} zones {s['seconds']:>7.1f} s  {s['stopped']}")
    print("  verdicts:", ", ".join(f"{k} {v}" for k, v in row["verdicts"].items()))
    print("  bounds (ticks):", ", ".join(f"{k} {v}" for k, v in row["bounds_ticks"].items()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
