"""A response without clocks: every trigger is eventually answered, under weak fairness and
finitely many faults (UPPAAL's ``P --> Q`` on the untimed graph).

A violation is a reachable state where the trigger P holds and the answer Q does
not, followed by a run that never reaches a Q state and either stops (a state
with no successor) or goes on forever in a weakly fair way. The fair infinite
case is the walk-liveness test (``liveness.py``) on a smaller graph: the states
reachable from such a trigger state through states without Q, with only the
edges between them. A strongly connected component of it with an edge contains
a weakly fair cycle exactly when every command enabled in all of its states
labels an edge inside it; a command enabled throughout that leads to a Q state
is therefore never left unfired, as weak fairness requires. Faults are the
environment's choice, not the controller's, and are exempt from fairness: a run
may keep a fault in hand forever (they never lie on a cycle, each spending the
budget). For a ``[*]`` response each leg's trigger and answer are checked in
turn, on the one graph.

The counterexample is a lasso (the cycle repeats forever) or a path to the dead
end, as a path of (command, state) from the initial state.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass
from typing import Callable

from ...semantics.functions import guard_function
from ...semantics.system import FAULT, TransitionSystem

from ..properties.property import Property
from ..runtime.budget import poll
from .liveness import _graph, _stepless_components, _cycle

Path = list[tuple[int | None, tuple[int, ...]]]


@dataclass
class LeadsToResult:
    holds: bool | None
    states: int
    path: Path | None = None          # to the dead end, or the stem of the lasso then its cycle
    loop_start: int | None = None     # index in ``path`` after which the cycle repeats
    leg: int | None = None            # the leg whose trigger went unanswered (a [*] response)
    reason: str = ""


def check_leads_to(ts: TransitionSystem, prop: Property, max_states: int | None = None) -> LeadsToResult:
    """Decide ``prop`` (kind leads-to) as "eventually" on the full untimed graph."""
    graph = _graph(ts, max_states)
    if not isinstance(graph, tuple):
        return LeadsToResult(None, graph.states, reason=graph.reason)
    states, parent, edges = graph
    faults = {i for i, c in enumerate(ts.commands) if c.klass == FAULT}
    episode = prop.episode
    assert episode is not None and episode.until is not None
    for tag in episode.during:
        trigger = guard_function(episode.during[tag], prop.name)
        answer = guard_function(episode.until[tag], prop.name)
        found = _unanswered(states, parent, edges, trigger, answer, faults)
        if found is not None:
            path, loop = found
            return LeadsToResult(False, len(states), path, loop, tag - 1 if tag > 0 else None)
    return LeadsToResult(True, len(states))


def _unanswered(states, parent, edges, trigger: Callable, answer: Callable, faults: set[int]):
    n = len(states)
    waiting = [not answer(s) for s in states]
    seeds = [v for v in range(n) if waiting[v] and trigger(states[v])]
    if not seeds:
        return None
    # the states a trigger leads to without an answer, breadth-first from the triggers
    came: dict[int, tuple[int, int] | None] = {v: None for v in seeds}
    queue = deque(seeds)
    popped = 0
    while queue:
        v = queue.popleft()
        popped += 1
        if popped & 4095 == 0:      # by states taken, not stored: stored ones step over multiples
            poll()
        if not edges[v]:                                 # a dead end before any answer
            return _path(states, parent, came, v), None
        for command, w in edges[v]:
            if waiting[w] and w not in came:
                came[w] = (v, command)
                queue.append(w)
    inside_edges = [[] for _ in range(n)]
    for v in came:
        inside_edges[v] = [(c, w) for c, w in edges[v] if w in came]
    comp, components = _stepless_components(inside_edges, set())
    for c, members in enumerate(components):
        if members[0] not in came:
            continue
        inside = [(v, cmd, w) for v in members for cmd, w in inside_edges[v] if comp[w] == c]
        if not inside:
            continue
        always = {cmd for cmd, _ in edges[members[0]]} - faults
        for v in members[1:]:
            always &= {cmd for cmd, _ in edges[v]}
        if always <= {cmd for _, cmd, _ in inside}:
            order = {v: k for k, v in enumerate(came)}          # breadth-first: the first is the closest
            entry = min(members, key=lambda v: order[v])
            stem = _path(states, parent, came, entry)
            return stem + _cycle(entry, inside, states), len(stem) - 1
    return None


def _path(states, parent, came, v: int) -> Path:
    """From the initial state to the trigger state (the graph's BFS tree), then within the
    unanswered region to ``v``."""
    tail = []
    while came[v] is not None:
        u, command = came[v]
        tail.append((command, states[v]))
        v = u
    head = []
    k = v
    while k != -1:
        p, command = parent[k]
        head.append((command, states[k]))
        k = p
    head.reverse()
    tail.reverse()
    return head + tail
