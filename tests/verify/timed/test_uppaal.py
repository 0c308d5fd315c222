"""verify.timed.uppaal: the UPPAAL export prints the same network of automata as the TChecker export."""

from __future__ import annotations

import shutil
import subprocess

from timed_models import gaitnet


def _network_shape_uppaal(doc) -> dict:
    shape: dict = {}
    for template in doc.getElementsByTagName("template"):
        proc = template.getElementsByTagName("name")[0].firstChild.data.removeprefix("P_")
        locations = set()
        for loc in template.getElementsByTagName("location"):
            labels = [lab.getAttribute("kind") for lab in loc.getElementsByTagName("label")]
            locations.add((loc.getElementsByTagName("name")[0].firstChild.data,
                           bool(loc.getElementsByTagName("urgent")), "invariant" in labels))
        shape[proc] = [locations, len(template.getElementsByTagName("transition"))]
    return shape


def test_exports_for_timed_tools(tmp_path):
    from xml.dom import minidom
    tck, model = tmp_path / "m.tck", tmp_path / "m.xml"
    assert gaitnet("export", "--format", "tchecker", "--links", "delayed", "-o", str(tck)).returncode == 0
    assert gaitnet("export", "--format", "uppaal", "--links", "delayed", "-o", str(model)).returncode == 0
    doc = minidom.parse(str(model))
    assert len(doc.getElementsByTagName("transition")) > 50
    queries = (tmp_path / "m.xml.q").read_text()
    assert "A[] not P_mon.bad0" in queries and "A[] not P_mon.dead" in queries and "frame-safety fails" in queries
    # the two exports print one network of automata: the same processes, locations and edges
    assert _network_shape_uppaal(doc) == _network_shape_tchecker(tck.read_text())
    live = tmp_path / "live.tck"
    assert gaitnet("export", "--format", "tchecker", "--property", "walk-liveness", "-o", str(live)).returncode == 0
    assert "labels:nostep" in live.read_text() and "labels:tick" in live.read_text()
    mixed = gaitnet("export", "--format", "uppaal", "--property", "walk-liveness", "-o", str(tmp_path / "x.xml"))
    assert mixed.returncode == 2 and "walk-liveness" in mixed.stderr and "Traceback" not in mixed.stderr
    if shutil.which("tck-syntax"):
        for path in (tck, live):
            done = subprocess.run(["tck-syntax", "-c", str(path)], capture_output=True, text=True)
            assert "Syntax OK" in done.stdout + done.stderr


def _network_shape_tchecker(text: str) -> dict:
    shape: dict = {}
    for line in text.splitlines():
        kind, _, rest = line.partition(":")
        if kind == "location":
            head, _, attrs = rest.partition("{")
            proc, name = head.split(":")
            shape.setdefault(proc, [set(), 0])[0].add((name, "urgent:" in attrs, "invariant:" in attrs))
        elif kind == "edge":
            shape.setdefault(rest.split(":", 1)[0], [set(), 0])[1] += 1
    return shape
