"""Models for the timed tests: the built-in network and the hexapod at small timing configurations."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from conftest import scaled

from gaitnet.network import dante2, load_network
from gaitnet.network.document import network_from_document, network_to_document
from gaitnet.plant import AbstractFramewalker, FramewalkerParameters
from gaitnet.semantics.compile import CompileOptions, compile_network
from gaitnet.verify.properties.library import library_property
from gaitnet.verify.timed import ccore

ROOT = Path(__file__).resolve().parents[3]
FAST = {"free_foot": {"lift_height": 0.01, "raise_speed": 0.5}, "contact_foot": {"lower_speed": 0.5},
        "move_frame": {"stroke": 0.05, "speed": 0.2}, "sit_still": {"duration": 0.01}}


def quick(network, params=FAST):
    """The same wiring with motions of a few ticks: small enough for digital clocks."""
    doc = network_to_document(network)
    for entry in doc["behaviors"]:
        extra = params.get(entry["type"])
        if extra:
            entry["params"] = {**entry.get("params", {}), **extra}
    return network_from_document(doc)


def hexapod():
    return load_network(ROOT / "examples" / "hexapod.yaml")


def stalled_hexapod():
    """The hexapod whose prowl never sees anything warm, so it never lets the walk start: its stall is a
    real cycle (time passes, no step completes)."""
    from gaitnet.network import loads
    text = (ROOT / "examples" / "hexapod.yaml").read_text()
    stalled = text.replace("{from: waiting, to: hunting, delay: 2.0, label: something warm ahead}",
                           "{from: waiting, to: waiting, delay: 2.0, label: nothing warm ahead}")
    assert stalled != text
    return loads(stalled, "stalled-hexapod.yaml")


def compiled(network, links="delayed", faults=0, latency=(1, 2), jitter=0.25, stroke_steps=1,
             fault_kinds=("slip", "bump", "crumble")):
    plant = AbstractFramewalker(network, FramewalkerParameters(stroke_steps=stroke_steps))
    options = CompileOptions(links=links, latency=latency[1] / 600, latency_min=latency[0] / 600, jitter=jitter,
                             faults=faults, fault_kinds=fault_kinds, latency_given=True)
    return plant, options, compile_network(network, plant, options)


def dante():
    return dante2()


SAFETY = ("frame-safety", "leg-exclusion", "static-stability", "gait-order")
needs_cc = pytest.mark.skipif(not ccore.available(), reason="no C compiler for the compiled timed core")


def props_of(net, ts, names=SAFETY):
    """The library properties ``names`` on ``ts``."""
    return [library_property(n, net, ts) for n in names]


def gaitnet(*args, cwd=None):
    """``python -m gaitnet ARGS``, its output captured (a limit scaled to the machine's pace)."""
    return subprocess.run([sys.executable, "-m", "gaitnet", *args], capture_output=True, text=True, cwd=cwd,
                          timeout=scaled(900))
