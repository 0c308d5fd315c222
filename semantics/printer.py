"""One printer of the expression IR; each target language is a row of a table.

Every back end that writes the IR as text (the compiled cores' C, SPIN's Promela, TChecker's and
UPPAAL's model files, the Python reference's successor function) prints through ``Printer``
with its own ``Syntax``: how a constant, a variable and each operator are written. Languages
differ in one more way, which the table also holds: whether a condition and an integer are the
same thing. C and Promela do not care; UPPAAL wants a condition under ``&&``; TChecker has no
boolean operators inside integer terms and no integers as conditions; Python's ``and`` returns
an operand. So every node has a *sort* (a comparison or a connective is a test, the rest are
values), each operator says which sort its operands are printed in, and a node printed in the
other sort goes through the language's conversion (``to_test``, ``to_value``).

Keeping the rules in one walk means an operator added to the IR is added here once and every
export gets it, or fails loudly for the language that has no row for it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Sequence

from .expr import CMP_OPS, And, Arith, Cmp, Const, Expr, Ite, Not, Or, Var

VALUE, TEST = "value", "test"
_NATURAL = {Const: VALUE, Var: VALUE, Arith: VALUE, Ite: VALUE, Not: TEST, And: TEST, Or: TEST, Cmp: TEST}


def _same(text: str) -> str:
    return text


@dataclass(frozen=True)
class Syntax:
    """How one language writes the IR. Operand sorts say in which sort each operand is printed."""
    name: str
    not_: Callable[[str], str]
    and_: Callable[[Sequence[str]], str]
    or_: Callable[[Sequence[str]], str]
    binary: Callable[[str, str, str], str]          # (left, op, right), comparisons and sums alike
    ite: Callable[[str, str, str], str]             # (condition, then, else)
    not_operand: str = VALUE
    junction_operands: str = VALUE                  # the operands of and / or
    ite_condition: str = VALUE
    to_test: Callable[[str], str] = _same           # a value where a condition is wanted
    to_value: Callable[[str], str] = _same          # a condition where a value is wanted
    const: Callable[[int], str] = lambda v: str(int(v))
    const_test: Callable[[int], str] | None = None  # a constant where a condition is wanted (None: to_test)
    cmp: Callable[[str, str, str], str] | None = None   # comparisons, where not written as ``binary``


def _parenthesised(joint: str) -> Callable[[Sequence[str]], str]:
    return lambda parts: "(" + joint.join(parts) + ")"


def _infix(left: str, op: str, right: str) -> str:
    return f"({left} {op} {right})"


def _tchecker_or(parts: Sequence[str]) -> str:
    """TChecker has no ``||``: an or is a chain of ifs, compared with 0."""
    inner = "0"
    for part in reversed(parts):
        inner = f"(if {part} then 1 else {inner})"
    return f"{inner} != 0"


C = Syntax("C", not_=lambda a: f"!({a})", and_=_parenthesised(" && "), or_=_parenthesised(" || "),
           binary=_infix, ite=lambda c, t, o: f"({c} ? {t} : {o})")
PROMELA = Syntax("Promela", not_=lambda a: f"!({a})", and_=_parenthesised(" && "), or_=_parenthesised(" || "),
                 binary=_infix, ite=lambda c, t, o: f"({c} -> {t} : {o})")
UPPAAL = Syntax("UPPAAL", not_=lambda a: f"!({a})", and_=_parenthesised(" && "), or_=_parenthesised(" || "),
                binary=_infix, ite=lambda c, t, o: f"({c} ? {t} : {o})",
                junction_operands=TEST, ite_condition=TEST, to_test=lambda v: f"({v} != 0)")
TCHECKER = Syntax("TChecker", not_=lambda a: f"{a} == 0", and_=" && ".join, or_=_tchecker_or,
                  binary=_infix, cmp=lambda left, op, right: f"{left} {op} {right}",
                  ite=lambda c, t, o: f"(if {c} then {t} else {o})",
                  junction_operands=TEST, ite_condition=TEST,
                  to_test=lambda v: f"{v} != 0", to_value=lambda t: f"(if {t} then 1 else 0)",
                  const_test=lambda v: "1 == 1" if v else "1 == 0")
PYTHON = Syntax("Python", not_=lambda a: f"(not {a})", and_=_parenthesised(" and "), or_=_parenthesised(" or "),
                binary=_infix, ite=lambda c, t, o: f"({t} if {c} else {o})",
                not_operand=TEST, junction_operands=TEST, ite_condition=TEST,
                to_test=lambda v: f"({v} != 0)", const_test=lambda v: "True" if v else "False")


class Printer:
    """Prints IR expressions in one ``Syntax``; ``var`` writes a variable (a name, or an array slot)."""

    def __init__(self, syntax: Syntax, var: Callable[[Var], str]) -> None:
        self.syntax, self.var = syntax, var

    def value(self, e: Expr) -> str:
        """``e`` where the language wants an integer."""
        return self.render(e, VALUE)

    def test(self, e: Expr) -> str:
        """``e`` where the language wants a condition."""
        return self.render(e, TEST)

    def render(self, e: Expr, sort: str) -> str:
        text = self.natural(e)
        natural = _NATURAL[type(e)]
        if sort == natural:
            return text
        if sort == TEST:
            if isinstance(e, Const) and self.syntax.const_test is not None:
                return self.syntax.const_test(e.value)
            return self.syntax.to_test(text)
        return self.syntax.to_value(text)

    def natural(self, e: Expr) -> str:
        """``e`` in its own sort (subclasses may name shared subexpressions here)."""
        x = self.syntax
        if isinstance(e, Const):
            return x.const(e.value)
        if isinstance(e, Var):
            return self.var(e)
        if isinstance(e, Not):
            return x.not_(self.render(e.arg, x.not_operand))
        if isinstance(e, And):
            return x.and_([self.render(a, x.junction_operands) for a in e.args])
        if isinstance(e, Or):
            return x.or_([self.render(a, x.junction_operands) for a in e.args])
        if isinstance(e, Cmp):
            return (x.cmp or x.binary)(self.value(e.left), e.op, self.value(e.right))
        if isinstance(e, Arith):
            return x.binary(self.value(e.left), e.op, self.value(e.right))
        if isinstance(e, Ite):
            then = self.value(e.then)          # printed in this order: a subclass that names shared
            cond = self.render(e.cond, x.ite_condition)     # subexpressions emits them in it
            return x.ite(cond, then, self.value(e.other))
        raise TypeError(f"not an expression: {e!r}")


def named(names: Sequence[str]) -> Callable[[Var], str]:
    """Variables by the export's names for them."""
    return lambda v: names[v.index]


def slot(array: str) -> Callable[[Var], str]:
    """Variables as slots of a state array (the IR's only names in generated C and Python)."""
    return lambda v: f"{array}[{int(v.index)}]"


class PythonSource(Printer):
    """Python source over the state tuple ``s``, for the reference's compiled guards and successors.

    Subexpressions listed in ``shared`` are computed once into locals named ``x0``, ``x1``...;
    their assignments collect in ``lines`` in dependency order (the successor function puts
    them before its tests). With nothing shared this is plain translation (``to_python``).
    """

    def __init__(self, shared: frozenset | set = frozenset()) -> None:
        super().__init__(PYTHON, slot("s"))
        self.shared = shared
        self.names: dict[Expr, str] = {}
        self.lines: list[str] = []

    def natural(self, e: Expr) -> str:
        if e in self.names:
            return self.names[e]
        assert not isinstance(e, Cmp) or e.op in CMP_OPS
        assert not isinstance(e, Arith) or e.op in ("+", "-")
        text = super().natural(e)
        if e in self.shared and not isinstance(e, (Const, Var)):     # a leaf is as cheap as its name
            name = f"x{len(self.names)}"
            self.lines.append(f"    {name} = {text}")
            self.names[e] = name
            return name
        return text

    def truth(self, e: Expr) -> str:
        """Source whose value is a Python bool, so 'and'/'or' yield 0 or 1 and never an operand."""
        return self.test(e)
