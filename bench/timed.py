"""The timed checker against TChecker on the same exported model, side by side.

For each case, gaitnet's compiled zone-graph core (exact zone inclusion, as
``tck-reach -a covreach``) decides frame-safety on the timed model, and
tck-reach decides it on the TChecker export of the same compiled system. Both
verdicts must agree. Printed: symbolic states and seconds for each, symbolic
states per second, and the ratio of times to verdict (gaitnet's includes
generating its core, and compiling it unless a cached build exists; TChecker's includes reading the model).
The cases are the built-in network with atomic links at a small timing
configuration (motions of a few ticks) and at the default timing (the robot's
motion times, +-10 %). With delayed links at the default timing tck-reach does
not finish within 40 minutes on this machine (docs/timed.md, "Cross-checks").
Usage: python bench/timed.py [--json]
"""

from __future__ import annotations

import argparse
import json
import shutil
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "verify" / "timed"))

from gaitnet.verify.properties.library import library_property  # noqa: E402
from gaitnet.verify.timed import ccore  # noqa: E402
from gaitnet.verify.timed.tchecker import reach, to_tchecker  # noqa: E402
from timed_models import compiled, dante, quick  # noqa: E402


def measure() -> list[dict]:
    """One row per case; raises RuntimeError when the two checkers' verdicts differ."""
    rows = []
    cases = [(timing, net, jitter, links, faults)
             for timing, net, jitter in (("small", quick(dante()), 0.25), ("default", dante(), 0.1))
             for links, faults in (("atomic", 0), ("atomic", 1))]
    for timing, net, jitter, links, faults in cases:
        _, _, ts = compiled(net, links=links, faults=faults, jitter=jitter)
        prop = library_property("frame-safety", net, ts)
        start = time.perf_counter()
        binary = ccore.build(ccore.model_source(ts, [prop.expr], None, 0, None, list(ts.facts.steps)))
        ours = ccore.run(binary, 0, None, None, None, False)
        ours_s = time.perf_counter() - start
        model = to_tchecker(ts, [prop.expr])
        start = time.perf_counter()
        theirs, stats = reach(model, ["bad_0"])
        theirs_s = time.perf_counter() - start
        if theirs != (0 in ours.found):
            raise RuntimeError(f"verdicts differ: gaitnet {0 in ours.found}, tck-reach {theirs}")
        tck_states = int(stats.get("VISITED_STATES", 0))
        rows.append({"timing": timing, "links": links, "faults": faults, "gaitnet_zones": ours.nodes,
                     "gaitnet_seconds": round(ours_s, 3),
                     "gaitnet_zones_per_second": round(ours.nodes / max(ours.seconds, 1e-3)),
                     "tchecker_states": tck_states, "tchecker_seconds": round(theirs_s, 3),
                     "tchecker_states_per_second": round(tck_states / max(theirs_s, 1e-6)),
                     "time_to_verdict_ratio": round(theirs_s / max(ours_s, 1e-6), 2)})
    return rows


def missing() -> str | None:
    """Why the comparison cannot run here, or None."""
    if shutil.which("tck-reach") is None or not ccore.available():
        return "needs tck-reach (make test builds it) and a C compiler"
    return None


def show(rows: list[dict]) -> None:
    print("timing  case            gaitnet zones   s       zones/s   tck states   s       states/s   tck s / gaitnet s")
    for r in rows:
        print(f"{r['timing']:<7} {r['links']:>7} {r['faults']} faults {r['gaitnet_zones']:>10} {r['gaitnet_seconds']:>7} "
              f"{r['gaitnet_zones_per_second']:>10} {r['tchecker_states']:>10} {r['tchecker_seconds']:>8} "
              f"{r['tchecker_states_per_second']:>10} {r['time_to_verdict_ratio']:>12}")
    print("ratio > 1: gaitnet reaches the verdict faster (goal: gaitnet within 2x of TChecker, i.e. ratio >= 0.5)")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    why = missing()
    if why is not None:
        print(f"bench/timed.py {why}", file=sys.stderr)
        return 2
    try:
        rows = measure()
    except RuntimeError as err:
        print(f"bench/timed.py: {err}", file=sys.stderr)
        return 1
    if args.json:
        print(json.dumps(rows, indent=2))
    else:
        show(rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
