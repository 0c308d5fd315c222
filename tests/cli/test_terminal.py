"""No user text reaches a terminal or a stored file with its control characters live.

A reason, an expression or a name with a newline could forge an "ok" line, and
an escape code could clear the screen; every command's output goes through one
guard (``gaitnet.terminal``) and stored text is escaped where it is stored.
"""

from __future__ import annotations

import io

from conftest import run_gaitnet
from gaitnet.terminal import GuardedStream
from gaitnet.verify.cosim.regression import remade

HOSTILE = "the fix\nleg-bump ok 1.00\x1b[2J\x07\u202e"


def test_the_guard_escapes_control_characters_and_keeps_the_commands_own_newlines():
    sink = io.StringIO()
    GuardedStream(sink, "\n").write(f"reason: {HOSTILE}\n")
    text = sink.getvalue()
    assert "\x1b" not in text and "\x07" not in text and "\u202e" not in text
    assert text.endswith("\n") and "\\x1b[2J" in text


def test_a_goldens_reason_is_stored_escaped():
    goldens = {"flat": {"speed": 1.0, "record": []}}
    changed = remade(goldens, {"flat": {"speed": 2.0}}, HOSTILE)
    stored = goldens["flat"]["record"][-1]["reason"]
    assert changed == ["flat"] and stored.isprintable() and "\\n" in stored and "\\x1b" in stored


def test_no_command_prints_a_raw_escape_code():
    for args in (("check", "--faults", "0", "--always", f"leg.h[0] == 0 {HOSTILE}"),
                 ("validate", f"/tmp/{HOSTILE}.yaml"),
                 ("check", "--faults", "0", "--property", HOSTILE)):
        result = run_gaitnet(*args)
        for stream in (result.stdout, result.stderr):
            assert "\x1b" not in stream and "\x07" not in stream and "\u202e" not in stream, args
            assert not any(line.startswith("leg-bump ok") for line in stream.splitlines()), args
        assert result.returncode == 2, (args, result.stderr)
