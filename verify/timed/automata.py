"""The timed system as a network of timed automata: one structure, printed for TChecker and UPPAAL.

Both exports print this network, so the encoding that ``tck-reach`` cross-checks
against gaitnet's zone graph is the one UPPAAL users get (docs/timed.md,
"Cross-checks"). The translation, in short: every command with a clock is its
own process ``pC`` with locations ``off`` (guard false; its clock ``xC`` is
constrained by nothing), ``on`` (guard true; invariant ``xC <= hi``) and ``u``
(urgent: it has just fired). Clockless commands (urgent reactions and faults)
belong to one process ``sys`` whose location says whether an urgent command is
enabled (``hurry``, urgent, so time stops) or not (``calm``).

A firing edge makes the command's assignments and starts an *update chain*: the
integer ``turn`` names, one after another, every process whose guard reads a
variable the command wrote; each moves to ``on`` (resetting its clock when it
was off) or ``off`` by its guard, and the firing process moves last, so some
process is in an urgent location until the chain ends and time cannot pass
inside it. A clock is therefore reset exactly when its command becomes enabled,
or fires and stays enabled, as docs/semantics.md §11 says. Synchronisation is
never used: every edge belongs to one process.

A monitor process ``mon`` moves to ``bad_K`` when invariant K is false, or to
``dead`` when nothing is enabled, both only between chains. Nothing here is a
second semantics: the guards, assignments and windows are the compiled
commands' own expressions; only the chain bookkeeping is added.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Sequence

from ...semantics.expr import And, Cmp, Const, Expr, Ite, Not, Var, any_of, reads
from ...semantics.system import FAULT, TransitionSystem


@dataclass(frozen=True)
class IntVar:
    name: str
    lo: int
    hi: int
    initial: int


@dataclass
class Location:
    name: str
    initial: bool = False
    urgent: bool = False
    invariant: tuple[str, int] | None = None     # (clock, hi): clock <= hi
    labels: tuple[str, ...] = ()


@dataclass
class Edge:
    source: str
    target: str
    event: str
    guard: list[Expr] = field(default_factory=list)           # a conjunction over integer variables
    clock_guard: tuple[str, int] | None = None                # (clock, lo): clock >= lo
    resets: list[str] = field(default_factory=list)           # clocks set to 0
    updates: list[list[tuple[int, Expr]]] = field(default_factory=list)   # groups, each assigned at once


@dataclass
class Process:
    name: str
    locations: list[Location] = field(default_factory=list)
    edges: list[Edge] = field(default_factory=list)

    def initial(self) -> Location:
        return next(loc for loc in self.locations if loc.initial)


@dataclass
class Automata:
    name: str
    comment: list[str]
    ints: list[IntVar]              # index i is Var(i) in every expression
    clocks: list[str]
    processes: list[Process]
    events: list[str]
    labels: dict[str, str]          # label -> what reaching it means
    watches: list = field(default_factory=list)     # the measured episodes (``Watch``), process wK each

    def var(self, name: str) -> Var:
        return Var(next(i for i, v in enumerate(self.ints) if v.name == name), name)


def ident(name: str) -> str:
    text = re.sub(r"[^A-Za-z0-9_]", "_", name)
    return text if text[:1].isalpha() else "v_" + text


def identifiers(ts: TransitionSystem) -> list[str]:
    """One identifier per variable, unique, for the timed tools' formats."""
    names: list[str] = []
    for v in ts.variables:
        name = ident(v.name)
        while name in names:
            name += "_"
        names.append(name)
    return names


def update_chains(ts: TransitionSystem) -> tuple[list[int], dict[int, list[int]]]:
    """(clocked commands, the chain of members each command's firing updates).

    Members are clocked command indices and ``-1`` for ``sys``. A clocked
    command's chain starts with ``sys`` (its urgency may change) and ends with
    the command itself; a clockless command's chain ends with ``sys``.
    """
    clocked = [i for i, c in enumerate(ts.commands) if not ts.urgent[i] and c.klass != FAULT]
    read = {c: reads(ts.commands[c].guard) for c in clocked}
    chains: dict[int, list[int]] = {}
    for i in range(len(ts.commands)):
        written = set(ts.writes[i])
        others = [d for d in clocked if d != i and written & read[d]]
        chains[i] = [-1] + others + [i] if i in read else others + [-1]
    return clocked, chains


def _is(var: Var, value: int) -> Expr:
    return Cmp("==", var, Const(value))


@dataclass(frozen=True)
class Watch:
    """A measured episode for the export: a response's wait (``answer`` ends it) or a bound's
    stretch (``answer`` None: it ends when ``trigger`` is false); ``deadline`` ticks put a
    ``late_K`` label past it."""

    title: str
    trigger: Expr
    answer: Expr | None = None
    deadline: int | None = None


def automata(ts: TransitionSystem, invariants: Sequence[Expr] = (), deadlock: bool = True,
             name: str = "gaitnet", steps: Sequence[int] | None = None,
             titles: Sequence[str] = (), watches: Sequence[Watch] = ()) -> Automata:
    """The network of timed automata of ``ts``; labels ``bad_K`` for invariant K, ``dead`` for deadlock,
    and ``bad`` on all of them (one search decides that every property holds).

    ``titles`` name the invariants in what the labels mean.

    ``watches``: one process ``wK`` per measured episode, a member of every update chain (so it
    moves in the very firing that changes what it reads, as the zone checker's observer does),
    with clock ``rK`` reset when the episode begins: location ``wait`` while it lasts, ``late``
    (labels ``late_K`` and ``bad``) once ``rK`` passes a deadline.

    With ``steps`` (the commands that complete a step) the network is for liveness
    instead: a process ``live`` may at any moment guess that no step follows
    (location ``quiet``, label ``nostep``; the step commands' edges are then closed),
    and a process ``clockwork`` with clock ``y`` visits its label ``tick`` at most
    once a tick, only while a non-fault command is enabled. An accepting cycle
    through ``nostep`` and ``tick`` is a non-Zeno run that fires commands for ever
    and completes no step: a walk-liveness violation (docs/properties.md).
    """
    names = identifiers(ts)
    n = len(ts.commands)
    clocked, chains = update_chains(ts)
    watchers = [-2 - k for k in range(len(watches))]
    for i in chains:                        # every firing may begin or end an episode: each watcher moves
        chains[i] = watchers + chains[i]
    urgent = any_of(c.guard for i, c in enumerate(ts.commands) if ts.urgent[i])
    hurry0 = any(ts.guards[i](ts.initial) for i in range(n) if ts.urgent[i])
    ints = [IntVar(ident_, 0, v.domain - 1, v.initial) for v, ident_ in zip(ts.variables, names)]
    idle = len(clocked) + 1 + len(watches)
    extra = ["urg", "turn", "fired"] + (["quiet"] if steps is not None else [])
    for e in extra:                         # the bookkeeping must not shadow a model variable
        if e in names:
            raise ValueError(f"a variable of the compiled system is named {e!r}, which the timed export reserves")
    ints += [IntVar("urg", 0, 1, int(hurry0)), IntVar("turn", 0, idle, idle), IntVar("fired", 0, max(n - 1, 0), 0)]
    how = ["pC: command C with clock xC (off / on / u just fired); sys: clockless commands;",
           f"turn: the process updating its location after a firing ({idle}: none); fired: the command"]
    if steps is not None:
        ints.append(IntVar("quiet", 0, 1, 0))
    net = Automata(name, [f"{ident(name)}: generated by gaitnet from the compiled system {ts.fingerprint()[:16]}"] + how,
                   ints, (["y"] if steps is not None else []) + [f"x{c}" for c in clocked if _clock(ts, c)]
                   + [f"r{k}" for k in range(len(watches))], [],
                   [f"e{i}" for i in range(n)] + ["update", "tau"], {})
    quiet = net.var("quiet") if steps is not None else None
    step_guard = {i: [_is(quiet, 0)] for i in (steps or ())}
    _chain(net, ts, clocked, chains, urgent, hurry0, step_guard, len(watches))
    between = [_is(net.var("turn"), idle)]      # the monitor and the liveness gadget act only between chains
    _watchers(net, ts, watches, clocked, chains, idle, between)
    net.watches = list(watches)
    if steps is not None:
        _liveness_gadget(net, ts, quiet, between)
        return net
    _monitor(net, ts, invariants, deadlock, titles, between)
    return net


def _liveness_gadget(net: Automata, ts: TransitionSystem, quiet: Var, between: list[Expr]) -> None:
    """``live`` guesses that no step follows; ``clockwork`` ticks once a tick while a command is enabled."""
    acting = any_of(c.guard for c in ts.commands if c.klass != FAULT)
    net.processes.append(Process("live", [Location("free", initial=True), Location("quiet", labels=("nostep",))],
                                 [Edge("free", "quiet", "tau", list(between), None, [],
                                       [[(quiet.index, Const(1))]])]))
    net.processes.append(Process("clockwork", [Location("wait", initial=True), Location("tick", labels=("tick",))],
                                 [Edge("wait", "tick", "tau", [_is(quiet, 1)] + between + [acting],
                                       ("y", 1), ["y"], []),
                                  Edge("tick", "wait", "tau")]))
    net.labels = {"nostep": "no step follows", "tick": "a tick passed while a command is enabled"}


def _monitor(net: Automata, ts: TransitionSystem, invariants: Sequence[Expr], deadlock: bool,
             titles: Sequence[str], between: list[Expr]) -> None:
    """The monitor: a location ``badK`` per invariant and ``dead`` for deadlock, entered between chains."""
    monitor = Process("mon", [Location("ok", initial=True)])
    for k, e in enumerate(invariants):
        monitor.locations.append(Location(f"bad{k}", labels=(f"bad_{k}", "bad")))
        monitor.edges.append(Edge("ok", f"bad{k}", "tau", between + [Not(e)]))
        net.labels[f"bad_{k}"] = f"{titles[k] if k < len(titles) else f'invariant {k}'} fails"
    if deadlock:
        monitor.locations.append(Location("dead", labels=("dead", "bad")))
        monitor.edges.append(Edge("ok", "dead", "tau", between + [Not(any_of(c.guard for c in ts.commands))]))
        net.labels["dead"] = "nothing can happen"
    if monitor.locations[1:]:
        net.labels["bad"] = "some property fails or nothing can happen (one search for all of them)"
    net.processes.append(monitor)


def _clock(ts: TransitionSystem, c: int) -> str | None:
    """The clock of a clocked command, or None when its window is [0, 0]."""
    return f"x{c}" if ts.commands[c].window[1] > 0 else None


def _successor(member: int, chains: dict[int, list[int]], pos: dict[int, int], idle: int, fired: Var) -> Expr:
    """``turn``'s next value after ``member`` updates, by the command that fired."""
    nexts: dict[int, list[int]] = {}
    for i, chain in chains.items():
        if member in chain:
            k = chain.index(member)
            nexts.setdefault(idle if k + 1 == len(chain) else pos[chain[k + 1]], []).append(i)
    if not nexts:
        return Const(idle)
    common = max(sorted(nexts), key=lambda v: len(nexts[v]))
    out: Expr = Const(common)
    for value in sorted(nexts, reverse=True):
        if value == common:
            continue
        for i in nexts[value]:
            out = Ite(_is(fired, i), Const(value), out)
    return out


def _positions(clocked: list[int], watchers: int) -> tuple[dict[int, int], int]:
    """Each chain member's value of ``turn`` (clocked commands, ``sys`` as -1, watcher K as -2 - K),
    and ``turn``'s value between chains."""
    pos = {c: k for k, c in enumerate(clocked)}
    pos[-1] = len(clocked)
    for k in range(watchers):
        pos[-2 - k] = len(clocked) + 1 + k
    return pos, len(clocked) + 1 + watchers


def _watchers(net: Automata, ts: TransitionSystem, watches: Sequence[Watch], clocked: list[int],
              chains: dict[int, list[int]], idle: int, between: list[Expr]) -> None:
    """One process per watch: ``free``, ``wait`` (its clock running since the episode began), ``late``."""
    pos, _ = _positions(clocked, len(watches))
    fired = net.var("fired")
    forget = [(fired.index, Ite(_is(net.var("turn"), idle), Const(0), fired))]
    for k, w in enumerate(watches):
        member = -2 - k
        begins = And((w.trigger, Not(w.answer))) if w.answer is not None else w.trigger
        ends = w.answer if w.answer is not None else Not(w.trigger)
        waiting0 = bool(_value(begins, ts.initial))
        locations = [Location("free", initial=not waiting0), Location("wait", initial=waiting0)]
        if w.deadline is not None:
            locations.append(Location("late", labels=(f"late_{k}", "bad")))
            net.labels[f"late_{k}"] = f"{w.title}: a wait longer than {w.deadline} ticks"
        proc = Process(f"w{k}", locations)
        after = _successor(member, chains, pos, idle, fired)
        here = [_is(net.var("turn"), pos[member])]
        for source, target, guard, resets in (("free", "wait", begins, [f"r{k}"]), ("free", "free", Not(begins), []),
                                              ("wait", "wait", Not(ends), []), ("wait", "free", ends, [])):
            proc.edges.append(Edge(source, target, "update", here + [guard], None, resets,
                                   [[(net.var("turn").index, after)], forget]))
        if w.deadline is not None:
            proc.edges.append(Edge("wait", "late", "tau", list(between), (f"r{k}", w.deadline + 1)))
        net.processes.append(proc)


def _value(e: Expr, state: tuple) -> bool:
    from ...semantics.expr import evaluate
    return bool(evaluate(e, state))


def _chain(net: Automata, ts: TransitionSystem, clocked: list[int], chains: dict[int, list[int]],
           urgent: Expr, hurry0: bool, step_guard: dict[int, list[Expr]], watchers: int = 0) -> None:
    """Every firing is followed by an update chain: ``turn`` names each process whose guard
    the firing may change, one after another, and each moves by its guard's new value."""
    n = len(ts.commands)
    pos, idle = _positions(clocked, watchers)
    urg, turn, fired = net.var("urg"), net.var("turn"), net.var("fired")

    def fire(i: int, source: str) -> Edge:
        c = ts.commands[i]
        guard = [_is(turn, idle), c.guard]
        if not ts.urgent[i] and c.klass != FAULT and not (isinstance(urgent, Const) and not urgent.value):
            guard.append(_is(urg, 0))
        guard += step_guard.get(i, [])
        clock_guard = (f"x{i}", c.window[0]) if i in pos and c.window[0] else None
        updates = [list(c.assign)] if c.assign else []
        updates += [[(urg.index, urgent)], [(fired.index, Const(i))], [(turn.index, Const(pos[chains[i][0]]))]]
        return Edge(source, "u", f"e{i}", guard, clock_guard, [], updates)

    # when the chain ends, which command fired is forgotten: states differ only in what matters
    forget = [(fired.index, Ite(_is(turn, idle), Const(0), fired))]
    system = Process("sys", [Location("calm", initial=not hurry0), Location("hurry", initial=hurry0, urgent=True),
                             Location("u", urgent=True)])
    for i in range(n):
        if i not in pos:
            system.edges.append(fire(i, "hurry" if ts.urgent[i] else "calm"))
    after = _successor(-1, chains, pos, idle, fired)
    for source in ("calm", "hurry", "u"):
        for target, value in (("hurry", 1), ("calm", 0)):
            system.edges.append(Edge(source, target, "update", [_is(turn, pos[-1]), _is(urg, value)], None, [],
                                     [[(turn.index, after)], forget]))
    net.processes.append(system)
    for c in clocked:
        cmd = ts.commands[c]
        on0 = bool(ts.guards[c](ts.initial))
        clock = _clock(ts, c)
        # a [0, 0] window needs no clock: an urgent location stops time exactly as x <= 0 would
        on = Location("on", initial=on0, invariant=(clock, cmd.window[1])) if clock else \
            Location("on", initial=on0, urgent=True)
        proc = Process(f"p{c}", [Location("off", initial=not on0), on, Location("u", urgent=True)])
        proc.edges.append(fire(c, "on"))
        after = _successor(c, chains, pos, idle, fired)
        for source in ("off", "on", "u"):
            resets = [clock] if clock and source != "on" else []
            proc.edges.append(Edge(source, "on", "update", [_is(turn, pos[c]), cmd.guard], None, resets,
                                   [[(turn.index, after)], forget]))
            proc.edges.append(Edge(source, "off", "update", [_is(turn, pos[c]), Not(cmd.guard)], None, [],
                                   [[(turn.index, after)], forget]))
        net.processes.append(proc)
