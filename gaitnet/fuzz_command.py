"""``gaitnet fuzz``: hypothesis campaigns over tie-breaks, faults and reaction delays."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from gaitnet.network import printable, slug, write_atomic
from gaitnet.plant import AbstractFramewalker
from gaitnet.semantics.compile import CompileOptions
from gaitnet.semantics.errors import SemanticsError

DEFAULT_SECONDS = 60.0        # a campaign given neither --seconds nor --examples
from gaitnet.verify.front_door import reachable_states
from gaitnet.verify.fuzz.campaign import PROFILES, FuzzTarget, campaign
from gaitnet.verify.properties.library import DEFAULT

from gaitnet import __version__
from gaitnet.progress import ProgressBar
from gaitnet.arguments import COUNT, FAULT_BUDGET, HORIZON, SEED, TIMEOUT
from gaitnet.exitcodes import CUT_SHORT, FAILS, HOLDS
from gaitnet.loading import fault_kinds_from, network_from_arguments

FUZZABLE = tuple(n for n in DEFAULT if n != "walk-liveness")


def add_fuzz_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--property", action="append", default=[], metavar="NAME",
                   help=f"a property to monitor (repeatable): {', '.join(FUZZABLE)}, or a name from the "
                        "file's properties: section (default: all of these and all of the file's)")
    p.add_argument("--all", action="store_true", help="monitor every property above (the default)")
    p.add_argument("--examples", type=COUNT, metavar="N", help="stop after N schedules (or --seconds, if given, first)")
    p.add_argument("--seconds", type=TIMEOUT, metavar="T",
                   help="stop after T seconds (default 60 without --examples); bounds the whole campaign")
    p.add_argument("--profile", choices=list(PROFILES), default="dev",
                   help="dev: random batches; ci: derandomized, reproducible; nightly: larger batches")
    p.add_argument("--seed", type=SEED, default=0, help="seed of the campaign (default 0)")
    p.add_argument("--save", metavar="DIR", default="fuzz-findings", help="where a failing run's trace goes")
    p.set_defaults(output_folders=("save",))
    p.add_argument("--faults", type=FAULT_BUDGET, default=2, metavar="N", help="at most N faults per schedule (default 2)")
    p.add_argument("--fault-kinds", default="slip,bump,crumble", metavar="K,K", help="fault kinds to draw from")
    p.add_argument("--horizon", type=HORIZON, default=150.0, metavar="S",
                   help="simulated seconds per schedule (default 150: two steps)")
    p.add_argument("--links", choices=["atomic", "delayed"], default="atomic", help="link mode")
    p.add_argument("--slow-reactions", action="store_true",
                   help="also delay zero-delay reactions (explores timing outside the model; see docs/fuzzing.md)")
    p.add_argument("--no-coverage", action="store_true", help="skip counting the reachable states for the share")
    p.add_argument("--json", action="store_true", help="print the result as JSON")


def run_fuzz(args: argparse.Namespace) -> int:
    network = network_from_arguments(args)
    kinds = _checked_kinds(args)
    names, target = _target(args, network, kinds)
    report = _campaign(args, target, kinds)
    reachable = None
    if not args.no_coverage and args.links == "atomic":
        seconds = campaign_seconds(args)
        reachable = reachable_states(target.network, target.ts, seconds)
    info = {"schedules": report.runs, "seconds": round(report.seconds, 3),
            "schedules_per_second": round(report.rate), "distinct_states": len(report.visited),
            "reachable_states": reachable,
            "coverage": round(len(report.visited) / reachable, 4) if reachable else None,
            "properties": names, "violated": report.violated, "interrupted": report.interrupted,
            "unmonitored": [{"name": n, "why": why} for n, why in target.unmonitored],
            "vacuous": [{"name": n, "why": why} for n, why in target.vacuous]}
    if report.violated:
        path = Path(args.save) / f"{slug(network.name)}-{slug(report.violated, 'property')}-seed{args.seed}.jsonl"
        run = target.trace(report.schedule, report.outcome, __version__)
        write_atomic(path, run.text)
        info.update(deviations=report.outcome.deviations, trace=str(path),
                    replay=f"gaitnet replay {path}")
    if args.json:
        print(json.dumps(info, indent=2))
    else:
        _print(network, report, reachable, names, info)
        for key, word in (("vacuous", "vacuous on this network"), ("unmonitored", "not monitored by fuzzing")):
            for item in info[key]:
                print(printable(f"  {item['name']}: {word}: {item['why']}"))
    return FAILS if report.violated else (CUT_SHORT if report.interrupted else HOLDS)


def _checked_kinds(args: argparse.Namespace) -> tuple[str, ...]:
    """The fault kinds, once the campaign's sizes are known to make sense."""
    kinds = fault_kinds_from(args.fault_kinds)
    if not 0 <= args.faults <= 16:
        raise SemanticsError("--faults must be between 0 and 16", entry="--faults", fix="try 2")
    if args.seconds is not None and args.seconds <= 0 or (args.examples is not None and args.examples < 1):
        raise SemanticsError("the campaign needs a positive --seconds or --examples", entry="--seconds",
                             fix="e.g. --seconds 60")
    if not args.horizon > 0:
        raise SemanticsError("--horizon must be positive", entry="--horizon", fix="e.g. --horizon 150")
    return kinds


def _target(args: argparse.Namespace, network, kinds: tuple[str, ...]) -> tuple[list[str], FuzzTarget]:
    """The properties to fuzz and the compiled target that monitors them."""
    names = list(dict.fromkeys(args.property))
    for name in names:
        if name == "walk-liveness":
            raise SemanticsError("walk-liveness is decided by gaitnet check, not by fuzzing", entry="--property",
                                 fix=f"fuzz one of: {', '.join(FUZZABLE)}")
    options = CompileOptions(links=args.links, faults=args.faults, fault_kinds=kinds or ("slip",))
    plant = AbstractFramewalker(network)
    target = FuzzTarget.for_names(network, plant, options, names, args.horizon)
    return target.monitored, target


def _campaign(args: argparse.Namespace, target: FuzzTarget, kinds: tuple[str, ...]):
    """Run the campaign with a progress bar on a terminal (never in a pipe or with --json)."""
    tty = sys.stderr.isatty() and not args.json

    seconds = campaign_seconds(args)
    bar = ProgressBar("fuzz", seconds, "s", enabled=tty) if args.examples is None else None

    def progress(report) -> None:
        if bar is not None:
            bar.update(round(report.seconds, 1), f"{report.runs:,} schedules, {len(report.visited):,} states")
        elif tty:
            sys.stderr.write(f"\r  {report.runs:,} schedules  {report.rate:,.0f}/s  "
                             f"{len(report.visited):,} distinct states   ")
            sys.stderr.flush()

    report = campaign(target, seconds, args.examples, args.seed,
                      args.profile, args.faults, kinds, progress=progress, include_urgent=args.slow_reactions)
    if bar is not None:
        bar.close()
    elif tty:
        sys.stderr.write("\n")
    return report


def campaign_seconds(args: argparse.Namespace) -> float | None:
    """The campaign's time: --seconds whenever given (with --examples too: whichever comes first),
    else 60 s without --examples, and no time limit with --examples alone."""
    if args.seconds is not None:
        return args.seconds
    return None if args.examples is not None else DEFAULT_SECONDS


def _print(network, report, reachable: int | None, names: list[str], info: dict) -> None:
    name = printable(network.name + (f" ({network.variant})" if network.variant else ""))
    print(f"{name}: {report.runs:,} schedules in {report.seconds:.1f} s ({report.rate:,.0f}/s), "
          f"{len(report.visited):,} distinct states"
          + (f" of {reachable:,} reachable ({100 * len(report.visited) / reachable:.1f}%)" if reachable else ""))
    if report.interrupted:
        print("  interrupted (Ctrl-C): the figures above are what was covered")
    if report.violated:
        devs = report.outcome.deviations
        print(f"  {report.violated} FAILS: the normal run plus {len(devs)} deviation(s):")
        for d in devs:
            print(f"    - {d}")
        print(f"  trace saved: {info['trace']}; reproduce it with: {info['replay']}")
    elif names:
        print(printable(f"  no violation of {', '.join(names)} found"))
    else:
        print("  no property of this network can be monitored by a run")
