"""What a counterexample trace claims, re-checked: replay shows the run is the model's, and
this module shows the run does what its header says it does.

A byte-identical replay proves a trace is a run of the compiled model; it does
not prove the run violates the property its header names (a claim edited from
``frame-safety`` to ``leg-exclusion`` would replay identically, since the claim
is copied). So ``confirm`` rebuilds the named property on the replayed system
and checks it against the run: an invariant fails in the last state, a
deadlock state has no successor, and a lasso's cycle closes and completes no
step. A claim that does not hold is a ``ReplayMismatch``.
"""

from __future__ import annotations

from semantics.errors import ReplayMismatch
from semantics.expr import evaluate
from semantics.trace import Run

from .properties import LIBRARY, invariant, library_property


def confirm(network, run: Run, claim: dict, step_commands: set[int]) -> str:
    """Check ``claim`` against the replayed ``run``; return one line saying what was confirmed."""
    ts = run.system
    name = claim.get("violates")
    if isinstance(claim.get("invariant"), str):
        prop = invariant(claim["invariant"], network, ts, name=name)
    elif name in LIBRARY:
        prop = library_property(name, network, ts)
    else:
        raise ReplayMismatch(f"the trace claims to violate '{name}', which is no property gaitnet knows",
                             entry="line 1: claim", fix="the trace was edited; re-record it")
    final = run.result.state
    wrong = lambda why: ReplayMismatch(f"the trace claims a counterexample to {name}, but {why}",
                                       entry="line 1: claim", fix="the trace was edited; re-record it")
    if prop.kind == "deadlock":
        if ts.successors(final):
            raise wrong("its last state has successors (it is not a deadlock)")
        return f"its last state has no successor: {name} fails"
    if prop.kind == "liveness":
        start = claim.get("loop_starts_after_step")
        states = run.states
        if states is None or isinstance(start, bool) or not isinstance(start, int) \
                or not 0 <= start < len(states) - 1:
            raise wrong("it does not say where its cycle starts")
        if states[start] != states[-1]:
            raise wrong(f"the state after step {start} is not its last state (no cycle)")
        commands = [ts.command_index[line["transition"]] for line in _event_lines(run)][start:]
        if any(c in step_commands for c in commands):
            raise wrong("its cycle completes a step")
        return (f"steps {start + 1}..{len(states) - 1} form a cycle that completes no step: {name} fails "
                "(the cycle's weak fairness is the checker's verdict, not re-checked here)")
    if prop.expr is None:
        return f"{name} is not re-checked (it has no expression)"
    if evaluate(prop.expr, final):
        raise wrong("the property holds in its last state")
    return f"its last state violates {name}"


def _event_lines(run: Run) -> list[dict]:
    import json
    return [json.loads(line) for line in run.lines[1:-1]]
