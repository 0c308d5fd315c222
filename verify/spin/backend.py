"""SPIN as a back end: ``gaitnet check --backend spin``.

For models past what one Python process holds, or to have a second tool decide a
verdict, the check is handed to SPIN: the compiled system is exported to Promela
(``verify/spin/promela.py``, the same export the cross-check uses), SPIN generates its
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
* walk-liveness and ``recurs`` (recurrences) and responses need weak fairness per
  command, and SPIN's weak fairness is per process (the export is one process): a
  never claim would also find cycles that no fair run takes. They stay undecided,
  with that reason, as do bounds (a sup of time).
"""

from __future__ import annotations

import hashlib
import math
import os
import re
import shutil
import signal
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

from ...semantics.expr import not_
from ...semantics.functions import guard_function
from ...semantics.system import TransitionSystem

from ...network import printable

from ..runtime import processes, representable
from ..runtime.budget import STOPPED, LimitReached, interrupt_reason, poll
from ..runtime.cbuild import (CompileStopped, ToolchainError, cache_root, compile_c, compiler, install,
                              private_dir, trusted)
from ..results import Limits, PropertyResult, Report, Stop, StopReason, reason_of, time_limit, vacuity
from .pan_output import PanStats, read_pan
from .promela import to_promela
from ..properties.property import Property, PropertyKind
from ..explicit.runs import rerun
from .runner import SpinUnavailable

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
    return processes.run([spin, "-V"], timeout=30, watch_limits=False).stdout.strip()


def compile_pan(model: str, flags: Sequence[str], timeout: float | None = None) -> Path:
    """pan for ``model`` built with ``flags``; cached under the cache root by the hash of all three
    (a cached pan runs only if ``cbuild.trusted``). A limit passing during the build stops it
    (``CompileStopped``); SPIN refusing the model or the compiler failing is a ``ToolchainError``."""
    spin, cc = _tools()
    key = hashlib.sha256("\0".join([model, " ".join(flags), _spin_version(spin)]).encode()).hexdigest()[:24]
    root = private_dir(private_dir(cache_root()) / "spin")
    binary = root / f"pan-{key}"
    if trusted(binary):
        return binary
    with tempfile.TemporaryDirectory(dir=root) as work:
        Path(work, "model.pml").write_text(model)
        done = processes.run([spin, "-a", "model.pml"], cwd=work, timeout=timeout, merge_stderr=True,
                             stop_signal=signal.SIGKILL, grace=0.5)
        if done.stopped is not None:
            raise CompileStopped(done.stopped)
        if done.returncode != 0:
            raise ToolchainError(f"spin -a refused the export: {printable(done.stdout.strip()[-1500:])}",
                                 entry="--backend spin",
                                 fix="check the network with gaitnet validate, or use --backend gaitnet")
        compile_c([cc, *flags, "-o", "pan", "pan.c"], "SPIN's verifier (pan.c)", cwd=work)
        install(Path(work, "pan"), binary)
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
    done = processes.run([spin, "-t", "-p", "model.pml"], cwd=work)
    if done.stopped is not None:
        raise LimitReached(done.stopped)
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
        done = processes.run(args, cwd=work, env=env, timeout=timeout, merge_stderr=True)
        out = done.stdout
        seconds = time.perf_counter() - start
        if done.stopped is not None:        # pan prints its statistics on SIGINT; a cut search decides nothing
            raise _Cut(done.stopped, out)
        pan = read_pan(out)
        incomplete = _incomplete(pan, max_memory_mb)
        if pan.stored is None or pan.errors is None:
            if incomplete is not None:
                raise _Cut(incomplete, out)
            raise RuntimeError(f"pan gave no statistics (exit {done.returncode}): {printable(out[-1500:])}")
        if not pan.errors and incomplete is not None:
            raise _Cut(incomplete, out)
        trail = _trail_commands(spin, work, _option_lines(model, ts)) if pan.errors else None
    return PanRun(pan.stored, pan.transitions, pan.depth, pan.errors > 0, pan.depth_too_small,
                  pan.hash_factor, seconds, trail, out)


def _incomplete(pan: PanStats, max_memory_mb: int | None) -> Stop | None:
    """Why pan's own report says its search did not cover the state space, or None.

    pan stops at its memory bound (-DMEMLIM) or when malloc fails and still prints
    statistics, with "Search not completed"; that must never read as a verdict. (A search
    stopped at its first error also says "Search not completed": the caller decides that
    case by the error, which is re-executed.) The depth bound is reported separately.
    """
    if pan.out_of_memory:
        return Stop(f"memory limit ({max_memory_mb} MB) reached in SPIN's search" if max_memory_mb else
                    "SPIN's verifier ran out of memory", StopReason.MEMORY_LIMIT)
    if pan.not_completed and not pan.depth_too_small:
        return Stop("SPIN's verifier did not complete its search (pan: Search not completed)", StopReason.OTHER)
    return None


class _Cut(Exception):
    def __init__(self, reason: str, output: str) -> None:
        super().__init__(reason)
        self.reason, self.output = reason, output


def coverage_estimate(hash_factor: float, k: int = BITS_PER_STATE) -> float:
    """The fraction of states a bitstate search is expected to reach: one minus the chance that a new
    state's k bits are all set already (a Bloom filter at load 1/hash_factor per bit)."""
    return 1.0 - (1.0 - math.exp(-k / hash_factor)) ** k


def check_spin(ts: TransitionSystem, properties: Sequence[Property], limits: Limits | None = None,
               options: SpinOptions | None = None) -> Report:
    """Decide invariants and no-deadlock with SPIN; see the module docstring.

    Vacuity is decided as the built-in search decides it: each property's antecedent is
    watched, here as one more switchable assertion ``!antecedent`` whose violation means the
    antecedent is reached (its run is re-executed like any other). An antecedent never
    reached by an exhaustive search makes its property vacuous, never "holds".
    """
    limits, options = limits or Limits(), options or SpinOptions()
    _tools()
    representable.require(ts, [p.expr for p in properties if p.expr is not None]
                          + [p.antecedent for p in properties if p.antecedent is not None], "spin")
    search = _SpinSearch(ts, properties)
    try:
        poll()
        search.run(options, limits)
    except _Cut as cut:
        search.complete, search.reason = False, cut.reason
        if reason_of(cut.reason) is StopReason.TIME_LIMIT and limits.timeout is not None:   # the user's limit
            search.reason = time_limit(limits.timeout)
    except STOPPED as stop:
        search.complete, search.reason = False, interrupt_reason(stop)
    return search.report(options)


class _SpinSearch:
    """One SPIN check: the assertions it asks pan about, what each pan run settled, the verdicts."""

    def __init__(self, ts: TransitionSystem, properties: Sequence[Property]) -> None:
        self.ts, self.properties = ts, list(properties)
        self.start = time.perf_counter()
        self.results: dict[int, PropertyResult] = {}
        self.open: list[int] = []
        for i, p in enumerate(properties):
            if p.expr is not None or p.kind == PropertyKind.DEADLOCK:
                self.open.append(i)
            else:
                fairness = ("weak fairness per command, and SPIN's is per process (the export is one "
                            "process, so a never claim would also find cycles no fair run takes); use "
                            "--backend gaitnet")
                why = {PropertyKind.LEADS_TO: f"a response needs {fairness}",
                       PropertyKind.LIVENESS: f"a recurrence (walk-liveness, recurs) needs {fairness}",
                       PropertyKind.BOUND: "a bound is a sup of time (add --timed)"}.get(
                    p.kind, "not decided by the SPIN back end (use --backend gaitnet)")
                self.results[i] = PropertyResult(p.name, p.doc, None, note=why, not_decided_by="the SPIN back end")
        # the export does not assert the initial state: gaitnet does
        for i in list(self.open):
            p = properties[i]
            if p.expr is not None and not guard_function(p.expr, p.name)(ts.initial):
                self.results[i] = PropertyResult(p.name, p.doc, False, [(None, ts.initial)])
                self.open.remove(i)
        # antecedents to watch: a watch is a pseudo-property whose "violation" is the antecedent reached
        self.reached: set[int] = set()
        watched: dict[int, Property] = {}
        for i, p in enumerate(properties):
            if p.antecedent is not None and p.constant_reason() is None and i not in self.results:
                if guard_function(p.antecedent, p.name)(ts.initial):
                    self.reached.add(i)
                else:
                    watched[i] = Property(f"watch{i}", "", not_(p.antecedent))
        self.asserted = [("p", i) for i in self.open if properties[i].expr is not None] + [("w", i) for i in watched]
        self.number = {key: k for k, key in enumerate(self.asserted)}     # what INVk of the export stands for
        self.model = to_promela(ts, [properties[i] if kind == "p" else watched[i] for kind, i in self.asserted],
                                switchable=True)
        self.watching = set(watched)
        self.stored = self.transitions = self.depth = self.runs = 0
        self.complete, self.reason = True, Stop("state space exhausted (SPIN)", StopReason.EXHAUSTED)
        self.partial_note = ""

    def run(self, options: SpinOptions, limits: Limits) -> None:
        """pan again and again, each run with the assertions already settled switched off."""
        ts, properties = self.ts, self.properties
        while self.open or self.watching:
            remaining = None if limits.timeout is None else limits.timeout - (time.perf_counter() - self.start)
            if remaining is not None and remaining <= 0:
                self.complete, self.reason = False, time_limit(limits.timeout)
                return
            deadlock = any(properties[i].kind == PropertyKind.DEADLOCK for i in self.open)
            off = [k for (kind, i), k in self.number.items()
                   if (i not in self.open if kind == "p" else i not in self.watching)]
            run = run_pan(self.model, ts, options, deadlock, remaining, limits.max_memory_mb, off)
            self.runs += 1
            # pan counts each switchable assertion as a step of its own: one command is 1 + K steps
            self.stored, self.transitions = max(self.stored, run.stored), max(self.transitions, run.transitions)
            self.depth = max(self.depth, run.depth // (1 + len(self.asserted)))
            if not run.error:
                self._ended(run, options)
                return
            self._settle(rerun(ts, run.trail))

    def _ended(self, run: PanRun, options: SpinOptions) -> None:
        """A pan run without an error: the search is complete unless a bound or bitstate cut it."""
        if run.depth_cut:
            self.complete, self.reason = False, Stop(f"pan's depth bound (-m{options.depth}) cut the search",
                                                     StopReason.DEPTH_BOUND)
        elif options.bitstate is not None:
            self.complete = False
            cover = coverage_estimate(run.hash_factor) if run.hash_factor else None
            self.reason = Stop(f"bitstate search (partial): SPIN's hash factor {run.hash_factor:g}"
                               + (f", estimated coverage {100 * cover:.4f} %" if cover is not None else ""),
                               StopReason.PARTIAL)
            self.partial_note = "a partial (bitstate) search found no violation"

    def _settle(self, path: list) -> None:
        """What a pan trail, re-executed, shows: the properties it violates, the antecedents it reaches."""
        properties, last = self.properties, path[-1][1]
        shown = [i for i in self.open if _violated(self.ts, properties[i], last)]
        seen = [i for i in self.watching if guard_function(properties[i].antecedent, properties[i].name)(last)]
        if not shown and not seen:
            raise RuntimeError("SPIN reported an error whose run violates none of the properties; "
                               "please report it")
        for i in shown:
            self.results[i] = PropertyResult(properties[i].name, properties[i].doc, False, path,
                                             note="found by SPIN (depth-first): not necessarily the shortest",
                                             shortest=False)
            self.open.remove(i)
        for i in seen:
            self.reached.add(i)
            self.watching.discard(i)

    def report(self, options: SpinOptions) -> Report:
        out = []
        for i, p in enumerate(self.properties):
            result = self.results.get(i)
            if result is None:          # searched for and never violated
                result = PropertyResult(p.name, p.doc, True if self.complete else None,
                                        note="" if self.complete else self.partial_note)
            result.level = p.level
            if result.holds is not False:
                result.vacuous = vacuity(p, i in self.reached, self.complete)
                if result.vacuous is None and p.antecedent is not None and i not in self.reached:
                    result.note = result.note or "its antecedent is not reached so far"
            out.append(result)
        how = [options.describe() + f", {self.runs} pan run{'s' if self.runs != 1 else ''}"]
        return Report(out, self.stored, self.transitions, time.perf_counter() - self.start, self.depth,
                      self.complete, self.reason, how, "spin")


def _violated(ts: TransitionSystem, p: Property, state: tuple[int, ...]) -> bool:
    return (p.expr is not None and not guard_function(p.expr, p.name)(state)) or \
        (p.kind == PropertyKind.DEADLOCK and not ts.successors(state))
