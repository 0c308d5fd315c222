"""Child processes that a limit or Ctrl-C stops by process id, and that never outlive gaitnet.

The C compiler, the compiled cores, SPIN and its ``pan``, and TChecker all run
through ``run``, each under ``watchdog.py``, which kills the child's whole group
if gaitnet itself is killed first (SIGKILL, the OOM killer, a CI timeout: no
``finally`` runs then). Each child starts in a process group of its own, so the
terminal's Ctrl-C reaches only gaitnet (which decides what to do) and the whole
group (``gcc`` with its ``cc1`` and ``as``) can be signalled at once. ``run``
waits in short slices and polls the open deadlines (``verify.budget``) between
them: when one passes, the child is sent ``stop_signal`` (the cores and pan
print their partial result on SIGINT), given ``grace`` seconds, then killed
with its group. Every live child is registered, and ``kill_all`` (called by the
command line on every exit, and at interpreter exit) kills what is left.

Output is read by two reader threads that only append lines; nothing here
raises into the main thread from a thread or a signal handler.
"""

from __future__ import annotations

import atexit
import errno
import os
import queue
import shutil
import signal
import subprocess
import threading
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Mapping, Sequence

from ..results import memory_limit, time_limit
from .budget import limit_passed, memory_budget_mb, resident_mb

SLICE = 0.02            # seconds between polls while a child runs
GRACE = 3.0             # seconds a child has to print its partial result after stop_signal


@dataclass
class Finished:
    """What a child left: its output, its exit status, and the limit that stopped it (or None)."""

    stdout: str
    stderr: str
    returncode: int | None
    stopped: str | None


_LIVE: dict[int, subprocess.Popen] = {}
_LOCK = threading.Lock()


def _signal_group(proc: subprocess.Popen, sig: int) -> None:
    try:
        os.killpg(proc.pid, sig)        # the child leads its own group (start_new_session)
    except (ProcessLookupError, PermissionError):
        pass


def kill_all() -> None:
    """Kill every child gaitnet started that is still running, with its process group."""
    with _LOCK:
        procs = list(_LIVE.values())
        _LIVE.clear()
    for proc in procs:
        _signal_group(proc, signal.SIGKILL)
        try:
            proc.wait(timeout=5)
        except (subprocess.TimeoutExpired, OSError):
            pass


atexit.register(kill_all)


def live_pids() -> list[int]:
    """The process ids of the children still registered (tests check that none is left)."""
    with _LOCK:
        return sorted(_LIVE)


def _reader(stream, sink: "queue.Queue[tuple[str, str | None]]", name: str) -> None:
    try:
        for line in stream:
            sink.put((name, line))
    except (OSError, ValueError):
        pass
    finally:
        sink.put((name, None))


WATCHDOG = Path(__file__).with_name("watchdog.py")


def _watched(args: Sequence[str], cwd, env: Mapping[str, str] | None) -> list[str]:
    """``args`` run under the watchdog, which kills the child's whole group if gaitnet dies first.
    A program that cannot be found is an ``OSError`` here, as if it had been started directly."""
    program = str(args[0])
    path = (env or os.environ).get("PATH")
    if os.sep in program:
        found = program if os.path.isabs(program) or cwd is None else os.path.join(os.fspath(cwd), program)
        if not os.access(found, os.X_OK):
            raise FileNotFoundError(errno.ENOENT, os.strerror(errno.ENOENT), program)
    elif shutil.which(program, path=path) is None:
        raise FileNotFoundError(errno.ENOENT, os.strerror(errno.ENOENT), program)
    return [sys.executable, "-S", "-E", "-s", str(WATCHDOG), str(os.getpid()), *map(str, args)]


def run(args: Sequence[str], *, cwd: str | os.PathLike | None = None, env: Mapping[str, str] | None = None,
        timeout: float | None = None, on_stderr_line: Callable[[str], bool] | None = None,
        stop_signal: int = signal.SIGINT, grace: float = GRACE, merge_stderr: bool = False,
        watch_limits: bool = True) -> Finished:
    """Run ``args`` to its end, or until ``timeout`` seconds or an open deadline pass.

    ``on_stderr_line`` sees each stderr line as it comes, in the main thread; returning True
    keeps the line out of ``Finished.stderr`` (progress records). With ``watch_limits`` False
    only ``timeout`` stops the child (a short helper such as ``spin -V``). A second Ctrl-C
    (``KeyboardInterrupt``) kills the child and propagates.
    """
    proc = subprocess.Popen(_watched(args, cwd, env), cwd=cwd, env=None if env is None else dict(env),
                            stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT if merge_stderr else subprocess.PIPE,
                            text=True, errors="replace", start_new_session=True)
    with _LOCK:
        _LIVE[proc.pid] = proc
    output = _Output(proc, merge_stderr, on_stderr_line)
    try:
        stopped = _supervise(proc, output, timeout, watch_limits, stop_signal, grace)
        proc.wait()
    except BaseException:
        _signal_group(proc, signal.SIGKILL)
        proc.wait()
        raise
    finally:
        _signal_group(proc, signal.SIGKILL)      # whatever the child left in its group goes with it
        with _LOCK:
            _LIVE.pop(proc.pid, None)
        output.join()
    output.rest()
    return Finished("".join(output.out), "".join(output.err), proc.returncode, stopped)


class _Output:
    """A child's stdout and stderr, read by one thread each and gathered in the calling thread."""

    def __init__(self, proc: subprocess.Popen, merge_stderr: bool,
                 on_stderr_line: Callable[[str], bool] | None) -> None:
        self.lines: "queue.Queue[tuple[str, str | None]]" = queue.Queue()
        self.readers = [threading.Thread(target=_reader, args=(proc.stdout, self.lines, "out"), daemon=True)]
        if not merge_stderr:
            self.readers.append(threading.Thread(target=_reader, args=(proc.stderr, self.lines, "err"), daemon=True))
        for reader in self.readers:
            reader.start()
        self.out: list[str] = []
        self.err: list[str] = []
        self.open_streams = len(self.readers)
        self.on_stderr_line = on_stderr_line

    def drain(self, wait: float) -> None:
        """Take every line that has come, waiting up to ``wait`` seconds for the first."""
        try:
            name, line = self.lines.get(timeout=wait)
        except queue.Empty:
            return
        while True:
            if line is None:
                self.open_streams -= 1
            elif name == "out":
                self.out.append(line)
            elif self.on_stderr_line is None or not self.on_stderr_line(line):
                self.err.append(line)
            try:
                name, line = self.lines.get_nowait()
            except queue.Empty:
                return

    def join(self) -> None:
        for reader in self.readers:
            reader.join(timeout=1)

    def rest(self) -> None:
        """Whatever the readers queued after the child ended."""
        while True:
            try:
                name, line = self.lines.get_nowait()
            except queue.Empty:
                break
            if line is not None:
                (self.out if name == "out" else self.err).append(line)


MEMORY_EVERY = 0.2          # seconds between looks at a child group's memory
_LOOKED: dict[int, float] = {}


def _children_over_budget(proc: subprocess.Popen, now: float) -> str | None:
    """The memory limit, if gaitnet and this child's whole group (a compiler's cc1, a verifier) now
    hold more than it allows: a child's memory is the command's memory too."""
    budget = memory_budget_mb()
    if budget is None or now - _LOOKED.get(proc.pid, 0.0) < MEMORY_EVERY:
        return None
    _LOOKED[proc.pid] = now
    if resident_mb() + group_resident_mb(proc.pid) > budget:
        _LOOKED.pop(proc.pid, None)
        return memory_limit(budget)
    return None


def group_resident_mb(group: int) -> float:
    """The resident memory of every process in process group ``group``, in MB (0 where /proc is missing)."""
    total = 0
    page = os.sysconf("SC_PAGE_SIZE")
    try:
        entries = os.listdir("/proc")
    except OSError:
        return 0.0
    for entry in entries:
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat", "rb") as handle:
                fields = handle.read().rsplit(b")", 1)[1].split()
            if int(fields[2]) == group:          # fields after the name: state, ppid, pgrp, ...
                total += int(fields[21]) * page   # rss, in pages
        except (OSError, IndexError, ValueError):
            continue
    return total / 1e6


def _supervise(proc: subprocess.Popen, output: _Output, timeout: float | None, watch_limits: bool,
               stop_signal: int, grace: float) -> str | None:
    """Poll the child until it and its pipes are done; at a limit signal its group, then kill it.
    Returns the limit that stopped it, or None."""
    start = time.monotonic()
    stopped: str | None = None
    signalled_at: float | None = None
    exited_at: float | None = None
    while output.open_streams > 0 or proc.poll() is None:
        output.drain(SLICE)
        now = time.monotonic()
        if stopped is None:
            if timeout is not None and now - start >= timeout:
                stopped = time_limit(timeout)
            elif watch_limits:
                stopped = limit_passed() or _children_over_budget(proc, now)
            if stopped is not None:
                signalled_at = now
                _signal_group(proc, stop_signal)
        elif signalled_at is not None and now - signalled_at >= grace and proc.poll() is None:
            _signal_group(proc, signal.SIGKILL)
            signalled_at = None
        if proc.poll() is not None:
            exited_at = exited_at or now
            if output.open_streams > 0 and now - exited_at >= grace:
                break               # a grandchild holds the pipes open: the group is killed by the caller
    return stopped
