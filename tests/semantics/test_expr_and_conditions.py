"""The IR, its generated code and the condition language."""

from __future__ import annotations

import pytest
from hypothesis import given, strategies as st

from gaitnet.semantics.condition import parse_condition
from gaitnet.semantics.errors import ConditionError
from gaitnet.semantics.expr import Const, Var, and_, arith, cmp, evaluate, ite, not_, or_, reads
from gaitnet.semantics.functions import guard_function, update_function, value_function

WIDTH = 4
leaves = st.one_of(st.integers(0, 3).map(Const), st.integers(0, WIDTH - 1).map(lambda i: Var(i)))


def combine(children):
    return st.one_of(
        children.map(not_),
        st.tuples(children, children).map(lambda t: and_(*t)),
        st.tuples(children, children).map(lambda t: or_(*t)),
        st.tuples(st.sampled_from(["==", "!=", "<", "<=", ">", ">="]), children, children).map(lambda t: cmp(*t)),
        st.tuples(st.sampled_from(["+", "-"]), children, children).map(lambda t: arith(*t)),
        st.tuples(children, children, children).map(lambda t: ite(*t)),
    )


exprs = st.recursive(leaves, combine, max_leaves=12)
states = st.tuples(*[st.integers(0, 3)] * WIDTH)


@given(exprs, states)
def test_generated_code_agrees_with_the_interpreter(e, s):
    assert value_function(e)(s) == evaluate(e, s)
    assert guard_function(e)(s) == bool(evaluate(e, s))
    assert reads(e) <= set(range(WIDTH))


@given(exprs, exprs, states)
def test_assignments_read_the_old_state(a, b, s):
    step = update_function({0: a, 2: b}, WIDTH)
    assert step(s) == (evaluate(a, s), s[1], evaluate(b, s), s[3])


def test_constant_folding_keeps_guards_small():
    x = Var(0)
    assert and_(x, Const(1)) == x and and_(x, Const(0)) == Const(0)
    assert or_(x, Const(1)) == Const(1) and not_(not_(x)) == x


def resolve(name, args):
    table = {"loaded": Var(0, "loaded"), "contact": Var(1, "contact"), "h": Var(2, "h")}
    if name == "all_raised" and args == ("inner",):
        return Var(3, "all_raised")
    if name not in table or args:
        raise KeyError("known: loaded, contact, h, all_raised(inner)")
    return table[name]


@pytest.mark.parametrize("text,state,value", [
    ("not loaded", (0, 0, 0, 0), 1),
    ("loaded or contact and not all_raised(inner)", (0, 1, 0, 0), 1),
    ("(loaded or contact) and all_raised(inner)", (0, 1, 0, 0), 0),
    ("h + 1 == 2", (0, 0, 1, 0), 1),
    ("h >= 2 or false", (0, 0, 1, 0), 0),
    ("true", (0, 0, 0, 0), 1),
])
def test_conditions_parse_to_what_they_say(text, state, value):
    assert evaluate(parse_condition(text, resolve), state) == value


@pytest.mark.parametrize("text,column,words", [
    ("loaded and", 11, "expected a value"),
    ("loaded & contact", 8, "unexpected character '&'"),
    ("not lodaed", 5, "unknown name 'lodaed'"),
    ("__import__('os')", 12, "unexpected character"),
    ("all_raised(inner", 17, "expected ','"),
    ("(loaded", 8, "expected ')'"),
    ("", 1, "empty"),
])
def test_condition_errors_give_the_column(text, column, words):
    with pytest.raises(ConditionError) as caught:
        parse_condition(text, resolve, entry="test")
    assert caught.value.column == column
    assert words in str(caught.value)


def test_unknown_name_hint_becomes_the_fix():
    with pytest.raises(ConditionError) as caught:
        parse_condition("stroke_done", resolve)
    assert "known: loaded" in str(caught.value)
