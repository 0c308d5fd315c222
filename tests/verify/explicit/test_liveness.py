"""Weak fairness applies to the controller's commands, never to the environment's faults."""

from __future__ import annotations

import pytest

from gaitnet.semantics.expr import Cmp, Const, Var, and_
from gaitnet.semantics.system import BEHAVIOR, FAULT, Command, TransitionSystem, Variable
from gaitnet.verify.explicit import native
from gaitnet.verify.explicit.leads_to import check_leads_to
from gaitnet.verify.explicit.liveness import check_walk_liveness
from gaitnet.verify.properties.language import response
from gaitnet.verify.results import Limits


def _kept_fault() -> TransitionSystem:
    """a toggles 0, 1, 0, ... and never steps; one fault (enabled all along) would move it to 2, where it
    steps for ever. A run that keeps its fault cycles without a step: walk-liveness fails on it."""
    a, budget = Var(0, "a"), Var(1, "env.faults")
    commands = (
        Command("flip up", "p", BEHAVIOR, Cmp("==", a, Const(0)), ((0, Const(1)),), 1),
        Command("flip down", "p", BEHAVIOR, Cmp("==", a, Const(1)), ((0, Const(0)),), 1),
        Command("step", "p", BEHAVIOR, Cmp("==", a, Const(2)), ((0, Const(2)),), 1),
        Command("fault slip[0]", "env", FAULT, and_(Cmp(">", budget, Const(0)), Cmp("<", a, Const(2))),
                ((0, Const(2)), (1, Const(0))), 0, ("slip", 0)),
    )
    return TransitionSystem((Variable("a", 3, 0, "p"), Variable("env.faults", 2, 1, "env")), commands, {}, {},
                            "kept-fault", "none", 10)


def test_a_cycle_with_a_fault_kept_in_hand_is_a_walk_liveness_violation():
    ts = _kept_fault()
    found = check_walk_liveness(ts, {2})
    assert found.holds is False
    assert all(ts.commands[c].klass != FAULT for c, _ in found.cycle)


@pytest.mark.skipif(not native.available(), reason="no C compiler for the compiled core")
def test_the_compiled_walk_liveness_agrees():
    assert native.walk_liveness(_kept_fault(), [2], Limits()).holds is False


def test_a_response_the_environment_could_answer_but_need_not_fails():
    ts = _kept_fault()
    a = Var(0, "a")
    prop = response("reaches-two", "", {-1: Cmp("==", a, Const(0))}, {-1: Cmp("==", a, Const(2))})
    found = check_leads_to(ts, prop)
    assert found.holds is False and found.loop_start is not None
