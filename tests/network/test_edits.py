"""Edits are functions on the model, and give exactly what the same edit made in the file gives."""

from __future__ import annotations

import json

import pytest

from gaitnet.network import ValidationError, dante2, dumps, fingerprint, load_network, loads
from gaitnet.network.edits import with_params, without_link

from conftest import ROOT

NETWORKS = [dante2(), dante2("turning"), load_network(ROOT / "examples" / "hexapod.yaml")]


def _through_the_file(network, edit) -> object:
    doc = json.loads(dumps(network, "json"))
    edit(doc)
    return loads(json.dumps(doc))


def _same(a, b) -> None:
    assert [n.name for n in a.nodes()] == [n.name for n in b.nodes()]
    assert [l.key for l in a.links()] == [l.key for l in b.links()]
    assert a == b and fingerprint(a) == fingerprint(b) and dumps(a) == dumps(b)


@pytest.mark.parametrize("network", NETWORKS, ids=lambda n: n.variant or n.name)
def test_removing_each_link_is_the_file_without_it(network):
    for link in [l for l in network.links() if l.kind.is_signal]:
        def edit(doc, link=link):
            doc["links"] = [l for l in doc["links"] if not (l["from"] == link.source and l["to"] == link.target
                                                             and l["kind"] == link.kind.value
                                                             and l.get("signal") == link.port)]
        _same(without_link(network, link), _through_the_file(network, edit))


def test_setting_a_parameter_is_the_file_with_it():
    network = dante2()
    edited = with_params(network, "move_frame", speed=0.015)

    def edit(doc):
        for entry in doc["behaviors"]:
            if entry["name"] == "move_frame":
                entry.setdefault("params", {})["speed"] = 0.015
    _same(edited, _through_the_file(network, edit))
    assert edited.node("move_frame").params["speed"] == 0.015
    assert network.node("move_frame").params != edited.node("move_frame").params     # the old one is untouched


def test_an_edit_is_validated_like_a_file():
    with pytest.raises(ValidationError, match="no such node"):
        with_params(dante2(), "nobody", speed=1.0)
    with pytest.raises(ValidationError):
        with_params(dante2(), "move_frame", not_a_parameter=1.0)
