"""``gaitnet report``: the main job, written as one self-contained HTML page.

It renders the wiring diagram, checks every property under both link modes and
several fault budgets (drawing each counterexample), simulates ten minutes of
walking with a slip and a bump, runs a short fuzzing campaign and, where
pybullet is installed and the network is a Dante II framewalker, a short
co-simulation on level ground and into a rock. The page and its images sit in
one folder and need no network access to view; ``summary.json`` holds the same
figures for machines.
"""

from __future__ import annotations

import argparse
import html
import json
import sys
import time
from dataclasses import dataclass
from pathlib import Path

from gaitnet.network import NetworkError, fingerprint, printable, render, write_atomic
from gaitnet.plant import AbstractFramewalker
from gaitnet.semantics.compile import CompileOptions
from gaitnet.semantics.context import TICKS_PER_SECOND
from gaitnet.semantics.policy import FIFO
from gaitnet.semantics.schedule import ScheduledFault
from gaitnet.semantics.trace import run_traced
from gaitnet.verify.runtime.budget import STOPPED, ctrl_c_pending, stop_check

from gaitnet import __version__
from gaitnet.exitcodes import CUT_SHORT, HOLDS
from gaitnet.loading import has_pybullet, network_from_arguments
from gaitnet.plots import plot_path, plot_run
from gaitnet.progress import ProgressBar
from gaitnet.verification_doc import deadlock_grid, is_builtin_dante, meaning, timed_grid, verdict_grid
from gaitnet.verify.properties.evidence import TIMED_FRAME_SAFETY

STYLE = """
body { font-family: Helvetica, Arial, sans-serif; margin: 2em auto; max-width: 1150px; color: #222; }
h1 { margin-bottom: 0.2em; } h2 { border-bottom: 1px solid #ccc; padding-bottom: 0.2em; margin-top: 1.6em; }
table { border-collapse: collapse; margin: 0.8em 0; font-size: 0.9em; }
td, th { border: 1px solid #ccc; padding: 0.3em 0.6em; text-align: left; vertical-align: top; }
td.holds { background: #e8f5e9; } td.fails { background: #ffebee; font-weight: bold; } td.open { background: #fff8e1; }
td.vacuous { background: #eceff1; font-style: italic; }
img { max-width: 100%; border: 1px solid #eee; } .note { color: #555; font-size: 0.9em; }
"""

SIMULATED_S = 600          # the report's simulation: ten minutes of walking on the abstract plant


# records on the page how many of its images a browser actually decoded (for the browser test)
LOADED_SCRIPT = ("<script>window.addEventListener('load', function () {"
                 "var all = document.images, ok = 0; for (var i = 0; i < all.length; i++) {"
                 "if (all[i].complete && all[i].naturalWidth > 0) ok++; }"
                 "document.body.setAttribute('data-images', ok + '/' + all.length); });</script>")


def _cell_class(text: str) -> str:
    if text.startswith("vacuous"):
        return "vacuous"       # says nothing about this network: never shown as holding
    return "holds" if text.startswith("holds") else "fails" if text.startswith("fails") else "open"


QUICK_DEEP_SECONDS = 10.0     # the quick report's depth-first search for a delayed-link deadlock, per cell

PAPER = {"speed_m_per_min": "0.51 m/min on the slag heap (§4.1)", "step_period_s": "72 s (219 min / 182 steps)",
         "step_length_m": "0.61 m (111 m / 182 steps)", "max_abs_roll_deg": "within ±2° (§4.1)",
         "max_abs_pitch_deg": "within ±2° (§4.1)", "bump_reaction_s_max": "under 0.5 s (§3.3)"}


@dataclass
class _Report:
    """What every stage of the report writes into: the page's sections and the summary."""

    network: object
    out: Path
    quick: bool
    log: object
    summary: dict
    sections: list[str]


def _wiring(r: _Report) -> None:
    network, out, summary, sections = r.network, r.out, r.summary, r.sections
    diagram, warning = render(network, out / "wiring.svg")
    summary["diagram"] = diagram.name
    sections.append("<h2>Wiring</h2><p class='note'>Exhibit links end in an open circle, inhibit links in a "
                    f"filled circle.</p><img id='diagram' src='{diagram.name}' alt='wiring diagram'>"
                    + (f"<p class='note'>{html.escape(warning)}</p>" if warning else ""))


def _verdicts(r: _Report) -> None:
    network, out, quick, log, summary, sections = r.network, r.out, r.quick, r.log, r.summary, r.sections
    budgets = (0, 1) if quick else (0, 1, 2)
    columns, cells, figures = verdict_grid(network, out, "images", 5_000 if quick else 20_000, log, budgets,
                                           deep_seconds=QUICK_DEEP_SECONDS if quick else None)
    summary["verdicts"] = {"columns": columns, "cells": cells}
    rows = "".join(f"<tr><td><code>{html.escape(name)}</code><br><span class='note'>"
                   f"{html.escape(meaning(network, name))}</span></td>"
                   + "".join(f"<td class='{_cell_class(t)}'>{html.escape(t)}</td>" for t in texts)
                   + "</tr>" for name, texts in cells.items())
    head = "".join(f"<th>{html.escape(c)}</th>" for c in columns)
    sections.append("<h2>Verdicts</h2><p class='note'>Atomic-link searches are exhaustive; untimed "
                    "delayed-link searches are bounded and say 'undecided' where they stop; the timed columns "
                    "decide the delayed-link model under its real timing. See docs/verification.md.</p>"
                    f"<table id='verdicts'><tr><th>property</th>{head}</tr>{rows}</table>")
    timed_budgets = (0,) if quick else (0, 1, 2)
    t_columns, t_cells, t_bounds = timed_grid(network, log, timed_budgets, bounds=("unsafe-motion", "slip-stop"))
    summary["timed_verdicts"] = {"columns": t_columns, "cells": t_cells, "bounds": t_bounds}
    t_head = "".join(f"<th>{html.escape(c)}</th>" for c in t_columns)
    t_rows = "".join(f"<tr><td><code>{html.escape(name)}</code></td>"
                     + "".join(f"<td class='{_cell_class(t)}'>{html.escape(t)}</td>" for t in texts)
                     + "</tr>" for name, texts in t_cells.items())
    b_rows = "".join(f"<tr><td><code>{html.escape(name)}</code> (sup)</td>"
                     + "".join(f"<td>{html.escape(t)}</td>" for t in texts) + "</tr>"
                     for name, texts in t_bounds.items())
    sections.append("<h2>Timed verdicts</h2><p class='note'>Every delay a window: latency 1 tick to one "
                    "sensing period, motions +-10 %. Exhaustive on the zone graph; bounds computed with "
                    "clocks (docs/timed.md).</p>"
                    f"<table id='timed-verdicts'><tr><th>property</th>{t_head}</tr>{t_rows}{b_rows}</table>")
    _deadlocks(r)
    if figures:
        parts = ["<h2>Counterexamples</h2>"]
        for f in figures:
            parts.append(f"<h3>{html.escape(f['property'])}, {f['links']} links, fault budget {f['faults']}</h3>"
                         f"<p>{html.escape(f['meaning'])}</p><img class='counterexample' src='{f['image']}' "
                         f"alt='counterexample to {html.escape(f['property'])}'>")
        sections.append("".join(parts))
        summary["counterexamples"] = figures


def _margins(r: _Report) -> None:
    """How much latency and jitter each property survives; the full report also draws each link's margin."""
    from gaitnet.margins_command import margin_text
    from gaitnet.plant import AbstractFramewalker, FramewalkerParameters
    from gaitnet.semantics.compile import CompileOptions
    from gaitnet.verify.properties.library import DEFAULT
    from gaitnet.verify.results import Limits
    from gaitnet.verify.timed.margins import run_margins
    network, out, quick, summary, sections = r.network, r.out, r.quick, r.summary, r.sections
    faults = 0 if quick else 1
    options = CompileOptions(links="delayed", latency=5 / TICKS_PER_SECOND, latency_min=1 / TICKS_PER_SECOND, jitter=0.1, faults=faults)
    result = run_margins(network, options, lambda n: AbstractFramewalker(n, FramewalkerParameters()), DEFAULT,
                         max_latency=60 if quick else 120, max_jitter=90, per_link=quick,
                         limits=Limits(timeout=60 if quick else 300))
    summary["margins"] = result.as_dict()
    rows = []
    for name in dict.fromkeys(m.property for m in result.margins):
        cells = [next(m for m in result.margins if m.property == name and m.parameter.name == kind)
                 for kind in ("latency", "jitter")]
        rows.append(f"<tr><td><code>{html.escape(name)}</code></td>"
                    + "".join(f"<td class='{_cell_class(margin_text(m))}'>{html.escape(margin_text(m))}</td>"
                              for m in cells) + "</tr>")
    parts = [f"<h2>Timing margins</h2><p class='note'>Fault budget {faults}. For each property, the largest link "
             "latency (every delayed link [1 tick, L], motions +-10 %) and the largest motion jitter (links at "
             "their default) at which it still holds: a binary search over exhaustive timed checks, sound "
             "because a wider window only adds runs (docs/timed.md, 'Timing margins'). timed-frame-safety is "
             f"held to {result.frame_bound} ticks throughout. {result.probes} checks, {result.seconds:.0f} s.</p>"
             f"<table id='margins'><tr><th>property</th><th>link latency</th><th>motion jitter</th></tr>"
             f"{''.join(rows)}</table>"]
    tfs = next((m for m in result.margins if m.property == TIMED_FRAME_SAFETY and m.parameter.name == "latency"),
               None)
    if tfs is not None and tfs.holds_up_to is not None:
        parts.append(f"<p>For the robot: the body is never driven for longer than {result.frame_bound} ticks "
                     f"({result.frame_bound / 0.6:.1f} ms) on an unloaded or freeing foot while every link delivers "
                     f"within {tfs.parameter.text(tfs.holds_up_to)}"
                     + (f"; from {tfs.parameter.text(tfs.fails_from)} on it can be" if tfs.fails_from else "")
                     + "." + (" The paper's 120 Hz sensing is one period, 8.3 ms (5 ticks)." if is_builtin_dante(network)
                              else "") + "</p>")
    if result.links:
        from gaitnet.margins_command import link_marks
        diagram, _ = render(network, out / "margins.svg", marks=link_marks(result))
        broken = sorted((m for m in result.links if m.fails_from is not None), key=lambda m: m.holds_up_to or 0)
        rows = "".join(f"<tr><td><code>{html.escape(m.parameter.name[5:])}</code></td>"
                       f"<td>{html.escape(margin_text(m))}</td><td><code>{html.escape(m.property)}</code></td></tr>"
                       for m in broken)
        parts.append(f"<h3>Each link alone</h3><p class='note'>One link's latency raised, every other at its "
                     f"default; {len(result.links) - len(broken)} of {len(result.links)} links keep every property "
                     f"up to {result.links[0].parameter.text(result.links[0].parameter.high)}. Links drawn red "
                     "break below 4x the default latency.</p>"
                     f"<table id='link-margins'><tr><th>link</th><th>margin</th><th>first to break</th></tr>{rows}"
                     f"</table><img id='margins-diagram' src='{diagram.name}' alt='links coloured by margin'>")
    sections.append("".join(parts))


def _deadlocks(r: _Report) -> None:
    """Where deadlock freedom ends: atomic budgets breadth-first, delayed ones depth-first, drawn."""
    network, out, quick, log, summary, sections = r.network, r.out, r.quick, r.log, r.summary, r.sections
    cells = deadlock_grid(network, log, range(5), range(2 if quick else 3), QUICK_DEEP_SECONDS if quick else None)
    summary["deadlocks"] = [{k: c[k] for k in ("links", "faults", "how", "verdict")} for c in cells]
    rows = "".join(f"<tr><td>{c['links']}</td><td>{c['faults']}</td><td>{html.escape(c['how'])}</td>"
                   f"<td class='{_cell_class(c['verdict'])}'>{html.escape(c['verdict'])}</td></tr>" for c in cells)
    parts = ["<h2>Deadlock findings</h2><p class='note'>no-deadlock at every budget: atomic links "
             "breadth-first (exhaustive where it holds, shortest runs where it fails), delayed links "
             "depth-first, which reaches the deep deadlocks breadth-first search cannot.</p>"
             f"<table id='deadlocks'><tr><th>links</th><th>fault budget</th><th>search</th><th>verdict</th></tr>"
             f"{rows}</table>"]
    meaning = {"atomic": "A reachable state where no behavior, link or plant command can act: the robot "
                         "stands and walks no more until the operator restarts the cycle.",
               "delayed": "Found with signals that may wait arbitrarily long on their wires: a run where a "
                          "delivery arrives after the step it belonged to. Whether the real latencies allow "
                          "it is the timed verdicts' question (no-deadlock in the table above)."}
    for links in ("atomic", "delayed"):
        found = next((c for c in cells if c["links"] == links and c["path"] is not None), None)
        if found is None:
            continue
        image = f"images/deadlock-{links}.png"
        plot_path(network, found["system"], found["path"], out / image,
                  f"no-deadlock fails, {links} links, fault budget {found['faults']}")
        parts.append(f"<h3>{links} links, fault budget {found['faults']}: {len(found['path']) - 1} steps</h3>"
                     f"<p>{html.escape(meaning[links])}</p><img class='counterexample' src='{image}' "
                     f"alt='deadlock, {links} links'>")
    sections.append("".join(parts))


def _simulation(r: _Report) -> None:
    network, out, summary, sections = r.network, r.out, r.summary, r.sections
    plant = AbstractFramewalker(network)
    legs = network.robot.legs
    # a slip on a leg of the first frame's far end and a bump on another leg, on robots of any size
    slip_leg, bump_leg = legs[-3 % len(legs)], legs[-2 % len(legs)] if len(legs) > 1 else legs[0]
    faults = [ScheduledFault(30.0, "slip", slip_leg), ScheduledFault(100.0, "bump", bump_leg)]
    samples: list = []
    run = run_traced(network, plant, CompileOptions(faults=2), FIFO(), faults, until=SIMULATED_S * TICKS_PER_SECOND,
                     tool_version=__version__, on_event=lambda e, s: samples.append((e.time, s)),
                     stop=stop_check())
    samples.insert(0, (0, run.system.initial))
    plot_run(network, run.system, samples, run.result.time, out / "simulation.png",
             plant.timings()["lift_height"], f"{network.name}: ten minutes, a slip at 30 s and a bump at 100 s")
    write_atomic(out / "simulation.jsonl", run.text)
    period = run.result.step_period()
    summary["simulation"] = {"steps": run.result.steps, "seconds_per_step": period / TICKS_PER_SECOND if period else None,
                             "trace": "simulation.jsonl", "trace_sha256": run.sha256}
    stepless = "" if run.system.facts.steps else (" (the network declares no step, so none is counted: "
                                                   "docs/file-format.md)")
    sections.append(f"<h2>Simulation</h2><p>{run.result.steps} steps in {SIMULATED_S} s{stepless}"
                    + (f", {period / TICKS_PER_SECOND:.1f} s a step" + (" (paper: 72 s)" if is_builtin_dante(network) else "")
                       if period else "")
                    + ". The trace is <code>simulation.jsonl</code>; <code>gaitnet replay simulation.jsonl"
                    "</code> re-executes it.</p><img src='simulation.png' alt='simulation'>")


def _fuzzing(r: _Report) -> None:
    network, quick, summary, sections = r.network, r.quick, r.summary, r.sections
    from gaitnet.verify.fuzz.campaign import FuzzTarget, campaign
    plant = AbstractFramewalker(network)
    names = ("frame-safety", "leg-exclusion", "static-stability", "bump-response",   # the safety properties
             *(spec.name for spec in network.properties))                           # and the file's own
    target = FuzzTarget.for_names(network, plant, CompileOptions(faults=2), names, 150.0)
    fz = campaign(target, seconds=5 if quick else 20, seed=0)
    summary["fuzzing"] = {"schedules": fz.runs, "schedules_per_second": round(fz.rate),
                          "distinct_states": len(fz.visited), "violated": fz.violated}
    found = (f"<b>{html.escape(fz.violated)} fails</b>: " + "; ".join(map(html.escape, fz.outcome.deviations))
             if fz.violated else "no violation found")
    sections.append(f"<h2>Fuzzing</h2><table id='fuzzing'><tr><th>schedules</th><th>per second</th>"
                    f"<th>distinct states</th><th>result</th></tr><tr><td>{fz.runs:,}</td><td>{fz.rate:,.0f}</td>"
                    f"<td>{len(fz.visited):,}</td><td>{found}</td></tr></table>")


def _cosimulation(r: _Report) -> None:
    network, out, quick, log, summary, sections = r.network, r.out, r.quick, r.log, r.summary, r.sections
    from gaitnet.verify.cosim import SCENARIOS, CoSimulation
    runs = ([("flat", 1.5), ("leg-bump", 0.9), ("slag-heap", 1.5)] if quick else
            [("flat", 3.0), ("leg-bump", 0.9), ("pitch-raise", 3.0), ("slag-heap", 5.0),
             ("spurr-tipover", 1.5)])
    rows, plots, results = [], [], {}
    for name, minutes in runs:
        log(f"co-simulating '{name}' for {minutes:g} minutes")
        result = CoSimulation(network, SCENARIOS[name]).run(minutes * 60)
        info = result.as_dict()
        summary.setdefault("cosim", {})[name] = info
        results[name] = info
        bump = info["bump_reaction_s_max"]
        bands = "<br>".join(html.escape(f"{b['band']}: {b['total_s']} s ({b['sustained_s']} s in excursions "
                                        f"over {b['transient_s']:g} s)") for b in info["truth"]["posture_bands"])
        rows.append(f"<tr><td>{name}</td><td>{info['simulated_minutes']}</td><td>{info['speed_m_per_min']}</td>"
                    f"<td>{info['steps']}</td><td>{info['step_period_s'] or '—'}</td>"
                    f"<td>{info['max_abs_roll_deg']}</td><td>{info['max_abs_pitch_deg']}</td>"
                    f"<td>{bump if bump is not None else '—'}</td>"
                    f"<td>{html.escape(result.tipped or result.stalled or 'no')}</td>"
                    f"<td>{info['truth'].get('tip_warning_s') or '—'}"
                    f"{' (' + str(info['tip_lead_s']) + ')' if info.get('tip_lead_s') is not None else ''}</td>"
                    f"<td>{html.escape('; '.join(result.violations) or 'none')}</td>"
                    f"<td>{html.escape('; '.join(result.truth_violations) or 'none')}</td>"
                    f"<td>{html.escape('; '.join(result.disagreements) or 'none')}</td>"
                    f"<td>{html.escape('; '.join(str(f) for f in result.findings) or 'none')}</td>"
                    f"<td>{bands}</td></tr>")
        plots.append(_cosim_plot(network, result, out / f"cosim-{name}.png", name))
    slag = results.get("slag-heap", {})
    bump = results.get("leg-bump", {})
    paper = "".join(f"<tr><td>{key}</td><td>{(bump if key.startswith('bump') else slag).get(key, '—')}</td>"
                    f"<td>{html.escape(text)}</td></tr>" for key, text in PAPER.items())
    against = ("<h3>Against the paper</h3><table id='paper'><tr><th>figure</th><th>simulated "
               "(slag-heap; bump: leg-bump)</th><th>paper</th></tr>" + paper + "</table>"
               if is_builtin_dante(network) else "")   # the paper's figures are Dante II's, of no other network
    sections.append("<h2>Co-simulation</h2><p class='note'>The checked network drives the pybullet "
                    "framewalker (docs/cosim.md). Roll is the inclinometer's; pitch is relative to the terrain "
                    "under the feet. Each property is monitored twice: on the controller's state (what it "
                    "believed) and on the physics alone (what happened); a disagreement is a finding. Bump "
                    "reactions are timed from the first physical contact.</p>"
                    "<table id='cosim'><tr><th>scenario</th><th>min</th><th>m/min</th><th>steps</th>"
                    "<th>s/step</th><th>|roll| max °</th><th>|pitch to the terrain| max °</th><th>bump reaction s</th>"
                    "<th>tipped / stalled</th><th>tip warning s (lead s)</th><th>controller monitors</th>"
                    "<th>physics monitors</th><th>disagreements</th><th>findings (physics)</th>"
                    "<th>time out of each posture band</th></tr>" + "".join(rows) + "</table>"
                    + against + "".join(f"<img src='{p.name}' alt='co-simulation'>" for p in plots))


def build_report(network, out: Path, quick: bool, log, progress=None) -> dict:
    """Write the report; Ctrl-C stops after the stage that is running and writes what is done."""
    out.mkdir(parents=True, exist_ok=True)
    summary: dict = {"network": network.name, "variant": network.variant, "fingerprint": fingerprint(network),
                     "gaitnet": __version__}
    sections: list[str] = []

    from gaitnet.verify.cosim.master import cosim_refusal
    refusal = cosim_refusal(network)        # the physical framewalker's shape, asked of the co-simulation
    r = _Report(network, out, quick, log, summary, sections)
    stages = [("rendering the wiring diagram", _wiring), ("checking every property", _verdicts),
              ("searching the timing margins", _margins)]
    if len(network.robot.frames) == 2:
        stages += [("simulating ten minutes with a slip and a bump", _simulation), ("fuzzing", _fuzzing)]
    not_run = None
    if refusal is None and has_pybullet():
        stages.append(("co-simulating", _cosimulation))
    elif refusal is None:
        not_run = "pybullet is not installed: pip install pybullet."
    else:
        not_run = summary["cosim_not_run"] = refusal
    interrupted = None
    for i, (words, stage) in enumerate(stages):
        log(words)
        if progress is not None:
            progress(i, len(stages), words)
        try:
            stage(r)
        except STOPPED:
            interrupted = words
            break
        except NetworkError as err:     # the network cannot run this stage (a Zeno loop, say): a finding, shown
            summary.setdefault("stages_failed", {})[words] = printable(str(err))
            sections.append(f"<h2>{html.escape(words.capitalize())}</h2><p class='note'>This stage could not "
                            f"run on this network: {html.escape(printable(str(err)))}</p>")
            log(f"  {words}: could not run: {printable(str(err))}")
        if ctrl_c_pending():            # its KeyboardInterrupt was lost in a callback: stop here all the same
            interrupted = words
            break
    if not_run is not None and interrupted is None:
        sections.append(f"<h2>Co-simulation</h2><p class='note'>Not run: {html.escape(not_run)}</p>")
    if progress is not None and interrupted is None:
        progress(len(stages), len(stages), "done")
    summary["interrupted"] = interrupted
    banner = (f"<p class='note' id='interrupted'><b>Interrupted while {html.escape(interrupted)}</b>: this report "
              "holds the stages finished before it.</p>" if interrupted else "")
    title = f"gaitnet report: {network.name}" + (f" ({network.variant})" if network.variant else "")
    page = (f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{html.escape(title)}</title>"
            f"<style>{STYLE}</style></head><body><h1>{html.escape(title)}</h1>"
            f"<p class='note'>network fingerprint {fingerprint(network)[:16]}, gaitnet {__version__}</p>"
            + banner + "".join(sections) + LOADED_SCRIPT + "</body></html>\n")
    write_atomic(out / "index.html", page)
    write_atomic(out / "summary.json", json.dumps(summary, indent=2, default=str) + "\n")
    return summary


def _cosim_plot(network, result, path: Path, name: str) -> Path:
    from gaitnet.plots import plot_cosim, save_figure
    return save_figure(plot_cosim(network, result, f"{name}: leg extensions (inner frame dotted), events marked"),
                       path)


def add_report_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("-o", "--output", default="report", metavar="DIR", help="folder to write (default report/)")
    p.set_defaults(output_folders=("output",))
    p.add_argument("--quick", action="store_true", help="smaller budgets and shorter runs (about a minute)")


def run_report(args: argparse.Namespace) -> int:
    network = network_from_arguments(args)
    out = Path(args.output)
    start = time.perf_counter()
    bar = ProgressBar("report", 1, "stages")
    if bar.enabled:
        log = lambda text: None  # noqa: E731 - the bar names the stage
    else:
        log = lambda text: print(f"  {text}", file=sys.stderr)  # noqa: E731

    def progress(done: int, total: int, words: str) -> None:
        bar.total = total
        bar.update(done, words)

    summary = build_report(network, out, args.quick, log, progress)
    bar.close()
    if summary["interrupted"]:
        print(f"interrupted while {summary['interrupted']}; the stages before it are in {out / 'index.html'}")
        return CUT_SHORT
    print(f"report written to {out / 'index.html'} ({time.perf_counter() - start:.0f} s); open it in a browser")
    return HOLDS
