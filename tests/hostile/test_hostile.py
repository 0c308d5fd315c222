"""The hostile corpus: inputs a careless or malicious user gives, and what gaitnet must do.

Every case ends with exit 2 (bad input) or 3 (cut short) and one line naming the
file, the entry and the fix; none prints a traceback, writes outside the places
named, lets a file add DOT statements or control the terminal, or gets an edited
trace replayed as identical. ``networks/`` holds one file per hostile network
(its first line: ``# expect: STATUS words``, ``# expect: warning words`` or
``# expect: render``), ``arguments.txt`` one hostile command line per line, and
the trace cases are made here from real runs (a hypothesis test edits them field
by field).
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import resource
import shlex
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
from hypothesis import given, settings, strategies as st

from conftest import ROOT, need_binary, run_gaitnet, scaled
from gaitnet.network import NodeKind, load_network, printable, slug

HERE = Path(__file__).parent
NETWORKS = sorted((HERE / "networks").iterdir())
ARGUMENTS = [line for line in (HERE / "arguments.txt").read_text().splitlines()
             if line.strip() and not line.startswith("#")]


def expectation(path: Path) -> str:
    return path.read_text(encoding="utf-8").splitlines()[0].removeprefix("# expect: ")


def one_clean_line(result: subprocess.CompletedProcess) -> str:
    assert "Traceback" not in result.stderr and "Traceback" not in result.stdout
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    return lines[0]


# --- hostile network files ----------------------------------------------------------------
@pytest.mark.parametrize("path", [p for p in NETWORKS if expectation(p)[0].isdigit()], ids=lambda p: p.name)
def test_hostile_network_is_refused_in_one_line(path):
    status, words = expectation(path).split(" ", 1)
    result = run_gaitnet("validate", str(path))
    assert result.returncode == int(status), result.stdout + result.stderr
    line = one_clean_line(result)
    assert words in line and str(path) in line and "(fix:" in line
    assert line.isprintable()


@pytest.mark.parametrize("path", [p for p in NETWORKS if p.name.startswith("location_")], ids=lambda p: p.name)
def test_a_location_name_reaches_no_back_end(path, tmp_path):
    """A location that closed a Promela comment ran C inside pan, or defined assert away and forged
    "holds": now no command gets past reading the file."""
    for args in (("check", str(path), "--backend", "spin", "--faults", "0"), ("check", str(path), "--timed"),
                 ("export", str(path), "--format", "promela", "-o", str(tmp_path / "m.pml"))):
        result = run_gaitnet(*args, cwd=tmp_path)
        assert result.returncode == 2, result.stdout + result.stderr
        assert "not a plain identifier" in one_clean_line(result)
    assert not Path("/tmp/gaitnet-owned").exists() and not (tmp_path / "m.pml").exists()


@pytest.mark.parametrize("path", [p for p in NETWORKS if expectation(p).startswith("warning")], ids=lambda p: p.name)
def test_suspicious_machine_is_a_warning_and_strict_makes_it_an_error(path):
    words = expectation(path).removeprefix("warning ")
    loose = run_gaitnet("validate", str(path))
    assert loose.returncode == 0 and "warning" in loose.stderr and words in loose.stderr
    strict = run_gaitnet("validate", "--strict", str(path))
    assert strict.returncode == 2 and words in strict.stderr and "Traceback" not in strict.stderr
    data = json.loads(run_gaitnet("validate", "--json", str(path)).stdout)
    assert any(words in w for w in data["warnings"])


@pytest.mark.parametrize("path", [p for p in NETWORKS if expectation(p) == "render"], ids=lambda p: p.name)
def test_hostile_names_draw_as_text_and_write_only_where_asked(path, tmp_path):
    need_binary("dot", "graphviz")
    network = load_network(path)
    work = tmp_path / "work"
    work.mkdir()
    result = run_gaitnet("render", str(path), cwd=work)
    assert result.returncode == 0, result.stderr
    written = sorted(p.name for p in tmp_path.rglob("*") if p.is_file())
    assert written == [f"{slug(network.name)}.svg"]          # one file, in the working folder, nowhere else
    assert not Path("/tmp/gaitnet-owned").exists()
    svg = ET.parse(work / written[0]).getroot()
    ns = "{http://www.w3.org/2000/svg}"
    nodes = [g for g in svg.iter(f"{ns}g") if g.get("class") == "node"]
    shown = {n.name for n in network.nodes() if n.kind in (NodeKind.BEHAVIOR, NodeKind.SUPERVISOR)}
    assert len(nodes) == len(shown)                                  # no node was added
    assert not list(svg.iter(f"{ns}image"))                          # and no file embedded
    drawn = {"".join(t.text or "" for t in g.iter(f"{ns}text")) for g in nodes}
    # a supervisor's enable/halt links are marks: ' +' (' -', ' ±') after a name, a legend under the supervisor's
    names = {re.sub(r" [+\-±]$", "", re.sub(r"\(\+ enables, - halts: \d+ behaviors\)$", "", text)) for text in drawn}
    assert names == shown


def test_special_files_are_refused_not_read(tmp_path):
    fifo = tmp_path / "pipe.yaml"
    os.mkfifo(fifo)
    for args in (("validate", str(fifo)), ("replay", str(fifo)), ("simulate", "--faults-file", str(fifo))):
        result = run_gaitnet(*args, cwd=tmp_path)          # a FIFO would block a reader for ever
        assert result.returncode == 2 and "not a regular file" in one_clean_line(result)


# --- hostile arguments ----------------------------------------------------------------------
@pytest.mark.parametrize("line", ARGUMENTS, ids=lambda l: l.split("|")[2].strip()[:40])
def test_hostile_argument_exits_with_one_line(line, tmp_path):
    status, words, args = (part.strip() for part in line.split("|", 2))
    result = run_gaitnet(*shlex.split(args), cwd=tmp_path)
    assert result.returncode == int(status), result.stdout + result.stderr
    message = one_clean_line(result)
    assert words in message and "fix" in message
    assert not any(tmp_path.iterdir())                     # a refused command writes nothing


def test_a_memory_limit_holds_within_ten_percent():
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    result = subprocess.run([sys.executable, "-m", "gaitnet", "check", "--faults", "16", "--no-reduce",
                             "--fault-kinds", "slip,bump,crumble,tilt,pitch,sink", "--property", "no-deadlock",
                             "--max-memory", "250", "--json"],
                            cwd=ROOT, capture_output=True, text=True, timeout=scaled(600))
    peak_mb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
    assert result.returncode == 3, result.stderr
    info = json.loads(result.stdout)
    assert not info["complete"] and "memory limit (250 MB)" in info["stopped"]
    assert before / 1024 > 275 or peak_mb <= 275


def test_broken_pipe_is_quiet():
    process = subprocess.Popen([sys.executable, "-m", "gaitnet", "check", "--list-names"], cwd=ROOT,
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    process.stdout.readline()
    process.stdout.close()                                   # as `| head -1` does
    err = process.stderr.read().decode()
    assert process.wait(timeout=scaled(60)) in (0, 3)
    assert "Broken pipe" not in err and "Traceback" not in err


def test_an_unexpected_exception_is_exit_4_not_1(capsys):
    import argparse
    from gaitnet.cli import _failure
    args = argparse.Namespace(command="check")
    assert _failure(args, ZeroDivisionError("x")) == 4
    assert _failure(args, MemoryError()) == 3
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 2 and "internal error" in err[0] and "report it" in err[0] and "memory" in err[1]


def test_printable_shows_control_characters():
    assert printable("a\nb\x1b[2J\u202ec\t") == "a\\nb\\x1b[2J\\u202ec\\t"
    assert printable("free_foot[3] ✓") == "free_foot[3] ✓"
    assert slug("../../x") == "x" and slug("/abs/path") == "abs-path" and slug("..") == "network"
    assert "/" not in slug("a/" * 100) and len(slug("a" * 500)) <= 64


# --- tampered traces ------------------------------------------------------------------------
@pytest.fixture(scope="module")
def traces(tmp_path_factory) -> dict[str, Path]:
    """A simulated run with a fault and a checker counterexample (a path trace with a claim)."""
    folder = tmp_path_factory.mktemp("traces")
    sim, cex = folder / "sim.jsonl", folder / "cex.jsonl"
    assert run_gaitnet("simulate", "--seconds", "40", "--fault", "slip@5:20", "-o", str(sim)).returncode == 0
    result = run_gaitnet("check", "--faults", "0", "--invariant", "not exhibits.move_frame",
                         "--counterexample", str(cex))
    assert result.returncode == 1, result.stderr
    return {"sim": sim, "cex": cex}


def _rehash(lines: list[str]) -> list[str]:
    """What a careful forger does after an edit: recompute the content hash."""
    end = json.loads(lines[-1])
    end["end"]["trace_sha256"] = hashlib.sha256("".join(l + "\n" for l in lines[:-1]).encode()).hexdigest()
    return lines[:-1] + [json.dumps(end, sort_keys=True, separators=(",", ":"))]


def _replays(text: str) -> bool:
    """Whether gaitnet replay (in this process) reports the text as an identical, confirmed run."""
    from gaitnet.simulate_commands import run_replay
    import argparse
    import contextlib
    import io
    import tempfile
    with tempfile.NamedTemporaryFile("w", suffix=".jsonl", delete=False) as handle:
        handle.write(text)
    try:
        out = io.StringIO()
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(io.StringIO()):
            try:
                status = run_replay(argparse.Namespace(trace=handle.name, json=False))
            except Exception:       # a SemanticsError: not a readable trace (exit 2)
                return False
        return status == 0
    finally:
        os.unlink(handle.name)


def test_the_untouched_traces_replay(traces):
    for path in traces.values():
        assert _replays(path.read_text())


NAMED_EDITS = {
    "note": lambda h, e: h.__setitem__("note", "counterexample to nothing: the design is safe"),
    "added field": lambda h, e: h.__setitem__("certified", "safe by the lab"),
    "version": lambda h, e: h.__setitem__("gaitnet", "9.9.9"),
    "limits": lambda h, e: h["limits"].__setitem__("events", 3),
    "until 10^15": lambda h, e: h["limits"].__setitem__("until", 10**15),
    "ticks per second 0": lambda h, e: h["options"].__setitem__("ticks_per_second", 0),
    "until as text": lambda h, e: h["limits"].__setitem__("until", "soon"),
    "fault time nan": lambda h, e: h["faults"] and h["faults"][0].__setitem__("time", "nan"),
    "process": lambda h, e: e.__setitem__("process", "FORGED"),
    "reason": lambda h, e: None,
}


@pytest.mark.parametrize("name", list(NAMED_EDITS))
@pytest.mark.parametrize("which", ["sim", "cex"])
def test_named_edits_never_replay_as_identical(traces, name, which):
    lines = traces[which].read_text().splitlines()
    head, event = json.loads(lines[0]), json.loads(lines[2])
    NAMED_EDITS[name](head, event)
    if name == "reason":
        end = json.loads(lines[-1])
        end["end"]["reason"] = "all properties hold"
        lines[-1] = json.dumps(end, sort_keys=True, separators=(",", ":"))
    lines[0] = json.dumps(head, sort_keys=True, separators=(",", ":"))
    lines[2] = json.dumps(event, sort_keys=True, separators=(",", ":"))
    for version in (lines, _rehash(lines)):
        text = "\n".join(version) + "\n"
        if text != traces[which].read_text():
            assert not _replays(text), name


def test_a_claim_edited_consistently_is_caught_by_confirming_it(traces):
    lines = traces["cex"].read_text().splitlines()
    head = json.loads(lines[0])
    head["claim"] = {"violates": "leg-exclusion", "found_by": "check"}
    head["note"] = "counterexample to leg-exclusion"
    lines[0] = json.dumps(head, sort_keys=True, separators=(",", ":"))
    result_text = "\n".join(_rehash(lines)) + "\n"
    assert not _replays(result_text)


def _paths(value, prefix=()):
    """Every (path, leaf) in a parsed JSON line."""
    if isinstance(value, dict):
        for k, v in value.items():
            yield from _paths(v, prefix + (k,))
    elif isinstance(value, list):
        for k, v in enumerate(value):
            yield from _paths(v, prefix + (k,))
    else:
        yield prefix, value


EDITS = ("bump", "flip", "text", "drop", "float", "duplicate", "space", "add")


@settings(max_examples=60)
@given(data=st.data())
def test_any_field_edit_is_never_identical(traces, data):
    which = data.draw(st.sampled_from(["sim", "cex"]))
    original = traces[which].read_text()
    lines = original.splitlines()
    k = data.draw(st.integers(0, len(lines) - 1))
    parsed = json.loads(lines[k])
    leaves = list(_paths(parsed))
    path, leaf = data.draw(st.sampled_from(leaves)) if leaves else ((), None)
    edit = data.draw(st.sampled_from(EDITS))
    if edit in ("duplicate", "space", "add") or not path:
        raw = lines[k]
        lines[k] = {"duplicate": raw[:-1] + ',"n":0}', "space": raw.replace(":", ": ", 1),
                    "add": raw[:-1] + ',"zz":1}'}.get(edit, raw[:-1] + ',"zz":1}')
    else:
        holder = parsed
        for part in path[:-1]:
            holder = holder[part]
        last = path[-1]
        if edit == "drop":
            del holder[last]
        elif edit == "float" and isinstance(leaf, int) and not isinstance(leaf, bool):
            holder[last] = float(leaf)
        elif edit == "flip" and isinstance(leaf, bool):
            holder[last] = not leaf
        elif edit == "text":
            holder[last] = f"{leaf}x"
        else:
            holder[last] = (leaf + 1) if isinstance(leaf, (int, float)) and not isinstance(leaf, bool) else 1
        lines[k] = json.dumps(parsed, sort_keys=True, separators=(",", ":"))
    forger = data.draw(st.booleans())
    text = "\n".join(_rehash(lines) if forger and k != len(lines) - 1 else lines) + "\n"
    if text == original:
        return
    assert not _replays(text)
