"""Tick windows are exact: computed on the decimals written, never on binary float products, and
the windows the docs state are the ones the compiler makes."""

from __future__ import annotations

import math
import re
from fractions import Fraction
from pathlib import Path

from hypothesis import given, settings, strategies as st

from gaitnet.network.dante2 import dante2
from gaitnet.network.numbers import whole_ticks
from gaitnet.plant import AbstractFramewalker, FramewalkerParameters
from gaitnet.semantics.compile import CompileOptions, compile_network
from gaitnet.semantics.timing import jittered

ROOT = Path(__file__).resolve().parents[2]
decimals = st.builds(lambda whole, frac, digits: f"{whole}.{str(frac).zfill(digits)}",
                     st.integers(0, 500), st.integers(0, 9999), st.integers(1, 4))
jitters = st.builds(lambda n: f"0.{n:03d}", st.integers(0, 999))


def _reference(nominal: int, seconds: Fraction, jitter: Fraction, tps: int) -> tuple[int, int]:
    if jitter == 0:
        return nominal, nominal
    lo = max(1, math.floor(seconds * (1 - jitter) * tps))
    hi = math.ceil(seconds * (1 + jitter) * tps)
    return min(lo, nominal), max(hi, nominal)


@settings(max_examples=400, deadline=None)
@given(decimals, jitters, st.sampled_from([1, 7, 60, 120, 150, 600, 1000, 44100]), st.integers(1, 10 ** 6))
def test_windows_agree_with_fraction_arithmetic(seconds_text, jitter_text, tps, nominal):
    exact_seconds, exact_jitter = Fraction(seconds_text), Fraction(jitter_text)
    want = _reference(nominal, exact_seconds, exact_jitter, tps)
    # the float a file or option holds reads back as the decimal it was written as
    assert jittered(nominal, float(seconds_text), float(jitter_text), tps) == want
    assert jittered(nominal, exact_seconds, exact_jitter, tps) == want
    assert whole_ticks(float(seconds_text), tps) == round(exact_seconds * tps)


def test_a_quotient_of_decimals_is_exact():
    """0.15 / 0.1 is 1.5 s, so a raise at ±10 % is [810, 990] (a float quotient gives 809)."""
    net = dante2()
    plant = AbstractFramewalker(net, FramewalkerParameters())
    assert plant.timings()["raise"] == Fraction(3, 2)
    ts = compile_network(net, plant, CompileOptions(jitter=0.1))
    assert ts.commands[ts.command_index["leg[0]: raise"]].window == (810, 990)


def test_the_docs_windows_are_the_compiled_ones():
    """Every 'nominal ±10 %: … → `[lo, hi]`' row of docs/timed.md is what Dante II compiles to."""
    page = (ROOT / "docs" / "timed.md").read_text(encoding="utf-8")
    rows = re.findall(r"^\| ([^|]+?) \| nominal ±10 %: [^`|]*`\[(\d+), (\d+)\]`", page, re.M)
    assert len(rows) == 3, rows
    ts = compile_network(dante2(), AbstractFramewalker(dante2(), FramewalkerParameters()), CompileOptions(jitter=0.1))
    command_of = {"leg raise / lower": "leg[0]: raise", "drive / turn unit": "drive: advance inner",
                  "posture correction": "posture: correct roll"}
    for motion, lo, hi in rows:
        window = ts.commands[ts.command_index[command_of[motion]]].window
        assert window == (int(lo), int(hi)), (motion, window)
