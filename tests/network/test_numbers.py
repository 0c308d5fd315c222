"""Every number from outside is read by one reader: exact, finite, in range, or refused with exit 2.

The reader is tested directly (decimals read as decimals, hostile values
refused), then every surface that reads a number is fed the values a fuzzer or
a forger tries first: every numeric option of every command (found by walking
the parser, so an option added later is covered), every numeric field of a
network file (a property's deadline, a latency window, a parameter, a machine
delay) and the fault schedule. None may end in anything but its layer's error.
"""

from __future__ import annotations

import argparse
import contextlib
import io
from fractions import Fraction
from pathlib import Path

import pytest
import yaml
from hypothesis import given, settings, strategies as st

from conftest import ROOT
from gaitnet.network import numbers
from gaitnet.network.errors import SchemaError

HOSTILE = ["1e400", "-1e400", "nan", "-nan", "inf", "-inf", "Infinity", str(2 ** 63), str(-(2 ** 63)),
           "1e999", "9" * 60, "0x10", "1_000", "", " ", "1e", "--1", "1e-400t", "1e400t", "1e400ms"]
NEVER_IN_RANGE = ["1e400", "-1e400", "nan", "inf", "-inf", str(2 ** 63), "1e999", "9" * 60]
EDGES = ["-0", "0", "+0", "-0.0", "1e-400", "0.0000000001"]
GUIDE = ROOT / "examples" / "guide" / "shuffler.yaml"


def test_decimals_are_read_as_the_decimals_written():
    assert numbers.read("0.1", 0, 1, what="x", entry="e") == Fraction(1, 10)
    assert numbers.read(0.1, 0, 1, what="x", entry="e") == Fraction(1, 10)     # a float, by its decimal form
    assert numbers.read("1.5", 0, 2, what="x", entry="e") * Fraction("1.1") * 600 == 990
    assert numbers.read("-0", 0, 1, what="x", entry="e") == 0


@pytest.mark.parametrize("value", HOSTILE + [float("nan"), float("inf"), 10 ** 400, True, None, [], {}])
def test_a_hostile_value_is_the_layers_error_never_another(value):
    with pytest.raises(SchemaError) as err:
        numbers.read(value, 0, 10 ** 6, what="a time", entry="somewhere", source="robot.yaml", whole=False)
    text = str(err.value)
    assert "robot.yaml" in text and "somewhere" in text and "fix:" in text and text.isprintable()


# --- the command line: every numeric option of every command ------------------------------------
def _numeric_options() -> list[tuple[str, str]]:
    from gaitnet.cli import build_parser
    parser = build_parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    out = []
    for name, command in sub.choices.items():
        for action in command._actions:
            if action.option_strings and action.type is not None and action.type is not str and \
                    callable(action.type) and getattr(action.type, "__name__", "") not in ("Path", "path"):
                out.append((name, max(action.option_strings, key=len)))
    return sorted(set(out))


OPTIONS = _numeric_options()


@pytest.mark.parametrize("field", ["within", "latency", "link latency", "delay", "param", "behavior param"])
def test_each_file_field_the_test_edits_is_read_when_its_value_is_sound(field, tmp_path):
    assert _validate(_with(field, 0.5 if field != "behavior param" else 2), tmp_path) == (0, "")


def test_the_walk_finds_the_numeric_options():
    assert ("check", "--timeout") in OPTIONS and ("simulate", "--seconds") in OPTIONS and len(OPTIONS) > 30


def _parse(words: list[str]) -> int | None:
    from gaitnet.cli import build_parser
    err = io.StringIO()
    try:
        with contextlib.redirect_stderr(err):
            build_parser().parse_args(words)
    except SystemExit as stop:
        assert "Traceback" not in err.getvalue()
        return stop.code
    return None


@settings(max_examples=300)
@given(st.sampled_from(OPTIONS), st.sampled_from(HOSTILE + EDGES))
def test_every_numeric_option_refuses_what_is_out_of_every_range(option, value):
    command, flag = option
    words = [command, f"{flag}={value}"] + (["trace.jsonl"] if command == "replay" else [])
    code = _parse(words)
    if value in NEVER_IN_RANGE:
        assert code == 2, (command, flag, value)
    else:
        assert code in (None, 2), (command, flag, value, code)


# --- network files: every numeric field ---------------------------------------------------------
def _document() -> dict:
    return yaml.safe_load(GUIDE.read_text())


def _with(field: str, value):
    doc = _document()
    if field == "within":
        doc["properties"] = [{"name": "answer", "response": {"when": "loaded[0]", "then": "contact[0]",
                                                              "within": value}}]
    elif field == "latency":
        doc["timing"] = {"latency": value}
    elif field == "link latency":
        doc["timing"] = {"links": [{"from": "pacer", "to": "lift[0]", "signal": "go", "latency": value}]}
    elif field == "delay":
        doc["types"][2]["machine"]["transitions"][0]["delay"] = _number(value)
    elif field == "param":
        doc["types"][2]["parameters"] = [{"name": "pause", "default": _number(value), "min": 0, "max": 10}]
    elif field == "behavior param":
        doc["types"][2]["parameters"] = [{"name": "pause", "default": 1, "min": 0, "max": 10}]
        doc["behaviors"][4]["params"] = {"pause": _number(value)}
    return doc


def _number(value):
    """A hostile text as YAML would hold it as a number, where it can (these fields take numbers)."""
    if not isinstance(value, str):
        return value
    try:
        return int(value) if value.strip().lstrip("+-").isdigit() else float(value)
    except ValueError:
        return value


def _validate(doc: dict, tmp: Path) -> tuple[int, str]:
    """``gaitnet validate`` in this process (it compiles the network as ``check`` does)."""
    from gaitnet.cli import main
    path = tmp / "robot.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main(["validate", str(path)])
    return code, err.getvalue()


FILE_VALUES = st.one_of(st.sampled_from(HOSTILE + EDGES), st.sampled_from([float("nan"), float("inf"),
                        -float("inf"), 2 ** 63, -(2 ** 63), 10 ** 30, -0.0, 1e308, True]))


@settings(max_examples=150)
@given(st.sampled_from(["within", "latency", "link latency", "delay", "param", "behavior param"]), FILE_VALUES)
def test_every_numeric_field_of_a_file_is_read_or_refused_in_one_line(tmp_path_factory, field, value):
    code, err = _validate(_with(field, value), tmp_path_factory.mktemp("numbers"))
    assert code in (0, 2), (field, value, code, err)
    if code == 2:
        lines = err.strip().splitlines()
        assert len(lines) == 1 and "robot.yaml" in lines[0] and "fix:" in lines[0] and lines[0].isprintable()
    shown = value if isinstance(value, str) else repr(value)
    if shown in NEVER_IN_RANGE or shown.strip() in ("", "nan", "-nan") or (isinstance(value, float) and value != value):
        assert code == 2, (field, value)


@settings(max_examples=60)
@given(st.sampled_from(HOSTILE + EDGES))
def test_a_fault_time_is_read_or_refused(value):
    from gaitnet.semantics.errors import ScheduleError
    from gaitnet.semantics.schedule import check_fault
    try:
        fault = check_fault("slip", 1, value, ("slip",), (1,), ("slip",), "--fault")
    except ScheduleError as err:
        assert "\n" not in str(err)
        return
    assert value not in NEVER_IN_RANGE and 0 <= fault.time
