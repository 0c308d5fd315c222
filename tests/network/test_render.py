"""Wiring diagrams drawn by the real Graphviz, checked in the SVG it writes."""

from __future__ import annotations

import os
import re
import sys
import xml.etree.ElementTree as ET
from collections import Counter
from pathlib import Path

import pytest

from conftest import ROOT, need_binary, run_gaitnet, scaled
from gaitnet.network.fileformat import loads
from gaitnet.network import LinkKind, NetworkError, dante2, diagram, render

SVG = "{http://www.w3.org/2000/svg}"


def svg_edges(path: Path) -> Counter:
    """(source, target, head) for every edge Graphviz drew; head is 'open' or 'filled'."""
    root = ET.parse(path).getroot()
    names = svg_labels(root)
    drawn = Counter()
    for group in root.iter(f"{SVG}g"):
        if group.get("class") != "edge":
            continue
        source, target = group.find(f"{SVG}title").text.split("->")
        if not list(group.iter(f"{SVG}path")):
            continue                                    # an invisible ordering edge
        heads = [e.get("fill") for e in group.iter(f"{SVG}ellipse")]
        head = "none" if not heads else ("open" if heads[-1] == "none" else "filled")
        drawn[(names[source], names[target], head)] += 1
    return drawn


def svg_labels(root, marks: bool = False) -> dict[str, str]:
    """Node identifier (generated: n0, n1, ...) to the name drawn in the box (with ``marks``, as drawn:
    a supervisor's '+' or '-' after the name; without, the name alone)."""
    drawn = {g.find(f"{SVG}title").text: "".join(t.text or "" for t in g.iter(f"{SVG}text"))
             for g in root.iter(f"{SVG}g") if g.get("class") == "node"}
    return drawn if marks else {k: re.sub(r" [+\-±]$", "", v) for k, v in drawn.items()}


def svg_nodes(path: Path) -> list[str]:
    return list(svg_labels(ET.parse(path).getroot()).values())


def test_every_signal_link_is_drawn_with_the_papers_arrowhead(tmp_path):
    need_binary("dot", "graphviz")
    out = tmp_path / "dante2.svg"
    result = run_gaitnet("render", "-o", str(out))
    assert result.returncode == 0, result.stderr
    net = dante2()
    behaviors = [n.name for n in net.behaviors()]
    assert sum(1 for n in svg_nodes(out) if n in behaviors) == 24
    expected = Counter((l.source, l.target, "open" if l.kind == LinkKind.EXHIBIT else "filled")
                       for l in net.links() if l.kind.is_signal and l.source != "operator")
    assert svg_edges(out) == expected
    # the operator's enable links are bundled: a '+' on every behavior it enables, and on no other
    enabled = {l.target for l in net.links() if l.source == "operator"}
    marked = {re.sub(r" \+$", "", v) for v in svg_labels(ET.parse(out).getroot(), marks=True).values()
              if v.endswith(" +")}
    assert marked == enabled


def test_png_and_focused_view(tmp_path):
    need_binary("dot", "graphviz")
    png = tmp_path / "ff.png"
    assert run_gaitnet("render", "--focus", "free_foot[0]", "-o", str(png)).returncode == 0
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    svg = tmp_path / "ff.svg"
    render(dante2(), svg, focus="free_foot[0]")
    names = set(svg_nodes(svg))
    # Figure 3: free foot, what exhibits it, what it inhibits, what it senses and drives
    assert {"free_foot[0]", "raise_legs", "lower_legs", "move_frame", "turn_frame",
            "contact_foot[0]", "load[0]", "strain[0]", "leg[0]"} <= names
    assert "free_foot[1]" not in names
    assert "freeing" in svg.read_text()


def test_io_view_adds_sensors_and_actuators():
    source = diagram(dante2(), io=True).source
    assert '"load[3]"' in source and "winch" in source
    assert '"load[3]"' not in diagram(dante2()).source


def test_clusters_by_layer_and_frame():
    dot = diagram(dante2())
    source = dot.source
    layers = re.findall(r"\tsubgraph cluster_\d+ \{\n\t\t[^\n]*label=(\w+)", source)
    assert layers == ["stand", "step", "walk", "posture"]
    assert source.count("label=\"inner frame\"") == 2 and source.count("label=\"outer frame\"") == 2


def test_unknown_focus_is_bad_input():
    with pytest.raises(NetworkError, match="free_foot"):
        diagram(dante2(), focus="free_fot[0]")
    result = run_gaitnet("render", "--focus", "nobody", "--format", "dot", "-o", "/dev/null")
    assert result.returncode == 2 and "Traceback" not in result.stderr


def test_repr_svg_for_notebooks():
    need_binary("dot", "graphviz")
    bundle = diagram(dante2())._repr_mimebundle_()     # notebooks show the diagram, not the model
    assert bundle["image/svg+xml"].lstrip().startswith(("<?xml", "<svg"))


def test_without_graphviz_the_dot_is_written_with_a_hint(tmp_path):
    env = dict(os.environ, PATH=str(Path(sys.executable).parent))
    if any((Path(p) / "dot").exists() for p in env["PATH"].split(os.pathsep)):
        pytest.skip("dot lives beside python; cannot hide it")
    result = run_gaitnet("render", "-o", str(tmp_path / "d.svg"), env=env)
    assert result.returncode == 0
    assert "apt-get install graphviz" in result.stderr
    assert (tmp_path / "d.dot").read_text().startswith("digraph")


def test_a_45_behavior_diagram_fits_one_screen(tmp_path):
    """The Brooks walker (45 behaviors, 25 of them enabled by the operator) draws within twice a
    1920x1080 screen's area, no side more than twice the other: supervisor links are marks, frames
    sit side by side. The picture is kept in out/test-artifacts for a person to look at, and the
    browser test opens it."""
    need_binary("dot", "graphviz")
    out = tmp_path / "brooks.svg"
    assert run_gaitnet("render", str(ROOT / "examples" / "brooks-walker.yaml"), "-o", str(out)).returncode == 0
    root = ET.parse(out).getroot()
    width, height = (float(root.get(k).rstrip("pt")) * 96 / 72 for k in ("width", "height"))
    assert width * height <= 2 * 1920 * 1080 and max(width, height) <= 2 * min(width, height), (width, height)
    behaviors = {n.name for n in loads((ROOT / "examples" / "brooks-walker.yaml").read_text(), "x").behaviors()}
    assert behaviors <= set(svg_nodes(out))
    edges = svg_edges(out)
    assert not any(source == "operator" for source, _, _ in edges)     # bundled into the '+' marks
    artifacts = ROOT / "out" / "test-artifacts"
    artifacts.mkdir(parents=True, exist_ok=True)
    (artifacts / "brooks-walker.svg").write_bytes(out.read_bytes())


def test_pulse_links_are_dashed_and_level_links_solid(tmp_path):
    net = dante2()
    source = diagram(net).source
    modes = {}
    for link in net.links():
        if link.kind.is_signal and link.source != "operator":
            modes[(link.source, link.port)] = net.type_of(link.source).output(link.port).mode.value
    assert modes[("raise_legs", "go")] == "pulse" and modes[("free_foot[0]", "freeing")] == "level"
    lines = [l for l in source.splitlines() if "->" in l and "invis" not in l and "exhibit" in l or "inhibit" in l]
    checked = 0
    for line in lines:
        port = re.search(r"link ([^ ]+) -(?:exhibit|inhibit)-> [^ ]+ \((\w+)\)", line)
        if port:
            assert ("dashed" in line) == (modes[(port.group(1), port.group(2))] == "pulse"), line
            checked += 1
    assert checked > 40


def test_the_45_behavior_diagram_opens_in_a_real_browser(tmp_path):
    """Looked at the way a person looks at it: chromium loads the SVG and takes a screenshot of it on a
    1920x1080 screen, kept in out/test-artifacts."""
    import subprocess
    browser = need_binary("chromium", "chromium")
    need_binary("dot", "graphviz")
    svg = tmp_path / "brooks.svg"
    assert run_gaitnet("render", str(ROOT / "examples" / "brooks-walker.yaml"), "-o", str(svg)).returncode == 0
    page = tmp_path / "page.html"
    page.write_text(f"<!DOCTYPE html><html><body style='margin:0'><img id='d' src='{svg.name}' "
                    "style='max-width:100vw;max-height:100vh'><script>window.addEventListener('load',function(){"
                    "var i=document.getElementById('d');document.body.setAttribute('data-size',"
                    "i.naturalWidth+'x'+i.naturalHeight);});</script></body></html>")
    flags = [browser, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-sync",
             "--disable-background-networking", "--disable-component-update",
             f"--user-data-dir={tmp_path / 'profile'}", "--virtual-time-budget=5000"]
    dom = subprocess.run(flags + ["--dump-dom", page.as_uri()], capture_output=True, text=True, timeout=scaled(300)).stdout
    size = re.search(r'data-size="(\d+)x(\d+)"', dom)
    assert size and int(size.group(1)) > 0 and int(size.group(2)) > 0, dom[:300]
    shot = tmp_path / "brooks.png"
    subprocess.run(flags + ["--window-size=1920,1080", f"--screenshot={shot}", page.as_uri()],
                   capture_output=True, timeout=scaled(300))
    assert shot.read_bytes()[:4] == b"\x89PNG"
    artifacts = ROOT / "out" / "test-artifacts"
    artifacts.mkdir(parents=True, exist_ok=True)
    (artifacts / "brooks-walker-1920x1080.png").write_bytes(shot.read_bytes())
