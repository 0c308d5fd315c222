"""Running SPIN on the Promela export, for the independent cross-check.

``run_spin`` writes the model, generates and compiles the verifier with
reductions off (``-DNOREDUCE``), runs an exhaustive search and reads back the
stored-state count and whether an assertion failed or an invalid end state
(deadlock) was found.
"""

from __future__ import annotations

import shutil
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

from ..runtime import processes
from .pan_output import read_pan
from ..runtime.budget import LimitReached


@dataclass
class SpinResult:
    stored: int
    transitions: int
    errors: int
    assertion_violated: bool
    deadlock: bool
    seconds: float          # generation, compilation and search together
    search_seconds: float
    output: str
    state_bytes: float | None = None     # "equivalent memory usage for states" per stored state
    total_memory_mb: float | None = None  # pan's "total actual memory usage" (hash table and stack included)
    pan_seconds: float | None = None     # pan's own elapsed time for the search


class SpinUnavailable(RuntimeError):
    pass


def _step(args: list[str], cwd: str, check: bool = True) -> processes.Finished:
    """One tool of the cross-check, in its own process group, under the command's deadlines."""
    done = processes.run(args, cwd=cwd)
    if done.stopped is not None:
        raise LimitReached(done.stopped)
    if check and done.returncode != 0:
        raise RuntimeError(f"{args[0]} failed (exit {done.returncode}): {(done.stdout + done.stderr)[-1500:]}")
    return done


def run_spin(model: str, depth: int = 1_000_000, workdir: str | Path | None = None,
             deadlock: bool = True, reduce: bool = False, safety: bool = False) -> SpinResult:
    """``safety``: compile pan with -DSAFETY (no acceptance-cycle machinery), as for a pure safety run."""
    spin, cc = shutil.which("spin"), shutil.which("cc") or shutil.which("gcc")
    if spin is None or cc is None:
        raise SpinUnavailable("SPIN and a C compiler are needed (apt-get install spin gcc)")
    with tempfile.TemporaryDirectory(dir=workdir) as tmp:
        path = Path(tmp) / "model.pml"
        path.write_text(model)
        start = time.perf_counter()
        _step([spin, "-a", "model.pml"], tmp)
        flags = ["-O2"] + ([] if reduce else ["-DNOREDUCE"]) + (["-DSAFETY"] if safety else []) + ["-DVECTORSZ=4096"]
        _step([cc, *flags, "-o", "pan", "pan.c"], tmp)
        args = ["./pan", f"-m{depth}", "-n"] + ([] if deadlock else ["-E"])
        search_start = time.perf_counter()
        done = _step(args, tmp, check=False)
        end = time.perf_counter()
    out = done.stdout
    pan = read_pan(out)
    if pan.stored is None or pan.errors is None or (pan.not_completed and pan.errors == 0):
        raise RuntimeError(f"pan did not complete its search: {out[-1000:]}")
    return SpinResult(pan.stored, pan.transitions, pan.errors, pan.assertion_violated, pan.invalid_end_state,
                      end - start, end - search_start, out,
                      pan.state_mb * 2**20 / max(pan.stored, 1) if pan.state_mb is not None else None,
                      pan.total_mb, pan.elapsed)
