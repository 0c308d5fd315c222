"""Writes docs/verification.md: what the paper's design does and does not guarantee.

    python -m gaitnet.verification_doc [--out docs] [--delayed-states N] [--scaling bench/scaling-rows.json --scaling-seconds 20]

It checks every library property of the built-in Dante II network under atomic
and delayed links and fault budgets 0, 1 and 2, draws the first counterexample
of each failing property, and runs the mutation analysis (each signal link
removed in turn). Everything in the page is computed by this script from the
current code, so the page can be regenerated whenever the semantics change.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
import time
from pathlib import Path

from gaitnet.network import dante2, write_atomic
from gaitnet.plant import AbstractFramewalker
from gaitnet.semantics.compile import CompileOptions, compile_network
from gaitnet.semantics.context import TICKS_PER_SECOND
from gaitnet.network import fingerprint
from gaitnet.network.dante2 import VARIANTS
from gaitnet.verify.front_door import CheckOptions, Checker, check as check_at_the_door
from gaitnet.verify.results import Limits, ResultKind, StopReason
from gaitnet.verify.explicit.mutation import mutants
from gaitnet.verify.properties.selection import Asked, select
from gaitnet.verify.properties.library import DEFAULT, LIBRARY, library_property

from gaitnet.plots import plot_path
from gaitnet.verify.properties.evidence import TIMED_FRAME_SAFETY

KINDS = ("slip", "bump", "crumble")
MEANING = {
    "physical-frame-safety": "the body is never driven on a foot that does not carry it, nor with a moving foot on "
                             "the ground (physical: the plant's variables and the actuator commands)",
    "physical-leg-exclusion": "no leg is ever told to go up and down at once (physical)",
    "frame-safety": "the controller never drives the body while a reflex has a reason to pause it "
                    "(controller-level: what the controller believes)",
    "leg-exclusion": "a leg is never driven by its stand and its step behaviors at once",
    "static-stability": "one frame always stands on all its legs (physical)",
    "gait-order": "the walk cycle passes one phase at a time, alternating frames",
    "no-deadlock": "the controller and plant can always move",
    "walk-liveness": "the robot keeps completing steps (weak fairness, finitely many faults)",
    "bump-response": "a bumped leg is lifted and the body paused at once",
}
FAILURE_MEANING = {
    ("gait-order", "atomic"): (
        "lower_legs starts on the *sensed* end of the stroke and may release the feet in the same instant, "
        "before move_frame has signalled done. The lowering feet then inhibit move_frame (contact_foot's "
        "`lowering`), so move_frame finishes only after the feet are down and sit_still has begun: for a "
        "moment two phases are active, and move_frame's late `done` engages lower_legs again, so it waits "
        "through the next step already engaged. The robot still walks (walk-liveness holds, and FIFO runs "
        "in the engine never take this order), but the cycle is not the clean sequence the paper narrates."),
    ("leg-exclusion", "delayed"): (
        "raise_legs engages a free foot, which exhibits at once, while its `free` inhibition of the same "
        "leg's contact_foot is still on the wire: for one latency both behaviors exhibit. The leg cannot "
        "move in that window (contact_foot has nothing to lower), so it is a property of the wiring, not a "
        "hazard to the robot."),
    ("gait-order", "delayed"): (
        "raise_legs's `go` to turn_frame is still on the wire through the whole stroke; it arrives while lower_legs is already lowering the feet, so turn_frame engages after the step has ended and is still engaged when sit_still begins: a body-motion phase and the sit phase at once. Under the real timing the signal arrives within one latency (8.3 ms), long before a stroke ends, and the timed verdicts decide gait-order *holds*."),
    ("bump-response", "delayed"): (
        'The reaction is one delivery late: in the bumped state free_foot[0] already asserts `freeing`, but its inhibition of move_frame is still on the wire, so the drive is still commanded. The timed verdicts fail it too and bound the delay: unsafe-motion, at most one latency.'),
    ("no-deadlock", "delayed"): (
        "Found by depth-first search (`gaitnet check --links delayed --search dfs`), far beyond the reach of "
        "the breadth-first search, which the table's other delayed cells use. The robot walks several steps; "
        "then a `release` pulse that lower_legs sent to a free foot at the end of one step is still on the "
        "wire when raise_legs sends the next step's `free`. It arrives second, so the free foot is released "
        "before it ever raises its leg; raise_legs waits for that leg to clear and nothing else can happen. "
        "The run needs a delivery to wait for a whole step phase, which the real timing rules out: the timed "
        "verdicts below decide no-deadlock *holds* under delayed links with their latencies."),
    ("frame-safety", "delayed"): (
        "The untimed search lets a delivery wait arbitrarily long. Here free_foot[0]'s `free` inhibition has "
        "not reached contact_foot[0] by the time leg 0 has been raised, so contact_foot lowers it again, the "
        "foot touches down and free_foot is freeing while the drive runs. Under the real timing (a latency of "
        "8.3 ms against 1.5 s leg motions) this run cannot happen: the untimed checker has no clocks, so a "
        "delayed-link counterexample reads as *possible if a signal can be slower than a leg motion*; "
        "`check --timed` decides it with the timing (docs/timed.md). The timed "
        "hazard that does exist, the drive running for one latency after a slip, is shown by the engine in "
        "`tests/semantics/test_walk.py`."),
}


def system(network, links: str, faults: int, timed: bool = False):
    timing = {"latency_min": 1 / TICKS_PER_SECOND, "jitter": 0.1} if timed else {}
    return compile_network(network, AbstractFramewalker(network),
                           CompileOptions(links=links, faults=faults, fault_kinds=KINDS, **timing))


def property_names(network) -> list[str]:
    """The properties a report's tables have rows for: the library's defaults, then the file's own."""
    return [*DEFAULT, *(spec.name for spec in network.properties)]


def meaning(network, name: str) -> str:
    """A property's one-line meaning: the library's words, or the file's own doc (or its text)."""
    if name in MEANING:
        return MEANING[name]
    spec = next((s for s in network.properties if s.name == name), None)
    return "" if spec is None else (spec.doc or spec.kind)


def is_builtin_dante(network) -> bool:
    """The built-in Dante II network in one of its variants (its fingerprint, not its names): the only
    network the hand-written explanations below are about."""
    return fingerprint(network) in {fingerprint(dante2(v)) for v in VARIANTS}


def failure_meaning(network, ts, key: tuple[str, str], path) -> str:
    """What a counterexample shows, in words about this network: the explanation written for Dante II
    where the network is Dante II, else what the run's last firings were (its own nodes' commands)."""
    if is_builtin_dante(network) and key in FAILURE_MEANING:
        return FAILURE_MEANING[key]
    steps = [ts.commands[c].name for c, _ in path[1:]]
    last = "; ".join(steps[-4:])
    return (f"A run of {len(steps)} steps with {key[1]} links ends in a state where {key[0]} does not hold; "
            f"its last firings: {last}. The timeline shows every behavior's state along it.")


def verdict_grid(network, out: Path, image_dir: str, delayed_states: int, log, budgets=(0, 1, 2),
                 modes=("atomic", "delayed"), deep_seconds: float | None = None
                 ) -> tuple[list[str], dict[str, list[str]], list[dict]]:
    """Every library property under each link mode and fault budget: column titles, one text per
    cell, and the first counterexample of each failing property drawn into ``out/image_dir``."""
    columns = [f"{links}, {f} fault{'s' if f != 1 else ''}" for links in modes for f in budgets]
    cells: dict[str, list[str]] = {n: [] for n in property_names(network)}
    figures: list[dict] = []
    drawn = set()
    for links in modes:
        for faults in budgets:
            start = time.perf_counter()
            ts = system(network, links, faults)
            props = select(network, ts, Asked())          # the library's defaults and the file's own
            limit = None if links == "atomic" else delayed_states
            report = check_at_the_door(network, ts, props, Limits(max_states=limit), CheckOptions())
            if report.stop is StopReason.INTERRUPTED:
                raise KeyboardInterrupt   # the checker kept its partial search; the grid stops here
            log(f"  {links} links, {faults} faults: {report.states:,} states, {time.perf_counter() - start:.1f} s")
            for r in report.results:
                if r.verdict == "vacuous":
                    text = f"vacuous: {r.vacuous}"
                elif r.holds is True:
                    text = "holds" + (f" (worst {r.worst_seconds:g} s)" if r.worst_seconds is not None else "")
                elif r.holds is False:
                    text = f"fails ({r.depth} steps)"
                    key = (r.name, links)
                    if key not in drawn:
                        drawn.add(key)
                        image = f"{image_dir}/cex-{r.name}-{links}.png"
                        plot_path(network, ts, r.path, out / image,
                                  f"{r.name} fails, {links} links, fault budget {faults}", r.loop_start)
                        figures.append({"property": r.name, "links": links, "faults": faults, "image": image,
                                        "meaning": failure_meaning(network, ts, key, r.path),
                                        "steps": [ts.commands[c].name for c, _ in r.path[1:]]})
                elif links == "delayed" and r.name in DEEP:
                    text = _deep(network, ts, r, faults, out, image_dir, drawn, figures,
                                 deep_seconds or DEEP_SECONDS)
                else:
                    text = f"undecided (breadth-first search cut at {report.states:,} states)"
                cells[r.name].append(text)
    return columns, cells, figures


TIMED_NAMES = DEFAULT + (TIMED_FRAME_SAFETY,)
BOUNDS = ("bump-clear", "unsafe-motion", "slip-stop")


def timed_grid(network, log, budgets=(0, 1, 2), links="delayed", bounds=BOUNDS):
    """The timed model (latency 1 tick to one sensing period, motions +-10 %) per fault budget:
    column titles, one text per property cell, one per bound cell."""
    columns = [f"timed, {links}, {f} fault{'s' if f != 1 else ''}" for f in budgets]
    cells: dict[str, list[str]] = {n: [] for n in (*property_names(network), TIMED_FRAME_SAFETY)}
    wanted = list(bounds)
    bounds: dict[str, list[str]] = {n: [] for n in wanted}
    for faults in budgets:
        start = time.perf_counter()
        ts = system(network, links, faults, timed=True)
        props = select(network, ts, Asked())
        report = check_at_the_door(network, ts, props, Limits(), CheckOptions(checker=Checker.TIMED, bounds=tuple(wanted)))
        log(f"  timed, {links} links, {faults} faults: {report.states:,} symbolic states, "
            f"{time.perf_counter() - start:.1f} s")
        tps = ts.ticks_per_second
        for r in report.results:
            if r.kind == ResultKind.PROPERTY and r.name in cells:
                text = r.verdict
                if r.run is not None:
                    text += f" ({len(r.run.commands)} steps, {r.run.end / tps:.3f} s)"
                cells[r.name].append(text)
            elif r.kind == ResultKind.BOUND and r.name in bounds:
                if r.value_ticks is None:
                    bounds[r.name].append(r.note or "-")
                elif r.lower_ticks == 0:
                    bounds[r.name].append(f"at most {r.value_ticks / tps * 1000:g} ms")
                elif r.lower_ticks is not None:
                    bounds[r.name].append(f"{r.lower_ticks / tps * 1000:g}-{r.value_ticks / tps * 1000:g} ms")
                else:
                    bounds[r.name].append(f"{r.value_ticks / tps * 1000:g} ms")
        done = budgets.index(faults) + 1
        for name in cells:
            if len(cells[name]) < done:
                cells[name].append("-")
        for name in bounds:
            if len(bounds[name]) < done:
                bounds[name].append("not defined")
    return columns, cells, bounds


def timed_table(log, budgets=(0, 1, 2)) -> list[str]:
    columns, cells, bounds = timed_grid(dante2(), log, budgets)
    rows = _rows(columns, cells, TIMED_NAMES)
    rows += ["", "| bound (sup) | " + " | ".join(columns) + " |", "|" + "---|" * (len(columns) + 1)]
    for name in BOUNDS:
        rows.append(f"| `{name}` | " + " | ".join(bounds[name]) + " |")
    return rows


def _bounds_reading(rows: list[str]) -> str:
    """What the bound cells mean: every bound exact, or which were left as ranges."""
    cells = [c for r in rows if r.startswith("| `") for c in r.split("|")[2:] if c.strip().endswith("ms")]
    if any("at most" in c or re.search(r"\d-\d", c) for c in cells):
        return ("A bound written as a range or \"at most\" was not attained exactly: the zone-graph search gives "
                "its upper end, a confirmed timed run its lower.")
    return ("Every bound given is exact: a timed run attains the upper bound the zone graph proves "
            "(docs/timed.md, \"How verdicts are reached\", says which search settled each).")


def _rows(columns: list[str], cells: dict[str, list[str]], names) -> list[str]:
    """A markdown table of verdict cells, failures in bold."""
    rows = ["| property | " + " | ".join(columns) + " |", "|" + "---|" * (len(columns) + 1)]
    for name in names:
        rows.append(f"| `{name}` | " + " | ".join(t.replace("fails", "**fails**") for t in cells[name]) + " |")
    return rows


def turning_table(out: Path, log) -> list[str]:
    columns, cells, _ = verdict_grid(dante2("turning"), out, "images/turning", 0, log, modes=("atomic",))
    return _rows(columns, cells, DEFAULT)


def deadlock_grid(network, log, atomic=range(5), delayed=range(3), deep_seconds: float | None = None) -> list[dict]:
    """no-deadlock at each budget: atomic links breadth-first (shortest counterexamples, exhaustive
    where it holds), delayed links depth-first (the deadlocks lie far beyond breadth-first reach).
    One entry per cell: links, faults, how it was decided, the verdict in words, the system and
    the counterexample path (None where it holds or is undecided)."""
    cells = []
    for links, faults in [("atomic", f) for f in atomic] + [("delayed", f) for f in delayed]:
        ts = system(network, links, faults)
        prop = library_property("no-deadlock", network, ts)
        start = time.perf_counter()
        if links == "atomic":
            report = check_at_the_door(network, ts, [prop], Limits(), CheckOptions())
            how = "breadth-first, exhaustive"
        else:
            report = check_at_the_door(network, ts, [prop], Limits(timeout=deep_seconds or DEEP_SECONDS),
                                       CheckOptions(checker=Checker.DFS))
            how = "depth-first"
        how += ", symmetry-reduced" if _symmetry_reduced(report) else ""
        r = report.results[0]
        log(f"  no-deadlock, {links} links, {faults} faults: {r.verdict}, {time.perf_counter() - start:.1f} s")
        verdict = {"holds": f"holds ({report.states:,} states)", "fails": f"fails ({r.depth} steps)"}.get(
            r.verdict, f"undecided ({report.reason})")
        cells.append({"links": links, "faults": faults, "how": how, "verdict": verdict, "system": ts,
                      "path": r.path if r.holds is False else None})
    return cells


def _symmetry_reduced(report) -> bool:
    """The front door applied the leg symmetry (its reductions say so)."""
    return any(step.startswith("symmetry:") for step in report.reductions)


def deadlock_findings(out: Path, log) -> list[str]:
    """The Deadlock findings section of docs/verification.md, with the atomic-link deadlock drawn."""
    network = dante2()
    rows = ["| links | fault budget | search | verdict |", "|---|---|---|---|"]
    figure: list[str] = []
    for cell in deadlock_grid(network, log):
        rows.append(f"| {cell['links']} | {cell['faults']} | {cell['how']} | {cell['verdict']} |")
        path, ts, faults = cell["path"], cell["system"], cell["faults"]
        if cell["links"] == "atomic" and path is not None and not figure:
            image = "images/cex-no-deadlock-atomic.png"
            plot_path(network, ts, path, out / image, f"no-deadlock fails, atomic links, fault budget {faults}")
            figure = ["", f"The atomic-link deadlock at fault budget {faults}, {len(path) - 1} steps (shortest):", "",
                      "![the atomic-link deadlock](" + image + ")", "",
                      "move_frame's late `done` (the overlap gait-order reports) has re-engaged lower_legs; "
                      "while raise_legs raises the outer frame, the inner feet slip, lower_legs releases the "
                      "outer free feet and re-plants the inner ones, and sit_still ends its pause with raise_legs "
                      "already engaged, so no behavior has anything left to do. On the robot: it stands on all "
                      "eight feet and walks no more until the operator restarts the cycle. It takes four faults in "
                      "one step cycle.", "",
                      f"Steps: {'; '.join(ts.commands[c].name for c, _ in path[1:])}.", ""]
    return rows + figure


DEEP = ("no-deadlock",)      # undecided delayed-link cells that depth-first search is asked to decide
DEEP_SECONDS = 60.0


def _deep(network, ts, r, faults, out: Path, image_dir: str, drawn: set, figures: list,
          seconds: float = 60.0) -> str:
    """A cell breadth-first search left undecided, tried by depth-first search (which finds deep
    counterexamples, or decides the property if it exhausts the space within its limits)."""
    prop = library_property(r.name, network, ts)
    report = check_at_the_door(network, ts, [prop], Limits(timeout=seconds), CheckOptions(checker=Checker.DFS))
    found = report.results[0]
    if found.holds is True:
        return "holds (depth-first, exhaustive)"
    if found.holds is None:
        return f"undecided (breadth- and depth-first searches cut: {report.reason})"
    key = (r.name, "delayed")
    if key not in drawn:
        drawn.add(key)
        image = f"{image_dir}/cex-{r.name}-delayed-dfs.png"
        plot_path(network, ts, found.path, out / image,
                  f"{r.name} fails, delayed links, fault budget {faults} (depth-first search)")
        steps = [ts.commands[c].name for c, _ in found.path[1:]]
        figures.append({"property": r.name, "links": "delayed", "faults": faults, "image": image,
                        "meaning": failure_meaning(network, ts, key, found.path),
                        "steps": steps[:12] + [f"... {len(steps) - 24} steps ..."] + steps[-12:]})
    return f"fails ({found.depth} steps, found by depth-first search)"


def verdict_table(out: Path, delayed_states: int, log) -> tuple[list[str], list[str]]:
    columns, cells, drawn = verdict_grid(dante2(), out, "images", delayed_states, log)
    rows = _rows(columns, cells, DEFAULT)
    figures = []
    for f in drawn:
        figures += [f"### {f['property']}, {f['links']} links (fault budget {f['faults']})", "", f["meaning"], "",
                    f"![counterexample to {f['property']}]({f['image']})", "", f"Steps: {'; '.join(f['steps'])}.", ""]
    return rows, figures


def mutation_table(log) -> list[str]:
    base = dante2("turning")
    names = [n for n in DEFAULT]
    start = time.perf_counter()
    results = mutants(base, lambda n: system(n, "atomic", 1), names)
    log(f"  {len(results)} mutants, {time.perf_counter() - start:.1f} s")
    rows = ["| removed link | properties that fail |", "|---|---|"]
    for r in results:
        broken = [n for n in r.broken if n != "gait-order"]
        extra = " (and gait-order, which fails on the unmutated network too)" if "gait-order" in r.broken else ""
        text = ", ".join(f"`{n}`" for n in broken) or "none"
        if r.unknown:
            text += f"; undecided: {', '.join(r.unknown)}"
        rows.append(f"| `{r.link.source}` —{r.link.kind.value} ({r.link.port})→ `{r.link.target}` | {text}{extra} |")
    caught = sum(1 for r in results if [n for n in r.broken if n != "gait-order"])
    rows += ["", f"{caught} of {len(results)} removals break at least one property besides gait-order."]
    return rows


VERDICTS_READING = (
        "**Reading it.** With atomic links the paper's wiring guarantees, in the robot's own terms",
        "(physical-frame-safety, physical-leg-exclusion, static-stability: plant variables and actuator",
        "commands only), that the body is never driven on a foot that does not carry it nor with a moving",
        "foot on the ground, straight and turning (the turning table below), for every budget checked; and",
        "in the controller's terms frame-safety, leg-exclusion, deadlock freedom, the walk's liveness and an",
        "immediate bump response: the reflexes pause the body in the very state that gives them a reason to.",
        "A *vacuous* cell says nothing: bump-response with no fault budget, where no leg is ever bumped. The",
        "wiring does not guarantee the clean order of the walk cycle (see gait-order below), and deadlock",
        "freedom ends at four faults (docs/properties.md). With delayed links the",
        "guarantees that rest on an inhibition arriving in time are lost: leg-exclusion fails with no fault at",
        "all, for one latency, in a run that is also possible in real time; frame-safety fails too, but the",
        "counterexample the untimed search finds needs a signal slower than a leg motion (see below). Under",
        "real timing the drive runs for one latency after a slip before contact_foot's inhibition arrives",
        "(`tests/semantics/test_walk.py`). What the design does guarantee under delayed links is the",
        "atomic-link property up to the latency; the timed check below states and decides exactly that.",
)

TURNING_TEXT = (
        "The same checks of the `turning` variant (turn_frame turns 5° a step, so the turn drive runs and",
        "every inhibit into turn_frame matters), atomic links:",
)

TIMED_READING = (
        "**Reading it.** Under the real timing, with delayed links, the wiring *does* guarantee static",
        "stability, the walk-cycle order, deadlock freedom and the walk's liveness at every fault budget",
        "checked: the deadlocks SPIN finds in the untimed delayed-link model need a signal to wait",
        "longer than a leg motion, which the timing rules out. frame-safety as a state invariant fails (the",
        "drive runs on until contact_foot's inhibition arrives), and `timed-frame-safety` says by how much:",
        "the body is never commanded to move for longer than the bound in the table while a foot is",
        "unloaded or freeing; `unsafe-motion` is that worst case, and `slip-stop` the worst time from a slip",
        "under a moving body to the drive stopping. leg-exclusion fails for one latency whenever a foot is",
        "released. bump-response as a state invariant cannot hold with latency (the pause arrives one",
        "latency after the bump); `bump-clear` bounds the whole reaction.",
)

DEADLOCK_TEXT = (
        "no-deadlock where its verdict changes. With atomic links deadlock freedom holds up to three faults and",
        "ends at four. With untimed delayed links the model deadlocks at every budget, deep in a walk: a cell",
        "breadth-first search cannot decide, which depth-first search (`gaitnet check --search dfs`) decides in",
        "a fraction of a second. Under the real timing those runs are impossible (the timed verdicts above).",
)

MUTATIONS_TEXT = (
        "Each signal link of Dante II (with a turn of 5° a step, so that turn_frame's inhibitions matter) removed",
        "in turn, checked with atomic links and a fault budget of 1. The posture links break nothing because no",
        "property speaks of posture yet (the abstract plant's posture is three error bits).",
)


def growth(rows: list[dict], part: str) -> dict[int, tuple[float, float]]:
    """Per fault budget, between the smallest and the largest framewalker whose ``part`` search
    finished: the factor and the increment of the states per added pair of legs (geometric and
    arithmetic means), the two readings of exponential and of linear growth."""
    out: dict[int, tuple[float, float]] = {}
    for faults in sorted({r["faults"] for r in rows}):
        done = [r for r in rows if r["faults"] == faults and r[part].get("complete") and r[part].get("states")]
        if len(done) >= 2 and done[-1]["legs"] > done[0]["legs"]:
            pairs = (done[-1]["legs"] - done[0]["legs"]) / 2
            first, last = done[0][part]["states"], done[-1][part]["states"]
            out[faults] = (round((last / first) ** (1 / pairs), 2), round((last - first) / pairs))
    return out


def scaling_section(rows: list[dict], seconds: float) -> list[str]:
    """The section on how the cost grows, from ``bench/scaling.py --json``'s rows (each search
    limited to ``seconds``)."""
    def cell(part: dict, key: str) -> str:
        if "cut" in part:
            return "cut" + (f" ({part['states']:,})" if part.get("states") else "")
        value = part.get(key)
        return "-" if value is None else f"{value:,}" if isinstance(value, int) else f"{value:g}"
    text = ["| legs | budget | commands | states, symmetry | states, full | s, full | SPIN s to verdict | "
            "compile s | ms a command | timed zones | timed s | tck-reach s |", "|" + "---|" * 12]
    for r in rows:
        timed = r.get("timed") or {}
        tck = timed.get("tchecker") or {}
        text.append(f"| {r['legs']} | {r['faults']} | {r['commands']} | {cell(r['symmetry'], 'states')} | "
                    f"{cell(r['full'], 'states')} | {cell(r['full'], 'seconds')} | "
                    f"{cell(r['spin'], 'seconds_to_verdict')} | {r['compile_seconds']:g} | "
                    f"{r['compile_ms_per_command']:g} | {cell(timed, 'zones') if timed else ''} | "
                    f"{cell(timed, 'seconds') if timed else ''} | {cell(tck, 'seconds') if timed else ''} |")
    full, reduced = growth(rows, "full"), growth(rows, "symmetry")
    legs = sorted({r["legs"] for r in rows})
    small, large = min(rows, key=lambda r: r["commands"]), max(rows, key=lambda r: r["commands"])
    added = round(1000 * (large["compile_seconds"] - small["compile_seconds"])
                  / max(large["commands"] - small["commands"], 1), 1)
    factors = ", ".join(f"x{full[f][0]:g} at budget {f}" for f in full)
    steps = ", ".join(f"+{reduced[f][1]:,.0f} at budget {f}" for f in reduced)
    return [
        f"Framewalkers of {', '.join(map(str, legs))} legs with Dante II's wiring (`network.dante2.framewalker`),",
        "atomic links, every fault kind, frame-safety as the property (it holds, so every search is the",
        f"whole space), measured by `python bench/scaling.py --seconds {seconds:g}` in one run on this machine",
        f"kind (2 cores). Every search had {seconds:g} s; *cut* is a search that did not finish in it (SPIN's",
        "time to verdict includes generating and compiling its verifier, which is what runs out first).",
        "",
        *text,
        "",
        "**How it grows.** Unreduced, the reachable states roughly double with each added pair of legs",
        f"({factors}, per pair): while a frame is lifted or lowered, each of its legs' contact and free",
        "behaviors act in their own order, so the states count which of the frame's legs have already",
        "acted, an exponential in the legs of a frame, times what the faults add. With the leg symmetry",
        "only how many legs of each frame have acted (and been struck) matters, and the growth is linear",
        f"({steps} states per pair of legs): the reduction is what keeps larger robots checkable. The",
        "compiled core's compile time grows no faster than the model: a fixed part (the search itself)",
        f"plus about {added:g} ms for each command the model adds ({small['compile_seconds']:g} s for "
        f"{small['commands']} commands, {large['compile_seconds']:g} s for {large['commands']}). The timed column is the whole timed check",
        "at budget 0 and 1 (zones, with the symmetry where the timing allows it) and tck-reach on its",
        "export, given the same time.",
    ]


def _page(delayed_states: int, table: list[str], figures: list[str], turning: list[str], timed: list[str],
          mutations: list[str], deadlocks: list[str], scaling: list[str] | None = None) -> str:
    """The page: the generated tables between the texts that say how to read them."""
    meaning = [f"| `{n}` | {LIBRARY[n].doc} | {MEANING[n]} |" for n in DEFAULT]
    text = "\n".join([
        "# What the Dante II design guarantees",
        "",
        "This page is generated by `python -m gaitnet.verification_doc --scaling ROWS.json` from the current code; do not edit it",
        "by hand. It checks the built-in Dante II network (docs/dante2.md) composed with the abstract",
        "framewalker (docs/semantics.md §3), under both link modes and fault budgets 0, 1 and 2 (faults: slip,",
        "bump, crumble), with every property of docs/properties.md. Atomic-link searches are exhaustive (with",
        "the verified leg symmetry); untimed delayed-link searches are breadth-first and cut at "
        f"{delayed_states:,} stored states; a no-deadlock cell they do not decide is then searched",
        f"depth-first for {DEEP_SECONDS:g} s, and a cell neither search decides says *undecided*, never",
        "\"not violated\". Each cell says how it was decided. The timed columns decide the delayed-link model under its real timing",
        "(latency 1 tick to one 120 Hz sensing period per link, leg and drive motions within +-10 % of their",
        "nominal time): every cell there is exhaustive (docs/timed.md says how).",
        "",
        "| property | definition | what it means for the robot |",
        "|---|---|---|",
        *meaning,
        "",
        "## Verdicts",
        "",
        *table,
        "",
        *VERDICTS_READING,
        "",
        "## Turning",
        "",
        *TURNING_TEXT,
        "",
        *turning,
        "",
        "## Timed verdicts",
        "",
        *timed,
        "",
        *TIMED_READING,
        _bounds_reading(timed),
        "",
        "## Deadlock findings",
        "",
        *DEADLOCK_TEXT,
        "",
        *deadlocks,
        "## Counterexamples",
        "",
        *figures,
        "## Mutations",
        "",
        *MUTATIONS_TEXT,
        "",
        *mutations,
        "",
        *(["## How the cost grows with the robot", "", *scaling, ""] if scaling else []),
    ])
    return text




def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", default="docs", help="the docs folder (default docs)")
    parser.add_argument("--delayed-states", type=int, default=10_000_000,
                        help="state limit for the untimed delayed-link searches (default 10000000; the compiled core stores a state in a few dozen bytes)")
    parser.add_argument("--scaling", metavar="JSON", help="the rows of `bench/scaling.py --json`, for the section "
                        "on how the cost grows (left out without it)")
    parser.add_argument("--scaling-seconds", type=float, default=60.0, help="the --seconds those rows were measured with")
    args = parser.parse_args(argv)
    out = Path(args.out)
    scaling = scaling_section(json.loads(Path(args.scaling).read_text()), args.scaling_seconds) if args.scaling else None
    log = lambda text: print(text, file=sys.stderr)
    log("verdicts:")
    table, figures = verdict_table(out, args.delayed_states, log)
    log("turning:")
    turning = turning_table(out, log)
    log("timed verdicts:")
    timed = timed_table(log)
    log("mutations:")
    mutations = mutation_table(log)
    log("deadlocks:")
    deadlocks = deadlock_findings(out, log)
    text = _page(args.delayed_states, table, figures, turning, timed, mutations, deadlocks, scaling)
    write_atomic(out / "verification.md", text)
    log(f"wrote {out / 'verification.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
