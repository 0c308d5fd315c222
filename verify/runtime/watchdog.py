"""Run one command so that it, and everything it starts, dies with gaitnet, however gaitnet ends.

``processes.run`` starts every child through this script (``python -S watchdog.py PARENT_PID
COMMAND...``), as the leader of a process group of its own. A parent that ends normally kills
the group itself; this is for the parent that cannot: killed with SIGKILL, by the OOM killer or a
CI timeout. The watchdog asks Linux to signal it when its parent dies (``PR_SET_PDEATHSIG``, set
here, after exec, and then checked against the parent's pid, so a parent that died in between is
seen too), and also looks at its parent every half second (for systems without that call). When
the parent is gone it kills its whole group: the command and every grandchild (the C compiler's
``cc1`` and ``as``, a verifier's own children), which a death signal on the command alone would
leave running.

Signals for the command reach it directly, since it shares the group: a limit's SIGINT (on which
the cores print their partial result) is ignored by the watchdog and handled by the command. The
watchdog ends as its command ended: the same exit status, or the same signal.

This file is run as a script with the standard library only (``-S``: no site packages), never
imported by gaitnet.
"""

import os
import signal
import sys

PR_SET_PDEATHSIG = 1
LOOK_EVERY = 0.5            # seconds between looks at the parent


def _kill_group(*_ignored) -> None:
    try:
        os.killpg(0, signal.SIGKILL)        # the watchdog is in the group too: this ends it as well
    finally:
        os._exit(137)


def _parent_gone(parent: int) -> bool:
    return os.getppid() != parent


def _ask_for_death_signal() -> None:
    try:
        import ctypes
        ctypes.CDLL(None).prctl(PR_SET_PDEATHSIG, signal.SIGUSR1)
    except (OSError, AttributeError, ImportError):
        pass                                # not Linux: the periodic look still sees the parent go


def main(argv: list) -> None:
    if len(argv) < 3 or not argv[1].isdigit():
        sys.stderr.write("watchdog: usage: watchdog.py PARENT_PID COMMAND [ARG...]\n")
        os._exit(2)
    parent, command = int(argv[1]), argv[2:]
    signal.signal(signal.SIGUSR1, _kill_group)
    signal.signal(signal.SIGINT, lambda *_: None)      # for the command (a handler, so exec resets it)
    _ask_for_death_signal()
    if _parent_gone(parent):
        _kill_group()
    pid = os.fork()
    if pid == 0:
        try:
            os.execvp(command[0], command)
        except OSError as err:
            sys.stderr.write(f"{command[0]}: {err.strerror}\n")
        os._exit(127)
    signal.signal(signal.SIGALRM, lambda *_: _kill_group() if _parent_gone(parent) else None)
    signal.setitimer(signal.ITIMER_REAL, LOOK_EVERY, LOOK_EVERY)
    while True:
        try:
            _, status = os.waitpid(pid, 0)
            break
        except InterruptedError:
            continue
        except ChildProcessError:
            os._exit(0)
    signal.setitimer(signal.ITIMER_REAL, 0, 0)
    if os.WIFSIGNALED(status):
        sig = os.WTERMSIG(status)
        signal.signal(sig, signal.SIG_DFL)
        os.kill(os.getpid(), sig)
    os._exit(os.waitstatus_to_exitcode(status) if not os.WIFSIGNALED(status) else 128 + os.WTERMSIG(status))


if __name__ == "__main__":
    main(sys.argv)
