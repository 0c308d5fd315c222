"""Exhaustive search of the zone graph with zone inclusion (as UPPAAL's and TChecker's covreach).

Breadth-first over symbolic states ``(s, tag, zone)``. A new state whose zone is
included in one already stored for the same discrete part and tag is dropped;
stored zones that the new one includes stop serving as covers (their successors
are covered too). Because the zone graph is finite (docs/verification.md,
"Timed verification"), the search always ends with every reachable discrete
state visited: *holds* and *fails* are exhaustive verdicts, unless a limit cut
the search short, which the report then says.

Each node keeps its parent and command, so a violation comes with the symbolic
path to it; ``concrete.py`` turns that path into a run with times.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Callable, Sequence

from ..results import Stop, StopReason, memory_limit, state_limit, time_limit
from . import dbm
from ..runtime.budget import STOPPED, interrupt_reason, poll, resident_mb
from .zone_graph import TimedView


@dataclass
class Node:
    state: tuple
    tag: int
    active: tuple[int, ...]
    zone: dbm.Zone
    parent: int
    command: int | None
    depth: int
    alive: bool = True


@dataclass
class SearchResult:
    nodes: list[Node]
    discrete: int                 # distinct discrete states reached
    complete: bool
    reason: str
    seconds: float
    transitions: int
    found: dict[int, int] = field(default_factory=dict)       # watch index -> first node violating it
    deadlock: int | None = None
    sup: int | None = None        # observer clock's largest value (ticks), when an observer ran
    sup_node: int | None = None

    def path(self, index: int) -> list[Node]:
        out = []
        while index >= 0:
            out.append(self.nodes[index])
            index = self.nodes[index].parent
        out.reverse()
        return out


def _initial_nodes(view: TimedView, symmetry) -> list[Node]:
    """One node per initial symbolic state, each once under the symmetry."""
    out, seen = [], set()
    for s0, tag0, active0, zone0 in view.initial():
        if symmetry is not None:
            s0, tag0, active0, zone0 = symmetry.canonical(s0, tag0, active0, zone0)
        if (s0, tag0) not in seen:
            seen.add((s0, tag0))
            out.append(Node(s0, tag0, active0, zone0, -1, None, 0))
    return out


def _looker(view: TimedView, nodes: list, invariants: Sequence[Callable[[tuple], bool]],
            result: "SearchResult") -> Callable[[int], None]:
    """``look(index)``: record in ``result`` what a new node shows (the invariants it violates, the
    observer clock's largest value)."""
    found = result.found

    def look(index: int) -> None:
        node = nodes[index]
        for k, inv in enumerate(invariants):
            if k not in found and not inv(node.state):
                found[k] = index
        if view.observer is not None and node.tag:
            top = dbm.clock_max(node.zone, len(node.active) + 1, len(node.active) + 1)
            if result.sup is None or top > result.sup:
                result.sup, result.sup_node = top, index
    return look


def _finished(result: "SearchResult", passed: dict, start: float, progress) -> "SearchResult":
    if progress is not None:
        progress.update(len(result.nodes), result.nodes[-1].depth, force=True)
    result.discrete = len({key[0] for key in passed})
    result.seconds = time.perf_counter() - start
    return result


def _bucket(passed: dict[tuple, list[int]], nodes: list, key: tuple, zone) -> list[int] | None:
    """The stored zones of a discrete state (with its observer tag), made ready for ``zone``:
    None if one of them includes it, else the list with every zone it includes marked dead and
    dropped (zone inclusion: only maximal zones are kept and expanded)."""
    bucket = passed.get(key)
    if bucket is None:
        bucket = passed[key] = []
        return bucket
    for other in bucket:
        if dbm.includes(nodes[other].zone, zone):
            return None
    keep = []
    for other in bucket:
        if dbm.includes(zone, nodes[other].zone):
            nodes[other].alive = False
        else:
            keep.append(other)
    bucket[:] = keep
    return bucket


def _limit(count: int, start: float, max_states: int | None, timeout: float | None,
           max_memory_mb: int | None) -> Stop | None:
    """The search's own limit it has reached, or None."""
    if max_states is not None and count >= max_states:
        return state_limit(max_states)
    if timeout is not None and time.perf_counter() - start > timeout:
        return time_limit(timeout)
    if max_memory_mb is not None and resident_mb() > max_memory_mb:
        return memory_limit(max_memory_mb, exact=True)
    return None


def search(view: TimedView, invariants: Sequence[Callable[[tuple], bool]] = (), deadlock: bool = False,
           symmetry=None, max_states: int | None = None, timeout: float | None = None,
           max_memory_mb: int | None = None, progress=None, stop_when_found: bool = False) -> SearchResult:
    """Explore the zone graph; test ``invariants`` on every discrete state reached.

    With an observer in ``view``, the largest value its clock reaches is recorded.
    """
    start = time.perf_counter()
    nodes = _initial_nodes(view, symmetry)
    passed: dict[tuple, list[int]] = {(node.state, node.tag): [k] for k, node in enumerate(nodes)}
    found: dict[int, int] = {}
    result = SearchResult(nodes, 0, True, Stop("zone graph exhausted", StopReason.EXHAUSTED), 0.0, 0, found)
    watches = len(invariants)

    look = _looker(view, nodes, invariants, result)
    for k in range(len(nodes)):
        look(k)
    frontier = list(range(len(nodes)))
    head = 0
    successors = view.successors
    canon = symmetry.canonical if symmetry is not None else None
    try:
        poll()
        while head < len(frontier):
            if stop_when_found and watches and len(found) == watches and (not deadlock or result.deadlock is not None):
                result.complete, result.reason = False, Stop("every watched property failed; search stopped",
                                                                StopReason.ALL_FAILED)
                break
            index = frontier[head]
            head += 1
            if head & 255 == 0:
                poll()                  # Ctrl-C and the command's deadline
            node = nodes[index]
            if not node.alive:
                continue
            succ = successors(node.state, node.tag, node.active, node.zone)
            result.transitions += len(succ)
            if not succ and deadlock and result.deadlock is None and not view.enabled(node.state):
                result.deadlock = index
            for command, t, tag, active, zone, _ in succ:
                if canon is not None:
                    t, tag, active, zone = canon(t, tag, active, zone)
                bucket = _bucket(passed, nodes, (t, tag), zone)
                if bucket is None:
                    continue            # a stored zone of the same state includes this one
                nodes.append(Node(t, tag, active, zone, index, command, node.depth + 1))
                new = len(nodes) - 1
                bucket.append(new)
                frontier.append(new)
                look(new)
            count = len(nodes)
            # an expansion adds any number of nodes, so the count can step over every multiple of
            # 256: the limits are polled by expansions, and the state limit after each one
            if head & 255 == 0 or (max_states is not None and count >= max_states):
                if progress is not None:
                    progress.update(count, node.depth)
                stopped = _limit(count, start, max_states, timeout, max_memory_mb)
                if stopped is not None:
                    result.complete, result.reason = False, stopped
                    break
    except STOPPED as stop:
        result.complete, result.reason = False, interrupt_reason(stop)
    return _finished(result, passed, start, progress)
