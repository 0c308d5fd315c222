"""Edits of a network: a new network made from an old one's fields, validated like a loaded file.

A mutation analysis removes one link at a time and a co-simulation scenario sets a
behavior's parameter; both need a network that is exactly what the same edit
written into the file and loaded would give. So an edit rebuilds the model from
its own fields (no dump and re-load), lists the nodes grouped by kind in the order
a file does (behaviors, sensors, actuators, supervisors), which is the order a
loaded network has, and runs the same validation, so a parameter a type does not
have, or a link that no longer resolves, is refused with the same one-line error.
"""

from __future__ import annotations

from dataclasses import replace

from .errors import ValidationError
from .graph import Link, Network, Node
from .kinds import NodeKind
from .validate import validate

FILE_ORDER = (NodeKind.BEHAVIOR, NodeKind.SENSOR, NodeKind.ACTUATOR, NodeKind.SUPERVISOR)


def _rebuilt(network: Network, nodes: list[Node], links: list[Link]) -> Network:
    ordered = [n for kind in FILE_ORDER for n in nodes if n.kind == kind]
    return validate(network.rebuilt(nodes=ordered, links=links))


def without_link(network: Network, link: Link) -> Network:
    """The network with ``link`` removed (the other links in their order)."""
    kept = [l for l in network.links() if l.key != link.key]
    if len(kept) == len(network.links()):
        raise ValidationError("no such link", entry=link.describe(), fix="name a link the network has")
    return _rebuilt(network, network.nodes(), kept)


def with_params(network: Network, node: str, **params: float) -> Network:
    """The network with ``params`` set on the node called ``node`` (the others as they are)."""
    if node not in network:
        raise ValidationError("no such node", entry=node, fix="name a node the network has")
    nodes = [replace(n, params={**n.params, **params}) if n.name == node else n for n in network.nodes()]
    return _rebuilt(network, nodes, network.links())
