"""What every engine answers with: limits in, verdicts out, and why a search stopped.

A check is asked with ``Limits`` and answers one ``Report`` of one
``PropertyResult`` per property (and per bound, for the timed engine), whichever
engine searched: the breadth-first or depth-first search, the compiled core,
SPIN, or the zone search. A verdict is one of fails, vacuous, holds or
undecided, and it is decided here, once: a property whose situation never
arises is vacuous, never "holds", and a search cut short leaves "undecided".

Why a search stopped is a ``StopReason``; the sentence a user reads travels with
it as a ``Stop`` (a ``str`` that also carries its reason), so code branches on
the reason and prints the sentence, and never compares sentences.

This module is the bottom of verify: it imports nothing of gaitnet's.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, field
from typing import Protocol, Sequence

from ..semantics.context import TICKS_PER_SECOND


class Outcome(enum.Enum):
    """What a check's report comes to as a whole, the one rule every check command exits by."""

    HOLDS = "holds"            # every property decided, none fails (and, strictly, none vacuous)
    FAILS = "fails"            # a property fails (or, strictly, one is vacuous)
    UNDECIDED = "undecided"    # none fails, but a search was cut short or a verdict is missing


class ResultKind(enum.StrEnum):
    """A result answers a property (a verdict) or, from the timed engine, a bound (a value)."""

    PROPERTY = "property"
    BOUND = "bound"


class StopReason(enum.Enum):
    """Why a search ended."""

    EXHAUSTED = "exhausted"             # every reachable state (or zone) was visited
    ALL_FAILED = "all-failed"           # every property it decides had failed: nothing left to look for
    DEPTH_BOUND = "depth-bound"         # a depth bound cut it (depth-first search, pan's -m)
    PARTIAL = "partial"                 # a partial search by design (SPIN's bitstate hashing)
    STATE_LIMIT = "state-limit"
    TIME_LIMIT = "time-limit"
    MEMORY_LIMIT = "memory-limit"
    INTERRUPTED = "interrupted"         # Ctrl-C
    SPLIT = "split"                     # given up by design: its zones split past a limit (a cheaper search follows)
    OTHER = "other"                     # a back end's own reason, in its words

    @property
    def is_limit(self) -> bool:
        """A limit the user set (or Ctrl-C) stopped it: raising the limit would go further."""
        return self in (StopReason.STATE_LIMIT, StopReason.TIME_LIMIT, StopReason.MEMORY_LIMIT,
                        StopReason.INTERRUPTED)


class Stop(str):
    """The sentence saying why a search stopped, carrying its ``StopReason`` as ``reason``.

    It is a ``str`` so that every place that prints or serialises a stop reason prints the
    same words as before; code that decides reads ``.reason``.
    """

    reason: StopReason

    def __new__(cls, text: str, reason: StopReason) -> "Stop":
        made = super().__new__(cls, text)
        made.reason = reason
        return made

    def __reduce__(self):                       # keeps the reason through pickling (sweep workers)
        return (Stop, (str(self), self.reason))

    def then(self, text: str) -> "Stop":
        """The same reason with more words (``"time limit (6 s) reached in the liveness phase"``)."""
        return Stop(text, self.reason)


def reason_of(text: str | None) -> StopReason | None:
    """The ``StopReason`` of a stop sentence (``OTHER`` for one a back end worded itself)."""
    if text is None:
        return None
    return text.reason if isinstance(text, Stop) else StopReason.OTHER


EXHAUSTED = Stop("state space exhausted", StopReason.EXHAUSTED)
NO_STEP = ("not applicable: the network declares no step (no machine transition is marked step: true and "
           "no behavior plays the role lower), so no run can complete one (docs/properties.md, walk-liveness)")
ALL_FAILED = Stop("every property failed; search stopped", StopReason.ALL_FAILED)
INTERRUPTED = Stop("interrupted (Ctrl-C)", StopReason.INTERRUPTED)


def time_limit(seconds: float) -> Stop:
    return Stop(f"time limit ({seconds:g} s) reached", StopReason.TIME_LIMIT)


def memory_limit(megabytes: float, exact: bool = False) -> Stop:
    """``exact``: the limit as the user wrote it (the search's own check), else in ``:g`` form."""
    return Stop(f"memory limit ({megabytes if exact else format(megabytes, 'g')} MB) reached",
                StopReason.MEMORY_LIMIT)


def state_limit(states: int) -> Stop:
    return Stop(f"state limit ({states:,}) reached", StopReason.STATE_LIMIT)


class Asked(Protocol):
    """What a result needs of the property it answers (``verify.properties.Property`` has it);
    results sit below the properties, so they name the shape, not the class."""

    name: str
    doc: str
    level: str
    antecedent: object | None
    about: str

    def constant_reason(self) -> str | None: ...


@dataclass
class Limits:
    """The limits a check runs under (None: no limit); ``runtime.budget.passed`` reads them."""

    max_states: int | None = None
    max_memory_mb: int | None = None
    timeout: float | None = None


def verdict(holds: bool | None, vacuous: str | None) -> str:
    """fails, vacuous, holds or undecided: a vacuous property is never reported as holding."""
    if holds is False:
        return "fails"
    if vacuous is not None:
        return "vacuous"
    return "holds" if holds else "undecided"


Path = list[tuple[int | None, tuple[int, ...]]]     # (command, state) from the initial state


@dataclass
class PropertyResult:
    """One property's (or, from the timed engine, one bound's) answer, with its evidence."""

    name: str
    doc: str
    holds: bool | None                       # None: undecided (cut short, or not decided by the back end)
    path: Path | None = None                 # a counterexample, from the initial state
    loop_start: int | None = None            # liveness: the path from this index on repeats forever
    worst_seconds: float | None = None       # response: the worst-case time (as UPPAAL's sup)
    witness: Path | None = None              # response: a run attaining it
    note: str = ""                           # why a verdict is missing, where it is
    vacuous: str | None = None               # why the property says nothing about this network
    antecedent_depth: int | None = None      # the first depth at which its antecedent held
    level: str = ""                          # physical, controller or structural
    not_decided_by: str | None = None        # the engine that does not decide this kind of property
    shortest: bool = True                    # the counterexample is a shortest one (breadth-first)
    # the timed engine's
    how: str = ""                            # how the verdict or bound was reached, in words
    run: object | None = None                # a timed counterexample or witness (timed.concrete.Timed)
    kind: ResultKind = ResultKind.PROPERTY
    value_ticks: int | None = None           # a bound's value
    lower_ticks: int | None = None           # a bound known only within [lower, value]
    speed: float | None = None               # the drive's speed, to express a bound as a distance
    never_happens: bool = False              # a bound whose episode occurs in no run (exhaustively)

    @property
    def depth(self) -> int | None:
        return None if self.path is None else len(self.path) - 1

    @property
    def steps(self) -> int | None:
        """The length of its evidence in firings: a timed run's, else the path's (None: no evidence)."""
        if self.run is not None:
            return len(self.run.commands)
        return self.depth

    @property
    def verdict(self) -> str:
        return verdict(self.holds, self.vacuous)


@dataclass
class Report:
    """A check's answer: every result, what was searched, and whether the search was complete."""

    results: list[PropertyResult]
    states: int                              # states stored (the timed engine: symbolic states, zones)
    transitions: int
    seconds: float
    depth: int
    complete: bool
    reason: str                              # why the search stopped, in words (a ``Stop``)
    reductions: list[str] = field(default_factory=list)
    core: str = "python"                     # which search ran: python, compiled or spin
    store_bytes: int | None = None           # the compiled core: bytes its state store allocated
    # the timed engine's
    timed: bool = False
    discrete: int = 0                        # discrete states under the zones
    searches: list[dict] = field(default_factory=list)
    bound_ticks: int | None = None
    ticks_per_second: int = TICKS_PER_SECOND
    notes: list[str] = field(default_factory=list)      # how the work was done, where it matters (a cheaper compile)

    @property
    def stop(self) -> StopReason | None:
        return reason_of(self.reason)

    @property
    def properties(self) -> list[PropertyResult]:
        return [r for r in self.results if r.kind == ResultKind.PROPERTY]

    @property
    def bounds(self) -> list[PropertyResult]:
        return [r for r in self.results if r.kind == ResultKind.BOUND]

    @property
    def all_decided(self) -> bool:
        """Every property has a verdict (holds, fails or vacuous): none was left undecided, by a
        limit or because the back end does not decide its kind. Only then may a check exit 0."""
        return all(r.verdict != "undecided" for r in self.properties)

    @property
    def all_hold(self) -> bool:
        return all(r.holds is True for r in self.properties)

    @property
    def any_fails(self) -> bool:
        return any(r.holds is False for r in self.properties)

    @property
    def all_fail(self) -> bool:
        return all(r.holds is False for r in self.properties)

    @property
    def vacuous(self) -> list[PropertyResult]:
        return [r for r in self.properties if r.verdict == "vacuous"]

    def outcome(self, strict: bool = False) -> Outcome:
        """Fails if any property fails (strictly: or says nothing, being vacuous); holds only when the
        search was complete and every property decided; undecided otherwise."""
        if self.any_fails or (strict and self.vacuous):
            return Outcome.FAILS
        return Outcome.HOLDS if self.complete and self.all_decided else Outcome.UNDECIDED

    def counterexample(self) -> PropertyResult | None:
        """The failing property whose evidence is shown and written: the one with the fewest steps
        (the first in the report's order on a tie), among those that carry a path or a timed run."""
        shown = [r for r in self.properties if r.holds is False and r.steps is not None]
        return min(shown, key=lambda r: r.steps) if shown else None


def stopped_report(properties: Sequence[Asked], reason: str, core: str = "python") -> Report:
    """The report of a check that a limit or Ctrl-C stopped before its search reported anything
    (say, while the compiled core was being compiled): every verdict undecided, with the reason."""
    results = [PropertyResult(p.name, p.doc, None, note=f"undecided: {reason}", level=p.level) for p in properties]
    return Report(results, 0, 0, 0.0, 0, False, reason, [], core)


def vacuity(prop: Asked, antecedent_reached: bool, exhausted: bool) -> str | None:
    """Why ``prop`` says nothing about this network, or None: its expression is a constant, or
    (after an exhaustive search) no reachable state meets the situation it is about."""
    reason = prop.constant_reason()
    if reason is not None:
        return reason
    if prop.antecedent is not None and exhausted and not antecedent_reached:
        return f"its antecedent{f' ({prop.about})' if prop.about else ''} holds in no reachable state"
    return None
