"""verify.runtime.processes: children run in their own group, their output kept apart, and stopped by time."""

from __future__ import annotations

import sys

from gaitnet.verify.runtime import processes

PY = sys.executable


def test_output_exit_status_and_progress_lines_are_kept_apart():
    script = "import sys; print('out'); print('progress 1', file=sys.stderr); print('err', file=sys.stderr); sys.exit(3)"
    seen = []
    done = processes.run([PY, "-c", script], on_stderr_line=lambda line: seen.append(line) or line.startswith("progress"))
    assert (done.stdout, done.stderr, done.returncode, done.stopped) == ("out\n", "err\n", 3, None)
    assert [line.strip() for line in seen] == ["progress 1", "err"]


def test_a_child_past_its_timeout_is_stopped_and_leaves_no_process():
    done = processes.run([PY, "-c", "import time; print('started', flush=True); time.sleep(600)"], timeout=0.5)
    assert done.stopped is not None and done.stdout == "started\n"
    assert processes.live_pids() == []


def test_merged_output_keeps_the_order_the_child_wrote():
    script = "import sys; print('a', flush=True); print('b', file=sys.stderr, flush=True); print('c', flush=True)"
    done = processes.run([PY, "-c", script], merge_stderr=True)
    assert done.stdout == "a\nb\nc\n" and done.stderr == ""
