"""Fuzzing throughput: schedules per second over a full Dante II step cycle.

Each schedule is drawn by hypothesis (tie-breaks, up to two faults, reaction
delays), run by the engine over one step cycle (75 simulated seconds) with
frame-safety, leg-exclusion and static-stability monitored after every event.
The anchor is the bare engine on the same workload (the FIFO schedule, no
hypothesis), measured in the same run: the ratio says what hypothesis and the
monitors cost. Target: at least 500 schedules per second.
Usage: python bench/fuzz.py [--seconds S] [--json]
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from gaitnet.network import dante2  # noqa: E402
from gaitnet.plant import AbstractFramewalker  # noqa: E402
from gaitnet.semantics.compile import CompileOptions, compile_network  # noqa: E402
from gaitnet.semantics.engine import Engine  # noqa: E402
from gaitnet.verify.fuzz.campaign import FuzzTarget, campaign  # noqa: E402
from gaitnet.verify.properties.library import library_property  # noqa: E402


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--seconds", type=float, default=20.0)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    net = dante2()
    options = CompileOptions(faults=2)
    ts = compile_network(net, AbstractFramewalker(net), options)
    props = [library_property(n, net, ts) for n in ("frame-safety", "leg-exclusion", "static-stability")]
    target = FuzzTarget(net, AbstractFramewalker(net), options, props, 75.0)
    report = campaign(target, seconds=args.seconds, seed=0)
    start, runs = time.perf_counter(), 0
    while time.perf_counter() - start < min(args.seconds, 5.0):
        Engine(ts).run(until=target.until)
        runs += 1
    bare = runs / (time.perf_counter() - start)
    out = {"schedules": report.runs, "schedules_per_second": round(report.rate),
           "bare_engine_runs_per_second": round(bare), "ratio_to_bare_engine": round(report.rate / bare, 3),
           "distinct_states": len(report.visited), "violations": report.violated, "target": ">= 500 schedules/s"}
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        print(f"fuzzing, one Dante II step cycle per schedule: {report.rate:,.0f} schedules/s "
              f"({report.runs:,} in {report.seconds:.1f} s; target >= 500/s)")
        print(f"  bare engine, same cycle, FIFO: {bare:,.0f} runs/s; ratio {report.rate / bare:.2f}")
        print(f"  distinct states visited: {len(report.visited):,}; violations: {report.violated or 'none'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
