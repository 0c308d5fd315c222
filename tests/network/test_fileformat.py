"""Load, save, round trip and exports of the file format."""

from __future__ import annotations

import json

import networkx as nx
from hypothesis import given, settings, strategies as st

from conftest import ROOT, run_gaitnet
from gaitnet.network import fingerprint
from gaitnet.network import (BUILTIN_TYPES, LinkKind, NetworkBuilder, NodeKind, NodeType, OutputPort,
                             Parameter, SignalMode, dante2, dumps, load_network, loads, node_link,
                             save_network)

BEHAVIOR_TYPES = sorted(t.name for t in BUILTIN_TYPES.values() if t.kind == NodeKind.BEHAVIOR)


def test_dante2_round_trips_through_yaml_and_json(tmp_path):
    net = dante2()
    for suffix in ("yaml", "json"):
        path = tmp_path / f"d.{suffix}"
        save_network(net, path)
        again = load_network(path)
        assert again == net and fingerprint(again) == fingerprint(net)
        assert dumps(again) == dumps(net)


def test_exported_yaml_validates_on_the_command_line(tmp_path):
    result = run_gaitnet("export", "--format", "yaml")
    assert result.returncode == 0
    path = tmp_path / "dante2.yaml"
    path.write_text(result.stdout)
    assert run_gaitnet("validate", str(path)).returncode == 0
    assert load_network(path) == dante2()


def test_node_link_export_is_networkx_data():
    data = node_link(dante2())
    graph = nx.node_link_graph(data, edges="links", multigraph=True, directed=True)
    assert graph.number_of_nodes() == len(dante2().nodes())
    assert graph.number_of_edges() == len(dante2().links())
    assert graph.nodes["free_foot[5]"]["frame"] == "outer"
    json.dumps(data)


def test_example_hexapod_declares_its_own_types():
    net = load_network(ROOT / "examples" / "hexapod.yaml")
    assert net.declared_types and len(net.behaviors()) >= 12
    assert any(net.types[n].kind == NodeKind.BEHAVIOR for n in net.declared_types)
    assert loads(dumps(net)) == net


def test_declared_type_round_trips():
    b = NetworkBuilder("toy", {"body": [0]})
    b.declare(NodeType("wander", NodeKind.BEHAVIOR, layer="explore",
                       outputs=(OutputPort("bored", (LinkKind.INHIBIT,), SignalMode.PULSE),),
                       accepts=(LinkKind.EXHIBIT,),
                       parameters=(Parameter("patience", 3.0, "s", 0.0, 60.0),)))
    b.behavior("w", "wander", patience=5).behavior("go", "move_frame").inhibit("w", "go")
    net = b.build()
    assert loads(dumps(net)) == net
    assert net.links(LinkKind.INHIBIT)[0].port == "bored"


@st.composite
def networks(draw):
    legs = draw(st.integers(1, 6))
    frames = {"a": list(range(0, legs, 2)), "b": list(range(1, legs, 2))}
    frames = {k: v for k, v in frames.items() if v}
    b = NetworkBuilder(draw(st.sampled_from(["n", "robot", "walker"])), frames)
    names = []
    plant_values: dict = {}     # a plant quantity has one value (per leg): network/plant_facts.py
    for i in range(draw(st.integers(1, 8))):
        type_name = draw(st.sampled_from(BEHAVIOR_TYPES))
        t = BUILTIN_TYPES[type_name]
        leg = draw(st.integers(0, legs - 1)) if t.per_leg else None
        params = {}
        for p in t.parameters:
            if draw(st.booleans()):
                value = draw(st.floats(p.minimum, p.maximum, allow_nan=False))
                if p.plant:
                    value = plant_values.setdefault((p.plant, leg), value)
                    if not p.minimum <= value <= p.maximum:
                        continue
                params[p.name] = value
        name = f"{type_name}[{i}]"
        b.behavior(name, type_name, leg, **params)
        names.append((name, t))
    seen = set()
    for _ in range(draw(st.integers(0, 12))):
        (src, stype), (dst, _) = draw(st.sampled_from(names)), draw(st.sampled_from(names))
        if src == dst or not stype.outputs:
            continue
        port = draw(st.sampled_from(stype.outputs))
        kind = draw(st.sampled_from(port.kinds))
        if (src, dst, kind, port.name) in seen:
            continue
        seen.add((src, dst, kind, port.name))
        b.link(src, dst, kind, port.name)
    if draw(st.booleans()):
        b.supervisor("operator")
        b.exhibit("operator", names[0][0], "enable")
    return b.build()


@settings(max_examples=150)
@given(networks())
def test_generated_networks_round_trip(net):
    for fmt in ("yaml", "json"):
        again = loads(dumps(net, fmt))
        assert again == net
        assert dumps(again, fmt) == dumps(net, fmt)
