"""The front door: one call checks properties with any engine and answers one ``Report``.

Which engine runs, which options combine, which reduction applies: all of it is
decided here, so the command line only turns its arguments into ``CheckOptions``
and prints the ``Report``; a library user gets the same rules and the same
one-line errors (``SemanticsError`` with the option, and the fix).

Checkers: ``bfs`` (the reference breadth-first search, with the compiled core and
partial-order reduction as options), ``dfs`` (depth-first, for bugs too deep for
breadth-first), ``spin`` (SPIN's verifier, trails re-executed here) and
``timed`` (the zone graph of the timed model, with sup bounds).
"""

from __future__ import annotations

import enum
from dataclasses import dataclass
from typing import Sequence

from ..network import Network
from ..semantics.errors import SemanticsError
from ..semantics.system import TransitionSystem
from .properties.property import Property, PropertyKind
from .results import Limits, NO_STEP, PropertyResult, Report, ResultKind, Stop, stopped_report, StopReason
from .explicit.dfs import DEFAULT_DEPTH
from .runtime.budget import STOPPED, interrupt_reason

MAX_FAULT_BUDGET = 16       # beyond this the state space is out of reach for an exhaustive check


class Checker(str, enum.Enum):
    """Which search decides: the discrete-event engine that runs the model is another thing."""

    BFS = "bfs"
    DFS = "dfs"
    SPIN = "spin"
    TIMED = "timed"


@dataclass(frozen=True)
class CheckOptions:
    """How to check: the checker and its options (defaults: breadth-first, auto core, symmetry on)."""

    checker: Checker = Checker.BFS
    core: str = "auto"                       # bfs: python, compiled or auto
    por: bool = False                        # bfs: partial-order reduction (Python core, no symmetry)
    reduce: bool = True                      # the leg symmetry, where the properties allow it
    depth: int = DEFAULT_DEPTH               # dfs: the depth bound
    shorten: bool = False                    # dfs: keep searching for shorter counterexamples
    spin_bitstate: int | None = None         # spin: bitstate search in 2^N bits
    spin_cores: int = 1                      # spin: multi-core search
    bounds: tuple[str, ...] | None = None    # timed: the sup bounds to compute (None: all)

    @classmethod
    def asked(cls, timed: bool = False, backend: str = "gaitnet", search: str = "bfs", **options) -> "CheckOptions":
        """The checker that a timed model, a back end and a search order name together (the command
        line's ``--timed``, ``--backend`` and ``--search``), refusing the pairs no checker runs."""
        if timed and backend != "gaitnet":
            raise SemanticsError("--timed is decided by gaitnet's zone-graph search", entry="--backend",
                                 fix="leave out --backend spin (SPIN checks the untimed model; tck-reach "
                                     "cross-checks the timed export, docs/timed.md)")
        if timed and search != "bfs":
            raise SemanticsError("--timed searches the zone graph in its own order", entry="--search",
                                 fix="leave out --search dfs")
        if backend == "spin" and search != "bfs":
            raise SemanticsError("--backend spin runs SPIN's own search", entry="--search",
                                 fix="leave out --search (use --spin-bitstate for models too large to store)")
        checker = Checker.TIMED if timed else Checker.SPIN if backend == "spin" else \
            Checker.DFS if search == "dfs" else Checker.BFS
        return cls(checker, **options)

    def validate(self, limits: Limits | None = None) -> None:
        """Refuse options that do not combine, with the option to change and how."""
        limits = limits or Limits()
        if self.por and (self.checker is not Checker.BFS or self.core == "compiled"):
            raise SemanticsError("--por is a reduction of the breadth-first search in the Python core", entry="--por",
                                 fix="leave out --timed, --backend spin, --search dfs and --core compiled")
        if self.checker is not Checker.BFS and self.core != "auto":
            raise SemanticsError("--core chooses the breadth-first search's core", entry="--core",
                                 fix="leave out --core with --timed, --backend spin and --search dfs")
        if self.checker is not Checker.DFS and (self.depth != DEFAULT_DEPTH or self.shorten):
            raise SemanticsError("--depth and --shorten bound and refine the depth-first search",
                                 entry="--depth" if self.depth != DEFAULT_DEPTH else "--shorten",
                                 fix="add --search dfs" if self.checker is Checker.BFS else
                                 "leave them out (they need --search dfs, which this checker does not run)")
        if self.checker is Checker.TIMED:
            from .timed.observers import BOUND_NAMES
            for name in self.bounds or ():
                if name not in BOUND_NAMES:
                    raise SemanticsError(f"unknown bound {name!r}", entry="--sup",
                                         fix=f"use one of {', '.join(BOUND_NAMES)} (comma-separated or --sup repeated)")
            return
        if self.bounds:
            raise SemanticsError("--sup needs --timed", entry="--sup", fix="add --timed")
        if self.checker is not Checker.SPIN and (self.spin_bitstate is not None or self.spin_cores != 1):
            raise SemanticsError("--spin-bitstate and --spin-cores need --backend spin", entry="--spin-bitstate",
                                 fix="add --backend spin")
        if self.checker is Checker.SPIN and limits.max_states is not None:
            raise SemanticsError("--backend spin runs SPIN's own search", entry="--max-states",
                                 fix="leave out --max-states (use --spin-bitstate for models too large to store)")


def require_checkable_budget(faults: int) -> None:
    """An exhaustive check explores every way the environment spends its fault budget."""
    if not 0 <= faults <= MAX_FAULT_BUDGET:
        raise SemanticsError(f"--faults must be between 0 and {MAX_FAULT_BUDGET} for exhaustive checking",
                             entry="--faults", fix="the state space grows quickly with the budget; try 1 or 2")


def check(network: Network, ts: TransitionSystem, properties: Sequence[Property], limits: Limits | None = None,
          options: CheckOptions = CheckOptions(), progress=None) -> Report:
    """Decide ``properties`` on ``ts`` (compiled from ``network``) with the engine ``options`` names.

    A limit or Ctrl-C that stops an untimed check before its search could report anything
    gives a report with every verdict undecided, and the reason; the timed engine reports
    each of its searches' stops itself.
    """
    from .explicit.symmetry import leg_symmetry
    from .runtime.cbuild import take_notes
    from .runtime.progress import Progress
    limits = limits or Limits()
    options.validate(limits)
    progress = progress or Progress(False)
    symmetry = leg_symmetry(network, ts, properties) if options.reduce and not options.por else None
    take_notes()                    # what earlier builds of this process said is theirs, not this check's
    answered = not_applicable(ts, properties)
    if answered:
        rest = [p for p in properties if p.name not in answered]
        searched = rest or (options.checker is Checker.TIMED and options.bounds != ())   # the sup bounds remain
        report = check(network, ts, rest, limits, options, progress) if searched else _empty_report(ts, options)
        report.results = _in_order(properties, answered, report.results)
        return report
    if options.checker is Checker.TIMED:
        from .timed.checker import check_timed
        report = check_timed(network, ts, properties, limits, symmetry, ts.facts.steps, progress,
                             list(options.bounds) if options.bounds else None)
        report.notes += take_notes()
        return report
    try:
        report = _untimed(ts, properties, limits, options, symmetry, progress)
    except STOPPED as stop:
        report = stopped_report(properties, interrupt_reason(stop))
    if symmetry is not None and options.checker is not Checker.SPIN and any(p.kind == PropertyKind.LIVENESS for p in properties):
        report.reductions.append("walk-liveness searched on the full graph")
    if options.checker is Checker.BFS and any(p.kind == PropertyKind.LEADS_TO for p in properties):
        report.reductions.append("responses searched on the full graph")
    report.notes += take_notes()
    return report


def _untimed(ts: TransitionSystem, properties: Sequence[Property], limits: Limits, options: CheckOptions,
             symmetry, progress) -> Report:
    if options.checker is Checker.SPIN:
        from .spin.backend import SpinOptions, check_spin
        return check_spin(ts, properties, limits, SpinOptions(bitstate=options.spin_bitstate, cores=options.spin_cores))
    if options.checker is Checker.DFS:
        from .explicit.dfs import check_dfs
        return check_dfs(ts, properties, limits, progress, symmetry, options.depth, options.shorten)
    from .explicit import bfs
    return bfs.check_bfs(ts, properties, limits, progress, symmetry, set(ts.facts.steps), core=options.core,
                     por=options.por)


def not_applicable(ts: TransitionSystem, properties: Sequence[Property]) -> dict[str, PropertyResult]:
    """Properties that ask about something the network does not have, answered before any back end
    runs, so that every back end gives the same words and the same exit status: a liveness
    property over steps on a network that declares none."""
    return {p.name: PropertyResult(p.name, p.doc, None, vacuous=NO_STEP, level=p.level,
                                   how="decided before the search, from the compiled system's facts")
            for p in properties if p.kind == PropertyKind.LIVENESS and p.goal is None and not ts.facts.steps}


def _in_order(properties: Sequence[Property], answered: dict[str, PropertyResult],
              searched: list[PropertyResult]) -> list[PropertyResult]:
    by_name = {r.name: r for r in searched if r.kind == ResultKind.PROPERTY}
    ordered = [answered.get(p.name) or by_name[p.name] for p in properties if p.name in answered or p.name in by_name]
    return ordered + [r for r in searched if r.kind != ResultKind.PROPERTY or r.name not in {p.name for p in properties}]


def _empty_report(ts: TransitionSystem, options: CheckOptions) -> Report:
    """The report of a check with nothing left to search."""
    return Report([], 0, 0, 0.0, 0, True, Stop("nothing to search: every property was decided from the "
                                                 "network's facts", StopReason.EXHAUSTED),
                  core="none", timed=options.checker is Checker.TIMED, ticks_per_second=ts.ticks_per_second)


COVERAGE_STATES = 2_000_000       # past this many reachable states a fuzz campaign's share is not given


def reachable_states(network: Network, ts: TransitionSystem, seconds: float) -> int | None:
    """How many states ``ts`` can reach (the denominator of a fuzz campaign's coverage), counted by an
    unreduced exhaustive search within ``seconds``; None when that search cannot finish."""
    report = check(network, ts, [], Limits(max_states=COVERAGE_STATES, timeout=seconds), CheckOptions(reduce=False))
    return report.states if report.complete else None
