"""The timed system in TChecker's file format, and ``tck-reach`` as the independent timed checker.

Translation (docs/timed.md, "Cross-checks"). The variables become bounded
integers. Every command with a clock is its own process ``pC`` with locations
``off`` (guard false; no constraint on its clock ``xC``), ``on`` (guard true;
invariant ``xC <= hi``) and ``u`` (urgent: it has just fired). Clockless
commands (urgent reactions and faults) belong to one process ``sys`` whose
location says whether an urgent command is enabled (``hurry``, an urgent
location, so time stops) or not (``calm``); ``sys`` goes to ``u`` when one of
its commands fires.

A firing edge makes the command's assignments and starts an *update chain*:
the integer ``turn`` names, one after another, every process whose guard reads
a variable the command wrote; each moves to ``on`` (resetting its clock when it
was off) or ``off`` by its guard, and the firing process moves last, so some
process is in an urgent location until the chain ends and time cannot pass
inside it. Firing edges need ``turn`` idle. A clock is therefore reset exactly
when its command becomes enabled, or fires and stays enabled, as in
docs/semantics.md §11, and a disabled command's clock is constrained by nothing:
TChecker's local LU extrapolation forgets it, so the zones carry no more than
gaitnet's. (The first export let disabled clocks run with a huge slack instead;
TChecker then kept their values apart and ran out of memory at the default
timing.) Synchronisation is never used: every edge belongs to one process.

A monitor process moves to a location labelled ``bad_K`` when invariant K is
false, or ``dead`` when nothing is enabled, both only between chains.
TChecker's expressions have no ``||``: a boolean becomes an integer term built
from ``if ... then ... else``. Nothing here is a second semantics: it prints the
compiled commands' guards, assignments and windows.
"""

from __future__ import annotations

import re
import shutil
import subprocess
import tempfile
from pathlib import Path
from typing import Sequence

from semantics.expr import And, Arith, Cmp, Const, Expr, Ite, Not, Or, Var, any_of
from semantics.system import FAULT, TransitionSystem


def _ident(name: str) -> str:
    text = re.sub(r"[^A-Za-z0-9_]", "_", name)
    return text if text[:1].isalpha() else "v_" + text


def identifiers(ts: TransitionSystem) -> list[str]:
    """One identifier per variable, unique, for the timed tools' formats (TChecker and UPPAAL)."""
    names: list[str] = []
    for v in ts.variables:
        ident = _ident(v.name)
        while ident in names:
            ident += "_"
        names.append(ident)
    return names


class _Printer:
    def __init__(self, names: Sequence[str]) -> None:
        self.names = names

    def term(self, e: Expr) -> str:
        """An integer term (booleans are 0 or 1)."""
        if isinstance(e, Const):
            return str(int(e.value))
        if isinstance(e, Var):
            return self.names[e.index]
        if isinstance(e, Arith):
            return f"({self.term(e.left)} {e.op} {self.term(e.right)})"
        if isinstance(e, Ite):
            return f"(if {self.test(e.cond)} then {self.term(e.then)} else {self.term(e.other)})"
        return f"(if {self.test(e)} then 1 else 0)"

    def test(self, e: Expr) -> str:
        """A TChecker expression (a conjunction of atomic expressions) true when ``e`` is."""
        if isinstance(e, Const):
            return "1 == 1" if e.value else "1 == 0"
        if isinstance(e, Var):
            return f"{self.names[e.index]} != 0"
        if isinstance(e, Cmp):
            return f"{self.term(e.left)} {e.op} {self.term(e.right)}"
        if isinstance(e, And):
            return " && ".join(self.test(a) for a in e.args)
        if isinstance(e, Not):
            return f"{self.term(e.arg)} == 0"
        if isinstance(e, Or):
            inner = "0"
            for a in reversed(e.args):
                inner = f"(if {self.test(a)} then 1 else {inner})"
            return f"{inner} != 0"
        if isinstance(e, Arith):
            return f"{self.term(e)} != 0"
        if isinstance(e, Ite):
            return f"{self.term(e)} != 0"
        raise TypeError(repr(e))


def update_chains(ts: TransitionSystem) -> tuple[list[int], dict[int, list[int]]]:
    """(clocked commands, the chain of members each command's firing updates).

    Members are clocked command indices and ``-1`` for ``sys``. A clocked
    command's chain starts with ``sys`` (its urgency may change) and ends with
    the command itself; a clockless command's chain ends with ``sys``.
    """
    clocked = [i for i, c in enumerate(ts.commands) if not ts.urgent[i] and c.klass != FAULT]
    reads = {c: {x.index for x in _vars(ts.commands[c].guard)} for c in clocked}
    chains: dict[int, list[int]] = {}
    for i in range(len(ts.commands)):
        written = set(ts.writes[i])
        others = [d for d in clocked if d != i and written & reads[d]]
        chains[i] = [-1] + others + [i] if i in reads else others + [-1]
    return clocked, chains


def to_tchecker(ts: TransitionSystem, invariants: Sequence[Expr] = (), deadlock: bool = True,
                name: str = "gaitnet", steps: Sequence[int] | None = None) -> str:
    """The TChecker model of ``ts``; labels ``bad_K`` for invariant K and ``dead`` for deadlock.

    With ``steps`` (the commands that complete a step), the model is for ``tck-liveness``
    instead: a process ``live`` may at any moment guess that no step follows (location
    ``quiet``, label ``nostep``; the step commands' edges are then closed), and a process
    ``clockwork`` with clock ``y`` visits its label ``tick`` at most once a tick, only while
    a non-fault command is enabled. An accepting cycle through ``nostep`` and ``tick`` is
    a non-Zeno run of the system that fires commands for ever and completes no step: a
    walk-liveness violation, in the definition docs/properties.md gives.
    """
    names = identifiers(ts)
    p = _Printer(names)
    n = len(ts.commands)
    clocked, chains = update_chains(ts)
    pos = {c: k for k, c in enumerate(clocked)}
    pos[-1] = len(clocked)
    idle = len(clocked) + 1
    urgent = any_of(c.guard for i, c in enumerate(ts.commands) if ts.urgent[i])
    hurry0 = any(ts.guards[i](ts.initial) for i in range(n) if ts.urgent[i])
    lines = [f"# {name}: generated by gaitnet from the compiled system {ts.fingerprint()[:16]}",
             "# pC: command C with clock xC (off / on / u just fired); sys: clockless commands;",
             f"# turn: the process updating its location after a firing ({idle}: none); fired: the command",
             f"system:{_ident(name)}"]
    for v, ident in zip(ts.variables, names):
        lines.append(f"int:1:0:{v.domain - 1}:{v.initial}:{ident}")
    lines.append(f"int:1:0:1:{int(hurry0)}:urg")
    lines.append(f"int:1:0:{idle}:{idle}:turn")
    lines.append(f"int:1:0:{max(n - 1, 0)}:0:fired")
    step_set = set(steps or ())
    if steps is not None:
        lines.append("int:1:0:1:0:quiet")
        lines.append("clock:1:y")
    for c in clocked:
        lines.append(f"clock:1:x{c}")
    for i in range(n):
        lines.append(f"event:e{i}")
    lines.append("event:update")
    lines.append("event:e_bad")

    def successor(member: int) -> str:
        """``turn``'s next value after ``member`` updates, by the command that fired."""
        nexts: dict[int, list[int]] = {}
        for i, chain in chains.items():
            if member in chain:
                k = chain.index(member)
                nexts.setdefault(idle if k + 1 == len(chain) else pos[chain[k + 1]], []).append(i)
        if not nexts:
            return str(idle)
        common = max(sorted(nexts), key=lambda v: len(nexts[v]))
        text = str(common)
        for value in sorted(nexts, reverse=True):
            if value == common:
                continue
            for i in nexts[value]:
                text = f"(if fired == {i} then {value} else {text})"
        return text

    def fire(i: int, proc: str, source: str) -> str:
        c = ts.commands[i]
        guard = ["turn == %d" % idle, p.test(c.guard)]
        if not ts.urgent[i] and c.klass != FAULT and not (isinstance(urgent, Const) and not urgent.value):
            guard.append("urg == 0")
        if i in pos and c.window[0]:
            guard.append(f"x{i}>={c.window[0]}")
        if i in step_set:
            guard.append("quiet == 0")
        stmts = [f"local tmp{k} = {p.term(e)}" for k, (_, e) in enumerate(c.assign)]
        stmts += [f"{names[v]} = tmp{k}" for k, (v, _) in enumerate(c.assign)]
        stmts += [f"urg = {p.term(urgent)}", f"fired = {i}", f"turn = {pos[chains[i][0]]}"]
        return f"edge:{proc}:{source}:u:e{i}{{provided:{' && '.join(guard)}:do:{'; '.join(stmts)}}}"

    # when the chain ends, which command fired is forgotten: states differ only in what matters
    forget = f"fired = (if turn == {idle} then 0 else fired)"
    # the clockless commands
    lines.append("process:sys")
    lines.append(f"location:sys:calm{{{'initial:' if not hurry0 else ''}}}")
    lines.append(f"location:sys:hurry{{{'initial::' if hurry0 else ''}urgent:}}")
    lines.append("location:sys:u{urgent:}")
    for i, c in enumerate(ts.commands):
        if i not in pos:
            lines.append(fire(i, "sys", "hurry" if ts.urgent[i] else "calm"))
    after = successor(-1)
    for source in ("calm", "hurry", "u"):
        lines.append(f"edge:sys:{source}:hurry:update{{provided:turn == {pos[-1]} && urg == 1:"
                     f"do:turn = {after}; {forget}}}")
        lines.append(f"edge:sys:{source}:calm:update{{provided:turn == {pos[-1]} && urg == 0:"
                     f"do:turn = {after}; {forget}}}")
    # one process per clocked command
    for c in clocked:
        cmd = ts.commands[c]
        proc = f"p{c}"
        lines.append(f"process:{proc}")
        on0 = bool(ts.guards[c](ts.initial))
        lines.append(f"location:{proc}:off{{{'initial:' if not on0 else ''}}}")
        lines.append(f"location:{proc}:on{{{'initial::' if on0 else ''}invariant:x{c}<={cmd.window[1]}}}")
        lines.append(f"location:{proc}:u{{urgent:}}")
        lines.append(fire(c, proc, "on"))
        after = successor(c)
        test, negated = p.test(cmd.guard), p.test(Not(cmd.guard))
        for source in ("off", "on", "u"):
            reset = "" if source == "on" else f"x{c} = 0; "
            lines.append(f"edge:{proc}:{source}:on:update{{provided:turn == {pos[c]} && {test}:"
                         f"do:{reset}turn = {after}; {forget}}}")
            lines.append(f"edge:{proc}:{source}:off:update{{provided:turn == {pos[c]} && {negated}:"
                         f"do:turn = {after}; {forget}}}")
    if steps is not None:
        acting = any_of(c.guard for c in ts.commands if c.klass != FAULT)
        lines.append("process:live")
        lines.append("location:live:free{initial:}")
        lines.append("location:live:quiet{labels:nostep}")
        lines.append(f"edge:live:free:quiet:update{{provided:turn == {idle}:do:quiet = 1}}")
        lines.append("process:clockwork")
        lines.append("location:clockwork:wait{initial:}")
        lines.append("location:clockwork:tick{labels:tick}")
        lines.append(f"edge:clockwork:wait:tick:update{{provided:quiet == 1 && turn == {idle} && y>=1 && {p.test(acting)}:"
                     "do:y = 0}")
        lines.append("edge:clockwork:tick:wait:update{}")
        return "\n".join(lines) + "\n"
    lines.append("process:mon")
    lines.append("location:mon:ok{initial:}")
    for k, e in enumerate(invariants):
        lines.append(f"location:mon:bad{k}{{labels:bad_{k}}}")
        lines.append(f"edge:mon:ok:bad{k}:e_bad{{provided:turn == {idle} && {p.test(Not(e))}}}")
    if deadlock:
        lines.append("location:mon:dead{labels:dead}")
        nothing = Not(any_of(c.guard for c in ts.commands))
        lines.append(f"edge:mon:ok:dead:e_bad{{provided:turn == {idle} && {p.test(nothing)}}}")
    return "\n".join(lines) + "\n"


def _vars(e: Expr) -> list[Var]:
    out, stack = [], [e]
    while stack:
        x = stack.pop()
        if isinstance(x, Var):
            out.append(x)
        elif isinstance(x, Not):
            stack.append(x.arg)
        elif isinstance(x, (And, Or)):
            stack.extend(x.args)
        elif isinstance(x, (Cmp, Arith)):
            stack.extend((x.left, x.right))
        elif isinstance(x, Ite):
            stack.extend((x.cond, x.then, x.other))
    return out


def tck_reach() -> str | None:
    return shutil.which("tck-reach")


def tck_liveness() -> str | None:
    return shutil.which("tck-liveness")


def accepting_cycle(model: str, labels: Sequence[str] = ("nostep", "tick"), timeout: float = 600) -> tuple[bool, dict]:
    """Run tck-liveness (Couvreur's SCC algorithm) for a cycle visiting every label."""
    binary = tck_liveness()
    if binary is None:
        raise FileNotFoundError("tck-liveness")
    return _run([binary, "-a", "couvscc", "-l", ",".join(labels)], model, timeout, "CYCLE")


def _run(command: list[str], model: str, timeout: float, key: str) -> tuple[bool, dict]:
    with tempfile.TemporaryDirectory() as work:
        path = Path(work, "model.tck")
        path.write_text(model)
        done = subprocess.run(command + [str(path)], capture_output=True, text=True, timeout=timeout)
    if done.returncode != 0:
        raise RuntimeError(f"{Path(command[0]).name} failed: {done.stderr[-2000:]}")
    stats = {}
    for line in done.stdout.splitlines():
        if " " in line:
            k, _, value = line.partition(" ")
            stats[k.strip()] = value.strip()
    return stats.get(key, "").lower() == "true", stats


def reach(model: str, labels: Sequence[str], algorithm: str = "covreach", timeout: float = 600) -> tuple[bool, dict]:
    """Run tck-reach for ``labels`` (all must hold in one state); returns (reachable, statistics)."""
    binary = tck_reach()
    if binary is None:
        raise FileNotFoundError("tck-reach")
    return _run([binary, "-a", algorithm, "-s", "bfs", "-l", ",".join(labels)], model, timeout, "REACHABLE")
