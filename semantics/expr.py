"""The expression language of the transition system: a small typed IR over integer
state variables.

Guards, effects, sensed predicates and properties are all written in
this IR, never as opaque Python callables, because the same expression must be
run by the engine and the checker, printed for SPIN (Promela) and shown to a
user. Expressions are immutable trees; the constructors below fold constants,
so inlining the exhibition rule through a network leaves small guards.

Printing it for each language is ``printer.py``'s; running it in Python is
``functions.py``'s (source made only from integers, variable indices and a
fixed set of operators, never from user text, so compiling it is safe).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable


class Expr:
    """Base of all expressions. Integers are values; booleans are 0 and 1."""

    __slots__ = ()

    def __and__(self, other: "Expr") -> "Expr":
        return and_(self, other)

    def __or__(self, other: "Expr") -> "Expr":
        return or_(self, other)

    def __invert__(self) -> "Expr":
        return not_(self)


@dataclass(frozen=True)
class Const(Expr):
    value: int


@dataclass(frozen=True)
class Var(Expr):
    index: int
    name: str = ""


@dataclass(frozen=True)
class Not(Expr):
    arg: Expr


@dataclass(frozen=True)
class And(Expr):
    args: tuple[Expr, ...]


@dataclass(frozen=True)
class Or(Expr):
    args: tuple[Expr, ...]


@dataclass(frozen=True)
class Cmp(Expr):
    op: str  # one of == != < <= > >=
    left: Expr
    right: Expr


@dataclass(frozen=True)
class Arith(Expr):
    op: str  # + or -
    left: Expr
    right: Expr


@dataclass(frozen=True)
class Ite(Expr):
    cond: Expr
    then: Expr
    other: Expr


TRUE, FALSE = Const(1), Const(0)
CMP_OPS = ("==", "!=", "<", "<=", ">", ">=")
_PY_CMP = {"==": lambda a, b: a == b, "!=": lambda a, b: a != b, "<": lambda a, b: a < b,
           "<=": lambda a, b: a <= b, ">": lambda a, b: a > b, ">=": lambda a, b: a >= b}


def const(value: int | bool) -> Const:
    return Const(int(value))


def not_(e: Expr) -> Expr:
    if isinstance(e, Const):
        return const(not e.value)
    if isinstance(e, Not):
        return e.arg
    return Not(e)


def and_(*args: Expr) -> Expr:
    flat: list[Expr] = []
    for a in args:
        if isinstance(a, Const):
            if not a.value:
                return FALSE
            continue
        for part in (a.args if isinstance(a, And) else (a,)):
            if part not in flat:
                flat.append(part)
    if not flat:
        return TRUE
    return flat[0] if len(flat) == 1 else And(tuple(flat))


def or_(*args: Expr) -> Expr:
    flat: list[Expr] = []
    for a in args:
        if isinstance(a, Const):
            if a.value:
                return TRUE
            continue
        for part in (a.args if isinstance(a, Or) else (a,)):
            if part not in flat:
                flat.append(part)
    if not flat:
        return FALSE
    return flat[0] if len(flat) == 1 else Or(tuple(flat))


def all_of(items: Iterable[Expr]) -> Expr:
    return and_(*items)


def any_of(items: Iterable[Expr]) -> Expr:
    return or_(*items)


def cmp(op: str, left: Expr, right: Expr) -> Expr:
    if op not in CMP_OPS:
        raise ValueError(op)
    if isinstance(left, Const) and isinstance(right, Const):
        return const(_PY_CMP[op](left.value, right.value))
    return Cmp(op, left, right)


def eq(left: Expr, right: Expr | int) -> Expr:
    return cmp("==", left, right if isinstance(right, Expr) else Const(right))


def arith(op: str, left: Expr, right: Expr) -> Expr:
    if isinstance(left, Const) and isinstance(right, Const):
        return Const(left.value + right.value if op == "+" else left.value - right.value)
    return Arith(op, left, right)


def ite(cond: Expr, then: Expr, other: Expr) -> Expr:
    if isinstance(cond, Const):
        return then if cond.value else other
    if then == other:
        return then
    return Ite(cond, then, other)


def reads(e: Expr) -> frozenset[int]:
    """The variable indices an expression reads (for the engine's dependency tracking)."""
    out: set[int] = set()
    stack = [e]
    while stack:
        x = stack.pop()
        if isinstance(x, Var):
            out.add(x.index)
        else:
            stack.extend(children(x))
    return frozenset(out)


def children(e: Expr) -> tuple[Expr, ...]:
    if isinstance(e, Not):
        return (e.arg,)
    if isinstance(e, (And, Or)):
        return e.args
    if isinstance(e, (Cmp, Arith)):
        return (e.left, e.right)
    if isinstance(e, Ite):
        return (e.cond, e.then, e.other)
    return ()


def evaluate(e: Expr, s: tuple[int, ...]) -> int:
    """Interpret ``e`` directly: slow, independent of code generation, used to cross-check it."""
    if isinstance(e, Const):
        return e.value
    if isinstance(e, Var):
        return s[e.index]
    if isinstance(e, Not):
        return int(not evaluate(e.arg, s))
    if isinstance(e, And):
        return int(all(evaluate(a, s) for a in e.args))
    if isinstance(e, Or):
        return int(any(evaluate(a, s) for a in e.args))
    if isinstance(e, Cmp):
        return int(_PY_CMP[e.op](evaluate(e.left, s), evaluate(e.right, s)))
    if isinstance(e, Arith):
        a, b = evaluate(e.left, s), evaluate(e.right, s)
        return a + b if e.op == "+" else a - b
    if isinstance(e, Ite):
        return evaluate(e.then, s) if evaluate(e.cond, s) else evaluate(e.other, s)
    raise TypeError(f"not an expression: {e!r}")
