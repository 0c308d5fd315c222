"""Liveness of the walk cycle: steps complete infinitely often, under weak fairness and
finitely many faults.

The untimed graph is built in full (no symmetry reduction). A violation is a
reachable cycle that completes no step and is weakly fair: every command
enabled in all of its states is taken on it. Faults never lie on a cycle (each
one spends the budget), which is what "finitely many faults" means here.

Algorithm: remove the step-completing edges, split the rest into strongly
connected components (iterative Tarjan). A component with at least one edge
contains a weakly fair cycle exactly when every command enabled in all of its
states labels some edge inside it: then a cycle through all of its edges is
fair, and otherwise any cycle inside it leaves that command enabled forever and
never takes it. The counterexample is a lasso: the shortest path to the
component, then a cycle through its edges.

Faults are the environment's choice and are exempt from fairness: a run may keep
a fault unused for ever, so a fault enabled all around a cycle does not make it
unfair (finitely many faults means any number up to the budget, including none).
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

from ...semantics.expr import Expr
from ...semantics.functions import guard_function
from ...semantics.system import FAULT, TransitionSystem

from ..results import NO_STEP, state_limit
from ..runtime.budget import poll


@dataclass
class LivenessResult:
    holds: bool | None
    states: int
    stem: list[tuple[int | None, tuple[int, ...]]] | None = None   # path to the cycle
    cycle: list[tuple[int, tuple[int, ...]]] | None = None         # (command, state) around the cycle
    reason: str = ""


def check_walk_liveness(ts: TransitionSystem, step_commands: set[int], max_states: int | None = None,
                        goal: Expr | None = None) -> LivenessResult:
    """Steps recur (``step_commands``), or, with ``goal``, a state where ``goal`` holds recurs: the
    same search, where an edge into a goal state counts as progress, as a step edge does, so a
    violation is a weakly fair cycle all of whose states miss the goal."""
    if not step_commands and goal is None:
        return LivenessResult(None, 0, reason=NO_STEP)
    graph = _graph(ts, max_states)
    if isinstance(graph, LivenessResult):
        return graph
    states, parent, edges = graph
    n = len(states)
    good = None
    if goal is not None:
        holds = guard_function(goal, "goal")
        good = [bool(holds(s)) for s in states]
    faults = {i for i, c in enumerate(ts.commands) if c.klass == FAULT}     # the environment's: not fair
    comp, components = _stepless_components(edges, step_commands, good)
    for c, members in enumerate(components):
        inside = [(v, cmd, w) for v in members for cmd, w in edges[v]
                  if comp[w] == c and not _progress(cmd, w, step_commands, good)]
        if not inside:
            continue
        always = set(cmd for cmd, _ in edges[members[0]]) - faults
        for v in members[1:]:
            always &= {cmd for cmd, _ in edges[v]}
        taken = {cmd for _, cmd, _ in inside}
        if always <= taken:
            entry = min(members)            # BFS ids: the smallest is the closest to the start
            return LivenessResult(False, n, _stem(entry, parent, states), _cycle(entry, inside, states))
    return LivenessResult(True, n)




def _graph(ts: TransitionSystem, max_states: int | None):
    """The whole reachable graph breadth-first: states, each one's parent, each one's edges
    (a ``LivenessResult`` instead when it outgrows ``max_states``)."""
    ids: dict[tuple[int, ...], int] = {ts.initial: 0}
    states = [ts.initial]
    parent: list[tuple[int, int | None]] = [(-1, None)]
    edges: list[list[tuple[int, int]]] = []
    queue = deque([0])
    while queue:
        k = queue.popleft()
        if k & 4095 == 0:
            poll()
        out = []
        for command, nxt in ts.successors(states[k]):
            j = ids.get(nxt)
            if j is None:
                j = ids[nxt] = len(states)
                states.append(nxt)
                parent.append((k, command))
                queue.append(j)
                if max_states is not None and len(states) > max_states:
                    return LivenessResult(None, len(states), reason=state_limit(max_states))
            out.append((command, j))
        edges.append(out)
    return states, parent, edges


def _progress(command: int, target: int, step_commands: set[int], good: list[bool] | None) -> bool:
    """An edge that makes progress: a step, or (for a recurrence) an edge into a state where the goal holds."""
    return command in step_commands or (good is not None and good[target])


def _stepless_components(edges: list[list[tuple[int, int]]], step_commands: set[int],
                         good: list[bool] | None = None):
    """The strongly connected components of the graph without the step-completing edges (and,
    with ``good``, without the edges into good states) (iterative Tarjan): each state's
    component, and the components' members."""
    n = len(edges)
    index = [-1] * n
    low = [0] * n
    on_stack = [False] * n
    stack: list[int] = []
    comp = [-1] * n
    components: list[list[int]] = []
    counter = 0
    for root in range(n):
        if index[root] != -1:
            continue
        work = [(root, 0)]
        index[root] = low[root] = counter
        counter += 1
        stack.append(root)
        on_stack[root] = True
        while work:
            if counter & 4095 == 0:
                poll()
            v, i = work[-1]
            succ = edges[v]
            while i < len(succ) and _progress(succ[i][0], succ[i][1], step_commands, good):
                i += 1
            if i < len(succ):
                work[-1] = (v, i + 1)
                w = succ[i][1]
                if index[w] == -1:
                    index[w] = low[w] = counter
                    counter += 1
                    stack.append(w)
                    on_stack[w] = True
                    work.append((w, 0))
                elif on_stack[w]:
                    low[v] = min(low[v], index[w])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[v])
            if low[v] == index[v]:
                members = []
                while True:
                    w = stack.pop()
                    on_stack[w] = False
                    comp[w] = len(components)
                    members.append(w)
                    if w == v:
                        break
                components.append(members)
    return comp, components


def _stem(k: int, parent, states) -> list[tuple[int | None, tuple[int, ...]]]:
    out = []
    while k != -1:
        p, command = parent[k]
        out.append((command, states[k]))
        k = p
    out.reverse()
    return out


def _cycle(entry: int, inside, states) -> list[tuple[int, tuple[int, ...]]]:
    """A cycle from ``entry`` back to it inside the component (shortest by breadth-first search)."""
    adjacency: dict[int, list[tuple[int, int]]] = {}
    for v, cmd, w in inside:
        adjacency.setdefault(v, []).append((cmd, w))
    back = {}
    queue = deque()
    for cmd, w in adjacency.get(entry, []):
        if w not in back:
            back[w] = (entry, cmd)
            queue.append(w)
    while queue and entry not in back:
        v = queue.popleft()
        for cmd, w in adjacency.get(v, []):
            if w not in back:
                back[w] = (v, cmd)
                queue.append(w)
    path = []
    k = entry
    while True:
        v, cmd = back[k]
        path.append((cmd, states[k]))
        k = v
        if k == entry:
            break
    path.reverse()
    return path
