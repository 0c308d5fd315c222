"""A builder for writing networks in Python, checked exactly as a file would be.

    from gaitnet.network import NetworkBuilder
    b = NetworkBuilder("hopper", frames={"body": [0]})
    b.behavior("stand[0]", "contact_foot", leg=0)
    b.behavior("go", "move_frame", stroke=0.3)
    b.inhibit("stand[0]", "go")
    net = b.build()          # raises a ValidationError naming the link or node

Nodes are declared before the links that use them only by convention: the
builder validates the whole network at ``build()``, so order does not matter.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Iterable, Mapping

from .catalog import BUILTIN_TYPES
from .errors import ValidationError
from .graph import Link, Network, Node, Robot
from .kinds import LinkKind, NodeKind
from .types import NodeType
from .validate import validate


class NetworkBuilder:
    """Collects nodes and links, then validates them into a ``Network``."""

    def __init__(self, name: str, frames: Mapping[str, Iterable[int]] | None = None,
                 *, description: str = "", variant: str | None = None) -> None:
        self.name = name
        self.description = description
        self.variant = variant
        self.frames = {k: tuple(v) for k, v in (frames or {}).items()}
        self._types: dict[str, NodeType] = dict(BUILTIN_TYPES)
        self._declared: list[str] = []
        self._nodes: dict[str, Node] = {}
        self._links: list[Link] = []

    def declare(self, node_type: NodeType) -> "NetworkBuilder":
        """Add a type of your own (a behavior with its ports, a sensor, an actuator)."""
        if node_type.name in self._types:
            raise ValidationError(f"type '{node_type.name}' already exists", entry=f"type {node_type.name}",
                                  fix="choose another name")
        self._types[node_type.name] = node_type
        self._declared.append(node_type.name)
        return self

    def _add(self, node: Node) -> "NetworkBuilder":
        if node.name in self._nodes:
            raise ValidationError("the name is used by two nodes", entry=f"node {node.name}",
                                  fix="give each node its own name")
        self._nodes[node.name] = node
        return self

    def behavior(self, name: str, type: str, leg: int | None = None, **params: float) -> "NetworkBuilder":
        return self._add(Node(name, NodeKind.BEHAVIOR, type, leg, params))

    def set_params(self, name: str, **params: float) -> "NetworkBuilder":
        """Change parameters of a behavior already added (a variant's different setting)."""
        node = self._nodes.get(name)
        if node is None:
            raise ValidationError("no such behavior", entry=f"node {name}", fix="add the behavior first")
        self._nodes[name] = replace(node, params={**dict(node.params), **params})
        return self

    def sensor(self, name: str, type: str, leg: int | None = None) -> "NetworkBuilder":
        return self._add(Node(name, NodeKind.SENSOR, type, leg))

    def actuator(self, name: str, type: str, leg: int | None = None) -> "NetworkBuilder":
        return self._add(Node(name, NodeKind.ACTUATOR, type, leg))

    def supervisor(self, name: str = "operator") -> "NetworkBuilder":
        return self._add(Node(name, NodeKind.SUPERVISOR, "supervisor"))

    def link(self, source: str, target: str, kind: LinkKind | str,
             signal: str | None = None) -> "NetworkBuilder":
        self._links.append(Link(source, target, LinkKind(kind), signal))
        return self

    def exhibit(self, source: str, target: str, signal: str | None = None) -> "NetworkBuilder":
        return self.link(source, target, LinkKind.EXHIBIT, signal)

    def inhibit(self, source: str, target: str, signal: str | None = None) -> "NetworkBuilder":
        return self.link(source, target, LinkKind.INHIBIT, signal)

    def senses(self, sensor: str, behavior: str) -> "NetworkBuilder":
        return self.link(sensor, behavior, LinkKind.SENSES)

    def commands(self, behavior: str, actuator: str) -> "NetworkBuilder":
        return self.link(behavior, actuator, LinkKind.COMMANDS)

    def build(self) -> Network:
        network = Network(self.name, Robot(self.frames), self._types, list(self._nodes.values()),
                          self._links, description=self.description,
                          declared_types=tuple(self._declared), variant=self.variant)
        return validate(network)
