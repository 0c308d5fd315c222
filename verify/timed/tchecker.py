"""The timed system in TChecker's file format, and ``tck-reach`` as the independent timed checker.

Translation (docs/verification.md, "Cross-checks"): the variables become bounded
integers; one process ``sys`` with one location takes every command as an edge
labelled with its own event. Each command with a clock gets an integer ``en_c``
(its guard holds) that every edge recomputes after its assignments, and its
clock ``x_c``, reset when the command becomes enabled or fires and stays
enabled. The location's invariant ``x_c <= hi_c + B * (1 - en_c)`` is the
deadline while enabled; ``B`` (10^8 ticks, 46 hours) is so large that a disabled
command's clock never binds in any run that matters (resetting disabled clocks
on every edge instead makes TChecker enumerate every combination of the
conditional resets, and run out of memory). ``urg`` (some urgent command is
enabled) stops time through ``z <= B * (1 - urg)`` with ``z`` reset on every
edge, and guards every non-urgent edge. A monitor process moves to a location labelled
``bad_K`` when invariant K is false, or ``dead`` when nothing is enabled.
Synchronisation is never used: TChecker would enumerate every combination of
the synchronised processes' edges.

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


def _substitute(e: Expr, assign: dict[int, Expr]) -> Expr:
    if isinstance(e, Var):
        return assign.get(e.index, e)
    if isinstance(e, Const):
        return e
    if isinstance(e, Not):
        return Not(_substitute(e.arg, assign))
    if isinstance(e, And):
        return And(tuple(_substitute(a, assign) for a in e.args))
    if isinstance(e, Or):
        return Or(tuple(_substitute(a, assign) for a in e.args))
    if isinstance(e, Cmp):
        return Cmp(e.op, _substitute(e.left, assign), _substitute(e.right, assign))
    if isinstance(e, Arith):
        return Arith(e.op, _substitute(e.left, assign), _substitute(e.right, assign))
    if isinstance(e, Ite):
        return Ite(_substitute(e.cond, assign), _substitute(e.then, assign), _substitute(e.other, assign))
    raise TypeError(repr(e))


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


DISABLED_SLACK = 100_000_000     # ticks a disabled command's clock may run before its invariant binds


def to_tchecker(ts: TransitionSystem, invariants: Sequence[Expr] = (), deadlock: bool = True,
                name: str = "gaitnet") -> str:
    """The TChecker model of ``ts``; labels ``bad_K`` for invariant K and ``dead`` for deadlock."""
    names = []
    for v in ts.variables:
        ident = _ident(v.name)
        while ident in names:
            ident += "_"
        names.append(ident)
    p = _Printer(names)
    n = len(ts.commands)
    clocked = [i for i, c in enumerate(ts.commands) if not ts.urgent[i] and c.klass != FAULT]
    urgent = any_of(c.guard for i, c in enumerate(ts.commands) if ts.urgent[i])
    big = DISABLED_SLACK
    lines = [f"# {name}: generated by gaitnet from the compiled system {ts.fingerprint()[:16]}",
             "# en_c: command c's guard holds (its clock x_c runs); urg: an urgent command is enabled",
             f"system:{_ident(name)}"]
    for v, ident in zip(ts.variables, names):
        lines.append(f"int:1:0:{v.domain - 1}:{v.initial}:{ident}")
    for c in clocked:
        lines.append(f"int:1:0:1:{int(bool(ts.guards[c](ts.initial)))}:en{c}")
        lines.append(f"clock:1:x{c}")
    lines.append(f"int:1:0:1:{int(bool(any(ts.guards[i](ts.initial) for i in range(n) if ts.urgent[i])))}:urg")
    lines.append("clock:1:z")
    for i in range(n):
        lines.append(f"event:e{i}")
    lines.append("event:e_bad")
    lines.append("process:sys")
    # time stops while an urgent command is enabled; a clock bounds only while its command is enabled
    inv = [f"z<={big}*(1-urg)"] + [f"x{c}<={ts.commands[c].window[1]}+{big}*(1-en{c})" for c in clocked]
    lines.append(f"location:sys:l{{initial::invariant:{' && '.join(inv)}}}")
    reads = {c: {x.index for x in _vars(ts.commands[c].guard)} for c in clocked}
    for i, c in enumerate(ts.commands):
        guard = p.test(c.guard)
        if not ts.urgent[i] and not (isinstance(urgent, Const) and not urgent.value):
            guard += " && urg == 0"
        if i in reads and c.window[0]:
            guard += f" && x{i}>={c.window[0]}"
        written = set(ts.writes[i])
        stmts = [f"local tmp{k} = {p.term(e)}" for k, (_, e) in enumerate(c.assign)]
        stmts += [f"{names[v]} = tmp{k}" for k, (v, _) in enumerate(c.assign)]
        for d in clocked:
            if d == i or (written & reads[d]):
                stmts.append(f"local o{d} = en{d}")
                stmts.append(f"en{d} = {p.term(ts.commands[d].guard)}")
                cond = "1 == 1" if d == i else f"o{d} == 0"
                stmts.append(f"if en{d} == 1 && {cond} then x{d} = 0 end")
        stmts.append(f"urg = {p.term(urgent)}")
        stmts.append("z = 0")
        lines.append(f"edge:sys:l:l:e{i}{{provided:{guard}:do:{'; '.join(stmts)}}}")
    lines.append("process:mon")
    lines.append("location:mon:ok{initial:}")
    for k, e in enumerate(invariants):
        lines.append(f"location:mon:bad{k}{{labels:bad_{k}}}")
        lines.append(f"edge:mon:ok:bad{k}:e_bad{{provided:{p.test(Not(e))}}}")
    if deadlock:
        lines.append("location:mon:dead{labels:dead}")
        nothing = Not(any_of(c.guard for c in ts.commands))
        lines.append(f"edge:mon:ok:dead:e_bad{{provided:{p.test(nothing)}}}")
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


def reach(model: str, labels: Sequence[str], algorithm: str = "covreach", timeout: float = 600) -> tuple[bool, dict]:
    """Run tck-reach for ``labels`` (all must hold in one state); returns (reachable, statistics)."""
    binary = tck_reach()
    if binary is None:
        raise FileNotFoundError("tck-reach")
    with tempfile.TemporaryDirectory() as work:
        path = Path(work, "model.tck")
        path.write_text(model)
        done = subprocess.run([binary, "-a", algorithm, "-s", "bfs", "-l", ",".join(labels), str(path)],
                              capture_output=True, text=True, timeout=timeout)
    if done.returncode != 0:
        raise RuntimeError(f"tck-reach failed: {done.stderr[-2000:]}")
    stats = {}
    for line in done.stdout.splitlines():
        if " " in line:
            key, _, value = line.partition(" ")
            stats[key.strip()] = value.strip()
    reachable = stats.get("REACHABLE", "").lower() == "true"
    return reachable, stats
