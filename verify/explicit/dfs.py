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

from ...semantics.functions import guard_function
from ...semantics.system import TransitionSystem

from ..runtime.budget import STOPPED, Deadline, interrupt_reason, poll
from ..runtime.budget import passed as limit_check
from ..results import ALL_FAILED, EXHAUSTED, Limits, PropertyResult, Report, Stop, StopReason, vacuity
from ..runtime.progress import Progress
from ..properties.property import Property, PropertyKind

DEFAULT_DEPTH = 100_000


def check_dfs(ts: TransitionSystem, properties: Sequence[Property], limits: Limits | None = None,
              progress: Progress | None = None, symmetry=None, depth_bound: int = DEFAULT_DEPTH,
              shorten: bool = False) -> Report:
    """Decide invariants and deadlock freedom by depth-first search (liveness: see ``check``)."""
    limits = limits or Limits()
    with Deadline(limits.timeout, limits.max_memory_mb):
        return _dfs(ts, properties, limits, progress or Progress(False), symmetry, depth_bound, shorten)


def _dfs(ts, properties, limits, progress, symmetry, bound, shorten) -> Report:
    search = _DepthFirst(ts, properties, symmetry, bound, shorten)
    complete, reason = search.run(limits, progress)
    progress.update(len(search.visited), search.deepest, force=True)
    progress.close()
    if complete and search.cut:
        complete, reason = False, Stop(f"depth bound ({search.bound:,}) cut the search", StopReason.DEPTH_BOUND)
    exhausted = complete
    results = _results(properties, search.found, search.first_found, search.undecidable, search.reached,
                       exhausted, shorten)
    how = f"depth-first (bound {search.bound:,}" + (f", {search.shortened} shortenings)" if shorten
                                                    else ", no shortening)")
    reductions = [how] + ([symmetry.describe()] if symmetry is not None else [])
    return Report(results, len(search.visited), search.transitions, time.perf_counter() - search.start,
                  search.deepest, exhausted and not search.undecidable, reason, reductions)


class _DepthFirst:
    """One depth-first search: the path being explored, the pending successors of each state on it,
    the depth each state was first stored at, and what was found."""

    def __init__(self, ts, properties, symmetry, bound: int, shorten: bool) -> None:
        self.ts, self.bound, self.shorten = ts, bound, shorten
        self.canon = symmetry.canonical if symmetry is not None else (lambda s: s)
        self.invariants = [(i, guard_function(p.expr, p.name)) for i, p in enumerate(properties)
                           if p.expr is not None]
        self.deadlock = [i for i, p in enumerate(properties) if p.kind == PropertyKind.DEADLOCK]
        self.undecidable = [i for i, p in enumerate(properties) if p.expr is None and p.kind != PropertyKind.DEADLOCK]
        self.watching = {i: guard_function(p.antecedent, f"{p.name} antecedent") for i, p in enumerate(properties)
                         if p.antecedent is not None and p.constant_reason() is None}
        self.reached: dict[int, int] = {}
        self.found: dict[int, list[tuple[int | None, tuple[int, ...]]]] = {}
        self.first_found: dict[int, float] = {}     # seconds into the search of each first counterexample
        self.shortened = 0
        self.start = time.perf_counter()
        self.visited: dict[tuple[int, ...], int] = {self.canon(ts.initial): 0}
        self.path: list[tuple[int | None, tuple[int, ...]]] = [(None, ts.initial)]
        self.cut = False            # some state's successors were not explored because of the bound
        self.transitions, self.deepest = 0, 0
        self.wanted = len(self.invariants) + len(self.deadlock)

    def record(self, i: int, depth: int) -> None:
        """Keep ``path`` as property i's counterexample if it is the first or a shorter one."""
        found = self.found
        if i in found and len(found[i]) - 1 <= depth:
            return
        if i in found:
            self.shortened += 1
        found[i] = list(self.path)
        self.first_found.setdefault(i, time.perf_counter() - self.start)
        if self.shorten and len(found) == self.wanted:      # every property has failed: look for shorter runs
            self.bound = min(self.bound, max(len(f) - 1 for f in found.values()) - 1)

    def look(self, state: tuple[int, ...], depth: int) -> None:
        for i, inv in self.invariants:
            if not inv(state):
                self.record(i, depth)
        watching = self.watching
        for i, holds in list(watching.items()):
            if holds(state):
                self.reached[i] = depth
                del watching[i]

    def expand(self, state: tuple[int, ...]) -> list[tuple[int, tuple[int, ...]]]:
        succ = self.ts.successors(state)
        self.transitions += len(succ)
        if not succ:
            for i in self.deadlock:
                self.record(i, len(self.path) - 1)
        return list(reversed(succ))

    def run(self, limits: Limits, progress) -> tuple[bool, str]:
        """Search until the stack is empty, every property has failed, or a limit stops it."""
        canon, visited, path, found = self.canon, self.visited, self.path, self.found
        look, expand = self.look, self.expand
        pending: list[list[tuple[int, tuple[int, ...]]]] = []
        look(self.ts.initial, 0)
        try:
            poll()
            pending.append(expand(self.ts.initial))
            count = steps = 0
            while pending:
                if not self.shorten and self.wanted and len(found) == self.wanted:
                    return False, ALL_FAILED
                steps += 1
                if steps & 1023 == 0:
                    poll()                  # Ctrl-C and the command's deadline, while backtracking too
                if not pending[-1]:
                    pending.pop()
                    path.pop()
                    continue
                depth = len(path)           # the depth of the successor about to be entered
                if depth > self.bound:
                    self.cut = True
                    pending[-1] = []
                    continue
                command, nxt = pending[-1].pop()
                key = canon(nxt)
                seen = visited.get(key)
                if seen is not None and seen <= depth:
                    continue
                visited[key] = depth
                path.append((command, nxt))
                if depth > self.deepest:
                    self.deepest = depth
                look(nxt, depth)
                pending.append(expand(nxt))
                count += 1
                if count & 1023 == 0:
                    progress.update(len(visited), depth)
                    passed = limit_check(limits, len(visited), self.start)
                    if passed:
                        return False, passed
        except STOPPED as stop:
            return False, interrupt_reason(stop)
        return True, EXHAUSTED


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
