"""The timed system as an UPPAAL model (XML) with its queries, for users who have UPPAAL.

It prints the network of timed automata of ``automata.py``, the one ``tck-reach``
cross-checks against gaitnet's zone graph: one template per process (``P_sys``,
``P_pC`` for command C, ``P_mon``), TChecker's urgent locations as UPPAAL's
urgent locations (both stop time), each edge's assignments as a function whose
locals make a group of assignments simultaneous. Labels become queries:
``A[] not P_mon.badK`` for invariant K and ``A[] not P_mon.dead`` for deadlock.
UPPAAL is not free software and is not installed here, so this export is
checked for structure (the same processes, locations and edges as the
TChecker export) and well-formed XML, not run.
"""

from __future__ import annotations

from typing import Sequence
from xml.sax.saxutils import escape

from ...semantics.expr import Expr
from ...semantics.printer import UPPAAL, Printer, named
from ...semantics.system import TransitionSystem

from .automata import Automata, automata


class _C(Printer):
    """UPPAAL's C-like expressions (booleans are ints: ``!``, ``&&``, ``||``, ``?:``)."""

    def __init__(self, names: Sequence[str]) -> None:
        super().__init__(UPPAAL, named(names))
        self.names = names

    def __call__(self, e: Expr) -> str:
        return self.value(e)

    def truth(self, e: Expr) -> str:
        """``e`` as a condition (an integer term compared with 0)."""
        return self.test(e)


def _edge(c, e, fn: str, ids: dict[str, str], functions: list[str]) -> str:
    """One edge as a UPPAAL transition; its updates become a function ``fn`` (appended to
    ``functions``) so that simultaneous assignments read the old values."""
    guard = [c.truth(g) for g in e.guard]
    if e.clock_guard is not None:
        guard.append(f"{e.clock_guard[0]} >= {e.clock_guard[1]}")
    assign = [f"{x} = 0" for x in e.resets]
    if e.updates:
        body = []
        for group in e.updates:
            if len(group) == 1:
                body.append(f"{c.names[group[0][0]]} = {c(group[0][1])};")
            else:
                body.append("{ " + " ".join(f"int t{j} = {c(v)};" for j, (_, v) in enumerate(group))
                            + " " + " ".join(f"{c.names[var]} = t{j};" for j, (var, _) in enumerate(group))
                            + " }")
        functions.append(f"void {fn}() {{ {' '.join(body)} }}")
        assign.append(f"{fn}()")
    labels = ""
    if guard:
        labels += f'<label kind="guard">{escape(" && ".join(guard))}</label>'
    if assign:
        labels += f'<label kind="assignment">{escape(", ".join(assign))}</label>'
    labels += f'<label kind="comments">{escape(e.event)}</label>'
    return (f'<transition><source ref="{ids[e.source]}"/><target ref="{ids[e.target]}"/>'
            f"{labels}</transition>")


def print_uppaal(net: Automata) -> tuple[str, str]:
    """(model XML, queries text) for ``net``."""
    c = _C([v.name for v in net.ints])
    decl = [f"// {line}" for line in net.comment]
    decl += [f"int[{v.lo},{v.hi}] {v.name} = {v.initial};" for v in net.ints]
    decl += [f"clock {x};" for x in net.clocks]
    xml = ['<?xml version="1.0" encoding="utf-8"?>',
           "<!DOCTYPE nta PUBLIC '-//Uppaal Team//DTD Flat System 1.1//EN' "
           "'http://www.it.uu.se/research/group/darts/uppaal/flat-1_2.dtd'>",
           "<nta>"]
    templates: list[str] = []
    functions: list[str] = []
    for proc in net.processes:
        template = f"P_{proc.name}"
        ids = {loc.name: f"{template}_{loc.name}" for loc in proc.locations}
        out = [f"<template><name>{template}</name>"]
        for loc in proc.locations:
            body = [f"<name>{escape(loc.name)}</name>"]
            if loc.invariant is not None:
                body.append(f'<label kind="invariant">{escape(f"{loc.invariant[0]} <= {loc.invariant[1]}")}</label>')
            if loc.urgent:
                body.append("<urgent/>")
            out.append(f'<location id="{ids[loc.name]}">{"".join(body)}</location>')
        out.append(f'<init ref="{ids[proc.initial().name]}"/>')
        out += [_edge(c, e, f"{template}_do{k}", ids, functions) for k, e in enumerate(proc.edges)]
        out.append("</template>")
        templates.append("\n".join(out))
    xml.append(f"<declaration>{escape(chr(10).join(decl + functions))}</declaration>")
    xml += templates
    xml.append(f"<system>system {', '.join(f'P_{p.name}' for p in net.processes)};</system>")
    xml.append("</nta>")
    monitor = next((p for p in net.processes if p.name == "mon"), None)
    queries = []
    if monitor is not None:
        for loc in monitor.locations:
            if loc.labels:
                queries.append(f"// {loc.labels[0]}: {net.labels.get(loc.labels[0], '')}")
                queries.append(f"A[] not P_mon.{loc.name}")
    for k, w in enumerate(net.watches):
        if w.deadline is not None:
            queries.append(f"// {w.title}: every wait at most {w.deadline} ticks")
            queries.append(f"A[] not P_w{k}.late")
        if w.answer is not None:
            queries.append(f"// {w.title}: every trigger eventually answered")
            queries.append(f"({c.truth(w.trigger)}) --> ({c.truth(w.answer)})")
        queries.append(f"// {w.title}: the longest {'wait' if w.answer is not None else 'stretch'}, in ticks")
        queries.append(f"sup{{P_w{k}.wait}}: r{k}")
    return "\n".join(xml) + "\n", "\n".join(queries) + "\n"


def to_uppaal(ts: TransitionSystem, invariants: Sequence[Expr] = (), name: str = "gaitnet",
              titles: Sequence[str] = (), watches: Sequence = ()) -> tuple[str, str]:
    """(model XML, queries text): ``automata.automata``'s network in UPPAAL's format; each watch
    adds ``A[] not P_wK.late`` (a deadline), ``P --> Q`` (a response) and ``sup{P_wK.wait}: rK``."""
    return print_uppaal(automata(ts, invariants, name=name, titles=titles, watches=watches))
