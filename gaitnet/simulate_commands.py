"""``gaitnet simulate`` and ``gaitnet replay``: one timed run of the compiled network
against the abstract framewalker, recorded as a trace, and its exact re-execution."""

from __future__ import annotations

import argparse
import json
import sys

from gaitnet.network import printable, write_atomic
from gaitnet.plant import FAULT_KINDS, AbstractFramewalker, FramewalkerParameters, make_plant
from gaitnet.semantics.engine import INTERRUPTED
from gaitnet.semantics.timing import Drawn
from gaitnet.semantics.compile import CompileOptions
from gaitnet.semantics.errors import ReplayMismatch, ScheduleError, SemanticsError
from gaitnet.semantics.policy import POLICIES, make_policy
from gaitnet.semantics.schedule import load_schedule, parse_fault
from gaitnet.semantics.trace import read_trace_file, replay, run_traced
from gaitnet.verify.runtime.budget import stop_check

from gaitnet import __version__
from gaitnet.arguments import EVENTS, SEED, SIM_SECONDS, STEPS, STROKE_STEPS
from gaitnet.exitcodes import CUT_SHORT, FAILS, HOLDS
from gaitnet.loading import add_timing_arguments, network_from_arguments, timing_fields

PER_LEG_FAULTS = ("slip", "bump", "crumble")


def add_simulate_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--seconds", type=SIM_SECONDS, default=600.0, help="simulated time to run (default 600)")
    p.add_argument("--events", type=EVENTS, metavar="N", help="stop after N events")
    p.add_argument("--steps", type=STEPS, metavar="N", help="stop after N completed steps")
    p.add_argument("--seed", type=SEED, help="seed of the shuffle tie-break (implies --policy shuffle)")
    p.add_argument("--policy", choices=POLICIES, help="tie-break among simultaneous events (default fifo)")
    p.add_argument("--links", choices=["atomic", "delayed"], default="atomic",
                   help="atomic: receivers see signals at once; delayed: each link has a latency")
    add_timing_arguments(p, "0.008333", 0.0)
    p.add_argument("--timing-seed", type=SEED, default=0, metavar="N",
                   help="seed of the delays drawn inside interval windows (--latency LO:HI, --jitter)")
    p.add_argument("--fault", action="append", default=[], metavar="KIND@LEG:TIME",
                   help=f"inject a fault (kinds: {', '.join(FAULT_KINDS)}); e.g. slip@5:30, tilt:12")
    p.add_argument("--faults-file", metavar="FILE", help="a YAML list of {kind, leg, time} faults")
    p.add_argument("--stroke-steps", type=STROKE_STEPS, default=None, metavar="N",
                   help="resolution of the abstract stroke: drive motions per step (default: the network's plant "
                        "stroke_steps, 4 unless it says)")
    p.add_argument("-o", "--output", default="simulate.jsonl", metavar="TRACE",
                   help="trace file to write (default simulate.jsonl)")
    p.add_argument("--plot", metavar="OUT.png", help="draw leg heights and behavior activity over time")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.set_defaults(output_files=("output", "plot"))       # checked before the work


def _check_number(value: float | int | None, name: str, minimum: float, fix: str) -> None:
    if value is not None and not (value >= minimum):
        raise ScheduleError(f"{name} must be at least {minimum:g}", entry=name, fix=fix)


def run_simulate(args: argparse.Namespace) -> int:
    _check_number(args.seconds, "--seconds", 0, "give a simulated time in seconds, e.g. --seconds 600")
    _check_number(args.events, "--events", 0, "give a whole number of events")
    _check_number(args.steps, "--steps", 0, "give a whole number of steps")
    network = network_from_arguments(args)
    plant = AbstractFramewalker(network, FramewalkerParameters(stroke_steps=args.stroke_steps))
    legs = network.robot.legs
    schedule = [parse_fault(text, FAULT_KINDS, legs, PER_LEG_FAULTS) for text in args.fault]
    if args.faults_file:
        schedule += load_schedule(args.faults_file, FAULT_KINDS, legs, PER_LEG_FAULTS)
    kinds = tuple(k for k in FAULT_KINDS if any(f.kind == k for f in schedule))
    options = CompileOptions(links=args.links, faults=len(schedule),
                             fault_kinds=kinds or CompileOptions().fault_kinds, **timing_fields(args))
    policy = make_policy(args.policy or ("shuffle" if args.seed is not None else "fifo"), args.seed)
    samples: list[tuple[int, tuple[int, ...]]] = []
    run = run_traced(network, plant, options, policy, schedule,
                     until=round(args.seconds * options.ticks_per_second), max_events=args.events,
                     max_steps=args.steps, tool_version=__version__, delays=Drawn(args.timing_seed),
                     on_event=(lambda e, s: samples.append((e.time, s))) if args.plot else None,
                     stop=stop_check())
    result, tps = run.result, options.ticks_per_second
    seconds = result.time / tps
    summary = {
        "network": network.name, "variant": network.variant, "links": args.links,
        "policy": policy.describe(), "steps_completed": result.steps, "events": result.events,
        "simulated_seconds": seconds, "stopped": INTERRUPTED if run.interrupted else result.reason,
        "seconds_per_step": (round(result.step_period() / tps, 3) if result.step_period() else None),
        "faults_struck": [f.describe() for f in result.faults_struck],
        "faults_pending": [f.describe() for f in result.faults_pending],
        "trace": args.output, "trace_sha256": run.sha256,
    }
    if args.plot:
        from gaitnet.plots import plot_run
        samples.insert(0, (0, run.system.initial))
        first, second = (list(network.robot.frames) + ["", ""])[:2]
        title = f"{network.name}: feet ({first} dotted, {second} solid) and behaviors, {args.links} links"
        plot_run(network, run.system, samples, result.time, args.plot, plant.timings()["lift_height"], title)
        summary["plot"] = args.plot
    write_atomic(args.output, run.text)     # after the plot: a plot that cannot be written leaves no trace either
    status = CUT_SHORT if run.interrupted else HOLDS
    if args.json:
        print(json.dumps(summary, indent=2))
        return status
    name = printable(network.name + (f" ({network.variant})" if network.variant else ""))
    per_step = f" ({summary['seconds_per_step']} s a step)" if summary["seconds_per_step"] else ""
    print(f"{name}, {args.links} links: {seconds:g} s simulated, {result.steps} steps completed{per_step}, "
          f"{result.events} events; stopped: {summary['stopped']}")
    for fault in result.faults_struck:
        print(f"  fault {fault.describe()} struck")
    for fault in result.faults_pending:
        print(f"  fault {fault.describe()} never found a place to strike")
    print(f"  trace {args.output} (sha256 {run.sha256[:16]}); replay with: gaitnet replay {args.output}")
    if args.plot:
        print(f"  plot {args.plot}")
    return status


def run_replay(args: argparse.Namespace) -> int:
    """Re-execute the trace, compare the whole file byte for byte, and confirm its claim."""
    from gaitnet.verify.properties.evidence import confirm
    text, lines = None, None
    try:
        text, lines = read_trace_file(args.trace)
        run = replay(lines, make_plant, __version__, text)
        claim = lines[0].get("claim")
        confirmed = None
        if claim:
            network = run_network(lines)
            policy = lines[0].get("policy", {}).get("name") if isinstance(lines[0].get("policy"), dict) else None
            confirmed = confirm(network, run, claim, set(run.system.facts.steps), policy=policy)
    except ReplayMismatch as err:
        err.with_source(args.trace)
        if args.json:
            print(json.dumps({"trace": args.trace, "matches": False, "error": printable(str(err))}, indent=2))
        print(printable(f"gaitnet replay: {err}"), file=sys.stderr)
        return FAILS
    except SemanticsError as err:
        err.with_source(args.trace)
        raise
    info = {"trace": args.trace, "matches": True, "lines": len(lines), "events": run.result.events,
            "trace_sha256": run.sha256, "claim": claim, "claim_confirmed": confirmed}
    if args.json:
        print(json.dumps(info, indent=2))
    else:
        print(printable(f"{args.trace}: all {len(lines)} lines re-executed identically, byte for byte "
                        f"({run.result.events} events)"))
        if confirmed:
            print(printable(f"  claim confirmed: {confirmed}"))
    return HOLDS


def run_network(lines: list[dict]):
    """The network a (replayed, hence well-formed) trace header holds."""
    from gaitnet.network.document import network_from_document
    return network_from_document(lines[0]["network"]["document"])
