"""Validation: a network is checked against its node types before anything runs it.

The checks (docs/file-format.md lists them): unknown types, dangling and
duplicate links, signal links that touch a sensor or actuator, parameters out of
their declared range, leg indices outside the robot, and links that do not fit
the ports the sender's and receiver's types declare. Every problem names the
node or link and the fix. ``problems`` lists them all (for ``gaitnet validate``);
``validate`` raises the first and otherwise returns the network with each
signal link's port resolved, so later layers never guess which signal a link
carries.
"""

from __future__ import annotations


from .errors import ValidationError
from .graph import Link, Network, Node
from .plant_facts import stated
from .safe_text import suggest
from .kinds import LinkKind, NodeKind
from .names import NODE_NAME_FIX, is_node_name

SIGNAL_SOURCES = (NodeKind.BEHAVIOR, NodeKind.SUPERVISOR)


def _node_problems(network: Network, node: Node) -> list[ValidationError]:
    entry = f"{node.kind.value} {node.name}"
    found = []
    if not is_node_name(node.name):
        found.append(ValidationError("the name is not a plain identifier", entry=entry, fix=NODE_NAME_FIX))
    node_type = network.types.get(node.type)
    if node_type is None:
        known = sorted(t.name for t in network.types.values() if t.kind == node.kind)
        hint = suggest(node.type, known)
        found.append(ValidationError(
            f"unknown {node.kind.value} type '{node.type}'", entry=entry,
            fix=hint or f"use one of {', '.join(known) or '(none)'} or declare it under 'types:'"))
        return found
    if node_type.kind != node.kind:
        found.append(ValidationError(
            f"type '{node.type}' is a {node_type.kind.value} type, not a {node.kind.value} type",
            entry=entry, fix=f"list the node under '{node_type.kind.value}s:' or change its type"))
    legs = network.robot.legs
    if node_type.per_leg and node.leg is None:
        found.append(ValidationError(f"type '{node.type}' acts on one leg but no leg is given",
                                     entry=entry, fix="add 'leg: N' with a leg of robot.frames"))
    if node.leg is not None:
        if not node_type.per_leg:
            found.append(ValidationError(f"type '{node.type}' is not per leg but a leg is given",
                                         entry=entry, fix="remove the 'leg' field"))
        elif node.leg not in legs:
            found.append(ValidationError(
                f"leg {node.leg} is not a leg of the robot (legs: {', '.join(map(str, legs)) or 'none'})",
                entry=entry, fix="use a leg listed under robot.frames, or add it there"))
    for key, value in node.params.items():
        param = node_type.parameter(key)
        if param is None:
            known = [p.name for p in node_type.parameters]
            found.append(ValidationError(
                f"type '{node.type}' has no parameter '{key}'", entry=entry,
                fix=f"its parameters are: {', '.join(known)}" if known else "remove the parameter"))
        elif not param.admits(value):
            found.append(ValidationError(
                f"parameter {key}={value:g} is outside its range {param.range_text()}", entry=entry,
                fix=f"choose a value in {param.range_text()} (default {param.default:g})"))
    return found


def _link_problems(network: Network, link: Link) -> tuple[list[ValidationError], Link]:
    entry = link.describe()
    found: list[ValidationError] = []
    for end, name in (("from", link.source), ("to", link.target)):
        if name not in network:
            hint = suggest(name, [n.name for n in network.nodes()])
            found.append(ValidationError(f"'{end}' names '{name}', which is not a node", entry=entry,
                                         fix=hint or "declare the node or correct the name"))
    if found:
        return found, link
    source, target = network.node(link.source), network.node(link.target)
    stype, ttype = network.types.get(source.type), network.types.get(target.type)
    if stype is None or ttype is None:
        return found, link  # the node itself is already reported
    if link.kind.is_signal:
        link = _signal_problems(link, source, target, stype, ttype, entry, found)
    else:
        _wiring_problems(link, source, target, stype, ttype, entry, found)
    return found, link


def _signal_problems(link: Link, source, target, stype, ttype, entry: str, found: list[ValidationError]) -> Link:
    """An exhibit or inhibit link: between behaviors (or from a supervisor), of a signal the sender
    gives and the receiver accepts; a link that names no signal gets the sender's only one."""
    if link.source == link.target:
        found.append(ValidationError("a behavior cannot signal itself", entry=entry,
                                     fix="remove the link; a machine keeps its own state"))
    if source.kind not in SIGNAL_SOURCES:
        found.append(ValidationError(
            f"{link.kind.value} links start at a behavior or supervisor, not a {source.kind.value}",
            entry=entry, fix="use a 'senses' link from a sensor, or start at a behavior"))
    if target.kind != NodeKind.BEHAVIOR:
        found.append(ValidationError(
            f"{link.kind.value} links end at a behavior, not a {target.kind.value}", entry=entry,
            fix="use a 'commands' link to drive an actuator"))
    if found:
        return link
    if link.kind not in ttype.accepts:
        found.append(ValidationError(f"type '{ttype.name}' does not accept {link.kind.value} signals",
                                     entry=entry, fix="remove the link or change its kind"))
    ports = stype.ports_for(link.kind)
    if link.port is None:
        if len(ports) == 1:
            link = Link(link.source, link.target, link.kind, ports[0].name)
        elif not ports:
            found.append(ValidationError(
                f"type '{stype.name}' gives no {link.kind.value} signal", entry=entry,
                fix=f"its signals are: {', '.join(p.name for p in stype.outputs) or 'none'}"))
        else:
            found.append(ValidationError(
                f"type '{stype.name}' gives several {link.kind.value} signals", entry=entry,
                fix=f"add 'signal:' with one of {', '.join(p.name for p in ports)}"))
    else:
        port = stype.output(link.port)
        if port is None:
            found.append(ValidationError(
                f"type '{stype.name}' has no signal '{link.port}'", entry=entry,
                fix=f"its signals are: {', '.join(p.name for p in stype.outputs) or 'none'}"))
        elif link.kind not in port.kinds:
            found.append(ValidationError(
                f"signal '{link.port}' is carried by {', '.join(k.value for k in port.kinds)} links only",
                entry=entry, fix="change the link's kind or its signal"))
    return link


def _wiring_problems(link: Link, source, target, stype, ttype, entry: str, found: list[ValidationError]) -> None:
    """A senses or commands link: a sensor the behavior reads, an actuator the behavior drives."""
    if link.port is not None:
        found.append(ValidationError(f"{link.kind.value} links carry no signal name", entry=entry,
                                     fix="remove the 'signal' field"))
    if link.kind == LinkKind.SENSES:
        if source.kind != NodeKind.SENSOR or target.kind != NodeKind.BEHAVIOR:
            found.append(ValidationError("senses links run from a sensor to a behavior",
                                         entry=entry, fix="swap or correct the ends"))
        elif source.type not in ttype.senses:
            found.append(ValidationError(
                f"type '{ttype.name}' does not read {source.type} sensors", entry=entry,
                fix=f"it reads: {', '.join(ttype.senses) or 'nothing'}"))
    else:
        if source.kind != NodeKind.BEHAVIOR or target.kind != NodeKind.ACTUATOR:
            found.append(ValidationError("commands links run from a behavior to an actuator",
                                         entry=entry, fix="swap or correct the ends"))
        elif target.type not in stype.commands:
            found.append(ValidationError(
                f"type '{stype.name}' does not drive {target.type} actuators", entry=entry,
                fix=f"it drives: {', '.join(stype.commands) or 'nothing'}"))


def _resolve(network: Network) -> tuple[list[ValidationError], list[Link]]:
    found: list[ValidationError] = []
    for node in network.nodes():
        found.extend(_node_problems(network, node))
    resolved, seen = [], {}
    for link in network.links():
        link_found, link = _link_problems(network, link)
        found.extend(link_found)
        if link.key in seen:
            found.append(ValidationError("the same link is listed twice", entry=link.describe(),
                                         fix="delete one of the two entries"))
        seen[link.key] = link
        resolved.append(link)
    return found, resolved


def problems(network: Network) -> list[ValidationError]:
    """Every problem of the network, in declaration order (empty when valid)."""
    return _resolve(network)[0]


def validate(network: Network) -> Network:
    """Raise the first problem, or return the network with every link's signal resolved."""
    found, resolved = _resolve(network)
    if found:
        first = found[0]
        if len(found) > 1:
            first.message += f" [{len(found) - 1} more problem(s) after this one]"
        raise first
    stated(network)             # a plant quantity stated twice, or two ways, is refused here
    return network.rebuilt(links=resolved)
