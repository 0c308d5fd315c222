"""One generated function that computes every successor of a state.

The checker calls the successor relation millions of times, and the guards of
a compiled network share large subexpressions (a behavior's exhibition appears
in every guard that depends on it). This module turns the whole relation into
one Python function: each subexpression used more than once is computed once
per state into a local, then each command's guard is tested and its next state
built, urgent commands first, exactly as ``TransitionSystem.successors``
defines. ``tests/semantics/test_successors.py`` checks the two agree on every
reachable state. The source is generated from the IR only (integers, indices,
fixed operators), never from user text.
"""

from __future__ import annotations

from collections import Counter
from typing import Callable, Sequence

from .expr import Const, Expr, Var, children
from .printer import PythonSource


def _shared(roots: Sequence[Expr]) -> set[Expr]:
    """Subexpressions (other than variables and constants) that occur more than once."""
    counts: Counter = Counter()
    stack = list(roots)
    while stack:
        e = stack.pop()
        if isinstance(e, (Var, Const)):
            continue
        counts[e] += 1
        if counts[e] == 1:
            stack.extend(children(e))
    return {e for e, n in counts.items() if n > 1}


def successor_function(guards: Sequence[Expr], assigns: Sequence[dict[int, Expr]], urgent: Sequence[bool],
                       width: int) -> Callable[[tuple[int, ...]], list[tuple[int, tuple[int, ...]]]]:
    roots = list(guards) + [v for a in assigns for v in a.values()]
    em = PythonSource(_shared(roots))
    tests = [em.truth(g) for g in guards]
    body = list(em.lines)
    em.lines = []

    def build(k: int) -> str:
        parts = [f"int({em.value(assigns[k][i])})" if i in assigns[k] else f"s[{i}]" for i in range(width)]
        return "(" + ", ".join(parts) + ",)"

    lines = ["def successors(s):"] + body
    lines.append("    u = []")
    for k, g in enumerate(tests):
        if urgent[k]:
            lines.append(f"    if {g}: u.append(({k}, {build(k)}))")
    lines.append("    if u: return u")
    lines.append("    r = []")
    for k, g in enumerate(tests):
        if not urgent[k]:
            lines.append(f"    if {g}: r.append(({k}, {build(k)}))")
    lines.append("    return r")
    # values needed only by assignments were hoisted while building; put them before their use
    hoisted = em.lines
    if hoisted:
        lines[1 + len(body):1 + len(body)] = hoisted
    source = "\n".join(lines)
    namespace: dict = {"__builtins__": {}, "int": int}
    exec(compile(source, "<gaitnet successors>", "exec"), namespace)  # noqa: S102 - generated from the IR
    return namespace["successors"]
