"""The behavior network: typed nodes and typed links on a networkx multigraph.

``Network`` is the one object every later layer reads. It keeps insertion order
(networkx does) and never exposes a set, so anything built from it iterates in
the same order on every machine. Two networks are equal when they have the same
types, robot, nodes, parameters and links, in any order of declaration. The
model knows nothing of its file format or its pictures: ``document`` writes it
(and fingerprints it), ``render`` draws it.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Iterator, Mapping

import networkx as nx

from .errors import ValidationError
from .kinds import LinkKind, NodeKind
from .types import NodeType


@dataclass(frozen=True)
class Node:
    """A behavior process, sensor, actuator or supervisor of the network."""

    name: str
    kind: NodeKind
    type: str
    leg: int | None = None
    params: Mapping[str, float] = field(default_factory=dict)

    def __post_init__(self) -> None:
        object.__setattr__(self, "params", MappingProxyType(dict(sorted(self.params.items()))))


@dataclass(frozen=True)
class Link:
    """A directed link; ``port`` names the sender's output signal for exhibit/inhibit links."""

    source: str
    target: str
    kind: LinkKind
    port: str | None = None

    @property
    def key(self) -> tuple[str, str, str, str]:
        return (self.source, self.target, self.kind.value, self.port or "")

    def describe(self) -> str:
        via = f" ({self.port})" if self.port else ""
        return f"link {self.source} -{self.kind.value}-> {self.target}{via}"


@dataclass(frozen=True)
class Robot:
    """The body the network controls: which legs exist and which frame holds each."""

    frames: Mapping[str, tuple[int, ...]] = field(default_factory=dict)

    def __post_init__(self) -> None:
        object.__setattr__(self, "frames",
                           MappingProxyType({k: tuple(v) for k, v in self.frames.items()}))

    @property
    def legs(self) -> tuple[int, ...]:
        return tuple(sorted(leg for legs in self.frames.values() for leg in legs))

    def frame_of(self, leg: int) -> str | None:
        for frame, legs in self.frames.items():
            if leg in legs:
                return frame
        return None


class Network:
    """A typed behavior network. Build one with ``NetworkBuilder`` or ``load_network``."""

    def __init__(self, name: str, robot: Robot, types: Mapping[str, NodeType],
                 nodes: list[Node], links: list[Link], *, description: str = "",
                 declared_types: tuple[str, ...] = (), variant: str | None = None,
                 timing: Mapping | None = None, properties: tuple = (), plant: Mapping | None = None) -> None:
        self.name = name
        self.plant: dict = dict(plant or {})     # the file's plant: section (network/plant_facts.py)
        self.properties: tuple = tuple(properties)  # the file's properties: section (property_specs.PropertySpec)
        self.timing: dict = dict(timing or {})  # the file's timing: section (docs/file-format.md)
        self.description = description
        self.robot = robot
        self.variant = variant
        self.types: Mapping[str, NodeType] = MappingProxyType(dict(types))
        self.declared_types = declared_types  # names of types the file itself declared
        self.graph = nx.MultiDiGraph(name=name)
        for node in nodes:
            if node.name in self.graph:
                raise ValidationError("the name is used by two nodes", entry=f"node {node.name}",
                                      fix="give each behavior, sensor and actuator its own name")
            self.graph.add_node(node.name, node=node)
        self._links: list[Link] = []
        for link in links:
            if self.graph.has_edge(link.source, link.target, key=link.key):
                raise ValidationError("the same link is listed twice", entry=link.describe(),
                                      fix="delete one of the two entries")
            self.graph.add_edge(link.source, link.target, key=link.key, link=link)
            self._links.append(link)

    # --- reading -----------------------------------------------------------------
    def nodes(self, kind: NodeKind | None = None) -> list[Node]:
        found = [data["node"] for _, data in self.graph.nodes(data=True) if "node" in data]
        return [n for n in found if kind is None or n.kind == kind]

    def behaviors(self) -> list[Node]:
        return self.nodes(NodeKind.BEHAVIOR)

    def node(self, name: str) -> Node:
        data = self.graph.nodes.get(name)
        if not data or "node" not in data:
            raise KeyError(name)
        return data["node"]

    def __contains__(self, name: object) -> bool:
        return isinstance(name, str) and name in self.graph and "node" in self.graph.nodes[name]

    def links(self, kind: LinkKind | None = None) -> list[Link]:
        """Links in declaration order (networkx's own edge order groups them by node)."""
        return [link for link in self._links if kind is None or link.kind == kind]

    def links_into(self, name: str, kind: LinkKind | None = None) -> list[Link]:
        return [l for l in self.links(kind) if l.target == name]

    def links_from(self, name: str, kind: LinkKind | None = None) -> list[Link]:
        return [l for l in self.links(kind) if l.source == name]

    def type_of(self, name: str) -> NodeType:
        return self.types[self.node(name).type]

    def frame_of(self, name: str) -> str | None:
        leg = self.node(name).leg
        return None if leg is None else self.robot.frame_of(leg)

    def layer_of(self, name: str) -> str:
        return self.type_of(name).layer

    def params_of(self, name: str) -> dict[str, float]:
        """The node's parameters: its type's defaults overridden by the node's own values."""
        values = self.type_of(name).defaults()
        values.update(self.node(name).params)
        return values

    def neighbours(self, name: str) -> list[str]:
        """Nodes one link away from ``name`` in either direction, in declaration order."""
        near = {name}
        for link in self.links():
            if link.source == name:
                near.add(link.target)
            if link.target == name:
                near.add(link.source)
        return [n.name for n in self.nodes() if n.name in near]

    def rebuilt(self, *, nodes: list[Node] | None = None, links: list[Link] | None = None,
                timing: Mapping | None = None) -> "Network":
        """The same network with some parts replaced, every other field carried over (the one place
        a network is copied, so a field added later cannot be dropped by one of the copies)."""
        return Network(self.name, self.robot, self.types, self.nodes() if nodes is None else nodes,
                       self.links() if links is None else links, description=self.description,
                       declared_types=self.declared_types, variant=self.variant,
                       timing=self.timing if timing is None else timing, properties=self.properties,
                       plant=self.plant)

    # --- identity ----------------------------------------------------------------
    def _identity(self) -> tuple:
        """What makes two networks the same, from the model's own fields: the same types, robot,
        nodes, parameters and links, in any order of declaration (the description is prose)."""
        return (self.name, self.variant, self.robot, sorted(self.types.items()),
                sorted((n.name, n) for n in self.nodes()), sorted((l.key, l.source, l.target, l) for l in self._links),
                sorted(self.timing.items()), self.properties, sorted(self.plant.items(), key=str))

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Network) and self._identity() == other._identity()

    def __hash__(self) -> int:
        return hash((self.name, self.variant, tuple(sorted(n.name for n in self.nodes())), len(self._links)))

    def __repr__(self) -> str:
        return (f"Network({self.name!r}, {len(self.behaviors())} behaviors, "
                f"{len(self.links())} links)")

    def __iter__(self) -> Iterator[Node]:
        return iter(self.nodes())
