"""Which values each variable of a compiled system can ever take, over-approximated without a search.

Every variable starts at its initial value and changes only by a command's
assignment; iterating the assignments over sets of values (guards ignored, so
the result contains every reachable value and usually a few more) reaches a
fixpoint quickly, because every domain is small. A property's antecedent that
evaluates to false over these sets can hold in no reachable state of *any*
semantics of the system, untimed or timed: the property is vacuous. The timed
checker uses this, as its zone search has no per-state hook for antecedents;
the untimed checker decides reachability exactly in its search.
"""

from __future__ import annotations

from itertools import product

from ...semantics.expr import And, Arith, Cmp, Const, Expr, Ite, Not, Or, Var
from ...semantics.system import TransitionSystem

__all__ = ["possible_values", "can_hold"]

_CMP = {"==": lambda a, b: a == b, "!=": lambda a, b: a != b, "<": lambda a, b: a < b,
        "<=": lambda a, b: a <= b, ">": lambda a, b: a > b, ">=": lambda a, b: a >= b}


def values_of(e: Expr, sets: list[frozenset[int]]) -> frozenset[int]:
    """Every value ``e`` can take when each variable ranges over its set."""
    if isinstance(e, Const):
        return frozenset((e.value,))
    if isinstance(e, Var):
        return sets[e.index]
    if isinstance(e, Not):
        return frozenset(int(not v) for v in values_of(e.arg, sets))
    if isinstance(e, (And, Or)):
        parts = [frozenset(bool(v) for v in values_of(a, sets)) for a in e.args]
        if isinstance(e, And):
            can_true = all(True in p for p in parts)
            can_false = any(False in p for p in parts)
        else:
            can_true = any(True in p for p in parts)
            can_false = all(False in p for p in parts)
        return frozenset(v for v, ok in ((1, can_true), (0, can_false)) if ok)
    if isinstance(e, Cmp):
        test = _CMP[e.op]
        return frozenset(int(test(a, b)) for a, b in product(values_of(e.left, sets), values_of(e.right, sets)))
    if isinstance(e, Arith):
        left, right = values_of(e.left, sets), values_of(e.right, sets)
        return frozenset(a + b if e.op == "+" else a - b for a, b in product(left, right))
    if isinstance(e, Ite):
        cond = values_of(e.cond, sets)
        out: frozenset[int] = frozenset()
        if any(cond):
            out |= values_of(e.then, sets)
        if 0 in cond:
            out |= values_of(e.other, sets)
        return out
    raise TypeError(f"unknown expression {e!r}")


def possible_values(ts: TransitionSystem) -> list[frozenset[int]]:
    """Per variable, a superset of the values it takes in any reachable state."""
    sets = [frozenset((value,)) for value in ts.initial]
    domains = [frozenset(range(v.domain)) for v in ts.variables]
    changed = True
    while changed:
        changed = False
        for command in ts.commands:
            for index, expr in command.assign:
                new = values_of(expr, sets) & domains[index]
                if not new <= sets[index]:
                    sets[index] = sets[index] | new
                    changed = True
    return sets


def can_hold(e: Expr, sets: list[frozenset[int]]) -> bool:
    """Whether ``e`` can be true (non-zero) in some state whose variables lie in ``sets``."""
    return any(values_of(e, sets))
