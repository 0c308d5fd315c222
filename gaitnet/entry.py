"""The ``gaitnet`` console command's entry: Ctrl-C is a mark from the first moment.

Python raises ``KeyboardInterrupt`` wherever it is when Ctrl-C arrives, and the
first half second of a command is spent importing (networkx, matplotlib, the
layers). This module is tiny and installs its handler before importing anything
else of gaitnet's, so a Ctrl-C during the imports is remembered, handed to
``verify.budget`` once it is loaded, and the command exits 3 with one line (or
one JSON document) like any other interrupted command.
"""

import signal
import sys
import time

_EARLY = [False]
STARTED = time.monotonic()      # a command's --timeout counts from here: start-up is part of its time


def _early(signum, frame) -> None:
    _EARLY[0] = True


def _install() -> None:
    try:
        signal.signal(signal.SIGINT, _early)
    except (ValueError, OSError):       # not the main thread, or no signals here
        pass


_install()


def main() -> int:
    """Run the command line; a Ctrl-C during the imports counts as one pressed at the start."""
    try:
        from gaitnet.cli import main as cli_main
    except KeyboardInterrupt:           # pragma: no cover - the handler above turns it into a mark
        _EARLY[0] = True
        from gaitnet.cli import main as cli_main
    return cli_main(early_mark=_EARLY)


def run() -> None:
    code = main()
    # The exit status is known and printed. The interpreter's shutdown puts Python's default
    # SIGINT back, and a press then would kill the process with -2 after its answer. Blocking
    # the signal in this thread is not enough: a press sent to the process may be delivered to
    # any other thread (a BLAS pool, a pipe reader). Ignoring it is process-wide, and the
    # shutdown leaves an ignored signal ignored.
    try:
        signal.signal(signal.SIGINT, signal.SIG_IGN)
    except (ValueError, OSError):
        pass
    sys.exit(code)
