"""The timed system in TChecker's file format, and ``tck-reach`` as the independent timed checker.

The network of automata is ``automata.py``'s (the UPPAAL export prints the same
one); this module prints it in TChecker's syntax and runs TChecker's tools.
TChecker's expressions have no ``||``: a boolean becomes an integer term built
from ``if ... then ... else``; an assignment group of more than one variable is
made simultaneous through ``local`` temporaries.
"""

from __future__ import annotations

import shutil
import signal
import tempfile
from pathlib import Path
from typing import Sequence

from ...semantics.expr import Expr
from ...semantics.printer import TCHECKER, Printer, named
from ...semantics.system import TransitionSystem

from ..runtime import processes
from .automata import Automata, Edge, automata, ident


class _Printer(Printer):
    """TChecker's expressions: integer terms (``term``) and conditions (``test``), which its
    language keeps apart (no ``||``, no boolean inside a term)."""

    def __init__(self, names: Sequence[str]) -> None:
        super().__init__(TCHECKER, named(names))
        self.names = names

    def term(self, e: Expr) -> str:
        return self.value(e)


def print_tchecker(net: Automata) -> str:
    """``net`` in TChecker's file format."""
    p = _Printer([v.name for v in net.ints])
    lines = [f"# {line}" for line in net.comment] + [f"system:{ident(net.name)}"]
    lines += [f"int:1:{v.lo}:{v.hi}:{v.initial}:{v.name}" for v in net.ints]
    lines += [f"clock:1:{x}" for x in net.clocks]
    lines += [f"event:{e}" for e in net.events]

    def edge(proc: str, e: Edge) -> str:
        attrs = []
        guard = [p.test(g) for g in e.guard]
        if e.clock_guard is not None:
            guard.append(f"{e.clock_guard[0]}>={e.clock_guard[1]}")
        if guard:
            attrs.append("provided:" + " && ".join(guard))
        stmts = [f"{x} = 0" for x in e.resets]
        for group in e.updates:
            if len(group) == 1:
                stmts.append(f"{p.names[group[0][0]]} = {p.term(group[0][1])}")
            else:
                stmts += [f"local tmp{k} = {p.term(value)}" for k, (_, value) in enumerate(group)]
                stmts += [f"{p.names[v]} = tmp{k}" for k, (v, _) in enumerate(group)]
        if stmts:
            attrs.append("do:" + "; ".join(stmts))
        return f"edge:{proc}:{e.source}:{e.target}:{e.event}{{{':'.join(attrs)}}}"

    for proc in net.processes:
        lines.append(f"process:{proc.name}")
        for loc in proc.locations:
            attrs = (["initial:"] if loc.initial else []) + (["urgent:"] if loc.urgent else [])
            if loc.invariant is not None:
                attrs.append(f"invariant:{loc.invariant[0]}<={loc.invariant[1]}")
            if loc.labels:
                attrs.append(f"labels:{','.join(loc.labels)}")
            lines.append(f"location:{proc.name}:{loc.name}{{{':'.join(attrs)}}}")
        lines += [edge(proc.name, e) for e in proc.edges]
    return "\n".join(lines) + "\n"


def to_tchecker(ts: TransitionSystem, invariants: Sequence[Expr] = (), deadlock: bool = True,
                name: str = "gaitnet", steps: Sequence[int] | None = None, watches: Sequence = ()) -> str:
    """The TChecker model of ``ts`` (``automata.automata`` says what it holds); a watch with a
    deadline is the reachability of its ``late_K`` label."""
    return print_tchecker(automata(ts, invariants, deadlock, name, steps, watches=watches))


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


class TCheckerIncomplete(RuntimeError):
    """TChecker did not report a verdict (stopped by a limit, or its output lacks one): no answer."""


def _run(command: list[str], model: str, timeout: float, key: str) -> tuple[bool, dict]:
    """Run a TChecker tool; its verdict is read from its own statistics, never assumed.

    A run stopped by ``timeout`` or a command's limit, a non-zero exit, or statistics without
    the ``key`` line (``REACHABLE``, ``CYCLE``) decide nothing: ``TCheckerIncomplete``."""
    with tempfile.TemporaryDirectory() as work:
        path = Path(work, "model.tck")
        path.write_text(model)
        done = processes.run(command + [str(path)], timeout=timeout, stop_signal=signal.SIGKILL, grace=0.5)
    if done.stopped is not None:
        raise TCheckerIncomplete(f"{Path(command[0]).name}: {done.stopped}")
    if done.returncode != 0:
        raise TCheckerIncomplete(f"{Path(command[0]).name} failed (exit {done.returncode}): {done.stderr[-2000:]}")
    stats = {}
    for line in done.stdout.splitlines():
        if " " in line:
            k, _, value = line.partition(" ")
            stats[k.strip()] = value.strip()
    verdict = stats.get(key, "").lower()
    if verdict not in ("true", "false"):
        raise TCheckerIncomplete(f"{Path(command[0]).name} reported no {key} verdict: {done.stdout[-500:]}")
    return verdict == "true", stats


def reach(model: str, labels: Sequence[str], algorithm: str = "covreach", timeout: float = 600) -> tuple[bool, dict]:
    """Run tck-reach for ``labels`` (all must hold in one state); returns (reachable, statistics)."""
    binary = tck_reach()
    if binary is None:
        raise FileNotFoundError("tck-reach")
    return _run([binary, "-a", algorithm, "-s", "bfs", "-l", ",".join(labels)], model, timeout, "REACHABLE")
