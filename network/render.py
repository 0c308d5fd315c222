"""Wiring diagrams in the paper's notation, drawn by Graphviz.

An exhibit link ends in an open circle (``arrowhead=odot``) and an inhibit link
in a filled black circle (``arrowhead=dot``), as in the paper's Figures 3 and 5;
a level signal is a solid line, a pulse a dashed one. Behaviors are grouped by
layer (stand, step, walk, posture, or a file's own layers), the layers ranked
in the order the file first uses them, and, inside a layer, by frame. The
whole-network view shows behaviors and the supervisor, whose enable and halt
links are not drawn one by one (on a big network they would be most of the
picture): each behavior a supervisor holds enabled carries a ``+`` after its
name, each one it may halt a ``-``, and the supervisor's label says how many.
``io=True`` adds sensors and actuators. A focused view shows one node with its
neighbours, every link drawn and labelled with its signal.

Nothing a network file says reaches DOT unquoted: nodes and clusters get
generated identifiers (``n0``, ``cluster_1``), and every name, layer, label and
tooltip goes through ``graphviz.escape``, the package's own quoting, so a name
like ``<...>`` is text, not an HTML label, and a trailing backslash cannot end
a string early.

Without a Graphviz binary the DOT text is still produced, so nobody is left
without a diagram: ``render`` writes the ``.dot`` file and returns a hint on how
to install Graphviz.
"""

from __future__ import annotations

from typing import Mapping
import shutil
from pathlib import Path

import graphviz

from .atomic import write_atomic
from .errors import ValidationError
from .graph import Network
from .safe_text import suggest
from .kinds import LinkKind, NodeKind, SignalMode

LAYER_COLOURS = {"stand": "#dbe9f6", "step": "#dcefd9", "walk": "#f6ead2", "posture": "#e7e0f3"}
FALLBACK_COLOURS = ("#f3dede", "#dff3f1", "#eeeeee", "#f6f2cc")
ARROWHEADS = {LinkKind.EXHIBIT: "odot", LinkKind.INHIBIT: "dot",
              LinkKind.SENSES: "vee", LinkKind.COMMANDS: "normal"}
INSTALL_HINT = ("Graphviz's 'dot' program was not found, so only the DOT text was written. "
                "Install Graphviz (Debian/Ubuntu: sudo apt-get install graphviz; macOS: "
                "brew install graphviz) and run the command again for SVG or PNG.")
FORMATS = ("svg", "png", "dot")


def has_graphviz() -> bool:
    return shutil.which("dot") is not None


def _layers(network: Network, names: list[str]) -> list[str]:
    order: list[str] = []
    for name in names:
        node = network.node(name)
        if node.kind == NodeKind.BEHAVIOR:
            layer = network.layer_of(name) or "behaviors"
            if layer not in order:
                order.append(layer)
    return order


def _colour(layer: str, index: int) -> str:
    return LAYER_COLOURS.get(layer, FALLBACK_COLOURS[index % len(FALLBACK_COLOURS)])


def diagram(network: Network, focus: str | None = None, io: bool = False,
            marks: Mapping[tuple, tuple[str, str]] | None = None, hints: bool = True) -> graphviz.Digraph:
    """The wiring diagram as a ``graphviz.Digraph`` (whole network, or ``focus`` and neighbours).

    ``marks``: a colour and a label for some links (by ``Link.key``), drawn over the usual ones,
    e.g. each link's timing margin. ``hints``: the invisible edges that order layers and put frames
    side by side (``render`` drops them if Graphviz cannot rank a graph with them)."""
    if focus is not None and focus not in network:
        hint = suggest(focus, [n.name for n in network.nodes()])
        raise ValidationError(f"no node named '{focus}' to focus on", entry="--focus",
                              fix=hint or "give the name of a behavior, e.g. free_foot[0]")
    if focus is not None:
        shown = network.neighbours(focus)
    else:
        shown = [n.name for n in network.nodes()
                 if io or n.kind in (NodeKind.BEHAVIOR, NodeKind.SUPERVISOR)]
    shown_set = frozenset(shown)
    ids = {name: f"n{k}" for k, name in enumerate(n.name for n in network.nodes())}
    text = graphviz.escape
    title = network.name + (f" ({network.variant})" if network.variant else "")
    if focus:
        title += f": {focus} and its neighbours"
    dot = graphviz.Digraph(
        name="network",
        graph_attr={"label": text(title), "labelloc": "t", "fontname": "Helvetica", "fontsize": "16",
                    "rankdir": "LR", "nodesep": "0.25", "ranksep": "0.7",
                    "compound": "true"},
        node_attr={"fontname": "Helvetica", "fontsize": "11", "shape": "box", "style": "rounded,filled",
                   "fillcolor": "white", "margin": "0.08,0.04"},
        edge_attr={"fontname": "Helvetica", "fontsize": "9", "arrowsize": "0.8", "penwidth": "1.1"},
    )

    bundled = focus is None                 # supervisor links as marks on the nodes they reach
    _behavior_layers(dot, network, shown, ids, focus, _supervised(network) if bundled else {}, hints)
    _links(dot, network, shown_set, ids, focus, marks or {}, bundled)
    if hints:
        _rank_layers(dot, network, shown, ids)
    return dot


def _supervised(network: Network) -> dict[str, str]:
    """Each node a supervisor reaches, with its mark: '+' enabled, '-' may be halted, '±' both."""
    marks: dict[str, set] = {}
    for link in network.links():
        if network.node(link.source).kind == NodeKind.SUPERVISOR and link.kind.is_signal:
            marks.setdefault(link.target, set()).add("+" if link.kind == LinkKind.EXHIBIT else "-")
    return {name: "±" if len(m) == 2 else next(iter(m)) for name, m in marks.items()}


def _rank_layers(dot: graphviz.Digraph, network: Network, shown: list[str], ids: dict[str, str]) -> None:
    """Layers left to right in the order the file first uses them (the lowest, level 0, first): an
    invisible edge from each layer's first behavior to the next layer's keeps them in that order."""
    firsts = []
    for layer in _layers(network, shown):
        first = next(n for n in shown if network.node(n).kind == NodeKind.BEHAVIOR
                     and (network.layer_of(n) or "behaviors") == layer)
        firsts.append(ids[first])
    for a, b in zip(firsts, firsts[1:]):
        dot.edge(a, b, style="invis", weight="10", minlen="2")


def _node_attrs(network: Network, name: str, focus: str | None,
                supervised: Mapping[str, str] | None = None) -> dict[str, str]:
    """How a node is drawn: its kind's shape and colour, its type and leg as the tooltip, and the
    mark of a supervisor's enable or halt link where those are bundled."""
    text = graphviz.escape
    node = network.node(name)
    supervised = supervised or {}
    mark = supervised.get(name, "")
    label = name + (f" {mark}" if mark else "")
    if node.kind == NodeKind.SUPERVISOR and supervised:
        reached = [n for n, l in ((l.target, l) for l in network.links_from(name)) if l.kind.is_signal]
        label += f"\n(+ enables, - halts: {len(set(reached))} behaviors)"
    attrs = {"label": text(label),
             "tooltip": text(f"{node.type}" + (f" (leg {node.leg})" if node.leg is not None else "")
                             + {"+": "; enabled by a supervisor", "-": "; halted by a supervisor",
                                "±": "; enabled and halted by a supervisor", "": ""}[mark])}
    if name == focus:
        attrs.update(penwidth="2.5")
    if node.kind == NodeKind.SENSOR:
        attrs.update(shape="ellipse", style="filled", fillcolor="#fff8e1", fontsize="9")
    elif node.kind == NodeKind.ACTUATOR:
        attrs.update(shape="box3d", style="filled", fillcolor="#eceff1", fontsize="9")
    elif node.kind == NodeKind.SUPERVISOR:
        attrs.update(shape="doubleoctagon", style="filled", fillcolor="#fde0dc")
    return attrs


def _behavior_layers(dot: graphviz.Digraph, network: Network, shown: list[str], ids: dict[str, str],
                     focus: str | None, supervised: Mapping[str, str], hints: bool = True) -> None:
    """Behaviors in one cluster per layer (and per frame inside it); the other nodes outside."""
    text = graphviz.escape
    layers = _layers(network, shown)
    for index, layer in enumerate(layers):
        members = [n for n in shown if network.node(n).kind == NodeKind.BEHAVIOR
                   and (network.layer_of(n) or "behaviors") == layer]
        with dot.subgraph(name=f"cluster_{index}") as cluster:
            cluster.attr(label=text(layer), style="rounded,filled", fillcolor=_colour(layer, index),
                         color="#9e9e9e", fontsize="13")
            by_frame: dict[str | None, list[str]] = {}
            for name in members:
                by_frame.setdefault(network.frame_of(name), []).append(name)
            for f, (frame, names) in enumerate(by_frame.items()):
                if frame is None:
                    for name in names:
                        cluster.node(ids[name], **_node_attrs(network, name, focus, supervised))
                    continue
                with cluster.subgraph(name=f"cluster_{index}_{f}") as sub:
                    sub.attr(label=text(f"{frame} frame"), style="rounded,dashed", color="#757575",
                             fontsize="10")
                    for name in names:
                        sub.node(ids[name], **_node_attrs(network, name, focus, supervised))
            frame_firsts = [names[0] for frame, names in by_frame.items() if frame is not None and hints]
            for a, b in zip(frame_firsts, frame_firsts[1:]):    # frames side by side, not stacked
                cluster.edge(ids[a], ids[b], style="invis", weight="5")
    for name in shown:
        if network.node(name).kind != NodeKind.BEHAVIOR:
            dot.node(ids[name], **_node_attrs(network, name, focus, supervised))


def _links(dot: graphviz.Digraph, network: Network, shown_set: frozenset[str], ids: dict[str, str],
           focus: str | None, marks: Mapping[tuple, tuple[str, str]], bundled: bool = False) -> None:
    """Every link between shown nodes, in the paper's notation (open circle exhibit, filled inhibit;
    solid level, dashed pulse); with ``bundled``, a supervisor's links are marks on their targets."""
    text = graphviz.escape
    for link in network.links():
        if link.source not in shown_set or link.target not in shown_set:
            continue
        if bundled and link.kind.is_signal and network.node(link.source).kind == NodeKind.SUPERVISOR \
                and link.key not in marks:
            continue
        attrs = {"arrowhead": ARROWHEADS[link.kind], "tooltip": text(link.describe())}
        if link.kind.is_signal and _mode(network, link) == SignalMode.PULSE:
            attrs["style"] = "dashed"
        if link.kind == LinkKind.INHIBIT:
            attrs["color"] = "#b71c1c"
        elif link.kind == LinkKind.EXHIBIT:
            attrs["color"] = "#1b5e20"
        else:
            attrs.update(color="#9e9e9e", style="dashed" if link.kind == LinkKind.SENSES else "solid",
                         arrowsize="0.5")
        if focus is not None and link.port:
            attrs["label"] = text(link.port)
        if link.key in marks:
            colour, label = marks[link.key]
            attrs.update(color=colour, fontcolor=colour, penwidth="2.4", label=text(label),
                         tooltip=text(f"{link.describe()}: {label}"))
        dot.edge(ids[link.source], ids[link.target], **attrs)


def _mode(network: Network, link) -> SignalMode:
    port = network.type_of(link.source).output(link.port) if link.port else None
    return port.mode if port is not None else SignalMode.LEVEL


def dot_text(network: Network, focus: str | None = None, io: bool = False) -> str:
    return diagram(network, focus, io).source


def svg_text(network: Network, focus: str | None = None) -> str | None:
    """SVG of the diagram, or None when no Graphviz binary is installed."""
    if not has_graphviz():
        return None
    return diagram(network, focus).pipe(format="svg").decode("utf-8")


def render(network: Network, out: str | Path, format: str | None = None,
           focus: str | None = None, io: bool = False,
           marks: Mapping[tuple, tuple[str, str]] | None = None) -> tuple[Path, str | None]:
    """Write the diagram to ``out``; return the path written and a warning, if any.

    The format comes from ``format`` or the suffix of ``out``. When Graphviz is
    missing, the DOT text is written beside ``out`` (suffix ``.dot``) and the
    warning says how to install Graphviz.
    """
    out = Path(out)
    format = format or (out.suffix.lstrip(".").lower() or "svg")
    if format not in FORMATS:
        raise ValidationError(f"unknown diagram format '{format}'", entry="--format",
                              fix=f"use one of: {', '.join(FORMATS)}")
    graph = diagram(network, focus, io, marks)
    if format == "dot":
        write_atomic(out, graph.source)
        return out, None
    if not has_graphviz():
        dot_path = out.with_suffix(".dot")
        write_atomic(dot_path, graph.source)
        return dot_path, INSTALL_HINT
    try:
        picture = graph.pipe(format=format)
    except graphviz.CalledProcessError:
        # dot's ranking can fail on clusters with ordering constraints ("trouble in init_rank"): draw
        # again without them, and if that fails too, keep the DOT text and say so
        plain = diagram(network, focus, io, marks, hints=False)
        try:
            picture = plain.pipe(format=format)
        except graphviz.CalledProcessError as err:
            dot_path = out.with_suffix(".dot")
            write_atomic(dot_path, plain.source)
            first = (err.stderr or b"").decode("utf-8", "replace").splitlines()[:1]
            return dot_path, (f"Graphviz could not lay this diagram out ({first[0] if first else 'dot failed'}); "
                              f"the DOT text is in {dot_path}")
    write_atomic(out, picture)
    return out, None
