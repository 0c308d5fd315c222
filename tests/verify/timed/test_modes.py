"""verify.timed.modes: the timed core's searches, numbered once for Python and the generated C."""

from __future__ import annotations

import re
from pathlib import Path

from gaitnet.verify.timed import modes
from gaitnet.verify.timed.modes import Mode, c_definitions

CORE = Path(modes.__file__).with_name("core.c")


def test_every_mode_is_defined_for_the_c_and_described_for_the_report():
    defined = dict(re.findall(r"#define (MODE_\w+) (\d+)", c_definitions()))
    assert defined == {m.c_name: str(int(m)) for m in Mode}
    assert len({int(m) for m in Mode}) == len(Mode)
    assert all(m.description for m in Mode)


def test_the_core_names_only_modes_python_defines_and_no_mode_by_number():
    """core.c reads the modes by name: a number there would drift from the Python side."""
    source = CORE.read_text()
    used = set(re.findall(r"\bMODE_\w+", source))
    assert used and used <= {m.c_name for m in Mode}
    assert not re.search(r"\bmode\s*[=!]=\s*\d", source)
