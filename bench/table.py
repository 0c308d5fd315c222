"""Every benchmark's ratio against its anchor, in one table, each row with its goal and whether it is met.

Runs the benchmarks next to this file as subprocesses with ``--json`` (each
measures its own anchor in the same run: SPIN, SimPy, tck-reach, bare
pybullet, one Dask worker) and prints one row per ratio:

* co-simulation against the open-loop replay of the same walk (flat and slag
  heap, 120 and 240 Hz; goal >= 0.9);
* a Dask sweep on two workers against one (goal >= 1.8);
* the timed core against tck-reach where tck-reach finishes (goal >= 0.5: within 2x);
* the whole timed check of fault budget 2, delayed links (goal <= 60 s; tck-reach does not finish it);
* the untimed compiled core against SPIN: states per second (goal >= 0.5) and
  time to verdict (goal > 1);
* the engine against SimPy (goal >= 1.0);
* fuzzing, schedules per second (goal >= 500);
* framewalkers of 4 to 16 legs (``scaling.py``): the unreduced compiled core against SPIN
  (states per second, goal >= 0.5) and the growth of compile seconds per command from the
  smallest to the largest (goal <= 1.0: compile cost no faster than the model).

A benchmark that cannot run here (a missing anchor) is a row that says why.
``--quick`` shortens every run (for a look, not for the record).
Usage: python bench/table.py [--quick] [--json]
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent


def _run(script: str, *args: str) -> tuple[object | None, str]:
    done = subprocess.run([sys.executable, str(HERE / script), "--json", *args], capture_output=True, text=True)
    if done.returncode != 0:
        return None, (done.stderr.strip().splitlines() or [f"exit {done.returncode}"])[-1]
    return json.loads(done.stdout), ""


def rows(quick: bool) -> list[dict]:
    out: list[dict] = []

    def row(what: str, value, goal: str, met: bool | None, anchor: str, note: str = "") -> None:
        out.append({"benchmark": what, "value": value, "goal": goal, "met": met, "anchor": anchor, "note": note})

    cosim, why = _run("cosim.py", "--minutes", "0.5" if quick else "2", "--hz", "120", "240")
    for r in cosim or []:
        row(f"co-simulation / open-loop replay, {r['scenario']} {r['hz']} Hz", r["ratio"], ">= 0.9",
            r["ratio"] >= 0.9, "the same walk stepped open-loop through pybullet",
            f"controller {100 * r['controller_share']:.0f} %, monitors {100 * r['monitor_share']:.0f} % of the wall")
    if cosim is None:
        row("co-simulation / open-loop replay", None, ">= 0.9", None, "pybullet", why)
    sweep, why = _run("sweep.py", "--runs", "4" if quick else "8", "--minutes", "0.3" if quick else "1")
    if sweep is not None:
        row("Dask sweep, 2 workers / 1", sweep["ratio"], ">= 1.8", sweep["ratio"] >= 1.8, "one Dask worker",
            f"{sweep['runs']} runs, traces identical: {sweep['identical']}")
    else:
        row("Dask sweep, 2 workers / 1", None, ">= 1.8", None, "one Dask worker", why)
    timed, why = _run("timed.py")
    for r in timed or []:
        row(f"timed core / tck-reach, {r['timing']} timing, {r['links']}, {r['faults']} faults",
            r["time_to_verdict_ratio"], ">= 0.5", r["time_to_verdict_ratio"] >= 0.5, "tck-reach on the export")
    if timed is None:
        row("timed core / tck-reach", None, ">= 0.5", None, "tck-reach", why)
    budget = 1 if quick else 2
    whole, why = _run("timed_check.py", "--faults", str(budget))
    if whole is not None:
        goal = whole["goal_seconds"]
        row(f"timed check, delayed links, {budget} fault{'s' if budget != 1 else ''}, wall seconds",
            whole["wall_seconds"], f"<= {goal:g}" if goal else "-", whole["wall_seconds"] <= goal if goal else None,
            "none finishes (tck-reach does not)", f"{whole['cpu_seconds_in_searches']} s in {len(whole['searches'])} "
            "searches on two cores")
    else:
        row("timed check, delayed links", None, "<= 60", None, "-", why)
    checker, why = _run("checker.py", "--faults", "1", "2", "--core-faults", "3", "4", "--python-up-to", "0")
    if checker is not None:
        for r in checker["core"]:
            ratio = r.get("throughput_ratio")
            row(f"compiled core / SPIN, states per second, {r['faults']} faults", ratio, ">= 0.5",
                ratio is not None and ratio >= 0.5, "SPIN -DSAFETY -DNOREDUCE")
        for r in checker["atomic"]:
            ratio = r.get("verdict_ratio")
            row(f"checker / SPIN, time to verdict, {r['faults']} faults", ratio, "> 1",
                ratio is not None and ratio > 1, "SPIN's generate, compile and search")
    else:
        row("compiled core / SPIN", None, ">= 0.5", None, "SPIN", why)
    scaling, why = _run("scaling.py", *(["--quick"] if quick else []))
    if scaling is not None:
        first, last = scaling[0], scaling[-1]
        for r in scaling:
            if "throughput_ratio" in r:
                row(f"framewalker {r['legs']} legs, {r['faults']} faults: unreduced core / SPIN, states per second",
                    r["throughput_ratio"], ">= 0.5", r["throughput_ratio"] >= 0.5, "SPIN on the same export",
                    f"{r['full']['states']:,} states; with symmetry {r['symmetry']['states']:,}")
        growth = round(last["compile_ms_per_command"] / max(first["compile_ms_per_command"], 1e-9), 2)
        row(f"compile seconds per command, {last['legs']} legs / {first['legs']} legs", growth, "<= 1.0",
            growth <= 1.0, "the same core's compile on the smaller model",
            f"{first['commands']} -> {last['commands']} commands, {first['compile_seconds']:g} -> "
            f"{last['compile_seconds']:g} s (bench/scaling.py prints the whole table)")
    else:
        row("framewalker scaling", None, "-", None, "SPIN", why)
    engine, why = _run("engine.py", "--hours", "10" if quick else "60", "--repeat", "1" if quick else "3")
    if engine is not None:
        row("engine / SimPy, events per second", engine["ratio"], ">= 1.0", engine["ratio"] >= 1.0, "SimPy")
    else:
        row("engine / SimPy", None, ">= 1.0", None, "SimPy", why)
    fuzz, why = _run("fuzz.py", "--seconds", "5" if quick else "20")
    if fuzz is not None:
        rate = fuzz["schedules_per_second"]
        row("fuzzing, schedules per second", rate, ">= 500", rate >= 500, "the bare engine",
            f"{fuzz['ratio_to_bare_engine']} of the bare engine's runs per second")
    else:
        row("fuzzing", None, ">= 500", None, "the bare engine", why)
    return out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    table = rows(args.quick)
    if args.json:
        print(json.dumps(table, indent=2))
        return 0
    width = max(len(r["benchmark"]) for r in table)
    print(f"{'benchmark':<{width}}  {'value':>8}  {'goal':>6}  met    anchor / note")
    for r in table:
        value = "—" if r["value"] is None else f"{r['value']:g}"
        met = "—" if r["met"] is None else ("yes" if r["met"] else "NO")
        print(f"{r['benchmark']:<{width}}  {value:>8}  {r['goal']:>6}  {met:<5}  {r['anchor']}"
              + (f"; {r['note']}" if r["note"] else ""))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
