"""``gaitnet margins``: how much link latency and motion jitter each property survives."""

from __future__ import annotations

import argparse
import json
import os

from gaitnet import __version__
from gaitnet.exitcodes import CUT_SHORT, HOLDS
from gaitnet.network import printable, write_atomic
from gaitnet.plant import AbstractFramewalker, FramewalkerParameters
from gaitnet.semantics.compile import CompileOptions
from gaitnet.semantics.context import TICKS_PER_SECOND
from gaitnet.semantics.errors import SemanticsError
from gaitnet.verify.properties.library import DEFAULT, LIBRARY
from gaitnet.verify.results import Limits
from gaitnet.verify.timed.margins import Margin, MarginsResult, counterexample_run, run_margins

from gaitnet.arguments import FAULT_BUDGET, JITTER, TIMEOUT
from gaitnet.loading import TIMED_JITTER, TIMED_LATENCY, fault_kinds_from, network_from_arguments, timing_fields


def add_margins_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--property", action="append", default=[], metavar="NAME",
                   help=f"only these library properties (repeatable; default all: {', '.join(DEFAULT)}); "
                        "a file's own properties are always searched")
    p.add_argument("--faults", type=FAULT_BUDGET, default=1, metavar="N", help="fault budget (default 1)")
    p.add_argument("--fault-kinds", default="slip,bump,crumble", metavar="K,K", help="fault kinds (default all)")
    p.add_argument("--max-latency", default="0.2", metavar="S",
                   help="search link latencies up to S seconds (or ticks with t; default 0.2)")
    p.add_argument("--max-jitter", type=JITTER, default=0.9, metavar="F",
                   help="search motion jitter up to F, a fraction (default 0.9)")
    p.add_argument("--per-link", action="store_true",
                   help="also each signal link alone: the largest latency of that link at which every property "
                        "that holds by default still holds, and which breaks first (one search per link)")
    p.add_argument("--diagram", metavar="OUT.svg",
                   help="with --per-link: draw the wiring diagram with links coloured by their margin")
    p.add_argument("--traces", metavar="DIR",
                   help="write each margin's counterexample (one step past it) as a trace gaitnet replay re-executes")
    p.add_argument("--timeout", type=TIMEOUT, metavar="S", help="limit each check to S seconds")
    p.set_defaults(output_files=("diagram",), output_folders=("traces",))
    p.add_argument("--json", action="store_true", help="print the margins as JSON")


def _ticks(text: str) -> int:
    from gaitnet.network.timing import parse_window
    window = parse_window(text, "--max-latency")
    hi = window.ticks(TICKS_PER_SECOND)[1]
    if not 1 <= hi <= 6000:
        raise SemanticsError(f"--max-latency {text} is outside 1 tick .. 10 s", entry="--max-latency",
                             fix="give seconds, e.g. 0.2, or ticks, e.g. 120t")
    return hi


def run_margins_command(args: argparse.Namespace) -> int:
    network = network_from_arguments(args)
    unknown = [n for n in args.property if n not in LIBRARY]
    if unknown:
        raise SemanticsError(f"unknown property '{unknown[0]}'", entry="--property", fix=f"use one of {', '.join(DEFAULT)}")
    if not 0 <= args.max_jitter < 1:
        raise SemanticsError(f"--max-jitter {args.max_jitter} is outside 0..1", entry="--max-jitter",
                             fix="give a fraction below 1, e.g. 0.5")
    if args.diagram and not args.per_link:
        raise SemanticsError("--diagram draws the per-link margins", entry="--diagram", fix="add --per-link")
    args.latency, args.jitter = None, None
    fields = timing_fields(args, TIMED_LATENCY, TIMED_JITTER)
    options = CompileOptions(links="delayed", faults=args.faults, fault_kinds=fault_kinds_from(args.fault_kinds),
                             **fields)
    names = list(dict.fromkeys(args.property)) or [n for n in DEFAULT]

    def plant(net):
        return AbstractFramewalker(net, FramewalkerParameters())
    result = run_margins(network, options, plant, names, _ticks(args.max_latency), round(args.max_jitter * 100),
                         args.per_link, Limits(timeout=args.timeout))
    traces = _write_traces(result, plant, args.traces) if args.traces else {}
    if args.diagram:
        _diagram(result, args.diagram)
    if args.json:
        out = result.as_dict()
        for entry, m in zip(out["margins"], result.margins):
            entry["counterexample_trace"] = traces.get(id(m))
        print(json.dumps(out, indent=2))
    else:
        _print(result, traces, args.diagram)
    cut = any("undecided" in m.note or "cut" in m.note for m in result.margins)
    return CUT_SHORT if cut else HOLDS


def _write_traces(result: MarginsResult, plant, folder: str) -> dict[int, str]:
    os.makedirs(folder, exist_ok=True)
    out = {}
    for m in result.margins:
        run = counterexample_run(m, plant, __version__) if m.fails_from is not None else None
        if run is None:
            continue
        path = os.path.join(folder, f"{m.property}-{m.parameter.name}-{m.fails_from}.jsonl")
        write_atomic(path, run.text)
        out[id(m)] = path
    return out


def _diagram(result: MarginsResult, out: str) -> None:
    from gaitnet.network import render
    render(result.network, out, marks=link_marks(result))


def link_marks(result: MarginsResult) -> dict:
    """Each searched link's colour and label for the wiring diagram: green keeps every property up to
    the top searched, amber breaks at four times the default or more, red below."""
    from gaitnet.verify.timed.margins import link_parts
    marks = {}
    for m in result.links:
        source, port, target = link_parts(m.parameter.name)
        link = next(l for l in result.network.links() if (l.source, l.port, l.target) == (source, port, target))
        colour = "#2e7d32" if m.fails_from is None else "#f9a825" if m.holds_up_to and m.holds_up_to >= \
            4 * m.parameter.default else "#c62828"
        label = (f">= {m.parameter.text(m.holds_up_to)}" if m.fails_from is None else
                 f"{m.parameter.text(m.holds_up_to)}: {m.property}")
        marks[link.key] = (colour, label)
    return marks


def margin_text(m: Margin) -> str:
    """A margin in words, for the terminal and the report."""
    p = m.parameter
    if m.note:
        return m.note
    if m.holds_up_to is None:
        return f"fails at every value down to {p.text(m.fails_from)}"
    if m.fails_from is None:
        return f"holds up to at least {p.text(m.holds_up_to)} (the top searched)"
    return f"holds up to {p.text(m.holds_up_to)}, fails at {p.text(m.fails_from)}"


def _print(result: MarginsResult, traces: dict[int, str], diagram: str | None) -> None:
    o = result.options
    print(f"{printable(result.network.name)}: timing margins of the timed model, fault budget {o.faults}, "
          f"defaults: links {o.latency_window[0] * 1000:g}-{o.latency_window[1] * 1000:g} ms, motions "
          f"+-{o.jitter * 100:g} %; timed-frame-safety against {result.frame_bound} ticks")
    for kind in ("latency", "jitter"):
        print(f"  {kind} (every {'delayed link' if kind == 'latency' else 'plant motion'}):")
        for m in (m for m in result.margins if m.parameter.name == kind):
            print(f"    {m.property:<22} {margin_text(m)}")
            evidence = []
            if m.proof is not None and m.holds_up_to is not None and not m.note:
                evidence.append(f"proof: exhaustive check at {m.parameter.text(m.holds_up_to)}")
            if id(m) in traces:
                evidence.append(f"counterexample at {m.parameter.text(m.fails_from)}: gaitnet replay {traces[id(m)]}")
            if evidence:
                print(f"      {'; '.join(evidence)}")
    if result.links:
        print("  each signal link alone (the first property to break past its margin):")
        for m in sorted(result.links, key=lambda m: (m.holds_up_to if m.fails_from is not None else 10**9)):
            print(f"    {m.parameter.name[5:]:<48} {margin_text(m)}" + (f" ({m.property})" if m.fails_from is not None else ""))
    if diagram:
        print(f"  diagram {diagram}: links coloured by margin (red: breaks below 4x the default latency)")
    print(f"  {result.probes} checks, {result.seconds:.1f} s")
