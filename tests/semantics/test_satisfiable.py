"""The overlap check decides exactly: the folding search agrees with enumeration on generated
conditions, and two exits that can both hold are reported however many variables they read."""

from __future__ import annotations

import itertools

from hypothesis import given, settings, strategies as st

from gaitnet.semantics.expr import Const, Var, and_, arith, cmp, evaluate, not_, or_
from gaitnet.semantics.satisfiable import satisfiable

DOMAINS = (2, 3, 4, 2)
# well-typed conditions, as the condition parser makes them: integer terms compared, then combined
terms = st.recursive(st.one_of(st.builds(lambda i: Var(i), st.integers(0, len(DOMAINS) - 1)),
                               st.builds(Const, st.integers(-1, 4))),
                     lambda inner: st.builds(lambda a, b: arith("+", a, b), inner, inner), max_leaves=4)
comparisons = st.builds(cmp, st.sampled_from(["==", "!=", "<", "<=", ">", ">="]), terms, terms)
expressions = st.recursive(comparisons, lambda inner: st.one_of(
    st.builds(not_, inner), st.builds(lambda a, b: and_(a, b), inner, inner),
    st.builds(lambda a, b: or_(a, b), inner, inner)), max_leaves=8)


@settings(max_examples=500, deadline=None)
@given(expressions)
def test_the_search_agrees_with_enumeration(e):
    truth = any(evaluate(e, state) for state in itertools.product(*(range(d) for d in DOMAINS)))
    assert satisfiable(e, DOMAINS) is truth


def test_a_budget_passed_is_said_not_guessed():
    pigeons = and_(*(cmp("!=", Var(i), Var(j)) for i in range(6) for j in range(i + 1, 6)))   # 6 in 5 holes
    assert satisfiable(pigeons, [5] * 6, max_steps=10) is None
    assert satisfiable(pigeons, [5] * 6) is False


def test_an_overlap_over_more_than_65536_assignments_is_reported(tmp_path):
    from gaitnet.network.fileformat import loads
    from gaitnet.plant import AbstractFramewalker, FramewalkerParameters
    from gaitnet.semantics.compile import machine_warnings
    legs = list(range(12))
    text = f"""
gaitnet: 1
name: wide
robot: {{frames: {{a: {legs[:6]}, b: {legs[6:]}}}}}
types:
- name: watcher
  kind: behavior
  machine:
    locations: [idle, one, other]
    transitions:
    - {{from: idle, to: one, when: "{' and '.join(f'loaded({l})' for l in legs)}"}}
    - {{from: idle, to: other, when: "loaded(0) and loaded(11)"}}
behaviors:
- {{name: w, type: watcher}}
supervisors:
- {{name: operator, type: supervisor}}
links:
- {{from: operator, to: w, kind: exhibit, signal: enable}}
"""
    net = loads(text, "wide.yaml")
    warnings = machine_warnings(net, AbstractFramewalker(net, FramewalkerParameters()))
    assert any("transitions 0 and 1 both leave 'idle'" in w for w in warnings), warnings
