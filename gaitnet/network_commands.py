"""``gaitnet validate``, ``render`` and ``export``: commands on the network alone."""

from __future__ import annotations

import argparse
import json
import os
import sys
from collections import Counter
from pathlib import Path

from gaitnet.network import LinkKind, NetworkError, NodeKind, dumps, printable, render, slug, write_atomic
from gaitnet.network import fingerprint

from gaitnet.exitcodes import BAD_INPUT, HOLDS
from gaitnet.loading import network_from_arguments


from gaitnet.network.plant_facts import BY_NAME, fault_kinds, stated

def summary(network) -> dict:
    kinds = Counter(n.kind.value for n in network.nodes())
    links = Counter(l.kind.value for l in network.links())
    return {
        "name": network.name,
        "variant": network.variant,
        "valid": True,
        "fingerprint": fingerprint(network),
        "nodes": {k.value: kinds.get(k.value, 0) for k in NodeKind},
        "links": {k.value: links.get(k.value, 0) for k in LinkKind},
        "behavior_types": sorted({n.type for n in network.behaviors()}),
        "plant": {name: {"value": float(s.value), "unit": BY_NAME[name].unit, "source": s.source}
                  for name, s in stated(network).items()},
        "plant_faults": list(fault_kinds(network)),
    }


def compile_warnings(network) -> list[str]:
    """Compile the network as ``check`` does, so whatever ``check`` would refuse, ``validate``
    refuses first; what compiles but looks unintended comes back as warnings."""
    from gaitnet.plant import AbstractFramewalker, FramewalkerParameters
    from gaitnet.semantics.compile import machine_warnings
    return machine_warnings(network, AbstractFramewalker(network, FramewalkerParameters()))


def run_validate(args: argparse.Namespace) -> int:
    network = network_from_arguments(args)
    info = summary(network)
    warnings = compile_warnings(network)
    info["warnings"] = warnings
    if args.strict and warnings:
        info["valid"] = False
    if args.json:
        print(json.dumps(info, indent=2))
        return BAD_INPUT if (args.strict and warnings) else HOLDS
    for line in warnings:
        print(printable(f"gaitnet validate: warning: {line}"), file=sys.stderr)
    if args.strict and warnings:
        print(printable(f"gaitnet validate: {args.file or network.name}: {len(warnings)} warning(s) "
                        "(fix: correct the machine tables, or validate without --strict)"), file=sys.stderr)
        return BAD_INPUT
    name = printable(info["name"] + (f" ({info['variant']})" if info["variant"] else ""))
    n, l = info["nodes"], info["links"]
    print(f"{name}: valid" + (f" ({len(warnings)} warning(s) above)" if warnings else ""))
    print(f"  {n['behavior']} behaviors of {len(info['behavior_types'])} types, "
          f"{n['supervisor']} supervisor(s), {n['sensor']} sensors, {n['actuator']} actuators")
    print(f"  {l['exhibit']} exhibit and {l['inhibit']} inhibit links, "
          f"{l['senses']} senses and {l['commands']} commands links")
    defaulted = [name for name, q in info["plant"].items() if q["source"] == "default"]
    print(f"  plant: {len(info['plant']) - len(defaulted)} of {len(info['plant'])} quantities stated by the file"
          + ("; defaulted (docs/file-format.md, \"The plant\"): " +
             ", ".join(f"{n} {info['plant'][n]['value']:g}{(' ' + info['plant'][n]['unit']) if info['plant'][n]['unit'] else ''}"
                       for n in defaulted) if defaulted else ""))
    print(f"  faults the environment may inject: {', '.join(info['plant_faults']) or 'none'}")
    print(f"  fingerprint {info['fingerprint'][:16]}")
    return HOLDS


def run_render(args: argparse.Namespace) -> int:
    network = network_from_arguments(args)
    out = Path(args.output or f"{slug(network.name)}.{args.format or 'svg'}")
    written, warning = render(network, out, args.format, focus=args.focus, io=args.io)
    if warning:
        print(warning, file=sys.stderr)
    print(printable(f"wrote {written}"))
    return HOLDS


def run_export(args: argparse.Namespace) -> int:
    network = network_from_arguments(args)
    queries = None
    for target in filter(None, (args.output, args.output and args.format == "uppaal" and args.output + ".q")):
        if os.path.isdir(target):           # refused before anything is written, so nothing says "wrote"
            raise NetworkError(f"{target} is a folder", entry="-o", fix="name a file to write, e.g. -o model.xml")
    if args.format == "promela":
        text = promela_text(network, args)
    elif args.format in ("tchecker", "uppaal"):
        text, queries = timed_text(network, args)
    else:
        text = dumps(network, args.format)
    if args.output:
        write_atomic(args.output, text)
        print(f"wrote {args.output}", file=sys.stderr)
    else:
        sys.stdout.write(text)
    if queries is not None:
        target = (args.output or "gaitnet-uppaal.xml") + ".q"
        write_atomic(target, queries)
        print(f"wrote {target} (the queries)", file=sys.stderr)
    return HOLDS


def timed_text(network, args: argparse.Namespace) -> tuple[str, str | None]:
    """The timed model (every delay a window) for TChecker, or UPPAAL with its queries."""
    from gaitnet.plant import AbstractFramewalker, FramewalkerParameters
    from gaitnet.semantics.compile import CompileOptions, compile_network
    from gaitnet.semantics.errors import SemanticsError
    from gaitnet.verify.properties.library import DEFAULT, library_property
    from gaitnet.verify.timed.tchecker import to_tchecker
    from gaitnet.verify.timed.uppaal import to_uppaal

    from gaitnet.loading import fault_kinds_from, timing_fields
    kinds = fault_kinds_from(args.fault_kinds)
    options = CompileOptions(links=args.links, faults=args.faults, fault_kinds=kinds, **timing_fields(args))
    ts = compile_network(network, AbstractFramewalker(network, FramewalkerParameters()), options)
    names = args.property or [n for n in DEFAULT if n not in ("walk-liveness", "no-deadlock")]
    if "walk-liveness" in names:
        if args.format != "tchecker" or len(names) > 1:
            raise SemanticsError("walk-liveness is exported on its own, for tck-liveness",
                                 entry="--property walk-liveness",
                                 fix="export it alone with --format tchecker (the other properties "
                                     "in a second export)")
        head = ("# walk-liveness fails if an accepting cycle exists: "
                "tck-liveness -a couvscc -l nostep,tick FILE\n")
        return head + to_tchecker(ts, name=network.name, steps=list(ts.facts.steps)), None
    own = {spec.name: spec for spec in network.properties}
    library = [n for n in names if n not in own]
    chosen = [p for p in (library_property(n, network, ts) for n in library) if p.expr is not None]
    from gaitnet.verify.properties.language import from_spec
    from gaitnet.verify.timed.automata import Watch
    users = [from_spec(spec, network, ts) for spec in ([own[n] for n in names if n in own] if args.property
                                                        else network.properties)]
    chosen += [p for p in users if p.expr is not None]
    watches = [Watch(f"{p.name}" + (f" (leg {tag - 1})" if tag > 0 else ""), p.episode.during[tag],
                     (p.episode.until or {}).get(tag), p.within)
               for p in users if p.episode is not None for tag in p.episode.during]
    if args.format == "tchecker":
        for p in users:
            if p.episode is not None and p.within is None:
                raise SemanticsError(f"{p.name} has no deadline, and TChecker decides reachability only",
                                     entry=f"--property {p.name}", fix="export it for UPPAAL (--format uppaal: "
                                     "'-->' and 'sup' queries), or give the response a deadline")
    exprs, titles = [p.expr for p in chosen], [p.name for p in chosen]
    if args.format == "tchecker":
        head = "".join(f"# bad_{k}: {n} fails\n" for k, n in enumerate(titles))
        head += "".join(f"# late_{k}: {w.title} waits longer than {w.deadline} ticks\n" for k, w in enumerate(watches))
        return head + to_tchecker(ts, exprs, name=network.name, watches=watches), None
    return to_uppaal(ts, exprs, network.name, titles, watches)


def promela_text(network, args: argparse.Namespace) -> str:
    """The compiled system (network + abstract framewalker) as Promela, with the safety
    properties asserted after every step."""
    from gaitnet.plant import AbstractFramewalker, FramewalkerParameters
    from gaitnet.semantics.compile import CompileOptions, compile_network
    from gaitnet.verify.spin.promela import to_promela
    from gaitnet.verify.properties.library import DEFAULT, library_property

    from gaitnet.loading import fault_kinds_from
    kinds = fault_kinds_from(args.fault_kinds)
    options = CompileOptions(links=args.links, faults=args.faults, fault_kinds=kinds)
    ts = compile_network(network, AbstractFramewalker(network, FramewalkerParameters()), options)
    names = args.property or [n for n in DEFAULT if n not in ("walk-liveness", "no-deadlock")]
    properties = [library_property(n, network, ts) for n in names]
    return to_promela(ts, [p for p in properties if p.expr is not None])
