"""verify.explicit.leads_to: "every trigger is eventually answered" on the full untimed graph."""

from __future__ import annotations

from gaitnet.network import dante2
from gaitnet.plant import AbstractFramewalker
from gaitnet.semantics.compile import CompileOptions, compile_network
from gaitnet.semantics.functions import guard_function
from gaitnet.verify.explicit.leads_to import check_leads_to
from gaitnet.verify.explicit.runs import rerun
from gaitnet.verify.properties.selection import Asked, select

NET = dante2()
TS = compile_network(NET, AbstractFramewalker(NET), CompileOptions(faults=1, fault_kinds=("bump",)))


def _response(text: str):
    [prop] = [p for p in select(NET, TS, Asked(given=(("response", text),))) if p.name == "response-1"]
    return prop


def test_a_bump_is_always_cleared():
    got = check_leads_to(TS, _response("leg.bump[*] --> not leg.bump[*]"))
    assert got.holds is True and got.states > 0 and got.path is None


def test_an_unanswered_trigger_comes_with_a_real_run_whose_end_never_answers():
    prop = _response("leg.bump[*] --> leg.bump[*] and not leg.bump[*]")      # an answer that never comes
    got = check_leads_to(TS, prop)
    assert got.holds is False and got.path is not None and got.leg is not None
    assert rerun(TS, [c for c, _ in got.path[1:]]) == got.path
    tag = got.leg + 1
    trigger = guard_function(prop.episode.during[tag])
    assert any(trigger(s) for _, s in got.path)


def test_a_state_limit_leaves_the_response_undecided():
    got = check_leads_to(TS, _response("leg.bump[*] --> not leg.bump[*]"), max_states=50)
    assert got.holds is None and got.reason
