"""One progress bar for every long command: drawn on a terminal, silent in pipes and with --json."""

from __future__ import annotations

import sys
import time


class ProgressBar:
    """``with ProgressBar("cosim", total, "min") as bar: bar.update(done)``.

    It draws on stderr only when stderr is a terminal and the command's output is
    not JSON, so scripts and CI logs never see carriage returns.
    """

    WIDTH = 28

    def __init__(self, label: str, total: float, unit: str = "", enabled: bool | None = None) -> None:
        self.label, self.total, self.unit = label, max(total, 1e-12), unit
        self.enabled = sys.stderr.isatty() if enabled is None else enabled
        self.start = time.perf_counter()
        self.last = -1.0

    def update(self, done: float, note: str = "") -> None:
        if not self.enabled:
            return
        now = time.perf_counter()
        if now - self.last < 0.1 and done < self.total:
            return
        self.last = now
        share = min(1.0, done / self.total)
        filled = int(share * self.WIDTH)
        elapsed = now - self.start
        eta = f"{elapsed / share - elapsed:4.0f} s left" if 0 < share < 1 else ""
        sys.stderr.write(f"\r  {self.label} [{'#' * filled}{'.' * (self.WIDTH - filled)}] {share:4.0%} "
                         f"{done:g}/{self.total:g} {self.unit} {eta} {note}   ")
        sys.stderr.flush()

    def close(self, message: str = "") -> None:
        if self.enabled:
            sys.stderr.write("\r" + " " * 100 + "\r" + (f"  {message}\n" if message else ""))
            sys.stderr.flush()

    def __enter__(self) -> "ProgressBar":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
