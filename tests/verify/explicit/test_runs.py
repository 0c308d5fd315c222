"""verify.explicit.runs: a reported list of commands re-run from the initial state, or refused."""

from __future__ import annotations

import pytest

from gaitnet.network import dante2
from gaitnet.plant import AbstractFramewalker
from gaitnet.semantics.compile import CompileOptions, compile_network
from gaitnet.verify.explicit.bfs import check_bfs
from gaitnet.verify.explicit.runs import rerun
from gaitnet.verify.explicit.symmetry import leg_symmetry
from gaitnet.verify.properties.library import library_property

NET = dante2()
TS = compile_network(NET, AbstractFramewalker(NET), CompileOptions(faults=1))


def test_a_counterexample_re_runs_to_the_same_states():
    [result] = check_bfs(TS, [library_property("gait-order", NET, TS)]).results
    assert result.holds is False
    commands = [c for c, _ in result.path[1:]]
    assert rerun(TS, commands) == result.path


def test_through_orbit_representatives_every_state_is_canonical():
    props = [library_property("frame-safety", NET, TS)]
    symmetry = leg_symmetry(NET, TS, props)
    walk, state, states = [], symmetry.canonical(TS.initial), []
    for _ in range(40):           # the first enabled command of each representative: a run of the quotient
        command, state = TS.successors(state)[0]
        state = symmetry.canonical(state)
        walk.append(command)
        states.append(state)
    path = rerun(TS, walk, symmetry.canonical)
    assert [s for _, s in path[1:]] == states
    assert all(symmetry.canonical(s) == s for _, s in path)


def test_a_command_that_is_not_a_successor_is_refused_with_its_step():
    state = TS.initial
    enabled = {c for c, _ in TS.successors(state)}
    blocked = next(c for c in range(len(TS.commands)) if c not in enabled)
    with pytest.raises(RuntimeError, match=r"step 1\)"):
        rerun(TS, [blocked])
    with pytest.raises(RuntimeError, match="command 99999"):
        rerun(TS, [99_999])
