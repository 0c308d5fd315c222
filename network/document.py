"""The network document: the plain mapping a network file holds, and its conversion
to and from ``Network``.

The document is what YAML and JSON files contain, so it is defined once here and
the text formats in ``fileformat`` only parse and print it. Every shape check
names the entry by its path in the document (``links[12]``, ``behaviors[3]
(free_foot[3])``) and says how to fix it; see docs/file-format.md.
"""

from __future__ import annotations

import hashlib
import json
import math
from typing import Any, Mapping

from .catalog import BUILTIN_TYPES
from .errors import SchemaError
from .graph import Link, Network, Node, Robot
from .kinds import LinkKind, NodeKind, SignalMode, choices
from .names import IDENTIFIER_FIX, is_identifier
from .plant_facts import BY_NAME as PLANT_QUANTITIES, parse_section as parse_plant_section
from .property_specs import parse_properties
from .safe_text import printable, suggest
from .types import PER_LEG_ROLES, ROLES, NodeType, OutputPort, Parameter
from .validate import validate

FORMAT_VERSION = 1

NODE_SECTIONS = {
    "behaviors": NodeKind.BEHAVIOR,
    "sensors": NodeKind.SENSOR,
    "actuators": NodeKind.ACTUATOR,
    "supervisors": NodeKind.SUPERVISOR,
}
TOP_KEYS = ("gaitnet", "name", "description", "variant", "robot", "plant", "types", *NODE_SECTIONS, "links",
            "timing", "properties")
TIMING_KEYS = ("latency", "links")
TIMING_LINK_KEYS = ("from", "to", "signal", "latency")
NODE_KEYS = ("name", "type", "leg", "params")
LINK_KEYS = ("from", "to", "kind", "signal")
TYPE_KEYS = ("name", "kind", "doc", "layer", "role", "per_leg", "accepts", "outputs", "senses",
             "commands", "parameters", "machine")
PORT_KEYS = ("name", "kinds", "mode", "doc")
PARAM_KEYS = ("name", "default", "unit", "min", "max", "doc", "plant")
MAX_NAME = 200
MAX_LEGS = 64        # a walking robot with more legs than this is out of scope (and out of memory)
MAX_NODES = 4096     # nodes of every section together
MAX_LINKS = 32768
MAX_TYPES = 256


# --- small shape checks ----------------------------------------------------------------
def _mapping(value: Any, entry: str, what: str) -> Mapping:
    if not isinstance(value, Mapping):
        raise SchemaError(f"expected a mapping ({what}), found {_shape(value)}", entry=entry,
                          fix=f"write {entry} as 'key: value' lines")
    return value


def _list(value: Any, entry: str) -> list:
    if not isinstance(value, list):
        raise SchemaError(f"expected a list, found {_shape(value)}", entry=entry,
                          fix=f"write {entry} as a list of '- ...' items")
    return value


def _shape(value: Any) -> str:
    if value is None:
        return "nothing"
    return {dict: "a mapping", list: "a list", str: "text", bool: "true/false",
            int: "a number", float: "a number"}.get(type(value), type(value).__name__)


def _keys(entry_map: Mapping, allowed: tuple[str, ...], entry: str) -> None:
    for key in entry_map:
        if not isinstance(key, str) or key not in allowed:
            hint = suggest(str(key), allowed) if isinstance(key, str) else ""
            raise SchemaError(f"unknown field '{key}'", entry=entry,
                              fix=hint or f"the fields here are: {', '.join(allowed)}")


def _text(value: Any, entry: str, field: str, required: bool = True) -> str | None:
    if value is None and not required:
        return None
    if value is None:
        raise SchemaError(f"missing field '{field}'", entry=entry, fix=f"add '{field}: ...'")
    if not isinstance(value, str) or not value.strip():
        raise SchemaError(f"field '{field}' must be non-empty text, found {_shape(value)}",
                          entry=entry, fix=f"write {field} as a plain word")
    if len(value) > MAX_NAME and field in ("name", "type", "from", "to", "layer", "signal"):
        raise SchemaError(f"field '{field}' is longer than {MAX_NAME} characters",
                          entry=entry, fix="use a shorter name")
    if not value.isprintable():
        raise SchemaError(f"field '{field}' holds a control character (newline, tab, escape code)",
                          entry=entry, fix=f"write {field} on one line of visible characters")
    return value


def _identifier(value: Any, entry: str, field: str) -> str:
    """A name that reaches generated code: a plain identifier (``network.names``)."""
    text = _text(value, entry, field)
    if not is_identifier(text):
        raise SchemaError(f"field '{field}' ({printable(text)[:40]!r}) is not a plain identifier", entry=entry,
                          fix=IDENTIFIER_FIX)
    return text


def _number(value: Any, entry: str, field: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise SchemaError(f"'{field}' must be a finite number, found {_shape(value)}",
                          entry=entry, fix=f"write {field} as a number such as 1.5")
    return float(value)


def _enum(value: Any, enum: type, entry: str, field: str):
    try:
        return enum(value)
    except ValueError:
        hint = suggest(str(value), [m.value for m in enum])
        raise SchemaError(f"unknown {field} '{value}'", entry=entry,
                          fix=hint or f"use one of: {choices(enum)}") from None


# --- types -----------------------------------------------------------------------------
def _layer(value: Any, entry: str) -> str:
    if value is None:
        return ""
    if not isinstance(value, str):
        raise SchemaError(f"'layer' must be text, found {_shape(value)}", entry=entry,
                          fix="write layer: stand (or step, walk, posture, a word of your own)")
    return _text(value, entry, "layer") if value else ""


def _parse_type(raw: Any, entry: str) -> NodeType:
    raw = _mapping(raw, entry, "a type declaration")
    _keys(raw, TYPE_KEYS, entry)
    name = _identifier(raw.get("name"), entry, "name")
    entry = f"{entry} ({name})"
    if name in BUILTIN_TYPES:
        raise SchemaError(f"type '{name}' is built in and cannot be declared again", entry=entry,
                          fix="give your type a different name, or delete the declaration")
    kind = _enum(raw.get("kind", "behavior"), NodeKind, entry, "node kind")
    if kind == NodeKind.SUPERVISOR:
        raise SchemaError("supervisor types cannot be declared", entry=entry,
                          fix="use the built-in 'supervisor' type")
    outputs = []
    for j, port in enumerate(_list(raw.get("outputs", []), f"{entry}.outputs")):
        pentry = f"{entry}.outputs[{j}]"
        port = _mapping(port, pentry, "an output port")
        _keys(port, PORT_KEYS, pentry)
        kinds = tuple(_enum(k, LinkKind, pentry, "link kind")
                      for k in _list(port.get("kinds", ["exhibit", "inhibit"]), f"{pentry}.kinds"))
        if not kinds or not all(k.is_signal for k in kinds):
            raise SchemaError("an output port carries exhibit and/or inhibit signals only",
                              entry=pentry, fix="set kinds to [exhibit], [inhibit] or both")
        outputs.append(OutputPort(_identifier(port.get("name"), pentry, "name"), kinds,
                                  _enum(port.get("mode", "level"), SignalMode, pentry, "signal mode"),
                                  str(port.get("doc", ""))))
    params = []
    for j, prm in enumerate(_list(raw.get("parameters", []), f"{entry}.parameters")):
        pentry = f"{entry}.parameters[{j}]"
        prm = _mapping(prm, pentry, "a parameter")
        _keys(prm, PARAM_KEYS, pentry)
        lo = _number(prm["min"], pentry, "min") if "min" in prm else -math.inf
        hi = _number(prm["max"], pentry, "max") if "max" in prm else math.inf
        default = _number(prm.get("default"), pentry, "default")
        if not lo <= default <= hi:
            raise SchemaError(f"default {default:g} lies outside [{lo:g}, {hi:g}]", entry=pentry,
                              fix="move the default inside the range or widen the range")
        plant = prm.get("plant", "")
        if plant not in ("", None) and plant not in PLANT_QUANTITIES:
            hint = suggest(str(plant), tuple(PLANT_QUANTITIES))
            raise SchemaError(f"unknown plant quantity {str(plant)[:40]!r}", entry=f"{pentry}.plant",
                              fix=hint or f"use one of: {', '.join(PLANT_QUANTITIES)} (or leave plant out)")
        params.append(Parameter(_identifier(prm.get("name"), pentry, "name"), default,
                                str(prm.get("unit", "")), lo, hi, str(prm.get("doc", "")), plant or ""))
    accepts = tuple(_enum(k, LinkKind, entry, "link kind")
                    for k in _list(raw.get("accepts", ["exhibit", "inhibit"]), f"{entry}.accepts"))
    names = lambda key: tuple(_identifier(v, f"{entry}.{key}", key)
                              for v in _list(raw.get(key, []), f"{entry}.{key}"))
    per_leg = raw.get("per_leg", False)
    if not isinstance(per_leg, bool):
        raise SchemaError("'per_leg' must be true or false", entry=entry, fix="write per_leg: true")
    role = _role(raw.get("role", ""), kind, per_leg, outputs, entry)
    return NodeType(name=name, kind=kind, doc=str(raw.get("doc", "")), layer=_layer(raw.get("layer"), entry),
                    outputs=tuple(outputs), accepts=accepts if kind == NodeKind.BEHAVIOR else (),
                    senses=names("senses"), commands=names("commands"), parameters=tuple(params),
                    per_leg=per_leg, machine=raw.get("machine"), role=role)


def _role(raw: Any, kind: NodeKind, per_leg: bool, outputs: list[OutputPort], entry: str) -> str:
    """A behavior type's role (``network.types.ROLES``), with what the role needs of the type."""
    if raw in ("", None):
        return ""
    if not isinstance(raw, str) or raw not in ROLES:
        hint = suggest(str(raw), tuple(ROLES))
        raise SchemaError(f"unknown role '{raw}'", entry=f"{entry}.role",
                          fix=hint or f"use one of: {', '.join(ROLES)} (or leave the role out)")
    if kind != NodeKind.BEHAVIOR:
        raise SchemaError("only behavior types play a role", entry=f"{entry}.role", fix="delete the role")
    if raw in PER_LEG_ROLES and not per_leg:
        raise SchemaError(f"the role '{raw}' is one leg's", entry=f"{entry}.role",
                          fix="add per_leg: true, or leave the role out")
    if raw == "step-reflex" and not any(p.name == "freeing" and p.mode == SignalMode.LEVEL for p in outputs):
        raise SchemaError("a step reflex asserts a level output 'freeing' while it raises its leg off a contact",
                          entry=f"{entry}.role",
                          fix="add an output {name: freeing, kinds: [inhibit], mode: level}, or leave the role out")
    return raw


def _type_to_document(t: NodeType) -> dict:
    doc: dict[str, Any] = {"name": t.name, "kind": t.kind.value}
    if t.doc:
        doc["doc"] = t.doc
    if t.layer:
        doc["layer"] = t.layer
    if t.role:
        doc["role"] = t.role
    if t.per_leg:
        doc["per_leg"] = True
    if t.kind == NodeKind.BEHAVIOR:
        doc["accepts"] = [k.value for k in t.accepts]
    if t.outputs:
        doc["outputs"] = [{"name": p.name, "kinds": [k.value for k in p.kinds], "mode": p.mode.value,
                           **({"doc": p.doc} if p.doc else {})} for p in t.outputs]
    for key in ("senses", "commands"):
        if getattr(t, key):
            doc[key] = list(getattr(t, key))
    if t.parameters:
        doc["parameters"] = []
        for p in t.parameters:
            entry: dict[str, Any] = {"name": p.name, "default": p.default}
            if p.unit:
                entry["unit"] = p.unit
            if math.isfinite(p.minimum):
                entry["min"] = p.minimum
            if math.isfinite(p.maximum):
                entry["max"] = p.maximum
            if p.doc:
                entry["doc"] = p.doc
            if p.plant:
                entry["plant"] = p.plant
            doc["parameters"].append(entry)
    if t.machine is not None:
        doc["machine"] = t.machine
    return doc


# --- the whole document ----------------------------------------------------------------
def network_from_document(doc: Any) -> Network:
    """Build and validate a network from a parsed document; raise a ``NetworkError`` if wrong."""
    doc, name = _top_level(doc)
    frames = _robot(doc)
    _sizes(doc)
    types, declared = _types(doc)
    nodes = _nodes(doc)
    links = _links(doc)
    variant = _text(doc.get("variant"), "variant", "variant", required=False)
    description = doc.get("description", "")
    network = Network(name, Robot(frames), types, nodes, links,
                      description=str(description or ""), declared_types=tuple(declared),
                      variant=variant, timing=_parse_timing(doc.get("timing"), links),
                      properties=parse_properties(doc.get("properties")),
                      plant=parse_plant_section(doc.get("plant")))
    return validate(network)


def _top_level(doc: Any) -> tuple[Mapping, str]:
    """The document's top level checked (keys, version, the two required lists), and its name."""
    if doc is None:
        raise SchemaError("the file is empty", fix="start from the example in docs/file-format.md")
    doc = _mapping(doc, "top level", "the network document")
    _keys(doc, TOP_KEYS, "top level")
    version = doc.get("gaitnet", FORMAT_VERSION)
    if version != FORMAT_VERSION:
        raise SchemaError(f"format version {version!r} is not supported", entry="gaitnet",
                          fix=f"write 'gaitnet: {FORMAT_VERSION}'")
    name = _text(doc.get("name", "network"), "name", "name")
    if "behaviors" not in doc:
        raise SchemaError("missing the 'behaviors:' list", entry="top level",
                          fix="add 'behaviors:' with one entry per behavior process")
    if "links" not in doc:
        raise SchemaError("missing the 'links:' list", entry="top level",
                          fix="add 'links:' (it may be an empty list: 'links: []')")

    return doc, name


def _robot(doc: Mapping) -> dict[str, tuple[int, ...]]:
    """The robot's frames: each a list of leg indices, every leg in exactly one frame."""
    robot_doc = _mapping(doc.get("robot", {}) or {}, "robot", "the robot")
    _keys(robot_doc, ("frames",), "robot")
    frames: dict[str, tuple[int, ...]] = {}
    seen_legs: dict[int, str] = {}
    for frame, legs in _mapping(robot_doc.get("frames", {}) or {}, "robot.frames", "frames").items():
        entry = f"robot.frames.{frame}"
        _identifier(frame, entry, "frame name")
        leg_list = []
        for leg in _list(legs, entry):
            if isinstance(leg, bool) or not isinstance(leg, int) or leg < 0 or leg > 10_000:
                raise SchemaError(f"leg index must be a whole number 0..10000, found {leg!r}",
                                  entry=entry, fix="list the frame's legs as numbers, e.g. [0, 1, 2, 3]")
            if leg in seen_legs:
                raise SchemaError(f"leg {leg} is listed in frames '{seen_legs[leg]}' and '{frame}'",
                                  entry=entry, fix="put each leg in exactly one frame")
            seen_legs[leg] = frame
            leg_list.append(leg)
        frames[frame] = tuple(leg_list)
    if len(seen_legs) > MAX_LEGS:
        raise SchemaError(f"the robot has {len(seen_legs)} legs; gaitnet models at most {MAX_LEGS}",
                          entry="robot.frames", fix=f"model at most {MAX_LEGS} legs (Dante II has 8)")
    return frames


def _sizes(doc: Mapping) -> None:
    """A network file is bounded: so many types, links and nodes at most."""
    for key, most in (("types", MAX_TYPES), ("links", MAX_LINKS)):
        if isinstance(doc.get(key), list) and len(doc[key]) > most:
            raise SchemaError(f"{len(doc[key])} entries, more than the {most} a network file may have",
                              entry=key, fix="split the network, or check that the file is the right one")
    count = sum(len(doc[k]) for k in NODE_SECTIONS if isinstance(doc.get(k), list))
    if count > MAX_NODES:
        raise SchemaError(f"{count} nodes, more than the {MAX_NODES} a network file may have", entry="top level",
                          fix="split the network, or check that the file is the right one")



def _types(doc: Mapping) -> tuple[dict, list[str]]:
    """The built-in types with the file's own declared types added (none twice)."""
    types = dict(BUILTIN_TYPES)
    declared = []
    for i, raw in enumerate(_list(doc.get("types", []) or [], "types")):
        t = _parse_type(raw, f"types[{i}]")
        if t.name in types:
            raise SchemaError(f"type '{t.name}' is declared twice", entry=f"types[{i}]",
                              fix="keep one declaration")
        types[t.name] = t
        declared.append(t.name)

    return types, declared


def _nodes(doc: Mapping) -> list[Node]:
    """Every node of every section, in the file's order, each name used once."""
    nodes: list[Node] = []
    names: dict[str, str] = {}
    for section, kind in NODE_SECTIONS.items():
        for i, raw in enumerate(_list(doc.get(section, []) or [], section)):
            entry = f"{section}[{i}]"
            raw = _mapping(raw, entry, "a node")
            _keys(raw, NODE_KEYS, entry)
            node_name = _text(raw.get("name"), entry, "name")
            entry = f"{entry} ({node_name})"
            default_type = "supervisor" if kind == NodeKind.SUPERVISOR else None
            type_name = _text(raw.get("type", default_type), entry, "type")
            if node_name in names:
                raise SchemaError(f"the name '{node_name}' is already used by {names[node_name]}",
                                  entry=entry, fix="give every node its own name")
            names[node_name] = entry
            leg = raw.get("leg")
            if leg is not None and (isinstance(leg, bool) or not isinstance(leg, int)):
                raise SchemaError(f"'leg' must be a whole number, found {_shape(leg)}", entry=entry,
                                  fix="write the leg index, e.g. leg: 3")
            params_raw = _mapping(raw.get("params", {}) or {}, f"{entry}.params", "parameters")
            params = {}
            for key, value in params_raw.items():
                params[_text(key, f"{entry}.params", "parameter name")] = _number(
                    value, f"{entry}.params", str(key))
            nodes.append(Node(node_name, kind, type_name, leg, params))

    return nodes


def _links(doc: Mapping) -> list[Link]:
    """The links as the file lists them (resolved and checked by ``validate``)."""
    links = []
    for i, raw in enumerate(_list(doc["links"] or [], "links")):
        entry = f"links[{i}]"
        raw = _mapping(raw, entry, "a link")
        _keys(raw, LINK_KEYS, entry)
        source = _text(raw.get("from"), entry, "from")
        target = _text(raw.get("to"), entry, "to")
        kind = _enum(_text(raw.get("kind"), entry, "kind"), LinkKind, entry, "link kind")
        port = _text(raw.get("signal"), entry, "signal", required=False)
        links.append(Link(source, target, kind, port))

    return links


def _parse_timing(raw: Any, links: list[Link]) -> dict:
    """The ``timing:`` section: a default link latency and per-link windows (docs/file-format.md).

    Windows are checked here (lo <= hi, not negative, readable) and every entry must name a
    signal link of the file, so a typo is reported instead of silently ignored.
    """
    if raw is None:
        return {}
    from .timing import parse_window
    raw = _mapping(raw, "timing", "the timing section")
    _keys(raw, TIMING_KEYS, "timing")
    out: dict[str, Any] = {}
    if raw.get("latency") is not None:
        parse_window(raw["latency"], "timing.latency")
        out["latency"] = raw["latency"] if not isinstance(raw["latency"], tuple) else list(raw["latency"])
    entries = []
    signal_links = [l for l in links if l.kind.is_signal]
    for i, item in enumerate(_list(raw.get("links", []) or [], "timing.links")):
        entry = f"timing.links[{i}]"
        item = _mapping(item, entry, "a link's timing")
        _keys(item, TIMING_LINK_KEYS, entry)
        source, target = _text(item.get("from"), entry, "from"), _text(item.get("to"), entry, "to")
        port = _text(item.get("signal"), entry, "signal", required=False)
        if "latency" not in item:
            raise SchemaError("a link's timing needs its latency", entry=entry,
                              fix="add latency: [LO, HI] in seconds, e.g. [0.001, 0.01]")
        parse_window(item["latency"], f"{entry}.latency")
        found = [l for l in signal_links if l.source == source and l.target == target
                 and (port is None or l.port in (None, port))]
        if not found:
            raise SchemaError(f"no signal link {source} -> {target}" + (f" ({port})" if port else ""),
                              entry=entry, fix="name a link listed under links: (from, to and its signal)")
        if len(found) > 1:
            raise SchemaError(f"{source} -> {target} carries several signals", entry=entry,
                              fix=f"add signal: one of {', '.join(str(l.port) for l in found)}")
        clean = {"from": source, "to": target, "latency": item["latency"]}
        if port is not None:
            clean["signal"] = port
        entries.append(clean)
    if entries:
        out["links"] = entries
    return out


def network_to_document(network: Network) -> dict:
    """The document of a network, in declaration order, ready to print as YAML or JSON."""
    doc: dict[str, Any] = {"gaitnet": FORMAT_VERSION, "name": network.name}
    if network.description:
        doc["description"] = network.description
    if network.variant:
        doc["variant"] = network.variant
    doc["robot"] = {"frames": {f: list(legs) for f, legs in network.robot.frames.items()}}
    if network.declared_types:
        doc["types"] = [_type_to_document(network.types[n]) for n in network.declared_types]
    for section, kind in NODE_SECTIONS.items():
        entries = []
        for node in network.nodes(kind):
            entry: dict[str, Any] = {"name": node.name, "type": node.type}
            if node.leg is not None:
                entry["leg"] = node.leg
            if node.params:
                entry["params"] = dict(node.params)
            entries.append(entry)
        if entries or section == "behaviors":
            doc[section] = entries
    doc["links"] = []
    for link in network.links():
        entry = {"from": link.source, "to": link.target, "kind": link.kind.value}
        if link.port:
            entry["signal"] = link.port
        doc["links"].append(entry)
    if network.plant:
        doc["plant"] = dict(network.plant)
    if network.timing:
        doc["timing"] = network.timing
    if network.properties:
        doc["properties"] = [spec.to_document() for spec in network.properties]
    return doc


def canonical(network: Network) -> dict:
    """An order-independent document of the network: what its fingerprint hashes."""
    doc = network_to_document(network)
    for key in ("behaviors", "sensors", "actuators", "supervisors"):
        doc[key] = sorted(doc.get(key, []), key=lambda e: e["name"])
    doc["links"] = sorted(doc["links"], key=lambda e: (e["from"], e["to"], e["kind"], e.get("signal", "")))
    doc["types"] = sorted(doc.get("types", []), key=lambda e: e["name"])
    doc.pop("description", None)
    return doc


def fingerprint(network: Network) -> str:
    """SHA-256 of the canonical document: names a network in traces, reports and caches."""
    text = json.dumps(canonical(network), sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode("utf-8")).hexdigest()
