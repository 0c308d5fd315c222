"""Limits are deadlines the work polls: nothing fires into code that did not ask, and children
are stopped by their process id."""

import os
import signal
import sys
import time
from pathlib import Path

import pytest

from gaitnet.verify.runtime import budget, processes
from gaitnet.verify.runtime.budget import STOPPED, CtrlCMarks, Deadline, LimitReached, limit_passed, poll

ROOT = Path(__file__).resolve().parents[3]


def _spin(seconds: float) -> None:
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        pass


def test_a_passed_deadline_raises_only_where_it_is_polled():
    with Deadline(timeout=0.05) as deadline:
        _spin(0.2)                                  # nothing interrupts a loop that does not poll
        assert deadline.passed() is not None and limit_passed() == deadline.passed()
        with pytest.raises(LimitReached, match="time limit"):
            poll()
    assert limit_passed() is None                   # closed: it no longer holds
    poll()


def test_a_limit_is_an_ordinary_exception_not_a_keyboard_interrupt():
    # one that escaped would fail a call, never abort a test runner as KeyboardInterrupt does
    assert not issubclass(LimitReached, KeyboardInterrupt)
    assert LimitReached in STOPPED and KeyboardInterrupt in STOPPED


def test_nested_deadlines_all_hold_and_the_nearest_is_remaining():
    with Deadline(timeout=100):
        with Deadline(timeout=0.5):
            assert budget.remaining() <= 0.5
        assert budget.remaining() > 50


def test_the_first_ctrl_c_is_a_mark_and_the_second_raises():
    with CtrlCMarks():
        os.kill(os.getpid(), signal.SIGINT)
        _spin(0.05)                                 # the handler runs; no exception here
        assert budget.ctrl_c_pending() and limit_passed() == budget.INTERRUPTED
        with pytest.raises(KeyboardInterrupt):
            os.kill(os.getpid(), signal.SIGINT)
            _spin(1)
    assert not budget.ctrl_c_pending()              # closed: the mark is cleared, the handler restored


def test_a_child_is_stopped_by_the_deadline_and_leaves_no_process():
    script = "import time, signal, sys\n" \
             "signal.signal(signal.SIGINT, lambda *a: (print('partial', flush=True), sys.exit(0)))\n" \
             "time.sleep(60)\n"
    start = time.monotonic()
    with Deadline(timeout=0.3):
        done = processes.run([sys.executable, "-c", script])
    assert done.stopped is not None and "time limit" in done.stopped
    assert "partial" in done.stdout                 # it was asked first (SIGINT), and printed what it had
    assert time.monotonic() - start < 30
    assert processes.live_pids() == []


def test_a_child_that_ignores_the_stop_is_killed_with_its_group():
    script = "import signal, subprocess, sys, time\n" \
             "signal.signal(signal.SIGINT, signal.SIG_IGN)\n" \
             "child = subprocess.Popen([sys.executable, '-c', 'import time; time.sleep(60)'])\n" \
             "print(child.pid, flush=True)\n" \
             "time.sleep(60)\n"
    with Deadline(timeout=0.5):
        done = processes.run([sys.executable, "-c", script], grace=0.3)
    grandchild = int(done.stdout.split()[0])
    time.sleep(0.2)
    assert not running(grandchild)
    assert processes.live_pids() == []


def running(pid: int) -> bool:
    """Is ``pid`` a live process (not gone, not a zombie waiting for a parent that no longer reaps)?"""
    try:
        with open(f"/proc/{pid}/stat") as handle:
            return handle.read().rsplit(")", 1)[1].split()[0] not in ("Z", "X")
    except (FileNotFoundError, ProcessLookupError, IndexError):
        return False
