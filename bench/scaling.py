"""How the cost of a check grows with the robot: framewalkers of 4 to 16 legs, against SPIN and TChecker.

The family is Dante II's wiring on two frames of ``legs / 2`` legs each
(``network.dante2.framewalker``; 8 legs is the built-in network's wiring) with the
abstract framewalker, atomic links, every fault kind, and frame-safety as the
property (it holds, so every search visits the whole space). Per size and fault
budget, in one run:

* the compiled untimed core with the leg symmetry and without it: states stored,
  seconds (search alone), bytes a state (all the store allocated);
* SPIN on the Promela export of the same system (``-DSAFETY -DNOREDUCE``, as the
  unreduced core): states a second, bytes a state (its "equivalent memory usage
  for states"), time to verdict (generation, compilation and search), and the
  ratios of ours to it;
* compiling the compiled core from a cold cache: seconds, and seconds per command
  of the model (the growth the compile-cost goal reads);
* the timed check at budgets 0 and 1 (the whole front door: zones, seconds) and
  tck-reach on the TChecker export of the same system, where it finishes in time
  (atomic links, the motions within +-10 % of their nominal times).

A search that a limit stops says so (``cut``, with the states it stored): the table
never shows a count for a search that did not finish.
Usage: python bench/scaling.py [--legs 4 6 8 ...] [--faults 0 1 2] [--seconds S] [--spin-seconds S] [--quick] [--json]
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from gaitnet.network.dante2 import framewalker  # noqa: E402
from gaitnet.plant import AbstractFramewalker  # noqa: E402
from gaitnet.semantics.compile import CompileOptions, compile_network  # noqa: E402
from gaitnet.verify.explicit import native  # noqa: E402
from gaitnet.verify.explicit.bfs import check_bfs  # noqa: E402
from gaitnet.verify.explicit.symmetry import leg_symmetry  # noqa: E402
from gaitnet.verify.front_door import CheckOptions, Checker, check  # noqa: E402
from gaitnet.verify.properties.library import library_property  # noqa: E402
from gaitnet.verify.results import Limits  # noqa: E402
from gaitnet.verify.runtime.budget import Deadline, LimitReached  # noqa: E402
from gaitnet.verify.spin.promela import to_promela  # noqa: E402
from gaitnet.verify.spin.runner import SpinUnavailable, run_spin  # noqa: E402

LEGS = (4, 6, 8, 10, 12, 16)
MEMORY_MB = 8_000
MEASURABLE_S = 0.05


def _system(legs: int, faults: int, timed: bool = False):
    net = framewalker(legs)
    options = CompileOptions(links="atomic", faults=faults, fault_kinds=("slip", "bump", "crumble"),
                             **({"jitter": 0.1} if timed else {}))      # timed: the motions within +-10 %
    ts = compile_network(net, AbstractFramewalker(net), options)
    return net, ts, [library_property("frame-safety", net, ts)]


def _core(ts, props, symmetry, seconds: float) -> dict:
    report = check_bfs(ts, props, Limits(timeout=seconds, max_memory_mb=MEMORY_MB), None, symmetry, core="compiled")
    row = {"states": report.states, "seconds": round(report.seconds, 4), "complete": report.complete,
           "bytes_per_state": round(report.store_bytes / max(report.states, 1), 1) if report.store_bytes else None,
           "verdict": report.results[0].verdict}
    if not report.complete:
        row["cut"] = report.reason
    return row


def _compile(ts, props) -> dict:
    """The compiled core built from a cold cache: what compiling costs for a model of this size."""
    with tempfile.TemporaryDirectory() as cache:
        before = os.environ.get("GAITNET_CACHE")
        os.environ["GAITNET_CACHE"] = cache
        try:
            start = time.perf_counter()
            native.build(ts, [p.expr for p in props], [])
            seconds = time.perf_counter() - start
        finally:
            if before is None:
                os.environ.pop("GAITNET_CACHE", None)
            else:
                os.environ["GAITNET_CACHE"] = before
    return {"compile_seconds": round(seconds, 3), "commands": len(ts.commands),
            "compile_ms_per_command": round(1000 * seconds / max(len(ts.commands), 1), 2)}


def _spin(ts, props, seconds: float) -> dict:
    try:
        with Deadline(seconds):
            done = run_spin(to_promela(ts, props), deadlock=False, safety=True)
    except LimitReached as stop:
        return {"cut": str(stop.reason)}
    except (SpinUnavailable, RuntimeError) as err:
        return {"cut": str(err)[:120]}
    rate = done.stored / max(done.pan_seconds or done.search_seconds, 1e-6)    # pan's own clock, else its process
    return {"states": done.stored, "states_per_second": round(rate), "bytes_per_state": round(done.state_bytes or 0, 1),
            "seconds_to_verdict": round(done.seconds, 3), "verdict": "holds" if done.errors == 0 else "fails"}


def _timed(legs: int, faults: int, seconds: float) -> dict:
    net, ts, props = _system(legs, faults, timed=True)
    start = time.perf_counter()
    report = check(net, ts, props, Limits(timeout=seconds, max_memory_mb=MEMORY_MB),
                   CheckOptions(checker=Checker.TIMED, bounds=()))
    row = {"zones": report.states, "seconds": round(time.perf_counter() - start, 3), "complete": report.complete,
           "verdict": report.properties[0].verdict}
    if not report.complete:
        row["cut"] = report.reason
    from gaitnet.verify.timed.tchecker import TCheckerIncomplete, reach, tck_reach, to_tchecker
    if tck_reach() is None:
        row["tchecker"] = {"cut": "tck-reach is not installed (bash .ci/tchecker builds it)"}
        return row
    start = time.perf_counter()
    try:
        reachable, stats = reach(to_tchecker(ts, [props[0].expr]), ["bad_0"], timeout=seconds)
        row["tchecker"] = {"states": int(stats.get("VISITED_STATES", 0)), "seconds": round(time.perf_counter() - start, 3),
                           "verdict": "fails" if reachable else "holds"}
    except (TCheckerIncomplete, LimitReached):
        row["tchecker"] = {"cut": f"not finished in {seconds:g} s"}
    return row


def measure(legs_list, budgets, seconds: float, timed_budgets, spin_seconds: float) -> list[dict]:
    rows = []
    for legs in legs_list:
        for faults in budgets:
            net, ts, props = _system(legs, faults)
            row = {"legs": legs, "faults": faults, "commands": len(ts.commands), **_compile(ts, props)}
            row["symmetry"] = _core(ts, props, leg_symmetry(net, ts, props), seconds)
            row["full"] = _core(ts, props, None, seconds)
            row["spin"] = _spin(ts, props, spin_seconds)
            full, spin = row["full"], row["spin"]
            if full["complete"] and "states" in spin:
                if spin["states"] != full["states"]:
                    raise SystemExit(f"{legs} legs, budget {faults}: SPIN stored {spin['states']} states, "
                                     f"the unreduced core {full['states']}")
                if full["seconds"] >= MEASURABLE_S:          # below it a rate is the clock's resolution
                    row["throughput_ratio"] = round(full["states"] / full["seconds"] / spin["states_per_second"], 2)
                row["verdict_ratio"] = round(spin["seconds_to_verdict"] / max(full["seconds"] + row["compile_seconds"],
                                                                           1e-6), 2)
                if full["bytes_per_state"]:
                    row["memory_ratio"] = round(full["bytes_per_state"] / max(spin["bytes_per_state"], 1e-9), 2)
            if faults in timed_budgets:
                row["timed"] = _timed(legs, faults, seconds)
            rows.append(row)
            print(f"  {legs} legs, budget {faults}: done", file=sys.stderr, flush=True)
    return rows


def _cell(part: dict, key: str) -> str:
    if "cut" in part:
        return f"cut ({part.get('states', 0):,} st.)" if part.get("states") else "cut"
    value = part.get(key)
    return "-" if value is None else f"{value:,}" if isinstance(value, int) else f"{value:g}"


def table(rows: list[dict]) -> str:
    head = ("| legs | budget | states (sym) | s (sym) | states (full) | s (full) | B/state | SPIN states/s | "
            "SPIN B/state | SPIN s to verdict | ours/SPIN states/s | SPIN/ours time | compile s | ms/command | "
            "timed zones | timed s | tck-reach s |")
    out = [head, "|" + "---|" * (head.count("|") - 1)]
    for r in rows:
        timed = r.get("timed", {})
        out.append(f"| {r['legs']} | {r['faults']} | {_cell(r['symmetry'], 'states')} | {_cell(r['symmetry'], 'seconds')}"
                   f" | {_cell(r['full'], 'states')} | {_cell(r['full'], 'seconds')} | {_cell(r['full'], 'bytes_per_state')}"
                   f" | {_cell(r['spin'], 'states_per_second')} | {_cell(r['spin'], 'bytes_per_state')}"
                   f" | {_cell(r['spin'], 'seconds_to_verdict')} | {r.get('throughput_ratio', '-')}"
                   f" | {r.get('verdict_ratio', '-')} | {r['compile_seconds']:g} | {r['compile_ms_per_command']:g}"
                   f" | {_cell(timed, 'zones') if timed else ''} | {_cell(timed, 'seconds') if timed else ''}"
                   f" | {_cell(timed.get('tchecker', {}), 'seconds') if timed else ''} |")
    return "\n".join(out)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--legs", type=int, nargs="+", default=list(LEGS))
    parser.add_argument("--faults", type=int, nargs="+", default=[0, 1, 2])
    parser.add_argument("--timed-faults", type=int, nargs="+", default=[0, 1])
    parser.add_argument("--seconds", type=float, default=60.0, help="each search's limit (default 60)")
    parser.add_argument("--spin-seconds", type=float, default=180.0,
                        help="SPIN's limit, generation and compilation of pan included (default 180)")
    parser.add_argument("--quick", action="store_true", help="4 and 8 legs, budgets 0 and 1, 10 s a search")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    if args.quick:
        args.legs, args.faults, args.timed_faults, args.seconds, args.spin_seconds = [4, 8], [0, 1], [0], 10.0, 60.0
    rows = measure(args.legs, args.faults, args.seconds, set(args.timed_faults), args.spin_seconds)
    print(json.dumps(rows, indent=2) if args.json else table(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
