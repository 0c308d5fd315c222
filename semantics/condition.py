"""The condition language: the text users write in machine tables (and, later,
in properties), parsed without ``eval`` into the IR of ``semantics.expr``.

Grammar (lowest precedence first)::

    expr := conj ('or' conj)*
    conj := neg ('and' neg)*
    neg  := 'not' neg | comp
    comp := sum (('==' | '!=' | '<' | '<=' | '>' | '>=') sum)?
    sum  := atom (('+' | '-') atom)*
    atom := INT | 'true' | 'false' | NAME ('(' NAME (',' NAME)* ')')? | '(' expr ')'
    NAME := [A-Za-z_][A-Za-z0-9_.]* ('[' INT ']')?

Names and calls mean nothing to the parser: a ``resolve(name, args)``
callback turns each into an expression (a sensed predicate, an input signal, a
state variable), so the same parser serves every place conditions appear.
Errors give the 1-based column.
"""

from __future__ import annotations

import re
from typing import Callable

from .errors import ConditionError
from .expr import FALSE, TRUE, Const, Expr, and_, arith, cmp, not_, or_

# a name: dotted parts, each may carry one index (leg.h[3], asserts.free_foot[0].freeing)
NAME = r"[A-Za-z_][A-Za-z0-9_]*(?:\[\d+\])?(?:\.[A-Za-z_][A-Za-z0-9_]*(?:\[\d+\])?)*"
TOKEN = re.compile(r"\s*(?:(?P<int>\d+)|(?P<name>" + NAME + r")"
                   r"|(?P<op>==|!=|<=|>=|<|>|\+|-|\(|\)|,))")
KEYWORDS = ("and", "or", "not", "true", "false")
_WHOLE_NAME = re.compile(NAME + r"\Z")


def is_name(text: str) -> bool:
    """Whether ``text`` is one name of the condition language (what ``--invariant`` can refer to)."""
    return bool(_WHOLE_NAME.match(text)) and text not in KEYWORDS


MAX_LENGTH = 2000
MAX_NESTING = 32     # parentheses (or a run of 'not') deeper than this are refused before parsing

Resolver = Callable[[str, tuple[str, ...]], Expr]


class _Parser:
    def __init__(self, text: str, resolve: Resolver, entry: str | None) -> None:
        self.text, self.resolve, self.entry = text, resolve, entry
        self.tokens: list[tuple[str, str, int]] = []
        pos = 0
        while pos < len(text):
            if text[pos:].strip() == "":
                break
            m = TOKEN.match(text, pos)
            if not m:
                col = pos + len(text[pos:]) - len(text[pos:].lstrip()) + 1
                self.fail(f"unexpected character '{text[col - 1]}'", col)
            kind = m.lastgroup
            self.tokens.append((kind, m.group(kind), m.start(kind) + 1))
            pos = m.end()
        self.tokens.append(("end", "", len(text) + 1))
        self.i = 0
        self._bound_nesting()

    def _bound_nesting(self) -> None:
        """Refuse deep nesting in one pass over the tokens, so the recursive descent below
        never recurses more than a few hundred frames, whatever the text."""
        depth = nots = 0
        for kind, text, col in self.tokens:
            if kind == "op" and text == "(":
                depth += 1
            elif kind == "op" and text == ")":
                depth -= 1
            nots = nots + 1 if (kind == "name" and text == "not") else 0
            if depth > MAX_NESTING or nots > MAX_NESTING:
                self.fail(f"the condition nests deeper than {MAX_NESTING} levels", col,
                          fix="simplify it: name a part with an invariant of its own, or drop "
                              "redundant parentheses")

    def fail(self, message: str, column: int, fix: str | None = None):
        raise ConditionError(message, text=self.text, column=column, entry=self.entry,
                             fix=fix or "see the condition grammar in docs/semantics.md")

    def peek(self) -> tuple[str, str, int]:
        return self.tokens[self.i]

    def take(self) -> tuple[str, str, int]:
        tok = self.tokens[self.i]
        self.i += 1
        return tok

    def accept(self, value: str) -> bool:
        kind, text, _ = self.peek()
        if text == value and kind in ("op", "name"):
            self.i += 1
            return True
        return False

    def expect(self, value: str) -> None:
        if not self.accept(value):
            kind, text, col = self.peek()
            self.fail(f"expected '{value}' but found {text or 'the end'!r}", col)

    def parse(self) -> Expr:
        e = self.disjunction()
        kind, text, col = self.peek()
        if kind != "end":
            self.fail(f"unexpected '{text}'", col)
        return e

    def disjunction(self) -> Expr:
        e = self.conjunction()
        while self.accept("or"):
            e = or_(e, self.conjunction())
        return e

    def conjunction(self) -> Expr:
        e = self.negation()
        while self.accept("and"):
            e = and_(e, self.negation())
        return e

    def negation(self) -> Expr:
        if self.accept("not"):
            return not_(self.negation())
        return self.comparison()

    def comparison(self) -> Expr:
        left = self.sum()
        kind, text, _ = self.peek()
        if kind == "op" and text in ("==", "!=", "<", "<=", ">", ">="):
            self.take()
            return cmp(text, left, self.sum())
        return left

    def sum(self) -> Expr:
        e = self.atom()
        while True:
            kind, text, _ = self.peek()
            if kind == "op" and text in ("+", "-"):
                self.take()
                e = arith(text, e, self.atom())
            else:
                return e

    def atom(self) -> Expr:
        kind, text, col = self.take()
        if kind == "int":
            return Const(int(text))
        if kind == "op" and text == "(":
            e = self.disjunction()
            self.expect(")")
            return e
        if kind == "name":
            if text == "true":
                return TRUE
            if text == "false":
                return FALSE
            if text in KEYWORDS:
                self.fail(f"'{text}' needs an operand before it", col)
            args: list[str] = []
            if self.accept("("):
                while True:
                    akind, atext, acol = self.take()
                    if akind not in ("name", "int"):
                        self.fail(f"expected an argument but found {atext or 'the end'!r}", acol)
                    args.append(atext)
                    if self.accept(")"):
                        break
                    self.expect(",")
            try:
                return self.resolve(text, tuple(args))
            except KeyError as err:
                hint = err.args[0] if err.args else None
                self.fail(f"unknown name '{text}'" + (f"({', '.join(args)})" if args else ""), col,
                          fix=hint if isinstance(hint, str) else None)
        self.fail(f"expected a value but found {text or 'the end'!r}", col)
        raise AssertionError  # unreachable


def parse_condition(text: str, resolve: Resolver, entry: str | None = None) -> Expr:
    """Parse ``text`` into an expression; names and calls go through ``resolve``.

    ``resolve`` raises ``KeyError(hint)`` for an unknown name; the hint becomes the fix.
    """
    if not isinstance(text, str):
        raise ConditionError("a condition must be text", text=str(text), column=1, entry=entry,
                             fix="quote the condition, e.g. when: \"not loaded\"")
    if len(text) > MAX_LENGTH:
        raise ConditionError("the condition is too long", text=text[:40] + "...", column=1,
                             entry=entry, fix="split it into simpler conditions")
    if not text.strip():
        raise ConditionError("the condition is empty", text=text, column=1, entry=entry,
                             fix="write 'true' for a condition that always holds")
    return _Parser(text, resolve, entry).parse()
