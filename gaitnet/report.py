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
from pathlib import Path

from network import render, write_atomic
from plant import AbstractFramewalker
from semantics.compile import CompileOptions
from semantics.policy import FIFO
from semantics.schedule import ScheduledFault
from semantics.trace import run_traced

from . import __version__
from .exitcodes import HOLDS
from .loading import has_pybullet, network_from_arguments
from .plots import plot_run
from .verification_doc import MEANING, verdict_grid

STYLE = """
body { font-family: Helvetica, Arial, sans-serif; margin: 2em auto; max-width: 1150px; color: #222; }
h1 { margin-bottom: 0.2em; } h2 { border-bottom: 1px solid #ccc; padding-bottom: 0.2em; margin-top: 1.6em; }
table { border-collapse: collapse; margin: 0.8em 0; font-size: 0.9em; }
td, th { border: 1px solid #ccc; padding: 0.3em 0.6em; text-align: left; vertical-align: top; }
td.holds { background: #e8f5e9; } td.fails { background: #ffebee; font-weight: bold; } td.open { background: #fff8e1; }
img { max-width: 100%; border: 1px solid #eee; } .note { color: #555; font-size: 0.9em; }
"""


# records on the page how many of its images a browser actually decoded (for the browser test)
LOADED_SCRIPT = ("<script>window.addEventListener('load', function () {"
                 "var all = document.images, ok = 0; for (var i = 0; i < all.length; i++) {"
                 "if (all[i].complete && all[i].naturalWidth > 0) ok++; }"
                 "document.body.setAttribute('data-images', ok + '/' + all.length); });</script>")


def _cell_class(text: str) -> str:
    return "holds" if text.startswith("holds") else "fails" if text.startswith("fails") else "open"


def build_report(network, out: Path, quick: bool, log) -> dict:
    out.mkdir(parents=True, exist_ok=True)
    summary: dict = {"network": network.name, "variant": network.variant, "fingerprint": network.fingerprint(),
                     "gaitnet": __version__}
    sections: list[str] = []

    log("rendering the wiring diagram")
    diagram, warning = render(network, out / "wiring.svg")
    summary["diagram"] = diagram.name
    sections.append("<h2>Wiring</h2><p class='note'>Exhibit links end in an open circle, inhibit links in a "
                    f"filled circle.</p><img id='diagram' src='{diagram.name}' alt='wiring diagram'>"
                    + (f"<p class='note'>{html.escape(warning)}</p>" if warning else ""))

    log("checking every property")
    budgets = (0, 1) if quick else (0, 1, 2)
    columns, cells, figures = verdict_grid(network, out, "images", 5_000 if quick else 20_000, log, budgets)
    summary["verdicts"] = {"columns": columns, "cells": cells}
    rows = "".join(f"<tr><td><code>{html.escape(name)}</code><br><span class='note'>{html.escape(MEANING.get(name, ''))}"
                   f"</span></td>" + "".join(f"<td class='{_cell_class(t)}'>{html.escape(t)}</td>" for t in texts)
                   + "</tr>" for name, texts in cells.items())
    head = "".join(f"<th>{html.escape(c)}</th>" for c in columns)
    sections.append("<h2>Verdicts</h2><p class='note'>Atomic-link searches are exhaustive; delayed-link searches "
                    "are bounded, so 'not violated' there is not a proof. See docs/verification.md.</p>"
                    f"<table id='verdicts'><tr><th>property</th>{head}</tr>{rows}</table>")
    if figures:
        parts = ["<h2>Counterexamples</h2>"]
        for f in figures:
            parts.append(f"<h3>{html.escape(f['property'])}, {f['links']} links, fault budget {f['faults']}</h3>"
                         f"<p>{html.escape(f['meaning'])}</p><img class='counterexample' src='{f['image']}' "
                         f"alt='counterexample to {html.escape(f['property'])}'>")
        sections.append("".join(parts))
        summary["counterexamples"] = figures

    if len(network.robot.frames) == 2:
        log("simulating ten minutes with a slip and a bump")
        plant = AbstractFramewalker(network)
        legs = network.robot.legs
        faults = [ScheduledFault(30.0, "slip", legs[-3]), ScheduledFault(100.0, "bump", legs[-2])]
        samples: list = []
        run = run_traced(network, plant, CompileOptions(faults=2), FIFO(), faults, until=600 * 600,
                         tool_version=__version__, on_event=lambda e, s: samples.append((e.time, s)))
        samples.insert(0, (0, run.system.initial))
        plot_run(network, run.system, samples, run.result.time, out / "simulation.png",
                 plant.timings()["lift_height"], f"{network.name}: ten minutes, a slip at 30 s and a bump at 100 s")
        write_atomic(out / "simulation.jsonl", run.text)
        period = run.result.step_period()
        summary["simulation"] = {"steps": run.result.steps, "seconds_per_step": period / 600 if period else None,
                                 "trace": "simulation.jsonl", "trace_sha256": run.sha256}
        sections.append(f"<h2>Simulation</h2><p>{run.result.steps} steps in 600 s"
                        + (f", {period / 600:.1f} s a step (paper: 72 s)" if period else "")
                        + ". The trace is <code>simulation.jsonl</code>; <code>gaitnet replay simulation.jsonl"
                        "</code> re-executes it.</p><img src='simulation.png' alt='simulation'>")

        log("fuzzing")
        from verify.fuzzing import FuzzTarget, campaign
        names = ("frame-safety", "leg-exclusion", "static-stability", "bump-response")
        target = FuzzTarget.for_names(network, plant, CompileOptions(faults=2), names, 150.0)
        fz = campaign(target, seconds=5 if quick else 20, seed=0)
        summary["fuzzing"] = {"schedules": fz.runs, "schedules_per_second": round(fz.rate),
                              "distinct_states": len(fz.visited), "violated": fz.violated}
        found = (f"<b>{html.escape(fz.violated)} fails</b>: " + "; ".join(map(html.escape, fz.outcome.deviations))
                 if fz.violated else "no violation found")
        sections.append(f"<h2>Fuzzing</h2><table id='fuzzing'><tr><th>schedules</th><th>per second</th>"
                        f"<th>distinct states</th><th>result</th></tr><tr><td>{fz.runs:,}</td><td>{fz.rate:,.0f}</td>"
                        f"<td>{len(fz.visited):,}</td><td>{found}</td></tr></table>")

    is_dante = {"move_frame", "free_foot", "contact_foot"} <= {b.type for b in network.behaviors()}
    if is_dante and has_pybullet():
        from verify.cosim import SCENARIOS, CoSimulation
        rows, plots = [], []
        for name, minutes in (("flat", 1.5 if quick else 3.0), ("leg-bump", 0.9)):
            log(f"co-simulating '{name}' for {minutes:g} minutes")
            result = CoSimulation(network, SCENARIOS[name]).run(minutes * 60)
            info = result.as_dict()
            summary.setdefault("cosim", {})[name] = info
            rows.append(f"<tr><td>{name}</td><td>{info['speed_m_per_min']}</td><td>{info['steps']}</td>"
                        f"<td>{info['max_abs_roll_deg']}</td><td>{info['max_abs_pitch_deg']}</td>"
                        f"<td>{info['bump_reaction_s_max'] if info['bump_reaction_s_max'] is not None else '—'}</td>"
                        f"<td>{html.escape(result.tipped or 'no')}</td><td>{len(result.violations)}</td></tr>")
            plots.append(_cosim_plot(network, result, out / f"cosim-{name}.png", name))
        sections.append("<h2>Co-simulation</h2><p class='note'>Early version: see docs/cosim.md.</p>"
                        "<table id='cosim'><tr><th>scenario</th><th>m/min (paper 0.51)</th><th>steps</th>"
                        "<th>|roll| max °</th><th>|pitch| max °</th><th>bump reaction s (paper &lt; 0.5)</th>"
                        "<th>tipped</th><th>violations</th></tr>" + "".join(rows) + "</table>"
                        + "".join(f"<img src='{p.name}' alt='co-simulation'>" for p in plots))
    elif is_dante:
        sections.append("<h2>Co-simulation</h2><p>pybullet is not installed: pip install pybullet.</p>")

    title = f"gaitnet report: {network.name}" + (f" ({network.variant})" if network.variant else "")
    page = (f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{html.escape(title)}</title>"
            f"<style>{STYLE}</style></head><body><h1>{html.escape(title)}</h1>"
            f"<p class='note'>network fingerprint {network.fingerprint()[:16]}, gaitnet {__version__}</p>"
            + "".join(sections) + LOADED_SCRIPT + "</body></html>\n")
    write_atomic(out / "index.html", page)
    write_atomic(out / "summary.json", json.dumps(summary, indent=2, default=str) + "\n")
    return summary


def _cosim_plot(network, result, path: Path, name: str) -> Path:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from .plots import save_figure
    fig, ax = plt.subplots(figsize=(11, 3.5))
    times = [t / 60 for t, _ in result.samples]
    first = list(network.robot.frames.values())[0]
    for leg in network.robot.legs:
        ax.plot(times, [h[leg] for _, h in result.samples], linestyle=":" if leg in first else "-", label=f"leg {leg}")
    for t, leg, reaction in result.bumps:
        ax.axvline(t / 60, color="#b71c1c", linewidth=0.8)
    ax.set_title(f"{name}: foot heights (inner frame dotted), bumps marked")
    ax.set_xlabel("time (min)")
    ax.set_ylabel("m above terrain")
    ax.legend(ncol=8, fontsize=7)
    return save_figure(fig, path)


def add_report_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("-o", "--output", default="report", metavar="DIR", help="folder to write (default report/)")
    p.add_argument("--quick", action="store_true", help="smaller budgets and shorter runs (about a minute)")


def run_report(args: argparse.Namespace) -> int:
    network = network_from_arguments(args)
    out = Path(args.output)
    start = time.perf_counter()
    log = lambda text: print(f"  {text}", file=sys.stderr)  # noqa: E731
    build_report(network, out, args.quick, log)
    print(f"report written to {out / 'index.html'} ({time.perf_counter() - start:.0f} s); open it in a browser")
    return HOLDS
