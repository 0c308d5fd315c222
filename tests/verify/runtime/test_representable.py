"""verify.runtime.representable: the value range of every expression, and what a back end refuses."""

from __future__ import annotations

import itertools

from hypothesis import given, settings, strategies as st

from gaitnet.semantics.expr import Arith, Cmp, Const, Ite, Var, evaluate
from gaitnet.verify.runtime.representable import TIMED_MAX_TICKS, interval, window_problem

DOMAINS = (3, 2, 5)


def _exprs():
    leaves = st.one_of(st.builds(lambda i: Var(i, f"v{i}"), st.integers(0, len(DOMAINS) - 1)),
                       st.builds(Const, st.integers(-20, 20)))
    return st.recursive(leaves, lambda inner: st.one_of(
        st.builds(Arith, st.sampled_from(["+", "-"]), inner, inner),
        st.builds(Ite, st.builds(Cmp, st.sampled_from(["<", "=="]), inner, inner), inner, inner)), max_leaves=8)


@given(_exprs())
@settings(max_examples=300, deadline=None)
def test_the_interval_holds_every_value_the_expression_takes(e):
    lo, hi = interval(e, DOMAINS)
    values = [evaluate(e, s) for s in itertools.product(*(range(d) for d in DOMAINS))]
    assert lo <= min(values) and max(values) <= hi


def test_a_lone_variable_s_interval_is_its_domain():
    assert interval(Var(2, "v2"), DOMAINS) == (0, DOMAINS[2] - 1)


def test_windows_past_what_the_zones_hold_are_refused_and_the_rest_accepted():
    assert window_problem([(0, 5), (1, TIMED_MAX_TICKS)]) is None
    assert "delay window" in window_problem([(0, TIMED_MAX_TICKS + 1)])
    assert "observer" in window_problem([(0, 1)], cap=TIMED_MAX_TICKS + 1)
