"""The report: one folder, one page, every image it names present, the verdict table there."""

from __future__ import annotations

import json
import re

import pytest

from conftest import run_gaitnet, scaled

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def dante_quick_report(tmp_path_factory):
    """One quick report on Dante II for the tests that read it (each run is a minute)."""
    out = tmp_path_factory.mktemp("dante") / "report"
    result = run_gaitnet("report", "-o", str(out), "--quick")
    assert result.returncode == 0, result.stderr
    return out


def test_quick_report_on_dante2(dante_quick_report):
    out = dante_quick_report
    page = (out / "index.html").read_text()
    assert "id='verdicts'" in page and "frame-safety" in page and "gait-order" in page
    images = re.findall(r"src='([^']+)'", page)
    assert "wiring.svg" in images and "simulation.png" in images
    assert any(i.startswith("images/cex-") for i in images)
    for image in images:
        assert (out / image).stat().st_size > 1000, image
        assert not image.startswith(("http:", "https:", "/"))     # self-contained
    summary = json.loads((out / "summary.json").read_text())
    assert summary["simulation"]["steps"] >= 7
    assert summary["verdicts"]["cells"]["frame-safety"][0] == "holds"
    assert summary["fuzzing"]["schedules"] > 100
    deadlocks = {(d["links"], d["faults"]): d["verdict"] for d in summary["deadlocks"]}
    assert deadlocks[("atomic", 3)].startswith("holds") and deadlocks[("atomic", 4)].startswith("fails")
    assert deadlocks[("delayed", 0)].startswith("fails")
    assert "id='deadlocks'" in page and "images/deadlock-atomic.png" in images and "images/deadlock-delayed.png" in images


def test_the_report_on_the_brooks_walker_speaks_of_it_alone(tmp_path):
    """A network that is not Dante II: the page names only nodes the network has, carries the file's
    own properties in its verdict tables, and says why the co-simulation did not run."""
    from conftest import ROOT
    from gaitnet.network import dante2, load_network
    walker = load_network(ROOT / "examples" / "brooks-walker.yaml")
    out = tmp_path / "walker"
    result = run_gaitnet("report", str(ROOT / "examples" / "brooks-walker.yaml"), "-o", str(out), "--quick")
    assert result.returncode == 0, result.stderr
    page = (out / "index.html").read_text()
    text = re.sub(r"<[^>]+>", " ", page)
    own = {n.name for n in walker.nodes()}
    # Dante II's behaviors by name (its posture behaviors are plain words, roll and pitch, that the plant's
    # posture commands also use, so only the compound names are looked for)
    for name in {n.name.split("[")[0] for n in dante2().behaviors() if "_" in n.name} - own:
        assert not re.search(rf"(?<![\w\[]){re.escape(name)}(?![\w\[])", text), name
    summary = json.loads((out / "summary.json").read_text())
    for spec in walker.properties:
        assert spec.name in summary["verdicts"]["cells"] and spec.name in summary["timed_verdicts"]["cells"]
    assert "Dante II's body" in summary["cosim_not_run"] and "paper: 72 s" not in page


def test_the_report_opens_in_a_real_browser(tmp_path, dante_quick_report):
    import shutil
    import subprocess
    from conftest import ROOT, need_binary
    browser = need_binary("chromium", "chromium")
    out = dante_quick_report
    flags = [browser, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
             "--disable-background-networking", "--disable-component-update", "--disable-sync",
             f"--user-data-dir={tmp_path / 'profile'}", "--virtual-time-budget=5000"]
    dom = subprocess.run(flags + ["--dump-dom", (out / "index.html").as_uri()], capture_output=True, text=True,
                         timeout=scaled(120)).stdout
    assert "id=\"verdicts\"" in dom and "frame-safety" in dom
    loaded = re.search(r'data-images="(\d+)/(\d+)"', dom)
    assert loaded and loaded.group(1) == loaded.group(2) and int(loaded.group(2)) >= 4
    shot = tmp_path / "report.png"
    subprocess.run(flags + ["--window-size=1200,2400", f"--screenshot={shot}", (out / "index.html").as_uri()],
                   capture_output=True, timeout=scaled(120))
    assert shot.read_bytes()[:4] == b"\x89PNG"
    artifacts = ROOT / "out" / "test-artifacts"
    artifacts.mkdir(parents=True, exist_ok=True)
    shutil.copy(shot, artifacts / "report.png")      # kept for a person to look at
