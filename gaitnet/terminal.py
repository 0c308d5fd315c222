"""What gaitnet writes to its standard output and error goes through one guard.

Every user text a command prints is shown with ``printable`` where it is
formatted, so a name or a reason is one line of visible characters. This
guard is the second line: whatever reaches ``sys.stdout`` or ``sys.stderr``
while a command runs has its control characters escaped, except the newlines
that end the command's own lines (and, on stderr, the carriage return that
redraws a progress bar). So no escape code can clear a screen or recolour a
verdict, even from a message nobody thought to escape.
"""

from __future__ import annotations

import sys
from contextlib import contextmanager
from typing import Iterator, TextIO

from gaitnet.network.safe_text import printable_lines


class GuardedStream:
    """A text stream that escapes control characters (other than ``keep``) on their way out."""

    def __init__(self, inner: TextIO, keep: str) -> None:
        self._inner, self._keep = inner, keep

    def write(self, text: str) -> int:
        self._inner.write(printable_lines(text, self._keep))
        return len(text)

    def writelines(self, lines) -> None:
        for line in lines:
            self.write(line)

    def __getattr__(self, name: str):
        return getattr(self._inner, name)


@contextmanager
def guarded_output() -> Iterator[None]:
    """While open, ``sys.stdout`` and ``sys.stderr`` are guarded; on close they are the streams they were."""
    out, err = sys.stdout, sys.stderr
    sys.stdout, sys.stderr = GuardedStream(out, "\n"), GuardedStream(err, "\n\r")
    try:
        yield
    finally:
        sys.stdout, sys.stderr = out, err
