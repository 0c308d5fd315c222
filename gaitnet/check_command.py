"""``gaitnet check``: exhaustive model checking of the compiled network and the abstract plant."""

from __future__ import annotations

import argparse

from gaitnet.network import printable, write_atomic
from gaitnet.plant import FAULT_KINDS, AbstractFramewalker, FramewalkerParameters
from gaitnet.semantics.compile import CompileOptions, compile_network
from gaitnet.semantics.trace import path_trace
from gaitnet.verify.front_door import CheckOptions, check, require_checkable_budget
from gaitnet.verify.properties.evidence import Claim
from gaitnet.verify.properties.invariants import names_for_invariants
from gaitnet.verify.properties.library import LIBRARY
from gaitnet.verify.results import Limits, Report
from gaitnet.verify.runtime.progress import Progress

from gaitnet import __version__
from gaitnet.arguments import (DEPTH, FAULT_BUDGET, MAX_MEMORY, MAX_STATES, SPIN_BITS, SPIN_CORES,
                               STROKE_STEPS, TIMEOUT)
from gaitnet.check_ending import end_check
from gaitnet.exitcodes import HOLDS
from gaitnet.loading import (TIMED_JITTER, TIMED_LATENCY, add_timing_arguments, fault_kinds_from,
                             network_from_arguments, timing_fields)
from gaitnet.network.property_specs import KINDS as SPEC_KINDS

LONG_PATH = 60    # a counterexample longer than this prints its first and last 30 steps


def add_check_arguments(p: argparse.ArgumentParser) -> None:
    _what_to_check(p)
    _how_to_search(p)
    _limits_and_output(p)


def _what_to_check(p: argparse.ArgumentParser) -> None:
    """The properties, the model (links, timing, faults) they are checked on."""
    p.add_argument("--property", action="append", default=[], metavar="NAME",
                   help=f"a property to check (repeatable): {', '.join(LIBRARY)}")
    p.add_argument("--all", action="store_true", help="check every property of the library (the default)")
    p.add_argument("--invariant", action="append", default=[], metavar="EXPR",
                   help="your own invariant over variables and observables, e.g. "
                        "'not (exhibits.move_frame and not loaded[5])'")
    p.add_argument("--always", action="append", default=[], metavar="EXPR",
                   help="a property: EXPR holds in every reachable state (as --invariant); '[*]' is each leg")
    p.add_argument("--never", action="append", default=[], metavar="EXPR",
                   help="a property: EXPR holds in no reachable state, e.g. 'exhibits.move_frame and not loaded[4]'")
    p.add_argument("--response", action="append", default=[], metavar="'P --> Q [within D]'",
                   help="a property: every state where P holds is followed by one where Q holds, within D "
                        "(0.5s, 500ms, 300t) with --timed, which also prints the longest wait; without "
                        "--timed, eventually under weak fairness. e.g. 'leg.bump[*] == 1 --> leg.bump[*] == 0 "
                        "within 0.5s' (each leg, the same leg on both sides)")
    p.add_argument("--bound", action="append", default=[], metavar="'P [after K,K]'",
                   help="with --timed: the longest time P holds without a break (a sup, with its witness run); "
                        "'after slip,crumble' measures only from such a fault striking with P true")
    p.add_argument("--recurs", action="append", default=[], metavar="EXPR",
                   help="a property: on every weakly fair run (finitely many faults) EXPR holds infinitely "
                        "often, e.g. 'leg.h[0] > 0' (leg 0 keeps stepping); walk-liveness is the library's "
                        "recurrence of a step")
    p.add_argument("--list-names", action="store_true",
                   help="list the names an invariant or property may use, then (after a '#' line) the "
                        "properties --property accepts, the library's and the file's, and exit")
    p.add_argument("--links", choices=["atomic", "delayed"], default="atomic", help="link mode (default atomic)")
    p.add_argument("--timed", action="store_true",
                   help="check the timed model: every delay a window (--latency, --jitter), decided on the "
                        "zone graph, with sup bounds and timed counterexamples")
    p.add_argument("--sup", action="append", default=[], metavar="NAME",
                   help="with --timed: compute only these bounds (bump-clear, unsafe-motion, slip-stop); "
                        "default all")
    add_timing_arguments(p, "0.008333", 0.0, shown="0.008333; with --timed 1t:0.008333 and jitter 0.1")
    p.add_argument("--faults", type=FAULT_BUDGET, default=1, metavar="N", help="fault budget of the environment (default 1)")
    p.add_argument("--fault-kinds", default="slip,bump,crumble", metavar="K,K",
                   help=f"which faults the environment may inject (of {', '.join(FAULT_KINDS)}; or all)")


def _how_to_search(p: argparse.ArgumentParser) -> None:
    """The engine and its options: search order, core, back end, reductions."""
    p.add_argument("--stroke-steps", type=STROKE_STEPS, default=None, metavar="N",
                   help="resolution of the abstract stroke (default: the network's plant stroke_steps, 4 unless it says)")
    p.add_argument("--search", choices=["bfs", "dfs"], default="bfs",
                   help="bfs (default): breadth-first, shortest counterexamples, decides every property; dfs: "
                        "depth-first, for bugs too deep for bfs (invariants and no-deadlock; walk-liveness stays "
                        "undecided), with --depth and --shorten")
    p.add_argument("--depth", type=DEPTH, default=100_000, metavar="N",
                   help="with --search dfs: do not go deeper than N steps (default 100000); a search the bound "
                        "cuts decides no 'holds'")
    p.add_argument("--shorten", action="store_true",
                   help="with --search dfs: after a counterexample, keep searching for shorter ones below its "
                        "depth (as SPIN's -i) until the search ends or a limit stops it")
    p.add_argument("--core", choices=["auto", "python", "compiled"], default="auto",
                   help="the breadth-first state search: python (the reference), compiled (the same search "
                        "generated as C, a few dozen bytes a state; needs a C compiler) or auto (default: "
                        "python, and a model past 50,000 states is searched again by the compiled core when "
                        "a compiler is present); verdicts, counts and counterexamples are the same")
    p.add_argument("--backend", choices=["gaitnet", "spin"], default="gaitnet",
                   help="gaitnet (default): gaitnet's own search; spin: export to Promela, build SPIN's verifier "
                        "once per model (cached) and read its verdicts and trails back as gaitnet "
                        "counterexamples (invariants and no-deadlock; no symmetry reduction)")
    p.add_argument("--spin-bitstate", type=SPIN_BITS, metavar="N",
                   help="with --backend spin: bitstate search in 2^N bits (partial: what it does not violate "
                        "stays undecided, with SPIN's hash factor and a coverage estimate)")
    p.add_argument("--spin-cores", type=SPIN_CORES, default=1, metavar="N",
                   help="with --backend spin: SPIN's multi-core search (-DNCORE=N)")


def _limits_and_output(p: argparse.ArgumentParser) -> None:
    """Limits, and what is written besides the verdicts."""
    p.add_argument("--max-states", type=MAX_STATES, metavar="N", help="stop after N states (partial result)")
    p.add_argument("--max-memory", type=MAX_MEMORY, metavar="MB", help="stop when the process uses MB of memory")
    p.add_argument("--timeout", type=TIMEOUT, metavar="S", help="stop after S seconds")
    p.set_defaults(limits_bound_the_command=True)     # --timeout and --max-memory count from the start
    p.add_argument("--no-reduce", action="store_true",
                   help="explore without symmetry reduction (as SPIN does with -DNOREDUCE)")
    p.add_argument("--por", action="store_true",
                   help="partial-order reduction (stubborn sets with the visibility condition and the cycle "
                        "proviso; docs/properties.md): fewer interleavings of independent commands, for "
                        "delayed links; searched by the Python core, without the leg symmetry")
    p.add_argument("--counterexample", metavar="OUT.jsonl",
                   help="write the first counterexample as a trace that gaitnet replay re-executes")
    p.add_argument("--promela", metavar="OUT.pml", help="also write the model as Promela for SPIN")
    p.add_argument("--plot", metavar="OUT.svg|png", help="draw the first counterexample as a timeline")
    p.set_defaults(output_files=("counterexample", "promela", "plot"))   # checked before the work
    p.add_argument("--strict", action="store_true",
                   help="exit 1 when a property is vacuous (its expression is a constant, or the situation it is "
                        "about is never reached); without it a vacuous property is a warning")
    p.add_argument("--json", action="store_true", help="print the verdicts as JSON")


def _options(args: argparse.Namespace) -> CompileOptions:
    kinds = fault_kinds_from(args.fault_kinds)
    defaults = {"latency_default": TIMED_LATENCY, "jitter_default": TIMED_JITTER} if args.timed else \
        {"latency_default": "0.008333"}
    require_checkable_budget(args.faults)
    return CompileOptions(links=args.links, faults=args.faults, fault_kinds=kinds, **timing_fields(args, **defaults))


def check_options(args: argparse.Namespace) -> CheckOptions:
    """The command line's choices as the library's options (the library decides what combines)."""
    bounds = tuple(name.strip() for given in args.sup for name in given.split(",") if name.strip()) or None
    return CheckOptions.asked(args.timed, args.backend, args.search, core=args.core, por=args.por,
                              reduce=not args.no_reduce, depth=args.depth, shorten=args.shorten,
                              spin_bitstate=args.spin_bitstate, spin_cores=args.spin_cores, bounds=bounds)


def describe_step(ts, command, before, after) -> str:
    name = ts.commands[command].name
    changed = [f"{ts.variables[i].name}={ts.variables[i].show(after[i])}"
               for i in ts.writes[command] if after[i] != before[i]]
    return f"{name}" + (f"  [{', '.join(changed)}]" if changed else "")


def asked(args: argparse.Namespace):
    """What the command line asks a check for (the rule that picks the properties is the library's)."""
    from gaitnet.verify.properties.selection import Asked
    return Asked(tuple(args.property), tuple(args.invariant),
                 tuple((kind, text) for kind in SPEC_KINDS
                       for text in getattr(args, kind)), bool(args.all))


def asked_properties(args: argparse.Namespace, network, ts) -> list:
    """The properties the check runs, chosen and named by ``verify.properties.selection``."""
    from gaitnet.verify.properties.selection import select
    return select(network, ts, asked(args))


def run_check(args: argparse.Namespace) -> int:
    network = network_from_arguments(args)
    options = _options(args)
    plant = AbstractFramewalker(network, FramewalkerParameters(stroke_steps=args.stroke_steps))
    ts = compile_network(network, plant, options)
    if args.list_names:
        print("\n".join(names_for_invariants(ts)))
        print("# properties (--property NAME), the library's then the file's:")
        print("\n".join([*LIBRARY, *(spec.name for spec in network.properties)]))
        return HOLDS
    properties = asked_properties(args, network, ts)
    specs = {p.name: p.spec for p in properties if p.spec is not None}
    if args.promela:
        from gaitnet.verify.spin.promela import to_promela
        write_atomic(args.promela, to_promela(ts, properties))
    how = check_options(args)
    limits = Limits(args.max_states, args.max_memory, args.timeout)
    progress = Progress(None if not args.json else False)
    if args.timed:
        from gaitnet.timed_check import report_timed
        return report_timed(args, network, plant, ts, options, check(network, ts, properties, limits, how, progress),
                            specs)
    report = check(network, ts, properties, limits, how, progress)
    first = report.counterexample()
    plot = args.plot if (args.plot and first is not None) else None
    if plot:
        from gaitnet.plots import plot_path
        plot_path(network, ts, first.path, args.plot, f"{network.name}: counterexample to {first.name}",
                  first.loop_start)

    def trace_text() -> str:
        claim = Claim.of_result(first, report.bound_ticks, args.invariant, "check", specs.get(first.name))
        return path_trace(network, plant, ts, options, first.path, __version__, claim=claim.as_dict()).text

    def document(written: str | None) -> dict:
        return {**_json(report, ts, options, written), "plot": plot}

    return end_check(args, report, trace_text if first is not None else None, document,
                     lambda written: _print(report, ts, network, options, written, plot))


def _json(report: Report, ts, options: CompileOptions, counterexample: str | None) -> dict:
    results = []
    for r in report.results:
        entry = {"name": r.name, "verdict": r.verdict, "holds": None if r.vacuous else r.holds, "level": r.level,
                 "doc": r.doc}
        if r.vacuous:
            entry["vacuous"] = r.vacuous
        if r.antecedent_depth is not None:
            entry["antecedent_reached_at_depth"] = r.antecedent_depth
        if r.note:
            entry["note"] = r.note
        if r.path is not None:
            entry["depth"] = r.depth
            entry["counterexample"] = [ts.commands[c].name for c, _ in r.path[1:]]
            if r.loop_start is not None:
                entry["loop_starts_after_step"] = r.loop_start
        if r.worst_seconds is not None and r.verdict == "holds":
            entry["worst_case_seconds"] = r.worst_seconds
            entry["attained_by"] = [ts.commands[c].name for c, _ in (r.witness or [])[1:]]
        results.append(entry)
    return {"properties": results, "states": report.states, "transitions": report.transitions,
            "seconds": round(report.seconds, 4), "states_per_second": round(report.states / max(report.seconds, 1e-9)),
            "depth": report.depth, "complete": report.complete, "stopped": report.reason,
            "reductions": report.reductions, "core": report.core, "notes": report.notes,
            "store_bytes_per_state": (round(report.store_bytes / max(report.states, 1), 1)
                                      if report.store_bytes is not None else None),
            "options": options.as_dict(), "counterexample_trace": counterexample,
            "warnings": [f"{r.name} is vacuous: {r.vacuous}" for r in report.vacuous]}


def _print(report: Report, ts, network, options: CompileOptions, counterexample: str | None,
           plot: str | None) -> None:
    name = printable(network.name + (f" ({network.variant})" if network.variant else ""))
    print(f"{name}: {options.links} links, fault budget {options.faults} "
          f"({', '.join(options.fault_kinds) if options.faults else 'no faults'})")
    rate = report.states / max(report.seconds, 1e-9)
    print(f"  {report.states:,} states, {report.transitions:,} transitions, depth {report.depth}, "
          f"{report.seconds:.2f} s ({rate:,.0f} states/s); reductions: {', '.join(report.reductions) or 'none'}")
    for note in report.notes:
        print(f"  note: {note}")
    if report.core == "spin":
        print("  searched by SPIN; its trails were re-executed through the compiled system")
    if report.core == "compiled":
        per = report.store_bytes / max(report.states, 1) if report.store_bytes is not None else 0
        print(f"  searched by the compiled core ({per:,.0f} bytes a state allocated)")
    if not report.complete:
        print(f"  search incomplete: {report.reason}")
    for r in report.results:
        searched = r.not_decided_by is None        # a search that was cut short, not one never run
        verdict = {"holds": "holds", "fails": "FAILS", "undecided": "UNDECIDED (no violation in the part searched)" if searched else "UNDECIDED",
                   "vacuous": f"VACUOUS: {r.vacuous}"}[r.verdict]
        print(f"  {r.name:<18} {verdict}" + (f" ({r.note})" if r.note else ""))
        if r.antecedent_depth is not None and r.verdict != "fails":
            print(f"    its antecedent is reached at depth {r.antecedent_depth}")
        if r.worst_seconds is not None and r.verdict == "holds":
            print(f"    worst-case time from a bump to the leg clearing it: {r.worst_seconds:g} s "
                  f"(the body pauses in the same state); attained {len(r.witness or []) - 1} steps into a run")
        if r.path is not None:
            what = ("a stem, then a fair cycle that repeats forever" if r.loop_start is not None
                    else "shortest counterexample" if r.shortest else "counterexample (depth-first)")
            print(f"    {what}, {r.depth} steps:")
            steps = list(enumerate(zip(r.path[1:], r.path), 1))
            for k, ((command, state), (_, before)) in steps:
                if len(steps) > LONG_PATH and LONG_PATH // 2 < k <= len(steps) - LONG_PATH // 2:
                    if k == LONG_PATH // 2 + 1:
                        print(f"    ... {len(steps) - LONG_PATH} steps (all of them in --json, --counterexample "
                              "and --plot) ...")
                    continue
                mark = "  <- the cycle starts after this step" if r.loop_start == k else ""
                print(f"    {k:>4}. {describe_step(ts, command, before, state)}{mark}")
    if counterexample:
        print(f"  counterexample trace {counterexample}; re-execute it with: gaitnet replay {counterexample}")
    if report.vacuous:
        names = ", ".join(r.name for r in report.vacuous)
        print(f"  warning: {names} {'is' if len(report.vacuous) == 1 else 'are'} vacuous on this network: "
              f"{'it says' if len(report.vacuous) == 1 else 'they say'} nothing about it (--strict makes this exit 1)")
    if plot:
        print(f"  timeline {plot}")
