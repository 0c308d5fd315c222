"""Partial-order reduction: stubborn sets over the compiled system's commands.

Where it pays. With delayed links most of a state's successors are deliveries on
different wires, plant motions of different legs and faults: commands that touch
disjoint variables, whose orders the breadth-first search otherwise explores in
every interleaving. A stubborn set picks, in each state, a subset of the enabled
commands such that every run the search leaves out is a reordering of one it keeps.

How it is built (Valmari's strong stubborn sets, computed from static read and
write sets of the IR):

* **Dependence.** Two commands are dependent when one writes a variable the other
  reads (guard or right-hand side) or writes.
* **Urgency.** A command that is not urgent fires only while no urgent command is
  enabled, so a command that can enable or disable an urgent one (it writes a
  variable an urgent guard reads) changes whether *every* other command may fire.
  Such commands are never in an ample set: an ample set holds only commands that
  leave every urgent guard as it is, and only states with no urgent command
  enabled are reduced. Then moving an ample command to the front of a run keeps
  each later command enabled exactly where it was (its guard and the urgent
  guards read nothing the ample command writes), and the run ends in the same
  state: the reordering argument of the ample-set theorem, with priority.
* **Closure.** Start from one enabled command. For an enabled command in the set,
  add every command dependent with it; for a disabled one, add a necessary
  enabling set: the writers of the variables of one conjunct of its guard that is
  false here (nothing else can make it true). The enabled commands of the closure
  are the ample set; each enabled command is tried as the seed and the smallest
  set kept.
* **Visibility.** An ample set holds no command writing a variable a checked
  property reads (invariants, antecedents, the bump bits a response property
  watches): the reduced graph then keeps every change of what the properties see,
  in some order of the invisible commands around it.
* **The cycle proviso.** If a reduced expansion reaches a state already stored,
  the state is expanded fully instead. In breadth-first order every cycle ends in
  such an edge, so every cycle of the reduced graph has a fully expanded state and
  no command is postponed for ever (the ignoring problem).
* Only states where no urgent command is enabled are reduced (the urgent ones are
  the behaviours' zero-delay reactions, few at a time).

What it preserves: deadlocks (by the closure alone) and the truth of invariants
and antecedent reachability (with visibility and the proviso). It does not give
shortest counterexamples, and the liveness phase searches the full graph as
before. ``tests/verify/explicit/test_por.py`` checks equal verdicts with and without it on
every model the suite uses.
"""

from __future__ import annotations

from typing import Iterable, Sequence

from ...semantics.expr import And, Expr, reads
from ...semantics.functions import guard_function
from ...semantics.system import TransitionSystem


def _bits(items: Iterable[int]) -> int:
    out = 0
    for i in items:
        out |= 1 << i
    return out


def _members(bits: int) -> list[int]:
    out = []
    while bits:
        low = bits & -bits
        out.append(low.bit_length() - 1)
        bits ^= low
    return out


class StubbornSets:
    """The static tables of the reduction, and ``ample`` per state."""

    def __init__(self, ts: TransitionSystem, visible: Iterable[int]) -> None:
        n = len(ts.commands)
        self.ts = ts
        urgent_reads: set[int] = set()
        for k, c in enumerate(ts.commands):
            if ts.urgent[k]:
                urgent_reads |= reads(c.guard)
        reads_of, writes_of = [], []
        for k, c in enumerate(ts.commands):
            r = set(reads(c.guard))
            for _, e in c.assign:
                r |= reads(e)
            reads_of.append(r)
            writes_of.append({v for v, _ in c.assign})
        writers: dict[int, int] = {}
        for k, w in enumerate(writes_of):
            for v in w:
                writers[v] = writers.get(v, 0) | (1 << k)
        self.writers = writers
        self.dependent = []
        for a in range(n):
            dep = 0
            for b in range(n):
                if a != b and (writes_of[a] & (reads_of[b] | writes_of[b]) or writes_of[b] & reads_of[a]):
                    dep |= 1 << b
            self.dependent.append(dep)
        # each guard as conjuncts, so a disabled command names the few writers that can enable it
        self.conjuncts: list[list[tuple[object, int]]] = []
        for c in ts.commands:
            parts = c.guard.args if isinstance(c.guard, And) else (c.guard,)
            self.conjuncts.append([(guard_function(p, c.name), _bits(sorted(
                {w for v in reads(p) for w in _members(writers.get(v, 0))}))) for p in parts])
        visible = set(visible)
        # commands an ample set may not hold: they change what the properties see, or urgency
        self.excluded = _bits(k for k, w in enumerate(writes_of) if w & visible or w & urgent_reads)
        self.urgent = _bits(k for k in range(n) if ts.urgent[k])
        self.reduced = 0                  # states expanded in part (for the report)

    def _enabling(self, command: int, state: tuple[int, ...]) -> int:
        for holds, writers in self.conjuncts[command]:
            if not holds(state):
                return writers
        return 0                # unreachable where ample() reduces: with no urgent command enabled, a true guard enables

    def ample(self, state: tuple[int, ...], enabled: Sequence[int]) -> list[int] | None:
        """A stubborn subset of ``enabled`` (the commands the untimed view lets fire), or None for all."""
        if len(enabled) < 2:
            return None
        on = _bits(enabled)
        if on & self.urgent:
            return None
        best = None
        for seed in enabled:
            if self.excluded >> seed & 1:
                continue
            stub, todo = 1 << seed, [seed]
            limit = best.bit_count() if best is not None else len(enabled)
            while todo:
                u = todo.pop()
                add = (self.dependent[u] if on >> u & 1 else self._enabling(u, state)) & ~stub
                if add:
                    stub |= add
                    if (stub & on).bit_count() >= limit or stub & on & self.excluded:
                        break
                    todo.extend(_members(add))
            else:
                chosen = stub & on
                if best is None or chosen.bit_count() < best.bit_count():
                    best = chosen
                    if best.bit_count() == 1:
                        break
        if best is None or best == on:
            return None
        return _members(best)


def visible_variables(ts: TransitionSystem, exprs: Sequence[Expr | None], extra: Iterable[int] = ()) -> set[int]:
    """The variables the checked properties read: what the reduction must not reorder around."""
    out = set(extra)
    for e in exprs:
        if e is not None:
            out |= reads(e)
    return out
