"""Atomic file writes: a reader sees the old content or the new, never a part.

Every file gaitnet writes (exports, traces, reports, plots, caches) goes through
here, so an interrupted command or a full disk never leaves half a trace that a
later ``replay`` would read as evidence.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path


def write_atomic(path: str | os.PathLike, data: str | bytes) -> None:
    """Write a file so that readers see the old content or the new, never a part. A failure is an
    ``OSError`` naming ``path`` as given (never the temporary file beside it)."""
    given = os.fspath(path)
    path = Path(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    except OSError as err:
        raise OSError(err.errno, err.strerror, given) from None
    try:
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes 0600; give the file the usual mode
        with os.fdopen(fd, "wb") as handle:
            handle.write(data.encode("utf-8") if isinstance(data, str) else data)
        os.replace(tmp, path)
    except BaseException as err:
        if os.path.exists(tmp):
            os.unlink(tmp)
        if isinstance(err, OSError) and not isinstance(err, BrokenPipeError):
            raise OSError(err.errno, err.strerror, given) from None
        raise


def check_writable(path: str | os.PathLike, folder: bool = False) -> None:
    """Raise the ``OSError`` a later write to ``path`` would meet, now, before any work is done.

    A file: its folder must exist or be creatable, and take a new file; ``path`` must not be a
    folder. A folder (``folder``): it must exist or be creatable, and take a new file. Nothing is
    left behind: folders made to probe are removed again."""
    given = os.fspath(path)
    target = Path(path)
    if not folder and target.is_dir():
        raise OSError(21, "is a folder, not a file", given)
    home = target if folder else target.parent
    made: list[Path] = []
    probe = home
    while not probe.exists():
        made.append(probe)
        probe = probe.parent
    try:
        for created in reversed(made):
            created.mkdir()
        fd, tmp = tempfile.mkstemp(prefix=".gaitnet-probe.", dir=home)
        os.close(fd)
        os.unlink(tmp)
    except OSError as err:
        raise OSError(err.errno, err.strerror, given) from None
    finally:
        for created in made:
            try:
                created.rmdir()
            except OSError:
                pass


def _umask() -> int:
    current = os.umask(0)
    os.umask(current)
    return current
