"""Checker against SPIN on the same compiled model, side by side.

For each fault budget, the checker explores the Dante II network with the
abstract framewalker (atomic links, every library property) and SPIN explores
the Promela export of the same transition system with reductions off
(``-DNOREDUCE``). Both must store the same number of states and agree on every
verdict; the script stops with an error if they do not.

Printed per budget: states, our time to verdict, SPIN's time to verdict
(Promela generation, C compilation and search) and its search time alone, and
the two ratios the design targets: time to verdict (target: faster than SPIN)
and states per second against SPIN's search (target: at least half).
The state store and successor core (``--core``), on the atomic model with
frame-safety alone (it holds at every budget, so both tools search everything):
gaitnet's compiled core and its Python reference (up to ``--python-up-to``)
against SPIN's ``-DSAFETY -DNOREDUCE`` verifier for fault budgets 3 to 6 (``--core-faults``):
states per second of the search alone and bytes per stored state (gaitnet: all
the store allocated, hash table, parents and slack included; SPIN: its
"equivalent memory usage for states", which leaves its hash table out), with the
two ratios the issue sets: throughput >= 0.5x SPIN, memory <= 2x SPIN.
Then, for the delayed-link model (budgets 0 and 1): the time to the first
deadlock, gaitnet's depth-first search (``--search dfs``, with and without the
leg symmetry) against SPIN's depth-first search of the same export, and the
depth each finds it at.
Last, the timed checker against TChecker's tck-reach on the same exported model
(``bench/timed.py``): symbolic states per second of each and the ratio of times
to verdict (goal: gaitnet within 2x of TChecker).
Usage: python bench/checker.py [--faults 1 2 3] [--json]
"""

from __future__ import annotations

import argparse
import json
import re
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from gaitnet.network import dante2  # noqa: E402
from gaitnet.plant import AbstractFramewalker  # noqa: E402
from gaitnet.semantics.compile import CompileOptions, compile_network  # noqa: E402
from gaitnet.verify.explicit.bfs import check_bfs  # noqa: E402
from gaitnet.verify.spin.promela import to_promela  # noqa: E402
from gaitnet.verify.properties.library import library_property  # noqa: E402

# the safety properties both tools decide (SPIN gets them as assertions; liveness is gaitnet's alone)
SAFETY = ("frame-safety", "leg-exclusion", "static-stability", "no-deadlock", "bump-response")
from gaitnet.verify.spin.runner import SpinUnavailable, run_spin  # noqa: E402


def measure(faults: int) -> dict:
    net = dante2()
    start = time.perf_counter()
    ts = compile_network(net, AbstractFramewalker(net), CompileOptions(faults=faults))
    props = [library_property(n, net, ts) for n in SAFETY]
    report = check_bfs(ts, props)   # reductions off, as SPIN with -DNOREDUCE
    ours = time.perf_counter() - start
    model = to_promela(ts, props)
    spin = run_spin(model)
    spin_default = run_spin(model, reduce=True)
    if spin.stored != report.states or (spin.errors == 0) != report.all_hold:
        raise SystemExit(f"disagreement at budget {faults}: SPIN {spin.stored} states, {spin.errors} errors; "
                         f"gaitnet {report.states} states, all hold: {report.all_hold}")
    return {"faults": faults, "states": report.states, "gaitnet_seconds": round(ours, 3),
            "gaitnet_states_per_s": round(report.states / report.seconds),
            "spin_seconds_to_verdict": round(spin.seconds, 3), "spin_search_seconds": round(spin.search_seconds, 3),
            "spin_states_per_s": round(spin.stored / max(spin.search_seconds, 1e-6)),
            "spin_default_seconds_to_verdict": round(spin_default.seconds, 3),
            "spin_default_states": spin_default.stored,
            "verdict_ratio": round(min(spin.seconds, spin_default.seconds) / ours, 2),
            "throughput_ratio": round((report.states / report.seconds) /
                                      (spin.stored / max(spin.search_seconds, 1e-6)), 3)}


def measure_core(faults: int, python: bool) -> dict:
    """One budget of the store and core comparison; see the module docstring."""
    net = dante2()
    ts = compile_network(net, AbstractFramewalker(net), CompileOptions(faults=faults))
    props = [library_property("frame-safety", net, ts)]
    compiled = check_bfs(ts, props, core="compiled")
    spin = run_spin(to_promela(ts, props), deadlock=False, safety=True)
    if spin.stored != compiled.states or (spin.errors == 0) != compiled.all_hold:
        raise SystemExit(f"disagreement at budget {faults}: SPIN {spin.stored} states, gaitnet {compiled.states}")
    spin_rate = spin.stored / max(spin.pan_seconds or spin.search_seconds, 1e-6)
    row = {"faults": faults, "states": compiled.states,
           "compiled_states_per_s": round(compiled.states / max(compiled.seconds, 1e-6)),
           "compiled_bytes_per_state": round(compiled.store_bytes / compiled.states, 1),
           "spin_states_per_s": round(spin_rate), "spin_bytes_per_state": round(spin.state_bytes or 0, 1),
           "spin_total_mb": spin.total_memory_mb}
    row["throughput_ratio"] = round(row["compiled_states_per_s"] / spin_rate, 2)
    row["memory_ratio"] = round(row["compiled_bytes_per_state"] / max(row["spin_bytes_per_state"], 1e-9), 2)
    if python:
        reference = check_bfs(ts, props, core="python")
        if reference.states != compiled.states:
            raise SystemExit(f"the cores disagree at budget {faults}: {reference.states} vs {compiled.states}")
        row["python_states_per_s"] = round(reference.states / reference.seconds)
        row["python_throughput_ratio"] = round(row["python_states_per_s"] / spin_rate, 3)
    return row


def measure_deadlock(faults: int) -> dict:
    """Time to the first delayed-link deadlock: gaitnet depth-first against SPIN."""
    from gaitnet.verify.explicit.dfs import check_dfs
    from gaitnet.verify.explicit.symmetry import leg_symmetry
    net = dante2()
    start = time.perf_counter()
    ts = compile_network(net, AbstractFramewalker(net), CompileOptions(links="delayed", faults=faults))
    props = [library_property("no-deadlock", net, ts)]
    full = check_dfs(ts, props)
    plain = time.perf_counter() - start
    start = time.perf_counter()
    reduced = check_dfs(ts, props, symmetry=leg_symmetry(net, ts, props))
    reduced_s = time.perf_counter() - start
    spin = run_spin(to_promela(ts, props))
    depth = re.search(r"depth (\d+)", spin.output) if spin.deadlock else None
    if full.results[0].holds is not False or not spin.deadlock:
        raise SystemExit(f"delayed budget {faults}: gaitnet dfs {full.results[0].verdict}, SPIN deadlock {spin.deadlock}")
    return {"faults": faults, "gaitnet_dfs_seconds": round(plain, 3), "gaitnet_dfs_depth": full.results[0].depth,
            "gaitnet_dfs_symmetry_seconds": round(reduced_s, 3),
            "gaitnet_dfs_symmetry_depth": reduced.results[0].depth,
            "spin_seconds": round(spin.seconds, 3), "spin_search_seconds": round(spin.search_seconds, 3),
            "spin_depth": int(depth.group(1)) if depth else None,
            "ratio": round(spin.seconds / plain, 2)}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--faults", type=int, nargs="+", default=[1, 2, 3])
    parser.add_argument("--core-faults", type=int, nargs="+", default=[3, 4, 5, 6])
    parser.add_argument("--python-up-to", type=int, default=3,
                        help="also time the Python reference core up to this budget (it is slow beyond)")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    try:
        rows = [measure(f) for f in args.faults]
        cores = [measure_core(f, f <= args.python_up_to) for f in args.core_faults]
        deadlocks = [measure_deadlock(f) for f in (0, 1)]
    except SpinUnavailable as err:
        print(f"bench/checker.py: {err}", file=sys.stderr)
        return 2
    import timed as timed_bench         # bench/timed.py, next to this script
    why = timed_bench.missing()
    timed_rows = timed_bench.measure() if why is None else []
    if args.json:
        print(json.dumps({"atomic": rows, "core": cores, "delayed_first_deadlock": deadlocks,
                          "timed_against_tchecker": timed_rows or why}, indent=2))
        return 0
    print("faults   states   gaitnet s   SPIN -DNOREDUCE s   SPIN default s   SPIN search s   verdict ratio   states/s ratio")
    for r in rows:
        print(f"{r['faults']:>6} {r['states']:>8} {r['gaitnet_seconds']:>11} {r['spin_seconds_to_verdict']:>19} "
              f"{r['spin_default_seconds_to_verdict']:>16} {r['spin_search_seconds']:>15} {r['verdict_ratio']:>15} "
              f"{r['throughput_ratio']:>16}")
    print("verdict ratio = the faster SPIN run (generate, compile, search) / gaitnet (target > 1: faster than SPIN);")
    print("states/s ratio = gaitnet / SPIN search (target >= 0.5)")
    print()
    print("state store and core, frame-safety on the atomic model, against SPIN -DSAFETY -DNOREDUCE:")
    print("faults     states   compiled st/s   SPIN st/s   ratio   compiled B/st   SPIN B/st   ratio   python st/s (ratio)")
    for r in cores:
        extra = (f"{r['python_states_per_s']:>11} ({r['python_throughput_ratio']})" if "python_states_per_s" in r else "")
        print(f"{r['faults']:>6} {r['states']:>10} {r['compiled_states_per_s']:>15} {r['spin_states_per_s']:>11} "
              f"{r['throughput_ratio']:>7} {r['compiled_bytes_per_state']:>15} {r['spin_bytes_per_state']:>11} "
              f"{r['memory_ratio']:>7}   {extra}")
    print("targets: states/s ratio >= 0.5, bytes/state ratio <= 2 (gaitnet counts its hash table, SPIN does not)")
    print()
    print("delayed links, time to the first deadlock (depth-first):")
    print("faults   gaitnet s (depth)   gaitnet+symmetry s (depth)   SPIN s (search s, depth)   ratio")
    for d in deadlocks:
        print(f"{d['faults']:>6} {d['gaitnet_dfs_seconds']:>9} ({d['gaitnet_dfs_depth']:>5}) "
              f"{d['gaitnet_dfs_symmetry_seconds']:>18} ({d['gaitnet_dfs_symmetry_depth']:>5}) "
              f"{d['spin_seconds']:>14} ({d['spin_search_seconds']}, {d['spin_depth']})   {d['ratio']:>5}")
    print("ratio = SPIN's whole pipeline (generate, compile, search) / gaitnet's (compile, search)")
    print()
    print("timed: gaitnet's zone-graph core against tck-reach -a covreach, frame-safety:")
    if why is None:
        timed_bench.show(timed_rows)
    else:
        print(f"  not run: {why}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
