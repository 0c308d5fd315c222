"""Can a condition hold in some state? Decided exactly over the variables' finite domains.

validate warns when two transitions out of one location can hold at once. Enumerating every
assignment of the variables a pair of conditions reads is exponential in their number; here the
variables are fixed one at a time and the expression folded after each (the expression
constructors fold constants), so a branch that is already false, or already true, ends at once.
Most conditions a machine table writes end within a few hundred steps. A search that would pass its
step budget stops and says so (``None``): the caller reports that it could not decide, never that
the transitions are exclusive.
"""

from __future__ import annotations

from typing import Sequence

from .expr import And, Arith, Cmp, Const, Expr, Ite, Not, Or, Var, and_, arith, cmp, ite, not_, or_, reads

MAX_STEPS = 1 << 20


def substitute(e: Expr, index: int, value: int) -> Expr:
    """``e`` with variable ``index`` replaced by ``value``, folded."""
    if isinstance(e, Var):
        return Const(value) if e.index == index else e
    if isinstance(e, Const):
        return e
    if isinstance(e, Not):
        return not_(substitute(e.arg, index, value))
    if isinstance(e, And):
        return and_(*(substitute(a, index, value) for a in e.args))
    if isinstance(e, Or):
        return or_(*(substitute(a, index, value) for a in e.args))
    if isinstance(e, Cmp):
        return cmp(e.op, substitute(e.left, index, value), substitute(e.right, index, value))
    if isinstance(e, Arith):
        return arith(e.op, substitute(e.left, index, value), substitute(e.right, index, value))
    if isinstance(e, Ite):
        return ite(substitute(e.cond, index, value), substitute(e.then, index, value),
                   substitute(e.other, index, value))
    raise TypeError(f"unknown expression {type(e).__name__}")


def satisfiable(e: Expr, domains: Sequence[int], max_steps: int = MAX_STEPS) -> bool | None:
    """True if some assignment (each variable ``i`` in ``0..domains[i]-1``) makes ``e`` non-zero,
    False if none does, None if the search passed ``max_steps`` substitutions."""
    steps = 0

    def search(expr: Expr) -> bool | None:
        nonlocal steps
        if isinstance(expr, Const):
            return bool(expr.value)
        free = sorted(reads(expr), key=lambda k: (domains[k], k))
        first = free[0]
        undecided = False
        for value in range(domains[first]):
            steps += 1
            if steps > max_steps:
                return None
            found = search(substitute(expr, first, value))
            if found:
                return True
            undecided = undecided or found is None
        return None if undecided else False

    return search(e)
