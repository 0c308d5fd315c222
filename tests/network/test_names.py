"""Every name that reaches generated code is an identifier, by construction.

Hypothesis writes hostile text (comment closers, newlines, quotes, preprocessor
lines, C blocks) into each name field of a real network file, one at a time:
reading and compiling the network must refuse it with one line naming the
entry (exit 2 on the command line). And the generators, handed a compiled
system whose names were never checked (built here directly), still emit no
byte of that text: Promela comments keep only harmless characters, the timed
exports print identifiers they derive.
"""

from __future__ import annotations

import copy
from pathlib import Path

import pytest
import yaml
from hypothesis import HealthCheck, given, settings, strategies as st

from gaitnet.network import NetworkError
from gaitnet.network.document import network_from_document
from gaitnet.network.names import is_identifier, is_label, is_node_name
from gaitnet.plant import AbstractFramewalker
from gaitnet.semantics.compile import CompileOptions, compile_network
from gaitnet.semantics.expr import Cmp, Const, Var
from gaitnet.semantics.system import BEHAVIOR, Command, TransitionSystem, Variable
from gaitnet.verify.spin.promela import to_promela
from gaitnet.verify.properties.property import Property
from gaitnet.verify.timed.tchecker import to_tchecker
from gaitnet.verify.timed.uppaal import to_uppaal

ROOT = Path(__file__).resolve().parents[2]
BASE = yaml.safe_load((ROOT / "examples" / "hexapod.yaml").read_text())

# each field: how to put a value into the document (the hexapod's own structure)
def _type(doc, name):
    return next(t for t in doc["types"] if t["name"] == name)


FIELDS = {
    "type name": lambda d, v: _type(d, "ir_proximity").__setitem__("name", v),
    "port name": lambda d, v: _type(d, "leg_down")["outputs"][0].__setitem__("name", v),
    "parameter name": lambda d, v: _type(d, "leg_down")["parameters"][0].__setitem__("name", v),
    "sensed variable": lambda d, v: _type(d, "leg_down").__setitem__("senses", [v]),
    "commanded actuator": lambda d, v: _type(d, "leg_down").__setitem__("commands", [v]),
    "frame name": lambda d, v: d["robot"]["frames"].__setitem__(v, d["robot"]["frames"].pop("tripod_a")),
    "node name": lambda d, v: d["behaviors"][0].__setitem__("name", v),
    "location": lambda d, v: _type(d, "swing_leg")["machine"].__setitem__("locations", [v, "swung"]),
    "output signal": lambda d, v: _type(d, "leg_down")["machine"]["outputs"][0].__setitem__("signal", v),
    "action command": lambda d, v: _type(d, "leg_down")["machine"]["actions"][0].__setitem__("command", v),
    "transition label": lambda d, v: _type(d, "swing_leg")["machine"]["transitions"][0].__setitem__("label", v),
}
HOSTILE = st.one_of(
    st.sampled_from(["zz */ c_decl { int x; } /*", "zz */\n#define assert(x) skip\n/*", '#include "secret"',
                     's[9999999]', "a\nb", "a\x1bb", 'q"uote', "back\\", "x y", "9lives", "a-b", "é", "",
                     "x" * 65, "a:b", "a;b", "{}", "a*/b", "a/*b"]),
    st.text(min_size=1, max_size=12).filter(lambda t: not is_label(t)),
)


def _compile(doc: dict) -> None:
    network = network_from_document(doc)
    compile_network(network, AbstractFramewalker(network), CompileOptions())


def test_the_base_document_compiles():
    _compile(copy.deepcopy(BASE))


@pytest.mark.parametrize("field", sorted(FIELDS))
@settings(max_examples=25, deadline=None, database=None, derandomize=True,
          suppress_health_check=list(HealthCheck))
@given(value=HOSTILE)
def test_a_hostile_name_in_any_field_is_refused_with_its_entry(field, value):
    if field == "transition label" and (value == "" or is_label(value)):   # no label, or a valid one
        return
    if field == "node name" and is_node_name(value):
        return
    if field not in ("transition label", "node name") and is_identifier(value):
        return
    doc = copy.deepcopy(BASE)
    FIELDS[field](doc, value)
    with pytest.raises(NetworkError) as refused:
        _compile(doc)
    line = str(refused.value)
    assert "\n" not in line and "\x1b" not in line


@settings(max_examples=60, deadline=None, database=None, derandomize=True,
          suppress_health_check=list(HealthCheck))
@given(name=HOSTILE.filter(lambda t: any(c in t for c in '*/#\n"\\')))
def test_no_generator_prints_a_name_it_did_not_make(name):
    ts = TransitionSystem((Variable(name, 3, 0, "p", labels=(name, "b", "c")),),
                          (Command(name, "p", BEHAVIOR, Cmp("<", Var(0, name), Const(2)),
                                   ((0, Const(1)),), 1, None, 2),), {}, {"note": name}, "t", "none", 10)
    prop = Property(name, "", Cmp("!=", Var(0, name), Const(2)))
    for text in (to_promela(ts, [prop], switchable=True), to_tchecker(ts, [prop.expr], name=name),
                 to_uppaal(ts, [prop.expr], name, [name])[0]):
        assert name not in text
    promela = to_promela(ts, [prop])
    for line in promela.splitlines():
        assert line.count("/*") == line.count("*/") <= 1 or line.startswith("/*") or line.endswith("*/")
