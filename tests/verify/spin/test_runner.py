"""verify.spin.runner: a Promela model through spin, cc and pan, and what pan reports."""

from __future__ import annotations

import os
import shutil

import pytest

from gaitnet.verify.spin.runner import run_spin

pytestmark = pytest.mark.skipif(shutil.which("spin") is None and not os.environ.get("CI"),
                                reason="SPIN is not installed (apt-get install spin)")

COUNTER = """
byte n = 0;
active proctype count() {
  do
  :: n < LIMIT -> n++
  :: n == LIMIT -> break
  od;
  assert(n != BAD)
}
"""


def _model(limit: int, bad: int) -> str:
    return f"#define LIMIT {limit}\n#define BAD {bad}\n" + COUNTER


def test_a_safe_model_stores_every_state_and_reports_no_error():
    done = run_spin(_model(5, 99))
    assert done.errors == 0 and not done.assertion_violated and not done.deadlock
    assert done.stored >= 6 and done.transitions >= done.stored - 1 and done.seconds >= done.search_seconds


def test_an_assertion_that_fails_is_an_error_pan_reports():
    done = run_spin(_model(5, 5))
    assert done.errors >= 1 and done.assertion_violated
