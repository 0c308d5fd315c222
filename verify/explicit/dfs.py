"""Depth-first search for deep bugs, with a depth bound and iterative shortening (SPIN's -i).

Breadth-first search finds shortest counterexamples but stores every state up to
the violation's depth; a bug a thousand steps deep (the delayed-link deadlocks)
is out of its reach. Depth-first search dives: its memory is the visited set
plus one path, and it reaches deep states early.

Once a property fails at depth ``d``, the bound becomes ``d - 1`` and the search
goes on, re-entering a state only when it is reached on a shorter path than
before. When it ends, each found counterexample is the shortest one below the
bounds it was searched with (not necessarily the shortest overall, which only
breadth-first search guarantees). A property that never failed *holds* only if
no state was ever cut off by the depth bound; otherwise its verdict is
*undecided*, and the report says the search was bounded.
"""

from __future__ import annotations

import time
from typing import Sequence

from gaitnet.semantics.expr import guard_function
from gaitnet.semantics.system import TransitionSystem

from gaitnet.verify.runtime.budget import STOPPED, Deadline, interrupt_reason, poll
from gaitnet.verify.runtime.budget import passed as limit_check
from gaitnet.verify.results import ALL_FAILED, EXHAUSTED, Limits, PropertyResult, Report, Stop, StopReason, vacuity
from gaitnet.verify.runtime.progress import Progress
from gaitnet.verify.properties.property import Property

DEFAULT_DEPTH = 100_000


def check_dfs(ts: TransitionSystem, properties: Sequence[Property], limits: Limits | None = None,
              progress: Progress | None = None, symmetry=None, depth_bound: int = DEFAULT_DEPTH,
              shorten: bool = False) -> Report:
    """Decide invariants and deadlock freedom by depth-first search (liveness: see ``check``)."""
    limits = limits or Limits()
    with Deadline(limits.timeout, limits.max_memory_mb):
        return _dfs(ts, properties, limits, progress or Progress(False), symmetry, depth_bound, shorten)


def _dfs(ts, properties, limits, progress, symmetry, bound, shorten) -> Report:
    canon = symmetry.canonical if symmetry is not None else (lambda s: s)
    invariants = [(i, guard_function(p.expr, p.name)) for i, p in enumerate(properties) if p.expr is not None]
    deadlock = [i for i, p in enumerate(properties) if p.kind == "deadlock"]
    undecidable = [i for i, p in enumerate(properties) if p.expr is None and p.kind != "deadlock"]
    watching = {i: guard_function(p.antecedent, f"{p.name} antecedent") for i, p in enumerate(properties)
                if p.antecedent is not None and p.constant_reason() is None}
    reached: dict[int, int] = {}
    found: dict[int, list[tuple[int | None, tuple[int, ...]]]] = {}
    first_found: dict[int, float] = {}          # seconds into the search of each first counterexample
    shortened = 0
    successors = ts.successors
    start = time.perf_counter()
    visited: dict[tuple[int, ...], int] = {canon(ts.initial): 0}
    path: list[tuple[int | None, tuple[int, ...]]] = [(None, ts.initial)]
    pending: list[list[tuple[int, tuple[int, ...]]]] = []
    cut = False                 # some state's successors were not explored because of the bound
    transitions, deepest = 0, 0
    complete, reason = True, EXHAUSTED
    wanted = len(invariants) + len(deadlock)

    def record(i: int, depth: int) -> None:
        """Keep ``path`` as property i's counterexample if it is the first or a shorter one."""
        nonlocal bound, shortened
        if i in found and len(found[i]) - 1 <= depth:
            return
        if i in found:
            shortened += 1
        found[i] = list(path)
        first_found.setdefault(i, time.perf_counter() - start)
        if shorten and len(found) == wanted:        # every property has failed: look for shorter runs
            bound = min(bound, max(len(f) - 1 for f in found.values()) - 1)

    def look(state: tuple[int, ...], depth: int) -> None:
        for i, inv in invariants:
            if not inv(state):
                record(i, depth)
        for i, holds in list(watching.items()):
            if holds(state):
                reached[i] = depth
                del watching[i]

    def expand(state: tuple[int, ...]) -> list[tuple[int, tuple[int, ...]]]:
        nonlocal transitions
        succ = successors(state)
        transitions += len(succ)
        if not succ:
            for i in deadlock:
                record(i, len(path) - 1)
        return list(reversed(succ))

    look(ts.initial, 0)
    try:
        poll()
        pending.append(expand(ts.initial))
        count = steps = 0
        while pending:
            if not shorten and wanted and len(found) == wanted:
                complete, reason = False, ALL_FAILED
                break
            steps += 1
            if steps & 1023 == 0:
                poll()                  # Ctrl-C and the command's deadline, while backtracking too
            if not pending[-1]:
                pending.pop()
                path.pop()
                continue
            depth = len(path)           # the depth of the successor about to be entered
            if depth > bound:
                cut = True
                pending[-1] = []
                continue
            command, nxt = pending[-1].pop()
            key = canon(nxt)
            seen = visited.get(key)
            if seen is not None and seen <= depth:
                continue
            visited[key] = depth
            path.append((command, nxt))
            if depth > deepest:
                deepest = depth
            look(nxt, depth)
            pending.append(expand(nxt))
            count += 1
            if count & 1023 == 0:
                progress.update(len(visited), depth)
                passed = limit_check(limits, len(visited), start)
                if passed:
                    complete, reason = False, passed
                    break
    except STOPPED as stop:
        complete, reason = False, interrupt_reason(stop)
    progress.update(len(visited), deepest, force=True)
    progress.close()
    if complete and cut:
        complete, reason = False, Stop(f"depth bound ({bound:,}) cut the search", StopReason.DEPTH_BOUND)
    exhausted = complete
    results = _results(properties, found, first_found, undecidable, reached, exhausted, shorten)
    how = f"depth-first (bound {bound:,}" + (f", {shortened} shortenings)" if shorten else ", no shortening)")
    reductions = [how] + ([symmetry.describe()] if symmetry is not None else [])
    return Report(results, len(visited), transitions, time.perf_counter() - start, deepest,
                       exhausted and not undecidable, reason, reductions)


def _results(properties, found: dict, first_found: dict, undecidable: list[int], reached: dict, exhausted: bool,
             shorten: bool) -> list[PropertyResult]:
    """Each property's verdict from what the search found, with the time of its first counterexample."""
    results = []
    for i, prop in enumerate(properties):
        if i in found:
            result = PropertyResult(prop.name, prop.doc, False, found[i], shortest=False)
            result.note = (f"depth-first, first found after {first_found[i]:.2f} s"
                           + (", then shortened" if shorten else "") + "; not necessarily the shortest")
        elif i in undecidable:
            result = PropertyResult(prop.name, prop.doc, None,
                                    note="not decided by depth-first search (use --search bfs)",
                                    not_decided_by="depth-first search")
        else:
            result = PropertyResult(prop.name, prop.doc, True if exhausted else None)
        result.level = prop.level
        result.antecedent_depth = reached.get(i)
        if result.holds is not False:
            result.vacuous = vacuity(prop, i in reached, exhausted)
        results.append(result)
    return results
