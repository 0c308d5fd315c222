"""SPIN as a back end: ``gaitnet check --backend spin``.

For models past what one Python process holds, or to have a second tool decide a
verdict, the check is handed to SPIN: the compiled system is exported to Promela
(``verify/promela.py``, the same export the cross-check uses), SPIN generates its
verifier, the C compiler builds it once per model (cached by the hash of the model
text, the compiler flags and SPIN's version, so the compiler's fifteen seconds are
paid once), and pan searches. What pan reports is read back into a gaitnet verdict:

* **Counterexamples are re-executed, never trusted.** pan's trail is replayed by
  ``spin -t -p``; each numbered step is one ``atomic`` option, that is, one command
  (the export puts each command on its own line). The command sequence is then run
  through the compiled system (``verify.runs.rerun``), and the properties the final
  state violates (or its having no successor, for no-deadlock) are what the run
  shows. A trail that is not a run of the compiled system is an internal error.
* **One run, then the rest.** pan stops at its first error. The properties that
  error's run violates are decided; the others are exported again without them and
  searched again, until none is left or a search ends without an error.
* **Exhaustive or partial, said plainly.** With the default store (``-DCOLLAPSE``
  compression), a search that ends without an error is exhaustive and the remaining
  properties hold. With ``bitstate`` (``-DBITSTATE -w N``) states may be missed: a
  property not violated is *undecided*, reported with SPIN's hash factor and the
  coverage estimate it implies. A search cut by pan's depth bound (``-m``) decides
  nothing either.
* walk-liveness (a fairness question over the whole graph) and bump-response's
  worst-case time are not asked of SPIN here: they stay undecided, with the reason.
"""

from __future__ import annotations

import hashlib
import math
import os
import re
import shutil
import signal
import subprocess
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

from semantics.expr import guard_function
from semantics.system import TransitionSystem

from .budget import interrupt_reason, interruptible
from .cbuild import cache_root, compiler
from .checker import CheckReport, Limits, PropertyResult, vacuity
from .promela import to_promela
from .properties import Property
from .runs import rerun
from .spin import SpinUnavailable

STEP = re.compile(r"^\s*(\d+):\s+proc\s+\d+\s+\(\w+:\d+\)\s+\S+?:(\d+)\s+\(state (\d+)\)\s+\[")
BITS_PER_STATE = 3          # pan's default -k


@dataclass
class SpinOptions:
    bitstate: int | None = None     # -w N: a bit array of 2**N bits instead of the exact store
    cores: int = 1                  # -DNCORE (multi-core safety search)
    depth: int = 10_000_000         # pan's -m: the depth-first stack bound
    collapse: bool = True           # -DCOLLAPSE: compress stored states (exhaustive mode)
    optimize: str = "-O2"           # -O0 builds 7x faster and searches 2x slower: for many small models

    def flags(self) -> list[str]:
        flags = [self.optimize, "-DSAFETY", "-DVECTORSZ=4096"]
        if self.bitstate is not None:
            flags.append("-DBITSTATE")
        elif self.collapse:
            flags.append("-DCOLLAPSE")
        if self.cores > 1:
            flags.append(f"-DNCORE={self.cores}")
        return flags

    def describe(self) -> str:
        store = (f"bitstate, 2^{self.bitstate} bits" if self.bitstate is not None
                 else "exhaustive" + (", -DCOLLAPSE" if self.collapse else ""))
        return f"SPIN back end ({store}" + (f", {self.cores} cores" if self.cores > 1 else "") + ")"


@dataclass
class PanRun:
    stored: int
    transitions: int
    depth: int
    error: bool
    depth_cut: bool
    hash_factor: float | None
    seconds: float
    trail: list[int] | None          # commands, when pan found an error
    output: str


def _tools() -> tuple[str, str]:
    spin, cc = shutil.which("spin"), compiler()
    if spin is None or cc is None:
        raise SpinUnavailable("the SPIN back end needs spin and a C compiler: apt-get install spin gcc")
    return spin, cc


def _spin_version(spin: str) -> str:
    return subprocess.run([spin, "-V"], capture_output=True, text=True).stdout.strip()


def compile_pan(model: str, flags: Sequence[str], timeout: float | None = None) -> Path:
    """pan for ``model`` built with ``flags``; cached under the cache root by the hash of all three.
    A build that would outlast ``timeout`` seconds is stopped (``_Cut``)."""
    spin, cc = _tools()
    key = hashlib.sha256("\0".join([model, " ".join(flags), _spin_version(spin)]).encode()).hexdigest()[:24]
    root = cache_root() / "spin"
    binary = root / f"pan-{key}"
    if binary.exists():
        return binary
    root.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()

    def left() -> float | None:
        return None if timeout is None else max(0.01, timeout - (time.perf_counter() - start))

    with tempfile.TemporaryDirectory(dir=root) as work:
        Path(work, "model.pml").write_text(model)
        try:
            done = subprocess.run([spin, "-a", "model.pml"], cwd=work, capture_output=True, text=True,
                                  timeout=left())
            if done.returncode != 0:
                raise RuntimeError(f"spin -a refused the export: {done.stdout[-1500:]}{done.stderr[-500:]}")
            done = subprocess.run([cc, *flags, "-o", "pan", "pan.c"], cwd=work, capture_output=True, text=True,
                                  timeout=left())
        except subprocess.TimeoutExpired:
            raise _Cut(f"time limit ({timeout:g} s) reached while building SPIN's verifier", "") from None
        if done.returncode != 0:
            raise RuntimeError(f"pan did not compile: {done.stderr[-1500:]}")
        os.replace(Path(work, "pan"), binary)
    return binary


def _option_lines(model: str, ts: TransitionSystem) -> dict[int, int]:
    """Source line of each command's ``atomic`` option -> the command (the export writes one per line)."""
    lines: dict[int, int] = {}
    k = 0
    for number, text in enumerate(model.splitlines(), 1):
        if text.startswith("  :: atomic {"):
            lines[number] = k
            k += 1
    if k != len(ts.commands):
        raise RuntimeError(f"the Promela export has {k} options for {len(ts.commands)} commands")
    return lines


def _trail_commands(spin: str, work: Path, lines: dict[int, int]) -> list[int]:
    """The commands of pan's trail, in order.

    ``spin -t -p`` prints one line per statement executed. A command is one ``atomic``
    option on one source line, and it always starts with its guard, the option's first
    statement, which SPIN numbers lowest on that line: so each time the lowest
    statement of a line is printed, that line's command fires once more (the switchable
    assertions inside the option print further statements, and steps, of their own).
    """
    done = subprocess.run([spin, "-t", "-p", "model.pml"], cwd=work, capture_output=True, text=True)
    steps: list[tuple[int, int]] = []
    for text in done.stdout.splitlines():
        m = STEP.match(text)
        if m:
            steps.append((int(m.group(2)), int(m.group(3))))
    first: dict[int, int] = {}
    for line, state in steps:
        first[line] = min(state, first.get(line, state))
    commands = []
    for line, state in steps:
        if state == first[line]:
            command = lines.get(line)
            if command is None:
                raise RuntimeError(f"SPIN's trail steps on line {line}, which holds no command")
            commands.append(command)
    return commands


def run_pan(model: str, ts: TransitionSystem, options: SpinOptions, deadlock: bool,
            timeout: float | None, max_memory_mb: int | None, off: Sequence[int] = ()) -> PanRun:
    """One pan search; ``off``: the invariants (by their number in the export) not asserted."""
    spin, _ = _tools()
    flags = options.flags()
    if max_memory_mb:
        flags = flags + [f"-DMEMLIM={int(max_memory_mb)}"]
    start = time.perf_counter()
    binary = compile_pan(model, flags, timeout)
    if timeout is not None:
        timeout = max(0.01, timeout - (time.perf_counter() - start))
    args = [str(binary), f"-m{options.depth}", "-n"] + ([] if deadlock else ["-E"])
    if options.bitstate is not None:
        args.append(f"-w{options.bitstate}")
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        (work / "model.pml").write_text(model)
        start = time.perf_counter()
        env = dict(os.environ, GAITNET_OFF=",".join(str(k) for k in off))
        proc = subprocess.Popen(args, cwd=work, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                env=env)
        try:
            out, _ = proc.communicate(timeout=timeout)
        except subprocess.TimeoutExpired:
            proc.send_signal(signal.SIGINT)      # pan prints its statistics on SIGINT
            out, _ = proc.communicate()
            raise _Cut(f"time limit ({timeout:g} s) reached", out)
        except KeyboardInterrupt as stop:
            proc.send_signal(signal.SIGINT)
            out, _ = proc.communicate()
            raise _Cut(interrupt_reason(stop), out)
        seconds = time.perf_counter() - start
        stored = re.search(r"(\d+) states, stored", out)
        if stored is None:
            if "pan: out of memory" in out or "memory limit" in out.lower():
                raise _Cut(f"memory limit ({max_memory_mb} MB) reached" if max_memory_mb else "pan ran out of memory",
                           out)
            raise RuntimeError(f"pan gave no statistics: {out[-1500:]}")
        transitions = re.search(r"(\d+) transitions", out)
        depth = re.search(r"depth reached (\d+)", out)
        errors = int(re.search(r"errors: (\d+)", out).group(1))
        factor = re.search(r"hash factor: ([\d.e+]+)", out)
        trail = _trail_commands(spin, work, _option_lines(model, ts)) if errors else None
    return PanRun(int(stored.group(1)), int(transitions.group(1)) if transitions else 0,
                  int(depth.group(1)) if depth else 0, errors > 0, "max search depth too small" in out,
                  float(factor.group(1)) if factor else None, seconds, trail, out)


class _Cut(Exception):
    def __init__(self, reason: str, output: str) -> None:
        super().__init__(reason)
        self.reason, self.output = reason, output


def coverage_estimate(hash_factor: float, k: int = BITS_PER_STATE) -> float:
    """The fraction of states a bitstate search is expected to reach: one minus the chance that a new
    state's k bits are all set already (a Bloom filter at load 1/hash_factor per bit)."""
    return 1.0 - (1.0 - math.exp(-k / hash_factor)) ** k


def check_spin(ts: TransitionSystem, properties: Sequence[Property], limits: Limits | None = None,
               options: SpinOptions | None = None) -> CheckReport:
    """Decide invariants and no-deadlock with SPIN; see the module docstring."""
    limits, options = limits or Limits(), options or SpinOptions()
    _tools()
    start = time.perf_counter()
    results: dict[int, PropertyResult] = {}
    open_: list[int] = []
    for i, p in enumerate(properties):
        if p.expr is not None or p.kind == "deadlock":
            open_.append(i)
        else:
            results[i] = PropertyResult(p.name, p.doc, None, note="not decided by the SPIN back end (use --backend gaitnet)")
    # the export does not assert the initial state: gaitnet does
    for i in list(open_):
        p = properties[i]
        if p.expr is not None and not guard_function(p.expr, p.name)(ts.initial):
            results[i] = PropertyResult(p.name, p.doc, False, [(None, ts.initial)])
            open_.remove(i)
    stored = transitions = depth = 0
    complete, reason = True, "state space exhausted (SPIN)"
    asserted = [i for i in open_ if properties[i].expr is not None]
    number = {i: k for k, i in enumerate(asserted)}          # invariant -> its INVk in the export
    model = to_promela(ts, [properties[i] for i in asserted], switchable=True)
    partial_note = ""
    runs = 0
    try:
        with interruptible():
            while open_:
                remaining = None if limits.timeout is None else limits.timeout - (time.perf_counter() - start)
                if remaining is not None and remaining <= 0:
                    complete, reason = False, f"time limit ({limits.timeout:g} s) reached"
                    break
                deadlock = any(properties[i].kind == "deadlock" for i in open_)
                off = [k for i, k in number.items() if i not in open_]
                run = run_pan(model, ts, options, deadlock, remaining, limits.max_memory_mb, off)
                runs += 1
                # pan counts each switchable assertion as a step of its own: one command is 1 + K steps
                stored, transitions = max(stored, run.stored), max(transitions, run.transitions)
                depth = max(depth, run.depth // (1 + len(asserted)))
                if not run.error:
                    if run.depth_cut:
                        complete, reason = False, f"pan's depth bound (-m{options.depth}) cut the search"
                    elif options.bitstate is not None:
                        complete = False
                        cover = coverage_estimate(run.hash_factor) if run.hash_factor else None
                        reason = (f"bitstate search (partial): SPIN's hash factor {run.hash_factor:g}"
                                  + (f", estimated coverage {100 * cover:.4f} %" if cover is not None else ""))
                        partial_note = "not violated in a partial (bitstate) search"
                    break
                path = rerun(ts, run.trail)
                last = path[-1][1]
                shown = []
                for i in open_:
                    p = properties[i]
                    if (p.expr is not None and not guard_function(p.expr, p.name)(last)) or \
                            (p.kind == "deadlock" and not ts.successors(last)):
                        shown.append(i)
                if not shown:
                    raise RuntimeError("SPIN reported an error whose run violates none of the properties; "
                                       "please report it")
                for i in shown:
                    results[i] = PropertyResult(properties[i].name, properties[i].doc, False, path,
                                                note="found by SPIN (depth-first): not necessarily the shortest")
                    open_.remove(i)
    except _Cut as cut:
        complete, reason = False, cut.reason
        if cut.reason.startswith("time limit") and limits.timeout is not None:     # the user's limit, not what was left
            reason = f"time limit ({limits.timeout:g} s) reached" + (" while building SPIN's verifier"
                                                                      if "building" in cut.reason else "")
    except KeyboardInterrupt as stop:
        complete, reason = False, interrupt_reason(stop)
    out = []
    for i, p in enumerate(properties):
        result = results.get(i)
        if result is None:          # searched for and never violated
            result = PropertyResult(p.name, p.doc, True if complete else None, note="" if complete else partial_note)
        result.level = p.level
        if result.holds is not False:
            result.vacuous = vacuity(p, True, False)
        out.append(result)
    how = [options.describe() + f", {runs} pan run{'s' if runs != 1 else ''}"]
    return CheckReport(out, stored, transitions, time.perf_counter() - start, depth, complete, reason, how, "spin")
