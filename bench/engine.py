"""Engine throughput on Dante II, against SimPy on the same workload, in one run.

The gaitnet side runs the compiled Dante II network against the abstract
framewalker for many simulated hours (fine stroke resolution, a slip and a bump
every few steps), without writing a trace, and counts fired events per second.

The SimPy side gets the same workload: one process per gaitnet process, each
firing at exactly the instants gaitnet fired it, and after each firing waking
every process that reads a variable the firing changed (the same signal
traffic gaitnet's dependency tracking generates). SimPy does no guard
evaluation at all, so it is given the easier job.

Prints both rates and the ratio (target: at least 1.0, i.e. at least SimPy).
Usage: python bench/engine.py [--hours H] [--repeat N] [--json]
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from collections import defaultdict
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from gaitnet.network import dante2  # noqa: E402
from gaitnet.plant import AbstractFramewalker, FramewalkerParameters  # noqa: E402
from gaitnet.semantics.compile import CompileOptions, compile_network  # noqa: E402
from gaitnet.semantics.engine import Engine  # noqa: E402
from gaitnet.semantics.schedule import ScheduledFault  # noqa: E402


def workload(hours: float):
    net = dante2()
    plant = AbstractFramewalker(net, FramewalkerParameters(stroke_steps=16))
    seconds = hours * 3600
    faults = []
    t = 30.0
    while t < seconds:
        faults.append(ScheduledFault(t, "slip", 4 + int(t) % 4))
        faults.append(ScheduledFault(t + 40.0, "bump", int(t) % 4))
        t += 300.0
    ts = compile_network(net, plant, CompileOptions(faults=len(faults), fault_kinds=("slip", "bump")))
    return net, ts, faults, round(seconds * ts.ticks_per_second)


def run_gaitnet(net, ts, faults, until, log=None):
    on_event = (lambda e, s: log.append(e)) if log is not None else None
    engine = Engine(ts, None, faults, on_event, list(ts.facts.steps))
    start = time.perf_counter()
    result = engine.run(until=until)
    return result.events, time.perf_counter() - start, result.steps


def run_simpy(ts, log):
    import simpy

    owners = sorted({c.owner for c in ts.commands})
    plan = defaultdict(list)
    for event in log:
        command = ts.commands[event.command]
        woken = sorted({ts.commands[r].owner for i, _ in event.changes for r in ts.readers[i]})
        plan[command.owner].append((event.time, woken))
    env = simpy.Environment()
    wake = {o: env.event() for o in owners}
    fired = [0]

    def actor(owner):
        for when, woken in plan[owner]:
            yield env.timeout(when - env.now)
            fired[0] += 1
            for other in woken:
                ev, wake[other] = wake[other], env.event()
                ev.succeed()

    def listener(owner):
        while True:
            yield wake[owner]

    for owner in owners:
        env.process(actor(owner))
        env.process(listener(owner))
    start = time.perf_counter()
    env.run(until=log[-1].time + 1)
    return fired[0], time.perf_counter() - start


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--hours", type=float, default=60.0, help="simulated hours (default 60)")
    parser.add_argument("--repeat", type=int, default=3, help="runs of each side; the median is reported")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    try:
        import simpy  # noqa: F401
    except ImportError:
        print("bench/engine.py needs SimPy for its anchor: pip install simpy", file=sys.stderr)
        return 2
    net, ts, faults, until = workload(args.hours)
    log: list = []
    events, _, steps = run_gaitnet(net, ts, faults, until, log)
    ours, theirs = [], []
    for _ in range(args.repeat):
        n, dt, _ = run_gaitnet(net, ts, faults, until)
        ours.append(n / dt)
        m, dt2 = run_simpy(ts, log)
        assert m == n == events
        theirs.append(m / dt2)
    rate, anchor = statistics.median(ours), statistics.median(theirs)
    out = {"workload": f"Dante II, {args.hours:g} simulated hours, {steps} steps, {len(faults)} faults",
           "events": events, "gaitnet_events_per_s": round(rate), "simpy_events_per_s": round(anchor),
           "ratio": round(rate / anchor, 3), "target": ">= 1.0"}
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        print(f"{out['workload']}: {events} events")
        print(f"  gaitnet engine  {rate:12,.0f} events/s")
        print(f"  SimPy (anchor)  {anchor:12,.0f} events/s")
        print(f"  ratio {rate / anchor:.2f} (target >= 1.0: at least SimPy)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
