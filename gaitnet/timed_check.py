"""``gaitnet check --timed``: the verdicts of the timed model, printed, as JSON, and as traces."""

from __future__ import annotations

import argparse

from gaitnet import __version__
from gaitnet.check_ending import end_check
from gaitnet.network import Network, printable
from gaitnet.semantics.compile import CompileOptions
from gaitnet.semantics.system import TransitionSystem
from gaitnet.semantics.trace import timed_trace
from gaitnet.verify.properties.evidence import Claim
from gaitnet.verify.results import PropertyResult, Report, ResultKind


def _seconds(ticks: int | None, tps: int) -> float | None:
    return None if ticks is None else round(ticks / tps, 6)


def _commands(ts: TransitionSystem, r: PropertyResult) -> list[dict] | None:
    if r.run is None:
        return None
    return [{"t": t, "seconds": round(t / ts.ticks_per_second, 6), "transition": ts.commands[c].name}
            for c, t in zip(r.run.commands, r.run.times)]


def report_timed(args: argparse.Namespace, network: Network, plant, ts: TransitionSystem, options: CompileOptions,
                 report: Report, specs: dict | None = None) -> int:
    """Print a timed check's report (and write its counterexample and timeline); the exit status."""
    first = report.counterexample()
    run = None
    if first is not None and (args.counterexample or args.plot):
        firings = list(zip(first.run.commands, first.run.times))
        samples = [(0, ts.initial)]
        claim = Claim.of_result(first, report.bound_ticks, args.invariant, "check --timed",
                                (specs or {}).get(first.name))
        run = timed_trace(network, plant, ts, options, firings, first.run.end, __version__, claim=claim.as_dict(),
                          on_event=lambda e, s: samples.append((e.time, s)) and None)
        if run.result.state != first.run.states[-1]:
            raise RuntimeError("the engine's re-execution of the timed counterexample ends elsewhere")
        if args.plot:
            from gaitnet.plots import plot_run
            plot_run(network, ts, samples, max(first.run.end, 1), args.plot,
                     plant.timings()["lift_height"], f"{network.name}: timed counterexample to {first.name}")
    plot = args.plot if first else None
    return end_check(args, report, (lambda: run.text) if run is not None else None,
                     lambda written: _json(report, ts, options, written, plot),
                     lambda written: _print(report, ts, network, options, written, plot))


def _json(report: Report, ts, options: CompileOptions, trace: str | None, plot: str | None) -> dict:
    tps = report.ticks_per_second
    props, sups = [], []
    for r in report.results:
        entry = {"name": r.name, "doc": r.doc, "how": r.how}
        if r.kind == ResultKind.PROPERTY:
            entry["holds"] = None if r.vacuous else r.holds
            entry["verdict"] = r.verdict
            if r.vacuous:
                entry["vacuous"] = r.vacuous
            if r.value_ticks is not None or r.lower_ticks is not None:       # a response: its longest wait
                entry["wait_ticks"] = r.value_ticks
                entry["wait_seconds"] = _seconds(r.value_ticks, tps)
                if r.lower_ticks is not None:
                    entry["wait_at_least_ticks"] = r.lower_ticks
            if r.run is not None:
                entry["counterexample"] = _commands(ts, r)
                entry["counterexample_seconds"] = round(r.run.end / tps, 6)
                if r.loop_start is not None:
                    entry["loop_starts_after_step"] = r.loop_start
            props.append(entry)
        else:
            entry["ticks"] = r.value_ticks
            entry["seconds"] = _seconds(r.value_ticks, tps)
            if r.lower_ticks is not None:
                entry["at_least_ticks"] = r.lower_ticks
            if r.speed is not None and r.value_ticks is not None:
                entry["metres_at_drive_speed"] = round(r.value_ticks / tps * r.speed, 6)
            if r.note:
                entry["note"] = r.note
            if r.run is not None:
                entry["attained_by"] = _commands(ts, r)
            sups.append(entry)
    windows = sorted({c.window for c in ts.commands if c.klass == "link"})
    return {"timed": True, "properties": props, "sup": sups, "complete": report.complete,
            "stopped": report.reason, "zones": report.states, "discrete_states": report.discrete,
            "transitions": report.transitions, "seconds": round(report.seconds, 3), "backend": report.core,
            "searches": report.searches, "reductions": report.reductions, "notes": report.notes,
            "frame_bound_ticks": report.bound_ticks, "link_windows_ticks": [list(w) for w in windows],
            "options": options.as_dict(), "counterexample_trace": trace, "plot": plot}


def _print(report: Report, ts, network: Network, options: CompileOptions, trace: str | None,
           plot: str | None) -> None:
    tps = report.ticks_per_second
    name = printable(network.name + (f" ({network.variant})" if network.variant else ""))
    lo, hi = options.latency_window
    print(f"{name}: timed model, {options.links} links (latency {lo * 1000:g}-{hi * 1000:g} ms), motions "
          f"+-{options.jitter * 100:g} %, fault budget {options.faults}")
    print(f"  {report.states:,} symbolic states ({report.discrete:,} discrete), {report.seconds:.1f} s, "
          f"{report.core} core; reductions: {', '.join(report.reductions) or 'none'}")
    for note in report.notes:
        print(f"  note: {note}")
    if not report.complete:
        print(f"  not every verdict was decided: {report.reason}")
    for r in report.results:
        if r.kind != ResultKind.PROPERTY:
            continue
        verdict = {"holds": "holds", "fails": "FAILS", "undecided": "undecided", "vacuous": "VACUOUS"}[r.verdict]
        print(f"  {r.name:<19} {verdict:<9} {r.vacuous or r.how}")
        if r.run is not None:
            what = "a timed run" + (" whose last steps repeat forever" if r.loop_start is not None else "")
            print(f"    {what}, {len(r.run.commands)} steps, {r.run.end / tps:g} s:")
            for k, (c, t) in enumerate(zip(r.run.commands, r.run.times), 1):
                if k > 12 and k < len(r.run.commands) - 6:
                    if k == 13:
                        print("    ...")
                    continue
                print(f"    {k:>4}. t={t / tps:>9.4f} s  {ts.commands[c].name}")
    print("  bounds (sup, computed with clocks):")
    for r in report.results:
        if r.kind != ResultKind.BOUND:
            continue
        if r.value_ticks is None:
            print(f"    {r.name:<15} {r.note or r.how}")
            continue
        far = f", {r.value_ticks / tps * r.speed * 1000:.1f} mm at the drive's speed" if r.speed else ""
        low = f" (at least {r.lower_ticks / tps:g} s)" if r.lower_ticks is not None else ""
        print(f"    {r.name:<15} {r.value_ticks / tps:g} s ({r.value_ticks} ticks){far}{low}: {r.doc}; {r.how}")
    if trace:
        print(f"  timed counterexample trace {trace}; re-execute it in the engine with: gaitnet replay {trace}")
    if plot:
        print(f"  timeline {plot}")
