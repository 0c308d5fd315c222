"""Concrete timed runs: firing times, in ticks, for a sequence of commands.

Along a sequence of firings ``c_1 .. c_k`` from the initial state, the timed
semantics is a set of difference constraints over the firing times
``t_1 <= .. <= t_k`` (``t_0 = 0``): each fired command's clock (time since it was
last enabled, or since its own previous firing) is inside its window; no
command enabled before an event has waited past its hi; no time passes while an
urgent command is enabled. The sequence is a run of the timed model exactly
when the system has a solution (no negative cycle), and an integer one exists
because every bound is an integer. Shortest paths give a solution and the
largest possible duration between two events, which is how a sup witness's
value is confirmed on a concrete run.

This is independent of the zone graph: it rechecks the timing of a path the
symbolic search found, from the windows alone.
"""

from __future__ import annotations

from dataclasses import dataclass

from ...semantics.system import FAULT, TransitionSystem

INF = float("inf")


@dataclass
class Timed:
    commands: list[int]
    times: list[int]          # firing time of each command, ticks
    end: int                  # the run's end (>= the last firing)
    states: list[tuple]       # the state after each firing, initial state first
    start: int | None = None  # for a bound's witness: the event that began the episode (0: the start)


class _Graph:
    def __init__(self, n: int) -> None:
        self.n = n
        self.edges: list[tuple[int, int, int]] = []

    def le(self, v: int, u: int, w: int) -> None:
        """t_v - t_u <= w"""
        self.edges.append((u, v, w))

    def shortest(self, source: int | None) -> list[float] | None:
        """Bellman-Ford (queue-based); source None means a virtual source to every node."""
        n = self.n
        dist = [0.0] * n if source is None else [INF] * n
        if source is not None:
            dist[source] = 0
        adj: list[list[tuple[int, int]]] = [[] for _ in range(n)]
        for u, v, w in self.edges:
            adj[u].append((v, w))
        from collections import deque
        queue = deque(range(n) if source is None else [source])
        inq = [True] * n if source is None else [i == source for i in range(n)]
        count = [0] * n
        while queue:
            u = queue.popleft()
            inq[u] = False
            du = dist[u]
            for v, w in adj[u]:
                if du + w < dist[v]:
                    dist[v] = du + w
                    if not inq[v]:
                        count[v] += 1
                        if count[v] > n:
                            return None
                        inq[v] = True
                        queue.append(v)
        return dist


def constraints(ts: TransitionSystem, commands: list[int]) -> tuple[_Graph, list[tuple], list[dict[int, int]]]:
    """The difference constraints of the run (nodes 0..k events, k+1 the end point)."""
    k = len(commands)
    g = _Graph(k + 2)
    state = ts.initial
    states = [state]
    since: dict[int, int] = {}          # command -> event index its clock started at
    history: list[dict[int, int]] = []
    enabled = [i for i, guard in enumerate(ts.guards) if guard(state)]
    for c in enabled:
        since[c] = 0
    for j, c in enumerate(commands, 1):
        if not ts.guards[c](state):
            raise ValueError(f"step {j}: {ts.commands[c].name} is not enabled")
        urgent_now = [d for d in enabled if ts.urgent[d]]
        if urgent_now and not ts.urgent[c]:
            raise ValueError(f"step {j}: {ts.commands[c].name} fires while an urgent command is enabled")
        g.le(j - 1, j, 0)                       # t_{j-1} <= t_j
        if urgent_now:
            g.le(j, j - 1, 0)                   # no time passes
        for d in enabled:                       # deadlines of everything enabled before event j
            if ts.commands[d].klass != FAULT and not ts.urgent[d]:
                g.le(j, since[d], ts.commands[d].window[1])
        if ts.commands[c].klass != FAULT and not ts.urgent[c]:
            lo, _ = ts.commands[c].window
            g.le(since[c], j, -lo)              # t_j - t_since >= lo
        history.append(dict(since))
        nxt = ts.effects[c](state)
        now_enabled = [i for i, guard in enumerate(ts.guards) if guard(nxt)]
        before = set(enabled)
        new_since = {}
        for d in now_enabled:
            new_since[d] = since[d] if (d in before and d != c) else j
        since, enabled, state = new_since, now_enabled, nxt
        states.append(state)
    # the end point: after the last event, within every deadline still running
    g.le(k, k + 1, 0)
    if any(ts.urgent[d] for d in enabled):
        g.le(k + 1, k, 0)
    for d in enabled:
        if ts.commands[d].klass != FAULT and not ts.urgent[d]:
            g.le(k + 1, since[d], ts.commands[d].window[1])
    history.append(dict(since))
    return g, states, history


def concretize(ts: TransitionSystem, commands: list[int], hold: tuple[int, int] | None = None,
               stretch: bool = False) -> Timed | None:
    """Integer firing times for ``commands``, or None if no timed run fires them in this order.

    ``hold = (event, ticks)`` further asks that the end point come at least ``ticks`` after
    that event (0 is the start), as a sup witness does. With ``stretch`` the end point is
    put as late as the constraints allow.
    """
    g, states, _ = constraints(ts, commands)
    k = len(commands)
    g.le(0, k + 1, 0)
    g.le(k + 1, 0, 10 ** 12)
    if hold is not None:
        g.le(hold[0], k + 1, -hold[1])
    dist = g.shortest(None)
    if dist is None:
        return None
    if stretch:
        # the latest end relative to t_0: a shortest path from 0 to the end in the constraint graph
        far = g.shortest(0)
        if far is None:
            return None
        g.le(k + 1, 0, int(far[k + 1]))
        g.le(0, k + 1, -int(far[k + 1]))
        dist = g.shortest(None)
        if dist is None:
            return None
    base = dist[0]
    times = [int(d - base) for d in dist]
    return Timed(list(commands), times[1:k + 1], times[k + 1], states)


def longest(ts: TransitionSystem, commands: list[int], start: int) -> int | None:
    """The longest time the end point can come after event ``start`` on this firing sequence."""
    g, _, _ = constraints(ts, commands)
    dist = g.shortest(start)
    if dist is None or g.shortest(None) is None:
        return None
    value = dist[len(commands) + 1]
    return None if value == INF else int(value)
